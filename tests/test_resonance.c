/* test_resonance: the damped Coleman ground-resonance eigenproblem
 * (src/resonance.c, docs/physics.md §12).
 *
 *  1. No coupling: with G_h = 0 (an infinitely stiff hub, as a hand-made
 *     2-DOF structure) the eigenvalues are the hub's -c/2m +- i w_d and the
 *     lag's exact fixed-frame values -C_zeta/2I + i (Omega +- w_zeta),
 *     w_zeta = sqrt(nu^2 Omega^2 - (C_zeta/2I)^2), and their conjugates; on
 *     case01 with a vanishing blade mass the structure's eigenvalues are the
 *     model's natural frequencies (iso_solver).
 *  2. The classical isotropic case: a hub M_h, K_h, C_h in x and y reduces,
 *     with w = x + i y and xi = zeta_c + i zeta_s, to 2 complex DOF whose
 *     quartic's roots (found here by Durand-Kerner and Newton) and their
 *     conjugates must be the eigenvalues to 1e-10; the undamped band's edges
 *     against the quartic's, found by bisection here.
 *  3. Damping: enough C_zeta and hub damping remove the band (quartic and
 *     sweep agree); the growth rate of an unstable case against a time
 *     integration (RK4) of N_b individual blades in the rotating frame on the
 *     2-DOF hub: an independent check of the multiblade derivation.
 *  4. Refusals: N_b < 3, the blade out of range, settings; the gear adds
 *     its springs (a grounded model has no rigid modes left).
 *  5. The bundled example (examples/ground-resonance.yaml): its inputs in SI
 *     and figures; free-free, the rigid modes left out at every speed; and
 *     at 1327 rpm (unstable) the growth rate against an RK4 integration of
 *     the whole 12-DOF model with 3 individual blades, its hub rows written
 *     in the test. Out of memory at every allocation.
 *  6. The review's: a stiff in-plane rotor's regressing lag (nu = 2.5, > 3:
 *     exact uncoupled values, never a structural mode in its place); the
 *     margin to a range open at the sweep's end is flagged as an upper bound;
 *     the operating speed merged into the sweep (a band between two stable
 *     points is listed, with the quartic's edges); the example in imperial
 *     and in SI to 1e-12; blades heavier than the upper body refused; past
 *     16 ranges the margin still covers the unlisted ones (20 bands).
 *
 * argv[1] is the source root. Ends with "N passed, N failed".
 */
#include "internal.h" /* iso_alloc_fail_after */
#include "isotune.h"
#include "testutil.h"

#include <complex.h>
#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* The classical rotor: 4 blades, uniform-ish. */
static iso_resonance_def rotor(void)
{
    iso_resonance_def d;
    memset(&d, 0, sizeof d);
    d.blades = 4;
    d.blade_mass = 100;
    d.cg_from_hinge = 3;
    d.hinge_offset = 0.3;
    d.inertia = 1200; /* 4/3 m b^2 */
    return d;
}

/* Hub of mass Mh on springs Kh and dampers Ch in x and y. */
static void hub2(double Mh, double Kh, double Ch, double M[4], double K[4], double C[4], double Gh[4])
{
    memset(M, 0, 4 * sizeof *M);
    memset(K, 0, 4 * sizeof *K);
    memset(C, 0, 4 * sizeof *C);
    M[0] = M[3] = Mh;
    K[0] = K[3] = Kh;
    C[0] = C[3] = Ch;
    Gh[0] = 1, Gh[1] = 0; /* x row */
    Gh[2] = 0, Gh[3] = 1; /* y row */
}

/* Worst distance of the eigenvalues (re, im)[0..n) to the set want[0..n),
 * matched one to one (greedy on the nearest), over scale. */
static double match(const double *re, const double *im, const double complex *want, size_t n, double scale)
{
    int used[64] = {0};
    double worst = 0;
    for (size_t i = 0; i < n; i++) {
        double best = INFINITY;
        size_t bj = 0;
        for (size_t j = 0; j < n; j++) {
            if (used[j]) continue;
            double dd = cabs(re[i] + I * im[i] - want[j]);
            if (dd < best) best = dd, bj = j;
        }
        used[bj] = 1;
        worst = fmax(worst, best / scale);
    }
    return worst;
}

/* Roots of the monic-normalised polynomial c[0] s^d + ... + c[d] (complex),
 * by Durand-Kerner then Newton polishing. */
static void roots(const double complex *c, int d, double complex *z)
{
    double complex a[8];
    for (int k = 0; k <= d; k++) a[k] = c[k] / c[0];
    double R = 0;
    for (int k = 1; k <= d; k++) R = fmax(R, pow(cabs(a[k]), 1.0 / k));
    for (int k = 0; k < d; k++) z[k] = 2 * R * cexp(I * (0.4 + 2 * PI * k / d));
    for (int it = 0; it < 2000; it++) {
        double move = 0;
        for (int k = 0; k < d; k++) {
            double complex p = 1, q = 1;
            for (int j = 1; j <= d; j++) p = p * z[k] + a[j];
            for (int j = 0; j < d; j++)
                if (j != k) q *= z[k] - z[j];
            double complex dz = p / q;
            z[k] -= dz;
            move = fmax(move, cabs(dz) / (cabs(z[k]) + R * 1e-300));
        }
        if (move < 1e-15) break;
    }
    for (int k = 0; k < d; k++)
        for (int it = 0; it < 3; it++) {
            double complex p = 1, dp = 0;
            for (int j = 1; j <= d; j++) dp = dp * z[k] + p, p = p * z[k] + a[j];
            if (dp != 0) z[k] -= p / dp;
        }
}

/* Multiply polynomials (coefficients highest first). */
static int pmul(const double complex *a, int da, const double complex *b, int db, double complex *out)
{
    for (int k = 0; k <= da + db; k++) out[k] = 0;
    for (int i = 0; i <= da; i++)
        for (int j = 0; j <= db; j++) out[i + j] += a[i] * b[j];
    return da + db;
}

/* The isotropic quartic: (Mh s^2 + Ch s + Kh)(I p^2 + Cz p + Kz + e S W^2)
 * - (N/2) S^2 s^4 = 0, p = s - i W. Its 4 roots in z. */
static void quartic(const iso_resonance_def *d, double Mh, double Kh, double Ch, double W, double complex *z)
{
    double S = d->blade_mass * d->cg_from_hinge, kz = d->lag_stiffness + d->hinge_offset * S * W * W;
    double complex A[3] = {Mh, Ch, Kh};
    /* I (s - iW)^2 + Cz (s - iW) + kz = I s^2 + (Cz - 2 i I W) s + (kz - I W^2 - i Cz W) */
    double complex B[3] = {d->inertia, d->lag_damping - 2 * I * d->inertia * W,
                           kz - d->inertia * W * W - I * d->lag_damping * W};
    double complex P[5];
    pmul(A, 2, B, 2, P);
    P[0] -= 0.5 * d->blades * S * S;
    roots(P, 4, z);
}

static double quartic_max_re(const iso_resonance_def *d, double Mh, double Kh, double Ch, double W)
{
    double complex z[4];
    quartic(d, Mh, Kh, Ch, W, z);
    double m = -INFINITY;
    for (int k = 0; k < 4; k++) m = fmax(m, creal(z[k]));
    return m;
}

/* ------------------------------------------------------------------------ */

static void test_uncoupled(void)
{
    iso_resonance_def d = rotor();
    d.lag_damping = 4000;
    d.lag_stiffness = 2e4;
    double M[4], K[4], C[4], Gh[4], Mh = 3000, Kh = 1.2e6, Ch = 5000;
    hub2(Mh, Kh, Ch, M, K, C, Gh);
    memset(Gh, 0, sizeof Gh); /* the hub does not move the blades */
    iso_resonance *r = iso_resonance_create();
    iso_status st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    tu_check(st == ISO_OK, "uncoupled setup: %s", iso_resonance_message(r));
    double W = 30, re[8], im[8];
    iso_resonance_point pt;
    st = iso_resonance_eigen(r, W, re, im, &pt);
    tu_check(st == ISO_OK && iso_resonance_size(r) == 4, "uncoupled eigen: %s", iso_resonance_message(r));
    double S = d.blade_mass * d.cg_from_hinge, nu2W2 = (d.lag_stiffness + d.hinge_offset * S * W * W) / d.inertia;
    double sz = -d.lag_damping / (2 * d.inertia), wz = sqrt(nu2W2 - sz * sz);
    double sh = -Ch / (2 * Mh), wh = sqrt(Kh / Mh - sh * sh);
    double complex want[8] = {sh + I * wh, sh - I * wh, sh + I * wh, sh - I * wh,
                              sz + I * (W + wz), sz - I * (W + wz), sz + I * (W - wz), sz - I * (W - wz)};
    double err = match(re, im, want, 8, W);
    tu_check(err < 1e-12, "uncoupled: eigenvalues against -C/2I + i(Omega +- w_zeta) and the hub's: "
             "worst relative error %.3g, expected < 1e-12", err);
    /* the regressing lag is the mode at Omega - w_zeta */
    tu_close(pt.lag_freq, W - wz, 1e-12, 0, "uncoupled: regressing-lag frequency (rad/s)");
    tu_close(pt.lag_zeta, -sz / cabs(sz + I * (W - wz)), 1e-12, 0, "uncoupled: regressing-lag damping ratio");
    tu_check(!pt.unstable && pt.n_rigid == 0, "uncoupled: stable, no rigid modes (unstable %d, rigid %zu)",
             pt.unstable, pt.n_rigid);
    printf("INFO: uncoupled: worst eigenvalue error %.3g (relative to Omega)\n", err);
    /* Every mode, one per conjugate pair, ascending: the hub's two at w_h
     * (lag share 0), the regressing lag at Omega - w_zeta and the
     * progressing at Omega + w_zeta (share 1), with the exact damping
     * ratios -Re/|lambda|. */
    iso_resonance_mode md[8];
    size_t nm = 99;
    st = iso_resonance_modes(r, W, md, 7, &nm, NULL);
    tu_check(st == ISO_ERR_INVALID && nm == 0, "modes: room for 7 of 8 refused (%d, %zu)", st, nm);
    st = iso_resonance_modes(r, W, md, 8, &nm, &pt);
    tu_check(st == ISO_OK && nm == 4 && pt.n_modes == 4, "uncoupled: 4 modes (%zu): %s", nm, iso_resonance_message(r));
    double wf[4] = {wh, wh, W - wz, W + wz}, ws[4] = {sh, sh, sz, sz}, wl[4] = {0, 0, 1, 1};
    if (W - wz < wh) { /* not at W = 30: w_h 19.98, Omega - w_zeta 20.83 rad/s */
        wf[0] = W - wz, ws[0] = sz, wl[0] = 1;
        wf[2] = wh, ws[2] = sh, wl[2] = 0;
    }
    for (size_t k = 0; k < 4 && nm == 4; k++) {
        tu_close(md[k].freq, wf[k], 1e-12, 0, "uncoupled mode %zu: frequency (rad/s)", k);
        tu_close(md[k].re, ws[k], 1e-10, 0, "uncoupled mode %zu: Re lambda (1/s)", k);
        tu_close(md[k].zeta, -ws[k] / cabs(ws[k] + I * wf[k]), 1e-10, 0, "uncoupled mode %zu: damping ratio", k);
        tu_close(md[k].lag_share, wl[k], 0, 1e-12, "uncoupled mode %zu: lag share", k);
    }
    /* the sweep keeps them per point: at the operating speed the same */
    iso_case c;
    memset(&c, 0, sizeof c);
    c.rotor_omega = W;
    iso_resonance_result res;
    st = iso_resonance_sweep(r, &c, &res);
    const iso_resonance_point *op = NULL;
    for (size_t i = 0; st == ISO_OK && i < res.n_points; i++)
        if (res.points[i].omega == W) op = &res.points[i];
    tu_check(st == ISO_OK && op && op->n_modes == 4 && res.mode_stride == 8, "uncoupled sweep: 4 modes at Omega");
    for (size_t k = 0; op && op->n_modes == 4 && k < 4; k++)
        tu_close(res.modes[(size_t)(op - res.points) * res.mode_stride + k].freq, wf[k], 1e-12, 0,
                 "uncoupled sweep, mode %zu at Omega: frequency (rad/s)", k);
    iso_resonance_result_free(&res);
    iso_resonance_destroy(r);
}

/* case01 with a vanishing blade: the structure's eigenvalues are the
 * model's natural frequencies. */
static void test_model_uncoupled(void)
{
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_file(sp, tu_path("problems/kaman1968/case01.yaml"), NULL);
    tu_check(st == ISO_OK, "case01 loads: %s", iso_spec_message(sp));
    iso_model *m = iso_model_create();
    st = iso_model_build(m, iso_spec_model_def(sp));
    tu_check(st == ISO_OK, "case01 builds: %s", iso_model_message(m));
    iso_solver *sv = iso_solver_create(m, NULL, NULL, &st, NULL, 0);
    tu_check(sv != NULL, "case01 solver");
    if (!sv) return;
    size_t n = iso_solver_n_modes(sv), nr = iso_solver_n_rigid(sv);
    iso_resonance_def d = rotor();
    d.blade_mass = 1e-9;
    d.cg_from_hinge = 1;
    d.inertia = 10;
    d.lag_stiffness = 1e3;
    iso_resonance *r = iso_resonance_create();
    st = iso_resonance_setup(r, m, &d, NULL);
    tu_check(st == ISO_OK && iso_resonance_size(r) == n + 2, "case01 resonance setup: %s", iso_resonance_message(r));
    double W = 413 * 2 * PI / 60, re[64], im[64];
    iso_resonance_point pt;
    st = iso_resonance_eigen(r, W, re, im, &pt);
    tu_check(st == ISO_OK, "case01 eigen: %s", iso_resonance_message(r));
    tu_check(pt.n_rigid == 2 * nr, "case01 free-free: %zu rigid eigenvalues left out, expected %zu", pt.n_rigid,
             2 * nr);
    tu_check(!pt.unstable, "case01 undamped, uncoupled: not unstable (max Re %.3g)", pt.max_re);
    /* each elastic omega_r appears as +- i omega_r */
    double worst = 0, big = sqrt(iso_solver_eigenvalue(sv, n - 1));
    for (size_t k = nr; k < n; k++) {
        double w = sqrt(iso_solver_eigenvalue(sv, k)), best = INFINITY;
        for (size_t j = 0; j < 2 * (n + 2); j++) best = fmin(best, cabs(re[j] + I * (im[j] - w)));
        worst = fmax(worst, best / big);
    }
    tu_check(worst < 1e-9, "case01: structure eigenvalues against the model's natural frequencies: worst %.3g "
             "(of the highest), expected < 1e-9", worst);
    printf("INFO: case01 uncoupled: natural frequencies matched to %.3g\n", worst);
    iso_resonance_destroy(r);
    iso_solver_destroy(sv);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

static void test_isotropic(void)
{
    iso_resonance_def d = rotor();
    double Mh = 3000, wh = 2 * PI * 3, Kh = Mh * wh * wh;
    double M[4], K[4], C[4], Gh[4];
    hub2(Mh, Kh, 0, M, K, C, Gh);
    iso_resonance *r = iso_resonance_create();
    iso_resonance_settings set;
    iso_resonance_settings_default(&set);
    iso_status st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &set);
    tu_check(st == ISO_OK, "isotropic setup: %s", iso_resonance_message(r));
    const double Ws[] = {10, 20, 25, 26, 27, 30, 40};
    double worst = 0;
    for (size_t k = 0; k < sizeof Ws / sizeof Ws[0]; k++) {
        double W = Ws[k], re[8], im[8];
        double complex z[4], want[8];
        st = iso_resonance_eigen(r, W, re, im, NULL);
        quartic(&d, Mh, Kh, 0, W, z);
        for (int j = 0; j < 4; j++) want[2 * j] = z[j], want[2 * j + 1] = conj(z[j]);
        double e = match(re, im, want, 8, W);
        tu_check(st == ISO_OK && e < 1e-10, "isotropic, Omega = %g rad/s: eigenvalues against the quartic's roots "
                 "and conjugates: worst %.3g (relative to Omega), expected < 1e-10", W, e);
        worst = fmax(worst, e);
    }
    printf("INFO: isotropic undamped: eigenvalues = quartic roots to %.3g\n", worst);

    /* The band: around the coincidence (1 - nu) Omega = w_h. */
    double nu = sqrt(d.hinge_offset * d.blade_mass * d.cg_from_hinge / d.inertia), Wc = wh / (1 - nu);
    iso_case c;
    memset(&c, 0, sizeof c);
    c.blades = d.blades;
    c.rotor_omega = Wc;
    iso_resonance_result res;
    st = iso_resonance_sweep(r, &c, &res);
    tu_check(st == ISO_OK && res.n_ranges == 1, "isotropic undamped sweep: one unstable range (got %zu): %s",
             res.n_ranges, iso_resonance_message(r));
    /* the quartic's edges by bisection (threshold: 1e-9 |lambda|, as the
     * library's growth_tol) */
    double edges[2];
    for (int side = 0; side < 2; side++) {
        double in = Wc, out = side ? 1.5 * Wc : 0.3 * Wc;
        for (int it = 0; it < 200 && fabs(in - out) > 1e-12 * Wc; it++) {
            double mid = 0.5 * (in + out);
            if (quartic_max_re(&d, Mh, Kh, 0, mid) > 1e-9 * mid)
                in = mid;
            else
                out = mid;
        }
        edges[side] = 0.5 * (in + out);
    }
    if (res.n_ranges >= 1) {
        tu_close(res.range_lo[0], edges[0], 2e-7, 0, "isotropic band: lower edge (rad/s) against the quartic's");
        tu_close(res.range_hi[0], edges[1], 2e-7, 0, "isotropic band: upper edge (rad/s) against the quartic's");
        tu_check(res.range_lo[0] < Wc && res.range_hi[0] > Wc && !res.range_lo_open[0] && !res.range_hi_open[0],
                 "isotropic band brackets the coincidence %g rad/s: %g to %g", Wc, res.range_lo[0], res.range_hi[0]);
        tu_check(res.unstable_in_operating && res.margin_omega == 0,
                 "isotropic band: the operating speed at coincidence is unstable (flag %d, margin %g)",
                 res.unstable_in_operating, res.margin_omega);
        printf("INFO: isotropic band %.9g to %.9g rad/s (quartic %.9g to %.9g), coincidence %.6g\n",
               res.range_lo[0], res.range_hi[0], edges[0], edges[1], Wc);
    }
    iso_resonance_result_free(&res);
    /* Operating well above the band: a margin, stable there. */
    c.rotor_omega = 1.3 * edges[1];
    c.speed_range[0] = 1.2 * edges[1];
    c.speed_range[1] = 1.35 * edges[1];
    set.from = 0.3;
    set.to = 1.2;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &set);
    st = st == ISO_OK ? iso_resonance_sweep(r, &c, &res) : st;
    tu_check(st == ISO_OK && res.n_ranges == 1 && !res.unstable_in_operating,
             "isotropic, operating above the band: one range, stable in the operating range (%zu, %d)",
             res.n_ranges, res.unstable_in_operating);
    tu_close(res.margin_omega, 1.2 * edges[1] - edges[1], 1e-6, 0, "isotropic: margin below the operating range (rad/s)");
    tu_check(res.operating_lag_zeta > -1e-9 && res.operating_lag_zeta < 1e-9,
             "isotropic undamped: regressing-lag damping 0 in the operating range: %.3g", res.operating_lag_zeta);
    iso_resonance_result_free(&res);
    iso_resonance_destroy(r);
}

/* RK4 of N_b individual blades in the rotating frame on the 2-DOF hub:
 * Mh x'' + Ch x' + Kh x = F, F = -S sum d^2/dt^2 [zeta_k u'(psi_k)],
 * I zeta_k'' + Cz zeta_k' + (Kz + e S W^2) zeta_k + S u'(psi_k) . h'' = 0.
 * Returns the growth rate of |h| measured between 60 % and 100 % of T. */
typedef struct {
    const iso_resonance_def *d;
    double Mh, Kh, Ch, W;
} blades_sys;

static void blades_rhs(const blades_sys *b, double t, const double *y, double *dy)
{
    int N = b->d->blades, n = 2 + N;
    double S = b->d->blade_mass * b->d->cg_from_hinge, I0 = b->d->inertia;
    double kz = b->d->lag_stiffness + b->d->hinge_offset * S * b->W * b->W;
    double A[10][11];
    memset(A, 0, sizeof A);
    const double *q = y, *v = y + n;
    A[0][0] = A[1][1] = b->Mh;
    A[0][n] = -b->Ch * v[0] - b->Kh * q[0];
    A[1][n] = -b->Ch * v[1] - b->Kh * q[1];
    for (int k = 0; k < N; k++) {
        double psi = b->W * t + 2 * PI * k / N, ux = cos(psi), uy = sin(psi), px = -uy, py = ux;
        double z = q[2 + k], zd = v[2 + k];
        /* hub: + S zeta_k'' u' on the left; S (2 W zeta' u + W^2 zeta u') on the right */
        A[0][2 + k] = S * px;
        A[1][2 + k] = S * py;
        A[0][n] += S * (2 * b->W * zd * ux + b->W * b->W * z * px);
        A[1][n] += S * (2 * b->W * zd * uy + b->W * b->W * z * py);
        A[2 + k][2 + k] = I0;
        A[2 + k][0] = S * px;
        A[2 + k][1] = S * py;
        A[2 + k][n] = -b->d->lag_damping * zd - kz * z;
    }
    for (int c = 0; c < n; c++) { /* Gauss with partial pivoting */
        int p = c;
        for (int i = c + 1; i < n; i++)
            if (fabs(A[i][c]) > fabs(A[p][c])) p = i;
        for (int j = 0; j <= n; j++) {
            double tmp = A[c][j];
            A[c][j] = A[p][j];
            A[p][j] = tmp;
        }
        for (int i = c + 1; i < n; i++) {
            double f = A[i][c] / A[c][c];
            for (int j = c; j <= n; j++) A[i][j] -= f * A[c][j];
        }
    }
    double acc[10];
    for (int i = n - 1; i >= 0; i--) {
        double s = A[i][n];
        for (int j = i + 1; j < n; j++) s -= A[i][j] * acc[j];
        acc[i] = s / A[i][i];
    }
    for (int i = 0; i < n; i++) dy[i] = v[i], dy[n + i] = acc[i];
}

static double blades_growth(const blades_sys *b, double T, double dt)
{
    int n = 2 + b->d->blades, ns = 2 * n;
    double y[20] = {0}, k1[20], k2[20], k3[20], k4[20], tmp[20];
    y[0] = 1e-3;
    y[2] = 1e-3;
    long steps = (long)(T / dt);
    double a1 = 0, a2 = 0, t1 = 0.6 * T;
    double win = 0.1 * T; /* envelope: the max |h| over the last window before t1 and T */
    for (long s = 0; s < steps; s++) {
        double t = s * dt;
        blades_rhs(b, t, y, k1);
        for (int i = 0; i < ns; i++) tmp[i] = y[i] + 0.5 * dt * k1[i];
        blades_rhs(b, t + 0.5 * dt, tmp, k2);
        for (int i = 0; i < ns; i++) tmp[i] = y[i] + 0.5 * dt * k2[i];
        blades_rhs(b, t + 0.5 * dt, tmp, k3);
        for (int i = 0; i < ns; i++) tmp[i] = y[i] + dt * k3[i];
        blades_rhs(b, t + dt, tmp, k4);
        for (int i = 0; i < ns; i++) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        double tn = t + dt, h = hypot(y[0], y[1]);
        if (tn > t1 - win && tn <= t1) a1 = fmax(a1, h);
        if (tn > T - win) a2 = fmax(a2, h);
    }
    return log(a2 / a1) / (T - t1);
}

static void test_damping(void)
{
    iso_resonance_def d = rotor();
    double Mh = 3000, wh = 2 * PI * 3, Kh = Mh * wh * wh;
    double nu = sqrt(d.hinge_offset * d.blade_mass * d.cg_from_hinge / d.inertia), Wc = wh / (1 - nu);
    double M[4], K[4], C[4], Gh[4];
    iso_case c;
    memset(&c, 0, sizeof c);
    c.blades = d.blades;
    c.rotor_omega = Wc;
    iso_resonance *r = iso_resonance_create();
    iso_resonance_result res;

    /* Light damping: still unstable at coincidence; its growth rate against
     * the individual-blade integration. */
    d.lag_damping = 500;
    double Ch = 1000;
    hub2(Mh, Kh, Ch, M, K, C, Gh);
    iso_status st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    iso_resonance_point pt;
    st = st == ISO_OK ? iso_resonance_eigen(r, Wc, NULL, NULL, &pt) : st;
    tu_check(st == ISO_OK && pt.unstable, "lightly damped at coincidence: unstable (max Re %.4g 1/s)", pt.max_re);
    double q = quartic_max_re(&d, Mh, Kh, Ch, Wc);
    tu_close(pt.max_re, q, 1e-9, 0, "lightly damped: max Re lambda against the quartic's (1/s)");
    blades_sys bs = {&d, Mh, Kh, Ch, Wc};
    double T = 20.0 / pt.max_re; /* e^20 growth */
    if (T > 60) T = 60;
    double g = blades_growth(&bs, T, 2 * PI / Wc / 200);
    tu_close(g, pt.max_re, 5e-3, 0, "lightly damped: growth rate of N_b = 4 blades integrated in the rotating frame "
             "(RK4) against max Re lambda (1/s)");
    printf("INFO: growth rate: eigenvalue %.6g 1/s, 4 individual blades (RK4) %.6g 1/s, relative %.2g\n", pt.max_re,
           g, fabs(g / pt.max_re - 1));
    /* the same with 3 and 5 blades (the cyclic coordinates hold for N >= 3) */
    for (int nb = 3; nb <= 5; nb += 2) {
        iso_resonance_def d2 = d;
        d2.blades = nb;
        hub2(Mh, Kh, Ch, M, K, C, Gh);
        st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d2, NULL);
        st = st == ISO_OK ? iso_resonance_eigen(r, Wc, NULL, NULL, &pt) : st;
        if (st != ISO_OK || !pt.unstable) {
            tu_check(st == ISO_OK, "%d blades: %s", nb, iso_resonance_message(r));
            continue;
        }
        blades_sys b2 = {&d2, Mh, Kh, Ch, Wc};
        T = fmin(60, 20.0 / pt.max_re);
        g = blades_growth(&b2, T, 2 * PI / Wc / 200);
        tu_close(g, pt.max_re, 5e-3, 0, "%d blades: integrated growth rate against max Re lambda (1/s)", nb);
        printf("INFO: %d blades: eigenvalue %.6g 1/s, integrated %.6g 1/s\n", nb, pt.max_re, g);
    }

    /* Enough lag and hub damping: no band (the quartic agrees at each
     * point). */
    d.lag_damping = 2e4;
    Ch = 4e4;
    hub2(Mh, Kh, Ch, M, K, C, Gh);
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    st = st == ISO_OK ? iso_resonance_sweep(r, &c, &res) : st;
    tu_check(st == ISO_OK && res.n_ranges == 0, "well damped: no unstable range (got %zu)", res.n_ranges);
    double qmax = -INFINITY, emax = -INFINITY;
    for (size_t i = 0; i < res.n_points; i++) {
        qmax = fmax(qmax, quartic_max_re(&d, Mh, Kh, Ch, res.points[i].omega));
        emax = fmax(emax, res.points[i].max_re);
    }
    tu_check(qmax < 0, "well damped: the quartic's roots are all stable too (max Re %.4g)", qmax);
    tu_close(emax, qmax, 1e-8, 0, "well damped: the sweep's largest Re lambda against the quartic's (1/s)");
    tu_check(res.operating_lag_zeta > 0.01, "well damped: regressing-lag damping ratio at coincidence %.4g > 0.01",
             res.operating_lag_zeta);
    printf("INFO: well damped: least regressing-lag damping ratio %.4g at %.4g rad/s\n", res.operating_lag_zeta,
           res.operating_lag_zeta_omega);
    /* the stable case integrated decays */
    blades_sys bw = {&d, Mh, Kh, Ch, Wc};
    g = blades_growth(&bw, 10, 2 * PI / Wc / 200);
    tu_check(g < 0, "well damped: the integrated blades decay (rate %.4g 1/s)", g);
    iso_resonance_result_free(&res);
    iso_resonance_destroy(r);
}

static void test_refusals(void)
{
    iso_resonance *r = iso_resonance_create();
    double M[4], K[4], C[4], Gh[4];
    hub2(3000, 1e6, 0, M, K, C, Gh);
    iso_resonance_def d = rotor();
    d.blades = 1;
    iso_status st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    tu_check(st == ISO_ERR_INVALID && strstr(iso_resonance_message(r), "one-bladed"),
             "1 blade refused: %s \"%s\"", iso_status_string(st), iso_resonance_message(r));
    /* 2 blades: Floquet by default, refused by Coleman */
    d.blades = 2;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    tu_check(st == ISO_OK && iso_resonance_is_floquet(r) && iso_resonance_size(r) == 4,
             "2 blades: Floquet, 2 + 2 DOF (%s \"%s\", size %zu)", iso_status_string(st), iso_resonance_message(r),
             iso_resonance_size(r));
    {
        iso_resonance_settings sc;
        iso_resonance_settings_default(&sc);
        sc.method = ISO_RESONANCE_COLEMAN;
        st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &sc);
        tu_check(st == ISO_ERR_INVALID && strstr(iso_resonance_message(r), "at least 3"),
                 "2 blades by Coleman refused: %s \"%s\"", iso_status_string(st), iso_resonance_message(r));
        iso_resonance_settings_default(&sc);
        sc.floquet_steps = 8;
        st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &sc);
        tu_check(st == ISO_ERR_INVALID && strstr(iso_resonance_message(r), "floquet_steps"),
                 "floquet_steps = 8 refused: \"%s\"", iso_resonance_message(r));
        iso_resonance_settings_default(&sc);
        sc.method = 7;
        st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &sc);
        tu_check(st == ISO_ERR_INVALID && strstr(iso_resonance_message(r), "method"), "method = 7 refused: \"%s\"",
                 iso_resonance_message(r));
    }
    d = rotor();
    d.inertia = 100; /* < m b^2 = 900 */
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    tu_check(st == ISO_ERR_INVALID && strstr(iso_resonance_message(r), "inertia"),
             "inertia below m b^2 refused: \"%s\"", iso_resonance_message(r));
    d = rotor();
    iso_resonance_settings s;
    iso_resonance_settings_default(&s);
    s.to = 0.2;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &s);
    tu_check(st == ISO_ERR_INVALID && strstr(iso_resonance_message(r), "to"), "to <= from refused: \"%s\"",
             iso_resonance_message(r));
    tu_check(iso_resonance_eigen(r, 10, NULL, NULL, NULL) == ISO_ERR_INVALID, "eigen before a setup refused");
    /* a hub lighter than the blades: the coupled mass is not positive definite */
    hub2(10, 1e6, 0, M, K, C, Gh);
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    tu_check(st == ISO_ERR_SINGULAR, "hub lighter than the blades: ISO_ERR_SINGULAR (%s: \"%s\")",
             iso_status_string(st), iso_resonance_message(r));
    d.blades = 2;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    tu_check(st == ISO_ERR_SINGULAR && strstr(iso_resonance_message(r), "Floquet"),
             "2 blades, hub lighter than the blades: ISO_ERR_SINGULAR (%s: \"%s\")", iso_status_string(st),
             iso_resonance_message(r));
    iso_resonance_destroy(r);
    iso_resonance_destroy(NULL);
}

/* case01 on the ground: gear at four points removes the rigid modes. */
static void test_gear(void)
{
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_file(sp, tu_path("problems/kaman1968/case01.yaml"), NULL);
    iso_model *m = iso_model_create();
    st = st == ISO_OK ? iso_model_build(m, iso_spec_model_def(sp)) : st;
    tu_check(st == ISO_OK, "case01 for the gear");
    const double *cF = iso_spec_model_def(sp)->lower.cg;
    iso_gear g[3];
    const double at[3][2] = {{2, 1.2}, {2, -1.2}, {-3, 0}};
    for (int i = 0; i < 3; i++) {
        g[i].point[0] = cF[0] + at[i][0];
        g[i].point[1] = cF[1] + at[i][1];
        g[i].point[2] = cF[2] - 1.5;
        for (int k = 0; k < 3; k++) g[i].k[k] = 3e5, g[i].c[k] = 2e3;
    }
    iso_resonance_def d = rotor();
    d.blade_mass = 10;
    d.cg_from_hinge = 2;
    d.inertia = 60;
    d.n_gear = 3;
    d.gear = g;
    iso_resonance *r = iso_resonance_create();
    st = iso_resonance_setup(r, m, &d, NULL);
    iso_resonance_point pt;
    st = st == ISO_OK ? iso_resonance_eigen(r, 43, NULL, NULL, &pt) : st;
    tu_check(st == ISO_OK && pt.n_rigid == 0, "case01 on gear: no rigid eigenvalues left (%zu): %s", pt.n_rigid,
             iso_resonance_message(r));
    iso_resonance_destroy(r);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* The example's modes at the operating speed W: the eigenvalues of an
 * eigensolve there (each pair once, the real roots), the least-damped
 * regressing-lag entry (lag share >= lag_share, 0 < f < max(Omega, w_zeta))
 * is the point's lag_zeta and lag_freq, and the JSON report's points carry
 * them (frequency_hz = Im/2 pi, damping_ratio, real_per_s, lag_share). */
static void example_modes(iso_resonance *r, const iso_spec_resonance *sr, double W, const iso_resonance_result *res)
{
    const iso_resonance_point *op = NULL;
    for (size_t i = 0; i < res->n_points; i++)
        if (res->points[i].omega == W) op = &res->points[i];
    if (!op) {
        tu_check(0, "example: no point at the operating speed");
        return;
    }
    const iso_resonance_mode *md = res->modes + (size_t)(op - res->points) * res->mode_stride;
    size_t N2 = 2 * iso_resonance_size(r), nm = op->n_modes;
    double re[64], im[64];
    tu_check(N2 <= 64 && iso_resonance_eigen(r, W, re, im, NULL) == ISO_OK, "example: eigensolve at W");
    /* each eigenvalue with Im >= 0 (not rigid: none on the gear) is one entry */
    size_t want = 0, matched = 0;
    for (size_t j = 0; j < N2 && N2 <= 64; j++) {
        if (im[j] < 0) continue;
        want++;
        for (size_t k = 0; k < nm; k++)
            if (fabs(md[k].freq - im[j]) <= 1e-12 * W && fabs(md[k].re - re[j]) <= 1e-12 * W) {
                matched++;
                break;
            }
    }
    tu_check(nm == want && matched == want && nm == 15,
             "example at W: %zu modes, %zu eigenvalues with Im >= 0, %zu matched (expected 15: 13 pairs, 2 real)", nm,
             want, matched);
    for (size_t k = 1; k < nm; k++)
        tu_check(md[k].freq >= md[k - 1].freq, "example modes ascending at %zu", k);
    const iso_resonance_def *d = &sr->def;
    double S = d->blade_mass * d->cg_from_hinge, hi = fmax(W, sqrt((d->lag_stiffness + d->hinge_offset * S * W * W) / d->inertia));
    const iso_resonance_mode *lag = NULL;
    for (size_t k = 0; k < nm; k++)
        if (md[k].lag_share >= 0.2 && md[k].freq > 0 && md[k].freq < hi && (!lag || md[k].zeta < lag->zeta)) lag = &md[k];
    tu_check(lag && lag->zeta == op->lag_zeta && lag->freq == op->lag_freq && lag->lag_share == op->lag_share,
             "example at W: the least-damped regressing-lag mode is the point's (zeta %.6g at %.6g Hz)",
             lag ? lag->zeta : NAN, lag ? lag->freq / (2 * PI) : NAN);
    tu_close(op->lag_freq / (2 * PI), 5.098, 1e-3, 0, "example at W: regressing lag at 5.098 Hz (docs/resonance.md)");
    /* the JSON */
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    iso_resonance_settings s;
    iso_resonance_settings_default(&s);
    iso_status st = f ? iso_report_resonance_json(f, NULL, d, &s, res) : ISO_ERR_NOMEM;
    if (f) fclose(f);
    json_object *o = st == ISO_OK ? json_tokener_parse(buf) : NULL, *pts = NULL, *pj = NULL, *ms = NULL, *v;
    if (o && json_object_object_get_ex(o, "points", &pts))
        pj = json_object_array_get_idx(pts, (size_t)(op - res->points));
    if (pj) json_object_object_get_ex(pj, "modes", &ms);
    tu_check(ms && json_object_array_length(ms) == nm, "example JSON: the point at W has %zu modes", nm);
    size_t bad = 0, lagk = nm;
    for (size_t k = 0; ms && k < nm && k < json_object_array_length(ms); k++) {
        json_object *e = json_object_array_get_idx(ms, k);
        double fz = json_object_object_get_ex(e, "frequency_hz", &v) ? json_object_get_double(v) : NAN;
        double z = json_object_object_get_ex(e, "damping_ratio", &v) ? json_object_get_double(v) : NAN;
        double rr = json_object_object_get_ex(e, "real_per_s", &v) ? json_object_get_double(v) : NAN;
        double ls = json_object_object_get_ex(e, "lag_share", &v) ? json_object_get_double(v) : NAN;
        bad += !(fz >= 0) || fz != md[k].freq / (2 * PI) || z != md[k].zeta || rr != md[k].re || ls != md[k].lag_share;
        if (&md[k] == lag) lagk = k;
    }
    double jz = pj && json_object_object_get_ex(pj, "lag_damping_ratio", &v) ? json_object_get_double(v) : NAN;
    double jf = pj && json_object_object_get_ex(pj, "lag_mode_hz", &v) ? json_object_get_double(v) : NAN;
    json_object *le = ms && lagk < nm ? json_object_array_get_idx(ms, lagk) : NULL;
    double lz = le && json_object_object_get_ex(le, "damping_ratio", &v) ? json_object_get_double(v) : NAN;
    double lf = le && json_object_object_get_ex(le, "frequency_hz", &v) ? json_object_get_double(v) : NAN;
    tu_check(bad == 0 && lz == jz && lf == jf,
             "example JSON at W: modes as the library's (%zu differ); the regressing-lag entry %.6g at %.6g Hz is the "
             "point's lag_damping_ratio %.6g, lag_mode_hz %.6g", bad, lz, lf, jz, jf);
    printf("INFO: example at 413 rpm: %zu modes; regressing lag %.6g Hz, zeta %.6g (entry %zu)\n", nm, lf, lz, lagk);
    json_object_put(o);
    free(buf);
}

/* The bundled example: its inputs in SI, its figures; without its gear the
 * twelve rigid eigenvalues are left out at every speed; a lag spring enters
 * the lag frequency. */
static void test_example(void)
{
    const double FT = 0.3048, LBF = 4.4482216152605, SLUG = LBF / FT;
    char *text = tu_read_file(tu_path("examples/ground-resonance.yaml"));
    tu_check(text != NULL, "examples/ground-resonance.yaml read");
    if (!text) return;
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_string(sp, text, strlen(text), "ground-resonance.yaml", NULL);
    tu_check(st == ISO_OK, "example loads: %s", iso_spec_message(sp));
    const iso_spec_resonance *sr = iso_spec_resonance_section(sp);
    const iso_model_def *md = iso_spec_model_def(sp);
    if (st != ISO_OK || !sr->present || !md) {
        tu_check(0, "example: no resonance section");
        free(text);
        iso_spec_destroy(sp);
        return;
    }
    tu_check(sr->def.blades == 3 && sr->def.n_gear == 4 && sr->damper_given, "example: 3 blades, 4 gear points, a damper");
    tu_close(sr->def.blade_mass, 0.9 * SLUG, 1e-14, 0, "example: blade mass (kg)");
    tu_close(sr->def.inertia, 48 * SLUG * FT * FT, 1e-14, 0, "example: blade inertia (kg m^2)");
    tu_close(sr->def.lag_damping, 60 * LBF * FT, 1e-14, 0, "example: lag damper (N m s/rad)");
    tu_close(sr->def.gear[0].point[1], md->lower.cg[1] - 3.5 * FT, 1e-14, 1e-15, "example: gear 0 y (m, relative_to lower_cg)");
    tu_close(sr->def.gear[0].point[2], md->lower.cg[2] - 4 * FT, 1e-14, 0, "example: gear 0 z (m)");
    tu_close(sr->def.gear[0].k[0], 1500 * LBF / FT, 1e-14, 0, "example: gear 0 Kx (N/m)");
    tu_close(sr->def.gear[0].c[2], 30 * LBF / FT, 1e-14, 0, "example: gear 0 Cz (N s/m)");
    iso_model *m = iso_model_create();
    st = iso_model_build(m, md);
    iso_resonance *r = iso_resonance_create();
    iso_resonance_result res;
    memset(&res, 0, sizeof res);
    st = st == ISO_OK ? iso_resonance_setup(r, m, &sr->def, NULL) : st;
    st = st == ISO_OK ? iso_resonance_sweep(r, iso_spec_case(sp), &res) : st;
    tu_check(st == ISO_OK && res.n_ranges == 0 && !res.unstable_in_operating && res.ground,
             "example: stable over 0.3 to 1.5 x operating on its gear (%zu ranges): %s", res.n_ranges,
             iso_resonance_message(r));
    tu_close(res.operating_lag_zeta, 0.01188, 1e-3, 0, "example: least regressing-lag damping ratio at 413 rpm");
    size_t rig = 0;
    for (size_t i = 0; i < res.n_points; i++) rig += res.points[i].n_rigid;
    tu_check(rig == 0, "example on gear: no rigid eigenvalues (%zu)", rig);
    example_modes(r, sr, iso_spec_case(sp)->rotor_omega, &res);
    iso_resonance_result_free(&res);
    /* free-free: the gear cut */
    char *cut = strstr(text, "landing_gear:");
    if (cut) *cut = 0;
    st = iso_spec_load_string(sp, text, strlen(text), "free.yaml", NULL);
    iso_model_destroy(m);
    m = iso_model_create();
    st = st == ISO_OK ? iso_model_build(m, iso_spec_model_def(sp)) : st;
    st = st == ISO_OK ? iso_resonance_setup(r, m, &iso_spec_resonance_section(sp)->def, NULL) : st;
    st = st == ISO_OK ? iso_resonance_sweep(r, iso_spec_case(sp), &res) : st;
    size_t bad = 0;
    for (size_t i = 0; i < res.n_points; i++) bad += res.points[i].n_rigid != 12;
    tu_check(st == ISO_OK && !res.ground && bad == 0 && res.n_ranges == 0,
             "example free-free: 12 rigid eigenvalues left out at every speed (%zu speeds otherwise), no range "
             "(%zu)", bad, res.n_ranges);
    iso_resonance_result_free(&res);
    /* a lag spring: nu^2 W^2 = (K + a m b W^2) / I */
    char *t2 = tu_replace(text, "    lag_damper:", "    lag_stiffness: \"2000 lbf ft/rad\"\n    lag_damper:");
    st = t2 ? iso_spec_load_string(sp, t2, strlen(t2), "spring.yaml", NULL) : ISO_ERR_NOMEM;
    if (st == ISO_OK) {
        const iso_resonance_def *d = &iso_spec_resonance_section(sp)->def;
        double W = iso_spec_case(sp)->rotor_omega, K = 2000 * LBF * FT;
        tu_close(d->lag_stiffness, K, 1e-14, 0, "lag_stiffness (N m/rad)");
        tu_close(iso_spec_case(sp)->lag_omega,
                 sqrt((K + d->hinge_offset * d->blade_mass * d->cg_from_hinge * W * W) / d->inertia), 1e-14, 0,
                 "lag frequency with a lag spring (rad/s)");
    } else
        tu_check(0, "lag_stiffness spec: %s", iso_spec_message(sp));
    free(t2);
    iso_resonance_destroy(r);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    free(text);
}

/* Out of memory at each allocation of create, setup and sweep (s: the
 * settings, NULL the defaults): every failure ISO_ERR_NOMEM "out of memory",
 * never a crash (*ok_all), then a run that succeeds (*done, with
 * floquet set as want_floquet says). */
static void nomem_runs(const double *M, const double *C, const double *K, const double *Gh, const iso_resonance_def *d,
                       const iso_resonance_settings *s, const iso_case *c, int want_floquet, int *ok_all, int *done)
{
    *ok_all = 1;
    *done = 0;
    for (long n = 0; n < 20 && !*done; n++) {
        iso_alloc_fail_after(n);
        iso_resonance *r = iso_resonance_create();
        iso_status st = ISO_ERR_NOMEM;
        iso_resonance_result res;
        memset(&res, 0, sizeof res);
        if (r) {
            st = iso_resonance_setup_system(r, 2, M, C, K, Gh, d, s);
            if (st == ISO_OK) st = iso_resonance_sweep(r, c, &res);
            if (st == ISO_ERR_NOMEM && strcmp(iso_resonance_message(r), "out of memory")) *ok_all = 0;
        }
        iso_alloc_fail_after(-1);
        if (st != ISO_OK && st != ISO_ERR_NOMEM) *ok_all = 0;
        *done = st == ISO_OK && res.floquet == want_floquet;
        iso_resonance_result_free(&res);
        iso_resonance_destroy(r);
    }
}

/* Out of memory at each allocation of create, setup and sweep: NULL or
 * ISO_ERR_NOMEM "out of memory", never a crash; then a run that succeeds. */
static void test_nomem(void)
{
    iso_resonance_def d = rotor();
    double M[4], K[4], C[4], Gh[4];
    hub2(3000, 1e6, 1000, M, K, C, Gh);
    iso_case c;
    memset(&c, 0, sizeof c);
    c.blades = 4;
    c.rotor_omega = 25;
    int ok_all, done;
    nomem_runs(M, C, K, Gh, &d, NULL, &c, 0, &ok_all, &done);
    tu_check(ok_all && done, "out of memory at each allocation: ISO_ERR_NOMEM \"out of memory\" (all %d), then a "
             "run that succeeds (%d)", ok_all, done);
    /* Floquet (two blades): the same, a short sweep */
    d.blades = 2;
    c.blades = 2;
    iso_resonance_settings s;
    iso_resonance_settings_default(&s);
    s.points = 5;
    s.floquet_steps = 16;
    nomem_runs(M, C, K, Gh, &d, &s, &c, 1, &ok_all, &done);
    tu_check(ok_all && done, "Floquet: out of memory at each allocation: ISO_ERR_NOMEM \"out of memory\" (all %d), "
             "then a run that succeeds (%d)", ok_all, done);
}

/* The same for a whole model: structure M, K, C (n x n) from the built model
 * (free-free), hub rows written here from the hub's offset p from the upper
 * cg (x: [1 0 0 0 p_z -p_y], y: [0 1 0 -p_z 0 p_x]; not iso_G), and N
 * individual blades. The force of the blades on the hub, F, enters as
 * G_h^T F. */
#define NMAX 24
typedef struct {
    const iso_resonance_def *d;
    size_t n;
    const double *M, *K, *C;
    double gx[NMAX], gy[NMAX];
    double W;
} model_blades;

static void model_rhs(const model_blades *b, double t, const double *y, double *dy)
{
    int N = b->d->blades, n = (int)b->n, nt = n + N;
    double S = b->d->blade_mass * b->d->cg_from_hinge, I0 = b->d->inertia, W = b->W;
    double kz = b->d->lag_stiffness + b->d->hinge_offset * S * W * W;
    static double A[NMAX][NMAX + 1];
    memset(A, 0, sizeof A);
    const double *q = y, *v = y + nt;
    for (int i = 0; i < n; i++) {
        double f = 0;
        for (int j = 0; j < n; j++) {
            A[i][j] = b->M[i + n * j];
            f -= b->K[i + n * j] * q[j] + b->C[i + n * j] * v[j];
        }
        A[i][nt] = f;
    }
    for (int k = 0; k < N; k++) {
        double psi = W * t + 2 * PI * k / N, ux = cos(psi), uy = sin(psi), px = -uy, py = ux;
        double z = q[n + k], zd = v[n + k];
        /* F = -S sum [zeta'' u' - 2 W zeta' u - W^2 zeta u'] on the hub:
         * G_h^T F on the structure's rows */
        double Fx = S * (2 * W * zd * ux + W * W * z * px), Fy = S * (2 * W * zd * uy + W * W * z * py);
        for (int i = 0; i < n; i++) {
            A[i][n + k] = S * (b->gx[i] * px + b->gy[i] * py);
            A[i][nt] += b->gx[i] * Fx + b->gy[i] * Fy;
        }
        /* blade: I zeta'' + S u' . (G_h q'') = -C zeta' - kz zeta */
        A[n + k][n + k] = I0;
        for (int j = 0; j < n; j++) A[n + k][j] = S * (px * b->gx[j] + py * b->gy[j]);
        A[n + k][nt] = -b->d->lag_damping * zd - kz * z;
    }
    for (int c = 0; c < nt; c++) {
        int p = c;
        for (int i = c + 1; i < nt; i++)
            if (fabs(A[i][c]) > fabs(A[p][c])) p = i;
        for (int j = 0; j <= nt; j++) {
            double tmp = A[c][j];
            A[c][j] = A[p][j];
            A[p][j] = tmp;
        }
        for (int i = c + 1; i < nt; i++) {
            double f = A[i][c] / A[c][c];
            for (int j = c; j <= nt; j++) A[i][j] -= f * A[c][j];
        }
    }
    double acc[NMAX];
    for (int i = nt - 1; i >= 0; i--) {
        double sum = A[i][nt];
        for (int j = i + 1; j < nt; j++) sum -= A[i][j] * acc[j];
        acc[i] = sum / A[i][i];
    }
    for (int i = 0; i < nt; i++) dy[i] = v[i], dy[nt + i] = acc[i];
}

/* Growth rate of the hub's in-plane motion (from rest, one blade lagged),
 * between 60 % and 100 % of T: T = 40 / sigma lets the other modes die out
 * (20 / sigma left 1.2 % of them in the estimate). */
static double model_growth(const model_blades *b, double T, double dt)
{
    int nt = (int)b->n + b->d->blades, ns = 2 * nt;
    double y[2 * NMAX] = {0}, k1[2 * NMAX], k2[2 * NMAX], k3[2 * NMAX], k4[2 * NMAX], tmp[2 * NMAX];
    y[b->n] = 1e-3;
    long steps = (long)(T / dt);
    double a1 = 0, a2 = 0, t1 = 0.6 * T, win = 0.1 * T;
    for (long st = 0; st < steps; st++) {
        double t = st * dt;
        model_rhs(b, t, y, k1);
        for (int i = 0; i < ns; i++) tmp[i] = y[i] + 0.5 * dt * k1[i];
        model_rhs(b, t + 0.5 * dt, tmp, k2);
        for (int i = 0; i < ns; i++) tmp[i] = y[i] + 0.5 * dt * k2[i];
        model_rhs(b, t + 0.5 * dt, tmp, k3);
        for (int i = 0; i < ns; i++) tmp[i] = y[i] + dt * k3[i];
        model_rhs(b, t + dt, tmp, k4);
        for (int i = 0; i < ns; i++) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        double hx = 0, hy = 0;
        for (size_t i = 0; i < b->n; i++) hx += b->gx[i] * y[i], hy += b->gy[i] * y[i];
        double h = hypot(hx, hy), tn = t + dt;
        if (tn > t1 - win && tn <= t1) a1 = fmax(a1, h);
        if (tn > T - win) a2 = fmax(a2, h);
    }
    return log(a2 / a1) / (T - t1);
}

/* The example without its gear (free-free) at 1327 rpm, where the regressing
 * lag meets the isolators' undamped in-plane modes: the eigenvalue's growth
 * rate against the whole model with 3 individual blades, integrated. */
static void test_model_growth(void)
{
    char *text = tu_read_file(tu_path("examples/ground-resonance.yaml"));
    if (!text) {
        tu_check(0, "examples/ground-resonance.yaml read");
        return;
    }
    char *cut = strstr(text, "landing_gear:");
    if (cut) *cut = 0;
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_string(sp, text, strlen(text), "free.yaml", NULL);
    iso_model *m = iso_model_create();
    st = st == ISO_OK ? iso_model_build(m, iso_spec_model_def(sp)) : st;
    const iso_resonance_def *d = &iso_spec_resonance_section(sp)->def;
    iso_resonance *r = iso_resonance_create();
    st = st == ISO_OK ? iso_resonance_setup(r, m, d, NULL) : st;
    double W = 1327 * 2 * PI / 60;
    iso_resonance_point pt;
    st = st == ISO_OK ? iso_resonance_eigen(r, W, NULL, NULL, &pt) : st;
    tu_check(st == ISO_OK && pt.unstable && m->n + d->blades <= NMAX,
             "example free-free at 1327 rpm: unstable (max Re %.4g): %s", pt.max_re, iso_resonance_message(r));
    if (st == ISO_OK && pt.unstable && m->n + d->blades <= NMAX) {
        model_blades b;
        memset(&b, 0, sizeof b);
        b.d = d;
        b.n = m->n;
        b.M = m->M, b.K = m->K, b.C = m->C;
        b.W = W;
        const iso_model_def *md = iso_spec_model_def(sp);
        double p[3];
        for (int k = 0; k < 3; k++) p[k] = md->hub[k] - md->upper.cg[k];
        b.gx[0] = 1, b.gx[4] = p[2], b.gx[5] = -p[1];
        b.gy[1] = 1, b.gy[3] = -p[2], b.gy[5] = p[0];
        double T = 40 / pt.max_re, wmax = 2 * PI * 300; /* above the model's highest mode, 267 Hz */
        double g = model_growth(&b, T, 2 * PI / wmax / 40);
        tu_close(g, pt.max_re, 5e-3, 0, "example free-free at 1327 rpm: growth rate of the whole model with 3 "
                 "individual blades (RK4) against max Re lambda (1/s)");
        printf("INFO: example free-free, 1327 rpm: eigenvalue %.6g 1/s, model + 3 blades integrated %.6g 1/s\n",
               pt.max_re, g);
    }
    iso_resonance_destroy(r);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    free(text);
}

/* The review's checks (2026-12-24).
 *  a. A stiff in-plane rotor (nu = 2.5 at the speed, lag spring): uncoupled
 *     (G_h = 0) the regressing lag is exactly -C/2I + i (w_d - Omega), above
 *     Omega; it is the one reported, and the hub mode (lag share 0) is never
 *     reported as the lag (it was, through the largest-share fallback).
 *  b. The margin to a range whose near edge is the sweep's end is an upper
 *     bound, and flagged; with the edge found it is exact (the quartic's).
 *  c. A band around the operating speed between two stable sweep points:
 *     the operating speed is merged into the points, so the band is a listed
 *     range with the quartic's edges. */
static void quartic_edges(const iso_resonance_def *d, double Mh, double Kh, double Wc, double edges[2])
{
    for (int side = 0; side < 2; side++) {
        double in = Wc, out = side ? 1.5 * Wc : 0.3 * Wc;
        for (int it = 0; it < 200 && fabs(in - out) > 1e-12 * Wc; it++) {
            double mid = 0.5 * (in + out);
            if (quartic_max_re(d, Mh, Kh, 0, mid) > 1e-9 * mid)
                in = mid;
            else
                out = mid;
        }
        edges[side] = 0.5 * (in + out);
    }
}

static void test_review(void)
{
    /* a. stiff in-plane, uncoupled */
    iso_resonance_def d = rotor();
    double W = 30, nu = 2.5;
    d.lag_damping = 400;
    d.lag_stiffness = d.inertia * nu * nu * W * W - d.hinge_offset * d.blade_mass * d.cg_from_hinge * W * W;
    double Mh = 3000, wh = 2 * PI * 3, Kh = Mh * wh * wh, Ch = 2 * 0.3 * Mh * wh;
    double M[4], K[4], C[4], Gh[4] = {0, 0, 0, 0};
    hub2(Mh, Kh, Ch, M, K, C, Gh);
    memset(Gh, 0, sizeof Gh);
    iso_resonance *r = iso_resonance_create();
    iso_status st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    iso_resonance_point pt;
    st = st == ISO_OK ? iso_resonance_eigen(r, W, NULL, NULL, &pt) : st;
    double a = d.lag_damping / (2 * d.inertia), wd = sqrt(nu * nu * W * W - a * a);
    double want_f = wd - W, want_z = a / hypot(a, want_f);
    tu_check(st == ISO_OK, "stiff in-plane rotor: eigen: %s", iso_resonance_message(r));
    tu_close(pt.lag_freq, want_f, 1e-12, 0, "stiff in-plane rotor (nu = 2.5): regressing lag at w_d - Omega (rad/s)");
    tu_close(pt.lag_zeta, want_z, 1e-12, 0, "stiff in-plane rotor: its damping ratio (C/2I)/|lambda|");
    tu_close(pt.lag_share, 1, 0, 1e-12, "stiff in-plane rotor: its lag share");
    /* coupled weakly (the hub at 0.3 damping, zeta 0.3 must not appear) */
    Gh[0] = Gh[3] = 1;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    st = st == ISO_OK ? iso_resonance_eigen(r, W, NULL, NULL, &pt) : st;
    tu_check(st == ISO_OK && pt.lag_share >= 0.2 && fabs(pt.lag_freq - want_f) < 0.05 * want_f,
             "stiff in-plane rotor, coupled: the lag mode near %g rad/s with share >= 0.2 (got %g rad/s, share %g, "
             "zeta %g)", want_f, pt.lag_freq, pt.lag_share, pt.lag_zeta);
    /* a hub alone in the window with no lag mode there: none reported */
    d = rotor();
    d.lag_stiffness = d.inertia * 9 * W * W; /* nu > 3: the lag at (nu - 1) W and (nu + 1) W */
    memset(Gh, 0, sizeof Gh);
    iso_resonance_settings set;
    iso_resonance_settings_default(&set);
    set.lag_share = 0.2;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &set);
    st = st == ISO_OK ? iso_resonance_eigen(r, W, NULL, NULL, &pt) : st;
    double wz = sqrt((d.lag_stiffness + d.hinge_offset * d.blade_mass * d.cg_from_hinge * W * W) / d.inertia);
    tu_close(pt.lag_freq, wz - W, 1e-12, 0, "nu > 3, uncoupled: the regressing lag at w_zeta - Omega (rad/s)");
    tu_check(st == ISO_OK && pt.lag_share > 0.999,
             "nu > 3: the hub mode (share 0, zeta 0.3) is not the lag (got share %g, zeta %g)", pt.lag_share,
             pt.lag_zeta);

    /* b, c: the isotropic undamped band of test_isotropic */
    d = rotor();
    Mh = 3000, wh = 2 * PI * 3, Kh = Mh * wh * wh;
    hub2(Mh, Kh, 0, M, K, C, Gh);
    nu = sqrt(d.hinge_offset * d.blade_mass * d.cg_from_hinge / d.inertia);
    double Wc = wh / (1 - nu), edges[2];
    quartic_edges(&d, Mh, Kh, Wc, edges);
    iso_case c;
    memset(&c, 0, sizeof c);
    c.blades = d.blades;
    c.rotor_omega = 0.5 * edges[0]; /* operating below the band */
    iso_resonance_result res;
    /* the sweep starts inside the band: its start is an open edge */
    set.from = 0.5 * (edges[0] + edges[1]) / c.rotor_omega;
    set.to = 1.05 * edges[1] / c.rotor_omega;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &set);
    st = st == ISO_OK ? iso_resonance_sweep(r, &c, &res) : st;
    tu_check(st == ISO_OK && res.n_ranges == 1 && res.range_lo_open[0] && !res.unstable_in_operating,
             "sweep from inside the band: one range open at the sweep's start (%zu, %d)", res.n_ranges,
             res.n_ranges ? res.range_lo_open[0] : -1);
    tu_check(res.margin_upper_bound == 1, "margin to a range open toward the operating speed: flagged as an upper "
             "bound (flag %d, margin %g rad/s, true %g)", res.margin_upper_bound, res.margin_omega,
             edges[0] - c.rotor_omega);
    tu_close(res.margin_omega, set.from * c.rotor_omega - c.rotor_omega, 1e-12, 0,
             "margin (upper bound) = the sweep's start - the operating speed (rad/s)");
    iso_resonance_result_free(&res);
    set.from = 0.3;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &set);
    st = st == ISO_OK ? iso_resonance_sweep(r, &c, &res) : st;
    tu_check(st == ISO_OK && res.n_ranges == 1 && res.margin_upper_bound == 0,
             "sweep through the band's lower edge: the margin is exact (ranges %zu, flag %d)", res.n_ranges,
             res.margin_upper_bound);
    tu_close(res.margin_omega, edges[0] - c.rotor_omega, 2e-7, 0, "margin against the quartic's lower edge (rad/s)");
    iso_resonance_result_free(&res);
    /* c: the operating speed inside the band, both sweep points stable */
    c.rotor_omega = Wc;
    set.from = 0.5 * edges[0] / Wc;
    set.to = 1.5 * edges[1] / Wc;
    set.points = 2;
    st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, &set);
    st = st == ISO_OK ? iso_resonance_sweep(r, &c, &res) : st;
    tu_check(st == ISO_OK && res.unstable_in_operating && res.n_ranges == 1 && res.margin_range == 0,
             "band between two stable sweep points around the operating speed: listed (unstable %d, ranges %zu, "
             "nearest %ld)", res.unstable_in_operating, res.n_ranges, res.margin_range);
    if (res.n_ranges == 1) {
        tu_close(res.range_lo[0], edges[0], 2e-7, 0, "merged band: lower edge against the quartic's (rad/s)");
        tu_close(res.range_hi[0], edges[1], 2e-7, 0, "merged band: upper edge against the quartic's (rad/s)");
    }
    tu_check(res.n_points == 3, "2 sweep points and the operating speed: 3 points (got %zu)", res.n_points);
    iso_resonance_result_free(&res);
    iso_resonance_destroy(r);
}

/* The same aircraft in imperial (examples/ground-resonance.yaml) and in SI
 * (tests/data/resonance/ground-resonance-si.yaml, every value converted):
 * the eigenvalues agree to 1e-12 of the largest at five speeds, and the
 * sweep's figures too. Then the blades heavier than the upper body: refused
 * by the library (dpotrf would have taken it). */
static int load_model(const char *rel, iso_spec **sp, iso_model **m)
{
    char *text = tu_read_file(tu_path(rel));
    *sp = iso_spec_create();
    *m = iso_model_create();
    iso_status st = text ? iso_spec_load_string(*sp, text, strlen(text), rel, NULL) : ISO_ERR_IO;
    st = st == ISO_OK ? iso_model_build(*m, iso_spec_model_def(*sp)) : st;
    tu_check(st == ISO_OK, "%s loads and builds: %s", rel, iso_spec_message(*sp));
    free(text);
    return st == ISO_OK;
}

static void test_units_and_mass(void)
{
    iso_spec *sp[2];
    iso_model *m[2];
    int ok = load_model("examples/ground-resonance.yaml", &sp[0], &m[0]);
    ok &= load_model("tests/data/resonance/ground-resonance-si.yaml", &sp[1], &m[1]);
    iso_resonance *r[2] = {iso_resonance_create(), iso_resonance_create()};
    iso_resonance_result res[2];
    memset(res, 0, sizeof res);
    for (int k = 0; ok && k < 2; k++) {
        iso_resonance_settings set;
        iso_resonance_settings_default(&set);
        set.to = 2.5;
        set.points = 61;
        iso_status st = iso_resonance_setup(r[k], m[k], &iso_spec_resonance_section(sp[k])->def, &set);
        st = st == ISO_OK ? iso_resonance_sweep(r[k], iso_spec_case(sp[k]), &res[k]) : st;
        tu_check(st == ISO_OK, "units %d: sweep: %s", k, iso_resonance_message(r[k]));
        ok &= st == ISO_OK;
    }
    if (ok) {
        size_t N2 = 2 * iso_resonance_size(r[0]);
        double re[2][64], im[2][64], worst = 0;
        const double fr[] = {0.3, 0.9, 1.0, 1.8, 2.4};
        for (size_t q = 0; q < 5 && N2 <= 64; q++) {
            double W = fr[q] * iso_spec_case(sp[0])->rotor_omega, big = 0;
            for (int k = 0; k < 2; k++) iso_resonance_eigen(r[k], W, re[k], im[k], NULL);
            for (size_t j = 0; j < N2; j++) big = fmax(big, hypot(re[0][j], im[0][j]));
            /* the same eigenvalues (nearest of the other set) */
            for (size_t j = 0; j < N2; j++) {
                double e = INFINITY;
                for (size_t i = 0; i < N2; i++) e = fmin(e, hypot(re[0][j] - re[1][i], im[0][j] - im[1][i]));
                worst = fmax(worst, e / big);
            }
        }
        tu_check(worst <= 1e-12, "imperial and SI: eigenvalues agree to %.3g of max|lambda| (expected <= 1e-12)",
                 worst);
        printf("INFO: imperial and SI eigenvalues agree to %.3g of max|lambda|\n", worst);
        tu_check(res[0].n_ranges == 1 && res[1].n_ranges == 1, "imperial and SI: one range each (%zu, %zu)",
                 res[0].n_ranges, res[1].n_ranges);
        tu_close(res[1].range_lo[0], res[0].range_lo[0], 1e-12, 0, "SI against imperial: the range's lower edge");
        tu_close(res[1].operating_lag_zeta, res[0].operating_lag_zeta, 1e-12, 0,
                 "SI against imperial: least regressing-lag damping ratio");
        tu_close(res[1].range_peak[0], res[0].range_peak[0], 1e-12, 0, "SI against imperial: peak growth (1/s)");
        /* blades heavier than the upper body */
        iso_resonance_def d = iso_spec_resonance_section(sp[1])->def;
        d.blade_mass = 1.01 * iso_spec_model_def(sp[1])->upper.mass / d.blades;
        d.inertia = 10 * d.blade_mass * d.cg_from_hinge * d.cg_from_hinge;
        iso_status st = iso_resonance_setup(r[1], m[1], &d, NULL);
        tu_check(st == ISO_ERR_INVALID && strstr(iso_resonance_message(r[1]), "upper body"),
                 "blades 1 %% heavier than the upper body: refused (status %d: %s)", (int)st,
                 iso_resonance_message(r[1]));
        d.blade_mass = 0.99 * iso_spec_model_def(sp[1])->upper.mass / d.blades;
        st = iso_resonance_setup(r[1], m[1], &d, NULL);
        tu_check(st == ISO_OK, "blades 1 %% lighter than the upper body: set up (%s)", iso_resonance_message(r[1]));
    }
    for (int k = 0; k < 2; k++) {
        iso_resonance_result_free(&res[k]);
        iso_resonance_destroy(r[k]);
        iso_model_destroy(m[k]);
        iso_spec_destroy(sp[k]);
    }
}

/* More than 16 unstable ranges: 20 isotropic hub oscillators at 2..21 Hz
 * (hub = their sum), lightly coupled, undamped: 20 narrow bands. The
 * operating speed above them all: the margin is to the 20th band (not
 * listed), not to the 16th. */
static void test_truncated(void)
{
    enum { K = 20 };
    size_t n = 2 * K;
    double *M = calloc(n * n, sizeof *M), *Kx = calloc(n * n, sizeof *Kx), *Gh = calloc(2 * n, sizeof *Gh);
    if (!M || !Kx || !Gh) {
        tu_check(0, "truncated: out of memory");
        free(M), free(Kx), free(Gh);
        return;
    }
    iso_resonance_def d = rotor();
    d.blade_mass = 1;
    d.inertia = 1200;
    double nu = sqrt(d.hinge_offset * d.blade_mass * d.cg_from_hinge / d.inertia);
    for (size_t k = 0; k < K; k++) {
        double w = 2 * PI * (2 + (double)k), mh = 5000;
        for (int a = 0; a < 2; a++) {
            size_t i = 2 * k + (size_t)a;
            M[i + n * i] = mh;
            Kx[i + n * i] = mh * w * w;
            Gh[(size_t)a * n + i] = 1;
        }
    }
    iso_resonance_settings set;
    iso_resonance_settings_default(&set);
    double Wlast = 2 * PI * 21 / (1 - nu); /* the 20th coincidence */
    iso_case c;
    memset(&c, 0, sizeof c);
    c.blades = d.blades;
    c.rotor_omega = 1.3 * Wlast;
    set.from = 0.9 * 2 * PI * 2 / (1 - nu) / c.rotor_omega;
    set.to = 1.1 * Wlast / c.rotor_omega;
    set.points = 1201;
    iso_resonance *r = iso_resonance_create();
    iso_resonance_result res;
    memset(&res, 0, sizeof res);
    iso_status st = iso_resonance_setup_system(r, n, M, NULL, Kx, Gh, &d, &set);
    st = st == ISO_OK ? iso_resonance_sweep(r, &c, &res) : st;
    /* the 20th band's upper edge, by bisection here on the eigenvalues */
    double in = Wlast, out = 1.1 * Wlast;
    for (int it = 0; it < 200 && out - in > 1e-10 * Wlast; it++) {
        double mid = 0.5 * (in + out);
        iso_resonance_point p;
        iso_resonance_eigen(r, mid, NULL, NULL, &p);
        if (p.unstable)
            in = mid;
        else
            out = mid;
    }
    double want = c.rotor_omega - 0.5 * (in + out);
    tu_check(st == ISO_OK && res.ranges_truncated && res.n_ranges == ISO_RESONANCE_MAX_RANGES,
             "20 bands: %d ranges listed, truncated (%zu, %d): %s", ISO_RESONANCE_MAX_RANGES, res.n_ranges,
             res.ranges_truncated, iso_resonance_message(r));
    tu_close(res.margin_omega, want, 1e-6, 0, "20 bands: the margin to the 20th (unlisted) band's upper edge (rad/s)");
    tu_check(res.margin_range == -1 && !res.unstable_in_operating,
             "20 bands: the nearest range is not listed (-1, got %ld), stable operating", res.margin_range);
    iso_resonance_result_free(&res);
    iso_resonance_destroy(r);
    free(M), free(Kx), free(Gh);
}

/* ---- Floquet (individual blades, monodromy) --------------------------------- */

/* A spec's model and rotor: 0 on success. */
static int load_spec(const char *rel, iso_spec **sp, iso_model **m)
{
    *sp = NULL, *m = NULL;
    char *text = tu_read_file(tu_path(rel));
    if (!text) {
        tu_check(0, "%s read", rel);
        return -1;
    }
    *sp = iso_spec_create();
    iso_status st = iso_spec_load_string(*sp, text, strlen(text), rel, NULL);
    free(text);
    tu_check(st == ISO_OK, "%s loads: %s", rel, iso_spec_message(*sp));
    if (st != ISO_OK || !iso_spec_resonance_section(*sp)->present) return -1;
    *m = iso_model_create();
    st = iso_model_build(*m, iso_spec_model_def(*sp));
    tu_check(st == ISO_OK, "%s builds", rel);
    return st == ISO_OK ? 0 : -1;
}

/* The reactionless (collective, differential) lag modes of N >= 3 blades,
 * which Floquet's individual blades hold and the cyclic coordinates do not:
 * I s^2 + C_zeta s + K_zeta + e S W^2 = 0; the larger Re s. */
static double reactionless_re(const iso_resonance_def *d, double W)
{
    double Kb = d->lag_stiffness + d->hinge_offset * d->blade_mass * d->cg_from_hinge * W * W;
    double disc = d->lag_damping * d->lag_damping - 4 * d->inertia * Kb;
    return disc < 0 ? -d->lag_damping / (2 * d->inertia) : (-d->lag_damping + sqrt(disc)) / (2 * d->inertia);
}

/* 1 and 2: for N >= 3, Floquet's max Re lambda is the Coleman eigenvalues'
 * (or the reactionless lag modes', when larger) at 0.5, 1 and 1.4 x the
 * operating speed and at each unstable range's peak in 0.3 to 4 x; the
 * unstable flags agree; doubling the steps changes max Re lambda by a
 * sixteenth as much each time (4th order). */
static void test_floquet_coleman(void)
{
    static const char *const specs[] = {
        "examples/ground-resonance.yaml",         "tests/data/resonance/four_blades.yaml",
        "tests/data/resonance/seven_blades.yaml", "tests/data/resonance/free_free.yaml",
        "tests/data/resonance/no_lag_damper.yaml", "tests/data/resonance/stiff_inplane.yaml",
        "tests/data/resonance/dual_bars_gear.yaml", "tests/data/resonance/hub_far_asym_gear.yaml",
        "tests/data/resonance/ground-resonance-si.yaml",
    };
    double worst = 0;
    size_t compared = 0;
    for (size_t f = 0; f < sizeof specs / sizeof specs[0]; f++) {
        iso_spec *sp;
        iso_model *m;
        if (load_spec(specs[f], &sp, &m)) {
            iso_model_destroy(m);
            iso_spec_destroy(sp);
            continue;
        }
        const iso_resonance_def *d = &iso_spec_resonance_section(sp)->def;
        const iso_case *c = iso_spec_case(sp);
        double W0 = c->rotor_omega;
        iso_resonance_settings sc, sf;
        iso_resonance_settings_default(&sc);
        sc.from = 0.3, sc.to = 4, sc.points = 75;
        sf = sc;
        sf.method = ISO_RESONANCE_FLOQUET;
        sf.floquet_steps = 1024;
        iso_resonance *rc = iso_resonance_create(), *rf = iso_resonance_create();
        iso_resonance_result res;
        memset(&res, 0, sizeof res);
        iso_status st = iso_resonance_setup(rc, m, d, &sc);
        st = st == ISO_OK ? iso_resonance_sweep(rc, c, &res) : st;
        iso_status sf_st = iso_resonance_setup(rf, m, d, &sf);
        tu_check(st == ISO_OK && sf_st == ISO_OK && iso_resonance_is_floquet(rf) &&
                     iso_resonance_size(rf) == iso_resonance_size(rc) + (size_t)d->blades - 2,
                 "%s: Coleman and Floquet set up (%s; %s)", specs[f], iso_resonance_message(rc),
                 iso_resonance_message(rf));
        double speeds[3 + ISO_RESONANCE_MAX_RANGES];
        size_t ns = 0;
        speeds[ns++] = 0.5 * W0, speeds[ns++] = W0, speeds[ns++] = 1.4 * W0;
        for (size_t k = 0; st == ISO_OK && k < res.n_ranges && k < 4; k++) speeds[ns++] = res.range_peak_omega[k];
        for (size_t k = 0; st == ISO_OK && sf_st == ISO_OK && k < ns; k++) {
            iso_resonance_point pc, pf;
            iso_status a = iso_resonance_eigen(rc, speeds[k], NULL, NULL, &pc);
            iso_status b = iso_resonance_eigen(rf, speeds[k], NULL, NULL, &pf);
            double want = fmax(pc.max_re, reactionless_re(d, speeds[k]));
            int neutral = d->lag_damping == 0 || d->n_gear == 0; /* rigid or undamped lag: Re 0 */
            if (neutral) want = fmax(want, 0);
            double err = fabs(pf.max_re - want), tol = 2e-6 * fabs(want) + 2e-7;
            int unst_want = pc.unstable || want > 0;
            tu_check(a == ISO_OK && b == ISO_OK && err <= tol && (neutral || pf.unstable == unst_want),
                     "%s at %.6g rad/s: Floquet max Re %.12g, Coleman %.12g (reactionless %.6g): |diff| %.3g > %.3g "
                     "or unstable %d, expected %d",
                     specs[f], speeds[k], pf.max_re, pc.max_re, reactionless_re(d, speeds[k]), err, tol, pf.unstable,
                     unst_want);
            if (fabs(want) > 1e-6) worst = fmax(worst, err / fabs(want));
            compared++;
        }
        /* 2. convergence at the first range's peak (else the operating speed) */
        if (f == 0 || f == 1) {
            double W = res.n_ranges ? res.range_peak_omega[0] : W0, v[4], want;
            iso_resonance_point pc;
            iso_resonance_eigen(rc, W, NULL, NULL, &pc);
            want = pc.max_re;
            for (int q = 0; q < 4; q++) {
                sf.floquet_steps = (size_t)32 << q;
                iso_resonance_point pf;
                st = iso_resonance_setup(rf, m, d, &sf);
                st = st == ISO_OK ? iso_resonance_eigen(rf, W, NULL, NULL, &pf) : st;
                v[q] = st == ISO_OK ? pf.max_re : NAN;
            }
            double e[4];
            for (int q = 0; q < 4; q++) e[q] = fabs(v[q] - want);
            printf("INFO: %s at %.6g rad/s: Floquet max Re with 32, 64, 128, 256 steps: %.12g %.12g %.12g %.12g "
                   "(Coleman %.12g; errors %.3g %.3g %.3g %.3g)\n",
                   specs[f], W, v[0], v[1], v[2], v[3], want, e[0], e[1], e[2], e[3]);
            for (int q = 1; q < 4; q++)
                tu_check(e[q] < e[q - 1] / 8 || e[q] < 1e-9 * fabs(want),
                         "%s: doubling the steps to %d divides the error by more than 8 (4th order): %.3g -> %.3g",
                         specs[f], 32 << q, e[q - 1], e[q]);
            tu_check(fabs(v[3] - v[2]) < 1e-6 * fabs(want), "%s: 128 -> 256 steps changes max Re by %.3g (< 1e-6 of %.6g)",
                     specs[f], fabs(v[3] - v[2]), want);
        }
        iso_resonance_result_free(&res);
        iso_resonance_destroy(rc);
        iso_resonance_destroy(rf);
        iso_model_destroy(m);
        iso_spec_destroy(sp);
    }
    printf("INFO: Floquet (1024 steps) against Coleman, N >= 3: %zu speeds, worst relative max Re difference %.3g\n",
           compared, worst);
}

/* 3. Two blades against tools/indep_resonance.py's Floquet exponents
 * (scipy DOP853, rtol 1e-12, written independently of src/resonance.c):
 *
 *   import sys; sys.path.insert(0, 'tools'); import indep_resonance as ir, math, numpy as np
 *   r = ir.Rotor('examples/ground-resonance-two-blades.yaml')
 *   np.max(r.floquet(rpm * 2 * math.pi / 60, rtol=1e-12))    # rtol=1e-13 agrees to 1e-14
 *
 * isotune at its default 256 steps per revolution to 3e-7 relative (2.1e-7
 * at 681.45 rpm, 1.8e-8 at 1115.1), 1024 steps to 2e-9; the stable 413 rpm
 * figure has a floor near 1e-7 (1e-9 1/s) at any step count. The example:
 * stable over its default sweep, exit 0. */
static void test_floquet_two_blades(void)
{
    static const struct {
        double rpm, max_re;
    } want[] = {
        {413, -0.010766813728478}, /* the operating speed: stable */
        {681.45, 2.4246599906590642}, /* the first band's peak */
        {1115.1, 4.721643916904549},  /* the second band's peak */
    };
    iso_spec *sp;
    iso_model *m;
    if (load_spec("examples/ground-resonance-two-blades.yaml", &sp, &m)) {
        iso_model_destroy(m);
        iso_spec_destroy(sp);
        return;
    }
    const iso_resonance_def *d = &iso_spec_resonance_section(sp)->def;
    tu_check(d->blades == 2 && d->n_gear == 4, "two-bladed example: 2 blades, 4 gear points");
    iso_resonance *r = iso_resonance_create();
    iso_resonance_settings s;
    iso_resonance_settings_default(&s);
    for (int pass = 0; pass < 2; pass++) {
        s.floquet_steps = pass ? 1024 : 256;
        iso_status st = iso_resonance_setup(r, m, d, &s);
        tu_check(st == ISO_OK && iso_resonance_is_floquet(r) && iso_resonance_size(r) == 14,
                 "two-bladed example: Floquet set up, 12 + 2 DOF: %s", iso_resonance_message(r));
        for (size_t k = 0; st == ISO_OK && k < sizeof want / sizeof want[0]; k++) {
            iso_resonance_point p;
            double lr[28], li[28];
            st = iso_resonance_eigen(r, want[k].rpm * ISO_RPM, lr, li, &p);
            double tol = pass ? (k ? 2e-9 : 2e-7) : (k ? 3e-7 : 2e-7); /* 413 rpm: a floor near 1e-7 */
            tu_close(p.max_re, want[k].max_re, tol, 0, "two blades, %d steps, %.6g rpm: max Re lambda against "
                     "indep_resonance.py", (int)s.floquet_steps, want[k].rpm);
            tu_check(p.unstable == (want[k].max_re > 0) && isnan(p.lag_zeta), "two blades at %.6g rpm: unstable %d",
                     want[k].rpm, p.unstable);
            /* principal exponents: |Im| <= Omega/2 */
            double worst = 0;
            for (int j = 0; j < 28; j++) worst = fmax(worst, fabs(li[j]) / (0.5 * want[k].rpm * ISO_RPM));
            tu_check(worst <= 1 + 1e-12, "two blades at %.6g rpm: |Im lambda| <= Omega/2 (%.15g)", want[k].rpm, worst);
        }
    }
    iso_resonance_result res;
    memset(&res, 0, sizeof res);
    iso_resonance_settings_default(&s);
    s.points = 25;
    iso_status st = iso_resonance_setup(r, m, d, &s);
    st = st == ISO_OK ? iso_resonance_sweep(r, iso_spec_case(sp), &res) : st;
    tu_check(st == ISO_OK && res.floquet && res.n_ranges == 0 && !res.unstable_in_operating &&
                 isnan(res.operating_lag_zeta) && isinf(res.margin_omega),
             "two-bladed example: stable over 0.3 to 1.5 x, no lag damping ratio (%zu ranges): %s", res.n_ranges,
             iso_resonance_message(r));
    tu_close(res.operating_max_re, -0.01076681373, 2e-7, 0, "two-bladed example: max Re in the operating range");
    printf("INFO: two-bladed example: stable, least decay rate %.6g 1/s at %.6g rpm\n", -res.operating_max_re,
           res.operating_max_re_omega / ISO_RPM);
    iso_resonance_result_free(&res);
    /* its bands: 0.3 to 4 x */
    s.to = 4, s.points = 75;
    st = iso_resonance_setup(r, m, d, &s);
    st = st == ISO_OK ? iso_resonance_sweep(r, iso_spec_case(sp), &res) : st;
    tu_check(st == ISO_OK && res.n_ranges == 2, "two-bladed example, 0.3 to 4 x: two unstable ranges (%zu)", res.n_ranges);
    if (res.n_ranges == 2) {
        printf("INFO: two-bladed example: unstable %.6f to %.6f and %.6f to %.6f rpm\n", res.range_lo[0] / ISO_RPM,
               res.range_hi[0] / ISO_RPM, res.range_lo[1] / ISO_RPM, res.range_hi[1] / ISO_RPM);
        tu_close(res.range_lo[0] / ISO_RPM, 632.922, 1e-5, 0, "two-bladed example: first band's lower edge (rpm)");
        tu_close(res.margin_omega / ISO_RPM, 632.922 - 413, 1e-4, 0, "two-bladed example: margin (rpm)");
    }
    iso_resonance_result_free(&res);
    iso_resonance_destroy(r);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* Principal value of w in (-W/2, W/2]. */
static double principal(double w, double W)
{
    double v = fmod(w, W);
    if (v > 0.5 * W) v -= W;
    if (v <= -0.5 * W) v += W;
    return v;
}

/* 4. The uncoupled two-bladed limit: G_h = 0 (a rigid hub for the blades).
 * The exponents are exact: the hub's -c/2m +- i w_d (x and y) and each
 * blade's -C_zeta/2I +- i w_zeta, w_zeta = sqrt(K_b/I - (C_zeta/2I)^2),
 * K_b = K_zeta + e S Omega^2 (rotating frame), their imaginary parts taken
 * modulo Omega into (-Omega/2, Omega/2]. */
static void test_floquet_uncoupled(void)
{
    double M[4], K[4], C[4], Gh[4] = {0, 0, 0, 0};
    double Mh = 3000, Kh = 2e6, Ch = 4000;
    hub2(Mh, Kh, Ch, M, K, C, Gh);
    Gh[0] = Gh[3] = 0;
    iso_resonance_def d = rotor();
    d.blades = 2;
    d.lag_stiffness = 2e4;
    d.lag_damping = 900;
    iso_resonance *r = iso_resonance_create();
    iso_status st = iso_resonance_setup_system(r, 2, M, C, K, Gh, &d, NULL);
    tu_check(st == ISO_OK, "uncoupled two blades: setup: %s", iso_resonance_message(r));
    double worst = 0;
    for (double W = 10; st == ISO_OK && W < 60; W += 12.5) {
        double S = d.blade_mass * d.cg_from_hinge, Kb = d.lag_stiffness + d.hinge_offset * S * W * W;
        double sh = -Ch / (2 * Mh), wh = sqrt(Kh / Mh - sh * sh);
        double sz = -d.lag_damping / (2 * d.inertia), wz = sqrt(Kb / d.inertia - sz * sz);
        double complex w[8];
        for (int k = 0; k < 2; k++) {
            w[2 * k] = sh + I * principal(wh, W);
            w[2 * k + 1] = sh - I * principal(wh, W);
            w[4 + 2 * k] = sz + I * principal(wz, W);
            w[4 + 2 * k + 1] = sz - I * principal(wz, W);
        }
        double re[8], im[8];
        iso_resonance_point p;
        st = iso_resonance_eigen(r, W, re, im, &p);
        /* a principal value at +-Omega/2 is ambiguous in sign: compare |Im| */
        for (int j = 0; j < 8; j++) im[j] = fabs(im[j]);
        double complex wa[8];
        for (int j = 0; j < 8; j++) wa[j] = creal(w[j]) + I * fabs(cimag(w[j]));
        double e = match(re, im, wa, 8, W);
        worst = fmax(worst, e);
        tu_check(st == ISO_OK && e < 1e-9, "uncoupled two blades at %g rad/s: exponents against the exact values to "
                 "%.3g of Omega (> 1e-9)", W, e);
        tu_close(p.max_re, fmax(sh, sz), 1e-9, 0, "uncoupled two blades at %g rad/s: max Re", W);
    }
    printf("INFO: uncoupled two blades: exponents = exact values to %.3g of Omega\n", worst);
    iso_resonance_destroy(r);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_uncoupled();
    test_model_uncoupled();
    test_isotropic();
    test_damping();
    test_refusals();
    test_gear();
    test_example();
    test_nomem();
    test_model_growth();
    test_review();
    test_units_and_mass();
    test_truncated();
    test_floquet_coleman();
    test_floquet_two_blades();
    test_floquet_uncoupled();
    return tu_done();
}
