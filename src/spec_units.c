/* What the user wrote (spec_units.h): the notes of a spec's quantities. */
#include "spec_units.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void spec_units_free(iso_spec *s)
{
    spec_units *u = s->units_tab;
    if (!u) return;
    free(u->text);
    free(u->notes);
    free(u->item_base);
    free(u->item_note);
    free(u);
    s->units_tab = NULL;
}

void spec_units_begin(iso_spec *s, const char *text, size_t len)
{
    spec_units_free(s);
    spec_units *u = calloc(1, sizeof *u);
    if (!u) return;
    u->text = malloc(len + 1);
    if (!u->text) {
        free(u);
        return;
    }
    memcpy(u->text, text, len);
    u->text[len] = 0;
    u->len = len;
    s->units_tab = u;
}

const spec_units *spec_units_of(const iso_spec *s) { return s ? s->units_tab : NULL; }

static su_kind kind_of(iso_dimension d, const char *path)
{
    if (d.m == 0 && d.l == 1 && d.t == 0) {
        static const char *const defl[] = {"constraints", "objective", "transient", "study"};
        for (size_t i = 0; i < sizeof defl / sizeof defl[0]; i++)
            if (!strncmp(path, defl[i], strlen(defl[i]))) return SU_DEFL;
        return SU_LEN;
    }
    static const struct {
        int m, l, t;
        su_kind k;
    } tab[] = {{1, 1, -2, SU_FORCE}, {1, 0, 0, SU_MASS},    {1, 0, -2, SU_STIFF},
               {1, 0, -1, SU_DAMP},  {1, 2, 0, SU_INERTIA}, {1, 2, -2, SU_MOMENT},
               {0, 1, -2, SU_ACC}};
    for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++)
        if (tab[i].m == d.m && tab[i].l == d.l && tab[i].t == d.t) return tab[i].k;
    return SU_NKIND;
}

/* The unit part of a quantity's text ("95996.375 lbf/ft" -> "lbf/ft"), or
 * NULL for a bare number. */
static const char *unit_part(const char *s, size_t *len)
{
    while (*s == ' ' || *s == '\t') s++;
    char *end;
    (void)strtod(s, &end);
    while (*end == ' ' || *end == '\t') end++;
    if (!*end) return NULL;
    size_t l = strlen(end);
    while (l && (end[l - 1] == ' ' || end[l - 1] == '\t')) l--;
    *len = l;
    return end;
}

/* Index + 1 of the unit name (added if new); 0 if the table is full. */
static unsigned char unit_id(spec_units *u, const char *t, size_t l)
{
    if (l >= SU_UNIT_MAX) return 0;
    for (size_t i = 0; i < u->n_units; i++)
        if (strlen(u->units[i]) == l && !memcmp(u->units[i], t, l)) return (unsigned char)(i + 1);
    if (u->n_units == sizeof u->units / sizeof u->units[0]) return 0;
    memcpy(u->units[u->n_units], t, l);
    u->units[u->n_units][l] = 0;
    return (unsigned char)(++u->n_units);
}

/* A note per quantity: its path parsed once here, so that the writer can
 * find an element's value by (item, key, coordinate). */
void spec_units_note(spec_ctx *c, const ynode *n, iso_dimension d, double bare, double si)
{
    spec_units *u = c->sp->units_tab;
    if (!u) return;
    su_note t;
    memset(&t, 0, sizeof t);
    t.el_base = c->sp->n_el;
    t.item = -1;
    t.comp = -1;
    t.line = n->line;
    t.col = n->col;
    t.si = si;
    t.factor = bare;
    const char *path = c->path;
    if (!strncmp(path, "isolators[", 10)) t.item = atoi(path + 10);
    else if (!strncmp(path, "bench.unit.", 11)) t.item = 0; /* a rig's one unit: element 0 */
    const char *dot = strrchr(path, '.');
    const char *key = dot ? dot + 1 : path;
    size_t kl = strcspn(key, "[");
    if (kl >= sizeof t.key) kl = sizeof t.key - 1;
    memcpy(t.key, key, kl);
    const char *br = strrchr(key, '[');
    if (br) t.comp = atoi(br + 1);
    size_t ul;
    const char *ut = unit_part(n->str, &ul);
    if (ut) {
        /* A unit name too long or past the table's 64: the note keeps no
         * unit (NAN factor), so neither a report nor the writer uses it. */
        t.unit = unit_id(u, ut, ul);
        char one[SU_UNIT_MAX + 4];
        double f;
        iso_fmt(one, sizeof one, "1 %.*s", (int)ul, ut);
        t.factor = t.unit && iso_units_parse(one, d, bare, &f, NULL, 0) == ISO_OK ? f : NAN;
    }
    su_kind k = kind_of(d, path);
    if (k < SU_NKIND && t.unit && !u->first[k] && isfinite(t.factor)) {
        u->first[k] = t.unit;
        u->first_f[k] = t.factor;
    }
    if (t.item >= 0 && (size_t)t.item == u->n_items) {
        if (u->n_items == u->cap_items) {
            size_t nc = u->cap_items ? 2 * u->cap_items : 16;
            size_t *nb = realloc(u->item_base, nc * sizeof *nb);
            if (nb) u->item_base = nb;
            size_t *nn = nb ? realloc(u->item_note, nc * sizeof *nn) : NULL;
            if (nn) u->item_note = nn;
            if (!nb || !nn) {
                u->lost = 1;
                return;
            }
            u->cap_items = nc;
        }
        u->item_base[u->n_items] = t.el_base;
        u->item_note[u->n_items++] = u->n;
    }
    if (u->n == u->cap) {
        size_t nc = u->cap ? 2 * u->cap : 64;
        su_note *nn = realloc(u->notes, nc * sizeof *nn);
        if (!nn) {
            u->lost = 1;
            return;
        }
        u->notes = nn;
        u->cap = nc;
    }
    u->notes[u->n++] = t;
}

void spec_units_name(spec_ctx *c, const ynode *n)
{
    spec_units *u = c->sp->units_tab;
    if (!u || n->type != YN_SCALAR) return;
    u->name_line = n->line;
    u->name_col = n->col;
}

int spec_units_first(const iso_spec *s, su_kind k, const char **unit, double *factor)
{
    const spec_units *u = spec_units_of(s);
    if (!u || k >= SU_NKIND || !u->first[k]) return 0;
    *unit = u->units[u->first[k] - 1];
    *factor = u->first_f[k];
    return 1;
}

long spec_units_item(const spec_units *u, size_t e)
{
    if (!u || !u->n_items || e < u->item_base[0]) return -1;
    size_t lo = 0, hi = u->n_items; /* the last item whose base <= e */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (u->item_base[mid] <= e) lo = mid;
        else hi = mid;
    }
    return (long)lo;
}

long spec_units_find(const spec_units *u, size_t e, const char *key, int comp)
{
    long it = spec_units_item(u, e);
    if (it < 0) return -1;
    if (strcmp(key, "at") != 0) {
        /* An isolator's own keys are read before its points. */
        for (size_t i = u->item_note[it]; i < u->n && u->notes[i].item == it; i++) {
            const su_note *t = &u->notes[i];
            if (!strcmp(t->key, "at")) break;
            if (!strcmp(t->key, key) && t->comp == comp) return (long)i;
        }
        return -1;
    }
    /* A point's coordinates: notes are in reading order (el_base never
     * decreases), so the last ones at or before element e are its own. */
    size_t lo = 0, hi = u->n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (u->notes[mid].el_base <= e) lo = mid + 1;
        else hi = mid;
    }
    for (size_t i = lo; i-- > u->item_note[it];) {
        const su_note *t = &u->notes[i];
        if (t->item == it && !strcmp(t->key, "at") && t->comp == comp) return (long)i;
    }
    return -1;
}

const char *spec_units_key(const spec_units *u, const iso_element *el, size_t e, const char *key)
{
    if (el->kind != ISO_ELEMENT_SPRING || spec_units_find(u, e, "Kx", -1) < 0) return key;
    return !strcmp(key, "K") ? "Kx" : !strcmp(key, "C") ? "Cx" : !strcmp(key, "eta") ? "eta_x" : key;
}

int spec_units_var(const iso_spec *s, size_t k, const char **unit, double *factor)
{
    const spec_units *u = spec_units_of(s);
    const design_desc *d = iso_spec_design(s);
    if (!u || !d || k >= d->n_vars || !d->vars[k].n_el) return 0;
    const design_var *v = &d->vars[k];
    size_t e = v->el[0];
    const iso_model_def *def = iso_spec_model_def(s);
    const char *key = NULL;
    int comp = -1;
    switch (v->field) {
    case DV_K: key = "K"; break;
    case DV_C: key = "C"; break;
    case DV_MASS: key = "mass"; break;
    case DV_M3: key = "M3"; break;
    case DV_TUNE: key = "tune"; break;
    case DV_X: case DV_Y: case DV_Z: key = "at"; comp = (int)(v->field - DV_X); break;
    default: return 0;
    }
    /* A bench rig's one unit is element 0 (its notes are item 0). */
    const iso_bench_def *bd = def ? NULL : iso_spec_bench(s);
    const iso_element *el = def && e < def->n_elements ? &def->elements[e] : bd && e == 0 ? &bd->unit : NULL;
    if (!el) return 0;
    long i = spec_units_find(u, e, spec_units_key(u, el, e, key), comp);
    if (i < 0 || !u->notes[i].unit || !isfinite(u->notes[i].factor)) return 0;
    *unit = u->units[u->notes[i].unit - 1];
    *factor = u->notes[i].factor;
    return 1;
}

/* ------------------------------------------------------------------------ */
/* Error messages in the user's units                                       */

/* The unit system's name and SI factor of one unit per kind (report.c's
 * iso_display_units, with the reader's lbf for a force). */
static const char *const sys_name[2][SU_NKIND] = {
    {"ft", "in", "lbf", "slug", "lbf/ft", "lbf s/ft", "slug ft^2", "lbf ft", "ft/s^2"},
    {"m", "mm", "N", "kg", "N/m", "N s/m", "kg m^2", "N m", "m/s^2"},
};
static const double sys_factor[2][SU_NKIND] = {
    {ISO_FT, ISO_IN, ISO_LBF, ISO_SLUG, ISO_LBF / ISO_FT, ISO_LBF / ISO_FT, ISO_SLUG * ISO_FT * ISO_FT,
     ISO_LBF * ISO_FT, ISO_FT},
    {1, 0.001, 1, 1, 1, 1, 1, 1, 1},
};

const char *spec_qty_unit(const spec_ctx *c, su_kind k, double *f)
{
    const char *n;
    if (spec_units_first(c->sp, k, &n, f) && *f > 0) return n;
    int si = c->sp->units == ISO_UNITS_SI;
    *f = sys_factor[si][k];
    return sys_name[si][k];
}

const char *spec_fmt_qty(const spec_ctx *c, su_kind k, double si, char *buf, size_t bs)
{
    if (k >= SU_NKIND) {
        iso_fmt(buf, bs, "%.6g", si);
        return buf;
    }
    double f;
    const char *u = spec_qty_unit(c, k, &f);
    iso_fmt(buf, bs, "%.6g %s", si / f, u);
    return buf;
}

const char *spec_bare_unit(const spec_ctx *c, iso_dimension d)
{
    su_kind k = kind_of(d, "");
    return k < SU_NKIND ? sys_name[c->sp->units == ISO_UNITS_SI][k] : NULL;
}

/* The builder's unit at s (after the space that follows a number): its kind
 * and length, or SU_NKIND. Longest names first; the name must end there. */
static su_kind si_unit_at(const char *s, size_t *len)
{
    static const struct {
        const char *name;
        su_kind k;
    } tab[] = {{"kg m^2", SU_INERTIA}, {"N s/m", SU_DAMP}, {"N/m", SU_STIFF}, {"kg", SU_MASS}, {"N", SU_FORCE}};
    for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++) {
        size_t l = strlen(tab[i].name);
        if (strncmp(s, tab[i].name, l) != 0) continue;
        char e = s[l];
        if (isalnum((unsigned char)e) || e == '/' || e == '^' || e == '*' || e == '_' || e == '.') continue;
        *len = l;
        return tab[i].k;
    }
    return SU_NKIND;
}

/* A number at s (not inside a word): its end, else NULL. */
static const char *num_at(const char *s, const char *start)
{
    if (s > start) {
        char p = s[-1];
        if (isalnum((unsigned char)p) || p == '.' || p == '_') return NULL;
    }
    if (!(isdigit((unsigned char)*s) || ((*s == '-' || *s == '+' || *s == '.') && s[1] &&
                                         (isdigit((unsigned char)s[1]) || s[1] == '.'))))
        return NULL;
    char *end;
    (void)strtod(s, &end);
    return end > s ? end : NULL;
}

/* "name=" at s: its end, else NULL. */
static const char *assign_at(const char *s)
{
    const char *p = s;
    while (isalpha((unsigned char)*p)) p++;
    return p > s && *p == '=' ? p + 1 : NULL;
}

static void put(char *out, size_t os, size_t *o, const char *s, size_t l)
{
    for (size_t i = 0; i < l && *o + 1 < os; i++) out[(*o)++] = s[i];
    out[*o] = 0;
}

void spec_si_text(const spec_ctx *c, const char *in, char *out, size_t os)
{
    size_t o = 0;
    if (!os) return;
    out[0] = 0;
    const char *s = in;
    while (*s) {
        const char *end = num_at(s, in);
        if (!end) {
            put(out, os, &o, s, 1);
            s++;
            continue;
        }
        /* The run of values that one unit ends: "3 kg" or "xx=1 yy=2 kg m^2". */
        const char *p = end, *q;
        while (*p == ' ' && (q = assign_at(p + 1)) && (q = num_at(q, in))) p = q;
        size_t ul;
        su_kind k = *p == ' ' ? si_unit_at(p + 1, &ul) : SU_NKIND;
        double f = 1;
        const char *u = k < SU_NKIND ? spec_qty_unit(c, k, &f) : NULL;
        if (!u || (!strncmp(u, p + 1, ul) && !u[ul])) {
            put(out, os, &o, s, (size_t)(end - s));
            s = end;
            continue;
        }
        /* Each value of the run, then the unit once. */
        const char *r = s;
        while (r < p) {
            char *e;
            double v = strtod(r, &e);
            char num[40];
            /* The builder printed 6 digits: 5 survive the conversion. */
            iso_fmt(num, sizeof num, "%.5g", v / f);
            put(out, os, &o, num, strlen(num));
            r = e;
            if (r < p) {
                const char *a = assign_at(r + 1);
                put(out, os, &o, r, (size_t)(a - r));
                r = a;
            }
        }
        put(out, os, &o, " ", 1);
        put(out, os, &o, u, strlen(u));
        s = p + 1 + ul;
    }
}
