/* Reports: helpers shared by the JSON and the text renderers. */
#include "report.h"
#include "design.h"
#include "spec_units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The shortest of %.15g/%.16g/%.17g that round-trips: %.17g always does
 * (DBL_DECIMAL_DIG), and fewer digits keep 0.1 as "0.1". Each width is
 * tried in turn: round-tripping is not monotone in the digits at powers of
 * two, whose rounding interval is narrower below (2^957 reads back from 15
 * digits, not from 16). The text is attached to the json-c double, whose
 * serializer prints it verbatim, so no process-global json-c format setting
 * is involved. Negative zero is "-0.0": JSON readers (json-c, Python) take
 * "-0" for the integer 0. */
json_object *iso_json_num(double v)
{
    if (!isfinite(v)) return NULL;
    if (v == 0 && signbit(v)) return json_object_new_double_s(v, "-0.0");
    char buf[40];
    for (int p = 15; p <= 17; p++) {
        snprintf(buf, sizeof buf, "%.*g", p, v);
        if (p == 17 || strtod(buf, NULL) == v) break;
    }
    return json_object_new_double_s(v, buf);
}

iso_status iso_json_emit(FILE *out, json_object *o, int oom, int pretty)
{
    if (!o || oom) {
        json_object_put(o);
        return ISO_ERR_NOMEM;
    }
    int flags = JSON_C_TO_STRING_NOSLASHESCAPE |
                (pretty ? JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED : JSON_C_TO_STRING_PLAIN);
    size_t len = 0;
    const char *txt = json_object_to_json_string_length(o, flags, &len);
    iso_status st = ISO_OK;
    if (!txt)
        st = ISO_ERR_NOMEM;
    else if (fwrite(txt, 1, len, out) != len || fputc('\n', out) == EOF || ferror(out))
        st = ISO_ERR_IO;
    json_object_put(o);
    return st;
}

iso_disp_units iso_display_units(const iso_spec *spec)
{
    iso_disp_units u;
    if (spec && iso_spec_units(spec) == ISO_UNITS_IMPERIAL) {
        u = (iso_disp_units){"ft", "in", "lb", "slug", "lb/ft", "lb s/ft", "slug ft^2",
                             ISO_FT, ISO_IN, ISO_LBF, ISO_LBF / ISO_FT,
                             ISO_LBF / ISO_FT, ISO_LBF / ISO_FT, ISO_SLUG * ISO_FT * ISO_FT};
    } else {
        u = (iso_disp_units){"m", "mm", "N", "kg", "N/m", "N s/m", "kg m^2",
                             1.0, 0.001, 1.0, 1.0, 1.0, 1.0, 1.0};
    }
    if (!spec) return u;
    /* As the user wrote it: the first unit written per kind. */
    static const su_kind kinds[] = {SU_LEN, SU_DEFL, SU_FORCE, SU_MASS, SU_STIFF, SU_DAMP, SU_INERTIA};
    const char **names[] = {&u.len, &u.defl, &u.force, &u.mass, &u.stiff, &u.damp, &u.inertia};
    double *factors[] = {&u.len_f, &u.defl_f, &u.force_f, &u.mass_f, &u.stiff_f, &u.damp_f, &u.inertia_f};
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        const char *n;
        double f;
        if (spec_units_first(spec, kinds[i], &n, &f) && f > 0) {
            *names[i] = n;
            *factors[i] = f;
        }
    }
    return u;
}

const char *iso_display_var_unit(const iso_spec *spec, iso_problem *p, size_t k, double *factor)
{
    const char *u = iso_problem_var_unit(p, k);
    *factor = iso_problem_var_unit_factor(p, k);
    const char *w;
    double f;
    const design_desc *d = spec ? iso_spec_design(spec) : NULL;
    /* The problem's variables are the spec's design variables, in order. */
    if (d && d->n_vars == iso_problem_n_vars(p) && spec_units_var(spec, k, &w, &f) && f > 0) {
        u = w;
        *factor = f;
    }
    return u;
}

const char *iso_report_constraint_unit(const iso_spec *spec, iso_problem *p, size_t i)
{
    const iso_quantity *qd = iso_quantity_find(iso_problem_constraint_quantity(p, i));
    int imp = spec && iso_spec_units(spec) == ISO_UNITS_IMPERIAL;
    if (!qd) return "";
    /* quantity.c's report units (iso_quantity_report). */
    return qd->unit == QU_LENGTH ? (imp ? "in" : "mm")
           : qd->unit == QU_FORCE ? (imp ? "lbf" : "N")
           : qd->unit == QU_OMEGA ? "Hz"
                                  : "";
}

const char *iso_display_constraint(const iso_spec *spec, iso_problem *p, size_t i, const double *g,
                                   double *value, double *limit, int *lower)
{
    iso_problem_constraint_report(p, i, g, value, limit, lower);
    const iso_quantity *qd = iso_quantity_find(iso_problem_constraint_quantity(p, i));
    if (!qd || (qd->unit != QU_LENGTH && qd->unit != QU_FORCE)) return iso_report_constraint_unit(spec, p, i);
    int imp = spec && iso_spec_units(spec) == ISO_UNITS_IMPERIAL;
    iso_disp_units u = iso_display_units(spec);
    double s = qd->unit == QU_LENGTH ? (imp ? ISO_IN : 0.001) : (imp ? ISO_LBF : 1);
    double f = qd->unit == QU_LENGTH ? u.defl_f : u.force_f;
    *value *= s / f;
    *limit *= s / f;
    return qd->unit == QU_LENGTH ? u.defl : u.force;
}

void iso_published_row(const iso_spec *spec, const iso_model *model, size_t i, iso_pub_row *row)
{
    const iso_published *p = iso_spec_published(spec, i);
    memset(row, 0, sizeof *row);
    row->st = iso_published_evaluate(spec, model, p, &row->observed, &row->pass, row->msg,
                                     sizeof row->msg);
    if (row->st != ISO_OK) row->pass = 0;
    snprintf(row->what, sizeof row->what, "%s%s%s%s%s", p->figure, p->at_label[0] ? " at " : "",
             p->at_label, p->element[0] ? " of " : "", p->element);
    if (!strcmp(p->figure, "tr_at_notch") || !strcmp(p->figure, "bucket_width_fraction")) {
        size_t l = strlen(row->what);
        snprintf(row->what + l, sizeof row->what - l, " (notch %d)", p->notch);
    }
    if (p->kind == ISO_PUB_VALUE)
        snprintf(row->stmt, sizeof row->stmt, "%g +- %g", p->value, p->tolerance);
    else
        snprintf(row->stmt, sizeof row->stmt, "%s %g", p->kind == ISO_PUB_MIN ? ">=" : "<=", p->value);
}

/* Scientific notation with 9 significant digits from integer arithmetic:
 * glibc's printf costs ~0.3 us per double, which would dominate a 100,000
 * point sweep written to CSV. */
int iso_fmt_g9(char *buf, double v)
{
    if (v == 0) {
        memcpy(buf, "0", 2);
        return 1;
    }
    if (!isfinite(v)) {
        const char *s = isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
        strcpy(buf, s);
        return (int)strlen(s);
    }
    char *p = buf;
    if (v < 0) {
        *p++ = '-';
        v = -v;
    }
    /* Exact powers of ten up to 1e22 avoid pow() for the usual magnitudes. */
    static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    int e = (int)floor(log10(v));
    int sh = 8 - e;
    double scaled = (sh >= 0 && sh <= 22)    ? v * p10[sh]
                    : (sh < 0 && sh >= -22) ? v / p10[-sh]
                                            : v * pow(10.0, sh);
    unsigned long long m = (unsigned long long)llround(scaled);
    if (m >= 1000000000ULL) {
        m = (m + 5) / 10;
        e++;
    } else if (m < 100000000ULL) {
        m *= 10;
        e--;
    }
    char dig[9];
    for (int i = 8; i >= 0; i--) {
        dig[i] = (char)('0' + m % 10);
        m /= 10;
    }
    int nd = 9;
    while (nd > 1 && dig[nd - 1] == '0') nd--;
    if (e >= -4 && e < 9) {
        if (e < 0) {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -e - 1; i++) *p++ = '0';
            for (int i = 0; i < nd; i++) *p++ = dig[i];
        } else {
            for (int i = 0; i <= e; i++) *p++ = i < nd ? dig[i] : '0';
            if (nd > e + 1) {
                *p++ = '.';
                for (int i = e + 1; i < nd; i++) *p++ = dig[i];
            }
        }
    } else {
        *p++ = dig[0];
        if (nd > 1) {
            *p++ = '.';
            for (int i = 1; i < nd; i++) *p++ = dig[i];
        }
        *p++ = 'e';
        if (e < 0) {
            *p++ = '-';
            e = -e;
        } else
            *p++ = '+';
        if (e >= 100) *p++ = (char)('0' + e / 100);
        *p++ = (char)('0' + (e / 10) % 10);
        *p++ = (char)('0' + e % 10);
    }
    *p = 0;
    return (int)(p - buf);
}

/* The solution of the problem's model as last evaluated, without the TR
 * figures (the optimize reports do not show them). */
static int snapshot(iso_problem *p, const double *x, const iso_spec *spec, iso_solution *s,
                    double *f, double *obj_si)
{
    memset(s, 0, sizeof *s);
    *f = NAN;
    *obj_si = NAN;
    if (iso_problem_eval(p, x, f, NULL, NULL, NULL) != ISO_OK) return 0;
    *obj_si = iso_problem_objective_si(p);
    const iso_model *m = iso_problem_model(p);
    if (!m) return 0;
    iso_analysis_settings set;
    iso_analysis_settings_default(&set);
    set.tr_figures = 0;
    return iso_solve(m, iso_spec_case(spec), &set, s, NULL, 0) == ISO_OK;
}

iso_status iso_opt_view_take(iso_opt_view *v, const iso_spec *spec, iso_problem *p,
                             const iso_opt_result *r)
{
    memset(v, 0, sizeof *v);
    size_t n = iso_problem_n_vars(p);
    v->x0 = malloc((n ? n : 1) * sizeof *v->x0);
    if (!v->x0) return ISO_ERR_NOMEM;
    iso_problem_start(p, v->x0);
    double f1;
    v->before_ok = snapshot(p, v->x0, spec, &v->before, &v->f0, &v->obj0);
    v->after_ok = snapshot(p, r->x, spec, &v->after, &f1, &v->obj1);
    return ISO_OK;
}

void iso_opt_view_free(iso_opt_view *v)
{
    free(v->x0);
    iso_solution_free(&v->before);
    iso_solution_free(&v->after);
    memset(v, 0, sizeof *v);
}
