/* JSON renderers of every report (SI, the unit in each key's name). Numbers
 * go through iso_json_num only; non-finite values are null where
 * docs/units.md says so: a direction not excited, a figure that does not
 * exist. An exact notch is not null: the effectivity cap, flagged
 * (effectivity_notches, "notch": true). */
#include "problem.h"
#include "report.h"
#include "json_build.h"

#include <math.h>
#include <stdint.h>
#include <string.h>


static const char *kind_name(iso_element_kind k)
{
    return k == ISO_ELEMENT_SPRING ? "spring" : k == ISO_ELEMENT_BAR ? "bar" : "dual_bar";
}

/* The cap of effectivities: a notch (isolated response 0 to the solver's
 * precision) is reported as this value, flagged in effectivity_notches. */
static double effectivity_cap(void)
{
    iso_analysis_settings a;
    iso_analysis_settings_default(&a);
    return a.effectivity_max;
}

/* null means one thing: the direction is not excited. A notch is the cap
 * (a number), listed in iso_json_effectivity_notches. */
json_object *iso_json_effectivity(int *oom, const iso_solution *s)
{
    json_object *eff = OBJ();
    const double cap = effectivity_cap();
    for (size_t h = 0; h < s->n_harmonics; h++) {
        json_object *e = OBJ();
        for (int d = 0; d < ISO_NDIR; d++) {
            double E = s->effectivity[h][d];
            ADD(e, iso_direction_name(d), !s->excited[h][d] ? NULL : NUM(isinf(E) && E > 0 ? cap : E));
        }
        ADD(eff, s->harmonics[h].label, e);
    }
    return eff;
}

json_object *iso_json_effectivity_notches(int *oom, const iso_solution *s)
{
    json_object *a = ARR();
    for (size_t h = 0; h < s->n_harmonics; h++)
        for (int d = 0; d < ISO_NDIR; d++)
            if (s->excited[h][d] && isinf(s->effectivity[h][d]) && s->effectivity[h][d] > 0) {
                json_object *e = OBJ();
                ADD(e, "harmonic", STR(s->harmonics[h].label));
                ADD(e, "direction", STR(iso_direction_name(d)));
                PUSH(a, e);
            }
    return a;
}

static double dir_share_sum(const iso_solution *s, size_t r)
{
    double b = 0;
    for (int d = 0; d < ISO_NDIR; d++) b += s->energy_fraction[r * ISO_NDIR + d];
    return b;
}

/* A mode's kinetic energy fractions: the six directions, and on a model
 * with dual bars the absorbers' share. */
static json_object *energy_fractions(int *oom, const iso_solution *s, size_t r)
{
    json_object *ef = OBJ();
    for (int d = 0; d < ISO_NDIR; d++) ADD(ef, iso_direction_name(d), NUM(s->energy_fraction[r * ISO_NDIR + d]));
    if (s->ndof > 2 * ISO_BODY_DOF) ADD(ef, "absorber", NUM(1 - dir_share_sum(s, r)));
    return ef;
}

/* The rotor the harmonics are multiples of: a reader that wants N/rev or
 * 1/rev finds it by frequency (N x speed_hz, speed_hz) in harmonics_hz,
 * however the spec wrote it ("2/rev" on two blades, "28 Hz"). */
static json_object *rotor_json(int *oom, const iso_spec *spec)
{
    const iso_case *c = spec ? iso_spec_case(spec) : NULL;
    if (!c || !(c->rotor_omega > 0)) return NULL;
    json_object *r = OBJ();
    ADD(r, "blades", INT(c->blades));
    ADD(r, "speed_hz", NUM(c->rotor_omega / ISO_HZ));
    return r;
}

static json_object *harmonics_hz_json(int *oom, const iso_solution *s)
{
    json_object *hz = OBJ();
    for (size_t h = 0; h < s->n_harmonics; h++)
        ADD(hz, s->harmonics[h].label, NUM(s->harmonics[h].omega / ISO_HZ));
    return hz;
}

json_object *iso_json_solution(int *oom, const iso_spec *spec, const iso_solution *s)
{
    json_object *o = OBJ();
    if (!o) return NULL;
    ADD(o, "isotune_version", STR(iso_version()));
    if (spec && iso_spec_name(spec)[0]) ADD(o, "name", STR(iso_spec_name(spec)));
    ADD(o, "ndof", INT((int)s->ndof));
    ADD(o, "rigid_body_modes", INT((int)s->n_rigid));
    json_object *nf = ARR();
    json_object *modes = ARR();
    for (size_t r = 0; r < s->n_elastic; r++) {
        PUSH(nf, NUM(s->frequency_hz[r]));
        json_object *m = OBJ();
        ADD(m, "frequency_hz", NUM(s->frequency_hz[r]));
        ADD(m, "dominant", STR(iso_direction_name(s->dominant[r])));
        ADD(m, "energy_fraction", energy_fractions(oom, s, r));
        PUSH(modes, m);
    }
    ADD(o, "natural_frequencies_hz", nf);
    ADD(o, "modes", modes);
    json_object *rj = rotor_json(oom, spec);
    if (rj) ADD(o, "rotor", rj);
    ADD(o, "harmonics_hz", harmonics_hz_json(oom, s));
    ADD(o, "effectivity", iso_json_effectivity(oom, s));
    ADD(o, "effectivity_notches", iso_json_effectivity_notches(oom, s));
    ADD(o, "static_deflection_m", NUM(s->static_deflection_m));
    ADD(o, "vertical_rate_n_per_m", NUM(s->vertical_rate_n_per_m));
    ADD(o, "isolator_mass_kg", NUM(s->isolator_mass_kg));
    ADD(o, "isolator_weight_n", NUM(s->isolator_weight_n));
    ADD(o, "gross_weight_n", NUM(s->gross_weight_n));
    ADD(o, "isolator_weight_fraction", NUM(s->isolator_weight_fraction));
    json_object *nh = ARR();
    for (size_t i = 0; i < s->n_notches; i++) PUSH(nh, NUM(s->notch_hz[i]));
    ADD(o, "notch_frequencies_hz", nh);
    const char *trk[4] = {"tr_at_notch", "bucket_width_fraction", "bucket_lo_hz", "bucket_hi_hz"};
    const double *trv[4] = {s->tr_at_notch, s->bucket_width_fraction, s->bucket_lo_hz, s->bucket_hi_hz};
    for (int w = 0; w < 4; w++) {
        json_object *a = ARR();
        for (size_t i = 0; i < s->n_notches; i++) PUSH(a, trv[w] ? NUM(trv[w][i]) : NULL);
        ADD(o, trk[w], a);
    }
    json_object *els = ARR();
    for (size_t i = 0; i < s->n_elements; i++) {
        const iso_element_result *er = &s->elements[i];
        json_object *e = OBJ();
        ADD(e, "name", STR(er->name));
        ADD(e, "kind", STR(kind_name(er->kind)));
        if (er->kind != ISO_ELEMENT_SPRING) {
            ADD(e, "bar_mass_kg", NUM(er->mass));
            json_object *n = ARR();
            for (int k = 0; k < er->n_notches; k++) PUSH(n, NUM(er->notch_hz[k]));
            ADD(e, "notch_hz", n);
        }
        PUSH(els, e);
    }
    ADD(o, "elements", els);
    ADD(o, "modal_method_available", BOOL(s->modal_available));
    return o;
}

json_object *iso_json_published(int *oom, const iso_spec *spec, const iso_model *model)
{
    json_object *arr = ARR();
    size_t n = iso_spec_n_published(spec);
    for (size_t i = 0; i < n && arr; i++) {
        iso_pub_row row;
        iso_published_row(spec, model, i, &row);
        const iso_published *p = iso_spec_published(spec, i);
        json_object *o = OBJ();
        ADD(o, "figure", STR(row.what));
        ADD(o, "statement", STR(row.stmt));
        ADD(o, "computed", row.st == ISO_OK ? NUM(row.observed) : NULL);
        ADD(o, "pass", BOOL(row.pass));
        if (p->source[0]) ADD(o, "source", STR(p->source));
        PUSH(arr, o);
    }
    return arr;
}

/* The 1968 Table XXIII figures of a solution (per rev of the operating speed). */
json_object *iso_json_mechanical_instability(int *oom, const iso_solution *s)
{
    json_object *o = OBJ();
    ADD(o, "inplane_hub_frequency_per_rev", NUM(s->inplane_hub_frequency_per_rev));
    ADD(o, "inplane_hub_frequency_hz",
        s->inplane_hub_mode >= 0 ? NUM(s->frequency_hz[s->inplane_hub_mode]) : NULL);
    ADD(o, "inplane_hub_mode",
        s->inplane_hub_mode >= 0 ? STR(iso_direction_name(s->dominant[s->inplane_hub_mode])) : NULL);
    ADD(o, "lag_frequency_per_rev", NUM(s->lag_frequency_per_rev));
    ADD(o, "lag_frequency_source", STR(s->lag_default ? "default 0.200/rev (1968)" : "spec"));
    ADD(o, "center_per_rev", NUM(s->instability_center_per_rev));
    ADD(o, "operating_top_per_rev", NUM(s->operating_top_per_rev));
    ADD(o, "margin", NUM(s->instability_margin));
    ADD(o, "operating_bottom_per_rev", NUM(s->operating_bottom_per_rev));
    const char *pos = iso_instability_position(s);
    ADD(o, "center_position", pos ? STR(pos) : NULL);
    return o;
}

iso_status iso_report_solution_json(FILE *out, const iso_spec *spec, const iso_solution *s)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !s) return ISO_ERR_INVALID;
    json_object *o = iso_json_solution(oom, spec, s);
    return iso_json_emit(out, o, oom_, 1);
}

iso_status iso_report_solve_json(FILE *out, const iso_spec *spec, const iso_model *model,
                                 const iso_solution *s)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !spec || !model || !s) return ISO_ERR_INVALID;
    json_object *o = iso_json_solution(oom, spec, s);
    if (o) ADD(o, "mechanical_instability", iso_json_mechanical_instability(oom, s));
    if (o) ADD(o, "published", iso_json_published(oom, spec, model));
    return iso_json_emit(out, o, oom_, 1);
}

iso_status iso_report_modes_json(FILE *out, const iso_solver *solver, const iso_solution *s)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !solver || !s) return ISO_ERR_INVALID;
    size_t n = iso_solver_n_modes(solver);
    if (n != s->ndof || s->n_rigid + s->n_elastic > n) return ISO_ERR_INVALID;
    json_object *o = OBJ();
    if (!o) return ISO_ERR_NOMEM;
    json_object *nf = ARR(), *ms = ARR();
    for (size_t r = 0; r < s->n_elastic; r++) {
        PUSH(nf, NUM(s->frequency_hz[r]));
        json_object *m = OBJ();
        ADD(m, "frequency_hz", NUM(s->frequency_hz[r]));
        ADD(m, "dominant", STR(iso_direction_name(s->dominant[r])));
        ADD(m, "energy_fraction", energy_fractions(oom, s, r));
        const double *phi = iso_solver_mode_shape(solver, s->n_rigid + r);
        json_object *sh = ARR();
        for (size_t i = 0; i < n; i++) PUSH(sh, NUM(phi[i]));
        ADD(m, "shape_mass_normalized", sh);
        PUSH(ms, m);
    }
    ADD(o, "natural_frequencies_hz", nf);
    ADD(o, "modes", ms);
    /* The coordinates of each shape entry, in the order of q (isotune.h). */
    json_object *dof = ARR();
    for (size_t i = 0; i < n; i++) {
        char nm[48];
        if (i < 2 * ISO_BODY_DOF)
            snprintf(nm, sizeof nm, "%s %s", i < ISO_BODY_DOF ? "upper" : "lower",
                     iso_direction_name((int)(i % ISO_BODY_DOF)));
        else
            snprintf(nm, sizeof nm, "dual bar z3 #%zu", i - 2 * ISO_BODY_DOF + 1);
        PUSH(dof, STR(nm));
    }
    ADD(o, "dof_order", dof);
    return iso_json_emit(out, o, oom_, 1);
}

#define WPUTS(w, lit) iso_wbuf_puts((w), (lit), sizeof(lit) - 1)

/* Written directly rather than built as a json-c tree: a long sweep would
 * need a json-c object per number (some 100 bytes each; 3e6 points made
 * 2 GB), and json-c asserts rather than fails on some allocation paths. The
 * text is what json_object_to_json_string_ext(JSON_C_TO_STRING_PLAIN)
 * printed for that tree, byte for byte; the numbers are iso_json_num's. */
iso_status iso_sweep_json(FILE *out, iso_method method, size_t n, const double *omega, const double *hz,
                          const double *E, const int excited[ISO_NDIR])
{
    if (!out || (n && ((!omega && !hz) || !E)) || !excited || n > INT32_MAX) return ISO_ERR_INVALID;
    iso_wbuf *w = malloc(sizeof *w);
    if (!w) return ISO_ERR_NOMEM;
    iso_wbuf_init(w, out);
    const double cap = effectivity_cap();
    WPUTS(w, "{\"frequency_hz\":[");
    for (size_t k = 0; k < n && w->err == ISO_OK; k++) {
        if (k) *iso_wbuf_room(w, 1) = ',', w->p++;
        iso_wbuf_json_num(w, hz ? hz[k] : omega[k] / ISO_HZ);
    }
    WPUTS(w, "],\"effectivity\":{");
    for (int d = 0; d < ISO_NDIR; d++) {
        const char *name = iso_direction_name(d);
        iso_wbuf_puts(w, d ? ",\"" : "\"", d ? 2 : 1);
        iso_wbuf_puts(w, name, strlen(name));
        WPUTS(w, "\":[");
        for (size_t k = 0; k < n && w->err == ISO_OK; k++) {
            if (k) *iso_wbuf_room(w, 1) = ',', w->p++;
            double e = E[k * ISO_NDIR + d];
            if (excited[d]) iso_wbuf_json_num(w, isinf(e) && e > 0 ? cap : e);
            else WPUTS(w, "null");
        }
        WPUTS(w, "]");
    }
    /* null means only "not excited": a notch is the cap, listed here. */
    WPUTS(w, "},\"effectivity_notches\":[");
    int first = 1;
    for (size_t k = 0; k < n && w->err == ISO_OK; k++)
        for (int d = 0; d < ISO_NDIR; d++) {
            double e = E[k * ISO_NDIR + d];
            if (!excited[d] || !(isinf(e) && e > 0)) continue;
            if (!first) *iso_wbuf_room(w, 1) = ',', w->p++;
            first = 0;
            WPUTS(w, "{\"index\":");
            char b[24];
            int len = snprintf(b, sizeof b, "%zu", k);
            iso_wbuf_puts(w, b, (size_t)len);
            WPUTS(w, ",\"direction\":\"");
            iso_wbuf_puts(w, iso_direction_name(d), strlen(iso_direction_name(d)));
            WPUTS(w, "\"}");
        }
    const char *m = method == ISO_METHOD_MODAL ? "],\"method\":\"modal\"}\n" : "],\"method\":\"direct\"}\n";
    iso_wbuf_puts(w, m, strlen(m));
    iso_status st = iso_wbuf_flush(w);
    free(w);
    return st != ISO_OK ? st : iso_report_status(out);
}

iso_status iso_report_sweep_json(FILE *out, iso_method method, size_t n, const double *omega,
                                 const double *E, const int excited[ISO_NDIR])
{
    if (n && !omega) return ISO_ERR_INVALID;
    return iso_sweep_json(out, method, n, omega, NULL, E, excited);
}

iso_status iso_report_sweep_json_hz(FILE *out, iso_method method, size_t n, const double *hz,
                                    const double *E, const int excited[ISO_NDIR])
{
    if (n && !hz) return ISO_ERR_INVALID;
    return iso_sweep_json(out, method, n, NULL, hz, E, excited);
}

json_object *iso_json_tr_figures(int *oom, const iso_tr_result *r)
{
    json_object *o = OBJ();
    if (!o) return NULL;
    const char *keys[5] = {"notch_frequencies_hz", "tr_at_notch", "bucket_width_fraction",
                           "bucket_lo_hz", "bucket_hi_hz"};
    const double *vals[5] = {r->notch_hz, r->tr_at_notch, r->bucket_width_fraction,
                             r->bucket_lo_hz, r->bucket_hi_hz};
    for (int k = 0; k < 5; k++) {
        json_object *a = ARR();
        for (int i = 0; i < r->n_notches; i++) PUSH(a, NUM(vals[k][i]));
        ADD(o, keys[k], a);
    }
    json_object *edges = ARR();
    for (int i = 0; i < r->n_notches; i++) {
        json_object *e = ARR();
        PUSH(e, NUM(r->bucket_lo_hz[i]));
        PUSH(e, NUM(r->bucket_hi_hz[i]));
        PUSH(edges, e);
    }
    ADD(o, "bucket_edges_hz", edges);
    json_object *rf = ARR(), *rt = ARR();
    for (size_t i = 0; i < r->n_resonances; i++) {
        PUSH(rf, NUM(r->resonance_hz[i]));
        PUSH(rt, NUM(r->tr_at_resonance[i]));
    }
    ADD(o, "resonance_frequencies_hz", rf);
    ADD(o, "tr_at_resonance", rt);
    return o;
}

static iso_status tr_json(FILE *out, const char *element, const iso_tr_result *r, size_t n, const double *omega,
                          const double *hz, const double *tr)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !r || (n && ((!omega && !hz) || !tr)) || n > INT32_MAX) return ISO_ERR_INVALID;
    json_object *o = iso_json_tr_figures(oom, r);
    if (!o) return ISO_ERR_NOMEM;
    if (element) ADD(o, "element", STR(element));
    json_object *fr = ARRN(n), *ta = ARRN(n),
                *ph = ARRN(n);
    for (size_t k = 0; k < n; k++) {
        PUSH(fr, NUM(hz ? hz[k] : omega[k] / ISO_HZ));
        PUSH(ta, NUM(hypot(tr[2 * k], tr[2 * k + 1])));
        PUSH(ph, NUM(atan2(tr[2 * k + 1], tr[2 * k]) * 180 / ISO_PI));
    }
    ADD(o, "frequency_hz", fr);
    ADD(o, "tr", ta);
    ADD(o, "phase_deg", ph);
    return iso_json_emit(out, o, oom_, 0);
}

iso_status iso_report_tr_json(FILE *out, const char *element, const iso_tr_result *r, size_t n,
                              const double *omega, const double *tr)
{
    return tr_json(out, element, r, n, omega, NULL, tr);
}

iso_status iso_report_tr_json_hz(FILE *out, const char *element, const iso_tr_result *r, size_t n,
                                 const double *hz, const double *tr)
{
    return tr_json(out, element, r, n, NULL, hz, tr);
}

iso_status iso_report_bench_json(FILE *out, const iso_spec *spec, const iso_tr *tr,
                                 const iso_tr_result *r)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !spec || !tr || !r || !iso_tr_unit(tr)) return ISO_ERR_INVALID;
    json_object *o = iso_json_tr_figures(oom, r);
    if (!o) return ISO_ERR_NOMEM;
    ADD(o, "name", STR(iso_spec_name(spec)));
    const iso_element *u = iso_tr_unit(tr);
    if (u->kind != ISO_ELEMENT_SPRING) {
        ADD(o, "bar_mass_kg", NUM(u->mass));
        if (u->kind == ISO_ELEMENT_DUAL_BAR) {
            ADD(o, "m3_kg", NUM(u->m3));
            ADD(o, "k3_n_per_m", NUM(u->k3));
        }
    }
    ADD(o, "published", iso_json_published(oom, spec, NULL));
    return iso_json_emit(out, o, oom_, 1);
}

/* A design variable's JSON key: its name, then its SI unit when it has one
 * ("K_n_per_m", "z_m", "R_over_r"), the convention of the Pareto report's
 * design (iso_pareto_var_key) and of every JSON key (docs/units.md). */
static void var_key(iso_problem *p, size_t k, char *buf, size_t size)
{
    iso_design_view v;
    iso_objective_view(p, &v);
    static const char *const unit[DV_COUNT] = {
        [DV_K] = "n_per_m", [DV_C] = "n_s_per_m", [DV_MASS] = "kg", [DV_TUNE] = "rad_per_s",
        [DV_X] = "m",       [DV_Y] = "m",         [DV_Z] = "m",     [DV_M3] = "kg"};
    const char *u = v.d && k < v.d->n_vars && v.d->vars[k].field < DV_COUNT ? unit[v.d->vars[k].field] : NULL;
    if (u) snprintf(buf, size, "%s_%s", iso_problem_var_name(p, k), u);
    else snprintf(buf, size, "%s", iso_problem_var_name(p, k));
}

/* The SI unit of objective_value: "N" or "m" for one term of a weight or a
 * deflection, "" for a plain number (-ln E), "SI" for a weighted sum of
 * unlike terms (each term in its SI unit). */
static const char *objective_unit(const iso_spec *spec)
{
    const design_desc *d = iso_spec_design(spec);
    if (!d || !d->n_obj) return "";
    unsigned u = d->obj[0].qd ? (unsigned)d->obj[0].qd->unit : QU_NONE;
    for (size_t i = 1; i < d->n_obj; i++)
        if ((d->obj[i].qd ? (unsigned)d->obj[i].qd->unit : QU_NONE) != u) return "SI";
    return u == QU_LENGTH ? "m" : u == QU_FORCE ? "N" : u == QU_OMEGA ? "rad/s" : "";
}

/* Relative margin of a constraint value v against its limit: positive when
 * satisfied. */
static double margin_of(double v, double lim, int lower)
{
    return lower ? (v - lim) / fabs(lim) : (lim - v) / fabs(lim);
}

iso_status iso_report_optimize_json(FILE *out, const iso_spec *spec, iso_problem *p,
                                    const iso_opt_result *r)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !spec || !p || !r || !r->x || r->n != iso_problem_n_vars(p) ||
        r->m != iso_problem_n_constraints(p))
        return ISO_ERR_INVALID;
    iso_opt_view v;
    iso_status st = iso_opt_view_take(&v, spec, p, r);
    if (st != ISO_OK) return st;
    size_t n = r->n, m = r->m;
    json_object *o = OBJ();
    if (!o) {
        iso_opt_view_free(&v);
        return ISO_ERR_NOMEM;
    }
    ADD(o, "status", STR(iso_opt_outcome_name(r->outcome)));
    ADD(o, "reason", STR(r->reason));
    ADD(o, "algorithm", STR(r->algorithm));
    ADD(o, "objective_value", NUM(v.obj1));
    ADD(o, "objective_value_start", NUM(v.obj0));
    ADD(o, "objective_unit", STR(objective_unit(spec)));
    json_object *d = OBJ(), *d0 = OBJ();
    for (size_t k = 0; k < n; k++) {
        char vk[96];
        var_key(p, k, vk, sizeof vk);
        ADD(d, vk, NUM(iso_problem_var_value(p, k, r->x[k])));
        ADD(d0, vk, NUM(iso_problem_var_value(p, k, v.x0[k])));
    }
    ADD(o, "design", d);
    ADD(o, "design_start", d0);
    /* Where each variable ended (SI value as in design), and the flat
     * directions (iso_opt_result.flat: weights in range-scaled variables). */
    json_object *va = ARRN(n);
    for (size_t k = 0; k < n; k++) {
        json_object *e = OBJ();
        ADD(e, "name", STR(iso_problem_var_name(p, k)));
        ADD(e, "value", NUM(iso_problem_var_value(p, k, r->x[k])));
        int ab = r->at_bound ? r->at_bound[k] : 0;
        ADD(e, "at_bound", ab < 0 ? STR("lower") : ab > 0 ? STR("upper") : NULL);
        ADD(e, "fixed", BOOL(r->fixed && r->fixed[k]));
        PUSH(va, e);
    }
    ADD(o, "variables", va);
    json_object *fd = ARR();
    for (size_t j = 0; j < r->n_flat && r->flat; j++) {
        json_object *dir = ARR();
        for (size_t k = 0; k < n; k++) {
            double wgt = r->flat[j * n + k];
            if (wgt == 0) continue;
            json_object *e = OBJ();
            ADD(e, "name", STR(iso_problem_var_name(p, k)));
            ADD(e, "weight", NUM(wgt));
            PUSH(dir, e);
        }
        PUSH(fd, dir);
    }
    ADD(o, "flat_directions", fd);
    json_object *cs = ARR();
    for (size_t i = 0; i < m; i++) {
        double val, lim;
        int lower;
        iso_problem_constraint_report(p, i, r->g, &val, &lim, &lower);
        json_object *c = OBJ();
        ADD(c, "name", STR(iso_problem_constraint_name(p, i)));
        ADD(c, "value", NUM(val));
        ADD(c, "limit", NUM(lim));
        /* value and limit are in the report unit named here (the quantity
         * varies by entry, so the key cannot carry it). */
        ADD(c, "unit", STR(iso_report_constraint_unit(spec, p, i)));
        ADD(c, "kind", STR(lower ? "min" : "max"));
        ADD(c, "margin", NUM(margin_of(val, lim, lower)));
        ADD(c, "g", NUM(r->g[i]));
        ADD(c, "active", BOOL(r->g[i] > -1e-6));
        ADD(c, "multiplier", NUM(r->multipliers ? r->multipliers[i] : NAN));
        /* A certified optimum's sensitivity to this limit (null otherwise). */
        if (v.sens) {
            json_object *se = OBJ();
            ADD(se, "kkt_multiplier", NUM(v.sens[i].multiplier));
            ADD(se, "d_objective_d_limit_si", NUM(v.sens[i].d_objective));
            ADD(se, "d_objective_si_d_limit_si", NUM(v.sens[i].d_objective_si));
            ADD(se, "elasticity", NUM(v.sens[i].elasticity));
            ADD(c, "sensitivity", se);
        } else {
            ADD(c, "sensitivity", NULL);
        }
        PUSH(cs, c);
    }
    ADD(o, "constraints", cs);
    /* The travel constraints by time integration (iso_opt_result_travel;
     * null when not checked or there are none). */
    if (r->n_travel && r->travel) {
        json_object *tv = OBJ(), *ta = ARRN(r->n_travel);
        ADD(tv, "checked", BOOL(1));
        ADD(tv, "steps_per_period", NUM(r->travel_steps_per_period));
        ADD(tv, "exceeds", INT64((int64_t)r->travel_exceeds));
        ADD(tv, "calibration_reruns", INT64((int64_t)r->travel_rounds));
        for (size_t i = 0; i < r->n_travel; i++) {
            const iso_opt_travel *t = &r->travel[i];
            json_object *e = OBJ();
            ADD(e, "name", STR(iso_problem_constraint_name(p, t->constraint)));
            ADD(e, "envelope_m", NUM(t->envelope_m));
            ADD(e, "integrated_m", NUM(t->integrated_m));
            ADD(e, "limit_m", NUM(t->limit_m));
            ADD(e, "at_s", NUM(t->at_s));
            ADD(e, "exceeds", BOOL(t->exceeds));
            ADD(e, "calibration", NUM(t->kappa));
            PUSH(ta, e);
        }
        ADD(tv, "constraints", ta);
        ADD(o, "travel_verification", tv);
    } else if (r->travel_unchecked) {
        /* travel constraints whose check could not run: not the null of a
         * problem without any */
        json_object *tv = OBJ();
        ADD(tv, "checked", BOOL(0));
        ADD(tv, "reason", STR(r->travel_unchecked_why));
        ADD(o, "travel_verification", tv);
    } else {
        ADD(o, "travel_verification", NULL);
    }
    ADD(o, "max_violation", NUM(r->max_violation));
    ADD(o, "kkt_residual", NUM(r->kkt_residual));
    /* How the layer got there: a local method's stall, and the feasibility
     * phase that runs before any "infeasible" (iso_optimize). */
    ADD(o, "stalled", BOOL(r->stalled));
    json_object *fp = OBJ();
    ADD(fp, "used", BOOL(r->feasibility_phase_used));
    ADD(fp, "found_feasible", BOOL(r->feasibility_phase_found));
    ADD(fp, "evaluations", INT64((int64_t)r->feasibility_evaluations));
    ADD(o, "feasibility_phase", fp);
    ADD(o, "restarts", INT64((int64_t)r->restarts));
    ADD(o, "evaluations", INT64((int64_t)r->evaluations));
    ADD(o, "seconds", NUM(r->seconds));
    if (r->starts > 0) {
        /* The evidence behind the result: every distinct optimum, best first
         * (optima[0] is `design`), and how often the starts ended there. */
        json_object *msb = OBJ();
        ADD(msb, "starts", INT64((int64_t)r->starts));
        char bo[64];
        snprintf(bo, sizeof bo, "best of %zu starts", r->starts);
        ADD(msb, "summary", STR(bo));
        ADD(msb, "distinct_optima", INT64((int64_t)r->n_optima));
        ADD(msb, "distinct_values", INT64((int64_t)r->n_values));
        ADD(msb, "starts_infeasible", INT64((int64_t)r->starts_infeasible));
        ADD(msb, "starts_unconfirmed", INT64((int64_t)r->starts_unconfirmed));
        ADD(msb, "optima_not_kkt", INT64((int64_t)r->optima_not_kkt));
        ADD(msb, "stop_rule", STR(r->stop_rule));
        json_object *oa = ARR();
        for (size_t j = 0; j < r->n_optima && r->optima; j++) {
            const iso_opt_optimum *q = &r->optima[j];
            double fq;
            json_object *e = OBJ();
            ADD(e, "status", STR(iso_opt_outcome_name(q->outcome)));
            ADD(e, "objective_value",
                NUM(iso_problem_eval(p, q->x, &fq, NULL, NULL, NULL) == ISO_OK
                        ? iso_problem_objective_si(p)
                        : NAN));
            ADD(e, "objective_scaled", NUM(q->f));
            ADD(e, "max_violation", NUM(q->max_violation));
            ADD(e, "found", INT64((int64_t)q->count));
            ADD(e, "first_start", INT64((int64_t)q->first_start));
            ADD(e, "value_index", INT64((int64_t)q->value_index));
            ADD(e, "kkt_residual", NUM(q->kkt_residual));
            json_object *dq = OBJ();
            for (size_t k = 0; k < n; k++) {
                char vk[96];
                var_key(p, k, vk, sizeof vk);
                ADD(dq, vk, NUM(iso_problem_var_value(p, k, q->x[k])));
            }
            ADD(e, "design", dq);
            PUSH(oa, e);
        }
        ADD(msb, "optima", oa);
        ADD(o, "multistart", msb);
        /* The report leaves p's model at r->x (iso_report_optimize_json). */
        double fr;
        (void)iso_problem_eval(p, r->x, &fr, NULL, NULL, NULL);
    }
    if (v.after_ok) {
        json_object *nf = ARR();
        for (size_t k = 0; k < v.after.n_elastic; k++) PUSH(nf, NUM(v.after.frequency_hz[k]));
        ADD(o, "natural_frequencies_hz", nf);
        json_object *rj = rotor_json(oom, spec);
        if (rj) ADD(o, "rotor", rj);
        ADD(o, "harmonics_hz", harmonics_hz_json(oom, &v.after));
        ADD(o, "effectivity", iso_json_effectivity(oom, &v.after));
        ADD(o, "effectivity_notches", iso_json_effectivity_notches(oom, &v.after));
        ADD(o, "static_deflection_m", NUM(v.after.static_deflection_m));
        ADD(o, "isolator_weight_n", NUM(v.after.isolator_weight_n));
    }
    iso_opt_view_free(&v);
    return iso_json_emit(out, o, oom_, 1);
}

/* ---- isotune transient ---------------------------------------------------- */

static const char *transient_input_name(iso_transient_input i)
{
    return i == ISO_TRANSIENT_RAMP ? "ramp" : "sin2";
}
static const char *transient_dofs_name(iso_transient_dofs d)
{
    return d == ISO_TRANSIENT_DOF_Z_PITCH ? "z,pitch" : "all";
}
static const char *transient_method_name(iso_transient_method m)
{
    return m == ISO_TRANSIENT_NEWMARK ? "newmark" : m == ISO_TRANSIENT_MODAL ? "modal" : "auto";
}

iso_status iso_report_transient_json(FILE *out, const iso_spec *spec, const iso_model *model,
                                     const iso_transient_settings *s,
                                     const iso_transient_result *r, double allowed_travel_m)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !model || !s || !r || r->n_elements != iso_model_n_elements(model))
        return ISO_ERR_INVALID;
    const double deg = 180 / ISO_PI;
    json_object *o = OBJ();
    if (!o) return ISO_ERR_NOMEM;
    ADD(o, "isotune_version", STR(iso_version()));
    if (spec && iso_spec_name(spec)[0]) ADD(o, "name", STR(iso_spec_name(spec)));
    json_object *set = OBJ();
    ADD(set, "input", STR(transient_input_name(r->input)));
    ADD(set, "duration_s", NUM(r->duration_s));
    ADD(set, "load_g", NUM(r->gross_weight_n > 0 ? r->load_n / r->gross_weight_n : NAN));
    ADD(set, "dofs", STR(transient_dofs_name(r->dofs)));
    ADD(set, "method_requested", STR(transient_method_name(s->method)));
    ADD(set, "method", STR(transient_method_name(r->method)));
    ADD(set, "steps_per_period", NUM(s->steps_per_period));
    ADD(set, "dt_s", NUM(r->dt_s));
    ADD(set, "steps", INT64((int64_t)r->n_steps));
    ADD(set, "sim_time_s", NUM(r->sim_time_s));
    /* null: no structural damping in the retained system */
    ADD(set, "eta_frequency_hz", isfinite(r->eta_omega_rad_s) ? NUM(r->eta_omega_rad_s / ISO_HZ) : NULL);
    ADD(o, "settings", set);
    ADD(o, "ndof", INT64((int64_t)r->ndof));
    ADD(o, "rigid_body_modes", INT64((int64_t)r->n_rigid));
    ADD(o, "lowest_hz", NUM(r->lowest_hz));
    ADD(o, "highest_hz", NUM(r->highest_hz));
    ADD(o, "gross_weight_n", NUM(r->gross_weight_n));
    ADD(o, "load_n", NUM(r->load_n));
    const iso_element *eg = iso_model_element(model, r->governing);
    ADD(o, "governing", STR(eg ? eg->name : ""));
    ADD(o, "steady_deflection_m", NUM(r->steady_m));
    ADD(o, "vibratory_deflection_m", NUM(r->vibratory_m));
    ADD(o, "pitch_deg", NUM(r->steady_pitch_rad * deg));
    ADD(o, "vibratory_pitch_deg", NUM(r->vibratory_pitch_rad * deg));
    ADD(o, "allowed_travel_m", allowed_travel_m > 0 ? NUM(allowed_travel_m) : NULL);
    json_object *isos = ARR();
    int any_bottoms = 0, any_checked = 0, unchecked = 0;
    for (size_t i = 0; i < r->n_elements; i++) {
        const iso_element *e = iso_model_element(model, i);
        json_object *x = OBJ();
        ADD(x, "name", STR(e->name));
        ADD(x, "in_model", BOOL(r->in_model[i]));
        ADD(x, "steady_deflection_m", NUM(r->steady_deflection_m[i]));
        ADD(x, "vibratory_deflection_m", NUM(r->vibratory_deflection_m[i]));
        ADD(x, "vibratory_bound_m", NUM(r->vibratory_bound_m[i]));
        ADD(x, "travel_m", NUM(r->travel_m[i]));
        /* signed: after a short pulse the largest swing can be the ringing
         * on the other side of zero from the steady figure */
        ADD(x, "excursion_m", NUM(r->excursion_m[i]));
        iso_travel_check tc;
        if (r->in_model[i] && spec &&
            iso_transient_travel(model, iso_spec_case(spec), r, i, allowed_travel_m, s, &tc) == ISO_OK) {
            json_object *t = OBJ();
            ADD(t, "static_1g_m", NUM(tc.static_1g_m));
            ADD(t, "envelope_2g_m", NUM(tc.envelope_m));
            ADD(t, "gust_plus_3g_m", NUM(tc.gust_up_m));
            ADD(t, "gust_minus_0_5g_m", NUM(tc.gust_down_m));
            ADD(t, "required_m", NUM(tc.required_m));
            ADD(t, "allowed_m", tc.allowed_m > 0 ? NUM(tc.allowed_m) : NULL);
            ADD(t, "margin_m", NUM(tc.margin_m));
            ADD(t, "status", tc.bottoms < 0 ? NULL : STR(tc.bottoms ? "bottoms" : "clear"));
            if (tc.bottoms >= 0) any_checked = 1;
            if (tc.bottoms > 0) any_bottoms = 1;
            /* no static equilibrium of the lower body on the isolators:
             * static_1g_m and envelope_2g_m null, required_m the gusts' */
            ADD(t, "static_known", BOOL(!tc.static_unknown));
            unchecked += tc.static_unknown;
            ADD(x, "travel_check", t);
        }
        PUSH(isos, x);
    }
    ADD(o, "isolators", isos);
    ADD(o, "travel_static_unknown", INT(unchecked));
    ADD(o, "travel_status", any_checked ? STR(any_bottoms ? "bottoms" : "clear") : NULL);
    if (r->time_s) {
        json_object *h = OBJ();
        json_object *ts = ARRN(r->n_steps);
        for (size_t k = 0; k < r->n_steps; k++) PUSH(ts, NUM(r->time_s[k]));
        ADD(h, "time_s", ts);
        json_object *pd = ARRN(r->n_steps);
        for (size_t k = 0; k < r->n_steps; k++) PUSH(pd, NUM(r->pitch_rad[k] * deg));
        ADD(h, "pitch_deg", pd);
        json_object *d = ARR();
        for (size_t i = 0; i < r->n_elements; i++) {
            if (!r->in_model[i]) continue;
            json_object *x = OBJ();
            ADD(x, "name", STR(iso_model_element(model, i)->name));
            json_object *a = ARRN(r->n_steps);
            const double *di = r->deflection_m + i * r->n_steps;
            for (size_t k = 0; k < r->n_steps; k++) PUSH(a, NUM(di[k]));
            ADD(x, "deflection_m", a);
            PUSH(d, x);
        }
        ADD(h, "isolators", d);
        ADD(o, "history", h);
    }
    return iso_json_emit(out, o, oom_, 1);
}

/* ---- isotune damping ------------------------------------------------------ */

iso_status iso_report_damping_json(FILE *out, const iso_spec *spec, const iso_case *c,
                                   const iso_damping_settings *s, size_t n,
                                   const iso_damping_point *p)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !c || !s || (n && !p)) return ISO_ERR_INVALID;
    json_object *o = OBJ();
    if (!o) return ISO_ERR_NOMEM;
    ADD(o, "isotune_version", STR(iso_version()));
    if (spec && iso_spec_name(spec)[0]) ADD(o, "name", STR(iso_spec_name(spec)));
    double wn = c->blades * c->rotor_omega;
    json_object *set = OBJ();
    ADD(set, "damping", STR(s->viscous ? "viscous" : "loss_factor"));
    ADD(set, "applied_to", STR(s->all_elements ? "all_elements" : "bars"));
    ADD(set, "absorbers", BOOL(s->absorbers));
    ADD(set, "direction", STR(iso_direction_name(s->direction)));
    ADD(set, "effectivity_frequency_hz", NUM((s->omega_notch > 0 ? s->omega_notch : wn) / ISO_HZ));
    ADD(set, "from_hz", NUM(s->f_lo_hz > 0 ? s->f_lo_hz : 0.1 * wn / ISO_HZ));
    ADD(set, "to_hz", NUM(s->f_hi_hz > 0 ? s->f_hi_hz : 3.0 * wn / ISO_HZ));
    ADD(set, "points", INT64((int64_t)s->n_points));
    ADD(set, "log", BOOL(s->log_spacing));
    ADD(o, "settings", set);
    json_object *a = ARR();
    for (size_t v = 0; v < n; v++) {
        json_object *x = OBJ();
        ADD(x, s->viscous ? "c_n_s_per_m" : "loss_factor", NUM(p[v].value));
        /* E at settings.effectivity_frequency_hz (N/rev by default). An
         * exact notch there (above effectivity_max): the cap, with
         * "notch": true. */
        int capped = isinf(p[v].effectivity_notch) && p[v].effectivity_notch > 0;
        ADD(x, "effectivity_at_frequency", NUM(capped ? effectivity_cap() : p[v].effectivity_notch));
        ADD(x, "notch", BOOL(capped));
        ADD(x, "min_effectivity", NUM(p[v].min_effectivity));
        ADD(x, "min_hz", NUM(p[v].min_hz));
        json_object *pk = ARR();
        for (size_t k = 0; k < p[v].n_peaks; k++) {
            json_object *q = OBJ();
            ADD(q, "frequency_hz", NUM(p[v].peak_hz[k]));
            ADD(q, "effectivity", NUM(p[v].peak_effectivity[k]));
            PUSH(pk, q);
        }
        ADD(x, "resonance_peaks", pk);
        PUSH(a, x);
    }
    ADD(o, "points", a);
    return iso_json_emit(out, o, oom_, 1);
}

/* ---- Pareto front (isotune pareto --json) -------------------------------- */

static json_object *pareto_values(int *oom, json_object *o, const iso_pareto_settings *set, const double v[2])
{
    for (int k = 0; k < 2; k++) {
        const char *key = iso_quantity_json_key(set->objectives[k]);
        ADD(o, key ? key : set->objectives[k], NUM(v[k]));
    }
    return o;
}

iso_status iso_report_pareto_json(FILE *out, const iso_spec *spec, iso_pareto *pa, const char *const *spec_paths)
{
    int oom_ = 0, *oom = &oom_;
    const iso_pareto_summary *S = iso_pareto_summary_of(pa);
    const iso_pareto_settings *set = iso_pareto_settings_of(pa);
    iso_problem *p = iso_pareto_problem(pa);
    if (!out || !S || !set || !p) return ISO_ERR_INVALID;
    const char *A = set->objectives[0], *B = set->objectives[1];
    char key[96];
    json_object *o = OBJ();
    if (!o) return ISO_ERR_NOMEM;
    ADD(o, "isotune_version", STR(iso_version()));
    if (spec && iso_spec_name(spec)[0]) ADD(o, "name", STR(iso_spec_name(spec)));
    ADD(o, "method", STR("epsilon-constraint"));
    /* interrupted (a signal): the points that ran so far; the one in flight
     * has status "interrupted" and is never on the front */
    ADD(o, "status", STR(S->interrupted ? "interrupted" : "complete"));
    json_object *obj = ARR();
    for (int k = 0; k < 2; k++) {
        json_object *q = OBJ();
        ADD(q, "quantity", STR(set->objectives[k]));
        const char *jk = iso_quantity_json_key(set->objectives[k]);
        ADD(q, "key", STR(jk ? jk : set->objectives[k]));
        ADD(q, "role", STR(k == 0 ? "minimised" : "swept limit (epsilon constraint)"));
        PUSH(obj, q);
    }
    ADD(o, "objectives", obj);
    json_object *rg = OBJ();
    snprintf(key, sizeof key, "lo_%s", iso_pareto_unit_suffix(B));
    ADD(rg, key, NUM(S->range[0]));
    snprintf(key, sizeof key, "hi_%s", iso_pareto_unit_suffix(B));
    ADD(rg, key, NUM(S->range[1]));
    ADD(rg, "from", STR(S->range_from_anchors ? "anchors" : "given"));
    ADD(o, "range", rg);
    json_object *an = ARR();
    for (int k = 0; k < 2; k++) {
        json_object *a = OBJ();
        ADD(a, "minimises", STR(set->objectives[k]));
        ADD(a, "status", STR(iso_opt_outcome_name(S->anchor_outcome[k])));
        pareto_values(oom, a, set, S->anchor_value[k]);
        PUSH(an, a);
    }
    ADD(o, "anchors", an);
    if (S->replaced[0]) {
        json_object *r = OBJ();
        ADD(r, "name", STR(S->replaced));
        snprintf(key, sizeof key, "limit_%s", iso_pareto_unit_suffix(B));
        ADD(r, key, NUM(S->replaced_limit));
        ADD(o, "replaced_constraint", r);
    } else {
        ADD(o, "replaced_constraint", NULL);
    }
    json_object *kept = ARR();
    for (size_t k = 0; k < S->n_kept && k < ISO_PARETO_MAX_KEPT; k++) PUSH(kept, STR(S->kept[k]));
    ADD(o, "kept_constraints", kept);
    json_object *ref = OBJ();
    pareto_values(oom, ref, set, S->reference);
    ADD(ref, "rule", STR(S->reference_default ? "1.1 x the worst of each objective over the front" : "given"));
    ADD(o, "reference_point", ref);
    ADD(o, "hypervolume", NUM(S->hypervolume));
    {
        const char *ka = iso_quantity_json_key(A), *kb = iso_quantity_json_key(B);
        snprintf(key, sizeof key, "%s x %s", ka ? ka : A, kb ? kb : B);
        ADD(o, "hypervolume_units", STR(key));
    }
    if (S->knee != ISO_NOT_FOUND) {
        json_object *k = OBJ();
        ADD(k, "index", INT((int)S->knee));
        ADD(k, "distance", NUM(S->knee_distance));
        ADD(k, "rule", STR("largest distance from the line through the two extreme front points, objectives "
                           "normalised to [0, 1] over the front"));
        ADD(o, "knee", k);
    } else {
        ADD(o, "knee", NULL);
    }
    ADD(o, "n_points", INT((int)S->n_points));
    ADD(o, "n_front", INT((int)S->n_front));
    ADD(o, "n_duplicates", INT((int)S->n_duplicates));
    ADD(o, "n_not_feasible", INT((int)S->n_not_feasible));
    /* the repair: points whose chain optimum was worse than a computed
     * design feasible for their limit, re-run from that design */
    ADD(o, "n_repaired", INT((int)S->n_repaired));
    ADD(o, "repair_runs", INT((int)S->repair_runs));
    ADD(o, "evaluations", INT64((int64_t)S->evaluations));
    /* front points whose travel exceeds a limit by time integration */
    ADD(o, "n_front_travel_exceeds", INT((int)S->n_front_travel_exceeds));
    /* front points whose travel check could not run (travel_exceeds null) */
    ADD(o, "n_front_travel_unchecked", INT((int)S->n_front_travel_unchecked));
    size_t n = iso_problem_n_vars(p);
    json_object *pts = ARRN(S->n_points);
    for (size_t i = 0; i < S->n_points; i++) {
        const iso_pareto_point *q = iso_pareto_point_at(pa, i);
        json_object *e = OBJ();
        ADD(e, "index", INT((int)i));
        ADD(e, "status", STR(q->ran ? iso_opt_outcome_name(q->outcome) : "not run"));
        snprintf(key, sizeof key, "limit_%s", iso_pareto_unit_suffix(B));
        ADD(e, key, NUM(q->limit));
        ADD(e, "on_front", BOOL(q->on_front));
        ADD(e, "duplicate", BOOL(q->duplicate));
        pareto_values(oom, e, set, q->value);
        iso_pareto_slope_key(set, key, sizeof key);
        ADD(e, key, NUM(q->trade));
        ADD(e, "g_limit", NUM(q->g_limit));
        ADD(e, "travel_exceeds", q->travel_exceeds < 0 ? NULL : INT((int)q->travel_exceeds));
        ADD(e, "repaired", BOOL(q->repaired));
        if (!q->repaired) ADD(e, "repaired_from", NULL);
        else if (q->repaired_from == ISO_PARETO_FROM_ANCHOR(0)) ADD(e, "repaired_from", STR("anchor_a"));
        else if (q->repaired_from == ISO_PARETO_FROM_ANCHOR(1)) ADD(e, "repaired_from", STR("anchor_b"));
        else ADD(e, "repaired_from", INT((int)q->repaired_from));
        if (q->repaired) {
            json_object *cr = OBJ();
            pareto_values(oom, cr, set, q->value_chain);
            ADD(e, "chain_result", cr);
        } else {
            ADD(e, "chain_result", NULL);
        }
        ADD(e, "evaluations", INT64((int64_t)q->evaluations));
        json_object *d = OBJ();
        for (size_t k = 0; k < n; k++) {
            iso_pareto_var_key(pa, k, key, sizeof key);
            ADD(d, key, NUM(iso_problem_var_value(p, k, q->x[k])));
        }
        ADD(e, "design", d);
        ADD(e, "spec", spec_paths && spec_paths[i] && q->ran && q->outcome != ISO_OPT_INTERRUPTED ? STR(spec_paths[i]) : NULL);
        PUSH(pts, e);
    }
    ADD(o, "points", pts);
    return iso_json_emit(out, o, oom_, 1);
}
