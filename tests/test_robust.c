/* Robust tuning over operating conditions (issue 9) and the travel and
 * instability_margin design quantities.
 *  - One nominal condition (over: all on every item) reproduces the plain
 *    problem bit for bit: f, g, gradients and the SLSQP optimum; so do five
 *    declared conditions with every item over the nominal one alone (the
 *    unused ones build no variant).
 *  - Gradients vs fourth-order central differences (the test_objective
 *    checker) on problems with mass, cg and speed conditions, weighted and
 *    worst-case items, travel and instability_margin.
 *  - Each robust optimum, written as a tuned spec and re-solved condition
 *    by condition (the variant built here from the rule in design.h, then
 *    iso_solve and the transient module), meets every constraint.
 *  - The 1968 compound goal (case 27): E_z(N/rev) >= 3.0 at 85 and 100 %
 *    rpm with E(1/rev) >= 0.90 and the other 1968 criteria: reached, the
 *    worst end at 3.27.
 *  - travel against the transient module's peak on case 33 (+3.0 g,
 *    1/2 sin^2, 0.6 s): the closed-form envelope lies above the computed
 *    peak and within 2 % of it (the envelope's bound r^2/(1 - r^2) is 1.9 % at f T = 7.4).
 *  - instability_margin against iso_solve's modes and the 1968 Table XXIII
 *    rows for cases 1-3 (in-plane 1.745, 2.310, 2.670 /rev; center + 0.200). */
#include "isotune.h"
#include "testutil.h"
#include "internal.h" /* iso_element_rows */
#include "problem.h"  /* iso_objective_travel_calibrate */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define IN 0.0254
#define FT 0.3048
#define SLUG 14.593902937206364
#define LBF 4.4482216152605

/* s with every occurrence of a replaced by b (new string). */
static char *replace_all(const char *s, const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b), n = 0;
    for (const char *p = strstr(s, a); p; p = strstr(p + la, a)) n++;
    char *r = malloc(strlen(s) + n * (lb > la ? lb - la : 0) + 1), *w = r;
    for (const char *p = s;;) {
        const char *q = strstr(p, a);
        if (!q) {
            strcpy(w, p);
            break;
        }
        memcpy(w, p, (size_t)(q - p));
        w += q - p;
        memcpy(w, b, lb);
        w += lb;
        p = q + la;
    }
    return r;
}

/* Items of the objective and constraints lists ("  - {quantity: ...}",
 * "  - {minimize: ...}") with ", over: all" added. */
static char *over_all_items(const char *s)
{
    char *r = malloc(strlen(s) * 2 + 1), *w = r;
    for (const char *p = s; *p;) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        int item = !strncmp(p, "  - {quantity:", 14) || !strncmp(p, "  - {minimize:", 14) ||
                   !strncmp(p, "  - {maximize:", 14);
        const char *close = item ? p + n : NULL;
        while (close && close > p && close[-1] != '}') close--;
        if (item && close > p) {
            memcpy(w, p, (size_t)(close - 1 - p));
            w += close - 1 - p;
            w += sprintf(w, ", over: all}");
            memcpy(w, close, (size_t)(p + n - close));
            w += p + n - close;
        } else {
            memcpy(w, p, n);
            w += n;
        }
        if (e) *w++ = '\n';
        p += n + (e != NULL);
    }
    *w = 0;
    return r;
}

/* The model part of a bundled case (from "isotune: 1" on). */
static char *case_text(const char *rel)
{
    char *t = tu_read_file(tu_path(rel));
    if (!t) return NULL;
    char *p = strstr(t, "isotune: 1");
    char *r = strdup(p ? p : t);
    free(t);
    return r;
}

typedef struct {
    iso_spec *spec;
    iso_problem *p;
} loaded;

static int load_text(const char *text, const char *name, loaded *L)
{
    L->spec = iso_spec_create();
    L->p = iso_problem_create();
    if (!tu_check(iso_spec_load_string(L->spec, text, strlen(text), name, NULL) == ISO_OK, "%s: %s", name,
                  iso_spec_message(L->spec)))
        return 0;
    return tu_check(iso_problem_setup(L->p, L->spec) == ISO_OK, "%s: setup: %s", name, iso_problem_message(L->p));
}

static void unload(loaded *L)
{
    iso_problem_destroy(L->p);
    iso_spec_destroy(L->spec);
}

/* ------------------------------------------------------------------------ */
/* Gradients vs finite differences (test_objective.c's checker).            */

static double worst_grad;

static void gradient_check_loaded(loaded *L, const char *rel)
{
    worst_grad = fmax(worst_grad, tu_gradient_check(L->p, rel));
}

static void gradient_check_text(const char *text, const char *name)
{
    loaded L;
    if (load_text(text, name, &L)) gradient_check_loaded(&L, name);
    unload(&L);
}

static void gradient_check_file(const char *rel)
{
    char *t = tu_read_file(tu_path(rel));
    if (tu_check(t != NULL, "read %s", rel)) gradient_check_text(t, rel);
    free(t);
}

/* ------------------------------------------------------------------------ */
/* One nominal condition = today's problem, bit for bit.                    */

static int same_bits(const double *a, const double *b, size_t n) { return n == 0 || !memcmp(a, b, n * sizeof *a); }

/* conds: the design's conditions block; over: what every item is taken
 * over ("all", or "[nominal]" with other conditions declared but unused:
 * those build no model variant and change no bit). */
static void nominal_bit_for_bit_with(const char *rel, const char *conds, const char *over)
{
    char *t = tu_read_file(tu_path(rel));
    if (!tu_check(t != NULL, "read %s", rel)) return;
    /* Every constraint and the objective over the nominal condition. */
    char *a = replace_all(t, "design:\n", conds);
    char *b0 = over_all_items(a);
    char ov[64], obj[128];
    snprintf(ov, sizeof ov, ", over: %s}", over);
    snprintf(obj, sizeof obj, "objective: {minimize: isolator_weight, over: %s} ", over);
    char *b = replace_all(b0, ", over: all}", ov);
    char *d = replace_all(b, "objective: isolator_weight ", obj);
    loaded P, R;
    int ok = load_text(t, rel, &P) & load_text(d, "nominal-condition variant", &R);
    if (ok) {
        size_t n = iso_problem_n_vars(P.p), m = iso_problem_n_constraints(P.p);
        tu_check(iso_problem_n_constraints(R.p) == m, "%s: one nominal condition keeps %zu constraints (got %zu)", rel,
                 m, iso_problem_n_constraints(R.p));
        tu_check(strstr(iso_problem_constraint_name(R.p, 0), "[nominal]") != NULL, "condition named: %s",
                 iso_problem_constraint_name(R.p, 0));
        double *x = malloc(n * sizeof *x), *g1 = malloc(2 * (m + 1) * sizeof *g1), *g2 = g1 + m + 1;
        double *j1 = malloc(2 * (m * n + n + 1) * sizeof *j1), *j2 = j1 + m * n + n + 1;
        for (int pt = 0; pt < 2 && iso_problem_n_constraints(R.p) == m; pt++) {
            iso_problem_start(P.p, x);
            if (pt) for (size_t k = 0; k < n; k++) x[k] = 0.3 + 0.4 * (double)k / (double)n;
            double f1, f2;
            iso_problem_eval(P.p, x, &f1, j1 + m * n, g1, j1);
            iso_problem_eval(R.p, x, &f2, j2 + m * n, g2, j2);
            tu_check(f1 == f2 && same_bits(g1, g2, m) && same_bits(j1, j2, m * n + n),
                     "%s point %d: f, g and gradients bit for bit with one nominal condition (f %.17g vs %.17g)", rel,
                     pt, f1, f2);
        }
        iso_opt_settings s;
        iso_spec_optimizer_settings(P.spec, &s);
        iso_opt_result r1, r2;
        char msg[512];
        memset(&r1, 0, sizeof r1);
        memset(&r2, 0, sizeof r2);
        if (tu_check(iso_optimize(P.p, &s, &r1, msg, sizeof msg) == ISO_OK, "%s: optimize: %s", rel, msg) &&
            tu_check(iso_optimize(R.p, &s, &r2, msg, sizeof msg) == ISO_OK, "variant: optimize: %s", msg))
            tu_check(r1.outcome == r2.outcome && r1.f == r2.f && same_bits(r1.x, r2.x, n),
                     "%s: the SLSQP optimum bit for bit with one nominal condition (f %.17g vs %.17g)", rel, r1.f,
                     r2.f);
        iso_opt_result_free(&r1);
        iso_opt_result_free(&r2);
        free(x);
        free(g1);
        free(j1);
    }
    unload(&P);
    unload(&R);
    free(t);
    free(a);
    free(b0);
    free(b);
    free(d);
}

static void nominal_bit_for_bit(const char *rel)
{
    nominal_bit_for_bit_with(rel, "design:\n  conditions:\n    - {name: nominal}\n", "all");
}

/* Five conditions declared, every item over the nominal one alone. */
static void unused_conditions_bit_for_bit(const char *rel)
{
    nominal_bit_for_bit_with(rel,
                             "design:\n  conditions:\n    - {name: nominal}\n    - {name: rpm95, speed: 0.95}\n"
                             "    - {name: fuel, lower_mass_fraction: -0.15}\n"
                             "    - {name: aft_cg, cg_shift: [0.3, 0, 0]}\n"
                             "    - {name: payload, lower_mass: \"3 slug\", cg_shift: [-0.2, -0.1, 0]}\n",
                             "[nominal]");
}

/* ------------------------------------------------------------------------ */
/* Re-solving a robust optimum condition by condition.                      */

typedef struct {
    const char *name;
    double speed, dm_kg, dm_fraction, shift_m[3];
} cond;

/* The variant of the rule in design.h, built independently of the library:
 * the lower body translates by the shift and takes the mass change as a
 * point mass at its cg; the reference aircraft is upper + lower with the
 * diagonal parallel-axis convention (the 1968 problems). */
static void variant_def(const iso_model_def *d0, const cond *c, iso_model_def *d)
{
    *d = *d0;
    iso_body *R = &d->upper, *F = &d->lower, *S = &d->reference;
    F->mass += c->dm_kg + c->dm_fraction * d0->lower.mass;
    for (int a = 0; a < 3; a++) F->cg[a] += c->shift_m[a];
    S->mass = R->mass + F->mass;
    for (int a = 0; a < 3; a++) S->cg[a] = (R->mass * R->cg[a] + F->mass * F->cg[a]) / S->mass;
    for (int i = 0; i < 9; i++) S->inertia[i] = R->inertia[i] + F->inertia[i];
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            if (a != b) continue;
            double rR = 0, rF = 0;
            for (int k = 0; k < 3; k++)
                if (k != a) {
                    rR += (R->cg[k] - S->cg[k]) * (R->cg[k] - S->cg[k]);
                    rF += (F->cg[k] - S->cg[k]) * (F->cg[k] - S->cg[k]);
                }
            S->inertia[a + 3 * a] += R->mass * rR + F->mass * rF;
        }
}

static void scaled_case(const iso_case *c0, double speed, iso_case *c)
{
    *c = *c0;
    c->rotor_omega *= speed;
    for (size_t h = 0; h < c->n_harmonics; h++) c->harmonics[h].omega *= speed;
}

/* Condition c of the tuned spec ts built and solved on its own (model m,
 * case *cc, solution *sol); the two checks are assertions. */
static int solve_condition(const iso_spec *ts, const cond *c, iso_model *m, iso_case *cc, iso_solution *sol)
{
    iso_model_def d;
    variant_def(iso_spec_model_def(ts), c, &d);
    scaled_case(iso_spec_case(ts), c->speed, cc);
    memset(sol, 0, sizeof *sol);
    return tu_check(iso_model_build(m, &d) == ISO_OK, "%s: variant builds", c->name) &&
           tu_check(iso_solve(m, cc, NULL, sol, NULL, 0) == ISO_OK, "%s: variant solves", c->name);
}

/* Optimise a bundled robust problem; write the tuned spec; load it. */
static iso_spec *tuned_of(const char *rel, loaded *L, iso_opt_result *r)
{
    char *t = tu_read_file(tu_path(rel));
    memset(r, 0, sizeof *r);
    if (!tu_check(t != NULL, "read %s", rel) || !load_text(t, rel, L)) {
        free(t);
        return NULL;
    }
    free(t);
    iso_opt_settings s;
    iso_spec_optimizer_settings(L->spec, &s);
    char msg[512];
    if (!tu_check(iso_optimize(L->p, &s, r, msg, sizeof msg) == ISO_OK, "%s: optimize: %s", rel, msg)) return NULL;
    tu_check(r->outcome == ISO_OPT_OPTIMAL, "%s: optimal (got %s)", rel, iso_opt_outcome_name(r->outcome));
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    tu_check(iso_problem_write_spec(L->p, r->x, mem) == ISO_OK, "%s: write the tuned spec", rel);
    fclose(mem);
    iso_spec *ts = iso_spec_create();
    if (!tu_check(iso_spec_load_string(ts, buf, len, "tuned", NULL) == ISO_OK, "%s: tuned spec loads: %s", rel,
                  iso_spec_message(ts))) {
        iso_spec_destroy(ts);
        ts = NULL;
    }
    free(buf);
    return ts;
}

/* The smallest in-plane (x, y, roll, pitch dominant) elastic frequency. */
static double inplane_hz(const iso_solution *s)
{
    double f = INFINITY;
    for (size_t r = 0; r < s->n_elastic; r++) {
        int d = s->dominant[r];
        if (d == ISO_X || d == ISO_Y || d == ISO_ROLL || d == ISO_PITCH) f = fmin(f, s->frequency_hz[r]);
    }
    return f;
}

/* One all-DOF transient run of model m (histories off): input, duration
 * T (s), load factor n (g), steps per period (0: the default). r is
 * cleared first and owned by the caller (iso_transient_result_free); 1
 * when it ran. */
static int run_pulse(const iso_model *m, const iso_case *c, iso_transient_input input, double T, double n, double spp,
                     iso_transient_result *r, const char *what)
{
    iso_transient *tr = iso_transient_create();
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.input = input;
    s.duration_s = T;
    s.load_factor_g = n;
    if (spp > 0) s.steps_per_period = spp;
    s.histories = 0;
    memset(r, 0, sizeof *r);
    int ok = tu_check(tr && iso_transient_run(tr, m, c, &s, r) == ISO_OK, "%s: transient: %s", what,
                      tr ? iso_transient_message(tr) : "out of memory");
    iso_transient_destroy(tr);
    return ok;
}

/* The largest |deflection| of a vertical element under the pulse, plus the
 * static 1 g part (m). */
static double transient_travel(const iso_model *m, const iso_case *c, double static_g, double gust, double T,
                               double static_defl)
{
    iso_transient *tr = iso_transient_create();
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = T;
    s.load_factor_g = gust;
    s.histories = 0;
    iso_transient_result r;
    memset(&r, 0, sizeof r);
    double peak = NAN;
    if (tu_check(iso_transient_run(tr, m, c, &s, &r) == ISO_OK, "transient: %s", iso_transient_message(tr))) {
        peak = 0;
        for (size_t i = 0; i < r.n_elements; i++)
            if (fabs(iso_model_element(m, i)->dir[2]) > 0.5) peak = fmax(peak, fabs(r.travel_m[i]));
    }
    iso_transient_result_free(&r);
    iso_transient_destroy(tr);
    return static_g * static_defl + peak;
}

/* A copy of a problem with conditions evaluates to the same bits; a limit
 * update reaches every condition's scalar of the item. */
static void copy_and_update(loaded *L)
{
    iso_status st;
    iso_problem *c = iso_problem_copy(L->p, &st);
    if (!tu_check(c != NULL, "copy of the robust problem: %d", (int)st)) return;
    size_t n = iso_problem_n_vars(L->p), m = iso_problem_n_constraints(L->p);
    double x[8], f1, f2, *g1 = malloc(2 * m * sizeof *g1), *g2 = g1 + m;
    iso_problem_start(L->p, x);
    iso_problem_eval(L->p, x, &f1, NULL, g1, NULL);
    iso_problem_eval(c, x, &f2, NULL, g2, NULL);
    tu_check(n <= 8 && f1 == f2 && same_bits(g1, g2, m), "the copy evaluates to the same bits");
    size_t i = iso_problem_find_constraint(c, "static_deflection");
    if (tu_check(i != ISO_NOT_FOUND, "static_deflection found")) {
        tu_check(iso_problem_update_constraint_limit(c, i, 0.2 * IN) == ISO_OK, "update the limit");
        iso_problem_eval(c, x, &f2, NULL, g2, NULL);
        int k = 0;
        for (size_t s = 0; s < m; s++)
            if (!strcmp(iso_problem_constraint_quantity(c, s), "static_deflection")) {
                k++;
                tu_close(g2[s], (g1[s] + 1) / 2 - 1, 1e-12, 1e-15, "%s after the update",
                         iso_problem_constraint_name(c, s));
            }
        tu_check(k == 4, "static_deflection over 5 conditions is 4 scalars (rpm95 is the nominal's): %d", k);
    }
    free(g1);
    iso_problem_destroy(c);
}

static void robust_case01(void)
{
    const char *rel = "problems/kaman1968/tune-case01-robust.yaml";
    loaded L;
    iso_opt_result r;
    iso_spec *ts = tuned_of(rel, &L, &r);
    if (ts) copy_and_update(&L);
    const cond cs[5] = {{"nominal", 1, 0, 0, {0, 0, 0}},
                        {"rpm95", 0.95, 0, 0, {0, 0, 0}},
                        {"fuel", 1, 0, -0.15, {0, 0, 0}},
                        {"aft_cg", 1, 0, 0, {0.3 * FT, 0, 0}},
                        {"payload", 1, 3 * SLUG, 0, {-0.2 * FT, -0.1 * FT, 0}}};
    const double wts[5] = {1, 1, 1, 1, 0.5};
    const int in_instab[5] = {1, 1, 0, 0, 1};
    double lnE2[3] = {0, 0, 0}, W = 0;
    const int dirs2[3] = {ISO_PITCH, ISO_X, ISO_Z};
    const double tol = 1e-6;
    for (int k = 0; ts && k < 5; k++) {
        iso_case c;
        iso_model *m = iso_model_create();
        iso_solution sol;
        if (solve_condition(ts, &cs[k], m, &c, &sol)) {
            double frev = c.rotor_omega / (2 * ISO_PI);
            tu_check(sol.static_deflection_m <= 0.10 * IN * (1 + tol), "%s: static deflection %.6f in <= 0.10",
                     cs[k].name, sol.static_deflection_m / IN);
            static const int five[5] = {ISO_PITCH, ISO_X, ISO_Z, ISO_Y, ISO_ROLL};
            for (int q = 0; q < 5; q++)
                tu_check(sol.effectivity[0][five[q]] >= 0.90 * (1 - tol), "%s: E_%s(1/rev) = %.6f >= 0.90",
                         cs[k].name, iso_direction_name(five[q]), sol.effectivity[0][five[q]]);
            for (int q = 0; q < 2; q++)
                tu_check(sol.effectivity[1][five[q]] >= 1.0 * (1 - tol), "%s: E_%s(N/rev) = %.6f >= 1",
                         cs[k].name, iso_direction_name(five[q]), sol.effectivity[1][five[q]]);
            for (int q = 0; q < 3; q++) lnE2[q] += wts[k] * log(sol.effectivity[2][dirs2[q]]);
            W += wts[k];
            for (size_t e = 0; e < sol.n_elastic; e++)
                tu_check(sol.frequency_hz[e] >= 1.05 * frev * (1 - tol), "%s: mode %zu %.4f Hz >= 1.05 x 1/rev",
                         cs[k].name, e + 1, sol.frequency_hz[e]);
            double trav = transient_travel(m, &c, 1.0, 3.0, 0.6, sol.static_deflection_m);
            tu_check(trav <= 0.5 * IN, "%s: travel (transient module) %.6f in <= 0.5", cs[k].name, trav / IN);
            if (in_instab[k]) {
                double center = inplane_hz(&sol) / frev + 0.2;
                tu_check(center >= 1.0 + 0.15 - tol, "%s: center of instability %.4f/rev >= 1.15", cs[k].name, center);
            }
            printf("  case 1 robust, %-8s: delta %.5f in, E(1/rev) min %.4f, E_pitch(N/rev) %.3f, travel %.4f in\n",
                   cs[k].name, sol.static_deflection_m / IN,
                   fmin(fmin(sol.effectivity[0][ISO_PITCH], sol.effectivity[0][ISO_X]),
                        fmin(sol.effectivity[0][ISO_Y], fmin(sol.effectivity[0][ISO_Z], sol.effectivity[0][ISO_ROLL]))),
                   sol.effectivity[1][ISO_PITCH], trav / IN);
        }
        iso_solution_free(&sol);
        iso_model_destroy(m);
    }
    if (ts)
        for (int q = 0; q < 3; q++)
            tu_check(lnE2[q] / W >= -tol, "weighted mean ln E_%s(2N/rev) = %.6f >= 0", iso_direction_name(dirs2[q]),
                     lnE2[q] / W);
    iso_spec_destroy(ts);
    iso_opt_result_free(&r);
    unload(&L);
}

static void compound_goal(void)
{
    const char *rel = "problems/kaman1968/tune-case27-compound.yaml";
    loaded L;
    iso_opt_result r;
    iso_spec *ts = tuned_of(rel, &L, &r);
    const cond cs[2] = {{"rpm85", 0.85, 0, 0, {0, 0, 0}}, {"rpm100", 1.0, 0, 0, {0, 0, 0}}};
    double Ez[2] = {NAN, NAN};
    const double tol = 1e-6;
    for (int k = 0; ts && k < 2; k++) {
        iso_case c;
        iso_model *m = iso_model_create();
        iso_solution sol;
        if (solve_condition(ts, &cs[k], m, &c, &sol)) {
            static const int five[5] = {ISO_PITCH, ISO_X, ISO_Z, ISO_Y, ISO_ROLL};
            for (int q = 0; q < 5; q++)
                tu_check(sol.effectivity[0][five[q]] >= 0.90 * (1 - tol), "compound %s: E_%s(1/rev) = %.6f >= 0.90",
                         cs[k].name, iso_direction_name(five[q]), sol.effectivity[0][five[q]]);
            for (int q = 0; q < 2; q++)
                tu_check(sol.effectivity[1][five[q]] >= 1.0 * (1 - tol), "compound %s: E_%s(N/rev) = %.6f >= 1",
                         cs[k].name, iso_direction_name(five[q]), sol.effectivity[1][five[q]]);
            for (int h = 2; h < 5; h++)
                for (int q = 0; q < 5; q++)
                    tu_check(sol.effectivity[h][five[q]] >= 1.0 * (1 - tol), "compound %s: E_%s(%s) = %.6f >= 1",
                             cs[k].name, iso_direction_name(five[q]), sol.harmonics[h].label,
                             sol.effectivity[h][five[q]]);
            tu_check(sol.static_deflection_m <= 0.16 * IN * (1 + tol), "compound: deflection %.5f in <= 0.16",
                     sol.static_deflection_m / IN);
            tu_check(sol.isolator_weight_n <= 120 * LBF * (1 + tol), "compound: bar weight %.4f lb <= 120",
                     sol.isolator_weight_n / LBF);
            Ez[k] = sol.effectivity[1][ISO_Z];
            printf("  compound goal, %-6s: E_z(N/rev) %.4f, E(1/rev) min %.4f, E_x(2N/rev) %.3f\n", cs[k].name, Ez[k],
                   fmin(fmin(sol.effectivity[0][ISO_PITCH], sol.effectivity[0][ISO_X]),
                        fmin(sol.effectivity[0][ISO_Y], fmin(sol.effectivity[0][ISO_Z], sol.effectivity[0][ISO_ROLL]))),
                   sol.effectivity[2][ISO_X]);
        }
        iso_solution_free(&sol);
        iso_model_destroy(m);
    }
    /* The goal is met (E_z >= 3.0 at both ends); the value the README reports. */
    double mn = fmin(Ez[0], Ez[1]);
    /* Inside the band E_z is higher (the notch sits near 89 % rpm): the ends
     * are the worst case over 85-100 %. */
    for (int k = 1; ts && k < 6; k++) {
        double sp = 0.85 + 0.025 * k;
        iso_case c;
        scaled_case(iso_spec_case(ts), sp, &c);
        iso_model *m = iso_model_create();
        iso_solution sol;
        memset(&sol, 0, sizeof sol);
        if (iso_model_build(m, iso_spec_model_def(ts)) == ISO_OK && iso_solve(m, &c, NULL, &sol, NULL, 0) == ISO_OK)
            tu_check(sol.effectivity[1][ISO_Z] >= mn, "compound: E_z(N/rev) at %.3f of rpm %.4f >= the ends' %.4f", sp,
                     sol.effectivity[1][ISO_Z], mn);
        else
            tu_check(0, "compound at %.3f rpm solves", sp);
        iso_solution_free(&sol);
        iso_model_destroy(m);
    }
    tu_check(mn >= 3.0, "compound goal: min E_z(N/rev) at 85 and 100 %% rpm = %.4f >= 3.0", mn);
    tu_close(mn, 3.2700, 1e-3, 0, "compound goal: min E_z(N/rev) at the SLSQP optimum");
    /* The objective is the soft-min: below the true minimum by at most ln(2)/20. */
    double soft = exp(-iso_problem_objective_si(L.p));
    iso_problem_eval(L.p, r.x, &r.f, NULL, NULL, NULL);
    soft = exp(-iso_problem_objective_si(L.p));
    tu_check(soft <= mn * (1 + 1e-12) && soft >= mn * exp(-log(2.0) / 20) * (1 - 1e-12),
             "soft-min %.5f within ln(2)/20 below the true min %.5f", soft, mn);
    iso_spec_destroy(ts);
    iso_opt_result_free(&r);
    unload(&L);
}

/* ------------------------------------------------------------------------ */
/* travel and instability_margin against the analyses.                      */

static const char *design_of_case =
    "design:\n"
    "  variables:\n"
    "    - {name: K, field: K, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], range: [0.5, 2], scale: log}\n"
    "    - {name: R_over_r, field: rho, j: uniform, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], bounds: [-12, -3]}\n"
    "objective: isolator_weight\n"
    "constraints:\n";

/* The value of constraint 0..m-1 of a spec text at its start, in report units. */
static int values_at_start(const char *text, const char *name, double *v, size_t nmax, size_t *m, loaded *L)
{
    if (!load_text(text, name, L)) return 0;
    size_t n = iso_problem_n_vars(L->p);
    *m = iso_problem_n_constraints(L->p);
    double x[8], g[64], f;
    iso_problem_start(L->p, x);
    if (*m > nmax || n > 8 || iso_problem_eval(L->p, x, &f, NULL, g, NULL) != ISO_OK) return 0;
    for (size_t i = 0; i < *m; i++) iso_problem_constraint_report(L->p, i, g, &v[i], NULL, NULL);
    return 1;
}

static void travel_case33(void)
{
    char *base = case_text("problems/kaman1968/case33.yaml");
    if (!tu_check(base != NULL, "case 33")) return;
    size_t len = strlen(base) + 1024;
    char *t = malloc(len);
    snprintf(t, len, "%s%s  - {quantity: travel, load_factor: 0, gust: 3.0, duration: \"0.6 s\", max: \"1 in\"}\n",
             base, design_of_case);
    loaded L;
    double v[64];
    size_t m = 0;
    if (values_at_start(t, "case33 travel", v, 64, &m, &L)) {
        const iso_model *mod = iso_problem_model(L.p);
        iso_transient *tr = iso_transient_create();
        iso_transient_settings s;
        iso_transient_settings_default(&s);
        s.duration_s = 0.6;
        s.load_factor_g = 3.0;
        s.histories = 0;
        iso_transient_result r;
        memset(&r, 0, sizeof r);
        if (tu_check(iso_transient_run(tr, mod, iso_spec_case(L.spec), &s, &r) == ISO_OK, "case 33 transient")) {
            double peak = fabs(r.steady_m) / IN;
            printf("  travel, case 33 +3.0 g 1/2 sin^2 0.6 s: closed form %.6f in, transient module %.6f in "
                   "(published 0.137760), ratio %.5f\n", v[0], peak, v[0] / peak);
            /* The envelope is above the computed peak and within 3 %. */
            tu_check(v[0] >= peak * (1 - 1e-6) && v[0] <= peak * 1.02,
                     "case 33: travel %.6f in vs the transient peak %.6f in (envelope, within 2 %%)", v[0], peak);
            tu_close(v[0], 0.137760, 0.02, 0, "case 33: travel vs the published 0.137760 in");
        }
        iso_transient_result_free(&r);
        iso_transient_destroy(tr);
        gradient_check_loaded(&L, "case33 travel");
    }
    unload(&L);
    free(t);
    free(base);
}

/* The center of instability from the instability_margin constraints at
 * range_top 1 and min 0.05: in-plane modes give center - 1, the others 2 x
 * the limit (0.1); the lowest in-plane one. */
static double center_of(const double *v, size_t m)
{
    double c = INFINITY;
    for (size_t i = 0; i < m; i++)
        if (v[i] != 0.1) c = fmin(c, v[i] + 1.0);
    return c;
}

static void instability_published(void)
{
    static const char *files[3] = {"problems/kaman1968/case01.yaml", "problems/kaman1968/case02.yaml",
                                   "problems/kaman1968/case03.yaml"};
    static const double inplane[3] = {1.745, 2.310, 2.670}, center[3] = {1.945, 2.510, 2.870};
    for (int k = 0; k < 3; k++) {
        char *base = case_text(files[k]);
        if (!tu_check(base != NULL, "%s", files[k])) continue;
        size_t len = strlen(base) + 1024;
        char *t = malloc(len);
        snprintf(t, len, "%s%s  - {quantity: instability_margin, min: 0.05, range_top: 1.0}\n", base, design_of_case);
        loaded L;
        double v[64];
        size_t m = 0;
        if (values_at_start(t, files[k], v, 64, &m, &L)) {
            double c = center_of(v, m);
            iso_solution sol;
            memset(&sol, 0, sizeof sol);
            const iso_case *cs = iso_spec_case(L.spec);
            if (tu_check(iso_solve(iso_problem_model(L.p), cs, NULL, &sol, NULL, 0) == ISO_OK, "solve")) {
                double ip = inplane_hz(&sol) / (cs->rotor_omega / (2 * ISO_PI));
                printf("  instability, case %d: in-plane %.4f/rev (published %.3f), center %.4f/rev (%.3f)\n", k + 1,
                       ip, inplane[k], c, center[k]);
                tu_close(c, ip + 0.2, 1e-9, 0, "case %d: center = iso_solve's in-plane frequency + 0.200", k + 1);
                tu_close(c, center[k], 0.01, 0, "case %d: center vs Table XXIII", k + 1);
            }
            iso_solution_free(&sol);
            gradient_check_loaded(&L, files[k]);
        }
        unload(&L);
        free(t);
        free(base);
    }
}

/* instability_margin's lag_per_rev defaults to the rotor's lag_frequency
 * when the spec gives one, so the constraint and solve's
 * mechanical_instability use the same lag frequency: case 1 with
 * rotor.lag_frequency 0.3/rev, the constraint's center against iso_solve's
 * center (in-plane + 0.3), and an explicit lag_per_rev still overriding it. */
static void instability_rotor_lag(void)
{
    char *base = case_text("problems/kaman1968/case01.yaml");
    if (!tu_check(base != NULL, "case 1")) return;
    char *rot = replace_all(base, "rotor: {blades: 2, speed: \"413 rpm\"}",
                            "rotor: {blades: 2, speed: \"413 rpm\", lag_frequency: 0.3/rev}");
    tu_check(strstr(rot, "lag_frequency: 0.3/rev") != NULL, "case 1 with a rotor lag frequency");
    for (int explicit_lag = 0; explicit_lag < 2; explicit_lag++) {
        size_t len = strlen(rot) + 1024;
        char *t = malloc(len);
        snprintf(t, len, "%s%s  - {quantity: instability_margin, min: 0.05, range_top: 1.0%s}\n", rot, design_of_case,
                 explicit_lag ? ", lag_per_rev: 0.25" : "");
        loaded L;
        double v[64];
        size_t m = 0;
        if (values_at_start(t, "case 1, lag 0.3/rev", v, 64, &m, &L)) {
            double c = center_of(v, m);
            iso_solution sol;
            memset(&sol, 0, sizeof sol);
            const iso_case *cs = iso_spec_case(L.spec);
            if (tu_check(iso_solve(iso_problem_model(L.p), cs, NULL, &sol, NULL, 0) == ISO_OK, "solve")) {
                tu_close(sol.lag_frequency_per_rev, 0.3, 1e-12, 0, "solve's lag frequency per rev");
                tu_check(!sol.lag_default, "solve: the lag frequency is the rotor's, not the default");
                double want = explicit_lag ? sol.instability_center_per_rev - 0.3 + 0.25 : sol.instability_center_per_rev;
                tu_close(c, want, 1e-9, 0, "constraint center (lag_per_rev %s) vs iso_solve's center",
                         explicit_lag ? "0.25 given" : "default: the rotor's 0.3");
            }
            iso_solution_free(&sol);
        }
        unload(&L);
        free(t);
    }
    free(rot);
    free(base);
}

/* Every aggregation form on one problem (tune-case01 plus conditions): a
 * scalar over:, a weighted objective term, a worst-case effectivity term,
 * weighted effectivity and instability constraints, frequency separation
 * at a rotor-speed condition. Gradients vs finite differences. */
static void mixed_forms(void)
{
    char *t = tu_read_file(tu_path("problems/kaman1968/tune-case01.yaml"));
    if (!tu_check(t != NULL, "tune-case01")) return;
    char *a = replace_all(t, "design:\n",
                          "design:\n  conditions:\n    - {name: nominal}\n    - {name: rpm85, speed: 0.85}\n"
                          "    - {name: fuel, lower_mass_fraction: -0.15}\n"
                          "    - {name: aft_cg, cg_shift: [\"0.3 ft\", 0, 0]}\n"
                          "    - {name: payload, lower_mass: \"3 slug\", cg_shift: [-0.2, -0.1, 0], weight: 0.5}\n");
    char *b = replace_all(a, "objective: isolator_weight                 # total bar weight (min)",
                          "objective:\n  - {minimize: isolator_weight}\n"
                          "  - {maximize: effectivity, at: N/rev, direction: x, over: [rpm85, nominal], weight: 0.1}\n"
                          "  - {maximize: effectivity, at: 1/rev, direction: z, over: all, aggregate: weighted, "
                          "weight: 0.1}\n  - {minimize: static_deflection, over: fuel, weight: 0.1}");
    char *c = replace_all(b, "  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}\n",
                          "  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}\n"
                          "  - {quantity: effectivity, at: [2N/rev], directions: [z], min: 1.0, over: all, "
                          "aggregate: weighted}\n"
                          "  - {quantity: frequency_separation, min: 0.02, of: 1/rev, over: [rpm85, fuel]}\n"
                          "  - {quantity: instability_margin, min: 0.15, over: all, aggregate: weighted}\n"
                          "  - {quantity: travel, gust: 3, duration: \"0.6 s\", max: \"0.5 in\", over: all, "
                          "aggregate: weighted}\n");
    tu_check(strstr(c, "frequency_separation") && strstr(c, "over: [rpm85, nominal]"), "mixed-forms spec built");
    gradient_check_text(c, "tune-case01 with every aggregation form");
    free(t);
    free(a);
    free(b);
    free(c);
}

/* Spec errors of the conditions and items, each at its key. */
static void spec_errors(void)
{
    char *base = case_text("problems/kaman1968/case01.yaml");
    if (!tu_check(base != NULL, "case 1")) return;
    static const struct {
        const char *conds, *con, *expect;
    } bad[] = {
        {"", "{quantity: static_deflection, max: \"0.1 in\", over: all}", "over needs design.conditions"},
        {"  conditions:\n    - {name: a}\n", "{quantity: static_deflection, max: \"0.1 in\", over: [b]}",
         "no condition is named \"b\""},
        {"  conditions:\n    - {name: a}\n", "{quantity: static_deflection, max: \"0.1 in\", aggregate: worst}",
         "aggregate needs over"},
        {"  conditions:\n    - {name: a}\n",
         "{quantity: static_deflection, max: \"0.1 in\", over: all, aggregate: mean}", "expected worst or weighted"},
        {"  conditions:\n    - {name: a}\n    - {name: a, speed: 0.9}\n",
         "{quantity: static_deflection, max: \"0.1 in\"}", "duplicate condition name"},
        {"  conditions:\n    - {name: a, lower_mass_fraction: -1.5}\n",
         "{quantity: static_deflection, max: \"0.1 in\"}", "must stay positive"},
        {"  conditions:\n    - {name: a, speed: -1}\n", "{quantity: static_deflection, max: \"0.1 in\"}",
         "speed"},
        {"  conditions:\n    - {name: a, cg_shift: [1, 2]}\n", "{quantity: static_deflection, max: \"0.1 in\"}",
         "[dx, dy, dz]"},
        {"  conditions:\n    - {name: a, mass: 3}\n", "{quantity: static_deflection, max: \"0.1 in\"}",
         "unknown key \"mass\""},
        {"", "{quantity: travel, gust: 3, max: \"1 in\"}", "duration"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        size_t len = strlen(base) + 2048;
        char *t = malloc(len);
        snprintf(t, len,
                 "%sdesign:\n%s  variables:\n    - {name: K, field: K, elements: [\"DAVI-* vert\"], range: [0.5, 2]}\n"
                 "objective: isolator_weight\nconstraints:\n  - %s\n",
                 base, bad[i].conds, bad[i].con);
        iso_spec *sp = iso_spec_create();
        iso_status st = iso_spec_load_string(sp, t, strlen(t), "bad.yaml", NULL);
        tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), bad[i].expect) &&
                     strstr(iso_spec_message(sp), "bad.yaml:"),
                 "bad spec %zu refused with \"%s\" at a location (got %d: %s)", i, bad[i].expect, (int)st,
                 iso_spec_message(sp));
        iso_spec_destroy(sp);
        free(t);
    }
    /* min_effectivity keeps its own band. */
    size_t len = strlen(base) + 2048;
    char *t = malloc(len);
    snprintf(t, len,
             "%sdesign:\n  conditions:\n    - {name: a}\n  variables:\n    - {name: K, field: K, elements: "
             "[\"DAVI-* vert\"], range: [0.5, 2]}\nobjective: {maximize: min_effectivity, at: N/rev, direction: z, "
             "speed_band: [0.9, 1.0], over: all}\n",
             base);
    iso_spec *sp = iso_spec_create();
    tu_check(iso_spec_load_string(sp, t, strlen(t), "band.yaml", NULL) == ISO_ERR_SPEC &&
                 strstr(iso_spec_message(sp), "own speed band"),
             "min_effectivity refuses over: %s", iso_spec_message(sp));
    iso_spec_destroy(sp);
    free(t);
    free(base);
}

/* travel on an uneven layout, per element (docs/physics.md, "Travel").
 * (a) Springs only, the lower cg 0.3 ft aft and 0.1 ft left of four equal
 *     vertical springs at x, y = +-1 ft, the in-plane springs at the lower
 *     cg's height (so pitch and roll stretch them not at all): the trimmed
 *     static part is the lower body hanging on the springs, by the lever
 *     rule d_i = m_F g / (4 k) (1 + 0.3 x_i - 0.1 y_i) (x_i, y_i in ft),
 *     and the travel check's static share (iso_transient_travel, the upper
 *     body held) is the same figure by another solve.
 * (b) DAVIs on the same offset bodies (tests/data/design/grad-travel-offset.yaml):
 *     the pulse's part, at a pulse long against every period (T = 100 s:
 *     DAF - 1 < 1e-6), is the transient module's held ramp, element by
 *     element (its quasi-static deflection of the held load). */
static const char *offset_springs =
    "isotune: 1\nname: offset springs\nunits: imperial\ngravity: \"32.2 ft/s^2\"\n"
    "rotor: {blades: 2, speed: \"413 rpm\"}\n"
    "upper: {mass: \"12.42 slug\", inertia: {xx: 3.56, yy: 3.6, zz: 0.13}, cg: [0, 0, 1.5]}\n"
    "lower: {mass: \"49.69 slug\", inertia: {xx: 101.5, yy: 485.5, zz: 491.9}, cg: [0.3, -0.1, -0.375]}\n"
    "hub: [0, 0, 2]\n"
    "isolators:\n"
    "  - {type: spring, name: V, dir: z, K: \"100000 lbf/ft\", at: [[-1, -1, 0.5], [1, -1, 0.5], [1, 1, 0.5], [-1, 1, 0.5]]}\n"
    "  - {type: spring, name: X, dir: x, K: \"50000 lbf/ft\", at: [[0, 1, -0.375], [0, -1, -0.375]]}\n"
    "  - {type: spring, name: Y, dir: y, K: \"50000 lbf/ft\", at: [[1, 0, -0.375], [-1, 0, -0.375]]}\n"
    "design:\n  variables:\n    - {name: K, field: K, elements: [\"V-*\"], range: [0.5, 2], scale: log}\n"
    "objective:\n  - {minimize: static_deflection}\n"
    "constraints:\n  - {quantity: travel, load_factor: 1, gust: 0, max: \"1 in\"}\n"; /* no pulse: no duration */

static void travel_offset_cg(void)
{
    loaded L;
    double v[64];
    size_t m = 0;
    const double xs[4] = {-1, 1, 1, -1}, ys[4] = {-1, -1, 1, 1};
    if (values_at_start(offset_springs, "offset springs", v, 64, &m, &L) &&
        tu_check(m == 8, "offset springs: one travel scalar per element (%zu)", m)) {
        const iso_model *mod = iso_problem_model(L.p);
        const iso_case *c = iso_spec_case(L.spec);
        double mF = 49.69 * 14.5939029372064, k = 100000 * 4.4482216152605 / 0.3048, g = 32.2 * 0.3048;
        iso_transient_result r;
        int ran = run_pulse(mod, c, ISO_TRANSIENT_SIN2, 0.6, 1, 0, &r, "offset springs");
        for (size_t i = 0; i < 4; i++) {
            double lever = mF * g / (4 * k) * (1 + 0.3 * xs[i] - 0.1 * ys[i]);
            tu_close(v[i] * IN, lever, 1e-10, 0, "offset springs: V-%zu static %.6f in = the lever rule", i + 1, v[i]);
            iso_travel_check ck;
            if (ran && iso_transient_travel(mod, c, &r, i, 0, NULL, &ck) == ISO_OK)
                tu_close(v[i] * IN, fabs(ck.static_1g_m), 1e-10, 0, "offset springs: V-%zu = the check's static share",
                         i + 1);
        }
        for (size_t i = 4; i < 8; i++)
            tu_check(fabs(v[i]) * IN <= 1e-12 * mF * g / k, "offset springs: in-plane spring %zu unstretched (%g in)",
                     i + 1, v[i]);
        printf("  travel, offset springs (1 g, static): V %.6f %.6f %.6f %.6f in; even split %.6f in\n", v[0], v[1],
               v[2], v[3], mF * g / (4 * k) / IN);
        iso_transient_result_free(&r);
        gradient_check_loaded(&L, "offset springs travel");
    }
    unload(&L);

    char *t = tu_read_file(tu_path("tests/data/design/grad-travel-offset.yaml"));
    if (!tu_check(t != NULL, "read grad-travel-offset.yaml")) return;
    char *cut = strstr(t, "\nconstraints:");
    if (!tu_check(cut != NULL, "grad-travel-offset.yaml has constraints")) {
        free(t);
        return;
    }
    strcpy(cut, "\nconstraints:\n  - {quantity: travel, load_factor: 0, gust: 2.0, duration: \"100 s\", max: \"1 in\"}\n");
    if (values_at_start(t, "offset DAVIs", v, 64, &m, &L) &&
        tu_check(m == 12, "offset DAVIs: one travel scalar per element (%zu)", m)) {
        const iso_model *mod = iso_problem_model(L.p);
        iso_transient_result r;
        if (run_pulse(mod, iso_spec_case(L.spec), ISO_TRANSIENT_RAMP, 0.6, 2.0, 0, &r, "offset DAVIs, ramp")) {
            double vmax = 0, vmin = INFINITY;
            for (size_t i = 0; i < m; i++) {
                tu_close(v[i] * IN, fabs(r.steady_deflection_m[i]), 2e-6, 1e-15,
                         "offset DAVIs: %s pulse part = the held ramp's quasi-static deflection",
                         iso_model_element(mod, i)->name);
                if (fabs(iso_model_element(mod, i)->dir[2]) == 1) {
                    vmax = fmax(vmax, v[i]);
                    vmin = fmin(vmin, v[i]);
                }
            }
            printf("  travel, offset DAVIs (2 g held): vertical %.6f to %.6f in\n", vmin, vmax);
        }
        iso_transient_result_free(&r);
    }
    unload(&L);
    /* (c) Each bar's stroke, |1 - rho| n d_b, takes the bar's own hanging
     * deflection: the travel check's static share of that element. */
    strcpy(cut, "\nconstraints:\n  - {quantity: stroke, load_factor: 2.0, max: \"2 in\"}\n");
    if (values_at_start(t, "offset strokes", v, 64, &m, &L) && tu_check(m == 4, "offset strokes: 4 bars (%zu)", m)) {
        const iso_model *mod = iso_problem_model(L.p);
        const iso_case *c = iso_spec_case(L.spec);
        iso_transient_result r;
        if (run_pulse(mod, c, ISO_TRANSIENT_SIN2, 0.6, 1, 0, &r, "offset strokes")) {
            size_t b = 0;
            double lo = INFINITY, hi = 0;
            for (size_t i = 0; i < iso_model_n_elements(mod) && b < m; i++) {
                const iso_element *el = iso_model_element(mod, i);
                if (el->kind == ISO_ELEMENT_SPRING || el->shares_mass_with >= 0) continue;
                iso_travel_check ck;
                if (tu_check(iso_transient_travel(mod, c, &r, i, 0, NULL, &ck) == ISO_OK, "offset strokes: check %s",
                             el->name))
                    tu_close(v[b] * IN, fabs(1 - el->rho) * 2.0 * fabs(ck.static_1g_m), 1e-10, 0,
                             "offset strokes: %s = |1 - rho| 2 g x the check's static share", el->name);
                lo = fmin(lo, v[b]);
                hi = fmax(hi, v[b]);
                b++;
            }
            printf("  stroke, offset DAVIs (2 g): %.5f to %.5f in\n", lo, hi);
        }
        iso_transient_result_free(&r);
    }
    unload(&L);
    free(t);
}

/* A condition dropped from an item as a duplicate (a speed condition shares
 * the nominal variant, so its static deflection is the nominal one) gives
 * its weight to the one kept: the weighted mean with weights 1 (nominal),
 * 3 (slow) and 1 (heavy) is (4 d_0 + d_h) / 5. Before the fix the slow
 * condition's weight was dropped with it and the item read (d_0 + d_h) / 2
 * (2.52497 against 2.40843 mm on an SI layout). */
static void weighted_duplicate(void)
{
    char *base = case_text("problems/kaman1968/case01.yaml");
    if (!tu_check(base != NULL, "case 1")) return;
    const char *tail =
        "design:\n"
        "  conditions:\n"
        "    - {name: nominal}\n"
        "    - {name: slow, speed: 0.9, weight: 3}\n"
        "    - {name: heavy, lower_mass: \"8 slug\"}\n"
        "  variables:\n"
        "    - {name: K, field: K, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], range: [0.5, 2], scale: log}\n"
        "objective: isolator_weight\n"
        "constraints:\n"
        "  - {quantity: static_deflection, max: \"1 in\", over: all, aggregate: weighted}\n"
        "  - {quantity: static_deflection, max: \"1 in\"}\n"
        "  - {quantity: static_deflection, max: \"1 in\", over: heavy}\n"
        "  - {quantity: stroke, load_factor: 1, max: \"9 in\", over: all, aggregate: weighted}\n"
        "  - {quantity: stroke, load_factor: 1, max: \"9 in\"}\n"
        "  - {quantity: stroke, load_factor: 1, max: \"9 in\", over: heavy}\n";
    size_t len = strlen(base) + strlen(tail) + 1;
    char *t = malloc(len);
    snprintf(t, len, "%s%s", base, tail);
    loaded L;
    double v[64];
    size_t m = 0;
    if (values_at_start(t, "weighted duplicate", v, 64, &m, &L) &&
        tu_check(m == 15, "weighted duplicate: %zu constraints (3 + 3 x 4 bars)", m)) {
        tu_close(v[0], (4 * v[1] + v[2]) / 5, 1e-12, 0,
                 "static deflection weighted 1/3/1 over nominal, slow (nominal variant), heavy");
        for (size_t b = 0; b < 4; b++)
            tu_close(v[3 + b], (4 * v[7 + b] + v[11 + b]) / 5, 1e-12, 0, "stroke of bar %zu weighted 1/3/1", b);
    }
    unload(&L);
    free(t);
    free(base);
}

/* The travel where the pulse unloads a preloaded element
 * (tests/data/design/travel-opposite.yaml): per element the static part s
 * = |n_s s_i| alone, the pulse alone at 0.4 s and 0.6 s (g4, g6 =
 * 0.1 DAF(T) |p_i|, DAF = 1/(1 - a/T^2), so a = (g4 - g6)/(g4/0.16 -
 * g6/0.36)), and both, c. With one sign c = s + g4; with opposite signs
 * c = max(|s - g4|, s + g4 (DAF - 1)/DAF), never below s. Before the fix c
 * was |s - g4|: 0.00040 in for LAT-1 against s = 0.00085 in. */
/* Where the pulse unloads a preloaded element (tests/data/design/travel-opposite.yaml),
 * each element's travel at 1 g + 0.1 g (0.4 s) against its parts computed
 * by other means: s the static part (the quantity with gust 0, checked by
 * the lever rule above), p the pulse's quasi-static part (the transient
 * module's held ramp), P = t_i . (K - W^2 M)^-1 f by a direct LAPACK solve
 * (the quantity sums the modes):
 *     travel = m_S g max(|n_s s + n_g P|, |n_s s - n_g (P - p)|, |n_s s|),
 * never below the static deflection the element starts the pulse from. */
void dgesv_(int *n, int *nrhs, double *a, int *lda, int *ipiv, double *b, int *ldb, int *info);
static void travel_opposite(void)
{
    char *t = case_text("tests/data/design/travel-opposite.yaml");
    if (!tu_check(t != NULL, "travel-opposite.yaml")) return;
    loaded L;
    double v[64];
    size_t m = 0;
    if (values_at_start(t, "travel-opposite", v, 64, &m, &L) && tu_check(m == 40, "travel-opposite: %zu constraints", m)) {
        const iso_model *mod = iso_problem_model(L.p);
        const iso_model_def *def = iso_spec_model_def(L.spec);
        const iso_case *c = iso_spec_case(L.spec);
        size_t ne = 10, nopp = 0, nfar = 0;
        int n = (int)iso_model_ndof(mod), one = 1, info = -1, ip[ISO_MAX_DOF];
        const double *M = iso_model_mass_matrix(mod), *K = iso_model_stiffness_matrix(mod), *f = iso_model_hub_load(mod, 2);
        double A[ISO_MAX_DOF * ISO_MAX_DOF], w[ISO_MAX_DOF], W = 6.283185307179586 / 0.4;
        for (int k = 0; k < n * n; k++) A[k] = K[k] - W * W * M[k];
        for (int k = 0; k < n; k++) w[k] = f[k];
        dgesv_(&n, &one, A, &n, ip, w, &n, &info);
        iso_transient_result r;
        double load = (def->upper.mass + def->lower.mass) * c->gravity / IN; /* in per (m per N) */
        if (tu_check(info == 0, "travel-opposite: (K - W^2 M) w = f solves (info %d)", info) &&
            run_pulse(mod, c, ISO_TRANSIENT_RAMP, 0.6, 1, 0, &r, "travel-opposite, held ramp")) {
            for (size_t i = 0; i < ne; i++) {
                double ga[6], gb[6], P = 0;
                iso_element_rows(iso_model_element(mod, i), def->upper.cg, def->lower.cg, ga, gb);
                for (int k = 0; k < 6; k++) P += ga[k] * w[k] - gb[k] * w[6 + k];
                double p = r.steady_deflection_m[i] / r.load_n; /* per unit hub force */
                double sg = v[i] / load; /* |s| per unit hub force */
                /* s's sign: the static part and the pulse's share it where
                 * the pulse loads the element further (the quantity at 1 g
                 * + 0.1 g is then above both alone). Try both signs: the
                 * formula with the right one is the quantity's. */
                double best = INFINITY, val = NAN;
                int far = 0, opp = 0;
                for (int sign = -1; sign <= 1; sign += 2) {
                    double s = sign * sg, u = s + 0.1 * P, ur = s - 0.1 * (P - p);
                    double e = load * fmax(fmax(fabs(u), fabs(ur)), fabs(s));
                    if (fabs(e - v[3 * ne + i]) < best) {
                        best = fabs(e - v[3 * ne + i]);
                        val = e;
                        far = fabs(ur) > fabs(u);
                        opp = s * p < 0;
                    }
                }
                nfar += (size_t)far;
                nopp += (size_t)opp;
                tu_check(v[3 * ne + i] >= v[i] * (1 - 1e-12), "travel element %zu at 1 g + 0.1 g: %.9g in, not below its 1 g %.9g in",
                         i, v[3 * ne + i], v[i]);
                tu_close(v[3 * ne + i], val, 1e-8, 1e-15, "travel element %zu at 1 g + 0.1 g against s, p and P by other means", i);
                tu_close(v[ne + i], load * 0.1 * fmax(fabs(P), fabs(P - p)), 1e-8, 1e-15,
                         "travel element %zu, the pulse alone (0.4 s): max(|P|, |P - p|)", i);
            }
        }
        iso_transient_result_free(&r);
        tu_check(nopp >= 2 && nfar >= 1, "travel-opposite: %zu elements with opposite static and pulse signs, %zu at the far end",
                 nopp, nfar);
        gradient_check_loaded(&L, "travel-opposite");
    }
    unload(&L);
    free(t);
}

/* The pulse's envelope against the transient module on a layout with
 * several modes (tests/data/design/travel-heavy6.yaml): every vertical
 * mount, which one mode carries, is at or above the computed peak, by at
 * most 3 % (r^2 / (1 - r^2) of its mode: 0.8 to 0.95 % measured; the
 * damping of eta 0.05 only lowers the peak). The longitudinal springs, where
 * modes of opposite shares meet, are printed, not asserted (0.65, 0.67). */
static void travel_heavy6(void)
{
    char *t = case_text("tests/data/design/travel-heavy6.yaml");
    if (!tu_check(t != NULL, "travel-heavy6.yaml")) return;
    loaded L;
    double v[64];
    size_t m = 0;
    if (values_at_start(t, "travel-heavy6", v, 64, &m, &L) && tu_check(m == 10, "travel-heavy6: %zu scalars", m)) {
        const iso_model *mod = iso_problem_model(L.p);
        iso_transient_result r;
        if (run_pulse(mod, iso_spec_case(L.spec), ISO_TRANSIENT_SIN2, 0.4, 1, 200, &r, "travel-heavy6")) {
            for (size_t i = 0; i < m; i++) {
                const iso_element *el = iso_model_element(mod, i);
                double peak = r.travel_m[i] / IN, ratio = v[i] / peak;
                printf("  travel-heavy6 %-6s 0.4 s: envelope %.6g in, transient %.6g in, ratio %.4f\n", el->name, v[i],
                       peak, ratio);
                if (fabs(el->dir[2]) == 1)
                    tu_check(ratio >= 1 - 1e-6 && ratio <= 1.03,
                             "travel-heavy6: %s envelope %.6g in vs the transient peak %.6g in (ratio %.4f, in [1, 1.03])",
                             el->name, v[i], peak, ratio);
            }
        }
        iso_transient_result_free(&r);
        gradient_check_loaded(&L, "travel-heavy6");
    }
    unload(&L);
    free(t);
}

/* iso_opt_result_travel: each travel scalar by time integration at a
 * design. (a) With no static part, the figure is the element's largest
 * |deflection| under the pulse: the transient module's peak at the same
 * step rule (Newmark here: the loss factors are not proportional; the CLI
 * test compares a modal run's refined peaks), to 1e-10. (b) The short pulse (0.12 s,
 * f T = 1.2 for the lowest mode) on travel-heavy6: the envelope understates
 * the aft mounts V-5 and V-6, whose heave and pitch shares have opposite
 * signs, by more than a third (measured 1.76x and 2.15x undamped). (c) With
 * gust 0 the figure is the static part alone: the envelope, exactly. */
static void travel_integrated(void)
{
    char *t = case_text("tests/data/design/travel-heavy6.yaml");
    if (!tu_check(t != NULL, "travel-heavy6.yaml")) return;
    char *cut = strstr(t, "\nconstraints:");
    if (!tu_check(cut != NULL, "travel-heavy6.yaml has constraints")) {
        free(t);
        return;
    }
    static const char *const items[2] = {
        "\nconstraints:\n  - {quantity: travel, load_factor: 0, gust: 1, duration: \"0.12 s\", max: \"0.1 in\"}\n",
        "\nconstraints:\n  - {quantity: travel, load_factor: 2, gust: 0, max: \"0.1 in\"}\n"};
    *cut = 0; /* the text up to its constraints, then each item in its own buffer */
    size_t head = strlen(t);
    for (int k = 0; k < 2; k++) {
        char *text = malloc(head + strlen(items[k]) + 1);
        if (!tu_check(text != NULL, "out of memory")) break;
        memcpy(text, t, head);
        strcpy(text + head, items[k]);
        loaded L;
        double v[64];
        size_t m = 0;
        int got = values_at_start(text, k ? "heavy6 static" : "heavy6 0.12 s", v, 64, &m, &L);
        free(text);
        if (!got) {
            unload(&L);
            continue;
        }
        iso_opt_result r;
        memset(&r, 0, sizeof r);
        r.n = iso_problem_n_vars(L.p);
        r.m = m;
        r.x = malloc(r.n * sizeof *r.x);
        iso_problem_start(L.p, r.x);
        /* 200 steps per period, as run_pulse below: the V mounts' loss
         * factor makes the damping non-proportional (Newmark, whose figures
         * are its samples), so the two agree to rounding. */
        iso_transient_settings ts;
        iso_transient_settings_default(&ts);
        ts.steps_per_period = 200;
        iso_status st = iso_opt_result_travel(L.p, NULL, &ts, &r);
        if (tu_check(st == ISO_OK && r.n_travel == m && r.travel, "travel verify: %d, %zu rows: %s", (int)st,
                     r.n_travel, iso_problem_message(L.p))) {
            const iso_model *mod = iso_problem_model(L.p);
            iso_transient_result tr;
            int ran = k == 0 && run_pulse(mod, iso_spec_case(L.spec), ISO_TRANSIENT_SIN2, 0.12, 1, 200, &tr, "heavy6 0.12 s");
            size_t over = 0;
            for (size_t i = 0; i < m; i++) {
                const iso_opt_travel *q = &r.travel[i];
                const iso_element *el = iso_model_element(mod, i);
                tu_close(q->envelope_m / IN, v[i], 1e-12, 0, "travel verify: %s envelope = the constraint's value", el->name);
                tu_check(q->exceeds == (q->integrated_m > q->limit_m * (1 + 1e-4)), "travel verify: %s exceeds flag",
                         el->name);
                if (k == 1) {
                    tu_close(q->integrated_m, q->envelope_m, 1e-14, 0, "travel verify, gust 0: %s = the static envelope",
                             el->name);
                    tu_check(q->at_s == 0, "travel verify, gust 0: %s at t = 0 (%g)", el->name, q->at_s);
                    continue;
                }
                if (ran)
                    tu_close(q->integrated_m, fabs(tr.travel_m[i]), 1e-10, 0,
                             "travel verify: %s = the transient module's refined peak", el->name);
                double ratio = q->integrated_m / q->envelope_m;
                printf("  travel verify, heavy6 0.12 s: %-6s envelope %.6g in, integrated %.6g in (%.3fx) at %.4f s\n",
                       el->name, q->envelope_m / IN, q->integrated_m / IN, ratio, q->at_s);
                if (!strcmp(el->name, "V-5") || !strcmp(el->name, "V-6"))
                    tu_check(ratio > 1.5, "travel verify: %s understated by the envelope (%.3fx)", el->name, ratio);
                over += q->exceeds != 0;
            }
            if (k == 0) tu_check(over == r.travel_exceeds, "travel verify: exceeds count %zu = %zu", r.travel_exceeds, over);
            if (ran) iso_transient_result_free(&tr);
        }
        iso_opt_result_free(&r);
        unload(&L);
    }
    free(t);
}

/* The travel calibration (iso_optimize_travel). (a) A calibrated scalar's
 * g is kappa (g + 1) - 1 (g = v / L - 1) and its Jacobian row kappa times
 * the row; the others do not move; a kappa below 1 or on another quantity
 * is refused. (b) pareto-travel-exceeds.yaml's weight optimum exceeds by
 * time integration: iso_optimize_travel ends optimal, every integrated
 * figure within its limit, with the re-runs counted. */
static void travel_calibration(void)
{
    char *t = case_text("tests/data/cli/pareto-travel-exceeds.yaml");
    if (!tu_check(t != NULL, "pareto-travel-exceeds.yaml")) return;
    loaded L;
    if (load_text(t, "pareto-travel-exceeds", &L)) {
        size_t n = iso_problem_n_vars(L.p), m = iso_problem_n_constraints(L.p);
        double *x = malloc(n * sizeof *x), *g0 = malloc(m * sizeof *g0), *g1 = malloc(m * sizeof *g1),
               *j0 = malloc(m * n * sizeof *j0), *j1 = malloc(m * n * sizeof *j1), f, gr[8];
        iso_problem_start(L.p, x);
        size_t vf2 = m;
        for (size_t i = 0; i < m; i++)
            if (strstr(iso_problem_constraint_name(L.p, i), "travel VF-2 ")) vf2 = i;
        if (tu_check(vf2 < m && n <= 8, "VF-2's travel scalar (%zu of %zu)", vf2, m) &&
            iso_problem_eval(L.p, x, &f, gr, g0, j0) == ISO_OK) {
            tu_check(iso_objective_travel_calibrate(L.p, vf2, 0.9) == ISO_ERR_INVALID &&
                         iso_objective_travel_calibrate(L.p, vf2, NAN) == ISO_ERR_INVALID,
                     "calibration below 1 or NaN refused");
            tu_check(iso_objective_travel_calibrate(L.p, vf2, 1.1) == ISO_OK, "calibrate VF-2 by 1.1");
            iso_problem_eval(L.p, x, &f, gr, g1, j1);
            for (size_t i = 0; i < m; i++) {
                double want = i == vf2 ? 1.1 * (g0[i] + 1) - 1 : g0[i];
                tu_close(g1[i], want, 1e-14, 1e-15, "calibrated g of %s", iso_problem_constraint_name(L.p, i));
                for (size_t k = 0; k < n; k++)
                    tu_close(j1[i * n + k], (i == vf2 ? 1.1 : 1.0) * j0[i * n + k], 1e-14, 1e-300,
                             "calibrated Jacobian of %s, variable %zu", iso_problem_constraint_name(L.p, i), k);
            }
        }
        free(x);
        free(g0);
        free(g1);
        free(j0);
        free(j1);
    }
    unload(&L);
    if (load_text(t, "pareto-travel-exceeds", &L)) {
        iso_opt_settings s;
        iso_spec_optimizer_settings(L.spec, &s);
        iso_opt_result r0, r;
        memset(&r0, 0, sizeof r0);
        memset(&r, 0, sizeof r);
        char msg[256];
        iso_status st = iso_optimize(L.p, &s, &r0, msg, sizeof msg);
        int before = st == ISO_OK && iso_opt_result_travel(L.p, &s, NULL, &r0) == ISO_OK ? (int)r0.travel_exceeds : -1;
        tu_check(before == 1, "the uncalibrated optimum exceeds at one figure (%d)", before);
        iso_opt_result_free(&r0);
        unload(&L);
        if (!load_text(t, "pareto-travel-exceeds", &L)) {
            free(t);
            return;
        }
        st = iso_optimize_travel(L.p, &s, NULL, &r, msg, sizeof msg);
        if (tu_check(st == ISO_OK && r.outcome == ISO_OPT_OPTIMAL && r.travel, "iso_optimize_travel: %s, %s", msg,
                     iso_opt_outcome_name(r.outcome))) {
            tu_check(r.travel_exceeds == 0 && r.travel_rounds >= 1 && r.travel_rounds <= ISO_OPT_TRAVEL_ROUNDS,
                     "calibrated: %zu exceed after %zu re-runs", r.travel_exceeds, r.travel_rounds);
            for (size_t i = 0; i < r.n_travel; i++) {
                const iso_opt_travel *q = &r.travel[i];
                tu_check(q->integrated_m <= q->limit_m * (1 + 1e-4) && q->kappa >= 1 &&
                             q->kappa * q->envelope_m <= q->limit_m * (1 + 1e-6),
                         "%s: integrated %.9g m, kappa %.6f x envelope %.9g m, limit %.9g m",
                         iso_problem_constraint_name(L.p, q->constraint), q->integrated_m, q->kappa, q->envelope_m,
                         q->limit_m);
            }
            printf("  travel calibration: %zu re-runs, %zu evaluations\n", r.travel_rounds, r.evaluations);
        }
        iso_opt_result_free(&r);
    }
    unload(&L);
    free(t);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    spec_errors();
    nominal_bit_for_bit("problems/kaman1968/tune-case01.yaml");
    nominal_bit_for_bit("problems/kaman1968/tune-case06.yaml");
    unused_conditions_bit_for_bit("problems/kaman1968/tune-case01.yaml");
    gradient_check_file("problems/kaman1968/tune-case01-robust.yaml");
    gradient_check_file("problems/kaman1968/tune-case27-compound.yaml");
    mixed_forms();
    robust_case01();
    compound_goal();
    travel_case33();
    travel_offset_cg();
    weighted_duplicate();
    travel_opposite();
    travel_heavy6();
    travel_integrated();
    travel_calibration();
    instability_published();
    instability_rotor_lag();
    printf("robust: gradients vs finite differences, worst relative %.3g\n", worst_grad);
    return tu_done();
}
