/* Pareto fronts of two design quantities by an epsilon-constraint sweep
 * (isotune.h, "Pareto fronts"). The sweep is built on the problem update
 * API: one setup (the copy, the added terms and constraint), then only
 * weight, limit and start updates between runs. */
#include "internal.h"
#include "problem.h"
#include "quantity.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct iso_pareto {
    char msg[ISO_MSG_MAX];
    iso_pareto_settings set;
    iso_problem *p;          /* our copy, with the sweep's terms and constraint */
    const iso_quantity *qd[2];
    size_t term[2];          /* objective terms of A and B */
    size_t con;              /* the sweep constraint (on B) */
    size_t n, m, n_terms;
    size_t src_terms; /* the source objective's terms (before A's or B's is added) */
    int a_in_source;  /* A is one of them */
    double loose;            /* B's limit in the anchors: far above any design */
    double *g;               /* m */
    double *xs;              /* n: a start */
    double *xa[2];           /* anchor optima (scaled) */
    int anchor_ok[2];
    int anchored;
    size_t anchor_evals;
    int repair_done;         /* the repair ran over the points as they are */
    iso_pareto_point *pt;
    double *xbuf;            /* n_points x n */
    iso_pareto_summary sum;
};

#define PARETO_MAGIC "isotune-pareto-chain"

void iso_pareto_settings_default(iso_pareto_settings *s)
{
    if (!s) return;
    memset(s, 0, sizeof *s);
    iso_fmt(s->objectives[0], sizeof s->objectives[0], "isolator_weight");
    iso_fmt(s->objectives[1], sizeof s->objectives[1], "static_deflection");
    s->points = 21;
    s->range[0] = s->range[1] = NAN;
    s->chain = 8;
    s->reference[0] = s->reference[1] = NAN;
    s->active_tol = 1e-6;
    s->repair_passes = 4;
    s->chain_start = ISO_PARETO_START_INTERPOLATE;
    iso_opt_settings_default(&s->opt);
}

/* Only minimised scalars with an upper limit and no keys can be swept: the
 * sweep's constraint is then B/eps - 1 <= 0 and A is the objective alone. */
static const char *sweepable(const iso_quantity *qd)
{
    if (!qd) return "is not a quantity of the table";
    if (qd->obj_sense != 1) return "is not a minimised objective";
    if (qd->gform != QG_UPPER || !qd->con_forms) return "takes no upper limit";
    if (qd->count != QC_ONE || (qd->keys & ~(unsigned)QK_SCALED)) return "needs keys (not a plain scalar)";
    return NULL;
}

iso_status iso_pareto_settings_validate(const iso_pareto_settings *s, char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0;
    if (!s) {
        iso_fmt(msg, ms, "pareto settings are NULL");
        return ISO_ERR_INVALID;
    }
    for (int k = 0; k < 2; k++) {
        const char *q = s->objectives[k];
        if (!memchr(q, 0, sizeof s->objectives[k])) {
            iso_fmt(msg, ms, "objectives[%d]: name too long", k);
            return ISO_ERR_INVALID;
        }
        const char *why = sweepable(iso_quantity_find(q));
        if (why) {
            iso_fmt(msg, ms, "objectives[%d]: \"%s\" %s (a front needs two of isolator_weight, "
                    "static_deflection)", k, q, why);
            return ISO_ERR_INVALID;
        }
    }
    if (!strcmp(s->objectives[0], s->objectives[1])) {
        iso_fmt(msg, ms, "objectives: the two quantities must differ (got %s twice)", s->objectives[0]);
        return ISO_ERR_INVALID;
    }
    if (s->points < 2 || s->points > 10000) {
        iso_fmt(msg, ms, "points must be 2..10000 (got %d)", s->points);
        return ISO_ERR_INVALID;
    }
    if (s->chain < 1) {
        iso_fmt(msg, ms, "chain must be >= 1 (got %d)", s->chain);
        return ISO_ERR_INVALID;
    }
    int rn = isnan(s->range[0]) + isnan(s->range[1]);
    if (rn == 1 || (rn == 0 && !(isfinite(s->range[0]) && isfinite(s->range[1]) && s->range[0] > 0 &&
                                 s->range[0] < s->range[1]))) {
        iso_fmt(msg, ms, "range must be two finite limits 0 < lo < hi, or none (got %g:%g)", s->range[0],
                s->range[1]);
        return ISO_ERR_INVALID;
    }
    rn = isnan(s->reference[0]) + isnan(s->reference[1]);
    if (rn == 1 || (rn == 0 && !(isfinite(s->reference[0]) && isfinite(s->reference[1])))) {
        iso_fmt(msg, ms, "reference must be two finite values, or none");
        return ISO_ERR_INVALID;
    }
    if (!(s->active_tol > 0 && s->active_tol < 1)) {
        iso_fmt(msg, ms, "active_tol must be in (0, 1) (got %g)", s->active_tol);
        return ISO_ERR_INVALID;
    }
    if (s->chain_start != ISO_PARETO_START_INTERPOLATE && s->chain_start != ISO_PARETO_START_NEAREST_ANCHOR) {
        iso_fmt(msg, ms, "chain_start must be ISO_PARETO_START_INTERPOLATE or _NEAREST_ANCHOR (got %d)",
                (int)s->chain_start);
        return ISO_ERR_INVALID;
    }
    if (s->repair_passes < 0 || s->repair_passes > 100) {
        iso_fmt(msg, ms, "repair_passes must be 0..100 (got %d)", s->repair_passes);
        return ISO_ERR_INVALID;
    }
    char om[512];
    if (iso_opt_settings_validate(&s->opt, om, sizeof om) != ISO_OK) {
        iso_fmt(msg, ms, "optimizer: %s", om);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

iso_pareto *iso_pareto_create(void)
{
    iso_pareto *pa = calloc(1, sizeof *pa);
    if (pa) iso_pareto_settings_default(&pa->set);
    return pa;
}

static void clear(iso_pareto *pa)
{
    iso_problem_destroy(pa->p);
    pa->p = NULL;
    free(pa->g);
    free(pa->xs);
    pa->xs = NULL;
    free(pa->xa[0]);
    free(pa->xa[1]);
    free(pa->pt);
    free(pa->xbuf);
    pa->g = pa->xa[0] = pa->xa[1] = pa->xbuf = NULL;
    pa->pt = NULL;
    pa->anchored = 0;
    pa->repair_done = 0;
    memset(&pa->sum, 0, sizeof pa->sum);
}

void iso_pareto_destroy(iso_pareto *pa)
{
    if (!pa) return;
    clear(pa);
    free(pa);
}

const char *iso_pareto_message(const iso_pareto *pa) { return pa ? pa->msg : ""; }

static iso_status fail(iso_pareto *pa, iso_status st, const char *what)
{
    if (st == ISO_ERR_NOMEM) iso_fmt(pa->msg, sizeof pa->msg, "out of memory");
    else iso_fmt(pa->msg, sizeof pa->msg, "%s", what);
    return st;
}

/* The objective of the sweep: the term `on` alone (weight 1), every other
 * term off. */
static iso_status weights(iso_pareto *pa, iso_problem *p, size_t on)
{
    for (size_t t = 0; t < pa->n_terms; t++) {
        iso_status st = iso_problem_update_objective_weight(p, t, t == on ? 1.0 : 0.0);
        if (st != ISO_OK) return st;
    }
    return ISO_OK;
}

/* Constraint scalar k's item, named as the report shows it: an item over
 * operating conditions is one scalar per condition, each named
 * "... [condition]", and is named once as "... [worst of N conditions]".
 * Returns the item's scalar count (k is taken to be its first scalar). */
static size_t item_name(iso_problem *p, size_t k, char *out, size_t size)
{
    iso_fmt(out, size, "%s", iso_problem_constraint_name(p, k));
    size_t cnt = 1;
    char *br = strrchr(out, '[');
    if (iso_objective_constraint_item_worst(p, k, NULL, NULL, &cnt) != ISO_OK) return 1;
    if (cnt > 1 && br && br > out && br[-1] == ' ') {
        br[-1] = 0;
        size_t len = strlen(out);
        iso_fmt(out + len, size - len, " [worst of %zu conditions]", cnt);
    }
    return cnt ? cnt : 1;
}

/* A and B at x (SI) and the sweep constraint's g. A is its own term alone
 * as the objective (f_SI = the term; over conditions at its worst case, the
 * true worst, not the soft-max). B is what the sweep's limit holds:
 * the quantity of the sweep's constraint item, the worst over its scalars
 * (one per operating condition it is taken over), and g the largest of
 * theirs. B's objective term is not B here: over conditions it is a
 * soft-max above the worst (or a mean, or the nominal value alone). B comes
 * from the quantity, not from eps (1 + g), so it is exact also where its
 * limit is far away (the anchors' loose limit would cancel digits). Bench
 * problems: B's term alone. Leaves p weighted for A. */
static iso_status values_at(iso_pareto *pa, iso_problem *p, const double *x, double v[2], double *gb)
{
    double f;
    v[0] = v[1] = *gb = NAN;
    iso_status st = weights(pa, p, pa->term[0]);
    if (st == ISO_OK) st = iso_problem_eval(p, x, &f, NULL, pa->g, NULL);
    if (st != ISO_OK) return st;
    v[0] = iso_problem_objective_si(p);
    /* A worst-case term over conditions: its true worst, not the soft-max
     * the optimizer minimises (which lies up to s ln(n)/20 above it). */
    if (iso_objective_term_worst(p, pa->term[0], &f) == ISO_OK) v[0] = f;
    if (iso_objective_constraint_item_worst(p, pa->con, &v[1], gb, NULL) == ISO_OK) return ISO_OK;
    *gb = pa->g[pa->con];
    st = weights(pa, p, pa->term[1]);
    if (st == ISO_OK) st = iso_problem_eval(p, x, &f, NULL, NULL, NULL);
    if (st == ISO_OK) v[1] = iso_problem_objective_si(p);
    if (st == ISO_OK) st = weights(pa, p, pa->term[0]);
    return st;
}

iso_status iso_pareto_setup(iso_pareto *pa, const iso_problem *p0, const iso_pareto_settings *s)
{
    if (!pa) return ISO_ERR_INVALID;
    pa->msg[0] = 0;
    clear(pa);
    if (!p0 || !s) return fail(pa, ISO_ERR_INVALID, "pareto setup: NULL problem or settings");
    iso_status st = iso_pareto_settings_validate(s, pa->msg, sizeof pa->msg);
    if (st != ISO_OK) return st;
    if (p0->mode != PROBLEM_SPEC)
        return fail(pa, ISO_ERR_INVALID, "pareto setup: the problem must come from a spec (iso_problem_setup)");
    pa->set = *s;
    pa->set.opt.log = NULL; /* points run in workers: no interleaved logs */
    for (int k = 0; k < 2; k++) pa->qd[k] = iso_quantity_find(s->objectives[k]);
    pa->p = iso_problem_copy(p0, &st);
    if (!pa->p) return fail(pa, st, "pareto setup: cannot copy the problem");
    iso_problem *p = pa->p;
    char why[ISO_MSG_MAX];
    /* A: the spec's own term, or a new one. */
    pa->src_terms = iso_problem_n_objective_terms(p);
    pa->term[0] = iso_problem_find_objective_term(p, s->objectives[0]);
    pa->a_in_source = pa->term[0] != ISO_NOT_FOUND;
    if (pa->term[0] == ISO_NOT_FOUND && (st = iso_problem_add_objective_term(p, s->objectives[0], 1.0, &pa->term[0]))) {
        iso_fmt(why, sizeof why, "pareto: %s as the objective: %s", s->objectives[0], iso_problem_message(p));
        goto bad;
    }
    /* The constraint on B: the spec's (replaced by the sweep), or a new one
     * with a placeholder limit until the anchors fix the range. */
    pa->con = iso_problem_find_constraint(p, s->objectives[1]);
    pa->sum.replaced_limit = NAN;
    if (pa->con != ISO_NOT_FOUND) {
        size_t cnt = item_name(p, pa->con, pa->sum.replaced, sizeof pa->sum.replaced);
        pa->sum.replaced_limit = iso_problem_constraint_limit(p, pa->con);
        /* Another item on B (a second limit, other conditions) is not the
         * sweep's: it stays, and the front ends where it binds. Say so, an
         * item over conditions once (its worst), as the replaced one. */
        for (size_t k = 0; k < iso_problem_n_constraints(p); k++) {
            if (k >= pa->con && k < pa->con + cnt) continue;
            if (strcmp(iso_problem_constraint_quantity(p, k), s->objectives[1])) continue;
            char nm[sizeof pa->sum.kept[0]];
            size_t kc = item_name(p, k, nm, sizeof nm);
            if (pa->sum.n_kept < ISO_PARETO_MAX_KEPT)
                memcpy(pa->sum.kept[pa->sum.n_kept], nm, sizeof nm);
            pa->sum.n_kept++;
            k += kc - 1;
        }
    } else if ((st = iso_problem_add_constraint(p, s->objectives[1], 1.0, &pa->con))) {
        iso_fmt(why, sizeof why, "pareto: a limit on %s: %s", s->objectives[1], iso_problem_message(p));
        goto bad;
    }
    /* B's own term, off except in its anchor. */
    pa->term[1] = iso_problem_find_objective_term(p, s->objectives[1]);
    if (pa->term[1] == ISO_NOT_FOUND && (st = iso_problem_add_objective_term(p, s->objectives[1], 0.0, &pa->term[1]))) {
        iso_fmt(why, sizeof why, "pareto: %s as an objective: %s", s->objectives[1], iso_problem_message(p));
        goto bad;
    }
    pa->n = iso_problem_n_vars(p);
    pa->m = iso_problem_n_constraints(p);
    pa->n_terms = iso_problem_n_objective_terms(p);
    size_t np = (size_t)s->points;
    pa->g = malloc((pa->m ? pa->m : 1) * sizeof *pa->g);
    pa->xs = malloc((pa->n ? pa->n : 1) * sizeof *pa->xs);
    pa->xa[0] = malloc(pa->n * sizeof(double));
    pa->xa[1] = malloc(pa->n * sizeof(double));
    pa->pt = calloc(np, sizeof *pa->pt);
    pa->xbuf = malloc(np * pa->n * sizeof *pa->xbuf);
    if (!pa->g || !pa->xs || !pa->xa[0] || !pa->xa[1] || !pa->pt || !pa->xbuf) {
        st = ISO_ERR_NOMEM;
        goto bad;
    }
    for (size_t i = 0; i < np; i++) {
        pa->pt[i].x = pa->xbuf + i * pa->n;
        pa->pt[i].trade = NAN;
    }
    /* The anchors' B limit: a million times B at the start, so that it
     * never binds (B/eps - 1 stays near -1, a well-scaled inactive g). */
    double v[2], gb, *x0 = pa->xa[0];
    iso_problem_start(p, x0);
    if ((st = values_at(pa, p, x0, v, &gb)) != ISO_OK) {
        iso_fmt(why, sizeof why, "pareto: the start: %s", iso_problem_message(p));
        goto bad;
    }
    pa->loose = v[1] > 0 && isfinite(v[1]) ? 1e6 * v[1] : 1e6;
    pa->sum.n_points = np;
    pa->sum.n_chains = (np + (size_t)s->chain - 1) / (size_t)s->chain;
    pa->sum.knee = ISO_NOT_FOUND;
    pa->sum.hypervolume = NAN;
    return ISO_OK;
bad:
    {
        iso_status st2 = fail(pa, st, why);
        clear(pa);
        return st2;
    }
}

/* One certified run of p from its start; r is freed by the caller. */
static iso_status run_one(iso_pareto *pa, iso_problem *p, iso_opt_result *r)
{
    char m[512];
    memset(r, 0, sizeof *r);
    iso_status st = iso_optimize(p, &pa->set.opt, r, m, sizeof m);
    if (st != ISO_OK) iso_fmt(pa->msg, sizeof pa->msg, "pareto: %s", m);
    return st;
}

/* One epsilon-constraint point: minimise A alone subject to B <= limit, from
 * x0. On failure r is freed and pa holds the message. */
static iso_status run_at(iso_pareto *pa, iso_problem *q, double limit, const double *x0,
                         iso_opt_result *r)
{
    iso_status st = weights(pa, q, pa->term[0]);
    if (st == ISO_OK) st = iso_problem_update_constraint_limit(q, pa->con, limit);
    if (st == ISO_OK) st = iso_problem_update_start(q, x0);
    if (st != ISO_OK) {
        memset(r, 0, sizeof *r);
        return fail(pa, st, iso_problem_message(q));
    }
    st = run_one(pa, q, r);
    if (st != ISO_OK) iso_opt_result_free(r);
    return st;
}

static int feasible(iso_opt_outcome o) { return o == ISO_OPT_OPTIMAL || o == ISO_OPT_FEASIBLE; }

iso_status iso_pareto_anchors(iso_pareto *pa)
{
    if (!pa) return ISO_ERR_INVALID;
    pa->msg[0] = 0;
    if (!pa->p) return fail(pa, ISO_ERR_INVALID, "pareto: not set up");
    iso_problem *p = pa->p;
    double *x0 = pa->xs;
    iso_problem_start(p, x0);
    pa->sum.evaluations = pa->anchor_evals = 0;
    pa->sum.interrupted = 0;
    /* Anchor k minimises objective k alone with B's limit out of the way. */
    for (int k = 0; k < 2; k++) {
        iso_status st = weights(pa, p, pa->term[k]);
        if (st == ISO_OK) st = iso_problem_update_constraint_limit(p, pa->con, pa->loose);
        if (st == ISO_OK) st = iso_problem_update_start(p, x0);
        if (st != ISO_OK) return fail(pa, st, iso_problem_message(p));
        iso_opt_result r;
        st = run_one(pa, p, &r);
        if (st != ISO_OK) {
            iso_opt_result_free(&r);
            return st;
        }
        pa->sum.anchor_outcome[k] = r.outcome;
        pa->anchor_ok[k] = feasible(r.outcome);
        if (r.outcome == ISO_OPT_INTERRUPTED) {
            /* No range, no points: the caller sees summary.interrupted. */
            pa->sum.interrupted = 1;
            pa->anchor_evals += r.evaluations;
            pa->sum.evaluations = pa->anchor_evals;
            iso_opt_result_free(&r);
            return ISO_OK;
        }
        pa->anchor_evals += r.evaluations;
        pa->sum.evaluations = pa->anchor_evals;
        memcpy(pa->xa[k], r.x, pa->n * sizeof *r.x);
        iso_opt_result_free(&r);
        double gb;
        st = values_at(pa, p, pa->xa[k], pa->sum.anchor_value[k], &gb);
        if (st != ISO_OK) return fail(pa, st, iso_problem_message(p));
    }
    /* The range: as given, or from the anchors (hi: B where A is least; lo:
     * B's own least value). */
    double lo = pa->set.range[0], hi = pa->set.range[1];
    pa->sum.range_from_anchors = isnan(lo);
    if (pa->sum.range_from_anchors) {
        if (!pa->anchor_ok[0] || !pa->anchor_ok[1]) {
            iso_fmt(pa->msg, sizeof pa->msg, "pareto: the anchor minimising %s alone is %s: no range for %s "
                    "(give one: --range LO:HI)", pa->anchor_ok[0] ? pa->set.objectives[1] : pa->set.objectives[0],
                    iso_opt_outcome_name(pa->anchor_ok[0] ? pa->sum.anchor_outcome[1] : pa->sum.anchor_outcome[0]),
                    pa->set.objectives[1]);
            return ISO_ERR_INVALID;
        }
        lo = pa->sum.anchor_value[1][1];
        hi = pa->sum.anchor_value[0][1];
        if (!(lo > 0 && hi > lo * (1 + 1e-9))) {
            iso_fmt(pa->msg, sizeof pa->msg, "pareto: the anchors give no range for %s (%g to %g SI): the two "
                    "quantities do not conflict here", pa->set.objectives[1], lo, hi);
            return ISO_ERR_INVALID;
        }
    }
    pa->sum.range[0] = lo;
    pa->sum.range[1] = hi;
    /* eps_i = lo + (hi - lo) i / (N - 1), with both ends exact. */
    size_t np = pa->sum.n_points;
    for (size_t i = 0; i < np; i++) {
        pa->pt[i].limit = i + 1 == np ? hi : lo + (hi - lo) * (double)i / (double)(np - 1);
        pa->pt[i].ran = 0;
        pa->pt[i].repaired = 0;
        pa->pt[i].repaired_from = ISO_NOT_FOUND;
    }
    pa->repair_done = 0;
    if (weights(pa, p, pa->term[0]) != ISO_OK) return fail(pa, ISO_ERR_INVALID, iso_problem_message(p));
    pa->anchored = 1;
    return ISO_OK;
}

size_t iso_pareto_n_points(const iso_pareto *pa) { return pa && pa->p ? pa->sum.n_points : 0; }
size_t iso_pareto_n_chains(const iso_pareto *pa) { return pa && pa->p ? pa->sum.n_chains : 0; }

void iso_pareto_chain_span(const iso_pareto *pa, size_t c, size_t *first, size_t *count)
{
    size_t f = 0, k = 0;
    if (pa && pa->p && c < pa->sum.n_chains) {
        f = c * (size_t)pa->set.chain;
        k = pa->sum.n_points - f < (size_t)pa->set.chain ? pa->sum.n_points - f : (size_t)pa->set.chain;
    }
    if (first) *first = f;
    if (count) *count = k;
}

/* The start of a chain whose first limit is eps: on the segment between the
 * two anchors' optima (scaled x), at the fraction of the way from B's
 * anchor (B = lo) to A's (B = hi) that eps is, clipped to [0, 1]
 * (ISO_PARETO_START_INTERPOLATE), or the anchor whose B is nearer eps
 * (ISO_PARETO_START_NEAREST_ANCHOR: a designed point of one basin, where
 * the interpolation can land between basins); one anchor alone if the
 * other is not feasible, else the spec's start. Only the anchors are known
 * when a chain starts: the chains run in parallel. */
static void chain_start(const iso_pareto *pa, double eps, double *x)
{
    int a = pa->anchor_ok[0], b = pa->anchor_ok[1];
    if (a && b && pa->set.chain_start == ISO_PARETO_START_NEAREST_ANCHOR) {
        double bB = pa->sum.anchor_value[1][1], bA = pa->sum.anchor_value[0][1];
        memcpy(x, pa->xa[fabs(eps - bA) <= fabs(eps - bB) ? 0 : 1], pa->n * sizeof *x);
    } else if (a && b) {
        double bB = pa->sum.anchor_value[1][1], bA = pa->sum.anchor_value[0][1];
        double t = bA > bB ? (eps - bB) / (bA - bB) : 1;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        for (size_t k = 0; k < pa->n; k++) x[k] = pa->xa[1][k] + t * (pa->xa[0][k] - pa->xa[1][k]);
    } else if (a || b) {
        memcpy(x, pa->xa[a ? 0 : 1], pa->n * sizeof *x);
    } else {
        iso_problem_start(pa->p, x);
    }
}

iso_status iso_pareto_run_chain(iso_pareto *pa, size_t c)
{
    if (!pa) return ISO_ERR_INVALID;
    pa->msg[0] = 0;
    if (!pa->p || !pa->anchored || c >= pa->sum.n_chains)
        return fail(pa, ISO_ERR_INVALID, "pareto: run_chain needs the anchors and a chain index < n_chains");
    size_t first, count;
    iso_pareto_chain_span(pa, c, &first, &count);
    /* Each chain on its own copy of the post-anchor problem: what it
     * computes cannot depend on which chains ran before it in this process. */
    iso_status st;
    iso_problem *q = iso_problem_copy(pa->p, &st);
    if (!q) return fail(pa, st, "pareto: cannot copy the problem");
    pa->repair_done = 0;
    double *xs = pa->xs;
    chain_start(pa, pa->pt[first].limit, xs);
    for (size_t i = first; i < first + count && st == ISO_OK; i++) {
        iso_pareto_point *pt = &pa->pt[i];
        pt->repaired = 0;
        pt->repaired_from = ISO_NOT_FOUND;
        iso_opt_result r;
        if ((st = run_at(pa, q, pt->limit, xs, &r)) != ISO_OK) break;
        pt->outcome = r.outcome;
        pt->evaluations = r.evaluations;
        memcpy(pt->x, r.x, pa->n * sizeof *r.x);
        iso_opt_result_free(&r);
        if (values_at(pa, q, pt->x, pt->value, &pt->g_limit) != ISO_OK) pt->outcome = ISO_OPT_FAILED;
        pt->ran = 1;
        if (pt->outcome == ISO_OPT_INTERRUPTED) {
            /* The points before it stand; it is kept, marked by its outcome. */
            pa->sum.interrupted = 1;
            break;
        }
        /* Warm start: from the last feasible optimum; an infeasible point
         * passes on the start it had. */
        if (feasible(pt->outcome)) memcpy(xs, pt->x, pa->n * sizeof *xs);
    }
    iso_problem_destroy(q);
    return st;
}

iso_status iso_pareto_chain_write(const iso_pareto *pa, size_t c, FILE *out)
{
    if (!pa || !pa->p || !pa->anchored || !out || c >= pa->sum.n_chains) return ISO_ERR_INVALID;
    size_t first, count;
    iso_pareto_chain_span(pa, c, &first, &count);
    fprintf(out, "%s 1 %zu %zu %zu %zu %zu %a %a\n", PARETO_MAGIC, pa->sum.n_points, pa->n, c, first, count,
            pa->sum.range[0], pa->sum.range[1]);
    for (size_t i = first; i < first + count; i++) {
        const iso_pareto_point *pt = &pa->pt[i];
        fprintf(out, "%zu %d %d %zu %a %a %a", i, pt->ran, (int)pt->outcome, pt->evaluations, pt->value[0],
                pt->value[1], pt->g_limit);
        for (size_t k = 0; k < pa->n; k++) fprintf(out, " %a", pt->x[k]);
        fputc('\n', out);
    }
    fprintf(out, "end\n");
    return ferror(out) ? ISO_ERR_IO : ISO_OK;
}

static int token(FILE *in, char *buf, size_t size)
{
    char fmt[16];
    snprintf(fmt, sizeof fmt, "%%%zus", size - 1);
    return fscanf(in, fmt, buf) == 1;
}
static int tok_size(FILE *in, size_t *v)
{
    char b[64], *e;
    if (!token(in, b, sizeof b)) return 0;
    unsigned long long u = strtoull(b, &e, 10);
    *v = (size_t)u;
    return *e == 0 && b[0] != '-';
}
static int tok_double(FILE *in, double *v)
{
    char b[64], *e;
    if (!token(in, b, sizeof b)) return 0;
    *v = strtod(b, &e);
    return *e == 0;
}

iso_status iso_pareto_chain_read(iso_pareto *pa, size_t c, FILE *in)
{
    if (!pa) return ISO_ERR_INVALID;
    pa->msg[0] = 0;
    if (!pa->p || !pa->anchored || !in || c >= pa->sum.n_chains)
        return fail(pa, ISO_ERR_INVALID, "pareto: chain_read needs the anchors and a chain index < n_chains");
    size_t first, count, v[6];
    double r[2];
    char magic[32];
    iso_pareto_chain_span(pa, c, &first, &count);
    int ok = token(in, magic, sizeof magic) && !strcmp(magic, PARETO_MAGIC);
    for (int k = 0; ok && k < 6; k++) ok = tok_size(in, &v[k]);
    ok = ok && tok_double(in, &r[0]) && tok_double(in, &r[1]);
    ok = ok && v[0] == 1 && v[1] == pa->sum.n_points && v[2] == pa->n && v[3] == c && v[4] == first && v[5] == count &&
         r[0] == pa->sum.range[0] && r[1] == pa->sum.range[1];
    for (size_t i = first; ok && i < first + count; i++) {
        iso_pareto_point *pt = &pa->pt[i];
        size_t idx, ran, oc, ev;
        ok = tok_size(in, &idx) && idx == i && tok_size(in, &ran) && ran <= 1 && tok_size(in, &oc) &&
             oc <= ISO_OPT_INTERRUPTED && tok_size(in, &ev) && tok_double(in, &pt->value[0]) &&
             tok_double(in, &pt->value[1]) && tok_double(in, &pt->g_limit);
        for (size_t k = 0; ok && k < pa->n; k++) ok = tok_double(in, &pt->x[k]);
        /* A point with a design (optimal or feasible) has finite values and
         * x: a NaN one would go on the front, no dominance test being true. */
        if (ok && ran && (oc == ISO_OPT_OPTIMAL || oc == ISO_OPT_FEASIBLE)) {
            ok = isfinite(pt->value[0]) && isfinite(pt->value[1]);
            for (size_t k = 0; ok && k < pa->n; k++) ok = isfinite(pt->x[k]);
        }
        if (ok) {
            pt->ran = (int)ran;
            pt->outcome = (iso_opt_outcome)oc;
            pt->evaluations = ev;
            pt->repaired = 0;
            pt->repaired_from = ISO_NOT_FOUND;
            if (pt->ran && pt->outcome == ISO_OPT_INTERRUPTED) pa->sum.interrupted = 1;
        }
    }
    ok = ok && token(in, magic, sizeof magic) && !strcmp(magic, "end");
    pa->repair_done = 0;
    if (!ok) {
        for (size_t i = first; i < first + count; i++) pa->pt[i].ran = 0;
        iso_fmt(pa->msg, sizeof pa->msg, "pareto: chain %zu: malformed, or from another sweep", c);
        return ISO_ERR_IO;
    }
    return ISO_OK;
}

/* Sort front indices by A ascending, ties by index (insertion sort: the
 * front is short, and no global state for qsort's comparator). */
static void sort_by_a(const iso_pareto_point *P, size_t *f, size_t nf)
{
    for (size_t k = 1; k < nf; k++) {
        size_t v = f[k], j = k;
        while (j > 0 && (P[f[j - 1]].value[0] > P[v].value[0] ||
                         (P[f[j - 1]].value[0] == P[v].value[0] && f[j - 1] > v))) {
            f[j] = f[j - 1];
            j--;
        }
        f[j] = v;
    }
}

/* The best computed design feasible for limit eps other than point i's own:
 * the least A over the feasible points and anchors with
 *   B_j / eps - 1 <= constraint_tol
 * (every other constraint is the same in all runs, so a feasible outcome
 * anywhere is feasible here), ties to the lower index, points before the
 * anchors. Returns its A (INFINITY: none), *src its repaired_from code. */
static double best_feasible_for(const iso_pareto *pa, size_t i, double eps, size_t *src, const double **x,
                                const double **v)
{
    double best = INFINITY, ctol = pa->set.opt.constraint_tol;
    *src = ISO_NOT_FOUND;
    *x = *v = NULL;
    for (size_t j = 0; j < pa->sum.n_points; j++) {
        const iso_pareto_point *q = &pa->pt[j];
        if (j == i || !q->ran || !feasible(q->outcome)) continue;
        if (q->value[1] / eps - 1 <= ctol && q->value[0] < best) {
            best = q->value[0];
            *src = j;
            *x = q->x;
            *v = q->value;
        }
    }
    for (int k = 0; k < 2; k++) {
        const double *av = pa->sum.anchor_value[k];
        if (!pa->anchor_ok[k] || !(av[1] / eps - 1 <= ctol) || !(av[0] < best)) continue;
        best = av[0];
        *src = ISO_PARETO_FROM_ANCHOR(k);
        *x = pa->xa[k];
        *v = av;
    }
    return best;
}

/* The repair (isotune.h, iso_pareto_finish). With B <= eps_i and every other
 * constraint the same, any design j with B_j <= eps_i is feasible for point
 * i, so its optimum obeys
 *   A_i* <= min { A_j : B_j <= eps_i },
 * and a point above that bound is a worse local optimum (a chain that fell
 * into another basin). It is re-run from the bound's design; if the
 * certified re-run still ends above the bound, the bound's design itself
 * stands for it (feasible, not certified optimal for this limit). Runs in
 * the calling process after every chain, on one copy of the post-anchor
 * problem, in a fixed order: the same bits however the chains ran. */
static iso_status repair(iso_pareto *pa)
{
    iso_pareto_summary *S = &pa->sum;
    iso_pareto_point *P = pa->pt;
    size_t np = S->n_points;
    S->n_repaired = S->repair_runs = S->repair_passes = 0;
    for (size_t i = 0; i < np; i++) {
        int ok = P[i].ran && feasible(P[i].outcome);
        P[i].value_chain[0] = ok ? P[i].value[0] : NAN;
        P[i].value_chain[1] = ok ? P[i].value[1] : NAN;
    }
    if (pa->set.repair_passes <= 0 || S->interrupted) return ISO_OK;
    iso_status st;
    iso_problem *q = iso_problem_copy(pa->p, &st);
    if (!q) return fail(pa, st, "pareto: cannot copy the problem");
    double *xj = pa->xs;
    st = ISO_OK;
    for (int pass = 0; pass < pa->set.repair_passes && st == ISO_OK && !S->interrupted; pass++) {
        int improved = 0;
        S->repair_passes++;
        for (size_t i = 0; i < np && st == ISO_OK && !S->interrupted; i++) {
            iso_pareto_point *pt = &P[i];
            if (!pt->ran || pt->outcome == ISO_OPT_INTERRUPTED) continue;
            double fi = feasible(pt->outcome) ? pt->value[0] : INFINITY;
            size_t src;
            const double *xs, *vs;
            double fj = best_feasible_for(pa, i, pt->limit, &src, &xs, &vs);
            /* Better by more than 1e-9 of the larger magnitude. */
            if (!(fj < fi - 1e-9 * fmax(fabs(fj), isfinite(fi) ? fabs(fi) : 0))) continue;
            /* xs may be a point's x that this run overwrites: a copy. */
            memcpy(xj, xs, pa->n * sizeof *xj);
            double vj[2] = {vs[0], vs[1]};
            iso_opt_result r;
            if ((st = run_at(pa, q, pt->limit, xj, &r)) != ISO_OK) break;
            S->repair_runs++;
            pt->evaluations += r.evaluations;
            if (r.outcome == ISO_OPT_INTERRUPTED) {
                /* The point stays as its chain left it. */
                S->interrupted = 1;
                iso_opt_result_free(&r);
                break;
            }
            double v[2], gb;
            int rok = feasible(r.outcome) && values_at(pa, q, r.x, v, &gb) == ISO_OK;
            double tol = 1e-9 * fabs(fj);
            if (rok && v[0] <= fj + tol) {
                pt->outcome = r.outcome;
                memcpy(pt->x, r.x, pa->n * sizeof *r.x);
                pt->value[0] = v[0];
                pt->value[1] = v[1];
                pt->g_limit = gb;
            } else if (values_at(pa, q, xj, v, &gb) == ISO_OK) {
                /* The re-run ended above the bound (or not feasible): the
                 * bound's design, evaluated again under this limit. */
                pt->outcome = ISO_OPT_FEASIBLE;
                memcpy(pt->x, xj, pa->n * sizeof *xj);
                pt->value[0] = v[0];
                pt->value[1] = v[1];
                pt->g_limit = gb;
            } else {
                pt->outcome = ISO_OPT_FEASIBLE;
                memcpy(pt->x, xj, pa->n * sizeof *xj);
                pt->value[0] = vj[0];
                pt->value[1] = vj[1];
                pt->g_limit = vj[1] / pt->limit - 1;
            }
            iso_opt_result_free(&r);
            if (!pt->repaired) S->n_repaired++;
            pt->repaired = 1;
            pt->repaired_from = src;
            improved = 1;
        }
        if (!improved) break;
    }
    iso_problem_destroy(q);
    return st;
}

/* The front's slope at each optimal point whose limit binds: with A alone
 * the objective (f = A / scale) and B <= L the sweep's item, B = L there and
 *   dA/dB = dA* / dL = (A / f) sum over the item's scalars of df* / dL,
 * the envelope theorem's figure (iso_opt_sensitivities).
 * Where A is a worst-case term over operating conditions, the optimizer
 * minimises its soft-max F (over_conditions), which lies above the true
 * worst A that the front reports (values_at), and dF* / dL is not dA/dL
 * along the front: A = F - R(x), and R moves with the design (on
 * tune-case01-robust.yaml with A static_deflection, B isolator_weight, the
 * multiplier's figure read 2 % to 3.5 % off the reported column's central
 * difference). The envelope theorem gives no dx* / dL, so there the slope is
 * a central difference along the front itself: the point re-optimised from
 * its own design at L (1 +- 1e-3) (a copy of the problem, runs counted in
 * the summary's evaluations), dA/dB = (A+ - A-) / (B+ - B-) with the
 * true worst A and B of each run; at an end of the front, where the
 * limit does not bind at L (1 + 1e-3) or L (1 - 1e-3) is not optimal
 * (nothing feasible below), the one-sided difference between the point
 * and the other run. NAN unless at least one run is optimal.
 * Leaves the sweep's limit where it was. */
static double softmax_trade(iso_pareto *pa, iso_problem *c, const iso_pareto_point *q, size_t *evals)
{
    const double h = 1e-3;
    double A[2], B[2];
    int ok[2];
    for (int s = 0; s < 2; s++) {
        iso_opt_result r;
        ok[s] = 0;
        if (run_at(pa, c, q->limit * (s ? 1 + h : 1 - h), q->x, &r) != ISO_OK) return NAN;
        *evals += r.evaluations;
        double v[2], gb;
        ok[s] = r.outcome == ISO_OPT_OPTIMAL && values_at(pa, c, r.x, v, &gb) == ISO_OK &&
                !(s && gb < -pa->set.active_tol);
        iso_opt_result_free(&r);
        A[s] = v[0];
        B[s] = v[1];
    }
    /* One side lost (the limit no longer binds above, or nothing is
     * feasible below: the ends of the front): the point itself stands in. */
    if (ok[0] != ok[1])
        for (int s = 0; s < 2; s++)
            if (!ok[s]) {
                A[s] = q->value[0];
                B[s] = q->value[1];
                ok[s] = 1;
            }
    return ok[0] && ok[1] && B[1] != B[0] ? (A[1] - A[0]) / (B[1] - B[0]) : NAN;
}

static iso_status trades(iso_pareto *pa)
{
    iso_problem *p = pa->p;
    size_t n = pa->n, m = pa->m, cnt = 1;
    for (size_t i = 0; i < pa->sum.n_points; i++) pa->pt[i].trade = NAN;
    if (!m) return ISO_OK;
    (void)iso_objective_constraint_item_worst(p, pa->con, NULL, NULL, &cnt);
    int soft = iso_objective_term_softmax(p, pa->term[0]);
    iso_problem *c = NULL;
    iso_status st = ISO_OK;
    if (soft && !(c = iso_problem_copy(p, &st))) return fail(pa, st, "pareto: cannot copy the problem");
    iso_opt_sensitivity *sv = malloc(m * sizeof *sv);
    if (!sv) {
        iso_problem_destroy(c);
        return fail(pa, ISO_ERR_NOMEM, "");
    }
    double L0 = iso_problem_constraint_limit(p, pa->con);
    st = weights(pa, p, pa->term[0]);
    size_t extra = 0;
    for (size_t i = 0; st == ISO_OK && i < pa->sum.n_points; i++) {
        iso_pareto_point *q = &pa->pt[i];
        if (!q->ran || q->outcome != ISO_OPT_OPTIMAL || q->duplicate || !q->x) continue;
        if ((st = iso_problem_update_constraint_limit(p, pa->con, q->limit)) != ISO_OK) break;
        iso_opt_result r;
        memset(&r, 0, sizeof r);
        r.outcome = ISO_OPT_OPTIMAL;
        r.n = n;
        r.m = m;
        r.x = q->x;
        if (iso_opt_sensitivities(p, &r, sv) != ISO_OK) continue;
        /* A alone is on: d_objective_si is dA* / dL (NAN where f is 0) */
        double d = 0;
        for (size_t k = pa->con; k < pa->con + cnt; k++) d += sv[k].d_objective_si;
        q->trade = d;
        /* The multiplier's figure is 0 where the limit does not bind: no
         * runs needed there. */
        if (soft && q->trade != 0 && isfinite(q->trade)) q->trade = softmax_trade(pa, c, q, &extra);
    }
    if (st == ISO_OK && isfinite(L0)) st = iso_problem_update_constraint_limit(p, pa->con, L0);
    pa->sum.evaluations += extra;
    free(sv);
    iso_problem_destroy(c);
    return st == ISO_OK ? ISO_OK : fail(pa, st, iso_problem_message(p));
}

/* The front's designs against the spec's travel constraints by time
 * integration (iso_opt_result_travel's rule): the optimizer met their
 * closed-form envelope, which can understate them. A check that cannot run
 * leaves the point unchecked (-1). */
static void travel_check(iso_pareto *pa)
{
    iso_pareto_summary *S = &pa->sum;
    S->n_front_travel_exceeds = S->n_front_travel_unchecked = 0;
    S->travel_unchecked_why[0] = 0;
    iso_opt_travel *rows = malloc((pa->m ? pa->m : 1) * sizeof *rows);
    for (size_t i = 0; i < S->n_points; i++) {
        iso_pareto_point *q = &pa->pt[i];
        q->travel_exceeds = -1;
        size_t nr = 0;
        if (!q->on_front || !q->x) continue;
        iso_status st = rows ? iso_objective_travel_verify(pa->p, q->x, NULL, pa->set.opt.constraint_tol, rows,
                                                           pa->m, &nr)
                             : ISO_ERR_NOMEM;
        if (st != ISO_OK) {
            /* not the same as no travel constraint: counted, and why */
            if (!S->n_front_travel_unchecked++)
                iso_fmt(S->travel_unchecked_why, sizeof S->travel_unchecked_why, "%s",
                        rows ? iso_problem_message(pa->p) : "out of memory");
            continue;
        }
        if (nr == 0) continue;
        q->travel_exceeds = 0;
        for (size_t k = 0; k < nr; k++) q->travel_exceeds += rows[k].exceeds != 0;
        S->n_front_travel_exceeds += q->travel_exceeds > 0;
    }
    free(rows);
}

iso_status iso_pareto_finish(iso_pareto *pa)
{
    if (!pa) return ISO_ERR_INVALID;
    pa->msg[0] = 0;
    if (!pa->p || !pa->anchored) return fail(pa, ISO_ERR_INVALID, "pareto: finish needs the anchors");
    if (!pa->repair_done) {
        iso_status st = repair(pa);
        if (st != ISO_OK) return st;
        pa->repair_done = 1;
    }
    iso_pareto_summary *S = &pa->sum;
    iso_pareto_point *P = pa->pt;
    size_t np = S->n_points;
    S->n_front = S->n_duplicates = S->n_not_feasible = 0;
    S->knee = ISO_NOT_FOUND;
    S->knee_distance = NAN;
    S->hypervolume = NAN;
    /* Equal within 1e-9 of each objective's largest magnitude. */
    double tol[2] = {0, 0};
    size_t best_dup = ISO_NOT_FOUND;
    for (size_t i = 0; i < np; i++) {
        P[i].on_front = 0;
        P[i].duplicate = 0;
        if (!P[i].ran || !feasible(P[i].outcome)) {
            S->n_not_feasible++;
            continue;
        }
        for (int k = 0; k < 2; k++) tol[k] = fmax(tol[k], 1e-9 * fabs(P[i].value[k]));
        if (P[i].g_limit < -pa->set.active_tol) {
            P[i].duplicate = 1;
            S->n_duplicates++;
            if (best_dup == ISO_NOT_FOUND || P[i].value[0] < P[best_dup].value[0]) best_dup = i;
        }
    }
    for (size_t i = 0; i < np; i++) {
        if (!P[i].ran || !feasible(P[i].outcome)) continue;
        /* Equal points count once: the one that comes first with the
         * points whose limit binds and the best duplicate ahead of the other
         * duplicates (the unconstrained optimum again, where the rule is
         * "only the best of them"), then by index. A duplicate that no
         * point dominates or equals stays: where the optimizer ends at
         * different designs with the limit inactive (a chain in another
         * basin, a run stopped "feasible"), each such design is a point of
         * the front. */
        int rank_i = P[i].duplicate && i != best_dup;
        int dominated = 0;
        for (size_t j = 0; j < np && !dominated; j++) {
            if (j == i || !P[j].ran || !feasible(P[j].outcome)) continue;
            double da = P[j].value[0] - P[i].value[0], db = P[j].value[1] - P[i].value[1];
            int le = da <= tol[0] && db <= tol[1];
            int lt = da < -tol[0] || db < -tol[1];
            int rank_j = P[j].duplicate && j != best_dup;
            /* Dominated, or equal to a point ahead of it (kept once). */
            if (le && (lt || rank_j < rank_i || (rank_j == rank_i && j < i))) dominated = 1;
        }
        if (!dominated) {
            P[i].on_front = 1;
            S->n_front++;
        }
    }
    size_t nf = S->n_front, *f = malloc((nf ? nf : 1) * sizeof *f);
    if (!f) return fail(pa, ISO_ERR_NOMEM, "");
    for (size_t i = 0, k = 0; i < np; i++)
        if (P[i].on_front) f[k++] = i;
    sort_by_a(P, f, nf);
    /* Reference point: given, or 1.1 x the worst (largest) of each objective
     * over the front. */
    S->reference_default = isnan(pa->set.reference[0]);
    if (S->reference_default) {
        double w[2] = {-INFINITY, -INFINITY};
        for (size_t k = 0; k < nf; k++)
            for (int q = 0; q < 2; q++) w[q] = fmax(w[q], P[f[k]].value[q]);
        S->reference[0] = nf ? 1.1 * w[0] : NAN;
        S->reference[1] = nf ? 1.1 * w[1] : NAN;
    } else {
        S->reference[0] = pa->set.reference[0];
        S->reference[1] = pa->set.reference[1];
    }
    /* Exact 2-D hypervolume of the staircase: with the front sorted by A
     * ascending (so B descending) and clipped to the points inside the
     * reference r,
     *   HV = sum_k (a_{k+1} - a_k) (r_B - b_k),  a_{K} = r_A. */
    if (nf) {
        double hv = 0, rA = S->reference[0], rB = S->reference[1];
        size_t prev = ISO_NOT_FOUND;
        for (size_t k = 0; k < nf; k++) {
            const iso_pareto_point *q = &P[f[k]];
            if (!(q->value[0] < rA && q->value[1] < rB)) continue;
            if (prev != ISO_NOT_FOUND) hv += (q->value[0] - P[prev].value[0]) * (rB - P[prev].value[1]);
            prev = f[k];
        }
        if (prev != ISO_NOT_FOUND) hv += (rA - P[prev].value[0]) * (rB - P[prev].value[1]);
        S->hypervolume = hv;
    }
    /* Knee: with a = (A - A_min)/(A_max - A_min) and b likewise over the
     * front, the extremes are (0, 1) and (1, 0) and the distance of a point
     * from the line through them, towards the ideal point, is
     *   d = (1 - a - b) / sqrt(2);
     * the knee is the front point with the largest d > 0. */
    if (nf >= 3) {
        double a0 = P[f[0]].value[0], a1 = P[f[nf - 1]].value[0];
        double b0 = P[f[nf - 1]].value[1], b1 = P[f[0]].value[1];
        double best = 0;
        if (a1 > a0 && b1 > b0)
            for (size_t k = 1; k + 1 < nf; k++) {
                const iso_pareto_point *q = &P[f[k]];
                double a = (q->value[0] - a0) / (a1 - a0), b = (q->value[1] - b0) / (b1 - b0);
                double d = (1 - a - b) / sqrt(2.0);
                if (d > best) {
                    best = d;
                    S->knee = f[k];
                    S->knee_distance = d;
                }
            }
    }
    free(f);
    travel_check(pa);
    S->evaluations = pa->anchor_evals;
    for (size_t i = 0; i < np; i++) S->evaluations += P[i].evaluations;
    return trades(pa);
}

iso_status iso_pareto_run(iso_pareto *pa)
{
    iso_status st = iso_pareto_anchors(pa);
    if (st != ISO_OK) return st;
    if (pa->sum.interrupted) return ISO_OK; /* in the anchors: nothing to finish */
    for (size_t c = 0; c < pa->sum.n_chains && st == ISO_OK && !pa->sum.interrupted; c++)
        st = iso_pareto_run_chain(pa, c);
    if (st == ISO_OK) st = iso_pareto_finish(pa);
    return st;
}

const iso_pareto_point *iso_pareto_point_at(const iso_pareto *pa, size_t i)
{
    return pa && pa->p && i < pa->sum.n_points ? &pa->pt[i] : NULL;
}
const iso_pareto_summary *iso_pareto_summary_of(const iso_pareto *pa) { return pa && pa->p ? &pa->sum : NULL; }
const iso_pareto_settings *iso_pareto_settings_of(const iso_pareto *pa) { return pa ? &pa->set : NULL; }
iso_problem *iso_pareto_problem(iso_pareto *pa) { return pa ? pa->p : NULL; }

void iso_pareto_var_key(const iso_pareto *pa, size_t k, char *buf, size_t size)
{
    if (!pa || !pa->p || k >= pa->n) {
        iso_fmt(buf, size, "x%zu", k);
        return;
    }
    iso_design_view v;
    iso_objective_view(pa->p, &v);
    static const char *const unit[DV_COUNT] = {
        [DV_K] = "n_per_m", [DV_C] = "n_s_per_m", [DV_MASS] = "kg", [DV_TUNE] = "rad_per_s",
        [DV_X] = "m",       [DV_Y] = "m",         [DV_Z] = "m",     [DV_M3] = "kg"};
    const char *u = v.d->vars[k].field < DV_COUNT ? unit[v.d->vars[k].field] : NULL;
    const char *name = iso_problem_var_name(pa->p, k);
    if (u) iso_fmt(buf, size, "%s_%s", name, u);
    else iso_fmt(buf, size, "%s", name);
}

iso_status iso_pareto_write_point_spec(iso_pareto *pa, size_t i, FILE *out)
{
    if (!pa) return ISO_ERR_INVALID;
    pa->msg[0] = 0;
    if (!pa->p || !pa->anchored || i >= pa->sum.n_points || !out) {
        iso_fmt(pa->msg, sizeof pa->msg, "write_point_spec: needs the anchors, a point index below %zu and a stream",
                pa->sum.n_points);
        return ISO_ERR_INVALID;
    }
    const iso_pareto_point *pt = &pa->pt[i];
    /* A point that did not run (or stopped before a design) has none. */
    if (!pt->ran || pt->outcome == ISO_OPT_INTERRUPTED) {
        iso_fmt(pa->msg, sizeof pa->msg, "write_point_spec: point %zu has no design (it %s)", i,
                pt->ran ? "was interrupted" : "did not run");
        return ISO_ERR_INVALID;
    }
    fprintf(out, "# isotune %s pareto point %zu of %zu: minimise %s subject to %s <= %.17g (SI), %s\n",
            iso_version(), i, pa->sum.n_points, pa->set.objectives[0], pa->set.objectives[1], pt->limit,
            iso_opt_outcome_name(pt->outcome));
    fprintf(out, "# at this design: %s = %.17g, %s = %.17g (SI)\n", pa->set.objectives[0], pt->value[0],
            pa->set.objectives[1], pt->value[1]);
    /* The point minimised A alone, but a spec cannot state a zero weight:
     * the source's objective stays, and optimize minimises that. */
    if (pa->src_terms > 1 || !pa->a_in_source)
        fprintf(out, "# this point minimised %s alone; the objective below is the source's (%zu term%s%s), so\n"
                     "# `isotune optimize` on this spec minimises that and can move the design%s\n",
                pa->set.objectives[0], pa->src_terms, pa->src_terms == 1 ? "" : "s",
                pa->a_in_source ? "" : ", without it", pa->a_in_source ? " a little" : "");
    /* The spec carries the point's limit on B (its constraint's max where
     * the source states it), so that it re-optimizes at this point; the
     * problem's own limit is put back after. */
    double keep = iso_problem_constraint_limit(pa->p, pa->con);
    iso_status st = iso_problem_update_constraint_limit(pa->p, pa->con, pt->limit);
    if (st == ISO_OK) st = iso_problem_write_spec(pa->p, pt->x, out);
    if (st != ISO_OK) iso_fmt(pa->msg, sizeof pa->msg, "%s", iso_problem_message(pa->p));
    iso_status s2 = iso_problem_update_constraint_limit(pa->p, pa->con, keep);
    return st != ISO_OK ? st : s2;
}
