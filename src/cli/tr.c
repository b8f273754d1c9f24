/* isotune transmissibility, the bench report, and published-figure checks. */
#include "cli.h"

#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static json_object *jnum(double v) { return isfinite(v) ? json_object_new_double(v) : NULL; }

json_object *cli_tr_json(const iso_tr_result *r)
{
    json_object *o = json_object_new_object();
    const char *keys[5] = {"notch_frequencies_hz", "tr_at_notch", "bucket_width_fraction",
                           "bucket_lo_hz", "bucket_hi_hz"};
    const double *vals[5] = {r->notch_hz, r->tr_at_notch, r->bucket_width_fraction,
                             r->bucket_lo_hz, r->bucket_hi_hz};
    for (int k = 0; k < 5; k++) {
        json_object *a = json_object_new_array();
        for (int i = 0; i < r->n_notches; i++) json_object_array_add(a, jnum(vals[k][i]));
        json_object_object_add(o, keys[k], a);
    }
    json_object *edges = json_object_new_array();
    for (int i = 0; i < r->n_notches; i++) {
        json_object *e = json_object_new_array();
        json_object_array_add(e, jnum(r->bucket_lo_hz[i]));
        json_object_array_add(e, jnum(r->bucket_hi_hz[i]));
        json_object_array_add(edges, e);
    }
    json_object_object_add(o, "bucket_edges_hz", edges);
    json_object *rf = json_object_new_array(), *rt = json_object_new_array();
    for (size_t i = 0; i < r->n_resonances; i++) {
        json_object_array_add(rf, jnum(r->resonance_hz[i]));
        json_object_array_add(rt, jnum(r->tr_at_resonance[i]));
    }
    json_object_object_add(o, "resonance_frequencies_hz", rf);
    json_object_object_add(o, "tr_at_resonance", rt);
    return o;
}

/* range_lo/hi (Hz): resonances outside are not listed (0, INFINITY: all). */
void cli_tr_text(FILE *out, const iso_tr_result *r, double range_lo, double range_hi)
{
    for (int i = 0; i < r->n_notches; i++) {
        fprintf(out, "  notch %d   %10.4f Hz   TR %.4g (%.1f %% isolation)\n", i + 1, r->notch_hz[i],
                r->tr_at_notch[i], 100 * (1 - r->tr_at_notch[i]));
        if (isfinite(r->bucket_width_fraction[i]))
            fprintf(out, "            bucket at TR 0.1: %.2f %% of the notch, %.4f to %.4f Hz\n",
                    100 * r->bucket_width_fraction[i], r->bucket_lo_hz[i], r->bucket_hi_hz[i]);
        else
        {
            /* An edge not found within the search range (the notch frequency
             * /1.5 to x1.5, and not past the geometric mid-point to another notch). */
            char lo[32], hi[32];
            if (isfinite(r->bucket_lo_hz[i])) snprintf(lo, sizeof lo, "%.4f Hz", r->bucket_lo_hz[i]);
            else snprintf(lo, sizeof lo, "below the range");
            if (isfinite(r->bucket_hi_hz[i])) snprintf(hi, sizeof hi, "%.4f Hz", r->bucket_hi_hz[i]);
            else snprintf(hi, sizeof hi, "above the range");
            fprintf(out, "            bucket at TR 0.1: open (TR stays under 0.1 from %s to %s)\n", lo, hi);
        }
    }
    for (size_t i = 0; i < r->n_resonances; i++) {
        if (r->resonance_hz[i] < range_lo || r->resonance_hz[i] > range_hi) continue;
        fprintf(out, "  resonance %10.4f Hz   TR ", r->resonance_hz[i]);
        if (isfinite(r->tr_at_resonance[i])) fprintf(out, "%.4g\n", r->tr_at_resonance[i]);
        else fprintf(out, "unbounded (undamped)\n");
    }
}

/* Published figures of the spec: a text table, or a JSON array. */
int cli_published(const iso_spec *spec, const iso_model *model, FILE *out, json_object *arr)
{
    size_t n = iso_spec_n_published(spec);
    int failed = 0;
    if (n && out) fprintf(out, "\nPublished figures stated in the spec\n");
    for (size_t i = 0; i < n; i++) {
        const iso_published *p = iso_spec_published(spec, i);
        double obs;
        int pass;
        char msg[512] = "";
        iso_status st = iso_published_evaluate(spec, model, p, &obs, &pass, msg, sizeof msg);
        char what[160];
        snprintf(what, sizeof what, "%s%s%s%s%s", p->figure, p->at_label[0] ? " at " : "",
                 p->at_label, p->element[0] ? " of " : "", p->element);
        if (!strcmp(p->figure, "tr_at_notch") || !strcmp(p->figure, "bucket_width_fraction"))
            snprintf(what + strlen(what), sizeof what - strlen(what), " (notch %d)", p->notch);
        char stmt[64];
        if (p->kind == ISO_PUB_VALUE) snprintf(stmt, sizeof stmt, "%g +- %g", p->value, p->tolerance);
        else snprintf(stmt, sizeof stmt, "%s %g", p->kind == ISO_PUB_MIN ? ">=" : "<=", p->value);
        if (st != ISO_OK) pass = 0;
        failed += !pass;
        if (out) {
            if (st != ISO_OK)
                fprintf(out, "  %-44s %-16s could not evaluate: %s\n", what, stmt, msg);
            else
                fprintf(out, "  %-44s %-16s computed %-10.4g %s\n", what, stmt, obs,
                        pass ? "ok" : "DIFFERS");
            if (p->source[0]) fprintf(out, "      source: %s\n", p->source);
        }
        if (arr) {
            json_object *o = json_object_new_object();
            json_object_object_add(o, "figure", json_object_new_string(what));
            json_object_object_add(o, "statement", json_object_new_string(stmt));
            json_object_object_add(o, "computed", st == ISO_OK ? jnum(obs) : NULL);
            json_object_object_add(o, "pass", json_object_new_boolean(pass));
            if (p->source[0]) json_object_object_add(o, "source", json_object_new_string(p->source));
            json_object_array_add(arr, o);
        }
    }
    return failed;
}

int cli_report_bench(const iso_spec *spec, int json)
{
    iso_tr *tr = iso_tr_create();
    iso_status st = iso_tr_setup_bench(tr, iso_spec_bench(spec));
    iso_tr_result r;
    if (st == ISO_OK) st = iso_tr_analyze(tr, NULL, &r);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s\n", iso_tr_message(tr));
        iso_tr_destroy(tr);
        return cli_exit_code(st);
    }
    const iso_bench_def *b = iso_spec_bench(spec);
    int rc = EXIT_OK;
    if (json) {
        json_object *o = cli_tr_json(&r);
        json_object_object_add(o, "name", json_object_new_string(iso_spec_name(spec)));
        const iso_element *u = iso_tr_unit(tr);
        if (u->kind != ISO_ELEMENT_SPRING) {
            json_object_object_add(o, "bar_mass_kg", json_object_new_double(u->mass));
            if (u->kind == ISO_ELEMENT_DUAL_BAR) {
                json_object_object_add(o, "m3_kg", json_object_new_double(u->m3));
                json_object_object_add(o, "k3_n_per_m", json_object_new_double(u->k3));
            }
        }
        json_object *pa = json_object_new_array();
        cli_published(spec, NULL, NULL, pa);
        json_object_object_add(o, "published", pa);
        if (puts(json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED)) < 0)
            rc = EXIT_OUTPUT;
        json_object_put(o);
    } else {
        /* In the spec's units: imperial shows weights (lb, at the spec's g) and lb/in. */
        int imp = iso_spec_units(spec) == ISO_UNITS_IMPERIAL;
        double g = iso_spec_case(spec)->gravity;
        double mf = imp ? g / 4.4482216152605 : 1.0, kf = imp ? 0.0254 / 4.4482216152605 : 1.0;
        const char *mu = imp ? "lb" : "kg", *ku = imp ? "lb/in" : "N/m";
        printf("%s\n\nBench rig: one unit between %.6g %s (input) and %.6g %s (output)\n",
               iso_spec_name(spec), b->input_mass * mf, mu, b->output_mass * mf, mu);
        const iso_element *u = iso_tr_unit(tr);
        if (u->kind != ISO_ELEMENT_SPRING)
            printf("Unit: K %.6g %s, bar %.6g %s, R/r %g, j %g, eta %g", u->k * kf, ku, u->mass * mf,
                   mu, u->rho, u->j, u->eta);
        else
            printf("Unit: spring K %.6g %s, eta %g", u->k * kf, ku, u->eta);
        if (u->kind == ISO_ELEMENT_DUAL_BAR)
            printf("; M3 %.6g %s on K3 %.6g %s at lambda %g", u->m3 * mf, mu, u->k3 * kf, ku,
                   u->lambda);
        printf("\nTransmissibility TR = output motion / input motion\n");
        cli_tr_text(stdout, &r, 0, INFINITY);
        cli_published(spec, NULL, stdout, NULL);
    }
    iso_tr_destroy(tr);
    return rc;
}

static int parse_num(const char *s, double *out)
{
    char *end;
    if (!s) return 0;
    double v = strtod(s, &end);
    if (*end || !isfinite(v)) return 0;
    *out = v;
    return 1;
}

int cli_transmissibility(int argc, char **argv)
{
    const char *path = NULL, *elname = NULL, *load = NULL, *opath = NULL;
    double f0 = NAN, f1 = NAN, np = NAN;
    int csv = 0, json = 0, logsp = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--from") && more) { if (!parse_num(argv[++i], &f0)) goto bad; }
        else if (!strcmp(a, "--to") && more) { if (!parse_num(argv[++i], &f1)) goto bad; }
        else if (!strcmp(a, "--points") && more) { if (!parse_num(argv[++i], &np)) goto bad; }
        else if (!strcmp(a, "--element") && more) elname = argv[++i];
        else if (!strcmp(a, "--load") && more) load = argv[++i];
        else if (!strcmp(a, "-o") && more) opath = argv[++i];
        else if (!strcmp(a, "--csv")) csv = 1;
        else if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--log")) logsp = 1;
        else if (a[0] == '-') {
            fprintf(stderr, "isotune transmissibility: unknown option or missing value: %s\n", a);
            return EXIT_USAGE;
        } else if (!path) path = a;
        else goto bad;
    }
    if (!path || !(f0 > 0) || !(f1 >= f0) || !(np >= 1) || np > 1e8 || np != floor(np) || (csv && json)) {
    bad:
        fprintf(stderr, "usage: isotune transmissibility SPEC --from HZ --to HZ --points N [--log] "
                        "[--csv|--json] [--element NAME] [--load x|y|z] [-o FILE]\n");
        return EXIT_USAGE;
    }
    int axis = -1;
    if (load) {
        if (!strcmp(load, "x")) axis = 0;
        else if (!strcmp(load, "y")) axis = 1;
        else if (!strcmp(load, "z")) axis = 2;
        else {
            fprintf(stderr, "isotune transmissibility: --load is x, y or z\n");
            return EXIT_USAGE;
        }
    }
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(path, &spec, &model);
    if (rc) return rc;
    iso_tr *tr = iso_tr_create();
    iso_status st;
    const char *which = "bench unit";
    if (iso_spec_bench(spec)) {
        st = iso_tr_setup_bench(tr, iso_spec_bench(spec));
    } else {
        long el = -1;
        size_t ne = iso_model_n_elements(model);
        for (size_t i = 0; i < ne && el < 0; i++) {
            const iso_element *e = iso_model_element(model, i);
            if (elname ? !strcmp(e->name, elname) : e->kind != ISO_ELEMENT_SPRING) el = (long)i;
        }
        if (el < 0) {
            fprintf(stderr, "isotune transmissibility: %s: %s\n", path,
                    elname ? "no element of that name (see isotune solve --json, \"elements\")"
                           : "the model has no bar; name an element with --element");
            iso_tr_destroy(tr);
            iso_model_destroy(model);
            iso_spec_destroy(spec);
            return EXIT_USAGE;
        }
        which = iso_model_element(model, (size_t)el)->name;
        st = iso_tr_setup_element(tr, model, (size_t)el, axis);
    }
    size_t n = (size_t)np;
    double *w = malloc(n * sizeof *w), *v = malloc(2 * n * sizeof *v);
    iso_tr_result r;
    if (st == ISO_OK && (!w || !v)) st = ISO_ERR_NOMEM;
    if (st == ISO_OK) {
        for (size_t k = 0; k < n; k++) {
            double t = n > 1 ? (double)k / (double)(n - 1) : 0.0;
            w[k] = 2 * PI * (logsp ? f0 * pow(f1 / f0, t) : f0 + (f1 - f0) * t);
        }
        st = iso_tr_sweep(tr, n, w, v);
    }
    if (st == ISO_OK) st = iso_tr_analyze(tr, NULL, &r);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_tr_message(tr));
        rc = cli_exit_code(st);
        goto done;
    }
    FILE *out = stdout;
    if (opath && !(out = fopen(opath, "w"))) {
        fprintf(stderr, "isotune transmissibility: cannot write %s\n", opath);
        rc = EXIT_OUTPUT;
        goto done;
    }
    if (json) {
        json_object *o = cli_tr_json(&r);
        json_object_object_add(o, "element", json_object_new_string(which));
        json_object *fr = json_object_new_array_ext((int)n), *ta = json_object_new_array_ext((int)n),
                    *ph = json_object_new_array_ext((int)n);
        for (size_t k = 0; k < n; k++) {
            json_object_array_add(fr, json_object_new_double(w[k] / (2 * PI)));
            json_object_array_add(ta, jnum(hypot(v[2 * k], v[2 * k + 1])));
            json_object_array_add(ph, jnum(atan2(v[2 * k + 1], v[2 * k]) * 180 / PI));
        }
        json_object_object_add(o, "frequency_hz", fr);
        json_object_object_add(o, "tr", ta);
        json_object_object_add(o, "phase_deg", ph);
        if (fputs(json_object_to_json_string_ext(o, JSON_C_TO_STRING_PLAIN), out) < 0 || fputc('\n', out) < 0)
            rc = EXIT_OUTPUT;
        json_object_put(o);
    } else if (csv) {
        fputs("frequency_hz,tr,phase_deg\n", out);
        char line[128];
        for (size_t k = 0; k < n; k++) {
            char *p = line;
            p += cli_fmt_double(p, w[k] / (2 * PI));
            *p++ = ',';
            p += cli_fmt_double(p, hypot(v[2 * k], v[2 * k + 1]));
            *p++ = ',';
            p += cli_fmt_double(p, atan2(v[2 * k + 1], v[2 * k]) * 180 / PI);
            *p++ = '\n';
            fwrite(line, 1, (size_t)(p - line), out);
        }
    } else {
        fprintf(out, "%s\nTransmissibility across %s (output / input motion), %zu points %g-%g Hz\n",
                iso_spec_name(spec), which, n, f0, f1);
        cli_tr_text(out, &r, f0, f1);
        double best = INFINITY, at = 0;
        for (size_t k = 0; k < n; k++) {
            double m = hypot(v[2 * k], v[2 * k + 1]);
            if (m < best) {
                best = m;
                at = w[k] / (2 * PI);
            }
        }
        fprintf(out, "  lowest TR on the sweep: %.4g at %.4f Hz\n", best, at);
    }
    if (ferror(out)) rc = EXIT_OUTPUT;
    if (out != stdout && fclose(out) != 0) rc = EXIT_OUTPUT;
done:
    free(w);
    free(v);
    iso_tr_destroy(tr);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
