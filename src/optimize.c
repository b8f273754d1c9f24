/* iso_optimize: NLopt and Ipopt behind one certified interface.
 *
 * Every optimizer sees the problem of problem.c,
 *   minimise f(x)  subject to  g_i(x) <= 0 (i < m),  lo <= x <= hi,
 * in the scaled variables. Whatever the optimizer returns, the result is
 * certified here:
 *   - every evaluation goes through one cache (f, grad f, g and the Jacobian
 *     computed together, once per x) that also tracks the best feasible point
 *     seen (max(0, g_i) <= constraint_tol, lo <= x <= hi, lowest f) and the
 *     least infeasible one (lowest max(0, g_i), then lowest f);
 *   - the reported point is the best feasible point seen, or the least
 *     infeasible when none was feasible, re-evaluated after the run;
 *   - the outcome comes from that re-evaluation and the optimizer's own
 *     return code: "converged but infeasible" is reported as infeasible;
 *   - but "infeasible" only after the feasibility phase (opt_nlopt.c) has
 *     failed: when no feasible point was seen, the violation is minimised
 *     from the optimizer's last point, from the start and over the bounds,
 *     and from a feasible point found the local method is restarted. SLSQP
 *     can end at its start or in a basin of its merit function on designs
 *     that ipopt, MMA and DIRECT-L solve (problems/uh60class).
 *
 * The back ends: opt_nlopt.c (every NLopt algorithm and its phases) and
 * opt_ipopt.c (the loader and the Ipopt run); they share opt_ctx
 * (optimize_internal.h) and evaluate through opt_ctx_eval only.
 *
 * Budgets: max_evaluations bounds the optimizer's evaluations, restarts
 * included (Ipopt: its iterations); each feasibility phase start has its own
 * feasibility_max_evaluations and max_seconds. A global algorithm (GN_ISRES, GN_DIRECT_L, MLSL) left at
 * the default 2000 gets global_max_evaluations. For the two-phase algorithms
 * the polish keeps polish_fraction of the budget (and of max_seconds), plus
 * whatever the global phase left unused.
 *
 * "multistart" (opt_multistart.c) is a loop over this certified run
 * (opt_run_from) from many starts; iso_optimize only dispatches to it.
 *
 * Nothing here prints to stdout: progress goes to settings.log only.
 */
#include "optimize_internal.h"
#include "problem.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define OPT_DEFAULT_EVALS 2000

/* ------------------------------------------------------------------------ */
/* Settings                                                                  */
/* ------------------------------------------------------------------------ */

void iso_opt_settings_default(iso_opt_settings *s)
{
    if (!s) return;
    memset(s, 0, sizeof *s);
    iso_fmt(s->algorithm, sizeof s->algorithm, "nlopt:LD_SLSQP");
    iso_fmt(s->local_algorithm, sizeof s->local_algorithm, "nlopt:LD_SLSQP");
    s->xtol_rel = 1e-8;
    s->ftol_rel = 1e-10;
    s->constraint_tol = 1e-8;
    s->max_evaluations = 0; /* the method's: OPT_DEFAULT_EVALS, or global_max_evaluations */
    s->max_seconds = 60;
    s->seed = 1;
    s->population = 0;
    s->log = NULL;
    s->verbose = 0;
    s->global_max_evaluations = 20000;
    s->polish_fraction = 0.1;
    s->penalty_rho = 1e6;
    s->global_log_every = 100;
    s->ipopt_tol = 1e-8;
    s->feasibility_phase = 1;
    s->feasibility_max_evaluations = 500;
    s->feasibility_global_evaluations = 2000;
    s->feasibility_margin = 1e-4;
    s->stall_evaluations = 10;
    s->restart_after_phase = 1;
    s->multistart_max_starts = 64;
    s->multistart_stall_starts = 20;
    s->multistart_x_tol = 1e-3;
    s->multistart_f_tol = 1e-6;
    s->multistart_kkt_tol = 1e-6;
    s->kkt_tol = 1e-6;
    s->interrupt = NULL;
    s->interrupt_ctx = NULL;
    s->bound_tol = 1e-6;
    s->flat_tol = 1e-6;
}

static const opt_alg_info alg_table[] = {
    {"ipopt", ALG_IPOPT, 0, 0, 1},
    {"nlopt:LD_MMA", ALG_MMA, 0, 1, 1},
    {"nlopt:LD_SLSQP", ALG_SLSQP, 0, 1, 1},
    {"nlopt:LN_COBYLA", ALG_COBYLA, 0, 1, 0},
    {"nlopt:GN_ISRES", ALG_ISRES, 1, 0, 0},
    {"nlopt:GN_DIRECT_L", ALG_DIRECT_L, 1, 0, 0},
    {"nlopt:AUGLAG", ALG_AUGLAG, 0, 0, 0},
    {"nlopt:MLSL", ALG_MLSL, 1, 0, 0},
    {"multistart", ALG_MULTISTART, 0, 0, 0},
};
#define N_ALGS (sizeof alg_table / sizeof alg_table[0])

const opt_alg_info *opt_alg_find(const char *field, size_t size)
{
    if (!memchr(field, 0, size)) return NULL;
    for (size_t i = 0; i < N_ALGS; i++)
        if (strcmp(field, alg_table[i].name) == 0) return &alg_table[i];
    return NULL;
}

static void alg_list(char *buf, size_t size, int local_only)
{
    size_t used = 0;
    buf[0] = 0;
    for (size_t i = 0; i < N_ALGS; i++) {
        if (local_only && !alg_table[i].local_ok) continue;
        int w = snprintf(buf + used, size - used, "%s%s", used ? ", " : "", alg_table[i].name);
        if (w < 0 || (size_t)w >= size - used) break;
        used += (size_t)w;
    }
}

iso_status iso_opt_settings_validate(const iso_opt_settings *s, char *msg, size_t ms)
{
    char list[320];
    if (msg && ms) msg[0] = 0;
    if (!s) {
        iso_fmt(msg, ms, "optimizer settings are NULL");
        return ISO_ERR_INVALID;
    }
    if (!opt_alg_find(s->algorithm, sizeof s->algorithm)) {
        alg_list(list, sizeof list, 0);
        iso_fmt(msg, ms, "unknown algorithm \"%.*s\" (known: %s)", (int)sizeof s->algorithm,
                s->algorithm, list);
        return ISO_ERR_INVALID;
    }
    const opt_alg_info *li = opt_alg_find(s->local_algorithm, sizeof s->local_algorithm);
    if (!li || !li->local_ok) {
        alg_list(list, sizeof list, 1);
        iso_fmt(msg, ms,
                "local_algorithm \"%.*s\" is not a constrained local NLopt method (use %s)",
                (int)sizeof s->local_algorithm, s->local_algorithm, list);
        return ISO_ERR_INVALID;
    }
    /* Real settings: finite, in [0, 1) or (0, 1) or (0, inf). */
    enum { UNIT0, UNIT, POS };
    struct {
        const char *name;
        double v;
        int range;
    } f[] = {{"xtol_rel", s->xtol_rel, UNIT0},
             {"ftol_rel", s->ftol_rel, UNIT0},
             {"constraint_tol", s->constraint_tol, UNIT},
             {"polish_fraction", s->polish_fraction, UNIT},
             {"penalty_rho", s->penalty_rho, POS},
             {"ipopt_tol", s->ipopt_tol, UNIT},
             {"feasibility_margin", s->feasibility_margin, UNIT0},
             {"multistart_x_tol", s->multistart_x_tol, UNIT},
             {"multistart_f_tol", s->multistart_f_tol, UNIT},
             {"multistart_kkt_tol", s->multistart_kkt_tol, UNIT},
             {"kkt_tol", s->kkt_tol, UNIT},
             {"bound_tol", s->bound_tol, UNIT0},
             {"flat_tol", s->flat_tol, UNIT0}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
        double v = f[i].v;
        int bad = !isfinite(v) || v < 0 || (f[i].range != UNIT0 && v == 0) ||
                  (f[i].range != POS && v >= 1);
        if (bad) {
            iso_fmt(msg, ms, "setting %s = %g is out of range (%s)", f[i].name, v,
                    f[i].range == UNIT0 ? "[0, 1)" : f[i].range == UNIT ? "(0, 1)" : "> 0");
            return ISO_ERR_INVALID;
        }
    }
    struct {
        const char *name;
        int v, min;
    } k[] = {{"max_evaluations", s->max_evaluations, 0},
             {"global_max_evaluations", s->global_max_evaluations, 1},
             {"global_log_every", s->global_log_every, 1},
             {"feasibility_max_evaluations", s->feasibility_max_evaluations, 1},
             {"feasibility_global_evaluations", s->feasibility_global_evaluations, 0},
             {"stall_evaluations", s->stall_evaluations, 0},
             {"restart_after_phase", s->restart_after_phase, 0},
             {"feasibility_phase", s->feasibility_phase, 0},
             {"multistart_max_starts", s->multistart_max_starts, 1},
             {"multistart_stall_starts", s->multistart_stall_starts, 0}};
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
        if (k[i].v < k[i].min) {
            if (k[i].min == 1)
                iso_fmt(msg, ms, "setting %s = %d must be positive", k[i].name, k[i].v);
            else
                iso_fmt(msg, ms, "setting %s = %d must be >= 0", k[i].name, k[i].v);
            return ISO_ERR_INVALID;
        }
    if (s->feasibility_phase > 1 || s->restart_after_phase > 1) {
        int fp = s->feasibility_phase > 1;
        iso_fmt(msg, ms, "setting %s = %d must be 0 or 1",
                fp ? "feasibility_phase" : "restart_after_phase",
                fp ? s->feasibility_phase : s->restart_after_phase);
        return ISO_ERR_INVALID;
    }
    if (isnan(s->max_seconds) || !(s->max_seconds > 0)) {
        iso_fmt(msg, ms, "setting max_seconds = %g must be positive", s->max_seconds);
        return ISO_ERR_INVALID;
    }
    if (s->population < 0) {
        iso_fmt(msg, ms, "setting population = %d must be >= 0 (0: NLopt's default)",
                s->population);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

const char *iso_opt_outcome_name(iso_opt_outcome o)
{
    switch (o) {
    case ISO_OPT_OPTIMAL: return "optimal";
    case ISO_OPT_FEASIBLE: return "feasible";
    case ISO_OPT_INFEASIBLE: return "infeasible";
    case ISO_OPT_FAILED: return "failed";
    case ISO_OPT_INTERRUPTED: return "interrupted";
    }
    return "unknown";
}

void iso_opt_result_free(iso_opt_result *r)
{
    if (!r) return;
    free(r->x);
    free(r->g);
    free(r->multipliers);
    r->x = r->g = r->multipliers = NULL;
    free(r->at_bound);
    free(r->fixed);
    free(r->flat);
    free(r->flat_whole_range);
    r->at_bound = r->fixed = r->flat_whole_range = NULL;
    r->flat = NULL;
    r->n_flat = 0;
    free(r->travel);
    r->travel = NULL;
    r->n_travel = r->travel_exceeds = 0;
    for (size_t i = 0; r->optima && i < r->n_optima; i++) free(r->optima[i].x);
    free(r->optima);
    r->optima = NULL;
    r->n_optima = 0;
}

/* ------------------------------------------------------------------------ */
/* The evaluation cache and the incumbents                                   */
/* ------------------------------------------------------------------------ */

double opt_max_g(const double *g, size_t m)
{
    double v = -INFINITY;
    for (size_t i = 0; i < m; i++) v = fmax(v, g[i]);
    return v;
}

int opt_in_bounds(const opt_ctx *c, const double *x)
{
    for (size_t k = 0; k < c->n; k++)
        if (!(x[k] >= c->lo[k]) || !(x[k] <= c->hi[k])) return 0;
    return 1;
}

size_t opt_ctx_evaluations(const opt_ctx *c)
{
    return iso_problem_evaluations(c->p) - c->evals0;
}

void opt_reason_add(char *buf, size_t size, const char *fmt, ...)
{
    size_t used = strlen(buf);
    if (used + 1 >= size) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + used, size - used, fmt, ap);
    va_end(ap);
}

/* Monotonic seconds; 0 if the clock cannot be read (then every elapsed
 * time is 0 and only the optimizers' own max_seconds limits apply). */
double opt_now_seconds(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) return 0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void track(opt_ctx *c, const double *x, double f, const double *g)
{
    if (!opt_in_bounds(c, x)) return;
    double viol = fmax(0, opt_max_g(g, c->m));
    if (viol <= c->ctol && (!c->have_feas || f < c->feas_f)) {
        c->have_feas = 1;
        c->feas_f = f;
        memcpy(c->feas_x, x, c->n * sizeof *x);
    }
    if (!c->have_any || viol < c->any_viol || (viol == c->any_viol && f < c->any_f)) {
        c->have_any = 1;
        c->any_viol = viol;
        c->any_f = f;
        memcpy(c->any_x, x, c->n * sizeof *x);
    }
}

/* One progress line: the point just evaluated and the incumbent. */
static void log_line(opt_ctx *c)
{
    double gcur = c->ok ? opt_max_g(c->cg, c->m) : NAN;
    c->n_lines++;
    fprintf(c->log, "iter %4zu  f % .6e  max(g) % .1e  evals %zu", c->n_lines,
            c->ok ? c->cf : NAN, gcur, opt_ctx_evaluations(c));
    if (c->have_feas)
        fprintf(c->log, "  best feasible f % .6e\n", c->feas_f);
    else if (c->have_any)
        fprintf(c->log, "  none feasible yet, least violation %.1e\n", c->any_viol);
    else
        fprintf(c->log, "\n");
}

/* Evaluate at x (with derivatives if deriv or the phase wants them), unless
 * x is the cached point. Returns 1 when the values are usable. A point that
 * cannot be evaluated gets f = g_i = HUGE_VAL and zero derivatives, so that
 * the optimizers back away from it. No allocation.
 * Interrupted (settings.interrupt returned nonzero): the point of that check
 * is still evaluated, then nothing more: the caches stay as they are and the
 * back end stops at its next callback (nlopt_force_stop, Ipopt's
 * intermediate callback), so an optimizer that does not look at the stop at
 * once (a subproblem of AUGLAG or MLSL) costs no further model solves. */
int opt_ctx_eval(opt_ctx *c, const double *x, int deriv)
{
    size_t n = c->n, m = c->m;
    if (c->interrupted) return c->ok;
    if (c->interrupt && c->interrupt(c->interrupt_ctx)) c->interrupted = 1;
    if (c->valid && (c->has_deriv || !deriv) && memcmp(x, c->cx, n * sizeof *x) == 0)
        return c->ok;
    int d = deriv || c->want_deriv;
    memcpy(c->cx, x, n * sizeof *x);
    double f = NAN;
    int x_ok = 1;
    for (size_t k = 0; k < n; k++) x_ok = x_ok && isfinite(x[k]);
    /* An optimizer that broke down (SLSQP inside AUGLAG on an infeasible
     * problem does) may propose NaN: never pass that to the problem. */
    iso_status st = x_ok ? iso_problem_eval(c->p, c->cx, &f, d ? c->cgrad : NULL,
                                            m ? c->cg : NULL, d && m ? c->cjac : NULL)
                         : ISO_ERR_INVALID;
    int ok = st == ISO_OK && !isnan(f);
    for (size_t i = 0; ok && i < m; i++) ok = !isnan(c->cg[i]);
    if (ok && d) {
        for (size_t k = 0; ok && k < n; k++) ok = isfinite(c->cgrad[k]);
        for (size_t k = 0; ok && k < m * n; k++) ok = isfinite(c->cjac[k]);
    }
    c->valid = 1;
    c->has_deriv = d;
    c->ok = ok;
    if (ok) {
        c->cf = f;
        track(c, c->cx, f, c->cg);
    } else {
        if (c->n_fail++ == 0)
            iso_fmt(c->fail_msg, sizeof c->fail_msg, "%s",
                    !x_ok          ? "the optimizer proposed a point that is not finite"
                    : st != ISO_OK ? iso_problem_message(c->p)
                                   : "the problem returned a value that is not a number");
        c->cf = HUGE_VAL;
        for (size_t i = 0; i < m; i++) c->cg[i] = HUGE_VAL;
        memset(c->cgrad, 0, n * sizeof *c->cgrad);
        memset(c->cjac, 0, (m && n ? m * n : 1) * sizeof *c->cjac);
        c->has_deriv = 1; /* the zeros serve any request */
    }
    c->n_points++;
    if (c->log && c->log_every && c->n_points % c->log_every == 0) log_line(c);
    return ok;
}

static void ctx_free(opt_ctx *c)
{
    free(c->cx);
    c->cx = NULL;
}

static iso_status ctx_alloc(opt_ctx *c, iso_problem *p)
{
    size_t n = p->n, m = p->m, m1 = m ? m : 1, mn = m && n ? m * n : 1;
    if (m && n > SIZE_MAX / sizeof(double) / m) return ISO_ERR_NOMEM;
    /* cx, cgrad, feas_x, any_x, lo, hi (n each), cg (m), cjac (m n) */
    double *b = calloc(6 * n + m1 + mn, sizeof *b);
    if (!b) return ISO_ERR_NOMEM;
    c->cx = b;
    c->cgrad = b + n;
    c->feas_x = b + 2 * n;
    c->any_x = b + 3 * n;
    double *lo = b + 4 * n, *hi = b + 5 * n;
    c->cg = b + 6 * n;
    c->cjac = c->cg + m1;
    iso_problem_bounds(p, lo, hi);
    c->lo = lo;
    c->hi = hi;
    c->p = p;
    c->n = n;
    c->m = m;
    return ISO_OK;
}

/* ------------------------------------------------------------------------ */
/* The feasibility phase and the restart                                     */
/* ------------------------------------------------------------------------ */

/* What the phase needs of the run. */
typedef struct {
    opt_ctx *c;
    const iso_opt_settings *set;
    const opt_alg_info *alg, *loc;
    int maxeval;   /* the optimizer's budget (restart included) */
    double t0;     /* when the run started */
    const double *tol;
} opt_run;

/* One rerun of the local method from x on what is left of the budget: the
 * requested method when it is local (Ipopt included), else the
 * local_algorithm of its polish (ra). After the feasibility phase, and
 * after a convergence claim that fails the KKT check. */
static iso_status local_restart(opt_ctx *c, const iso_opt_settings *set, const opt_alg_info *ra, int left,
                                double tleft, const double *tol, double *x, double *mult, opt_rc *cls,
                                const char *label, char *reason, size_t rsize, char *err, size_t esize)
{
    if (ra->id == ALG_IPOPT) {
        iso_opt_settings rs = *set;
        rs.max_evaluations = left;
        rs.max_seconds = tleft;
        return opt_ipopt_run(c, &rs, x, mult, cls, reason, rsize, err, esize);
    }
    *cls = opt_nlopt_local(c, set, ra, left, tleft, tol, x, label, reason, rsize);
    return ISO_OK;
}

/* No feasible point seen: minimise the violation from the optimizer's last
 * point x, from the start x0 and over the bounds (DIRECT-L), stopping at the
 * first feasible point; from it, rerun the local method once with what is
 * left of the budget (a restart starts feasible, so the phase never runs a
 * second time). xf is workspace (n). Updates *cls and x (the restart's
 * final point) and the result's phase fields. ISO_OK, or the status of an
 * Ipopt restart that could not run (err set). */
static iso_status feasibility_and_restart(const opt_run *run, double *x, const double *x0,
                                          double *xf, opt_rc *cls, iso_opt_result *out,
                                          char *reason, size_t rsize, char *err, size_t esize)
{
    opt_ctx *c = run->c;
    const iso_opt_settings *set = run->set;
    size_t n = c->n;
    const double *from[3] = {opt_in_bounds(c, x) ? x : c->have_any ? c->any_x : x0, x0, x0};
    const char *label[3] = {"feasibility phase from the last point",
                            "feasibility phase from the start",
                            "feasibility phase over the bounds (DIRECT-L)"};
    int finite_box = 1, converged = 0;
    for (size_t k = 0; k < n; k++) finite_box = finite_box && isfinite(c->hi[k] - c->lo[k]);
    out->feasibility_phase_used = 1;
    for (int k = 0; k < 3 && !c->have_feas && !c->interrupted; k++) {
        if (k == 1 && memcmp(from[0], x0, n * sizeof *x0) == 0) continue; /* same start */
        if (k == 2 && (!finite_box || set->feasibility_global_evaluations == 0)) break;
        /* Its own budget, so that a run that spent max_evaluations is not
         * called infeasible without the phase. */
        memmove(xf, from[k], n * sizeof *xf);
        size_t e0 = opt_ctx_evaluations(c);
        opt_rc fc = opt_nlopt_feasibility(
            c, set, k == 2,
            k == 2 ? set->feasibility_global_evaluations : set->feasibility_max_evaluations,
            set->max_seconds, xf, label[k], reason, rsize);
        out->feasibility_evaluations += opt_ctx_evaluations(c) - e0;
        if (fc == RC_CONVERGED) converged = 1;
        if (fc == RC_ERROR) break;
    }
    if (!c->have_feas) {
        /* A minimum of the violation above zero: the run ended infeasible,
         * even where the optimizer itself broke down. */
        if (converged && *cls == RC_BROKE) *cls = RC_STOPPED;
        return ISO_OK;
    }
    out->feasibility_phase_found = 1;
    if (c->interrupted) return ISO_OK;
    int left = run->maxeval - (int)opt_ctx_evaluations(c);
    double tleft = set->max_seconds - (opt_now_seconds() - run->t0);
    if (!set->restart_after_phase || left <= 0 || !(tleft > 0)) {
        *cls = RC_STOPPED; /* feasible, without a proof of optimality */
        return ISO_OK;
    }
    /* The restart: the requested method when it is local (Ipopt included),
     * else the local_algorithm of its polish. */
    out->restarts++;
    memcpy(x, c->feas_x, n * sizeof *x);
    const opt_alg_info *ra = run->alg->local_ok || run->alg->id == ALG_IPOPT ? run->alg : run->loc;
    iso_status st = local_restart(c, set, ra, left, tleft, run->tol, x, out->multipliers, cls, "restart", reason,
                                  rsize, err, esize);
    if (st != ISO_OK) return st;
    c->log_every = 0;
    if (opt_in_bounds(c, x)) opt_ctx_eval(c, x, 0);
    return ISO_OK;
}

/* ------------------------------------------------------------------------ */
/* Result flags: bounds, fixed variables, flat directions                    */
/* ------------------------------------------------------------------------ */

/* The three LAPACK steps of dgesvd's M >= N path (the Fortran symbols, as
 * src/lapack.h declares the others): bidiagonalise, form P^T, and QR-iterate
 * the bidiagonal. Called one by one rather than through dgesvd because
 * dgesvd's driver (its workspace queries) needs the Fortran run-time library,
 * and these three do not, so the reference LAPACK links statically without
 * it (meson.build; docs/speed.md, "Start-up"). */
void dgebrd_(const int *m, const int *n, double *a, const int *lda, double *d, double *e,
             double *tauq, double *taup, double *work, const int *lwork, int *info);
void dorgbr_(const char *vect, const int *m, const int *n, const int *k, double *a,
             const int *lda, const double *tau, double *work, const int *lwork, int *info);
void dbdsqr_(const char *uplo, const int *n, const int *ncvt, const int *nru, const int *ncc,
             double *d, double *e, double *vt, const int *ldvt, double *u, const int *ldu,
             double *c, const int *ldc, double *work, int *info);

/* Constraints with g_i >= -OPT_ACTIVE_G (scaled) are active, as in the KKT
 * check of multistart. */
#define OPT_ACTIVE_G 1e-5
/* The stacked Jacobian's sample step, in range-scaled variables. */
#define OPT_FLAT_STEP 1e-2

/* Rows of the stacked Jacobian at y: row 0 = grad f, row 1 + a = grad g_act[a],
 * over the free variables F (each column scaled by the variable's width w),
 * into S (ld rows, column-major) from row r0. 0 when y cannot be evaluated. */
static int flat_rows(iso_problem *p, const double *y, const size_t *F, const double *w, size_t nf,
                     const size_t *act, size_t na, double *grad, double *g, double *jac, double *S,
                     size_t ld, size_t r0)
{
    size_t n = iso_problem_n_vars(p), m = iso_problem_n_constraints(p);
    double f;
    if (iso_problem_eval(p, y, &f, grad, m ? g : NULL, m ? jac : NULL) != ISO_OK || !isfinite(f)) return 0;
    for (size_t j = 0; j < nf; j++) {
        S[r0 + j * ld] = grad[F[j]] * w[j];
        for (size_t a = 0; a < na; a++) S[r0 + 1 + a + j * ld] = jac[act[a] * n + F[j]] * w[j];
    }
    for (size_t q = 0; q < (1 + na) * nf; q++)
        if (!isfinite(S[r0 + q % (1 + na) + q / (1 + na) * ld])) return 0;
    return 1;
}

/* SVD of the nr x nf matrix A (column-major, leading dimension nr; destroyed;
 * room for max(nr, nf) x nf doubles): singular values sv (nf, descending,
 * zero past min(nr, nf)) and VT (nf x nf, row j the j-th right singular
 * vector). 0 on a LAPACK failure or out of memory.
 *
 *   A = Q B P^T (dgebrd),  B = U_B S V_B^T (dbdsqr, applied to P^T),
 *   so VT = V_B^T P^T.
 * A short A (nr < nf) is padded with zero rows to nf x nf: the rows add only
 * zero singular values, whose right vectors complete the null space, as
 * dgesvd's JOBVT = 'A' does. */
int opt_svd_vt(double *A, size_t nr, size_t nf, double *sv, double *VT)
{
    size_t mr = nr;
    if (nr < nf) {
        /* widen the leading dimension in place, last column first */
        for (size_t j = nf; j-- > 0;) {
            for (size_t i = nr; i-- > 0;) A[i + j * nf] = A[i + j * nr];
            for (size_t i = nr; i < nf; i++) A[i + j * nf] = 0;
        }
        mr = nf;
    }
    int M = (int)mr, N = (int)nf, lda = M > 0 ? M : 1, ldvt = N, zero = 0, one = 1, query = -1,
        info = 0;
    double q1 = 0, q2 = 0, dum = 0;
    dgebrd_(&M, &N, A, &lda, sv, &dum, &dum, &dum, &q1, &query, &info);
    if (info != 0) return 0;
    dorgbr_("P", &N, &N, &N, VT, &ldvt, &dum, &q2, &query, &info);
    if (info != 0) return 0;
    size_t lw = (size_t)fmax(fmax(q1, q2), 4.0 * N);
    int lwork = (int)lw;
    /* e (N), tauq (N), taup (N), work (lw) */
    double *e = malloc((3 * nf + lw) * sizeof *e);
    if (!e) return 0;
    double *tauq = e + nf, *taup = tauq + nf, *work = taup + nf;
    dgebrd_(&M, &N, A, &lda, sv, e, tauq, taup, work, &lwork, &info);
    if (info == 0) {
        /* the upper triangle of A holds P's reflectors (dgesvd's DLACPY 'U') */
        for (size_t j = 0; j < nf; j++)
            for (size_t i = 0; i < nf; i++) VT[i + j * nf] = i <= j ? A[i + j * mr] : 0;
        dorgbr_("P", &N, &N, &N, VT, &ldvt, taup, work, &lwork, &info);
    }
    if (info == 0) dbdsqr_("U", &N, &N, &zero, &zero, sv, e, VT, &ldvt, &dum, &one, &dum, &one, work, &info);
    free(e);
    for (size_t j = nr < nf ? nr : nf; j < nf; j++) sv[j] = 0;
    return info == 0;
}

/* The flags of a certified x: at_bound, fixed and the flat directions.
 *
 * Flat: with J(y) = [grad f; grad g_active](y) over the free variables
 * (neither fixed nor at a bound), columns scaled by the widths w_k = hi_k -
 * lo_k, a direction d with J(y) d = 0 for every y near x changes neither f
 * nor an active constraint. J(x) alone does not tell: at an interior
 * minimum grad f = 0 and every direction would pass. So the candidates are
 * the null directions v of J(x) (singular value <= flat_tol sigma_max, or
 * beyond its rank), and the test is the SVD of
 *   S = [J(x); J(x + h v_1); J(x - h v_1); ...],   h = 1 % of the range,
 * every row divided by its own norm (a gradient of 1e16 next to a notch
 * must not hide the others; the component of a row along a flat direction
 * is zero, or roundoff of that row, whatever its size): the right
 * singular vectors of S with sigma <= flat_tol sigma_max(S) are the flat
 * directions. Nothing is reported when a sample cannot be evaluated. */
static void result_flags(iso_problem *p, const iso_opt_settings *set, iso_opt_result *out)
{
    size_t n = out->n, m = out->m, m1 = m ? m : 1;
    if (!out->x || !isfinite(out->f) || n == 0 || n > INT_MAX / 8) return;
    out->at_bound = calloc(n, sizeof *out->at_bound);
    out->fixed = calloc(n, sizeof *out->fixed);
    double *lo = malloc(2 * n * sizeof *lo);
    if (!out->at_bound || !out->fixed || !lo) {
        free(out->at_bound);
        free(out->fixed);
        out->at_bound = out->fixed = NULL;
        free(lo);
        return;
    }
    double *hi = lo + n;
    iso_problem_bounds(p, lo, hi);
    const double *x = out->x;
    size_t nf = 0;
    for (size_t k = 0; k < n; k++) {
        double w = hi[k] - lo[k];
        if (lo[k] == hi[k]) {
            out->fixed[k] = 1;
            continue;
        }
        double tol = isfinite(w) ? set->bound_tol * w : 0;
        if (x[k] - lo[k] <= tol) out->at_bound[k] = -1;
        else if (hi[k] - x[k] <= tol) out->at_bound[k] = 1;
        else if (isfinite(w)) nf++;
    }
    if (nf == 0) {
        free(lo);
        return;
    }
    size_t na = 0;
    for (size_t i = 0; i < m; i++) na += out->g[i] >= -OPT_ACTIVE_G;
    size_t r = 1 + na, ld = r * (1 + 2 * nf);
    /* F, act (index lists); w, grad, g, jac, y, S (ld x nf), A (copy), sv,
     * VT, V0 (candidates), spare */
    size_t *F = malloc((nf + m1) * sizeof *F);
    double *wk = malloc((nf + n + m1 + m1 * n + n + 2 * ld * nf + nf + 2 * nf * nf + r) * sizeof *wk);
    if (!F || !wk) goto done;
    size_t *act = F + nf;
    double *w = wk, *grad = w + nf, *g = grad + n, *jac = g + m1, *y = jac + m1 * n, *S = y + n,
           *A = S + ld * nf, *sv = A + ld * nf, *VT = sv + nf, *V0 = VT + nf * nf;
    for (size_t k = 0, j = 0; k < n; k++)
        if (!out->fixed[k] && !out->at_bound[k] && isfinite(hi[k] - lo[k])) {
            F[j] = k;
            w[j++] = hi[k] - lo[k];
        }
    for (size_t i = 0, a = 0; i < m; i++)
        if (out->g[i] >= -OPT_ACTIVE_G) act[a++] = i;
    memset(S, 0, ld * nf * sizeof *S);
    if (!flat_rows(p, x, F, w, nf, act, na, grad, g, jac, S, ld, 0)) goto done;
    /* The candidates: null directions of J(x), rows normalised. */
    for (size_t i = 0; i < r; i++) {
        double nr = 0;
        for (size_t j = 0; j < nf; j++) nr = hypot(nr, S[i + j * ld]);
        for (size_t j = 0; j < nf; j++) A[i + j * r] = nr > 1e-300 ? S[i + j * ld] / nr : 0;
    }
    if (!opt_svd_vt(A, r, nf, sv, VT)) goto done;
    size_t q = 0;
    for (size_t j = 0; j < nf; j++)
        if (!(sv[j] > set->flat_tol * sv[0]) || sv[0] == 0) {
            for (size_t k = 0; k < nf; k++) V0[q * nf + k] = VT[j + k * nf];
            q++;
        }
    if (q == 0) goto done;
    size_t rows = r;
    for (size_t c = 0; c < q; c++)
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            memcpy(y, x, n * sizeof *y);
            for (size_t j = 0; j < nf; j++) {
                size_t k = F[j];
                y[k] = fmin(fmax(x[k] + sgn * OPT_FLAT_STEP * V0[c * nf + j] * w[j], lo[k]), hi[k]);
            }
            if (!flat_rows(p, y, F, w, nf, act, na, grad, g, jac, S, ld, rows)) goto done;
            rows += r;
        }
    /* every row over its own norm */
    for (size_t rr = 0; rr < rows; rr++) {
        double nr = 0;
        for (size_t j = 0; j < nf; j++) nr = hypot(nr, S[rr + j * ld]);
        for (size_t j = 0; j < nf; j++) A[rr + j * rows] = nr > 1e-300 ? S[rr + j * ld] / nr : 0;
    }
    if (!opt_svd_vt(A, rows, nf, sv, VT)) goto done;
    size_t nflat = 0;
    for (size_t j = 0; j < nf; j++) nflat += !(sv[j] > set->flat_tol * sv[0]) || sv[0] == 0;
    if (nflat == 0) goto done;
    out->flat = calloc(nflat * n, sizeof *out->flat);
    out->flat_whole_range = calloc(nflat, sizeof *out->flat_whole_range);
    if (!out->flat || !out->flat_whole_range) {
        free(out->flat);
        free(out->flat_whole_range);
        out->flat = NULL;
        out->flat_whole_range = NULL;
        goto done;
    }
    size_t d = 0;
    for (size_t j = 0; j < nf; j++) {
        if (sv[j] > set->flat_tol * sv[0] && sv[0] != 0) continue;
        double *v = out->flat + d * n, big = 0;
        size_t kbig = 0;
        for (size_t c = 0; c < nf; c++) {
            double e = VT[j + c * nf];
            if (fabs(e) < 1e-12) e = 0;
            v[F[c]] = e;
            if (fabs(e) > fabs(big)) {
                big = e;
                kbig = F[c];
            }
        }
        if (big < 0)
            for (size_t k = 0; k < n; k++) v[k] = -v[k] + 0.0;
        /* One variable: are both its bounds as good? */
        if (fabs(big) > 1 - 1e-9) {
            int whole = 1;
            for (int side = 0; side < 2 && whole; side++) {
                double fv;
                memcpy(y, x, n * sizeof *y);
                y[kbig] = side ? hi[kbig] : lo[kbig];
                whole = iso_problem_eval(p, y, &fv, NULL, m ? g : NULL, NULL) == ISO_OK &&
                        fabs(fv - out->f) <= 1e-9 * fmax(1, fabs(out->f));
                for (size_t i = 0; whole && i < m; i++)
                    whole = g[i] <= set->constraint_tol &&
                            (!(out->g[i] >= -OPT_ACTIVE_G) || fabs(g[i] - out->g[i]) <= set->constraint_tol);
            }
            out->flat_whole_range[d] = whole;
        }
        d++;
    }
    out->n_flat = nflat;
done:
    free(F);
    free(wk);
    free(lo);
    double fx; /* p's model back at x, as a report expects */
    (void)iso_problem_eval(p, x, &fx, NULL, NULL, NULL);
}

/* ------------------------------------------------------------------------ */
/* iso_optimize                                                              */
/* ------------------------------------------------------------------------ */

static void result_init(iso_opt_result *out, const iso_opt_settings *set)
{
    memset(out, 0, sizeof *out);
    out->outcome = ISO_OPT_FAILED;
    out->f = NAN;
    out->max_violation = NAN;
    iso_fmt(out->algorithm, sizeof out->algorithm, "%.*s", (int)sizeof set->algorithm - 1,
            set->algorithm);
}

iso_status iso_optimize(iso_problem *p, const iso_opt_settings *settings, iso_opt_result *out,
                        char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0;
    if (!out) {
        iso_fmt(msg, ms, "iso_optimize: result is NULL");
        return ISO_ERR_INVALID;
    }
    iso_opt_settings set;
    if (settings)
        set = *settings;
    else
        iso_opt_settings_default(&set);
    result_init(out, &set);
    if (!p || p->mode == PROBLEM_NONE || p->n == 0) {
        iso_fmt(out->reason, sizeof out->reason, "the problem is not set up");
        iso_fmt(msg, ms, "iso_optimize: %s", out->reason);
        return ISO_ERR_INVALID;
    }
    if (iso_opt_settings_validate(&set, out->reason, sizeof out->reason) != ISO_OK) {
        iso_fmt(msg, ms, "%s", out->reason);
        return ISO_ERR_INVALID;
    }
    if (opt_alg_find(set.algorithm, sizeof set.algorithm)->id == ALG_MULTISTART)
        return opt_multistart_run(p, &set, out, msg, ms);
    return opt_run_from(p, &set, NULL, out, msg, ms);
}

/* The settings (NULL: the defaults) and result that the iso_opt_result_*
 * post-processors take: ISO_ERR_INVALID when r is not p's or the settings
 * are invalid (their message in p's buffer). */
static iso_status post_settings(iso_problem *p, const iso_opt_settings *settings, const iso_opt_result *r,
                                iso_opt_settings *set)
{
    if (settings)
        *set = *settings;
    else
        iso_opt_settings_default(set);
    if (!p || !r || !r->x || p->mode == PROBLEM_NONE || r->n != p->n || r->m != p->m)
        return ISO_ERR_INVALID;
    char msg[256];
    if (iso_opt_settings_validate(set, msg, sizeof msg) != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "%s", msg);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

iso_status iso_opt_result_flags(iso_problem *p, const iso_opt_settings *settings, iso_opt_result *r)
{
    iso_opt_settings set;
    if (post_settings(p, settings, r, &set) != ISO_OK) return ISO_ERR_INVALID;
    free(r->at_bound);
    free(r->fixed);
    free(r->flat);
    free(r->flat_whole_range);
    r->at_bound = r->fixed = r->flat_whole_range = NULL;
    r->flat = NULL;
    r->n_flat = 0;
    result_flags(p, &set, r);
    return r->at_bound && r->fixed ? ISO_OK : isfinite(r->f) ? ISO_ERR_NOMEM : ISO_ERR_INVALID;
}

iso_status iso_opt_result_travel(iso_problem *p, const iso_opt_settings *settings,
                                 const iso_transient_settings *ts, iso_opt_result *r)
{
    iso_opt_settings set;
    if (post_settings(p, settings, r, &set) != ISO_OK) return ISO_ERR_INVALID;
    iso_transient_settings s;
    iso_objective_travel_settings(ts, &s);
    free(r->travel);
    r->travel = NULL;
    r->n_travel = r->travel_exceeds = 0;
    r->travel_unchecked = 0;
    r->travel_unchecked_why[0] = 0;
    r->travel_steps_per_period = s.steps_per_period;
    if (p->mode != PROBLEM_SPEC || p->m == 0) return ISO_OK;
    iso_opt_travel *rows = malloc(p->m * sizeof *rows);
    if (!rows) {
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    size_t nr = 0;
    iso_status st = iso_objective_travel_verify(p, r->x, &s, set.constraint_tol, rows, p->m, &nr);
    if (st != ISO_OK || nr == 0) {
        free(rows);
        /* travel constraints that could not be checked: said in the
         * result, not only in p's message (a result without any looks the
         * same otherwise) */
        if (st != ISO_OK) {
            r->travel_unchecked = 1;
            iso_fmt(r->travel_unchecked_why, sizeof r->travel_unchecked_why, "%s", p->msg);
        }
        return st;
    }
    r->travel = rows;
    r->n_travel = nr;
    for (size_t i = 0; i < nr; i++) r->travel_exceeds += rows[i].exceeds != 0;
    return ISO_OK;
}

iso_status iso_optimize_travel(iso_problem *p, const iso_opt_settings *settings,
                               const iso_transient_settings *ts, iso_opt_result *out, char *msg, size_t ms)
{
    iso_status st = iso_optimize(p, settings, out, msg, ms);
    if (st != ISO_OK || p->mode != PROBLEM_SPEC) return st;
    iso_opt_settings set;
    if (settings)
        set = *settings;
    else
        iso_opt_settings_default(&set);
    const opt_alg_info *alg = opt_alg_find(set.algorithm, sizeof set.algorithm);
    int multistart = alg->id == ALG_MULTISTART;
    /* The re-runs are the local method's from the last design: a global
     * method (DIRECT-L, ISRES, MLSL) would search the whole box again from
     * scratch each time, its start only a first evaluation. */
    iso_opt_settings rs = set;
    if (alg->global) iso_fmt(rs.algorithm, sizeof rs.algorithm, "%s", set.local_algorithm);
    for (size_t round = 0;; round++) {
        if (out->outcome != ISO_OPT_OPTIMAL && out->outcome != ISO_OPT_FEASIBLE) {
            /* after a calibration: the check of the point it ended at,
             * for the report (why the calibrated problem is infeasible) */
            if (round && out->x) (void)iso_opt_result_travel(p, &set, ts, out);
            return ISO_OK;
        }
        if (iso_opt_result_travel(p, &set, ts, out) != ISO_OK) return ISO_OK; /* unchecked: p says why */
        if (!out->travel_exceeds || multistart || round == ISO_OPT_TRAVEL_ROUNDS) return ISO_OK;
        for (size_t i = 0; i < out->n_travel; i++) {
            const iso_opt_travel *t = &out->travel[i];
            if (!t->exceeds || !(t->envelope_m > 0)) continue;
            /* The ratio moves with the design a little: a margin of 1e-4
             * (at least 2 constraint_tol) lands the next optimum inside. */
            double k = fmax(t->kappa, (1 + fmax(2 * set.constraint_tol, ISO_OPT_TRAVEL_MARGIN)) * t->integrated_m /
                                          t->envelope_m);
            if (iso_objective_travel_calibrate(p, t->constraint, fmax(k, 1)) != ISO_OK) return ISO_OK;
        }
        /* The budget is the whole run's: a given max_evaluations ("restarts
         * included") and max_seconds bound the re-runs too (each had them
         * afresh: --max-evaluations 6 reported 18 evaluations). */
        int spent = set.max_evaluations > 0 && out->evaluations >= (size_t)set.max_evaluations;
        rs.max_evaluations = set.max_evaluations > 0 && !spent ? set.max_evaluations - (int)out->evaluations : 0;
        rs.max_seconds = set.max_seconds - out->seconds;
        if (spent || !(rs.max_seconds > 0)) {
            size_t len = strlen(out->reason);
            iso_fmt(out->reason + len, sizeof out->reason - len,
                    "; a travel figure exceeds its limit by time integration and %s left for a calibration re-run",
                    spent ? "no evaluations are" : "no time is");
            return ISO_OK;
        }
        iso_opt_result next;
        memset(&next, 0, sizeof next);
        st = opt_run_from(p, &rs, out->x, &next, msg, ms);
        if (st != ISO_OK) {
            iso_opt_result_free(&next);
            return st;
        }
        next.evaluations += out->evaluations;
        next.seconds += out->seconds;
        next.travel_rounds = round + 1;
        iso_fmt(next.algorithm, sizeof next.algorithm, "%s", out->algorithm);
        size_t len = strlen(next.reason);
        iso_fmt(next.reason + len, sizeof next.reason - len,
                "; the travel constraints calibrated to their time integration, %zu re-run%s%s%s", round + 1,
                round ? "s" : "", alg->global ? " by the local method " : "", alg->global ? rs.algorithm : "");
        iso_opt_result_free(out);
        *out = next;
    }
}

iso_status opt_run_from(iso_problem *p, const iso_opt_settings *s, const double *x_start,
                        iso_opt_result *out, char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0;
    iso_opt_settings set = *s;
    result_init(out, &set);
    const opt_alg_info *alg = opt_alg_find(set.algorithm, sizeof set.algorithm);
    const opt_alg_info *loc = opt_alg_find(set.local_algorithm, sizeof set.local_algorithm);
    size_t n = p->n, m = p->m;
    if (n > UINT_MAX || m > UINT_MAX) {
        iso_fmt(msg, ms, "problem too large (n %zu, m %zu)", n, m);
        return ISO_ERR_UNSUPPORTED;
    }
    out->n = n;
    out->m = m;
    out->x = calloc(n, sizeof *out->x);
    out->g = calloc(m ? m : 1, sizeof *out->g);
    out->multipliers = calloc(m ? m : 1, sizeof *out->multipliers);
    double *tol = malloc((m ? m : 1) * sizeof *tol);
    /* x: the optimizer's point; x0: the start; xf: the feasibility phase's */
    double *x = malloc(3 * n * sizeof *x);
    opt_ctx c;
    memset(&c, 0, sizeof c);
    if (!out->x || !out->g || !out->multipliers || !tol || !x || ctx_alloc(&c, p) != ISO_OK) {
        free(tol);
        free(x);
        ctx_free(&c);
        iso_opt_result_free(out);
        iso_fmt(out->reason, sizeof out->reason, "out of memory");
        iso_fmt(msg, ms, "out of memory");
        return ISO_ERR_NOMEM;
    }
    for (size_t i = 0; i < m; i++) {
        tol[i] = set.constraint_tol;
        out->multipliers[i] = NAN;
    }
    c.ctol = set.constraint_tol;
    c.log = set.log;
    c.interrupt = set.interrupt;
    c.interrupt_ctx = set.interrupt_ctx;
    c.evals0 = iso_problem_evaluations(p);
    /* 0: the method's own budget. A value given (even 2000) is the budget:
     * "left at the default" was once read as "equal to 2000", so an explicit
     * --max-evaluations 2000 gave a global run 18005 evaluations. */
    int maxeval = set.max_evaluations > 0 ? set.max_evaluations
                  : alg->global           ? set.global_max_evaluations
                                          : OPT_DEFAULT_EVALS;
    set.max_evaluations = maxeval;
    double t0 = opt_now_seconds();

    /* The start is always a point seen (and the first evaluation of every
     * local method: the cache serves it). */
    double *x0 = x + n, *xf = x + 2 * n;
    if (x_start)
        memcpy(x, x_start, n * sizeof *x);
    else
        iso_problem_start(p, x);
    for (size_t k = 0; k < n; k++) x[k] = fmin(fmax(x[k], c.lo[k]), c.hi[k]);
    memcpy(x0, x, n * sizeof *x);
    c.want_deriv = alg->id == ALG_AUGLAG || alg->id == ALG_MLSL ? loc->deriv : alg->deriv;
    opt_ctx_eval(&c, x, 0);

    char reason[sizeof out->reason];
    reason[0] = 0;
    opt_rc cls = RC_ERROR;
    iso_status st = ISO_OK;
    char err[sizeof out->reason];
    err[0] = 0;
    if (alg->id == ALG_IPOPT)
        st = opt_ipopt_run(&c, &set, x, out->multipliers, &cls, reason, sizeof reason, err,
                           sizeof err);
    else
        cls = opt_nlopt_run(&c, &set, alg, maxeval, tol, x, reason, sizeof reason);
    if (st != ISO_OK) goto could_not_run;
    /* The optimizer's own final point is a candidate too (cached if it was
     * the last evaluation). */
    c.log_every = 0;
    if (opt_in_bounds(&c, x)) opt_ctx_eval(&c, x, 0);

    size_t stall_evals = (size_t)-1;
    /* A local method that ends within stall_evaluations without improving
     * on its start has stalled (SLSQP whose linearised constraints are
     * incompatible at the start ends so): say so, whatever its code says. */
    if (alg->local_ok && !c.interrupted && (c.have_feas || c.have_any) &&
        opt_ctx_evaluations(&c) <= (size_t)set.stall_evaluations &&
        memcmp(c.have_feas ? c.feas_x : c.any_x, x0, n * sizeof *x0) == 0)
        stall_evals = opt_ctx_evaluations(&c);

    /* Never "infeasible" before the feasibility phase has failed. */
    if (set.feasibility_phase && m > 0 && !c.have_feas && cls != RC_ERROR && !c.interrupted) {
        opt_run run = {&c, &set, alg, loc, maxeval, t0, tol};
        st = feasibility_and_restart(&run, x, x0, xf, &cls, out, reason, sizeof reason, err,
                                     sizeof err);
        if (st != ISO_OK) goto could_not_run;
    }

    /* Every "optimal" is a KKT point, whatever the method: a derivative-free
     * run (COBYLA, and global methods polished by it) asks for no
     * gradients while it runs, but the certified point is evaluated with
     * them (the problem always has them), so that its xtol stop is checked
     * as SLSQP's is (COBYLA at xtol_rel 0.3 ended "optimal" 5 % heavier). */
    const opt_alg_info *ra = alg->local_ok || alg->id == ALG_IPOPT ? alg : loc;
    const double *best;
    int optimizer_point, evaluated, feasible, not_kkt;
    double f, viol_stat = NAN;
    iso_status est;
    iso_opt_outcome oc;
    for (int round = 0;; round++) {
        /* Certify: the best feasible point seen, else the least infeasible,
         * re-evaluated. */
        best = c.have_feas ? c.feas_x : c.have_any ? c.any_x : x;
        optimizer_point = memcmp(best, x, n * sizeof *x) == 0;
        memcpy(out->x, best, n * sizeof *best);
        f = NAN;
        /* With derivatives when the KKT check reads them (c's cache arrays
         * are free here: the certified point is evaluated directly). */
        est = iso_problem_eval(p, out->x, &f, c.cgrad, m ? out->g : NULL, m ? c.cjac : NULL);
        evaluated = est == ISO_OK && !isnan(f);
        for (size_t i = 0; i < m; i++) evaluated = evaluated && !isnan(out->g[i]);
        out->f = evaluated ? f : NAN;
        out->max_violation = evaluated ? fmax(0, opt_max_g(out->g, m)) : NAN;
        feasible = evaluated && out->max_violation <= set.constraint_tol && opt_in_bounds(&c, out->x);

        if (!evaluated)
            oc = ISO_OPT_FAILED;
        else if (c.interrupted)
            oc = ISO_OPT_INTERRUPTED;
        else if (cls == RC_ERROR)
            oc = ISO_OPT_FAILED;
        else if (feasible)
            oc = cls == RC_CONVERGED ? ISO_OPT_OPTIMAL : ISO_OPT_FEASIBLE;
        else if (cls != RC_BROKE || c.have_feas)
            oc = ISO_OPT_INFEASIBLE;
        else {
            /* The optimizer broke down (SLSQP's roundoff-limited stop on an
             * infeasible problem, where MMA and Ipopt converge) with no
             * feasible point seen: infeasible when the violation is
             * stationary at the reported point (no direction within the
             * bounds lowers it to first order), else failed. The same
             * whatever the algorithm and with or without the phase. */
            viol_stat = opt_violation_stationarity(n, m, out->x, c.lo, c.hi, out->g, c.cjac);
            oc = viol_stat <= set.kkt_tol ? ISO_OPT_INFEASIBLE : ISO_OPT_FAILED;
        }
        /* An optimizer's convergence test is not a proof: MMA's xtol stop
         * and SLSQP's ftol stop on a slow path can end where grad f is not
         * balanced by the active constraints. "optimal" needs the
         * first-order conditions as well. */
        out->kkt_residual = NAN;
        not_kkt = 0;
        if (evaluated && feasible) {
            out->kkt_residual =
                opt_kkt_residual(n, m, out->x, c.lo, c.hi, c.cgrad, m ? out->g : NULL, m ? c.cjac : NULL,
                                 iso_objective_size(p), NULL);
            if (oc == ISO_OPT_OPTIMAL && !(out->kkt_residual <= set.kkt_tol)) {
                oc = ISO_OPT_FEASIBLE;
                not_kkt = 1;
            }
        }
        if (!not_kkt || round > 0) break;
        /* Once: the local method again from the point, with a fresh
         * Hessian model, on what is left of the budget. On tune-case27-band
         * SLSQP's ftol stop leaves a residual of 1e-3, and the restart ends
         * at a KKT point 2e-6 away in M. */
        int left = maxeval - (int)opt_ctx_evaluations(&c);
        double tleft = set.max_seconds - (opt_now_seconds() - t0);
        if (left <= 0 || !(tleft > 0)) break;
        opt_reason_add(reason, sizeof reason,
                       "; not a KKT point at the end (residual %.3g > kkt_tol %.3g): restarted from it",
                       out->kkt_residual, set.kkt_tol);
        memcpy(x, out->x, n * sizeof *x);
        /* The restart's first evaluation is the point just certified: the
         * cache serves it (its values and derivatives are in c's arrays). */
        int finite = 1;
        for (size_t k = 0; k < n; k++) finite = finite && isfinite(c.cgrad[k]);
        for (size_t k = 0; k < m * n; k++) finite = finite && isfinite(c.cjac[k]);
        c.valid = finite;
        if (finite) {
            memcpy(c.cx, out->x, n * sizeof *x);
            memcpy(c.cg, out->g, m * sizeof *c.cg);
            c.cf = f;
            c.has_deriv = 1;
            c.ok = 1;
        }
        st = local_restart(&c, &set, ra, left, tleft, tol, x, out->multipliers, &cls, "KKT restart", reason,
                           sizeof reason, err, sizeof err);
        if (st != ISO_OK) goto could_not_run;
        c.log_every = 0;
        if (opt_in_bounds(&c, x)) opt_ctx_eval(&c, x, 0);
    }
    out->outcome = oc;
    /* No step from the start improved on it: a stall, unless the start
     * itself passed the KKT check (an optimal start is not a stall). */
    if (stall_evals != (size_t)-1 && oc == ISO_OPT_OPTIMAL && memcmp(out->x, x0, n * sizeof *x0) == 0)
        opt_reason_add(reason, sizeof reason, "; the start is already a KKT point (no step improved on it)");
    else if (stall_evals != (size_t)-1) {
        out->stalled = 1;
        opt_reason_add(reason, sizeof reason,
                       "; stalled at the start point after %zu optimizer evaluations (the total adds the certification)",
                       stall_evals);
    }

    iso_fmt(out->reason, sizeof out->reason, "%s", reason);
    if (c.interrupted)
        opt_reason_add(out->reason, sizeof out->reason,
                       "; interrupted after %zu evaluations: reported the %s point seen so far",
                       opt_ctx_evaluations(&c), feasible ? "best feasible" : "least infeasible");
    if (!evaluated)
        opt_reason_add(out->reason, sizeof out->reason,
                       "; the reported point cannot be evaluated (%s)",
                       est != ISO_OK ? iso_problem_message(p) : "not a number");
    else if (c.interrupted) {
        /* said above */
    }
    else if (!feasible && cls == RC_CONVERGED && !out->feasibility_phase_used)
        opt_reason_add(out->reason, sizeof out->reason,
                       "; converged but infeasible: max violation %.3g > constraint_tol %.3g",
                       out->max_violation, set.constraint_tol);
    else if (!feasible)
        opt_reason_add(out->reason, sizeof out->reason,
                       "; no feasible point found (least max violation %.3g)",
                       out->max_violation);
    if (evaluated && !c.interrupted && !feasible && !isnan(viol_stat))
        opt_reason_add(out->reason, sizeof out->reason,
                       viol_stat <= set.kkt_tol
                           ? "; the optimizer broke down where the violation is stationary (residual %.3g <= "
                             "kkt_tol %.3g): infeasible"
                           : "; the optimizer broke down where the violation is not stationary (residual %.3g > "
                             "kkt_tol %.3g): infeasibility not established",
                       viol_stat, set.kkt_tol);
    if (not_kkt)
        opt_reason_add(out->reason, sizeof out->reason,
                       "; converged, but not a KKT point: residual %.3g > kkt_tol %.3g (feasible, not optimal)",
                       out->kkt_residual, set.kkt_tol);
    if (evaluated && feasible && !optimizer_point)
        opt_reason_add(out->reason, sizeof out->reason,
                       "; reported the best feasible point seen, not the optimizer's final "
                       "point%s",
                       alg->id == ALG_IPOPT ? " (the multipliers are at Ipopt's final point)" : "");
    if (c.n_fail)
        opt_reason_add(out->reason, sizeof out->reason, "; %zu evaluation(s) failed (first: %s)",
                       c.n_fail, c.fail_msg);
    out->evaluations = opt_ctx_evaluations(&c);
    out->seconds = opt_now_seconds() - t0;
    if (set.log)
        fprintf(set.log, "# %s: %s, f %.9e, max violation %.2e, %zu evaluations, %.3f s\n",
                out->algorithm, iso_opt_outcome_name(oc), out->f, out->max_violation,
                out->evaluations, out->seconds);
    iso_fmt(msg, ms, "%s", out->reason);
    free(tol);
    free(x);
    ctx_free(&c);
    return ISO_OK;

could_not_run:
    free(tol);
    free(x);
    ctx_free(&c);
    iso_fmt(out->reason, sizeof out->reason, "%s", err);
    iso_fmt(msg, ms, "%s", err);
    return st;
}
