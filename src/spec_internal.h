/* Private to the spec reader (spec_read.c) and its section files
 * (spec_model.c, spec_bench.c, spec_published.c, spec.c's design section):
 * the spec handle, the parser context, and the helpers that read keys,
 * scalars, quantities with units, points and frequencies. Every helper that
 * finds an error leaves through spec_fail_at (longjmp to the load call), so a
 * getter returns only good values. */
#ifndef ISO_SPEC_INTERNAL_H
#define ISO_SPEC_INTERNAL_H

#include "design.h"
#include "internal.h"
#include "yamltree.h"

#include <setjmp.h>

struct iso_spec {
    char msg[ISO_MSG_MAX];
    iso_spec_location loc;
    char name[256];
    iso_unit_system units;
    iso_model_def def;
    iso_element *el;
    size_t n_el, cap_el;
    iso_case cas;
    int loaded;
    int is_bench;
    iso_bench_def bench;
    iso_published *pub;
    size_t n_pub;
    design_desc design;
    int aircraft_form, pa_diagonal;
    iso_body aircraft;
    int isolators_line, isolators_col; /* where the isolators list is */
    int has_pareto;              /* study.pareto (spec_study.c) */
    iso_pareto_settings pareto;
    iso_spec_transient transient; /* spec_transient.c */
    struct spec_units *units_tab; /* what the user wrote (spec_units.c) */
    iso_spec_resonance resonance; /* spec_resonance.c: rotor.blade's lag inputs, landing_gear */
    iso_gear *gear;
};

typedef struct {
    iso_spec *sp;
    const char *file;
    const iso_spec_settings *set;
    jmp_buf jb;
    iso_status st;
    char path[128];
    const ydoc *doc;   /* the tree (its alias and merge records) ... */
    const ynode *root; /* ... and its root: where an error's path went through an alias */
    double len_f, mass_f; /* SI value of one bare length / mass unit */
    double gravity;
    double cg_upper[3], cg_lower[3], cg_aircraft[3];
    int pa_diagonal; /* aircraft.parallel_axis: diagonal */
    size_t n_dual;   /* dual bars so far (ISO_MAX_DUAL_BARS) */
    long pt_index;   /* the at: list index of the element being added, -1: one point */
    /* Per-element scratch of the design section (its checks are O(n), so a
     * 99,004-element spec loads in time): freed with the context, also when
     * a check leaves through spec_fail_at. */
    unsigned char *el_mark;
    long *el_sharer;
    /* The isolators' name check (unique element names, O(n)): each item's
     * first element, and an open-addressing table of element indices. */
    size_t *item_first;
    long *name_tab;
} spec_ctx;

/* The magnitudes a quantity may have in SI (0 aside): docs/spec.md, "Limits". */
#define SPEC_MAG_MIN 1e-60
#define SPEC_MAG_MAX 1e60

/* Dimensions (mass, length, time exponents). */
static const iso_dimension SPEC_D_NONE = {0, 0, 0}, SPEC_D_MASS = {1, 0, 0},
                           SPEC_D_LEN = {0, 1, 0}, SPEC_D_FORCE = {1, 1, -2},
                           SPEC_D_STIFF = {1, 0, -2}, SPEC_D_DAMP = {1, 0, -1},
                           SPEC_D_INERTIA = {1, 2, 0}, SPEC_D_FREQ = {0, 0, -1},
                           SPEC_D_ACC = {0, 1, -2}, SPEC_D_MOMENT = {1, 2, -2};

/* Fail at node n (NULL: no location) with status st: the message is
 * "file:line:col: key.path: what". ISO_ERR_NOMEM always reads "out of memory"
 * (the location stays in spec_location). Does not return. */
void spec_fail_at(spec_ctx *c, const ynode *n, iso_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5), noreturn))
#endif
    ;

#define SPEC_FAIL(c, n, ...) spec_fail_at((c), (n), ISO_ERR_SPEC, __VA_ARGS__)
/* A settings validator's message (msg) about map n: the failure is placed at
 * the key the message names first ("setting KEY = ...", "KEY[...", "KEY: ...",
 * "KEY must ..."), when n has that key, else at n. */
void spec_fail_setting(spec_ctx *c, ynode *n, const char *msg)
#if defined(__GNUC__)
    __attribute__((noreturn))
#endif
    ;
/* Fail naming key (appended to the current path) at node n. */
#define SPEC_FAILK(c, n, key, ...) (spec_path_push((c), (key)), SPEC_FAIL((c), (n), __VA_ARGS__))
/* Out of memory at node n. */
#define SPEC_NOMEM(c, n) spec_fail_at((c), (n), ISO_ERR_NOMEM, "out of memory")
/* spec_design.c: per-element marks, all 0 (callers clear what they set). */
unsigned char *spec_el_marks(spec_ctx *c, const ynode *at);

/* Key path: push returns the old length, pop restores it. */
size_t spec_path_push(spec_ctx *c, const char *key);
size_t spec_path_index(spec_ctx *c, size_t i);
void spec_path_pop(spec_ctx *c, size_t old);

/* Optional value with a key: path handling around a getter. */
#define SPEC_WITH_KEY(c, key, stmt)                                                               \
    do {                                                                                          \
        size_t old_ = spec_path_push((c), (key));                                                 \
        stmt;                                                                                     \
        spec_path_pop((c), old_);                                                                 \
    } while (0)

/* "a scalar", "a list" or "a mapping". */
const char *spec_type_name(const ynode *n);
/* n must be a mapping with plain, distinct keys. */
void spec_need_map(spec_ctx *c, const ynode *n, const char *what);

/* A section's allowed keys, kept beside the code that reads them: the table
 * answers both "unknown key" (spec_finish) and "missing required key"
 * (spec_get). expect says what the value is, for messages. */
typedef struct {
    const char *key;
    int required;
    const char *expect;
} spec_key;

typedef struct {
    const spec_key *keys;
    size_t n;
} spec_keys;

#define SPEC_KEYS(arr) ((spec_keys){(arr), sizeof(arr) / sizeof((arr)[0])})

/* Value of key in map, NULL if absent and optional; a required key that is
 * absent fails with "missing required key "K" (expect)". The key must be in
 * the table (else an internal ISO_ERR_INVALID). */
ynode *spec_get(spec_ctx *c, ynode *map, spec_keys t, const char *key);
/* Any key of map not read is unknown: fails naming the table's keys. */
void spec_finish(spec_ctx *c, ynode *map, spec_keys t);
/* The same with the allowed keys as one ", "-separated string (the design
 * section's form). */
void spec_finish_map_list(spec_ctx *c, ynode *map, const char *allowed);

/* Before failing "missing required key K" (issue 11): if map holds a key
 * not in its table (t, or the ", "-separated allowed list) that is a typo
 * of K (edit distance <= 2, spec_read.c), fail at that key instead:
 * 'unknown key "blads": did you mean "blades"?'. Returns if none. */
void spec_missing_typo(spec_ctx *c, ynode *map, spec_keys t, const char *key);
void spec_missing_typo_list(spec_ctx *c, ynode *map, const char *allowed, const char *key);

/* Required key without a table: fails "missing required key "key"". */
ynode *spec_req(spec_ctx *c, ynode *map, const char *key);
const char *spec_scalar(spec_ctx *c, const ynode *n, const char *what);

/* A value's text for a message: s itself, or, longer than SPEC_ECHO_MAX
 * characters, its head and tail with its length in buf, so that what was
 * expected, which follows, is never cut off. */
#define SPEC_ECHO_MAX 40
const char *spec_echo(const char *s, char *buf, size_t bs);

/* Bare-number factor of the spec's unit system for dimension d. */
double spec_bare(const spec_ctx *c, iso_dimension d);
/* A number with an optional unit of dimension d, SI; bare numbers times
 * bare_factor (spec_quantity: the unit system's factor). */
double spec_quantity_f(spec_ctx *c, const ynode *n, iso_dimension d, double bare_factor);
double spec_quantity(spec_ctx *c, const ynode *n, iso_dimension d);
/* A refused value as written, with the unit a bare number means in this
 * spec ("0" -> "0 slug ft^2"), in buf (or n's own text). */
const char *spec_echo_qty(const spec_ctx *c, const ynode *n, iso_dimension d, char *buf, size_t bs);
double spec_positive(spec_ctx *c, const ynode *n, iso_dimension d);
double spec_nonneg(spec_ctx *c, const ynode *n, iso_dimension d);
/* true/false (YAML 1.1: also yes/no, on/off, y/n, plain). */
int spec_bool(spec_ctx *c, const ynode *n);
long spec_integer(spec_ctx *c, const ynode *n, long lo, long hi);
/* [x, y, z] of dimension d. */
void spec_vec3(spec_ctx *c, const ynode *n, iso_dimension d, double out[3]);

typedef enum { SPEC_FR_DATUM, SPEC_FR_AIRCRAFT, SPEC_FR_UPPER, SPEC_FR_LOWER } spec_frame;

spec_frame spec_parse_frame(spec_ctx *c, const ynode *n);
void spec_frame_origin(const spec_ctx *c, spec_frame f, double o[3]);
/* A point: [x, y, z] in frame fr, or {relative_to: F, at: [x, y, z]}; datum
 * frame out. */
void spec_point(spec_ctx *c, ynode *n, spec_frame fr, double out[3]);
/* "N/rev", "2N/rev", "4/rev", "28 Hz"; bare numbers times bare_f. rad/s;
 * label (optional) gets the text. */
double spec_rev_frequency(spec_ctx *c, const ynode *n, double bare_f, char *label, size_t lsz);

/* Section readers. */
/* spec_resonance.c: rotor.blade's lag_stiffness and lag_damper (blade, in
 * rotor.blade), the blade itself (m, a, b, I, SI), landing_gear (after the
 * aircraft), the checks that need both (after the whole spec), the reset. */
void spec_resonance_blade(spec_ctx *c, ynode *bl, const spec_keys *T, double m, double a, double b,
                          double I);
void spec_parse_landing_gear(spec_ctx *c, ynode *v);
void spec_resonance_check(spec_ctx *c, ynode *root);
void spec_resonance_reset(iso_spec *s);
/* spec_study.c: the study: section (after design:) */
void spec_parse_study(spec_ctx *c, ynode *n);
/* spec_model.c */
double spec_mass_or_weight(spec_ctx *c, ynode *n);
void spec_rotor(spec_ctx *c, ynode *rot);
void spec_harmonics(spec_ctx *c, ynode *v);
void spec_isolator_item(spec_ctx *c, ynode *item, size_t index, int bench);
/* Bodies, hub, response point, excitation and isolators of an aircraft spec;
 * T is the top level's key table. */
void spec_parse_aircraft(spec_ctx *c, ynode *root, spec_keys T);
/* spec_bench.c */
void spec_parse_bench(spec_ctx *c, ynode *b);
/* spec_published.c */
void spec_parse_published(spec_ctx *c, ynode *list);
/* spec_transient.c */
void spec_parse_transient(spec_ctx *c, ynode *t);
/* spec.c (the design section) */
void spec_parse_design(spec_ctx *c, ynode *root, ynode *dn);
void spec_design_free(design_desc *d);

#endif
