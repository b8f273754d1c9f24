/* Private: what the certified layer (optimize.c) shares with its back ends,
 * opt_nlopt.c (every NLopt algorithm and phase) and opt_ipopt.c (the Ipopt
 * loader and run). Only optimize.c sees iso_problem's insides through
 * problem.h; the back ends evaluate through opt_ctx_eval. */
#ifndef ISO_OPTIMIZE_INTERNAL_H
#define ISO_OPTIMIZE_INTERNAL_H

#include "internal.h"

#include <stdint.h>
#include <stdio.h>

/* The algorithms of iso_opt_settings.algorithm. */
typedef enum {
    ALG_IPOPT = 0,
    ALG_MMA,
    ALG_SLSQP,
    ALG_COBYLA,
    ALG_ISRES,
    ALG_DIRECT_L,
    ALG_AUGLAG,
    ALG_MLSL,
    ALG_MULTISTART /* opt_multistart.c: local_algorithm from many starts */
} opt_alg;

/* Facts about one algorithm (optimize.c keeps the table). */
typedef struct {
    const char *name; /* as in iso_opt_settings.algorithm */
    opt_alg id;
    int global;       /* gets the global evaluation budget */
    int local_ok;     /* usable as local_algorithm (constrained local method) */
    int deriv;        /* needs gradients itself */
} opt_alg_info;

/* The algorithm named by a NUL-terminated field, or NULL. */
const opt_alg_info *opt_alg_find(const char *field, size_t size);

/* What an optimizer's return code says, before the feasibility check. */
typedef enum {
    RC_CONVERGED = 0, /* claims a (local) optimum */
    RC_STOPPED,       /* a limit or a stop without proof: feasible / infeasible */
    RC_BROKE,         /* numerical trouble: feasible if a feasible point was seen, else failed */
    RC_INFEASIBLE,    /* the optimizer detected infeasibility */
    RC_ERROR          /* did not run properly: failed */
} opt_rc;

/* One run's shared state: the evaluation cache, the incumbents, failures and
 * progress. Every back end evaluates through opt_ctx_eval only. */
typedef struct {
    iso_problem *p;
    size_t n, m;
    const double *lo, *hi;
    double ctol;
    /* cache of the last evaluated point */
    int valid, has_deriv, ok;
    double *cx, cf, *cgrad, *cg, *cjac;
    int want_deriv;    /* phase uses gradients: compute them on every evaluation */
    /* incumbents */
    int have_feas, have_any;
    double feas_f, *feas_x;
    double any_viol, any_f, *any_x;
    /* failures */
    size_t n_fail;
    char fail_msg[512]; /* the first failure's message, whole (160 cut a unit in half) */
    /* progress */
    FILE *log;
    size_t log_every;  /* 0: no per-evaluation lines (Ipopt logs per iteration) */
    size_t n_points, n_lines;
    size_t evals0;
    /* the interrupt seam (settings.interrupt): once it returned nonzero,
     * interrupted stays 1 and nothing more is evaluated */
    int (*interrupt)(void *ctx);
    void *interrupt_ctx;
    int interrupted;
} opt_ctx;

/* max_i g_i (signed), -INFINITY for m = 0 */
double opt_max_g(const double *g, size_t m);
/* 1 if lo <= x <= hi (0 for NaN) */
int opt_in_bounds(const opt_ctx *c, const double *x);
/* Evaluate at x through the cache (see optimize.c); 1 when usable. */
int opt_ctx_eval(opt_ctx *c, const double *x, int deriv);
/* Evaluations of this run so far. */
size_t opt_ctx_evaluations(const opt_ctx *c);
/* Append to a bounded reason. */
void opt_reason_add(char *buf, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
double opt_now_seconds(void);

/* opt_nlopt.c: run the NLopt algorithm `alg` with its phases from x (in:
 * start, out: the optimizer's final point) within maxeval evaluations; tol
 * holds constraint_tol per constraint. Appends NLopt's codes to reason. */
opt_rc opt_nlopt_run(opt_ctx *c, const iso_opt_settings *s, const opt_alg_info *alg, int maxeval,
                     const double *tol, double *x, char *reason, size_t rsize);

/* opt_nlopt.c: run only the constrained local algorithm `alg` (MMA, SLSQP,
 * COBYLA) from x: the restart after a feasibility phase. */
opt_rc opt_nlopt_local(opt_ctx *c, const iso_opt_settings *s, const opt_alg_info *alg,
                       int maxeval, double maxtime, const double *tol, double *x,
                       const char *label, char *reason, size_t rsize);

/* opt_nlopt.c: the feasibility phase. Minimise
 *   v(x) = sum_i max(0, g_i(x) + margin)^2,  lo <= x <= hi,
 * from x (updated in place; local: L-BFGS) or over the box (global:
 * DIRECT-L, finite bounds only) within maxeval evaluations, stopping at the
 * first feasible point seen (the tracker's rule). Returns NLopt's code as a
 * class (RC_CONVERGED when a feasible point was found); appends it to
 * reason. */
opt_rc opt_nlopt_feasibility(opt_ctx *c, const iso_opt_settings *s, int global, int maxeval,
                             double maxtime, double *x, const char *label, char *reason,
                             size_t rsize);

/* opt_ipopt.c: one Ipopt run from x (in/out); mult (m) receives Ipopt's
 * multipliers. ISO_ERR_UNSUPPORTED (Ipopt missing or rejecting the
 * problem) / ISO_ERR_NOMEM with msg when it could not run; otherwise ISO_OK
 * with the return class in *cls and Ipopt's code appended to reason. */
iso_status opt_ipopt_run(opt_ctx *c, const iso_opt_settings *s, double *x, double *mult,
                         opt_rc *cls, char *reason, size_t rsize, char *msg, size_t ms);

/* opt_ipopt.c: load Ipopt once per process (pthread_once); 1 when loaded,
 * with *table (may be NULL) the process's one symbol table, else 0, *table
 * NULL and msg saying why. Public face: iso_opt_ipopt_available; the test
 * of concurrent first use calls this one to compare the tables. */
int opt_ipopt_load(const void **table, char *msg, size_t ms);

/* optimize.c: one certified run of s->algorithm (not "multistart") from
 * x_start (n scaled values, clipped into the bounds; NULL: the problem's
 * start). s must be valid. As iso_optimize otherwise. */
iso_status opt_run_from(iso_problem *p, const iso_opt_settings *s, const double *x_start,
                        iso_opt_result *out, char *msg, size_t ms);

/* opt_multistart.c: algorithm "multistart" (s valid, out cleared and its
 * algorithm set by iso_optimize). */
iso_status opt_multistart_run(iso_problem *p, const iso_opt_settings *s, iso_opt_result *out,
                              char *msg, size_t ms);

/* opt_kkt.c: the KKT residual at x from f's gradient grad (n), the
 * constraints g (m) and their Jacobian jac (m x n, row-major; g, jac may be
 * NULL when m = 0), bounds lo, hi (all scaled):
 *   min over lambda, mu >= 0 of ||grad f + J_A^T lambda -+ mu||_inf
 *       / max(fsize, ||grad f||_inf),
 * over the active constraints (g_i >= -1e-5) and bounds (within 1e-8 of the
 * width). fsize (> 0) is the objective's own size (iso_objective_size: the
 * sum of the terms' weights), so that scaling the objective by a constant
 * scales the residual's unit with it. NAN out of memory or when grad is not
 * finite. lambda (m, or NULL): the constraints' multipliers found (0 for
 * the inactive ones). Allocates (it runs once per certified point, not in
 * an optimizer's loop). */
double opt_kkt_residual(size_t n, size_t m, const double *x, const double *lo, const double *hi,
                        const double *grad, const double *g, const double *jac, double fsize, double *lambda);

/* opt_kkt.c: the stationarity residual of the violation sum_i max(0,
 * g_i)^2 at x over the bounds (g, jac as above): the KKT residual of its
 * gradient with the active bounds, over the size of its terms (0:
 * stationary, 1: nothing cancels). A run that ends where no feasible point
 * was seen and the optimizer broke down is infeasible when this is within
 * kkt_tol (infeasibility established to first order), else failed. NAN out
 * of memory or when g or jac is not finite. */
double opt_violation_stationarity(size_t n, size_t m, const double *x, const double *lo, const double *hi,
                                  const double *g, const double *jac);

/* opt_multistart.c: point `index` (>= 1) of the scrambled Halton sequence
 * in [0, 1)^n for `seed`; primes holds the first n primes. No allocation. */
void opt_halton(unsigned seed, const unsigned *primes, size_t n, uint64_t index, double *u);

/* optimize.c: the SVD of the result flags. A is nr x nf, column-major with
 * leading dimension nr, destroyed, with room for max(nr, nf) x nf doubles.
 * sv (nf): the singular values, descending, zero past min(nr, nf); VT
 * (nf x nf, column-major): row j is the right singular vector of sv[j].
 * dgebrd + dorgbr + dbdsqr, dgesvd's own steps (no Fortran run time).
 * 0 on a LAPACK failure or out of memory. */
int opt_svd_vt(double *A, size_t nr, size_t nf, double *sv, double *VT);

#endif
