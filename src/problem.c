/* iso_problem: the generic face of a design problem (callback or spec). The
 * spec-based evaluation (physics and exact gradients) is in objective.c. */
#include "internal.h"
#include "problem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

iso_problem *iso_problem_create(void) { return calloc(1, sizeof(iso_problem)); }

void iso_problem_clear(iso_problem *p)
{
    iso_objective_clear(p);
    free(p->lo);
    free(p->vname);
    free(p->cname);
    p->lo = p->hi = p->x0 = NULL;
    p->vname = NULL;
    p->cname = NULL;
    p->n = p->m = 0;
    p->fn = NULL;
    p->user = NULL;
    p->evals = 0;
    p->mode = PROBLEM_NONE;
}

void iso_problem_destroy(iso_problem *p)
{
    if (!p) return;
    iso_problem_clear(p);
    free(p);
}

const char *iso_problem_message(const iso_problem *p) { return p ? p->msg : ""; }

iso_status iso_problem_alloc(iso_problem *p, size_t n, size_t m)
{
    p->n = n;
    p->m = m;
    p->lo = calloc(3 * (n ? n : 1), sizeof *p->lo);
    p->vname = calloc((n ? n : 1), sizeof *p->vname);
    p->cname = calloc((m ? m : 1), sizeof *p->cname);
    if (!p->lo || !p->vname || !p->cname) {
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    p->hi = p->lo + (n ? n : 1);
    p->x0 = p->hi + (n ? n : 1);
    return ISO_OK;
}

iso_status iso_problem_setup_callback(iso_problem *p, size_t n, size_t m, const double *lo,
                                      const double *hi, const double *x0, iso_problem_fn fn,
                                      void *user)
{
    if (!p) return ISO_ERR_INVALID;
    iso_problem_clear(p);
    p->msg[0] = 0;
    if (n == 0 || !lo || !hi || !x0 || !fn) {
        iso_fmt(p->msg, sizeof p->msg, "callback problem needs n > 0, bounds, a start and fn");
        return ISO_ERR_INVALID;
    }
    iso_status st = iso_problem_alloc(p, n, m);
    if (st != ISO_OK) return st;
    for (size_t k = 0; k < n; k++) {
        if (!(lo[k] <= hi[k]) || !(x0[k] >= lo[k]) || !(x0[k] <= hi[k])) {
            iso_fmt(p->msg, sizeof p->msg, "variable %zu: need lo <= x0 <= hi", k);
            iso_problem_clear(p);
            return ISO_ERR_INVALID;
        }
        p->lo[k] = lo[k];
        p->hi[k] = hi[k];
        p->x0[k] = x0[k];
        iso_fmt(p->vname[k], sizeof p->vname[k], "x%zu", k);
    }
    for (size_t i = 0; i < m; i++) iso_fmt(p->cname[i], sizeof p->cname[i], "g%zu", i);
    p->fn = fn;
    p->user = user;
    p->mode = PROBLEM_CALLBACK;
    return ISO_OK;
}

size_t iso_problem_n_vars(const iso_problem *p) { return p ? p->n : 0; }
size_t iso_problem_n_constraints(const iso_problem *p) { return p ? p->m : 0; }
size_t iso_problem_evaluations(const iso_problem *p) { return p ? p->evals : 0; }

const char *iso_problem_var_name(const iso_problem *p, size_t k)
{
    return p && k < p->n ? p->vname[k] : "";
}

const char *iso_problem_constraint_name(const iso_problem *p, size_t i)
{
    return p && i < p->m ? p->cname[i] : "";
}

void iso_problem_bounds(const iso_problem *p, double *lo, double *hi)
{
    if (!p) return;
    if (lo) memcpy(lo, p->lo, p->n * sizeof *lo);
    if (hi) memcpy(hi, p->hi, p->n * sizeof *hi);
}

void iso_problem_start(const iso_problem *p, double *x0)
{
    if (p && x0) memcpy(x0, p->x0, p->n * sizeof *x0);
}

iso_status iso_problem_eval(iso_problem *p, const double *x, double *f, double *grad, double *g,
                            double *jac)
{
    if (!p) return ISO_ERR_INVALID;
    if (!x || !f) {
        iso_fmt(p->msg, sizeof p->msg, "iso_problem_eval: %s is NULL", !x ? "x" : "f");
        return ISO_ERR_INVALID;
    }
    /* NaN would be clipped to the lower bound below (fmax(NaN, 0) is 0):
     * values for another point, with no word said. */
    for (size_t k = 0; k < p->n; k++)
        if (!isfinite(x[k])) {
            iso_fmt(p->msg, sizeof p->msg, "iso_problem_eval: x[%zu] (%s) is %g: not a finite value", k,
                    iso_problem_var_name(p, k), x[k]);
            return ISO_ERR_INVALID;
        }
    p->evals++;
    if (p->mode == PROBLEM_CALLBACK) {
        if (p->fn(p->user, x, f, grad, g, jac) != 0) {
            iso_fmt(p->msg, sizeof p->msg, "the callback could not evaluate this point");
            return ISO_ERR_SINGULAR;
        }
        return ISO_OK;
    }
    if (p->mode == PROBLEM_SPEC) return iso_objective_eval(p, x, f, grad, g, jac);
    iso_fmt(p->msg, sizeof p->msg, "the problem is not set up");
    return ISO_ERR_INVALID;
}

double iso_problem_var_value(const iso_problem *p, size_t k, double xk)
{
    if (!p || k >= p->n) return NAN;
    if (p->mode != PROBLEM_SPEC) return xk;
    return iso_objective_var_value(p, k, xk);
}

const char *iso_problem_var_unit(const iso_problem *p, size_t k)
{
    if (!p || k >= p->n || p->mode != PROBLEM_SPEC) return "";
    return iso_objective_var_unit(p, k);
}

void iso_problem_constraint_report(const iso_problem *p, size_t i, const double *g, double *value,
                                   double *limit, int *is_lower)
{
    if (!p || i >= p->m || !g) return;
    if (p->mode != PROBLEM_SPEC) {
        if (value) *value = g[i];
        if (limit) *limit = 0;
        if (is_lower) *is_lower = 0;
        return;
    }
    iso_objective_constraint_report(p, i, g, value, limit, is_lower);
}
