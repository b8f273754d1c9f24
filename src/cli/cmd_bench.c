/* isotune bench: microseconds per sweep point, direct and modal; the TR
 * analysis; the optimizer's evaluation cost and one tuning per algorithm.
 * Timing is reported, never asserted (docs/speed.md). */
#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

const cli_command cli_bench_cmd = {
    "bench", "[SPEC [TR_SPEC [DESIGN_SPEC]]]",
    "timing of the frequency sweep (us per point), the TR analysis and the optimizer\n"
    "      (defaults: kaman1968/case01, iris/bo105-dual-bench, kaman1968/tune-case01)",
    NULL, 0, 0, 3};

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Best of `reps` timings of one sweep of n points, seconds. */
static double time_sweep(iso_solver *sv, iso_method m, size_t n, const double *w, double *E, int reps)
{
    double best = INFINITY;
    for (int r = 0; r < reps; r++) {
        double t0 = now();
        if (iso_solver_sweep(sv, m, n, w, E, NULL) != ISO_OK) return NAN;
        double t = now() - t0;
        if (t < best) best = t;
    }
    return best;
}

/* Effectivity sweeps of 1,000 and 100,000 points, then the CSV writing that
 * `isotune sweep` does on the last one. */
static int bench_sweep(const char *path)
{
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(path, &spec, &model);
    if (rc) return rc;
    iso_status st = ISO_ERR_INVALID;
    char msg[512] = "a bench rig has no effectivity sweep";
    iso_solver *sv = model ? iso_solver_create(model, NULL, &iso_spec_case(spec)->excitation, &st, msg,
                                               sizeof msg)
                           : NULL;
    const size_t sizes[2] = {1000, 100000};
    size_t nmax = sizes[1];
    double *w = NULL, *E = NULL;
    if (!sv) {
        fprintf(stderr, "isotune bench: %s: %s\n", path, msg);
        rc = cli_exit_code(st);
        goto done;
    }
    w = malloc(nmax * sizeof *w);
    E = malloc(nmax * ISO_NDIR * sizeof *E);
    if (!w || !E) {
        fprintf(stderr, "isotune bench: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    printf("isotune bench: %s (%zu DOF, six directions per point, one core)\n", path, iso_model_ndof(model));
    printf("%-8s %9s %14s\n", "method", "points", "us_per_point");
    for (int mi = 0; mi < 2; mi++) {
        iso_method m = mi == 0 ? ISO_METHOD_DIRECT : ISO_METHOD_MODAL;
        if (m == ISO_METHOD_MODAL && !iso_solver_has_modal(sv)) continue;
        for (int si = 0; si < 2; si++) {
            size_t n = sizes[si];
            /* 1 to 100 Hz, avoiding exact resonances by the irrational step. */
            for (size_t k = 0; k < n; k++) w[k] = ISO_HZ * (1.0 + 99.0 * ((double)k + 0.5) / (double)n);
            double t = time_sweep(sv, m, n, w, E, si == 0 ? 200 : 5);
            printf("%-8s %9zu %14.4f\n", m == ISO_METHOD_DIRECT ? "direct" : "modal", n, 1e6 * t / (double)n);
        }
    }
    FILE *devnull = fopen("/dev/null", "w");
    if (devnull) {
        static const int all[ISO_NDIR] = {1, 1, 1, 1, 1, 1};
        double t0 = now();
        iso_report_sweep_csv(devnull, nmax, w, E, all);
        double t = now() - t0;
        fclose(devnull);
        printf("csv_format %zu points: %.4f s\n", nmax, t);
    }
done:
    free(w);
    free(E);
    iso_solver_destroy(sv);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}

/* Transmissibility: a 10,000-point sweep plus both notches and buckets. */
static int bench_tr(const char *path)
{
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(path, &spec, &model);
    if (rc) return rc;
    iso_tr *tr = iso_tr_create();
    const size_t n = 10000;
    double *w = malloc(n * sizeof *w), *v = malloc(2 * n * sizeof *v);
    iso_status st = !tr || !w || !v ? ISO_ERR_NOMEM
                    : iso_spec_bench(spec) ? iso_tr_setup_bench(tr, iso_spec_bench(spec))
                                           : iso_tr_setup_element(tr, model, 0, -1);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune bench: %s: %s\n", path, st == ISO_ERR_NOMEM ? "out of memory" : iso_tr_message(tr));
        rc = cli_exit_code(st);
        goto done;
    }
    for (size_t k = 0; k < n; k++) w[k] = ISO_HZ * (10.0 + 90.0 * (double)k / (double)(n - 1));
    double best = INFINITY, best_an = INFINITY;
    iso_tr_result r;
    for (int rep = 0; rep < 20; rep++) {
        double t0 = now();
        st = iso_tr_sweep(tr, n, w, v);
        double t1 = now();
        if (st == ISO_OK) st = iso_tr_analyze(tr, NULL, &r);
        double t2 = now();
        if (st != ISO_OK) {
            fprintf(stderr, "isotune bench: %s: %s\n", path, iso_tr_message(tr));
            rc = cli_exit_code(st);
            goto done;
        }
        if (t2 - t0 < best) best = t2 - t0;
        if (t2 - t1 < best_an) best_an = t2 - t1;
    }
    printf("transmissibility %s: %zu-point sweep + %d notches and buckets: %.3f ms "
           "(analysis alone %.3f ms)\n",
           path, n, r.n_notches, 1e3 * best, 1e3 * best_an);
done:
    free(w);
    free(v);
    iso_tr_destroy(tr);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}

/* Optimizer: cost of one evaluation with and without all gradients, and a
 * full tuning per algorithm (in process; `hyperfine` measures whole runs). */
static int bench_opt(const char *path)
{
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(path, &spec, &model);
    if (rc) return rc;
    iso_problem *p = iso_problem_create();
    double *x = NULL, *gr = NULL, *g = NULL, *jac = NULL;
    iso_status st = p ? iso_problem_setup(p, spec) : ISO_ERR_NOMEM;
    if (st != ISO_OK) {
        fprintf(stderr, "isotune bench: %s: %s\n", path, p ? iso_problem_message(p) : "out of memory");
        rc = cli_exit_code(st);
        goto done;
    }
    size_t n = iso_problem_n_vars(p), m = iso_problem_n_constraints(p);
    x = malloc(n * sizeof *x);
    gr = malloc(n * sizeof *gr);
    g = malloc((m ? m : 1) * sizeof *g);
    jac = malloc((m ? m * n : 1) * sizeof *jac);
    if (!x || !gr || !g || !jac) {
        fprintf(stderr, "isotune bench: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    double f;
    iso_problem_start(p, x);
    const int reps = 2000;
    double best0 = INFINITY, best1 = INFINITY;
    for (int rep = 0; rep < 5; rep++) {
        double t0 = now();
        for (int k = 0; k < reps; k++) iso_problem_eval(p, x, &f, NULL, g, NULL);
        double t1 = now();
        for (int k = 0; k < reps; k++) iso_problem_eval(p, x, &f, gr, g, jac);
        double t2 = now();
        if (t1 - t0 < best0) best0 = t1 - t0;
        if (t2 - t1 < best1) best1 = t2 - t1;
    }
    printf("optimizer %s: %zu variables, %zu constraints\n", path, n, m);
    printf("  one evaluation: %.2f us without gradients, %.2f us with all gradients (ratio %.2f)\n",
           1e6 * best0 / reps, 1e6 * best1 / reps, best1 / best0);
    static const char *const algs[] = {"nlopt:LD_SLSQP", "nlopt:LD_MMA", "ipopt", "nlopt:LN_COBYLA",
                                       "nlopt:GN_DIRECT_L", "nlopt:GN_ISRES", "nlopt:AUGLAG", "nlopt:MLSL"};
    for (size_t a = 0; a < sizeof algs / sizeof algs[0]; a++) {
        iso_opt_settings s;
        iso_spec_optimizer_settings(spec, &s);
        snprintf(s.algorithm, sizeof s.algorithm, "%s", algs[a]);
        iso_opt_result r;
        char msg[256];
        double t0 = now();
        st = iso_optimize(p, &s, &r, msg, sizeof msg);
        double t = now() - t0;
        if (st == ISO_OK) {
            iso_problem_eval(p, r.x, &f, NULL, NULL, NULL);
            printf("  %-18s %-10s objective %.8g  %6zu evaluations  %9.3f ms\n", algs[a],
                   iso_opt_outcome_name(r.outcome), iso_problem_objective_si(p), r.evaluations, 1e3 * t);
        } else
            printf("  %-18s could not run: %s\n", algs[a], msg);
        iso_opt_result_free(&r);
    }
done:
    free(x);
    free(gr);
    free(g);
    free(jac);
    iso_problem_destroy(p);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}

int cmd_bench(int argc, char **argv)
{
    const char *pos[3];
    int rc = cli_parse(&cli_bench_cmd, argc, argv, pos);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if ((rc = bench_sweep(pos[0] ? pos[0] : "problems/kaman1968/case01.yaml"))) return rc;
    if ((rc = bench_tr(pos[1] ? pos[1] : "problems/iris/bo105-dual-bench.yaml"))) return rc;
    rc = bench_opt(pos[2] ? pos[2] : "problems/kaman1968/tune-case01.yaml");
    int wrc = cli_flush_stdout("bench");
    return rc ? rc : wrc;
}
