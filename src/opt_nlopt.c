/* The NLopt back end of iso_optimize: every NLopt algorithm and its phases,
 * and the feasibility phase of the certified layer.
 *
 *   nlopt:LD_MMA, nlopt:LD_SLSQP, nlopt:LN_COBYLA: one run with all m
 *     constraints as one inequality mconstraint.
 *   nlopt:GN_ISRES: the same with the constraints, then the constrained
 *     local_algorithm polishes from its result.
 *   nlopt:GN_DIRECT_L: DIRECT-L takes no constraints, so its global phase
 *     minimises the penalised f + rho sum max(0, g_i)^2 (rho =
 *     settings.penalty_rho, scaled units); the constrained local_algorithm
 *     then polishes from its result.
 *   nlopt:MLSL: NLopt's MLSL takes no nonlinear constraints either (NLopt
 *     rejects an mconstraint on it), so it is run the same way: MLSL-LDS with
 *     local_algorithm on the penalised objective, then the constrained polish.
 *   nlopt:AUGLAG: the outer AUGLAG carries the constraints, local_algorithm
 *     solves its bound-constrained subproblems.
 *   The feasibility phase (opt_nlopt_feasibility): the violation
 *     v(x) = sum_i max(0, g_i + margin)^2 over the bounds, by L-BFGS from a
 *     point or by DIRECT-L over the box, until the first feasible point.
 *   The restart (opt_nlopt_local): one constrained local run from a point.
 *
 * Thread safety: NLopt's random seed (nlopt_srand) is process-wide state in
 * NLopt 2.7.1 (per thread at best, depending on how it was built), so it is
 * set right before every nlopt_optimize call; two stochastic runs in
 * different threads at once are not reproducible.
 */
#include "optimize_internal.h"

#include <nlopt.h>

#include <math.h>
#include <string.h>

/* One NLopt phase's view of the context. */
typedef struct {
    opt_ctx *c;
    int penalized;     /* objective f + rho sum max(0, g)^2 */
    double rho;
    int feasibility;   /* objective sum max(0, g + margin)^2 (no f) */
    double margin;
    nlopt_opt opt;     /* to stop the feasibility phase at its first feasible point */
} nl_data;

static nlopt_algorithm nl_algorithm(opt_alg id)
{
    switch (id) {
    case ALG_MMA: return NLOPT_LD_MMA;
    case ALG_SLSQP: return NLOPT_LD_SLSQP;
    case ALG_COBYLA: return NLOPT_LN_COBYLA;
    case ALG_ISRES: return NLOPT_GN_ISRES;
    case ALG_DIRECT_L: return NLOPT_GN_DIRECT_L;
    case ALG_AUGLAG: return NLOPT_AUGLAG;
    case ALG_MLSL: return NLOPT_G_MLSL_LDS;
    case ALG_IPOPT:
    case ALG_MULTISTART: break;
    }
    return NLOPT_NUM_ALGORITHMS;
}

static const char *nlopt_code_name(nlopt_result r, const char **text, opt_rc *cls)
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

static opt_rc nl_class(nlopt_result r)
{
    const char *text;
    opt_rc cls;
    nlopt_code_name(r, &text, &cls);
    return cls;
}

static double nl_objective(unsigned n, const double *x, double *grad, void *data)
{
    nl_data *d = data;
    opt_ctx *c = d->c;
    opt_ctx_eval(c, x, grad != NULL);
    if (c->interrupted) (void)nlopt_force_stop(d->opt);
    if (d->feasibility) {
        /* v = sum_i max(0, g_i + margin)^2,
         * dv/dx_k = sum_i 2 max(0, g_i + margin) dg_i/dx_k. A point that
         * cannot be evaluated has g = HUGE_VAL and zero derivatives. */
        if (!c->ok) {
            if (grad) memset(grad, 0, n * sizeof *grad);
            return HUGE_VAL;
        }
        double v = 0;
        if (grad) memset(grad, 0, n * sizeof *grad);
        for (size_t i = 0; i < c->m; i++) {
            double s = c->cg[i] + d->margin;
            if (!(s > 0)) continue;
            v += s * s;
            if (grad)
                for (size_t k = 0; k < n; k++) grad[k] += 2 * s * c->cjac[i * n + k];
        }
        /* The phase's goal is reached: stop. (nlopt_force_stop only sets a
         * flag; it cannot fail on a valid handle.) */
        if (c->have_feas) (void)nlopt_force_stop(d->opt);
        return v;
    }
    double f = c->cf;
    if (grad) memcpy(grad, c->cgrad, n * sizeof *grad);
    if (d->penalized && c->ok) { /* a failed point already has f = HUGE_VAL */
        /* f + rho sum_i max(0, g_i)^2 */
        for (size_t i = 0; i < c->m; i++) {
            double v = c->cg[i] > 0 ? c->cg[i] : 0;
            if (v == 0) continue;
            f += d->rho * v * v;
            if (grad && isfinite(v))
                for (size_t k = 0; k < n; k++) grad[k] += 2 * d->rho * v * c->cjac[i * n + k];
        }
    }
    return f;
}

static void nl_constraints(unsigned m, double *result, unsigned n, const double *x, double *grad,
                           void *data)
{
    nl_data *d = data;
    opt_ctx *c = d->c;
    opt_ctx_eval(c, x, grad != NULL);
    if (c->interrupted) (void)nlopt_force_stop(d->opt);
    memcpy(result, c->cg, m * sizeof *result);
    /* NLopt's layout is ours: grad[i*n + k] = d g_i / d x_k */
    if (grad) memcpy(grad, c->cjac, (size_t)m * n * sizeof *grad);
}

typedef struct {
    nlopt_algorithm alg;
    nlopt_algorithm local; /* for AUGLAG / MLSL, else NLOPT_NUM_ALGORITHMS */
    int constrained;       /* add the mconstraint */
    int penalized;         /* penalised objective instead */
    int feasibility;       /* the violation objective instead */
    int deriv;             /* the phase uses gradients */
    int maxeval;
    double maxtime;
    size_t log_every;
} nl_phase;

static const opt_alg_info *local_alg(const iso_opt_settings *s)
{
    return opt_alg_find(s->local_algorithm, sizeof s->local_algorithm);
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

/* NLopt 2.7.1's MMA solves a dual subproblem (one variable per constraint)
 * at every outer iteration with up to 100,000 evaluations of its own
 * (dual_maxeval) to ftol_rel 1e-14, and only max_seconds bounds the sum. On
 * a design with many constraints that dual rarely converges: a compound
 * from `isotune new` (12,000 lb, 5 blades, 58 constraints over two
 * conditions) spent the whole 60 s max_seconds in it after about 400
 * evaluations, and each run stopped elsewhere (725.0, 726.3, 726.4, 237.6 N
 * of bar weight on five runs of the same spec). With 3000 dual evaluations
 * it ends optimal at 81.770 N (SLSQP's optimum) in 732 evaluations and
 * 3.4 s, the same every run; of the bundled tuning problems only
 * tune-case04 changes (28 -> 13 evaluations, the same optimum to 10
 * digits). */
#define OPT_MMA_DUAL_MAXEVAL 3000.0

/* One nlopt_optimize run from x (updated in place). Returns NLopt's code;
 * errmsg receives NLopt's own message, if any. */
static nlopt_result nl_run(opt_ctx *c, const iso_opt_settings *s, const nl_phase *ph,
                           const double *tol, double *x, char *errmsg, size_t errsize)
{
    unsigned n = (unsigned)c->n, m = (unsigned)c->m;
    errmsg[0] = 0;
    if (c->interrupted) return NLOPT_FORCED_STOP; /* a later phase of an interrupted run */
    nlopt_opt opt = nlopt_create(ph->alg, n);
    if (!opt) return NLOPT_OUT_OF_MEMORY;
    nl_data d = {c, ph->penalized, s->penalty_rho, ph->feasibility, s->feasibility_margin, opt};
    nlopt_result r = NLOPT_SUCCESS;
    c->want_deriv = ph->deriv;
    c->log_every = ph->log_every;
#define NL_TRY(call)                                                                           \
    do {                                                                                       \
        if (r >= 0) r = (call);                                                                \
    } while (0)
    NL_TRY(nlopt_set_lower_bounds(opt, c->lo));
    NL_TRY(nlopt_set_upper_bounds(opt, c->hi));
    NL_TRY(nlopt_set_min_objective(opt, nl_objective, &d));
    if (ph->constrained && m > 0)
        NL_TRY(nlopt_add_inequality_mconstraint(opt, m, nl_constraints, &d, tol));
    NL_TRY(nlopt_set_xtol_rel(opt, s->xtol_rel));
    NL_TRY(nlopt_set_ftol_rel(opt, cobyla_ftol(ph->alg, s)));
    NL_TRY(nlopt_set_maxeval(opt, ph->maxeval));
    NL_TRY(nlopt_set_maxtime(opt, ph->maxtime));
    if (ph->alg == NLOPT_LD_MMA) NL_TRY(nlopt_set_param(opt, "dual_maxeval", OPT_MMA_DUAL_MAXEVAL));
    if (ph->feasibility) NL_TRY(nlopt_set_stopval(opt, 0.0)); /* v = 0: strictly feasible */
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
    return r;
}

static void phase_reason(char *buf, size_t size, const char *label, nlopt_result r,
                         const char *errmsg)
{
    const char *text;
    opt_rc cls;
    const char *name = nlopt_code_name(r, &text, &cls);
    opt_reason_add(buf, size, "%s%s%s: %s", buf[0] ? "; " : "", label, name, text);
    if (errmsg && errmsg[0]) opt_reason_add(buf, size, " (%s)", errmsg);
}

opt_rc opt_nlopt_local(opt_ctx *c, const iso_opt_settings *s, const opt_alg_info *alg,
                       int maxeval, double maxtime, const double *tol, double *x,
                       const char *label, char *reason, size_t rsize)
{
    char errmsg[200];
    nl_phase ph = {0};
    ph.alg = nl_algorithm(alg->id);
    ph.local = NLOPT_NUM_ALGORITHMS;
    ph.constrained = 1;
    ph.deriv = alg->deriv;
    ph.maxeval = maxeval;
    ph.maxtime = maxtime;
    ph.log_every = 1;
    if (c->log) fprintf(c->log, "# %s%s, up to %d evaluations\n", label, alg->name, maxeval);
    nlopt_result r = nl_run(c, s, &ph, tol, x, errmsg, sizeof errmsg);
    char lab[64];
    iso_fmt(lab, sizeof lab, "%s%s", label, label[0] ? ": " : "");
    phase_reason(reason, rsize, lab, r, errmsg);
    return nl_class(r);
}

opt_rc opt_nlopt_feasibility(opt_ctx *c, const iso_opt_settings *s, int global, int maxeval,
                             double maxtime, double *x, const char *label, char *reason,
                             size_t rsize)
{
    char errmsg[200];
    nl_phase ph = {0};
    /* Local: bound-constrained L-BFGS on the smooth (C1) violation, no
     * linearised constraints to become incompatible (what stalls SLSQP).
     * Global: DIRECT-L on the same violation over the whole box, for a
     * violation whose local minima above zero trap both local starts. */
    ph.alg = global ? NLOPT_GN_DIRECT_L : NLOPT_LD_LBFGS;
    ph.local = NLOPT_NUM_ALGORITHMS;
    ph.feasibility = 1;
    ph.deriv = !global;
    ph.maxeval = maxeval;
    ph.maxtime = maxtime;
    ph.log_every = 1;
    if (c->log)
        fprintf(c->log, "# %s: minimise sum max(0, g + %g)^2, up to %d evaluations\n", label,
                s->feasibility_margin, maxeval);
    nlopt_result r = nl_run(c, s, &ph, NULL, x, errmsg, sizeof errmsg);
    char lab[64];
    iso_fmt(lab, sizeof lab, "%s: ", label);
    if (r == NLOPT_FORCED_STOP && c->have_feas) {
        opt_reason_add(reason, rsize, "%s%sfeasible point found", reason[0] ? "; " : "", lab);
        return RC_CONVERGED;
    }
    const char *text;
    opt_rc cls;
    const char *name = nlopt_code_name(r, &text, &cls);
    opt_reason_add(reason, rsize, "%s%sleast max violation %.3g (%s)", reason[0] ? "; " : "", lab,
                   c->have_any ? fmax(0, c->any_viol) : NAN, name);
    if (errmsg[0]) opt_reason_add(reason, rsize, " (%s)", errmsg);
    return cls;
}

opt_rc opt_nlopt_run(opt_ctx *c, const iso_opt_settings *s, const opt_alg_info *alg, int maxeval,
                     const double *tol, double *x, char *reason, size_t rsize)
{
    char errmsg[200];
    nlopt_result r;
    nl_phase ph = {0};
    ph.local = NLOPT_NUM_ALGORITHMS;
    ph.maxeval = maxeval;
    ph.maxtime = s->max_seconds;
    ph.log_every = 1;
    const opt_alg_info *loc = local_alg(s);
    switch (alg->id) {
    case ALG_MMA:
    case ALG_SLSQP:
    case ALG_COBYLA:
        return opt_nlopt_local(c, s, alg, maxeval, s->max_seconds, tol, x, "", reason, rsize);
    case ALG_AUGLAG:
        ph.alg = NLOPT_AUGLAG;
        ph.local = nl_algorithm(loc->id);
        ph.constrained = 1;
        ph.deriv = loc->deriv;
        if (c->log)
            fprintf(c->log, "# nlopt:AUGLAG with local %s, up to %d evaluations\n",
                    s->local_algorithm, ph.maxeval);
        r = nl_run(c, s, &ph, tol, x, errmsg, sizeof errmsg);
        phase_reason(reason, rsize, "", r, errmsg);
        return nl_class(r);
    case ALG_ISRES:
    case ALG_DIRECT_L:
    case ALG_MLSL: {
        /* Global phase (ISRES with the constraints themselves, DIRECT-L and
         * MLSL on the penalised objective), then the constrained polish from
         * its result with the rest of the budget: ISRES alone lands 2e-5 to
         * 5e-3 from an optimum depending on the seed. */
        int reserve = (int)(s->polish_fraction * maxeval);
        if (reserve < 1) reserve = 1;
        double t0 = opt_now_seconds();
        size_t e0 = opt_ctx_evaluations(c);
        ph.alg = nl_algorithm(alg->id);
        ph.penalized = alg->id != ALG_ISRES;
        ph.constrained = alg->id == ALG_ISRES;
        ph.maxeval = maxeval - reserve > 0 ? maxeval - reserve : 1;
        ph.maxtime = (1 - s->polish_fraction) * s->max_seconds;
        ph.log_every = (size_t)s->global_log_every;
        if (alg->id == ALG_MLSL) {
            ph.local = nl_algorithm(loc->id);
            ph.deriv = loc->deriv;
        }
        if (c->log && ph.penalized)
            fprintf(c->log, "# %s global phase on f + %g sum max(0,g)^2, up to %d evaluations\n",
                    s->algorithm, s->penalty_rho, ph.maxeval);
        else if (c->log)
            fprintf(c->log, "# %s global phase, up to %d evaluations\n", s->algorithm, ph.maxeval);
        r = nl_run(c, s, &ph, tol, x, errmsg, sizeof errmsg);
        if (alg->id == ALG_MLSL && r < 0 && r != NLOPT_INVALID_ARGS && !errmsg[0])
            iso_fmt(errmsg, sizeof errmsg, "MLSL ends at its first failed local search");
        phase_reason(reason, rsize, "global: ", r, errmsg);
        if (nl_class(r) == RC_ERROR) return RC_ERROR;
        if (c->interrupted) return RC_STOPPED; /* no polish */
        if (!opt_in_bounds(c, x)) /* not a point (NaN): polish from the incumbent instead */
            memcpy(x, c->have_feas ? c->feas_x : c->any_x, c->n * sizeof *x);
        int used = (int)(opt_ctx_evaluations(c) - e0);
        int pe = maxeval - used > reserve ? maxeval - used : reserve;
        double pt = s->max_seconds - (opt_now_seconds() - t0);
        if (pt < s->polish_fraction * s->max_seconds) pt = s->polish_fraction * s->max_seconds;
        char label[48];
        iso_fmt(label, sizeof label, "polish %s", s->local_algorithm + 6);
        if (c->log)
            fprintf(c->log, "# polish with %s, up to %d evaluations\n", s->local_algorithm, pe);
        nl_phase po = {0};
        po.alg = nl_algorithm(loc->id);
        po.local = NLOPT_NUM_ALGORITHMS;
        po.constrained = 1;
        po.deriv = loc->deriv;
        po.maxeval = pe;
        po.maxtime = pt;
        po.log_every = 1;
        r = nl_run(c, s, &po, tol, x, errmsg, sizeof errmsg);
        char lab[56];
        iso_fmt(lab, sizeof lab, "%s: ", label);
        phase_reason(reason, rsize, lab, r, errmsg);
        return nl_class(r);
    }
    case ALG_IPOPT:
    case ALG_MULTISTART: break;
    }
    return RC_ERROR;
}
