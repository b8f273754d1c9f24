/* Design problems from specs (objective.c) and the tuning problems.
 *  - Exact gradients vs fourth-order central finite differences, on every
 *    problem file with a design: section, at the start and at an interior
 *    point: relative error <= 1e-6 of each row's largest entry.
 *  - tune-caseNN: Ipopt, SLSQP and MMA agree on the optimum weight within
 *    0.5 %; every result is feasible when its tuned spec is written, read
 *    back and solved; the weight read back equals the optimizer's.
 *  - Published anchor (Table IX): at R/r = -4 case 6's weight falls as 1/delta,
 *    91.602 lb at 0.050 in and 45.800 lb at 0.100 in (0.1 %: the 1968 bars
 *    sit 0.005-0.06 % off exact tuning).
 *  - Which 1968 designs violate the criteria (case 1: E_y(1/rev) = 0.89).
 *  - An infeasible problem is reported as infeasible by every algorithm.
 *  - Envelope variants: the optimum R/r is interior where the file says so.
 *  - Determinism: the same spec gives the same bits. */
#include "isotune.h"
#include "testutil.h"
#include "internal.h" /* iso_element_rows */

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LBF 4.4482216152605

typedef struct {
    iso_spec *spec;
    iso_model *model;
    iso_problem *p;
} loaded;

static int load_text(const char *text, const char *name, loaded *L)
{
    L->spec = iso_spec_create();
    L->model = iso_model_create();
    L->p = iso_problem_create();
    if (!tu_check(iso_spec_load_string(L->spec, text, strlen(text), name, NULL) == ISO_OK, "%s: %s",
                  name, iso_spec_message(L->spec)))
        return 0;
    return tu_check(iso_problem_setup(L->p, L->spec) == ISO_OK, "%s: setup: %s", name,
                    iso_problem_message(L->p));
}

static int load_path(const char *rel, loaded *L)
{
    char *t = tu_read_file(tu_path(rel));
    if (!tu_check(t != NULL, "read %s", rel)) return 0;
    int ok = load_text(t, rel, L);
    free(t);
    return ok;
}

static void unload(loaded *L)
{
    iso_problem_destroy(L->p);
    iso_model_destroy(L->model);
    iso_spec_destroy(L->spec);
}

static double worst_grad;

static void gradient_check(const char *rel)
{
    loaded L;
    if (load_path(rel, &L)) worst_grad = fmax(worst_grad, tu_gradient_check(L.p, rel));
    unload(&L);
}

/* Optimise; return the weight (lbf) or NAN. Checks the tuned spec re-solves
 * feasibly to the same weight. */
/* iso_optimize on L's problem with the spec's settings (returned in *s)
 * and algorithm alg. */
static iso_status optimize_alg(loaded *L, const char *alg, iso_opt_settings *s, iso_opt_result *r, char *msg,
                               size_t ms)
{
    iso_spec_optimizer_settings(L->spec, s);
    snprintf(s->algorithm, sizeof s->algorithm, "%s", alg);
    return iso_optimize(L->p, s, r, msg, ms);
}

static double run(const char *text, const char *name, const char *alg, iso_opt_outcome *outcome,
                  double *rho, int recheck)
{
    loaded L;
    double W = NAN;
    if (!load_text(text, name, &L)) {
        unload(&L);
        return NAN;
    }
    iso_opt_settings s;
    iso_spec_optimizer_settings(L.spec, &s);
    snprintf(s.algorithm, sizeof s.algorithm, "%s", alg);
    iso_opt_result r;
    char msg[512];
    iso_status st = iso_optimize(L.p, &s, &r, msg, sizeof msg);
    if (!tu_check(st == ISO_OK, "%s %s: %s", name, alg, msg)) goto out;
    *outcome = r.outcome;
    double f;
    iso_problem_eval(L.p, r.x, &f, NULL, NULL, NULL);
    W = iso_problem_objective_si(L.p) / LBF;
    /* The bars alone (an envelope problem also counts their structure). */
    double Wbars = iso_model_isolator_mass(iso_problem_model(L.p)) * iso_spec_case(L.spec)->gravity / LBF;
    if (rho) {
        *rho = NAN;
        for (size_t k = 0; k < iso_problem_n_vars(L.p); k++)
            if (!strcmp(iso_problem_var_name(L.p, k), "R_over_r")) *rho = iso_problem_var_value(L.p, k, r.x[k]);
    }
    if (recheck && r.outcome <= ISO_OPT_FEASIBLE) {
        /* Write the tuned spec, read it back, solve: the constraints hold. */
        char *buf = NULL;
        size_t len = 0;
        FILE *mem = open_memstream(&buf, &len);
        tu_check(iso_problem_write_spec(L.p, r.x, mem) == ISO_OK, "%s: write tuned spec", name);
        fclose(mem);
        iso_spec *t = iso_spec_create();
        iso_model *tm = iso_model_create();
        iso_solution sol;
        memset(&sol, 0, sizeof sol);
        if (tu_check(iso_spec_load_string(t, buf, len, "tuned", NULL) == ISO_OK, "%s: tuned spec loads: %s",
                     name, iso_spec_message(t)) &&
            tu_check(iso_model_build(tm, iso_spec_model_def(t)) == ISO_OK, "tuned builds") &&
            tu_check(iso_solve(tm, iso_spec_case(t), NULL, &sol, NULL, 0) == ISO_OK, "tuned solves")) {
            tu_close(sol.isolator_weight_n / LBF, Wbars, 1e-9, 0, "%s %s: tuned spec's bar weight", name, alg);
            tu_check(sol.static_deflection_m <= 0.10 * 0.0254 * (1 + 1e-6), "%s: deflection %.6g in", name,
                     sol.static_deflection_m / 0.0254);
            for (size_t k = 0; k < sol.n_elastic; k++)
                tu_check(sol.frequency_hz[k] >= 1.05 * sol.harmonics[0].omega / (2 * 3.14159265358979) * (1 - 1e-6),
                         "%s: mode %zu above 1.05 x 1/rev", name, k + 1);
            static const int five[5] = {ISO_PITCH, ISO_X, ISO_Z, ISO_Y, ISO_ROLL};
            for (int d = 0; d < 5; d++) {
                tu_check(sol.effectivity[0][five[d]] >= 0.9 * (1 - 1e-6), "%s: E_%s(1/rev) = %.6g >= 0.9", name,
                         iso_direction_name(five[d]), sol.effectivity[0][five[d]]);
                for (int h = 2; h < 5; h++)
                    tu_check(sol.effectivity[h][five[d]] >= 1 - 1e-6, "%s: E_%s(%s) >= 1", name,
                             iso_direction_name(five[d]), sol.harmonics[h].label);
            }
            tu_check(sol.effectivity[1][ISO_PITCH] >= 1 - 1e-6 && sol.effectivity[1][ISO_X] >= 1 - 1e-6,
                     "%s: E(N/rev) >= 1 in pitch and x", name);
        }
        iso_solution_free(&sol);
        iso_model_destroy(tm);
        iso_spec_destroy(t);
        free(buf);
    }
    iso_opt_result_free(&r);
out:
    unload(&L);
    return W;
}

static void tuning_problems(void)
{
    static const int cases[5] = {1, 4, 6, 8, 12};
    static const char *const variants[3] = {"", "-fixed-rho", "-envelope"};
    static const char *const algs[3] = {"nlopt:LD_SLSQP", "ipopt", "nlopt:LD_MMA"};
    printf("%-32s %12s %12s %12s  R/r\n", "problem", algs[0], algs[1], algs[2]);
    for (int c = 0; c < 5; c++)
        for (int v = 0; v < 3; v++) {
            char rel[96];
            snprintf(rel, sizeof rel, "problems/kaman1968/tune-case%02d%s.yaml", cases[c], variants[v]);
            char *text = tu_read_file(tu_path(rel));
            if (!tu_check(text != NULL, "read %s", rel)) continue;
            double W[3], rho = NAN;
            for (int a = 0; a < 3; a++) {
                iso_opt_outcome oc = ISO_OPT_FAILED;
                W[a] = run(text, rel, algs[a], &oc, a == 0 ? &rho : NULL, a < 2);
                tu_check(oc == ISO_OPT_OPTIMAL || oc == ISO_OPT_FEASIBLE, "%s %s: outcome %s", rel, algs[a],
                         iso_opt_outcome_name(oc));
            }
            printf("%-32s %12.5f %12.5f %12.5f  %.4f\n", rel + 19, W[0], W[1], W[2], rho);
            for (int a = 1; a < 3; a++)
                tu_close(W[a], W[0], 0.005, 0, "%s: %s vs %s optimum weight", rel, algs[a], algs[0]);
            if (v == 2 && cases[c] >= 6)
                tu_check(rho > -12 * 0.99 && rho < -2 * 1.01, "%s: interior optimum R/r = %.4f", rel, rho);
            /* Published anchor, Table IX: case 6 at R/r = -4. */
            if (cases[c] == 6 && v == 1) {
                tu_close(W[0], 45.800, 0.001, 0, "case 6, R/r -4, delta 0.10 in: Table IX weight (lb)");
                char *t5 = tu_replace(text, "max: \"0.10 in\"", "max: \"0.050 in\"");
                iso_opt_outcome oc;
                double W5 = run(t5, "tune-case06-fixed-rho at 0.050 in", algs[0], &oc, NULL, 0);
                tu_close(W5, 91.602, 0.001, 0, "case 6, R/r -4, delta 0.050 in: Table IX weight (lb)");
                tu_close(W5 / W[0], 2.0, 1e-6, 0, "weight falls as 1/delta");
                free(t5);
            }
            free(text);
        }
}

/* The 1968 designs themselves against the criteria (the start of each
 * tune problem is the 1968 design, exactly tuned). */
static void designs_1968(void)
{
    static const int cases[5] = {1, 4, 6, 8, 12};
    for (int c = 0; c < 5; c++) {
        char rel[96];
        snprintf(rel, sizeof rel, "problems/kaman1968/tune-case%02d.yaml", cases[c]);
        loaded L;
        if (!load_path(rel, &L)) {
            unload(&L);
            continue;
        }
        size_t n = iso_problem_n_vars(L.p), m = iso_problem_n_constraints(L.p);
        double *x = malloc(n * sizeof *x), *g = malloc(m * sizeof *g), f;
        iso_problem_start(L.p, x);
        iso_problem_eval(L.p, x, &f, NULL, g, NULL);
        int bad = 0;
        for (size_t i = 0; i < m; i++)
            if (g[i] > 1e-6) { /* the files' constraint_tol */
                double v, lim;
                int lo;
                iso_problem_constraint_report(L.p, i, g, &v, &lim, &lo);
                printf("  1968 case %d violates %s: %.4g\n", cases[c], iso_problem_constraint_name(L.p, i), v);
                bad++;
                if (cases[c] == 1 && strstr(iso_problem_constraint_name(L.p, i), "E_y(1/rev)"))
                    tu_close(v, 0.89, 0, 0.005, "case 1: E_y(1/rev) as Table XI prints (.89)");
            }
        if (cases[c] == 1) tu_check(bad > 0, "case 1's 1968 design is infeasible (E_y(1/rev) < 0.90)");
        if (!bad) printf("  1968 case %d meets every criterion\n", cases[c]);
        free(x);
        free(g);
        unload(&L);
    }
}

static void infeasible(void)
{
    char *text = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    if (!text) return;
    /* A bar weight below any reachable one. */
    char *t = tu_replace(text, "  - {quantity: static_deflection, max: \"0.10 in\"}",
                      "  - {quantity: static_deflection, max: \"0.10 in\"}\n"
                      "  - {quantity: isolator_weight, max: \"0.5 lbf\"}");
    static const char *const algs[4] = {"nlopt:LD_SLSQP", "ipopt", "nlopt:LD_MMA", "nlopt:LN_COBYLA"};
    for (int a = 0; a < 4; a++) {
        iso_opt_outcome oc = ISO_OPT_OPTIMAL;
        run(t, "infeasible tune-case01", algs[a], &oc, NULL, 0);
        tu_check(oc == ISO_OPT_INFEASIBLE, "%s reports the infeasible problem as infeasible (%s)", algs[a],
                 iso_opt_outcome_name(oc));
    }
    free(t);
    free(text);
}

/* tests/data/design: SLSQP's result, written as a tuned spec and read back,
 * solves to the figures of the optimizer's own model (the written values in
 * the right unit, frame and place: mirrored and relative_to coordinates,
 * totals, weights for masses, mixed units). */
static void design_roundtrip(void)
{
    static const char *const files[] = {"grad-bars-untuned", "grad-davi-damped-tune", "grad-si-conditions",
                                        "grad-explicit-bodies", "grad-bar-I0", "grad-mixed-frames",
                                        "grad-si-mixed-units"};
    for (size_t fi = 0; fi < sizeof files / sizeof files[0]; fi++) {
        char rel[128];
        snprintf(rel, sizeof rel, "tests/data/design/%s.yaml", files[fi]);
        loaded L;
        if (!load_path(rel, &L)) {
            unload(&L);
            continue;
        }
        iso_opt_settings s;
        iso_opt_result r;
        char msg[512];
        iso_status st = optimize_alg(&L, "nlopt:LD_SLSQP", &s, &r, msg, sizeof msg);
        if (tu_check(st == ISO_OK && r.outcome <= ISO_OPT_FEASIBLE, "%s: SLSQP ends feasible (%s)", rel, msg)) {
            double f;
            iso_problem_eval(L.p, r.x, &f, NULL, NULL, NULL);
            iso_solution a, b;
            memset(&a, 0, sizeof a);
            memset(&b, 0, sizeof b);
            tu_check(iso_solve(iso_problem_model(L.p), iso_spec_case(L.spec), NULL, &a, NULL, 0) == ISO_OK,
                     "%s: the optimum solves", rel);
            char *buf = NULL;
            size_t len = 0;
            FILE *mem = open_memstream(&buf, &len);
            tu_check(iso_problem_write_spec(L.p, r.x, mem) == ISO_OK, "%s: write tuned spec", rel);
            fclose(mem);
            iso_spec *t = iso_spec_create();
            iso_model *tm = iso_model_create();
            if (tu_check(iso_spec_load_string(t, buf, len, "tuned", NULL) == ISO_OK, "%s: tuned spec loads: %s", rel,
                         iso_spec_message(t)) &&
                tu_check(iso_model_build(tm, iso_spec_model_def(t)) == ISO_OK, "%s: tuned builds", rel) &&
                tu_check(iso_solve(tm, iso_spec_case(t), NULL, &b, NULL, 0) == ISO_OK, "%s: tuned solves", rel)) {
                tu_close(b.isolator_weight_n, a.isolator_weight_n, 1e-12, 0, "%s: weight read back", rel);
                tu_close(b.static_deflection_m, a.static_deflection_m, 1e-12, 0, "%s: deflection read back", rel);
                tu_check(a.n_elastic == b.n_elastic && a.n_harmonics == b.n_harmonics, "%s: same modes, harmonics",
                         rel);
                for (size_t k = 0; k < a.n_elastic && k < b.n_elastic; k++)
                    tu_close(b.frequency_hz[k], a.frequency_hz[k], 1e-11, 0, "%s: mode %zu read back", rel, k + 1);
                /* Near a notch E is ill-conditioned (1e-8 relative at E ~ 3e8). */
                for (size_t h = 0; h < a.n_harmonics && h < b.n_harmonics; h++)
                    for (int d = 0; d < ISO_NDIR; d++)
                        if (isfinite(a.effectivity[h][d]) && a.effectivity[h][d] < 1e6)
                            tu_close(b.effectivity[h][d], a.effectivity[h][d], 1e-9, 1e-15,
                                     "%s: E_%s(%s) read back", rel, iso_direction_name(d), a.harmonics[h].label);
            }
            iso_solution_free(&a);
            iso_solution_free(&b);
            iso_model_destroy(tm);
            iso_spec_destroy(t);
            free(buf);
        }
        iso_opt_result_free(&r);
        unload(&L);
    }
}

/* A tuning target's bounds read like the tune: key: "0.9N/rev" was refused
 * ("unknown unit \"rev\"") though tune: N/rev is how the bars are tuned.
 * The harmonic bounds give the same problem as the same bounds in Hz. */
static void tune_bounds_harmonic(void)
{
    char *text = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    if (!text) return;
    const char *var = "    - {name: K, field: K, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], range: [0.2, 5], scale: log}";
    char *th = tu_replace(text, var, "    - {name: t, field: tune, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], "
                                     "bounds: [\"0.9N/rev\", \"1.1N/rev\"]}");
    /* N/rev = 2 x 413 rpm = 13.7667 Hz */
    char *tz = tu_replace(text, var, "    - {name: t, field: tune, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], "
                                     "bounds: [\"12.39 Hz\", \"15.143333333333333 Hz\"]}");
    if (!tu_check(th && tz, "tune bounds: variants")) return;
    loaded A, B;
    int okA = load_text(th, "tune bounds N/rev", &A), okB = load_text(tz, "tune bounds Hz", &B);
    if (okA && okB) {
        size_t k = 1;
        tu_check(!strcmp(iso_problem_var_name(A.p, k), "t"), "tune bounds: variable t");
        double wN = 2 * 413 * 2 * 3.14159265358979323846 / 60;
        tu_close(iso_problem_var_value(A.p, k, 0), 0.9 * wN, 1e-12, 0, "tune bounds: 0.9N/rev (rad/s)");
        tu_close(iso_problem_var_value(A.p, k, 1), 1.1 * wN, 1e-12, 0, "tune bounds: 1.1N/rev (rad/s)");
        tu_close(iso_problem_var_value(B.p, k, 1), iso_problem_var_value(A.p, k, 1), 1e-12, 0,
                 "tune bounds: N/rev and Hz agree");
        worst_grad = fmax(worst_grad, tu_gradient_check(A.p, "tune bounds N/rev"));
    }
    unload(&A);
    unload(&B);
    free(th);
    free(tz);
    free(text);
}

/* The dual-frequency IRIS problem: algorithms agree; the tuned unit keeps its
 * notches on 4/rev and 8/rev and its figures read back identically. */
static void dual_iris(void)
{
    char *text = tu_read_file(tu_path("problems/iris/bo105-dual-tune.yaml"));
    if (!tu_check(text != NULL, "read bo105-dual-tune.yaml")) return;
    static const char *const algs[4] = {"nlopt:LD_SLSQP", "ipopt", "nlopt:LD_MMA", "nlopt:AUGLAG"};
    double best[4];
    for (int a = 0; a < 4; a++) {
        loaded L;
        best[a] = NAN;
        if (!load_text(text, "bo105-dual-tune", &L)) {
            unload(&L);
            continue;
        }
        iso_opt_settings s;
        iso_opt_result r;
        char msg[512];
        if (tu_check(optimize_alg(&L, algs[a], &s, &r, msg, sizeof msg) == ISO_OK, "dual %s: %s", algs[a], msg)) {
            tu_check(r.outcome <= ISO_OPT_FEASIBLE, "dual %s: %s", algs[a], iso_opt_outcome_name(r.outcome));
            double f;
            iso_problem_eval(L.p, r.x, &f, NULL, NULL, NULL);
            best[a] = -iso_problem_objective_si(L.p);
            /* Read the tuned rig back: notches on target, buckets as optimised. */
            char *buf = NULL;
            size_t len = 0;
            FILE *mem = open_memstream(&buf, &len);
            iso_problem_write_spec(L.p, r.x, mem);
            fclose(mem);
            iso_spec *t = iso_spec_create();
            if (tu_check(iso_spec_load_string(t, buf, len, "tuned dual", NULL) == ISO_OK, "tuned dual loads: %s",
                         iso_spec_message(t))) {
                iso_tr *tr = iso_tr_create();
                iso_tr_result res;
                iso_tr_setup_bench(tr, iso_spec_bench(t));
                iso_tr_analyze(tr, NULL, &res);
                double w4 = 2 * 3.14159265358979323846 * 4 * 424 / 60.0;
                tu_close(res.notch_hz[0] * 2 * 3.14159265358979323846, w4, 1e-12, 0, "tuned dual: 4/rev notch");
                tu_close(res.notch_hz[1] * 2 * 3.14159265358979323846, 2 * w4, 1e-12, 0, "tuned dual: 8/rev notch");
                tu_close(res.bucket_width_fraction[0] + res.bucket_width_fraction[1], best[a], 1e-9, 0,
                         "tuned dual: bucket sum read back");
                tu_check(res.tr_at_notch[1] <= 0.1 * (1 + 1e-6), "tuned dual: TR(8/rev) <= 0.1");
                const iso_element *u = iso_tr_unit(tr);
                tu_check((u->mass + u->m3) * iso_spec_case(t)->gravity / LBF <= 20 * (1 + 1e-6),
                         "tuned dual: weight <= 20 lb");
                iso_tr_destroy(tr);
            }
            iso_spec_destroy(t);
            free(buf);
        }
        iso_opt_result_free(&r);
        unload(&L);
    }
    printf("dual IRIS: bucket sums %.6f %.6f %.6f %.6f (SLSQP, Ipopt, MMA, AUGLAG)\n", best[0], best[1], best[2],
           best[3]);
    for (int a = 1; a < 4; a++) tu_close(best[a], best[1], 0.005, 0, "dual IRIS: %s vs Ipopt", algs[a]);
    tu_check(best[1] > 0.2, "dual IRIS: buckets widened from 13.8 %% to %.1f %%", 100 * best[1]);
    free(text);
}

/* An "optimal" claim is a KKT point. MMA's xtol stop on the compound
 * problem came at +0.373 (the start is -1.346, SLSQP's and Ipopt's optimum
 * -1.1727: lower is better), with the bar mass M inside its range and its
 * derivative unbalanced (KKT residual 1), and was reported "optimal". Now
 * the check restarts MMA from there once; whatever the outcome, an optimal
 * one must be at the optimum, and a feasible one says why. The residual is
 * checked here against central differences of f, not with the library's
 * own function: with no active constraint and M inside its bounds, the
 * derivative of f along M alone must vanish at a KKT point. */
static void compound_mma_claim(void)
{
    char *text = tu_read_file(tu_path("problems/kaman1968/tune-case27-compound.yaml"));
    if (!tu_check(text != NULL, "read tune-case27-compound.yaml")) return;
    static const char *const algs[2] = {"nlopt:LD_SLSQP", "nlopt:LD_MMA"};
    double fs = NAN;
    for (int a = 0; a < 2; a++) {
        loaded L;
        if (!load_text(text, "tune-case27-compound", &L)) {
            unload(&L);
            break;
        }
        iso_opt_settings s;
        iso_opt_result r;
        char msg[512];
        if (tu_check(optimize_alg(&L, algs[a], &s, &r, msg, sizeof msg) == ISO_OK, "compound %s: %s", algs[a], msg)) {
            if (a == 0) fs = r.f;
            printf("compound %s: %s, f %.9g, KKT residual %.3g, %zu evaluations\n", algs[a],
                   iso_opt_outcome_name(r.outcome), r.f, r.kkt_residual, r.evaluations);
            tu_check(r.outcome == ISO_OPT_OPTIMAL || r.outcome == ISO_OPT_FEASIBLE, "compound %s: %s", algs[a],
                     iso_opt_outcome_name(r.outcome));
            if (r.outcome == ISO_OPT_OPTIMAL) {
                tu_check(r.kkt_residual <= s.kkt_tol, "compound %s: optimal with KKT residual %.3g", algs[a],
                         r.kkt_residual);
                tu_close(r.f, fs, 1e-6, 0, "compound %s: optimal at SLSQP's optimum", algs[a]);
            } else {
                tu_check(strstr(r.reason, "not a KKT point") != NULL, "compound %s: feasible says why (%s)",
                         algs[a], r.reason);
            }
            /* f's derivative along M (variable 0) by central differences,
             * against |f|: at a KKT point with nothing active it vanishes. */
            size_t n = iso_problem_n_vars(L.p), m = iso_problem_n_constraints(L.p);
            double *x = malloc(n * sizeof *x), *g = malloc((m + 1) * sizeof *g), fp, fm, lo[16], hi[16];
            iso_problem_bounds(L.p, lo, hi);
            memcpy(x, r.x, n * sizeof *x);
            int inside = x[0] > lo[0] + 1e-6 * (hi[0] - lo[0]) && x[0] < hi[0] - 1e-6 * (hi[0] - lo[0]);
            int none_active = 1;
            for (size_t i = 0; i < m; i++) none_active = none_active && r.g[i] < -1e-5;
            double h = 1e-6 * (hi[0] - lo[0]);
            x[0] = r.x[0] + h;
            iso_problem_eval(L.p, x, &fp, NULL, g, NULL);
            x[0] = r.x[0] - h;
            iso_problem_eval(L.p, x, &fm, NULL, g, NULL);
            double d = (fp - fm) / (2 * h);
            printf("compound %s: M inside its bounds %d, no constraint active %d, df/dM %.3g\n", algs[a], inside,
                   none_active, d);
            if (r.outcome == ISO_OPT_OPTIMAL && inside && none_active)
                tu_check(fabs(d) <= 1e-5 * fmax(1, fabs(r.f)), "compound %s: optimal, yet df/dM = %.3g", algs[a], d);
            free(x);
            free(g);
        }
        iso_opt_result_free(&r);
        unload(&L);
    }
    free(text);
}

/* Compound (case 27): the smallest E_z(N/rev) over 85-100 % rpm. SLSQP,
 * Ipopt and MMA agree and improve on the 1968 design's 3.84 (soft-min). */
static void compound_band(void)
{
    char *text = tu_read_file(tu_path("problems/kaman1968/tune-case27-band.yaml"));
    if (!tu_check(text != NULL, "read tune-case27-band.yaml")) return;
    static const char *const algs[3] = {"nlopt:LD_SLSQP", "ipopt", "nlopt:LD_MMA"};
    double e[3];
    for (int a = 0; a < 3; a++) {
        iso_opt_outcome oc = ISO_OPT_FAILED;
        /* run() returns the objective in SI over LBF: here -softmin(ln E_z). */
        double v = run(text, "tune-case27-band", algs[a], &oc, NULL, 0);
        e[a] = exp(-v * LBF);
        /* MMA's xtol stop is 8e-5 from a KKT point here (its restart too):
         * "feasible", and within 0.5 % of the others below. */
        tu_check(oc == ISO_OPT_OPTIMAL || (a == 2 && oc == ISO_OPT_FEASIBLE), "band %s: %s", algs[a],
                 iso_opt_outcome_name(oc));
    }
    printf("compound band: min E_z(N/rev) over 85-100 %% rpm %.4f %.4f %.4f (SLSQP, Ipopt, MMA)\n", e[0], e[1],
           e[2]);
    tu_close(e[1], e[0], 0.005, 0, "band: Ipopt vs SLSQP");
    tu_close(e[2], e[0], 0.005, 0, "band: MMA vs SLSQP");
    tu_check(e[0] > 3.84, "band: better than the 1968 design's 3.84 (%.4f)", e[0]);
    free(text);
}

static void determinism(void)
{
    char *text = tu_read_file(tu_path("problems/kaman1968/tune-case04.yaml"));
    if (!text) return;
    iso_opt_outcome o1, o2;
    double a = run(text, "tune-case04 #1", "nlopt:LD_SLSQP", &o1, NULL, 0);
    double b = run(text, "tune-case04 #2", "nlopt:LD_SLSQP", &o2, NULL, 0);
    tu_check(a == b && o1 == o2, "same spec, same bits (%.17g vs %.17g)", a, b);
    free(text);
}

/* The certification's unit and the budgets (review of 2026-12-24):
 *  - the objective times a constant (weight 1e-7) has the same optimum,
 *    and "optimal" still means a KKT point: tune-case04-envelope with Ipopt
 *    and SLSQP, against the unweighted run (Ipopt stopped at 424.96 N for
 *    403.88 N when the KKT test was absolute below a gradient of 1);
 *  - COBYLA's "optimal" is checked too (gradients at the end only): at
 *    xtol_rel 0.3 on tune-case08-envelope it is not a KKT point;
 *  - an explicit max_evaluations equal to the old default (2000) bounds a
 *    global run; 0 gives it global_max_evaluations;
 *  - a start that is already optimal (tune-case12-fixed-rho) is not a stall. */
static void certification_and_budgets(void)
{
    char *t = tu_read_file(tu_path("problems/kaman1968/tune-case04-envelope.yaml"));
    if (!tu_check(t != NULL, "tune-case04-envelope")) return;
    const char *key = "\nobjective: isolator_weight";
    char *at = strstr(t, key);
    if (tu_check(at != NULL, "tune-case04-envelope: objective line")) {
        char *eol = strchr(at + 1, '\n');
        size_t len = strlen(t) + 128;
        char *w = malloc(len);
        snprintf(w, len, "%.*s\nobjective: [{minimize: isolator_weight, weight: 1e-7}]%s", (int)(at - t), t, eol);
        static const char *algs[2] = {"ipopt", "nlopt:LD_SLSQP"};
        for (int k = 0; k < 2; k++) {
            double W[2] = {NAN, NAN};
            for (int weighted = 0; weighted < 2; weighted++) {
                loaded L;
                if (load_text(weighted ? w : t, weighted ? "case04 weight 1e-7" : "case04", &L)) {
                    iso_opt_settings s;
                    iso_opt_result r;
                    char msg[512];
                    if (tu_check(optimize_alg(&L, algs[k], &s, &r, msg, sizeof msg) == ISO_OK, "%s: %s", algs[k], msg)) {
                        tu_check(r.outcome == ISO_OPT_OPTIMAL && r.kkt_residual <= 1e-6,
                                 "case04-envelope%s %s: optimal, KKT %.3g (%s)", weighted ? " weight 1e-7" : "",
                                 algs[k], r.kkt_residual, iso_opt_outcome_name(r.outcome));
                        double f;
                        iso_problem_eval(L.p, r.x, &f, NULL, NULL, NULL);
                        W[weighted] = iso_model_isolator_mass(iso_problem_model(L.p));
                    }
                    iso_opt_result_free(&r);
                }
                unload(&L);
            }
            tu_close(W[1], W[0], 1e-6, 0, "case04-envelope %s: the bars' mass with weight 1e-7 vs 1", algs[k]);
        }
        free(w);
    }
    free(t);

    char *c8 = tu_read_file(tu_path("problems/kaman1968/tune-case08-envelope.yaml"));
    char *xt = c8 ? strstr(c8, "xtol_rel: ") : NULL;
    if (tu_check(xt != NULL, "tune-case08-envelope: xtol_rel")) {
        size_t len = strlen(c8) + 32;
        char *v = malloc(len);
        const char *rest = xt + strcspn(xt, ",}\n");
        snprintf(v, len, "%.*sxtol_rel: 0.3%s", (int)(xt - c8), c8, rest);
        loaded L;
        if (load_text(v, "case08 xtol 0.3", &L)) {
            iso_opt_settings s;
            iso_opt_result r;
            char msg[512];
            if (tu_check(optimize_alg(&L, "nlopt:LN_COBYLA", &s, &r, msg, sizeof msg) == ISO_OK, "COBYLA: %s", msg))
                tu_check(r.outcome == ISO_OPT_FEASIBLE && r.kkt_residual > 1e-6,
                         "COBYLA at xtol_rel 0.3: feasible, not a KKT point (%s, KKT %.3g)",
                         iso_opt_outcome_name(r.outcome), r.kkt_residual);
            iso_opt_result_free(&r);
        }
        unload(&L);
        free(v);
    }
    free(c8);

    loaded L;
    memset(&L, 0, sizeof L);
    if (load_path("problems/kaman1968/tune-case01.yaml", &L)) {
        for (int given = 0; given < 2; given++) {
            iso_opt_settings s;
            iso_spec_optimizer_settings(L.spec, &s);
            snprintf(s.algorithm, sizeof s.algorithm, "nlopt:GN_ISRES");
            s.max_evaluations = given ? 2000 : 0;
            iso_opt_result r;
            char msg[512];
            if (tu_check(iso_optimize(L.p, &s, &r, msg, sizeof msg) == ISO_OK, "ISRES: %s", msg)) {
                if (given)
                    tu_check(r.evaluations <= 2001, "ISRES, max_evaluations 2000 given: %zu evaluations",
                             r.evaluations);
                else
                    tu_check(r.evaluations > 2001 && r.evaluations <= 20001 + 10,
                             "ISRES, max_evaluations 0: global_max_evaluations (20000): %zu evaluations", r.evaluations);
            }
            iso_opt_result_free(&r);
        }
    }
    unload(&L);

    memset(&L, 0, sizeof L);
    if (load_path("problems/kaman1968/tune-case12-fixed-rho.yaml", &L)) {
        iso_opt_settings s;
        iso_opt_result r;
        char msg[512];
        if (tu_check(optimize_alg(&L, "nlopt:LD_SLSQP", &s, &r, msg, sizeof msg) == ISO_OK, "%s", msg))
            tu_check(r.outcome == ISO_OPT_OPTIMAL && !r.stalled && strstr(r.reason, "already a KKT point"),
                     "an optimal start: optimal, not stalled (%s, stalled %d: %s)", iso_opt_outcome_name(r.outcome),
                     r.stalled, r.reason);
        iso_opt_result_free(&r);
    }
    unload(&L);
}

/* gradient_check on every file of directory dir (relative to the source
 * root) whose name begins with prefix; returns how many. */
static int gradient_check_dir(const char *dir, const char *prefix)
{
    DIR *d = opendir(tu_path(dir));
    int files = 0;
    if (!tu_check(d != NULL, "%s", dir)) return 0;
    struct dirent *e;
    char names[64][64];
    int nn = 0;
    while ((e = readdir(d)) && nn < 64)
        if (!strncmp(e->d_name, prefix, strlen(prefix))) snprintf(names[nn++], 64, "%.60s", e->d_name);
    closedir(d);
    for (int i = 0; i < nn; i++) {
        char rel[192];
        snprintf(rel, sizeof rel, "%.100s/%.64s", dir, names[i]);
        gradient_check(rel);
        files++;
    }
    return files;
}

/* A dual bar tuned by its notches in an aircraft keeps them on their
 * targets at every design (its bar mass and K3, or M3, follow the closed
 * form): across the box of grad-dual-damped.yaml (two dual bars with M3
 * given, every dual-bar field designed) and grad-dual-k3.yaml (K3 given,
 * absorber below), each built model's dual bars have their notches at
 * N/rev and 2N/rev to rounding, while the derived masses move. */
static void dual_aircraft_notches(const char *rel, int n_dual)
{
    loaded L;
    if (!load_path(rel, &L)) {
        unload(&L);
        return;
    }
    const double wN = 2 * 3.14159265358979323846 * 2 * 413 / 60.0;
    size_t n = iso_problem_n_vars(L.p);
    double x[32], m0[2] = {NAN, NAN}, m1[2] = {NAN, NAN};
    int seen = 0;
    for (int pt = 0; pt < 5 && n <= 32; pt++) {
        for (size_t k = 0; k < n; k++) x[k] = fmod(0.137 + 0.618 * (double)(pt * (int)n + (int)k), 1.0);
        double f;
        if (!tu_check(iso_problem_eval(L.p, x, &f, NULL, NULL, NULL) == ISO_OK, "%s point %d: %s", rel, pt,
                      iso_problem_message(L.p)))
            continue;
        const iso_model *m = iso_problem_model(L.p);
        for (size_t e = 0; e < iso_model_n_elements(m); e++) {
            const iso_element *el = iso_model_element(m, e);
            if (el->kind != ISO_ELEMENT_DUAL_BAR) continue;
            double nt[2];
            if (!tu_check(iso_model_notches(m, e, nt) == 2, "%s point %d: %s has two notches", rel, pt, el->name))
                continue;
            tu_close(nt[0], wN, 1e-12, 0, "%s point %d: %s notch 1 on N/rev", rel, pt, el->name);
            tu_close(nt[1], 2 * wN, 1e-12, 0, "%s point %d: %s notch 2 on 2N/rev", rel, pt, el->name);
            seen++;
            if (!strcmp(el->name, "iris")) {
                double *dst = pt == 0 ? m0 : m1;
                dst[0] = el->mass;
                dst[1] = el->m3;
            }
        }
    }
    tu_check(seen == 5 * n_dual, "%s: %d dual bars x 5 designs checked (%d)", rel, n_dual, seen);
    tu_check(fabs(m1[0] - m0[0]) > 1e-3 * m0[0] && fabs(m1[1] - m0[1]) > 1e-3 * m0[1],
             "%s: the bar mass and M3 move with the design (%g, %g kg; %g, %g kg)", rel, m0[0], m1[0], m0[1], m1[1]);
    unload(&L);
}

/* travel's quasi-static deflection with a dual bar's absorber: delta_1 =
 * g (m_S / m_z)(m_F + sum M rho e_z^2 + sum M3 lambda e_z^2) / K_v (the
 * absorber rides on K3 at a constant stretch under a rigid acceleration)
 * against the free model itself: K q = f - M U U^T f under the hub's
 * vertical m_S g, with the six rigid modes U (M-orthonormal) relieving the
 * load, solved as (K + M U U^T M) q = f - M U U^T f (the rigid part of q is
 * then 0 and the stretch is the same). grad-dual-weight.yaml is symmetric
 * about its vertical axis: every vertical element stretches by z_R - z_F. */
void dgesv_(int *n, int *nrhs, double *a, int *lda, int *ipiv, double *b, int *ldb, int *info);
static void dual_travel_inertia_relief(void)
{
    char *t = tu_read_file(tu_path("tests/data/design/grad-dual-weight.yaml"));
    if (!tu_check(t != NULL, "read grad-dual-weight.yaml")) return;
    char *cut = strstr(t, "\nconstraints:");
    if (!tu_check(cut != NULL, "grad-dual-weight.yaml has constraints")) {
        free(t);
        return;
    }
    strcpy(cut, "\nconstraints:\n  - {quantity: travel, max: \"0.5 in\", gust: 0, duration: \"0.5 s\"}\n");
    loaded L;
    int ok = load_text(t, "dual travel", &L);
    free(t);
    if (!ok) {
        unload(&L);
        return;
    }
    double x[8], f, g[64], value[64], limit;
    int lower;
    iso_problem_start(L.p, x);
    size_t nc = iso_problem_n_constraints(L.p);
    const iso_model *m = iso_problem_model(L.p);
    /* One travel scalar per element (docs/physics.md, "Travel"). */
    if (tu_check(nc == iso_model_n_elements(m) && nc <= 64, "dual travel: %zu scalars for %zu elements", nc,
                 iso_model_n_elements(m)) &&
        tu_check(iso_problem_eval(L.p, x, &f, NULL, g, NULL) == ISO_OK, "dual travel: eval")) {
        for (size_t i = 0; i < nc; i++) iso_problem_constraint_report(L.p, i, g, &value[i], &limit, &lower);
        const iso_model_def *def = iso_spec_model_def(L.spec);
        iso_status st;
        char msg[256];
        iso_solver *sv = iso_solver_create(m, NULL, NULL, &st, msg, sizeof msg);
        int n = (int)iso_model_ndof(m), one = 1, info = -1, ip[ISO_MAX_DOF];
        const double *M = iso_model_mass_matrix(m), *K = iso_model_stiffness_matrix(m);
        double *A = malloc((size_t)(n * n) * sizeof *A), *MU = malloc((size_t)(6 * n) * sizeof *MU), b[ISO_MAX_DOF];
        if (tu_check(sv && A && MU, "dual travel: solver %s", msg)) {
            double mS = def->upper.mass + def->lower.mass, grav = iso_spec_case(L.spec)->gravity;
            memcpy(A, K, (size_t)(n * n) * sizeof *A);
            for (int i = 0; i < n; i++) b[i] = i == 2 ? mS * grav : 0; /* f: Fz on the upper body, hub on its axis */
            for (int r = 0; r < 6; r++) {
                const double *u = iso_solver_mode_shape(sv, (size_t)r);
                for (int i = 0; i < n; i++) {
                    MU[r * n + i] = 0;
                    for (int j = 0; j < n; j++) MU[r * n + i] += M[i + n * j] * u[j];
                }
                for (int i = 0; i < n; i++) b[i] -= MU[r * n + i] * u[2] * mS * grav;
                for (int i = 0; i < n; i++)
                    for (int j = 0; j < n; j++) A[i + n * j] += MU[r * n + i] * MU[r * n + j];
            }
            dgesv_(&n, &one, A, &n, ip, b, &n, &info);
            tu_check(info == 0, "dual travel: the relieved system solves (info %d)", info);
            /* Each element's stretch t_i . q, its rows about both cgs. */
            for (size_t i = 0; i < nc; i++) {
                const iso_element *el = iso_model_element(m, i);
                double ga[6], gb[6], st = 0;
                iso_element_rows(el, def->upper.cg, def->lower.cg, ga, gb);
                for (int a = 0; a < 6; a++) st += ga[a] * b[a] - gb[a] * b[6 + a];
                tu_close(value[i] * 0.0254, fabs(st), 1e-9, 1e-15,
                         "dual travel: %s (gust 0) = the free model's quasi-static stretch (M3 included)",
                         el->name);
                if (fabs(el->dir[2]) == 1)
                    tu_close(value[i] * 0.0254, fabs(b[2] - b[8]), 1e-9, 0,
                             "dual travel: the vertical %s stretches by z_R - z_F", el->name);
            }
        }
        iso_solver_destroy(sv);
        free(A);
        free(MU);
    }
    unload(&L);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    int files = gradient_check_dir("problems/kaman1968", "tune-");
    /* Designs the bundled problems do not exercise (tests/data/design): every
     * field of an aircraft variable, frames, mirrors, totals, log and linear
     * scales, damped models, conditions, and every aircraft quantity. */
    int dfiles = gradient_check_dir("tests/data/design", "grad-");
    tu_check(dfiles >= 8, "gradient check on tests/data/design (%d files)", dfiles);
    files += dfiles;
    gradient_check("problems/iris/bo105-dual-tune.yaml");
    gradient_check("problems/iris/yuh61a-tune.yaml"); /* damped: the complex path */
    files += 2;
    tu_check(files >= 25, "gradient check on every design problem (%d files)", files);
    printf("gradients vs finite differences on %d files: worst relative %.3g\n", files, worst_grad);
    designs_1968();
    tuning_problems();
    infeasible();
    tune_bounds_harmonic();
    design_roundtrip();
    dual_iris();
    dual_aircraft_notches("tests/data/design/grad-dual-damped.yaml", 2);
    dual_aircraft_notches("tests/data/design/grad-dual-k3.yaml", 1);
    dual_travel_inertia_relief();
    compound_band();
    compound_mma_claim();
    determinism();
    certification_and_budgets();
    return tu_done();
}
