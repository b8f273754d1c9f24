/* Pareto fronts (pareto.c).
 *  - Closed form: case 6 at fixed R/r (j fixed, exact tuning) has W = c/delta
 *    wherever the deflection limit binds: W delta constant to 1e-6 relative
 *    along the front, from anchors and over the Table IX range.
 *  - Table IX (91.602, 61.077, 45.800, 36.640 lb at 0.050 ... 0.125 in)
 *    within 0.1 %, test_objective's Table IX rule (the 1968 bars sit
 *    0.005-0.06 % off exact tuning: 45.82 vs 45.80).
 *  - The free-R/r front dominates the Table IX points (strictly lighter at
 *    each deflection) and its own points are mutually non-dominated.
 *  - The slope dA/dB of each point (iso_pareto_point.trade, from the KKT
 *    multipliers) is -W/delta on the Table IX front (W delta constant), and
 *    on the free-R/r front equals the central difference of a three-point
 *    sweep at L (1 +- 1e-4) around it.
 *  - Every point's tuned spec re-solves (iso_spec_load_file + iso_solve) to
 *    the point's weight and deflection to 1e-9 relative.
 *  - A point infeasible on its own (a limit below any reachable deflection)
 *    is reported as such and the sweep goes on.
 *  - Chains through their text form (another process's file) give the same
 *    bits as the in-process run; the in-process run is chain-order
 *    independent (each chain on its own copy).
 *  - Settings validation; unsweepable quantities are refused.
 *  - The repair (tests/data/pareto/uh-new16800.yaml, `isotune new` for a
 *    16,800 lb helicopter, 11 points): without it the second chain ends in a
 *    worse basin (points 8-10 at 45.39 lb, 0.0461 in, while point 7 has
 *    16.54 lb at 0.1266 in); with it the weight is non-increasing in the
 *    limit over the feasible points (1e-9 relative), points 8-10 are at or
 *    below 16.54 lb and marked repaired from a design feasible for their
 *    limit; an in-process run and reverse-order chains through text give
 *    byte-identical JSON reports. */
#include "isotune.h"
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define LBF ISO_LBF
#define IN ISO_IN

typedef struct {
    iso_spec *spec;
    iso_problem *p;
    iso_pareto *pa;
} sweep;

static int open_sweep(sweep *s, const char *rel, const iso_pareto_settings *override)
{
    memset(s, 0, sizeof *s);
    s->spec = iso_spec_create();
    if (!tu_check(iso_spec_load_file(s->spec, tu_path(rel), NULL) == ISO_OK, "load %s: %s", rel,
                  iso_spec_message(s->spec)))
        return 0;
    s->p = iso_problem_create();
    if (!tu_check(iso_problem_setup(s->p, s->spec) == ISO_OK, "setup %s: %s", rel, iso_problem_message(s->p)))
        return 0;
    iso_pareto_settings set;
    iso_spec_pareto_settings(s->spec, &set);
    if (override) set = *override;
    s->pa = iso_pareto_create();
    if (!tu_check(iso_pareto_setup(s->pa, s->p, &set) == ISO_OK, "pareto setup %s: %s", rel,
                  iso_pareto_message(s->pa)))
        return 0;
    return 1;
}

static void close_sweep(sweep *s)
{
    iso_pareto_destroy(s->pa);
    iso_problem_destroy(s->p);
    iso_spec_destroy(s->spec);
}

static void print_front(const char *title, iso_pareto *pa)
{
    const iso_pareto_summary *S = iso_pareto_summary_of(pa);
    printf("%s: %zu points, %zu on the front, %zu duplicates, hypervolume %.9g N m, knee %zd\n", title,
           S->n_points, S->n_front, S->n_duplicates, S->hypervolume,
           S->knee == ISO_NOT_FOUND ? (ptrdiff_t)-1 : (ptrdiff_t)S->knee);
    for (size_t i = 0; i < S->n_points; i++) {
        const iso_pareto_point *q = iso_pareto_point_at(pa, i);
        printf("  %2zu  eps %.6f in  W %10.5f lb  delta %.6f in  %-10s%s%s  W*delta %.9g\n", i, q->limit / IN,
               q->value[0] / LBF, q->value[1] / IN, iso_opt_outcome_name(q->outcome), q->on_front ? " front" : "",
               q->duplicate ? " dup" : "", q->value[0] * q->value[1]);
    }
}

/* Settings of the file with the range and points replaced. */
static iso_pareto_settings file_settings(const char *rel, double lo, double hi, int points)
{
    iso_pareto_settings set;
    iso_spec *sp = iso_spec_create();
    iso_spec_load_file(sp, tu_path(rel), NULL);
    iso_spec_pareto_settings(sp, &set);
    iso_spec_destroy(sp);
    set.range[0] = lo;
    set.range[1] = hi;
    set.points = points;
    return set;
}

static const double table9_in[4] = {0.050, 0.075, 0.100, 0.125};
static const double table9_lb[4] = {91.602, 61.077, 45.800, 36.640};

static void table9(double W_free[4])
{
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-table9.yaml", NULL)) {
        tu_check(iso_pareto_run(s.pa) == ISO_OK, "table9 run: %s", iso_pareto_message(s.pa));
        print_front("Table IX, R/r = -4", s.pa);
        const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
        tu_check(S->n_points == 4, "table9: 4 points (%zu)", S->n_points);
        tu_check(strstr(S->replaced, "static_deflection") != NULL, "table9: replaced the 0.10 in cap (\"%s\")",
                 S->replaced);
        tu_close(S->replaced_limit, 0.10 * IN, 1e-12, 0, "table9: the replaced limit");
        for (int k = 0; k < 4 && k < (int)S->n_points; k++) {
            const iso_pareto_point *q = iso_pareto_point_at(s.pa, (size_t)k);
            tu_check(q->outcome == ISO_OPT_OPTIMAL, "table9 point %d optimal (%s)", k, iso_opt_outcome_name(q->outcome));
            tu_close(q->limit, table9_in[k] * IN, 1e-12, 0, "table9 point %d: limit", k);
            tu_close(q->value[1], table9_in[k] * IN, 1e-6, 0, "table9 point %d: deflection at the limit", k);
            tu_close(q->value[0] / LBF, table9_lb[k], 0.001, 0, "Table IX weight at %.3f in (lb)", table9_in[k]);
            tu_check(q->on_front && !q->duplicate, "table9 point %d on the front, not a duplicate", k);
            if (k > 0) {
                const iso_pareto_point *q0 = iso_pareto_point_at(s.pa, 0);
                tu_close(q->value[0] * q->value[1], q0->value[0] * q0->value[1], 1e-6, 0,
                         "table9: W delta constant (point %d vs 0)", k);
            }
            /* W = c / delta: the front's slope dW/d delta = -W / delta. */
            tu_close(q->trade, -q->value[0] / q->value[1], 1e-6, 0,
                     "table9 point %d: slope dA/dB from the multipliers = -W/delta (N/m)", k);
        }
        tu_check(S->n_front == 4, "table9: 4 points on the front (%zu)", S->n_front);
        tu_check(S->knee == 1 || S->knee == 2, "table9: the knee is interior (%zu)", S->knee);
    }
    close_sweep(&s);
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-free.yaml", NULL)) {
        tu_check(iso_pareto_run(s.pa) == ISO_OK, "free run: %s", iso_pareto_message(s.pa));
        print_front("free R/r", s.pa);
        const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
        for (int k = 0; k < 4 && k < (int)S->n_points; k++) {
            const iso_pareto_point *q = iso_pareto_point_at(s.pa, (size_t)k);
            W_free[k] = q->value[0] / LBF;
            tu_check(q->outcome == ISO_OPT_OPTIMAL, "free point %d optimal (%s)", k, iso_opt_outcome_name(q->outcome));
            tu_check(q->value[1] <= table9_in[k] * IN * (1 + 1e-6),
                     "free front at %.3f in: deflection %.9g in <= the Table IX point's", table9_in[k],
                     q->value[1] / IN);
            tu_check(q->value[0] / LBF < table9_lb[k], "free front dominates Table IX at %.3f in: %.4f < %.3f lb",
                     table9_in[k], q->value[0] / LBF, table9_lb[k]);
            printf("  Table IX %.3f in: %.3f lb; free R/r %.4f lb; ratio %.3f\n", table9_in[k], table9_lb[k],
                   W_free[k], table9_lb[k] / W_free[k]);
        }
    }
    close_sweep(&s);
}

/* Closed form along a front from the anchors: wherever the deflection limit
 * binds, W delta is the same constant. */
static void closed_form(void)
{
    iso_pareto_settings set = file_settings("problems/kaman1968/pareto-case06-table9.yaml", NAN, NAN, 21);
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-table9.yaml", &set)) {
        tu_check(iso_pareto_run(s.pa) == ISO_OK, "anchored run: %s", iso_pareto_message(s.pa));
        print_front("fixed R/r, range from the anchors", s.pa);
        const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
        tu_check(S->range_from_anchors, "range from the anchors");
        tu_check(S->anchor_outcome[0] == ISO_OPT_OPTIMAL && S->anchor_outcome[1] == ISO_OPT_OPTIMAL,
                 "anchors optimal (%s, %s)", iso_opt_outcome_name(S->anchor_outcome[0]),
                 iso_opt_outcome_name(S->anchor_outcome[1]));
        double c = NAN;
        size_t nb = 0;
        for (size_t i = 0; i < S->n_points; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(s.pa, i);
            if (q->duplicate || !q->on_front) continue;
            if (isnan(c)) c = q->value[0] * q->value[1];
            tu_close(q->value[0] * q->value[1], c, 1e-6, 0, "W delta = const at point %zu (%.4f in)", i,
                     q->value[1] / IN);
            nb++;
        }
        tu_check(nb >= 10, "at least 10 front points where the limit binds (%zu)", nb);
        /* Non-dominance of the front, and dominance of every point off it. */
        for (size_t i = 0; i < S->n_points; i++) {
            const iso_pareto_point *a = iso_pareto_point_at(s.pa, i);
            if (!a->on_front) continue;
            for (size_t j = 0; j < S->n_points; j++) {
                const iso_pareto_point *b = iso_pareto_point_at(s.pa, j);
                if (j == i || !b->on_front) continue;
                int dom = b->value[0] <= a->value[0] && b->value[1] <= a->value[1] &&
                          (b->value[0] < a->value[0] || b->value[1] < a->value[1]);
                tu_check(!dom, "front point %zu not dominated by front point %zu", i, j);
            }
        }
        tu_check(S->hypervolume > 0 && isfinite(S->hypervolume), "hypervolume %.6g > 0", S->hypervolume);
    }
    close_sweep(&s);
}

/* The hypervolume against a given reference point, recomputed in the other
 * orientation (strips of B, ascending): the same area. The knee of W = c/delta
 * at four even deflections, from its definition. */
static void hypervolume_knee(void)
{
    iso_pareto_settings set = file_settings("problems/kaman1968/pareto-case06-table9.yaml", NAN, NAN, 4);
    set.range[0] = 0.05 * IN, set.range[1] = 0.125 * IN;
    set.reference[0] = 100 * LBF, set.reference[1] = 0.15 * IN;
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-table9.yaml", &set)) {
        tu_check(iso_pareto_run(s.pa) == ISO_OK, "run with a reference: %s", iso_pareto_message(s.pa));
        const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
        tu_check(!S->reference_default && S->reference[0] == 100 * LBF, "the given reference is used");
        /* Points in sweep order have B ascending (A descending): strips of B. */
        double hv = 0, rA = set.reference[0], rB = set.reference[1];
        for (size_t i = 0; i < 4; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(s.pa, i);
            double bnext = i + 1 < 4 ? iso_pareto_point_at(s.pa, i + 1)->value[1] : rB;
            hv += (bnext - q->value[1]) * (rA - q->value[0]);
        }
        tu_close(S->hypervolume, hv, 1e-12, 0, "hypervolume: the same area by strips of B");
        /* Knee: d_k = (1 - a_k - b_k)/sqrt 2 over the normalised front. */
        double A[4], B[4], best = -1;
        size_t kb = 0;
        for (size_t i = 0; i < 4; i++) {
            A[i] = iso_pareto_point_at(s.pa, i)->value[0];
            B[i] = iso_pareto_point_at(s.pa, i)->value[1];
        }
        for (size_t i = 1; i < 3; i++) {
            double d = (1 - (A[i] - A[3]) / (A[0] - A[3]) - (B[i] - B[0]) / (B[3] - B[0])) / sqrt(2.0);
            if (d > best) best = d, kb = i;
        }
        tu_check(S->knee == kb, "knee at point %zu (expected %zu)", S->knee, kb);
        tu_close(S->knee_distance, best, 1e-12, 0, "knee distance");
        /* W = c/delta at 0.05, 0.075, 0.1, 0.125: normalised a = (8/3 - ... ) in closed form:
         * a_i = (1/d_i - 1/d_3)/(1/d_0 - 1/d_3), b_i = (d_i - d_0)/(d_3 - d_0). */
        double d1 = 0.075, d0 = 0.05, d3 = 0.125;
        double a1 = (1 / d1 - 1 / d3) / (1 / d0 - 1 / d3), b1 = (d1 - d0) / (d3 - d0);
        tu_close(S->knee_distance, (1 - a1 - b1) / sqrt(2.0), 1e-6, 0, "knee distance of W = c/delta at 0.075 in");
    }
    close_sweep(&s);
}

/* Limits past the weight anchor's deflection (0.1808 in) do not bind:
 * those points are the unconstrained optimum again, marked duplicate, and
 * only the first of them stays on the front. */
static void duplicates(void)
{
    iso_pareto_settings set =
        file_settings("problems/kaman1968/pareto-case06-table9.yaml", 0.10 * IN, 0.25 * IN, 7);
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-table9.yaml", &set)) {
        tu_check(iso_pareto_run(s.pa) == ISO_OK, "run past the anchor: %s", iso_pareto_message(s.pa));
        print_front("limits past the weight anchor", s.pa);
        const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
        double dA = S->anchor_value[0][1];
        size_t ndup = 0, dup_front = 0;
        for (size_t i = 0; i < S->n_points; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(s.pa, i);
            int past = q->limit > dA * (1 + 1e-3);
            tu_check(q->duplicate == past, "point %zu (%.4f in): duplicate %d, the limit is past the anchor's %.4f in: %d",
                     i, q->limit / IN, q->duplicate, dA / IN, past);
            if (q->duplicate) {
                ndup++;
                dup_front += q->on_front;
                tu_close(q->value[0], S->anchor_value[0][0], 1e-6, 0, "duplicate %zu: the weight anchor's weight", i);
            } else {
                tu_check(q->on_front, "binding point %zu on the front", i);
            }
        }
        tu_check(ndup == 3 && S->n_duplicates == 3, "3 duplicates (%zu, summary %zu)", ndup, S->n_duplicates);
        tu_check(dup_front == 1, "exactly one duplicate on the front (%zu)", dup_front);
        tu_check(S->n_front == 5, "5 front points (%zu)", S->n_front);
    }
    close_sweep(&s);
}

/* Whether the point spec at path says that the point minimised A alone
 * (a source objective of several terms keeps them all in the spec). */
static int says_a_alone(const char *path)
{
    FILE *f = fopen(path, "r");
    char line[512];
    int found = 0;
    for (int k = 0; f && k < 8 && fgets(line, sizeof line, f); k++)
        found |= !strncmp(line, "# this point minimised ", 23) &&
                 strstr(line, " alone; the objective below is the source's (2 terms)") != NULL;
    if (f) fclose(f);
    return found;
}

/* Point i's tuned spec, re-solved (nominal model): its weight and static
 * deflection. */
static int point_solve(iso_pareto *pa, size_t i, double *W, double *delta)
{
    char path[64];
    snprintf(path, sizeof path, "test_pareto_cond_%d_%zu.yaml", (int)getpid(), i);
    FILE *f = fopen(path, "w");
    if (!tu_check(f != NULL, "open %s", path)) return 0;
    int ok = tu_check(iso_pareto_write_point_spec(pa, i, f) == ISO_OK, "write point %zu", i);
    fclose(f);
    /* tune-case01-robust's objective has two terms: the header says the
     * point minimised A alone (optimize on the spec minimises both). */
    tu_check(says_a_alone(path), "point %zu's spec says that it minimised A alone (two source terms)", i);
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    iso_solution sol;
    memset(&sol, 0, sizeof sol);
    char msg[512];
    ok = ok && tu_check(iso_spec_load_file(sp, path, NULL) == ISO_OK, "reload %zu", i) &&
         tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "build %zu", i) &&
         tu_check(iso_solve(m, iso_spec_case(sp), NULL, &sol, msg, sizeof msg) == ISO_OK, "solve %zu", i);
    if (ok) {
        *W = sol.isolator_weight_n;
        *delta = sol.static_deflection_m;
    }
    iso_solution_free(&sol);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    remove(path);
    return ok;
}

/* A spec over operating conditions (tune-case01-robust.yaml: its
 * static_deflection constraint is taken over 4 variants, its objective has
 * a worst-case soft-max deflection term). B is what the sweep's limit
 * holds, the worst condition's deflection: the payload's (+3 slug on the
 * 49.69 slug lower body), so the nominal re-solve times (49.69 + 3)/49.69.
 * It was the objective term's soft-max (up to 20 % above the limit), and
 * the limit's g was the nominal scalar's alone: every point but the last
 * was reported above its own limit and marked "limit not active". With the
 * deflection as A (the objective), A is the payload's deflection too, not
 * the soft-max the optimizer minimises (28 % above it at the stiff end). */
static void conditions(void)
{
    const double mF = 62.11 - 12.42, dm = 3;
    for (int swap = 0; swap < 2; swap++) {
        iso_pareto_settings set = file_settings("problems/kaman1968/tune-case01-robust.yaml", NAN, NAN, swap ? 3 : 4);
        if (swap) {
            snprintf(set.objectives[0], sizeof set.objectives[0], "static_deflection");
            snprintf(set.objectives[1], sizeof set.objectives[1], "isolator_weight");
        }
        int kd = swap ? 0 : 1; /* the deflection's index in value[] */
        sweep s;
        if (open_sweep(&s, "problems/kaman1968/tune-case01-robust.yaml", &set) &&
            tu_check(iso_pareto_run(s.pa) == ISO_OK, "robust sweep: %s", iso_pareto_message(s.pa))) {
            print_front(swap ? "over operating conditions, deflection minimised" : "over operating conditions", s.pa);
            const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
            if (!swap)
                tu_check(strstr(S->replaced, "[worst of 4 conditions]") != NULL, "replaced names the item: \"%s\"",
                         S->replaced);
            /* Point 1's chain run stays at point 0's design ("feasible", the
             * limit not active: a local method's miss, not the report's); the
             * other three are optimal with their limit active. */
            size_t n_opt = 0;
            for (size_t i = 0; i < S->n_points; i++) {
                const iso_pareto_point *q = iso_pareto_point_at(s.pa, i);
                if (!tu_check(q->outcome == ISO_OPT_OPTIMAL || q->outcome == ISO_OPT_FEASIBLE,
                              "point %zu feasible (%s)", i, iso_opt_outcome_name(q->outcome)))
                    continue;
                tu_check(q->value[1] <= q->limit * (1 + 1e-6), "point %zu: B %.9g within its limit %.9g", i,
                         q->value[1], q->limit);
                if (q->outcome == ISO_OPT_OPTIMAL && !swap) {
                    n_opt++;
                    tu_check(q->g_limit > -1e-6 && !q->duplicate && q->on_front, "optimal point %zu: its limit "
                             "active (g %.3g), on the front", i, q->g_limit);
                }
                double W, d;
                if (point_solve(s.pa, i, &W, &d)) {
                    tu_close(W, q->value[1 - kd], 1e-9, 0, "point %zu: weight re-solves", i);
                    tu_close(d * (mF + dm) / mF, q->value[kd], 1e-9, 0,
                             "point %zu: the deflection is the payload condition's", i);
                }
            }
            if (!swap) tu_check(n_opt >= 3, "at least 3 of the 4 points optimal (%zu)", n_opt);
        }
        close_sweep(&s);
    }
}

/* The front over duplicates (points whose limit is not active) that are
 * different designs: four points read through the chain text form, with
 * the repair off. Point 0 binds (10 N, 1 mm); point 1 is point 0 again with
 * its limit not active; points 2 (8 N, 2 mm) and 3 (5 N, 3 mm) are two
 * other designs with their limits not active, as the compound rotor's
 * sweep (tune-case27-compound.yaml) ends: a chain stopped "feasible" at
 * 109.1 lb and 87.2 lb before it reached 65.4 lb. No point dominates point 2,
 * so it is on the front; the rule "only the best duplicate" dropped it. */
static void duplicate_designs(void)
{
    iso_pareto_settings set = file_settings("problems/kaman1968/pareto-case06-table9.yaml", 1e-3, 4e-3, 4);
    set.repair_passes = 0;
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-table9.yaml", &set) &&
        tu_check(iso_pareto_anchors(s.pa) == ISO_OK, "anchors: %s", iso_pareto_message(s.pa))) {
        const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
        size_t n = iso_problem_n_vars(iso_pareto_problem(s.pa));
        FILE *f = tmpfile();
        if (tu_check(f != NULL, "tmpfile")) {
            const double A[4] = {10, 10, 8, 5}, B[4] = {1e-3, 1e-3, 2e-3, 3e-3}, g[4] = {0, -0.5, -0.2, -0.1};
            fprintf(f, "isotune-pareto-chain 1 4 %zu 0 0 4 %a %a\n", n, S->range[0], S->range[1]);
            for (int i = 0; i < 4; i++) {
                fprintf(f, "%d 1 %d 10 %a %a %a", i, (int)ISO_OPT_OPTIMAL, A[i], B[i], g[i]);
                for (size_t k = 0; k < n; k++) fprintf(f, " %a", 0.5);
                fputc('\n', f);
            }
            fprintf(f, "end\n");
            rewind(f);
            if (tu_check(iso_pareto_chain_read(s.pa, 0, f) == ISO_OK, "read: %s", iso_pareto_message(s.pa)) &&
                tu_check(iso_pareto_finish(s.pa) == ISO_OK, "finish: %s", iso_pareto_message(s.pa))) {
                const int front[4] = {1, 0, 1, 1};
                for (size_t i = 0; i < 4; i++) {
                    const iso_pareto_point *q = iso_pareto_point_at(s.pa, i);
                    tu_check(q->on_front == front[i], "point %zu: on_front %d, expected %d", i, q->on_front, front[i]);
                    tu_check(q->duplicate == (i > 0), "point %zu: duplicate %d", i, q->duplicate);
                }
                tu_check(S->n_front == 3, "3 points on the front (%zu)", S->n_front);
            }
            fclose(f);
        }
    }
    close_sweep(&s);
}

static double rel_err(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

/* Each point's spec re-solves to its values. */
static void resolve(void)
{
    sweep s;
    if (!open_sweep(&s, "problems/kaman1968/pareto-case06-free.yaml", NULL)) {
        close_sweep(&s);
        return;
    }
    iso_pareto_run(s.pa);
    const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
    double worst = 0;
    for (size_t i = 0; i < S->n_points; i++) {
        char path[64];
        snprintf(path, sizeof path, "test_pareto_point_%d_%zu.yaml", (int)getpid(), i);
        FILE *f = fopen(path, "w");
        if (!tu_check(f != NULL, "open %s", path)) continue;
        tu_check(iso_pareto_write_point_spec(s.pa, i, f) == ISO_OK, "write point %zu: %s", i, iso_pareto_message(s.pa));
        fclose(f);
        tu_check(!says_a_alone(path), "point %zu: a one-term source needs no note on the objective", i);
        iso_spec *sp = iso_spec_create();
        iso_model *m = iso_model_create();
        iso_solution sol;
        memset(&sol, 0, sizeof sol);
        char msg[512];
        if (tu_check(iso_spec_load_file(sp, path, NULL) == ISO_OK, "reload point %zu: %s", i, iso_spec_message(sp)) &&
            tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "build point %zu", i) &&
            tu_check(iso_solve(m, iso_spec_case(sp), NULL, &sol, msg, sizeof msg) == ISO_OK, "solve point %zu", i)) {
            const iso_pareto_point *q = iso_pareto_point_at(s.pa, i);
            tu_close(sol.isolator_weight_n, q->value[0], 1e-9, 0, "point %zu re-solves: weight", i);
            tu_close(sol.static_deflection_m, q->value[1], 1e-9, 0, "point %zu re-solves: deflection", i);
            worst = fmax(worst, fmax(rel_err(sol.isolator_weight_n, q->value[0]),
                                     rel_err(sol.static_deflection_m, q->value[1])));
            /* The spec's static_deflection constraint carries the point's
             * limit (it kept the source's 0.10 in), so optimize on it
             * re-optimizes at this point. */
            iso_problem *pp = iso_problem_create();
            if (tu_check(iso_problem_setup(pp, sp) == ISO_OK, "point %zu: problem: %s", i, iso_problem_message(pp))) {
                size_t c = iso_problem_find_constraint(pp, "static_deflection");
                tu_check(c != ISO_NOT_FOUND, "point %zu: a static_deflection constraint", i);
                if (c != ISO_NOT_FOUND)
                    tu_close(iso_problem_constraint_limit(pp, c), q->limit, 1e-14, 0,
                             "point %zu: its spec's static_deflection limit is the point's", i);
            }
            iso_problem_destroy(pp);
        }
        iso_solution_free(&sol);
        iso_model_destroy(m);
        iso_spec_destroy(sp);
        remove(path);
    }
    printf("re-solve of every point's spec: worst relative difference %.3g\n", worst);
    close_sweep(&s);
}

/* A limit below every reachable deflection: that point is infeasible and
 * the points after it still run. */
static void infeasible_point(void)
{
    /* At K = 5 x the 1968 rate the deflection is 0.01 in: 0.004 in is out of
     * reach. */
    iso_pareto_settings set =
        file_settings("problems/kaman1968/pareto-case06-table9.yaml", 0.004 * IN, 0.104 * IN, 6);
    set.chain = 3;
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-table9.yaml", &set)) {
        tu_check(iso_pareto_run(s.pa) == ISO_OK, "run with an unreachable point: %s", iso_pareto_message(s.pa));
        print_front("an unreachable first limit", s.pa);
        const iso_pareto_point *q0 = iso_pareto_point_at(s.pa, 0);
        tu_check(q0->outcome == ISO_OPT_INFEASIBLE, "0.004 in: infeasible (%s)", iso_opt_outcome_name(q0->outcome));
        tu_check(!q0->on_front, "the infeasible point is not on the front");
        const iso_pareto_summary *S = iso_pareto_summary_of(s.pa);
        tu_check(S->n_not_feasible == 1, "one point not feasible (%zu)", S->n_not_feasible);
        for (size_t i = 1; i < S->n_points; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(s.pa, i);
            tu_check(q->ran && q->outcome == ISO_OPT_OPTIMAL, "point %zu after it ran: %s", i,
                     iso_opt_outcome_name(q->outcome));
            tu_check(q->on_front, "point %zu on the front", i);
        }
    }
    close_sweep(&s);
}

/* Chains through text, in reverse order, into a second handle: the same bits. */
static void chains_text(void)
{
    iso_pareto_settings set = file_settings("problems/kaman1968/pareto-case06-free.yaml", NAN, NAN, 11);
    set.chain = 3;
    sweep a, b;
    int ok = open_sweep(&a, "problems/kaman1968/pareto-case06-free.yaml", &set) &&
             open_sweep(&b, "problems/kaman1968/pareto-case06-free.yaml", &set);
    if (ok) {
        tu_check(iso_pareto_run(a.pa) == ISO_OK, "run a: %s", iso_pareto_message(a.pa));
        tu_check(iso_pareto_anchors(b.pa) == ISO_OK, "anchors b");
        size_t nc = iso_pareto_n_chains(b.pa);
        tu_check(nc == 4, "11 points in chains of 3: 4 chains (%zu)", nc);
        for (size_t c = nc; c-- > 0;) {
            tu_check(iso_pareto_run_chain(b.pa, c) == ISO_OK, "b chain %zu", c);
            FILE *f = tmpfile();
            tu_check(iso_pareto_chain_write(b.pa, c, f) == ISO_OK, "write chain %zu", c);
            rewind(f);
            tu_check(iso_pareto_chain_read(a.pa, c, f) == ISO_OK, "read chain %zu into a: %s", c,
                     iso_pareto_message(a.pa));
            fclose(f);
        }
        /* The chains' own results (finish may repair points: compared
         * after it below, both sides finished). */
        size_t n = iso_problem_n_vars(iso_pareto_problem(a.pa)), same = 0;
        for (size_t i = 0; i < 11; i++) {
            const iso_pareto_point *p = iso_pareto_point_at(a.pa, i), *q = iso_pareto_point_at(b.pa, i);
            same += p->value[0] == q->value[0] && p->value[1] == q->value[1] && p->outcome == q->outcome &&
                    !memcmp(p->x, q->x, n * sizeof *p->x);
        }
        tu_check(same == 11, "reverse-order chains give the same bits (%zu of 11)", same);
        iso_pareto_finish(a.pa);
        iso_pareto_finish(b.pa);
        same = 0;
        for (size_t i = 0; i < 11; i++) {
            const iso_pareto_point *p = iso_pareto_point_at(a.pa, i), *q = iso_pareto_point_at(b.pa, i);
            same += p->value[0] == q->value[0] && p->value[1] == q->value[1] && p->outcome == q->outcome &&
                    p->repaired == q->repaired && p->repaired_from == q->repaired_from &&
                    !memcmp(p->x, q->x, n * sizeof *p->x);
        }
        tu_check(same == 11, "finished (repair included): the same bits (%zu of 11)", same);
        /* A chain file of another sweep is refused. */
        FILE *f = tmpfile();
        fprintf(f, "isotune-pareto-chain 1 12 4 0 0 3 0x1p-5 0x1p-3\nend\n");
        rewind(f);
        tu_check(iso_pareto_chain_read(a.pa, 0, f) == ISO_ERR_IO, "a chain of another sweep is refused");
        fclose(f);
    }
    close_sweep(&a);
    close_sweep(&b);
}

static void settings(void)
{
    iso_pareto_settings s;
    char msg[512];
    iso_pareto_settings_default(&s);
    tu_check(iso_pareto_settings_validate(&s, msg, sizeof msg) == ISO_OK, "defaults valid: %s", msg);
    tu_check(s.points == 21 && isnan(s.range[0]) && !strcmp(s.objectives[0], "isolator_weight"), "defaults");
    s.points = 1;
    tu_check(iso_pareto_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "points"),
             "points 1 refused: %s", msg);
    iso_pareto_settings_default(&s);
    s.range[0] = 2, s.range[1] = 1;
    tu_check(iso_pareto_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "range"),
             "lo > hi refused: %s", msg);
    iso_pareto_settings_default(&s);
    snprintf(s.objectives[1], sizeof s.objectives[1], "effectivity");
    tu_check(iso_pareto_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "effectivity"),
             "effectivity refused: %s", msg);
    iso_pareto_settings_default(&s);
    snprintf(s.objectives[1], sizeof s.objectives[1], "isolator_weight");
    tu_check(iso_pareto_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID, "the same quantity twice refused");
    iso_pareto_destroy(NULL);
    tu_check(iso_pareto_setup(NULL, NULL, NULL) == ISO_ERR_INVALID, "NULL handle");
    /* A deflection objective with weight the swept one: A not a spec term. */
    iso_pareto_settings_default(&s);
    snprintf(s.objectives[0], sizeof s.objectives[0], "static_deflection");
    snprintf(s.objectives[1], sizeof s.objectives[1], "isolator_weight");
    s.points = 5;
    sweep w;
    if (open_sweep(&w, "problems/kaman1968/pareto-case06-table9.yaml", &s)) {
        tu_check(iso_pareto_run(w.pa) == ISO_OK, "deflection against weight: %s", iso_pareto_message(w.pa));
        const iso_pareto_summary *S = iso_pareto_summary_of(w.pa);
        tu_check(S->replaced[0] == 0, "no weight constraint to replace (\"%s\")", S->replaced);
        print_front("deflection (min) against weight (swept)", w.pa);
        tu_check(S->n_front >= 4, "deflection-weight front has >= 4 points (%zu)", S->n_front);
    }
    close_sweep(&w);
}

/* text with the first `from` replaced by `to` (malloc'd), or NULL when
 * `from` is not in it. */
static char *replace_first(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    if (!at) return NULL;
    size_t pre = (size_t)(at - text), nf = strlen(from), nt = strlen(to);
    char *t = malloc(strlen(text) - nf + nt + 1);
    if (!t) return NULL;
    memcpy(t, text, pre);
    memcpy(t + pre, to, nt);
    strcpy(t + pre + nt, at + nf);
    return t;
}

/* The study.pareto section: read into the settings; errors at their key. */
static void spec_section(void)
{
    iso_spec *sp = iso_spec_create();
    iso_pareto_settings set;
    if (tu_check(iso_spec_load_file(sp, tu_path("problems/kaman1968/pareto-case06-table9.yaml"), NULL) == ISO_OK,
                 "load: %s", iso_spec_message(sp))) {
        tu_check(iso_spec_pareto_settings(sp, &set) == 1, "the file has a study.pareto section");
        tu_check(set.points == 4 && set.chain == 8, "points 4, chain 8 (%d, %d)", set.points, set.chain);
        tu_close(set.range[0], 0.050 * IN, 1e-15, 0, "range lo: 0.050 in");
        tu_close(set.range[1], 0.125 * IN, 1e-15, 0, "range hi: 0.125 in");
        tu_check(!strcmp(set.objectives[0], "isolator_weight") && !strcmp(set.objectives[1], "static_deflection"),
                 "objectives");
        tu_check(set.opt.constraint_tol == 1e-6 && !strcmp(set.opt.algorithm, "nlopt:LD_SLSQP"),
                 "the spec's optimizer settings (constraint_tol %g)", set.opt.constraint_tol);
    }
    char *text = tu_read_file(tu_path("problems/kaman1968/pareto-case06-table9.yaml"));
    if (tu_check(text != NULL, "read the file")) {
        static const struct {
            const char *from, *to, *key;
        } bad[] = {
            {"    points: 4", "    points: 1", "study.pareto.points"},
            {"    points: 4", "    point: 4", "study.pareto"},
            {"range: [\"0.050 in\", \"0.125 in\"]", "range: [\"0.050 in\", \"0.125 lbf\"]", "study.pareto.range"},
            {"range: [\"0.050 in\", \"0.125 in\"]", "range: [\"0.150 in\", \"0.125 in\"]", "study.pareto.range"},
            {"objectives: [isolator_weight, static_deflection]", "objectives: [isolator_weight, effectivity]",
             "study.pareto"},
        };
        for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
            char *t = replace_first(text, bad[k].from, bad[k].to);
            if (!tu_check(t != NULL, "case %zu: text found", k)) continue;
            iso_status st = iso_spec_load_string(sp, t, strlen(t), "bad-study.yaml", NULL);
            const char *m = iso_spec_message(sp);
            tu_check(st == ISO_ERR_SPEC && strstr(m, bad[k].key) && strstr(m, "bad-study.yaml:"),
                     "%s -> %s: ISO_ERR_SPEC at %s (%s)", bad[k].from, bad[k].to, bad[k].key, m);
            free(t);
        }
    }
    /* repair_passes, chain_start and the optimizer's result-flag tolerances
     * are read (defaults 4, interpolate, 1e-6, 1e-6 otherwise). */
    if (text) {
        char *t1 = replace_first(text, "constraint_tol: 1e-6}", "constraint_tol: 1e-6, bound_tol: 1e-3, flat_tol: 0}");
        char *t = t1 ? replace_first(t1, "    points: 4", "    points: 4\n    repair_passes: 0\n    chain_start: nearest_anchor")
                     : NULL;
        free(t1);
        if (tu_check(t != NULL, "pareto-case06-table9.yaml: the optimizer line and points: 4 found")) {
            iso_status st = iso_spec_load_string(sp, t, strlen(t), "study-keys.yaml", NULL);
            if (tu_check(st == ISO_OK, "repair_passes/chain_start/bound_tol/flat_tol load: %s", iso_spec_message(sp))) {
                iso_spec_pareto_settings(sp, &set);
                tu_check(set.repair_passes == 0 && set.chain_start == ISO_PARETO_START_NEAREST_ANCHOR,
                         "repair_passes 0 (%d), chain_start nearest_anchor (%d)", set.repair_passes,
                         (int)set.chain_start);
                tu_check(set.opt.bound_tol == 1e-3 && set.opt.flat_tol == 0, "bound_tol 1e-3 (%g), flat_tol 0 (%g)",
                         set.opt.bound_tol, set.opt.flat_tol);
            }
            free(t);
        }
        free(text);
    }
    /* No section: the defaults over the spec's optimizer settings. */
    if (iso_spec_load_file(sp, tu_path("problems/kaman1968/tune-case06.yaml"), NULL) == ISO_OK) {
        tu_check(iso_spec_pareto_settings(sp, &set) == 0 && set.points == 21 && isnan(set.range[0]) &&
                     set.repair_passes == 4 && set.chain_start == ISO_PARETO_START_INTERPOLATE &&
                     set.opt.bound_tol == 1e-6 && set.opt.flat_tol == 1e-6,
                 "no section: defaults");
        tu_check(set.opt.constraint_tol == 1e-6, "no section: the spec's optimizer settings");
    }
    iso_spec_destroy(sp);
}

/* The interrupt seam (issue 10): settings.opt.interrupt fires at call
 * `after` (counting its calls). In a chain: the points before the stop
 * stand (the same bits as an uninterrupted sweep), the point in flight is
 * marked interrupted and kept off the front, the later points do not run;
 * through the chain's text form the mark survives. In an anchor: nothing
 * runs, and the run says so. */
typedef struct {
    size_t calls, after;
} intr_ctx;

static int intr_after(void *ctx)
{
    intr_ctx *c = ctx;
    return ++c->calls >= c->after;
}

static void interrupted(void)
{
    const char *rel = "problems/kaman1968/pareto-case06-free.yaml";
    iso_pareto_settings set = file_settings(rel, NAN, NAN, 11);
    set.chain = 3;
    intr_ctx count = {0, (size_t)-1};
    set.opt.interrupt = intr_after;
    set.opt.interrupt_ctx = &count;
    sweep full, cut, anc;
    if (!open_sweep(&full, rel, &set)) return;
    tu_check(iso_pareto_run(full.pa) == ISO_OK, "full: %s", iso_pareto_message(full.pa));
    tu_check(!iso_pareto_summary_of(full.pa)->interrupted, "a silent seam: not interrupted");
    size_t total = count.calls;
    /* half-way through the calls: inside a chain */
    intr_ctx ic = {0, total / 2};
    set.opt.interrupt_ctx = &ic;
    if (open_sweep(&cut, rel, &set)) {
        tu_check(iso_pareto_run(cut.pa) == ISO_OK, "cut: %s", iso_pareto_message(cut.pa));
        const iso_pareto_summary *S = iso_pareto_summary_of(cut.pa);
        tu_check(S->interrupted == 1, "cut: summary.interrupted (%d)", S->interrupted);
        size_t n = iso_problem_n_vars(iso_pareto_problem(cut.pa)), n_int = 0, at = 11, same = 0, ran_before = 0,
               ran_after = 0;
        for (size_t i = 0; i < 11; i++) {
            const iso_pareto_point *p = iso_pareto_point_at(cut.pa, i);
            if (p->ran && p->outcome == ISO_OPT_INTERRUPTED) {
                n_int++;
                at = i;
            }
        }
        tu_check(n_int == 1, "cut: one interrupted point (%zu)", n_int);
        for (size_t i = 0; i < 11 && at < 11; i++) {
            const iso_pareto_point *p = iso_pareto_point_at(cut.pa, i), *q = iso_pareto_point_at(full.pa, i);
            if (i < at) {
                ran_before += p->ran;
                same += p->ran && p->outcome == q->outcome && p->value[0] == q->value[0] &&
                        p->value[1] == q->value[1] && !memcmp(p->x, q->x, n * sizeof *p->x) &&
                        p->on_front == q->on_front;
            } else if (i > at) {
                ran_after += p->ran;
            }
        }
        tu_check(at > 0 && ran_before == at && same == at,
                 "cut: the %zu points before the interrupted one ran, with the full run's bits (%zu ran, %zu same)", at,
                 ran_before, same);
        tu_check(ran_after == 0, "cut: no point after the interrupted one ran (%zu)", ran_after);
        if (at < 11) {
            const iso_pareto_point *p = iso_pareto_point_at(cut.pa, at);
            tu_check(!p->on_front && isfinite(p->value[0]) && isfinite(p->value[1]),
                     "cut: the interrupted point is off the front, with finite values (%g, %g)", p->value[0],
                     p->value[1]);
            /* its chain through the text form keeps the mark */
            size_t c = at / 3;
            FILE *f = tmpfile();
            tu_check(iso_pareto_chain_write(cut.pa, c, f) == ISO_OK, "cut: write chain %zu", c);
            rewind(f);
            sweep rd;
            set.opt.interrupt = NULL;
            if (open_sweep(&rd, rel, &set)) {
                tu_check(iso_pareto_anchors(rd.pa) == ISO_OK, "reader anchors");
                tu_check(iso_pareto_chain_read(rd.pa, c, f) == ISO_OK, "cut: read chain %zu: %s", c,
                         iso_pareto_message(rd.pa));
                const iso_pareto_point *r = iso_pareto_point_at(rd.pa, at);
                tu_check(r->ran && r->outcome == ISO_OPT_INTERRUPTED && iso_pareto_summary_of(rd.pa)->interrupted,
                         "cut: the chain read back says interrupted (ran %d, %s)", r->ran,
                         iso_opt_outcome_name(r->outcome));
            }
            close_sweep(&rd);
            set.opt.interrupt = intr_after;
            fclose(f);
        }
    }
    close_sweep(&cut);
    /* in the first anchor */
    intr_ctx ia = {0, 2};
    set.opt.interrupt_ctx = &ia;
    if (open_sweep(&anc, rel, &set)) {
        tu_check(iso_pareto_run(anc.pa) == ISO_OK, "anchor: %s", iso_pareto_message(anc.pa));
        const iso_pareto_summary *S = iso_pareto_summary_of(anc.pa);
        size_t ran = 0;
        for (size_t i = 0; i < 11; i++) ran += iso_pareto_point_at(anc.pa, i)->ran;
        tu_check(S->interrupted && S->anchor_outcome[0] == ISO_OPT_INTERRUPTED && ran == 0,
                 "anchor: interrupted, anchor 0 %s, %zu points ran", iso_opt_outcome_name(S->anchor_outcome[0]), ran);
        tu_check(iso_pareto_run_chain(anc.pa, 0) == ISO_ERR_INVALID, "anchor: no chain can run after it");
    }
    close_sweep(&anc);
    close_sweep(&full);
}

#define UH16800 "tests/data/pareto/uh-new16800.yaml"

/* The JSON report of a finished sweep, as a malloc'd string. */
static char *json_of(sweep *s)
{
    FILE *f = tmpfile();
    if (!f) return NULL;
    iso_status st = iso_report_pareto_json(f, s->spec, s->pa, NULL);
    long n = ftell(f);
    char *b = st == ISO_OK && n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (b) {
        rewind(f);
        size_t got = fread(b, 1, (size_t)n, f);
        b[got] = 0;
    }
    fclose(f);
    return b;
}

static void repair(void)
{
    /* Without the repair: the chain's result as it was (the bug). */
    iso_pareto_settings set = file_settings(UH16800, NAN, NAN, 11);
    set.repair_passes = 0;
    sweep s0;
    if (open_sweep(&s0, UH16800, &set)) {
        tu_check(iso_pareto_run(s0.pa) == ISO_OK, "uh16800 no repair: %s", iso_pareto_message(s0.pa));
        print_front("uh16800, no repair", s0.pa);
        const iso_pareto_summary *S = iso_pareto_summary_of(s0.pa);
        tu_check(S->n_repaired == 0 && S->repair_runs == 0, "repair_passes 0: no repair (%zu, %zu runs)",
                 S->n_repaired, S->repair_runs);
        /* The chains alone leave point 8 worse than point 7 at a larger limit:
         * the case the repair is for (if this stops holding, the fixture no
         * longer exercises the repair). */
        const iso_pareto_point *p7 = iso_pareto_point_at(s0.pa, 7), *p8 = iso_pareto_point_at(s0.pa, 8);
        tu_check(p8->value[0] > 2 * p7->value[0], "without the repair point 8 (%.4f lb) is worse than point 7 "
                 "(%.4f lb)", p8->value[0] / LBF, p7->value[0] / LBF);
    }
    close_sweep(&s0);

    set.repair_passes = 4;
    sweep a, b;
    memset(&b, 0, sizeof b);
    int ok = open_sweep(&a, UH16800, &set) && open_sweep(&b, UH16800, &set);
    if (ok) {
        tu_check(iso_pareto_run(a.pa) == ISO_OK, "uh16800: %s", iso_pareto_message(a.pa));
        print_front("uh16800, repaired", a.pa);
        const iso_pareto_summary *S = iso_pareto_summary_of(a.pa);
        size_t np = S->n_points, nfeas = 0, mono = 0, pairs = 0;
        for (size_t i = 0; i < np; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(a.pa, i);
            if (!q->ran || !(q->outcome == ISO_OPT_OPTIMAL || q->outcome == ISO_OPT_FEASIBLE)) continue;
            nfeas++;
            for (size_t j = i + 1; j < np; j++) {
                const iso_pareto_point *r = iso_pareto_point_at(a.pa, j);
                if (!r->ran || !(r->outcome == ISO_OPT_OPTIMAL || r->outcome == ISO_OPT_FEASIBLE)) continue;
                pairs++;
                int m = r->value[0] <= q->value[0] * (1 + 1e-9);
                mono += m;
                if (!m)
                    tu_check(0, "weight non-increasing in the limit: point %zu %.9g lb > point %zu %.9g lb", j,
                             r->value[0] / LBF, i, q->value[0] / LBF);
            }
        }
        tu_check(nfeas == 11, "uh16800: 11 feasible points (%zu)", nfeas);
        tu_check(mono == pairs && pairs == 55, "weight non-increasing over all %zu pairs (%zu hold)", pairs, mono);
        for (size_t i = 8; i <= 10; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(a.pa, i);
            tu_check(q->value[0] <= 16.54 * LBF, "point %zu: %.6f lb at or below 16.54 lb", i, q->value[0] / LBF);
            tu_check(q->repaired, "point %zu: marked repaired", i);
            tu_check(q->value_chain[0] > q->value[0], "point %zu: chain result %.4f lb, repaired %.4f lb", i,
                     q->value_chain[0] / LBF, q->value[0] / LBF);
            /* The source was feasible for this limit. */
            double sb = q->repaired_from == ISO_PARETO_FROM_ANCHOR(0)   ? S->anchor_value[0][1]
                        : q->repaired_from == ISO_PARETO_FROM_ANCHOR(1) ? S->anchor_value[1][1]
                        : q->repaired_from < np ? iso_pareto_point_at(a.pa, q->repaired_from)->value[1]
                                                : NAN;
            tu_check(sb <= q->limit * (1 + 1e-8), "point %zu: repaired from %zd, whose deflection %.6f in is within "
                     "the limit %.6f in", i, q->repaired_from < np ? (ptrdiff_t)q->repaired_from : (ptrdiff_t)-1,
                     sb / IN, q->limit / IN);
            tu_check(q->g_limit >= -set.active_tol && !q->duplicate, "point %zu: the limit binds (g %.3g)", i,
                     q->g_limit);
        }
        for (size_t i = 0; i < 8; i++)
            tu_check(!iso_pareto_point_at(a.pa, i)->repaired &&
                         iso_pareto_point_at(a.pa, i)->repaired_from == ISO_NOT_FOUND,
                     "point %zu: not repaired", i);
        tu_check(S->n_repaired == 3 && S->repair_runs >= 3 && S->repair_passes >= 2,
                 "summary: 3 repaired (%zu), >= 3 runs (%zu), >= 2 passes (%zu: the last improves nothing)",
                 S->n_repaired, S->repair_runs, S->repair_passes);
        tu_check(S->n_front == 11 && S->n_duplicates == 0, "uh16800: 11 front points (%zu), no duplicate (%zu)",
                 S->n_front, S->n_duplicates);
        /* Another spread of the chains (reverse order, through text), then
         * finish: the same report to the byte. */
        tu_check(iso_pareto_anchors(b.pa) == ISO_OK, "anchors b");
        for (size_t c = iso_pareto_n_chains(b.pa); c-- > 0;) {
            sweep w;
            FILE *f = tmpfile();
            if (open_sweep(&w, UH16800, &set) && f) {
                tu_check(iso_pareto_anchors(w.pa) == ISO_OK && iso_pareto_run_chain(w.pa, c) == ISO_OK &&
                             iso_pareto_chain_write(w.pa, c, f) == ISO_OK,
                         "worker chain %zu", c);
                rewind(f);
                tu_check(iso_pareto_chain_read(b.pa, c, f) == ISO_OK, "read chain %zu: %s", c,
                         iso_pareto_message(b.pa));
            }
            if (f) fclose(f);
            close_sweep(&w);
        }
        tu_check(iso_pareto_finish(b.pa) == ISO_OK, "finish b: %s", iso_pareto_message(b.pa));
        char *ja = json_of(&a), *jb = json_of(&b);
        tu_check(ja && jb && !strcmp(ja, jb), "in-process and chains through text: byte-identical JSON (%zu vs %zu bytes)",
                 ja ? strlen(ja) : 0, jb ? strlen(jb) : 0);
        tu_check(ja && strstr(ja, "\"repaired_from\": 7") && strstr(ja, "\"repaired_from\": \"anchor_a\"") &&
                     strstr(ja, "\"n_repaired\": 3"),
                 "JSON names the repairs' sources and counts them");
        free(ja);
        free(jb);
        /* A second finish repeats no repair and changes nothing. */
        size_t runs = S->repair_runs;
        tu_check(iso_pareto_finish(a.pa) == ISO_OK && iso_pareto_summary_of(a.pa)->repair_runs == runs,
                 "a second finish: no new repair run");
        char *ja2 = json_of(&a);
        jb = json_of(&b);
        tu_check(ja2 && jb && !strcmp(ja2, jb), "a second finish: the same report");
        free(ja2);
        free(jb);
    }
    /* Chains from the nearer anchor: the same front (the optimizer's
     * tolerance apart), also monotone. */
    set.chain_start = ISO_PARETO_START_NEAREST_ANCHOR;
    sweep c;
    if (open_sweep(&c, UH16800, &set) && a.pa) {
        tu_check(iso_pareto_run(c.pa) == ISO_OK, "uh16800 nearest anchor: %s", iso_pareto_message(c.pa));
        print_front("uh16800, chains from the nearer anchor", c.pa);
        size_t close = 0, mono = 0;
        for (size_t i = 0; i < 11; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(c.pa, i), *r = iso_pareto_point_at(a.pa, i);
            close += fabs(q->value[0] / r->value[0] - 1) <= 1e-6;
            mono += i == 0 || q->value[0] <= iso_pareto_point_at(c.pa, i - 1)->value[0] * (1 + 1e-9);
        }
        tu_check(close == 11 && mono == 11, "nearest anchor: the interpolated sweep's repaired front within 1e-6 "
                 "(%zu of 11), monotone (%zu of 11)", close, mono);
    }
    close_sweep(&c);
    close_sweep(&a);
    close_sweep(&b);
    /* An interrupt in the repair: the points stay as the chains left them,
     * the summary says interrupted. */
    {
        iso_pareto_settings si = file_settings(UH16800, NAN, NAN, 11);
        intr_ctx n0 = {0, (size_t)-1};
        si.opt.interrupt = intr_after;
        si.opt.interrupt_ctx = &n0;
        si.repair_passes = 0;
        sweep z, y;
        memset(&y, 0, sizeof y);
        if (open_sweep(&z, UH16800, &si)) {
            tu_check(iso_pareto_run(z.pa) == ISO_OK && !iso_pareto_summary_of(z.pa)->interrupted, "no repair, silent seam");
            intr_ctx n1 = {0, n0.calls + 1};
            si.opt.interrupt_ctx = &n1;
            si.repair_passes = 4;
            if (open_sweep(&y, UH16800, &si)) {
                tu_check(iso_pareto_run(y.pa) == ISO_OK, "interrupted repair: %s", iso_pareto_message(y.pa));
                const iso_pareto_summary *S = iso_pareto_summary_of(y.pa);
                size_t same = 0;
                for (size_t i = 0; i < 11; i++) {
                    const iso_pareto_point *q = iso_pareto_point_at(y.pa, i), *r = iso_pareto_point_at(z.pa, i);
                    same += q->value[0] == r->value[0] && q->outcome == r->outcome && !q->repaired;
                }
                tu_check(S->interrupted && S->n_repaired == 0 && S->repair_runs == 1 && same == 11,
                         "interrupted in the first repair run: interrupted %d, %zu repaired, %zu runs, %zu of 11 "
                         "points as the chains left them", S->interrupted, S->n_repaired, S->repair_runs, same);
            }
        }
        close_sweep(&z);
        close_sweep(&y);
    }
    /* The new settings are validated. */
    char msg[512];
    iso_pareto_settings_default(&set);
    tu_check(set.repair_passes == 4 && set.chain_start == ISO_PARETO_START_INTERPOLATE,
             "defaults: repair_passes 4 (%d), chain_start interpolate (%d)", set.repair_passes, (int)set.chain_start);
    set.repair_passes = 101;
    tu_check(iso_pareto_settings_validate(&set, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "repair_passes"),
             "repair_passes 101 refused: %s", msg);
    set.repair_passes = 0;
    set.chain_start = (iso_pareto_start)7;
    tu_check(iso_pareto_settings_validate(&set, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "chain_start"),
             "chain_start 7 refused: %s", msg);
}

/* A point that did not run has no design to write (it wrote an
 * uninitialised one, headed "optimal"); a chain file with a NaN design on
 * a feasible point is malformed (it went on the front). */
static void api_misuse(void)
{
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-table9.yaml", NULL) &&
        tu_check(iso_pareto_anchors(s.pa) == ISO_OK, "anchors: %s", iso_pareto_message(s.pa))) {
        FILE *f = tmpfile();
        tu_check(f && iso_pareto_write_point_spec(s.pa, 0, f) == ISO_ERR_INVALID && iso_pareto_message(s.pa)[0],
                 "write_point_spec of a point that did not run: ISO_ERR_INVALID with a message");
        if (f) fclose(f);
        if (tu_check(iso_pareto_run_chain(s.pa, 0) == ISO_OK, "chain 0: %s", iso_pareto_message(s.pa))) {
            FILE *t = tmpfile();
            iso_pareto_chain_write(s.pa, 0, t);
            rewind(t);
            char buf[65536];
            size_t n = fread(buf, 1, sizeof buf - 1, t);
            buf[n] = 0;
            fclose(t);
            /* the first point line: "i ran outcome evals value0 ..." -> value0 = nan */
            char *nl = strchr(buf, '\n');
            char *sp1 = nl ? strchr(nl + 1, ' ') : NULL;
            for (int k = 0; sp1 && k < 3; k++) sp1 = strchr(sp1 + 1, ' ');
            if (tu_check(sp1 != NULL, "chain text has a point line")) {
                char *end = strchr(sp1 + 1, ' ');
                char out[65600];
                snprintf(out, sizeof out, "%.*s nan%s", (int)(sp1 - buf), buf, end);
                FILE *u = tmpfile();
                fputs(out, u);
                rewind(u);
                const iso_pareto_point *q = iso_pareto_point_at(s.pa, 0);
                int feas = q->outcome == ISO_OPT_OPTIMAL || q->outcome == ISO_OPT_FEASIBLE;
                tu_check(!feas || iso_pareto_chain_read(s.pa, 0, u) == ISO_ERR_IO,
                         "chain_read: a NaN value on a feasible point is malformed");
                fclose(u);
            }
        }
    }
    close_sweep(&s);
}

/* The slope of the free-R/r front at 0.1 in: the multipliers' figure
 * against the central difference of the front over L (1 +- 1e-4). */
static void slope(void)
{
    printf("slope dA/dB:\n");
    const double L = 0.1 * IN, h = 1e-4;
    iso_pareto_settings set = file_settings("problems/kaman1968/pareto-case06-free.yaml", L * (1 - h), L * (1 + h), 3);
    sweep s;
    if (open_sweep(&s, "problems/kaman1968/pareto-case06-free.yaml", &set) &&
        tu_check(iso_pareto_run(s.pa) == ISO_OK, "slope run: %s", iso_pareto_message(s.pa))) {
        const iso_pareto_point *a = iso_pareto_point_at(s.pa, 0), *m = iso_pareto_point_at(s.pa, 1),
                               *b = iso_pareto_point_at(s.pa, 2);
        tu_check(a->outcome == ISO_OPT_OPTIMAL && m->outcome == ISO_OPT_OPTIMAL && b->outcome == ISO_OPT_OPTIMAL,
                 "slope: three optimal points");
        double fd = (b->value[0] - a->value[0]) / (b->value[1] - a->value[1]);
        printf("  at %.6g m: multipliers %.9g N/m, central difference %.9g N/m\n", m->limit, m->trade, fd);
        tu_close(m->trade, fd, 1e-4, 0, "slope at 0.1 in: multipliers against the front's central difference");
        tu_close(a->trade, m->trade, 1e-3, 0, "slope: the neighbours' slopes within 1e-3");
    }
    close_sweep(&s);
}

/* The slope where A is a worst-case term over operating conditions:
 * tune-case01-robust.yaml with A = static_deflection (worst over its 4
 * conditions: the optimizer minimises a soft-max above the true worst the
 * front reports) and B = isolator_weight. The multipliers' figure is the
 * soft-max's dF* / dL, 1.9 % off the reported column's central difference
 * at 6.01 lb and 3.5 % at 12.01 lb; the slope is now a central difference
 * of re-optimised neighbours, and agrees with the sweep's own central
 * difference of its outer points at L (1 +- 8.3e-4). */
static void slope_worst_case(void)
{
    printf("slope dA/dB, A a worst case over conditions:\n");
    for (int k = 0; k < 2; k++) {
        const double L = (k ? 12.01 : 6.01) * 4.4482216152605, h = 0.01 / (k ? 12.01 : 6.01);
        iso_pareto_settings set =
            file_settings("problems/kaman1968/tune-case01-robust.yaml", L * (1 - h), L * (1 + h), 3);
        snprintf(set.objectives[0], sizeof set.objectives[0], "static_deflection");
        snprintf(set.objectives[1], sizeof set.objectives[1], "isolator_weight");
        sweep s;
        if (open_sweep(&s, "problems/kaman1968/tune-case01-robust.yaml", &set) &&
            tu_check(iso_pareto_run(s.pa) == ISO_OK, "worst-case slope run: %s", iso_pareto_message(s.pa))) {
            const iso_pareto_point *a = iso_pareto_point_at(s.pa, 0), *m = iso_pareto_point_at(s.pa, 1),
                                   *b = iso_pareto_point_at(s.pa, 2);
            if (tu_check(a->outcome == ISO_OPT_OPTIMAL && m->outcome == ISO_OPT_OPTIMAL &&
                             b->outcome == ISO_OPT_OPTIMAL,
                         "worst-case slope: three optimal points")) {
                double fd = (b->value[0] - a->value[0]) / (b->value[1] - a->value[1]);
                printf("  at %.6g N: slope %.9g m/N, central difference of the sweep %.9g m/N\n", m->limit, m->trade,
                       fd);
                tu_close(m->trade, fd, 1e-4, 0, "worst-case slope at %.4g lb: against the front's central difference",
                         m->limit / 4.4482216152605);
            }
        }
        close_sweep(&s);
    }
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    settings();
    spec_section();
    double W[4];
    table9(W);
    closed_form();
    slope();
    slope_worst_case();
    duplicates();
    duplicate_designs();
    hypervolume_knee();
    resolve();
    conditions();
    infeasible_point();
    chains_text();
    interrupted();
    repair();
    api_misuse();
    return tu_done();
}
