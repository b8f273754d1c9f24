/* The `published:` section of a spec: figures the file states about itself
 * (checked by iso_published_evaluate, published.c). */
#include "spec_internal.h"

#include <stdlib.h>
#include <string.h>

static const spec_key published_keys[] = {
    {"figure", 1, "tr_at_notch, bucket_width_fraction, tr_at or effectivity"},
    {"element", 0, "an element name (docs/spec.md, \"Element names\")"},
    {"notch", 0, "1 or 2"},
    {"at", 0, "a frequency, e.g. 8/rev"},
    {"direction", 0, "x, y, z, roll, pitch or yaw"},
    {"value", 0, "the published value (with tolerance)"},
    {"tolerance", 0, "a positive number (with value)"},
    {"min", 0, "a lower bound"},
    {"max", 0, "an upper bound"},
    {"source", 0, "text"},
};

void spec_parse_published(spec_ctx *c, ynode *list)
{
    iso_spec *s = c->sp;
    spec_keys T = SPEC_KEYS(published_keys);
    if (list->type != YN_SEQ) SPEC_FAIL(c, list, "expected a list of published figures");
    s->pub = iso_calloc(list->n ? list->n : 1, sizeof *s->pub);
    if (!s->pub) SPEC_NOMEM(c, list);
    for (size_t i = 0; i < list->n; i++) {
        size_t old = spec_path_index(c, i);
        ynode *it = list->items[i];
        spec_need_map(c, it, "a published figure {figure, value, tolerance | min | max}");
        iso_published *p = &s->pub[s->n_pub++];
        p->line = it->line;
        p->notch = 1;
        ynode *f = spec_get(c, it, T, "figure");
        const char *fig;
        SPEC_WITH_KEY(c, "figure", fig = spec_scalar(c, f, "a figure name"));
        static const char *const figs[] = {"tr_at_notch", "bucket_width_fraction", "tr_at",
                                           "effectivity"};
        int known = 0;
        for (size_t k = 0; k < 4; k++) known |= !strcmp(fig, figs[k]);
        if (!known)
            SPEC_FAILK(c, f, "figure",
                       "expected tr_at_notch, bucket_width_fraction, tr_at or effectivity, got "
                       "\"%s\"",
                       fig);
        iso_fmt(p->figure, sizeof p->figure, "%s", fig);
        ynode *v;
        if ((v = spec_get(c, it, T, "element")))
            SPEC_WITH_KEY(c, "element", iso_fmt(p->element, sizeof p->element, "%s",
                                                spec_scalar(c, v, "an element name")));
        if ((v = spec_get(c, it, T, "notch")))
            SPEC_WITH_KEY(c, "notch", p->notch = (int)spec_integer(c, v, 1, 2));
        if ((v = spec_get(c, it, T, "at")))
            SPEC_WITH_KEY(c, "at", p->at_omega = spec_rev_frequency(c, v, ISO_HZ, p->at_label,
                                                                    sizeof p->at_label));
        ynode *dn = spec_get(c, it, T, "direction");
        if (dn) {
            size_t o2 = spec_path_push(c, "direction");
            const char *d = spec_scalar(c, dn, "a direction");
            p->direction = -1;
            for (int k = 0; k < ISO_NDIR; k++)
                if (!strcmp(d, iso_direction_name(k))) p->direction = k;
            if (p->direction < 0)
                SPEC_FAIL(c, dn, "expected x, y, z, roll, pitch or yaw, got \"%s\"", d);
            spec_path_pop(c, o2);
        }
        if ((!strcmp(fig, "tr_at") || !strcmp(fig, "effectivity")) && !(p->at_omega > 0))
            (spec_missing_typo(c, it, T, "at"), SPEC_FAILK(c, it, "at", "missing required key \"at\" (a frequency, e.g. 8/rev)"));
        if (!strcmp(fig, "effectivity") && !dn)
            (spec_missing_typo(c, it, T, "direction"),
             SPEC_FAILK(c, it, "direction", "missing required key \"direction\""));
        ynode *val = spec_get(c, it, T, "value"), *mn = spec_get(c, it, T, "min"),
              *mx = spec_get(c, it, T, "max");
        if ((val != NULL) + (mn != NULL) + (mx != NULL) != 1)
            SPEC_FAILK(c, it, "value", "give exactly one of value (with tolerance), min or max");
        if (val) {
            p->kind = ISO_PUB_VALUE;
            SPEC_WITH_KEY(c, "value", p->value = spec_quantity(c, val, SPEC_D_NONE));
            ynode *tol = spec_get(c, it, T, "tolerance");
            if (!tol) spec_missing_typo(c, it, T, "tolerance");
            if (!tol)
                SPEC_FAILK(c, it, "tolerance", "missing required key \"tolerance\" (with value)");
            SPEC_WITH_KEY(c, "tolerance", p->tolerance = spec_positive(c, tol, SPEC_D_NONE));
        }
        if (mn) {
            p->kind = ISO_PUB_MIN;
            SPEC_WITH_KEY(c, "min", p->value = spec_quantity(c, mn, SPEC_D_NONE));
        }
        if (mx) {
            p->kind = ISO_PUB_MAX;
            SPEC_WITH_KEY(c, "max", p->value = spec_quantity(c, mx, SPEC_D_NONE));
        }
        if ((v = spec_get(c, it, T, "source")))
            SPEC_WITH_KEY(c, "source",
                          iso_fmt(p->source, sizeof p->source, "%s", spec_scalar(c, v, "text")));
        /* What the figure is of must exist: an unknown element, a spring, a
         * spec without a bar or a bench effectivity passed check and then
         * computed NaN in solve, without a location. */
        if (s->is_bench && !strcmp(fig, "effectivity"))
            SPEC_FAILK(c, f, "figure", "effectivity is a figure of an aircraft spec (a bench unit has TR figures)");
        if (!s->is_bench && strcmp(fig, "effectivity")) {
            ynode *en = spec_get(c, it, T, "element");
            long e = iso_element_find(s->el, s->n_el, p->element);
            if (e < 0 && p->element[0])
                SPEC_FAILK(c, en, "element", "no isolator element is named \"%s\"", p->element);
            if (e < 0) SPEC_FAILK(c, f, "figure", "%s needs a bar, and the spec has none", fig);
            if (s->el[e].kind == ISO_ELEMENT_SPRING)
                SPEC_FAILK(c, en ? en : f, en ? "element" : "figure", "\"%s\" is a spring: %s is a figure of a bar",
                           s->el[e].name, fig);
        }
        /* Keys that the figure does not read are refused, not ignored
         * (tr_at_notch with at: N/rev was labelled "at N/rev" and gave the
         * notch's TR). */
        int is_notch = !strcmp(fig, "tr_at_notch") || !strcmp(fig, "bucket_width_fraction");
        int is_eff = !strcmp(fig, "effectivity");
        static const struct {
            const char *key;
            int need; /* 1: notch figures, 2: tr_at and effectivity, 3: effectivity, 4: not effectivity */
        } keyuse[] = {{"notch", 1}, {"at", 2}, {"direction", 3}, {"element", 4}};
        for (size_t k = 0; k < sizeof keyuse / sizeof keyuse[0]; k++) {
            ynode *kn = ymap_get(it, keyuse[k].key);
            int ok = keyuse[k].need == 1 ? is_notch : keyuse[k].need == 2 ? !is_notch : keyuse[k].need == 3 ? is_eff : !is_eff;
            if (kn && !ok) SPEC_FAILK(c, kn, keyuse[k].key, "%s does not apply to %s", keyuse[k].key, fig);
        }
        /* A second notch needs a dual bar (notch 2 of a bar computed NaN in
         * solve, after check passed). */
        if (is_notch && p->notch == 2) {
            const iso_element *e = NULL;
            if (s->is_bench)
                e = &s->bench.unit;
            else {
                long ei = iso_element_find(s->el, s->n_el, p->element);
                if (ei >= 0) e = &s->el[ei];
            }
            if (e && e->kind != ISO_ELEMENT_DUAL_BAR)
                SPEC_FAILK(c, ymap_get(it, "notch"), "notch", "\"%s\" has one notch (a dual bar has two)", e->name);
        }
        spec_finish(c, it, T);
        spec_path_pop(c, old);
    }
}
