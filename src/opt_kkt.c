/* The first-order (KKT) check of a point that an optimizer calls optimal:
 * every local run's certification (optimize.c, setting kkt_tol) and each
 * multistart optimum (multistart_kkt_tol). Kept apart from both because the
 * two must agree on what "a KKT point" means. */
#include "optimize_internal.h"
#include "problem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Least squares min ||A s - b|| over the columns listed in P (A n x p,
 * column-major), by Householder QR on a copy Q (n x |P|); a column whose
 * R_jj is negligible gets s_j = 0. s (p) is zero outside P. Workspace: Q,
 * y (n). */
static void ls_on(const double *A, size_t n, const double *b, const int *inP, size_t p, double *s,
                  double *Q, double *y, size_t *col)
{
    size_t q = 0;
    for (size_t j = 0; j < p; j++) {
        s[j] = 0;
        if (inP[j]) {
            memcpy(Q + q * n, A + j * n, n * sizeof *Q);
            col[q++] = j;
        }
    }
    memcpy(y, b, n * sizeof *y);
    size_t r = q < n ? q : n;
    double amax = 0;
    for (size_t k = 0; k < n * q; k++) amax = fmax(amax, fabs(Q[k]));
    /* Householder: column j reflects rows j..n-1; v stored in place, R on
     * and above the diagonal (the diagonal kept in y's companion d). */
    for (size_t j = 0; j < r; j++) {
        double *a = Q + j * n, nrm = 0;
        for (size_t i = j; i < n; i++) nrm = hypot(nrm, a[i]);
        if (!(nrm > 1e-12 * fmax(amax, 1e-300))) continue; /* dependent column: left out */
        double alpha = a[j] > 0 ? -nrm : nrm;
        a[j] -= alpha; /* v = a - alpha e_j */
        double vv = 0;
        for (size_t i = j; i < n; i++) vv += a[i] * a[i];
        /* H = I - 2 v v^T / (v^T v) on the later columns and on y */
        for (size_t c = j + 1; c < q; c++) {
            double *ac = Q + c * n, d = 0;
            for (size_t i = j; i < n; i++) d += a[i] * ac[i];
            d = 2 * d / vv;
            for (size_t i = j; i < n; i++) ac[i] -= d * a[i];
        }
        double d = 0;
        for (size_t i = j; i < n; i++) d += a[i] * y[i];
        d = 2 * d / vv;
        for (size_t i = j; i < n; i++) y[i] -= d * a[i];
        a[j] = alpha; /* R_jj; the rest of v is not needed again */
        for (size_t i = j + 1; i < n; i++) a[i] = 0;
    }
    /* back substitution R s = Q^T b */
    for (size_t jj = r; jj-- > 0;) {
        double *a = Q + jj * n;
        if (a[jj] == 0 || !(fabs(a[jj]) > 1e-12 * fmax(amax, 1e-300))) continue;
        double t = y[jj];
        for (size_t c = jj + 1; c < r; c++) t -= Q[c * n + jj] * s[col[c]];
        s[col[jj]] = t / a[jj];
    }
}

/* Stationarity of an optimum x:
 *   grad f + sum_{i active} lambda_i grad g_i - sum_{lo active} mu_k e_k
 *          + sum_{hi active} mu_k e_k = 0,   lambda, mu >= 0,
 * with the multipliers from nonnegative least squares (Lawson-Hanson) on
 * A = [grad g_i | -e_k | e_k], b = -grad f. Returns
 *   ||A lambda - b||_inf / max(fsize, ||grad f||_inf)
 * (fsize: the objective's size; with a fixed 1 in its place a small weight
 * made the test absolute, and any gradient below kkt_tol passed anywhere)
 * (scaled objective and variables), or NAN out of memory or when grad is
 * not finite. Active: g_i >= -1e-5 (scaled), x_k within 1e-8 of the bound's
 * width. */
double opt_kkt_residual(size_t n, size_t m, const double *x, const double *lo, const double *hi,
                        const double *grad, const double *g, const double *jac, double fsize, double *lambda)
{
    if (lambda)
        for (size_t i = 0; i < m; i++) lambda[i] = 0;
    double res = NAN;
    size_t pmax = m + 2 * n;
    /* A (n pmax), Q (n pmax), b, y, r (n), s, l, w (pmax) */
    double *wk = malloc((2 * n * pmax + 3 * n + 3 * pmax + 1) * sizeof *wk);
    int *inP = malloc((pmax + 1) * sizeof *inP);
    size_t *col = malloc((pmax + 1) * sizeof *col);
    if (!wk || !inP || !col) goto out;
    for (size_t k = 0; k < n; k++)
        if (!isfinite(grad[k])) goto out;
    double *A = wk, *Q = A + n * pmax, *b = Q + n * pmax;
    double *y = b + n, *r = y + n, *sv = r + n, *l = sv + pmax, *w = l + pmax;
    size_t np = 0;
    for (size_t i = 0; i < m; i++)
        if (g[i] >= -1e-5) {
            for (size_t k = 0; k < n; k++) A[np * n + k] = jac[i * n + k];
            np++;
        }
    for (size_t k = 0; k < n; k++)
        for (int side = 0; side < 2; side++) {
            double bd = side ? hi[k] : lo[k];
            if (!(fabs(x[k] - bd) <= 1e-8 * (hi[k] - lo[k]))) continue;
            for (size_t i = 0; i < n; i++) A[np * n + i] = 0;
            A[np * n + k] = side ? 1 : -1;
            np++;
        }
    double gn = 0;
    for (size_t k = 0; k < n; k++) {
        b[k] = -grad[k];
        gn = fmax(gn, fabs(grad[k]));
    }
    for (size_t j = 0; j < np; j++) {
        inP[j] = 0;
        l[j] = 0;
    }
    /* Lawson-Hanson: grow the passive set by the most positive w = A^T r
     * and step back along s - l whenever a passive multiplier would go
     * negative. At most 3 np outer steps. */
    for (size_t it = 0; it < 3 * np + 1; it++) {
        for (size_t k = 0; k < n; k++) {
            double t = b[k];
            for (size_t j = 0; j < np; j++) t -= A[j * n + k] * l[j];
            r[k] = t;
        }
        size_t t = np;
        double wmax = 1e-14 * fmax(gn, 1e-300);
        for (size_t j = 0; j < np; j++) {
            if (inP[j]) continue;
            double d = 0;
            for (size_t k = 0; k < n; k++) d += A[j * n + k] * r[k];
            w[j] = d;
            if (d > wmax) {
                wmax = d;
                t = j;
            }
        }
        if (t == np) break;
        inP[t] = 1;
        for (size_t inner = 0; inner < np + 1; inner++) {
            ls_on(A, n, b, inP, np, sv, Q, y, col);
            double alpha = 1;
            int neg = 0;
            for (size_t j = 0; j < np; j++)
                if (inP[j] && sv[j] <= 0) {
                    neg = 1;
                    double d = l[j] - sv[j];
                    if (d > 0) alpha = fmin(alpha, l[j] / d);
                }
            if (!neg) break;
            for (size_t j = 0; j < np; j++) {
                l[j] += alpha * (sv[j] - l[j]);
                if (inP[j] && l[j] <= 1e-300) {
                    inP[j] = 0;
                    l[j] = 0;
                }
            }
        }
        for (size_t j = 0; j < np; j++) l[j] = inP[j] ? fmax(sv[j], 0) : 0;
    }
    res = 0;
    for (size_t k = 0; k < n; k++) {
        double t = b[k];
        for (size_t j = 0; j < np; j++) t -= A[j * n + k] * l[j];
        res = fmax(res, fabs(t));
    }
    if (lambda) /* the constraints' columns come first, in their order */
        for (size_t i = 0, j = 0; i < m; i++)
            if (g[i] >= -1e-5) lambda[i] = l[j++];
    res /= fmax(fsize > 0 && isfinite(fsize) ? fsize : 1, gn);
out:
    free(wk);
    free(inP);
    free(col);
    return res;
}

/* Stationarity of the violation v(x) = sum_i max(0, g_i)^2 over the bounds
 * (the feasibility phase's objective, margin 0): the KKT residual of
 * grad v = sum_{g_i > 0} 2 g_i grad g_i with the active bounds only, in
 * the size of its terms, sum_{g_i > 0} 2 g_i ||grad g_i||_inf, so that 0
 * means no direction within the bounds lowers the violation to first order
 * and 1 that nothing cancels. NAN out of memory or when g or jac is not
 * finite. */
double opt_violation_stationarity(size_t n, size_t m, const double *x, const double *lo, const double *hi,
                                  const double *g, const double *jac)
{
    /* gv (n), and the bounds with an infinite one as NAN: opt_kkt_residual
     * would take |x - inf| <= 1e-8 inf as active and drop that direction. */
    double *gv = calloc(3 * (n ? n : 1), sizeof *gv);
    if (!gv) return NAN;
    double *blo = gv + n, *bhi = blo + n;
    for (size_t k = 0; k < n; k++) {
        blo[k] = isfinite(lo[k]) ? lo[k] : NAN;
        bhi[k] = isfinite(hi[k]) ? hi[k] : NAN;
    }
    double size = 0;
    int finite = 1;
    for (size_t i = 0; i < m && finite; i++) {
        if (!(g[i] > 0)) continue;
        finite = isfinite(g[i]);
        double jn = 0;
        for (size_t k = 0; k < n; k++) {
            finite = finite && isfinite(jac[i * n + k]);
            gv[k] += 2 * g[i] * jac[i * n + k];
            jn = fmax(jn, fabs(jac[i * n + k]));
        }
        size += 2 * g[i] * jn;
    }
    double res = NAN;
    if (finite) res = size > 0 ? opt_kkt_residual(n, 0, x, blo, bhi, gv, NULL, NULL, size, NULL) : 0;
    free(gv);
    return res;
}

/* The envelope theorem at a KKT point: f*(L) = min f s.t. g(x, L) <= 0 has
 *   d f* / d L_i = d/dL_i [f + sum_j lambda_j g_j] = lambda_i dg_i / dL_i,
 * and L dg/dL depends only on g's form and its value
 * (iso_problem_constraint_dg_dlnlimit). The multipliers are the KKT
 * check's own, so a result certified "optimal" and its sensitivities rest on
 * the same stationarity. */
iso_status iso_opt_sensitivities(iso_problem *p, const iso_opt_result *r, iso_opt_sensitivity *out)
{
    if (!p || !r || !out || !r->x || r->n != iso_problem_n_vars(p) || r->m != iso_problem_n_constraints(p))
        return ISO_ERR_INVALID;
    size_t n = r->n, m = r->m, m1 = m ? m : 1;
    if (p->mode != PROBLEM_SPEC) {
        iso_fmt(p->msg, sizeof p->msg, "sensitivities: only spec problems have limits");
        return ISO_ERR_INVALID;
    }
    if (r->outcome != ISO_OPT_OPTIMAL) {
        iso_fmt(p->msg, sizeof p->msg, "sensitivities: the result is %s, not a certified optimum",
                iso_opt_outcome_name(r->outcome));
        return ISO_ERR_INVALID;
    }
    /* grad, lo, hi (n), g, lambda (m), jac (m n) */
    double *b = malloc((3 * n + 2 * m1 + m1 * (n ? n : 1)) * sizeof *b);
    if (!b) {
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    double *grad = b, *lo = b + n, *hi = b + 2 * n, *g = b + 3 * n, *lam = g + m1, *jac = lam + m1;
    double f;
    iso_status st = iso_problem_eval(p, r->x, &f, grad, m ? g : NULL, m ? jac : NULL);
    if (st != ISO_OK || !isfinite(f)) {
        free(b);
        if (st == ISO_OK) iso_fmt(p->msg, sizeof p->msg, "sensitivities: the objective is not finite at x");
        return st == ISO_ERR_NOMEM ? st : ISO_ERR_INVALID;
    }
    iso_problem_bounds(p, lo, hi);
    double res = opt_kkt_residual(n, m, r->x, lo, hi, grad, m ? g : NULL, m ? jac : NULL, iso_objective_size(p), lam);
    if (isnan(res)) {
        free(b);
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    double F = iso_problem_objective_si(p);
    /* One term on (the others weighted 0, as a Pareto point's): F is that
     * term times its weight, f the same over its fixed scale, so F/f is a
     * constant and d F* / dL = (F/f) d f* / dL. */
    int one = iso_objective_active_terms(p) == 1 && f != 0 && isfinite(F);
    for (size_t i = 0; i < m; i++) {
        double L = iso_problem_constraint_limit(p, i), c = iso_problem_constraint_dg_dlnlimit(p, i, g[i]);
        iso_opt_sensitivity *o = &out[i];
        o->multiplier = lam[i];
        /* lambda_i (L dg/dL) is d f* / d ln L_i */
        double dln = lam[i] == 0 ? 0 : lam[i] * c;
        o->d_objective = L > 0 && isfinite(dln) ? dln / L : NAN;
        o->d_objective_si = one ? o->d_objective * (F / f) : NAN;
        o->elasticity = f > 0 ? dln / f : NAN;
    }
    free(b);
    return ISO_OK;
}
