/* The design-quantity table (quantity.h): one row per quantity. */
#include "quantity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>


static void name_effectivity(const design_item *it, int index, const char *element, const iso_name_units *nu, char *buf,
                             size_t size)
{
    (void)index, (void)element, (void)nu;
    iso_fmt(buf, size, "E_%s(%s) >= %g", iso_direction_name(it->dir), it->label, it->limit);
}

static void name_frequency(const design_item *it, int index, const char *element, const iso_name_units *nu, char *buf,
                           size_t size)
{
    (void)element, (void)nu;
    iso_fmt(buf, size, "mode %d >= %g x %s (%.4g Hz)", index + 1, it->limit / it->omega, it->label,
            it->limit / ISO_HZ);
}

static void name_separation(const design_item *it, int index, const char *element, const iso_name_units *nu, char *buf,
                            size_t size)
{
    (void)element, (void)nu;
    iso_fmt(buf, size, "mode %d off multiples of %s by >= %g", index + 1, it->label, it->limit);
}

/* Lengths in names: the spec's deflection unit. */
static double name_len(double v, const iso_name_units *nu, const char **u)
{
    *u = nu->len;
    return v / nu->len_f;
}

static void name_stroke(const design_item *it, int index, const char *element, const iso_name_units *nu, char *buf,
                        size_t size)
{
    (void)index;
    const char *u;
    double dl = name_len(it->limit, nu, &u);
    iso_fmt(buf, size, "stroke at %g g %s <= %g %s", it->load_factor, element ? element : "", dl, u);
}

static void name_travel(const design_item *it, int index, const char *element, const iso_name_units *nu, char *buf,
                        size_t size)
{
    (void)index;
    const char *u;
    double dl = name_len(it->limit, nu, &u);
    if (it->gust == 0)
        iso_fmt(buf, size, "travel%s%s at %g g <= %g %s", element ? " " : "", element ? element : "", it->load_factor,
                dl, u);
    else
        iso_fmt(buf, size, "travel%s%s at %g g + %g g pulse (%g s) <= %g %s", element ? " " : "",
                element ? element : "", it->load_factor, it->gust, it->duration, dl, u);
}

static void name_instability(const design_item *it, int index, const char *element, const iso_name_units *nu, char *buf,
                             size_t size)
{
    (void)element, (void)nu;
    /* Whether a mode is in-plane depends on the design: the name says the
     * condition, and the report's value for another mode is 2 x the limit. */
    iso_fmt(buf, size, "mode %d (if in-plane) + %g/rev >= %g/rev + %g", index + 1, it->lag_per_rev, it->range_top,
            it->limit);
}

/* Every design quantity. Objective sense +1 minimise, -1 maximise, 0 not an
 * objective; con_forms 0: not a constraint. */
#define AIR QF_AIRCRAFT
#define BENCH QF_BENCH
static const iso_quantity table[] = {
    {.name = "effectivity", .label = "E", .json_key = "effectivity", .unit = QU_NONE,
     .obj_sense = -1, .obj_forms = AIR, .con_forms = AIR, .gform = QG_LOG_LOWER, .count = QC_ONE,
     .harmonics = 1, .keys = QK_AT_DIRECTION, .value = iso_qv_effectivity, .name_fn = name_effectivity,
     .cond_dep = QD_SPEED | QD_VARIANT},
    {.name = "static_deflection", .label = "static_deflection", .json_key = "static_deflection_m",
     .unit = QU_LENGTH, .obj_sense = 1, .obj_forms = AIR, .con_forms = AIR, .gform = QG_UPPER,
     .count = QC_ONE, .keys = QK_SCALED, .value = iso_qv_deflection, .cond_dep = QD_VARIANT},
    {.name = "isolator_weight", .label = "isolator_weight", .json_key = "isolator_weight_n",
     .unit = QU_FORCE, .obj_sense = 1, .obj_forms = AIR | BENCH, .con_forms = AIR | BENCH,
     .gform = QG_UPPER, .count = QC_ONE, .keys = QK_SCALED, .value = iso_qv_weight},
    {.name = "natural_frequencies", .label = "mode", .json_key = "natural_frequencies_hz",
     .unit = QU_OMEGA, .con_forms = AIR, .gform = QG_SQUARE_LOWER, .count = QC_MODES,
     .keys = QK_OF | QK_OF_RATIO | QK_SI_GRADIENT | QK_MODES, .value = iso_qv_frequency,
     .name_fn = name_frequency, .cond_dep = QD_SPEED | QD_VARIANT},
    {.name = "frequency_separation", .label = "mode", .unit = QU_NONE, .con_forms = AIR,
     .gform = QG_LOWER, .count = QC_MODES, .keys = QK_OF | QK_BELOW_HALF | QK_SI_GRADIENT | QK_MODES,
     .value = iso_qv_separation, .name_fn = name_separation, .cond_dep = QD_SPEED | QD_VARIANT},
    {.name = "bar_length", .label = "bar length", .unit = QU_LENGTH, .con_forms = AIR,
     .gform = QG_UPPER, .count = QC_BARS, .keys = QK_PIVOT | QK_BARS, .value = iso_qv_bar_length},
    {.name = "stroke", .label = "stroke", .unit = QU_LENGTH, .con_forms = AIR, .gform = QG_UPPER,
     .count = QC_BARS, .keys = QK_LOAD_FACTOR | QK_BARS, .value = iso_qv_stroke, .name_fn = name_stroke,
     .cond_dep = QD_VARIANT},
    {.name = "bucket_width", .label = "bucket_width", .json_key = "bucket_width_fraction",
     .unit = QU_NONE, .obj_sense = -1, .obj_forms = BENCH, .con_forms = BENCH, .gform = QG_LOWER,
     .count = QC_NOTCHES, .keys = QK_NOTCH | QK_SCALED, .value = iso_qv_bucket},
    {.name = "tr_at_notch", .label = "tr_at", .json_key = "tr_at_notch", .unit = QU_NONE,
     .obj_sense = 1, .obj_forms = BENCH, .con_forms = BENCH, .gform = QG_UPPER, .count = QC_NOTCHES,
     .keys = QK_NOTCH | QK_SCALED, .value = iso_qv_tr_notch},
    {.name = "notch_error", .label = "notch_error", .unit = QU_NONE, .obj_sense = 1, .obj_forms = AIR,
     .count = QC_ONE, .keys = QK_TARGET_BAR, .value = iso_qv_notch_error},
    {.name = "min_effectivity", .label = "min E", .unit = QU_NONE, .obj_sense = -1, .obj_forms = AIR,
     .gform = QG_LOG_LOWER, .count = QC_ONE, .harmonics = 1, .keys = QK_AT_DIRECTION | QK_BAND,
     .value = iso_qv_min_effectivity},
    /* Isolator travel: each element's quasi-static deflection per g times
     * (n_s + n_g DAF), against an allowed stroke (objective.c, iso_qv_travel). */
    {.name = "travel", .label = "travel", .unit = QU_LENGTH, .con_forms = AIR, .gform = QG_UPPER,
     .count = QC_ELEMENTS, .keys = QK_GUST | QK_MODES, .value = iso_qv_travel, .name_fn = name_travel,
     .cond_dep = QD_VARIANT},
    /* Center of mechanical instability above the operating range: one
     * scalar per elastic mode, in-plane modes only (iso_qv_instability). */
    {.name = "instability_margin", .label = "instability", .unit = QU_NONE, .con_forms = AIR,
     .gform = QG_LOWER, .count = QC_MODES, .keys = QK_LAG | QK_MODES | QK_SI_GRADIENT,
     .value = iso_qv_instability, .name_fn = name_instability, .cond_dep = QD_SPEED | QD_VARIANT},
};
#undef AIR
#undef BENCH

size_t iso_quantity_count(void) { return sizeof table / sizeof table[0]; }

const iso_quantity *iso_quantity_at(size_t i) { return i < iso_quantity_count() ? &table[i] : NULL; }

const iso_quantity *iso_quantity_find(const char *name)
{
    for (size_t i = 0; name && i < iso_quantity_count(); i++)
        if (!strcmp(table[i].name, name)) return &table[i];
    return NULL;
}

const char *iso_quantity_json_key(const char *quantity)
{
    const iso_quantity *qd = iso_quantity_find(quantity);
    return qd ? qd->json_key : NULL;
}

void iso_quantity_names(int con, char *buf, size_t size)
{
    size_t n = 0, k = 0, len = 0;
    for (size_t i = 0; i < iso_quantity_count(); i++) n += con ? table[i].con_forms != 0 : table[i].obj_sense != 0;
    if (size) buf[0] = 0;
    for (size_t i = 0; i < iso_quantity_count(); i++) {
        if (con ? table[i].con_forms == 0 : table[i].obj_sense == 0) continue;
        const char *sep = k == 0 ? "" : k + 1 == n ? " or " : ", ";
        int w = snprintf(buf + len, len < size ? size - len : 0, "%s%s", sep, table[i].name);
        if (w > 0) len += (size_t)w;
        if (len >= size) break;
        k++;
    }
}

double iso_quantity_g(const iso_quantity *qd, double limit, double v, const double *dv, double *dg, size_t nv,
                      const double *dvdx)
{
    double g = 0;
    switch (qd->gform) {
    case QG_UPPER:
        g = v / limit - 1;
        if (dv)
            for (size_t k = 0; k < nv; k++) dg[k] = dv[k] / limit;
        break;
    case QG_LOWER:
        g = 1 - v / limit;
        if (dv)
            for (size_t k = 0; k < nv; k++) dg[k] = -dv[k] / limit;
        break;
    case QG_LOG_LOWER:
        g = log(limit) - v;
        if (dv)
            for (size_t k = 0; k < nv; k++) dg[k] = -dv[k];
        break;
    case QG_SQUARE_LOWER: {
        double L2 = limit * limit;
        g = 1 - v / L2;
        if (dv)
            for (size_t k = 0; k < nv; k++) dg[k] = -dv[k] / L2;
        break;
    }
    }
    if (dv && (qd->keys & QK_SI_GRADIENT))
        for (size_t k = 0; k < nv; k++) dg[k] *= dvdx[k];
    return g;
}

/* From the forms of iso_quantity_g: g = v/L - 1 gives L dg/dL = -v/L =
 * -(1 + g); g = 1 - v/L gives v/L = 1 - g; g = ln L - v gives 1;
 * g = 1 - v/L^2 gives 2 v/L^2 = 2 (1 - g). */
double iso_quantity_dg_dlnlimit(const iso_quantity *qd, double g)
{
    switch (qd->gform) {
    case QG_UPPER: return -(1 + g);
    case QG_LOWER: return 1 - g;
    case QG_LOG_LOWER: return 1;
    case QG_SQUARE_LOWER: return 2 * (1 - g);
    }
    return NAN;
}

void iso_quantity_name(const iso_quantity *qd, const design_item *it, int index, const char *element, const iso_name_units *nu,
                       char *buf, size_t size)
{
    if (qd->name_fn) {
        qd->name_fn(it, index, element, nu, buf, size);
        return;
    }
    char where[96] = "";
    if (element) iso_fmt(where, sizeof where, " %s", element);
    else if (qd->count == QC_NOTCHES) iso_fmt(where, sizeof where, " notch %d", index + 1);
    const char *op = iso_quantity_lower(qd) ? ">=" : "<=", *u = "";
    double L = it->limit;
    if (qd->unit == QU_LENGTH) L = name_len(L, nu, &u);
    else if (qd->unit == QU_FORCE) {
        L /= nu->force_f;
        u = nu->force;
    }
    iso_fmt(buf, size, "%s%s %s %g%s%s", qd->label, where, op, L, u[0] ? " " : "", u);
}

void iso_quantity_report(const iso_quantity *qd, double limit, double g, int imperial, double *value,
                         double *limit_out, int *is_lower)
{
    double v = 0, L = limit;
    switch (qd->gform) {
    case QG_UPPER: v = limit * (1 + g); break;
    case QG_LOWER: v = limit * (1 - g); break;
    case QG_LOG_LOWER: v = limit * exp(-g); break;
    case QG_SQUARE_LOWER: v = limit * sqrt(fmax(1 - g, 0)); break;
    }
    /* Report units: the spec's (in or mm for lengths, lbf or N, Hz). */
    double s = 1;
    if (qd->unit == QU_LENGTH) s = imperial ? ISO_IN : 0.001;
    else if (qd->unit == QU_FORCE) s = imperial ? ISO_LBF : 1;
    else if (qd->unit == QU_OMEGA) s = ISO_HZ;
    if (s != 1) {
        v /= s;
        L /= s;
    }
    if (value) *value = v;
    if (limit_out) *limit_out = L;
    if (is_lower) *is_lower = iso_quantity_lower(qd);
}
