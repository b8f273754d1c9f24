/* The spec's `study:` section: settings of the trade studies (today
 * `pareto:`, read into the spec for iso_spec_pareto_settings). */
#include "quantity.h"
#include "spec_internal.h"

#include <math.h>
#include <string.h>

static const spec_key study_keys[] = {
    {"pareto", 0, "the Pareto front's settings {objectives, points, range, chain, reference, "
                  "repair_passes, chain_start}"},
};

static const spec_key pareto_keys[] = {
    {"objectives", 0, "[A, B]: A minimised, B swept by its limit"},
    {"points", 0, "the number of limits, 2..10000"},
    {"range", 0, "[lo, hi] of B, with units"},
    {"chain", 0, "points per warm-start chain, >= 1"},
    {"reference", 0, "[A, B], the hypervolume reference point, with units"},
    {"repair_passes", 0, "passes of the repair of dominated points, 0..100 (0: off)"},
    {"chain_start", 0, "where each chain starts: interpolate or nearest_anchor"},
};

/* The spec dimension of a quantity's values. */
static iso_dimension dim_of(const char *q)
{
    const iso_quantity *qd = iso_quantity_find(q);
    if (qd && qd->unit == QU_LENGTH) return SPEC_D_LEN;
    if (qd && qd->unit == QU_FORCE) return SPEC_D_FORCE;
    return SPEC_D_NONE;
}

static void pair(spec_ctx *c, ynode *v, const char *key, iso_dimension d0, iso_dimension d1, double out[2])
{
    size_t old = spec_path_push(c, key);
    if (v->type != YN_SEQ || v->n != 2) SPEC_FAIL(c, v, "expected [a, b], got %s", spec_type_name(v));
    out[0] = spec_quantity(c, v->items[0], d0);
    out[1] = spec_quantity(c, v->items[1], d1);
    spec_path_pop(c, old);
}

static void parse_pareto(spec_ctx *c, ynode *n, iso_pareto_settings *ps)
{
    spec_keys T = SPEC_KEYS(pareto_keys);
    spec_need_map(c, n, "the Pareto settings {objectives, points, range, chain, reference, repair_passes, "
                        "chain_start}");
    ynode *v;
    if ((v = spec_get(c, n, T, "objectives"))) {
        size_t old = spec_path_push(c, "objectives");
        if (v->type != YN_SEQ || v->n != 2) SPEC_FAIL(c, v, "expected [A, B] (two quantities)");
        for (int k = 0; k < 2; k++) {
            const char *q = spec_scalar(c, v->items[k], "a quantity");
            if (strlen(q) >= sizeof ps->objectives[k]) SPEC_FAIL(c, v->items[k], "name too long");
            iso_fmt(ps->objectives[k], sizeof ps->objectives[k], "%s", q);
        }
        spec_path_pop(c, old);
    }
    if ((v = spec_get(c, n, T, "points"))) SPEC_WITH_KEY(c, "points", ps->points = (int)spec_integer(c, v, 2, 10000));
    if ((v = spec_get(c, n, T, "chain"))) SPEC_WITH_KEY(c, "chain", ps->chain = (int)spec_integer(c, v, 1, 10000));
    if ((v = spec_get(c, n, T, "repair_passes")))
        SPEC_WITH_KEY(c, "repair_passes", ps->repair_passes = (int)spec_integer(c, v, 0, 100));
    if ((v = spec_get(c, n, T, "chain_start"))) {
        size_t old = spec_path_push(c, "chain_start");
        const char *t = spec_scalar(c, v, "interpolate or nearest_anchor");
        if (!strcmp(t, "interpolate"))
            ps->chain_start = ISO_PARETO_START_INTERPOLATE;
        else if (!strcmp(t, "nearest_anchor"))
            ps->chain_start = ISO_PARETO_START_NEAREST_ANCHOR;
        else
            SPEC_FAIL(c, v, "expected interpolate or nearest_anchor, got \"%s\"", t);
        spec_path_pop(c, old);
    }
    iso_dimension dA = dim_of(ps->objectives[0]), dB = dim_of(ps->objectives[1]);
    if ((v = spec_get(c, n, T, "range"))) {
        pair(c, v, "range", dB, dB, ps->range);
        if (!(ps->range[0] > 0 && ps->range[0] < ps->range[1]))
            SPEC_FAILK(c, v, "range", "expected 0 < lo < hi");
    }
    if ((v = spec_get(c, n, T, "reference"))) pair(c, v, "reference", dA, dB, ps->reference);
    char msg[512];
    if (iso_pareto_settings_validate(ps, msg, sizeof msg) != ISO_OK) spec_fail_setting(c, n, msg);
    spec_finish(c, n, T);
}

void spec_parse_study(spec_ctx *c, ynode *n)
{
    iso_spec *s = c->sp;
    spec_keys T = SPEC_KEYS(study_keys);
    spec_need_map(c, n, "a study section {pareto}");
    ynode *v;
    iso_pareto_settings_default(&s->pareto);
    s->pareto.opt = s->design.present ? s->design.opt : s->pareto.opt;
    if ((v = spec_get(c, n, T, "pareto"))) {
        SPEC_WITH_KEY(c, "pareto", parse_pareto(c, v, &s->pareto));
        s->has_pareto = 1;
    }
    spec_finish(c, n, T);
}

int iso_spec_pareto_settings(const iso_spec *s, iso_pareto_settings *out)
{
    if (!out) return 0;
    iso_pareto_settings_default(out);
    iso_spec_optimizer_settings(s, &out->opt);
    if (!s || !s->loaded || !s->has_pareto) return 0;
    iso_opt_settings opt = out->opt;
    *out = s->pareto;
    out->opt = opt;
    return 1;
}
