/* Private: the design-quantity table. One descriptor per quantity that a
 * spec's objective: or constraints: can name. The spec's design reader
 * (names, forms, senses, the keys an item takes, the limit's dimension),
 * the objective (counts, harmonics, value and gradient, the constraint
 * form), the constraint names and the constraint report all read it.
 *
 * Adding a quantity: one entry in quantity.c's table plus its value
 * function (the physics, reading the evaluation state in objective.c; its
 * prototype below). Items point at their descriptor (design_item.qd). */
#ifndef ISO_QUANTITY_H
#define ISO_QUANTITY_H

#include "design.h"

typedef struct iso_objective iso_objective;

/* What a quantity's value (and a limit on it) measures, SI. */
typedef enum {
    QU_NONE = 0, /* plain number */
    QU_LENGTH,   /* m (shown in in or mm) */
    QU_FORCE,    /* N (shown in lb or N) */
    QU_OMEGA     /* rad/s (shown in Hz); limits given as a ratio x `of` */
} qty_unit;

/* The scaled constraint g <= 0 from the value v and the limit L (SI). */
typedef enum {
    QG_UPPER = 0,   /* g = v / L - 1 */
    QG_LOWER,       /* g = 1 - v / L */
    QG_LOG_LOWER,   /* v = ln E: g = ln L - v (a plain L) */
    QG_SQUARE_LOWER /* v = lambda = w^2, L in rad/s: g = 1 - v / L^2 */
} qty_gform;

/* Scalars per item. */
typedef enum {
    QC_ONE = 0,  /* one */
    QC_MODES,    /* one per elastic mode (n - 6) */
    QC_BARS,     /* one per counted bar */
    QC_NOTCHES,  /* one per notch of the bench unit, or the item's notch */
    QC_ELEMENTS  /* one per element of the model (its isolators' springs and bars) */
} qty_count;

enum { QF_AIRCRAFT = 1, QF_BENCH = 2 };

/* Keys and needs of a spec item of the quantity. */
enum {
    QK_AT_DIRECTION = 1 << 0, /* objective: at (a harmonic) and direction; constraint: at x directions */
    QK_OF = 1 << 1,           /* constraint: of: a harmonic (omega and label) */
    QK_OF_RATIO = 1 << 2,     /* constraint: the limit is min x of (rad/s) */
    QK_BELOW_HALF = 1 << 3,   /* constraint: the limit must be below 0.5 */
    QK_LOAD_FACTOR = 1 << 4,  /* constraint: load_factor */
    QK_NOTCH = 1 << 5,        /* notch: 1 or 2 */
    QK_PIVOT = 1 << 6,        /* needs design.pivot_spacing */
    QK_BARS = 1 << 7,         /* needs a bar in the model */
    QK_BAND = 1 << 8,         /* objective: speed_band and points: a set of rotor-speed conditions, soft-min */
    QK_TARGET_BAR = 1 << 9,   /* objective: target (harmonic) and element (a bar) */
    QK_SCALED = 1 << 10,      /* objective: the term is divided by its size at the start */
    QK_SI_GRADIENT = 1 << 11, /* value's dv is over the SI variable values; the form's dg is then
                                 multiplied by dv/dx (keeps the rounding of d(g)/dv_SI x dv/dx) */
    QK_GUST = 1 << 12,        /* constraint: load_factor (static part), gust and duration (travel) */
    QK_LAG = 1 << 13,         /* constraint: lag_per_rev and range_top (instability_margin) */
    QK_MODES = 1 << 14        /* needs the modes of the model (and of each variant) */
};

/* What a quantity's value depends on among a condition's parts (an item
 * taken over conditions keeps one scalar per distinct dependence). */
enum { QD_SPEED = 1, QD_VARIANT = 2 };

/* One scalar function of a problem: an objective term (index -1: every
 * scalar of its item, summed) or a constraint scalar (its index within the
 * item: mode, counted bar or notch), with h the first of its item's
 * (condition, harmonic) pairs (quantities with harmonics). */
typedef struct {
    const design_item *it;
    const struct iso_quantity *qd;
    int index;
    size_t h;
    size_t cond;  /* its condition (the objective's list); with weighted = 1 every
                     condition of the item instead (c0 .. c0 + nc - 1) */
    int weighted;
} qty_slot;

/* Value v (SI, or ln E, lambda) of scalar `index` of slot s, and when dv is
 * non-NULL its gradient over the scaled variables (nv; over the SI values
 * for QK_SI_GRADIENT quantities). No allocation. */
typedef void (*qty_value_fn)(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);

/* Constraint name text of scalar `index` of item it, for quantities whose
 * name is not the generic "label [element | notch k] op limit unit". */
/* The units a constraint's name gives its limit in: the spec's display
 * units (report.h, iso_display_units: as the spec wrote them). */
typedef struct {
    const char *len;  /* deflections and strokes */
    double len_f;     /* SI value of one len */
    const char *force;
    double force_f;
} iso_name_units;
typedef void (*qty_name_fn)(const design_item *it, int index, const char *element, const iso_name_units *nu, char *buf,
                            size_t size);

typedef struct iso_quantity {
    const char *name;        /* spec key: objective term and constraint quantity */
    const char *label;       /* constraint name text */
    const char *json_key;    /* solve --json key of the figure, NULL if solve has none */
    qty_unit unit;
    int obj_sense;           /* objective: +1 minimise, -1 maximise, 0 not an objective */
    unsigned obj_forms;      /* QF_*: where it can be an objective */
    unsigned con_forms;      /* QF_*: where it can be constrained (0: never) */
    qty_gform gform;         /* constraint form (its sense: upper or lower limit) */
    qty_count count;
    int harmonics;           /* factorisations: 0 none, 1 the item's omega under each of its conditions */
    unsigned keys;           /* QK_* */
    qty_value_fn value;
    qty_name_fn name_fn;     /* NULL: the generic name */
    unsigned cond_dep;       /* QD_*: what of a condition the value depends on (0: nothing) */
} iso_quantity;

/* The table, in the order the spec reader lists the names. */
size_t iso_quantity_count(void);
const iso_quantity *iso_quantity_at(size_t i);
/* By spec key; NULL if none. */
const iso_quantity *iso_quantity_find(const char *name);
/* The names of the quantities usable as an objective (con = 0) or a
 * constraint (con = 1), "a, b, c or d", for messages. */
void iso_quantity_names(int con, char *buf, size_t size);

/* A lower limit? */
static inline int iso_quantity_lower(const iso_quantity *qd) { return qd->gform != QG_UPPER; }

/* L dg/dL of a constraint scalar of this form at the value g of its g (g is
 * homogeneous of degree 0 in (v, L), so this needs g alone): -(1 + g) for an
 * upper limit, 1 - g for a lower one, 1 for ln L - v, 2 (1 - g) for
 * 1 - v / L^2. */
double iso_quantity_dg_dlnlimit(const iso_quantity *qd, double g);

/* g and its gradient from v and dv (in place: dg may be dv); dvdx (nv)
 * multiplies dg for QK_SI_GRADIENT quantities. */
double iso_quantity_g(const iso_quantity *qd, double limit, double v, const double *dv, double *dg, size_t nv,
                      const double *dvdx);

/* The constraint name of scalar index of item it (element: the bar's name
 * for per-bar quantities, else NULL). */
void iso_quantity_name(const iso_quantity *qd, const design_item *it, int index, const char *element, const iso_name_units *nu,
                       char *buf, size_t size);

/* Constraint report: value and limit in report units from g (the spec's:
 * in or mm, lbf or N, Hz; plain otherwise) and whether the limit is lower. */
void iso_quantity_report(const iso_quantity *qd, double limit, double g, int imperial, double *value,
                         double *limit_out, int *is_lower);

/* Value functions (objective.c: they read the evaluation state). */
void iso_qv_weight(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_deflection(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_effectivity(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_min_effectivity(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_frequency(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_separation(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_notch_error(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_bar_length(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_stroke(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_bucket(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_travel(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_instability(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);
void iso_qv_tr_notch(iso_objective *o, const qty_slot *s, int index, double *v, double *dv);

#endif
