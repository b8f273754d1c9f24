/* The tuned-spec writer: a spec problem's model with a design applied, as a
 * spec that `isotune solve` reads (YAML, the spec's own units). */
#include "design.h"
#include "problem.h"
#include "spec_units.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* fprintf for the spec writer: each %.17g prints 15 significant digits;
 * %q writes a user's string escaped for a YAML double-quoted scalar (also in
 * comments, where a line break would end the comment); %s (the writer's own
 * text) and %d as usual. These are the only conversions the writer uses. */
static void wfmt(FILE *o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    for (const char *p = fmt; *p; p++) {
        if (*p != '%') {
            fputc(*p, o);
            continue;
        }
        if (!strncmp(p, "%.17g", 5)) {
            double v = va_arg(ap, double);
            /* 15 digits: conversions to the spec's units leave 1-ulp noise
             * (297 rpm would print as 296.99999999999994); 15 digits keep the
             * design to 1e-15 and read as written. */
            char b[40];
            snprintf(b, sizeof b, "%.15g", v);
            fputs(b, o);
            p += 4;
        } else if (p[1] == 's') {
            fputs(va_arg(ap, const char *), o);
            p++;
        } else if (p[1] == 'q') {
            /* A user's string inside "...": YAML's double-quoted escapes, so
             * a quote, a backslash or a line break in a name can neither
             * break the file nor inject keys. Control bytes become \xNN;
             * other bytes are the spec's own (valid UTF-8) and pass. */
            for (const unsigned char *q = va_arg(ap, const unsigned char *); *q; q++) {
                if (*q == '"' || *q == '\\') fprintf(o, "\\%c", *q);
                else if (*q == '\n') fputs("\\n", o);
                else if (*q == '\t') fputs("\\t", o);
                else if (*q == '\r') fputs("\\r", o);
                else if (*q < 0x20 || *q == 0x7f) fprintf(o, "\\x%02x", *q);
                else fputc(*q, o);
            }
            p++;
        } else if (p[1] == 'd') {
            fprintf(o, "%d", va_arg(ap, int));
            p++;
        } else if (p[1] == '%') {
            fputc('%', o);
            p++;
        } else
            fputc(*p, o);
    }
    va_end(ap);
}

/* Writing a tuned spec: every quantity with its unit, in the spec's system,
 * %.17g so that reading it back gives the same bits of SI (to rounding of
 * one conversion). */
typedef struct {
    int imp;
    double L, M, F; /* SI value of one length, mass, force unit */
    const char *l, *m, *f;
} wunits;

static void wq(FILE *o, double v, const char *unit) { wfmt(o, "\"%.17g %s\"", v, unit); }

static void wvec(FILE *o, const double *v, double f)
{
    wfmt(o, "[%.17g, %.17g, %.17g]", v[0] / f, v[1] / f, v[2] / f);
}

static void wbody(FILE *o, const wunits *u, const char *key, const iso_body *b, int cg, int pa)
{
    const double I2 = u->M * u->L * u->L;
    wfmt(o, "%s:\n  mass: ", key);
    wq(o, b->mass / u->M, u->m);
    wfmt(o, "\n  inertia: {xx: %.17g, yy: %.17g, zz: %.17g, xy: %.17g, xz: %.17g, yz: %.17g}\n",
            b->inertia[0] / I2, b->inertia[4] / I2, b->inertia[8] / I2, b->inertia[3] / I2,
            b->inertia[6] / I2, b->inertia[7] / I2);
    if (cg) {
        wfmt(o, "  cg: ");
        wvec(o, b->cg, u->L);
        wfmt(o, "\n");
    }
    if (pa) wfmt(o, "  parallel_axis: diagonal\n");
}

/* A tuned bench rig: the unit as designed (its tuning targets kept). */
static iso_status bench_write(const iso_design_view *o, FILE *out, const char *why)
{
    const iso_spec *sp = o->spec;
    const iso_case *c = o->cas;
    const iso_element *w = &o->el[0];
    int imp = iso_spec_units(sp) == ISO_UNITS_IMPERIAL;
    double Kf = imp ? ISO_SLUG : 1, Mf = imp ? ISO_SLUG : 1;
    const char *ku = imp ? "lbf/ft" : "N/m", *mu = imp ? "slug" : "kg";
    wfmt(out, "# Tuned by isotune optimize from \"%q\" (design sections not repeated).\n", iso_spec_name(sp));
    wfmt(out, "# The full form: the source's comments, units and structure are not kept,\n"
              "# because %q.\n", why);
    for (size_t k = 0; k < o->nv; k++)
        wfmt(out, "#   %q = %.17g %s\n", o->d->vars[k].name, o->v[k] / o->d->vars[k].unit_factor,
                o->d->vars[k].unit);
    wfmt(out, "isotune: 1\nname: \"%q (tuned)\"\nunits: %s\ngravity: \"%.17g %s\"\n", iso_spec_name(sp),
            imp ? "imperial" : "si", c->gravity / (imp ? ISO_FT : 1), imp ? "ft/s^2" : "m/s^2");
    wfmt(out, "rotor: {blades: %d, speed: \"%.17g rpm\"}\n", c->blades, c->rotor_omega * 60 / ISO_HZ);
    wfmt(out, "bench:\n  input: {mass: \"%.17g %s\"}\n  output: {mass: \"%.17g %s\"}\n  unit:\n",
            o->bench->input_mass / Mf, mu, o->bench->output_mass / Mf, mu);
    wfmt(out, "    type: %s\n    K: \"%.17g %s\"\n", w->kind == ISO_ELEMENT_SPRING ? "spring" : w->kind == ISO_ELEMENT_BAR ? "bar" : "dual_bar",
            w->k / Kf, ku);
    if (w->c > 0) wfmt(out, "    C: \"%.17g %s\"\n", w->c / Kf, imp ? "lbf*s/ft" : "N*s/m");
    if (w->eta > 0) wfmt(out, "    eta: %.17g\n", w->eta);
    if (w->kind != ISO_ELEMENT_SPRING) wfmt(out, "    rho: %.17g\n    j: %.17g\n", w->rho, w->j);
    if (w->kind == ISO_ELEMENT_BAR) wfmt(out, "    tune: \"%.17g Hz\"\n", w->tune_omega / ISO_HZ);
    if (w->kind == ISO_ELEMENT_DUAL_BAR) {
        wfmt(out, "    lambda: %.17g\n    M3: \"%.17g %s\"\n    notches: [\"%.17g Hz\", \"%.17g Hz\"]\n",
                w->lambda, w->m3 / Mf, mu, w->tune_omega / ISO_HZ, w->tune_omega2 / ISO_HZ);
        if (w->absorber_below) wfmt(out, "    absorber: below\n");
        if (w->eta3 > 0) wfmt(out, "    eta3: %.17g\n", w->eta3);
        if (w->c3 > 0) wfmt(out, "    C3: \"%.17g %s\"\n", w->c3 / Kf, imp ? "lbf*s/ft" : "N*s/m");
    }
    return ferror(out) ? ISO_ERR_IO : ISO_OK;
}

/* ---- The tuned spec as the user's own text ------------------------------
 *
 * Each value the design changed is replaced where the user wrote it: at its
 * scalar's place in the source, in the unit written there. Comments,
 * anchors, the order of keys, lists of points and units stay the user's,
 * and the node count is the source's (a spec that loaded reloads). A value
 * that is not one scalar of the source (a derived mass, a bar's default j,
 * one `at:` list entry that the design moved apart) cannot be written so:
 * then the full form below is written, and its header says why. The result
 * is reloaded and compared with the design before it is used. */

typedef struct {
    char *b;
    size_t n, cap;
    int oom;
} wbuf;

static void wb_put(wbuf *w, const char *s, size_t n)
{
    if (w->oom) return;
    if (w->n + n + 1 > w->cap) {
        size_t nc = w->cap ? w->cap : 4096;
        while (nc < w->n + n + 1) nc *= 2;
        char *nb = realloc(w->b, nc);
        if (!nb) {
            w->oom = 1;
            return;
        }
        w->b = nb;
        w->cap = nc;
    }
    memcpy(w->b + w->n, s, n);
    w->n += n;
    w->b[w->n] = 0;
}

typedef struct {
    size_t off, end; /* bytes of the source replaced */
    char text[48];
} repl;

static int repl_cmp(const void *a, const void *b)
{
    const repl *x = a, *y = b;
    return x->off < y->off ? -1 : x->off > y->off;
}

/* Byte offset of a libyaml mark (1-based line, 1-based column in
 * characters); lines[] holds each line's first byte. */
static size_t mark_offset(const spec_units *u, const size_t *lines, size_t nl, int line, int col)
{
    if (line < 1 || (size_t)line > nl || col < 1) return (size_t)-1;
    size_t o = lines[line - 1];
    for (int k = 1; k < col && o < u->len; k++) {
        o++;
        while (o < u->len && ((unsigned char)u->text[o] & 0xC0) == 0x80) o++;
    }
    return o;
}

/* The number's text of a quantity scalar at byte o: [*a, *b). 0 if it is
 * not a plain decimal there (the mark and the text disagree). */
static int number_at(const spec_units *u, size_t o, size_t *a, size_t *b)
{
    const char *t = u->text;
    if (o >= u->len) return 0;
    /* Node properties (an anchor &a, a tag !!str) come before the scalar. */
    while (o < u->len && (t[o] == '&' || t[o] == '!')) {
        while (o < u->len && t[o] != ' ' && t[o] != '\t' && t[o] != '\n') o++;
        while (o < u->len && (t[o] == ' ' || t[o] == '\t')) o++;
    }
    if (o < u->len && (t[o] == '"' || t[o] == '\'')) o++;
    while (o < u->len && (t[o] == ' ' || t[o] == '\t')) o++;
    size_t q = o;
    if (q < u->len && (t[q] == '+' || t[q] == '-')) q++;
    while (q < u->len && ((t[q] >= '0' && t[q] <= '9') || t[q] == '.')) q++;
    if (q < u->len && (t[q] == 'e' || t[q] == 'E')) {
        size_t r = q + 1;
        if (r < u->len && (t[r] == '+' || t[r] == '-')) r++;
        if (r < u->len && t[r] >= '0' && t[r] <= '9') {
            while (r < u->len && t[r] >= '0' && t[r] <= '9') r++;
            q = r;
        }
    }
    if (q == o) return 0;
    *a = o;
    *b = q;
    return 1;
}

/* The shortest of 15..17 significant digits whose value, times factor,
 * gives target to 1e-15 relative (15 first: 297 rpm, not
 * 296.99999999999994). */
static void fmt_value(char *buf, size_t n, double target, double factor)
{
    double v = target / factor;
    for (int d = 15; d <= 17; d++) {
        snprintf(buf, n, "%.*g", d, v);
        double back = strtod(buf, NULL) * factor;
        if (fabs(back - target) <= 1e-15 * fabs(target)) return;
    }
}

/* Element field values the design may change, with the key that reads each. */
typedef struct {
    const char *key;
    int comp;
    double (*get)(const iso_element *);
    int kinds; /* the element kinds that have it (EK_ bits) */
} efield;
enum { EK_SPRING = 1, EK_BAR = 2, EK_DUAL = 4, EK_ALL = 7, EK_BARS = 6 };
static double ef_k(const iso_element *e) { return e->k; }
static double ef_c(const iso_element *e) { return e->c; }
static double ef_eta(const iso_element *e) { return e->eta; }
static double ef_rho(const iso_element *e) { return e->rho; }
static double ef_j(const iso_element *e) { return e->j; }
static double ef_mass(const iso_element *e) { return e->tune_omega > 0 ? 0 : e->mass; }
static double ef_tune(const iso_element *e) { return e->tune_omega; }
static double ef_x(const iso_element *e) { return e->point[0]; }
static double ef_y(const iso_element *e) { return e->point[1]; }
static double ef_z(const iso_element *e) { return e->point[2]; }
static double ef_lambda(const iso_element *e) { return e->lambda; }
static double ef_m3(const iso_element *e) { return e->m3; }
static double ef_k3(const iso_element *e) { return e->k3; }
static double ef_c3(const iso_element *e) { return e->c3; }
static double ef_eta3(const iso_element *e) { return e->eta3; }
static double ef_tune2(const iso_element *e) { return e->tune_omega2; }
static const efield efields[] = {
    {"K", -1, ef_k, EK_ALL},          {"C", -1, ef_c, EK_ALL},         {"eta", -1, ef_eta, EK_ALL},
    {"at", 0, ef_x, EK_ALL},          {"at", 1, ef_y, EK_ALL},         {"at", 2, ef_z, EK_ALL},
    {"rho", -1, ef_rho, EK_BARS},     {"j", -1, ef_j, EK_BARS},        {"mass", -1, ef_mass, EK_BARS},
    {"tune", -1, ef_tune, EK_BARS},   {"lambda", -1, ef_lambda, EK_DUAL}, {"M3", -1, ef_m3, EK_DUAL},
    {"K3", -1, ef_k3, EK_DUAL},       {"C3", -1, ef_c3, EK_DUAL},      {"eta3", -1, ef_eta3, EK_DUAL},
    /* The second notch: one key holds both targets, so it is never one
     * scalar to replace (not a design field today). */
    {"", -1, ef_tune2, EK_DUAL},
};
static int ek(const iso_element *e)
{
    return e->kind == ISO_ELEMENT_SPRING ? EK_SPRING : e->kind == ISO_ELEMENT_BAR ? EK_BAR : EK_DUAL;
}
#define N_EFIELDS (sizeof efields / sizeof efields[0])

static int same(double a, double b, double scale)
{
    return fabs(a - b) <= 1e-12 * fmax(fmax(fabs(a), fabs(b)), scale);
}

/* A spec's elements as read: the aircraft's, or a bench rig's one unit. */
static const iso_element *spec_elements(const iso_spec *s, size_t *n)
{
    const iso_model_def *d = iso_spec_model_def(s);
    const iso_bench_def *b = iso_spec_bench(s);
    *n = d ? d->n_elements : b ? 1 : 0;
    return d ? d->elements : b ? &b->unit : NULL;
}

/* The reloaded spec is the design: every element's values to 1e-12. */
static int reload_matches(const iso_design_view *o, const char *text, size_t len, char *why, size_t wn)
{
    iso_spec *b = iso_spec_create();
    if (!b) {
        iso_fmt(why, wn, "out of memory");
        return 0;
    }
    int ok = 0;
    if (iso_spec_load_string(b, text, len, "<tuned>", NULL) != ISO_OK) {
        iso_fmt(why, wn, "the edited text did not reload (%s)", iso_spec_message(b));
    } else {
        size_t n;
        const iso_element *el = spec_elements(b, &n);
        ok = el && n == o->ne;
        if (!ok) iso_fmt(why, wn, "the edited text reloads with other elements");
        for (size_t e = 0; ok && e < o->ne; e++)
            for (size_t f = 0; ok && f < N_EFIELDS; f++) {
                double L = efields[f].comp >= 0 ? 1.0 : 0.0;
                if (o->bench_mode && efields[f].comp >= 0) continue; /* a rig's unit has no position */
                if (!(efields[f].kinds & ek(&o->el[e]))) continue;
                if (!same(efields[f].get(&el[e]), efields[f].get(&o->el[e]), L)) {
                    iso_fmt(why, wn, "the edited text reloads with %s of \"%s\" different", efields[f].key,
                            o->el[e].name);
                    ok = 0;
                }
            }
        const design_desc *db = iso_spec_design(b);
        for (size_t k = 0; ok && db && k < db->n_con && k < o->d->n_con; k++)
            if (!same(db->con[k].limit, o->d->con[k].limit, 0)) {
                iso_fmt(why, wn, "the edited text reloads with the limit of constraints[%zu] different", k);
                ok = 0;
            }
    }
    iso_spec_destroy(b);
    return ok;
}

/* Copy source text; where the line so far grew by *grow bytes, the run of
 * spaces before its trailing comment gives them back (at least one space
 * stays), so that aligned comments stay aligned. A line break resets. */
static void copy_aligned(wbuf *w, const char *s, size_t n, long *grow)
{
    size_t i = 0;
    while (i < n) {
        if (s[i] == '\n' || s[i] == '\r') {
            *grow = 0;
            wb_put(w, s + i, 1);
            i++;
            continue;
        }
        if (*grow != 0 && s[i] == ' ') {
            size_t j = i;
            while (j < n && s[j] == ' ') j++;
            if (j < n && s[j] == '#') {
                long sp = (long)(j - i) - *grow;
                if (sp < 1) sp = 1;
                for (long q = 0; q < sp; q++) wb_put(w, " ", 1);
                *grow = 0;
                i = j;
                continue;
            }
            wb_put(w, s + i, j - i);
            i = j;
            continue;
        }
        wb_put(w, s + i, 1);
        i++;
    }
}

/* 1: the user's text with the design's values written to buf; 0: why says
 * why not (the full form is written instead); -1: out of memory. */
/* The note of constraint k's limit (its max: or min: scalar): the first
 * such note from the item's mark up to the next item's; -1 if none. */
static long con_limit_note(const spec_units *u, const design_desc *d0, size_t k)
{
    const design_item *it = &d0->con[k], *nx = k + 1 < d0->n_con ? &d0->con[k + 1] : NULL;
    const char *key = it->is_min ? "min" : "max";
    for (size_t i = 0; i < u->n; i++) {
        const su_note *t = &u->notes[i];
        if (t->item != -1 || strcmp(t->key, key)) continue;
        if (t->line < it->line || (t->line == it->line && t->col < it->col)) continue;
        if (nx && (t->line > nx->line || (t->line == nx->line && t->col >= nx->col))) continue;
        return (long)i;
    }
    return -1;
}

static int inplace_text(const iso_design_view *o, wbuf *w, char *why, size_t wn, int *renamed)
{
    const iso_spec *sp = o->spec;
    const spec_units *u = spec_units_of(sp);
    size_t n0;
    const iso_element *el0 = spec_elements(sp, &n0);
    if (!u || u->lost) {
        iso_fmt(why, wn, "the source text was not kept (out of memory at load)");
        return 0;
    }
    if (!el0 || n0 != o->ne) {
        iso_fmt(why, wn, "the design changes the list of elements");
        return 0;
    }
    /* Lines of the source: libyaml counts "\r\n", "\r" and "\n" as one break. */
    size_t nl = 1;
    for (size_t i = 0; i < u->len; i++)
        if (u->text[i] == '\n' || (u->text[i] == '\r' && (i + 1 >= u->len || u->text[i + 1] != '\n'))) nl++;
    size_t *lines = malloc(nl * sizeof *lines);
    double *newv = malloc((u->n ? u->n : 1) * sizeof *newv);
    unsigned char *chg = calloc(u->n ? u->n : 1, 1);
    repl *rp = NULL;
    size_t nr = 0, cr = 0;
    int rc = 1;
    if (!lines || !newv || !chg) {
        rc = -1;
        goto out;
    }
    lines[0] = 0;
    nl = 1;
    for (size_t i = 0; i < u->len; i++)
        if (u->text[i] == '\n' || (u->text[i] == '\r' && (i + 1 >= u->len || u->text[i + 1] != '\n')))
            lines[nl++] = i + 1;
    for (size_t i = 0; i < u->n; i++) newv[i] = NAN;
    /* Which notes take new values: every changed field of every element.
     * The unchanged ones are looked up too: an element that keeps a value
     * read from a scalar the design changes (K of the lateral bars when only
     * the vertical ones vary) is a conflict, found here. */
    for (size_t e = 0; e < o->ne && rc == 1; e++) {
        const iso_element *a = &el0[e], *z = &o->el[e];
        for (size_t f = 0; f < N_EFIELDS; f++) {
            if (!(efields[f].kinds & ek(a))) continue;
            double v0 = efields[f].get(a), v1 = efields[f].get(z);
            int changed = v0 != v1;
            if (!efields[f].key[0] && !changed) continue;
            const char *key = spec_units_key(u, a, e, efields[f].key);
            long i = spec_units_find(u, e, key, efields[f].comp);
            /* A mass given as a weight: the weight is m g (g the spec's). */
            int as_weight = 0;
            if (i < 0 && (!strcmp(key, "mass") || !strcmp(key, "M3"))) {
                i = spec_units_find(u, e, key[0] == 'm' ? "weight" : "weight3", -1);
                as_weight = i >= 0;
            }
            if (as_weight) v1 *= o->cas->gravity;
            if (i < 0 && !changed) continue;
            if (i < 0) {
                iso_fmt(why, wn, "%s of \"%s\" is not one value of the source", efields[f].key, a->name);
                rc = 0;
                break;
            }
            if (changed) chg[i] = 1;
            /* A coordinate is written in the point's own frame: the design
             * moves it by v1 - v0 from where it was read. */
            double nv = efields[f].comp >= 0 ? u->notes[i].si + (v1 - v0) : v1;
            if (isnan(newv[i]))
                newv[i] = nv;
            else if (!same(newv[i], nv, efields[f].comp >= 0 ? 1.0 : 0.0)) {
                iso_fmt(why, wn, "the design gives the elements read from one %s (line %d) different values "
                        "(\"%s\" among them)", key, u->notes[i].line, a->name);
                rc = 0;
                break;
            }
        }
    }
    /* Constraint limits the problem changed (a Pareto point's limit on its
     * swept quantity): written where the source states them, so the spec
     * re-optimizes at that point. A limit that is not one noted value of the
     * source (a limit the problem added) is named in the header instead. */
    const design_desc *d0 = iso_spec_design(sp);
    for (size_t k = 0; d0 && rc == 1 && k < d0->n_con && k < o->d->n_con; k++) {
        double l0 = d0->con[k].limit, l1 = o->d->con[k].limit;
        if (l0 == l1) continue;
        long i = con_limit_note(u, d0, k);
        if (i < 0 || !same(u->notes[i].si, l0, 0)) {
            iso_fmt(why, wn, "the limit of constraints[%zu] is not one value of the source", k);
            rc = 0;
            break;
        }
        newv[i] = l1;
        chg[i] = 1;
    }
    /* A range: [lo, hi] multiplies the start value, and the tuned spec starts
     * at the optimum: its factors are rewritten, f * v0 / v, so that the
     * bounds stay the source's. Kept as written, they scaled the tuned value,
     * and a variable that ended on its range bound got a wider box: a_si's
     * Kf on range [0.3, 1.05], 124.24 N at the bound, re-optimized to
     * 113.33 N from its own --out spec. The factors keep the start inside
     * (low <= 1 <= high) against rounding. */
    for (size_t k = 0; d0 && rc == 1 && k < d0->n_vars && k < o->nv; k++) {
        const design_var *dv = &d0->vars[k], *nx = k + 1 < d0->n_vars ? &d0->vars[k + 1] : NULL;
        double x0 = dv->v0, x1 = o->v[k];
        if (x1 == x0 || x0 == 0 || x1 == 0 || (x0 < 0) != (x1 < 0)) continue;
        long ir[2] = {-1, -1};
        for (size_t i = 0; i < u->n; i++) {
            const su_note *t = &u->notes[i];
            if (t->item != -1 || strcmp(t->key, "range")) continue;
            if (t->line < dv->line || (t->line == dv->line && t->col < dv->col)) continue;
            if (nx && (t->line > nx->line || (t->line == nx->line && t->col >= nx->col))) continue;
            if (ir[0] < 0) ir[0] = (long)i; /* the low factor is read first */
            else if (ir[1] < 0) ir[1] = (long)i;
        }
        if (ir[0] < 0 || ir[1] < 0) continue; /* bounds: absolute, nothing to do */
        double g0 = u->notes[ir[0]].si * x0 / x1, g1 = u->notes[ir[1]].si * x0 / x1;
        newv[ir[0]] = fmin(g0, 1.0);
        newv[ir[1]] = fmax(g1, 1.0);
        chg[ir[0]] = chg[ir[1]] = 1;
    }
    for (size_t i = 0; i < u->n && rc == 1; i++) {
        if (!chg[i]) continue;
        const su_note *t = &u->notes[i];
        size_t off = mark_offset(u, lines, nl, t->line, t->col), a, b;
        if (off == (size_t)-1 || !number_at(u, off, &a, &b) || !isfinite(t->factor) || t->factor == 0) {
            iso_fmt(why, wn, "the value at line %d is not where its mark says", t->line);
            rc = 0;
            break;
        }
        char num[48];
        snprintf(num, sizeof num, "%.*s", (int)(b - a < 40 ? b - a : 40), u->text + a);
        if (!same(strtod(num, NULL) * t->factor, t->si, 0)) {
            iso_fmt(why, wn, "the value at line %d is not where its mark says", t->line);
            rc = 0;
            break;
        }
        if (nr == cr) {
            size_t nc = cr ? 2 * cr : 64;
            repl *n2 = realloc(rp, nc * sizeof *n2);
            if (!n2) {
                rc = -1;
                break;
            }
            rp = n2;
            cr = nc;
        }
        rp[nr].off = a;
        rp[nr].end = b;
        fmt_value(rp[nr].text, sizeof rp[nr].text, newv[i], t->factor);
        nr++;
    }
    if (rc != 1) goto out;
    if (nr) qsort(rp, nr, sizeof *rp, repl_cmp); /* rp is NULL when nothing changed */
    /* One scalar read by several elements (an alias *k, a merge key <<: *base)
     * is one replacement: the same text once, different texts a conflict.
     * Two replacements at one place crashed the copy below. */
    size_t kept = 0;
    for (size_t q = 0; q < nr; q++) {
        if (kept && rp[q].off < rp[kept - 1].end) {
            if (rp[q].off == rp[kept - 1].off && rp[q].end == rp[kept - 1].end &&
                !strcmp(rp[q].text, rp[kept - 1].text))
                continue;
            int ln = 1;
            for (size_t i = 0; i < rp[q].off && i < u->len; i++) ln += u->text[i] == '\n';
            iso_fmt(why, wn, "the design gives the elements that share the value at line %d (an alias or a "
                    "merge key) different values", ln);
            rc = 0;
            goto out;
        }
        rp[kept++] = rp[q];
    }
    nr = kept;
    /* The name gets " (tuned)" at the end of its scalar. */
    size_t name_at = (size_t)-1;
    if (u->name_line) {
        size_t q = mark_offset(u, lines, nl, u->name_line, u->name_col);
        const char *t = u->text;
        if (q < u->len && (t[q] == '"' || t[q] == '\'')) {
            char qc = t[q++];
            while (q < u->len && t[q] != qc) q += (qc == '"' && t[q] == '\\') ? 2 : 1;
            if (q < u->len) name_at = q;
        } else if (q < u->len && t[q] != '|' && t[q] != '>') {
            size_t s0 = q;
            while (q < u->len && t[q] != '\n' && t[q] != '\r' && !(t[q] == '#' && q > s0 && (t[q - 1] == ' ' || t[q - 1] == '\t')))
                q++;
            while (q > s0 && (t[q - 1] == ' ' || t[q - 1] == '\t')) q--;
            if ((size_t)(q - s0) == strlen(iso_spec_name(sp)) && !memcmp(t + s0, iso_spec_name(sp), q - s0))
                name_at = q;
        }
    }
    size_t pos = 0, k = 0;
    long grow = 0; /* bytes the line grew by so far: taken from the spaces before its comment */
    /* A byte-order mark would sit after the header's comments: drop it. */
    if (u->len >= 3 && !memcmp(u->text, "\xEF\xBB\xBF", 3)) pos = 3;
    while (pos < u->len || k < nr) {
        size_t next = k < nr ? rp[k].off : u->len;
        if (name_at >= pos && name_at < next) {
            copy_aligned(w, u->text + pos, name_at - pos, &grow);
            wb_put(w, " (tuned)", 8);
            grow += 8;
            pos = name_at;
        }
        copy_aligned(w, u->text + pos, next - pos, &grow);
        if (k == nr) break;
        wb_put(w, rp[k].text, strlen(rp[k].text));
        grow += (long)strlen(rp[k].text) - (long)(rp[k].end - rp[k].off);
        pos = rp[k].end;
        k++;
    }
    if (u->len && u->text[u->len - 1] != '\n') wb_put(w, "\n", 1);
    *renamed = name_at != (size_t)-1;
    if (w->oom) rc = -1;
    else if (!reload_matches(o, w->b ? w->b : "", w->n, why, wn)) rc = 0;
out:
    free(lines);
    free(newv);
    free(chg);
    free(rp);
    return rc;
}

/* Whether a text's first line break is "\r\n". */
static int crlf_text(const char *t, size_t n)
{
    const char *nl = t ? memchr(t, '\n', n) : NULL;
    return nl && nl > t && nl[-1] == '\r';
}

/* The full form: every value of the model, in the unit system's units (the
 * fallback when the user's text cannot carry the design). */
static iso_status full_write(iso_problem *p, const iso_design_view *o, FILE *out, const char *why);

iso_status iso_problem_write_spec(iso_problem *p, const double *x, FILE *out)
{
    if (!p || !x || !out) return ISO_ERR_INVALID;
    if (p->mode != PROBLEM_SPEC) {
        iso_fmt(p->msg, sizeof p->msg, "only spec problems can be written as specs");
        return ISO_ERR_INVALID;
    }
    double f;
    iso_status st = iso_problem_eval(p, x, &f, NULL, NULL, NULL);
    if (st != ISO_OK) return st;
    iso_design_view view;
    iso_objective_view(p, &view);
    const iso_design_view *o = &view;
    wbuf w = {0};
    char why[512] = "";
    int renamed = 0;
    int rc = inplace_text(o, &w, why, sizeof why, &renamed);
    if (rc < 0) {
        free(w.b);
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    if (rc == 0) {
        free(w.b);
        return o->bench_mode ? bench_write(o, out, why) : full_write(p, o, out, why);
    }
    const iso_spec *sp = o->spec;
    /* The header in the source's line breaks: a CRLF source gets a CRLF
     * header (written to memory, then each "\n" as "\r\n"). */
    FILE *dest = out;
    char *hb = NULL;
    size_t hn = 0;
    if (crlf_text(w.b, w.n) && !(out = open_memstream(&hb, &hn))) {
        free(w.b);
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    wfmt(out, "# Tuned by isotune optimize from \"%q\".\n", iso_spec_name(sp));
    wfmt(out, "# The source as written, with each design variable's value replaced where\n"
              "# it stands, in the unit written there, with the fewest digits (15 to 17)\n"
              "# that give it back to 1e-15. Comments, units and structure are the\n"
              "# source's%s.\n"
              "# The design section is kept, a range: [lo, hi] rewritten to the same\n"
              "# bounds around the tuned values. Design:\n",
         renamed ? "; \" (tuned)\" ends the name" : ", the name as well");
    for (size_t k = 0; k < o->nv; k++) {
        const char *un = o->d->vars[k].unit;
        double uf = o->d->vars[k].unit_factor;
        (void)spec_units_var(sp, k, &un, &uf);
        char num[48];
        fmt_value(num, sizeof num, o->v[k], uf);
        wfmt(out, "#   %q = %s%s%s\n", o->d->vars[k].name, num, un[0] ? " " : "", un);
    }
    /* A constraint the problem added has no place in the source's text. */
    const design_desc *d0 = iso_spec_design(sp);
    for (size_t k = d0 ? d0->n_con : 0; k < o->d->n_con; k++)
        wfmt(out, "# Not in the constraints below: %s %s %.17g (SI), a constraint of the problem that wrote\n"
                  "# this spec; add it to re-optimize at this design.\n",
             o->d->con[k].qd->name, o->d->con[k].is_min ? ">=" : "<=", o->d->con[k].limit);
    if (out != dest) {
        int bad = fclose(out) != 0 || !hb;
        out = dest;
        for (size_t i = 0; !bad && i < hn; i++) {
            if (hb[i] == '\n') fputc('\r', out);
            fputc(hb[i], out);
        }
        free(hb);
        if (bad) {
            free(w.b);
            iso_fmt(p->msg, sizeof p->msg, "out of memory");
            return ISO_ERR_NOMEM;
        }
    }
    size_t wr = fwrite(w.b, 1, w.n, out);
    free(w.b);
    if (wr != w.n || ferror(out)) {
        iso_fmt(p->msg, sizeof p->msg, "write error");
        return ISO_ERR_IO;
    }
    return ISO_OK;
}

static iso_status full_write(iso_problem *p, const iso_design_view *o, FILE *out, const char *why)
{
    const iso_spec *sp = o->spec;
    const iso_case *c = o->cas;
    wunits u;
    u.imp = iso_spec_units(sp) == ISO_UNITS_IMPERIAL;
    u.L = u.imp ? ISO_FT : 1;
    u.F = u.imp ? ISO_LBF : 1;
    u.M = u.imp ? ISO_SLUG : 1;
    u.l = u.imp ? "ft" : "m";
    u.m = u.imp ? "slug" : "kg";
    u.f = u.imp ? "lbf" : "N";
    const double Kf = u.F / u.L, Cf = u.F / u.L;
    const char *ku = u.imp ? "lbf/ft" : "N/m", *cu = u.imp ? "lbf*s/ft" : "N*s/m";
    wfmt(out, "# Tuned by isotune optimize from \"%q\".\n", iso_spec_name(sp));
    wfmt(out, "# The design variables are applied; the design, objective and constraints\n"
                 "# sections of the source are not repeated. Values have 15 significant\n"
                 "# digits: `isotune solve` reproduces the optimizer's numbers to ~1e-15.\n");
    wfmt(out, "# The full form: the source's comments, units and structure are not kept,\n"
              "# because %q.\n", why);
    for (size_t k = 0; k < o->nv; k++)
        wfmt(out, "#   %q = %.17g %s\n", o->d->vars[k].name, o->v[k] / o->d->vars[k].unit_factor,
                o->d->vars[k].unit);
    wfmt(out, "isotune: 1\nname: \"%q (tuned)\"\nunits: %s\ngravity: ", iso_spec_name(sp),
            u.imp ? "imperial" : "si");
    wq(out, c->gravity / u.L, u.imp ? "ft/s^2" : "m/s^2");
    wfmt(out, "\nrotor: {blades: %d, speed: \"%.17g rpm\"", c->blades, c->rotor_omega * 60 / ISO_HZ);
    if (c->speed_range[1] > 0)
        wfmt(out, ", speed_range: [\"%.17g rpm\", \"%.17g rpm\"]", c->speed_range[0] * 60 / ISO_HZ,
                c->speed_range[1] * 60 / ISO_HZ);
    if (c->lag_omega > 0) wfmt(out, ", lag_frequency: \"%.17g Hz\"", c->lag_omega / ISO_HZ);
    wfmt(out, "}\nharmonics: [");
    for (size_t h = 0; h < c->n_harmonics; h++)
        wfmt(out, "%s\"%q\"", h ? ", " : "", c->harmonics[h].label);
    wfmt(out, "]\n");
    iso_body air;
    int pa = 0;
    if (iso_spec_aircraft_form(sp, &air, &pa)) {
        wbody(out, &u, "aircraft", &air, 1, pa);
        wbody(out, &u, "upper", &o->def->upper, 1, 0);
    } else {
        wbody(out, &u, "upper", &o->def->upper, 1, 0);
        wbody(out, &u, "lower", &o->def->lower, 1, 0);
    }
    wfmt(out, "hub: ");
    wvec(out, o->def->hub, u.L);
    wfmt(out, "\nresponse_point: ");
    wvec(out, o->def->response_point, u.L);
    wfmt(out, "\nisolators:\n");
    const iso_model *m = o->model;
    for (size_t e = 0; e < o->ne; e++) {
        const iso_element *el = iso_model_element(m, e);
        const iso_element *w = &o->el[e]; /* as designed (tune targets, not derived masses) */
        const char *type = el->kind == ISO_ELEMENT_SPRING ? "spring" : el->kind == ISO_ELEMENT_BAR ? "bar" : "dual_bar";
        wfmt(out, "  - type: %s\n    name: \"%q\"\n    dir: [%.17g, %.17g, %.17g]\n    at: ", type,
                el->name, el->dir[0], el->dir[1], el->dir[2]);
        wvec(out, el->point, u.L);
        wfmt(out, "\n    K: ");
        wq(out, el->k / Kf, ku);
        if (el->c > 0) {
            wfmt(out, "\n    C: ");
            wq(out, el->c / Cf, cu);
        }
        if (el->eta > 0) wfmt(out, "\n    eta: %.17g", el->eta);
        if (el->kind != ISO_ELEMENT_SPRING) {
            wfmt(out, "\n    rho: %.17g\n    j: %.17g", el->rho, el->j);
            if (el->kind == ISO_ELEMENT_DUAL_BAR && w->tune_omega2 > 0) {
                wfmt(out, "\n    notches: [\"%.17g Hz\", \"%.17g Hz\"]\n    M3: ",
                        w->tune_omega / ISO_HZ, w->tune_omega2 / ISO_HZ);
                wq(out, el->m3 / u.M, u.m);
                if (w->absorber_below) wfmt(out, "\n    absorber: below");
            } else if (w->tune_omega > 0) {
                wfmt(out, "\n    tune: \"%.17g Hz\"", w->tune_omega / ISO_HZ);
            } else {
                wfmt(out, "\n    mass: ");
                wq(out, el->mass / u.M, u.m);
            }
            if (el->kind == ISO_ELEMENT_DUAL_BAR) {
                wfmt(out, "\n    lambda: %.17g", el->lambda);
                if (!(w->tune_omega2 > 0)) {
                    wfmt(out, "\n    M3: ");
                    wq(out, el->m3 / u.M, u.m);
                    wfmt(out, "\n    K3: ");
                    wq(out, el->k3 / Kf, ku);
                }
                if (el->c3 > 0) {
                    wfmt(out, "\n    C3: ");
                    wq(out, el->c3 / Cf, cu);
                }
                if (el->eta3 > 0) wfmt(out, "\n    eta3: %.17g", el->eta3);
            }
            if (el->shares_mass_with >= 0)
                wfmt(out, "\n    shares_mass_with: \"%q\"", iso_model_element(m, (size_t)el->shares_mass_with)->name);
        }
        wfmt(out, "\n");
    }
    if (ferror(out)) {
        iso_fmt(p->msg, sizeof p->msg, "write error");
        return ISO_ERR_IO;
    }
    return ISO_OK;
}
