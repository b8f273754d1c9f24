/* Output in the user's units (issue 11): the text reports show each kind of
 * quantity in the unit the user first wrote for it, a design variable in the
 * unit written at the key it varies (an imperial spec's K in lbf/in stays
 * lbf/in, not lbf/ft), the objective line and the constraint table in the
 * spec's units; JSON stays SI with the unit in its keys; JSON null means
 * only "not excited" (a notch is the cap, listed in effectivity_notches);
 * text `modes` prints the mode shapes. */
#include "report.h"
#include "testutil.h"

#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *capture_text(FILE *f)
{
    long n = ftell(f);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (!s) return NULL;
    rewind(f);
    s[fread(s, 1, (size_t)n, f)] = 0;
    return s;
}
#define CAPTURE(st, text, call)                                                                    \
    do {                                                                                           \
        FILE *out = tmpfile();                                                                     \
        (st) = out ? (call) : ISO_ERR_IO;                                                          \
        (text) = out ? capture_text(out) : NULL;                                                   \
        if (out) fclose(out);                                                                      \
    } while (0)

/* The number after label on its line ("Vertical spring rate   272681.8 lbf/ft"). */
static double number_after(const char *text, const char *label, char *unit, size_t us)
{
    const char *q = text ? strstr(text, label) : NULL;
    if (!q) return NAN;
    q += strlen(label);
    char *end;
    double v = strtod(q, &end);
    if (unit) {
        while (*end == ' ') end++;
        size_t k = strcspn(end, " \n(");
        snprintf(unit, us, "%.*s", (int)k, end);
    }
    return v;
}

static iso_spec *load_text(const char *text, const char *label)
{
    iso_spec *s = iso_spec_create();
    if (!text || iso_spec_load_string(s, text, strlen(text), label, NULL) != ISO_OK) {
        tu_check(0, "%s loads: %s", label, iso_spec_message(s));
        iso_spec_destroy(s);
        return NULL;
    }
    return s;
}

/* An imperial spec whose K is written in lbf/in and its deflection limit
 * in in: the optimize table, the solve report and the display units. */
static void lbf_per_in(void)
{
    char *src = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    /* 95996.375 lbf/ft = 7999.697916666667 lbf/in. */
    char *t = src ? tu_replace(src, "K: \"95996.375 lbf/ft\"", "K: \"7999.697916666667 lbf/in\"") : NULL;
    iso_spec *sp = load_text(t, "K in lbf/in");
    iso_problem *p = iso_problem_create();
    iso_model *m = iso_model_create();
    iso_opt_result r;
    memset(&r, 0, sizeof r);
    if (!sp) goto done;
    iso_disp_units u = iso_display_units(sp);
    tu_check(!strcmp(u.stiff, "lbf/in") && fabs(u.stiff_f - ISO_LBF / ISO_IN) <= 1e-15 * u.stiff_f,
             "display stiffness unit: \"%s\" (%.17g N/m), expected the first written, lbf/in", u.stiff, u.stiff_f);
    tu_check(!strcmp(u.defl, "in") && !strcmp(u.mass, "slug"), "deflection \"%s\" (the constraint's), mass \"%s\"",
             u.defl, u.mass);
    tu_check(!strcmp(u.len, "ft") && !strcmp(u.force, "lb"),
             "length \"%s\", force \"%s\": nothing written, so the imperial system's", u.len, u.force);
    iso_status st;
    char *text;
    /* solve: the vertical rate in lbf/in. */
    iso_solution s;
    memset(&s, 0, sizeof s);
    if (tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK &&
                     iso_solve(m, iso_spec_case(sp), NULL, &s, NULL, 0) == ISO_OK,
                 "the lbf/in spec solves")) {
        CAPTURE(st, text, iso_report_solution_text(out, sp, &s));
        char unit[32] = "";
        double k = number_after(text, "Vertical spring rate", unit, sizeof unit);
        tu_check(st == ISO_OK && !strcmp(unit, "lbf/in"), "solve text: vertical rate in \"%s\", expected lbf/in", unit);
        tu_close(k, s.vertical_rate_n_per_m / (ISO_LBF / ISO_IN), 1e-6, 0, "solve text: vertical rate, lbf/in");
        free(text);
    }
    iso_solution_free(&s);
    /* optimize: K's row in lbf/in, the objective in lb, the table's units. */
    if (!tu_check(iso_problem_setup(p, sp) == ISO_OK, "setup: %s", iso_problem_message(p))) goto done;
    iso_opt_settings set;
    iso_spec_optimizer_settings(sp, &set);
    char msg[512];
    if (!tu_check(iso_optimize(p, &set, &r, msg, sizeof msg) == ISO_OK, "optimize: %s", msg)) goto done;
    CAPTURE(st, text, iso_report_optimize_text(out, sp, p, &r));
    tu_check(st == ISO_OK, "optimize text: %s", iso_status_string(st));
    char row[160] = "";
    const char *k = text ? strstr(text, "\n  K ") : NULL;
    if (k) {
        const char *e = strchr(k + 1, '\n');
        snprintf(row, sizeof row, "%.*s", e ? (int)(e - k - 1) : 100, k + 1);
    }
    size_t rl = strlen(row);
    tu_check(rl > 7 && !strcmp(row + rl - 7, " lbf/in"), "optimize text: K's row ends in lbf/in: \"%s\"", row);
    size_t kk = 1; /* the spec's variables: R_over_r, K, Kx, z */
    double K1 = iso_problem_var_value(p, kk, r.x[kk]) / (ISO_LBF / ISO_IN);
    double shown = k ? strtod(k + 30, NULL) : NAN; /* after the name column: start, then optimum */
    char *e2;
    shown = k ? strtod(k + 29, &e2) : NAN;
    double opt = k ? strtod(e2, NULL) : NAN;
    tu_close(shown, 7999.697916666667, 1e-6, 0, "optimize text: K start in lbf/in");
    tu_close(opt, K1, 1e-6, 0, "optimize text: K optimum in lbf/in");
    const char *obj = text ? strstr(text, "unscaled ") : NULL;
    tu_check(obj && strstr(obj, " lb)\n") && strstr(obj, " lb)\n") - obj < 60,
             "optimize text: the objective (a weight) in lb");
    tu_check(text && strstr(text, "(deflections in in, forces in lb)"), "optimize text: the constraint table's units");
    free(text);
    /* JSON: SI, the unit in the design keys; the constraints name theirs. */
    CAPTURE(st, text, iso_report_optimize_json(out, sp, p, &r));
    json_object *o = text ? json_tokener_parse(text) : NULL, *d = NULL, *v = NULL, *c = NULL, *cu = NULL, *ou = NULL;
    int ok = o && json_object_object_get_ex(o, "design", &d) && json_object_object_get_ex(d, "K_n_per_m", &v) &&
             json_object_object_get_ex(d, "z_m", NULL) && json_object_object_get_ex(d, "R_over_r", NULL);
    tu_check(ok, "optimize JSON: design keys K_n_per_m, z_m, R_over_r");
    if (ok) tu_close(json_object_get_double(v), iso_problem_var_value(p, kk, r.x[kk]), 1e-15, 0, "optimize JSON: K in N/m");
    ok = o && json_object_object_get_ex(o, "constraints", &c) &&
         json_object_object_get_ex(json_object_array_get_idx(c, 0), "unit", &cu) &&
         !strcmp(json_object_get_string(cu), "in") && json_object_object_get_ex(o, "objective_unit", &ou) &&
         !strcmp(json_object_get_string(ou), "N");
    tu_check(ok, "optimize JSON: the deflection constraint's unit \"in\", objective_unit \"N\"");
    json_object_put(o);
    free(text);
done:
    iso_opt_result_free(&r);
    iso_problem_destroy(p);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    free(t);
    free(src);
}

/* Units written in a spec of the other system are still the user's: an
 * imperial spec with K in kN/mm and a deflection limit in mm. */
static void si_written(void)
{
    char *src = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    char *b = src ? tu_replace(src, "K: \"95996.375 lbf/ft\"", "K: \"1.400961779 kN/mm\"") : NULL;
    char *t = b ? tu_replace(b, "max: \"0.10 in\"", "max: \"2.54 mm\"") : NULL;
    iso_spec *sp = load_text(t, "imperial with kN/mm");
    if (sp) {
        iso_disp_units u = iso_display_units(sp);
        tu_check(!strcmp(u.stiff, "kN/mm") && fabs(u.stiff_f - 1e6) <= 1e-9, "stiffness \"%s\" (%.17g)", u.stiff,
                 u.stiff_f);
        tu_check(!strcmp(u.defl, "mm") && fabs(u.defl_f - 0.001) <= 1e-18, "deflection \"%s\" (%.17g)", u.defl, u.defl_f);
        tu_check(!strcmp(u.len, "ft") && !strcmp(u.mass, "slug"), "length \"%s\", mass \"%s\"", u.len, u.mass);
    }
    iso_spec_destroy(sp);
    /* case01 writes a weight in lbf and K in lbf/ft, nothing else: those,
     * and the system's units for the rest. */
    iso_spec *c1 = iso_spec_create();
    if (tu_check(iso_spec_load_file(c1, tu_path("problems/kaman1968/case01.yaml"), NULL) == ISO_OK, "case01 loads")) {
        iso_disp_units u = iso_display_units(c1);
        tu_check(!strcmp(u.len, "ft") && !strcmp(u.defl, "in") && !strcmp(u.force, "lbf") && !strcmp(u.stiff, "lbf/ft") &&
                     !strcmp(u.damp, "lb s/ft") && !strcmp(u.inertia, "slug ft^2"),
                 "case01: ft, in, lbf, lbf/ft, lb s/ft, slug ft^2 (got %s %s %s %s %s %s)", u.len, u.defl, u.force,
                 u.stiff, u.damp, u.inertia);
    }
    iso_spec_destroy(c1);
    iso_disp_units n = iso_display_units(NULL);
    tu_check(!strcmp(n.stiff, "N/m") && n.stiff_f == 1 && !strcmp(n.defl, "mm"), "no spec: SI (%s, %s)", n.stiff, n.defl);
    free(t);
    free(b);
    free(src);
}

/* A solution with exact notches: null only where not excited; the notch is
 * the cap 1e12 and is listed. */
static void json_null(void)
{
    char *src = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    iso_spec *sp = load_text(src, "tune-case01");
    iso_model *m = iso_model_create();
    iso_solution s;
    memset(&s, 0, sizeof s);
    if (sp && iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK &&
        iso_solve(m, iso_spec_case(sp), NULL, &s, NULL, 0) == ISO_OK) {
        size_t notches = 0, nulls = 0, bad = 0;
        for (size_t h = 0; h < s.n_harmonics; h++)
            for (int d = 0; d < ISO_NDIR; d++) notches += s.excited[h][d] && isinf(s.effectivity[h][d]);
        tu_check(notches > 0, "tune-case01 has exact notches at N/rev (%zu)", notches);
        iso_status st;
        char *text;
        CAPTURE(st, text, iso_report_solve_json(out, sp, m, &s));
        json_object *o = text ? json_tokener_parse(text) : NULL, *eff = NULL, *en = NULL;
        if (tu_check(st == ISO_OK && o && json_object_object_get_ex(o, "effectivity", &eff), "solve JSON parses")) {
            for (size_t h = 0; h < s.n_harmonics; h++)
                for (int d = 0; d < ISO_NDIR; d++) {
                    json_object *hv = NULL, *v = NULL;
                    json_object_object_get_ex(eff, s.harmonics[h].label, &hv);
                    json_object_object_get_ex(hv, iso_direction_name(d), &v);
                    if (!s.excited[h][d]) {
                        nulls++;
                        bad += v != NULL;
                    } else if (isinf(s.effectivity[h][d]))
                        bad += !v || json_object_get_double(v) != 1e12;
                    else
                        bad += !v;
                }
            tu_check(bad == 0, "null only for the %zu directions not excited; %zu notches at 1e12 (%zu wrong)", nulls,
                     notches, bad);
            size_t listed = 0;
            if (json_object_object_get_ex(o, "effectivity_notches", &en))
                for (size_t i = 0; i < json_object_array_length(en); i++) {
                    json_object *e = json_object_array_get_idx(en, i), *hh, *dd;
                    if (json_object_object_get_ex(e, "harmonic", &hh) && json_object_object_get_ex(e, "direction", &dd))
                        listed += !strcmp(json_object_get_string(hh), "N/rev");
                }
            tu_check(en && listed == notches && json_object_array_length(en) == notches,
                     "effectivity_notches lists the %zu notches (%zu listed)", notches, listed);
        }
        json_object_put(o);
        free(text);
        /* Text modes: the shapes, each scaled to a largest entry of +1. */
        iso_status cs;
        iso_solver *sv = iso_solver_create(m, NULL, NULL, &cs, NULL, 0);
        if (tu_check(sv != NULL, "solver")) {
            CAPTURE(st, text, iso_report_modes_shapes_text(out, sp, sv, &s));
            const char *sh = text ? strstr(text, "mode shapes (translations in ft, rotations in rad") : NULL;
            tu_check(st == ISO_OK && sh, "modes text: the shapes in ft and rad");
            tu_check(sh && strstr(sh, "U.x") && strstr(sh, "L.yaw"), "modes text: the 12 coordinates named");
            size_t rows = 0, ones = 0;
            for (const char *l = sh ? strchr(sh, '\n') : NULL; l && l[1]; l = strchr(l + 1, '\n')) {
                unsigned mode;
                if (sscanf(l + 1, "%u", &mode) == 1) {
                    rows++;
                    const char *e = strchr(l + 1, '\n');
                    const char *one = strstr(l + 1, "+1.000");
                    ones += one && (!e || one < e);
                }
            }
            tu_check(rows == s.n_elastic && ones == s.n_elastic,
                     "modes text: %zu shape rows for %zu modes, each with a +1.000 (%zu)", rows, s.n_elastic, ones);
            /* The heave mode (dominant z): U.z = +1, L.z as the
             * mass-normalised shape's ratio. */
            size_t hv = 0;
            for (size_t r = 0; r < s.n_elastic; r++)
                if (s.dominant[r] == 2) hv = r;
            const double *phi = iso_solver_mode_shape(sv, s.n_rigid + hv);
            char want[32];
            snprintf(want, sizeof want, "%+7.3f", phi[8] / phi[2]);
            tu_check(sh && strstr(sh, want), "modes text: heave mode's L.z/U.z = %s", want);
            free(text);
        }
        iso_solver_destroy(sv);
    } else
        tu_check(0, "tune-case01 builds and solves");
    iso_solution_free(&s);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    free(src);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    lbf_per_in();
    si_written();
    json_null();
    return tu_done();
}
