/* The Ipopt back end of iso_optimize: the loader and one Ipopt run
 * (interior point, limited-memory Hessian, dense Jacobian).
 *
 * Process-wide state: the loaded library and its symbol table (loaded once,
 * thread-safe, never unloaded), and Ipopt 3.11's MUMPS, which is not
 * thread-safe: run one Ipopt solve per process at a time.
 *
 * Ipopt's console output is off (print_level 0, banner suppressed) and its
 * own option file (./ipopt.opt) is never read.
 */
#include "optimize_internal.h"
#include "problem.h"

#include <coin/IpStdCInterface.h>
#include <dlfcn.h>
#include <pthread.h>

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define IPOPT_INF 1e20 /* Ipopt's "no bound" (beyond nlp_*_bound_inf) */

/* Ipopt is loaded on first use (dlopen), not linked: its dependency chain
 * (MUMPS, SCOTCH, gfortran, libstdc++) costs about 4 ms at every process
 * start, which every other command of isotune would pay. The table is
 * filled exactly once per process under pthread_once and never changes
 * afterwards; the handle is never closed. */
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

static pthread_once_t ipopt_once = PTHREAD_ONCE_INIT;
static ipopt_api ipopt_table;          /* written only inside ipopt_once */
static int ipopt_loaded;               /* idem */
static char ipopt_why[ISO_MSG_MAX];    /* idem: why the load failed */

static void ipopt_load_once(void)
{
    const char *names[] = {"libipopt.so.1", "libipopt.so", NULL};
    void *h = NULL;
    for (int i = 0; names[i] && !h; i++) h = dlopen(names[i], RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        iso_fmt(ipopt_why, sizeof ipopt_why, "Ipopt is not available (dlopen libipopt.so.1: %s)",
                e ? e : "unknown error");
        return;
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
        iso_fmt(ipopt_why, sizeof ipopt_why, "libipopt lacks a C-interface symbol");
        dlclose(h);
        return;
    }
    a.h = h;
    ipopt_table = a;
    ipopt_loaded = 1;
}

int opt_ipopt_load(const void **table, char *msg, size_t ms)
{
    /* pthread_once orders the table's writes before every return here. */
    if (pthread_once(&ipopt_once, ipopt_load_once) != 0) {
        iso_fmt(msg, ms, "Ipopt could not be loaded (pthread_once failed)");
        if (table) *table = NULL;
        return 0;
    }
    if (table) *table = ipopt_loaded ? &ipopt_table : NULL;
    if (!ipopt_loaded) iso_fmt(msg, ms, "%s", ipopt_why);
    return ipopt_loaded;
}

int iso_opt_ipopt_available(char *msg, size_t msg_size)
{
    if (msg && msg_size) msg[0] = 0;
    return opt_ipopt_load(NULL, msg, msg_size);
}

static const char *ipopt_code_name(enum ApplicationReturnStatus r, const char **text, opt_rc *cls)
{
    struct row {
        enum ApplicationReturnStatus code;
        const char *name, *text;
        opt_rc cls;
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

/* The callbacks share the cache: Ipopt calls eval_f, eval_grad_f, eval_g and
 * eval_jac_g separately at the same x. Its new_x flag would tell the same as
 * the memcmp against the cached point; the memcmp is kept as the one rule. */
static Bool ip_f(Index n, Number *x, Bool new_x, Number *obj, UserDataPtr u)
{
    (void)n, (void)new_x;
    opt_ctx *c = u;
    if (!opt_ctx_eval(c, x, 1)) return FALSE;
    *obj = c->cf;
    return TRUE;
}

static Bool ip_grad_f(Index n, Number *x, Bool new_x, Number *grad, UserDataPtr u)
{
    (void)new_x;
    opt_ctx *c = u;
    if (!opt_ctx_eval(c, x, 1)) return FALSE;
    memcpy(grad, c->cgrad, (size_t)n * sizeof *grad);
    return TRUE;
}

static Bool ip_g(Index n, Number *x, Bool new_x, Index m, Number *g, UserDataPtr u)
{
    (void)n, (void)new_x;
    opt_ctx *c = u;
    if (!opt_ctx_eval(c, x, 1)) return FALSE;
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
    if (!opt_ctx_eval(c, x, 1)) return FALSE;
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
                (int)iter, obj, c->ok ? opt_max_g(c->cg, c->m) : NAN, opt_ctx_evaluations(c),
                inf_pr, inf_du, mu, alg_mod ? "  (restoration)" : "");
    /* FALSE: User_Requested_Stop, the interrupt seam's stop */
    return c->interrupted ? FALSE : TRUE;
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

iso_status opt_ipopt_run(opt_ctx *c, const iso_opt_settings *s, double *x, double *mult,
                         opt_rc *cls, char *reason, size_t rsize, char *msg, size_t ms)
{
    size_t n = c->n, m = c->m;
    const void *tab = NULL;
    if (c->interrupted) { /* a restart of an interrupted run: nothing to do */
        *cls = RC_STOPPED;
        opt_reason_add(reason, rsize, "%sipopt not run: interrupted", reason[0] ? "; " : "");
        return ISO_OK;
    }
    if (!opt_ipopt_load(&tab, msg, ms)) return ISO_ERR_UNSUPPORTED;
    const ipopt_api *ipo = tab;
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
    IpoptProblem ip = ipo->create((Index)n, xl, xu, (Index)m, gl, gu, (Index)(m * n), 0, 0, ip_f,
                                  ip_g, ip_grad_f, ip_jac_g, ip_h);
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
    IP_NUM("tol", s->ipopt_tol);
    /* Ipopt's tol is absolute on the dual infeasibility: an objective made
     * small by its weights (1e-7 x the weight) converged anywhere. Scaled
     * to size 1 (iso_objective_size), its test matches the KKT check's;
     * 1 for every objective whose weights sum to 1 (no change there). */
    double fsize = iso_objective_size(c->p);
    if (fsize != 1) IP_NUM("obj_scaling_factor", 1 / fsize);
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
    /* The intermediate callback logs and carries the interrupt. */
    if ((c->log || c->interrupt) && !ipo->intermediate(ip, ip_iter) && c->log)
        fprintf(c->log, "# (Ipopt refused the progress callback: no per-iteration lines)\n");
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
    opt_reason_add(reason, rsize, "%s%s: %s", reason[0] ? "; " : "", name, text);
    if (mult) memcpy(mult, mg, m * sizeof *mult);
    free(buf);
    return ISO_OK;
}
