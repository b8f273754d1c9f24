/* isotune optimize: tune a design with NLopt or Ipopt, certified. */
#include "cli.h"

#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define PI 3.14159265358979323846

static json_object *jnum(double v) { return isfinite(v) ? json_object_new_double(v) : NULL; }

/* Effectivities and natural frequencies of the problem's model at x. */
typedef struct {
    iso_solution sol;
    int ok;
} snapshot;

static void take(iso_problem *p, const double *x, const iso_spec *spec, snapshot *s)
{
    double f;
    memset(s, 0, sizeof *s);
    if (iso_problem_eval(p, x, &f, NULL, NULL, NULL) != ISO_OK) return;
    iso_analysis_settings set;
    iso_analysis_settings_default(&set);
    set.tr_figures = 0;
    s->ok = iso_solve(iso_problem_model(p), iso_spec_case(spec), &set, &s->sol, NULL, 0) == ISO_OK;
}

int cli_optimize(int argc, char **argv)
{
    const char *path = NULL, *alg = NULL, *outp = NULL;
    int json = 0, maxev = -1;
    long seed = -1;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--algorithm") && i + 1 < argc) alg = argv[++i];
        else if (!strcmp(a, "--out") && i + 1 < argc) outp = argv[++i];
        else if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--max-evaluations") && i + 1 < argc) maxev = atoi(argv[++i]);
        else if (!strcmp(a, "--seed") && i + 1 < argc) seed = atol(argv[++i]);
        else if (a[0] == '-') {
            fprintf(stderr, "isotune optimize: unknown option or missing value: %s\n", a);
            return EXIT_USAGE;
        } else if (!path) path = a;
        else {
            fprintf(stderr, "isotune optimize: more than one SPEC\n");
            return EXIT_USAGE;
        }
    }
    if (!path) {
        fprintf(stderr, "usage: isotune optimize SPEC [--algorithm ipopt|nlopt:LD_MMA|...] "
                        "[--out TUNED.yaml] [--json] [--max-evaluations N] [--seed N]\n");
        return EXIT_USAGE;
    }
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(path, &spec, &model);
    if (rc) return rc;
    iso_problem *p = iso_problem_create();
    iso_status st = iso_problem_setup(p, spec);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune optimize: %s: %s\n", path, iso_problem_message(p));
        iso_problem_destroy(p);
        iso_model_destroy(model);
        iso_spec_destroy(spec);
        return st == ISO_ERR_NOMEM ? EXIT_OUTPUT : st == ISO_ERR_SINGULAR ? EXIT_UNSOLVABLE : EXIT_INPUT;
    }
    iso_opt_settings set;
    iso_spec_optimizer_settings(spec, &set);
    if (alg) snprintf(set.algorithm, sizeof set.algorithm, "%s", alg);
    if (maxev > 0) set.max_evaluations = maxev;
    if (seed >= 0) set.seed = (unsigned)seed;
    if (isatty(STDERR_FILENO)) set.log = stderr;
    char msg[1024];
    if (iso_opt_settings_validate(&set, msg, sizeof msg) != ISO_OK) {
        fprintf(stderr, "isotune optimize: %s\n", msg);
        iso_problem_destroy(p);
        iso_model_destroy(model);
        iso_spec_destroy(spec);
        return EXIT_USAGE;
    }
    size_t n = iso_problem_n_vars(p), m = iso_problem_n_constraints(p);
    double *x0 = malloc((n + 2 * m + 1) * sizeof *x0), *g0 = x0 + n;
    iso_problem_start(p, x0);
    double f0;
    iso_problem_eval(p, x0, &f0, NULL, g0, NULL);
    double obj0 = iso_problem_objective_si(p);
    snapshot before, after;
    take(p, x0, spec, &before);

    iso_opt_result r;
    st = iso_optimize(p, &set, &r, msg, sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune optimize: %s: %s\n", path, msg);
        iso_opt_result_free(&r);
        free(x0);
        iso_problem_destroy(p);
        iso_model_destroy(model);
        iso_spec_destroy(spec);
        return st == ISO_ERR_INVALID ? EXIT_USAGE : EXIT_UNSOLVABLE;
    }
    double f1;
    iso_problem_eval(p, r.x, &f1, NULL, NULL, NULL);
    double obj1 = iso_problem_objective_si(p);
    take(p, r.x, spec, &after);
    const char *outcome = iso_opt_outcome_name(r.outcome);
    int imp = iso_spec_units(spec) == ISO_UNITS_IMPERIAL;

    if (json) {
        json_object *o = json_object_new_object();
        json_object_object_add(o, "status", json_object_new_string(outcome));
        json_object_object_add(o, "reason", json_object_new_string(r.reason));
        json_object_object_add(o, "algorithm", json_object_new_string(r.algorithm));
        json_object_object_add(o, "objective_value", jnum(obj1));
        json_object_object_add(o, "objective_value_start", jnum(obj0));
        json_object *d = json_object_new_object(), *d0 = json_object_new_object();
        for (size_t k = 0; k < n; k++) {
            json_object_object_add(d, iso_problem_var_name(p, k), jnum(iso_problem_var_value(p, k, r.x[k])));
            json_object_object_add(d0, iso_problem_var_name(p, k), jnum(iso_problem_var_value(p, k, x0[k])));
        }
        json_object_object_add(o, "design", d);
        json_object_object_add(o, "design_start", d0);
        json_object *cs = json_object_new_array();
        for (size_t i = 0; i < m; i++) {
            double v, lim;
            int lower;
            iso_problem_constraint_report(p, i, r.g, &v, &lim, &lower);
            json_object *c = json_object_new_object();
            json_object_object_add(c, "name", json_object_new_string(iso_problem_constraint_name(p, i)));
            json_object_object_add(c, "value", jnum(v));
            json_object_object_add(c, "limit", jnum(lim));
            json_object_object_add(c, "kind", json_object_new_string(lower ? "min" : "max"));
            json_object_object_add(c, "margin", jnum(lower ? (v - lim) / fabs(lim) : (lim - v) / fabs(lim)));
            json_object_object_add(c, "g", jnum(r.g[i]));
            json_object_object_add(c, "active", json_object_new_boolean(r.g[i] > -1e-6));
            json_object_object_add(c, "multiplier", jnum(r.multipliers ? r.multipliers[i] : NAN));
            json_object_array_add(cs, c);
        }
        json_object_object_add(o, "constraints", cs);
        json_object_object_add(o, "max_violation", jnum(r.max_violation));
        json_object_object_add(o, "evaluations", json_object_new_int64((int64_t)r.evaluations));
        json_object_object_add(o, "seconds", jnum(r.seconds));
        if (after.ok) {
            json_object *nf = json_object_new_array();
            for (size_t k = 0; k < after.sol.n_elastic; k++) json_object_array_add(nf, jnum(after.sol.frequency_hz[k]));
            json_object_object_add(o, "natural_frequencies_hz", nf);
            json_object *eff = json_object_new_object();
            for (size_t h = 0; h < after.sol.n_harmonics; h++) {
                json_object *e = json_object_new_object();
                for (int dd = 0; dd < ISO_NDIR; dd++)
                    json_object_object_add(e, iso_direction_name(dd),
                                           after.sol.excited[h][dd] ? jnum(after.sol.effectivity[h][dd]) : NULL);
                json_object_object_add(eff, after.sol.harmonics[h].label, e);
            }
            json_object_object_add(o, "effectivity", eff);
            json_object_object_add(o, "static_deflection_m", jnum(after.sol.static_deflection_m));
            json_object_object_add(o, "isolator_weight_n", jnum(after.sol.isolator_weight_n));
        }
        if (puts(json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED |
                                                       JSON_C_TO_STRING_NOSLASHESCAPE)) < 0)
            rc = EXIT_OUTPUT;
        json_object_put(o);
    } else {
        printf("%s\n%s: %s (%s)\n%zu evaluations, %.3f s\n\n", iso_spec_name(spec), r.algorithm, outcome,
               r.reason, r.evaluations, r.seconds);
        printf("  %-26s %16s %16s  (spec units)\n", "design variable", "start", "optimum");
        for (size_t k = 0; k < n; k++) {
            const char *u = iso_problem_var_unit(p, k);
            double s0 = iso_problem_var_value(p, k, x0[k]), s1 = iso_problem_var_value(p, k, r.x[k]);
            double fu = iso_problem_var_unit_factor(p, k);
            printf("  %-26s %16.7g %16.7g %s\n", iso_problem_var_name(p, k), s0 / fu, s1 / fu, u);
        }
        double wf = imp ? 4.4482216152605 : 1;
        printf("\n  %-26s %16.7g %16.7g (scaled: 1 at the start; unscaled %.7g -> %.7g, SI)\n", "objective", f0,
               r.f, obj0, obj1);
        printf("\n  %-44s %12s %12s %10s\n", "constraint", "value", "limit", "margin");
        for (size_t i = 0; i < m; i++) {
            double v, lim;
            int lower;
            iso_problem_constraint_report(p, i, r.g, &v, &lim, &lower);
            double margin = lower ? (v - lim) / fabs(lim) : (lim - v) / fabs(lim);
            printf("  %-44s %12.6g %12.6g %+9.2f%%%s\n", iso_problem_constraint_name(p, i), v, lim, 100 * margin,
                   r.g[i] > -1e-6 ? (r.g[i] > 1e-6 ? "  VIOLATED" : "  active") : "");
        }
        if (before.ok && after.ok) {
            printf("\n  %-26s", "natural frequencies, Hz");
            for (size_t k = 0; k < after.sol.n_elastic; k++) printf(" %8.3f", before.sol.frequency_hz[k]);
            printf("  (start)\n  %-26s", "");
            for (size_t k = 0; k < after.sol.n_elastic; k++) printf(" %8.3f", after.sol.frequency_hz[k]);
            printf("  (optimum)\n\n  effectivity (start -> optimum)\n");
            for (size_t h = 0; h < after.sol.n_harmonics; h++) {
                printf("  %-8s", after.sol.harmonics[h].label);
                for (int dd = 0; dd < ISO_NDIR; dd++) {
                    if (!after.sol.excited[h][dd]) continue;
                    char b0[16], b1[16];
                    double e0 = before.sol.effectivity[h][dd], e1 = after.sol.effectivity[h][dd];
                    if (isinf(e0)) snprintf(b0, sizeof b0, "notch"); else snprintf(b0, sizeof b0, "%.3g", e0);
                    if (isinf(e1)) snprintf(b1, sizeof b1, "notch"); else snprintf(b1, sizeof b1, "%.3g", e1);
                    printf("  %s %s->%s", iso_direction_name(dd), b0, b1);
                }
                printf("\n");
            }
            double df = imp ? 0.0254 : 0.001;
            printf("\n  static deflection %.4g -> %.4g %s, tuning-mass weight %.5g -> %.5g %s\n",
                   before.sol.static_deflection_m / df, after.sol.static_deflection_m / df, imp ? "in" : "mm",
                   before.sol.isolator_weight_n / wf, after.sol.isolator_weight_n / wf, imp ? "lb" : "N");
        }
        printf("\n");
    }
    if (outp) {
        FILE *fo = fopen(outp, "w");
        if (!fo || iso_problem_write_spec(p, r.x, fo) != ISO_OK) {
            fprintf(stderr, "isotune optimize: cannot write %s: %s\n", outp, iso_problem_message(p));
            rc = EXIT_OUTPUT;
        }
        if (fo && fclose(fo) != 0) rc = EXIT_OUTPUT;
    }
    iso_solution_free(&before.sol);
    iso_solution_free(&after.sol);
    iso_opt_result_free(&r);
    free(x0);
    iso_problem_destroy(p);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    if (fflush(stdout) != 0) rc = EXIT_OUTPUT;
    return rc;
}
