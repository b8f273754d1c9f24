/*
 * api_spec.c: load a YAML spec through the C API and report the headline
 * figures, the way a design script would use libisotune.
 *
 * usage: api_spec [SPEC]      (default problems/kaman1968/case01.yaml)
 *
 * An aircraft spec is built into a model and solved: static deflection (in)
 * and isolator weight (lb). A bench spec (top-level `bench:`) has no
 * two-body model; its one isolator unit is analysed on the rig instead:
 * notches, TR at each notch and bucket widths at TR 0.1. Published figures
 * the spec states about itself are evaluated too.
 *
 * The library is SI throughout; the conversions to inches and pounds are
 * this program's business. Exit status 0 when every step succeeds, 1
 * otherwise; the last line is "N passed, N failed" over the steps.
 */
#include <isotune.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define INCH 0.0254         /* m */
#define LBF 4.4482216152605 /* N */

static int n_pass, n_fail;

/* Record one step; on failure print what failed and why. */
static int step(int ok, const char *what, const char *why)
{
    if (ok) n_pass++;
    else {
        n_fail++;
        fprintf(stderr, "api_spec: %s failed: %s\n", what, why && *why ? why : "(no message)");
    }
    return ok;
}

static void aircraft(const iso_spec *spec)
{
    iso_model *model = iso_model_create();
    iso_solution sol;
    memset(&sol, 0, sizeof sol);
    char msg[1024] = "";
    if (!step(model != NULL, "iso_model_create", "out of memory")) return;

    /* The spec owns its iso_model_def (already in SI); build copies it. */
    iso_status st = iso_model_build(model, iso_spec_model_def(spec));
    if (!step(st == ISO_OK, "iso_model_build", iso_model_message(model))) goto done;

    /* The spec also carries the rotor, the harmonics and the excitation. */
    st = iso_solve(model, iso_spec_case(spec), NULL, &sol, msg, sizeof msg);
    if (!step(st == ISO_OK, "iso_solve", msg)) goto done;

    printf("  %zu DOF, %zu elements, %zu elastic modes (%.4f to %.4f Hz)\n", sol.ndof,
           sol.n_elements, sol.n_elastic, sol.n_elastic ? sol.frequency_hz[0] : 0.0,
           sol.n_elastic ? sol.frequency_hz[sol.n_elastic - 1] : 0.0);
    printf("  static deflection   %.6f in\n", sol.static_deflection_m / INCH);
    printf("  isolator weight     %.4f lb (%.3f %% of gross weight %.2f lb)\n",
           sol.isolator_weight_n / LBF, 100 * sol.isolator_weight_fraction,
           sol.gross_weight_n / LBF);
    for (size_t i = 0; i < sol.n_notches; i++) printf("  notch               %.4f Hz\n", sol.notch_hz[i]);

    /* Figures the spec claims about itself, evaluated on the built model. */
    for (size_t i = 0; i < iso_spec_n_published(spec); i++) {
        const iso_published *p = iso_spec_published(spec, i);
        double obs = NAN;
        int pass = 0;
        st = iso_published_evaluate(spec, model, p, &obs, &pass, msg, sizeof msg);
        printf("  published %-22s %s %.6g, computed %.6g\n", p->figure,
               p->kind == ISO_PUB_MIN ? ">=" : p->kind == ISO_PUB_MAX ? "<=" : "=", p->value, obs);
        step(st == ISO_OK && pass, "published figure", st == ISO_OK ? p->source : msg);
    }
done:
    iso_solution_free(&sol);
    iso_model_destroy(model);
}

static void bench(const iso_spec *spec, const iso_bench_def *rig)
{
    iso_tr *tr = iso_tr_create();
    if (!step(tr != NULL, "iso_tr_create", "out of memory")) return;

    /* TR = output-mass motion / input-side motion of the rig; setup
     * validates the unit and derives a tuned bar's mass. */
    iso_status st = iso_tr_setup_bench(tr, rig);
    if (!step(st == ISO_OK, "iso_tr_setup_bench", iso_tr_message(tr))) goto done;
    const iso_element *u = iso_tr_unit(tr);
    printf("  rig: input %.3f kg, output %.3f kg; unit K %.6g N/m, bar mass %.4f kg\n",
           rig->input_mass, rig->output_mass, u->k, u->mass);

    iso_tr_result r;
    st = iso_tr_analyze(tr, NULL, &r); /* default settings: bucket at TR 0.1 */
    if (!step(st == ISO_OK, "iso_tr_analyze", iso_tr_message(tr))) goto done;
    for (int i = 0; i < r.n_notches; i++) {
        printf("  notch %d   %.4f Hz   TR at notch %.4g (%.1f %% isolation)\n", i + 1, r.notch_hz[i],
               r.tr_at_notch[i], 100 * (1 - r.tr_at_notch[i]));
        /* NAN: an edge of the bucket lies outside the search range. */
        if (isfinite(r.bucket_width_fraction[i]))
            printf("            bucket width %.2f %% (%.4f to %.4f Hz)\n",
                   100 * r.bucket_width_fraction[i], r.bucket_lo_hz[i], r.bucket_hi_hz[i]);
        else
            printf("            bucket width: an edge is outside the search range\n");
    }
    for (size_t i = 0; i < iso_spec_n_published(spec); i++) {
        const iso_published *p = iso_spec_published(spec, i);
        double obs = NAN;
        int pass = 0;
        char msg[1024] = "";
        /* model NULL: a bench spec's figures are evaluated on its rig. */
        st = iso_published_evaluate(spec, NULL, p, &obs, &pass, msg, sizeof msg);
        printf("  published %-22s %s %.6g, computed %.6g\n", p->figure,
               p->kind == ISO_PUB_MIN ? ">=" : p->kind == ISO_PUB_MAX ? "<=" : "=", p->value, obs);
        step(st == ISO_OK && pass, "published figure", st == ISO_OK ? p->source : msg);
    }
done:
    iso_tr_destroy(tr);
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "problems/kaman1968/case01.yaml";
    iso_spec *spec = iso_spec_create();
    if (step(spec != NULL, "iso_spec_create", "out of memory")) {
        /* Loading converts every value to SI and validates it; a failure
         * message is "file:line:col: key: what was expected". */
        iso_status st = iso_spec_load_file(spec, path, NULL);
        if (step(st == ISO_OK, "iso_spec_load_file", iso_spec_message(spec))) {
            printf("%s (spec written in %s units; the library reports SI)\n", iso_spec_name(spec),
                   iso_spec_units(spec) == ISO_UNITS_SI ? "SI" : "imperial");
            const iso_bench_def *rig = iso_spec_bench(spec);
            if (rig) bench(spec, rig);
            else aircraft(spec);
        }
    }
    iso_spec_destroy(spec);
    printf("%d passed, %d failed\n", n_pass, n_fail);
    return n_fail ? EXIT_FAILURE : EXIT_SUCCESS;
}
