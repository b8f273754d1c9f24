/* Reports: helpers shared by the JSON and the text renderers. */
#include "report.h"
#include "design.h"
#include "spec_units.h"

#include "dtoa.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The shortest decimal that reads back to v (src/dtoa.c), attached to the
 * json-c double, whose serializer prints it verbatim: no process-global
 * json-c format setting is involved. For every double whose shortest form
 * has at most 15 digits this is "%.15g" (what this writer printed before
 * it had its own formatter). Negative zero is "-0.0": JSON readers (json-c,
 * Python) take "-0" for the integer 0. */
json_object *iso_json_num(double v)
{
    if (!isfinite(v)) return NULL;
    if (v == 0 && signbit(v)) return json_object_new_double_s(v, "-0.0");
    char buf[ISO_DTOA_BUFSIZE];
    iso_dtoa_shortest(buf, v);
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

const char *iso_spec_display_unit(const iso_spec *spec, const char *kind, double *factor)
{
    if (!kind) return NULL;
    iso_disp_units u = iso_display_units(spec);
    static const char *kinds[] = {"length", "deflection", "force", "mass", "stiffness", "damping", "inertia"};
    const char *names[] = {u.len, u.defl, u.force, u.mass, u.stiff, u.damp, u.inertia};
    double factors[] = {u.len_f, u.defl_f, u.force_f, u.mass_f, u.stiff_f, u.damp_f, u.inertia_f};
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (!strcmp(kind, kinds[i])) {
            if (factor) *factor = factors[i];
            return names[i];
        }
    return NULL;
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
    int eff = !strcmp(p->figure, "effectivity");
    snprintf(row->what, sizeof row->what, "%s%s%s%s%s%s%s", p->figure, eff ? " " : "",
             eff ? iso_direction_name(p->direction) : "", p->at_label[0] ? " at " : "", p->at_label,
             p->element[0] ? " of " : "", p->element);
    if (!strcmp(p->figure, "tr_at_notch") || !strcmp(p->figure, "bucket_width_fraction")) {
        size_t l = strlen(row->what);
        snprintf(row->what + l, sizeof row->what - l, " (notch %d)", p->notch);
    }
    if (p->kind == ISO_PUB_VALUE)
        snprintf(row->stmt, sizeof row->stmt, "%g +- %g", p->value, p->tolerance);
    else
        snprintf(row->stmt, sizeof row->stmt, "%s %g", p->kind == ISO_PUB_MIN ? ">=" : "<=", p->value);
}

int iso_fmt_num(char *buf, double v) { return iso_dtoa_shortest(buf, v); }

/* A row: seven numbers of at most ISO_DTOA_BUFSIZE - 1 characters, six commas, a newline. */
_Static_assert(ISO_SWEEP_CSV_ROW_MAX >= 7 * (ISO_DTOA_BUFSIZE - 1) + 7, "CSV row bound");

void iso_wbuf_init(iso_wbuf *w, FILE *f)
{
    w->f = f;
    w->p = w->buf;
    w->err = ISO_OK;
}

iso_status iso_wbuf_flush(iso_wbuf *w)
{
    size_t n = (size_t)(w->p - w->buf);
    if (n && w->err == ISO_OK && fwrite(w->buf, 1, n, w->f) != n) w->err = ISO_ERR_IO;
    w->p = w->buf;
    return w->err;
}

/* One CSV row at p (at most ISO_SWEEP_CSV_ROW_MAX bytes): the frequency,
 * then per direction the effectivity, an empty field where the direction is
 * not excited, "inf" at a notch. Returns the end. */
static char *csv_row(char *p, double hz, const double *E, const int excited[ISO_NDIR])
{
    /* Each run of written fields in one iso_dtoa_list call (a sweep of case
     * 1 has one, the frequency and five directions), each field followed by
     * its comma; the last comma becomes the newline. */
    double v[1 + ISO_NDIR];
    v[0] = hz;
    memcpy(v + 1, E, sizeof(double) * ISO_NDIR);
    for (int k = 0; k <= ISO_NDIR;) {
        int r = k;
        while (r <= ISO_NDIR && (r == 0 || excited[r - 1])) r++;
        if (r > k) {
            p += iso_dtoa_list(p, v + k, (size_t)(r - k), ',');
            k = r;
        } else {
            *p++ = ','; /* not excited: an empty field */
            k++;
        }
    }
    p[-1] = '\n';
    return p;
}

size_t iso_report_sweep_csv_format(char *buf, size_t n, const double *hz, const double *E,
                                   const int excited[ISO_NDIR])
{
    if (!buf || (n && (!hz || !E)) || !excited) return 0;
    char *p = buf;
    for (size_t k = 0; k < n; k++) p = csv_row(p, hz[k], E + k * ISO_NDIR, excited);
    return (size_t)(p - buf);
}

/* The rows of a sweep's CSV; frequencies hz[k] (Hz), or omega[k] / (2 pi)
 * when hz is NULL. */
iso_status iso_sweep_csv_rows(FILE *out, size_t n, const double *omega, const double *hz, const double *E,
                              const int excited[ISO_NDIR])
{
    if (!out || (n && ((!omega && !hz) || !E)) || !excited) return ISO_ERR_INVALID;
    iso_wbuf *w = malloc(sizeof *w);
    if (!w) return ISO_ERR_NOMEM;
    iso_wbuf_init(w, out);
    for (size_t k = 0; k < n && w->err == ISO_OK; k++) {
        char *p = iso_wbuf_room(w, ISO_SWEEP_CSV_ROW_MAX);
        w->p = csv_row(p, hz ? hz[k] : omega[k] / ISO_HZ, E + k * ISO_NDIR, excited);
    }
    iso_status st = iso_wbuf_flush(w);
    free(w);
    return st != ISO_OK ? st : iso_report_status(out);
}

iso_status iso_report_sweep_csv_rows(FILE *out, size_t n, const double *hz, const double *E,
                                     const int excited[ISO_NDIR])
{
    if (n && !hz) return ISO_ERR_INVALID;
    return iso_sweep_csv_rows(out, n, NULL, hz, E, excited);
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
    if (r->outcome == ISO_OPT_OPTIMAL && r->m > 0) {
        v->sens = malloc(r->m * sizeof *v->sens);
        if (!v->sens) return ISO_ERR_NOMEM;
        if (iso_opt_sensitivities(p, r, v->sens) != ISO_OK) {
            free(v->sens);
            v->sens = NULL;
        }
    }
    v->after_ok = snapshot(p, r->x, spec, &v->after, &f1, &v->obj1);
    return ISO_OK;
}

void iso_opt_view_free(iso_opt_view *v)
{
    free(v->x0);
    free(v->sens);
    iso_solution_free(&v->before);
    iso_solution_free(&v->after);
    memset(v, 0, sizeof *v);
}

const char *iso_pareto_unit_suffix(const char *q)
{
    const char *k = iso_quantity_json_key(q);
    size_t n = strlen(q);
    return k && !strncmp(k, q, n) && k[n] == '_' ? k + n + 1 : "";
}

void iso_pareto_slope_key(const iso_pareto_settings *set, char *buf, size_t size)
{
    const char *a = iso_pareto_unit_suffix(set->objectives[0]), *b = iso_pareto_unit_suffix(set->objectives[1]);
    if (!a[0] && !b[0]) iso_fmt(buf, size, "slope");
    else iso_fmt(buf, size, "slope_%s_per_%s", a[0] ? a : "1", b[0] ? b : "1");
}
