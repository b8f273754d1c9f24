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
 * are left out.
 *
 * Floquet (N = 2, or any N >= 2 with the setting method FLOQUET): unknowns
 * x = (q, zeta_0 .. zeta_N-1), each blade's own lag angle in the rotating
 * frame, blade k at azimuth psi_k = Omega t + 2 pi k / N (k = 0 .. N-1),
 * u_k = (cos psi_k, sin psi_k) and u'_k = (-sin psi_k, cos psi_k) its radial
 * and lag (in-plane tangential) directions. Blade k's cg is at (e + b) u_k +
 * b zeta_k u'_k from the hub (linear in zeta), so its in-plane reaction on
 * the hub is -m_b times the acceleration of that point, and the one-blade
 * Lagrangian's lag equation gains the hub acceleration along u'_k:
 *
 *   M q'' + C q' + K q
 *     + S G_h^T sum_k (zeta_k'' u'_k - 2 Omega zeta_k' u_k - Omega^2 zeta_k u'_k) = 0
 *   S u'_k^T G_h q'' + I zeta_k'' + C_zeta zeta_k'
 *     + (K_zeta + e S Omega^2) zeta_k                                            = 0
 *
 * (the blades' m_b G_h q'' is in the upper body's mass, as for Coleman). The
 * coefficients are periodic with T = 2 pi / Omega; the mass matrix
 *
 *   M_t(psi) = [ M                S G_h^T U'(psi) ]    U' = [u'_0 .. u'_N-1]
 *              [ S U'^T G_h       I 1_N           ]
 *
 * is symmetric and factored at every node. The monodromy matrix Phi(T) of
 * y' = A(t) y, y = (x, x'), Phi(0) = 1, is (Q Phi(T/N))^N with Q the blades'
 * permutation (blade k + 1 is blade k a 1/N revolution later); Phi(T/N) is
 * integrated by the 4th-order Magnus method at the 2 Gauss-Legendre nodes of
 * each fixed step, floquet_steps per revolution (monodromy, below). The
 * eigenvalues mu of Phi give the Floquet exponents lambda = ln(mu) / T:
 * Re lambda = ln|mu| / T exactly; Im lambda = arg(mu) / T, the principal
 * value in (-Omega/2, Omega/2] (rotating frame; any k Omega may be added).
 * For N >= 3 the exponents are the Coleman eigenvalues (modulo i Omega)
 * plus the N - 2 reactionless (collective, differential) lag modes of an
 * isolated blade. For N = 1 the centrifugal force is an unbalanced rotating
 * load and the hub is not at rest in equilibrium: refused. */
#include "internal.h"

#include <float.h>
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
void dgetrf_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);
void dgetrs_(const char *trans, const int *n, const int *nrhs, const double *a, const int *lda,
             const int *ipiv, double *b, const int *ldb, int *info);
void dsygv_(const int *itype, const char *jobz, const char *uplo, const int *n, double *a, const int *lda,
            double *b, const int *ldb, double *w, double *work, const int *lwork, int *info);
void dgeqrf_(const int *m, const int *n, double *a, const int *lda, double *tau, double *work, const int *lwork,
             int *info);
/* dorm2r, unblocked: dormqr's string concatenation needs the Fortran run time */
void dorm2r_(const char *side, const char *trans, const int *m, const int *n, const int *k, const double *a,
             const int *lda, const double *tau, double *c, const int *ldc, double *work, int *info);
void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double *alpha,
            const double *a, const int *lda, const double *b, const int *ldb, const double *beta, double *c,
            const int *ldc);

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
    /* Floquet: m = n + N; Phi, the step's propagator and a product (N2 x N2
     * each), the matrix exponential's scratch (5 N2 x N2), the step's Magnus
     * exponent and a commutator (2 N2 x N2), the mass matrix at a node
     * (m x m), [K_t C_t] (m x 2m) */
    int floq;
    double *Phi, *Pst, *Tmp, *Lst, *Kst, *Mt, *Ft;
    /* the rigid-body subspace (N2 x nb, Householder QR by dgeqrf) */
    double *Rb, *Rtau;
    size_t nb;
    int *ipiv;
    size_t ipcap;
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
    s->method = ISO_RESONANCE_AUTO;
    s->floquet_steps = 256;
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
    if (s->method != ISO_RESONANCE_AUTO && s->method != ISO_RESONANCE_COLEMAN && s->method != ISO_RESONANCE_FLOQUET) {
        iso_fmt(msg, ms, "setting method = %d: expected AUTO (0), COLEMAN (1) or FLOQUET (2)", s->method);
        return ISO_ERR_INVALID;
    }
    if (s->floquet_steps < 16 || s->floquet_steps > 1000000) {
        iso_fmt(msg, ms, "setting floquet_steps = %zu: expected 16 to 1000000 (steps per revolution)",
                s->floquet_steps);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

iso_resonance *iso_resonance_create(void) { return iso_calloc(1, sizeof(iso_resonance)); }

void iso_resonance_destroy(iso_resonance *r)
{
    if (!r) return;
    free(r->buf);
    free(r->ipiv);
    free(r);
}

const char *iso_resonance_message(const iso_resonance *r) { return r ? r->msg : ""; }

size_t iso_resonance_size(const iso_resonance *r) { return r && r->ready ? r->m : 0; }

int iso_resonance_is_floquet(const iso_resonance *r) { return r && r->ready ? r->floq : 0; }

static iso_status def_check(iso_resonance *r, const iso_resonance_def *d, int method)
{
    if (d->blades < 2) {
        iso_fmt(r->msg, sizeof r->msg,
                d->blades == 1
                    ? "resonance: 1 blade: a one-bladed rotor's centrifugal force is an unbalanced rotating "
                      "load, so the hub is not at rest in equilibrium and the analysis about rest does not hold "
                      "(at least 2 blades)"
                    : "resonance: %d blades: expected at least 2",
                d->blades);
        return ISO_ERR_INVALID;
    }
    if (d->blades > 1000 && method == ISO_RESONANCE_FLOQUET) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: %d blades: Floquet takes 2 to 1000 (one lag DOF each)", d->blades);
        return ISO_ERR_INVALID;
    }
    if (d->blades < 3 && method == ISO_RESONANCE_COLEMAN) {
        iso_fmt(r->msg, sizeof r->msg,
                "resonance: %d blades: the cyclic lag coordinates (Coleman) need at least 3 "
                "(a two-bladed rotor is not isotropic: use the Floquet method)",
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
    size_t m = n + (r->floq ? (size_t)r->def.blades : 2), N2 = 2 * m;
    /* dgehrd and dorghr: blocked with 64 N2; dtrevc: 3 N2 */
    size_t lwork = 64 * N2 + 64;
    size_t fl = r->floq ? 3 * N2 * N2 + 5 * N2 * N2 + 2 * N2 * N2 + m * m + 2 * m * m + 2 * n * N2 + 2 * n : 0;
    size_t need = 3 * n * n + 2 * n + m * m + 2 * m * m + 2 * N2 * N2 + 4 * N2 + lwork + fl;
    if (r->floq && N2 > r->ipcap) {
        int *ip = iso_realloc(r->ipiv, N2 * sizeof *ip);
        if (!ip) {
            iso_fmt(r->msg, sizeof r->msg, "out of memory");
            return ISO_ERR_NOMEM;
        }
        r->ipiv = ip;
        r->ipcap = N2;
    }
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
    r->Phi = r->Pst = r->Tmp = r->Lst = r->Kst = r->Mt = r->Ft = r->Rb = r->Rtau = NULL;
    if (r->floq) {
        r->Phi = p, p += N2 * N2;
        r->Pst = p, p += N2 * N2;
        r->Tmp = p, p += N2 * N2;
        r->Lst = p, p += 5 * N2 * N2;
        r->Kst = p, p += 2 * N2 * N2;
        r->Mt = p, p += m * m;
        r->Ft = p, p += 2 * m * m;
        r->Rb = p, p += 2 * n * N2;
        r->Rtau = p, p += 2 * n;
    }
    r->nb = 0;
    r->work = p;
    r->lwork = (int)lwork;
    r->n = n;
    r->m = m;
    r->N2 = N2;
    return ISO_OK;
}

static iso_status floq_mass(iso_resonance *r, double psi);

/* Floquet: the structure's rigid-body modes r (K r = 0: omega <= zero_tol
 * omega_max of K r = omega^2 M r) give exact solutions y = (r, 0) and, when
 * C r = 0 too, y = (r t, r), with the blades at rest (a hub at rest or in
 * uniform motion does not move them): an invariant subspace of Phi whose
 * eigenvalues are exactly 1, in Jordan blocks. Left in, the integration's
 * errors split each block by their square root (1e-5 1/s on a free-free
 * aircraft, read as growth); so the subspace is factored out (its
 * orthonormal basis by QR) and Phi's eigenvalues taken on the complement. */
static iso_status floq_rigid(iso_resonance *r)
{
    size_t n = r->n, m = r->m, N2 = r->N2;
    double *Kc = r->X, *Mc = r->X + n * n, *w = r->wr;
    memcpy(Kc, r->Ks, n * n * sizeof *Kc);
    memcpy(Mc, r->Ms, n * n * sizeof *Mc);
    int ni = (int)n, one = 1, info = 0;
    dsygv_(&one, "V", "L", &ni, Kc, &ni, Mc, &ni, w, r->work, &r->lwork, &info);
    if (info != 0) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: Floquet: the structure's eigensolve (dsygv) failed, info %d%s", info,
                info > ni ? ": the mass matrix is not positive definite" : "");
        return info > ni ? ISO_ERR_SINGULAR : ISO_ERR_LAPACK;
    }
    double wmax = fmax(fabs(w[0]), fabs(w[n - 1])), cmax = 0;
    for (size_t i = 0; i < n * n; i++) cmax = fmax(cmax, fabs(r->Cs[i]));
    double z = r->set.zero_tol;
    size_t nb = 0;
    memset(r->Rb, 0, 2 * n * N2 * sizeof *r->Rb);
    for (size_t k = 0; k < n; k++) {
        if (!(fabs(w[k]) <= z * z * wmax)) continue;
        const double *v = Kc + n * k;
        double vn = 0, cr = 0;
        for (size_t i = 0; i < n; i++) vn += fabs(v[i]);
        for (size_t i = 0; i < n; i++) {
            double t = 0;
            for (size_t j = 0; j < n; j++) t += r->Cs[i + n * j] * v[j];
            cr = fmax(cr, fabs(t));
        }
        memcpy(r->Rb + N2 * nb++, v, n * sizeof *v); /* (r, 0) */
        if (cr <= z * cmax * vn) memcpy(r->Rb + N2 * nb++ + m, v, n * sizeof *v); /* (0, r) */
    }
    r->nb = nb;
    if (!nb) return ISO_OK;
    int Ni = (int)N2, bi = (int)nb;
    dgeqrf_(&Ni, &bi, r->Rb, &Ni, r->Rtau, r->work, &r->lwork, &info);
    if (info != 0) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: Floquet: dgeqrf info %d", info);
        return ISO_ERR_LAPACK;
    }
    return ISO_OK;
}

/* The coupled mass matrix, factored (structure matrices and G_h in place). */
static iso_status finish_setup(iso_resonance *r)
{
    if (r->floq) {
        iso_status st = floq_rigid(r);
        if (st != ISO_OK) return st;
        /* M_t(psi) at 64 azimuths over a revolution: positive definite (each
         * stage factors it again and checks) */
        for (int k = 0; k < 64; k++) {
            iso_status st = floq_mass(r, 2 * ISO_PI * k / 64.0);
            if (st != ISO_OK) return st;
        }
        r->ready = 1;
        return ISO_OK;
    }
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
    iso_status st = def_check(r, def, s->method);
    if (st != ISO_OK) return st;
    r->floq = s->method == ISO_RESONANCE_FLOQUET || (s->method == ISO_RESONANCE_AUTO && def->blades < 3);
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
static int eigen_n(iso_resonance *r, size_t size)
{
    int N = (int)size, ilo = 1, ihi = N, info = 0, one = 1, mm = N, mout = 0;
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

/* Floquet: the mass matrix M_t(psi) into r->Mt, Cholesky-factored. */
static iso_status floq_mass(iso_resonance *r, double psi)
{
    size_t n = r->n, m = r->m, N = (size_t)r->def.blades;
    const iso_resonance_def *d = &r->def;
    double S = d->blade_mass * d->cg_from_hinge, *Mt = r->Mt;
    const double *Gx = r->Gh, *Gy = r->Gh + n;
    memset(Mt, 0, m * m * sizeof *Mt);
    for (size_t c = 0; c < n; c++)
        for (size_t i = 0; i < n; i++) Mt[i + m * c] = r->Ms[i + n * c];
    for (size_t k = 0; k < N; k++) {
        double pk = psi + 2 * ISO_PI * (double)k / (double)N, sk = sin(pk), ck = cos(pk);
        size_t z = n + k;
        /* S G_h^T u'_k, u'_k = (-sin, cos) */
        for (size_t i = 0; i < n; i++) Mt[i + m * z] = Mt[z + m * i] = S * (-sk * Gx[i] + ck * Gy[i]);
        Mt[z + m * z] = d->inertia;
    }
    int mi = (int)m, info = 0;
    dpotrf_("L", &mi, Mt, &mi, &info);
    if (info != 0) {
        iso_fmt(r->msg, sizeof r->msg,
                "resonance: the coupled mass matrix (structure and individual blades, Floquet) is not "
                "positive definite at azimuth %.4g rad (dpotrf info %d): the upper body's mass and its inertia "
                "about the hub must include the blades' (N m_b = %g kg at the hub)",
                psi, info, d->blades * d->blade_mass);
        return info > 0 ? ISO_ERR_SINGULAR : ISO_ERR_LAPACK;
    }
    return ISO_OK;
}

/* Floquet: A(psi) of y' = A y at rotor speed W into A (N2 x N2). */
static iso_status floq_A(iso_resonance *r, double psi, double W, double *A)
{
    iso_status st = floq_mass(r, psi);
    if (st != ISO_OK) return st;
    size_t n = r->n, m = r->m, N2 = r->N2, N = (size_t)r->def.blades;
    const iso_resonance_def *d = &r->def;
    double S = d->blade_mass * d->cg_from_hinge;
    const double *Gx = r->Gh, *Gy = r->Gh + n;
    /* Ft = [K_t C_t] (m x 2m) */
    double *Kt = r->Ft, *Ct = r->Ft + m * m;
    memset(r->Ft, 0, 2 * m * m * sizeof *r->Ft);
    for (size_t c = 0; c < n; c++)
        for (size_t i = 0; i < n; i++) {
            Kt[i + m * c] = r->Ks[i + n * c];
            Ct[i + m * c] = r->Cs[i + n * c];
        }
    for (size_t k = 0; k < N; k++) {
        double pk = psi + 2 * ISO_PI * (double)k / (double)N, sk = sin(pk), ck = cos(pk);
        size_t z = n + k;
        for (size_t i = 0; i < n; i++) {
            /* - W^2 S G_h^T u'_k and - 2 W S G_h^T u_k */
            Kt[i + m * z] = -W * W * S * (-sk * Gx[i] + ck * Gy[i]);
            Ct[i + m * z] = -2 * W * S * (ck * Gx[i] + sk * Gy[i]);
        }
        Kt[z + m * z] = d->lag_stiffness + d->hinge_offset * S * W * W;
        Ct[z + m * z] = d->lag_damping;
    }
    int mi = (int)m, nrhs = (int)(2 * m), info = 0;
    dpotrs_("L", &mi, &nrhs, r->Mt, &mi, r->Ft, &mi, &info);
    if (info != 0) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: dpotrs info %d", info);
        return ISO_ERR_LAPACK;
    }
    memset(A, 0, N2 * N2 * sizeof *A);
    for (size_t i = 0; i < m; i++) A[i + N2 * (m + i)] = 1;
    for (size_t c = 0; c < 2 * m; c++)
        for (size_t i = 0; i < m; i++) A[m + i + N2 * c] = -r->Ft[i + m * c];
    return ISO_OK;
}

/* C = A B (k x k, column-major). */
static void mm(size_t k, const double *A, const double *B, double *C)
{
    int ki = (int)k;
    double one = 1, zero = 0;
    dgemm_("N", "N", &ki, &ki, &ki, &one, A, &ki, B, &ki, &zero, C, &ki);
}

/* P = exp(X) (k x k; X is destroyed) by scaling and squaring with the
 * (6, 6) Pade approximant at ||X||_1 <= 1/2 (truncation below 1e-16);
 * w holds 5 k x k scratch matrices. 0, or a dgetrf/dgetrs info. */
static int expm(size_t k, double *X, double *P, double *w, int *ipiv)
{
    static const double c[7] = {1, 1.0 / 2, 5.0 / 44, 1.0 / 66, 1.0 / 792, 1.0 / 15840, 1.0 / 665280};
    size_t kk = k * k;
    double nrm = 0;
    for (size_t j = 0; j < k; j++) {
        double t = 0;
        for (size_t i = 0; i < k; i++) t += fabs(X[i + k * j]);
        nrm = fmax(nrm, t);
    }
    int sq = 0;
    while (nrm > 0.5 && sq < 200) nrm *= 0.5, sq++;
    double f = ldexp(1.0, -sq);
    for (size_t i = 0; i < kk; i++) X[i] *= f;
    double *X2 = w, *X4 = w + kk, *X6 = w + 2 * kk, *U = w + 3 * kk, *V = w + 4 * kk;
    mm(k, X, X, X2);
    mm(k, X2, X2, X4);
    mm(k, X4, X2, X6);
    for (size_t i = 0; i < kk; i++) {
        V[i] = c[3] * X2[i] + c[5] * X4[i]; /* U = X (c1 + c3 X^2 + c5 X^4) */
    }
    for (size_t i = 0; i < k; i++) V[i + k * i] += c[1];
    mm(k, X, V, U);
    for (size_t i = 0; i < kk; i++) V[i] = c[2] * X2[i] + c[4] * X4[i] + c[6] * X6[i];
    for (size_t i = 0; i < k; i++) V[i + k * i] += c[0];
    /* P = (V - U)^-1 (V + U) */
    for (size_t i = 0; i < kk; i++) {
        P[i] = V[i] + U[i];
        X2[i] = V[i] - U[i];
    }
    int ki = (int)k, info = 0;
    dgetrf_(&ki, &ki, X2, &ki, ipiv, &info);
    if (info) return info;
    dgetrs_("N", &ki, &ki, X2, &ki, ipiv, P, &ki, &info);
    if (info) return info;
    for (int q = 0; q < sq; q++) {
        mm(k, P, P, X4);
        memcpy(P, X4, kk * sizeof *P);
    }
    return 0;
}

/* Floquet: the monodromy matrix at rotor speed W, by its N-th root: blade
 * k + 1 is blade k a 1/N revolution later, so A(t + T/N) = Q^T A(t) Q with Q
 * the permutation taking blade k's coordinates (and rates) to blade k + 1's,
 * and Phi(T) = (Q Phi(T/N))^N. r->Phi receives Q Phi(T/N), whose
 * eigenvalues' N-th powers are the multipliers; Phi(T/N) takes
 * ceil(floquet_steps / N) fixed steps of the 4th-order Magnus integrator at
 * the 2-point Gauss-Legendre nodes: a step from t is y_1 = exp(Om) y_0,
 *
 *   Om = (h/2) (A_1 + A_2) + (sqrt(3)/12) h^2 (A_2 A_1 - A_1 A_2),
 *   A_i = A(t + c_i h),  c = 1/2 -+ sqrt(3)/6,
 *
 * exact for constant coefficients, so a stiff structural mode (an isolator
 * of 1000 rad/s against a revolution of 0.5 s) keeps its exact decay rate
 * however long the step; the error comes from the coefficients' variation
 * with azimuth only. */
static iso_status monodromy(iso_resonance *r, double W)
{
    size_t N2 = r->N2, kk = N2 * N2, N = (size_t)r->def.blades, s = (r->set.floquet_steps + N - 1) / N;
    double T = 2 * ISO_PI / W, h = T / (double)(N * s), r3 = sqrt(3.0) / 6;
    const double c[2] = {0.5 - r3, 0.5 + r3};
    double *Phi = r->Phi, *Tmp = r->Tmp, *P = r->Pst, *A1 = r->A, *A2 = r->VR, *Om = r->Kst;
    double *C1 = r->Kst + kk, *w = r->Lst;
    memset(Phi, 0, kk * sizeof *Phi);
    for (size_t i = 0; i < N2; i++) Phi[i + N2 * i] = 1;
    for (size_t j = 0; j < s; j++) {
        iso_status e = floq_A(r, 2 * ISO_PI * ((double)j + c[0]) / (double)(N * s), W, A1);
        if (e == ISO_OK) e = floq_A(r, 2 * ISO_PI * ((double)j + c[1]) / (double)(N * s), W, A2);
        if (e != ISO_OK) return e;
        mm(N2, A2, A1, Om);
        mm(N2, A1, A2, C1);
        double g = 0.5 * r3 * h * h; /* sqrt(3)/12 h^2 */
        for (size_t i = 0; i < kk; i++) Om[i] = 0.5 * h * (A1[i] + A2[i]) + g * (Om[i] - C1[i]);
        int info = expm(N2, Om, P, w, r->ipiv);
        if (info != 0) {
            iso_fmt(r->msg, sizeof r->msg, "resonance: Floquet: the step's matrix exponential failed "
                    "(dgetrf/dgetrs info %d) at %g rad/s", info, W);
            return info > 0 ? ISO_ERR_SINGULAR : ISO_ERR_LAPACK;
        }
        mm(N2, P, Phi, Tmp);
        double *t = Phi;
        Phi = Tmp;
        Tmp = t;
    }
    /* r->Phi = Q Phi(T/N): blade k's rows to blade k + 1's (mod N), q's kept */
    size_t n = r->n, m = r->m;
    for (size_t cc = 0; cc < N2; cc++)
        for (size_t i = 0; i < N2; i++) {
            size_t o = i % m, dst = i;
            if (o >= n) dst = i - o + n + (o - n + 1) % N;
            Tmp[dst + N2 * cc] = Phi[i + N2 * cc];
        }
    if (Tmp != r->Phi) memcpy(r->Phi, Tmp, kk * sizeof *Tmp);
    for (size_t i = 0; i < kk; i++)
        if (!isfinite(r->Phi[i])) {
            iso_fmt(r->msg, sizeof r->msg, "resonance: Floquet: the monodromy matrix at %g rad/s is not finite", W);
            return ISO_ERR_LAPACK;
        }
    return ISO_OK;
}

static int eigen(iso_resonance *r) { return eigen_n(r, r->N2); }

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
        if (r->floq) {
            /* the principal frequency is defined modulo Omega: no damping
             * ratio, and the blades' coordinates are not the cyclic ones */
            md->zeta = md->lag_share = NAN;
            continue;
        }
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
        iso_fmt(r->msg, sizeof r->msg, "resonance: room for %zu modes, %zu needed (twice the coupled size)", modes ? cap : 0,
                r->ready ? r->N2 : 0);
        return ISO_ERR_INVALID;
    }
    size_t k = 0;
    iso_resonance_point p;
    iso_status st = eigen_at(r, omega, NULL, NULL, pt ? pt : &p, modes, &k);
    if (st == ISO_OK && n_modes) *n_modes = k;
    return st;
}

/* A speed's figures from its eigenvalues (Coleman's, or Floquet's
 * exponents): pt cleared for omega, and the zero threshold zero_tol x the
 * largest |lambda| (at least big0): eigenvalues at or under it are the
 * rigid-body modes. */
static double point_init(const iso_resonance *r, double omega, double big0, iso_resonance_point *pt)
{
    double big = big0;
    for (size_t j = 0; j < r->N2; j++) big = fmax(big, hypot(r->wr[j], r->wi[j]));
    memset(pt, 0, sizeof *pt);
    pt->omega = omega;
    pt->max_re = -INFINITY;
    pt->lag_zeta = pt->lag_freq = pt->lag_share = NAN;
    return r->set.zero_tol * big;
}

/* One eigenvalue into pt: 0 for a rigid-body mode (counted), else 1 with
 * max_re and the stability test updated (relative to each mode's own
 * |lambda|). */
static int point_mode(const iso_resonance *r, iso_resonance_point *pt, double re, double im, double zero)
{
    double mag = hypot(re, im);
    if (mag <= zero) {
        pt->n_rigid++;
        return 0;
    }
    if (re > pt->max_re) {
        pt->max_re = re;
        pt->max_re_im = fabs(im);
    }
    if (re > r->set.growth_tol * mag) pt->unstable = 1;
    return 1;
}

/* Floquet: the exponents at omega (ready, omega checked) and the summary:
 * max Re lambda, unstable by the same growth_tol and zero_tol rules as
 * Coleman on the principal exponents (|lambda| with |Im| <= Omega/2: the
 * test is at least as strict), no regressing-lag damping ratio. zero_tol is
 * relative to max(max |lambda|, Omega): the principal values have no
 * structural frequencies to scale it. */
static iso_status floquet_at(iso_resonance *r, double omega, double *lambda_re, double *lambda_im,
                             iso_resonance_point *pt, iso_resonance_mode *modes, size_t *n_modes)
{
    size_t N2 = r->N2;
    iso_status st = monodromy(r, omega);
    if (st != ISO_OK) return st;
    /* the rigid subspace's exact eigenvalues 1; the rest from Q^T Phi Q's
     * trailing block (Q = [basis, complement], orthogonal) */
    size_t nb = r->nb, nr = N2 - nb;
    int info = 0;
    if (nb) {
        int Ni = (int)N2, bi = (int)nb;
        memcpy(r->Tmp, r->Phi, N2 * N2 * sizeof *r->Tmp);
        dorm2r_("L", "T", &Ni, &Ni, &bi, r->Rb, &Ni, r->Rtau, r->Tmp, &Ni, r->work, &info);
        if (info == 0) dorm2r_("R", "N", &Ni, &Ni, &bi, r->Rb, &Ni, r->Rtau, r->Tmp, &Ni, r->work, &info);
        if (info != 0) {
            iso_fmt(r->msg, sizeof r->msg, "resonance: Floquet: dorm2r info %d", info);
            return ISO_ERR_LAPACK;
        }
        for (size_t c = 0; c < nr; c++)
            for (size_t i = 0; i < nr; i++) r->A[i + nr * c] = r->Tmp[nb + i + N2 * (nb + c)];
    } else
        memcpy(r->A, r->Phi, N2 * N2 * sizeof *r->A);
    if ((info = eigen_n(r, nr)) == 0)
        for (size_t j = nr; j < N2; j++) r->wr[j] = 1, r->wi[j] = 0;
    if (info != 0) {
        iso_fmt(r->msg, sizeof r->msg, "resonance: the monodromy matrix's eigensolve failed at %g rad/s (%s)", omega,
                info > 0 ? "dlahqr: the QR algorithm did not converge" : "LAPACK refused an argument");
        return ISO_ERR_LAPACK;
    }
    /* mu = mu_1^N, mu_1 an eigenvalue of Q Phi(T/N): lambda = N ln(mu_1) / T,
     * Im reduced to the principal value in (-Omega/2, Omega/2] */
    double T = 2 * ISO_PI / omega, Nb = (double)r->def.blades;
    for (size_t j = 0; j < N2; j++) {
        double a = r->wr[j], b = r->wi[j], mu = fmax(hypot(a, b), DBL_MIN);
        r->wr[j] = Nb * log(mu) / T;
        /* a real negative mu_1: arg pi (atan2 of -0 would give -pi) */
        double arg = b == 0 ? (a < 0 ? ISO_PI : 0) : atan2(b, a), ph = fmod(Nb * arg, 2 * ISO_PI);
        if (ph > ISO_PI) ph -= 2 * ISO_PI;
        if (ph <= -ISO_PI) ph += 2 * ISO_PI;
        r->wi[j] = ph / T;
        if (lambda_re) lambda_re[j] = r->wr[j];
        if (lambda_im) lambda_im[j] = r->wi[j];
    }
    if (!pt) return ISO_OK;
    double zero = point_init(r, omega, omega, pt);
    for (size_t j = 0; j < N2; j++) (void)point_mode(r, pt, r->wr[j], r->wi[j], zero);
    if (pt->max_re == -INFINITY) pt->max_re = NAN;
    if (modes) {
        pt->n_modes = fill_modes(r, zero, modes);
        if (n_modes) *n_modes = pt->n_modes;
    }
    return ISO_OK;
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
    if (r->floq) return floquet_at(r, omega, lambda_re, lambda_im, pt, modes, n_modes);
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
    double zero = point_init(r, omega, 0, pt);
    /* The regressing lag, uncoupled, is at |Omega - w_zeta| and the
     * progressing at Omega + w_zeta (w_zeta = nu Omega at this speed):
     * max(Omega, w_zeta) separates them for any nu (a stiff in-plane rotor,
     * nu > 1 at this speed, has its regressing lag at (nu - 1) Omega, which is
     * above Omega when nu > 2: the window Im < Omega missed it). */
    double wz2 = (d->lag_stiffness + d->hinge_offset * S * W2) / d->inertia;
    double lag_hi = fmax(omega, sqrt(fmax(wz2, 0)));
    for (size_t j = 0; j < N2; j++) {
        double re = r->wr[j], im = r->wi[j];
        if (!point_mode(r, pt, re, im, zero)) continue;
        /* the regressing-lag candidates: 0 < Im lambda < max(Omega, w_zeta)
         * (one of each conjugate pair: dgeev puts Im > 0 first) */
        if (!(im > zero && im < lag_hi)) continue;
        double sh = lag_share(r, r->VR + N2 * j, r->VR + N2 * (j + 1));
        double z = -re / hypot(re, im);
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
    out->operating_max_re = out->operating_max_re_omega = NAN;
    out->floquet = r->floq;
    out->floquet_steps = s->floquet_steps;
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
    /* The operating range wholly past an end of the sweep: between the two
     * nothing was swept, so a range found on that side may have a nearer
     * one in the gap, and its distance is only an upper bound. */
    int gap_below = w_last < lo * (1 - 1e-12), gap_above = w_first > hi * (1 + 1e-12);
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
                unlisted_bound = (below && (j == n - 1 || gap_below)) || (above && (i == 0 || gap_above));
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
        if (!isnan(p.max_re) && !(p.max_re <= out->operating_max_re)) {
            out->operating_max_re = p.max_re;
            out->operating_max_re_omega = p.omega;
        }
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
            out->margin_upper_bound = (below && (out->range_hi_open[k] || gap_below)) ||
                                      (above && (out->range_lo_open[k] || gap_above));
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
