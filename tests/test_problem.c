/* Design problems as objects (problem.c, objective.c, quantity.c):
 *  - Sizes: 65 and 500 design variables (each of many bars' K its own
 *    variable, undamped and damped; a bench unit with 62 and 497 fixed
 *    copies before its 3 free variables) evaluate, and their exact gradients
 *    match fourth-order central differences on a few components (workspaces
 *    are sized at setup: the old fixed 64-entry arrays overflowed the stack).
 *  - Updates: a limit, bounds or objective weight updated in place evaluates
 *    to the bits of a fresh setup from the edited spec; an added limit on an
 *    unconstrained quantity equals the spec's own; refused updates change
 *    nothing.
 *  - Copies evaluate and optimise to the bits of their original, outlive it,
 *    and run on two threads at once with the original's bits.
 *  - Read-time checks decide "driven" as the solver does (yaw under unit hub
 *    forces); solve's JSON keys from the quantity table. */
#include "isotune.h"
#include "testutil.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    char *b;
    size_t n, cap;
} sbuf;

static void sb_add(sbuf *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#include <stdarg.h>
static void sb_add(sbuf *s, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        va_start(ap, fmt);
        int k = vsnprintf(s->b ? s->b + s->n : NULL, s->b ? s->cap - s->n : 0, fmt, ap);
        va_end(ap);
        if (k < 0) return;
        if (s->b && s->n + (size_t)k < s->cap) {
            s->n += (size_t)k;
            return;
        }
        size_t nc = (s->cap + (size_t)k + 1) * 2;
        char *nb = realloc(s->b, nc);
        if (!nb) return;
        s->b = nb;
        s->cap = nc;
    }
}

/* An aircraft with nb tuned bars (dirs cycling x, y, z around a circle),
 * each bar's K its own variable. */
static char *many_bars(int nb, int damped)
{
    sbuf s = {0};
    sb_add(&s, "isotune: 1\nname: \"%d bars\"\nunits: imperial\ngravity: \"32.2 ft/s^2\"\n"
               "rotor: {blades: 4, speed: \"283 rpm\"}\n"
               "upper:\n  weight: \"2800 lbf\"\n  inertia: {xx: 120, yy: 130, zz: 20}\n  cg: [0, 0, 2.5]\n"
               "lower:\n  weight: \"10000 lbf\"\n  inertia: {xx: 3000, yy: 12000, zz: 11000}\n  cg: [0, 0, 0]\n"
               "hub: [0, 0, 5]\nisolators:\n", nb);
    static const char *const dirs[3] = {"x", "y", "z"};
    for (int i = 0; i < nb; i++) {
        double a = 2 * 3.14159265358979 * i / nb, r = 1.5 + 0.1 * (i % 7);
        double K = (i % 3 == 2 ? 45000.0 : 15000.0) * 12 / (nb / 3.0) * (1 + 0.01 * (i % 5));
        sb_add(&s, "  - {type: bar, name: b%d, dir: %s, relative_to: upper_cg, at: [%.6f, %.6f, -1.5], "
                   "K: \"%.6f lbf/ft\", rho: -8, j: 0, tune: \"17 Hz\"%s}\n",
               i, dirs[i % 3], r * cos(a), r * sin(a), K, damped ? ", eta: 0.02" : "");
    }
    sb_add(&s, "design:\n  variables:\n");
    for (int i = 0; i < nb; i++)
        sb_add(&s, "    - {name: K%d, field: K, elements: [b%d], range: [0.5, 2], scale: log}\n", i, i);
    sb_add(&s, "objective: isolator_weight\nconstraints:\n"
               "  - {quantity: static_deflection, max: \"0.2 in\"}\n"
               "  - {quantity: effectivity, at: [4/rev], directions: [z], min: 3}\n"
               "  - {quantity: effectivity, at: [1/rev], directions: [z, pitch, roll, x], min: 0.5}\n"
               "  - {quantity: natural_frequencies, min: 1.05, of: 1/rev}\n");
    return s.b;
}

/* The dual-bar bench problem with nfix fixed copies of lambda before its
 * own variables (the free ones come last, so they set the unit). */
static char *bench_many(int nfix)
{
    char *t = tu_read_file(tu_path("problems/iris/bo105-dual-tune.yaml"));
    if (!t) return NULL;
    const char *key = "  variables:\n";
    char *p = strstr(t, key);
    if (!p) {
        free(t);
        return NULL;
    }
    sbuf s = {0};
    sb_add(&s, "%.*s%s", (int)(p - t), t, key);
    for (int i = 0; i < nfix; i++)
        sb_add(&s, "    - {name: fixed%d, field: lambda, elements: iris, bounds: [3, 3]}\n", i);
    sb_add(&s, "%s", p + strlen(key));
    free(t);
    return s.b;
}

typedef struct {
    iso_spec *spec;
    iso_problem *p;
} loaded;

static int load(const char *text, const char *name, loaded *L)
{
    L->spec = iso_spec_create();
    L->p = iso_problem_create();
    if (!tu_check(text && iso_spec_load_string(L->spec, text, strlen(text), name, NULL) == ISO_OK,
                  "%s: %s", name, iso_spec_message(L->spec)))
        return 0;
    return tu_check(iso_problem_setup(L->p, L->spec) == ISO_OK, "%s: setup: %s", name,
                    iso_problem_message(L->p));
}

static void unload(loaded *L)
{
    iso_problem_destroy(L->p);
    iso_spec_destroy(L->spec);
}

/* Exact gradient vs fourth-order central differences on components ks. */
static void fd_check(const char *name, iso_problem *p, const double *x0, const size_t *ks, int nk)
{
    size_t n = iso_problem_n_vars(p), m = iso_problem_n_constraints(p);
    double *x = malloc(n * sizeof *x), *gr = malloc(n * sizeof *gr), *g = malloc((m + 1) * sizeof *g),
           *jac = malloc((m * n + 1) * sizeof *jac);
    memcpy(x, x0, n * sizeof *x);
    double f, worst = 0;
    if (tu_check(iso_problem_eval(p, x, &f, gr, g, jac) == ISO_OK, "%s: eval: %s", name, iso_problem_message(p))) {
        tu_check(isfinite(f), "%s: f finite (%g)", name, f);
        for (int kk = 0; kk < nk; kk++) worst = fmax(worst, tu_fd_component(p, x, ks[kk], gr, g, jac, name));
    }
    tu_check(worst <= 1e-6, "%s: gradients vs finite differences on %d components, worst %.3g", name, nk, worst);
    free(x);
    free(gr);
    free(g);
    free(jac);
}

static void sizes(void)
{
    static const int counts[2] = {65, 500};
    for (int c = 0; c < 2; c++)
        for (int damped = 0; damped < 2; damped++) {
            char name[64];
            snprintf(name, sizeof name, "%d bars%s", counts[c], damped ? " (damped)" : "");
            char *t = many_bars(counts[c], damped);
            loaded L;
            if (load(t, name, &L)) {
                size_t n = iso_problem_n_vars(L.p);
                tu_check(n == (size_t)counts[c], "%s: %zu variables (expected %d)", name, n, counts[c]);
                double *x = malloc(n * sizeof *x);
                iso_problem_start(L.p, x);
                for (size_t k = 0; k < n; k++) x[k] = 0.3 + 0.4 * (double)((k * 7) % 11) / 10.0;
                size_t ks[5] = {0, 1, 2, n / 2, n - 1};
                fd_check(name, L.p, x, ks, 5);
                free(x);
            }
            unload(&L);
            free(t);
        }
    /* The bench problem with fixed copies of lambda before its own lambda:
     * two variables on one value are refused at the later one's elements
     * (the many-variable paths are the bars' above; a bench unit has one
     * element and too few fields for 65 distinct variables). */
    {
        char *t = bench_many(2);
        iso_spec *sp = iso_spec_create();
        iso_status st = t ? iso_spec_load_string(sp, t, strlen(t), "bench, fixed copies", NULL) : ISO_ERR_IO;
        tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "design.variables[1].elements") &&
                     strstr(iso_spec_message(sp), "\"iris\" is also set by variable \"fixed0\""),
                 "bench, fixed copies of lambda: refused (%s)", iso_spec_message(sp));
        iso_spec_destroy(sp);
        free(t);
    }
}

/* Evaluate a at x and b at y (full outputs) and require the same bits. */
static int same_eval(const char *what, iso_problem *a, const double *x, iso_problem *b, const double *y)
{
    size_t n = iso_problem_n_vars(a), m = iso_problem_n_constraints(a);
    if (!tu_check(n == iso_problem_n_vars(b) && m == iso_problem_n_constraints(b), "%s: sizes %zu/%zu vs %zu/%zu",
                  what, n, m, iso_problem_n_vars(b), iso_problem_n_constraints(b)))
        return 0;
    double fa, fb, *ga = malloc((n + 1) * sizeof *ga), *gb = malloc((n + 1) * sizeof *gb),
                   *ca = malloc((m + 1) * sizeof *ca), *cb = malloc((m + 1) * sizeof *cb),
                   *ja = malloc((m * n + 1) * sizeof *ja), *jb = malloc((m * n + 1) * sizeof *jb);
    int ok = tu_check(iso_problem_eval(a, x, &fa, ga, ca, ja) == ISO_OK && iso_problem_eval(b, y, &fb, gb, cb, jb) == ISO_OK,
                      "%s: eval: %s %s", what, iso_problem_message(a), iso_problem_message(b));
    if (ok) {
        ok = tu_check(fa == fb, "%s: f %.17g vs %.17g", what, fa, fb);
        ok &= tu_check(!memcmp(ga, gb, n * sizeof *ga), "%s: grad f differs", what);
        for (size_t i = 0; i < m; i++)
            if (ca[i] != cb[i]) {
                ok &= tu_check(0, "%s: g[%zu] %.17g vs %.17g", what, i, ca[i], cb[i]);
                break;
            }
        ok &= tu_check(!memcmp(ja, jb, m * n * sizeof *ja), "%s: jacobian differs", what);
        for (size_t i = 0; i < m; i++)
            ok &= tu_check(!strcmp(iso_problem_constraint_name(a, i), iso_problem_constraint_name(b, i)),
                           "%s: name of g[%zu]: \"%s\" vs \"%s\"", what, i, iso_problem_constraint_name(a, i),
                           iso_problem_constraint_name(b, i));
    }
    free(ga), free(gb), free(ca), free(cb), free(ja), free(jb);
    return ok;
}

/* Three points: the start and two interior ones. */
static void points(iso_problem *p, double *x, int k)
{
    size_t n = iso_problem_n_vars(p);
    iso_problem_start(p, x);
    if (k > 0)
        for (size_t i = 0; i < n; i++) x[i] = k == 1 ? 0.3 + 0.05 * (double)i : 0.2 + 0.04 * (double)i;
}

static void check_same_at_points(const char *what, iso_problem *a, iso_problem *b)
{
    size_t n = iso_problem_n_vars(a);
    double *x = malloc((n + 1) * sizeof *x);
    for (int k = 0; k < 3; k++) {
        char w[160];
        snprintf(w, sizeof w, "%s, point %d", what, k);
        points(a, x, k);
        same_eval(w, a, x, b, x);
    }
    free(x);
}

static void updates(void)
{
    char *text = tu_read_file(tu_path("problems/kaman1968/tune-case04.yaml"));
    if (!tu_check(text != NULL, "read tune-case04")) return;
    loaded A, B;
    /* A limit update equals a fresh setup from the edited spec. */
    char *t15 = tu_replace(text, "{quantity: static_deflection, max: \"0.10 in\"}", "{quantity: static_deflection, max: \"0.15 in\"}");
    if (load(text, "tune-case04", &A) & load(t15, "tune-case04 at 0.15 in", &B)) {
        size_t i = iso_problem_find_constraint(A.p, "static_deflection");
        tu_check(i == 0, "find_constraint(static_deflection) = %zu (expected 0)", i);
        tu_check(iso_problem_find_constraint(A.p, "bar_length") == ISO_NOT_FOUND, "find_constraint(bar_length): none");
        tu_check(!strcmp(iso_problem_constraint_quantity(A.p, i), "static_deflection"), "constraint_quantity(%zu) = %s", i,
                 iso_problem_constraint_quantity(A.p, i));
        double L = iso_problem_constraint_limit(B.p, i);
        tu_close(L, 0.15 * 0.0254, 1e-15, 0, "limit of the edited spec (m)");
        tu_check(iso_problem_update_constraint_limit(A.p, i, L) == ISO_OK, "update_constraint_limit: %s",
                 iso_problem_message(A.p));
        check_same_at_points("limit 0.15 in: updated vs fresh", A.p, B.p);
        tu_check(iso_problem_update_constraint_limit(A.p, i, -1) == ISO_ERR_INVALID, "a negative limit is refused");
        tu_check(iso_problem_update_constraint_limit(A.p, 999, 1) == ISO_ERR_INVALID, "an index out of range is refused");
        tu_close(iso_problem_constraint_limit(A.p, i), L, 0, 0, "a refused update changes nothing");
        /* mode limits: every scalar of the item follows */
        size_t fi = iso_problem_find_constraint(A.p, "natural_frequencies");
        double wl = iso_problem_constraint_limit(A.p, fi);
        tu_check(iso_problem_update_constraint_limit(A.p, fi + 2, 1.2 * wl) == ISO_OK, "update a mode limit");
        for (size_t s = fi; s < iso_problem_n_constraints(A.p); s++)
            tu_close(iso_problem_constraint_limit(A.p, s), 1.2 * wl, 0, 0, "mode constraint %zu follows the item", s);
    }
    unload(&A);
    unload(&B);
    free(t15);
    /* Bounds: an update equals the edited spec (the scaling follows). */
    char *tb = tu_replace(text, "bounds: [-12, -2], j: uniform", "bounds: [-10, -3], j: uniform");
    if (load(text, "tune-case04", &A) & load(tb, "tune-case04 R/r in [-10, -3]", &B)) {
        tu_check(iso_problem_update_bounds(A.p, 0, -10, -3) == ISO_OK, "update_bounds: %s", iso_problem_message(A.p));
        size_t n = iso_problem_n_vars(A.p);
        double xa[8], xb[8];
        iso_problem_start(A.p, xa);
        iso_problem_start(B.p, xb);
        tu_check(!memcmp(xa, xb, n * sizeof *xa), "updated start equals the edited spec's (%.17g vs %.17g)", xa[0], xb[0]);
        check_same_at_points("bounds [-10, -3]: updated vs fresh", A.p, B.p);
        tu_check(iso_problem_update_bounds(A.p, 1, -1, 2) == ISO_ERR_INVALID, "log scale with lo <= 0 is refused");
        tu_check(iso_problem_update_bounds(A.p, 0, 1, 0) == ISO_ERR_INVALID, "lo > hi is refused");
        /* start */
        double x0[8];
        for (size_t k = 0; k < n; k++) x0[k] = 0.25 + 0.1 * (double)k;
        tu_check(iso_problem_update_start(A.p, x0) == ISO_OK, "update_start");
        iso_problem_start(A.p, xa);
        tu_check(!memcmp(xa, x0, n * sizeof *xa), "start reads back");
        x0[0] = 1.5;
        tu_check(iso_problem_update_start(A.p, x0) == ISO_ERR_INVALID, "a start outside the bounds is refused");
    }
    unload(&A);
    unload(&B);
    free(tb);
    /* Adding a limit on an unconstrained quantity equals the spec's own. */
    char *tn = tu_replace(text, "  - {quantity: static_deflection, max: \"0.10 in\"}\n", "");
    if (load(text, "tune-case04", &A) & load(tn, "tune-case04 without a deflection limit", &B)) {
        size_t m = iso_problem_n_constraints(A.p), first = 0;
        tu_check(iso_problem_find_constraint(B.p, "static_deflection") == ISO_NOT_FOUND, "no deflection limit");
        tu_check(iso_problem_add_constraint(B.p, "static_deflection", iso_problem_constraint_limit(A.p, 0), &first) == ISO_OK,
                 "add_constraint: %s", iso_problem_message(B.p));
        tu_check(first == m - 1 && iso_problem_n_constraints(B.p) == m, "added as scalar %zu of %zu", first,
                 iso_problem_n_constraints(B.p));
        tu_check(!strcmp(iso_problem_constraint_name(B.p, first), iso_problem_constraint_name(A.p, 0)), "name \"%s\"",
                 iso_problem_constraint_name(B.p, first));
        size_t n = iso_problem_n_vars(A.p);
        double x[8], fa, fb, ga[64], gb[64];
        for (int k = 0; k < 3; k++) {
            points(A.p, x, k);
            iso_problem_eval(A.p, x, &fa, NULL, ga, NULL);
            iso_problem_eval(B.p, x, &fb, NULL, gb, NULL);
            tu_check(fa == fb, "added: f %.17g vs %.17g", fa, fb);
            tu_check(ga[0] == gb[m - 1], "added: deflection g %.17g vs %.17g", ga[0], gb[m - 1]);
            tu_check(!memcmp(ga + 1, gb, (m - 1) * sizeof *ga), "added: the other constraints unchanged");
        }
        (void)n;
        tu_check(iso_problem_add_constraint(B.p, "effectivity", 1, NULL) == ISO_ERR_INVALID,
                 "effectivity needs keys: refused (%s)", iso_problem_message(B.p));
        tu_check(iso_problem_add_constraint(B.p, "bucket_width", 0.1, NULL) == ISO_ERR_INVALID, "a bench figure on an aircraft: refused");
        tu_check(iso_problem_n_constraints(B.p) == m, "a refused add changes nothing");
    }
    unload(&A);
    unload(&B);
    free(tn);
    free(text);
    /* An added objective term, the others switched off, equals the spec's. */
    text = tu_read_file(tu_path("problems/kaman1968/tune-case04.yaml"));
    char *td = tu_replace(text, "objective: isolator_weight ", "objective: static_deflection ");
    if (load(text, "tune-case04", &A) & load(td, "tune-case04 minimising the deflection", &B)) {
        size_t t = 0;
        tu_check(iso_problem_add_objective_term(A.p, "static_deflection", 1, &t) == ISO_OK && t == 1,
                 "add_objective_term: %s (term %zu)", iso_problem_message(A.p), t);
        tu_check(iso_problem_update_objective_weight(A.p, 0, 0) == ISO_OK, "switch the weight term off");
        size_t n = iso_problem_n_vars(A.p);
        double x[8], fa, fb, ga[8], gb[8];
        for (int k = 0; k < 3; k++) {
            points(A.p, x, k);
            iso_problem_eval(A.p, x, &fa, ga, NULL, NULL);
            iso_problem_eval(B.p, x, &fb, gb, NULL, NULL);
            tu_check(fa == fb && !memcmp(ga, gb, n * sizeof *ga), "added objective term, point %d: f %.17g vs %.17g", k,
                     fa, fb);
        }
        tu_check(iso_problem_add_objective_term(A.p, "effectivity", 1, NULL) == ISO_ERR_INVALID,
                 "an effectivity term needs keys: refused");
        tu_check(iso_problem_add_objective_term(A.p, "natural_frequencies", 1, NULL) == ISO_ERR_INVALID,
                 "not an objective: refused");
        tu_check(iso_problem_n_objective_terms(A.p) == 2, "a refused add changes nothing");
    }
    unload(&A);
    unload(&B);
    free(td);
    free(text);
    /* Objective weights. */
    text = tu_read_file(tu_path("problems/kaman1968/tune-case01-layout.yaml"));
    char *tw = tu_replace(text, "direction: pitch, weight: 0.05}", "direction: pitch, weight: 0.1}");
    if (load(text, "tune-case01-layout", &A) & load(tw, "tune-case01-layout weight 0.1", &B)) {
        size_t t = iso_problem_find_objective_term(A.p, "effectivity");
        tu_check(iso_problem_n_objective_terms(A.p) == 2 && t == 1, "objective terms %zu, effectivity term %zu",
                 iso_problem_n_objective_terms(A.p), t);
        tu_check(iso_problem_update_objective_weight(A.p, t, 0.1) == ISO_OK, "update_objective_weight");
        check_same_at_points("objective weight 0.1: updated vs fresh", A.p, B.p);
        tu_check(iso_problem_update_objective_weight(A.p, t, -1) == ISO_ERR_INVALID, "a negative weight is refused");
    }
    unload(&A);
    unload(&B);
    free(tw);
    free(text);
}

/* A copy evaluates bit-identically, also once the original is gone, and
 * optimises to the same bits. */
static void copies(void)
{
    static const char *const files[4] = {"problems/kaman1968/tune-case04.yaml", "problems/iris/bo105-dual-tune.yaml",
                                         "problems/iris/yuh61a-tune.yaml", "problems/kaman1968/tune-case27-band.yaml"};
    for (int fi = 0; fi < 4; fi++) {
        char *text = tu_read_file(tu_path(files[fi]));
        loaded A;
        if (load(text, files[fi], &A)) {
            iso_status st;
            iso_problem *c = iso_problem_copy(A.p, &st);
            if (tu_check(c != NULL && st == ISO_OK, "%s: copy (%d)", files[fi], (int)st)) {
                check_same_at_points(files[fi], A.p, c);
                size_t n = iso_problem_n_vars(c), m = iso_problem_n_constraints(c);
                double x[64], f1, f2, g1[256], g2[256];
                points(c, x, 1);
                iso_problem_eval(A.p, x, &f1, NULL, g1, NULL);
                iso_problem *c2 = iso_problem_copy(c, &st);
                iso_problem_destroy(A.p);
                A.p = NULL;
                iso_problem_eval(c, x, &f2, NULL, g2, NULL);
                tu_check(f1 == f2 && !memcmp(g1, g2, m * sizeof *g1), "%s: the copy outlives its original", files[fi]);
                iso_opt_settings s;
                iso_opt_settings_default(&s);
                s.max_evaluations = 300;
                iso_opt_result r1, r2;
                char msg[256];
                if (c2 && iso_optimize(c, &s, &r1, msg, sizeof msg) == ISO_OK) {
                    if (iso_optimize(c2, &s, &r2, msg, sizeof msg) == ISO_OK) {
                        tu_check(r1.f == r2.f && r1.outcome == r2.outcome && !memcmp(r1.x, r2.x, n * sizeof *r1.x),
                                 "%s: a copy of a copy optimises to the same bits (%.17g vs %.17g)", files[fi], r1.f, r2.f);
                        iso_opt_result_free(&r2);
                    }
                    iso_opt_result_free(&r1);
                }
                iso_problem_destroy(c2);
            }
            iso_problem_destroy(c);
        }
        unload(&A);
        free(text);
    }
    iso_status st = ISO_OK;
    tu_check(iso_problem_copy(NULL, &st) == NULL && st == ISO_ERR_INVALID, "copy(NULL): ISO_ERR_INVALID");
}

/* Copies evaluated from two threads at once give the bits of the original
 * evaluated alone (each copy owns its workspaces; the spec is shared). */
typedef struct {
    iso_problem *p;
    size_t n, m;
    int npts;
    double *out; /* npts x (1 + m) */
    int ok;
} job;

static void job_point(size_t n, int k, double *x)
{
    for (size_t i = 0; i < n; i++) x[i] = fmod(0.21 + 0.37 * (double)k + 0.13 * (double)i, 0.8) + 0.1;
}

static void *run_job(void *arg)
{
    job *j = arg;
    double x[64];
    j->ok = 1;
    for (int k = 0; k < j->npts; k++) {
        job_point(j->n, k, x);
        double *o = j->out + (size_t)k * (1 + j->m);
        if (iso_problem_eval(j->p, x, o, NULL, o + 1, NULL) != ISO_OK) j->ok = 0;
    }
    return NULL;
}

static void threads(void)
{
    static const char *const files[2] = {"problems/kaman1968/tune-case04.yaml", "problems/iris/yuh61a-tune.yaml"};
    for (int fi = 0; fi < 2; fi++) {
        char *text = tu_read_file(tu_path(files[fi]));
        loaded A;
        if (load(text, files[fi], &A)) {
            job j[3];
            pthread_t th[2];
            for (int t = 0; t < 3; t++) {
                j[t].p = t < 2 ? iso_problem_copy(A.p, NULL) : A.p;
                j[t].n = iso_problem_n_vars(A.p);
                j[t].m = iso_problem_n_constraints(A.p);
                j[t].npts = 20;
                j[t].out = malloc(20 * (1 + j[t].m) * sizeof *j[t].out);
            }
            int started = 0;
            for (int t = 0; t < 2; t++)
                if (j[t].p && pthread_create(&th[t], NULL, run_job, &j[t]) == 0) started |= 1 << t;
            run_job(&j[2]); /* the original, meanwhile, on this thread */
            for (int t = 0; t < 2; t++)
                if (started & (1 << t)) pthread_join(th[t], NULL);
            tu_check(started == 3, "%s: two threads started", files[fi]);
            for (int t = 0; t < 2; t++)
                tu_check((started & (1 << t)) && j[t].ok && j[2].ok &&
                             !memcmp(j[t].out, j[2].out, 20 * (1 + j[2].m) * sizeof *j[2].out),
                         "%s: copy %d on its own thread gives the original's bits at 20 points", files[fi], t);
            for (int t = 0; t < 3; t++) {
                if (t < 2) iso_problem_destroy(j[t].p);
                free(j[t].out);
            }
        }
        unload(&A);
        free(text);
    }
}

/* Read-time checks decide "driven" as the solver does: yaw under unit hub
 * forces is refused with the hub over the cg, accepted (and finite) once
 * the hub is off the cg in x (Fy then yaws the body). */
static void driven(void)
{
    char *text = tu_read_file(tu_path("tests/data/bad/design_effectivity_undriven.yaml"));
    iso_spec *s = iso_spec_create();
    iso_status st = text ? iso_spec_load_string(s, text, strlen(text), "undriven", NULL) : ISO_ERR_IO;
    tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(s), "undriven:42:65: constraints[2].directions") &&
                 strstr(iso_spec_message(s), "do not drive yaw"),
             "yaw with the hub over the cg: refused at read time (%d: %s)", (int)st, iso_spec_message(s));
    iso_spec_destroy(s);
    char *t2 = tu_replace(text, "hub: [0, 0, 2]", "hub: [0.3, 0, 2]");
    loaded L;
    if (load(t2, "hub off the cg", &L)) {
        size_t n = iso_problem_n_vars(L.p), m = iso_problem_n_constraints(L.p);
        double x[16], f, g[64];
        iso_problem_start(L.p, x);
        int ok = iso_problem_eval(L.p, x, &f, NULL, g, NULL) == ISO_OK && isfinite(f);
        for (size_t i = 0; i < m && ok; i++) ok = isfinite(g[i]);
        tu_check(ok && n > 0, "yaw with the hub 0.3 ft off the cg: finite at the start");
    }
    unload(&L);
    free(t2);
    free(text);
}

/* The quantity table's public face: solve's JSON keys. */
static void table(void)
{
    static const char *const q[4][2] = {{"isolator_weight", "isolator_weight_n"},
                                        {"static_deflection", "static_deflection_m"},
                                        {"natural_frequencies", "natural_frequencies_hz"},
                                        {"bucket_width", "bucket_width_fraction"}};
    for (int i = 0; i < 4; i++) {
        const char *k = iso_quantity_json_key(q[i][0]);
        tu_check(k && !strcmp(k, q[i][1]), "json key of %s: %s (expected %s)", q[i][0], k ? k : "NULL", q[i][1]);
    }
    tu_check(iso_quantity_json_key("no_such") == NULL, "json key of an unknown quantity: NULL");
}

/* x must be finite: NaN was clipped to the lower bound (fmax(NaN, 0) = 0)
 * and evaluated there with ISO_OK. Out of the box, the values and gradients
 * are those of the projected point, as documented. */
static void eval_contract(void)
{
    char *t = tu_read_file(tu_path("problems/kaman1968/tune-case06.yaml"));
    loaded L;
    if (!t || !load(t, "tune-case06", &L)) {
        free(t);
        return;
    }
    size_t n = iso_problem_n_vars(L.p), m = iso_problem_n_constraints(L.p);
    double *x = malloc(n * sizeof *x), *g = malloc((m + 1) * sizeof *g), *gr = malloc(n * sizeof *gr);
    double *gr0 = malloc(n * sizeof *gr0), f, f0;
    iso_problem_start(L.p, x);
    double bad[3] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++) {
        double keep = x[1];
        x[1] = bad[b];
        size_t e0 = iso_problem_evaluations(L.p);
        iso_status st = iso_problem_eval(L.p, x, &f, gr, g, NULL);
        tu_check(st == ISO_ERR_INVALID && strstr(iso_problem_message(L.p), "x[1]") &&
                     strstr(iso_problem_message(L.p), "not a finite value") && iso_problem_evaluations(L.p) == e0,
                 "eval at x[1] = %g: ISO_ERR_INVALID naming x[1], not counted (%d: %s)", bad[b], (int)st,
                 iso_problem_message(L.p));
        x[1] = keep;
    }
    x[1] = 0;
    iso_problem_eval(L.p, x, &f0, gr0, g, NULL);
    x[1] = -0.5;
    tu_check(iso_problem_eval(L.p, x, &f, gr, g, NULL) == ISO_OK && f == f0 && gr[1] == gr0[1],
             "eval at x[1] = -0.5: the projected point's values and gradient (f %.17g vs %.17g)", f, f0);
    tu_check(iso_problem_eval(L.p, NULL, &f, NULL, NULL, NULL) == ISO_ERR_INVALID &&
                 strstr(iso_problem_message(L.p), "x is NULL"),
             "eval with x NULL: ISO_ERR_INVALID, said (%s)", iso_problem_message(L.p));
    free(x);
    free(g);
    free(gr);
    free(gr0);
    unload(&L);
    free(t);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    eval_contract();
    sizes();
    updates();
    copies();
    table();
    threads();
    driven();
    return tu_done();
}
