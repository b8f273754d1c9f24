/* algorithm "multistart": the certified local run (opt_run_from) of
 * local_algorithm from many starts, and the distinct optima it ends at.
 *
 * Starts: start 0 is the problem's own start, so that multistart is never
 * worse than the local method alone; start s >= 1 is point s of a scrambled
 * Halton sequence of the box (scaled variables),
 *   x_k = lo_k + u_k (hi_k - lo_k),
 * deterministic from settings.seed. Halton rather than a Latin hypercube
 * because it extends one point at a time: the stopping rule decides how
 * many are drawn, and the first N points are the same whatever N is.
 *
 * Each start is one run of iso_optimize's certified path, with the
 * settings' own budgets, except that its feasibility phase has no DIRECT-L
 * stage: that stage would search the same box identically from every start,
 * and the starts are the global search here.
 *
 * Confirmation: a local method's convergence test is not a proof of a
 * local optimum, so each feasible end is run again from itself; it counts as
 * an optimum of its own outcome only if that run stays (x within x_tol, f
 * within f_tol, as below). Otherwise the run goes on from the new end (up to
 * MS_CONFIRM_ROUNDS runs) and an end that never stays is kept as "feasible".
 * Every kept optimum therefore re-solves to itself.
 *
 * Distinct optima: two feasible results a, b (outcome optimal or feasible)
 * are one optimum when
 *   |x_a,k - x_b,k| <= x_tol (hi_k - lo_k) for every k  and
 *   |f_a - f_b| <= f_tol max(|f_a|, |f_b|);
 * a result joins the first optimum of the list it matches (start order),
 * which then keeps the lower f of the two (earlier on ties). Infeasible and
 * failed starts are counted, not kept.
 *
 * Stopping: after multistart_max_starts starts, or, once an optimum exists,
 * when the last multistart_stall_starts starts found no optimum better than
 * the best by more than f_tol max(|f|, |f_best|). The rule looks at results in
 * start order only, so the run is deterministic.
 *
 * Interrupted (settings.interrupt): the start in flight stops at once and
 * the run stops after it; the result is the best optimum of the finished
 * starts (else the interrupted start's point, if feasible, else the least
 * infeasible end), re-evaluated, with outcome ISO_OPT_INTERRUPTED.
 */
#include "optimize_internal.h"
#include "problem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Local runs from one start's end to confirm it (see the loop). */
#define MS_CONFIRM_ROUNDS 3

/* ------------------------------------------------------------------------ */
/* Scrambled Halton points                                                   */
/* ------------------------------------------------------------------------ */

static uint64_t splitmix64(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* The first n primes (the Halton bases). */
static void first_primes(unsigned *pr, size_t n)
{
    unsigned c = 2;
    for (size_t i = 0; i < n; c++) {
        int prime = 1;
        for (size_t j = 0; j < i && pr[j] * pr[j] <= c; j++)
            if (c % pr[j] == 0) {
                prime = 0;
                break;
            }
        if (prime) pr[i++] = c;
    }
}

/* Halton with a random linear scramble of every digit: in base b = p_k
 * (prime), the digits a_j of index i (i = sum_j a_j b^j) map to
 *   u_k = sum_{j=0}^{J-1} ((m_kj a_j + c_kj) mod b) b^-(j+1),
 * with m_kj in [1, b-1] and c_kj in [0, b-1] hashed from (seed, k, j); b prime
 * makes each digit map a bijection. J digits reach below 2^-53 (the digits
 * above i's own are 0 and scrambled too, as Owen's scrambling needs). */
void opt_halton(unsigned seed, const unsigned *primes, size_t n, uint64_t index, double *u)
{
    for (size_t k = 0; k < n; k++) {
        unsigned b = primes[k];
        int J = (int)ceil(53.0 / log2((double)b)) + 1;
        uint64_t i = index;
        double scale = 1.0 / b, v = 0;
        for (int j = 0; j < J; j++) {
            unsigned a = (unsigned)(i % b);
            i /= b;
            uint64_t h = splitmix64(((uint64_t)seed << 32) ^ ((uint64_t)k << 8) ^ (uint64_t)j ^
                                    splitmix64((uint64_t)k * 0x100000001b3ULL + (uint64_t)j));
            unsigned mlt = b > 2 ? 1 + (unsigned)((h >> 32) % (b - 1)) : 1;
            unsigned c = (unsigned)((h & 0xffffffffu) % b);
            v += (double)((mlt * (uint64_t)a + c) % b) * scale;
            scale /= b;
        }
        u[k] = v < 1 ? v : nextafter(1.0, 0.0);
    }
}

/* ------------------------------------------------------------------------ */
/* The run                                                                   */
/* ------------------------------------------------------------------------ */

/* A kept optimum while the starts run (mult: that start's multipliers, for
 * the reported best). */
typedef struct {
    double *x, *mult;
    double f, viol;
    iso_opt_outcome outcome;
    size_t count, first;
} ms_opt;

static int same_optimum(const ms_opt *o, const iso_opt_result *r, const double *lo,
                        const double *hi, size_t n, const iso_opt_settings *s)
{
    if (!(fabs(o->f - r->f) <= s->multistart_f_tol * fmax(fabs(o->f), fabs(r->f)))) return 0;
    for (size_t k = 0; k < n; k++)
        if (!(fabs(o->x[k] - r->x[k]) <= s->multistart_x_tol * (hi[k] - lo[k]))) return 0;
    return 1;
}

/* b, run from a's x, stayed at a. */
static int stays(const iso_opt_result *a, const iso_opt_result *b, const double *lo,
                 const double *hi, size_t n, const iso_opt_settings *s)
{
    if (!(fabs(a->f - b->f) <= s->multistart_f_tol * fmax(fabs(a->f), fabs(b->f)))) return 0;
    for (size_t k = 0; k < n; k++)
        if (!(fabs(a->x[k] - b->x[k]) <= s->multistart_x_tol * (hi[k] - lo[k]))) return 0;
    return 1;
}

static int cmp_opt(const void *a, const void *b)
{
    const ms_opt *x = a, *y = b;
    if (x->f != y->f) return x->f < y->f ? -1 : 1;
    return x->first < y->first ? -1 : x->first > y->first;
}

static void ms_free(ms_opt *o, size_t k)
{
    for (size_t i = 0; o && i < k; i++) {
        free(o[i].x);
        free(o[i].mult);
    }
    free(o);
}

/* Stationarity of an optimum x, evaluated with derivatives (opt_kkt.c);
 * NAN if x cannot be evaluated. */
static double kkt_residual(iso_problem *p, const double *x, const double *lo, const double *hi,
                           size_t n, size_t m)
{
    double f, *wk = malloc((n + (m ? m : 1) + (m ? m * n : 1)) * sizeof *wk);
    if (!wk) return NAN;
    double *grad = wk, *g = grad + n, *jac = g + (m ? m : 1), res = NAN;
    if (iso_problem_eval(p, x, &f, grad, m ? g : NULL, m ? jac : NULL) == ISO_OK && !isnan(f))
        res = opt_kkt_residual(n, m, x, lo, hi, grad, g, jac, iso_objective_size(p), NULL);
    free(wk);
    return res;
}

struct iso_multistart {
    iso_opt_settings s, ls; /* the run's settings; a start's local run */
    size_t n, m;
    double *lo, *hi;       /* bounds */
    unsigned *primes;
    ms_opt *opt;
    size_t n_opt, cap;
    iso_opt_result least; /* the least infeasible start, for the report when none is feasible */
    int have_least;
    iso_opt_result intr;  /* the interrupted start's result */
    int interrupted;
    size_t added, best, last_better, evals, unconfirmed, infeasible;
    double f_best, t0;
    int stalled, stopped, finished;
};

void iso_multistart_destroy(iso_multistart *ms)
{
    if (!ms) return;
    iso_opt_result_free(&ms->least);
    iso_opt_result_free(&ms->intr);
    ms_free(ms->opt, ms->n_opt);
    free(ms->primes);
    free(ms->lo);
    free(ms);
}

iso_multistart *iso_multistart_create(const iso_problem *p, const iso_opt_settings *s,
                                      iso_status *st, char *msg, size_t msz)
{
    iso_status e = ISO_OK;
    if (msg && msz) msg[0] = 0;
    iso_multistart *ms = NULL;
    if (!p || !s || iso_problem_n_vars(p) == 0) {
        iso_fmt(msg, msz, "iso_multistart_create: %s", !s ? "settings are NULL" : "the problem is not set up");
        e = ISO_ERR_INVALID;
        goto out;
    }
    if ((e = iso_opt_settings_validate(s, msg, msz)) != ISO_OK) goto out;
    size_t n = iso_problem_n_vars(p);
    ms = calloc(1, sizeof *ms);
    if (!ms) goto nomem;
    ms->n = n;
    ms->m = iso_problem_n_constraints(p);
    ms->s = *s;
    ms->ls = *s;
    memcpy(ms->ls.algorithm, s->local_algorithm, sizeof ms->ls.algorithm);
    ms->ls.feasibility_global_evaluations = 0;
    /* The starts' ends are checked as optima below, with multistart_kkt_tol
     * (and counted in optima_not_kkt): the local runs do not decide it. */
    ms->ls.kkt_tol = INFINITY;
    ms->lo = malloc(2 * n * sizeof *ms->lo);
    ms->primes = malloc(n * sizeof *ms->primes);
    if (!ms->lo || !ms->primes) goto nomem;
    ms->hi = ms->lo + n;
    iso_problem_bounds(p, ms->lo, ms->hi);
    for (size_t k = 0; k < n; k++)
        if (!isfinite(ms->lo[k]) || !isfinite(ms->hi[k]) || !isfinite(ms->hi[k] - ms->lo[k])) {
            iso_fmt(msg, msz, "multistart needs finite bounds: variable %zu (%s) has [%g, %g]", k,
                    iso_problem_var_name(p, k), ms->lo[k], ms->hi[k]);
            e = ISO_ERR_INVALID;
            goto out;
        }
    first_primes(ms->primes, n);
    ms->best = (size_t)-1;
    ms->f_best = INFINITY;
    ms->t0 = opt_now_seconds();
    goto out;
nomem:
    e = ISO_ERR_NOMEM;
    iso_fmt(msg, msz, "out of memory");
out:
    if (st) *st = e;
    if (e != ISO_OK) {
        iso_multistart_destroy(ms);
        ms = NULL;
    }
    return ms;
}

iso_status iso_multistart_run_start(iso_multistart *ms, iso_problem *p, size_t k,
                                    iso_opt_result *rk, char *msg, size_t msz)
{
    if (msg && msz) msg[0] = 0;
    if (!rk) {
        iso_fmt(msg, msz, "iso_multistart_run_start: result is NULL");
        return ISO_ERR_INVALID;
    }
    memset(rk, 0, sizeof *rk);
    if (!ms || !p || iso_problem_n_vars(p) != ms->n || iso_problem_n_constraints(p) != ms->m) {
        iso_fmt(msg, msz, "iso_multistart_run_start: %s", !ms ? "handle is NULL" : "not the handle's problem");
        return ISO_ERR_INVALID;
    }
    size_t n = ms->n;
    const iso_opt_settings *s = &ms->s;
    const double *lo = ms->lo, *hi = ms->hi;
    /* its own start point: the handle stays read-only here */
    double *x = malloc(n * sizeof *x);
    if (!x) {
        iso_fmt(msg, msz, "out of memory");
        return ISO_ERR_NOMEM;
    }
    if (k == 0) {
        iso_problem_start(p, x);
    } else {
        opt_halton(s->seed, ms->primes, n, k, x);
        for (size_t j = 0; j < n; j++) x[j] = fmin(lo[j] + x[j] * (hi[j] - lo[j]), hi[j]);
    }
    if (s->log) fprintf(s->log, "# multistart: start %zu of at most %d\n", k, s->multistart_max_starts);
    iso_opt_result r2;
    memset(&r2, 0, sizeof r2);
    iso_status st = opt_run_from(p, &ms->ls, x, rk, msg, msz);
    free(x);
    size_t evals = rk->evaluations;
    if (st != ISO_OK) return st;
    if (rk->outcome == ISO_OPT_INTERRUPTED) {
        rk->starts = 1;
        return ISO_OK;
    }
    int feasible = rk->outcome == ISO_OPT_OPTIMAL || rk->outcome == ISO_OPT_FEASIBLE;
    /* A local method's convergence test is not a proof: SLSQP's ftol stop
     * reported "optimal" at points of tune-case01-layout that a second run
     * from there left for a lower f. An end is kept only if a run started at
     * it stays there (x within x_tol, f within f_tol); else the run goes on
     * from the new end, up to MS_CONFIRM_ROUNDS times, and an end that never
     * stays is at best "feasible". */
    int confirmed = 0;
    for (int round = 0; feasible && round < MS_CONFIRM_ROUNDS; round++) {
        st = opt_run_from(p, &ms->ls, rk->x, &r2, msg, msz);
        evals += r2.evaluations;
        if (st != ISO_OK) {
            iso_opt_result_free(&r2);
            return st;
        }
        if (r2.outcome == ISO_OPT_INTERRUPTED) {
            /* rk is a finished local run's end, not yet confirmed: the
             * start as a whole was interrupted */
            iso_opt_result_free(&r2);
            rk->outcome = ISO_OPT_INTERRUPTED;
            rk->starts = 1;
            rk->evaluations = evals;
            return ISO_OK;
        }
        int f2 = r2.outcome == ISO_OPT_OPTIMAL || r2.outcome == ISO_OPT_FEASIBLE;
        if (f2 && stays(rk, &r2, lo, hi, n, s)) {
            confirmed = 1;
            if (r2.outcome == ISO_OPT_OPTIMAL) rk->outcome = ISO_OPT_OPTIMAL;
            break;
        }
        if (!f2 || !(r2.f < rk->f)) break; /* moved, and not to a better point */
        iso_opt_result t = *rk;
        *rk = r2;
        r2 = t;
        iso_opt_result_free(&r2);
    }
    iso_opt_result_free(&r2);
    if (feasible && !confirmed) {
        rk->starts_unconfirmed = 1;
        rk->outcome = ISO_OPT_FEASIBLE;
    }
    rk->starts = 1;
    rk->starts_infeasible = !feasible;
    rk->evaluations = evals;
    return ISO_OK;
}

/* *dst = a copy of rk's point, values and texts (no optima, no flags). */
static int copy_point(iso_opt_result *dst, const iso_opt_result *rk, size_t n, size_t m)
{
    iso_opt_result c = *rk;
    c.x = malloc(n * sizeof *c.x);
    c.g = malloc((m ? m : 1) * sizeof *c.g);
    c.multipliers = malloc((m ? m : 1) * sizeof *c.multipliers);
    c.optima = NULL;
    c.n_optima = 0;
    c.at_bound = c.fixed = c.flat_whole_range = NULL;
    c.flat = NULL;
    c.n_flat = 0;
    if (!c.x || !c.g || !c.multipliers) {
        iso_opt_result_free(&c);
        return -1;
    }
    memcpy(c.x, rk->x, n * sizeof *c.x);
    memcpy(c.g, rk->g, (m ? m : 1) * sizeof *c.g);
    memcpy(c.multipliers, rk->multipliers, (m ? m : 1) * sizeof *c.multipliers);
    iso_opt_result_free(dst);
    *dst = c;
    return 0;
}

int iso_multistart_add(iso_multistart *ms, const iso_opt_result *rk)
{
    if (!ms || !rk || ms->stopped || !rk->x || rk->n != ms->n || rk->m != ms->m)
        return ms && ms->stopped ? 1 : -1;
    const iso_opt_settings *s = &ms->s;
    size_t n = ms->n, m = ms->m, sidx = ms->added;
    ms->evals += rk->evaluations;
    if (rk->outcome == ISO_OPT_INTERRUPTED) {
        /* The run stops here; the start counts, its point is kept aside. */
        if (copy_point(&ms->intr, rk, n, m)) return -1;
        ms->interrupted = 1;
        ms->added++;
        ms->stopped = 1;
        return 1;
    }
    if (rk->starts_unconfirmed) ms->unconfirmed++;
    int feasible = rk->outcome == ISO_OPT_OPTIMAL || rk->outcome == ISO_OPT_FEASIBLE;
    if (!feasible) {
        ms->infeasible++;
        if (!ms->have_least || (isfinite(rk->max_violation) && !(ms->least.max_violation <= rk->max_violation))) {
            if (copy_point(&ms->least, rk, n, m)) return -1;
            ms->have_least = 1;
        }
    } else {
        size_t j = 0;
        while (j < ms->n_opt && !same_optimum(&ms->opt[j], rk, ms->lo, ms->hi, n, s)) j++;
        if (j == ms->n_opt) {
            if (ms->n_opt == ms->cap) {
                size_t nc = ms->cap ? 2 * ms->cap : 8;
                ms_opt *no = realloc(ms->opt, nc * sizeof *no);
                if (!no) return -1;
                ms->opt = no;
                ms->cap = nc;
            }
            ms_opt *o = &ms->opt[ms->n_opt];
            memset(o, 0, sizeof *o);
            o->x = malloc(n * sizeof *o->x);
            o->mult = malloc((m ? m : 1) * sizeof *o->mult);
            if (!o->x || !o->mult) {
                free(o->x);
                free(o->mult);
                return -1;
            }
            ms->n_opt++;
            o->f = INFINITY;
            o->first = sidx;
        }
        ms_opt *o = &ms->opt[j];
        o->count++;
        if (rk->f < o->f) {
            memcpy(o->x, rk->x, n * sizeof *o->x);
            memcpy(o->mult, rk->multipliers, (m ? m : 1) * sizeof *o->mult);
            o->f = rk->f;
            o->viol = rk->max_violation;
            o->outcome = rk->outcome;
        }
        /* Better than the best by more than the tolerance: the stall count
         * starts again. */
        if (ms->best == (size_t)-1 || rk->f < ms->f_best - s->multistart_f_tol * fmax(fabs(ms->f_best), fabs(rk->f)))
            ms->last_better = sidx;
        if (rk->f < ms->f_best) {
            ms->f_best = rk->f;
            ms->best = sidx;
        }
    }
    ms->added++;
    if (s->multistart_stall_starts > 0 && ms->best != (size_t)-1 &&
        sidx - ms->last_better >= (size_t)s->multistart_stall_starts) {
        ms->stalled = 1;
        ms->stopped = 1;
    }
    if (ms->added >= (size_t)s->multistart_max_starts) ms->stopped = 1;
    return ms->stopped;
}

iso_status iso_multistart_finish(iso_multistart *ms, iso_problem *p, iso_opt_result *out, char *msg,
                                 size_t msz)
{
    if (msg && msz) msg[0] = 0;
    if (!out) {
        iso_fmt(msg, msz, "iso_multistart_finish: result is NULL");
        return ISO_ERR_INVALID;
    }
    char alg[sizeof out->algorithm];
    iso_fmt(alg, sizeof alg, "multistart");
    memset(out, 0, sizeof *out);
    out->outcome = ISO_OPT_FAILED;
    out->f = out->max_violation = NAN;
    memcpy(out->algorithm, alg, sizeof alg);
    if (!ms || !p || iso_problem_n_vars(p) != ms->n || iso_problem_n_constraints(p) != ms->m || ms->added == 0 ||
        ms->finished) {
        iso_fmt(msg, msz, "iso_multistart_finish: %s",
                !ms               ? "handle is NULL"
                : ms->finished    ? "already finished"
                : ms->added == 0  ? "no start was added"
                                  : "not the handle's problem");
        return ISO_ERR_INVALID;
    }
    ms->finished = 1;
    const iso_opt_settings *s = &ms->s;
    /* A caller that ran the starts elsewhere and stopped adding them on a
     * signal: the same flag says so here. */
    if (s->interrupt && s->interrupt(s->interrupt_ctx)) ms->interrupted = 1;
    size_t n = ms->n, m = ms->m, n_opt = ms->n_opt;
    out->starts = ms->added;
    out->n_optima = n_opt;
    out->starts_infeasible = ms->infeasible;
    out->starts_unconfirmed = ms->unconfirmed;
    if (ms->interrupted)
        iso_fmt(out->stop_rule, sizeof out->stop_rule, "interrupted after %zu starts", ms->added);
    else if (ms->stalled)
        iso_fmt(out->stop_rule, sizeof out->stop_rule, "no better optimum in the last %d starts",
                s->multistart_stall_starts);
    else
        iso_fmt(out->stop_rule, sizeof out->stop_rule, "multistart_max_starts (%d) reached",
                s->multistart_max_starts);
    out->n = n;
    out->m = m;
    out->x = calloc(n, sizeof *out->x);
    out->g = calloc(m ? m : 1, sizeof *out->g);
    out->multipliers = calloc(m ? m : 1, sizeof *out->multipliers);
    out->optima = n_opt ? calloc(n_opt, sizeof *out->optima) : NULL;
    if (!out->x || !out->g || !out->multipliers || (n_opt && !out->optima)) {
        iso_opt_result_free(out);
        iso_fmt(out->reason, sizeof out->reason, "out of memory");
        iso_fmt(msg, msz, "out of memory");
        return ISO_ERR_NOMEM;
    }
    if (n_opt) {
        ms_opt *opt = ms->opt;
        qsort(opt, n_opt, sizeof *opt, cmp_opt);
        for (size_t j = 0; j < n_opt; j++) {
            iso_opt_optimum *q = &out->optima[j];
            q->x = opt[j].x; /* moved: the handle no longer owns it */
            opt[j].x = NULL;
            q->f = opt[j].f;
            q->max_violation = opt[j].viol;
            q->outcome = opt[j].outcome;
            q->count = opt[j].count;
            q->first_start = opt[j].first;
            /* "optimal" means a KKT point within multistart_kkt_tol: a
             * local method's convergence test alone passed at points of
             * tune-case01-layout where |grad f| is 1e16 (ln E next to a
             * notch), which are no stationary points. */
            q->kkt_residual = kkt_residual(p, q->x, ms->lo, ms->hi, n, m);
            if (q->outcome == ISO_OPT_OPTIMAL && !(q->kkt_residual <= s->multistart_kkt_tol)) {
                q->outcome = ISO_OPT_FEASIBLE;
                out->optima_not_kkt++;
            }
        }
        /* Distinct values: each starts at an optimum more than f_tol above
         * the value's first (lowest) optimum. */
        double lev = out->optima[0].f;
        out->n_values = 1;
        for (size_t j = 1; j < n_opt; j++) {
            if (!(fabs(out->optima[j].f - lev) <= s->multistart_f_tol * fmax(fabs(lev), fabs(out->optima[j].f)))) {
                lev = out->optima[j].f;
                out->n_values++;
            }
            out->optima[j].value_index = out->n_values - 1;
        }
        memcpy(out->x, out->optima[0].x, n * sizeof *out->x);
        out->kkt_residual = out->optima[0].kkt_residual;
        memcpy(out->multipliers, opt[0].mult, (m ? m : 1) * sizeof *out->multipliers);
        out->outcome = out->optima[0].outcome;
        /* The handle's optima are gone: it can only be destroyed now. */
        ms_free(ms->opt, ms->n_opt);
        ms->opt = NULL;
        ms->n_opt = ms->cap = 0;
        ms->stopped = 1;
    } else if (ms->interrupted && ms->intr.x &&
               (!ms->have_least || ms->intr.max_violation <= s->constraint_tol ||
                ms->intr.max_violation < ms->least.max_violation)) {
        memcpy(out->x, ms->intr.x, n * sizeof *out->x);
        memcpy(out->multipliers, ms->intr.multipliers, (m ? m : 1) * sizeof *out->multipliers);
    } else if (ms->have_least) {
        memcpy(out->x, ms->least.x, n * sizeof *out->x);
        memcpy(out->multipliers, ms->least.multipliers, (m ? m : 1) * sizeof *out->multipliers);
        out->outcome = ms->least.outcome;
    }
    /* Certify the reported point as iso_optimize does: re-evaluated. */
    double f = NAN;
    iso_status est = iso_problem_eval(p, out->x, &f, NULL, m ? out->g : NULL, NULL);
    int evaluated = est == ISO_OK && !isnan(f);
    for (size_t i = 0; i < m; i++) evaluated = evaluated && !isnan(out->g[i]);
    out->f = evaluated ? f : NAN;
    out->max_violation = evaluated ? fmax(0, opt_max_g(out->g, m)) : NAN;
    if (!evaluated) out->outcome = ISO_OPT_FAILED;
    else if (ms->interrupted) out->outcome = ISO_OPT_INTERRUPTED;
    out->evaluations = ms->evals;
    out->seconds = opt_now_seconds() - ms->t0;
    if (n_opt) {
        /* The best value as the text report's row 1 counts it: every
         * optimum within multistart_f_tol of the best (value_index 0), the
         * starts that ended at any of them and the first such start; and
         * the reported design's own count, which is one of those optima
         * (it said "the best found 1 times, first by start 15" where row 1
         * read 10 optima, found 10, first 0). */
        size_t nb = 0, found = 0, first = out->optima[0].first_start;
        for (size_t j = 0; j < n_opt && out->optima[j].value_index == 0; j++, nb++) {
            found += out->optima[j].count;
            if (out->optima[j].first_start < first) first = out->optima[j].first_start;
        }
        char own[96] = "";
        if (nb > 1)
            iso_fmt(own, sizeof own, "; the design reported was reached by %zu start%s, first start %zu",
                    out->optima[0].count, out->optima[0].count == 1 ? "" : "s", out->optima[0].first_start);
        iso_fmt(out->reason, sizeof out->reason,
                "multistart with %.*s: best of %zu starts, %zu distinct optima with %zu distinct "
                "values (the best value reached by %zu start%s at %zu distinct optim%s, first by start %zu%s), "
                "%zu starts infeasible, %zu "
                "ends that a local run did not re-solve to themselves; stopped: %s",
                (int)sizeof s->local_algorithm - 1, s->local_algorithm, out->starts, n_opt, out->n_values,
                found, found == 1 ? "" : "s", nb, nb == 1 ? "um" : "a", first, own, out->starts_infeasible,
                out->starts_unconfirmed, out->stop_rule);
    } else
        iso_fmt(out->reason, sizeof out->reason,
                "multistart with %.*s: no start of %zu ended feasible; the least infeasible: %s",
                (int)sizeof s->local_algorithm - 1, s->local_algorithm, out->starts,
                ms->have_least ? ms->least.reason : "none evaluated");
    if (out->optima_not_kkt)
        opt_reason_add(out->reason, sizeof out->reason,
                       "; %zu optima that the local method called converged fail the KKT check "
                       "(residual > multistart_kkt_tol %.3g): kept as feasible%s",
                       out->optima_not_kkt, s->multistart_kkt_tol,
                       n_opt && out->optima[0].outcome == ISO_OPT_FEASIBLE &&
                               !(out->optima[0].kkt_residual <= s->multistart_kkt_tol)
                           ? ", the best among them"
                           : "");
    /* The best is not certified, but a worse optimum is: name it, so the
     * proven design is not hidden behind a slightly better unproven one. */
    if (n_opt && out->optima[0].outcome != ISO_OPT_OPTIMAL)
        for (size_t j = 1; j < n_opt; j++)
            if (out->optima[j].outcome == ISO_OPT_OPTIMAL) {
                opt_reason_add(out->reason, sizeof out->reason,
                               "; best certified: optima[%zu], scaled objective %.9g (the best %.9g)", j,
                               out->optima[j].f, out->optima[0].f);
                break;
            }
    if (ms->interrupted)
        opt_reason_add(out->reason, sizeof out->reason, "; interrupted: %s", n_opt ? "the best optimum of the finished starts"
                       : out->max_violation <= s->constraint_tol ? "the interrupted start's best feasible point"
                                                                 : "the least infeasible point seen");
    if (!evaluated)
        opt_reason_add(out->reason, sizeof out->reason, "; the reported point cannot be evaluated (%s)",
                       est != ISO_OK ? iso_problem_message(p) : "not a number");
    if (s->log)
        fprintf(s->log, "# multistart: %s, f %.9e, %zu starts, %zu optima, %zu evaluations, %.3f s\n",
                iso_opt_outcome_name(out->outcome), out->f, out->starts, n_opt, out->evaluations, out->seconds);
    iso_fmt(msg, msz, "%s", out->reason);
    return ISO_OK;
}

iso_status opt_multistart_run(iso_problem *p, const iso_opt_settings *s, iso_opt_result *out,
                              char *msg, size_t msz)
{
    char buf[sizeof out->reason];
    iso_status st;
    iso_multistart *ms = iso_multistart_create(p, s, &st, buf, sizeof buf);
    int stop = ms ? 0 : -2;
    for (size_t k = 0; stop == 0; k++) {
        /* interrupted between starts: finish with those added (at least one) */
        if (k > 0 && s->interrupt && s->interrupt(s->interrupt_ctx)) break;
        iso_opt_result rk;
        char em[sizeof out->reason];
        st = iso_multistart_run_start(ms, p, k, &rk, em, sizeof em);
        if (st == ISO_OK) stop = iso_multistart_add(ms, &rk);
        iso_opt_result_free(&rk);
        if (st != ISO_OK) {
            iso_fmt(buf, sizeof buf, "multistart, start %zu: %s", k, em);
            stop = -2;
        } else if (stop < 0) {
            st = ISO_ERR_NOMEM;
            iso_fmt(buf, sizeof buf, "out of memory");
        }
    }
    if (stop < 0) {
        iso_multistart_destroy(ms);
        iso_fmt(out->reason, sizeof out->reason, "%s", buf);
        iso_fmt(msg, msz, "%s", buf);
        return st;
    }
    st = iso_multistart_finish(ms, p, out, msg, msz);
    iso_multistart_destroy(ms);
    return st;
}
