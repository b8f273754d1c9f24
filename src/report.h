/* Private: helpers shared by the report renderers (report_json.c,
 * report_text.c). One renderer per format over these, as cmark does. */
#ifndef ISO_REPORT_H
#define ISO_REPORT_H

#include "internal.h"

#include <json-c/json.h>
#include <math.h>
#include <stdio.h>

/* The one JSON number writer: the shortest decimal that strtod reads back
 * to the same double (iso_fmt_num), printed verbatim by json-c (no
 * process-global format); "-0.0" for negative zero. NULL (JSON null) for a
 * non-finite v, and when out of memory for a finite one. */
json_object *iso_json_num(double v);

/* Serialise o (pretty: indented, else one line; never escaping '/'),
 * append a newline, release o. o == NULL or oom != 0 means a json-c
 * allocation failed while building it: ISO_ERR_NOMEM, nothing written. A
 * write error: ISO_ERR_IO. */
iso_status iso_json_emit(FILE *out, json_object *o, int oom, int pretty);

/* Parts of documents shared by several reports (report_json.c). Each sets
 * *oom when a json-c allocation fails. */
json_object *iso_json_effectivity(int *oom, const iso_solution *s);   /* per harmonic, per direction */
/* [{harmonic, direction}] where the effectivity is at the cap (a notch). */
json_object *iso_json_effectivity_notches(int *oom, const iso_solution *s);
json_object *iso_json_solution(int *oom, const iso_spec *spec, const iso_solution *s);
json_object *iso_json_tr_figures(int *oom, const iso_tr_result *r);   /* notches, buckets, resonances */
json_object *iso_json_published(int *oom, const iso_spec *spec, const iso_model *model); /* model NULL: bench */
json_object *iso_json_mechanical_instability(int *oom, const iso_solution *s); /* Table XXIII */

/* Display units of the text reports: per kind, the unit the user first
 * wrote for that kind in the spec ("lbf/ft", "kN/mm"; a length under
 * constraints:, objective:, transient: or study: is a deflection), else the
 * spec's unit system's (imperial: ft, in, lb, slug, lb/ft, lb s/ft,
 * slug ft^2; SI: m, mm, N, kg, N/m, N s/m, kg m^2). spec NULL: SI. */
typedef struct {
    const char *len, *defl, *force, *mass, *stiff, *damp, *inertia;
    double len_f, defl_f, force_f, mass_f, stiff_f, damp_f, inertia_f; /* SI value of one display unit */
} iso_disp_units;
iso_disp_units iso_display_units(const iso_spec *spec);
/* Mode r's share of kinetic energy in its dominant class (a direction, or
 * the absorbers: 1 less the directions' shares). */
static inline double iso_mode_dominant_share(const iso_solution *s, size_t r)
{
    const double *f = s->energy_fraction + r * ISO_NDIR;
    if (s->dominant[r] >= 0 && s->dominant[r] < ISO_NDIR) return f[s->dominant[r]];
    double b = 0;
    for (int d = 0; d < ISO_NDIR; d++) b += f[d];
    return 1 - b;
}
/* Design variable k's display unit: the unit written at the key it varies
 * (its first element's), else the problem's (iso_problem_var_unit). */
const char *iso_display_var_unit(const iso_spec *spec, iso_problem *p, size_t k, double *factor);
/* Constraint i at g: value and limit in the display units (a length in the
 * deflection unit, a force in the force unit, frequencies in Hz, plain
 * numbers plain); returns the unit ("" for plain). */
const char *iso_display_constraint(const iso_spec *spec, iso_problem *p, size_t i, const double *g,
                                   double *value, double *limit, int *lower);
/* The unit of iso_problem_constraint_report's value and limit of constraint
 * i ("in" or "mm", "lbf" or "N", "Hz", "" for a plain number). */
const char *iso_report_constraint_unit(const iso_spec *spec, iso_problem *p, size_t i);

/* One published figure, evaluated and described: what (e.g. "tr_at_notch
 * (notch 1)"), statement (e.g. "0.05 +- 0.01"). st != ISO_OK: msg says why. */
typedef struct {
    char what[160], stmt[64], msg[512];
    iso_status st;
    double observed;
    int pass;
} iso_pub_row;
void iso_published_row(const iso_spec *spec, const iso_model *model, size_t i, iso_pub_row *row);

/* What the optimize reports show besides the result: the start x0 (n),
 * the objective at the start (scaled f0, SI obj0) and at the result (SI
 * obj1), the solutions at both points (ok = 0 where it could not be
 * computed), and for a certified optimum the sensitivities to the limits
 * (sens: m entries, NULL otherwise). Evaluates p at x0 and at r->x (the
 * model of p is then r->x's). */
typedef struct {
    double *x0;
    double f0, obj0, obj1;
    iso_solution before, after;
    int before_ok, after_ok;
    iso_opt_sensitivity *sens;
} iso_opt_view;
iso_status iso_opt_view_take(iso_opt_view *v, const iso_spec *spec, iso_problem *p,
                             const iso_opt_result *r);
void iso_opt_view_free(iso_opt_view *v);

/* The unit part of a quantity's solve key, "static_deflection_m" -> "m"
 * ("" for a plain quantity): the Pareto reports' key and column suffixes. */
const char *iso_pareto_unit_suffix(const char *q);
/* The key of a Pareto point's slope dA/dB (iso_pareto_point.trade) in CSV
 * and JSON: "slope_<A's unit>_per_<B's unit>" from the quantities' SI keys
 * ("slope_n_per_m" for weight against deflection; a plain quantity's unit
 * is "1"; "slope" when both are plain). */
void iso_pareto_slope_key(const iso_pareto_settings *set, char *buf, size_t size);

/* The one number writer of CSV, JSON and the transient histories: the
 * shortest decimal that reads back to v (src/dtoa.c, docs/output.md), in
 * printf's %.Pg notation with P = max(15, digits). buf holds at least 32
 * bytes; returns the length. "nan", "inf", "-inf" for non-finite values. */
int iso_fmt_num(char *buf, double v);
/* Its former name (it wrote 9 digits): the same writer now. */
static inline int iso_fmt_g9(char *buf, double v) { return iso_fmt_num(buf, v); }

/* A block writer for long numeric reports: text is gathered in a 64 KiB
 * block and handed to fwrite a block at a time, so that a 100,000-point
 * sweep costs one library call per 64 KiB rather than several per number.
 * err is set (ISO_ERR_IO) by the first failed fwrite; later writes are
 * dropped. */
typedef struct {
    FILE *f;
    char *p;
    iso_status err;
    char buf[65536];
} iso_wbuf;
void iso_wbuf_init(iso_wbuf *w, FILE *f);
/* Hand the gathered text to fwrite (the FILE's own buffering follows). */
iso_status iso_wbuf_flush(iso_wbuf *w);
/* Room for at least n more bytes (n <= 4096), flushing when needed. */
static inline char *iso_wbuf_room(iso_wbuf *w, size_t n)
{
    if ((size_t)(w->buf + sizeof w->buf - w->p) < n) iso_wbuf_flush(w);
    return w->p;
}
static inline void iso_wbuf_puts(iso_wbuf *w, const char *s, size_t n)
{
    while (n) {
        size_t k = n < 4096 ? n : 4096;
        char *p = iso_wbuf_room(w, k);
        for (size_t i = 0; i < k; i++) p[i] = s[i];
        w->p = p + k;
        s += k;
        n -= k;
    }
}
/* A JSON number (iso_fmt_num), or null when v is not finite. */
static inline void iso_wbuf_json_num(iso_wbuf *w, double v)
{
    char *p = iso_wbuf_room(w, 32);
    if (!isfinite(v)) {
        p[0] = 'n', p[1] = 'u', p[2] = 'l', p[3] = 'l';
        w->p = p + 4;
    } else if (v == 0 && signbit(v)) {
        w->p = p + 4;
        p[0] = '-', p[1] = '0', p[2] = '.', p[3] = '0'; /* as iso_json_num */
    } else {
        w->p = p + iso_fmt_num(p, v);
    }
}

/* The rows of a sweep's CSV (report.c) and its JSON (report_json.c), the
 * frequencies hz[k] in Hz or, hz NULL, omega[k] / (2 pi). */
iso_status iso_sweep_csv_rows(FILE *out, size_t n, const double *omega, const double *hz, const double *E,
                              const int excited[ISO_NDIR]);
iso_status iso_sweep_json(FILE *out, iso_method method, size_t n, const double *omega, const double *hz,
                          const double *E, const int excited[ISO_NDIR]);

/* Status of a finished FILE report. */
static inline iso_status iso_report_status(FILE *out) { return ferror(out) ? ISO_ERR_IO : ISO_OK; }

#endif
