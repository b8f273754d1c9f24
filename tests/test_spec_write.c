/* The tuned-spec writer (src/spec_write.c): names with every character YAML
 * treats specially survive `--out` and reload, and the reloaded spec is the
 * same model. (Issue: a quote broke the file, a backslash gave "unknown
 * escape", a line break injected keys.) */
#include "isotune.h"
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* YAML source text (double-quoted, escaped) and the value it reads as. */
#define SPEC_NAME_YAML "q\\\"b\\\\s\\nexcitation: {kind: hub_load} #c\\t:"
#define SPEC_NAME_READ "q\"b\\s\nexcitation: {kind: hub_load} #c\t:"
#define EL_YAML "D\\\"A: V #I\\nx"
#define EL_READ "D\"A: V #I\nx"
#define VAR_YAML "K \\\"r\\\\ate\\\"\\n  evil: 1\\r\\x01"
#define VAR_READ "K \"r\\ate\"\n  evil: 1\r\x01"

static char *evil_spec(void)
{
    char *s = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    char *t;
    const char *subs[][2] = {
        {"name: \"Kaman 1968 case 1 tuning (free)\"", "name: \"" SPEC_NAME_YAML "\""},
        {"    name: DAVI\n", "    name: \"" EL_YAML "\"\n"},
        {"\"DAVI-* vert\", \"DAVI-* lat\"], bounds", "\"" EL_YAML "-* vert\", \"" EL_YAML "-* lat\"], bounds"},
        {"\"DAVI-* vert\", \"DAVI-* lat\"], range", "\"" EL_YAML "-* vert\", \"" EL_YAML "-* lat\"], range"},
        {"\"DAVI-* long\"", "\"" EL_YAML "-* long\""},
        {"\"DAVI-*\"]", "\"" EL_YAML "-*\"]"},
        {"{name: K, field: K", "{name: \"" VAR_YAML "\", field: K"},
    };
    for (size_t i = 0; s && i < sizeof subs / sizeof subs[0]; i++) {
        t = tu_replace(s, subs[i][0], subs[i][1]);
        if (!t) tu_check(0, "edit %zu of the spec applies", i);
        free(s);
        s = t;
    }
    return s;
}

/* Occurrences of needle in hay. */
static size_t count(const char *hay, const char *needle)
{
    size_t n = 0;
    for (const char *q = hay; (q = strstr(q, needle)); q += strlen(needle)) n++;
    return n;
}

/* Write text's tuned spec at the scaled point lo + frac (hi - lo), reload it
 * and compare the reloaded model with the tuned one: the solution to 1e-12.
 * Returns the tuned text (caller frees) or NULL. */
static char *tuned_at(const char *label, const char *text, double frac, double tol)
{
    iso_spec *sp = iso_spec_create(), *back = iso_spec_create();
    iso_problem *p = iso_problem_create();
    iso_model *m1 = iso_model_create();
    char *out = NULL;
    size_t len = 0;
    double *x = NULL, *lo = NULL, *hi = NULL;
    iso_solution s0, s1;
    memset(&s0, 0, sizeof s0);
    memset(&s1, 0, sizeof s1);
    if (!tu_check(text && iso_spec_load_string(sp, text, strlen(text), label, NULL) == ISO_OK,
                  "%s loads: %s", label, iso_spec_message(sp)))
        goto done;
    if (!tu_check(iso_problem_setup(p, sp) == ISO_OK, "%s: setup: %s", label, iso_problem_message(p)))
        goto done;
    size_t n = iso_problem_n_vars(p);
    x = malloc(n * sizeof *x);
    lo = malloc(n * sizeof *lo);
    hi = malloc(n * sizeof *hi);
    iso_problem_bounds(p, lo, hi);
    for (size_t k = 0; k < n; k++) x[k] = lo[k] + frac * (hi[k] - lo[k]);
    FILE *f = open_memstream(&out, &len);
    iso_status st = iso_problem_write_spec(p, x, f);
    fclose(f);
    if (!tu_check(st == ISO_OK, "%s: write: %s", label, iso_status_string(st))) goto done;
    st = iso_spec_load_string(back, out, len, "<tuned>", NULL);
    if (!tu_check(st == ISO_OK, "%s: the tuned spec reloads: %s", label, iso_spec_message(back))) goto done;
    /* The tuned model is the problem's after the write's evaluation at x. */
    const iso_model *m0 = iso_problem_model(p);
    if (tu_check(m0 && iso_model_build(m1, iso_spec_model_def(back)) == ISO_OK &&
                     iso_solve(m0, iso_spec_case(sp), NULL, &s0, NULL, 0) == ISO_OK &&
                     iso_solve(m1, iso_spec_case(back), NULL, &s1, NULL, 0) == ISO_OK,
                 "%s: both models build and solve", label)) {
        /* The elements as built: every value to 1e-12. */
        size_t ne = iso_model_n_elements(m0), bad = 0;
        tu_check(iso_model_n_elements(m1) == ne, "%s: %zu elements reloaded, %zu tuned", label,
                 iso_model_n_elements(m1), ne);
        for (size_t e = 0; e < ne && e < iso_model_n_elements(m1); e++) {
            const iso_element *a = iso_model_element(m0, e), *b = iso_model_element(m1, e);
            double va[] = {a->k, a->c, a->mass, a->rho, a->j, a->point[0], a->point[1], a->point[2]};
            double vb[] = {b->k, b->c, b->mass, b->rho, b->j, b->point[0], b->point[1], b->point[2]};
            for (int k = 0; k < 8; k++)
                if (!(fabs(va[k] - vb[k]) <= 1e-12 * fmax(fabs(va[k]), k >= 5 ? 1.0 : 0.0))) {
                    if (!bad++)
                        tu_check(0, "%s: element %zu value %d: %.17g reloaded, %.17g tuned", label, e, k, vb[k], va[k]);
                }
        }
        tu_check(bad == 0, "%s: every element value reloads to 1e-12 (%zu differ)", label, bad);
        tu_close(s1.static_deflection_m, s0.static_deflection_m, tol, 0, "%s: static deflection", label);
        tu_close(s1.isolator_weight_n, s0.isolator_weight_n, tol, 0, "%s: isolator weight", label);
        for (size_t r = 0; r < s0.n_elastic && r < s1.n_elastic; r++)
            tu_close(s1.frequency_hz[r], s0.frequency_hz[r], tol, 0, "%s: f%zu", label, r + 1);
        for (size_t h = 0; h < s0.n_harmonics; h++)
            for (int dd = 0; dd < ISO_NDIR; dd++)
                /* Near a notch E ~ 1/(detuning), so a relative change d of
                 * the values (1e-12 above) moves E by about E d relative. */
                if (s0.excited[h][dd] && isfinite(s0.effectivity[h][dd]) && s0.effectivity[h][dd] < 1e6)
                    tu_close(s1.effectivity[h][dd], s0.effectivity[h][dd], 1e-10 + 1e-12 * s0.effectivity[h][dd], 0,
                             "%s: E %s %s", label, s0.harmonics[h].label, iso_direction_name(dd));
    }
done:
    iso_solution_free(&s0);
    iso_solution_free(&s1);
    free(x);
    free(lo);
    free(hi);
    iso_model_destroy(m1);
    iso_problem_destroy(p);
    iso_spec_destroy(back);
    iso_spec_destroy(sp);
    return out;
}

/* The tuned spec is the user's text: comments, the list of points and the
 * units written stay; only the design's values change, in place. */
static void inplace_tests(void)
{
    char *src = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    char *out = tuned_at("tune-case01", src, 0.37, 1e-12);
    if (src && out) {
        const char *body = strstr(out, "\nisotune: 1\n");
        tu_check(strstr(out, "The full form") == NULL, "tune-case01 is written in place");
        tu_check(body != NULL, "the tuned spec has the source's body");
        /* Every comment line of the source survives. */
        size_t lines = 0, kept = 0;
        for (const char *l = src; l && *l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : NULL) {
            if (*l != '#') continue;
            char line[256];
            size_t k = strcspn(l, "\n");
            snprintf(line, sizeof line, "%.*s\n", (int)(k < 250 ? k : 250), l);
            lines++;
            kept += strstr(out, line) != NULL;
        }
        tu_check(lines > 10 && kept == lines, "%zu of %zu comment lines survive", kept, lines);
        tu_check(body && count(body, "# each, vertical and lateral") == 1, "an end-of-line comment survives");
        /* The list of points stays one list (not 12 expanded elements). */
        tu_check(body && count(body, "at: [[") == 1 && count(body, "  - type:") == 1,
                 "one isolator with its list of points (%zu lists, %zu items)", body ? count(body, "at: [[") : 0,
                 body ? count(body, "  - type:") : 0);
        /* The units as written: every "lbf/ft" and "slug" of the source's body. */
        const char *sbody = strstr(src, "\nisotune: 1\n");
        tu_check(body && sbody && count(body, " lbf/ft\"") == count(sbody, " lbf/ft\"") &&
                     count(body, " slug\"") == count(sbody, " slug\""),
                 "the units stay as written (%zu vs %zu lbf/ft)", body ? count(body, " lbf/ft\"") : 0,
                 sbody ? count(sbody, " lbf/ft\"") : 0);
        tu_check(body && strstr(body, "K: \"95996.375 lbf/ft\"") == NULL && count(body, "K: \"") == 1,
                 "K is replaced in place");
        tu_check(body && count(body, "(tuned)\"\n") == 1, "the name ends in (tuned)");
        /* The header lists the design in the units written at each key. */
        tu_check(strstr(out, "#   K = ") && strstr(strstr(out, "#   K = "), " lbf/ft\n"), "header: K in lbf/ft");
    }
    free(out);
    /* CRLF line breaks, a byte-order mark and an anchor on a replaced
     * value: still in place, and the same model. */
    char *anch = src ? tu_replace(src, "K: \"95996.375 lbf/ft\"", "K: &k \"95996.375 lbf/ft\"") : NULL;
    size_t al = anch ? strlen(anch) : 0, nlines = anch ? count(anch, "\n") : 0;
    char *crlf = anch ? malloc(al + nlines + 4) : NULL;
    if (crlf) {
        char *q = crlf;
        q += sprintf(q, "\xEF\xBB\xBF");
        for (const char *c = anch; *c; c++) {
            if (*c == '\n') *q++ = '\r';
            *q++ = *c;
        }
        *q = 0;
    }
    out = tuned_at("CRLF, BOM, anchor", crlf, 0.42, 1e-12);
    /* The header as well: it was LF over a CRLF body. */
    size_t bare_lf = 0;
    for (const char *c = out; c && *c; c++) bare_lf += *c == '\n' && (c == out || c[-1] != '\r');
    tu_check(out && bare_lf == 0, "CRLF source: every line of the tuned spec ends in CRLF (%zu bare LF)", bare_lf);
    tu_check(out && strstr(out, "The full form") == NULL && strstr(out, "K: &k \"") && strstr(out, " over 4\r\n") &&
                 strstr(out, "\xEF\xBB\xBF") == NULL,
             "CRLF, BOM, anchor: in place, the anchor and the line breaks kept, the BOM dropped");
    free(out);
    free(crlf);
    free(anch);
    /* A variable on part of one scalar's elements (K of the vertical bars
     * only, while the lateral bars share the K: key) cannot be written in
     * place: the full form, saying why, and it reloads as the same model. */
    char *part = src ? tu_replace(src, "{name: K, field: K, elements: [\"DAVI-* vert\", \"DAVI-* lat\"]",
                                  "{name: K, field: K, elements: [\"DAVI-1 vert\", \"DAVI-1 lat\"]") : NULL;
    /* (K of the vertical bars alone is refused: each shares its tuning mass
     * with its lateral bar.) */
    out = tuned_at("K of DAVI-1 only", part, 0.6, 1e-12);
    tu_check(out && strstr(out, "The full form") && strstr(out, "different values (\\\"DAVI-2 vert\\\" among them)"),
             "a split scalar falls back to the full form, saying why");
    free(out);
    free(part);
    /* A valid 99,004-element spec: its tuned spec reloads (the full form
     * would exceed the node limit; issue 10). 33,001 DAVI points of 3
     * elements each, and one spring. */
    size_t np = 33001;
    char *pts = malloc(np * 32 + 64), *q = pts;
    q += sprintf(q, "at:\n");
    for (size_t i = 0; i < np; i++)
        q += sprintf(q, "      - [%g, %g, -1]\n", -1 + 0.001 * (double)(i % 1000), -1 + 0.01 * (double)(i / 1000));
    q += sprintf(q, "    K:");
    char *big = src ? tu_replace(src, "at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]\n    K:", pts) : NULL;
    free(pts);
    char *big2 = big ? tu_replace(big, "design:\n", "  - {type: spring, name: S, dir: [0, 0, 1], at: [0, 0, 0], K: \"1 lbf/ft\"}\ndesign:\n") : NULL;
    iso_spec *bs = iso_spec_create();
    if (tu_check(big2 && iso_spec_load_string(bs, big2, strlen(big2), "<big>", NULL) == ISO_OK, "the big spec loads: %s",
                 iso_spec_message(bs)))
        tu_check(iso_spec_model_def(bs)->n_elements == 99004, "the big spec has %zu elements",
                 iso_spec_model_def(bs)->n_elements);
    iso_spec_destroy(bs);
    /* Its solution: 99,004 contributions summed, in the tuned model's order
     * and the reloaded one's, cancel in the symmetric layout (1e-11 seen). */
    out = tuned_at("99,004 elements", big2, 0.5, 1e-9);
    tu_check(out && strstr(out, "The full form") == NULL, "the big spec's tuned spec is written in place");
    free(out);
    free(big);
    free(big2);
    free(src);
}

/* A bench rig's tuned spec is written in place too: the unit's lambda, M3
 * and R/r reload as the design's, and the file's comments stay. */
static void bench_inplace(void)
{
    char *src = tu_read_file(tu_path("problems/iris/bo105-dual-tune.yaml"));
    iso_spec *sp = iso_spec_create(), *back = iso_spec_create();
    iso_problem *p = iso_problem_create();
    char *out = NULL;
    size_t len = 0;
    if (!tu_check(src && iso_spec_load_string(sp, src, strlen(src), "bo105-dual-tune", NULL) == ISO_OK &&
                      iso_problem_setup(p, sp) == ISO_OK,
                  "the dual bench problem sets up: %s", iso_problem_message(p)))
        goto done;
    size_t n = iso_problem_n_vars(p);
    double x[16], lo[16], hi[16];
    if (!tu_check(n <= 16, "%zu variables", n)) goto done;
    iso_problem_start(p, x);
    iso_problem_bounds(p, lo, hi);
    for (size_t k = 0; k < n; k++) x[k] = fmin(fmax(x[k] + 0.02 * (hi[k] - lo[k]), lo[k]), hi[k]);
    FILE *f = open_memstream(&out, &len);
    iso_status st = iso_problem_write_spec(p, x, f);
    fclose(f);
    if (!tu_check(st == ISO_OK, "bench write: %s (%s)", iso_status_string(st), iso_problem_message(p))) goto done;
    tu_check(strstr(out, "The full form") == NULL && strstr(out, "# Dual-frequency IRIS tuning problem"),
             "the bench tuned spec is the source, in place, with its comments");
    if (!tu_check(iso_spec_load_string(back, out, len, "<tuned bench>", NULL) == ISO_OK, "the bench tuned spec reloads: %s",
                  iso_spec_message(back)))
        goto done;
    const iso_element *u = &iso_spec_bench(back)->unit;
    for (size_t k = 0; k < n; k++) {
        const char *nm = iso_problem_var_name(p, k);
        double v = iso_problem_var_value(p, k, x[k]);
        double got = !strcmp(nm, "lambda") ? u->lambda : !strcmp(nm, "M3") ? u->m3 : u->rho;
        tu_close(got, v, 1e-12, 0, "bench reload: %s", nm);
    }
done:
    free(out);
    free(src);
    iso_problem_destroy(p);
    iso_spec_destroy(back);
    iso_spec_destroy(sp);
}

/* text with each (a, b) of subs applied once; NULL if one does not apply. */
static char *edited(const char *path, const char *const (*subs)[2], size_t n)
{
    char *s = tu_read_file(tu_path(path));
    for (size_t i = 0; s && i < n; i++) {
        char *t = tu_replace(s, subs[i][0], subs[i][1]);
        if (!t) tu_check(0, "edit %zu of %s applies", i, path);
        free(s);
        s = t;
    }
    return s;
}

#define ALL_BARS                                                                                                 \
    {"\"DAVI-* vert\", \"DAVI-* lat\"], bounds", "\"*-* vert\", \"*-* lat\"], bounds"},                      \
        {"\"DAVI-* vert\", \"DAVI-* lat\"], range", "\"*-* vert\", \"*-* lat\"], range"},                    \
        {"\"DAVI-* long\"", "\"*-* long\""}, {"\"DAVI-*\"]", "\"*-*\"]"}

/* One scalar read by two isolators (an alias *k, or a merge key <<: *davi)
 * and varied by the design: one value in place (the two replacements at one
 * offset crashed the writer: optimize --out was a segmentation fault). */
static void shared_scalar_tests(void)
{
    static const char *const alias[][2] = {
        {"    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]\n", "    at: [[-1, -1, -1], [1, -1, -1]]\n"},
        {"    K: \"95996.375 lbf/ft\"", "    K: &k \"95996.375 lbf/ft\""},
        {"    rho: -8\n", "    rho: &r -8\n"},
        {"\ndesign:\n", "\n  - {type: davi2d, name: AFT, relative_to: upper_cg, at: [[1, 1, -1], [-1, 1, -1]], K: *k,\n"
                        "     Kx: \"5000000 lbf/ft\", rho: *r, j: 27, tune: N/rev}\ndesign:\n"},
        ALL_BARS,
    };
    char *src = edited("problems/kaman1968/tune-case01.yaml", alias, sizeof alias / sizeof alias[0]);
    char *out = tuned_at("two isolators sharing K and rho by aliases", src, 0.37, 1e-12);
    if (out) {
        tu_check(strstr(out, "The full form") == NULL, "aliases: written in place");
        tu_check(strstr(out, "K: *k,") != NULL && strstr(out, "rho: *r,") != NULL, "aliases: the aliases stay");
        tu_check(count(out, "rho: &r -") == 1, "aliases: the anchored rho is written once");
    }
    free(out);
    free(src);
    static const char *const merge[][2] = {
        {"isolators:\n  - type: davi2d\n", "defaults:\n  davi: &davi {type: davi2d, relative_to: upper_cg, K: \"95996.375 lbf/ft\",\n"
                                           "    Kx: \"5000000 lbf/ft\", rho: -8, j: 27, tune: N/rev}\nisolators:\n  - <<: *davi\n"},
        {"    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]\n", "    at: [[-1, -1, -1], [1, -1, -1]]\n"},
        {"    rho: -8\n    j: 27\n", ""}, /* DAVI's rho and j from the base too */
        {"\ndesign:\n", "\n  - {<<: *davi, name: AFT, at: [[1, 1, -1], [-1, 1, -1]]}\ndesign:\n"},
        ALL_BARS,
    };
    src = edited("problems/kaman1968/tune-case01.yaml", merge, sizeof merge / sizeof merge[0]);
    out = tuned_at("two isolators merging one base", src, 0.37, 1e-12);
    if (out) tu_check(strstr(out, "  - {<<: *davi, name: AFT,") != NULL, "merge: the merge key stays");
    free(out);
    free(src);
    /* K shared, varied on one of the two only: not one value (the full form), no crash. */
    char *part = src = edited("problems/kaman1968/tune-case01.yaml", alias, 4);
    out = tuned_at("an alias varied on one of its users", part, 0.37, 1e-12);
    if (out) tu_check(strstr(out, "The full form") != NULL, "one user varied: the full form");
    free(out);
    free(src);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    inplace_tests();
    bench_inplace();
    shared_scalar_tests();
    char *text = evil_spec();
    iso_spec *sp = iso_spec_create(), *back = iso_spec_create();
    iso_problem *p = iso_problem_create();
    iso_model *m0 = iso_model_create(), *m1 = iso_model_create();
    char *out = NULL;
    size_t len = 0;
    if (!text || iso_spec_load_string(sp, text, strlen(text), "<evil>", NULL) != ISO_OK) {
        tu_check(0, "the spec with special names loads: %s", iso_spec_message(sp));
        goto done;
    }
    tu_check(!strcmp(iso_spec_name(sp), SPEC_NAME_READ), "the spec name reads as written");
    if (!tu_check(iso_problem_setup(p, sp) == ISO_OK, "setup: %s", iso_problem_message(p))) goto done;
    tu_check(!strcmp(iso_problem_var_name(p, 1), VAR_READ), "variable name: \"%s\"", iso_problem_var_name(p, 1));
    size_t n = iso_problem_n_vars(p);
    double *x = malloc(n * sizeof *x);
    iso_problem_start(p, x);
    FILE *f = open_memstream(&out, &len);
    iso_status st = iso_problem_write_spec(p, x, f);
    fclose(f);
    free(x);
    tu_check(st == ISO_OK, "write: %s", iso_status_string(st));
    /* No injected line: every line of the output that starts a key is one the
     * writer writes (the names' line breaks are escapes, not breaks). */
    tu_check(strstr(out, "\nexcitation:") == NULL && strstr(out, "\n  evil:") == NULL,
             "no injected keys in the tuned spec");
    st = iso_spec_load_string(back, out, len, "<tuned>", NULL);
    if (!tu_check(st == ISO_OK, "the tuned spec reloads: %s\n%s", iso_spec_message(back), out)) goto done;
    tu_check(!strcmp(iso_spec_name(back), SPEC_NAME_READ " (tuned)"), "reloaded name: \"%s\"",
             iso_spec_name(back));
    const iso_model_def *d0 = iso_spec_model_def(sp), *d1 = iso_spec_model_def(back);
    tu_check(d0->n_elements == d1->n_elements, "elements %zu vs %zu", d1->n_elements, d0->n_elements);
    size_t same = 0;
    for (size_t i = 0; i < d0->n_elements && i < d1->n_elements; i++)
        same += !strcmp(d0->elements[i].name, d1->elements[i].name) &&
                !strncmp(d1->elements[i].name, EL_READ "-", strlen(EL_READ) + 1);
    tu_check(same == d0->n_elements, "%zu of %zu element names survive", same, d0->n_elements);
    tu_check(iso_spec_case(back)->excitation.kind == iso_spec_case(sp)->excitation.kind,
             "the excitation is the spec's own (nothing injected)");
    /* The same model: the effectivities and the static deflection re-solve to
     * the 15 digits the writer keeps. */
    iso_solution s0, s1;
    memset(&s0, 0, sizeof s0);
    memset(&s1, 0, sizeof s1);
    if (iso_model_build(m0, d0) == ISO_OK && iso_model_build(m1, d1) == ISO_OK &&
        iso_solve(m0, iso_spec_case(sp), NULL, &s0, NULL, 0) == ISO_OK &&
        iso_solve(m1, iso_spec_case(back), NULL, &s1, NULL, 0) == ISO_OK) {
        tu_close(s1.static_deflection_m, s0.static_deflection_m, 1e-12, 0, "static deflection");
        for (size_t h = 0; h < s0.n_harmonics; h++)
            for (int dd = 0; dd < ISO_NDIR; dd++)
                if (s0.excited[h][dd] && isfinite(s0.effectivity[h][dd]))
                    tu_close(s1.effectivity[h][dd], s0.effectivity[h][dd], 1e-9, 0, "E %s %s",
                             s0.harmonics[h].label, iso_direction_name(dd));
    } else
        tu_check(0, "both models build and solve");
    iso_solution_free(&s0);
    iso_solution_free(&s1);
done:
    free(out);
    free(text);
    iso_model_destroy(m0);
    iso_model_destroy(m1);
    iso_problem_destroy(p);
    iso_spec_destroy(back);
    iso_spec_destroy(sp);
    return tu_done();
}
