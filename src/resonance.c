/* Ground resonance: the damped Coleman eigenproblem (docs/physics.md §14,
 * docs/resonance.md).
 *
 * Unknowns x = (q, z): the structure's n DOF and the rotor's cyclic lag
 * coordinates z = (zeta_c, zeta_s) (fixed frame). With N = N_b blades, S =
 * m_b b, I the blade's inertia about the lag hinge, K_zeta, C_zeta the lag
 * spring and damper, J = [[0, -1], [1, 0]] and G_h (2 x n) the hub's in-plane
 * displacement rows, the blade equations times N/2 and the structure's are
 *
 *   M q'' + C q' + K q + (N/2) S G_h^T J z''                        = 0
 *   (N/2) [ -S J G_h q'' + I z'' + (C_zeta - 2 I Omega J) z'
 *           + ((K_zeta + e S Omega^2 - I Omega^2) - C_zeta Omega J) z ] = 0
 *
 * so the coupled mass matrix
 *
 *   M_f = [ M                    (N/2) S G_h^T J ]
 *         [ -(N/2) S J G_h       (N/2) I 1       ]
 *
 * is symmetric (J^T = -J) and Omega-independent: it is Cholesky-factored once
 * at setup (not positive definite: the blades' mass is not in the upper
 * body). C_f and K_f hold the structure's C and K and the rotor's
 * Omega-dependent 2 x 2 blocks. Per rotor speed, the first-order form
 *
 *   y' = A y,  y = (x, x'),  A = [ 0              1              ]
 *                                [ -M_f^-1 K_f    -M_f^-1 C_f    ]
 *
 * of size 2 (n + 2) goes to LAPACK's nonsymmetric eigensolver, dgeev's steps
 * (right eigenvectors, for each mode's lag share). Eigenvalues with |lambda| <= zero_tol max |lambda| are
 * the rigid-body modes of a free-free aircraft (lambda = 0, twice each) and
 * are left out. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda,
             double *b, const int *ldb, int *info);
/* The pieces of dgeev (balance, Hessenberg, Schur by dlahqr, eigenvectors
 * by dtrevc, back-transform), called one by one: dgeev itself reaches
 * dhseqr and dtrevc3, whose string concatenations need the Fortran run time
 * that the static reference LAPACK is linked without (meson.build). For
 * these sizes (2 (n + 2) < 75) dhseqr would call dlahqr anyway. */
void dgebal_(const char *job, const int *n, double *a, const int *lda, int *ilo, int *ihi,
             double *scale, int *info);
void dgehrd_(const int *n, const int *ilo, const int *ihi, double *a, const int *lda, double *tau,
             double *work, const int *lwork, int *info);
void dorghr_(const int *n, const int *ilo, const int *ihi, double *a, const int *lda,
             const double *tau, double *work, const int *lwork, int *info);
void dlahqr_(const int *wantt, const int *wantz, const int *n, const int *ilo, const int *ihi,
             double *h, const int *ldh, double *wr, double *wi, const int *iloz, const int *ihiz,
             double *z, const int *ldz, int *info);
void dtrevc_(const char *side, const char *howmny, int *select, const int *n, const double *t,
             const int *ldt, double *vl, const int *ldvl, double *vr, const int *ldvr,
             const int *mm, int *m, double *work, int *info);
void dgebak_(const char *job, const char *side, const int *n, const int *ilo, const int *ihi,
             const double *scale, const int *m, double *v, const int *ldv, int *info);

struct iso_resonance {
    char msg[ISO_MSG_MAX];
    size_t n, m, N2; /* structure DOF, n + 2, 2 (n + 2) */
    iso_resonance_def def;
    iso_resonance_settings set;
    double *buf;
    size_t cap;
    double *Ms, *Cs, *Ks, *Gh; /* structure (n x n), hub rows (2 x n, row-major) */
    double *Mf;                /* Cholesky factor of the coupled mass (m x m) */
    double *X;                 /* m x 2m: [K_f C_f], then M_f^-1 [K_f C_f] */
    double *A, *VR, *wr, *wi, *tau, *scale, *work;
    int lwork;
    int ready;
    size_t n_gear;
};

void iso_resonance_settings_default(iso_resonance_settings *s)
{
    if (!s) return;
    memset(s, 0, sizeof *s);
    s->from = 0.3;
    s->to = 1.5;
    s->points = 241;
    s->zero_tol = 1e-7;
    s->growth_tol = 1e-9;
    s->edge_tol = 1e-7;
    s->eta_omega = 0;
    s->lag_share = 0.2;
}

iso_status iso_resonance_settings_validate(const iso_resonance_settings *s, char *msg, size_t ms)
{
    if (!s) {
        iso_fmt(msg, ms, "no settings");
        return ISO_ERR_INVALID;
    }
    const struct {
        const char *name;
        double v, lo, hi;
        int open_lo;
    } f[] = {
        {"from", s->from, 0, 1e6, 1},
        {"to", s->to, 0, 1e6, 1},
        {"zero_tol", s->zero_tol, 0, 1e-2, 0},
        {"growth_tol", s->growth_tol, 0, 1e-2, 0},
        {"edge_tol", s->edge_tol, 0, 0.1, 1},
        {"eta_omega", s->eta_omega, 0, ISO_OMEGA_MAX, 0},
        {"lag_share", s->lag_share, 0, 1, 1},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
        double v = f[i].v;
        if (!(v >= f[i].lo && v <= f[i].hi) || (f[i].open_lo && !(v > f[i].lo))) {
            iso_fmt(msg, ms, "setting %s = %g: expected %s %g to %g", f[i].name, v,
                    f[i].open_lo ? "above" : "from", f[i].lo, f[i].hi);
            return ISO_ERR_INVALID;
        }
    }
    if (!(s->to > s->from)) {
        iso_fmt(msg, ms, "setting to = %g must be above from = %g", s->to, s->from);
        return ISO_ERR_INVALID;
    }
    if (s->points < 2 || s->points > 1000000) {
        iso_fmt(msg, ms, "setting points = %zu: expected 2 to 1000000", s->points);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

iso_resonance *iso_resonance_create(void) { return iso_calloc(1, sizeof(iso_resonance)); }

void iso_resonance_destroy(iso_resonance *r)
{
    if (!r) return;
    free(r->buf);
    free(r);
}

const char *iso_resonance_message(const iso_resonance *r) { return r ? r->msg : ""; }

size_t iso_resonance_size(const iso_resonance *r) { return r && r->ready ? r->m : 0; }

static iso_status def_check(iso_resonance *r, const iso_resonance_def *d)
{
    if (d->blades < 3) {
        iso_fmt(r->msg, sizeof r->msg,
                "resonance: %d blades: the cyclic lag coordinates (Coleman) need at least 3 "
                "(a one- or two-bladed rotor is not isotropic)",
                d->blades);
        return ISO_ERR_INVALID;
    }
    const struct {
        const char *name;
        double v;
        int positive;
    } f[] = {
        {"blade_mass", d->blade_mass, 1},   {"hinge_offset", d->hinge_offset, 0},
        {"cg_from_hinge", d->cg_from_hinge, 1}, {"inertia", d->inertia, 1},
        {"lag_stiffness", d->lag_stiffness, 0}, {"lag_damping", d->lag_damping, 0},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!isfinite(f[i].v) || f[i].v < 0 || (f[i].positive && !(f[i].v > 0))) {
            iso_fmt(r->msg, sizeof r->msg, "resonance: %s = %g: expected %s", f[i].name, f[i].v,
                    f[i].positive ? "a positive value" : "a value >= 0");
            return ISO_ERR_INVALID;
        }
    double mb2 = d->blade_mass * d->cg_from_hinge * d->cg_from_hinge;
    if (d->inertia < mb2 * (1 - 1e-12)) {
        iso_fmt(r->msg, sizeof r->msg,
                "resonance: the inertia about the hinge (%g kg m^2) must be at least blade_mass "
                "x cg_from_hinge^2 = %g kg m^2",
                d->inertia, mb2);
        return ISO_ERR_INVALID;
    }
    if (d->n_gear && !d->gear) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: %zu gear points and no gear array", d->n_gear);
        return ISO_ERR_INVALID;
    }
    for (size_t g = 0; g < d->n_gear; g++) {
        const iso_gear *G = &d->gear[g];
        int ok = iso_finite3(G->point);
        for (int k = 0; k < 3; k++) ok &= isfinite(G->k[k]) && G->k[k] >= 0 && isfinite(G->c[k]) && G->c[k] >= 0;
        if (!ok) {
            iso_fmt(r->msg, sizeof r->msg,
                    "resonance: landing gear %zu: expected a finite point and rates k, c >= 0", g);
            return ISO_ERR_INVALID;
        }
    }
    return ISO_OK;
}

/* Workspace for n structure DOF; 0 on success. */
static iso_status workspace(iso_resonance *r, size_t n)
{
    size_t m = n + 2, N2 = 2 * m;
    /* dgehrd and dorghr: blocked with 64 N2; dtrevc: 3 N2 */
    size_t lwork = 64 * N2 + 64;
    size_t need = 3 * n * n + 2 * n + m * m + 2 * m * m + 2 * N2 * N2 + 4 * N2 + lwork;
    if (need > r->cap) {
        double *b = iso_realloc(r->buf, need * sizeof *b);
        if (!b) {
            iso_fmt(r->msg, sizeof r->msg, "out of memory");
            return ISO_ERR_NOMEM;
        }
        r->buf = b;
        r->cap = need;
    }
    memset(r->buf, 0, need * sizeof *r->buf);
    double *p = r->buf;
    r->Ms = p, p += n * n;
    r->Cs = p, p += n * n;
    r->Ks = p, p += n * n;
    r->Gh = p, p += 2 * n;
    r->Mf = p, p += m * m;
    r->X = p, p += 2 * m * m;
    r->A = p, p += N2 * N2;
    r->VR = p, p += N2 * N2;
    r->wr = p, p += N2;
    r->wi = p, p += N2;
    r->tau = p, p += N2;
    r->scale = p, p += N2;
    r->work = p;
    r->lwork = (int)lwork;
    r->n = n;
    r->m = m;
    r->N2 = N2;
    return ISO_OK;
}

/* The coupled mass matrix, factored (structure matrices and G_h in place). */
static iso_status finish_setup(iso_resonance *r)
{
    size_t n = r->n, m = r->m;
    const iso_resonance_def *d = &r->def;
    double h = 0.5 * d->blades, S = d->blade_mass * d->cg_from_hinge;
    double *Mf = r->Mf;
    for (size_t c = 0; c < n; c++)
        for (size_t i = 0; i < n; i++) Mf[i + m * c] = r->Ms[i + n * c];
    /* upper right (N/2) S G_h^T J = (N/2) S [G_y^T, -G_x^T]; lower left its
     * transpose */
    const double *Gx = r->Gh, *Gy = r->Gh + n;
    for (size_t i = 0; i < n; i++) {
        Mf[i + m * n] = h * S * Gy[i];
        Mf[i + m * (n + 1)] = -h * S * Gx[i];
        Mf[n + m * i] = h * S * Gy[i];
        Mf[n + 1 + m * i] = -h * S * Gx[i];
    }
    Mf[n + m * n] = Mf[n + 1 + m * (n + 1)] = h * d->inertia;
    int mi = (int)m, info = 0;
    dpotrf_("L", &mi, Mf, &mi, &info);
    if (info != 0) {
        iso_fmt(r->msg, sizeof r->msg,
                "resonance: the coupled mass matrix (structure and cyclic lag) is not positive "
                "definite (dpotrf info %d): the upper body's mass must include the blades' "
                "N m_b = %g kg",
                info, d->blades * d->blade_mass);
        return info > 0 ? ISO_ERR_SINGULAR : ISO_ERR_LAPACK;
    }
    r->ready = 1;
    return ISO_OK;
}

static iso_status begin(iso_resonance *r, const iso_resonance_def *def, const iso_resonance_settings *s)
{
    r->ready = 0;
    r->msg[0] = 0;
    iso_resonance_settings d;
    if (!s) {
        iso_resonance_settings_default(&d);
        s = &d;
    }
    if (!def) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: no rotor definition");
        return ISO_ERR_INVALID;
    }
    char m[256];
    if (iso_resonance_settings_validate(s, m, sizeof m) != ISO_OK) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: %s", m);
        return ISO_ERR_INVALID;
    }
    iso_status st = def_check(r, def);
    if (st != ISO_OK) return st;
    r->def = *def;
    r->n_gear = def->n_gear;
    r->def.gear = NULL; /* the gear is in K and C after setup */
    r->set = *s;
    return ISO_OK;
}

/* X += s u u^T (n x n, column-major). */
static void rank1(double *X, size_t n, double s, const double *u)
{
    for (size_t c = 0; c < n; c++) {
        double uc = s * u[c];
        if (uc == 0) continue;
        for (size_t i = 0; i < n; i++) X[i + n * c] += u[i] * uc;
    }
}

iso_status iso_resonance_setup(iso_resonance *r, const iso_model *mdl, const iso_resonance_def *def,
                               const iso_resonance_settings *s)
{
    if (!r) return ISO_ERR_INVALID;
    if (!mdl || !mdl->M || mdl->n < ISO_BODY_DOF * 2) {
        r->ready = 0;
        iso_fmt(r->msg, sizeof r->msg, "resonance: no built model");
        return ISO_ERR_INVALID;
    }
    iso_status st = begin(r, def, s);
    if (st != ISO_OK) return st;
    /* the blades are in the upper body (dpotrf only refuses an upper body
     * lighter than about N m_b (m_b b^2 / I) / 2) */
    if (mdl->def.upper.mass < def->blades * def->blade_mass * (1 - 1e-12)) {
        iso_fmt(r->msg, sizeof r->msg,
                "resonance: the blades' mass N m_b = %g kg is more than the upper body's, %g kg, which must "
                "include it",
                def->blades * def->blade_mass, mdl->def.upper.mass);
        return ISO_ERR_INVALID;
    }
    size_t n = mdl->n;
    if ((st = workspace(r, n)) != ISO_OK) return st;
    memcpy(r->Ms, mdl->M, n * n * sizeof *r->Ms);
    memcpy(r->Ks, mdl->K, n * n * sizeof *r->Ks);
    memcpy(r->Cs, mdl->C, n * n * sizeof *r->Cs);
    /* Loss factors: viscous K_I / eta_omega, or left out. */
    if (r->set.eta_omega > 0)
        for (size_t i = 0; i < n * n; i++) r->Cs[i] += mdl->KI[i] / r->set.eta_omega;
    /* Landing gear: K += k_d g g^T, C += c_d g g^T, g = G(P - c_F, e_d) on
     * the lower body (DOF 6..11). */
    const double *cF = mdl->def.lower.cg, *cR = mdl->def.upper.cg;
    double *g = r->X; /* n scratch */
    for (size_t i = 0; i < def->n_gear; i++) {
        const iso_gear *G = &def->gear[i];
        double p[3] = {G->point[0] - cF[0], G->point[1] - cF[1], G->point[2] - cF[2]};
        for (int dd = 0; dd < 3; dd++) {
            double e[3] = {0, 0, 0}, row[6];
            e[dd] = 1;
            iso_G(p, e, row);
            memset(g, 0, n * sizeof *g);
            for (int k = 0; k < 6; k++) g[ISO_BODY_DOF + k] = row[k];
            rank1(r->Ks, n, G->k[dd], g);
            rank1(r->Cs, n, G->c[dd], g);
        }
    }
    memset(g, 0, n * sizeof *g);
    /* The hub point's in-plane displacement on the upper body (DOF 0..5). */
    double ph[3] = {mdl->def.hub[0] - cR[0], mdl->def.hub[1] - cR[1], mdl->def.hub[2] - cR[2]};
    for (int dd = 0; dd < 2; dd++) {
        double e[3] = {0, 0, 0}, row[6];
        e[dd] = 1;
        iso_G(ph, e, row);
        for (int k = 0; k < 6; k++) r->Gh[dd * n + k] = row[k];
    }
    return finish_setup(r);
}

iso_status iso_resonance_setup_system(iso_resonance *r, size_t n, const double *M, const double *C,
                                      const double *K, const double *Gh,
                                      const iso_resonance_def *def, const iso_resonance_settings *s)
{
    if (!r) return ISO_ERR_INVALID;
    if (n == 0 || n > 5000 || !M || !K || !Gh) {
        r->ready = 0;
        iso_fmt(r->msg, sizeof r->msg, "resonance: no structure (n = %zu: 1 to 5000, M, K, G_h needed)", n);
        return ISO_ERR_INVALID;
    }
    iso_status st = begin(r, def, s);
    if (st != ISO_OK) return st;
    r->n_gear = 0; /* a given structure: no gear */
    if ((st = workspace(r, n)) != ISO_OK) return st;
    memcpy(r->Ms, M, n * n * sizeof *r->Ms);
    memcpy(r->Ks, K, n * n * sizeof *r->Ks);
    if (C) memcpy(r->Cs, C, n * n * sizeof *r->Cs);
    memcpy(r->Gh, Gh, 2 * n * sizeof *r->Gh);
    for (size_t i = 0; i < n * n; i++)
        if (!isfinite(r->Ms[i]) || !isfinite(r->Ks[i]) || !isfinite(r->Cs[i])) {
            iso_fmt(r->msg, sizeof r->msg, "resonance: a structure matrix entry is not finite");
            return ISO_ERR_INVALID;
        }
    return finish_setup(r);
}

/* The lag share of eigenvector (re, im) (first m entries: displacements):
 * the lag coordinates' part of the kinetic norm v^H M_f,diag v. */
static double lag_share(const iso_resonance *r, const double *re, const double *im)
{
    size_t n = r->n;
    double ez = 0.5 * r->def.blades * r->def.inertia *
                (re[n] * re[n] + re[n + 1] * re[n + 1] + (im ? im[n] * im[n] + im[n + 1] * im[n + 1] : 0));
    double eq = 0;
    for (size_t c = 0; c < n; c++) {
        double sr = 0, si = 0;
        for (size_t i = 0; i < n; i++) {
            sr += r->Ms[i + n * c] * re[i];
            if (im) si += r->Ms[i + n * c] * im[i];
        }
        eq += sr * re[c] + (im ? si * im[c] : 0);
    }
    double t = ez + eq;
    return t > 0 ? ez / t : 0;
}

/* Eigenvalues (wr, wi) and right eigenvectors (VR, dgeev's layout: a
 * complex pair's columns j, j + 1 hold Re and Im) of A, which is destroyed.
 * dgeev's steps; 0, or a LAPACK info (> 0: no convergence). */
static int eigen(iso_resonance *r)
{
    int N = (int)r->N2, ilo = 1, ihi = N, info = 0, one = 1, mm = N, mout = 0;
    double *A = r->A, *Z = r->VR;
    dgebal_("B", &N, A, &N, &ilo, &ihi, r->scale, &info);
    if (info) return info;
    dgehrd_(&N, &ilo, &ihi, A, &N, r->tau, r->work, &r->lwork, &info);
    if (info) return info;
    memcpy(Z, A, (size_t)N * (size_t)N * sizeof *Z);
    dorghr_(&N, &ilo, &ihi, Z, &N, r->tau, r->work, &r->lwork, &info);
    if (info) return info;
    /* H: zero below the subdiagonal (dgehrd left its reflectors there) */
    for (int c = 0; c < N; c++)
        for (int i = c + 2; i < N; i++) A[i + (size_t)N * c] = 0;
    /* dhseqr's part: the eigenvalues that balancing isolated */
    for (int i = 0; i < N; i++)
        if (i < ilo - 1 || i >= ihi) {
            r->wr[i] = A[i + (size_t)N * i];
            r->wi[i] = 0;
        }
    dlahqr_(&one, &one, &N, &ilo, &ihi, A, &N, r->wr, r->wi, &one, &N, Z, &N, &info);
    if (info) return info;
    dtrevc_("R", "B", NULL, &N, A, &N, NULL, &one, Z, &N, &mm, &mout, r->work, &info);
    if (info) return info;
    dgebak_("B", "R", &N, &ilo, &ihi, r->scale, &N, Z, &N, &info);
    return info;
}

/* Modes a before b: ascending frequency, then Re lambda. */
static int mode_before(const iso_resonance_mode *a, const iso_resonance_mode *b)
{
    return a->freq < b->freq || (a->freq == b->freq && a->re < b->re);
}

/* Every non-rigid mode of the last eigensolve into modes (room for N2):
 * one per conjugate pair (Im > 0, dgeev's first of the two) and one per
 * real root, sorted. Returns how many. */
static size_t fill_modes(const iso_resonance *r, double zero, iso_resonance_mode *modes)
{
    size_t N2 = r->N2, k = 0;
    for (size_t j = 0; j < N2; j++) {
        double re = r->wr[j], im = r->wi[j], mag = hypot(re, im);
        if (mag <= zero || im < 0) continue;
        iso_resonance_mode *md = &modes[k++];
        md->freq = im;
        md->re = re;
        md->zeta = -re / mag;
        md->lag_share = lag_share(r, r->VR + N2 * j, im > 0 ? r->VR + N2 * (j + 1) : NULL);
    }
    for (size_t i = 1; i < k; i++)
        for (size_t j = i; j > 0 && mode_before(&modes[j], &modes[j - 1]); j--) {
            iso_resonance_mode t = modes[j];
            modes[j] = modes[j - 1];
            modes[j - 1] = t;
        }
    return k;
}

static iso_status eigen_at(iso_resonance *r, double omega, double *lambda_re, double *lambda_im,
                           iso_resonance_point *pt, iso_resonance_mode *modes, size_t *n_modes);

iso_status iso_resonance_eigen(iso_resonance *r, double omega, double *lambda_re, double *lambda_im,
                               iso_resonance_point *pt)
{
    return eigen_at(r, omega, lambda_re, lambda_im, pt, NULL, NULL);
}

iso_status iso_resonance_modes(iso_resonance *r, double omega, iso_resonance_mode *modes, size_t cap,
                               size_t *n_modes, iso_resonance_point *pt)
{
    if (n_modes) *n_modes = 0;
    if (!r) return ISO_ERR_INVALID;
    if (!modes || (r->ready && cap < r->N2)) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: room for %zu modes, %zu needed (2 (n + 2))", modes ? cap : 0,
                r->ready ? r->N2 : 0);
        return ISO_ERR_INVALID;
    }
    size_t k = 0;
    iso_resonance_point p;
    iso_status st = eigen_at(r, omega, NULL, NULL, pt ? pt : &p, modes, &k);
    if (st == ISO_OK && n_modes) *n_modes = k;
    return st;
}

static iso_status eigen_at(iso_resonance *r, double omega, double *lambda_re, double *lambda_im,
                           iso_resonance_point *pt, iso_resonance_mode *modes, size_t *n_modes)
{
    if (!r) return ISO_ERR_INVALID;
    if (!r->ready) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: not set up");
        return ISO_ERR_INVALID;
    }
    if (!(omega > 0 && omega <= ISO_OMEGA_MAX)) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: rotor speed %g rad/s: expected a positive value", omega);
        return ISO_ERR_INVALID;
    }
    size_t n = r->n, m = r->m, N2 = r->N2;
    const iso_resonance_def *d = &r->def;
    double h = 0.5 * d->blades, W2 = omega * omega, S = d->blade_mass * d->cg_from_hinge;
    /* X = [K_f C_f] (m x 2m). */
    double *X = r->X, *Kf = X, *Cf = X + m * m;
    memset(X, 0, 2 * m * m * sizeof *X);
    for (size_t c = 0; c < n; c++)
        for (size_t i = 0; i < n; i++) {
            Kf[i + m * c] = r->Ks[i + n * c];
            Cf[i + m * c] = r->Cs[i + n * c];
        }
    /* (N/2) [(K_zeta + e S W^2 - I W^2) 1 - C_zeta W J] and
     * (N/2) [C_zeta 1 - 2 I W J], J = [[0, -1], [1, 0]] */
    double kd = h * (d->lag_stiffness + d->hinge_offset * S * W2 - d->inertia * W2);
    double kj = h * d->lag_damping * omega, cd = h * d->lag_damping, cj = h * 2 * d->inertia * omega;
    size_t a = n, b = n + 1;
    Kf[a + m * a] = kd, Kf[b + m * b] = kd;
    Kf[a + m * b] = kj, Kf[b + m * a] = -kj; /* -kj J: (a,b) = +kj, (b,a) = -kj */
    Cf[a + m * a] = cd, Cf[b + m * b] = cd;
    Cf[a + m * b] = cj, Cf[b + m * a] = -cj;
    int mi = (int)m, nrhs = (int)(2 * m), info = 0;
    dpotrs_("L", &mi, &nrhs, r->Mf, &mi, X, &mi, &info);
    if (info != 0) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: dpotrs info %d", info);
        return ISO_ERR_LAPACK;
    }
    /* A = [0 1; -M^-1 K  -M^-1 C] */
    double *A = r->A;
    memset(A, 0, N2 * N2 * sizeof *A);
    for (size_t i = 0; i < m; i++) A[i + N2 * (m + i)] = 1;
    for (size_t c = 0; c < 2 * m; c++)
        for (size_t i = 0; i < m; i++) A[m + i + N2 * c] = -X[i + m * c];
    if ((info = eigen(r)) != 0) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: the eigensolve failed at %g rad/s (%s)", omega,
                info > 0 ? "dlahqr: the QR algorithm did not converge" : "LAPACK refused an argument");
        return ISO_ERR_LAPACK;
    }
    for (size_t j = 0; j < N2; j++) {
        if (lambda_re) lambda_re[j] = r->wr[j];
        if (lambda_im) lambda_im[j] = r->wi[j];
    }
    if (!pt) return ISO_OK;
    double big = 0;
    for (size_t j = 0; j < N2; j++) big = fmax(big, hypot(r->wr[j], r->wi[j]));
    double zero = r->set.zero_tol * big;
    memset(pt, 0, sizeof *pt);
    pt->omega = omega;
    pt->max_re = -INFINITY;
    pt->lag_zeta = pt->lag_freq = pt->lag_share = NAN;
    /* The regressing lag, uncoupled, is at |Omega - w_zeta| and the
     * progressing at Omega + w_zeta (w_zeta = nu Omega at this speed):
     * max(Omega, w_zeta) separates them for any nu (a stiff in-plane rotor,
     * nu > 1 at this speed, has its regressing lag at (nu - 1) Omega, which is
     * above Omega when nu > 2: the window Im < Omega missed it). */
    double wz2 = (d->lag_stiffness + d->hinge_offset * S * W2) / d->inertia;
    double lag_hi = fmax(omega, sqrt(fmax(wz2, 0)));
    for (size_t j = 0; j < N2; j++) {
        double re = r->wr[j], im = r->wi[j], mag = hypot(re, im);
        if (mag <= zero) {
            pt->n_rigid++;
            continue;
        }
        if (re > pt->max_re) {
            pt->max_re = re;
            pt->max_re_im = fabs(im);
        }
        /* any mode: the test is relative to each mode's own |lambda| */
        if (re > r->set.growth_tol * mag) pt->unstable = 1;
        /* the regressing-lag candidates: 0 < Im lambda < max(Omega, w_zeta)
         * (one of each conjugate pair: dgeev puts Im > 0 first) */
        if (!(im > zero && im < lag_hi)) continue;
        double sh = lag_share(r, r->VR + N2 * j, r->VR + N2 * (j + 1));
        double z = -re / mag;
        if (sh >= r->set.lag_share && !(z >= pt->lag_zeta)) {
            pt->lag_zeta = z;
            pt->lag_freq = im;
            pt->lag_share = sh;
        }
    }
    /* No fallback: a mode below lag_share is a structural mode, and its
     * damping is not the lag's (the mode of the largest share, however small,
     * was reported: a gear mode of share 0.000 as the regressing lag). */
    if (pt->max_re == -INFINITY) pt->max_re = NAN;
    if (modes) {
        pt->n_modes = fill_modes(r, zero, modes);
        if (n_modes) *n_modes = pt->n_modes;
    }
    return ISO_OK;
}

void iso_resonance_result_free(iso_resonance_result *out)
{
    if (!out) return;
    free(out->points);
    free(out->modes);
    memset(out, 0, sizeof *out);
}

/* The edge between a stable and an unstable speed by bisection. */
static iso_status edge(iso_resonance *r, double stable, double unstable, double tol, double *at)
{
    iso_resonance_point p;
    while (fabs(unstable - stable) > tol) {
        double mid = 0.5 * (stable + unstable);
        iso_status st = iso_resonance_eigen(r, mid, NULL, NULL, &p);
        if (st != ISO_OK) return st;
        if (p.unstable)
            unstable = mid;
        else
            stable = mid;
    }
    *at = 0.5 * (stable + unstable);
    return ISO_OK;
}

#define OP_POINTS 41

/* The operating range's q-th speed of nop. */
static double op_speed(double lo, double hi, size_t nop, size_t q)
{
    return nop == 1 ? lo : lo + (hi - lo) * (double)q / (double)(nop - 1);
}

iso_status iso_resonance_sweep(iso_resonance *r, const iso_case *c, iso_resonance_result *out)
{
    if (!out) return ISO_ERR_INVALID;
    memset(out, 0, sizeof *out);
    if (!r) return ISO_ERR_INVALID;
    if (!r->ready || !c || !(c->rotor_omega > 0)) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: %s", !r->ready ? "not set up" : "no rotor speed");
        return ISO_ERR_INVALID;
    }
    const iso_resonance_settings *s = &r->set;
    const iso_resonance_def *d = &r->def;
    double W = c->rotor_omega;
    size_t P = s->points;
    out->operating_omega = W;
    out->operating_lo = c->speed_range[0] > 0 ? c->speed_range[0] : W;
    out->operating_hi = c->speed_range[1] > 0 ? c->speed_range[1] : W;
    double lo = out->operating_lo, hi = out->operating_hi;
    size_t nop = hi > lo ? OP_POINTS : 1;
    /* The sweep's points and the operating range's inside the sweep, merged
     * in ascending order: an unstable operating speed is then in a listed
     * range (a band narrower than the sweep's spacing around the operating
     * speed was reported unstable with no range and "no unstable range in
     * the sweep"). */
    out->points = iso_calloc(P + nop, sizeof *out->points);
    out->mode_stride = r->N2;
    out->modes = out->points ? iso_calloc((P + nop) * r->N2, sizeof *out->modes) : NULL;
    if (!out->points || !out->modes) {
        iso_fmt(r->msg, sizeof r->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    out->margin_range = -1;
    out->margin_omega = INFINITY;
    out->operating_lag_zeta = out->operating_lag_zeta_omega = out->operating_lag_freq = NAN;
    double S = d->blade_mass * d->cg_from_hinge;
    out->lag_nu = sqrt((d->lag_stiffness + d->hinge_offset * S * W * W) / (d->inertia * W * W));
    out->eta_omega = s->eta_omega;
    double w_first = W * s->from, w_last = W * s->to;
    iso_status st;
    size_t n = 0, q = 0;
    for (size_t i = 0; i < P; i++) {
        double w = i == P - 1 ? w_last : W * (s->from + (s->to - s->from) * (double)i / (double)(P - 1));
        /* operating speeds strictly between the previous sweep point and this one */
        for (; q < nop; q++) {
            double wo = op_speed(lo, hi, nop, q);
            if (wo >= w * (1 - 1e-12)) break;
            if (wo <= w_first) continue;
            if ((st = eigen_at(r, wo, NULL, NULL, &out->points[n], out->modes + n * r->N2, NULL)) != ISO_OK)
                return st;
            n++;
        }
        /* an operating speed on the sweep point: the same speed once */
        while (q < nop && fabs(op_speed(lo, hi, nop, q) - w) <= 1e-12 * w) q++;
        if ((st = eigen_at(r, w, NULL, NULL, &out->points[n], out->modes + n * r->N2, NULL)) != ISO_OK) return st;
        n++;
    }
    out->n_points = n;
    /* Unstable ranges: runs of unstable points, edges by bisection. */
    double tol = s->edge_tol * W;
    const iso_resonance_point *pts = out->points;
    double unlisted_margin = INFINITY;
    int unlisted_meets = 0, unlisted_bound = 0;
    for (size_t i = 0; i < n;) {
        if (!pts[i].unstable) {
            i++;
            continue;
        }
        size_t j = i;
        while (j + 1 < n && pts[j + 1].unstable) j++;
        if (out->n_ranges == ISO_RESONANCE_MAX_RANGES) {
            /* not listed, but the margin is taken over it too (the nearest
             * range could be past the 16th: the margin read larger) */
            out->ranges_truncated = 1;
            double a = pts[i].omega, b = pts[j].omega;
            if (i > 0 && (st = edge(r, pts[i - 1].omega, pts[i].omega, tol, &a)) != ISO_OK) return st;
            if (j < n - 1 && (st = edge(r, pts[j + 1].omega, pts[j].omega, tol, &b)) != ISO_OK) return st;
            int below = b < lo, above = a > hi;
            double dist = below ? lo - b : above ? a - hi : 0;
            if (dist == 0) unlisted_meets = 1;
            if (dist < unlisted_margin) {
                unlisted_margin = dist;
                unlisted_bound = (below && j == n - 1) || (above && i == 0);
            }
            i = j + 1;
            continue;
        }
        size_t k = out->n_ranges++;
        double peak = -INFINITY, at = NAN;
        for (size_t m = i; m <= j; m++)
            if (pts[m].max_re > peak) peak = pts[m].max_re, at = pts[m].omega;
        out->range_peak[k] = peak;
        out->range_peak_omega[k] = at;
        if (i == 0) {
            out->range_lo[k] = pts[0].omega;
            out->range_lo_open[k] = 1;
        } else if ((st = edge(r, pts[i - 1].omega, pts[i].omega, tol, &out->range_lo[k])) != ISO_OK)
            return st;
        if (j == n - 1) {
            out->range_hi[k] = pts[n - 1].omega;
            out->range_hi_open[k] = 1;
        } else if ((st = edge(r, pts[j + 1].omega, pts[j].omega, tol, &out->range_hi[k])) != ISO_OK)
            return st;
        i = j + 1;
    }
    /* The operating range: least lag damping, unstable there, margin. Its
     * speeds inside the sweep are among the points; those outside are
     * solved here. */
    for (size_t m = 0; m < n + nop; m++) {
        iso_resonance_point p;
        if (m < n) {
            p = pts[m];
            if (p.omega < lo * (1 - 1e-12) || p.omega > hi * (1 + 1e-12)) continue;
        } else {
            double w = op_speed(lo, hi, nop, m - n);
            if (w >= w_first && w <= w_last) continue;
            if ((st = iso_resonance_eigen(r, w, NULL, NULL, &p)) != ISO_OK) return st;
        }
        if (p.unstable) out->unstable_in_operating = 1;
        if (!isnan(p.lag_zeta) && !(p.lag_zeta >= out->operating_lag_zeta)) {
            out->operating_lag_zeta = p.lag_zeta;
            out->operating_lag_zeta_omega = p.omega;
            out->operating_lag_freq = p.lag_freq;
        }
    }
    for (size_t k = 0; k < out->n_ranges; k++) {
        int below = out->range_hi[k] < lo, above = out->range_lo[k] > hi;
        double dist = below ? lo - out->range_hi[k] : above ? out->range_lo[k] - hi : 0;
        if (dist == 0) out->unstable_in_operating = 1;
        if (dist < out->margin_omega) {
            out->margin_omega = dist, out->margin_range = (long)k;
            /* the range's edge toward the operating range is the sweep's end
             * (an operating range outside the sweep): the range may reach
             * nearer, so the distance is only an upper bound */
            out->margin_upper_bound = (below && out->range_hi_open[k]) || (above && out->range_lo_open[k]);
        }
    }
    if (unlisted_meets) out->unstable_in_operating = 1;
    if (unlisted_margin < out->margin_omega) {
        /* the nearest range is past the listed ones: margin_range -1 */
        out->margin_omega = unlisted_margin;
        out->margin_range = -1;
        out->margin_upper_bound = unlisted_bound;
    }
    if (out->unstable_in_operating) {
        out->margin_omega = 0;
        out->margin_upper_bound = 0;
        /* the range that meets the operating range, if one is listed (none:
         * the unstable operating speed is outside the sweep, or past the
         * 16 listed ranges) */
        out->margin_range = -1;
        for (size_t k = 0; k < out->n_ranges; k++)
            if (!(out->range_hi[k] < lo) && !(out->range_lo[k] > hi)) {
                out->margin_range = (long)k;
                break;
            }
    }
    out->ground = r->n_gear > 0;
    return ISO_OK;
}
