/* iso_solver: modes (K v = omega^2 M v), steady-state response by direct LU
 * and by modal superposition, effectivity against the unisolated aircraft. */
#include "internal.h"
#include "lapack.h"

#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

void iso_analysis_settings_default(iso_analysis_settings *s)
{
    s->rigid_mode_tol = 1e-9;
    s->strain_tol = 1e-4;
    s->min_mode_ratio = 1e-12;
    s->proportional_tol = 1e-9;
    s->excitation_tol = 1e-12;
    s->effectivity_max = 1e12;
    s->tr_figures = 1;
    s->length_unit = "m";
    s->length_factor = 1;
    s->absorber_mode_fraction = 0.9;
}

iso_status iso_analysis_settings_validate(const iso_analysis_settings *s, char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0; /* no stale text on success, as the other validators */
    if (!s) {
        iso_fmt(msg, ms, "settings are NULL");
        return ISO_ERR_INVALID;
    }
    struct {
        const char *name;
        double v, lo, hi;
    } f[] = {{"rigid_mode_tol", s->rigid_mode_tol, 0, 1e-2},
             {"strain_tol", s->strain_tol, 0, 1 - 1e-16},
             {"min_mode_ratio", s->min_mode_ratio, 0, 1e-2},
             {"proportional_tol", s->proportional_tol, 0, 1},
             {"excitation_tol", s->excitation_tol, 0, 1},
             {"effectivity_max", s->effectivity_max, 1, INFINITY},
             {"length_factor", s->length_factor, 0, INFINITY},
             {"absorber_mode_fraction", s->absorber_mode_fraction, 0.5, 1}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!(f[i].v > f[i].lo) || !(f[i].v <= f[i].hi) || isnan(f[i].v)) {
            iso_fmt(msg, ms, "setting %s = %g is out of range (%g, %g]", f[i].name, f[i].v,
                    f[i].lo, f[i].hi);
            return ISO_ERR_INVALID;
        }
    if (!s->length_unit) {
        iso_fmt(msg, ms, "setting length_unit is NULL");
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

void iso_solver_destroy(iso_solver *s)
{
    if (!s) return;
    free(s->lambda);
    free(s->Phi);
    free(s->modal_c);
    free(s->modal_k);
    free(s->load);
    free(s->pole_of);
    free(s->pole_lam);
    free(s->pole_c);
    free(s->pole_k);
    free(s->pole_ar);
    free(s->pole_ai);
    iso_frf_free(&s->frf);
    free(s->work);
    free(s->Mc);
    free(s);
}

const char *iso_solver_message(const iso_solver *s) { return s ? s->msg : ""; }

/* Kinetic energy of mode phi per direction, summed over both bodies, using
 * each body's own diagonal mass terms. */
static void mode_energy(const iso_model *m, const double *phi, double e[ISO_NDIR])
{
    size_t n = m->n;
    for (int d = 0; d < ISO_NDIR; d++) e[d] = 0;
    for (int b = 0; b < 2; b++)
        for (int d = 0; d < ISO_NDIR; d++) {
            size_t i = (size_t)b * ISO_BODY_DOF + (size_t)d;
            e[d] += m->M[i + n * i] * phi[i] * phi[i];
        }
}

static int argmax6(const double e[ISO_NDIR])
{
    int k = 0;
    for (int d = 1; d < ISO_NDIR; d++)
        if (e[d] > e[k]) k = d;
    return k;
}

/* The load column that drives direction d: one combined load, or the unit
 * hub force of the 1968 convention. */
static int load_index(const iso_solver *s, int d)
{
    return s->nload == 1 ? 0 : iso_load_of_dir[d];
}

static iso_status solver_fail(iso_solver *s, iso_status st, iso_status *status, char *msg,
                              size_t ms)
{
    if (status) *status = st;
    if (msg && s) iso_fmt(msg, ms, "%s", s->msg);
    iso_solver_destroy(s);
    return st;
}

/* ------------------------------------------------------------------------ */
/* Mechanisms: zero-frequency modes beyond the six rigid-body modes.         */
/*                                                                          */
/* Every mechanism is a relative motion of the two bodies: K q = 0 needs     */
/* t_i . q = 0 for every element row t_i = g_a,i - g_b,i and z3 = 0 for every */
/* dual bar (K3 > 0), so the zero space is the six rigid-body motions of the */
/* whole aircraft plus the relative motions no element resists. The rigid    */
/* motions are projected out, and what is left is read as the motion of the */
/* upper body R relative to the lower body F, at the aircraft cg O:          */
/*   dw = w_R - w_F,                                                         */
/*   du = (u_R + w_R x (O - c_R)) - (u_F + w_F x (O - c_F)).                  */
/* A rigid motion gives dw = 0, du = 0. Rotations are weighed against        */
/* translations with the aircraft's radius of gyration L (rows L dw).        */
/* Names come from the subspace, not from one basis vector: its rotational */
/* part (the span of dw) names roll/pitch/yaw, and the mechanisms with      */
/* dw = 0 (pure translations, the same at every point) name x/y/z; each     */
/* 3-space is aligned with the nearest axes.                                 */

typedef struct {
    size_t count;
    int dir[ISO_NDIR];              /* ISO_X..ISO_YAW, ascending */
    double v[ISO_NDIR][3];          /* unit translation direction, or rotation axis */
    double purity[ISO_NDIR];        /* (v . e_dir)^2 */
    double axis_point[ISO_NDIR][3]; /* rotations: a point on the axis (datum frame, m) */
} mech_set;

static void mat_vec(const double *A, const double *x, double *y, size_t n)
{
    for (size_t i = 0; i < n; i++) y[i] = 0;
    for (size_t c = 0; c < n; c++)
        for (size_t i = 0; i < n; i++) y[i] += A[i + n * c] * x[c];
}

static double dot_n(const double *a, const double *b, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) s += a[i] * b[i];
    return s;
}

/* Symmetric k x k eigenproblem (k <= 6), ascending; A becomes the vectors. */
static int eig_small(int k, double *A, double *w)
{
    double work[18 * ISO_NDIR];
    int lwork = 18 * ISO_NDIR, info = 0;
    dsyev_("V", "U", &k, A, &k, w, work, &lwork, &info);
    return info;
}

/* Align a k-dimensional subspace of R^3 (orthonormal columns B, 3 x k) with
 * the axes: take the axis nearest the subspace (largest diagonal of the
 * projector P = B B^T, P_aa = |P e_a|^2), use v = P e_a / |P e_a| as the
 * basis vector, deflate P -= v v^T, repeat. Exact when the subspace is
 * spanned by axes. */
static void align_axes(const double *B, int k, int axis[3], double v[3][3], double purity[3])
{
    double P[9];
    int used[3] = {0, 0, 0};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            P[r + 3 * c] = 0;
            for (int j = 0; j < k; j++) P[r + 3 * c] += B[r + 3 * j] * B[c + 3 * j];
        }
    for (int i = 0; i < k; i++) {
        int a = -1;
        for (int b = 0; b < 3; b++)
            if (!used[b] && (a < 0 || P[b + 3 * b] > P[a + 3 * a])) a = b;
        double nrm = sqrt(fmax(P[a + 3 * a], 1e-300));
        for (int r = 0; r < 3; r++) v[i][r] = P[r + 3 * a] / nrm;
        purity[i] = P[a + 3 * a];
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) P[r + 3 * c] -= v[i][r] * v[i][c];
        used[a] = 1;
        axis[i] = a;
    }
}

static void relative_motion(const iso_model *m, const double O[3], const double *q, double d[6])
{
    const double *cR = m->def.upper.cg, *cF = m->def.lower.cg;
    double pR[3], pF[3], aR[3], aF[3];
    for (int k = 0; k < 3; k++) {
        pR[k] = O[k] - cR[k];
        pF[k] = O[k] - cF[k];
    }
    iso_cross(q + 3, pR, aR);
    iso_cross(q + 9, pF, aF);
    for (int k = 0; k < 3; k++) {
        d[k] = (q[k] + aR[k]) - (q[6 + k] + aF[k]);
        d[3 + k] = q[3 + k] - q[9 + k];
    }
}

/* Phi: n x n M-orthonormal modes, the nr zero modes first. Workspace: R
 * (6 n), Z (n nr), t (n). */
static iso_status mechanisms_from_modes(const iso_model *m, const double *Phi, size_t nr,
                                        double *R, double *Z, double *t, mech_set *out)
{
    size_t n = m->n;
    memset(out, 0, sizeof *out);
    if (nr <= ISO_BODY_DOF) return ISO_OK;
    size_t p = nr - ISO_BODY_DOF;
    if (p > ISO_NDIR) p = ISO_NDIR;
    const iso_body *S = &m->def.reference;
    const double *O = S->cg;
    double L = iso_body_gyration(S);

    /* Rigid motions of the whole aircraft, unit translation or rotation about
     * O: u_B = u + w x (c_B - O), w_B = w, z3 = 0; then M-orthonormalised
     * (Gram-Schmidt, twice). */
    memset(R, 0, 6 * n * sizeof *R);
    const double *cg[2] = {m->def.upper.cg, m->def.lower.cg};
    for (int j = 0; j < 6; j++) {
        double u[3] = {0, 0, 0}, w[3] = {0, 0, 0}, pc[3], wxp[3];
        if (j < 3)
            u[j] = 1;
        else
            w[j - 3] = 1;
        for (int b = 0; b < 2; b++) {
            for (int k = 0; k < 3; k++) pc[k] = cg[b][k] - O[k];
            iso_cross(w, pc, wxp);
            for (int k = 0; k < 3; k++) {
                R[(size_t)j * n + (size_t)b * ISO_BODY_DOF + k] = u[k] + wxp[k];
                R[(size_t)j * n + (size_t)b * ISO_BODY_DOF + 3 + k] = w[k];
            }
        }
    }
    for (int j = 0; j < 6; j++) {
        double *rj = R + (size_t)j * n;
        for (int pass = 0; pass < 2; pass++) {
            mat_vec(m->M, rj, t, n);
            for (int i = 0; i < j; i++) {
                double c = dot_n(R + (size_t)i * n, t, n);
                for (size_t k = 0; k < n; k++) rj[k] -= c * R[(size_t)i * n + k];
            }
        }
        mat_vec(m->M, rj, t, n);
        double nr2 = sqrt(dot_n(rj, t, n));
        for (size_t k = 0; k < n; k++) rj[k] /= nr2;
    }
    /* Z = (I - R R^T M) Phi_0: the zero modes without their rigid part. */
    for (size_t c = 0; c < nr; c++) {
        double *z = Z + c * n;
        memcpy(z, Phi + c * n, n * sizeof *z);
        for (int pass = 0; pass < 2; pass++) {
            mat_vec(m->M, z, t, n);
            for (int j = 0; j < 6; j++) {
                double a = dot_n(R + (size_t)j * n, t, n);
                for (size_t k = 0; k < n; k++) z[k] -= a * R[(size_t)j * n + k];
            }
        }
    }
    /* G = S S^T with S = diag(1, 1, 1, L, L, L) D Z: its p leading
     * eigenvectors span the free relative motions (scaled). */
    double G[36] = {0}, g[6];
    for (size_t c = 0; c < nr; c++) {
        double d[6];
        relative_motion(m, O, Z + c * n, d);
        for (int k = 3; k < 6; k++) d[k] *= L;
        for (int r = 0; r < 6; r++)
            for (int k = 0; k < 6; k++) G[r + 6 * k] += d[r] * d[k];
    }
    if (eig_small(6, G, g) != 0) return ISO_ERR_LAPACK;
    const double *V = G + 6 * (6 - p); /* 6 x p, orthonormal */
    int pi = (int)p;

    /* Rotational part W = rows 3..5 of V: rank pr = number of rotational
     * mechanisms; W W^T = U diag(mu) U^T gives their axes. */
    double WWt[9], mu[3], WtW[36], nu[6];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            WWt[r + 3 * c] = 0;
            for (int j = 0; j < pi; j++) WWt[r + 3 * c] += V[3 + r + 6 * j] * V[3 + c + 6 * j];
        }
    if (eig_small(3, WWt, mu) != 0) return ISO_ERR_LAPACK;
    const double rot_tol = 1e-8; /* on sigma^2 of unit columns */
    int pr = 0;
    for (int k = 0; k < 3; k++) pr += mu[k] > rot_tol;
    if (pr > pi) pr = pi;
    if (pi - pr > 3) pr = pi - 3; /* at most three pure translations */
    int pt = pi - pr;
    const double *Urot = WWt + 3 * (3 - pr);
    /* Pure translations: V c for c in the null space of W (the pt smallest
     * eigenvectors of W^T W). */
    for (int r = 0; r < pi; r++)
        for (int c = 0; c < pi; c++) {
            WtW[r + pi * c] = 0;
            for (int k = 0; k < 3; k++) WtW[r + pi * c] += V[3 + k + 6 * r] * V[3 + k + 6 * c];
        }
    if (eig_small(pi, WtW, nu) != 0) return ISO_ERR_LAPACK;
    double Btr[9] = {0};
    for (int j = 0; j < pt; j++) {
        double *b = Btr + 3 * j;
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < pi; c++) b[k] += V[k + 6 * c] * WtW[c + pi * j];
        for (int i = 0; i < j; i++) {
            double a = b[0] * Btr[3 * i] + b[1] * Btr[3 * i + 1] + b[2] * Btr[3 * i + 2];
            for (int k = 0; k < 3; k++) b[k] -= a * Btr[3 * i + k];
        }
        double nb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
        for (int k = 0; k < 3; k++) b[k] /= nb;
    }
    int axis[3];
    double v[3][3], pur[3];
    size_t cnt = 0;
    align_axes(Btr, pt, axis, v, pur);
    for (int i = 0; i < pt; i++, cnt++) {
        out->dir[cnt] = axis[i];
        memcpy(out->v[cnt], v[i], sizeof v[i]);
        out->purity[cnt] = pur[i];
    }
    align_axes(Urot, pr, axis, v, pur);
    for (int i = 0; i < pr; i++, cnt++) {
        out->dir[cnt] = 3 + axis[i];
        memcpy(out->v[cnt], v[i], sizeof v[i]);
        out->purity[cnt] = pur[i];
        /* The mechanism with rotation r = v_i and least translation: c =
         * W^T U diag(1/mu) U^T (L r), delta = V c (min-norm, so orthogonal to
         * the pure translations). Its axis passes through
         * A = O + (dw x du_O) / |dw|^2. */
        double y[3] = {0, 0, 0}, c[6] = {0}, dl[6] = {0};
        for (int k = 0; k < pr; k++) {
            const double *uk = Urot + 3 * k;
            double a = L * (uk[0] * v[i][0] + uk[1] * v[i][1] + uk[2] * v[i][2]) / mu[3 - pr + k];
            for (int r = 0; r < 3; r++) y[r] += a * uk[r];
        }
        for (int j = 0; j < pi; j++)
            for (int r = 0; r < 3; r++) c[j] += V[3 + r + 6 * j] * y[r];
        for (int r = 0; r < 6; r++)
            for (int j = 0; j < pi; j++) dl[r] += V[r + 6 * j] * c[j];
        double dw[3] = {dl[3] / L, dl[4] / L, dl[5] / L}, wxu[3];
        iso_cross(dw, dl, wxu);
        double w2 = iso_dot3(dw, dw);
        for (int k = 0; k < 3; k++) out->axis_point[cnt][k] = O[k] + wxu[k] / w2;
    }
    /* Rounding noise (1e-17 m) would print as coordinates: clear it. */
    double span = L + sqrt(iso_dot3(O, O));
    for (size_t i = 0; i < cnt; i++)
        for (int k = 0; k < 3; k++) {
            if (fabs(out->v[i][k]) < 1e-9) out->v[i][k] = 0;
            if (fabs(out->axis_point[i][k]) < 1e-9 * span) out->axis_point[i][k] = 0;
        }
    out->count = cnt;
    /* Ascending directions. */
    for (size_t i = 1; i < cnt; i++)
        for (size_t j = i; j > 0 && out->dir[j] < out->dir[j - 1]; j--) {
            int td = out->dir[j];
            out->dir[j] = out->dir[j - 1];
            out->dir[j - 1] = td;
            double tv[3], ta[3], tp = out->purity[j];
            memcpy(tv, out->v[j], sizeof tv);
            memcpy(ta, out->axis_point[j], sizeof ta);
            memcpy(out->v[j], out->v[j - 1], sizeof tv);
            memcpy(out->axis_point[j], out->axis_point[j - 1], sizeof ta);
            out->purity[j] = out->purity[j - 1];
            memcpy(out->v[j - 1], tv, sizeof tv);
            memcpy(out->axis_point[j - 1], ta, sizeof ta);
            out->purity[j - 1] = tp;
        }
    return ISO_OK;
}

static void cat(char *buf, size_t size, size_t *len, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static void cat(char *buf, size_t size, size_t *len, const char *fmt, ...)
{
    if (*len >= size) return;
    va_list ap;
    va_start(ap, fmt);
    iso_vfmt(buf + *len, size - *len, fmt, ap);
    va_end(ap);
    *len += strlen(buf + *len);
}

static int nearest_axis(const double v[3])
{
    int a = 0;
    for (int k = 1; k < 3; k++)
        if (fabs(v[k]) > fabs(v[a])) a = k;
    return a;
}

/* The explanation: which relative motions are free and what would restrain
 * each. An element restrains a relative motion (du at O, dw) when its row
 * t = g_a - g_b has a non-zero product with it, i.e. when e . (du + dw x (P -
 * O)) != 0: for a translation along v, any element with e . v != 0; for a
 * rotation about an axis through A, a spring along r x (P - A) at a point P
 * off the axis. */
static void mechanism_message(const iso_model *m, const mech_set *ms, const iso_analysis_settings *set, char *buf,
                              size_t size)
{
    const char *lu = set->length_unit;
    const double lf = set->length_factor;
    static const char *const ax[3] = {"x", "y", "z"};
    size_t len = 0;
    buf[0] = 0;
    cat(buf, size, &len,
        "the model has %zu mechanism%s (zero-frequency modes beyond the six rigid-body modes of "
        "the whole aircraft): the upper body can move relative to the lower in ",
        ms->count, ms->count == 1 ? "" : "s");
    for (size_t i = 0; i < ms->count; i++)
        cat(buf, size, &len, "%s%s", i == 0 ? "" : (i + 1 == ms->count ? " and " : ", "),
            iso_direction_name(ms->dir[i]));
    cat(buf, size, &len, " and no isolator resists it; to restrain ");
    for (size_t i = 0; i < ms->count; i++) {
        const double *v = ms->v[i];
        cat(buf, size, &len, "%s%s", i ? "; " : "", iso_direction_name(ms->dir[i]));
        int pure = ms->purity[i] >= 0.999;
        if (!pure)
            cat(buf, size, &len, " (%s (%.3g, %.3g, %.3g))", ms->dir[i] < 3 ? "along" : "about",
                v[0], v[1], v[2]);
        if (ms->dir[i] < 3) {
            int a = ms->dir[i];
            if (pure)
                cat(buf, size, &len, ", add a spring along %s (%s)", ax[a],
                    a == ISO_Z ? "a vertical mount" : "an in-plane mount");
            else
                cat(buf, size, &len, ", add a spring with a component along (%.3g, %.3g, %.3g)",
                    v[0], v[1], v[2]);
            continue;
        }
        /* Rotation about v through A. A spring along d at a point offset
         * from the axis along u = d x v / |d x v| resists it: its lever is
         * v x (L u) = L (d - v (v . d)), which has a component along d. d is
         * the axis direction most nearly perpendicular to v, preferring z
         * (a vertical mount) and never a translation that is itself free:
         * a spring along a free translation at one point only turns the
         * rotation into one about that point (a single y spring at a bar's
         * point leaves y and roll free together). */
        const double *A = ms->axis_point[i];
        int dsel = -1, also_free = 0;
        for (int pass = 0; pass < 2 && dsel < 0; pass++) {
            double dbest = 2;
            for (int k = 2; k >= 0; k--) {
                int free_t = 0;
                for (size_t q = 0; q < ms->count; q++) free_t |= ms->dir[q] == k;
                double c = fabs(v[k]);
                if ((free_t && pass == 0) || c > 0.7) continue;
                if (c < dbest - 1e-9) {
                    dbest = c;
                    dsel = k;
                    also_free = free_t;
                }
            }
        }
        cat(buf, size, &len, " (about the axis through (%.3g, %.3g, %.3g) %s)", A[0] / lf, A[1] / lf, A[2] / lf, lu);
        if (dsel < 0) {
            cat(buf, size, &len, ", add springs off that axis");
            continue;
        }
        double d[3] = {0, 0, 0}, u[3];
        d[dsel] = 1;
        iso_cross(d, v, u);
        double un = sqrt(iso_dot3(u, u));
        for (int k = 0; k < 3; k++) u[k] /= un;
        /* An isolator's point already offset along u, else the farthest
         * isolator point from the axis (or the bodies' cg distance) as the
         * scale of the offset to give. */
        double span = 0, sbest = 0;
        size_t eb = 0;
        for (size_t e = 0; e < m->n_el; e++) {
            double pa[3];
            for (int k = 0; k < 3; k++) pa[k] = m->el[e].point[k] - A[k];
            span = fmax(span, sqrt(iso_dot3(pa, pa)));
            double sp = iso_dot3(pa, u);
            if (fabs(sp) > fabs(sbest)) {
                sbest = sp;
                eb = e;
            }
        }
        double dc[3], cgd;
        for (int k = 0; k < 3; k++) dc[k] = m->def.upper.cg[k] - m->def.lower.cg[k];
        cgd = sqrt(iso_dot3(dc, dc));
        double scale = fmax(span, cgd);
        if (!(span > 1e-6 * scale)) span = cgd;
        int ua = nearest_axis(u);
        const char *pair = also_free ? " (a pair also restrains the translation along it)" : "";
        if (!also_free && fabs(sbest) > 1e-3 * fmax(scale, 1e-300)) {
            const char *nm = m->el[eb].name[0] ? m->el[eb].name : "(unnamed)";
            cat(buf, size, &len, ", add a spring along %s off that axis, e.g. at element %zu (%s), %.3g %s from it along %s",
                ax[dsel], eb, nm, fabs(sbest) / lf, lu, ax[ua]);
        } else if (span > 0) {
            cat(buf, size, &len, ", add springs along %s offset from that axis along %s, e.g. a pair at %s = +-%.3g %s "
                "from it%s", ax[dsel], ax[ua], ax[ua], span / lf, lu, pair);
        } else {
            cat(buf, size, &len, ", add springs along %s offset from that axis along %s%s", ax[dsel], ax[ua], pair);
        }
    }
}

int iso_heavy_bar_note(const iso_model *m, char *buf, size_t bs)
{
    /* Each body is positive definite (the reader checks it), so what spoils
     * the assembled M is a bar whose mass terms dwarf the bodies: its
     * relative-motion mass M (rho^2 + j) and M ((1 - rho)^2 + j) enter with
     * an off-diagonal that nearly cancels them, and rounding leaves too few
     * digits of the bodies. Name the largest against the lighter body. */
    double mb = fmin(m->def.upper.mass, m->def.lower.mass), big = 0;
    size_t eb = 0;
    if (bs) buf[0] = 0;
    for (size_t e = 0; e < m->n_el; e++) {
        const iso_element *el = &m->el[e];
        if (el->kind == ISO_ELEMENT_SPRING) continue;
        double r = el->rho, a = el->mass * (fmax(r * r, (1 - r) * (1 - r)) + el->j);
        if (a > big) big = a, eb = e;
    }
    if (!(big > 1e6 * mb)) return 0;
    iso_fmt(buf, bs,
            "bar \"%s\" adds M (rho^2 + j) = %.3g kg, %.3g times the lighter body's mass, and rounding "
            "loses the bodies beside it; check its j (or I0), rho and mass",
            m->el[eb].name[0] ? m->el[eb].name : "(unnamed)", big, big / mb);
    return 1;
}

void iso_mass_not_pd_message(const iso_model *m, const char *prefix, int info, char *msg, size_t ms)
{
    char note[300];
    if (iso_heavy_bar_note(m, note, sizeof note))
        iso_fmt(msg, ms, "%sthe assembled mass matrix is not numerically positive definite (dsygv info %d): %s",
                prefix, info, note);
    else
        iso_fmt(msg, ms, "%sthe assembled mass matrix is not positive definite (dsygv info %d)", prefix, info);
}

double iso_model_strain(const void *mv, const double *q)
{
    const iso_model *m = mv;
    const iso_body *S = &m->def.reference;
    double L = iso_body_gyration(S);
    size_t n = m->n;
    double size2 = 0, smax = 0;
    for (size_t i = 0; i < n; i++) {
        int rot = i < 2 * ISO_BODY_DOF && i % ISO_BODY_DOF >= 3;
        size2 += (rot ? L * L : 1.0) * q[i] * q[i];
    }
    for (size_t e = 0; e < m->n_el; e++) {
        const iso_element *el = &m->el[e];
        double ga[6], gb[6], d = 0;
        /* stretch = G(P - c_R, e) q_R - G(P - c_F, e) q_F; a dual bar's K3
         * stretches by z3 */
        iso_element_rows(el, m->def.upper.cg, m->def.lower.cg, ga, gb);
        for (int k = 0; k < 6; k++) d += ga[k] * q[k] - gb[k] * q[ISO_BODY_DOF + k];
        if (el->k > 0) smax = fmax(smax, fabs(d));
        if (el->kind == ISO_ELEMENT_DUAL_BAR && el->k3 > 0) smax = fmax(smax, fabs(q[m->dual_dof[e]]));
    }
    return size2 > 0 ? smax / sqrt(size2) : 0;
}

/* Why strain and not lambda alone: lambda / lambda_max measures a mode
 * against the stiffest one, so a near-rigid link (K 1e15 N/m) beside
 * 1e6 N/m mounts puts the mounts' modes at 2e-10 of lambda_max, and a bar of
 * j = 1e7 its modes at 3e-11; by lambda alone they were "mechanisms" that "no
 * isolator resists". Geometry tells them apart: rigid-body modes and
 * mechanisms stretch no element (1e-7 of their motion at most in those
 * cases), real modes stretch one by 1e-2 or more. An elastic mode below
 * min_ratio lambda_max is refused (*spread = 1): dsygv's error, about
 * eps lambda_max, would be over 1e-4 of it; and rigid and elastic modes
 * below tol that mix (*spread = 2) cannot be counted. */
size_t iso_zero_modes(const double *lambda, const double *Phi, size_t n, double tol,
                      double strain_tol, double min_ratio,
                      double (*strain)(const void *ctx, const double *phi), const void *ctx,
                      int *spread)
{
    double lmax = fabs(lambda[n - 1]);
    size_t nr = 0;
    *spread = 0;
    while (nr < n && fabs(lambda[nr]) <= tol * lmax && strain(ctx, Phi + nr * n) <= strain_tol) nr++;
    for (size_t r = nr; r < n && fabs(lambda[r]) <= tol * lmax; r++)
        if (strain(ctx, Phi + r * n) <= strain_tol) *spread = 2;
    if (!*spread && nr < n && !(lambda[nr] >= min_ratio * lmax)) *spread = 1;
    return nr;
}

void iso_spread_message(int spread, const double *lambda, size_t n, size_t nr, double tol,
                        double min_ratio, char *msg, size_t ms)
{
    double lmax = fabs(lambda[n - 1]), lo = nr < n ? lambda[nr] : 0;
    const char *tail = "; an extreme stiffness or mass sets it (a near-rigid link, a very heavy "
                       "bar): soften or lighten it";
    if (spread == 1 && lo < 0)
        iso_fmt(msg, ms,
                "the model's masses and stiffnesses span too wide a range to be solved: an eigenvalue "
                "came out negative, %.3g of the highest (%.4g Hz), which only rounding makes here, so "
                "the rigid-body modes cannot be told from the elastic ones%s",
                lo / lmax, sqrt(lmax) / (2 * ISO_PI), tail);
    else if (spread == 1)
        iso_fmt(msg, ms,
                "the model's modes span too wide a range to be solved: its lowest elastic mode, "
                "%.4g Hz, is %.3g of the highest eigenvalue (%.4g Hz), below min_mode_ratio %g, "
                "where the low modes would carry fewer than 4 digits%s",
                sqrt(fmax(lo, 0)) / (2 * ISO_PI), lo / lmax, sqrt(lmax) / (2 * ISO_PI), min_ratio,
                tail);
    else
        iso_fmt(msg, ms,
                "the model's modes span too wide a range to be solved: among the modes below "
                "rigid_mode_tol %g of the highest eigenvalue (%.4g Hz), some strain the isolators "
                "and some do not, so the rigid-body modes cannot be told from the elastic ones%s",
                tol, sqrt(lmax) / (2 * ISO_PI), tail);
}

iso_status iso_model_mechanisms(const iso_model *m, const iso_analysis_settings *settings,
                                size_t *count, int directions[ISO_NDIR], char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0;
    if (count) *count = 0;
    if (!m || m->n == 0 || !count || !directions) {
        iso_fmt(msg, ms, "mechanisms need a built model, count and directions");
        return ISO_ERR_INVALID;
    }
    iso_analysis_settings set;
    if (settings)
        set = *settings;
    else
        iso_analysis_settings_default(&set);
    iso_status st = iso_analysis_settings_validate(&set, msg, ms);
    if (st != ISO_OK) return st;
    size_t n = m->n;
    double *Phi = malloc(n * n * sizeof *Phi), *Mc = malloc(n * n * sizeof *Mc),
           *lambda = malloc(n * sizeof *lambda);
    int lwork = (int)(64 * n);
    double *work = malloc((size_t)lwork * sizeof *work);
    if (!Phi || !Mc || !lambda || !work) {
        iso_fmt(msg, ms, "out of memory");
        st = ISO_ERR_NOMEM;
        goto out;
    }
    memcpy(Phi, m->K, n * n * sizeof *Phi);
    memcpy(Mc, m->M, n * n * sizeof *Mc);
    int itype = 1, ni = (int)n, info = 0;
    dsygv_(&itype, "V", "U", &ni, Phi, &ni, Mc, &ni, lambda, work, &lwork, &info);
    if (info != 0) {
        if (info > ni) {
            iso_mass_not_pd_message(m, "", info, msg, ms);
            st = ISO_ERR_SINGULAR;
        } else {
            iso_fmt(msg, ms, "dsygv failed (info %d)", info);
            st = ISO_ERR_LAPACK;
        }
        goto out;
    }
    int spread;
    size_t nr = iso_zero_modes(lambda, Phi, n, set.rigid_mode_tol, set.strain_tol, set.min_mode_ratio,
                               iso_model_strain, m, &spread);
    if (spread) {
        iso_spread_message(spread, lambda, n, nr, set.rigid_mode_tol, set.min_mode_ratio, msg, ms);
        st = ISO_ERR_SINGULAR;
        goto out;
    }
    mech_set mset;
    st = mechanisms_from_modes(m, Phi, nr, work, Mc, work + 6 * n, &mset);
    if (st != ISO_OK) {
        iso_fmt(msg, ms, "dsyev failed on the mechanism space");
        goto out;
    }
    *count = mset.count;
    for (size_t i = 0; i < mset.count; i++) directions[i] = mset.dir[i];
    if (mset.count && msg && ms) mechanism_message(m, &mset, &set, msg, ms);
out:
    free(Phi);
    free(Mc);
    free(lambda);
    free(work);
    return st;
}

/* The modal kernel's copy for this CPU, chosen once per process (below). */
typedef void (*modal_kernel)(const iso_solver *, size_t, const double *, double *);
static modal_kernel modal_kernel_for_cpu(void);

iso_solver *iso_solver_create(const iso_model *model, const iso_analysis_settings *settings,
                              const iso_excitation *exc, iso_status *status, char *msg, size_t ms)
{
    if (status) *status = ISO_OK;
    if (!model || model->n == 0) {
        iso_fmt(msg, ms, "solver needs a built model");
        if (status) *status = ISO_ERR_INVALID;
        return NULL;
    }
    iso_solver *s = calloc(1, sizeof *s);
    if (!s) {
        iso_fmt(msg, ms, "out of memory");
        if (status) *status = ISO_ERR_NOMEM;
        return NULL;
    }
    s->model = model;
    if (settings)
        s->set = *settings;
    else
        iso_analysis_settings_default(&s->set);
    if (iso_analysis_settings_validate(&s->set, s->msg, sizeof s->msg) != ISO_OK) {
        solver_fail(s, ISO_ERR_INVALID, status, msg, ms);
        return NULL;
    }
    if (exc)
        s->exc = *exc;
    else {
        memset(&s->exc, 0, sizeof s->exc);
        s->exc.kind = ISO_EXCITATION_UNIT_HUB_FORCES;
    }
    size_t n = model->n;
    s->n = n;
    s->nload = s->exc.kind == ISO_EXCITATION_HUB_LOAD ? 1 : 3;
    s->lambda = malloc(n * sizeof *s->lambda);
    s->Phi = malloc(n * n * sizeof *s->Phi);
    s->modal_c = calloc(n, sizeof *s->modal_c);
    s->modal_k = calloc(n, sizeof *s->modal_k);
    s->load = calloc((size_t)s->nload * 2 * n, sizeof *s->load);
    s->pole_of = malloc(n * sizeof *s->pole_of);
    s->pole_lam = malloc(n * sizeof *s->pole_lam);
    s->pole_c = malloc(n * sizeof *s->pole_c);
    s->pole_k = malloc(n * sizeof *s->pole_k);
    s->pole_ar = malloc((size_t)ISO_NDIR * n * sizeof *s->pole_ar);
    s->pole_ai = malloc((size_t)ISO_NDIR * n * sizeof *s->pole_ai);
    /* dsygv's workspace: at least 3n - 1; (block size + 2) n lets dsytrd
     * block (its block size is 32). */
    s->lwork = (int)(64 * n);
    s->work = malloc((size_t)s->lwork * sizeof *s->work);
    s->Mc = malloc(n * n * sizeof *s->Mc);
    iso_status fst = iso_frf_init(&s->frf, n, (size_t)s->nload);
    if (fst == ISO_ERR_INVALID) {
        iso_fmt(s->msg, sizeof s->msg, "%s", s->frf.msg);
        solver_fail(s, fst, status, msg, ms);
        return NULL;
    }
    if (fst != ISO_OK || !s->lambda || !s->Phi || !s->load || !s->pole_of || !s->pole_lam || !s->pole_c ||
        !s->pole_k || !s->pole_ar || !s->pole_ai || !s->work || !s->Mc || !s->modal_c || !s->modal_k) {
        iso_fmt(s->msg, sizeof s->msg, "out of memory");
        solver_fail(s, ISO_ERR_NOMEM, status, msg, ms);
        return NULL;
    }
    s->modal_kern = modal_kernel_for_cpu();
    iso_status st = iso_solver_refresh(s);
    if (st != ISO_OK) {
        solver_fail(s, st, status, msg, ms);
        return NULL;
    }
    return s;
}

/* Poles: a_d/(l - w^2 + i(w c + k)) + b_d/(same) = (a_d + b_d)/(same), so
 * consecutive modes with the same denominator (the six rigid modes, whose
 * lambda is taken as exactly 0) become one term. Sorted eigenvalues put
 * equal denominators next to each other. Sets each mode's pole and zeroes
 * the poles' coefficients, which the modal coefficients then add into. */
static void group_poles(iso_solver *s)
{
    size_t n = s->n, P = 0;
    s->pole_damped = 0;
    for (size_t r = 0; r < n; r++) {
        double lam = r < s->n_rigid ? 0.0 : s->lambda[r], c = s->modal_c[r], k = s->modal_k[r];
        if (!(P > 0 && lam == s->pole_lam[P - 1] && c == s->pole_c[P - 1] && k == s->pole_k[P - 1])) {
            s->pole_lam[P] = lam;
            s->pole_c[P] = c;
            s->pole_k[P] = k;
            s->pole_damped |= c != 0 || k != 0;
            P++;
        }
        s->pole_of[r] = P - 1;
    }
    s->n_pole = P;
    memset(s->pole_ar, 0, P * ISO_NDIR * sizeof *s->pole_ar);
    memset(s->pole_ai, 0, P * ISO_NDIR * sizeof *s->pole_ai);
}

iso_status iso_solver_refresh(iso_solver *s)
{
    s->msg[0] = 0;
    const iso_model *model = s->model;
    size_t n = s->n;
    if (model->n != n) {
        iso_fmt(s->msg, sizeof s->msg, "the model's size changed: create a new solver");
        return ISO_ERR_INVALID;
    }
    /* Generalized symmetric eigenproblem K v = lambda M v, Phi^T M Phi = I. */
    memcpy(s->Phi, model->K, n * n * sizeof *s->Phi);
    memcpy(s->Mc, model->M, n * n * sizeof *s->Mc);
    int itype = 1, ni = (int)n, info = 0;
    dsygv_(&itype, "V", "U", &ni, s->Phi, &ni, s->Mc, &ni, s->lambda, s->work, &s->lwork, &info);
    if (info != 0) {
        iso_status st = ISO_ERR_LAPACK;
        if (info > ni) {
            iso_mass_not_pd_message(model, "", info, s->msg, sizeof s->msg);
            st = ISO_ERR_SINGULAR;
        } else
            iso_fmt(s->msg, sizeof s->msg, "dsygv failed to converge (info %d)", info);
        return st;
    }
    double lmax = fabs(s->lambda[n - 1]);
    if (!(lmax > 0) || !isfinite(lmax)) {
        iso_fmt(s->msg, sizeof s->msg, "the stiffness matrix is zero or not finite");
        return ISO_ERR_SINGULAR;
    }
    int spread;
    size_t nr = iso_zero_modes(s->lambda, s->Phi, n, s->set.rigid_mode_tol, s->set.strain_tol,
                               s->set.min_mode_ratio, iso_model_strain, model, &spread);
    if (spread) {
        iso_spread_message(spread, s->lambda, n, nr, s->set.rigid_mode_tol, s->set.min_mode_ratio, s->msg,
                           sizeof s->msg);
        return ISO_ERR_SINGULAR;
    }
    s->n_rigid = nr;
    if (nr != ISO_BODY_DOF) {
        if (nr > ISO_BODY_DOF) {
            /* Mechanisms: name the free relative motions (Mc and work are free
             * after dsygv). */
            mech_set mset;
            if (mechanisms_from_modes(model, s->Phi, nr, s->work, s->Mc, s->work + 6 * n,
                                      &mset) == ISO_OK && mset.count > 0)
                mechanism_message(model, &mset, &s->set, s->msg, sizeof s->msg);
            else
                iso_fmt(s->msg, sizeof s->msg,
                        "the model has %zu mechanism(s): zero-frequency modes beyond the six "
                        "rigid-body modes; the isolators give no stiffness there",
                        nr - ISO_BODY_DOF);
        } else
            iso_fmt(s->msg, sizeof s->msg,
                    "found %zu zero-frequency modes, expected the six rigid-body modes "
                    "(rigid_mode_tol %g too small?)",
                    nr, s->set.rigid_mode_tol);
        return ISO_ERR_SINGULAR;
    }

    /* Modal damping: usable only when Phi^T C Phi and Phi^T K_I Phi are diagonal. */
    s->has_modal = 1;
    if (model->damped) {
        const double *mats[2] = {model->C, model->KI};
        double *diag[2] = {s->modal_c, s->modal_k};
        double *tmp = s->Mc; /* free after dsygv */
        for (int w = 0; w < 2; w++) {
            double big = 0, off = 0;
            for (size_t r = 0; r < n; r++) {
                const double *pr = s->Phi + n * r;
                for (size_t i = 0; i < n; i++) {
                    tmp[i] = 0;
                    for (size_t k = 0; k < n; k++) tmp[i] += mats[w][i + n * k] * pr[k];
                }
                for (size_t c = 0; c < n; c++) {
                    const double *pc = s->Phi + n * c;
                    double v = 0;
                    for (size_t i = 0; i < n; i++) v += pc[i] * tmp[i];
                    if (c == r)
                        diag[w][r] = v;
                    else if (fabs(v) > off)
                        off = fabs(v);
                    if (fabs(v) > big) big = fabs(v);
                }
            }
            if (off > s->set.proportional_tol * big) s->has_modal = 0;
        }
    }

    /* Load vectors (complex interleaved) and the load that drives each direction. */
    memset(s->load, 0, (size_t)s->nload * 2 * n * sizeof *s->load);
    double h[ISO_NDIR], hi[ISO_NDIR];
    double hre[ISO_NDIR][ISO_NDIR];
    memset(hre, 0, sizeof hre);
    double hmag[ISO_NDIR];
    const iso_body *S = &model->def.reference;
    double rg = iso_body_gyration(S);
    if (s->exc.kind == ISO_EXCITATION_UNIT_HUB_FORCES) {
        for (int l = 0; l < 3; l++) {
            const double *f = model->hub_load + (size_t)l * n;
            for (size_t i = 0; i < n; i++) s->load[(size_t)l * 2 * n + 2 * i] = f[i];
        }
        for (int d = 0; d < ISO_NDIR; d++) {
            double F[3] = {0, 0, 0}, Mo[3] = {0, 0, 0};
            F[iso_load_of_dir[d]] = 1;
            iso_model_rigid_compliance(model, F, Mo, h);
            hmag[d] = fabs(h[d]);
        }
    } else {
        for (int ax = 0; ax < 3; ax++) {
            const double *ff = model->hub_load + (size_t)ax * n;
            const double *fm = model->hub_load + (size_t)(3 + ax) * n;
            for (size_t i = 0; i < n; i++) {
                s->load[2 * i] += s->exc.force_re[ax] * ff[i] + s->exc.moment_re[ax] * fm[i];
                s->load[2 * i + 1] += s->exc.force_im[ax] * ff[i] + s->exc.moment_im[ax] * fm[i];
            }
        }
        iso_model_rigid_compliance(model, s->exc.force_re, s->exc.moment_re, h);
        iso_model_rigid_compliance(model, s->exc.force_im, s->exc.moment_im, hi);
        for (int d = 0; d < ISO_NDIR; d++) hmag[d] = hypot(h[d], hi[d]);
    }
    double scale = 0;
    for (int d = 0; d < ISO_NDIR; d++) {
        double v = hmag[d] * (d >= 3 ? rg : 1.0);
        if (v > scale) scale = v;
    }
    for (int d = 0; d < ISO_NDIR; d++) {
        s->rigid_h[d] = hmag[d];
        s->excited[d] = hmag[d] * (d >= 3 ? rg : 1.0) > s->set.excitation_tol * scale;
    }

    /* Modal coefficients (c_d . phi_r)(phi_r . f_load(d)), summed per pole. */
    group_poles(s);
    for (int d = 0; d < ISO_NDIR; d++) {
        const double *cd = model->resp_row + (size_t)d * n;
        const double *f = s->load + (size_t)load_index(s, d) * 2 * n;
        for (size_t r = 0; r < n; r++) {
            const double *phi = s->Phi + n * r;
            double cp = 0, pfr = 0, pfi = 0;
            for (size_t i = 0; i < n; i++) {
                cp += cd[i] * phi[i];
                pfr += phi[i] * f[2 * i];
                pfi += phi[i] * f[2 * i + 1];
            }
            size_t p = s->pole_of[r] * ISO_NDIR + (size_t)d;
            s->pole_ar[p] += cp * pfr;
            s->pole_ai[p] += cp * pfi;
        }
    }
    return ISO_OK;
}

size_t iso_solver_n_modes(const iso_solver *s) { return s ? s->n : 0; }
size_t iso_solver_n_rigid(const iso_solver *s) { return s ? s->n_rigid : 0; }
int iso_solver_has_modal(const iso_solver *s) { return s ? s->has_modal : 0; }

double iso_solver_eigenvalue(const iso_solver *s, size_t r)
{
    return (s && r < s->n) ? s->lambda[r] : NAN;
}

const double *iso_solver_mode_shape(const iso_solver *s, size_t r)
{
    return (s && r < s->n) ? s->Phi + s->n * r : NULL;
}

int iso_solver_mode_dominant(const iso_solver *s, size_t r, double fr[ISO_NDIR])
{
    if (!s || r >= s->n) return -1;
    double e[ISO_NDIR], tot = 0, ea = 0;
    const double *phi = s->Phi + s->n * r, *M = s->model->M;
    mode_energy(s->model, phi, e);
    for (int d = 0; d < ISO_NDIR; d++) tot += e[d];
    /* The absorbers' coordinates (after the 12 body ones): a mode in which
     * they move and the bodies barely do has body shares of rounding size,
     * and a direction label taken from those would be noise (and could pass
     * for the in-plane hub mode of the instability check). */
    for (size_t i = 2 * ISO_BODY_DOF; i < s->n; i++) ea += M[i + s->n * i] * phi[i] * phi[i];
    tot += ea;
    if (fr)
        for (int d = 0; d < ISO_NDIR; d++) fr[d] = tot > 0 ? e[d] / tot : 0;
    int k = argmax6(e);
    return tot > 0 && ea > s->set.absorber_mode_fraction * tot ? ISO_MODE_ABSORBER : k;
}

/* Direct method: factor A(omega) = K - omega^2 M + i (omega C + K_I) and solve
 * A q = f for nrhs complex right-hand sides in B (frf.h: the real path when
 * undamped). */
static iso_status direct_solve(iso_solver *s, double omega, double *B, int nrhs)
{
    const iso_model *m = s->model;
    iso_status st = iso_frf_factor(&s->frf, m->M, m->K, m->C, m->KI, m->damped, omega);
    if (st == ISO_OK) st = iso_frf_solve(&s->frf, B, (size_t)nrhs);
    if (st != ISO_OK) iso_fmt(s->msg, sizeof s->msg, "%s", s->frf.msg);
    return st;
}

iso_status iso_solver_response(iso_solver *s, iso_method method, double omega, const double *f,
                               double *q)
{
    if (s) s->msg[0] = 0;
    if (!s || !f || !q || !(omega > 0) || !(omega <= ISO_OMEGA_MAX)) {
        if (s) iso_fmt(s->msg, sizeof s->msg, "response needs 0 < omega <= 1e100 rad/s and non-NULL vectors");
        return ISO_ERR_INVALID;
    }
    size_t n = s->n;
    if (method == ISO_METHOD_DIRECT) {
        double *B = s->frf.B; /* f and q may alias */
        memcpy(B, f, 2 * n * sizeof *f);
        iso_status st = direct_solve(s, omega, B, 1);
        if (st != ISO_OK) return st;
        memcpy(q, B, 2 * n * sizeof *q);
        return ISO_OK;
    }
    if (!s->has_modal) {
        iso_fmt(s->msg, sizeof s->msg,
                "the modal method needs an undamped or proportionally damped model");
        return ISO_ERR_UNSUPPORTED;
    }
    /* q = sum_r phi_r (phi_r^T f) / (lambda_r - omega^2 + i(omega c_r + k_r)); rigid modes
     * have lambda_r = 0 exactly. */
    double w2 = omega * omega;
    memset(q, 0, 2 * n * sizeof *q);
    for (size_t r = 0; r < n; r++) {
        const double *phi = s->Phi + n * r;
        double pr = 0, pi = 0;
        for (size_t i = 0; i < n; i++) {
            pr += phi[i] * f[2 * i];
            pi += phi[i] * f[2 * i + 1];
        }
        double lam = r < s->n_rigid ? 0.0 : s->lambda[r];
        double dr = lam - w2, di = omega * s->modal_c[r] + s->modal_k[r];
        double dd = dr * dr + di * di;
        /* g = (pr + i pi) / (dr + i di) */
        double gre = (pr * dr + pi * di) / dd, gim = (pi * dr - pr * di) / dd;
        for (size_t i = 0; i < n; i++) {
            q[2 * i] += phi[i] * gre;
            q[2 * i + 1] += phi[i] * gim;
        }
    }
    return ISO_OK;
}

/* |re + i im| = sqrt(re^2 + im^2), without hypot's scaling where the sum of
 * squares is a normal double: then the larger square is at least half the
 * sum, so neither overflowed, and a smaller one lost to underflow is below
 * the sum's rounding (2^-969 = 2^53 DBL_MIN). The error is then <= 1 ulp, as
 * hypot's. The sweep's responses o_d are compliances times loads in SI
 * (inputs 1e-60..1e60: |o| ~ 1e-180..1e180 at the extremes), so an
 * overflowing or underflowing square is possible in principle and keeps the
 * hypot path; every real case takes the fast one (600,000 calls in a
 * 100,000-point sweep, where glibc's hypot was ~10 % of the run). */
static inline int sqrt_exact_range(double ss) { return ss >= 0x1p-969 && ss <= 0x1p+1023; }

static inline double cmag(double re, double im)
{
    double ss = re * re + im * im;
    return sqrt_exact_range(ss) ? sqrt(ss) : hypot(re, im);
}

/* E_d = |q_rigid,d| / |o_d| (q = rig / o, computed by the caller) with
 * |q_rigid,d| = |h_d| / omega^2, or INFINITY past effectivity_max. */
static inline double effectivity_value(double o, double rig, double q, double emax)
{
    return o * emax <= rig ? INFINITY : q;
}

/* Lower-body response magnitudes |o_d| at omega for every direction, by the
 * direct method (the modal one is modal_block_body). */
static iso_status response_mags(iso_solver *s, double omega, double o[ISO_NDIR])
{
    size_t n = s->n;
    const iso_model *m = s->model;
    memcpy(s->frf.B, s->load, (size_t)s->nload * 2 * n * sizeof *s->frf.B);
    iso_status st = direct_solve(s, omega, s->frf.B, s->nload);
    if (st != ISO_OK) return st;
    for (int d = 0; d < ISO_NDIR; d++) {
        const double *cd = m->resp_row + (size_t)d * n;
        const double *q = s->frf.B + (size_t)load_index(s, d) * 2 * n;
        double re = 0, im = 0;
        for (size_t i = 0; i < n; i++) {
            re += cd[i] * q[2 * i];
            im += cd[i] * q[2 * i + 1];
        }
        o[d] = cmag(re, im);
    }
    return ISO_OK;
}

/* The modal effectivity of up to MODAL_BLOCK points at once. Per point k:
 *   g_p = 1 / (lambda_p - w^2 + i(w c_p + k_p)),  o_d = |sum_p a_dp g_p|,
 *   E_d = (|h_d| / w^2) / o_d  (INFINITY when o_d effectivity_max <= |h_d| / w^2).
 * Each lane does the same operations in the same order whatever the block
 * holds, so a point's value does not depend on its neighbours (sweep and
 * effectivity agree bitwise), and the loops over the block vectorise. */
enum { MODAL_BLOCK = 8 };

/* A block of points as one vector (GCC/clang vector extensions: lowered to
 * whatever width the target has, two lanes on baseline x86-64, and IEEE
 * arithmetic lane by lane: no contraction under -std=c11). */
typedef double vblock __attribute__((vector_size(MODAL_BLOCK * sizeof(double))));

static inline __attribute__((always_inline)) void modal_block_body(const iso_solver *s, size_t m,
                                                                   const double *omega, double *E)
{
    vblock w, w2, re[ISO_NDIR], im[ISO_NDIR];
    for (size_t k = 0; k < MODAL_BLOCK; k++) w[k] = omega[k < m ? k : m - 1];
    w2 = w * w;
    for (int d = 0; d < ISO_NDIR; d++) re[d] = im[d] = w - w; /* zeros */
    if (s->pole_damped)
        for (size_t p = 0; p < s->n_pole; p++) {
            const double *ar = s->pole_ar + p * ISO_NDIR, *ai = s->pole_ai + p * ISO_NDIR;
            vblock dr = s->pole_lam[p] - w2, di = w * s->pole_c[p] + s->pole_k[p];
            vblock inv = 1.0 / (dr * dr + di * di);
            vblock gre = dr * inv, gim = -di * inv;
            for (int d = 0; d < ISO_NDIR; d++) {
                re[d] += ar[d] * gre - ai[d] * gim;
                im[d] += ar[d] * gim + ai[d] * gre;
            }
        }
    else
        for (size_t p = 0; p < s->n_pole; p++) {
            /* undamped: g_p = 1 / (lambda_p - w^2) is real */
            const double *ar = s->pole_ar + p * ISO_NDIR, *ai = s->pole_ai + p * ISO_NDIR;
            vblock g = 1.0 / (s->pole_lam[p] - w2);
            for (int d = 0; d < ISO_NDIR; d++) {
                re[d] += ar[d] * g;
                im[d] += ai[d] * g;
            }
        }
    const double emax = s->set.effectivity_max;
    for (int d = 0; d < ISO_NDIR; d++) {
        if (!s->excited[d]) {
            for (size_t k = 0; k < m; k++) E[k * ISO_NDIR + d] = 0;
            continue;
        }
        vblock ss = re[d] * re[d] + im[d] * im[d], o, rig = s->rigid_h[d] / w2;
        for (size_t k = 0; k < MODAL_BLOCK; k++) o[k] = sqrt(ss[k]);
        vblock Ed = rig / o;
        for (size_t k = 0; k < m; k++) {
            double ok = o[k];
            if (!sqrt_exact_range(ss[k])) { /* cmag's hypot path */
                ok = hypot(re[d][k], im[d][k]);
                Ed[k] = rig[k] / ok;
            }
            E[k * ISO_NDIR + d] = effectivity_value(ok, rig[k], Ed[k], emax);
        }
    }
}

/* Copies of the kernel compiled for AVX2 and AVX-512 beside the baseline
 * one, chosen once per process from the CPU (no ifunc: a resolver runs
 * before the sanitizers' runtimes are up). The results are the same
 * bitwise: the same IEEE operations lane by lane, no FMA (-std=c11 does not
 * contract). */
static void modal_block_base(const iso_solver *s, size_t m, const double *omega, double *E)
{
    modal_block_body(s, m, omega, E);
}
#if defined(__x86_64__) && defined(__GNUC__)
#define ISO_MODAL_X86 1
__attribute__((target("avx2"))) static void modal_block_avx2(const iso_solver *s, size_t m,
                                                             const double *omega, double *E)
{
    modal_block_body(s, m, omega, E);
}
__attribute__((target("avx512f"))) static void modal_block_avx512(const iso_solver *s, size_t m,
                                                                  const double *omega, double *E)
{
    modal_block_body(s, m, omega, E);
}
#endif

static modal_kernel modal_pick(void)
{
#ifdef ISO_MODAL_X86
    if (getenv("ISOTUNE_NO_SIMD") == NULL) {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx512f")) return modal_block_avx512;
        if (__builtin_cpu_supports("avx2")) return modal_block_avx2;
    }
#endif
    return modal_block_base;
}

static modal_kernel modal_picked;
static pthread_once_t modal_once = PTHREAD_ONCE_INIT;
static void modal_init(void) { modal_picked = modal_pick(); }

static modal_kernel modal_kernel_for_cpu(void)
{
    pthread_once(&modal_once, modal_init);
    return modal_picked;
}

/* A frequency the effectivity takes: finite and > 0. */
static const char omega_needed[] = "effectivity needs 0 < omega <= 1e100 rad/s";
static inline int omega_ok(double omega) { return omega > 0 && omega <= ISO_OMEGA_MAX; }

iso_status iso_solver_effectivity(iso_solver *s, iso_method method, double omega,
                                  double E[ISO_NDIR], int excited[ISO_NDIR])
{
    if (s) s->msg[0] = 0;
    if (!s || !E || !omega_ok(omega)) {
        if (s) iso_fmt(s->msg, sizeof s->msg, "%s", omega_needed);
        return ISO_ERR_INVALID;
    }
    if (method != ISO_METHOD_DIRECT && method != ISO_METHOD_MODAL) {
        iso_fmt(s->msg, sizeof s->msg, "method %d is neither ISO_METHOD_DIRECT nor ISO_METHOD_MODAL", (int)method);
        return ISO_ERR_INVALID;
    }
    if (excited)
        for (int d = 0; d < ISO_NDIR; d++) excited[d] = s->excited[d];
    if (method != ISO_METHOD_DIRECT) {
        if (!s->has_modal) {
            iso_fmt(s->msg, sizeof s->msg,
                    "the modal method needs an undamped or proportionally damped model");
            return ISO_ERR_UNSUPPORTED;
        }
        s->modal_kern(s, 1, &omega, E);
        return ISO_OK;
    }
    double o[ISO_NDIR];
    iso_status st = response_mags(s, omega, o);
    if (st != ISO_OK) return st;
    double w2 = omega * omega;
    for (int d = 0; d < ISO_NDIR; d++) {
        double rig = s->rigid_h[d] / w2;
        E[d] = s->excited[d] ? effectivity_value(o[d], rig, rig / o[d], s->set.effectivity_max) : 0;
    }
    return ISO_OK;
}

iso_status iso_solver_sweep(iso_solver *s, iso_method method, size_t npts, const double *omega,
                            double *E, size_t *n_done)
{
    if (n_done) *n_done = 0;
    if (!s || (npts && (!omega || !E))) return ISO_ERR_INVALID;
    if (method != ISO_METHOD_DIRECT && method != ISO_METHOD_MODAL) {
        iso_fmt(s->msg, sizeof s->msg, "method %d is neither ISO_METHOD_DIRECT nor ISO_METHOD_MODAL", (int)method);
        return ISO_ERR_INVALID;
    }
    if (method == ISO_METHOD_DIRECT || !s->has_modal) {
        for (size_t k = 0; k < npts; k++) {
            iso_status st = iso_solver_effectivity(s, method, omega[k], E + k * ISO_NDIR, NULL);
            if (st != ISO_OK) return st;
            if (n_done) *n_done = k + 1;
        }
        return ISO_OK;
    }
    s->msg[0] = 0;
    for (size_t k0 = 0; k0 < npts; k0 += MODAL_BLOCK) {
        size_t m = npts - k0 < MODAL_BLOCK ? npts - k0 : MODAL_BLOCK;
        for (size_t k = 0; k < m; k++)
            if (!omega_ok(omega[k0 + k])) {
                /* the rows before the bad point, as the point-by-point path */
                if (k) s->modal_kern(s, k, omega + k0, E + k0 * ISO_NDIR);
                if (n_done) *n_done = k0 + k;
                iso_fmt(s->msg, sizeof s->msg, "%s", omega_needed);
                return ISO_ERR_INVALID;
            }
        s->modal_kern(s, m, omega + k0, E + k0 * ISO_NDIR);
        if (n_done) *n_done = k0 + m;
    }
    return ISO_OK;
}
