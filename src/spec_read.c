/* iso_spec: YAML spec (docs/spec.md) -> validated model definition and case,
 * SI inside. The reader core: the handle and its accessors, the parser
 * context and its one error exit, key paths, key tables, scalars, quantities
 * with units, frames and points, frequencies, the top level and the load
 * calls. The sections live in spec_model.c, spec_bench.c, spec_published.c
 * and spec.c (design). Every error names file:line:col, the key path and what
 * was expected. */
#include "spec_internal.h"
#include "spec_units.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

void iso_spec_settings_default(iso_spec_settings *s)
{
    s->max_nodes = 1000000;
    s->max_elements = 100000;
}

iso_spec *iso_spec_create(void) { return iso_calloc(1, sizeof(iso_spec)); }

static void spec_reset(iso_spec *s)
{
    spec_units_free(s);
    spec_design_free(&s->design);
    s->aircraft_form = s->pa_diagonal = 0;
    s->has_pareto = 0;
    free(s->pub);
    s->pub = NULL;
    s->n_pub = 0;
    s->is_bench = 0;
    memset(&s->bench, 0, sizeof s->bench);
    free(s->el);
    s->el = NULL;
    s->n_el = s->cap_el = 0;
    s->loaded = 0;
    memset(&s->def, 0, sizeof s->def);
    memset(&s->cas, 0, sizeof s->cas);
    memset(&s->transient, 0, sizeof s->transient);
    spec_resonance_reset(s);
    memset(&s->loc, 0, sizeof s->loc);
    s->msg[0] = 0;
    s->name[0] = 0;
}

void iso_spec_destroy(iso_spec *s)
{
    if (!s) return;
    spec_reset(s);
    free(s);
}

const char *iso_spec_message(const iso_spec *s) { return s ? s->msg : ""; }
const iso_spec_location *iso_spec_location_of_error(const iso_spec *s) { return s ? &s->loc : NULL; }
const iso_model_def *iso_spec_model_def(const iso_spec *s)
{
    return s && s->loaded && !s->is_bench ? &s->def : NULL;
}
const iso_bench_def *iso_spec_bench(const iso_spec *s)
{
    return s && s->loaded && s->is_bench ? &s->bench : NULL;
}
size_t iso_spec_n_published(const iso_spec *s) { return s && s->loaded ? s->n_pub : 0; }

const design_desc *iso_spec_design(const iso_spec *s)
{
    return s && s->loaded && s->design.present ? &s->design : NULL;
}
int iso_spec_has_design(const iso_spec *s) { return iso_spec_design(s) != NULL; }
int iso_spec_isolators_line(const iso_spec *s, int *col)
{
    int ok = s && s->loaded && !s->is_bench;
    if (col) *col = ok ? s->isolators_col : 0;
    return ok ? s->isolators_line : 0;
}

void iso_spec_optimizer_settings(const iso_spec *s, iso_opt_settings *out)
{
    if (!out) return;
    if (s && s->loaded && s->design.present) *out = s->design.opt;
    else iso_opt_settings_default(out);
}

int iso_spec_aircraft_form(const iso_spec *s, iso_body *aircraft, int *pa_diagonal)
{
    if (!s || !s->loaded || !s->aircraft_form) return 0;
    if (aircraft) *aircraft = s->aircraft;
    if (pa_diagonal) *pa_diagonal = s->pa_diagonal;
    return 1;
}
const iso_published *iso_spec_published(const iso_spec *s, size_t i)
{
    return s && s->loaded && i < s->n_pub ? &s->pub[i] : NULL;
}
const iso_case *iso_spec_case(const iso_spec *s) { return s && s->loaded ? &s->cas : NULL; }
const char *iso_spec_name(const iso_spec *s) { return s ? s->name : ""; }
iso_unit_system iso_spec_units(const iso_spec *s) { return s ? s->units : ISO_UNITS_SI; }

/* ------------------------------------------------------------------------ */
/* Parser context and its one error exit                                    */

/* The key path's way from the root to n: the via record (alias or merge
 * key) of the last step when it leads to n itself (*last), else of the
 * first step that went through one (*first); NULL when the path was written
 * out (or does not parse: a key with '.' or '[' in it, a cut path). */
static void path_vias(const spec_ctx *c, const ynode *n, const yvia **first, const yvia **last)
{
    *first = *last = NULL;
    const ynode *cur = c->root;
    const char *p = c->path;
    const yvia *lv = NULL;
    while (cur && *p) {
        size_t slot;
        const ynode *next = NULL;
        if (*p == '[') {
            char *e;
            unsigned long i = strtoul(p + 1, &e, 10);
            if (*e != ']' || cur->type != YN_SEQ || i >= cur->n) return;
            slot = i;
            next = cur->items[i];
            p = e + 1;
        } else {
            if (*p == '.') p++;
            size_t kl = strcspn(p, ".[");
            if (cur->type != YN_MAP || kl == 0) return;
            for (size_t i = 0; i < cur->n && !next; i++) {
                const ynode *k = cur->items[2 * i];
                if (k->type == YN_SCALAR && k->len == kl && !strncmp(k->str, p, kl)) {
                    slot = 2 * i + 1;
                    next = cur->items[slot];
                }
            }
            if (!next) return;
            p += kl;
        }
        lv = ydoc_via(c->doc, cur, slot);
        if (lv && !*first) *first = lv;
        cur = next;
    }
    if (cur == n && lv) *last = lv;
}

void spec_fail_at(spec_ctx *c, const ynode *n, iso_status st, const char *fmt, ...)
{
    char what[ISO_MSG_MAX / 2];
    va_list ap;
    va_start(ap, fmt);
    iso_vfmt(what, sizeof what, fmt, ap);
    va_end(ap);
    iso_spec_location *L = &c->sp->loc;
    iso_fmt(L->file, sizeof L->file, "%s", c->file);
    L->line = n ? n->line : 0;
    L->column = n ? n->col : 0;
    /* A value read through an alias or a merge key is written elsewhere: an
     * error at the value an alias stands for points at the alias (where the
     * key of the message is) and names the anchor; an error inside an
     * aliased or merged mapping stays at the value and names the alias. */
    const yvia *first, *last;
    if (n && st != ISO_ERR_NOMEM && c->doc) {
        path_vias(c, n, &first, &last);
        size_t wl = strlen(what);
        if (last && !last->merge && last->name[0]) {
            iso_fmt(what + wl, sizeof what - wl, " (the value of the alias *%s, whose anchor &%s is at %d:%d)",
                    last->name, last->name, n->line, n->col);
            L->line = last->line;
            L->column = last->col;
        } else if (last || first) {
            const yvia *v = last ? last : first;
            if (v->merge && v->name[0])
                iso_fmt(what + wl, sizeof what - wl, " (read through the merge key <<: *%s at %d:%d)", v->name,
                        v->line, v->col);
            else if (v->merge)
                iso_fmt(what + wl, sizeof what - wl, " (read through the merge key << at %d:%d)", v->line, v->col);
            else
                iso_fmt(what + wl, sizeof what - wl, " (read through the alias *%s at %d:%d)", v->name, v->line,
                        v->col);
        }
    }
    iso_fmt(L->key, sizeof L->key, "%s", c->path);
    if (st == ISO_ERR_NOMEM)
        iso_fmt(c->sp->msg, sizeof c->sp->msg, "out of memory");
    else if (c->path[0])
        iso_fmt(c->sp->msg, sizeof c->sp->msg, "%s:%d:%d: %s: %s", c->file, L->line, L->column,
                c->path, what);
    else
        iso_fmt(c->sp->msg, sizeof c->sp->msg, "%s:%d:%d: %s", c->file, L->line, L->column, what);
    c->st = st;
    longjmp(c->jb, 1);
}

size_t spec_path_push(spec_ctx *c, const char *key)
{
    size_t old = strlen(c->path);
    if (old == 0)
        iso_fmt(c->path, sizeof c->path, "%s", key);
    else
        iso_fmt(c->path + old, sizeof c->path - old, ".%s", key);
    return old;
}

size_t spec_path_index(spec_ctx *c, size_t i)
{
    size_t old = strlen(c->path);
    iso_fmt(c->path + old, sizeof c->path - old, "[%zu]", i);
    return old;
}

void spec_path_pop(spec_ctx *c, size_t old) { c->path[old] = 0; }

const char *spec_type_name(const ynode *n)
{
    return n->type == YN_SCALAR ? "a scalar" : n->type == YN_SEQ ? "a list" : "a mapping";
}

void spec_need_map(spec_ctx *c, const ynode *n, const char *what)
{
    if (n->type != YN_MAP) SPEC_FAIL(c, n, "expected %s, got %s", what, spec_type_name(n));
    for (size_t i = 0; i < n->n; i++) {
        const ynode *k = n->items[2 * i];
        if (k->type != YN_SCALAR) SPEC_FAIL(c, k, "mapping keys must be plain names");
        for (size_t j = 0; j < i; j++)
            if (strcmp(n->items[2 * j]->str, k->str) == 0)
                SPEC_FAILK(c, k, k->str, "duplicate key \"%s\" (first at line %d)", k->str,
                           n->items[2 * j]->line);
    }
}

/* ------------------------------------------------------------------------ */
/* Key tables                                                               */

/* Typos (issue 11): the optimal-string-alignment distance (insertions,
 * deletions, substitutions and swaps of two neighbours each cost 1) between
 * a and b, letters compared without case, so "blads" -> "blades" is 1,
 * "wieght" -> "weight" 1 and "k" -> "K" 0. Keys longer than SPEC_TYPO_LEN
 * are never close to anything. */
#define SPEC_TYPO_LEN 40
static int typo_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > SPEC_TYPO_LEN || lb > SPEC_TYPO_LEN) return 1000;
    int d[SPEC_TYPO_LEN + 1][SPEC_TYPO_LEN + 1];
    for (size_t i = 0; i <= la; i++) d[i][0] = (int)i;
    for (size_t j = 0; j <= lb; j++) d[0][j] = (int)j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            int cost = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
            int v = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < v) v = d[i][j - 1] + 1;
            if (d[i - 1][j - 1] + cost < v) v = d[i - 1][j - 1] + cost;
            if (i > 1 && j > 1 && tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 2]) &&
                tolower((unsigned char)a[i - 2]) == tolower((unsigned char)b[j - 1]) &&
                d[i - 2][j - 2] + 1 < v)
                v = d[i - 2][j - 2] + 1;
            d[i][j] = v;
        }
    return d[la][lb];
}

/* How close typed is to a known key: its distance if it counts as a typo of
 * it (at most 2, and at most half the longer name, so that one-letter keys
 * such as K, j or r are only matched by case: "x" is not a typo of "K"),
 * else -1. */
static int typo_close(const char *typed, const char *known)
{
    if (!strcmp(typed, known)) return -1;
    int d = typo_distance(typed, known);
    size_t lt = strlen(typed), lk = strlen(known), lm = lt > lk ? lt : lk;
    return d <= 2 && (size_t)(2 * d) <= lm ? d : -1;
}

/* The known keys of a mapping: a table, or a ", "-separated list (the
 * design section's form), or neither (spec_req). */
typedef struct {
    const spec_keys *t;
    const char *list;
} key_set;

static size_t key_set_n(key_set ks)
{
    if (ks.t) return ks.t->n;
    if (!ks.list || !ks.list[0]) return 0;
    size_t n = 1;
    for (const char *p = ks.list; *p; p++) n += *p == ',';
    return n;
}

/* Key i of the set, into buf. */
static const char *key_set_at(key_set ks, size_t i, char *buf, size_t bs)
{
    if (ks.t) return ks.t->keys[i].key;
    const char *p = ks.list;
    for (size_t k = 0; k < i; k++) p = strchr(p, ',') + 1;
    while (*p == ' ') p++;
    size_t L = strcspn(p, ",");
    while (L > 0 && p[L - 1] == ' ') L--;
    if (L >= bs) L = bs - 1;
    memcpy(buf, p, L);
    buf[L] = 0;
    return buf;
}

static int key_set_has(key_set ks, const char *key)
{
    char buf[64];
    for (size_t i = 0; i < key_set_n(ks); i++)
        if (!strcmp(key_set_at(ks, i, buf, sizeof buf), key)) return 1;
    return 0;
}

/* The known key closest to typed (ties: the one of typed's length, then
 * the first in the set's order), into out; 0 if none is close. */
static int closest_key(key_set ks, const char *typed, char *out, size_t os)
{
    int best = -1, best_len = 0;
    char buf[64];
    for (size_t i = 0; i < key_set_n(ks); i++) {
        const char *k = key_set_at(ks, i, buf, sizeof buf);
        int d = typo_close(typed, k);
        if (d < 0) continue;
        int same_len = strlen(k) == strlen(typed);
        if (best < 0 || d < best || (d == best && same_len && !best_len)) {
            best = d;
            best_len = same_len;
            iso_fmt(out, os, "%s", k);
        }
    }
    return best >= 0;
}

static void unknown_key(spec_ctx *c, const ynode *k, key_set ks, const char *allowed)
{
    char near[64];
    spec_path_push(c, k->str);
    if (closest_key(ks, k->str, near, sizeof near))
        SPEC_FAIL(c, k, "unknown key \"%s\": did you mean \"%s\"? (expected one of: %s)", k->str,
                  near, allowed);
    SPEC_FAIL(c, k, "unknown key \"%s\" (expected one of: %s)", k->str, allowed);
}

/* A required key is missing from map: if an unknown key of map (not read,
 * not in the set) is a typo of it, that key is the error. */
static void missing_typo(spec_ctx *c, ynode *map, key_set ks, const char *key, const char *allowed)
{
    if (!map || map->type != YN_MAP) return;
    int best = -1;
    const ynode *bk = NULL;
    for (size_t i = 0; i < map->n; i++) {
        const ynode *k = map->items[2 * i];
        if (map->used[i] || k->type != YN_SCALAR || key_set_has(ks, k->str)) continue;
        int d = typo_close(k->str, key);
        if (d >= 0 && (best < 0 || d < best)) {
            best = d;
            bk = k;
        }
    }
    if (!bk) return;
    spec_path_push(c, bk->str);
    if (allowed)
        SPEC_FAIL(c, bk, "unknown key \"%s\": did you mean \"%s\"? (expected one of: %s)", bk->str,
                  key, allowed);
    SPEC_FAIL(c, bk, "unknown key \"%s\": did you mean \"%s\"?", bk->str, key);
}

/* The table's keys as one ", "-separated string, in its order (as the docs
 * list them). */
static void table_list(spec_keys t, char *allowed, size_t as)
{
    size_t len = 0;
    allowed[0] = 0;
    for (size_t k = 0; k < t.n && len + 1 < as; k++) {
        iso_fmt(allowed + len, as - len, "%s%s", k ? ", " : "", t.keys[k].key);
        len += strlen(allowed + len);
    }
}

void spec_finish_map_list(spec_ctx *c, ynode *map, const char *allowed)
{
    key_set ks = {NULL, allowed};
    for (size_t i = 0; i < map->n; i++)
        if (!map->used[i]) unknown_key(c, map->items[2 * i], ks, allowed);
}

void spec_finish(spec_ctx *c, ynode *map, spec_keys t)
{
    key_set ks = {&t, NULL};
    for (size_t i = 0; i < map->n; i++) {
        if (map->used[i]) continue;
        char allowed[ISO_MSG_MAX / 2 - 64];
        table_list(t, allowed, sizeof allowed);
        unknown_key(c, map->items[2 * i], ks, allowed);
    }
}

void spec_missing_typo(spec_ctx *c, ynode *map, spec_keys t, const char *key)
{
    char allowed[ISO_MSG_MAX / 2 - 64];
    table_list(t, allowed, sizeof allowed);
    key_set ks = {&t, NULL};
    missing_typo(c, map, ks, key, allowed);
}

void spec_missing_typo_list(spec_ctx *c, ynode *map, const char *allowed, const char *key)
{
    key_set ks = {NULL, allowed};
    missing_typo(c, map, ks, key, allowed);
}

ynode *spec_get(spec_ctx *c, ynode *map, spec_keys t, const char *key)
{
    const spec_key *k = NULL;
    for (size_t i = 0; i < t.n && !k; i++)
        if (!strcmp(t.keys[i].key, key)) k = &t.keys[i];
    if (!k)
        spec_fail_at(c, map, ISO_ERR_INVALID, "internal: key \"%s\" is not in its section's table",
                     key);
    ynode *v = ymap_get(map, key);
    if (!v && k->required) {
        spec_missing_typo(c, map, t, key);
        spec_path_push(c, key);
        if (k->expect && k->expect[0])
            SPEC_FAIL(c, map, "missing required key \"%s\" (%s)", key, k->expect);
        SPEC_FAIL(c, map, "missing required key \"%s\"", key);
    }
    return v;
}

ynode *spec_req(spec_ctx *c, ynode *map, const char *key)
{
    ynode *v = ymap_get(map, key);
    if (!v) {
        key_set none = {NULL, NULL};
        missing_typo(c, map, none, key, NULL);
        spec_path_push(c, key);
        SPEC_FAIL(c, map, "missing required key \"%s\"", key);
    }
    return v;
}

/* ------------------------------------------------------------------------ */
/* Scalars and quantities                                                   */

const char *spec_scalar(spec_ctx *c, const ynode *n, const char *what)
{
    if (n->type != YN_SCALAR) SPEC_FAIL(c, n, "expected %s, got %s", what, spec_type_name(n));
    return n->str;
}

int spec_bool(spec_ctx *c, const ynode *n)
{
    /* YAML 1.1's booleans (a plain scalar; quoted, only true and false). */
    static const char *const yes[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON", "y", "Y"};
    static const char *const no[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF", "n", "N"};
    const char *t = spec_scalar(c, n, "true or false");
    for (size_t i = 0; i < sizeof yes / sizeof yes[0]; i++) {
        if ((n->plain || i == 0) && !strcmp(t, yes[i])) return 1;
        if ((n->plain || i == 0) && !strcmp(t, no[i])) return 0;
    }
    char eb[96];
    SPEC_FAIL(c, n, "expected true or false (or yes/no, on/off), got \"%s\"", spec_echo(t, eb, sizeof eb));
}

/* A plain 010 is octal in YAML 1.1 (8) and decimal in YAML 1.2 (10): refused,
 * not read one way when the writer meant the other. */
static void no_octal(spec_ctx *c, const ynode *n)
{
    if (!n->plain) return;
    const char *s = n->str;
    if (*s == '+' || *s == '-') s++;
    if (s[0] != '0' || !isdigit((unsigned char)s[1])) return;
    const char *q = s;
    while (isdigit((unsigned char)*q)) q++;
    if (*q) return; /* 0.5, 01.5, 007e3: decimal either way */
    char eb[96];
    SPEC_FAIL(c, n, "\"%s\" has a leading zero, which YAML 1.1 reads as octal: write it without the zero "
              "(or quote it)", spec_echo(n->str, eb, sizeof eb));
}

double spec_bare(const spec_ctx *c, iso_dimension d)
{
    double time_f = 1.0;
    /* Consistent systems: force = mass * length / time^2 (slug ft/s^2 = lbf). */
    return pow(c->mass_f, d.m) * pow(c->len_f, d.l) * pow(time_f, d.t);
}

const char *spec_echo(const char *s, char *buf, size_t bs)
{
    size_t L = strlen(s);
    if (L <= SPEC_ECHO_MAX) return s;
    iso_fmt(buf, bs, "%.24s...%s (%zu characters)", s, s + L - 8, L);
    return buf;
}

/* The unit parser's message with the value's text shortened (spec_echo): a
 * long number must not push what was expected out of the message. */
static void units_fail(spec_ctx *c, const ynode *n, iso_dimension d, double bare_factor)
{
    const char *s = n->str;
    size_t L = strlen(s), ms = 2 * L + 512;
    char *m = iso_malloc(ms);
    if (!m) SPEC_NOMEM(c, n);
    double v;
    (void)iso_units_parse(s, d, bare_factor, &v, m, ms);
    char out[ISO_MSG_MAX / 2], eb[96];
    const char *e = spec_echo(s, eb, sizeof eb), *at = strstr(m, s);
    if (at)
        iso_fmt(out, sizeof out, "%.*s%s%s", (int)(at - m), m, e, at + L);
    else
        iso_fmt(out, sizeof out, "%s", m);
    free(m);
    SPEC_FAIL(c, n, "%s", out);
}

double spec_quantity_f(spec_ctx *c, const ynode *n, iso_dimension d, double bare_factor)
{
    const char *s = spec_scalar(c, n, "a number");
    char m[512], eb[96];
    double v;
    if (n->len == 0) SPEC_FAIL(c, n, "expected a number, got an empty value");
    no_octal(c, n);
    if (iso_units_parse(s, d, bare_factor, &v, m, sizeof m) != ISO_OK) {
        if (strlen(s) > SPEC_ECHO_MAX) units_fail(c, n, d, bare_factor);
        SPEC_FAIL(c, n, "%s", m);
    }
    s = spec_echo(s, eb, sizeof eb);
    /* Every magnitude in SI is 0 or within [SPEC_MAG_MIN, SPEC_MAG_MAX]: then
     * products and quotients of up to three inputs (omega^2 M, K/omega^2,
     * k x) stay finite and normal, so no derived quantity overflows or
     * underflows into a silently wrong answer. Physical inputs are far inside
     * (spring rates ~1e9 N/m, masses 1e-3..1e6 kg). */
    if (v != 0 && !(fabs(v) >= SPEC_MAG_MIN && fabs(v) <= SPEC_MAG_MAX))
        SPEC_FAIL(c, n, "%s is %g in SI units: out of the range isotune accepts (0, or a magnitude from "
                  "%g to %g)", s, v, SPEC_MAG_MIN, SPEC_MAG_MAX);
    spec_units_note(c, n, d, bare_factor, v);
    return v;
}

double spec_quantity(spec_ctx *c, const ynode *n, iso_dimension d)
{
    return spec_quantity_f(c, n, d, spec_bare(c, d));
}

/* A refused value as written, with the unit a bare number means in this
 * spec ("0" -> "0 slug"), so that the message says what was read. */
const char *spec_echo_qty(const spec_ctx *c, const ynode *n, iso_dimension d, char *buf, size_t bs)
{
    const char *s = spec_echo(n->str, buf, bs), *u = spec_bare_unit(c, d);
    char *end;
    (void)strtod(n->str, &end);
    while (*end == ' ' || *end == '\t') end++;
    if (!u || *end || s == buf) return s;
    iso_fmt(buf, bs, "%s %s", n->str, u);
    return buf;
}

void spec_fail_setting(spec_ctx *c, ynode *n, const char *msg)
{
    /* The validators (iso_opt_settings_validate, iso_pareto_settings_validate)
     * name the setting at the start of their message; the reader holds the
     * node, so the error points at the value the user wrote. */
    const char *k = strncmp(msg, "setting ", 8) ? msg : msg + 8;
    size_t len = strspn(k, "abcdefghijklmnopqrstuvwxyz_0123456789");
    if (n && n->type == YN_MAP && len > 0)
        for (size_t i = 0; i < n->n; i++) {
            const ynode *key = n->items[2 * i];
            if (key->type == YN_SCALAR && key->len == len && !strncmp(key->str, k, len))
                SPEC_FAILK(c, n->items[2 * i + 1], key->str, "%s", msg);
        }
    SPEC_FAIL(c, n, "%s", msg);
}

double spec_positive(spec_ctx *c, const ynode *n, iso_dimension d)
{
    double v = spec_quantity(c, n, d);
    char eb[96];
    if (!(v > 0)) SPEC_FAIL(c, n, "must be positive (got %s)", spec_echo_qty(c, n, d, eb, sizeof eb));
    return v;
}

double spec_nonneg(spec_ctx *c, const ynode *n, iso_dimension d)
{
    double v = spec_quantity(c, n, d);
    char eb[96];
    if (!(v >= 0)) SPEC_FAIL(c, n, "must not be negative (got %s)", spec_echo_qty(c, n, d, eb, sizeof eb));
    return v;
}

long spec_integer(spec_ctx *c, const ynode *n, long lo, long hi)
{
    const char *s = spec_scalar(c, n, "an integer");
    no_octal(c, n);
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    char eb[96];
    if (end == s || *end || errno)
        SPEC_FAIL(c, n, "expected an integer, got \"%s\"", spec_echo(s, eb, sizeof eb));
    if (v < lo || v > hi) SPEC_FAIL(c, n, "must be between %ld and %ld (got %ld)", lo, hi, v);
    return v;
}

void spec_vec3(spec_ctx *c, const ynode *n, iso_dimension d, double out[3])
{
    if (n->type != YN_SEQ || n->n != 3) {
        if (n->type == YN_SEQ)
            SPEC_FAIL(c, n, "expected a list of 3 numbers [x, y, z], got a list of %zu", n->n);
        SPEC_FAIL(c, n, "expected a list of 3 numbers [x, y, z], got %s", spec_type_name(n));
    }
    for (int i = 0; i < 3; i++) {
        size_t old = spec_path_index(c, (size_t)i);
        out[i] = spec_quantity(c, n->items[i], d);
        spec_path_pop(c, old);
    }
}

/* ------------------------------------------------------------------------ */
/* Frames and points                                                        */

spec_frame spec_parse_frame(spec_ctx *c, const ynode *n)
{
    const char *s = spec_scalar(c, n, "a frame name");
    if (!strcmp(s, "datum")) return SPEC_FR_DATUM;
    if (!strcmp(s, "aircraft_cg")) return SPEC_FR_AIRCRAFT;
    if (!strcmp(s, "upper_cg")) return SPEC_FR_UPPER;
    if (!strcmp(s, "lower_cg")) return SPEC_FR_LOWER;
    SPEC_FAIL(c, n, "expected datum, aircraft_cg, upper_cg or lower_cg, got \"%s\"", s);
}

void spec_frame_origin(const spec_ctx *c, spec_frame f, double o[3])
{
    const double *src = f == SPEC_FR_AIRCRAFT ? c->cg_aircraft
                        : f == SPEC_FR_UPPER  ? c->cg_upper
                        : f == SPEC_FR_LOWER  ? c->cg_lower
                                              : NULL;
    for (int i = 0; i < 3; i++) o[i] = src ? src[i] : 0.0;
}

static const spec_key point_keys[] = {
    {"relative_to", 0, "a frame: datum, aircraft_cg, upper_cg or lower_cg"},
    {"at", 1, "a list of 3 lengths [x, y, z]"},
};

void spec_point(spec_ctx *c, ynode *n, spec_frame fr, double out[3])
{
    if (n->type == YN_MAP) {
        spec_keys T = SPEC_KEYS(point_keys);
        spec_need_map(c, n, "a point");
        ynode *rt = spec_get(c, n, T, "relative_to");
        if (rt) SPEC_WITH_KEY(c, "relative_to", fr = spec_parse_frame(c, rt));
        ynode *at = spec_get(c, n, T, "at");
        SPEC_WITH_KEY(c, "at", spec_vec3(c, at, SPEC_D_LEN, out));
        spec_finish(c, n, T);
    } else
        spec_vec3(c, n, SPEC_D_LEN, out);
    double o[3];
    spec_frame_origin(c, fr, o);
    for (int i = 0; i < 3; i++) out[i] += o[i];
}

/* ------------------------------------------------------------------------ */
/* Frequencies: "N/rev", "2N/rev", "4/rev", "28 Hz", bare = bare_f          */

double spec_rev_frequency(spec_ctx *c, const ynode *n, double bare_f, char *label, size_t lsz)
{
    const char *s = spec_scalar(c, n, "a frequency (e.g. N/rev, 4/rev, \"28 Hz\")");
    size_t L = strlen(s);
    char eb[96];
    const char *es = spec_echo(s, eb, sizeof eb);
    double omega = 0;
    if (L >= 4 && strcmp(s + L - 4, "/rev") == 0) {
        char head[64];
        if (L - 4 >= sizeof head) SPEC_FAIL(c, n, "bad harmonic \"%s\"", es);
        memcpy(head, s, L - 4);
        head[L - 4] = 0;
        double mult = 1;
        size_t hl = strlen(head);
        /* "4 /rev", "2 N/rev", "2*N/rev" as "4/rev" and "2N/rev". */
        while (hl > 0 && head[hl - 1] == ' ') head[--hl] = 0;
        int per_n = hl > 0 && head[hl - 1] == 'N';
        if (per_n) head[--hl] = 0;
        if (per_n && hl > 0 && (head[hl - 1] == ' ' || head[hl - 1] == '*')) {
            while (hl > 0 && (head[hl - 1] == ' ' || head[hl - 1] == '*')) head[--hl] = 0;
            if (hl == 0) SPEC_FAIL(c, n, "bad harmonic \"%s\" (expected 1/rev, N/rev, 2N/rev, 8/rev, ...)", es);
        }
        if (hl > 0) {
            char *end;
            /* decimal only, as every other number (strtod takes 0x2 too) */
            if (strpbrk(head, "xXpP") || !strchr("0123456789.", head[0]))
                SPEC_FAIL(c, n, "bad harmonic \"%s\" (expected 1/rev, N/rev, 2N/rev, 8/rev, ...)", es);
            mult = strtod(head, &end);
            if (*end || !(mult > 0) || !isfinite(mult))
                SPEC_FAIL(c, n, "bad harmonic \"%s\" (expected 1/rev, N/rev, 2N/rev, 8/rev, ...)",
                          es);
        }
        if (per_n) mult *= c->sp->cas.blades;
        omega = mult * c->sp->cas.rotor_omega;
    } else {
        /* Neither a harmonic nor a frequency: say that both were possible
         * ("4/rv" is a harmonic misspelt more often than a unit). */
        double w;
        char um[256];
        if (n->len > 0 && L <= SPEC_ECHO_MAX && iso_units_parse(s, SPEC_D_FREQ, bare_f, &w, um, sizeof um) != ISO_OK)
            SPEC_FAIL(c, n, "expected a harmonic (1/rev, N/rev, 2N/rev, 8/rev, ...) or a frequency (\"28 Hz\", "
                      "\"413 rpm\"): %s", um);
        omega = spec_quantity_f(c, n, SPEC_D_FREQ, bare_f);
    }
    if (!(omega > 0)) SPEC_FAIL(c, n, "frequency must be positive (got \"%s\")", es);
    /* A harmonic is a multiple of the rotor speed, not a number through
     * spec_quantity: hold it to the same magnitudes, so that omega^2, K/omega^2
     * and M omega^2 stay finite (a 1e308/rev notch gave a bar mass of 0 kg). */
    if (!(omega >= SPEC_MAG_MIN && omega <= SPEC_MAG_MAX))
        SPEC_FAIL(c, n, "\"%s\" is %s%.6g rad/s: out of the range isotune accepts (%g to %g rad/s)",
                  es, isfinite(omega) ? "" : "above ", isfinite(omega) ? omega : SPEC_MAG_MAX,
                  SPEC_MAG_MIN, SPEC_MAG_MAX);
    if (label) {
        /* A harmonic's label without the spaces and '*' written in it
         * ("2 * N/rev" is 2N/rev, its JSON key too). */
        int rev = L >= 4 && strcmp(s + L - 4, "/rev") == 0;
        size_t o = 0;
        for (const char *p = s; *p && lsz && o + 1 < lsz; p++)
            if (!rev || (*p != ' ' && *p != '*')) label[o++] = *p;
        if (lsz) label[o] = 0;
    }
    return omega;
}

/* ------------------------------------------------------------------------ */
/* The top level                                                            */

/* Keys of a bench spec and of an aircraft spec, in the order the messages
 * list them. */
static const spec_key bench_root_keys[] = {
    {"isotune", 1, "the spec version, 1"},
    {"name", 0, "a name"},
    {"description", 0, "text"},
    {"units", 0, "imperial or si"},
    {"gravity", 0, "an acceleration"},
    {"rotor", 1, "a rotor {blades, speed}"},
    {"harmonics", 0, "a list of harmonics"},
    {"bench", 1, "a bench rig {input, output, unit}"},
    {"published", 0, "a list of published figures"},
    {"design", 0, "a design section"},
    {"objective", 0, "the objective (with design)"},
    {"constraints", 0, "a list of constraints (with design)"},
    {"optimizer", 0, "optimizer settings (with design)"},
    {"study", 0, "trade-study settings {pareto} (with design)"},
};

static const spec_key aircraft_root_keys[] = {
    {"isotune", 1, "the spec version, 1"},
    {"name", 0, "a name"},
    {"description", 0, "text"},
    {"units", 0, "imperial or si"},
    {"gravity", 0, "an acceleration"},
    {"rotor", 1, "a rotor {blades, speed}"},
    {"harmonics", 0, "a list of harmonics"},
    {"aircraft", 0, "the aircraft (with upper; or give lower)"},
    {"upper", 0, "the upper body"},
    {"lower", 0, "the lower body (or give aircraft)"},
    {"hub", 1, "a point [x, y, z]"},
    {"response_point", 0, "a point [x, y, z]"},
    {"excitation", 0, "unit_hub_forces or {force, moment}"},
    {"isolators", 1, "a list of isolators"},
    {"bench", 0, "a bench rig {input, output, unit}"},
    {"published", 0, "a list of published figures"},
    {"transient", 0, "transient inputs {input, duration, load_factor, dofs, allowed_travel}"},
    {"design", 0, "a design section"},
    {"objective", 0, "the objective (with design)"},
    {"constraints", 0, "a list of constraints (with design)"},
    {"optimizer", 0, "optimizer settings (with design)"},
    {"study", 0, "trade-study settings {pareto} (with design)"},
    {"landing_gear", 0, "a list of gear points {at, Kx, Ky, Kz, Cx, Cy, Cz} on the lower body"},
};

/* The model builder's checks with a location (issue 10): the sections
 * refuse every input the builder would, at its key; this is the backstop,
 * so that no model error that a spec can cause reaches a caller without
 * file:line:col. The error is put at the isolators list (the builder names
 * the element or body). */
static void check_model(spec_ctx *c, ynode *root)
{
    iso_model *m = iso_model_create();
    if (!m) SPEC_NOMEM(c, root);
    iso_status st = iso_model_build(m, &c->sp->def);
    if (st == ISO_OK) {
        iso_model_destroy(m);
        return;
    }
    char why[ISO_MSG_MAX / 2];
    spec_si_text(c, iso_model_message(m), why, sizeof why); /* in the user's units */
    iso_model_destroy(m);
    if (st == ISO_ERR_NOMEM) SPEC_NOMEM(c, root);
    ynode *iso = ymap_get(root, "isolators");
    spec_path_push(c, "isolators");
    SPEC_FAIL(c, iso ? iso : root, "the model does not build: %s", why);
}

/* Does n, or a node under it (not through an alias), carry an anchor that is used? */
static int holds_used_anchor(const ynode *n, int depth)
{
    if (n->anchor && n->aliased) return 1;
    if (n->type == YN_SCALAR || depth > 8) return 0;
    size_t m = n->type == YN_MAP ? 2 * n->n : n->n;
    for (size_t i = 0; i < m; i++)
        if (holds_used_anchor(n->items[i], depth + 1)) return 1;
    return 0;
}

static void parse_root(spec_ctx *c, ynode *root)
{
    iso_spec *s = c->sp;
    if (root->type == YN_SCALAR && root->plain && root->len == 0)
        SPEC_FAIL(c, root, "the spec is empty (no keys)");
    spec_need_map(c, root, "a mapping of keys at the top level");
    int is_bench = ymap_get(root, "bench") != NULL;
    spec_keys T = is_bench ? SPEC_KEYS(bench_root_keys) : SPEC_KEYS(aircraft_root_keys);
    /* A misspelt bench: would read as an aircraft spec missing its bodies. */
    if (!is_bench) spec_missing_typo(c, root, T, "bench");
    ynode *ver = spec_get(c, root, T, "isotune");
    {
        long vv;
        SPEC_WITH_KEY(c, "isotune", vv = spec_integer(c, ver, 0, 1000000));
        if (vv != ISOTUNE_SPEC_VERSION)
            SPEC_FAILK(c, ver, "isotune",
                       "unsupported spec version %ld (this isotune reads version %d)", vv,
                       ISOTUNE_SPEC_VERSION);
    }
    ynode *v;
    if ((v = spec_get(c, root, T, "name")))
        SPEC_WITH_KEY(c, "name", iso_fmt(s->name, sizeof s->name, "%s", spec_scalar(c, v, "a name")));
    if (v) spec_units_name(c, v);
    if ((v = spec_get(c, root, T, "description")))
        SPEC_WITH_KEY(c, "description", (void)spec_scalar(c, v, "text"));
    s->units = ISO_UNITS_IMPERIAL;
    if ((v = spec_get(c, root, T, "units"))) {
        size_t old = spec_path_push(c, "units");
        const char *u = spec_scalar(c, v, "imperial or si");
        /* Any case: "SI" is how the system is usually written. */
        if (!strcasecmp(u, "imperial")) s->units = ISO_UNITS_IMPERIAL;
        else if (!strcasecmp(u, "si")) s->units = ISO_UNITS_SI;
        else SPEC_FAIL(c, v, "expected imperial or si, got \"%s\"", u);
        spec_path_pop(c, old);
    }
    /* Imperial bare numbers: ft, slug (so that force is lbf), s. */
    c->len_f = s->units == ISO_UNITS_SI ? 1.0 : ISO_FT;
    c->mass_f = s->units == ISO_UNITS_SI ? 1.0 : ISO_SLUG;
    c->gravity = ISO_G0;
    if ((v = spec_get(c, root, T, "gravity")))
        SPEC_WITH_KEY(c, "gravity", c->gravity = spec_positive(c, v, SPEC_D_ACC));
    s->cas.gravity = c->gravity;

    ynode *rot = spec_get(c, root, T, "rotor");
    SPEC_WITH_KEY(c, "rotor", spec_rotor(c, rot));
    if ((v = spec_get(c, root, T, "harmonics")))
        SPEC_WITH_KEY(c, "harmonics", spec_harmonics(c, v));
    else
        iso_case_default_harmonics(&s->cas);

    if (is_bench) {
        static const char *const not_bench[] = {"aircraft", "upper", "lower", "hub",
                                                "response_point", "excitation", "isolators"};
        for (size_t k = 0; k < sizeof not_bench / sizeof not_bench[0]; k++) {
            ynode *x = ymap_get(root, not_bench[k]);
            if (x)
                SPEC_FAILK(c, x, not_bench[k],
                           "a bench spec describes one unit between two masses; "
                           "\"%s\" belongs to an aircraft spec",
                           not_bench[k]);
        }
        SPEC_WITH_KEY(c, "bench", spec_parse_bench(c, spec_get(c, root, T, "bench")));
    } else {
        spec_parse_aircraft(c, root, T);
    }
    if ((v = spec_get(c, root, T, "published")))
        SPEC_WITH_KEY(c, "published", spec_parse_published(c, v));
    if (!is_bench && (v = spec_get(c, root, T, "transient")))
        SPEC_WITH_KEY(c, "transient", spec_parse_transient(c, v));
    if (!is_bench && (v = spec_get(c, root, T, "landing_gear")))
        SPEC_WITH_KEY(c, "landing_gear", spec_parse_landing_gear(c, v));
    if (!is_bench) spec_resonance_check(c, root);
    ynode *dsn = spec_get(c, root, T, "design");
    if (dsn)
        spec_parse_design(c, root, dsn);
    else if (!is_bench) {
        static const char *const needs[] = {"objective", "constraints", "optimizer"};
        for (size_t k = 0; k < 3; k++)
            if ((v = ymap_get(root, needs[k])))
                SPEC_FAILK(c, v, needs[k], "%s needs a design: section (the variables)", needs[k]);
    }
    if ((v = spec_get(c, root, T, "study"))) {
        if (!dsn) SPEC_FAILK(c, v, "study", "study needs a design: section (the variables)");
        SPEC_WITH_KEY(c, "study", spec_parse_study(c, v));
    }
    /* A top-level key of another name whose value is an anchor that an alias
     * or a merge key uses ("defaults: {davi: &davi {...}}", "x-rate: &k ..."):
     * it holds definitions, it is not a typo. */
    for (size_t i = 0; i < root->n; i++) {
        if (!root->used[i] && holds_used_anchor(root->items[2 * i + 1], 0)) root->used[i] = 1;
    }
    spec_finish(c, root, T);
    if (!is_bench) {
        s->def.n_elements = s->n_el;
        s->def.elements = s->el;
        check_model(c, root);
    }
}

/* ------------------------------------------------------------------------ */
/* Loading                                                                  */

iso_status iso_spec_load_string(iso_spec *s, const char *text, size_t len, const char *name,
                                const iso_spec_settings *settings)
{
    if (!s) return ISO_ERR_INVALID;
    spec_reset(s);
    iso_spec_settings def;
    if (!settings) {
        iso_spec_settings_default(&def);
        settings = &def;
    }
    if (!name) name = "<string>";
    iso_fmt(s->loc.file, sizeof s->loc.file, "%s", name);
    if (!text) {
        iso_fmt(s->msg, sizeof s->msg, "%s: no text", name);
        return ISO_ERR_INVALID;
    }
    ydoc doc;
    char m[512];
    int line, col;
    int rc = ydoc_parse(&doc, text, len, settings->max_nodes, m, sizeof m, &line, &col);
    if (rc == 3) {
        iso_fmt(s->msg, sizeof s->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    if (rc) {
        s->loc.line = line;
        s->loc.column = col;
        iso_fmt(s->msg, sizeof s->msg, "%s:%d:%d: %s", name, line, col, m);
        return rc == 1 ? ISO_ERR_SYNTAX : ISO_ERR_SPEC;
    }
    spec_ctx *c = iso_calloc(1, sizeof *c);
    if (!c) {
        ydoc_free(&doc);
        iso_fmt(s->msg, sizeof s->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    spec_units_begin(s, text, len);
    c->sp = s;
    c->file = name;
    c->set = settings;
    c->st = ISO_OK;
    c->doc = &doc;
    c->root = doc.root;
    if (setjmp(c->jb) == 0) {
        parse_root(c, doc.root);
    }
    iso_status st = c->st;
    free(c->el_mark);
    free(c->el_sharer);
    free(c->item_first);
    free(c->name_tab);
    free(c);
    ydoc_free(&doc);
    if (st != ISO_OK) {
        char keep[ISO_MSG_MAX];
        iso_spec_location loc = s->loc;
        memcpy(keep, s->msg, sizeof keep);
        spec_reset(s);
        memcpy(s->msg, keep, sizeof keep);
        s->loc = loc;
        return st;
    }
    s->loaded = 1;
    return ISO_OK;
}

iso_status iso_spec_load_file(iso_spec *s, const char *path, const iso_spec_settings *settings)
{
    if (!s || !path) return ISO_ERR_INVALID;
    spec_reset(s);
    /* "-" is standard input. Anything else must be a regular file: opening a
     * FIFO with no writer would block forever, and an unattended batch needs
     * a way out. stat does not open, so it cannot block. */
    int is_stdin = !strcmp(path, "-");
    struct stat sb;
    if (!is_stdin && stat(path, &sb) == 0 && !S_ISREG(sb.st_mode)) {
        iso_fmt(s->msg, sizeof s->msg, "%s: not a regular file (%s); give a spec file, or - for "
                "standard input", path, S_ISDIR(sb.st_mode) ? "a directory" : S_ISFIFO(sb.st_mode) ? "a FIFO"
                                                              : "a device or socket");
        iso_fmt(s->loc.file, sizeof s->loc.file, "%s", path);
        return ISO_ERR_IO;
    }
    FILE *f = is_stdin ? stdin : fopen(path, "rb");
    if (!f) {
        iso_fmt(s->msg, sizeof s->msg, "%s: cannot open: %s", path, strerror(errno));
        iso_fmt(s->loc.file, sizeof s->loc.file, "%s", path);
        return ISO_ERR_IO;
    }
    /* Read it whole; a failed allocation is out of memory, a failed read I/O. */
    const size_t max_len = (size_t)1 << 30;
    size_t cap = 1 << 16, len = 0;
    char *buf = iso_malloc(cap);
    int nomem = buf == NULL, too_large = 0;
    while (buf) {
        if (len == cap) {
            if (cap > max_len) {
                too_large = 1;
                break;
            }
            char *nb = iso_realloc(buf, cap * 2);
            if (!nb) {
                nomem = 1;
                break;
            }
            buf = nb;
            cap *= 2;
        }
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0) break;
    }
    int err = ferror(f);
    if (!is_stdin) fclose(f);
    if (is_stdin) path = "<stdin>";
    iso_fmt(s->loc.file, sizeof s->loc.file, "%s", path);
    if (nomem) {
        free(buf);
        iso_fmt(s->msg, sizeof s->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    if (err || too_large) {
        free(buf);
        iso_fmt(s->msg, sizeof s->msg, "%s: cannot read the file%s", path,
                too_large ? " (larger than 1 GiB)" : "");
        return ISO_ERR_IO;
    }
    iso_status st = iso_spec_load_string(s, buf, len, path, settings);
    free(buf);
    return st;
}
