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
 *     return code: "converged but infeasible" is reported as infeasible.
 *
 * Algorithms
 *   nlopt:LD_MMA, nlopt:LD_SLSQP, nlopt:LN_COBYLA: one run with all m
 *     constraints as one inequality mconstraint.
 *   nlopt:GN_ISRES: the same with the constraints, then the constrained
 *     local_algorithm polishes from its result.
 *   nlopt:GN_DIRECT_L: DIRECT-L takes no constraints, so its global phase
 *     minimises the penalised f + rho sum max(0, g_i)^2 (rho = 1e6 in scaled
 *     units); the constrained local_algorithm then polishes from its result.
 *   nlopt:MLSL: NLopt's MLSL takes no nonlinear constraints either (NLopt
 *     rejects an mconstraint on it), so it is run the same way: MLSL-LDS with
 *     local_algorithm on the penalised objective, then the constrained polish.
 *   nlopt:AUGLAG: the outer AUGLAG carries the constraints, local_algorithm
 *     solves its bound-constrained subproblems.
 *   ipopt: interior point, limited-memory Hessian, dense Jacobian.
 *
 * Budgets: max_evaluations bounds the evaluations of a whole run (Ipopt:
 * its iterations). The header's "default 2000 (global: 20000)": a global
 * algorithm (GN_ISRES, GN_DIRECT_L, MLSL) left at the default 2000 gets
 * 20000. For the two-phase algorithms the polish keeps a tenth of the budget
 * (and of max_seconds), plus whatever the global phase left unused.
 *
 * Thread safety: NLopt's random seed (nlopt_srand) is process-wide state in
 * NLopt 2.7.1 (per thread at best, depending on how it was built), so it is
 * set right before every nlopt_optimize call; two stochastic runs in
 * different threads at once are not reproducible. Ipopt 3.11 with MUMPS is
 * not thread-safe: run one Ipopt solve per process at a time.
 *
 * Nothing here prints to stdout: progress goes to settings.log only; Ipopt's
 * console output is off (print_level 0, banner suppressed) and its own
 * option file (./ipopt.opt) is never read.
 */
#include "internal.h"
#include "problem.h"

#include <nlopt.h>
#include <coin/IpStdCInterface.h>
#include <dlfcn.h>

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Ipopt is loaded on first use (dlopen), not linked: its dependency chain
 * (MUMPS, SCOTCH, gfortran, libstdc++) costs about 4 ms at every process
 * start, which every other command of isotune would pay. The table is
 * filled once per process; dlopen is thread-safe and the values never
 * change afterwards, so this is not mutable global state in practice. */
typedef struct {
    void *h;
    IpoptProblem (*create)(Index, Number *, Number *, Index, Number *, Number *, Index, Index,
                           Index, Eval_F_CB, Eval_G_CB, Eval_Grad_F_CB, Eval_Jac_G_CB, Eval_H_CB);
    void (*free_problem)(IpoptProblem);
    Bool (*str)(IpoptProblem, char *, char *);
    Bool (*num)(IpoptProblem, char *, Number);
    Bool (*intopt)(IpoptProblem, char *, Int);
    Bool (*outfile)(IpoptProblem, char *, Int);
    Bool (*intermediate)(IpoptProblem, Intermediate_CB);
    enum ApplicationReturnStatus (*solve)(IpoptProblem, Number *, Number *, Number *, Number *,
                                          Number *, Number *, UserDataPtr);
} ipopt_api;

static const ipopt_api *ipopt_load(char *msg, size_t ms)
{
    static ipopt_api api;
    if (api.solve) return &api;
    const char *names[] = {"libipopt.so.1", "libipopt.so", NULL};
    void *h = NULL;
    for (int i = 0; names[i] && !h; i++) h = dlopen(names[i], RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        iso_fmt(msg, ms, "Ipopt is not available (dlopen libipopt.so.1: %s)", dlerror());
        return NULL;
    }
    ipopt_api a;
    *(void **)&a.create = dlsym(h, "CreateIpoptProblem");
    *(void **)&a.free_problem = dlsym(h, "FreeIpoptProblem");
    *(void **)&a.str = dlsym(h, "AddIpoptStrOption");
    *(void **)&a.num = dlsym(h, "AddIpoptNumOption");
    *(void **)&a.intopt = dlsym(h, "AddIpoptIntOption");
    *(void **)&a.outfile = dlsym(h, "OpenIpoptOutputFile");
    *(void **)&a.intermediate = dlsym(h, "SetIntermediateCallback");
    *(void **)&a.solve = dlsym(h, "IpoptSolve");
    if (!a.create || !a.free_problem || !a.str || !a.num || !a.intopt || !a.outfile ||
        !a.intermediate || !a.solve) {
        iso_fmt(msg, ms, "libipopt lacks a C-interface symbol");
        dlclose(h);
        return NULL;
    }
    a.h = h;
    api = a;
    return &api;
}

#define OPT_DEFAULT_EVALS 2000
#define OPT_GLOBAL_EVALS 20000
#define OPT_PENALTY_RHO 1e6   /* penalty weight of the global phases (scaled units) */
#define OPT_GLOBAL_LOG_EVERY 100 /* log one line per this many evaluations (global) */
#define IPOPT_INF 1e20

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
    s->max_evaluations = OPT_DEFAULT_EVALS;
    s->max_seconds = 60;
    s->seed = 1;
    s->population = 0;
    s->log = NULL;
    s->verbose = 0;
}

typedef enum {
    ALG_IPOPT = 0,
    ALG_MMA,
    ALG_SLSQP,
    ALG_COBYLA,
    ALG_ISRES,
    ALG_DIRECT_L,
    ALG_AUGLAG,
    ALG_MLSL
} alg_id;

static const struct {
    const char *name;
    alg_id id;
    int global;     /* gets the global evaluation budget */
    int local_ok;   /* usable as local_algorithm (constrained local method) */
    int deriv;      /* needs gradients itself */
    nlopt_algorithm nl;
} alg_table[] = {
    {"ipopt", ALG_IPOPT, 0, 0, 1, NLOPT_NUM_ALGORITHMS},
    {"nlopt:LD_MMA", ALG_MMA, 0, 1, 1, NLOPT_LD_MMA},
    {"nlopt:LD_SLSQP", ALG_SLSQP, 0, 1, 1, NLOPT_LD_SLSQP},
    {"nlopt:LN_COBYLA", ALG_COBYLA, 0, 1, 0, NLOPT_LN_COBYLA},
    {"nlopt:GN_ISRES", ALG_ISRES, 1, 0, 0, NLOPT_GN_ISRES},
    {"nlopt:GN_DIRECT_L", ALG_DIRECT_L, 1, 0, 0, NLOPT_GN_DIRECT_L},
    {"nlopt:AUGLAG", ALG_AUGLAG, 0, 0, 0, NLOPT_AUGLAG},
    {"nlopt:MLSL", ALG_MLSL, 1, 0, 0, NLOPT_G_MLSL_LDS},
};
#define N_ALGS (sizeof alg_table / sizeof alg_table[0])

/* Index into alg_table of a NUL-terminated name within its field, or -1. */
static int alg_lookup(const char *field, size_t size)
{
    if (!memchr(field, 0, size)) return -1;
    for (size_t i = 0; i < N_ALGS; i++)
        if (strcmp(field, alg_table[i].name) == 0) return (int)i;
    return -1;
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
    if (!s) {
        iso_fmt(msg, ms, "optimizer settings are NULL");
        return ISO_ERR_INVALID;
    }
    if (alg_lookup(s->algorithm, sizeof s->algorithm) < 0) {
        alg_list(list, sizeof list, 0);
        iso_fmt(msg, ms, "unknown algorithm \"%.*s\" (known: %s)", (int)sizeof s->algorithm,
                s->algorithm, list);
        return ISO_ERR_INVALID;
    }
    int li = alg_lookup(s->local_algorithm, sizeof s->local_algorithm);
    if (li < 0 || !alg_table[li].local_ok) {
        alg_list(list, sizeof list, 1);
        iso_fmt(msg, ms,
                "local_algorithm \"%.*s\" is not a constrained local NLopt method (use %s)",
                (int)sizeof s->local_algorithm, s->local_algorithm, list);
        return ISO_ERR_INVALID;
    }
    struct {
        const char *name;
        double v;
        int zero_ok;
    } f[] = {{"xtol_rel", s->xtol_rel, 1},
             {"ftol_rel", s->ftol_rel, 1},
             {"constraint_tol", s->constraint_tol, 0}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!isfinite(f[i].v) || f[i].v < 0 || (!f[i].zero_ok && f[i].v == 0) || f[i].v >= 1) {
            iso_fmt(msg, ms, "setting %s = %g is out of range (%s1)", f[i].name, f[i].v,
                    f[i].zero_ok ? "[0, " : "(0, ");
            return ISO_ERR_INVALID;
        }
    if (s->max_evaluations <= 0) {
        iso_fmt(msg, ms, "setting max_evaluations = %d must be positive", s->max_evaluations);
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
}

/* ------------------------------------------------------------------------ */
/* The evaluation cache and the incumbents                                   */
/* ------------------------------------------------------------------------ */

typedef struct {
    iso_problem *p;
    size_t n, m;
    const double *lo, *hi;
    double ctol;
    /* cache of the last evaluated point */
    int valid, has_deriv, ok;
    double *cx, cf, *cgrad, *cg, *cjac;
    int want_deriv;    /* phase uses gradients: compute them on every evaluation */
    int penalized;     /* NLopt objective is f + rho sum max(0, g)^2 */
    /* incumbents */
    int have_feas, have_any;
    double feas_f, *feas_x;
    double any_viol, any_f, *any_x;
    /* failures */
    size_t n_fail;
    char fail_msg[160];
    /* progress */
    FILE *log;
    size_t log_every;  /* 0: no per-evaluation lines (Ipopt logs per iteration) */
    size_t n_points, n_lines;
    size_t evals0;
} opt_ctx;

/* max_i g_i (signed), -INFINITY for m = 0 */
static double max_g(const double *g, size_t m)
{
    double v = -INFINITY;
    for (size_t i = 0; i < m; i++) v = fmax(v, g[i]);
    return v;
}

static int in_bounds(const opt_ctx *c, const double *x)
{
    for (size_t k = 0; k < c->n; k++)
        if (!(x[k] >= c->lo[k]) || !(x[k] <= c->hi[k])) return 0;
    return 1;
}

static void track(opt_ctx *c, const double *x, double f, const double *g)
{
    if (!in_bounds(c, x)) return;
    double viol = fmax(0, max_g(g, c->m));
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
    double gcur = c->ok ? max_g(c->cg, c->m) : NAN;
    size_t evals = iso_problem_evaluations(c->p) - c->evals0;
    c->n_lines++;
    fprintf(c->log, "iter %4zu  f % .6e  max(g) % .1e  evals %zu", c->n_lines,
            c->ok ? c->cf : NAN, gcur, evals);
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
 * the optimizers back away from it. No allocation. */
static int ctx_eval(opt_ctx *c, const double *x, int deriv)
{
    size_t n = c->n, m = c->m;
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

/* ------------------------------------------------------------------------ */
/* Return codes                                                              */
/* ------------------------------------------------------------------------ */

/* What an optimizer's return code says, before the feasibility check. */
typedef enum {
    RC_CONVERGED = 0, /* claims a (local) optimum */
    RC_STOPPED,       /* a limit or a stop without proof: feasible / infeasible */
    RC_BROKE,         /* numerical trouble: feasible if a feasible point was seen, else failed */
    RC_INFEASIBLE,    /* the optimizer detected infeasibility */
    RC_ERROR          /* did not run properly: failed */
} rc_class;

static const char *nlopt_code_name(nlopt_result r, const char **text, rc_class *cls)
{
    switch (r) {
    case NLOPT_SUCCESS: *text = "success"; *cls = RC_CONVERGED; return "NLOPT_SUCCESS";
    case NLOPT_STOPVAL_REACHED:
        *text = "stopval reached"; *cls = RC_CONVERGED; return "NLOPT_STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED:
        *text = "ftol_rel reached"; *cls = RC_CONVERGED; return "NLOPT_FTOL_REACHED";
    case NLOPT_XTOL_REACHED:
        *text = "xtol_rel reached"; *cls = RC_CONVERGED; return "NLOPT_XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED:
        *text = "max_evaluations reached"; *cls = RC_STOPPED; return "NLOPT_MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED:
        *text = "max_seconds reached"; *cls = RC_STOPPED; return "NLOPT_MAXTIME_REACHED";
    case NLOPT_FAILURE: *text = "generic failure"; *cls = RC_STOPPED; return "NLOPT_FAILURE";
    case NLOPT_INVALID_ARGS:
        *text = "invalid arguments"; *cls = RC_ERROR; return "NLOPT_INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY:
        *text = "out of memory"; *cls = RC_ERROR; return "NLOPT_OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED:
        *text = "roundoff errors limited progress"; *cls = RC_BROKE;
        return "NLOPT_ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP: *text = "forced stop"; *cls = RC_STOPPED; return "NLOPT_FORCED_STOP";
    default: break;
    }
    *text = "unknown return code";
    *cls = RC_ERROR;
    return "NLOPT_?";
}

static const char *ipopt_code_name(enum ApplicationReturnStatus r, const char **text,
                                   rc_class *cls)
{
    struct row {
        enum ApplicationReturnStatus code;
        const char *name, *text;
        rc_class cls;
    };
    static const struct row rows[] = {
        {Solve_Succeeded, "Solve_Succeeded", "optimal solution found", RC_CONVERGED},
        {Solved_To_Acceptable_Level, "Solved_To_Acceptable_Level",
         "solved to acceptable level", RC_CONVERGED},
        {Infeasible_Problem_Detected, "Infeasible_Problem_Detected",
         "converged to a point of local infeasibility", RC_INFEASIBLE},
        {Search_Direction_Becomes_Too_Small, "Search_Direction_Becomes_Too_Small",
         "search direction becomes too small", RC_STOPPED},
        {Diverging_Iterates, "Diverging_Iterates", "iterates diverging", RC_BROKE},
        {User_Requested_Stop, "User_Requested_Stop", "stopped by the callback", RC_STOPPED},
        {Feasible_Point_Found, "Feasible_Point_Found", "feasible point found", RC_STOPPED},
        {Maximum_Iterations_Exceeded, "Maximum_Iterations_Exceeded",
         "maximum number of iterations (max_evaluations) exceeded", RC_STOPPED},
        {Restoration_Failed, "Restoration_Failed", "restoration phase failed", RC_BROKE},
        {Error_In_Step_Computation, "Error_In_Step_Computation", "error in step computation",
         RC_BROKE},
        {Maximum_CpuTime_Exceeded, "Maximum_CpuTime_Exceeded",
         "maximum CPU time (max_seconds) exceeded", RC_STOPPED},
        {Not_Enough_Degrees_Of_Freedom, "Not_Enough_Degrees_Of_Freedom",
         "not enough degrees of freedom", RC_ERROR},
        {Invalid_Problem_Definition, "Invalid_Problem_Definition", "invalid problem definition",
         RC_ERROR},
        {Invalid_Option, "Invalid_Option", "invalid option", RC_ERROR},
        {Invalid_Number_Detected, "Invalid_Number_Detected",
         "invalid number in a function or derivative", RC_BROKE},
        {Unrecoverable_Exception, "Unrecoverable_Exception", "unrecoverable exception", RC_ERROR},
        {NonIpopt_Exception_Thrown, "NonIpopt_Exception_Thrown", "unknown exception", RC_ERROR},
        {Insufficient_Memory, "Insufficient_Memory", "insufficient memory", RC_ERROR},
        {Internal_Error, "Internal_Error", "internal error", RC_ERROR},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
        if (rows[i].code == r) {
            *text = rows[i].text;
            *cls = rows[i].cls;
            return rows[i].name;
        }
    *text = "unknown return status";
    *cls = RC_ERROR;
    return "Ipopt_?";
}

/* Append to a bounded reason. */
static void reason_add(char *buf, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void reason_add(char *buf, size_t size, const char *fmt, ...)
{
    size_t used = strlen(buf);
    if (used + 1 >= size) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + used, size - used, fmt, ap);
    va_end(ap);
}

/* ------------------------------------------------------------------------ */
/* NLopt                                                                     */
/* ------------------------------------------------------------------------ */

static double nl_objective(unsigned n, const double *x, double *grad, void *data)
{
    opt_ctx *c = data;
    ctx_eval(c, x, grad != NULL);
    double f = c->cf;
    if (grad) memcpy(grad, c->cgrad, n * sizeof *grad);
    if (c->penalized && c->ok) { /* a failed point already has f = HUGE_VAL */
        for (size_t i = 0; i < c->m; i++) {
            double v = c->cg[i] > 0 ? c->cg[i] : 0;
            if (v == 0) continue;
            f += OPT_PENALTY_RHO * v * v;
            if (grad && isfinite(v))
                for (size_t k = 0; k < n; k++)
                    grad[k] += 2 * OPT_PENALTY_RHO * v * c->cjac[i * n + k];
        }
    }
    return f;
}

static void nl_constraints(unsigned m, double *result, unsigned n, const double *x, double *grad,
                           void *data)
{
    opt_ctx *c = data;
    ctx_eval(c, x, grad != NULL);
    memcpy(result, c->cg, m * sizeof *result);
    /* NLopt's layout is ours: grad[i*n + k] = d g_i / d x_k */
    if (grad) memcpy(grad, c->cjac, (size_t)m * n * sizeof *grad);
}

typedef struct {
    nlopt_algorithm alg;
    nlopt_algorithm local; /* for AUGLAG / MLSL, else NLOPT_NUM_ALGORITHMS */
    int constrained;       /* add the mconstraint */
    int penalized;         /* penalised objective instead */
    int deriv;             /* the phase uses gradients */
    int maxeval;
    double maxtime;
    size_t log_every;
} nl_phase;

static nlopt_algorithm local_nl(const iso_opt_settings *s)
{
    return alg_table[alg_lookup(s->local_algorithm, sizeof s->local_algorithm)].nl;
}

static int local_deriv(const iso_opt_settings *s)
{
    return alg_table[alg_lookup(s->local_algorithm, sizeof s->local_algorithm)].deriv;
}

/* NLopt 2.7.1's COBYLA applies ftol_rel to the best f of successive trust
 * radii, and a radius stage that merely re-finds its best point (a few ulps
 * apart) passes any ftol_rel: on a convex QP it stopped 1.7e-4 from the
 * optimum after 40 evaluations. COBYLA therefore stops on xtol_rel (its final
 * trust radius) and the limits only. */
static double cobyla_ftol(nlopt_algorithm alg, const iso_opt_settings *s)
{
    return alg == NLOPT_LN_COBYLA ? 0.0 : s->ftol_rel;
}

/* One nlopt_optimize run from x (updated in place). Returns NLopt's code;
 * errmsg receives NLopt's own message, if any. */
static nlopt_result nl_run(opt_ctx *c, const iso_opt_settings *s, const nl_phase *ph,
                           const double *tol, double *x, char *errmsg, size_t errsize)
{
    unsigned n = (unsigned)c->n, m = (unsigned)c->m;
    errmsg[0] = 0;
    nlopt_opt opt = nlopt_create(ph->alg, n);
    if (!opt) return NLOPT_OUT_OF_MEMORY;
    nlopt_result r = NLOPT_SUCCESS;
    c->penalized = ph->penalized;
    c->want_deriv = ph->deriv;
    c->log_every = ph->log_every;
#define NL_TRY(call)                                                                           \
    do {                                                                                       \
        if (r >= 0) r = (call);                                                                \
    } while (0)
    NL_TRY(nlopt_set_lower_bounds(opt, c->lo));
    NL_TRY(nlopt_set_upper_bounds(opt, c->hi));
    NL_TRY(nlopt_set_min_objective(opt, nl_objective, c));
    if (ph->constrained && m > 0)
        NL_TRY(nlopt_add_inequality_mconstraint(opt, m, nl_constraints, c, tol));
    NL_TRY(nlopt_set_xtol_rel(opt, s->xtol_rel));
    NL_TRY(nlopt_set_ftol_rel(opt, cobyla_ftol(ph->alg, s)));
    NL_TRY(nlopt_set_maxeval(opt, ph->maxeval));
    NL_TRY(nlopt_set_maxtime(opt, ph->maxtime));
    if (s->population > 0 && (ph->alg == NLOPT_GN_ISRES || ph->alg == NLOPT_G_MLSL_LDS))
        NL_TRY(nlopt_set_population(opt, (unsigned)s->population));
    if (ph->local != NLOPT_NUM_ALGORITHMS && r >= 0) {
        nlopt_opt loc = nlopt_create(ph->local, n);
        if (!loc)
            r = NLOPT_OUT_OF_MEMORY;
        else {
            NL_TRY(nlopt_set_xtol_rel(loc, s->xtol_rel));
            NL_TRY(nlopt_set_ftol_rel(loc, cobyla_ftol(ph->local, s)));
            NL_TRY(nlopt_set_local_optimizer(opt, loc)); /* copies loc */
            nlopt_destroy(loc);
        }
    }
#undef NL_TRY
    if (r >= 0) {
        double fx = HUGE_VAL;
        /* Process-wide RNG state in NLopt 2.7.1: seed right before the run so
         * that every run with the same seed is reproducible, whatever ran
         * before it in this process. */
        nlopt_srand((unsigned long)s->seed);
        r = nlopt_optimize(opt, x, &fx);
    }
    const char *em = nlopt_get_errmsg(opt);
    if (em) iso_fmt(errmsg, errsize, "%s", em);
    nlopt_destroy(opt);
    c->penalized = 0;
    return r;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void phase_reason(char *buf, size_t size, const char *label, nlopt_result r,
                         const char *errmsg)
{
    const char *text;
    rc_class cls;
    const char *name = nlopt_code_name(r, &text, &cls);
    reason_add(buf, size, "%s%s%s: %s", buf[0] ? "; " : "", label, name, text);
    if (errmsg && errmsg[0]) reason_add(buf, size, " (%s)", errmsg);
}

/* Runs the NLopt algorithm(s); x in: start, out: the optimizer's final point. */
static rc_class run_nlopt(opt_ctx *c, const iso_opt_settings *s, alg_id id, int maxeval,
                          double *x, double *tol, char *reason, size_t rsize)
{
    char errmsg[200];
    const char *text;
    rc_class cls;
    nlopt_result r;
    nl_phase ph = {0};
    ph.local = NLOPT_NUM_ALGORITHMS;
    ph.maxeval = maxeval;
    ph.maxtime = s->max_seconds;
    ph.log_every = 1;
    int ai = alg_lookup(s->algorithm, sizeof s->algorithm);
    switch (id) {
    case ALG_MMA:
    case ALG_SLSQP:
    case ALG_COBYLA:
        ph.alg = alg_table[ai].nl;
        ph.constrained = 1;
        ph.deriv = alg_table[ai].deriv;
        if (c->log) fprintf(c->log, "# %s, up to %d evaluations\n", s->algorithm, ph.maxeval);
        r = nl_run(c, s, &ph, tol, x, errmsg, sizeof errmsg);
        phase_reason(reason, rsize, "", r, errmsg);
        nlopt_code_name(r, &text, &cls);
        return cls;
    case ALG_AUGLAG:
        ph.alg = NLOPT_AUGLAG;
        ph.local = local_nl(s);
        ph.constrained = 1;
        ph.deriv = local_deriv(s);
        if (c->log)
            fprintf(c->log, "# nlopt:AUGLAG with local %s, up to %d evaluations\n",
                    s->local_algorithm, ph.maxeval);
        r = nl_run(c, s, &ph, tol, x, errmsg, sizeof errmsg);
        phase_reason(reason, rsize, "", r, errmsg);
        nlopt_code_name(r, &text, &cls);
        return cls;
    case ALG_ISRES:
    case ALG_DIRECT_L:
    case ALG_MLSL: {
        /* Global phase (ISRES with the constraints themselves, DIRECT-L and
         * MLSL on the penalised objective), then the constrained polish from
         * its result with the rest of the budget: ISRES alone lands 2e-5 to
         * 5e-3 from an optimum depending on the seed. */
        int reserve = maxeval / 10 > 0 ? maxeval / 10 : 1;
        double t0 = now_seconds();
        size_t e0 = iso_problem_evaluations(c->p);
        ph.alg = alg_table[ai].nl;
        ph.penalized = id != ALG_ISRES;
        ph.constrained = id == ALG_ISRES;
        ph.maxeval = maxeval - reserve > 0 ? maxeval - reserve : 1;
        ph.maxtime = 0.9 * s->max_seconds;
        ph.log_every = OPT_GLOBAL_LOG_EVERY;
        if (id == ALG_MLSL) {
            ph.local = local_nl(s);
            ph.deriv = local_deriv(s);
        }
        if (c->log && ph.penalized)
            fprintf(c->log, "# %s global phase on f + %g sum max(0,g)^2, up to %d evaluations\n",
                    s->algorithm, OPT_PENALTY_RHO, ph.maxeval);
        else if (c->log)
            fprintf(c->log, "# %s global phase, up to %d evaluations\n", s->algorithm, ph.maxeval);
        r = nl_run(c, s, &ph, tol, x, errmsg, sizeof errmsg);
        if (id == ALG_MLSL && r < 0 && r != NLOPT_INVALID_ARGS && !errmsg[0])
            iso_fmt(errmsg, sizeof errmsg, "MLSL ends at its first failed local search");
        phase_reason(reason, rsize, "global: ", r, errmsg);
        nlopt_code_name(r, &text, &cls);
        if (cls == RC_ERROR) return cls;
        if (!in_bounds(c, x)) /* not a point (NaN): polish from the incumbent instead */
            memcpy(x, c->have_feas ? c->feas_x : c->any_x, c->n * sizeof *x);
        int used = (int)(iso_problem_evaluations(c->p) - e0);
        nl_phase po = {0};
        po.alg = local_nl(s);
        po.local = NLOPT_NUM_ALGORITHMS;
        po.constrained = 1;
        po.deriv = local_deriv(s);
        po.maxeval = maxeval - used > reserve ? maxeval - used : reserve;
        po.maxtime = s->max_seconds - (now_seconds() - t0);
        if (po.maxtime < 0.1 * s->max_seconds) po.maxtime = 0.1 * s->max_seconds;
        po.log_every = 1;
        if (c->log)
            fprintf(c->log, "# polish with %s, up to %d evaluations\n", s->local_algorithm,
                    po.maxeval);
        char label[48];
        iso_fmt(label, sizeof label, "polish %s: ", s->local_algorithm + 6);
        r = nl_run(c, s, &po, tol, x, errmsg, sizeof errmsg);
        phase_reason(reason, rsize, label, r, errmsg);
        nlopt_code_name(r, &text, &cls);
        return cls;
    }
    case ALG_IPOPT: break;
    }
    return RC_ERROR;
}

/* ------------------------------------------------------------------------ */
/* Ipopt                                                                     */
/* ------------------------------------------------------------------------ */

/* The callbacks share the cache: Ipopt calls eval_f, eval_grad_f, eval_g and
 * eval_jac_g separately at the same x. Its new_x flag would tell the same as
 * the memcmp against the cached point; the memcmp is kept as the one rule. */
static Bool ip_f(Index n, Number *x, Bool new_x, Number *obj, UserDataPtr u)
{
    (void)n, (void)new_x;
    opt_ctx *c = u;
    if (!ctx_eval(c, x, 1)) return FALSE;
    *obj = c->cf;
    return TRUE;
}

static Bool ip_grad_f(Index n, Number *x, Bool new_x, Number *grad, UserDataPtr u)
{
    (void)new_x;
    opt_ctx *c = u;
    if (!ctx_eval(c, x, 1)) return FALSE;
    memcpy(grad, c->cgrad, (size_t)n * sizeof *grad);
    return TRUE;
}

static Bool ip_g(Index n, Number *x, Bool new_x, Index m, Number *g, UserDataPtr u)
{
    (void)n, (void)new_x;
    opt_ctx *c = u;
    if (!ctx_eval(c, x, 1)) return FALSE;
    memcpy(g, c->cg, (size_t)m * sizeof *g);
    return TRUE;
}

static Bool ip_jac_g(Index n, Number *x, Bool new_x, Index m, Index nele, Index *irow,
                     Index *jcol, Number *values, UserDataPtr u)
{
    (void)new_x, (void)nele;
    opt_ctx *c = u;
    if (!values) { /* dense structure, row-major */
        for (Index i = 0; i < m; i++)
            for (Index k = 0; k < n; k++) {
                irow[i * n + k] = i;
                jcol[i * n + k] = k;
            }
        return TRUE;
    }
    if (!ctx_eval(c, x, 1)) return FALSE;
    memcpy(values, c->cjac, (size_t)m * (size_t)n * sizeof *values);
    return TRUE;
}

/* Never called with hessian_approximation = limited-memory, but Ipopt 3.11
 * wants a non-NULL pointer. Structure request: nothing (nele_hess = 0). */
static Bool ip_h(Index n, Number *x, Bool new_x, Number obj_factor, Index m, Number *lambda,
                 Bool new_lambda, Index nele, Index *irow, Index *jcol, Number *values,
                 UserDataPtr u)
{
    (void)n, (void)x, (void)new_x, (void)obj_factor, (void)m, (void)lambda, (void)new_lambda;
    (void)nele, (void)irow, (void)jcol, (void)u;
    return values == NULL;
}

/* One progress line per Ipopt iteration, into settings.log. The intermediate
 * callback of 3.11 gets no x: max(g) is that of the last evaluated point,
 * normally the accepted iterate. */
static Bool ip_iter(Index alg_mod, Index iter, Number obj, Number inf_pr, Number inf_du,
                    Number mu, Number d_norm, Number reg, Number alpha_du, Number alpha_pr,
                    Index ls_trials, UserDataPtr u)
{
    (void)d_norm, (void)reg, (void)alpha_du, (void)alpha_pr, (void)ls_trials;
    opt_ctx *c = u;
    if (c->log)
        fprintf(c->log, "iter %4d  f % .6e  max(g) % .1e  evals %zu  inf_pr %.1e  inf_du %.1e  "
                        "mu %.1e%s\n",
                (int)iter, obj, c->ok ? max_g(c->cg, c->m) : NAN,
                iso_problem_evaluations(c->p) - c->evals0, inf_pr, inf_du, mu,
                alg_mod ? "  (restoration)" : "");
    return TRUE;
}

/* Copy what Ipopt wrote into the temporary file fd to log. */
static void copy_fd_to_log(int fd, FILE *log)
{
    char buf[4096];
    if (lseek(fd, 0, SEEK_SET) < 0) return;
    for (;;) {
        ssize_t got = read(fd, buf, sizeof buf);
        if (got <= 0) break;
        fwrite(buf, 1, (size_t)got, log);
    }
}

static iso_status run_ipopt(opt_ctx *c, const iso_opt_settings *s, double *x, double *mult,
                            rc_class *cls, char *reason, size_t rsize, char *msg, size_t ms)
{
    size_t n = c->n, m = c->m;
    const ipopt_api *ipo = ipopt_load(msg, ms);
    if (!ipo) return ISO_ERR_UNSUPPORTED;
    if (n > (size_t)INT_MAX || m > (size_t)INT_MAX || (m && n > (size_t)INT_MAX / m)) {
        iso_fmt(msg, ms, "problem too large for Ipopt's int indices (n %zu, m %zu)", n, m);
        return ISO_ERR_UNSUPPORTED;
    }
    double *buf = malloc((2 * n + 4 * (m ? m : 1)) * sizeof *buf);
    if (!buf) {
        iso_fmt(msg, ms, "out of memory");
        return ISO_ERR_NOMEM;
    }
    double *xl = buf, *xu = xl + n, *gl = xu + n, *gu = gl + (m ? m : 1),
           *gout = gu + (m ? m : 1), *mg = gout + (m ? m : 1);
    for (size_t k = 0; k < n; k++) {
        xl[k] = c->lo[k] < -IPOPT_INF ? -IPOPT_INF : c->lo[k];
        xu[k] = c->hi[k] > IPOPT_INF ? IPOPT_INF : c->hi[k];
    }
    for (size_t i = 0; i < (m ? m : 1); i++) {
        gl[i] = -IPOPT_INF; /* <= nlp_lower_bound_inf: no lower bound */
        gu[i] = 0;
        mg[i] = 0;
    }
    IpoptProblem ip = ipo->create((Index)n, xl, xu, (Index)m, gl, gu, (Index)(m * n), 0, 0,
                                         ip_f, ip_g, ip_grad_f, ip_jac_g, ip_h);
    if (!ip) {
        free(buf);
        iso_fmt(msg, ms, "Ipopt rejected the problem definition (CreateIpoptProblem)");
        return ISO_ERR_UNSUPPORTED;
    }
    /* Ipopt relaxes every bound by bound_relax_factor (default 1e-8, also
     * the constraints' g_U = 0): keep that well inside constraint_tol so its
     * converged point passes our feasibility test. */
    double relax = 0.1 * s->constraint_tol < 1e-8 ? 0.1 * s->constraint_tol : 1e-8;
    int ok = 1;
    const char *bad = "";
#define IP_STR(k, v) (ok = ok && (ipo->str(ip, k, v) || ((bad = k), 0)))
#define IP_NUM(k, v) (ok = ok && (ipo->num(ip, k, v) || ((bad = k), 0)))
#define IP_INT(k, v) (ok = ok && (ipo->intopt(ip, k, v) || ((bad = k), 0)))
    /* Console silent, banner off; ./ipopt.opt is never read (an empty
     * option_file_name skips the file in 3.11). */
    IP_INT("print_level", 0);
    IP_STR("sb", "yes");
    IP_STR("print_user_options", "no");
    IP_STR("option_file_name", "");
    IP_STR("hessian_approximation", "limited-memory");
    /* Measured on the 1968 tuning problems (12-30 iterations): the time is
     * MUMPS 5.5's fixed cost per solve (dmumps_compute_memory_save's string
     * compares, ~60 % of all instructions under callgrind), not the number
     * of solves: monotone mu took 2-200x more iterations and the probing
     * oracle was no faster. Adaptive mu with the default oracle stays. */
    IP_STR("mu_strategy", "adaptive");
    IP_NUM("nlp_lower_bound_inf", -1e19);
    IP_NUM("nlp_upper_bound_inf", 1e19);
    IP_NUM("tol", 1e-8);
    IP_NUM("constr_viol_tol", s->constraint_tol);
    IP_NUM("bound_relax_factor", relax);
    IP_INT("max_iter", s->max_evaluations);
    IP_NUM("max_cpu_time", s->max_seconds);
#undef IP_STR
#undef IP_NUM
#undef IP_INT
    if (!ok) {
        ipo->free_problem(ip);
        free(buf);
        iso_fmt(msg, ms, "Ipopt rejected the option %s", bad);
        return ISO_ERR_UNSUPPORTED;
    }
    if (c->log) ipo->intermediate(ip, ip_iter);
    /* verbose: Ipopt's own print level 5 output, into a temporary file that
     * is unlinked at once and copied into log after the solve (Ipopt's C
     * interface takes a file name, not a FILE *). */
    int vfd = -1;
    if (s->verbose && c->log) {
        const char *dir = getenv("TMPDIR");
        char path[512];
        iso_fmt(path, sizeof path, "%s/isotune-ipopt-XXXXXX", dir && dir[0] ? dir : "/tmp");
        vfd = mkstemp(path);
        if (vfd >= 0) {
            if (!ipo->outfile(ip, path, 5)) {
                close(vfd);
                vfd = -1;
            }
            unlink(path);
        }
        if (vfd < 0) fprintf(c->log, "# (could not open a temporary file for Ipopt's output)\n");
    }
    c->want_deriv = 1;
    c->log_every = 0;
    if (c->log)
        fprintf(c->log, "# ipopt (limited-memory Hessian), up to %d iterations\n",
                s->max_evaluations);
    double obj = 0;
    enum ApplicationReturnStatus st = ipo->solve(ip, x, m ? gout : NULL, &obj, m ? mg : NULL,
                                                 NULL, NULL, c);
    ipo->free_problem(ip); /* closes Ipopt's output file */
    if (vfd >= 0) {
        copy_fd_to_log(vfd, c->log);
        close(vfd);
    }
    const char *text;
    const char *name = ipopt_code_name(st, &text, cls);
    reason_add(reason, rsize, "%s: %s", name, text);
    if (mult) memcpy(mult, mg, m * sizeof *mult);
    free(buf);
    return ISO_OK;
}

/* ------------------------------------------------------------------------ */
/* iso_optimize                                                              */
/* ------------------------------------------------------------------------ */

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
    double *b = malloc((6 * n + m1 + mn) * sizeof *b);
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

iso_status iso_optimize(iso_problem *p, const iso_opt_settings *settings, iso_opt_result *out,
                        char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0;
    if (!out) {
        iso_fmt(msg, ms, "iso_optimize: result is NULL");
        return ISO_ERR_INVALID;
    }
    memset(out, 0, sizeof *out);
    out->outcome = ISO_OPT_FAILED;
    out->f = NAN;
    out->max_violation = NAN;
    iso_opt_settings set;
    if (settings)
        set = *settings;
    else
        iso_opt_settings_default(&set);
    iso_fmt(out->algorithm, sizeof out->algorithm, "%.*s", (int)sizeof set.algorithm - 1,
            set.algorithm);
    if (!p || p->mode == PROBLEM_NONE || p->n == 0) {
        iso_fmt(out->reason, sizeof out->reason, "the problem is not set up");
        iso_fmt(msg, ms, "iso_optimize: %s", out->reason);
        return ISO_ERR_INVALID;
    }
    if (iso_opt_settings_validate(&set, out->reason, sizeof out->reason) != ISO_OK) {
        iso_fmt(msg, ms, "%s", out->reason);
        return ISO_ERR_INVALID;
    }
    int ai = alg_lookup(set.algorithm, sizeof set.algorithm);
    alg_id id = alg_table[ai].id;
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
    double *x = malloc(n * sizeof *x);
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
    c.evals0 = iso_problem_evaluations(p);
    int maxeval = set.max_evaluations;
    if (alg_table[ai].global && maxeval == OPT_DEFAULT_EVALS) maxeval = OPT_GLOBAL_EVALS;
    double t0 = now_seconds();

    /* The start is always a point seen (and the first evaluation of every
     * local method: the cache serves it). */
    iso_problem_start(p, x);
    for (size_t k = 0; k < n; k++) x[k] = fmin(fmax(x[k], c.lo[k]), c.hi[k]);
    c.want_deriv = id == ALG_AUGLAG || id == ALG_MLSL ? local_deriv(&set) : alg_table[ai].deriv;
    ctx_eval(&c, x, 0);

    char reason[sizeof out->reason];
    reason[0] = 0;
    rc_class cls = RC_ERROR;
    iso_status st = ISO_OK;
    char err[sizeof out->reason];
    err[0] = 0;
    if (id == ALG_IPOPT)
        st = run_ipopt(&c, &set, x, out->multipliers, &cls, reason, sizeof reason, err,
                       sizeof err);
    else
        cls = run_nlopt(&c, &set, id, maxeval, x, tol, reason, sizeof reason);
    if (st != ISO_OK) {
        free(tol);
        free(x);
        ctx_free(&c);
        iso_fmt(out->reason, sizeof out->reason, "%s", err);
        iso_fmt(msg, ms, "%s", err);
        return st;
    }
    /* The optimizer's own final point is a candidate too (cached if it was
     * the last evaluation). */
    c.log_every = 0;
    if (in_bounds(&c, x)) ctx_eval(&c, x, 0);

    /* Certify: the best feasible point seen, else the least infeasible,
     * re-evaluated. */
    const double *best = c.have_feas ? c.feas_x : c.have_any ? c.any_x : x;
    int optimizer_point = memcmp(best, x, n * sizeof *x) == 0;
    memcpy(out->x, best, n * sizeof *best);
    double f = NAN;
    iso_status est = iso_problem_eval(p, out->x, &f, NULL, m ? out->g : NULL, NULL);
    int evaluated = est == ISO_OK && !isnan(f);
    for (size_t i = 0; i < m; i++) evaluated = evaluated && !isnan(out->g[i]);
    out->f = evaluated ? f : NAN;
    out->max_violation = evaluated ? fmax(0, max_g(out->g, m)) : NAN;
    int feasible = evaluated && out->max_violation <= set.constraint_tol && in_bounds(&c, out->x);

    iso_opt_outcome oc;
    if (!evaluated)
        oc = ISO_OPT_FAILED;
    else if (cls == RC_ERROR)
        oc = ISO_OPT_FAILED;
    else if (feasible)
        oc = cls == RC_CONVERGED ? ISO_OPT_OPTIMAL : ISO_OPT_FEASIBLE;
    else
        oc = cls == RC_BROKE ? ISO_OPT_FAILED : ISO_OPT_INFEASIBLE;
    out->outcome = oc;

    iso_fmt(out->reason, sizeof out->reason, "%s", reason);
    if (!evaluated)
        reason_add(out->reason, sizeof out->reason, "; the reported point cannot be evaluated (%s)",
                   est != ISO_OK ? iso_problem_message(p) : "not a number");
    else if (!feasible && cls == RC_CONVERGED)
        reason_add(out->reason, sizeof out->reason,
                   "; converged but infeasible: max violation %.3g > constraint_tol %.3g",
                   out->max_violation, set.constraint_tol);
    else if (!feasible)
        reason_add(out->reason, sizeof out->reason,
                   "; no feasible point found (least max violation %.3g)", out->max_violation);
    if (evaluated && feasible && !optimizer_point)
        reason_add(out->reason, sizeof out->reason,
                   "; reported the best feasible point seen, not the optimizer's final point%s",
                   id == ALG_IPOPT ? " (the multipliers are at Ipopt's final point)" : "");
    if (c.n_fail)
        reason_add(out->reason, sizeof out->reason, "; %zu evaluation(s) failed (first: %s)",
                   c.n_fail, c.fail_msg);
    out->evaluations = iso_problem_evaluations(p) - c.evals0;
    out->seconds = now_seconds() - t0;
    if (set.log)
        fprintf(set.log, "# %s: %s, f %.9e, max violation %.2e, %zu evaluations, %.3f s\n",
                out->algorithm, iso_opt_outcome_name(oc), out->f, out->max_violation,
                out->evaluations, out->seconds);
    iso_fmt(msg, ms, "%s", out->reason);
    free(tol);
    free(x);
    ctx_free(&c);
    return ISO_OK;
}
