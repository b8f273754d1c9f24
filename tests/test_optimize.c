/* iso_optimize on callback problems with known answers: a convex QP with one
 * active linear constraint (analytic optimum and KKT multiplier), a
 * constrained Rosenbrock (optimum from the 1-D stationarity condition on the
 * circle, 40 digits), an infeasible problem, COBYLA's best-point rule against
 * every point it evaluated, determinism under a seed, invalid settings,
 * Ipopt's silence on stdout, the feasibility phase (a nonconvex constraint
 * from an infeasible start, the bundled UH-60-class problems that SLSQP
 * called infeasible) and the Ipopt loader under concurrent first use. */
#include "isotune.h"
#include "optimize_internal.h"
#include "problem.h"
#include "testutil.h"

#include <fcntl.h>
#include <pthread.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *const ALGS[] = {"ipopt",           "nlopt:LD_MMA",      "nlopt:LD_SLSQP",
                                   "nlopt:LN_COBYLA", "nlopt:GN_ISRES",    "nlopt:GN_DIRECT_L",
                                   "nlopt:AUGLAG",    "nlopt:MLSL"};
#define N_ALGS (sizeof ALGS / sizeof ALGS[0])

static int is_stochastic(const char *a)
{
    return strcmp(a, "nlopt:GN_ISRES") == 0 || strcmp(a, "nlopt:MLSL") == 0;
}

/* "optimal" is a KKT point (kkt_tol, 1e-6 by default); MMA's xtol stop on
 * these two problems leaves residuals of 2e-6 and 7e-5, which its one KKT
 * restart keeps, so MMA may end "feasible" there, with the residual and the
 * restart in its reason. A derivative-free run (COBYLA) has no check. */
static int outcome_ok(const char *alg, const iso_opt_result *r)
{
    /* COBYLA too is checked at its end (with gradients, there only): its
     * xtol stop passes or fails the KKT test on its merits. */
    if (strcmp(alg, "nlopt:LN_COBYLA") == 0)
        return (r->outcome == ISO_OPT_OPTIMAL && r->kkt_residual <= 1e-6) ||
               (r->outcome == ISO_OPT_FEASIBLE && r->kkt_residual > 1e-6 && strstr(r->reason, "not a KKT point"));
    if (r->outcome == ISO_OPT_OPTIMAL) return r->kkt_residual <= 1e-6;
    if (is_stochastic(alg)) return r->outcome == ISO_OPT_FEASIBLE;
    return strcmp(alg, "nlopt:LD_MMA") == 0 && r->outcome == ISO_OPT_FEASIBLE && r->kkt_residual > 1e-6 &&
           strstr(r->reason, "not a KKT point at the end") && strstr(r->reason, "KKT restart");
}

/* The global algorithms (GN_ISRES, GN_DIRECT_L, MLSL) end with a local
 * polish; ISRES alone got within 2e-5 .. 5e-3 of the QP optimum in 20000
 * evaluations, depending on the seed, and its polish closes that. */
static double x_tol(const char *a)
{
    if (strcmp(a, "nlopt:GN_ISRES") == 0 || strcmp(a, "nlopt:GN_DIRECT_L") == 0 ||
        strcmp(a, "nlopt:MLSL") == 0)
        return 1e-4;
    return 1e-5;
}

/* Every call of a callback, for the cache and best-point checks. */
#define REC_MAX 40000
typedef struct {
    size_t n_calls, n_grad;
    size_t n_rec;
    double x[REC_MAX][2], f[REC_MAX], g[REC_MAX][2];
    int fail_above;   /* evaluation fails when x0 > 4 */
} recorder;

static recorder rec;

static void record(const double *x, double f, const double *g, size_t m, int grad)
{
    rec.n_calls++;
    if (grad) rec.n_grad++;
    if (rec.n_rec < REC_MAX) {
        memcpy(rec.x[rec.n_rec], x, 2 * sizeof *x);
        rec.f[rec.n_rec] = f;
        for (size_t i = 0; i < m; i++) rec.g[rec.n_rec][i] = g ? g[i] : NAN;
        rec.n_rec++;
    }
}

static void rec_reset(void) { memset(&rec, 0, sizeof rec); }

/* 1. min (x-2)^2 + (y-1)^2  s.t.  x + y - 2 <= 0 (active), y - 3 <= 0.
 *    Optimum (1.5, 0.5), f = 0.5, multipliers (1, 0). */
static int qp_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    if (rec.fail_above && x[0] > 4) return 1;
    *f = (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
    if (grad) {
        grad[0] = 2 * (x[0] - 2);
        grad[1] = 2 * (x[1] - 1);
    }
    if (g) {
        g[0] = x[0] + x[1] - 2;
        g[1] = x[1] - 3;
    }
    if (jac) {
        jac[0] = 1, jac[1] = 1;
        jac[2] = 0, jac[3] = 1;
    }
    record(x, *f, g, 2, grad != NULL);
    return 0;
}

/* 2. min 100 (y - x^2)^2 + (1 - x)^2  s.t.  x^2 + y^2 - 1.5 <= 0. The
 *    unconstrained optimum (1, 1) is outside; on the circle r = sqrt(1.5),
 *    d/dt f(r cos t, r sin t) = 0 gives (mpmath, 40 digits)
 *    x = 0.90723396051108914335, y = 0.82275545631455009201,
 *    f = 0.0086156506599084395828, multiplier 0.038650948789914378733. */
static const double ROS_X = 0.90723396051108914335, ROS_Y = 0.82275545631455009201;
static const double ROS_F = 0.0086156506599084395828, ROS_LAMBDA = 0.038650948789914378733;

static int ros_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    double a = x[1] - x[0] * x[0], b = 1 - x[0];
    *f = 100 * a * a + b * b;
    if (grad) {
        grad[0] = -400 * a * x[0] - 2 * b;
        grad[1] = 200 * a;
    }
    if (g) g[0] = x[0] * x[0] + x[1] * x[1] - 1.5;
    if (jac) {
        jac[0] = 2 * x[0];
        jac[1] = 2 * x[1];
    }
    record(x, *f, g, 1, grad != NULL);
    return 0;
}

/* 3. x - 1 <= 0 and 2 - x <= 0: no feasible point; max(g) >= 0.5 everywhere. */
static int infeas_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    *f = (x[0] - 1.5) * (x[0] - 1.5) + x[1] * x[1];
    if (grad) {
        grad[0] = 2 * (x[0] - 1.5);
        grad[1] = 2 * x[1];
    }
    if (g) {
        g[0] = x[0] - 1;
        g[1] = 2 - x[0];
    }
    if (jac) {
        jac[0] = 1, jac[1] = 0;
        jac[2] = -1, jac[3] = 0;
    }
    record(x, *f, g, 2, grad != NULL);
    return 0;
}

/* Unconstrained (m = 0): min (x-1)^2 + (y+2)^2. */
static int free_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user, (void)g, (void)jac;
    *f = (x[0] - 1) * (x[0] - 1) + (x[1] + 2) * (x[1] + 2);
    if (grad) {
        grad[0] = 2 * (x[0] - 1);
        grad[1] = 2 * (x[1] + 2);
    }
    record(x, *f, NULL, 0, grad != NULL);
    return 0;
}

static const double LO[2] = {-5, -5}, HI[2] = {5, 5};

static iso_problem *make(iso_problem_fn fn, size_t m, double x0a, double x0b)
{
    double x0[2] = {x0a, x0b};
    iso_problem *p = iso_problem_create();
    iso_status st = iso_problem_setup_callback(p, 2, m, LO, HI, x0, fn, NULL);
    tu_check(st == ISO_OK, "problem setup: %s", iso_problem_message(p));
    return p;
}

static iso_status run(iso_problem *p, const char *alg, const iso_opt_settings *base,
                      iso_opt_result *r)
{
    iso_opt_settings s;
    if (base)
        s = *base;
    else
        iso_opt_settings_default(&s);
    snprintf(s.algorithm, sizeof s.algorithm, "%s", alg);
    char msg[512];
    iso_status st = iso_optimize(p, &s, r, msg, sizeof msg);
    tu_check(st == ISO_OK, "%s: iso_optimize status %s: %s", alg, iso_status_string(st), msg);
    return st;
}

static double dist2(const double *x, double a, double b)
{
    return fmax(fabs(x[0] - a), fabs(x[1] - b));
}

/* Consecutive calls of the callback at the same x: the cache must prevent
 * them (the start, the optimizer's own point and the final re-evaluation
 * are the only repeats allowed, and only non-consecutive). */
static size_t consecutive_repeats(void)
{
    size_t k = 0;
    for (size_t i = 1; i + 1 < rec.n_rec && i < REC_MAX; i++) /* last one is the re-evaluation */
        if (memcmp(rec.x[i], rec.x[i - 1], sizeof rec.x[i]) == 0) k++;
    return k;
}

static void test_qp(void)
{
    printf("problem 1 (convex QP, optimum (1.5, 0.5)):\n");
    for (size_t a = 0; a < N_ALGS; a++) {
        const char *alg = ALGS[a];
        iso_problem *p = make(qp_fn, 2, 0, 0);
        iso_opt_result r;
        rec_reset();
        if (run(p, alg, NULL, &r) == ISO_OK) {
            double err = dist2(r.x, 1.5, 0.5);
            printf("  %-18s %-9s evals %6zu  |x - x*| %.2e  f - f* % .2e  max_violation %.1e  "
                   "%.3f s\n",
                   alg, iso_opt_outcome_name(r.outcome), r.evaluations, err, r.f - 0.5,
                   r.max_violation, r.seconds);
            tu_check(outcome_ok(alg, &r), "QP %s: outcome %s, KKT residual %.3g (%s)", alg,
                     iso_opt_outcome_name(r.outcome), r.kkt_residual, r.reason);
            tu_close(r.x[0], 1.5, 0, x_tol(alg), "QP %s: x", alg);
            tu_close(r.x[1], 0.5, 0, x_tol(alg), "QP %s: y", alg);
            tu_check(r.max_violation <= 1e-8 && r.g[0] <= 1e-8 && r.g[1] < 0,
                     "QP %s: reported feasible (g %.3g %.3g)", alg, r.g[0], r.g[1]);
            tu_check(r.n == 2 && r.m == 2 && strcmp(r.algorithm, alg) == 0,
                     "QP %s: result n, m, algorithm", alg);
            /* f and g are those of x (re-evaluated) */
            double fx = (r.x[0] - 2) * (r.x[0] - 2) + (r.x[1] - 1) * (r.x[1] - 1);
            tu_check(r.f == fx && r.g[0] == r.x[0] + r.x[1] - 2, "QP %s: f, g re-evaluated at x",
                     alg);
            tu_check(r.evaluations == rec.n_calls && r.evaluations == iso_problem_evaluations(p),
                     "QP %s: evaluations %zu = callback calls %zu", alg, r.evaluations,
                     rec.n_calls);
            tu_check(consecutive_repeats() == 0, "QP %s: cache: %zu consecutive repeated points",
                     alg, consecutive_repeats());
            tu_check(r.reason[0] != 0, "QP %s: reason given", alg);
            if (strcmp(alg, "ipopt") == 0) {
                /* 7. KKT: grad f + lambda grad g = 0 at (1.5, 0.5): lambda = (1, 0). */
                tu_close(r.multipliers[0], 1.0, 0, 1e-5, "QP ipopt: multiplier of x + y <= 2");
                tu_close(r.multipliers[1], 0.0, 0, 1e-5, "QP ipopt: multiplier of y <= 3");
            } else
                tu_check(isnan(r.multipliers[0]) && isnan(r.multipliers[1]),
                         "QP %s: NLopt multipliers are NAN", alg);
            if (strcmp(alg, "nlopt:LN_COBYLA") == 0)
                tu_check(rec.n_grad >= 1 && rec.n_grad <= 2,
                         "QP %s: derivative-free: gradients only at the certified point(s), %zu requests", alg,
                         rec.n_grad);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
}

static void test_rosenbrock(void)
{
    printf("problem 2 (constrained Rosenbrock, optimum (%.9f, %.9f)):\n", ROS_X, ROS_Y);
    double xi[2] = {NAN, NAN}, xs[2] = {NAN, NAN};
    for (size_t a = 0; a < N_ALGS; a++) {
        const char *alg = ALGS[a];
        iso_problem *p = make(ros_fn, 1, 0.5, 0);
        iso_opt_result r;
        rec_reset();
        if (run(p, alg, NULL, &r) == ISO_OK) {
            double err = dist2(r.x, ROS_X, ROS_Y);
            printf("  %-18s %-9s evals %6zu  |x - x*| %.2e  f - f* % .2e  max_violation %.1e\n",
                   alg, iso_opt_outcome_name(r.outcome), r.evaluations, err, r.f - ROS_F,
                   r.max_violation);
            int tight = strcmp(alg, "ipopt") == 0 || strcmp(alg, "nlopt:LD_SLSQP") == 0;
            double tol = tight ? 1e-6 : x_tol(alg);
            tu_close(r.x[0], ROS_X, 0, tol, "Rosenbrock %s: x", alg);
            tu_close(r.x[1], ROS_Y, 0, tol, "Rosenbrock %s: y", alg);
            tu_check(r.max_violation <= 1e-8, "Rosenbrock %s: feasible (%.3g)", alg,
                     r.max_violation);
            tu_check(outcome_ok(alg, &r), "Rosenbrock %s: outcome %s, KKT residual %.3g (%s)", alg,
                     iso_opt_outcome_name(r.outcome), r.kkt_residual, r.reason);
            if (strcmp(alg, "ipopt") == 0) {
                memcpy(xi, r.x, sizeof xi);
                tu_close(r.multipliers[0], ROS_LAMBDA, 0, 1e-5, "Rosenbrock ipopt: multiplier");
            }
            if (strcmp(alg, "nlopt:LD_SLSQP") == 0) memcpy(xs, r.x, sizeof xs);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
    tu_close(xi[0], xs[0], 0, 1e-6, "Rosenbrock: ipopt and SLSQP agree in x");
    tu_close(xi[1], xs[1], 0, 1e-6, "Rosenbrock: ipopt and SLSQP agree in y");
}

static void test_infeasible(void)
{
    printf("problem 3 (infeasible):\n");
    for (size_t a = 0; a < N_ALGS; a++) {
        const char *alg = ALGS[a];
        iso_problem *p = make(infeas_fn, 2, 0, 0);
        iso_opt_settings s;
        iso_opt_settings_default(&s);
        if (strcmp(alg, "nlopt:MLSL") == 0) s.max_evaluations = 4000; /* keep it quick */
        iso_opt_result r;
        rec_reset();
        if (run(p, alg, &s, &r) == ISO_OK) {
            printf("  %-18s %-9s evals %6zu  max_violation %.3g  %s\n", alg,
                   iso_opt_outcome_name(r.outcome), r.evaluations, r.max_violation, r.reason);
            tu_check(r.outcome == ISO_OPT_INFEASIBLE, "infeasible %s: outcome %s (%s)", alg,
                     iso_opt_outcome_name(r.outcome), r.reason);
            tu_check(r.outcome != ISO_OPT_OPTIMAL, "infeasible %s: never optimal", alg);
            tu_check(r.max_violation >= 0.5 - 1e-9, "infeasible %s: max_violation %.3g", alg,
                     r.max_violation);
            tu_check(strstr(r.reason, "infeasible") || strstr(r.reason, "no feasible"),
                     "infeasible %s: the reason says so: %s", alg, r.reason);
            tu_check(r.feasibility_phase_used == 1 && r.feasibility_phase_found == 0 &&
                         r.restarts == 0 && r.feasibility_evaluations > 0 &&
                         strstr(r.reason, "feasibility phase from the last point"),
                     "infeasible %s: only after the feasibility phase failed (used %d, found %d)",
                     alg, r.feasibility_phase_used, r.feasibility_phase_found);
            tu_check(r.max_violation <= 0.5 + 1e-6,
                     "infeasible %s: the least violation found is the true one, 0.5 (%.9g)", alg,
                     r.max_violation);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
}

/* 4. The reported x is the best feasible point among every point COBYLA
 *    evaluated, also when it stops early. */
static void test_cobyla_best_point(void)
{
    const int budgets[] = {8, 12, 16, 20, 25, 30, 40, 50, 60, 80, 120, 2000};
    int differs = 0;
    for (size_t b = 0; b < sizeof budgets / sizeof budgets[0]; b++) {
        iso_problem *p = make(ros_fn, 1, 0.5, 0);
        iso_opt_settings s;
        iso_opt_settings_default(&s);
        s.max_evaluations = budgets[b];
        iso_opt_result r;
        rec_reset();
        if (run(p, "nlopt:LN_COBYLA", &s, &r) == ISO_OK) {
            /* all but the last record (the certification re-evaluation) */
            size_t nb = rec.n_rec - 1, best = SIZE_MAX;
            for (size_t i = 0; i < nb; i++) {
                if (!(rec.g[i][0] <= s.constraint_tol)) continue;
                if (best == SIZE_MAX || rec.f[i] < rec.f[best]) best = i;
            }
            if (tu_check(best != SIZE_MAX, "COBYLA %d: a feasible point was evaluated",
                         budgets[b])) {
                tu_check(memcmp(r.x, rec.x[best], sizeof rec.x[best]) == 0 && r.f == rec.f[best],
                         "COBYLA %d evaluations: reported x (%.9g, %.9g) f %.12g is the best "
                         "feasible evaluated, (%.9g, %.9g) f %.12g",
                         budgets[b], r.x[0], r.x[1], r.f, rec.x[best][0], rec.x[best][1],
                         rec.f[best]);
                tu_check(memcmp(rec.x[rec.n_rec - 1], r.x, sizeof r.x[0] * 2) == 0,
                         "COBYLA %d: the last evaluation re-evaluates the reported point",
                         budgets[b]);
                tu_check(r.outcome != ISO_OPT_INFEASIBLE, "COBYLA %d: outcome %s", budgets[b],
                         iso_opt_outcome_name(r.outcome));
                if (budgets[b] < 2000)
                    tu_check(r.outcome == ISO_OPT_FEASIBLE,
                             "COBYLA %d: stopped on the budget: feasible, not optimal (%s)",
                             budgets[b], r.reason);
                /* The record before the re-evaluation is NLopt's returned point. */
                if (memcmp(rec.x[nb - 1], r.x, sizeof r.x[0] * 2) != 0) differs++;
            }
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
    printf("COBYLA: returned point was not the best feasible one in %d of %zu runs\n", differs,
           sizeof budgets / sizeof budgets[0]);
    tu_check(differs > 0, "COBYLA: the best-point rule made a difference in some run");
}

/* 5. Same seed, same result, bit for bit; another stochastic run in between
 *    must not change it (NLopt's seed is process-wide). */
static void test_determinism(void)
{
    double x1[2], x2[2], x3[2];
    double f1 = NAN, f2 = NAN;
    size_t e1 = 0, e2 = 0;
    iso_opt_settings s;
    iso_opt_settings_default(&s);
    for (int k = 0; k < 3; k++) {
        iso_problem *p = make(qp_fn, 2, 0, 0);
        iso_opt_result r;
        rec_reset();
        s.seed = k == 1 ? 8u : 7u;
        if (run(p, "nlopt:GN_ISRES", &s, &r) == ISO_OK) {
            double *dst = k == 0 ? x1 : k == 1 ? x3 : x2;
            memcpy(dst, r.x, 2 * sizeof *dst);
            if (k == 0) f1 = r.f, e1 = r.evaluations;
            if (k == 2) f2 = r.f, e2 = r.evaluations;
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
    tu_check(memcmp(x1, x2, sizeof x1) == 0 && f1 == f2 && e1 == e2,
             "GN_ISRES seed 7 twice: bit-identical (%.17g %.17g vs %.17g %.17g)", x1[0], x1[1],
             x2[0], x2[1]);
    printf("GN_ISRES seed 7: (%.12f, %.12f); seed 8: (%.12f, %.12f)%s\n", x1[0], x1[1], x3[0],
           x3[1], memcmp(x1, x3, sizeof x1) ? "" : " (identical)");
    /* MLSL and DIRECT-L + polish: deterministic too */
    const char *det[] = {"nlopt:GN_DIRECT_L", "nlopt:MLSL"};
    for (size_t a = 0; a < 2; a++) {
        double xa[2][2] = {{0, 0}, {1, 1}};
        for (int k = 0; k < 2; k++) {
            iso_problem *p = make(ros_fn, 1, 0.5, 0);
            iso_opt_settings t;
            iso_opt_settings_default(&t);
            t.max_evaluations = 3000;
            iso_opt_result r;
            if (run(p, det[a], &t, &r) == ISO_OK) memcpy(xa[k], r.x, sizeof xa[k]);
            iso_opt_result_free(&r);
            iso_problem_destroy(p);
        }
        tu_check(memcmp(xa[0], xa[1], sizeof xa[0]) == 0, "%s twice: bit-identical", det[a]);
    }
}

/* 6. Invalid settings and arguments: a status other than ISO_OK, a message,
 *    no crash, a result that can be freed. */
static void expect_invalid(iso_problem *p, const iso_opt_settings *s, const char *what)
{
    iso_opt_result r;
    char msg[512] = "";
    iso_status st = iso_optimize(p, s, &r, msg, sizeof msg);
    tu_check(st != ISO_OK, "%s: rejected (got %s)", what, iso_status_string(st));
    tu_check(msg[0] != 0, "%s: with a message", what);
    iso_opt_result_free(&r);
}

static void test_invalid(void)
{
    iso_problem *p = make(qp_fn, 2, 0, 0);
    iso_opt_settings d, s;
    iso_opt_settings_default(&d);
    char msg[512];
    tu_check(iso_opt_settings_validate(&d, msg, sizeof msg) == ISO_OK, "defaults validate: %s",
             msg);
    tu_check(strcmp(d.algorithm, "nlopt:LD_SLSQP") == 0 &&
                 strcmp(d.local_algorithm, "nlopt:LD_SLSQP") == 0 && d.xtol_rel == 1e-8 &&
                 d.ftol_rel == 1e-10 && d.constraint_tol == 1e-8 && d.max_evaluations == 0 &&
                 d.max_seconds == 60 && d.seed == 1 && d.population == 0 && d.log == NULL &&
                 d.verbose == 0,
             "defaults as documented");
    tu_check(iso_opt_settings_validate(NULL, msg, sizeof msg) == ISO_ERR_INVALID, "NULL settings");

    s = d;
    snprintf(s.algorithm, sizeof s.algorithm, "nlopt:NOPE");
    expect_invalid(p, &s, "unknown NLopt algorithm");
    tu_check(iso_opt_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "nlopt:NOPE"),
             "validate names the unknown algorithm: %s", msg);
    s = d;
    snprintf(s.algorithm, sizeof s.algorithm, "snopt");
    expect_invalid(p, &s, "unknown optimizer");
    s = d;
    s.algorithm[0] = 0;
    expect_invalid(p, &s, "empty algorithm");
    s = d;
    memset(s.algorithm, 'A', sizeof s.algorithm); /* not NUL-terminated */
    expect_invalid(p, &s, "unterminated algorithm");
    s = d;
    snprintf(s.local_algorithm, sizeof s.local_algorithm, "nlopt:GN_ISRES");
    expect_invalid(p, &s, "global local_algorithm");
    s = d;
    s.xtol_rel = -1;
    expect_invalid(p, &s, "xtol_rel < 0");
    s = d;
    s.ftol_rel = NAN;
    expect_invalid(p, &s, "ftol_rel NaN");
    s = d;
    s.constraint_tol = 0;
    expect_invalid(p, &s, "constraint_tol 0");
    s = d;
    s.max_evaluations = -1;
    expect_invalid(p, &s, "max_evaluations -1");
    s = d;
    s.max_seconds = 0;
    expect_invalid(p, &s, "max_seconds 0");
    s = d;
    s.population = -3;
    expect_invalid(p, &s, "population < 0");

    expect_invalid(NULL, &d, "NULL problem");
    iso_problem *unset = iso_problem_create();
    expect_invalid(unset, &d, "problem not set up");
    iso_problem_destroy(unset);
    tu_check(iso_optimize(p, &d, NULL, msg, sizeof msg) == ISO_ERR_INVALID, "NULL result");

    /* settings NULL = defaults; msg NULL is fine */
    iso_opt_result r;
    tu_check(iso_optimize(p, NULL, &r, NULL, 0) == ISO_OK && r.outcome == ISO_OPT_OPTIMAL,
             "NULL settings run the defaults");
    iso_opt_result_free(&r);
    iso_opt_result_free(&r); /* twice: pointers were reset */
    iso_opt_result z;
    memset(&z, 0, sizeof z);
    iso_opt_result_free(&z);
    iso_opt_result_free(NULL);

    tu_check(strcmp(iso_opt_outcome_name(ISO_OPT_OPTIMAL), "optimal") == 0 &&
                 strcmp(iso_opt_outcome_name(ISO_OPT_FEASIBLE), "feasible") == 0 &&
                 strcmp(iso_opt_outcome_name(ISO_OPT_INFEASIBLE), "infeasible") == 0 &&
                 strcmp(iso_opt_outcome_name(ISO_OPT_FAILED), "failed") == 0,
             "outcome names");
    iso_problem_destroy(p);
}

/* Evaluations that fail (x0 > 4) are skipped, not fatal; m = 0 works. */
static void test_failures_and_unconstrained(void)
{
    const char *algs[] = {"ipopt", "nlopt:LD_SLSQP", "nlopt:GN_DIRECT_L"};
    for (size_t a = 0; a < 3; a++) {
        iso_problem *p = make(qp_fn, 2, 0, 0);
        iso_opt_result r;
        rec_reset();
        rec.fail_above = 1;
        if (run(p, algs[a], NULL, &r) == ISO_OK) {
            tu_check(r.outcome == ISO_OPT_OPTIMAL, "failing region, %s: outcome %s (%s)", algs[a],
                     iso_opt_outcome_name(r.outcome), r.reason);
            tu_close(dist2(r.x, 1.5, 0.5), 0, 0, 1e-4, "failing region, %s: x", algs[a]);
            if (strcmp(algs[a], "nlopt:GN_DIRECT_L") == 0)
                tu_check(strstr(r.reason, "failed") != NULL,
                         "failing region, DIRECT samples x0 > 4 and says so: %s", r.reason);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
    rec_reset();
    for (size_t a = 0; a < N_ALGS; a++) {
        iso_problem *p = make(free_fn, 0, 0, 0);
        iso_opt_result r;
        if (run(p, ALGS[a], NULL, &r) == ISO_OK) {
            tu_check(r.outcome == ISO_OPT_OPTIMAL ||
                         (is_stochastic(ALGS[a]) && r.outcome == ISO_OPT_FEASIBLE),
                     "m = 0, %s: outcome %s (%s)", ALGS[a], iso_opt_outcome_name(r.outcome),
                     r.reason);
            tu_close(dist2(r.x, 1, -2), 0, 0, x_tol(ALGS[a]), "m = 0, %s: x", ALGS[a]);
            tu_check(r.m == 0 && r.max_violation == 0, "m = 0, %s: no violation", ALGS[a]);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
}

static char *slurp(FILE *f)
{
    fflush(f);
    long len = ftell(f);
    if (len < 0) return NULL;
    char *s = calloc((size_t)len + 1, 1);
    rewind(f);
    if (s && fread(s, 1, (size_t)len, f) != (size_t)len) s[0] = 0;
    return s;
}

/* 8. Nothing on stdout, at file-descriptor level (Ipopt's C++ journal and
 *    MUMPS's Fortran units included); progress goes to settings.log. An
 *    ipopt.opt in the working directory is not read. */
static void test_quiet(void)
{
    char dir[] = "/tmp/isotune-opt-XXXXXX";
    char cwd[4096];
    if (!tu_check(mkdtemp(dir) != NULL && getcwd(cwd, sizeof cwd) != NULL, "temporary directory"))
        return;
    char path[4200];
    snprintf(path, sizeof path, "%s/stdout.txt", dir);
    int fd = open(path, O_CREAT | O_RDWR | O_TRUNC, 0600);
    FILE *log_q = tmpfile(), *log_v = tmpfile(), *log_n = tmpfile();
    if (!tu_check(fd >= 0 && log_q && log_v && log_n, "temporary files")) return;
    /* a hostile option file where Ipopt would look for it */
    int chdir_ok = chdir(dir) == 0;
    FILE *opt = fopen("ipopt.opt", "w");
    if (opt) {
        fputs("max_iter 1\nprint_level 12\noutput_file ipopt_out.txt\n", opt);
        fclose(opt);
    }

    fflush(stdout);
    int saved = dup(1);
    dup2(fd, 1);

    iso_opt_result r[6];
    iso_status st[6];
    iso_opt_settings s;
    iso_opt_settings_default(&s);
    const char *alg[6] = {"ipopt", "ipopt", "ipopt", "nlopt:LD_SLSQP", "nlopt:LN_COBYLA",
                          "nlopt:GN_DIRECT_L"};
    for (int k = 0; k < 6; k++) {
        iso_problem *p = k == 2 ? make(infeas_fn, 2, 0, 0) : make(qp_fn, 2, 0, 0);
        snprintf(s.algorithm, sizeof s.algorithm, "%s", alg[k]);
        s.log = k == 0 ? NULL : k == 1 ? log_v : k == 2 ? log_q : log_n;
        s.verbose = k == 1;
        char msg[512];
        st[k] = iso_optimize(p, &s, &r[k], msg, sizeof msg);
        iso_problem_destroy(p);
    }

    fflush(stdout);
    dup2(saved, 1);
    close(saved);

    struct stat sb;
    tu_check(fstat(fd, &sb) == 0 && sb.st_size == 0, "stdout stays empty (%lld bytes)",
             (long long)sb.st_size);
    if (sb.st_size > 0) {
        char buf[400] = "";
        ssize_t got = pread(fd, buf, sizeof buf - 1, 0);
        if (got > 0) buf[got] = 0;
        printf("stdout had: %s\n", buf);
    }
    close(fd);
    for (int k = 0; k < 6; k++)
        tu_check(st[k] == ISO_OK, "quiet run %d (%s): status %s", k, alg[k],
                 iso_status_string(st[k]));
    tu_check(st[0] == ISO_OK && r[0].outcome == ISO_OPT_OPTIMAL && r[0].evaluations > 3 &&
                 dist2(r[0].x, 1.5, 0.5) < 1e-6,
             "./ipopt.opt (max_iter 1) is ignored: %s", r[0].reason);
    tu_check(access("ipopt_out.txt", F_OK) != 0, "no ipopt_out.txt written");
    tu_check(st[2] == ISO_OK && r[2].outcome == ISO_OPT_INFEASIBLE, "quiet infeasible ipopt");
    char *tv = slurp(log_v), *tq = slurp(log_q), *tn = slurp(log_n);
    tu_check(tv && strstr(tv, "iter ") && strstr(tv, "EXIT:"),
             "verbose: Ipopt's own output (print level 5) and our lines in the log");
    tu_check(tq && strstr(tq, "iter ") && strstr(tq, "max(g)") && !strstr(tq, "EXIT:"),
             "log without verbose: progress lines only");
    tu_check(tn && strstr(tn, "iter ") && strstr(tn, "evals") && strstr(tn, "LD_SLSQP") &&
                 strstr(tn, "LN_COBYLA") && strstr(tn, "polish"),
             "NLopt progress lines");
    free(tv);
    free(tq);
    free(tn);
    fclose(log_v);
    fclose(log_q);
    fclose(log_n);
    for (int k = 0; k < 6; k++) iso_opt_result_free(&r[k]);
    unlink("ipopt.opt");
    unlink("ipopt_out.txt");
    unlink(path);
    if (chdir_ok && chdir(cwd) != 0) tu_check(0, "chdir back");
    rmdir(dir);
}


/* 9. A nonconvex constraint and an infeasible start: min (x-0.2)^2 +
 *    (y-0.1)^2 outside the unit circle, g = 1 - x^2 - y^2 <= 0, from
 *    (0.01, 0), where the linearised constraint asks for dx >= 49.995, beyond
 *    the bounds. The optimum is the circle's point towards (0.2, 0.1):
 *    (2, 1)/sqrt(5), f = (1 - sqrt(0.05))^2. */
static int circle_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    *f = (x[0] - 0.2) * (x[0] - 0.2) + (x[1] - 0.1) * (x[1] - 0.1);
    if (grad) {
        grad[0] = 2 * (x[0] - 0.2);
        grad[1] = 2 * (x[1] - 0.1);
    }
    if (g) g[0] = 1 - x[0] * x[0] - x[1] * x[1];
    if (jac) {
        jac[0] = -2 * x[0];
        jac[1] = -2 * x[1];
    }
    record(x, *f, g, 1, grad != NULL);
    return 0;
}

static void test_circle(void)
{
    const double cx = 2 / sqrt(5.0), cy = 1 / sqrt(5.0);
    const double cf = (1 - sqrt(0.05)) * (1 - sqrt(0.05));
    printf("problem 9 (outside the unit circle from (0.01, 0), optimum (%.9f, %.9f)):\n", cx, cy);
    for (size_t a = 0; a < N_ALGS; a++) {
        iso_problem *p = make(circle_fn, 1, 0.01, 0);
        iso_opt_result r;
        rec_reset();
        if (run(p, ALGS[a], NULL, &r) == ISO_OK) {
            printf("  %-18s %-9s evals %6zu  |x - x*| %.2e  phase %d/%d restarts %zu\n", ALGS[a],
                   iso_opt_outcome_name(r.outcome), r.evaluations, dist2(r.x, cx, cy),
                   r.feasibility_phase_used, r.feasibility_phase_found, r.restarts);
            tu_check(r.outcome == ISO_OPT_OPTIMAL || r.outcome == ISO_OPT_FEASIBLE,
                     "circle, %s: outcome %s (%s)", ALGS[a], iso_opt_outcome_name(r.outcome),
                     r.reason);
            /* COBYLA stops on its trust radius: 9e-5 from this optimum */
            double tol = strcmp(ALGS[a], "nlopt:LN_COBYLA") == 0 ? 2e-4 : x_tol(ALGS[a]);
            tu_close(dist2(r.x, cx, cy), 0, 0, tol, "circle, %s: x", ALGS[a]);
            tu_close(r.f, cf, tol, 0, "circle, %s: f", ALGS[a]);
            tu_check(r.evaluations == rec.n_calls, "circle, %s: evaluations %zu = calls %zu",
                     ALGS[a], r.evaluations, rec.n_calls);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
}

/* 10. The bundled UH-60-class problems (issue 7, "a false infeasible"): the
 *     default SLSQP called them infeasible while ipopt and DIRECT-L (and,
 *     on the first, MMA) found the optimum. Every algorithm listed now
 *     reaches ipopt's optimum within 1e-6 relative. */
static iso_problem *load_problem(const char *rel, iso_spec **spec)
{
    *spec = iso_spec_create();
    iso_problem *p = iso_problem_create();
    if (!tu_check(iso_spec_load_file(*spec, tu_path(rel), NULL) == ISO_OK, "%s: %s", rel,
                  iso_spec_message(*spec)) ||
        !tu_check(iso_problem_setup(p, *spec) == ISO_OK, "%s: setup: %s", rel,
                  iso_problem_message(p))) {
        iso_problem_destroy(p);
        iso_spec_destroy(*spec);
        *spec = NULL;
        return NULL;
    }
    return p;
}

typedef struct {
    const char *rel;
    double weight_lb;     /* ipopt's optimum */
    int slsqp_stalls;     /* SLSQP stalls at the start point */
    double viol_before;   /* SLSQP's max violation without the phase */
    size_t evals_before;  /* ... and its evaluations */
} uh60_case;

static void check_uh60(const uh60_case *uc)
{
    const double LBF = 4.4482216152605;
    const char *algs[] = {"ipopt", "nlopt:LD_MMA", "nlopt:GN_DIRECT_L", "nlopt:LD_SLSQP",
                          "nlopt:AUGLAG", "nlopt:LN_COBYLA"};
    double f_ref = NAN, x_ref[4] = {0};
    printf("problem 10 (%s):\n", uc->rel);
    for (size_t a = 0; a < sizeof algs / sizeof algs[0]; a++) {
        iso_spec *spec;
        iso_problem *p = load_problem(uc->rel, &spec);
        if (!p) return;
        size_t n = iso_problem_n_vars(p);
        if (!tu_check(n == 4, "%s: 4 variables (%zu)", uc->rel, n)) return;
        iso_opt_settings s;
        iso_spec_optimizer_settings(spec, &s); /* no optimizer section: the defaults */
        iso_opt_result r;
        if (run(p, algs[a], &s, &r) == ISO_OK) {
            double f;
            iso_problem_eval(p, r.x, &f, NULL, NULL, NULL);
            double W = iso_problem_objective_si(p) / LBF;
            printf("  %-18s %-9s evals %5zu (phase %zu, restarts %zu)  f %.12f  %.4f lb%s\n",
                   algs[a], iso_opt_outcome_name(r.outcome), r.evaluations,
                   r.feasibility_evaluations, r.restarts, r.f, W, r.stalled ? "  stalled" : "");
            int cobyla = strcmp(algs[a], "nlopt:LN_COBYLA") == 0;
            tu_check(r.outcome != ISO_OPT_INFEASIBLE && r.outcome != ISO_OPT_FAILED,
                     "%s %s: never infeasible: %s (%s)", uc->rel, algs[a],
                     iso_opt_outcome_name(r.outcome), r.reason);
            tu_check(r.max_violation <= s.constraint_tol, "%s %s: feasible (%.3g)", uc->rel,
                     algs[a], r.max_violation);
            if (cobyla) { /* on the first problem it has no budget left for the restart */
                iso_opt_result_free(&r);
                iso_problem_destroy(p);
                iso_spec_destroy(spec);
                continue;
            }
            tu_check(r.outcome == ISO_OPT_OPTIMAL, "%s %s: outcome %s (%s)", uc->rel, algs[a],
                     iso_opt_outcome_name(r.outcome), r.reason);
            tu_close(W, uc->weight_lb, 0, 5e-4, "%s %s: isolator weight, lb", uc->rel, algs[a]);
            if (a == 0) {
                f_ref = r.f;
                memcpy(x_ref, r.x, n * sizeof *x_ref);
            } else {
            {
                /* MMA reports the best feasible point it saw, a little inside
                 * (3e-6 on the second problem): its own iterates end
                 * infeasible by more than constraint_tol. */
                double rel = strcmp(algs[a], "nlopt:LD_MMA") == 0 ? 1e-5 : 1e-6;
                tu_close(r.f, f_ref, rel, 0, "%s %s: f against ipopt's", uc->rel, algs[a]);
            }
                for (size_t k = 0; k < n; k++)
                    tu_close(r.x[k], x_ref[k], 0, 1e-5, "%s %s: x[%zu] against ipopt's", uc->rel,
                             algs[a], k);
            }
            if (strcmp(algs[a], "nlopt:LD_SLSQP") == 0)
                tu_check(r.feasibility_phase_used && r.feasibility_phase_found &&
                             r.restarts == 1 && r.stalled == uc->slsqp_stalls &&
                             (!uc->slsqp_stalls || strstr(r.reason, "stalled at the start point")),
                         "%s SLSQP: through the feasibility phase and a restart, stalled %d (%s)",
                         uc->rel, r.stalled, r.reason);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
        iso_spec_destroy(spec);
    }
    /* Without the phase, SLSQP repeats the false "infeasible" (the figures of
     * the reproduction); with it, two runs are bit-identical. */
    double xs[2][4] = {{0}}, fs[2] = {NAN, NAN};
    size_t es[2] = {0, 1};
    for (int k = 0; k < 3; k++) {
        iso_spec *spec;
        iso_problem *p = load_problem(uc->rel, &spec);
        if (!p) return;
        iso_opt_settings s;
        iso_spec_optimizer_settings(spec, &s);
        s.feasibility_phase = k == 2 ? 0 : 1;
        iso_opt_result r;
        if (run(p, "nlopt:LD_SLSQP", &s, &r) == ISO_OK) {
            if (k < 2) {
                memcpy(xs[k], r.x, 4 * sizeof *r.x);
                fs[k] = r.f;
                es[k] = r.evaluations;
            } else {
                printf("  SLSQP without the phase: %s, %zu evaluations, max violation %.4g%s\n",
                       iso_opt_outcome_name(r.outcome), r.evaluations, r.max_violation,
                       r.stalled ? ", stalled at the start" : "");
                tu_check(r.outcome == ISO_OPT_INFEASIBLE && r.feasibility_phase_used == 0,
                         "%s SLSQP without the phase: infeasible as before (%s)", uc->rel,
                         iso_opt_outcome_name(r.outcome));
                tu_close(r.max_violation, uc->viol_before, 0.01, 0,
                         "%s SLSQP without the phase: max violation", uc->rel);
                tu_check(r.evaluations == uc->evals_before && r.stalled == uc->slsqp_stalls,
                         "%s SLSQP without the phase: %zu evaluations (expected %zu), stalled %d",
                         uc->rel, r.evaluations, uc->evals_before, r.stalled);
            }
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
        iso_spec_destroy(spec);
    }
    tu_check(memcmp(xs[0], xs[1], sizeof xs[0]) == 0 && fs[0] == fs[1] && es[0] == es[1],
             "%s SLSQP twice: bit-identical (f %.17g vs %.17g, %zu vs %zu evaluations)", uc->rel,
             fs[0], fs[1], es[0], es[1]);
}

static void test_uh60class(void)
{
    const uh60_case cases[] = {
        {"problems/uh60class/tune-uh60class.yaml", 18.146, 0, 0.0287, 11},
        {"problems/uh60class/tune-uh60class-log.yaml", 10.500, 1, 0.167, 10},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) check_uh60(&cases[i]);
}

/* 10b. A stall at the start: min x^2 + y^2 s.t. 1 - x^3 <= 0, x^3 - 8 <= 0,
 *     from (0, 0), where both constraint gradients vanish. SLSQP stops there
 *     after one evaluation (NLOPT_ROUNDOFF_LIMITED), MMA too (ftol); the
 *     violation is stationary there as well (without the phase both are
 *     "infeasible", SLSQP's breakdown included), so both local starts of the
 *     phase fail and its DIRECT-L stage finds the feasible band 1 <= x <= 2;
 *     the restart reaches the optimum (1, 0), f = 1. */
static int band_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    *f = x[0] * x[0] + x[1] * x[1];
    if (grad) {
        grad[0] = 2 * x[0];
        grad[1] = 2 * x[1];
    }
    double x3 = x[0] * x[0] * x[0];
    if (g) {
        g[0] = 1 - x3;
        g[1] = x3 - 8;
    }
    if (jac) {
        jac[0] = -3 * x[0] * x[0], jac[1] = 0;
        jac[2] = 3 * x[0] * x[0], jac[3] = 0;
    }
    record(x, *f, g, 2, grad != NULL);
    return 0;
}

static void test_stall(void)
{
    const char *algs[] = {"nlopt:LD_SLSQP", "nlopt:LD_MMA"};
    printf("problem 10b (stall at the start, optimum (1, 0)):\n");
    for (size_t a = 0; a < 2; a++)
        for (int phase = 0; phase < 2; phase++) {
            iso_problem *p = make(band_fn, 2, 0, 0);
            iso_opt_settings s;
            iso_opt_settings_default(&s);
            s.feasibility_phase = phase;
            iso_opt_result r;
            rec_reset();
            if (run(p, algs[a], &s, &r) == ISO_OK) {
                printf("  %-15s phase %d: %-10s evals %5zu (phase %zu)  x (%.9f, %.9f)\n",
                       algs[a], phase, iso_opt_outcome_name(r.outcome), r.evaluations,
                       r.feasibility_evaluations, r.x[0], r.x[1]);
                tu_check(r.stalled == 1 && strstr(r.reason, "stalled at the start point"),
                         "stall %s, phase %d: reported as a stall (stalled %d): %s", algs[a],
                         phase, r.stalled, r.reason);
                if (!phase) {
                    /* before the phase: "infeasible" for both (SLSQP's
                     * roundoff-limited stop was "failed", MMA's ftol stop
                     * "infeasible", at the same point): the violation is
                     * stationary at the start, so SLSQP's breakdown
                     * establishes infeasibility to first order too. */
                    tu_check(r.outcome == ISO_OPT_INFEASIBLE &&
                                 (a == 1 || strstr(r.reason, "violation is stationary (residual 0 <= kkt_tol")),
                             "stall %s, no phase: outcome %s, infeasible (%s)", algs[a],
                             iso_opt_outcome_name(r.outcome), r.reason);
                    tu_check(r.x[0] == 0 && r.x[1] == 0 && r.evaluations == 2,
                             "stall %s, no phase: x is the start, 2 evaluations (%zu)", algs[a],
                             r.evaluations);
                } else {
                    tu_check(r.outcome == ISO_OPT_OPTIMAL, "stall %s: outcome %s (%s)", algs[a],
                             iso_opt_outcome_name(r.outcome), r.reason);
                    tu_check(r.feasibility_phase_used && r.feasibility_phase_found &&
                                 r.restarts == 1 && strstr(r.reason, "DIRECT-L") &&
                                 strstr(r.reason, "restart"),
                             "stall %s: found by the phase's DIRECT-L stage, restarted: %s",
                             algs[a], r.reason);
                    tu_close(r.x[0], 1, 0, 1e-6, "stall %s: x", algs[a]);
                    tu_close(r.x[1], 0, 0, 1e-6, "stall %s: y", algs[a]);
                    tu_close(r.f, 1, 1e-6, 0, "stall %s: f", algs[a]);
                    tu_check(r.evaluations == rec.n_calls,
                             "stall %s: evaluations %zu = callback calls %zu", algs[a],
                             r.evaluations, rec.n_calls);
                }
            }
            iso_opt_result_free(&r);
            iso_problem_destroy(p);
        }
}

/* 10c. restart_after_phase = 0: the phase's feasible point is reported as
 *      "feasible", without the restart. */
static void test_no_restart(void)
{
    iso_problem *p = make(band_fn, 2, 0, 0);
    iso_opt_settings s;
    iso_opt_settings_default(&s);
    s.restart_after_phase = 0;
    iso_opt_result r;
    rec_reset();
    if (run(p, "nlopt:LD_SLSQP", &s, &r) == ISO_OK) {
        double x3 = r.x[0] * r.x[0] * r.x[0];
        tu_check(r.outcome == ISO_OPT_FEASIBLE && r.restarts == 0 && r.feasibility_phase_found,
                 "no restart: feasible, restarts %zu (%s)", r.restarts, r.reason);
        tu_check(x3 >= 1 - 1e-8 && x3 <= 8 + 1e-8 && !strstr(r.reason, "restart"),
                 "no restart: the phase's point (x^3 = %.9g) is feasible", x3);
    }
    iso_opt_result_free(&r);
    iso_problem_destroy(p);
}

/* 11. The settings of the feasibility phase and the layer's thresholds are
 *     validated. */
static void test_new_settings(void)
{
    iso_opt_settings d, s;
    iso_opt_settings_default(&d);
    char msg[512];
    tu_check(d.global_max_evaluations == 20000 && d.polish_fraction == 0.1 &&
                 d.penalty_rho == 1e6 && d.global_log_every == 100 && d.ipopt_tol == 1e-8 &&
                 d.feasibility_phase == 1 && d.feasibility_max_evaluations == 500 &&
                 d.feasibility_global_evaluations == 2000 &&
                 d.feasibility_margin == 1e-4 && d.stall_evaluations == 10 && d.restart_after_phase == 1,
             "new defaults as documented");
    struct {
        const char *name;
        void (*set)(iso_opt_settings *);
    } bad[] = {
        {"global_max_evaluations", NULL}, {"polish_fraction", NULL},  {"penalty_rho", NULL},
        {"global_log_every", NULL},       {"ipopt_tol", NULL},        {"feasibility_phase", NULL},
        {"feasibility_max_evaluations", NULL}, {"feasibility_margin", NULL},
        {"stall_evaluations", NULL},      {"restart_after_phase", NULL},
        {"feasibility_global_evaluations", NULL},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        s = d;
        switch (i) {
        case 0: s.global_max_evaluations = 0; break;
        case 1: s.polish_fraction = 1; break;
        case 2: s.penalty_rho = 0; break;
        case 3: s.global_log_every = 0; break;
        case 4: s.ipopt_tol = NAN; break;
        case 5: s.feasibility_phase = 2; break;
        case 6: s.feasibility_max_evaluations = 0; break;
        case 7: s.feasibility_margin = -1e-3; break;
        case 8: s.stall_evaluations = -1; break;
        case 9: s.restart_after_phase = 2; break;
        case 10: s.feasibility_global_evaluations = -1; break;
        }
        iso_status st = iso_opt_settings_validate(&s, msg, sizeof msg);
        tu_check(st == ISO_ERR_INVALID && strstr(msg, bad[i].name), "%s out of range: %s (%s)",
                 bad[i].name, iso_status_string(st), msg);
    }
    s = d;
    s.feasibility_margin = 0;
    s.stall_evaluations = 0;
    s.restart_after_phase = 0;
    s.feasibility_phase = 0;
    s.feasibility_global_evaluations = 0;
    tu_check(iso_opt_settings_validate(&s, msg, sizeof msg) == ISO_OK && msg[0] == 0,
             "zero margin, stall count, restart, phase and global stage are valid: %s", msg);
}

/* 13. algorithm "multistart" (issue 9). */

/* Two local minima on [-2, 2]^2: f = (x^2 - 1)^2 + y^2 + 0.1 x, the lower one
 * near x = -1; g = x + y - 3 <= 0 never active. From (1, 0.5) SLSQP ends at
 * the upper one. Minima: 4 x (x^2 - 1) + 0.1 = 0, y = 0. */
static int wells_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    double a = x[0] * x[0] - 1;
    *f = a * a + x[1] * x[1] + 0.1 * x[0];
    if (grad) {
        grad[0] = 4 * x[0] * a + 0.1;
        grad[1] = 2 * x[1];
    }
    if (g) g[0] = x[0] + x[1] - 3;
    if (jac) jac[0] = jac[1] = 1;
    return 0;
}

static double wells_root(double x)
{
    for (int i = 0; i < 60; i++) x -= (4 * x * (x * x - 1) + 0.1) / (12 * x * x - 4);
    return x;
}

static int same_result(const iso_opt_result *a, const iso_opt_result *b)
{
    if (a->n != b->n || a->starts != b->starts || a->n_optima != b->n_optima ||
        a->evaluations != b->evaluations || memcmp(&a->f, &b->f, sizeof a->f) ||
        memcmp(a->x, b->x, a->n * sizeof *a->x) || a->outcome != b->outcome ||
        strcmp(a->reason, b->reason))
        return 0;
    for (size_t j = 0; j < a->n_optima; j++)
        if (memcmp(a->optima[j].x, b->optima[j].x, a->n * sizeof *a->x) ||
            memcmp(&a->optima[j].f, &b->optima[j].f, sizeof a->optima[j].f) ||
            a->optima[j].count != b->optima[j].count ||
            a->optima[j].first_start != b->optima[j].first_start)
            return 0;
    return 1;
}

static void test_halton(void)
{
    unsigned pr[4] = {2, 3, 5, 7};
    /* Points 1 .. b^k of dimension d fall one in each interval of width
     * b^-k: the digit maps are bijections, and index b^k has index 0's
     * low digits. */
    int ok = 1;
    double u[4];
    for (int d = 0; d < 4; d++) {
        unsigned b = pr[d], bk = b == 2 ? 64 : b == 3 ? 27 : b == 5 ? 25 : 49;
        int seen[64] = {0};
        for (uint64_t i = 1; i <= bk; i++) {
            opt_halton(7, pr, 4, i, u);
            if (!(u[d] >= 0 && u[d] < 1)) ok = 0;
            int cell = (int)(u[d] * bk);
            if (cell >= 0 && cell < (int)bk) seen[cell]++;
        }
        for (unsigned c = 0; c < bk; c++) ok = ok && seen[c] == 1;
    }
    tu_check(ok, "scrambled Halton: points 1..b^k stratify each of the first 4 dimensions");
    double a[4], b2[4], c[4];
    opt_halton(1, pr, 4, 5, a);
    opt_halton(1, pr, 4, 5, b2);
    opt_halton(2, pr, 4, 5, c);
    tu_check(memcmp(a, b2, sizeof a) == 0, "scrambled Halton: same seed, same point");
    tu_check(memcmp(a, c, sizeof a) != 0, "scrambled Halton: another seed, another point");
}

/* A kink below a smooth well: f = min(|x + 1|, (x - 1)^2 + 0.01) + y^2 on
 * [-2, 2]^2. The kink's minimum f = 0 at (-1, 0) has no zero gradient (the
 * KKT check fails there: "feasible"); the smooth well's f = 0.01 at (1, 0)
 * is a certified optimum. g = x + y - 3 <= 0 never active. */
static int kink_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    double a = fabs(x[0] + 1), b = (x[0] - 1) * (x[0] - 1) + 0.01;
    *f = fmin(a, b) + x[1] * x[1];
    if (grad) {
        grad[0] = a <= b ? (x[0] + 1 < 0 ? -1.0 : 1.0) : 2 * (x[0] - 1);
        grad[1] = 2 * x[1];
    }
    if (g) g[0] = x[0] + x[1] - 3;
    if (jac) jac[0] = jac[1] = 1;
    return 0;
}

/* The best optimum is not certified and a worse one is: the reason names the
 * certified one (it ended "feasible" with no word of it). */
static void test_multistart_uncertified_best(void)
{
    printf("multistart, the best uncertified:\n");
    double lo[2] = {-2, -2}, hi[2] = {2, 2}, x0[2] = {1.5, 0.5};
    iso_problem *p = iso_problem_create();
    tu_check(iso_problem_setup_callback(p, 2, 1, lo, hi, x0, kink_fn, NULL) == ISO_OK, "setup");
    iso_opt_settings s;
    iso_opt_settings_default(&s);
    s.multistart_stall_starts = 6;
    iso_opt_result r;
    run(p, "multistart", &s, &r);
    size_t cert = r.n_optima;
    for (size_t j = 0; j < r.n_optima && cert == r.n_optima; j++)
        if (r.optima[j].outcome == ISO_OPT_OPTIMAL) cert = j;
    tu_check(r.n_optima >= 2 && r.optima[0].outcome == ISO_OPT_FEASIBLE, "the best (the kink) is not certified: %zu optima, %s",
             r.n_optima, r.n_optima ? iso_opt_outcome_name(r.optima[0].outcome) : "-");
    tu_check(r.outcome == ISO_OPT_FEASIBLE, "the run: feasible (%s)", iso_opt_outcome_name(r.outcome));
    tu_check(r.n_optima > 0 && fabs(r.optima[0].x[0] + 1) < 1e-3, "the best at the kink, x = %g",
             r.n_optima ? r.optima[0].x[0] : NAN);
    tu_check(cert < r.n_optima, "a certified optimum is among the optima");
    if (cert < r.n_optima) {
        tu_close(r.optima[cert].x[0], 1, 0, 1e-5, "the certified optimum: the smooth well, x");
        tu_close(r.optima[cert].f, 0.01, 0, 1e-9, "the certified optimum: f");
        char want[128];
        snprintf(want, sizeof want, "; best certified: optima[%zu], scaled objective 0.01 (the best ", cert);
        tu_check(strstr(r.reason, want) != NULL,
                 "the reason names the certified optimum: %s", r.reason);
    }
    iso_opt_result_free(&r);
    iso_problem_destroy(p);
}

static void test_multistart_wells(void)
{
    printf("multistart on two wells:\n");
    double lo[2] = {-2, -2}, hi[2] = {2, 2}, x0[2] = {1, 0.5};
    iso_problem *p = iso_problem_create();
    tu_check(iso_problem_setup_callback(p, 2, 1, lo, hi, x0, wells_fn, NULL) == ISO_OK, "setup");
    double xl = wells_root(-1), xu = wells_root(1);
    double fl = (xl * xl - 1) * (xl * xl - 1) + 0.1 * xl, fu = (xu * xu - 1) * (xu * xu - 1) + 0.1 * xu;
    iso_opt_result r1, r2, rs;
    run(p, "nlopt:LD_SLSQP", NULL, &rs);
    tu_close(rs.x[0], xu, 0, 1e-5, "SLSQP from (1, 0.5) ends in the upper well, x");
    iso_opt_settings s;
    iso_opt_settings_default(&s);
    s.multistart_stall_starts = 10;
    run(p, "multistart", &s, &r1);
    run(p, "multistart", &s, &r2);
    tu_check(r1.outcome == ISO_OPT_OPTIMAL, "multistart: optimal (%s)", iso_opt_outcome_name(r1.outcome));
    tu_close(r1.x[0], xl, 0, 1e-5, "multistart: the lower well, x");
    tu_close(r1.x[1], 0, 0, 1e-5, "multistart: the lower well, y");
    tu_close(r1.f, fl, 0, 1e-10, "multistart: the lower well, f");
    tu_check(r1.n_optima == 2 && r1.n_values == 2, "two distinct optima (%zu), two values (%zu)", r1.n_optima,
             r1.n_values);
    if (r1.n_optima == 2) {
        tu_close(r1.optima[1].f, fu, 0, 1e-10, "the second optimum: the upper well, f");
        tu_check(r1.optima[1].first_start == 0, "the upper well is start 0's (%zu)", r1.optima[1].first_start);
        tu_check(r1.optima[0].count + r1.optima[1].count + r1.starts_infeasible == r1.starts,
                 "counts add up to the starts: %zu + %zu + %zu vs %zu", r1.optima[0].count, r1.optima[1].count,
                 r1.starts_infeasible, r1.starts);
        tu_check(memcmp(r1.optima[0].x, r1.x, 2 * sizeof *r1.x) == 0, "the reported x is optima[0]");
        tu_check(r1.optima[0].kkt_residual <= 1e-6 && r1.optima[1].kkt_residual <= 1e-6 && r1.optima_not_kkt == 0,
                 "both wells are KKT points: residuals %.3g, %.3g", r1.optima[0].kkt_residual,
                 r1.optima[1].kkt_residual);
    }
    /* The stopping rule: the lower well is found by some start k; then
     * exactly stall_starts more starts without a better one. */
    size_t kbest = r1.n_optima ? r1.optima[0].first_start : 0;
    tu_check(r1.starts == kbest + 11 && strstr(r1.stop_rule, "last 10 starts"),
             "stopped %zu starts after start %zu (expected 10 more): %s", r1.starts - kbest - 1, kbest,
             r1.stop_rule);
    tu_check(same_result(&r1, &r2), "multistart: two runs bit-identical");
    /* All starts when the stall rule is off. */
    iso_opt_result r3;
    s.multistart_stall_starts = 0;
    s.multistart_max_starts = 7;
    run(p, "multistart", &s, &r3);
    tu_check(r3.starts == 7 && strstr(r3.stop_rule, "(7) reached"), "stall rule off: all 7 starts (%zu, %s)",
             r3.starts, r3.stop_rule);
    iso_opt_result_free(&r3);
    /* The start is not changed by the run. */
    double xs[2];
    iso_problem_start(p, xs);
    tu_check(xs[0] == 1 && xs[1] == 0.5, "the problem's start is unchanged");
    iso_opt_result_free(&r1);
    iso_opt_result_free(&r2);
    iso_opt_result_free(&rs);
    iso_problem_destroy(p);
    /* Infinite bounds: could not run. */
    double hinf[2] = {INFINITY, 2};
    p = iso_problem_create();
    tu_check(iso_problem_setup_callback(p, 2, 1, lo, hinf, x0, wells_fn, NULL) == ISO_OK, "setup");
    iso_opt_settings_default(&s);
    snprintf(s.algorithm, sizeof s.algorithm, "multistart");
    char msg[256];
    iso_status st = iso_optimize(p, &s, &r1, msg, sizeof msg);
    tu_check(st == ISO_ERR_INVALID && strstr(msg, "finite bounds"), "multistart with an infinite bound: %s (%s)",
             iso_status_string(st), msg);
    iso_opt_result_free(&r1);
    iso_problem_destroy(p);
}

static void test_multistart_settings(void)
{
    iso_opt_settings d, s;
    iso_opt_settings_default(&d);
    char msg[512];
    tu_check(d.multistart_max_starts == 64 && d.multistart_stall_starts == 20 && d.multistart_x_tol == 1e-3 &&
                 d.multistart_f_tol == 1e-6 && d.multistart_kkt_tol == 1e-6,
             "multistart defaults as documented");
    for (int i = 0; i < 8; i++) {
        s = d;
        const char *name = "multistart_max_starts";
        switch (i) {
        case 0: s.multistart_max_starts = 0; break;
        case 1: s.multistart_stall_starts = -1; name = "multistart_stall_starts"; break;
        case 2: s.multistart_x_tol = 0; name = "multistart_x_tol"; break;
        case 3: s.multistart_x_tol = 1; name = "multistart_x_tol"; break;
        case 4: s.multistart_f_tol = NAN; name = "multistart_f_tol"; break;
        case 5: s.multistart_f_tol = -1e-6; name = "multistart_f_tol"; break;
        case 7: s.multistart_kkt_tol = 0; name = "multistart_kkt_tol"; break;
        case 6:
            snprintf(s.algorithm, sizeof s.algorithm, "multistart");
            snprintf(s.local_algorithm, sizeof s.local_algorithm, "multistart");
            name = "local_algorithm";
            break;
        }
        iso_status st = iso_opt_settings_validate(&s, msg, sizeof msg);
        tu_check(st == ISO_ERR_INVALID && strstr(msg, name), "%s out of range: %s (%s)", name,
                 iso_status_string(st), msg);
    }
    s = d;
    snprintf(s.algorithm, sizeof s.algorithm, "multistart");
    s.multistart_stall_starts = 0;
    s.multistart_max_starts = 1;
    tu_check(iso_opt_settings_validate(&s, msg, sizeof msg) == ISO_OK, "multistart, 1 start, no stall rule: %s",
             msg);
    /* The spec keys. */
    const char *yaml_bad = "multistart_max_starts: 0", *yaml_good = "multistart_max_starts: 5, "
                                                                   "multistart_stall_starts: 2, multistart_x_tol: "
                                                                   "0.01, multistart_f_tol: 1e-5, "
                                                                   "multistart_kkt_tol: 1e-4";
    for (int k = 0; k < 2; k++) {
        FILE *f = fopen(tu_path("problems/kaman1968/tune-case04.yaml"), "rb");
        if (f) fseek(f, 0, SEEK_END); /* slurp reads up to the current position */
        char *text = f ? slurp(f) : NULL;
        if (f) fclose(f);
        if (!tu_check(text != NULL, "read tune-case04")) return;
        char *at = strstr(text, "optimizer:");
        size_t len = at ? (size_t)(at - text) : strlen(text);
        char buf[16384];
        snprintf(buf, sizeof buf, "%.*soptimizer: {algorithm: multistart, %s}\n", (int)len, text,
                 k ? yaml_good : yaml_bad);
        iso_spec *sp = iso_spec_create();
        iso_status st = iso_spec_load_string(sp, buf, strlen(buf), "ms.yaml", NULL);
        if (k == 0)
            tu_check(st != ISO_OK && strstr(iso_spec_message(sp), "multistart_max_starts"),
                     "spec multistart_max_starts: 0 refused at the key: %s", iso_spec_message(sp));
        else if (tu_check(st == ISO_OK, "spec multistart keys load: %s", iso_spec_message(sp))) {
            iso_opt_settings o;
            iso_spec_optimizer_settings(sp, &o);
            tu_check(!strcmp(o.algorithm, "multistart") && o.multistart_max_starts == 5 &&
                         o.multistart_stall_starts == 2 && o.multistart_x_tol == 0.01 && o.multistart_f_tol == 1e-5 &&
                         o.multistart_kkt_tol == 1e-4,
                     "spec multistart keys read");
        }
        iso_spec_destroy(sp);
        free(text);
    }
}

/* Every optimum re-evaluates to its own f and violation, and (optimal ones)
 * a local run started at it stays there. */
static void check_optima(iso_problem *p, const iso_opt_settings *s, const iso_opt_result *r, const char *name)
{
    size_t n = r->n, m = r->m, bad_eval = 0, bad_stay = 0, n_opt = 0;
    double *lo = malloc(n * sizeof *lo), *hi = malloc(n * sizeof *hi), *g = malloc((m ? m : 1) * sizeof *g);
    double *x0 = malloc(n * sizeof *x0);
    iso_problem_bounds(p, lo, hi);
    iso_problem_start(p, x0);
    iso_opt_settings ls = *s;
    memcpy(ls.algorithm, s->local_algorithm, sizeof ls.algorithm);
    for (size_t j = 0; j < r->n_optima; j++) {
        const iso_opt_optimum *q = &r->optima[j];
        double f;
        iso_problem_eval(p, q->x, &f, NULL, g, NULL);
        double v = 0;
        for (size_t i = 0; i < m; i++) v = fmax(v, g[i]);
        if (f != q->f || v != q->max_violation || !(v <= s->constraint_tol)) {
            bad_eval++;
            printf("  %s optimum %zu: f %.17g vs %.17g, violation %.3g vs %.3g\n", name, j, f, q->f, v,
                   q->max_violation);
        }
        if (q->outcome != ISO_OPT_OPTIMAL) continue;
        n_opt++;
        iso_opt_result rr;
        char msg[512];
        iso_problem_update_start(p, q->x);
        iso_optimize(p, &ls, &rr, msg, sizeof msg);
        double dx = 0;
        for (size_t k = 0; k < n; k++) dx = fmax(dx, fabs(rr.x[k] - q->x[k]) / (hi[k] - lo[k]));
        if (!(dx <= s->multistart_x_tol) || !(rr.f >= q->f - s->multistart_f_tol * fabs(q->f))) {
            bad_stay++;
            printf("  %s optimum %zu (f %.10g): a local run from it moved %.3g (scaled), to f %.10g (%s)\n", name,
                   j, q->f, dx, rr.f, iso_opt_outcome_name(rr.outcome));
        }
        iso_opt_result_free(&rr);
    }
    iso_problem_update_start(p, x0);
    tu_check(bad_eval == 0, "%s: all %zu optima re-evaluate to their f and violation (%zu differ)", name,
             r->n_optima, bad_eval);
    tu_check(bad_stay == 0, "%s: a local run from each of the %zu optimal optima stays there (%zu moved)", name,
             n_opt, bad_stay);
    free(lo);
    free(hi);
    free(g);
    free(x0);
}

/* The two bundled problems with several local optima (issue 9). The best
 * known values: 29.154 (SLSQP from the start and MLSL) and -2.0156 (MLSL
 * passes it before it fails; SLSQP alone: "optimal" at -1.7213). Case 6's
 * optima are KKT points (residual ~1e-15). The layout's are not: its
 * objective -0.05 ln E_pitch(N/rev) falls without bound towards an exact
 * pitch notch, and every end there has |grad f| ~ 1e16 (E ~ 1e17, at
 * roundoff), so multistart reports the best of them as "feasible". */
static void test_multistart_bundled(void)
{
    static const struct {
        const char *rel;
        double best_known;
        int kkt; /* its optima are KKT points */
    } pb[2] = {{"problems/kaman1968/tune-case06-separation.yaml", 29.154, 1},
               {"problems/kaman1968/tune-case01-layout.yaml", -2.0156, 0}};
    for (int k = 0; k < 2; k++) {
        iso_spec *spec;
        iso_problem *p = load_problem(pb[k].rel, &spec);
        if (!p) continue;
        iso_opt_settings s;
        iso_spec_optimizer_settings(spec, &s);
        snprintf(s.algorithm, sizeof s.algorithm, "multistart");
        iso_opt_result r, r2;
        double t0 = opt_now_seconds();
        if (run(p, "multistart", &s, &r) != ISO_OK) goto next;
        double t1 = opt_now_seconds();
        double f;
        iso_problem_eval(p, r.x, &f, NULL, NULL, NULL);
        double obj = iso_problem_objective_si(p);
        /* The best certified optimum (the lowest f may be only "feasible"). */
        double best_opt = INFINITY;
        for (size_t j = 0; j < r.n_optima; j++)
            if (r.optima[j].outcome == ISO_OPT_OPTIMAL) {
                iso_problem_eval(p, r.optima[j].x, &f, NULL, NULL, NULL);
                best_opt = fmin(best_opt, iso_problem_objective_si(p));
            }
        printf("  %s: %s %.6f (best optimal %.6f), %zu starts, %zu optima, %zu values, %zu evaluations, %.2f s; "
               "%s\n",
               pb[k].rel + 19, iso_opt_outcome_name(r.outcome), obj, best_opt, r.starts, r.n_optima, r.n_values,
               r.evaluations, t1 - t0, r.stop_rule);
        double reach = pb[k].kkt ? best_opt : obj;
        tu_check(reach <= pb[k].best_known + 5e-4 * fabs(pb[k].best_known),
                 "%s: the best %s %.6f reaches the best known %.4f", pb[k].rel,
                 pb[k].kkt ? "certified optimum" : "feasible end", reach, pb[k].best_known);
        tu_check(obj <= best_opt, "%s: the reported value %.6f is the best", pb[k].rel, obj);
        if (pb[k].kkt)
            tu_check(r.outcome == ISO_OPT_OPTIMAL && r.kkt_residual <= 1e-10, "%s: %s, KKT residual %.3g", pb[k].rel,
                     iso_opt_outcome_name(r.outcome), r.kkt_residual);
        else
            tu_check(r.outcome == ISO_OPT_FEASIBLE && r.kkt_residual > 0.1 && r.optima_not_kkt > r.n_optima / 2 &&
                         !isfinite(best_opt),
                     "%s: no KKT point: %s, best KKT residual %.3g, %zu of %zu optima fail the check, best "
                     "certified %g",
                     pb[k].rel, iso_opt_outcome_name(r.outcome), r.kkt_residual, r.optima_not_kkt, r.n_optima,
                     best_opt);
        check_optima(p, &s, &r, pb[k].rel + 19);
        /* The reports: "best of N starts", every optimum in the JSON, one
         * row per distinct value in the text. */
        for (int js = 0; js < 2; js++) {
            char *buf = NULL, best_of[64];
            size_t len = 0;
            FILE *mem = open_memstream(&buf, &len);
            iso_status rs = js ? iso_report_optimize_json(mem, spec, p, &r) : iso_report_optimize_text(mem, spec, p, &r);
            fclose(mem);
            snprintf(best_of, sizeof best_of, "best of %zu starts", r.starts);
            size_t hits = 0;
            for (const char *q = buf; q && (q = strstr(q, js ? "\"first_start\"" : " optimal ")); q++) hits++;
            tu_check(rs == ISO_OK && buf && strstr(buf, best_of) && (!js || strstr(buf, "\"multistart\"")),
                     "%s: %s report says \"%s\"", pb[k].rel, js ? "JSON" : "text", best_of);
            if (js)
                tu_check(hits == r.n_optima, "%s: JSON lists %zu optima (expected %zu)", pb[k].rel, hits, r.n_optima);
            free(buf);
        }
        if (run(p, "multistart", &s, &r2) == ISO_OK)
            tu_check(same_result(&r, &r2), "%s: two multistart runs bit-identical", pb[k].rel);
        iso_opt_result_free(&r2);
        if (k == 0) {
            /* In steps, the starts run on a copy of the problem in reverse
             * order (as worker processes would, in any order) and added in
             * start order: the same result. */
            iso_status cst;
            char em[512];
            iso_problem *cp = iso_problem_copy(p, &cst);
            iso_multistart *ms = iso_multistart_create(p, &s, &cst, em, sizeof em);
            size_t ns = r.starts;
            iso_opt_result *rk = calloc(ns, sizeof *rk);
            int stop_at = -1;
            if (tu_check(cp && ms && rk, "copy and multistart handle: %s", em)) {
                for (size_t j = ns; j-- > 0;)
                    tu_check(iso_multistart_run_start(ms, cp, j, &rk[j], em, sizeof em) == ISO_OK, "start %zu: %s", j, em);
                for (size_t j = 0; j < ns && stop_at < 0; j++)
                    if (iso_multistart_add(ms, &rk[j]) == 1) stop_at = (int)j;
                tu_check(stop_at == (int)ns - 1, "in steps: stops at start %d (expected %zu)", stop_at, ns - 1);
                tu_check(iso_multistart_finish(ms, p, &r2, em, sizeof em) == ISO_OK, "finish: %s", em);
                tu_check(same_result(&r, &r2), "%s: in steps on a copy, starts in reverse order: the same result",
                         pb[k].rel);
                iso_opt_result r3;
                tu_check(iso_multistart_finish(ms, p, &r3, em, sizeof em) == ISO_ERR_INVALID,
                         "a second finish is refused: %s", em);
                iso_opt_result_free(&r3);
                iso_opt_result_free(&r2);
            }
            for (size_t j = 0; rk && j < ns; j++) iso_opt_result_free(&rk[j]);
            free(rk);
            iso_multistart_destroy(ms);
            iso_problem_destroy(cp);
            iso_multistart_destroy(NULL);
        }
    next:
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
        iso_spec_destroy(spec);
    }
}

/* 0. Ipopt is loaded on first use, not at process start (its dependency
 *    chain costs every command a few ms): before any "ipopt" run, no
 *    libipopt in this process's maps (Linux; skipped without /proc). */
static void test_ipopt_not_loaded_at_start(void)
{
    FILE *maps = fopen("/proc/self/maps", "r");
    if (!maps) {
        printf("no /proc/self/maps: load-on-first-use check skipped\n");
        return;
    }
    char line[4096];
    int found = 0;
    while (fgets(line, sizeof line, maps))
        if (strstr(line, "libipopt")) found = 1;
    fclose(maps);
    tu_check(!found, "libipopt is not mapped before the first ipopt run");
}

/* 12. The Ipopt loader: threads that ask at once all see one table. */
#define N_THREADS 8
static pthread_barrier_t start_line;
typedef struct {
    const void *table;
    int ok, avail;
} load_seen;

static void *loader_thread(void *arg)
{
    load_seen *w = arg;
    char msg[256];
    pthread_barrier_wait(&start_line);
    w->ok = opt_ipopt_load(&w->table, msg, sizeof msg);
    w->avail = iso_opt_ipopt_available(msg, sizeof msg);
    return NULL;
}

static void test_loader_threads(void)
{
    pthread_t th[N_THREADS];
    load_seen seen[N_THREADS];
    memset(seen, 0, sizeof seen);
    int started = 0;
    if (!tu_check(pthread_barrier_init(&start_line, NULL, N_THREADS) == 0, "barrier")) return;
    for (int i = 0; i < N_THREADS; i++)
        if (pthread_create(&th[i], NULL, loader_thread, &seen[i]) == 0) started++;
    if (!tu_check(started == N_THREADS, "%d of %d loader threads started", started, N_THREADS)) {
        /* the barrier would never open: nothing to join safely */
        return;
    }
    for (int i = 0; i < N_THREADS; i++) pthread_join(th[i], NULL);
    pthread_barrier_destroy(&start_line);
    int same = 1;
    for (int i = 0; i < N_THREADS; i++)
        same = same && seen[i].ok == 1 && seen[i].avail == 1 && seen[i].table != NULL &&
               seen[i].table == seen[0].table;
    tu_check(same, "%d threads loading Ipopt at once: all loaded, one table (%p)", N_THREADS,
             seen[0].table);
    const void *t = NULL;
    char msg[256];
    tu_check(opt_ipopt_load(&t, msg, sizeof msg) == 1 && t == seen[0].table,
             "a later load returns the same table");
}

/* ---- The interrupt seam (issue 10) and the result flags (issue 11) ------ */

/* settings.interrupt: nonzero from call `after` on (a signal arriving after
 * k evaluations); counts its calls. */
typedef struct {
    size_t calls, after;
} intr_ctx;

static int intr_after(void *ctx)
{
    intr_ctx *c = ctx;
    return ++c->calls >= c->after;
}

static void test_interrupt(void)
{
    printf("interrupt seam (settings.interrupt):\n");
    const char *algs[] = {"ipopt", "nlopt:LD_SLSQP", "nlopt:LD_MMA", "nlopt:LN_COBYLA", "nlopt:GN_ISRES",
                          "nlopt:GN_DIRECT_L", "nlopt:AUGLAG", "nlopt:MLSL"};
    int have_ipopt = iso_opt_ipopt_available(NULL, 0);
    tu_check(have_ipopt, "Ipopt is available for the interrupt test");
    for (size_t a = 0; a < sizeof algs / sizeof algs[0]; a++) {
        if (!strcmp(algs[a], "ipopt") && !have_ipopt) continue;
        /* Rosenbrock on the circle from an infeasible start: the run is far
         * from done after 6 evaluations. */
        for (size_t k = 1; k <= 6; k += 5) {
            iso_problem *p = make(ros_fn, 1, -1.2, 1.0);
            rec_reset();
            iso_opt_settings s;
            iso_opt_settings_default(&s);
            intr_ctx ic = {0, k};
            s.interrupt = intr_after;
            s.interrupt_ctx = &ic;
            iso_opt_result r;
            run(p, algs[a], &s, &r);
            tu_check(r.outcome == ISO_OPT_INTERRUPTED, "%s, interrupt at call %zu: outcome %s", algs[a], k,
                     iso_opt_outcome_name(r.outcome));
            tu_check(!strcmp(iso_opt_outcome_name(r.outcome), "interrupted"), "%s: name \"%s\"", algs[a],
                     iso_opt_outcome_name(r.outcome));
            tu_check(isfinite(r.f) && isfinite(r.max_violation) && r.x && isfinite(r.x[0]) && isfinite(r.x[1]),
                     "%s: a finite certified point (f %g, viol %g)", algs[a], r.f, r.max_violation);
            tu_check(r.x[0] >= LO[0] && r.x[0] <= HI[0] && r.x[1] >= LO[1] && r.x[1] <= HI[1],
                     "%s: x (%g, %g) in the bounds", algs[a], r.x[0], r.x[1]);
            /* stopped at once: NLopt after the flagged evaluation (+ the
             * re-evaluation), Ipopt at its next iteration */
            size_t lim = !strcmp(algs[a], "ipopt") ? k + 40 : k + 1;
            tu_check(r.evaluations <= lim, "%s: %zu evaluations after an interrupt at call %zu (<= %zu)", algs[a],
                     r.evaluations, k, lim);
            /* certified: re-evaluated, and the best point that was seen */
            double f, g;
            iso_problem_eval(p, r.x, &f, NULL, &g, NULL);
            tu_check(f == r.f && g == r.g[0], "%s: f %.17g = re-evaluated %.17g", algs[a], r.f, f);
            int any_feas = 0;
            double best = INFINITY, least = INFINITY;
            for (size_t i = 0; i + 1 < rec.n_rec; i++) {
                double v = fmax(0, rec.g[i][0]);
                if (v <= s.constraint_tol) {
                    any_feas = 1;
                    best = fmin(best, rec.f[i]);
                }
                least = fmin(least, v);
            }
            if (any_feas)
                tu_check(r.f == best && r.max_violation <= s.constraint_tol,
                         "%s: the best feasible point seen (f %.17g, best %.17g)", algs[a], r.f, best);
            else
                tu_check(r.max_violation == least, "%s: the least infeasible point seen (%.17g vs %.17g)", algs[a],
                         r.max_violation, least);
            tu_check(strstr(r.reason, "interrupted") != NULL, "%s: reason says interrupted: %s", algs[a], r.reason);
            tu_check(!r.feasibility_phase_used || r.feasibility_evaluations <= 1,
                     "%s: no feasibility phase after the interrupt (%zu evaluations)", algs[a],
                     r.feasibility_evaluations);
            iso_opt_result_free(&r);
            iso_problem_destroy(p);
        }
        /* A seam that never fires changes nothing: the same bits. */
        iso_problem *p = make(ros_fn, 1, -1.2, 1.0);
        iso_opt_settings s;
        iso_opt_settings_default(&s);
        iso_opt_result r0, r1;
        run(p, algs[a], &s, &r0);
        intr_ctx ic = {0, (size_t)-1};
        s.interrupt = intr_after;
        s.interrupt_ctx = &ic;
        run(p, algs[a], &s, &r1);
        tu_check(r0.outcome == r1.outcome && r0.f == r1.f && r0.x[0] == r1.x[0] && r0.x[1] == r1.x[1] &&
                     r0.evaluations == r1.evaluations,
                 "%s: a silent seam gives the same result (%s %.17g, %s %.17g)", algs[a],
                 iso_opt_outcome_name(r0.outcome), r0.f, iso_opt_outcome_name(r1.outcome), r1.f);
        tu_check(ic.calls > 0, "%s: the seam was asked (%zu times)", algs[a], ic.calls);
        iso_opt_result_free(&r0);
        iso_opt_result_free(&r1);
        iso_problem_destroy(p);
    }
    /* multistart: the start in flight stops, the finished starts stand */
    {
        iso_problem *p = make(ros_fn, 1, -1.2, 1.0);
        iso_opt_settings s;
        iso_opt_settings_default(&s);
        s.multistart_max_starts = 40;
        s.multistart_stall_starts = 0;
        iso_opt_result full;
        run(p, "multistart", &s, &full);
        intr_ctx ic = {0, 400};
        s.interrupt = intr_after;
        s.interrupt_ctx = &ic;
        iso_opt_result r;
        run(p, "multistart", &s, &r);
        tu_check(r.outcome == ISO_OPT_INTERRUPTED, "multistart: outcome %s", iso_opt_outcome_name(r.outcome));
        tu_check(r.starts >= 1 && r.starts < full.starts, "multistart: %zu starts before the stop (of %zu)",
                 r.starts, full.starts);
        tu_check(strstr(r.stop_rule, "interrupted") != NULL, "multistart: stop rule \"%s\"", r.stop_rule);
        tu_check(isfinite(r.f) && r.max_violation <= s.constraint_tol && r.n_optima >= 1,
                 "multistart: a feasible finished optimum is reported (f %g, viol %g, %zu optima)", r.f,
                 r.max_violation, r.n_optima);
        tu_check(r.f >= full.f, "multistart: interrupted f %.17g >= the full run's %.17g", r.f, full.f);
        double f, g;
        iso_problem_eval(p, r.x, &f, NULL, &g, NULL);
        tu_check(f == r.f, "multistart: f re-evaluated (%.17g vs %.17g)", r.f, f);
        iso_opt_result_free(&r);
        iso_opt_result_free(&full);
        iso_problem_destroy(p);
    }
}

/* 5 variables: f = (x0 - 1)^2 + (x1 - 2)^2 + x3^2 + x4 with x0 + x1 <= 2
 * (active at the optimum (0.5, 1.5)); x2 has no effect at all, x3 is fixed
 * (bounds [1, 1]), x4 in [0, 1] ends on its lower bound. */
static int flags_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user;
    *f = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2) + x[3] * x[3] + x[4];
    if (grad) {
        grad[0] = 2 * (x[0] - 1);
        grad[1] = 2 * (x[1] - 2);
        grad[2] = 0;
        grad[3] = 2 * x[3];
        grad[4] = 1;
    }
    if (g) g[0] = x[0] + x[1] - 2;
    if (jac) {
        double j[5] = {1, 1, 0, 0, 0};
        memcpy(jac, j, sizeof j);
    }
    return 0;
}

/* f = (x0 + x1 - 1)^2 + (x2 - 0.5)^2, unconstrained: flat along (1, -1, 0)
 * only; the optimum is interior, so grad f = 0 there and every direction
 * would pass a test on J(x) alone. */
static int combo_fn(void *user, const double *x, double *f, double *grad, double *g, double *jac)
{
    (void)user, (void)g, (void)jac;
    double s = x[0] + x[1] - 1;
    *f = s * s + (x[2] - 0.5) * (x[2] - 0.5);
    if (grad) {
        grad[0] = grad[1] = 2 * s;
        grad[2] = 2 * (x[2] - 0.5);
    }
    return 0;
}

static void test_flags(void)
{
    printf("result flags (bounds, fixed, flat directions):\n");
    const char *algs[] = {"ipopt", "nlopt:LD_SLSQP", "nlopt:LD_MMA", "multistart"};
    int have_ipopt = iso_opt_ipopt_available(NULL, 0);
    for (size_t a = 0; a < sizeof algs / sizeof algs[0]; a++) {
        if (!strcmp(algs[a], "ipopt") && !have_ipopt) continue;
        double lo[5] = {-5, -5, -5, 1, 0}, hi[5] = {5, 5, 5, 1, 1}, x0[5] = {0, 0, 3, 1, 0.5};
        iso_problem *p = iso_problem_create();
        tu_check(iso_problem_setup_callback(p, 5, 1, lo, hi, x0, flags_fn, NULL) == ISO_OK, "setup");
        iso_opt_settings s;
        iso_opt_settings_default(&s);
        s.multistart_max_starts = 8;
        iso_opt_result r;
        run(p, algs[a], &s, &r);
        tu_check(r.at_bound == NULL && r.n_flat == 0, "%s: no flags before iso_opt_result_flags", algs[a]);
        iso_status st = iso_opt_result_flags(p, &s, &r);
        tu_check(st == ISO_OK && r.at_bound && r.fixed, "%s: flags computed (%s)", algs[a], iso_status_string(st));
        if (r.at_bound && r.fixed) {
            tu_check(r.outcome == ISO_OPT_OPTIMAL && fabs(r.x[0] - 0.5) < 1e-5 && fabs(r.x[1] - 1.5) < 1e-5,
                     "%s: optimum (0.5, 1.5) (got %s (%.9g, %.9g))", algs[a], iso_opt_outcome_name(r.outcome),
                     r.x[0], r.x[1]);
            tu_check(r.fixed[3] == 1 && r.x[3] == 1 && r.at_bound[3] == 0, "%s: x3 fixed at 1 (fixed %d, x %g)",
                     algs[a], r.fixed[3], r.x[3]);
            tu_check(r.at_bound[4] == -1 && r.fixed[4] == 0, "%s: x4 at its lower bound (%d, x %g)", algs[a],
                     r.at_bound[4], r.x[4]);
            tu_check(r.at_bound[0] == 0 && r.at_bound[1] == 0 && r.at_bound[2] == 0 && !r.fixed[0] && !r.fixed[1] &&
                         !r.fixed[2],
                     "%s: x0..x2 inside, not fixed (%d %d %d)", algs[a], r.at_bound[0], r.at_bound[1], r.at_bound[2]);
            tu_check(r.n_flat == 1, "%s: one flat direction (got %zu)", algs[a], r.n_flat);
            if (r.n_flat == 1)
                tu_check(r.flat[2] == 1 && r.flat[0] == 0 && r.flat[1] == 0 && r.flat[3] == 0 && r.flat[4] == 0 &&
                             r.flat_whole_range[0] == 1,
                         "%s: it is x2 alone, any value optimal (weights %g %g %g %g %g, whole %d)", algs[a],
                         r.flat[0], r.flat[1], r.flat[2], r.flat[3], r.flat[4], r.flat_whole_range[0]);
        }
        iso_opt_result_free(&r);
        tu_check(r.at_bound == NULL && r.flat == NULL && r.n_flat == 0, "%s: freed", algs[a]);
        iso_problem_destroy(p);
    }
    /* a combination of variables, at an interior optimum */
    {
        double lo[3] = {-2, -2, -2}, hi[3] = {2, 2, 2}, x0[3] = {1, 1, 1};
        iso_problem *p = iso_problem_create();
        tu_check(iso_problem_setup_callback(p, 3, 0, lo, hi, x0, combo_fn, NULL) == ISO_OK, "setup");
        iso_opt_result r;
        run(p, "nlopt:LD_SLSQP", NULL, &r);
        iso_opt_result_flags(p, NULL, &r);
        tu_check(r.n_flat == 1, "combination: one flat direction (got %zu)", r.n_flat);
        if (r.n_flat == 1) {
            double w = 1 / sqrt(2.0);
            tu_check(fabs(fabs(r.flat[0]) - w) < 1e-6 && fabs(fabs(r.flat[1]) - w) < 1e-6 &&
                         r.flat[0] * r.flat[1] < 0 && fabs(r.flat[2]) < 1e-9 && r.flat_whole_range[0] == 0,
                     "combination: (1, -1, 0)/sqrt 2 (got %.9g %.9g %.9g, whole %d)", r.flat[0], r.flat[1], r.flat[2],
                     r.flat_whole_range[0]);
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
    /* problems with a unique optimum report none: the QP (active
     * constraint), Rosenbrock on the circle, an interior minimum (grad 0) */
    struct {
        iso_problem_fn fn;
        size_t m;
        const char *name;
    } none[] = {{qp_fn, 2, "QP"}, {ros_fn, 1, "Rosenbrock"}, {free_fn, 0, "unconstrained"}};
    for (size_t i = 0; i < 3; i++) {
        iso_problem *p = make(none[i].fn, none[i].m, 0, 0);
        iso_opt_result r;
        run(p, "nlopt:LD_SLSQP", NULL, &r);
        iso_opt_result_flags(p, NULL, &r);
        tu_check(r.n_flat == 0 && r.at_bound && r.at_bound[0] == 0 && r.at_bound[1] == 0,
                 "%s: no flat direction, nothing at a bound (%zu, %d %d)", none[i].name, r.n_flat,
                 r.at_bound ? r.at_bound[0] : 9, r.at_bound ? r.at_bound[1] : 9);
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
    }
    /* bundled tuning problems: the UH-60 class design and the YUH-61A IRIS
     * tuning (whose optima are unique) report none; case 4's optimum is
     * not unique in Kx and z (the weight and the deflection do not depend
     * on them), and says so */
    struct {
        const char *rel;
        size_t n_flat;
        const char *flat_var[2];
    } bundled[] = {{"problems/uh60class/tune-uh60class.yaml", 0, {NULL, NULL}},
                   {"problems/iris/yuh61a-tune.yaml", 0, {NULL, NULL}},
                   {"problems/kaman1968/tune-case04.yaml", 2, {"Kx", "z"}}};
    for (size_t i = 0; i < 3; i++) {
        iso_spec *spec;
        iso_problem *p = load_problem(bundled[i].rel, &spec);
        if (!p) continue;
        iso_opt_settings s;
        iso_spec_optimizer_settings(spec, &s);
        iso_opt_result r;
        char msg[512];
        iso_optimize(p, &s, &r, msg, sizeof msg);
        iso_opt_result_flags(p, &s, &r);
        tu_check(r.n_flat == bundled[i].n_flat, "%s: %zu flat directions (expected %zu)", bundled[i].rel, r.n_flat,
                 bundled[i].n_flat);
        for (size_t j = 0; j < r.n_flat && j < bundled[i].n_flat; j++) {
            size_t n = r.n, kk = n;
            for (size_t k = 0; k < n; k++)
                if (r.flat[j * n + k] != 0) kk = kk == n ? k : n + 1;
            tu_check(kk < n && !strcmp(iso_problem_var_name(p, kk), bundled[i].flat_var[j]),
                     "%s: flat direction %zu is %s alone (got %s)", bundled[i].rel, j, bundled[i].flat_var[j],
                     kk < n ? iso_problem_var_name(p, kk) : "a combination");
        }
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
        iso_spec_destroy(spec);
    }
}

/* LAPACK's SVD driver, from the shared LAPACK the test links (the library's
 * own copy, when linked statically, is private to it). */
void dgesvd_(const char *jobu, const char *jobvt, const int *m, const int *n, double *a,
             const int *lda, double *s, double *u, const int *ldu, double *vt, const int *ldvt,
             double *work, const int *lwork, int *info);

/* opt_svd_vt (dgebrd + dorgbr + dbdsqr) against dgesvd (JOBU = N, JOBVT =
 * A), two methods that must agree, on 3,000 random matrices of 1..14 rows,
 * 1..9 columns and rank 0..min: the singular values within 1e-13 sigma_max
 * (sorted, zero past the rows), the right vectors orthonormal to 1e-13 and
 * |A v_j| = sigma_j to 1e-13 sigma_max (vectors of equal or zero singular
 * values are a basis of their space, not a fixed one, so they are checked
 * by what they do). */
static void test_svd(void)
{
    uint64_t r = 0x9e3779b97f4a7c15ULL;
    double worst_sv = 0, worst_orth = 0, worst_av = 0;
    int fails = 0, sorted = 1, zeros = 1;
    for (int t = 0; t < 3000; t++) {
        r = r * 6364136223846793005ULL + 1442695040888963407ULL;
        int m = 1 + (int)(r >> 33) % 14, n = 1 + (int)(r >> 45) % 9;
        int mn = m < n ? m : n, rank = (int)(r >> 55) % (mn + 1);
        double U[14 * 9], W[9 * 9], A[14 * 9], B[14 * 9], C[14 * 9];
        for (int i = 0; i < 14 * 9; i++) {
            r = r * 6364136223846793005ULL + 1442695040888963407ULL;
            U[i] = (double)(r >> 11) * 0x1p-53 - 0.5;
            W[i % 81] = U[i] * 1.7 - 0.2 * (i % 3);
        }
        /* A = U(:, 1:rank) W(1:rank, :), scaled by 10^(t % 7 - 3) */
        double sc = pow(10.0, t % 7 - 3);
        for (int i = 0; i < m; i++)
            for (int j = 0; j < n; j++) {
                double s = 0;
                for (int k = 0; k < rank; k++) s += U[i + k * m] * W[k + j * 9];
                A[i + j * m] = sc * s;
            }
        memcpy(B, A, sizeof A);
        memcpy(C, A, sizeof A);
        double sv[9], VT[81], sv0[9], VT0[81], work[512], u = 0;
        int ldu = 1, lwork = 512, info = 0;
        dgesvd_("N", "A", &m, &n, B, &m, sv0, &u, &ldu, VT0, &n, work, &lwork, &info);
        if (info != 0 || !opt_svd_vt(C, (size_t)m, (size_t)n, sv, VT)) {
            fails++;
            continue;
        }
        for (int j = mn; j < n; j++) sv0[j] = 0;
        double smax = sv0[0] > 0 ? sv0[0] : 1;
        for (int j = 0; j < n; j++) {
            worst_sv = fmax(worst_sv, fabs(sv[j] - sv0[j]) / smax);
            if (j > 0 && sv[j] > sv[j - 1]) sorted = 0;
            if (j >= mn && sv[j] != 0) zeros = 0;
            for (int k = 0; k < n; k++) {
                double d = 0;
                for (int i = 0; i < n; i++) d += VT[j + i * n] * VT[k + i * n];
                worst_orth = fmax(worst_orth, fabs(d - (j == k)));
            }
            double av = 0;
            for (int i = 0; i < m; i++) {
                double s = 0;
                for (int k = 0; k < n; k++) s += A[i + k * m] * VT[j + k * n];
                av = hypot(av, s);
            }
            worst_av = fmax(worst_av, fabs(av - sv[j]) / smax);
        }
    }
    tu_check(fails == 0, "svd: 3000 matrices solved by both (failures %d)", fails);
    tu_check(worst_sv <= 1e-13, "svd: singular values = dgesvd's (worst %.3g sigma_max, expected <= 1e-13)",
             worst_sv);
    tu_check(sorted && zeros, "svd: descending, zero past the rows (sorted %d, zeros %d)", sorted, zeros);
    tu_check(worst_orth <= 1e-13, "svd: right vectors orthonormal (worst %.3g, expected <= 1e-13)", worst_orth);
    tu_check(worst_av <= 1e-13, "svd: |A v_j| = sigma_j (worst %.3g sigma_max, expected <= 1e-13)", worst_av);
}

/* Sensitivities of the optimum to the limits (iso_opt_sensitivities):
 * the envelope theorem's d f* / d L against central differences of the
 * re-optimized objective at L (1 +- h), item by item (an item's limit moves
 * all of its scalars, so its figure is the sum over them). Problems with
 * each constraint form active: static deflection (an upper limit,
 * g = v/L - 1), effectivity (g = ln L - v), over operating conditions. */
static void test_sensitivities(void)
{
    printf("sensitivities to the limits:\n");
    static const char *const files[] = {"problems/kaman1968/tune-case06-envelope.yaml",
                                        "problems/kaman1968/tune-case01.yaml",
                                        "problems/kaman1968/tune-case01-robust.yaml",
                                        "problems/kaman1968/tune-case12-envelope.yaml"};
    for (size_t fi = 0; fi < sizeof files / sizeof files[0]; fi++) {
        iso_spec *spec;
        iso_problem *p = load_problem(files[fi], &spec);
        if (!p) continue;
        iso_opt_settings s;
        iso_spec_optimizer_settings(spec, &s);
        s.xtol_rel = 1e-12;
        s.ftol_rel = 1e-14;
        iso_opt_result r;
        if (run(p, s.algorithm, &s, &r) != ISO_OK) {
            iso_problem_destroy(p);
            iso_spec_destroy(spec);
            continue;
        }
        size_t m = r.m, n = r.n, checked = 0;
        iso_opt_sensitivity *sv = calloc(m ? m : 1, sizeof *sv);
        double *x0 = malloc(n * sizeof *x0);
        memcpy(x0, r.x, n * sizeof *x0);
        iso_status st = iso_opt_sensitivities(p, &r, sv);
        tu_check(r.outcome == ISO_OPT_OPTIMAL && st == ISO_OK, "%s: optimal (%s), sensitivities %s: %s", files[fi],
                 iso_opt_outcome_name(r.outcome), iso_status_string(st), iso_problem_message(p));
        double f0 = r.f, F0 = (iso_problem_eval(p, r.x, &f0, NULL, NULL, NULL), iso_problem_objective_si(p));
        for (size_t i = 0; st == ISO_OK && i < m;) {
            size_t cnt = 1;
            (void)iso_objective_constraint_item_worst(p, i, NULL, NULL, &cnt);
            double d = 0, dsi = 0, el = 0;
            for (size_t k = i; k < i + cnt; k++) {
                tu_check(sv[k].multiplier >= 0 && (r.g[k] >= -1e-5 || sv[k].multiplier == 0),
                         "%s: %s: multiplier %g >= 0, 0 when inactive (g %g)", files[fi],
                         iso_problem_constraint_name(p, k), sv[k].multiplier, r.g[k]);
                d += sv[k].d_objective;
                dsi += sv[k].d_objective_si;
                el += sv[k].elasticity;
            }
            if (d != 0) {
                double L0 = iso_problem_constraint_limit(p, i), h = 1e-4, fpm[2] = {NAN, NAN};
                for (int sg = 0; sg < 2; sg++) {
                    iso_problem_update_constraint_limit(p, i, L0 * (1 + (sg ? h : -h)));
                    iso_problem_update_start(p, x0);
                    iso_opt_result rp;
                    if (run(p, s.algorithm, &s, &rp) == ISO_OK &&
                        (rp.outcome == ISO_OPT_OPTIMAL || rp.outcome == ISO_OPT_FEASIBLE))
                        fpm[sg] = rp.f;
                    printf("    L (1 %+g): %s, f %.12g, %zu evaluations\n", sg ? h : -h, iso_opt_outcome_name(rp.outcome), rp.f, rp.evaluations);
                    iso_opt_result_free(&rp);
                }
                iso_problem_update_constraint_limit(p, i, L0);
                double fd = (fpm[1] - fpm[0]) / (2 * h * L0);
                printf("  %-52s d f*/dL %+.6e  re-optimized %+.6e  elasticity %+.4f\n",
                       iso_problem_constraint_name(p, i), d, fd, el);
                tu_close(d, fd, 2e-3, 0, "%s: %s: d f*/d L by the multipliers against re-optimization", files[fi],
                         iso_problem_constraint_name(p, i));
                tu_close(el, d * L0 / f0, 1e-12, 0, "%s: elasticity = (L / f) d f*/dL", files[fi]);
                if (iso_problem_n_objective_terms(p) == 1)
                    tu_close(dsi, d * F0 / f0, 1e-12, 0, "%s: the SI figure = (F / f) d f*/dL", files[fi]);
                else
                    tu_check(isnan(dsi), "%s: no SI figure for %zu objective terms", files[fi],
                             iso_problem_n_objective_terms(p));
                checked++;
            }
            i += cnt;
        }
        tu_check(st != ISO_OK || checked > 0, "%s: at least one active limit checked", files[fi]);
        free(sv);
        free(x0);
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
        iso_spec_destroy(spec);
    }
    /* Refused where the figure means nothing: a result that is not a
     * certified optimum, and a callback problem (no limits). */
    iso_problem *q = make(qp_fn, 2, 0, 0);
    iso_opt_result rq;
    if (run(q, "nlopt:LD_SLSQP", NULL, &rq) == ISO_OK) {
        iso_opt_sensitivity one;
        tu_check(iso_opt_sensitivities(q, &rq, &one) == ISO_ERR_INVALID && strstr(iso_problem_message(q), "spec problems"),
                 "callback problem refused: %s", iso_problem_message(q));
        iso_opt_result_free(&rq);
    }
    iso_problem_destroy(q);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_ipopt_not_loaded_at_start();
    test_qp();
    test_rosenbrock();
    test_infeasible();
    test_cobyla_best_point();
    test_determinism();
    test_invalid();
    test_failures_and_unconstrained();
    test_quiet();
    test_circle();
    test_uh60class();
    test_stall();
    test_no_restart();
    test_new_settings();
    test_halton();
    test_multistart_settings();
    test_multistart_wells();
    test_multistart_uncertified_best();
    test_sensitivities();
    test_multistart_bundled();
    test_loader_threads();
    test_interrupt();
    test_flags();
    test_svd();
    return tu_done();
}
