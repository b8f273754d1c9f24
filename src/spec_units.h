/* Private: what the user wrote, kept beside a loaded spec (spec_units.c).
 * The reader notes every quantity it reads (spec_read.c's spec_quantity_f
 * hook): where its scalar is, the unit written and the SI value. From these
 *   - the text reports take each kind's display unit as the user first wrote
 *     it (report.c, iso_display_units), a design variable's unit as written
 *     at the key it varies;
 *   - the tuned-spec writer (spec_write.c) replaces each design variable's
 *     value in the user's own text, in the unit written there.
 * Out of memory while noting only loses the notes (the reports fall back to
 * the unit system's units, the writer to its full form); the load goes on.
 * Plain malloc, not iso_malloc: the notes are not the load's result, so the
 * allocation-failure test hook does not count them. */
#ifndef ISO_SPEC_UNITS_H
#define ISO_SPEC_UNITS_H

#include "spec_internal.h"

/* Kinds of quantity with a display unit. A length read under constraints:,
 * objective:, transient: or study: is a deflection (a travel, a stroke). */
typedef enum {
    SU_LEN = 0, SU_DEFL, SU_FORCE, SU_MASS, SU_STIFF, SU_DAMP, SU_INERTIA, SU_MOMENT, SU_ACC,
    SU_NKIND
} su_kind;

#define SU_UNIT_MAX 24

/* One quantity read. item: isolators[item] (a bench rig's unit: 0), -1
 * elsewhere. key: the path's
 * last key ("K", "at", "rho"); comp: the path's last index after it (a
 * point's coordinate), -1 if none. el_base: elements read before it (so an
 * isolator's own keys have its first element, a point's coordinates the
 * first element at that point). factor: SI value of one written number
 * (the unit written, or the system's bare factor); unit: 1 + index into the
 * table's unit names, 0 for a bare number. */
typedef struct {
    size_t el_base;
    int item, comp;
    int line, col;
    double si, factor;
    char key[12];
    unsigned char unit;
} su_note;

typedef struct spec_units {
    char *text; /* the source, NUL-terminated */
    size_t len;
    su_note *notes;
    size_t n, cap;
    int lost;              /* a note was lost (out of memory) */
    int name_line, name_col; /* the top-level name: scalar (0: none) */
    char units[64][SU_UNIT_MAX];
    size_t n_units;
    int first[SU_NKIND];    /* 1 + unit index first written per kind, 0: none */
    double first_f[SU_NKIND];
    size_t *item_base;      /* first element of isolators[i] */
    size_t *item_note;      /* its first note */
    size_t n_items, cap_items;
} spec_units;

/* spec_read.c hooks (one line each). */
void spec_units_begin(iso_spec *s, const char *text, size_t len);
void spec_units_note(spec_ctx *c, const ynode *n, iso_dimension d, double bare, double si);
void spec_units_name(spec_ctx *c, const ynode *n);
void spec_units_free(iso_spec *s);

/* The notes of a loaded spec (NULL if none were kept). */
const spec_units *spec_units_of(const iso_spec *s);
/* The unit first written for kind k: 1 and *unit, *factor (SI of one); 0 if
 * the user wrote none (bare numbers only). */
int spec_units_first(const iso_spec *s, su_kind k, const char **unit, double *factor);
/* The item of element e: the isolators[] item it came from, -1 if unknown. */
long spec_units_item(const spec_units *u, size_t e);
/* The note of key (comp: coordinate, -1 none) that element e's value was read
 * from: its index, or -1. */
long spec_units_find(const spec_units *u, size_t e, const char *key, int comp);
/* The key element el (index e) reads for key: a davi2d's longitudinal
 * spring reads Kx, Cx and eta_x for K, C and eta. */
const char *spec_units_key(const spec_units *u, const iso_element *el, size_t e, const char *key);
/* The unit written for design variable k of spec s (its first element's key):
 * 1 and *unit, *factor; 0 if not known or bare. */
int spec_units_var(const iso_spec *s, size_t k, const char **unit, double *factor);

/* Error messages in the user's units (docs/units.md, "Error messages").
 * spec_fmt_qty: si (an SI value of kind k) as "%.6g unit" in buf, in the
 * unit first written for k so far in this spec, else in the spec's unit
 * system's (imperial: ft, in, lbf, slug, lbf/ft, lbf s/ft, slug ft^2,
 * lbf ft, ft/s^2; SI: m, mm, N, kg, N/m, N s/m, kg m^2, N m, m/s^2).
 * Returns buf. */
const char *spec_fmt_qty(const spec_ctx *c, su_kind k, double si, char *buf, size_t bs);
/* That unit's name, and *factor, the SI value of one (k < SU_NKIND). */
const char *spec_qty_unit(const spec_ctx *c, su_kind k, double *factor);
/* A model builder's SI message (element.c, model.c) in the user's units:
 * each "<number> kg", "N", "N/m", "N s/m" or "kg m^2", and each run
 * "xx=<n> yy=<n> ... kg m^2", rewritten in spec_fmt_qty's unit (to 5
 * significant digits: the builder printed 6); the rest
 * copied. A value whose unit would not change is copied as it is (an SI
 * spec's message stays the builder's). */
void spec_si_text(const spec_ctx *c, const char *in, char *out, size_t os);
/* The unit a bare number of dimension d means in this spec's unit system
 * ("slug", "lbf/ft", "kg"), NULL for a dimension without a display unit. */
const char *spec_bare_unit(const spec_ctx *c, iso_dimension d);

#endif
