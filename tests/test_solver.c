/* iso_solver: two methods that must agree (direct LU vs modal sum, 1e-9),
 * analytic identities (six zero rigid-body modes, reciprocity of the
 * receptance, the IRIS transmissibility closed form to 1e-12, a vanishing
 * fuselage response at exact tuning to 1e-10) and limits (rigid connection:
 * E -> 1). */
#include "isotune.h"
#include "testutil.h"
#include "internal.h" /* iso_body_combine */

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static double g_worst_q, g_worst_e; /* over all problems, printed at the end */

static double norm_c(const double *q, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < 2 * n; i++) s += q[i] * q[i];
    return sqrt(s);
}

static int load_model(const char *rel, iso_spec **sp, iso_model **m)
{
    *sp = iso_spec_create();
    *m = iso_model_create();
    return tu_check(iso_spec_load_file(*sp, tu_path(rel), NULL) == ISO_OK, "%s: %s", rel,
                    iso_spec_message(*sp)) &&
           tu_check(iso_model_build(*m, iso_spec_model_def(*sp)) == ISO_OK, "%s: %s", rel,
                    iso_model_message(*m));
}

/* The blocked modal sweep (iso_solver_sweep: MODAL_BLOCK points at a
 * time, the rigid modes summed into one pole) against the point-by-point
 * effectivity: the same doubles, bitwise, for a count that is not a
 * multiple of the block; then a bad frequency inside a block stops the
 * sweep there with the rows before it written. */
static void sweep_blocks(iso_solver *s, const char *what)
{
    enum { NP = 37 };
    double w[NP], E[NP * ISO_NDIR], Ep[ISO_NDIR];
    for (int k = 0; k < NP; k++) w[k] = 2 * PI * (0.7 + 3.1 * k);
    size_t done = 0;
    if (!tu_check(iso_solver_sweep(s, ISO_METHOD_MODAL, NP, w, E, &done) == ISO_OK && done == NP,
                  "%s: modal sweep of %d points (%zu done)", what, NP, done))
        return;
    int same = 1, kbad = -1;
    for (int k = 0; k < NP && same; k++) {
        iso_solver_effectivity(s, ISO_METHOD_MODAL, w[k], Ep, NULL);
        for (int d = 0; d < ISO_NDIR; d++)
            if (memcmp(&Ep[d], &E[k * ISO_NDIR + d], sizeof(double)) != 0) same = 0, kbad = k;
    }
    tu_check(same, "%s: blocked sweep = point-by-point effectivity, bitwise (first difference at "
                   "point %d)", what, kbad);
    if (s->pole_damped == 0)
        tu_check(s->n_pole == iso_solver_n_modes(s) - 5, "%s: six rigid modes give one pole: %zu "
                 "poles for %zu modes", what, s->n_pole, iso_solver_n_modes(s));
    double Ebad[NP * ISO_NDIR];
    w[11] = -1.0;
    iso_status st = iso_solver_sweep(s, ISO_METHOD_MODAL, NP, w, Ebad, &done);
    tu_check(st == ISO_ERR_INVALID && done == 11 && memcmp(Ebad, E, 11 * ISO_NDIR * sizeof *E) == 0,
             "%s: omega < 0 at point 11: status %d, %zu done, rows 0-10 written", what, (int)st, done);
}

/* Direct vs modal on one problem: full responses to the three unit hub
 * forces and the effectivities, 200 log-spaced points 0.5-300 Hz. */
static void direct_vs_modal(const char *rel)
{
    iso_spec *sp;
    iso_model *m;
    if (!load_model(rel, &sp, &m)) goto out;
    iso_status st;
    char msg[256];
    iso_solver *s = iso_solver_create(m, NULL, NULL, &st, msg, sizeof msg);
    if (!tu_check(s != NULL, "%s: solver: %s", rel, msg)) goto out;
    size_t n = iso_model_ndof(m);
    tu_check(iso_solver_n_rigid(s) == 6, "%s: six zero-frequency rigid-body modes (%zu)", rel,
             iso_solver_n_rigid(s));
    double lmax = iso_solver_eigenvalue(s, n - 1);
    for (size_t r = 0; r < 6; r++)
        tu_check(fabs(iso_solver_eigenvalue(s, r)) <= 1e-10 * lmax, "%s: rigid eigenvalue %zu",
                 rel, r);
    tu_check(iso_solver_has_modal(s), "%s: undamped model has the modal method", rel);
    sweep_blocks(s, rel);
    {
        size_t cnt = 99;
        int dirs[ISO_NDIR];
        tu_check(iso_model_mechanisms(m, NULL, &cnt, dirs, NULL, 0) == ISO_OK && cnt == 0,
                 "%s: no mechanism (%zu)", rel, cnt);
    }
    double *f = calloc(2 * n, sizeof *f), *qd = malloc(2 * n * sizeof *qd),
           *qm = malloc(2 * n * sizeof *qm);
    double worst_q = 0, worst_e = 0;
    for (int k = 0; k < 200; k++) {
        double w = 2 * PI * 0.5 * pow(600.0, (k + 0.37) / 200.0);
        for (int ax = 0; ax < 3; ax++) {
            const double *h = iso_model_hub_load(m, ax);
            for (size_t i = 0; i < n; i++) f[2 * i] = h[i];
            if (iso_solver_response(s, ISO_METHOD_DIRECT, w, f, qd) != ISO_OK ||
                iso_solver_response(s, ISO_METHOD_MODAL, w, f, qm) != ISO_OK)
                continue;
            for (size_t i = 0; i < 2 * n; i++) qm[i] -= qd[i];
            worst_q = fmax(worst_q, norm_c(qm, n) / norm_c(qd, n));
        }
        double Ed[6], Em[6];
        iso_solver_effectivity(s, ISO_METHOD_DIRECT, w, Ed, NULL);
        iso_solver_effectivity(s, ISO_METHOD_MODAL, w, Em, NULL);
        for (int d = 0; d < 6; d++)
            if (Ed[d] > 0 && Ed[d] < 1e6) worst_e = fmax(worst_e, fabs(Em[d] - Ed[d]) / Ed[d]);
    }
    g_worst_q = fmax(g_worst_q, worst_q);
    g_worst_e = fmax(g_worst_e, worst_e);
    tu_check(worst_q <= 1e-9, "%s: direct vs modal response, worst relative %.3g", rel, worst_q);
    tu_check(worst_e <= 1e-9, "%s: direct vs modal effectivity, worst relative %.3g", rel, worst_e);
    /* Harmonics too (the reported values). */
    const iso_case *c = iso_spec_case(sp);
    for (size_t h = 0; h < c->n_harmonics; h++) {
        double Ed[6], Em[6];
        iso_solver_effectivity(s, ISO_METHOD_DIRECT, c->harmonics[h].omega, Ed, NULL);
        iso_solver_effectivity(s, ISO_METHOD_MODAL, c->harmonics[h].omega, Em, NULL);
        for (int d = 0; d < 6; d++)
            if (Ed[d] > 0 && isfinite(Ed[d]))
                tu_close(Em[d], Ed[d], 1e-9 * fmax(1.0, Ed[d] / 1e3), 0,
                         "%s: modal vs direct E_%s(%s)", rel, iso_direction_name(d),
                         c->harmonics[h].label);
    }
    free(f);
    free(qd);
    free(qm);
    iso_solver_destroy(s);
out:
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* Receptance H = A(omega)^{-1} is symmetric: q_i from a unit load on j equals
 * q_j from a unit load on i (also damped: A is complex symmetric). */
static void reciprocity(iso_model *m, const char *what)
{
    iso_status st;
    iso_solver *s = iso_solver_create(m, NULL, NULL, &st, NULL, 0);
    if (!tu_check(s != NULL, "%s: solver", what)) return;
    size_t n = iso_model_ndof(m);
    double *H = malloc(2 * n * n * sizeof *H), *f = calloc(2 * n, sizeof *f);
    double w = 2 * PI * 17.3;
    for (size_t j = 0; j < n; j++) {
        memset(f, 0, 2 * n * sizeof *f);
        f[2 * j] = 1;
        iso_solver_response(s, ISO_METHOD_DIRECT, w, f, H + 2 * n * j);
    }
    double worst = 0, big = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            double complex hij = H[2 * (i + n * j)] + I * H[2 * (i + n * j) + 1];
            double complex hji = H[2 * (j + n * i)] + I * H[2 * (j + n * i) + 1];
            worst = fmax(worst, cabs(hij - hji));
            big = fmax(big, cabs(hij));
        }
    tu_check(worst <= 1e-12 * big, "%s: reciprocity H_ij = H_ji (%.3g relative)", what, worst / big);
    free(H);
    free(f);
    iso_solver_destroy(s);
}

static void iris_tr(double eta)
{
    /* docs/physics.md: TR = (K - w^2 mu) / (K - w^2 (M2 + M_B (rho^2 + j))) with
     * mu = M_B [rho(rho - 1) + j]; point mass (j = 0) is the paper's form.
     * Structural damping: K -> K (1 + i eta). */
    const double M1 = 700 / 2.2046226, M2 = 2500 / 2.2046226, K = 45000 * 175.126835;
    const double js[2] = {0, 1.5};
    for (int t = 0; t < 2; t++) {
        double MB = 8.0, rho = -5.0, j = js[t];
        iso_model_def d;
        iso_element el[7];
        tu_rig(&d, el, M1, M2, K, eta, MB, rho, j);
        iso_model *m = iso_model_create();
        tu_check(iso_model_build(m, &d) == ISO_OK, "rig builds: %s", iso_model_message(m));
        iso_status st;
        iso_solver *s = iso_solver_create(m, NULL, NULL, &st, NULL, 0);
        size_t n = iso_model_ndof(m);
        double *f = calloc(2 * n, sizeof *f), *q = malloc(2 * n * sizeof *q);
        const double *hz = iso_model_hub_load(m, ISO_Z);
        for (size_t i = 0; i < n; i++) f[2 * i] = hz[i];
        double worst = 0;
        double mu = MB * (rho * (rho - 1) + j);
        for (int k = 0; k < 400; k++) {
            double w = 2 * PI * (1.0 + 99.0 * (k + 0.5) / 400.0);
            if (iso_solver_response(s, ISO_METHOD_DIRECT, w, f, q) != ISO_OK) continue;
            double complex a = q[2 * 2] + I * q[2 * 2 + 1];   /* upper z */
            double complex b = q[2 * 8] + I * q[2 * 8 + 1];   /* lower z */
            double complex Kc = K * (1 + I * eta);
            double complex tr = (Kc - w * w * mu) / (Kc - w * w * (M2 + MB * (rho * rho + j)));
            worst = fmax(worst, cabs(b / a - tr) / fmax(cabs(tr), 1e-3));
        }
        tu_check(worst <= 1e-12, "IRIS TR closed form (j=%g, eta=%g): worst %.3g", j, eta, worst);
        /* Notch: TR minimal at omega_A^2 = K / mu; exactly 0 when undamped, and with
         * damping TR(omega_A) = i eta K / (K(1 + i eta) - omega_A^2 (M2 + M_B(rho^2 + j))). */
        double wa = sqrt(K / mu);
        iso_solver_response(s, ISO_METHOD_DIRECT, wa, f, q);
        double complex a = q[4] + I * q[5], b = q[16] + I * q[17];
        double complex tr0 = I * eta * K / (K * (1 + I * eta) - wa * wa * (M2 + MB * (rho * rho + j)));
        tu_check(cabs(b / a - tr0) <= 1e-10 * fmax(cabs(tr0), 1.0),
                 "TR at the notch (eta=%g): %.3g vs %.3g", eta, cabs(b / a), cabs(tr0));
        if (eta == 0) reciprocity(m, "one-axis rig");
        free(f);
        free(q);
        iso_solver_destroy(s);
        iso_model_destroy(m);
    }
}

/* Case 1 tuned exactly at N/rev: under Fz the fuselage does not move. */
static void exact_tuning(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load_model("problems/kaman1968/case01.yaml", &sp, &m)) return;
    const iso_model_def *d0 = iso_spec_model_def(sp);
    const iso_case *c = iso_spec_case(sp);
    double wN = c->blades * c->rotor_omega;
    iso_element *el = malloc(d0->n_elements * sizeof *el);
    memcpy(el, d0->elements, d0->n_elements * sizeof *el);
    for (size_t i = 0; i < d0->n_elements; i++)
        if (el[i].kind == ISO_ELEMENT_BAR) el[i].tune_omega = wN;
    iso_model_def d = *d0;
    d.elements = el;
    iso_model *mt = iso_model_create();
    tu_check(iso_model_build(mt, &d) == ISO_OK, "tuned case 1 builds");
    iso_status st;
    iso_solver *s = iso_solver_create(mt, NULL, NULL, &st, NULL, 0);
    size_t n = iso_model_ndof(mt);
    double *f = calloc(2 * n, sizeof *f), *q = malloc(2 * n * sizeof *q);
    const double *hz = iso_model_hub_load(mt, ISO_Z);
    for (size_t i = 0; i < n; i++) f[2 * i] = hz[i];
    iso_solver_response(s, ISO_METHOD_DIRECT, wN, f, q);
    double up = 0, lo = 0;
    for (int i = 0; i < 6; i++) {
        up = fmax(up, hypot(q[2 * i], q[2 * i + 1]));
        lo = fmax(lo, hypot(q[2 * (6 + i)], q[2 * (6 + i) + 1]));
    }
    tu_check(lo <= 1e-10 * up, "exact tuning: fuselage motion / transmission motion = %.3g", lo / up);
    double E[6];
    int ex[6];
    iso_solver_effectivity(s, ISO_METHOD_DIRECT, wN, E, ex);
    tu_check(isinf(E[ISO_Z]), "exact tuning: E_z(N/rev) reported infinite (%g)", E[ISO_Z]);
    tu_check(!ex[ISO_YAW] && E[ISO_YAW] == 0, "yaw is not excited by centred hub forces");
    free(f);
    free(q);
    free(el);
    iso_solver_destroy(s);
    iso_model_destroy(mt);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* Damping: proportional (C = alpha K) keeps the modal method, and it agrees
 * with the direct solve; non-proportional damping refuses the modal method. */
static void damping(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load_model("problems/kaman1968/case04.yaml", &sp, &m)) return;
    const iso_model_def *d0 = iso_spec_model_def(sp);
    iso_element *el = malloc(d0->n_elements * sizeof *el);
    iso_model_def d = *d0;
    d.elements = el;
    for (int variant = 0; variant < 3; variant++) {
        memcpy(el, d0->elements, d0->n_elements * sizeof *el);
        for (size_t i = 0; i < d0->n_elements; i++) {
            if (variant == 0) el[i].c = 2e-4 * el[i].k;   /* C = alpha K */
            if (variant == 1) el[i].eta = 0.03;           /* uniform loss factor */
            if (variant == 2 && i == 0) el[i].c = 500;    /* one damper only */
        }
        iso_model *md = iso_model_create();
        iso_model_build(md, &d);
        iso_status st;
        iso_solver *s = iso_solver_create(md, NULL, NULL, &st, NULL, 0);
        if (!tu_check(s != NULL, "damped solver %d", variant)) continue;
        if (variant < 2) {
            tu_check(iso_solver_has_modal(s), "proportional damping %d keeps the modal method", variant);
            double worst = 0;
            for (int k = 0; k < 100; k++) {
                double w = 2 * PI * (0.5 + k * 0.77);
                double Ed[6], Em[6];
                iso_solver_effectivity(s, ISO_METHOD_DIRECT, w, Ed, NULL);
                iso_solver_effectivity(s, ISO_METHOD_MODAL, w, Em, NULL);
                for (int dd = 0; dd < 6; dd++)
                    if (Ed[dd] > 0) worst = fmax(worst, fabs(Em[dd] - Ed[dd]) / Ed[dd]);
            }
            tu_check(worst <= 1e-9, "damped %d: modal vs direct worst %.3g", variant, worst);
            sweep_blocks(s, variant ? "structural damping" : "viscous damping");
            /* Damping makes the notch finite. */
            double wN = iso_spec_case(sp)->blades * iso_spec_case(sp)->rotor_omega;
            double E[6], Eu[6];
            iso_solver_effectivity(s, ISO_METHOD_DIRECT, wN, E, NULL);
            iso_solver *su = iso_solver_create(m, NULL, NULL, &st, NULL, 0);
            iso_solver_effectivity(su, ISO_METHOD_DIRECT, wN, Eu, NULL);
            tu_check(isfinite(E[ISO_Z]) && E[ISO_Z] < Eu[ISO_Z],
                     "damping %d lowers the notch depth: E_z(N/rev) %.4g < undamped %.4g", variant,
                     E[ISO_Z], Eu[ISO_Z]);
            iso_solver_destroy(su);
            reciprocity(md, variant ? "structural damping" : "viscous damping");
        } else {
            tu_check(!iso_solver_has_modal(s), "non-proportional damping: no modal method");
            double E[6];
            tu_check(iso_solver_effectivity(s, ISO_METHOD_MODAL, 10.0, E, NULL) == ISO_ERR_UNSUPPORTED,
                     "modal on non-proportional damping is unsupported");
            tu_check(iso_solver_effectivity(s, ISO_METHOD_DIRECT, 10.0, E, NULL) == ISO_OK,
                     "direct works with any damping");
        }
        iso_solver_destroy(s);
        iso_model_destroy(md);
    }
    free(el);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* Limit: springs only, very stiff: the two bodies move as the reference body,
 * E -> 1 in every excited direction well below the isolation modes. */
static void rigid_limit(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load_model("problems/kaman1968/case01.yaml", &sp, &m)) return;
    const iso_model_def *d0 = iso_spec_model_def(sp);
    iso_element *el = malloc(d0->n_elements * sizeof *el);
    memcpy(el, d0->elements, d0->n_elements * sizeof *el);
    for (size_t i = 0; i < d0->n_elements; i++) {
        el[i].kind = ISO_ELEMENT_SPRING;
        el[i].k = 1e13;
    }
    iso_model_def d = *d0;
    d.elements = el;
    iso_model *mr = iso_model_create();
    iso_model_build(mr, &d);
    iso_status st;
    iso_solver *s = iso_solver_create(mr, NULL, NULL, &st, NULL, 0);
    double E[6];
    int ex[6];
    iso_solver_effectivity(s, ISO_METHOD_DIRECT, 2 * PI * 1.0, E, ex);
    for (int k = 0; k < 6; k++)
        if (ex[k]) tu_close(E[k], 1.0, 1e-6, 0, "rigid limit E_%s", iso_direction_name(k));
    /* A singular frequency: exactly on an undamped resonance is refused, not NaN. */
    double lam = iso_solver_eigenvalue(s, 6);
    iso_status st2 = iso_solver_effectivity(s, ISO_METHOD_DIRECT, sqrt(lam), E, NULL);
    tu_check(st2 == ISO_OK || st2 == ISO_ERR_SINGULAR, "on a resonance: ok or singular");
    if (st2 == ISO_OK)
        for (int k = 0; k < 6; k++) tu_check(!isnan(E[k]), "no NaN on a resonance");
    tu_check(iso_solver_effectivity(s, ISO_METHOD_DIRECT, 0.0, E, NULL) == ISO_ERR_INVALID,
             "omega = 0 is refused");
    iso_solver_destroy(s);
    iso_model_destroy(mr);
    free(el);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* More than 64 DOF (issue 7: the fixed 64-entry workspaces): case 1 plus
 * 60 small vertical dual bars on a ring, n = 72. Direct vs modal must agree
 * as on the 1968 cases, undamped (real path) and with a uniform loss factor
 * (complex path; K_I = eta K keeps the modal method). Run under ASan. */
static void large_model(void)
{
    iso_spec *sp;
    iso_model *m0;
    if (!load_model("problems/kaman1968/case01.yaml", &sp, &m0)) return;
    const iso_model_def *d0 = iso_spec_model_def(sp);
    size_t nd = 60, ne = d0->n_elements + nd;
    iso_element *el = malloc(ne * sizeof *el);
    memcpy(el, d0->elements, d0->n_elements * sizeof *el);
    for (size_t i = 0; i < nd; i++) {
        iso_element *e = &el[d0->n_elements + i];
        iso_element_default(e, ISO_ELEMENT_DUAL_BAR);
        double a = 2 * PI * (double)i / (double)nd;
        e->point[0] = 0.4 * cos(a);
        e->point[1] = 0.4 * sin(a);
        e->point[2] = -0.3;
        e->k = 2e4 * (1 + 0.01 * (double)i);
        e->mass = 0.05;
        e->rho = -3;
        e->m3 = 0.02 + 0.001 * (double)i;
        e->k3 = 3e3 * (1 + 0.02 * (double)i);
        e->lambda = 1.5;
        snprintf(e->name, sizeof e->name, "dual %zu", i);
    }
    iso_model_def d = *d0;
    d.elements = el;
    d.n_elements = ne;
    for (int variant = 0; variant < 2; variant++) {
        if (variant == 1)
            for (size_t i = 0; i < ne; i++) {
                el[i].eta = 0.02;
                if (el[i].kind == ISO_ELEMENT_DUAL_BAR) el[i].eta3 = 0.02;
            }
        iso_model *m = iso_model_create();
        if (!tu_check(iso_model_build(m, &d) == ISO_OK, "72-DOF model builds: %s",
                      iso_model_message(m))) {
            iso_model_destroy(m);
            continue;
        }
        size_t n = iso_model_ndof(m);
        tu_check(n == 72, "12 + 60 dual bars: ndof %zu (expected 72)", n);
        iso_status st;
        char msg[256] = "";
        iso_solver *s = iso_solver_create(m, NULL, NULL, &st, msg, sizeof msg);
        if (tu_check(s != NULL, "72-DOF solver: %s", msg)) {
            tu_check(iso_solver_n_rigid(s) == 6, "72 DOF: six rigid modes (%zu)",
                     iso_solver_n_rigid(s));
            tu_check(iso_solver_has_modal(s), "72 DOF variant %d: modal method available", variant);
            double *f = calloc(2 * n, sizeof *f), *qd = malloc(2 * n * sizeof *qd),
                   *qm = malloc(2 * n * sizeof *qm);
            double worst_q = 0, worst_e = 0;
            for (int k = 0; k < 120; k++) {
                double w = 2 * PI * 0.5 * pow(600.0, (k + 0.37) / 120.0);
                for (int ax = 0; ax < 3; ax++) {
                    const double *h = iso_model_hub_load(m, ax);
                    for (size_t i = 0; i < n; i++) f[2 * i] = h[i];
                    if (iso_solver_response(s, ISO_METHOD_DIRECT, w, f, qd) != ISO_OK ||
                        iso_solver_response(s, ISO_METHOD_MODAL, w, f, qm) != ISO_OK)
                        continue;
                    for (size_t i = 0; i < 2 * n; i++) qm[i] -= qd[i];
                    worst_q = fmax(worst_q, norm_c(qm, n) / norm_c(qd, n));
                }
                double Ed[6], Em[6];
                iso_solver_effectivity(s, ISO_METHOD_DIRECT, w, Ed, NULL);
                iso_solver_effectivity(s, ISO_METHOD_MODAL, w, Em, NULL);
                for (int dd = 0; dd < 6; dd++)
                    if (Ed[dd] > 0 && Ed[dd] < 1e6)
                        worst_e = fmax(worst_e, fabs(Em[dd] - Ed[dd]) / Ed[dd]);
            }
            tu_check(worst_q <= 1e-9, "72 DOF variant %d: direct vs modal response %.3g", variant,
                     worst_q);
            tu_check(worst_e <= 1e-9, "72 DOF variant %d: direct vs modal effectivity %.3g",
                     variant, worst_e);
            printf("72 DOF variant %d: direct vs modal worst response %.3g, effectivity %.3g\n",
                   variant, worst_q, worst_e);
            free(f);
            free(qd);
            free(qm);
        }
        iso_solver_destroy(s);
        iso_model_destroy(m);
    }
    free(el);
    iso_model_destroy(m0);
    iso_spec_destroy(sp);
}

/* Mechanisms (issue 7): the zero-frequency space minus the six rigid-body
 * modes of the whole aircraft, named as relative motions of the upper body.
 * Expected answers by hand: an element along e at P restrains the relative
 * motion (du at O, dw) iff e . (du + dw x (P - O)) != 0, i.e. its row
 * [e, (P - O) x e] over (du, dw) is not orthogonal to it. */
static void two_bodies(iso_model_def *d)
{
    memset(d, 0, sizeof *d);
    iso_body up = {200, {50, 0, 0, 0, 60, 0, 0, 0, 40}, {0, 0, 1.2}};
    iso_body lo = {2000, {800, 0, 0, 0, 2500, 0, 0, 0, 2200}, {0.1, 0, 0}};
    d->upper = up;
    d->lower = lo;
    iso_body_combine(&up, &lo, &d->reference);
    d->hub[2] = 1.5;
}

static void add_el(iso_element *el, size_t *ne, iso_element_kind kind, double x, double y,
                   double z, int axis)
{
    iso_element *e = &el[(*ne)++];
    iso_element_default(e, kind);
    e->point[0] = x;
    e->point[1] = y;
    e->point[2] = z;
    e->dir[0] = e->dir[1] = e->dir[2] = 0;
    e->dir[axis] = 1;
    e->k = 1e6;
    if (kind == ISO_ELEMENT_BAR) {
        e->mass = 2;
        e->rho = -4;
    }
    snprintf(e->name, sizeof e->name, "%s %zu", kind == ISO_ELEMENT_BAR ? "bar" : "spring", *ne);
}

static void dir_list(const int *dirs, size_t n, char *buf, size_t size)
{
    buf[0] = 0;
    for (size_t i = 0; i < n; i++) {
        size_t l = strlen(buf);
        snprintf(buf + l, size - l, "%s%s", i == 0 ? "" : (i + 1 == n ? " and " : ", "),
                 iso_direction_name(dirs[i]));
    }
}

static void expect_mechanisms(const char *what, const iso_model_def *d, size_t n_exp,
                              const int *exp, const char *also)
{
    iso_model *m = iso_model_create();
    if (!tu_check(iso_model_build(m, d) == ISO_OK, "%s: builds: %s", what, iso_model_message(m))) {
        iso_model_destroy(m);
        return;
    }
    size_t cnt = 99;
    int dirs[ISO_NDIR] = {-1, -1, -1, -1, -1, -1};
    char msg[1024], want[128], got[128];
    iso_status st = iso_model_mechanisms(m, NULL, &cnt, dirs, msg, sizeof msg);
    tu_check(st == ISO_OK, "%s: iso_model_mechanisms runs (%d: %s)", what, (int)st, msg);
    dir_list(exp, n_exp, want, sizeof want);
    dir_list(dirs, cnt < ISO_NDIR ? cnt : ISO_NDIR, got, sizeof got);
    tu_check(cnt == n_exp && strcmp(want, got) == 0, "%s: mechanisms \"%s\" (%zu), expected \"%s\" (%zu)",
             what, got, cnt, want, n_exp);
    iso_status sst;
    char smsg[1024] = "";
    iso_solver *s = iso_solver_create(m, NULL, NULL, &sst, smsg, sizeof smsg);
    if (n_exp == 0) {
        tu_check(s != NULL && msg[0] == 0, "%s: no mechanism, the solver is created (%s)", what,
                 smsg);
    } else {
        char in[200];
        snprintf(in, sizeof in, "move relative to the lower in %s and", want);
        tu_check(s == NULL && sst == ISO_ERR_SINGULAR, "%s: solver refuses a mechanism (%d)", what,
                 (int)sst);
        tu_check(strstr(smsg, in) != NULL, "%s: solver message names \"%s\": %s", what, want,
                 smsg);
        tu_check(strcmp(smsg, msg) == 0, "%s: iso_model_mechanisms gives the solver's message", what);
        tu_check(strstr(msg, "mechanism") != NULL, "%s: message says mechanism", what);
        if (also) tu_check(strstr(msg, also) != NULL, "%s: message has \"%s\": %s", what, also, msg);
    }
    iso_solver_destroy(s);
    iso_model_destroy(m);
}

static void mechanisms(void)
{
    iso_model_def d;
    iso_element el[16];
    size_t ne = 0;
    two_bodies(&d);
    d.elements = el;
    /* Four vertical bars at (+-0.5, +-0.4, 0.6): rows [0 0 1, y', -x', 0] span
     * z, roll and pitch (four points not on one line); free: x, y and yaw. */
    const double cx[4] = {-0.5, 0.5, 0.5, -0.5}, cy[4] = {-0.4, -0.4, 0.4, 0.4};
    for (int i = 0; i < 4; i++) add_el(el, &ne, ISO_ELEMENT_BAR, cx[i], cy[i], 0.6, ISO_Z);
    d.n_elements = ne;
    {
        const int e[] = {ISO_X, ISO_Y, ISO_YAW};
        expect_mechanisms("four vertical bars", &d, 3, e, "add a spring along x (an in-plane mount)");
    }
    /* Plus x springs at (0, +-0.4, 0.6): rows [1 0 0, 0, z', -y'] with two
     * values of y' add x and yaw; only y is left (missing lateral springs). */
    add_el(el, &ne, ISO_ELEMENT_SPRING, 0, -0.4, 0.6, ISO_X);
    add_el(el, &ne, ISO_ELEMENT_SPRING, 0, 0.4, 0.6, ISO_X);
    d.n_elements = ne;
    {
        const int e[] = {ISO_Y};
        expect_mechanisms("no lateral springs", &d, 1, e, "add a spring along y (an in-plane mount)");
    }
    /* One x spring on the centre line (y' = 0) instead: yaw is free again. */
    el[4].point[1] = 0;
    d.n_elements = 5;
    {
        const int e[] = {ISO_Y, ISO_YAW};
        expect_mechanisms("no lateral springs, one x spring", &d, 2, e, NULL);
    }
    /* A diagonal spring along (1, 1, 0) on the centre line instead: the
     * translation along (1, -1, 0) stays free (e . v = 0, named by its
     * nearest axis x), and yaw about a vertical axis through the spring's
     * line of action: through the foot of the perpendicular from the cg
     * (0.0909, 0) onto the line x = y, (0.0455, 0.0455). */
    el[4].point[0] = el[4].point[1] = 0;
    el[4].dir[0] = el[4].dir[1] = 1;
    {
        const int e[] = {ISO_X, ISO_YAW};
        expect_mechanisms("one diagonal in-plane spring", &d, 2, e,
                          "x (along (0.707, -0.707, 0))");
        expect_mechanisms("one diagonal in-plane spring", &d, 2, e,
                          "yaw (about the axis through (0.0455, 0.0455, 0.109) m)");
    }
    el[4].dir[1] = 0;
    /* Plus a y spring at (0.5, 0, 0.6): rows [0 1 0, -z', 0, x'] restrains the
     * remaining y: no mechanism. */
    el[4].point[1] = -0.4;
    ne = 6;
    add_el(el, &ne, ISO_ELEMENT_SPRING, 0.5, 0, 0.6, ISO_Y);
    d.n_elements = ne;
    expect_mechanisms("vertical bars and in-plane springs", &d, 0, NULL, NULL);

    /* No vertical element: x springs at y = +-1 (x, yaw) and at z = 1.5 and
     * -0.5 (pitch), y springs at z = 1.5 and -0.5 (y, roll): rank 5, only z
     * is free. */
    ne = 0;
    const double px[6][3] = {{0, 1, 0.5}, {0, -1, 0.5}, {0, 0, 1.5}, {0, 0, -0.5}, {0, 0, 1.5},
                             {0, 0, -0.5}};
    for (int i = 0; i < 6; i++)
        add_el(el, &ne, ISO_ELEMENT_SPRING, px[i][0], px[i][1], px[i][2], i < 4 ? ISO_X : ISO_Y);
    d.n_elements = ne;
    {
        const int e[] = {ISO_Z};
        expect_mechanisms("no vertical springs", &d, 1, e, "add a spring along z (a vertical mount)");
    }
    /* In-plane mounts at one height only (x and y springs at the four corners,
     * z = 0.6): z, and roll and pitch about axes in the plane z = 0.6 (through
     * the point above the aircraft cg: x = 0.0909, y = 0). */
    ne = 0;
    for (int i = 0; i < 4; i++) {
        add_el(el, &ne, ISO_ELEMENT_SPRING, cx[i], cy[i], 0.6, ISO_X);
        add_el(el, &ne, ISO_ELEMENT_SPRING, cx[i], cy[i], 0.6, ISO_Y);
    }
    d.n_elements = ne;
    {
        const int e[] = {ISO_Z, ISO_ROLL, ISO_PITCH};
        expect_mechanisms("in-plane mounts at one height", &d, 3, e,
                          "roll (about the axis through (0.0909, 0, 0.6) m)");
    }
    /* The bundled bad spec: one vertical spring on the cg line restrains only
     * z (its row is [0 0 1, 0, 0, 0]): x, y, roll, pitch and yaw. */
    iso_spec *sp;
    iso_model *m;
    if (load_model("tests/data/bad/mechanism_spring_z.yaml", &sp, &m)) {
        const int e[] = {ISO_X, ISO_Y, ISO_ROLL, ISO_PITCH, ISO_YAW};
        expect_mechanisms("one vertical spring", iso_spec_model_def(sp), 5, e, NULL);
    }
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    /* Case 1 of the 1968 study (DAVI vertical and lateral bars, stiff Kx
     * springs 50 times the bars' K) without the lateral bars: the vertical
     * bars at four corners restrain z, roll and pitch, the Kx springs at
     * y = +-1 ft restrain x and yaw; y is left. Without the Kx springs as well:
     * x, y and yaw, the example. */
    if (load_model("problems/kaman1968/case01.yaml", &sp, &m)) {
        const iso_model_def *d1 = iso_spec_model_def(sp);
        iso_element *e1 = malloc(d1->n_elements * sizeof *e1);
        iso_model_def dd = *d1;
        dd.elements = e1;
        for (int pass = 0; pass < 2; pass++) {
            size_t k = 0;
            for (size_t i = 0; i < d1->n_elements; i++) {
                const double *v = d1->elements[i].dir;
                if (fabs(v[1]) > 0) continue;            /* lateral */
                if (pass == 1 && fabs(v[0]) > 0) continue; /* Kx */
                e1[k++] = d1->elements[i];
            }
            dd.n_elements = k;
            const int e_y[] = {ISO_Y}, e_xyyaw[] = {ISO_X, ISO_Y, ISO_YAW};
            if (pass == 0)
                expect_mechanisms("case 1 without lateral bars", &dd, 1, e_y, NULL);
            else
                expect_mechanisms("case 1, vertical bars only", &dd, 3, e_xyyaw, NULL);
        }
        free(e1);
    }
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    /* Errors. */
    size_t cnt;
    int dirs[ISO_NDIR];
    char msg[64];
    tu_check(iso_model_mechanisms(NULL, NULL, &cnt, dirs, msg, sizeof msg) == ISO_ERR_INVALID,
             "mechanisms of NULL: invalid");
    iso_model *empty = iso_model_create();
    tu_check(iso_model_mechanisms(empty, NULL, &cnt, dirs, msg, sizeof msg) == ISO_ERR_INVALID &&
                 cnt == 0,
             "mechanisms before a build: invalid");
    iso_model_destroy(empty);
}

/* A mode below rigid_mode_tol is a rigid-body mode or a mechanism only if
 * it strains no element (strain_tol). Case 1 with its Kx springs made a
 * near-rigid link (7.3e14 N/m, 5e13 lbf/ft) puts the mounts' modes at 2e-10
 * of the highest eigenvalue, and bars of j = 1e7 put theirs at 3e-11: by
 * the eigenvalue alone both were "mechanisms that no isolator resists".
 * Expected by hand:
 * - the soft modes do not depend on Kx once it is this stiff: the same
 *   frequencies as with Kx = 7.3e11 N/m (where the spread is within
 *   rigid_mode_tol), to 1e-6;
 * - with j = 1e7 each bar's relative motion carries M j = 1.9e7 kg, beside
 *   which the bodies (about 1e3 kg) do not count, and each bar's spring
 *   has the same K, so every motion the bars restrain (z, y, roll, pitch)
 *   has omega^2 = K / (M j) (to the body/bar mass ratio, 1e-5);
 * - a real mechanism stays one under the same spread (no lateral bars: y);
 * - past min_mode_ratio (j = 1e12: 3e-13; Kx = 7.3e18 N/m: 2e-14) the model
 *   is refused, with both frequencies: too few digits would be left. */
static void wide_spread(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load_model("problems/kaman1968/case01.yaml", &sp, &m)) return;
    iso_model_destroy(m);
    const iso_model_def *d1 = iso_spec_model_def(sp);
    size_t ne = d1->n_elements;
    iso_element *el = malloc(ne * sizeof *el);
    iso_model_def dd = *d1;
    dd.elements = el;
    double f_ref[4] = {0}, f[4] = {0};
    for (int pass = 0; pass < 6; pass++) {
        memcpy(el, d1->elements, ne * sizeof *el);
        double Kbar = 0, Mbar = 0;
        size_t k = 0;
        for (size_t i = 0; i < ne; i++) {
            iso_element *e = &el[i];
            if (e->kind == ISO_ELEMENT_SPRING && fabs(e->dir[0]) > 0.5 && pass != 2 && pass != 4)
                e->k = pass == 0 ? 7.3e11 : pass == 5 ? 7.3e18 : 7.3e14;
            if (e->kind != ISO_ELEMENT_SPRING) {
                if (pass == 2) e->j = 1e7;
                if (pass == 4) e->j = 1e12;
                Kbar = e->k;
                Mbar = e->mass;
            }
            if (pass == 3 && fabs(e->dir[1]) > 0.5) continue; /* no lateral bars */
            el[k++] = *e;
        }
        if (pass == 2) {
            /* case 1's bars already share K and M */
            for (size_t i = 0; i < k; i++)
                if (el[i].kind != ISO_ELEMENT_SPRING)
                    tu_check(el[i].k == Kbar && el[i].mass == Mbar, "wide spread: case 1's bars alike");
        }
        dd.n_elements = k;
        m = iso_model_create();
        tu_check(iso_model_build(m, &dd) == ISO_OK, "wide spread %d: builds", pass);
        size_t cnt = 99;
        int dirs[ISO_NDIR];
        char msg[1024];
        iso_status st = iso_model_mechanisms(m, NULL, &cnt, dirs, msg, sizeof msg);
        size_t want_mech = pass == 3 ? 1 : 0;
        if (pass >= 4)
            tu_check(st == ISO_ERR_SINGULAR && strstr(msg, "too wide a range") &&
                         strstr(msg, pass == 4 ? "min_mode_ratio 1e-12" : "some strain the isolators and some do not"),
                     "wide spread %d: iso_model_mechanisms refuses: %s", pass, msg);
        else
            tu_check(st == ISO_OK && cnt == want_mech && (cnt == 0 || dirs[0] == ISO_Y),
                     "wide spread %d: %zu mechanisms (expected %zu): %s", pass, cnt, want_mech, msg);
        iso_status sst;
        char smsg[1024] = "";
        iso_solver *s = iso_solver_create(m, NULL, NULL, &sst, smsg, sizeof smsg);
        if (pass >= 4) {
            tu_check(s == NULL && sst == ISO_ERR_SINGULAR && strcmp(smsg, msg) == 0,
                     "wide spread %d: the solver refuses with the same message: %s", pass, smsg);
        } else if (pass == 3) {
            tu_check(s == NULL && sst == ISO_ERR_SINGULAR && strstr(smsg, "in y and") != NULL,
                     "wide spread: a y mechanism beside a 7.3e14 N/m link is still one: %s", smsg);
        } else if (tu_check(s != NULL, "wide spread %d: solves (%s)", pass, smsg)) {
            tu_check(iso_solver_n_rigid(s) == 6, "wide spread %d: 6 rigid modes (%zu)", pass,
                     iso_solver_n_rigid(s));
            for (int r = 0; r < 4; r++) {
                double w = sqrt(iso_solver_eigenvalue(s, 6 + (size_t)r));
                if (pass == 0) f_ref[r] = w;
                if (pass == 1) f[r] = w;
                if (pass == 2) {
                    double w0 = sqrt(Kbar / (Mbar * 1e7));
                    tu_check(fabs(w / w0 - 1) < 1e-5,
                             "j = 1e7: mode %d at %.9g rad/s, expected sqrt(K/(M j)) = %.9g", r + 7, w, w0);
                }
            }
            if (pass == 1)
                for (int r = 0; r < 4; r++)
                    tu_check(fabs(f[r] / f_ref[r] - 1) < 1e-6,
                             "Kx 7.3e14 N/m: mode %d at %.9g rad/s, expected %.9g (Kx 7.3e11)", r + 7, f[r],
                             f_ref[r]);
        }
        iso_solver_destroy(s);
        iso_model_destroy(m);
    }
    free(el);
    iso_spec_destroy(sp);
    /* The setting is validated. */
    iso_analysis_settings as;
    iso_analysis_settings_default(&as);
    tu_check(as.strain_tol == 1e-4, "strain_tol defaults to 1e-4 (%g)", as.strain_tol);
    char msg[128];
    as.strain_tol = 0;
    tu_check(iso_analysis_settings_validate(&as, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "strain_tol") != NULL,
             "strain_tol = 0 refused: %s", msg);
    as.strain_tol = 1;
    tu_check(iso_analysis_settings_validate(&as, msg, sizeof msg) == ISO_ERR_INVALID,
             "strain_tol = 1 refused");
    iso_analysis_settings_default(&as);
    tu_check(as.min_mode_ratio == 1e-12, "min_mode_ratio defaults to 1e-12 (%g)", as.min_mode_ratio);
    as.min_mode_ratio = 0.5;
    tu_check(iso_analysis_settings_validate(&as, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "min_mode_ratio") != NULL,
             "min_mode_ratio = 0.5 refused: %s", msg);
}

/* iso_solve checks the case fields it divides by (iso_case's documented
 * ranges): blades 0, a rotor speed of 0, -43, NaN or inf, a negative lag
 * frequency and a reversed speed range gave ISO_OK with NaN or wrong
 * instability figures. And a method outside the enum is refused. */
static void case_contract(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load_model("problems/kaman1968/case01.yaml", &sp, &m)) {
        iso_model_destroy(m);
        iso_spec_destroy(sp);
        return;
    }
    const iso_case *c0 = iso_spec_case(sp);
    struct {
        const char *what;
        int blades;
        double omega, lag, lo, hi;
    } bad[] = {{"blades 0", 0, 0, 0, 0, 0},          {"rotor_omega 0", 2, 0, 0, 0, 0},
               {"rotor_omega -43.25", 2, -43.25, 0, 0, 0}, {"rotor_omega NaN", 2, NAN, 0, 0, 0},
               {"rotor_omega inf", 2, INFINITY, 0, 0, 0}, {"lag_omega -5", 2, 43.25, -5, 0, 0},
               {"speed_range 50 10", 2, 43.25, 0, 50, 10}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        iso_case c = *c0;
        c.blades = bad[k].blades;
        c.rotor_omega = bad[k].omega;
        c.lag_omega = bad[k].lag;
        c.speed_range[0] = bad[k].lo;
        c.speed_range[1] = bad[k].hi;
        iso_solution sol;
        char msg[256] = "";
        iso_status st = iso_solve(m, &c, NULL, &sol, msg, sizeof msg);
        tu_check(st == ISO_ERR_INVALID && strstr(msg, "case: "), "iso_solve with %s: ISO_ERR_INVALID (%d: %s)",
                 bad[k].what, (int)st, msg);
        iso_solution_free(&sol);
    }
    iso_solution sol;
    char msg[256] = "";
    tu_check(iso_solve(m, c0, NULL, &sol, msg, sizeof msg) == ISO_OK, "iso_solve with the spec's own case (%s)", msg);
    iso_solution_free(&sol);
    iso_status st = ISO_OK;
    iso_solver *sv = iso_solver_create(m, NULL, &c0->excitation, &st, msg, sizeof msg);
    double E[ISO_NDIR];
    if (tu_check(sv != NULL, "solver (%s)", msg))
        tu_check(iso_solver_effectivity(sv, (iso_method)7, c0->rotor_omega, E, NULL) == ISO_ERR_INVALID &&
                     strstr(iso_solver_message(sv), "method 7"),
                 "effectivity with method 7: ISO_ERR_INVALID (%s)", iso_solver_message(sv));
    iso_solver_destroy(sv);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* Frequencies beyond 1e100 rad/s (omega^2 overflows near 1.3e154, and the
 * response was NaN with ISO_OK) and an unknown method are refused. */
static void api_limits(void)
{
    iso_spec *sp;
    iso_model *m;
    if (load_model("problems/kaman1968/case01.yaml", &sp, &m)) {
        iso_status st;
        iso_solver *s = iso_solver_create(m, NULL, NULL, &st, NULL, 0);
        double E[ISO_NDIR], q[2 * ISO_MAX_DOF], f[2 * ISO_MAX_DOF] = {0};
        f[2] = 1;
        if (tu_check(s != NULL, "solver")) {
            tu_check(iso_solver_effectivity(s, ISO_METHOD_DIRECT, 1e155, E, NULL) == ISO_ERR_INVALID,
                     "effectivity at 1e155 rad/s: ISO_ERR_INVALID");
            tu_check(iso_solver_effectivity(s, ISO_METHOD_MODAL, 1e155, E, NULL) == ISO_ERR_INVALID,
                     "modal effectivity at 1e155 rad/s: ISO_ERR_INVALID");
            tu_check(iso_solver_response(s, ISO_METHOD_DIRECT, 1e300, f, q) == ISO_ERR_INVALID,
                     "response at 1e300 rad/s: ISO_ERR_INVALID");
            tu_check(iso_solver_effectivity(s, ISO_METHOD_DIRECT, 1e100, E, NULL) == ISO_OK && isfinite(E[ISO_Z]),
                     "effectivity at 1e100 rad/s: finite (%g)", E[ISO_Z]);
            double w = 50;
            tu_check(iso_solver_sweep(s, (iso_method)7, 1, &w, E, NULL) == ISO_ERR_INVALID,
                     "sweep with method 7: ISO_ERR_INVALID");
        }
        iso_solver_destroy(s);
        iso_case c = *iso_spec_case(sp);
        c.harmonics[0].omega = 1e300;
        iso_solution sol;
        memset(&sol, 0, sizeof sol);
        tu_check(iso_solve(m, &c, NULL, &sol, NULL, 0) == ISO_ERR_INVALID, "solve with a harmonic at 1e300 rad/s");
        iso_solution_free(&sol);
    }
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    case_contract();
    char rel[64];
    for (int k = 1; k <= 38; k++) {
        snprintf(rel, sizeof rel, "problems/kaman1968/case%02d.yaml", k);
        direct_vs_modal(rel);
    }
    {
        iso_spec *sp;
        iso_model *m;
        if (load_model("problems/kaman1968/case23.yaml", &sp, &m)) reciprocity(m, "case 23");
        iso_model_destroy(m);
        iso_spec_destroy(sp);
    }
    iris_tr(0.0);
    iris_tr(0.04);
    exact_tuning();
    damping();
    rigid_limit();
    large_model();
    mechanisms();
    wide_spread();
    iso_solver_destroy(NULL);
    printf("direct vs modal over 38 problems x 200 points: worst response %.3g, worst "
           "effectivity %.3g (relative)\n", g_worst_q, g_worst_e);
    api_limits();
    return tu_done();
}
