/* The ground-resonance inputs of a spec (docs/spec.md, "landing_gear" and
 * "rotor.blade"): the blade's lag spring and damper, read with the blade, and
 * the landing gear, a list of points on the lower body with ground springs
 * and dampers in x, y and z. The refusals that need both (at least 2 blades:
 * 2 by Floquet, 3 or more by Coleman; a blade and not only a lag frequency)
 * come after the whole spec. */
#include "spec_internal.h"
#include "spec_units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* N m/rad and N m s/rad: a moment, and a moment times time, per radian
 * (radians are plain numbers to the unit parser). */
static const iso_dimension D_LAG_K = {1, 2, -2}, D_LAG_C = {1, 2, -1};

void spec_resonance_reset(iso_spec *s)
{
    free(s->gear);
    s->gear = NULL;
    memset(&s->resonance, 0, sizeof s->resonance);
}

void spec_resonance_blade(spec_ctx *c, ynode *bl, const spec_keys *T, double m, double a, double b,
                          double I)
{
    iso_spec_resonance *r = &c->sp->resonance;
    r->present = 1;
    r->def.blades = c->sp->cas.blades;
    r->def.blade_mass = m;
    r->def.hinge_offset = a;
    r->def.cg_from_hinge = b;
    r->def.inertia = I;
    ynode *v;
    if ((v = spec_get(c, bl, *T, "lag_stiffness"))) {
        SPEC_WITH_KEY(c, "lag_stiffness", r->def.lag_stiffness = spec_nonneg(c, v, D_LAG_K));
        r->stiffness_given = 1;
    }
    if ((v = spec_get(c, bl, *T, "lag_damper"))) {
        SPEC_WITH_KEY(c, "lag_damper", r->def.lag_damping = spec_nonneg(c, v, D_LAG_C));
        r->damper_given = 1;
    }
}

static const spec_key gear_keys[] = {
    {"name", 0, "a name"},
    {"at", 1, "a point [x, y, z] on the lower body"},
    {"relative_to", 0, "a frame: datum, aircraft_cg, upper_cg or lower_cg"},
    {"Kx", 0, "the ground spring along x (a stiffness)"},
    {"Ky", 0, "the ground spring along y (a stiffness)"},
    {"Kz", 0, "the ground spring along z (a stiffness)"},
    {"Cx", 0, "the ground damper along x (a damping rate)"},
    {"Cy", 0, "the ground damper along y (a damping rate)"},
    {"Cz", 0, "the ground damper along z (a damping rate)"},
};

void spec_parse_landing_gear(spec_ctx *c, ynode *v)
{
    iso_spec *s = c->sp;
    if (v->type != YN_SEQ || v->n == 0)
        SPEC_FAIL(c, v, "expected a non-empty list of gear points {at, Kx, Ky, Kz, Cx, Cy, Cz}");
    if (v->n > 1000) SPEC_FAIL(c, v, "at most 1000 gear points (got %zu)", v->n);
    s->gear = iso_calloc(v->n, sizeof *s->gear);
    if (!s->gear) SPEC_NOMEM(c, v);
    spec_keys T = SPEC_KEYS(gear_keys);
    static const char *const kk[3] = {"Kx", "Ky", "Kz"}, *const ck[3] = {"Cx", "Cy", "Cz"};
    for (size_t i = 0; i < v->n; i++) {
        size_t o = spec_path_index(c, i);
        ynode *it = v->items[i], *x;
        iso_gear *g = &s->gear[i];
        spec_need_map(c, it, "a gear point {at, Kx, Ky, Kz, Cx, Cy, Cz}");
        if ((x = spec_get(c, it, T, "name"))) SPEC_WITH_KEY(c, "name", (void)spec_scalar(c, x, "a name"));
        spec_frame fr = SPEC_FR_DATUM;
        if ((x = spec_get(c, it, T, "relative_to"))) SPEC_WITH_KEY(c, "relative_to", fr = spec_parse_frame(c, x));
        x = spec_get(c, it, T, "at");
        SPEC_WITH_KEY(c, "at", spec_vec3(c, x, SPEC_D_LEN, g->point));
        double org[3];
        spec_frame_origin(c, fr, org);
        for (int k = 0; k < 3; k++) g->point[k] += org[k];
        double sum = 0;
        for (int k = 0; k < 3; k++) {
            if ((x = spec_get(c, it, T, kk[k]))) SPEC_WITH_KEY(c, kk[k], g->k[k] = spec_nonneg(c, x, SPEC_D_STIFF));
            if ((x = spec_get(c, it, T, ck[k]))) SPEC_WITH_KEY(c, ck[k], g->c[k] = spec_nonneg(c, x, SPEC_D_DAMP));
            sum += g->k[k] + g->c[k];
        }
        if (!(sum > 0)) SPEC_FAIL(c, it, "a gear point with no spring and no damper (give Kx, Ky, Kz, Cx, Cy or Cz)");
        spec_finish(c, it, T);
        spec_path_pop(c, o);
    }
    s->resonance.def.n_gear = v->n;
    s->resonance.def.gear = s->gear;
}

void spec_resonance_check(spec_ctx *c, ynode *root)
{
    iso_spec_resonance *r = &c->sp->resonance;
    ynode *gear = ymap_get(root, "landing_gear"), *rot = ymap_get(root, "rotor");
    ynode *bl = rot && rot->type == YN_MAP ? ymap_get(rot, "blade") : NULL;
    int asked = gear || r->damper_given || r->stiffness_given;
    if (!asked) return;
    if (!r->present) {
        /* only landing_gear can ask without a blade */
        ynode *lag = rot && rot->type == YN_MAP ? ymap_get(rot, "lag_frequency") : NULL;
        if (lag)
            SPEC_FAILK(c, lag, "rotor.lag_frequency",
                       "landing_gear asks for the ground-resonance analysis, which needs rotor.blade "
                       "{mass, hinge_offset, cg_from_hinge, inertia} instead: a lag frequency alone "
                       "gives neither the blade's first moment nor its inertia");
        SPEC_FAILK(c, gear, "landing_gear",
                   "the ground-resonance analysis needs rotor.blade {mass, hinge_offset, "
                   "cg_from_hinge, inertia} (the blade's first moment and inertia)");
    }
    if (c->sp->cas.blades < 2) {
        ynode *b = rot && rot->type == YN_MAP ? ymap_get(rot, "blades") : NULL;
        SPEC_FAILK(c, b ? b : bl, "rotor.blades",
                   "the ground-resonance inputs (%s) need at least 2 blades (got %d): a one-bladed rotor's "
                   "centrifugal force is an unbalanced rotating load, so the hub is not at rest in equilibrium",
                   gear ? "landing_gear" : r->damper_given ? "rotor.blade.lag_damper" : "rotor.blade.lag_stiffness",
                   c->sp->cas.blades);
    }
    /* The blades' mass is part of the upper body (only their motion relative
     * to the hub is added). The coupled mass matrix stays positive definite
     * down to an upper body of about N m_b (m_b b^2 / I) / 2, so dpotrf alone
     * let a model without its blades through (docs/resonance.md said it was
     * refused). */
    double mu = c->sp->def.upper.mass, nm = c->sp->cas.blades * r->def.blade_mass;
    if (mu < nm * (1 - 1e-12)) {
        ynode *vm = bl && bl->type == YN_MAP ? ymap_get(bl, "mass") : NULL;
        char q0[96], q1[96];
        SPEC_FAILK(c, vm ? vm : bl, "rotor.blade.mass",
                   "the blades (%d x mass = %s) are heavier than the upper body (%s), which must include them "
                   "(rotor + transmission)",
                   c->sp->cas.blades, spec_fmt_qty(c, SU_MASS, nm, q0, sizeof q0),
                   spec_fmt_qty(c, SU_MASS, mu, q1, sizeof q1));
    }
}

const iso_spec_resonance *iso_spec_resonance_section(const iso_spec *spec)
{
    return spec ? &spec->resonance : NULL;
}
