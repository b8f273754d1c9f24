/* iso_spec, design section: YAML spec (docs/spec.md) -> the design problem,
 * SI inside. Every error names file:line:col, the key path and what was
 * expected.
 *
 * The design section: design variables, objective, constraints, optimizer.
 * Quantities come from the table in quantity.c. The reader core is
 * spec_read.c; the other sections are spec_model.c, spec_bench.c and
 * spec_published.c (spec_internal.h). */
#include "spec_internal.h"
#include "spec_units.h"

#include <fnmatch.h>

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <stdint.h>
#include <string.h>


void spec_design_free(design_desc *d)
{
    for (size_t i = 0; i < d->n_vars; i++) free(d->vars[i].el);
    free(d->vars);
    free(d->obj);
    free(d->con);
    memset(d, 0, sizeof *d);
}

/* ------------------------------------------------------------------------ */
/* Design problem: design / objective / constraints / optimizer             */

/* A condition's model, as the objective builds it (objective.c,
 * variant_def: the lower body moved by cg_shift and loaded by lower_mass,
 * the reference aircraft rebuilt from the two bodies), must build, with its
 * figures in the magnitude range: refused here at the condition's key
 * (issue 10), not as an unlocated "model variant does not build" at set-up.
 * speed scales every harmonic: they stay in the range too. */
static void condition_check(spec_ctx *c, ynode *it, const iso_condition *k, ynode *mnode,
                            const char *mkey)
{
    const iso_spec *s = c->sp;
    ynode *sp = ymap_get(it, "speed");
    for (size_t h = 0; sp && h <= s->cas.n_harmonics; h++) {
        double w = k->speed_factor * (h ? s->cas.harmonics[h - 1].omega : s->cas.rotor_omega);
        if (!(w >= SPEC_MAG_MIN && w <= SPEC_MAG_MAX))
            SPEC_FAILK(c, sp, "speed", "%.6g times %s is %.6g rad/s: out of the range isotune accepts "
                       "(%g to %g rad/s)", k->speed_factor, h ? s->cas.harmonics[h - 1].label : "the rotor speed",
                       w, SPEC_MAG_MIN, SPEC_MAG_MAX);
    }
    ynode *cgs = ymap_get(it, "cg_shift");
    if (s->is_bench || (!cgs && !mnode)) return;
    iso_model_def md = s->def;
    md.elements = s->el;
    md.n_elements = s->n_el;
    iso_body *R = &md.upper, *F = &md.lower, *S = &md.reference;
    for (int a = 0; a < 3; a++) F->cg[a] += k->cg_shift[a];
    F->mass += k->lower_mass_change;
    /* m_S = m_R + m_F, c_S = (m_R c_R + m_F c_F) / m_S,
     * I_S = I_R + I_F + pa(m_R, c_R - c_S) + pa(m_F, c_F - c_S). */
    double dR[3], dF[3], pa[9] = {0};
    S->mass = R->mass + F->mass;
    for (int a = 0; a < 3; a++) {
        S->cg[a] = (R->mass * R->cg[a] + F->mass * F->cg[a]) / S->mass;
        dR[a] = R->cg[a] - S->cg[a];
        dF[a] = F->cg[a] - S->cg[a];
    }
    iso_parallel_axis_add(pa, R->mass, dR);
    iso_parallel_axis_add(pa, F->mass, dF);
    if (c->pa_diagonal) pa[1] = pa[2] = pa[3] = pa[5] = pa[6] = pa[7] = 0;
    for (int i = 0; i < 9; i++) S->inertia[i] = R->inertia[i] + F->inertia[i] + pa[i];
    int ok = iso_spd3(S->inertia) && iso_finite3(S->cg);
    for (int i = 0; i < 9 && ok; i++) ok = isfinite(S->inertia[i]) && fabs(S->inertia[i]) <= SPEC_MAG_MAX;
    char why[ISO_MSG_MAX / 2] = "";
    if (!ok) {
        double f;
        const char *u = spec_qty_unit(c, SU_INERTIA, &f);
        iso_fmt(why, sizeof why, "the aircraft inertia (parallel axes, xx=%.6g yy=%.6g zz=%.6g %s) is not "
                "positive definite within the range isotune accepts (up to %.6g %s)", S->inertia[0] / f,
                S->inertia[4] / f, S->inertia[8] / f, u, SPEC_MAG_MAX / f, u);
    }
    /* The isolators' lever arms to the moved lower cg (spec_model.c). */
    for (size_t e = 0; ok && e < md.n_elements; e++) {
        double d[3];
        for (int a = 0; a < 3; a++) d[a] = md.elements[e].point[a] - F->cg[a];
        double kr = md.elements[e].k * iso_dot3(d, d);
        if (!(kr <= SPEC_MAG_MAX)) {
            ok = 0;
            iso_fmt(why, sizeof why, "element %s's rotational stiffness about the moved lower cg, K |P - c|^2 = "
                    "%.6g, is above the range isotune accepts (up to %g)", md.elements[e].name, kr, SPEC_MAG_MAX);
        }
    }
    if (ok) {
        iso_model *m = iso_model_create();
        if (!m) SPEC_NOMEM(c, it);
        iso_status st = iso_model_build(m, &md);
        if (st == ISO_ERR_NOMEM) {
            iso_model_destroy(m);
            SPEC_NOMEM(c, it);
        }
        if (st != ISO_OK) {
            ok = 0;
            spec_si_text(c, iso_model_message(m), why, sizeof why); /* in the user's units */
        }
        iso_model_destroy(m);
    }
    if (ok) return;
    int blame_cg = cgs && (k->cg_shift[0] != 0 || k->cg_shift[1] != 0 || k->cg_shift[2] != 0);
    SPEC_FAILK(c, blame_cg ? cgs : mnode ? mnode : it, blame_cg ? "cg_shift" : mnode ? mkey : "name",
               "the condition's model does not build: %s", why);
}

static const struct {
    const char *name;
    dv_field f;
    iso_dimension d;
} dv_fields[] = {
    {"K", DV_K, {1, 0, -2}},   {"C", DV_C, {1, 0, -1}}, {"eta", DV_ETA, {0, 0, 0}},
    {"rho", DV_RHO, {0, 0, 0}}, {"j", DV_J, {0, 0, 0}}, {"mass", DV_MASS, {1, 0, 0}},
    {"tune", DV_TUNE, {0, 0, -1}}, {"x", DV_X, {0, 1, 0}}, {"y", DV_Y, {0, 1, 0}},
    {"z", DV_Z, {0, 1, 0}},     {"lambda", DV_LAMBDA, {0, 0, 0}}, {"M3", DV_M3, {1, 0, 0}},
    {"eta3", DV_ETA3, {0, 0, 0}},
};

/* Directions the design problem's excitation drives, as the solver decides
 * it: |h_d| (rotations times the reference radius of gyration r_g) above
 * excitation_tol times the largest, h_d the rigid compliance of the
 * reference body to the unit hub force that drives d (Fx: x, pitch;
 * Fy: y, roll, yaw; Fz: z). An effectivity E = (|h_d|/w^2)/|o| of an
 * undriven direction is 0/0 in every evaluation. Returns 0 when the model
 * does not build (its builder reports that, not the design reader). */
static int design_excited(const spec_ctx *c, int excited[ISO_NDIR], double ratio[ISO_NDIR])
{
    const iso_spec *s = c->sp;
    iso_model_def md = s->def;
    md.elements = s->el;
    md.n_elements = s->n_el;
    iso_model *m = iso_model_create();
    if (!m) return 0;
    if (iso_model_build(m, &md) != ISO_OK) {
        iso_model_destroy(m);
        return 0;
    }
    static const int lod[ISO_NDIR] = {0, 1, 2, 1, 0, 1};
    const iso_body *S = &md.reference;
    double rg = iso_body_gyration(S), hm[ISO_NDIR], big = 0;
    for (int d = 0; d < ISO_NDIR; d++) {
        double F[3] = {0, 0, 0}, Mo[3] = {0, 0, 0}, h[ISO_NDIR];
        F[lod[d]] = 1;
        iso_model_rigid_compliance(m, F, Mo, h);
        hm[d] = fabs(h[d]) * (d >= 3 ? rg : 1.0);
        if (hm[d] > big) big = hm[d];
    }
    iso_model_destroy(m);
    iso_analysis_settings as;
    iso_analysis_settings_default(&as);
    for (int d = 0; d < ISO_NDIR; d++) {
        excited[d] = hm[d] > as.excitation_tol * big;
        ratio[d] = big > 0 ? hm[d] / big : 0;
    }
    return 1;
}

/* Counted bars of a spec (the isolator weight and per-bar constraints):
 * bars and dual bars that do not share another's mass. */
static size_t design_bars(const iso_spec *s)
{
    size_t nb = 0;
    for (size_t e = 0; e < s->n_el; e++)
        if (s->el[e].kind != ISO_ELEMENT_SPRING && s->el[e].shares_mass_with < 0) nb++;
    return nb;
}

/* Notches of a bench unit (the rig's figures per notch). */
static int design_notches(const iso_spec *s) { return s->bench.unit.kind == ISO_ELEMENT_DUAL_BAR ? 2 : 1; }

/* Refuse an effectivity on an undriven direction at node n. */
static void design_need_excited(spec_ctx *c, const ynode *n, int dir)
{
    const design_desc *d = &c->sp->design;
    if (c->sp->is_bench || !d->exc_known || d->excited[dir]) return;
    SPEC_FAIL(c, n, "E_%s is not defined: the unit hub forces do not drive %s (its rigid response is "
         "%.3g of the largest; the 1968 convention drives x and pitch by Fx, y, roll and yaw by Fy, "
         "z by Fz)", iso_direction_name(dir), iso_direction_name(dir), d->exc_ratio[dir]);
}

/* Display unit of a design variable in the spec's system. */
static void dv_unit(const spec_ctx *c, dv_field f, char *unit, double *factor)
{
    int imp = c->sp->units == ISO_UNITS_IMPERIAL;
    const char *u = "";
    double k = 1;
    switch (f) {
    case DV_K: u = imp ? "lbf/ft" : "N/m"; k = imp ? ISO_SLUG : 1; break;
    case DV_C: u = imp ? "lbf*s/ft" : "N*s/m"; k = imp ? ISO_SLUG : 1; break;
    case DV_MASS: case DV_M3: u = imp ? "slug" : "kg"; k = imp ? ISO_SLUG : 1; break;
    case DV_TUNE: u = "Hz"; k = ISO_HZ; break;
    case DV_X: case DV_Y: case DV_Z: u = imp ? "ft" : "m"; k = imp ? ISO_FT : 1; break;
    default: break;
    }
    iso_fmt(unit, 16, "%s", u);
    *factor = k;
}

/* Current value of field f of element e (SI; coordinates raw). */
static double el_field(const iso_element *e, dv_field f)
{
    switch (f) {
    case DV_K: return e->k;
    case DV_C: return e->c;
    case DV_ETA: return e->eta;
    case DV_RHO: return e->rho;
    case DV_J: return e->j;
    case DV_MASS: return e->mass;
    case DV_TUNE: return e->tune_omega;
    case DV_X: return e->point[0];
    case DV_Y: return e->point[1];
    case DV_Z: return e->point[2];
    case DV_LAMBDA: return e->lambda;
    case DV_M3: return e->m3;
    case DV_ETA3: return e->eta3;
    default: return NAN;
    }
}

/* The keys of a design variable. */
#define DV_KEYS "name, field, elements, bounds, range, total, mirror, relative_to, j, scale"

static void design_variable(spec_ctx *c, ynode *it, design_var *v)
{
    iso_spec *s = c->sp;
    spec_need_map(c, it, "a design variable {name, field, elements, bounds | range}");
    v->line = it->line;
    v->col = it->col;
    ynode *nm = spec_req(c, it, "name");
    SPEC_WITH_KEY(c, "name", iso_fmt(v->name, sizeof v->name, "%s", spec_scalar(c, nm, "a name")));
    ynode *fn = spec_req(c, it, "field");
    const char *f;
    SPEC_WITH_KEY(c, "field", f = spec_scalar(c, fn, "a field name"));
    int fi = -1;
    for (size_t k = 0; k < sizeof dv_fields / sizeof dv_fields[0]; k++)
        if (!strcmp(f, dv_fields[k].name)) fi = (int)k;
    if (fi < 0)
        SPEC_FAILK(c, fn, "field", "expected K, C, eta, rho, j, mass, tune, x, y, z, lambda, M3 or eta3, got \"%s\"", f);
    v->field = dv_fields[fi].f;
    if (s->is_bench && (DV_IS_COORD(v->field) || v->field == DV_TUNE || v->field == DV_MASS))
        SPEC_FAILK(c, fn, "field", "a bench unit's %s is not a design field",
              v->field == DV_TUNE ? "tuning target" : v->field == DV_MASS ? "mass (it is tuned)" : "position");
    iso_dimension dim = dv_fields[fi].d;
    dv_unit(c, v->field, v->unit, &v->unit_factor);

    /* elements: one glob or a list of globs on element names */
    ynode *en = spec_req(c, it, "elements");
    {
        size_t old = spec_path_push(c, "elements");
        size_t np = en->type == YN_SEQ ? en->n : 1;
        if (en->type == YN_MAP || np == 0) SPEC_FAIL(c, en, "expected a name pattern or a list of them");
        v->el = calloc(s->n_el ? s->n_el : 1, sizeof *v->el);
        if (!v->el) spec_fail_at(c, en, ISO_ERR_NOMEM, "out of memory");
        for (size_t e = 0; e < s->n_el; e++)
            for (size_t k = 0; k < np; k++) {
                const char *pat = spec_scalar(c, en->type == YN_SEQ ? en->items[k] : en, "a name pattern");
                if (fnmatch(pat, s->el[e].name, 0) == 0) {
                    v->el[v->n_el++] = e;
                    break;
                }
            }
        if (v->n_el == 0) SPEC_FAIL(c, en, "no isolator element matches (names look like \"%s\")", s->n_el ? s->el[0].name : "");
        /* Every pattern of a list must select something: a misspelt one
         * (["DAVI-* vert", "DAVI-* latt"]) left the variable on the other
         * pattern's elements alone, and check said ok. */
        for (size_t k = 0; en->type == YN_SEQ && k < np; k++) {
            const char *pat = spec_scalar(c, en->items[k], "a name pattern");
            size_t e = 0;
            while (e < s->n_el && fnmatch(pat, s->el[e].name, 0) != 0) e++;
            if (e == s->n_el)
                SPEC_FAIL(c, en->items[k], "no isolator element matches \"%s\" (names look like \"%s\"): every "
                          "pattern of the list must select at least one element", pat, s->el[0].name);
        }
        spec_path_pop(c, old);
    }
    ynode *x;
    if ((x = ymap_get(it, "total"))) {
        size_t old = spec_path_push(c, "total");
        v->total = spec_bool(c, x);
        if (v->total && v->field != DV_K && v->field != DV_C) SPEC_FAIL(c, x, "total applies to K and C only");
        spec_path_pop(c, old);
    }
    if ((x = ymap_get(it, "mirror"))) {
        size_t old = spec_path_push(c, "mirror");
        v->mirror = spec_bool(c, x);
        if (v->mirror && !DV_IS_COORD(v->field)) SPEC_FAIL(c, x, "mirror applies to x, y and z only");
        spec_path_pop(c, old);
    }
    if ((x = ymap_get(it, "relative_to"))) {
        spec_frame fr;
        SPEC_WITH_KEY(c, "relative_to", fr = spec_parse_frame(c, x));
        if (!DV_IS_COORD(v->field)) SPEC_FAILK(c, x, "relative_to", "relative_to applies to x, y and z only");
        double o[3];
        spec_frame_origin(c, fr, o);
        v->origin = o[v->field - DV_X];
    }
    if ((x = ymap_get(it, "j"))) {
        size_t old = spec_path_push(c, "j");
        if (v->field != DV_RHO) SPEC_FAIL(c, x, "j: uniform links j = (1 - rho)^2/3 to a rho variable (this one is %s)", f);
        const char *jt = spec_scalar(c, x, "uniform");
        if (strcmp(jt, "uniform"))
            SPEC_FAIL(c, x, "expected uniform (j = (1 - rho)^2/3 follows rho), got \"%s\"", jt);
        v->j_uniform = 1;
        spec_path_pop(c, old);
    }
    if ((x = ymap_get(it, "scale"))) {
        size_t old = spec_path_push(c, "scale");
        const char *t = spec_scalar(c, x, "linear or log");
        if (!strcmp(t, "log")) v->log_scale = 1;
        else if (strcmp(t, "linear")) SPEC_FAIL(c, x, "expected linear or log");
        spec_path_pop(c, old);
    }
    /* Start value: every selected element must agree (a linked variable). */
    for (size_t k = 0; k < v->n_el; k++) {
        const iso_element *e = &s->el[v->el[k]];
        if ((v->field == DV_RHO || v->field == DV_J || v->field == DV_MASS || v->field == DV_TUNE) &&
            e->kind == ISO_ELEMENT_SPRING)
            SPEC_FAILK(c, en, "elements", "\"%s\" is a spring: %s applies to bars", e->name, f);
        if ((v->field == DV_LAMBDA || v->field == DV_M3 || v->field == DV_ETA3) &&
            e->kind != ISO_ELEMENT_DUAL_BAR)
            SPEC_FAILK(c, en, "elements", "\"%s\" is not a dual bar: %s applies to dual bars", e->name, f);
        if (v->field == DV_M3 && e->tune_omega2 > 0 && !(e->m3 > 0))
            SPEC_FAILK(c, en, "elements", "\"%s\" derives M3 from its notches (K3 given): design K3's bar instead", e->name);
        /* A dual bar tuned by its notches keeps them on their targets for
         * every design (objective.c, dual_tune_partials and _k3: the closed
         * form with M3 or K3 given); the targets are not design fields. */
        if (v->field == DV_TUNE && e->kind == ISO_ELEMENT_DUAL_BAR)
            SPEC_FAILK(c, en, "elements", "\"%s\" is a dual bar: its notches are fixed targets, not design fields "
                       "(tune applies to single-frequency bars)", e->name);
        if (v->field == DV_TUNE && !(e->tune_omega > 0))
            SPEC_FAILK(c, en, "elements", "\"%s\" is not tuned (give it tune:) so it has no tuning target", e->name);
        if (v->field == DV_MASS && e->tune_omega > 0)
            SPEC_FAILK(c, en, "elements", "\"%s\" is tuned: its mass follows the tuning rule; design its tune target", e->name);
        double val = el_field(e, v->field);
        if (DV_IS_COORD(v->field)) {
            val -= v->origin;
            if (v->mirror) val = fabs(val);
        }
        if (v->total) val *= (double)v->n_el;
        if (k == 0) v->v0 = val;
        else if (fabs(val - v->v0) > 1e-9 * fmax(fabs(val), fabs(v->v0)) + 1e-12) {
            /* In the user's unit of the field's kind; a plain or a tune value as it was. */
            su_kind q = v->field == DV_K ? SU_STIFF : v->field == DV_C ? SU_DAMP
                        : v->field == DV_MASS || v->field == DV_M3 ? SU_MASS
                        : DV_IS_COORD(v->field) ? SU_LEN : SU_NKIND;
            char b[2][64];
            SPEC_FAILK(c, en, "elements", "the selected elements start with different %s (%s and %s): a "
                  "linked variable needs one start value", f, spec_fmt_qty(c, q, v->v0, b[0], sizeof b[0]),
                  spec_fmt_qty(c, q, val, b[1], sizeof b[1]));
        }
    }
    /* A coordinate along the line of action of every selected element
     * moves none of them: G(P, e) = [e, P x e] is the same for P + t e, so
     * no matrix, weight or deflection of the model depends on it (z of the
     * vertical bars alone was accepted, and optimize could only report it
     * flat after the run). */
    if (DV_IS_COORD(v->field)) {
        int a = (int)(v->field - DV_X), along = 1;
        for (size_t k = 0; k < v->n_el && along; k++) {
            const double *d = s->el[v->el[k]].dir;
            double nd = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            along = nd > 0 && fabs(d[a]) >= nd * (1 - 1e-12);
        }
        if (along)
            SPEC_FAILK(c, fn, "field", "every selected element acts along %s (e.g. \"%s\"): moving it along its own "
                       "line of action changes nothing in the model, so %s would have no effect; select elements "
                       "across that axis or design another coordinate", f, s->el[v->el[0]].name, f);
    }
    ynode *b = ymap_get(it, "bounds"), *r = ymap_get(it, "range");
    if (!b && !r) {
        spec_missing_typo_list(c, it, DV_KEYS, "bounds");
        spec_missing_typo_list(c, it, DV_KEYS, "range");
    }
    if ((b != NULL) == (r != NULL)) SPEC_FAILK(c, it, "bounds", "give bounds [lo, hi] or range [factor_lo, factor_hi]");
    {
        ynode *bn = b ? b : r;
        size_t old = spec_path_push(c, b ? "bounds" : "range");
        if (bn->type != YN_SEQ || bn->n != 2) SPEC_FAIL(c, bn, "expected [low, high]");
        double fb = v->field == DV_TUNE ? ISO_HZ : spec_bare(c, dim);
        /* A tuning target's bounds read as the tune: key does: a harmonic
         * ("0.9N/rev", "4/rev") too, not only a frequency. */
        double lo = !b ? spec_quantity(c, bn->items[0], SPEC_D_NONE)
                    : v->field == DV_TUNE ? spec_rev_frequency(c, bn->items[0], fb, NULL, 0)
                                          : spec_quantity_f(c, bn->items[0], dim, fb);
        double hi = !b ? spec_quantity(c, bn->items[1], SPEC_D_NONE)
                    : v->field == DV_TUNE ? spec_rev_frequency(c, bn->items[1], fb, NULL, 0)
                                          : spec_quantity_f(c, bn->items[1], dim, fb);
        if (r) {
            if (!(lo > 0) || !(hi >= lo)) SPEC_FAIL(c, bn, "range factors must satisfy 0 < low <= high");
            /* Factors of a start of 0 give [0, 0]: the variable was silently
             * fixed (x of isolators on the centre line, range [0.5, 2]:
             * "fixed: equal bounds", and optimize reported infeasible). */
            if (v->v0 == 0 && hi > lo)
                SPEC_FAIL(c, bn, "range factors multiply the start value, which is 0%s%s%s: [%g, %g] would "
                          "fix %s at 0; give bounds: [low, high] instead", DV_IS_COORD(v->field) ? " " : "",
                          DV_IS_COORD(v->field) ? v->unit : "",
                          DV_IS_COORD(v->field) && v->origin != 0 ? " in its relative_to frame" : "", lo, hi, f);
            double a = lo * v->v0, bb = hi * v->v0;
            lo = fmin(a, bb);
            hi = fmax(a, bb);
        }
        if (!(hi >= lo)) SPEC_FAIL(c, bn, "expected low <= high");
        /* mirror: the value is each element's distance from the frame's
         * origin, on the side it starts on. A negative value put every
         * element on the other side (bounds [-1, 2] ft: the optimum -0.154 ft
         * moved DAVI-1 from x = -1 ft to +0.154 ft and was reported as a
         * distance). Range factors (> 0) of a distance are never negative. */
        if (v->mirror && lo < 0) {
            char b0[64];
            SPEC_FAIL(c, bn, "the lower bound is %s: with mirror: true the value is a distance (each element "
                      "keeps the side it starts on), so the bounds must be 0 or more",
                      spec_fmt_qty(c, SU_LEN, lo, b0, sizeof b0));
        }
        /* Bounds inside the field's own range (docs/spec.md, the isolator
         * fields): a K down to -1000 lbf/ft passed check and then failed
         * 305 evaluations of optimize ("spring rate K must be positive"). */
        {
            int pos = v->field == DV_K || v->field == DV_MASS || v->field == DV_TUNE || v->field == DV_M3;
            int nonneg = v->field == DV_C || v->field == DV_ETA || v->field == DV_J || v->field == DV_ETA3;
            if ((pos && !(lo > 0)) || (nonneg && !(lo >= 0))) {
                char b0[64];
                su_kind q = v->field == DV_K ? SU_STIFF : v->field == DV_C ? SU_DAMP
                            : v->field == DV_MASS || v->field == DV_M3 ? SU_MASS : SU_NKIND;
                const char *shown = q == SU_NKIND ? (iso_fmt(b0, sizeof b0, "%g", v->field == DV_TUNE ? lo / ISO_HZ : lo), b0)
                                                  : spec_fmt_qty(c, q, lo, b0, sizeof b0);
                SPEC_FAIL(c, bn, "the lower bound of %s is %s%s: %s must be %s", f, shown,
                          v->field == DV_TUNE ? " Hz" : "", f, pos ? "positive" : "zero or more");
            }
        }
        /* Bounds the optimizer can work in (issue 10). A variable is scaled to
         * x in [0, 1]: v = lo + x (hi - lo), or v = lo (hi/lo)^x with scale: log.
         * The bounds themselves (a range multiplies the start) must stay within
         * the magnitudes of every input, the width and log(hi/lo) finite, and
         * a linear width at most 1e9 times the start value: wider, one step of
         * x in double precision (2.2e-16 (hi - lo)) is a visible part of the
         * start, which moved silently (bounds [-1e59, 1e59] on a z of -1 ft
         * started the optimizer at 0 and reported infeasible). */
        if (!(fabs(lo) <= SPEC_MAG_MAX && fabs(hi) <= SPEC_MAG_MAX) ||
            (lo != 0 && fabs(lo) < SPEC_MAG_MIN) || (hi != 0 && fabs(hi) < SPEC_MAG_MIN))
            SPEC_FAIL(c, bn, "the bounds are [%.6g, %.6g] in SI units: out of the range isotune accepts "
                      "(0, or a magnitude from %g to %g)", lo, hi, SPEC_MAG_MIN, SPEC_MAG_MAX);
        double width = hi - lo;
        if (!isfinite(width))
            SPEC_FAIL(c, bn, "the width of the bounds, %.6g - %.6g, overflows", hi, lo);
        if (v->log_scale && lo > 0 && !isfinite(log(hi / lo)))
            SPEC_FAIL(c, bn, "scale: log: log(high/low) of [%.6g, %.6g] is not finite", lo, hi);
        /* A coordinate within a nanometre of its origin is at the origin
         * (a symmetric optimum that a tuned spec writes as 7e-14 ft): the
         * start is then resolved to far below anything physical, as a 0 is.
         * The tuned-spec writer compares coordinates to 1e-12 m as well. */
        int at_origin = (v->field == DV_X || v->field == DV_Y || v->field == DV_Z) && fabs(v->v0) <= 1e-9;
        if (!v->log_scale && v->v0 != 0 && !at_origin && width > 1e9 * fabs(v->v0))
            SPEC_FAIL(c, bn, "the bounds are %.3g times wider than the start value %.6g%s%s: the optimizer "
                      "scales the variable to [0, 1] and could not resolve the start; narrow them%s",
                      width / fabs(v->v0), v->v0 / v->unit_factor, v->unit[0] ? " " : "", v->unit,
                      lo > 0 ? " or give scale: log" : "");
        if (!(v->v0 >= lo - 1e-12 * fabs(lo)) || !(v->v0 <= hi + 1e-12 * fabs(hi)))
            SPEC_FAIL(c, bn, "the start value %g%s%s lies outside [%g, %g]", v->v0 / v->unit_factor, v->unit[0] ? " " : "", v->unit,
                 lo / v->unit_factor, hi / v->unit_factor);
        v->v0 = fmin(fmax(v->v0, lo), hi);
        if (v->log_scale && !(lo > 0)) SPEC_FAIL(c, bn, "scale: log needs positive bounds");
        v->lo = lo;
        v->hi = hi;
        spec_path_pop(c, old);
    }
    spec_finish_map_list(c, it, DV_KEYS);
    /* A bar and the bar that shares its tuning mass (the two bars of a
     * davi2d) are one physical mass at one point: a variable that moves the
     * mass (M, R/r, j, the tuning target, or K of a tuned bar) or the point
     * of one of them moves the other too. Selecting only one would give the
     * two bars different masses, of which the isolator weight counts one. */
    unsigned char *sel = spec_el_marks(c, en);
    long *sharer = c->el_sharer; /* element -> the later bar that shares its mass, or -1 */
    for (size_t k = 0; k < v->n_el; k++) sel[v->el[k]] = 1;
    for (size_t k = 0; k < v->n_el; k++) {
        const iso_element *e = &s->el[v->el[k]];
        int moves = v->field == DV_RHO || v->field == DV_J || v->field == DV_MASS || v->field == DV_TUNE ||
                    DV_IS_COORD(v->field) || (v->field == DV_K && e->tune_omega > 0);
        if (!moves || e->kind == ISO_ELEMENT_SPRING) continue;
        long partner[2] = {e->shares_mass_with, sharer[v->el[k]]};
        for (int q = 0; q < 2; q++)
            if (partner[q] >= 0 && !sel[partner[q]])
                SPEC_FAILK(c, en, "elements", "\"%s\" shares its tuning mass with \"%s\", which is not selected: "
                           "%s of one of them must move the other too (select both)", e->name,
                           s->el[partner[q]].name, f);
    }
    for (size_t k = 0; k < v->n_el; k++) sel[v->el[k]] = 0;
}

/* The context's per-element marks (all 0 on return; the callers clear what
 * they set) and its sharer table, allocated on first use. */
unsigned char *spec_el_marks(spec_ctx *c, const ynode *at)
{
    iso_spec *s = c->sp;
    if (!c->el_mark) {
        size_t n = s->n_el ? s->n_el : 1;
        c->el_mark = calloc(n, 1);
        c->el_sharer = malloc(n * sizeof *c->el_sharer);
        if (!c->el_mark || !c->el_sharer) SPEC_NOMEM(c, at);
        for (size_t e = 0; e < n; e++) c->el_sharer[e] = -1;
        for (size_t e = 0; e < s->n_el; e++)
            if (s->el[e].shares_mass_with >= 0) c->el_sharer[s->el[e].shares_mass_with] = (long)e;
    }
    return c->el_mark;
}

static int parse_dir_name(const char *d)
{
    for (int k = 0; k < ISO_NDIR; k++)
        if (!strcmp(d, iso_direction_name(k))) return k;
    return -1;
}

static design_item *grow_items(spec_ctx *c, design_item **arr, size_t *n, size_t *cap, const ynode *at)
{
    if (*n == *cap) {
        size_t nc = *cap ? 2 * *cap : 16;
        design_item *na = realloc(*arr, nc * sizeof *na);
        if (!na) spec_fail_at(c, at, ISO_ERR_NOMEM, "out of memory");
        *arr = na;
        *cap = nc;
    }
    design_item *it = &(*arr)[(*n)++];
    memset(it, 0, sizeof *it);
    it->line = at->line;
    it->col = at->col;
    iso_fmt(it->key, sizeof it->key, "%s", c->path);
    return it;
}

/* The spec dimension of a quantity's limit (quantity.h's unit). */
static iso_dimension qty_dim(const iso_quantity *qd)
{
    return qd->unit == QU_LENGTH ? SPEC_D_LEN : qd->unit == QU_FORCE ? SPEC_D_FORCE : SPEC_D_NONE;
}

/* design.conditions: a list of named operating conditions {name, speed,
 * lower_mass | lower_mass_fraction, cg_shift, weight} (design.h: how each
 * varies the model). speed is a fraction of the rotor speed (default 1);
 * lower_mass a mass added to the lower body (negative: burnt fuel);
 * lower_mass_fraction the same as a fraction of the lower body's mass;
 * cg_shift [dx, dy, dz] a length vector; weight > 0 (default 1). */
static void design_conditions(spec_ctx *c, ynode *list, design_desc *d)
{
    if (list->type != YN_SEQ || list->n == 0) SPEC_FAIL(c, list, "expected a non-empty list of conditions");
    if (list->n > ISO_MAX_CONDITIONS) SPEC_FAIL(c, list, "at most %d conditions", ISO_MAX_CONDITIONS);
    double m_F = c->sp->def.lower.mass;
    for (size_t i = 0; i < list->n; i++) {
        size_t old = spec_path_index(c, i);
        ynode *it = list->items[i];
        spec_need_map(c, it, "a condition {name, speed, lower_mass | lower_mass_fraction, cg_shift, weight}");
        iso_condition *k = &d->conds[d->n_conds];
        memset(k, 0, sizeof *k);
        k->line = it->line;
        k->col = it->col;
        k->speed_factor = 1;
        k->weight = 1;
        ynode *v = spec_req(c, it, "name");
        SPEC_WITH_KEY(c, "name", iso_fmt(k->name, sizeof k->name, "%s", spec_scalar(c, v, "a name")));
        if (!k->name[0] || !strcmp(k->name, "all")) SPEC_FAILK(c, v, "name", "a condition needs a name other than \"all\"");
        for (size_t j = 0; j < d->n_conds; j++)
            if (!strcmp(d->conds[j].name, k->name)) SPEC_FAILK(c, v, "name", "duplicate condition name \"%s\"", k->name);
        if ((v = ymap_get(it, "speed"))) SPEC_WITH_KEY(c, "speed", k->speed_factor = spec_positive(c, v, SPEC_D_NONE));
        ynode *lm = ymap_get(it, "lower_mass"), *lf = ymap_get(it, "lower_mass_fraction");
        if (lm && lf) SPEC_FAILK(c, lf, "lower_mass_fraction", "give lower_mass or lower_mass_fraction, not both");
        if (lm) SPEC_WITH_KEY(c, "lower_mass", k->lower_mass_change = spec_quantity(c, lm, SPEC_D_MASS));
        if (lf) SPEC_WITH_KEY(c, "lower_mass_fraction", k->lower_mass_change = spec_quantity(c, lf, SPEC_D_NONE) * m_F);
        if (!isfinite(k->lower_mass_change) || !(m_F + k->lower_mass_change > 0)) {
            double f;
            const char *u = spec_qty_unit(c, SU_MASS, &f);
            SPEC_FAILK(c, lm ? lm : lf, lm ? "lower_mass" : "lower_mass_fraction",
                       "the lower body's mass must stay positive (%g %s %+g %s)", m_F / f, u,
                       k->lower_mass_change / f, u);
        }
        if ((v = ymap_get(it, "cg_shift"))) {
            size_t o2 = spec_path_push(c, "cg_shift");
            if (v->type != YN_SEQ || v->n != 3) SPEC_FAIL(c, v, "expected [dx, dy, dz] (lengths)");
            for (int a = 0; a < 3; a++) {
                k->cg_shift[a] = spec_quantity_f(c, v->items[a], SPEC_D_LEN, spec_bare(c, SPEC_D_LEN));
                if (!isfinite(k->cg_shift[a])) SPEC_FAIL(c, v->items[a], "expected a finite length");
            }
            spec_path_pop(c, o2);
        }
        if ((v = ymap_get(it, "weight"))) SPEC_WITH_KEY(c, "weight", k->weight = spec_positive(c, v, SPEC_D_NONE));
        condition_check(c, it, k, lm ? lm : lf, lm ? "lower_mass" : "lower_mass_fraction");
        spec_finish_map_list(c, it, "name, speed, lower_mass, lower_mass_fraction, cg_shift, weight");
        d->n_conds++;
        spec_path_pop(c, old);
    }
}

/* An item's over: all | name | [names], and aggregate: worst | weighted. */
static void item_over(spec_ctx *c, ynode *it, design_item *o)
{
    const design_desc *d = &c->sp->design;
    ynode *ov = ymap_get(it, "over"), *ag = ymap_get(it, "aggregate");
    o->aggregate = COND_WORST;
    if (ag) {
        size_t old = spec_path_push(c, "aggregate");
        const char *t = spec_scalar(c, ag, "worst or weighted");
        if (!strcmp(t, "weighted")) o->aggregate = COND_WEIGHTED;
        else if (strcmp(t, "worst")) SPEC_FAIL(c, ag, "expected worst or weighted, got \"%s\"", t);
        if (!ov) SPEC_FAIL(c, ag, "aggregate needs over: (the conditions)");
        spec_path_pop(c, old);
    }
    if (!ov) return;
    size_t old = spec_path_push(c, "over");
    if (!d->n_conds) SPEC_FAIL(c, ov, "over needs design.conditions");
    size_t n = ov->type == YN_SEQ ? ov->n : 1;
    if (ov->type == YN_MAP || n == 0) SPEC_FAIL(c, ov, "expected all, a condition name or a list of them");
    for (size_t i = 0; i < n; i++) {
        ynode *e = ov->type == YN_SEQ ? ov->items[i] : ov;
        const char *nm = spec_scalar(c, e, "a condition name");
        if (!strcmp(nm, "all") && ov->type != YN_SEQ) {
            o->over = d->n_conds >= 32 ? 0xffffffffu : (1u << d->n_conds) - 1;
            break;
        }
        size_t j = 0;
        while (j < d->n_conds && strcmp(d->conds[j].name, nm)) j++;
        if (j == d->n_conds) SPEC_FAIL(c, e, "no condition is named \"%s\"", nm);
        o->over |= 1u << j;
    }
    spec_path_pop(c, old);
}

/* Constraints: a list of {quantity, ...} items read by the quantity table:
 * its forms, its sense (min or max), the dimension of the limit and the
 * keys it takes. Items with at and directions expand per harmonic and
 * direction. */
static void design_constraints(spec_ctx *c, ynode *list, design_desc *d)
{
    if (list->type != YN_SEQ) SPEC_FAIL(c, list, "expected a list of constraints");
    size_t cap = 0;
    for (size_t i = 0; i < list->n; i++) {
        size_t old = spec_path_index(c, i);
        ynode *it = list->items[i];
        spec_need_map(c, it, "a constraint {quantity, min | max, ...}");
        ynode *qn = spec_req(c, it, "quantity");
        const char *q;
        SPEC_WITH_KEY(c, "quantity", q = spec_scalar(c, qn, "a quantity"));
        ynode *mn = ymap_get(it, "min"), *mx = ymap_get(it, "max");
        if (mn && mx) SPEC_FAILK(c, it, "min", "give min or max, not both");
        if (!mn && !mx) {
            /* Name what was written instead (limit:, upper:, ...). */
            char keys[256];
            size_t len = 0;
            keys[0] = 0;
            for (size_t k = 0; k < it->n && len + 1 < sizeof keys; k++) {
                const ynode *kn = it->items[2 * k];
                if (kn->type != YN_SCALAR || !strcmp(kn->str, "quantity")) continue;
                iso_fmt(keys + len, sizeof keys - len, "%s\"%s\"", len ? ", " : "", kn->str);
                len += strlen(keys + len);
            }
            if (len)
                SPEC_FAILK(c, it, "min", "give min or max (the limit's key; this constraint has %s)", keys);
            SPEC_FAILK(c, it, "min", "give min or max");
        }
        ynode *lim = mn ? mn : mx;
        const char *limkey = mn ? "min" : "max";
        const iso_quantity *qd = iso_quantity_find(q);
        if (!qd || !qd->con_forms) {
            char names[512];
            iso_quantity_names(1, names, sizeof names);
            SPEC_FAILK(c, qn, "quantity", "expected %s, got \"%s\"", names, q);
        }
        if (c->sp->is_bench && !(qd->con_forms & QF_BENCH))
            SPEC_FAILK(c, qn, "quantity", "\"%s\" is not a figure of a bench rig (isolator_weight, bucket_width "
                  "or tr_at_notch)", q);
        if (!c->sp->is_bench && !(qd->con_forms & QF_AIRCRAFT))
            SPEC_FAILK(c, qn, "quantity", "%s constraints belong to bench specs", q);
        unsigned keys = qd->keys;
        if (iso_quantity_lower(qd) && !mn)
            SPEC_FAILK(c, mx, "max", "%s constraints are lower bounds (min%s)", q,
                  keys & QK_OF_RATIO ? ": a ratio to `of`" : keys & QK_OF ? ": a fraction of `of`" : "");
        if (!iso_quantity_lower(qd) && !mx) SPEC_FAILK(c, mn, "min", "%s constraints are upper bounds (max)", q);
        if ((keys & QK_PIVOT) && !(d->pivot_spacing > 0))
            SPEC_FAILK(c, it, "quantity", "%s needs design.pivot_spacing", q);
        if ((keys & QK_BARS) && !design_bars(c->sp)) SPEC_FAILK(c, qn, "quantity", "%s: the model has no bars", q);
        double L;
        SPEC_WITH_KEY(c, limkey, L = spec_positive(c, lim, qty_dim(qd)));
        if ((keys & QK_BELOW_HALF) && !(L < 0.5))
            SPEC_FAILK(c, lim, limkey, "must be below 0.5 (half-way between multiples)");
        if (keys & QK_AT_DIRECTION) {
            ynode *at = spec_req(c, it, "at"), *ds = spec_req(c, it, "directions");
            size_t na = at->type == YN_SEQ ? at->n : 1, nd = ds->type == YN_SEQ ? ds->n : 1;
            for (size_t a = 0; a < na; a++)
                for (size_t k = 0; k < nd; k++) {
                    design_item *ci = grow_items(c, &d->con, &d->n_con, &cap, it);
                    ci->qd = qd;
                    ci->limit = L;
                    ci->is_min = 1;
                    size_t o2 = spec_path_push(c, "at");
                    ci->omega = spec_rev_frequency(c, at->type == YN_SEQ ? at->items[a] : at, ISO_HZ,
                                              ci->label, sizeof ci->label);
                    spec_path_pop(c, o2);
                    o2 = spec_path_push(c, "directions");
                    ynode *dn = ds->type == YN_SEQ ? ds->items[k] : ds;
                    ci->dir = parse_dir_name(spec_scalar(c, dn, "a direction"));
                    if (ci->dir < 0) SPEC_FAIL(c, dn, "expected x, y, z, roll, pitch or yaw");
                    design_need_excited(c, dn, ci->dir);
                    spec_path_pop(c, o2);
                    item_over(c, it, ci);
                }
            spec_finish_map_list(c, it, "quantity, at, directions, min, over, aggregate");
            spec_path_pop(c, old);
            continue;
        }
        design_item *ci = grow_items(c, &d->con, &d->n_con, &cap, it);
        ci->qd = qd;
        ci->is_min = iso_quantity_lower(qd);
        ci->limit = L;
        if (keys & QK_OF) {
            ynode *of = spec_req(c, it, "of");
            double w;
            SPEC_WITH_KEY(c, "of", w = spec_rev_frequency(c, of, ISO_HZ, ci->label, sizeof ci->label));
            ci->omega = w;
            if (keys & QK_OF_RATIO) ci->limit = L * w; /* rad/s */
        }
        if (keys & QK_LOAD_FACTOR) {
            ynode *lf = spec_req(c, it, "load_factor");
            SPEC_WITH_KEY(c, "load_factor", ci->load_factor = spec_positive(c, lf, SPEC_D_NONE));
        }
        if (keys & QK_GUST) {
            /* travel: load_factor (static part, default 1), gust (g) and duration (s) of the pulse */
            ynode *v;
            ci->load_factor = 1;
            if ((v = ymap_get(it, "load_factor"))) SPEC_WITH_KEY(c, "load_factor", ci->load_factor = spec_nonneg(c, v, SPEC_D_NONE));
            v = spec_req(c, it, "gust");
            SPEC_WITH_KEY(c, "gust", ci->gust = spec_nonneg(c, v, SPEC_D_NONE));
            /* The pulse's length matters only with a pulse: gust: 0 takes
             * none (0: no pulse; the static part alone). */
            ci->duration = 0;
            if (ci->gust != 0 || (v = ymap_get(it, "duration"))) {
                v = spec_req(c, it, "duration");
                SPEC_WITH_KEY(c, "duration", ci->duration = spec_positive(c, v, (iso_dimension){0, 0, 1}));
            }
        }
        if (keys & QK_LAG) {
            /* instability_margin: the blade lag frequency per rev (the rotor's
             * lag_frequency or blade when given, which is what solve's
             * mechanical_instability uses; else 0.200, the 1968 uniform blade
             * with a 3.5 % hinge offset) and the top of the operating range per
             * rev (the rotor's speed_range, else 1) */
            ynode *v;
            const iso_case *cs = &c->sp->cas;
            ci->lag_per_rev = cs->lag_omega > 0 ? cs->lag_omega / cs->rotor_omega : ISO_LAG_PER_REV_DEFAULT;
            ci->range_top = cs->speed_range[1] > 0 ? cs->speed_range[1] / cs->rotor_omega : 1.0;
            if ((v = ymap_get(it, "lag_per_rev"))) SPEC_WITH_KEY(c, "lag_per_rev", ci->lag_per_rev = spec_nonneg(c, v, SPEC_D_NONE));
            if ((v = ymap_get(it, "range_top"))) SPEC_WITH_KEY(c, "range_top", ci->range_top = spec_positive(c, v, SPEC_D_NONE));
        }
        item_over(c, it, ci);
        if (keys & QK_NOTCH) {
            ynode *nt = ymap_get(it, "notch");
            if (nt) SPEC_WITH_KEY(c, "notch", ci->notch = (int)spec_integer(c, nt, 1, 2));
            if (ci->notch > design_notches(c->sp))
                SPEC_FAILK(c, nt, "notch", "the unit has %d notch%s", design_notches(c->sp), design_notches(c->sp) > 1 ? "es" : "");
        }
        spec_finish_map_list(c, it, "quantity, min, max, of, load_factor, notch, gust, duration, lag_per_rev, "
                             "range_top, over, aggregate");
        spec_path_pop(c, old);
    }
}

static void objective_term(spec_ctx *c, ynode *it, design_desc *d, size_t *cap)
{
    design_item *o = grow_items(c, &d->obj, &d->n_obj, cap, it);
    o->weight = 1;
    const char *q;
    int maximize = 0;
    ynode *dn = NULL;
    if (it->type == YN_SCALAR) {
        q = it->str;
    } else {
        spec_need_map(c, it, "an objective term {minimize | maximize: quantity, weight, ...}");
        ynode *mn = ymap_get(it, "minimize"), *mx = ymap_get(it, "maximize");
        if ((mn != NULL) == (mx != NULL)) SPEC_FAILK(c, it, "minimize", "give minimize or maximize");
        maximize = mx != NULL;
        SPEC_WITH_KEY(c, mx ? "maximize" : "minimize", q = spec_scalar(c, mx ? mx : mn, "a quantity"));
        ynode *w;
        if ((w = ymap_get(it, "weight"))) SPEC_WITH_KEY(c, "weight", o->weight = spec_positive(c, w, SPEC_D_NONE));
        ynode *at = ymap_get(it, "at");
        dn = ymap_get(it, "direction");
        if (at) SPEC_WITH_KEY(c, "at", o->omega = spec_rev_frequency(c, at, ISO_HZ, o->label, sizeof o->label));
        if (dn) {
            size_t old = spec_path_push(c, "direction");
            o->dir = parse_dir_name(spec_scalar(c, dn, "a direction"));
            if (o->dir < 0) SPEC_FAIL(c, dn, "expected x, y, z, roll, pitch or yaw");
            spec_path_pop(c, old);
        }
        ynode *band = ymap_get(it, "speed_band");
        if (band) {
            size_t old = spec_path_push(c, "speed_band");
            if (band->type != YN_SEQ || band->n != 2) SPEC_FAIL(c, band, "expected [low, high] fractions of the rotor speed");
            o->band[0] = spec_quantity(c, band->items[0], SPEC_D_NONE);
            o->band[1] = spec_quantity(c, band->items[1], SPEC_D_NONE);
            if (!(o->band[0] > 0) || !(o->band[1] >= o->band[0])) SPEC_FAIL(c, band, "expected 0 < low <= high");
            spec_path_pop(c, old);
        }
        ynode *tg = ymap_get(it, "target");
        if (tg) SPEC_WITH_KEY(c, "target", o->omega = spec_rev_frequency(c, tg, ISO_HZ, o->label, sizeof o->label));
        o->element = -1;
        ynode *el = ymap_get(it, "element");
        if (el) {
            size_t o2 = spec_path_push(c, "element");
            const char *nm = spec_scalar(c, el, "an element name");
            /* An empty name keeps the default (the first single-frequency bar). */
            if (*nm) o->element = (int)iso_element_find(c->sp->el, c->sp->n_el, nm);
            if (o->element < 0) SPEC_FAIL(c, el, "no isolator element is named \"%s\"", nm);
            spec_path_pop(c, o2);
        }
        ynode *pts = ymap_get(it, "points");
        o->band_points = 7;
        if (pts) SPEC_WITH_KEY(c, "points", o->band_points = (int)spec_integer(c, pts, 2, 200));
        item_over(c, it, o);
        /* Read before the key check below, which refuses every key not read
         * (notch: was read after it, so the documented key was refused). */
        ynode *nt = ymap_get(it, "notch");
        if (nt) SPEC_WITH_KEY(c, "notch", o->notch = (int)spec_integer(c, nt, 1, 2));
        if (nt && c->sp->is_bench && o->notch > design_notches(c->sp))
            SPEC_FAILK(c, nt, "notch", "the unit has %d notch%s", design_notches(c->sp), design_notches(c->sp) > 1 ? "es" : "");
        spec_finish_map_list(c, it, "minimize, maximize, weight, at, direction, speed_band, points, notch, target, "
                             "element, over, aggregate");
    }
    const iso_quantity *qd = iso_quantity_find(q);
    if (!qd || !qd->obj_sense) {
        char names[512];
        iso_quantity_names(0, names, sizeof names);
        SPEC_FAIL(c, it, "expected %s, got \"%s\"", names, q);
    }
    o->qd = qd;
    if (qd->keys & QK_TARGET_BAR) {
        if (it->type != YN_MAP || !(o->omega > 0)) SPEC_FAIL(c, it, "%s needs target: (e.g. N/rev)", q);
        if (o->element < 0)
            for (size_t e = 0; e < c->sp->n_el && o->element < 0; e++)
                if (c->sp->el[e].kind == ISO_ELEMENT_BAR) o->element = (int)e;
        if (o->element < 0 || c->sp->el[o->element].kind != ISO_ELEMENT_BAR)
            SPEC_FAIL(c, it, "%s needs a single-frequency bar (element:)", q);
        /* A tuned bar's notch is pinned to its tune: target; the objective
         * would be a constant that the optimizer calls optimal. */
        if (c->sp->el[o->element].tune_omega > 0) {
            ynode *el = ymap_get(it, "element");
            SPEC_FAILK(c, el ? el : it, "element", "%s needs an untuned bar: \"%s\" is tuned (tune:), so its notch "
                       "stays at its tuning target whatever the design", q, c->sp->el[o->element].name);
        }
    }
    int bench = c->sp->is_bench;
    if (!(qd->obj_forms & (bench ? QF_BENCH : QF_AIRCRAFT)))
        SPEC_FAIL(c, it, "%s is a figure of %s spec", q, bench ? "an aircraft" : "a bench");
    int want_max = qd->obj_sense < 0;
    if (want_max != maximize)
        SPEC_FAIL(c, it, "%s is to be %s", q, want_max ? "maximized" : "minimized");
    if ((qd->keys & QK_AT_DIRECTION) && (!(o->omega > 0) || !dn))
        SPEC_FAIL(c, it, "%s needs at: (a harmonic) and direction:", q);
    if ((qd->keys & QK_AT_DIRECTION) && dn) {
        size_t old = spec_path_push(c, "direction");
        design_need_excited(c, dn, o->dir);
        spec_path_pop(c, old);
    }
    if ((qd->keys & QK_BAND) && !(o->band[1] > 0))
        SPEC_FAIL(c, it, "%s needs speed_band: [low, high]", q);
    if ((qd->keys & QK_BAND) && o->over)
        SPEC_FAILK(c, ymap_get(it, "over"), "over", "%s has its own speed band (speed_band:)", q);
}

/* A tolerance that is a fraction of a range: [0, 1). */
static double spec_fraction(spec_ctx *c, ynode *v)
{
    double x = spec_nonneg(c, v, SPEC_D_NONE);
    if (!(x < 1)) SPEC_FAIL(c, v, "expected a fraction from 0 up to (not including) 1, got %g", x);
    return x;
}

static void optimizer_section(spec_ctx *c, ynode *n, iso_opt_settings *o)
{
    spec_need_map(c, n, "optimizer settings");
    ynode *v;
    if ((v = ymap_get(n, "algorithm")))
        SPEC_WITH_KEY(c, "algorithm", iso_fmt(o->algorithm, sizeof o->algorithm, "%s", spec_scalar(c, v, "an algorithm")));
    if ((v = ymap_get(n, "local_algorithm")))
        SPEC_WITH_KEY(c, "local_algorithm", iso_fmt(o->local_algorithm, sizeof o->local_algorithm, "%s", spec_scalar(c, v, "an algorithm")));
    if ((v = ymap_get(n, "xtol_rel"))) SPEC_WITH_KEY(c, "xtol_rel", o->xtol_rel = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "ftol_rel"))) SPEC_WITH_KEY(c, "ftol_rel", o->ftol_rel = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "constraint_tol"))) SPEC_WITH_KEY(c, "constraint_tol", o->constraint_tol = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "max_evaluations"))) SPEC_WITH_KEY(c, "max_evaluations", o->max_evaluations = (int)spec_integer(c, v, 1, 100000000));
    if ((v = ymap_get(n, "max_seconds"))) SPEC_WITH_KEY(c, "max_seconds", o->max_seconds = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "seed"))) SPEC_WITH_KEY(c, "seed", o->seed = (unsigned)spec_integer(c, v, 0, 4294967295L));
    if ((v = ymap_get(n, "population"))) SPEC_WITH_KEY(c, "population", o->population = (int)spec_integer(c, v, 0, 1000000));
    /* The certified layer's own settings (iso_opt_settings); the validator
     * below checks their ranges. */
    if ((v = ymap_get(n, "global_max_evaluations")))
        SPEC_WITH_KEY(c, "global_max_evaluations", o->global_max_evaluations = (int)spec_integer(c, v, 1, 100000000));
    if ((v = ymap_get(n, "polish_fraction"))) SPEC_WITH_KEY(c, "polish_fraction", o->polish_fraction = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "penalty_rho"))) SPEC_WITH_KEY(c, "penalty_rho", o->penalty_rho = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "ipopt_tol"))) SPEC_WITH_KEY(c, "ipopt_tol", o->ipopt_tol = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "feasibility_phase")))
        SPEC_WITH_KEY(c, "feasibility_phase", o->feasibility_phase = (int)spec_integer(c, v, 0, 1));
    if ((v = ymap_get(n, "feasibility_max_evaluations")))
        SPEC_WITH_KEY(c, "feasibility_max_evaluations", o->feasibility_max_evaluations = (int)spec_integer(c, v, 1, 100000000));
    if ((v = ymap_get(n, "feasibility_global_evaluations")))
        SPEC_WITH_KEY(c, "feasibility_global_evaluations", o->feasibility_global_evaluations = (int)spec_integer(c, v, 0, 100000000));
    if ((v = ymap_get(n, "feasibility_margin")))
        SPEC_WITH_KEY(c, "feasibility_margin", o->feasibility_margin = spec_nonneg(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "stall_evaluations")))
        SPEC_WITH_KEY(c, "stall_evaluations", o->stall_evaluations = (int)spec_integer(c, v, 0, 100000000));
    if ((v = ymap_get(n, "restart_after_phase")))
        SPEC_WITH_KEY(c, "restart_after_phase", o->restart_after_phase = (int)spec_integer(c, v, 0, 1));
    if ((v = ymap_get(n, "multistart_max_starts")))
        SPEC_WITH_KEY(c, "multistart_max_starts", o->multistart_max_starts = (int)spec_integer(c, v, 1, 100000000));
    if ((v = ymap_get(n, "multistart_stall_starts")))
        SPEC_WITH_KEY(c, "multistart_stall_starts", o->multistart_stall_starts = (int)spec_integer(c, v, 0, 100000000));
    if ((v = ymap_get(n, "multistart_x_tol"))) SPEC_WITH_KEY(c, "multistart_x_tol", o->multistart_x_tol = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "multistart_f_tol"))) SPEC_WITH_KEY(c, "multistart_f_tol", o->multistart_f_tol = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "multistart_kkt_tol"))) SPEC_WITH_KEY(c, "multistart_kkt_tol", o->multistart_kkt_tol = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "kkt_tol"))) SPEC_WITH_KEY(c, "kkt_tol", o->kkt_tol = spec_positive(c, v, SPEC_D_NONE));
    if ((v = ymap_get(n, "bound_tol"))) SPEC_WITH_KEY(c, "bound_tol", o->bound_tol = spec_fraction(c, v));
    if ((v = ymap_get(n, "flat_tol"))) SPEC_WITH_KEY(c, "flat_tol", o->flat_tol = spec_fraction(c, v));
    spec_finish_map_list(c, n, "algorithm, local_algorithm, xtol_rel, ftol_rel, constraint_tol, max_evaluations, "
                     "max_seconds, seed, population, global_max_evaluations, polish_fraction, penalty_rho, "
                     "ipopt_tol, feasibility_phase, feasibility_max_evaluations, feasibility_global_evaluations, "
                     "feasibility_margin, stall_evaluations, restart_after_phase, multistart_max_starts, "
                     "multistart_stall_starts, multistart_x_tol, multistart_f_tol, multistart_kkt_tol, "
                     "kkt_tol, bound_tol, flat_tol");
    char m[256];
    if (iso_opt_settings_validate(o, m, sizeof m) != ISO_OK) spec_fail_setting(c, n, m);
}

void spec_parse_design(spec_ctx *c, ynode *root, ynode *dn)
{
    design_desc *d = &c->sp->design;
    d->present = 1;
    d->line = dn->line;
    iso_opt_settings_default(&d->opt);
    if (c->sp->is_bench) {
        const iso_element *e = &c->sp->bench.unit;
        if (!((e->kind == ISO_ELEMENT_BAR && e->tune_omega > 0) ||
              (e->kind == ISO_ELEMENT_DUAL_BAR && e->tune_omega2 > 0 && e->m3 > 0)))
            SPEC_FAILK(c, dn, "design", "a bench design problem needs its unit tuned (tune: for a bar, "
                  "notches: with M3 for a dual bar), so the notches stay on their targets");
    } else {
        if (c->sp->cas.excitation.kind != ISO_EXCITATION_UNIT_HUB_FORCES) {
            ynode *ex = ymap_get(root, "excitation");
            SPEC_FAILK(c, ex ? ex : dn, ex ? "excitation" : "design", "a design problem (design: at line %d) "
                  "uses the unit hub forces excitation", dn->line);
        }
        d->exc_known = design_excited(c, d->excited, d->exc_ratio);
    }
    {
        size_t old = spec_path_push(c, "design");
        spec_need_map(c, dn, "a design section {variables, pivot_spacing, structure_weight_per_length}");
        ynode *v;
        if ((v = ymap_get(dn, "pivot_spacing"))) SPEC_WITH_KEY(c, "pivot_spacing", d->pivot_spacing = spec_positive(c, v, SPEC_D_LEN));
        if ((v = ymap_get(dn, "structure_weight_per_length")))
            SPEC_WITH_KEY(c, "structure_weight_per_length", d->structure_weight = spec_nonneg(c, v, (iso_dimension){1, 0, -2}));
        if ((v = ymap_get(dn, "conditions"))) {
            if (c->sp->is_bench) SPEC_FAILK(c, v, "conditions", "a bench rig has no operating conditions");
            SPEC_WITH_KEY(c, "conditions", design_conditions(c, v, d));
        }
        if (d->structure_weight > 0 && !(d->pivot_spacing > 0))
            SPEC_FAILK(c, dn, "pivot_spacing", "structure_weight_per_length needs pivot_spacing (the bar's length scales with r)");
        ynode *vars = spec_req(c, dn, "variables");
        size_t o2 = spec_path_push(c, "variables");
        if (vars->type != YN_SEQ || vars->n == 0) SPEC_FAIL(c, vars, "expected a non-empty list of variables");
        d->vars = calloc(vars->n, sizeof *d->vars);
        if (!d->vars) spec_fail_at(c, vars, ISO_ERR_NOMEM, "out of memory");
        for (size_t i = 0; i < vars->n; i++) {
            size_t o3 = spec_path_index(c, i);
            d->n_vars++; /* counted first: a failure inside still frees its element list */
            design_variable(c, vars->items[i], &d->vars[i]);
            for (size_t k = 0; k < i; k++)
                if (!strcmp(d->vars[k].name, d->vars[i].name))
                    SPEC_FAIL(c, vars->items[i], "duplicate variable name \"%s\"", d->vars[i].name);
            /* Two variables may not set one value: the later one would win
             * and the report would show the other's value for elements that
             * do not have it. j is set by a j variable and by rho's j: uniform. */
            for (size_t k = 0; k < i; k++) {
                const design_var *a = &d->vars[k], *b = &d->vars[i];
                int same = a->field == b->field || (a->field == DV_J && b->field == DV_RHO && b->j_uniform) ||
                           (b->field == DV_J && a->field == DV_RHO && a->j_uniform);
                if (!same) continue;
                unsigned char *mk = spec_el_marks(c, vars->items[i]);
                for (size_t p = 0; p < a->n_el; p++) mk[a->el[p]] = 1;
                size_t hit = SIZE_MAX;
                for (size_t q = 0; q < b->n_el && hit == SIZE_MAX; q++)
                    if (mk[b->el[q]]) hit = b->el[q];
                for (size_t p = 0; p < a->n_el; p++) mk[a->el[p]] = 0;
                if (hit != SIZE_MAX) {
                    ynode *en = ymap_get(vars->items[i], "elements");
                    SPEC_FAILK(c, en ? en : vars->items[i], "elements",
                               "\"%s\" is also set by variable \"%s\" (%s): one value, one variable",
                               c->sp->el[hit].name, a->name,
                               a->field == b->field ? "the same field" : "rho with j: uniform sets j");
                }
            }
            spec_path_pop(c, o3);
        }
        /* The box of the bounds must hold only bars with an antiresonance,
         * rho(rho - 1) + j > 0, as every start does: R/r bounds [-12, 0.9]
         * with j = 0.01 passed check, and a design with R/r in (0.01, 0.99)
         * does not build (each such evaluation failed). The least value of
         * rho(rho - 1) + j over the box, with j the bar's, a j variable's
         * lower bound, or (1 - rho)^2/3 (j: uniform), must be positive. */
        /* Which rho and j variable moves each element: one pass over the
         * variables' element lists (a search per element was quadratic in
         * the elements: 6 minutes of test_spec_write under ASan). The last
         * variable of a field wins, as the search had it. */
        size_t ne_sp = c->sp->n_el;
        size_t *var_of = ne_sp ? malloc(2 * ne_sp * sizeof *var_of) : NULL;
        if (ne_sp && !var_of) spec_fail_at(c, dn, ISO_ERR_NOMEM, "out of memory");
        for (size_t e = 0; e < 2 * ne_sp; e++) var_of[e] = (size_t)-1;
        for (size_t i = 0; i < d->n_vars; i++) {
            int slot = d->vars[i].field == DV_RHO ? 0 : d->vars[i].field == DV_J ? 1 : -1;
            if (slot < 0) continue;
            for (size_t q = 0; q < d->vars[i].n_el; q++)
                if (d->vars[i].el[q] < ne_sp) var_of[2 * d->vars[i].el[q] + (size_t)slot] = i;
        }
        for (size_t e = 0; e < ne_sp; e++) {
            const iso_element *el = &c->sp->el[e];
            if (el->kind == ISO_ELEMENT_SPRING) continue;
            size_t ir = var_of[2 * e], ij = var_of[2 * e + 1];
            const design_var *vr = ir != (size_t)-1 ? &d->vars[ir] : NULL, *vj = ij != (size_t)-1 ? &d->vars[ij] : NULL;
            if (!vr && !vj) continue;
            double rlo = vr ? vr->lo : el->rho, rhi = vr ? vr->hi : el->rho, least;
            if (vr && vr->j_uniform) { /* (4 rho - 1)(rho - 1)/3, least at 5/8 */
                double r = fmin(fmax(0.625, rlo), rhi);
                least = (4 * r - 1) * (r - 1) / 3;
            } else {
                double r = fmin(fmax(0.5, rlo), rhi);
                least = r * (r - 1) + (vj ? vj->lo : el->j);
            }
            if (least > 0) continue;
            size_t iv = vr ? ir : ij;
            free(var_of);
            var_of = NULL;
            ynode *bn = ymap_get(vars->items[iv], "bounds");
            if (!bn) bn = ymap_get(vars->items[iv], "range");
            size_t o3 = spec_path_index(c, iv);
            size_t o4 = spec_path_push(c, ymap_get(vars->items[iv], "bounds") ? "bounds" : "range");
            SPEC_FAIL(c, bn ? bn : vars->items[iv],
                      "the bounds let \"%s\" reach rho(rho-1) + j = %.6g (R/r from %g to %g, j %s): a bar "
                      "needs rho(rho-1) + j > 0 for an antiresonance; keep R/r out of [0, 1] (with j: uniform, "
                      "out of [0.25, 1]) or j higher", el->name, least, rlo, rhi,
                      vr && vr->j_uniform ? "(1 - R/r)^2/3" : vj ? "from its lower bound" : "fixed");
            spec_path_pop(c, o4);
            spec_path_pop(c, o3);
        }
        free(var_of);
        /* The box must keep every dual bar tuned by its notches reachable,
         * with the margin a bench rig's automatic constraint keeps: the
         * bar's own notch^2 a and the absorber's p = P / a apart,
         *     D = ((a - p) / (a + p))^2 >= 0.02
         * (= 1 - 4 P / B^2 with M3 given, B = a + p = S - c M3 P / K; at
         * D = 0 they meet at sqrt(P), and d a, in every gradient, is
         * unbounded; past it, or past `absorber: below`'s bound with K3
         * given, the tuning has no root and the design does not build). With
         * M3 given a and p depend on x = c M3 / K, with K3 given on
         * x = c K3 / K, c = lambda(lambda - 1), and both move toward sqrt(P)
         * as x grows (docs/physics.md): the worst corner has lambda at the end
         * of its bounds with the larger c (c is convex), and M3 high and K
         * low when that c > 0 (low and high when c < 0). There the tuning
         * itself (iso_dual_bar_tune) says whether the targets are reached,
         * and a, p give D. An aircraft has no automatic constraint. */
        for (size_t e = 0; e < ne_sp && !c->sp->is_bench; e++) {
            const iso_element *el = &c->sp->el[e];
            if (el->kind != ISO_ELEMENT_DUAL_BAR || !(el->tune_omega2 > 0)) continue;
            double lam[2] = {el->lambda, el->lambda}, m3[2] = {el->m3, el->m3}, k[2] = {el->k, el->k};
            size_t iv = (size_t)-1;
            for (size_t i = 0; i < d->n_vars; i++) {
                const design_var *v = &d->vars[i];
                if (v->field != DV_K && v->field != DV_LAMBDA && v->field != DV_M3) continue;
                for (size_t q = 0; q < v->n_el; q++) {
                    if (v->el[q] != e) continue;
                    double per = v->total ? 1.0 / (double)v->n_el : 1.0;
                    if (v->field == DV_K) k[0] = v->lo * per, k[1] = v->hi * per;
                    if (v->field == DV_LAMBDA) lam[0] = v->lo, lam[1] = v->hi;
                    if (v->field == DV_M3) m3[0] = v->lo, m3[1] = v->hi;
                    iv = i;
                }
            }
            if (iv == (size_t)-1) continue;
            /* Corner 0, the worst for D; corner 1, with K3 given and the
             * absorber below, the least c K3 / K (c = -1/4 at lambda = 1/2 if
             * the bounds hold it, K low), where c K3 / K <= -1 leaves no
             * `below` root (iso_dual_bar_tune). */
            iso_element w = *el;
            double c0 = lam[0] * (lam[0] - 1), c1 = lam[1] * (lam[1] - 1), D = -1;
            char why[ISO_MSG_MAX / 2] = "";
            for (int corner = 0; corner < 2; corner++) {
                w = *el;
                if (corner == 0) {
                    double cw = fmax(c0, c1);
                    w.lambda = c0 >= c1 ? lam[0] : lam[1];
                    w.k = cw > 0 ? k[0] : k[1];
                    if (el->m3 > 0) w.m3 = cw > 0 ? m3[1] : m3[0];
                } else {
                    if (el->m3 > 0 || !el->absorber_below) break;
                    w.lambda = lam[0] <= 0.5 && lam[1] >= 0.5 ? 0.5 : c0 <= c1 ? lam[0] : lam[1];
                    if (!(w.lambda * (w.lambda - 1) < 0)) break;
                    w.k = k[0];
                }
                double M, m3w, k3w;
                D = -1;
                if (iso_dual_bar_tune(&w, w.tune_omega, w.tune_omega2, &M, &m3w, &k3w, why, sizeof why) == ISO_OK) {
                    double s1 = w.tune_omega * w.tune_omega, s2 = w.tune_omega2 * w.tune_omega2;
                    double f = w.rho * (w.rho - 1) + w.j, a = w.k / (M * f), p = s1 * s2 / a;
                    D = (a - p) * (a - p) / ((a + p) * (a + p));
                    iso_fmt(why, sizeof why, "1 - 4 s1 s2 / (a + p)^2 = %.4g, a and p the bar's and the absorber's "
                            "frequencies^2", D);
                }
                if (D < 0.02) break;
            }
            if (D >= 0.02) continue;
            ynode *bn = ymap_get(vars->items[iv], "bounds");
            int has_b = bn != NULL;
            if (!bn) bn = ymap_get(vars->items[iv], "range");
            size_t o3 = spec_path_index(c, iv);
            size_t o4 = spec_path_push(c, has_b ? "bounds" : "range");
            char b0[64], b1[64];
            SPEC_FAIL(c, bn ? bn : vars->items[iv],
                      "the bounds let \"%s\"'s notch targets become unreachable: at a worst corner of its box, "
                      "lambda = %g, %s = %s and K = %s: %s; a dual bar tuned by its notches needs 1 - 4 s1 s2 / "
                      "(a + p)^2 >= 0.02 over the box (bar and absorber frequencies apart): narrow the bounds of "
                      "%s", el->name, w.lambda, el->m3 > 0 ? "M3" : "K3",
                      spec_fmt_qty(c, el->m3 > 0 ? SU_MASS : SU_STIFF, el->m3 > 0 ? w.m3 : w.k3, b0, sizeof b0),
                      spec_fmt_qty(c, SU_STIFF, w.k, b1, sizeof b1), why, el->m3 > 0 ? "lambda, M3 or K"
                                                                            : "lambda or K");
            spec_path_pop(c, o4);
            spec_path_pop(c, o3);
        }
        spec_path_pop(c, o2);
        spec_finish_map_list(c, dn, "variables, pivot_spacing, structure_weight_per_length, conditions");
        spec_path_pop(c, old);
    }
    ynode *ob = spec_req(c, root, "objective");
    {
        size_t old = spec_path_push(c, "objective"), cap = 0;
        if (ob->type == YN_SEQ) {
            if (ob->n == 0) SPEC_FAIL(c, ob, "expected at least one objective term");
            for (size_t i = 0; i < ob->n; i++) {
                size_t o2 = spec_path_index(c, i);
                objective_term(c, ob->items[i], d, &cap);
                spec_path_pop(c, o2);
            }
        } else
            objective_term(c, ob, d, &cap);
        spec_path_pop(c, old);
    }
    ynode *cn = ymap_get(root, "constraints");
    if (cn) SPEC_WITH_KEY(c, "constraints", design_constraints(c, cn, d));
    ynode *op = ymap_get(root, "optimizer");
    if (op) SPEC_WITH_KEY(c, "optimizer", optimizer_section(c, op, &d->opt));
}
