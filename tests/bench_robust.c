/* Benchmark: a robust tuning over 5 conditions against the same tuning over
 * one (issue 9 target: <= 5x). First the bundled robust problem,
 * tune-case01-robust.yaml, against the same problem at its nominal
 * condition alone and at each of the others (one_condition_text): the
 * target figure. Then tune-case01.yaml (SLSQP, the
 * 1968 criteria: 23 constraints over 5 harmonics and the modes); the robust
 * variant takes every constraint over five conditions, each its own model:
 * the nominal, 95 % rpm, the lower body 15 % lighter, its cg 0.3 ft aft, and
 * a payload (+3 slug, cg shifted). A second pair, the compound problem
 * (tune-case27-compound.yaml) over its rpm100 condition alone and over five
 * (85, 90, 95 % rpm with 10 % less lower mass, a cg shift, 100 %), shows
 * how much the optimizer's path, not the evaluation, sets the ratio.
 * Then tune-case01's constraints under each of the five conditions alone:
 * the cg-shifted ones take 21-22 evaluations alone as well (their optimum
 * walks a nearly flat Kx direction, docs/robust.md), so the robust tuning is
 * also compared with the costliest one-condition tuning and with the five
 * together.
 * Prints the least thread CPU time over the repetitions (the machine is
 * shared: CPU time and the minimum are the stable figures) of iso_optimize
 * and of one evaluation with gradients, the evaluation counts and the
 * ratios; asserts nothing about time (instruction counts: callgrind, see
 * docs/robust.md). */
#include "isotune.h"
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <glob.h>
#include <time.h>

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Constraint items ("  - {quantity: ...}") over the conditions `over`
 * ("all", or one condition's name in brackets). */
static char *robust_text_over(const char *s, const char *over)
{
    static const char *conds = "design:\n  conditions:\n    - {name: nominal}\n    - {name: rpm95, speed: 0.95}\n"
                               "    - {name: fuel, lower_mass_fraction: -0.15}\n"
                               "    - {name: aft_cg, cg_shift: [0.3, 0, 0]}\n"
                               "    - {name: payload, lower_mass: \"3 slug\", cg_shift: [-0.2, -0.1, 0]}\n";
    char *r = malloc(strlen(s) * 2 + strlen(conds) + 64 * strlen(over) + 1), *w = r;
    for (const char *p = s; *p;) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        if (!strncmp(p, "design:", 7)) {
            w += sprintf(w, "%s", conds);
        } else if (!strncmp(p, "  - {quantity:", 14) && p[n - 1] == '}') {
            memcpy(w, p, n - 1);
            w += n - 1;
            w += sprintf(w, ", over: %s}\n", over);
        } else {
            memcpy(w, p, n);
            w += n;
            *w++ = '\n';
        }
        p += n + (e != NULL);
    }
    *w = 0;
    return r;
}

static char *robust_text(const char *s) { return robust_text_over(s, "all"); }

typedef struct {
    double opt_ms, eval_ms;
    size_t evals, m;
    double f;
    int outcome;
} figures;

static int bench_reps(const char *text, const char *name, figures *out, int reps, int quiet);

static int bench(const char *text, const char *name, figures *out) { return bench_reps(text, name, out, 25, 0); }

static int bench_reps(const char *text, const char *name, figures *out, int reps, int quiet)
{
    iso_spec *sp = iso_spec_create();
    iso_problem *p = iso_problem_create();
    if (iso_spec_load_string(sp, text, strlen(text), name, NULL) != ISO_OK || iso_problem_setup(p, sp) != ISO_OK) {
        fprintf(stderr, "bench_robust: %s: %s%s\n", name, iso_spec_message(sp), iso_problem_message(p));
        return 1;
    }
    iso_opt_settings s;
    iso_spec_optimizer_settings(sp, &s);
    enum { REPS = 25 };
    double ms[REPS], ev[REPS];
    if (reps > REPS) reps = REPS;
    size_t n = iso_problem_n_vars(p), m = iso_problem_n_constraints(p);
    double *x = malloc(n * sizeof *x), *gr = malloc(n * sizeof *gr), *g = malloc((m + 1) * sizeof *g),
           *jac = malloc((m * n + 1) * sizeof *jac), f;
    int rc = 0;
    for (int k = 0; k < reps && !rc; k++) {
        iso_opt_result r;
        memset(&r, 0, sizeof r);
        char msg[256];
        size_t e0 = iso_problem_evaluations(p);
        double t0 = now_ms();
        iso_status st = iso_optimize(p, &s, &r, msg, sizeof msg);
        ms[k] = now_ms() - t0;
        if (st != ISO_OK) {
            fprintf(stderr, "bench_robust: %s: %s\n", name, msg);
            rc = 1;
        }
        out->evals = iso_problem_evaluations(p) - e0;
        out->f = r.f;
        out->outcome = (int)r.outcome;
        iso_opt_result_free(&r);
        iso_problem_start(p, x);
        t0 = now_ms();
        for (int q = 0; q < 20; q++) iso_problem_eval(p, x, &f, gr, g, jac);
        ev[k] = (now_ms() - t0) / 20;
    }
    qsort(ms, (size_t)reps, sizeof *ms, cmp);
    qsort(ev, (size_t)reps, sizeof *ev, cmp);
    out->opt_ms = ms[0];
    out->eval_ms = ev[0];
    out->m = m;
    if (!quiet)
        printf("  %-28s %3zu constraints: iso_optimize %8.3f ms (%zu evaluations), one evaluation with gradients "
           "%.4f ms\n", name, m, out->opt_ms, out->evals, out->eval_ms);
    free(x);
    free(gr);
    free(g);
    free(jac);
    iso_problem_destroy(p);
    iso_spec_destroy(sp);
    return rc;
}

/* The compound problem with its two conditions replaced by one or five. */
static char *compound_text(const char *s, int five)
{
    const char *two = "    - {name: rpm85, speed: 0.85}\n    - {name: rpm100, speed: 1.0}\n";
    const char *rep = five ? "    - {name: rpm85, speed: 0.85}\n    - {name: rpm90, speed: 0.90}\n"
                             "    - {name: fuel, speed: 0.95, lower_mass_fraction: -0.1}\n"
                             "    - {name: cg, cg_shift: [0.3, 0, 0]}\n    - {name: rpm100, speed: 1.0}\n"
                           : "    - {name: rpm100, speed: 1.0}\n";
    const char *p = strstr(s, two);
    if (!p) return NULL;
    char *r = malloc(strlen(s) + strlen(rep) + 1);
    memcpy(r, s, (size_t)(p - s));
    strcpy(r + (p - s), rep);
    strcat(r, p + strlen(two));
    return r;
}

/* The same measure over every bundled tuning problem that uses the default
 * local method and declares no conditions of its own: each problem's
 * constraints over the five conditions above, against the problem as it is
 * (its nominal condition) and against its costliest one-condition tuning.
 * The ratio per evaluation is the evaluation's; the tuning ratio is that
 * times the ratio of the evaluation counts, which the conditions' own optima
 * set (docs/robust.md). Fewer repetitions than above: the counts are exact,
 * the times scatter by +-30 %. */
static int survey(const char *root)
{
    static const char *pats[] = {"problems/kaman1968/tune-*.yaml", "problems/uh60class/tune-*.yaml",
                                 "problems/iris/*-tune.yaml"};
    static const char *names[5] = {"nominal", "rpm95", "fuel", "aft_cg", "payload"};
    printf("survey: each bundled SLSQP tuning problem's constraints over the five conditions\n"
           "  %-34s %5s %9s %11s %9s %8s %10s\n", "problem", "evals", "5 cond.", "each alone", "per eval",
           "tuning", "/costliest");
    double r_sorted[64];
    size_t nr = 0, n_met = 0;
    for (size_t q = 0; q < sizeof pats / sizeof *pats; q++) {
        char pat[4096];
        snprintf(pat, sizeof pat, "%s/%s", root, pats[q]);
        glob_t gl;
        if (glob(pat, 0, NULL, &gl) != 0) continue;
        for (size_t i = 0; i < gl.gl_pathc; i++) {
            char *t = tu_read_file(gl.gl_pathv[i]);
            const char *base = strrchr(gl.gl_pathv[i], '/') + 1;
            /* Problems with conditions of their own, bench rigs (no lower
             * body to load), multistart and global methods are left out. */
            int skip = !t || strstr(t, "conditions:") || strstr(t, "\nbench:") || strstr(t, "study:") ||
                       (strstr(t, "algorithm:") && !strstr(t, "\"nlopt:LD_SLSQP\""));
            if (skip) {
                free(t);
                continue;
            }
            char *rt = robust_text(t);
            figures one, five, alone[5];
            int bad = bench_reps(t, base, &one, 5, 1) || bench_reps(rt, base, &five, 5, 1);
            double max_ms = 0;
            for (int k = 0; k < 5 && !bad; k++) {
                char over[32];
                snprintf(over, sizeof over, "[%s]", names[k]);
                char *sk = robust_text_over(t, over);
                bad |= bench_reps(sk, base, &alone[k], 5, 1);
                free(sk);
                if (alone[k].opt_ms > max_ms) max_ms = alone[k].opt_ms;
            }
            if (bad) {
                free(t);
                free(rt);
                globfree(&gl);
                return 1;
            }
            char each[32];
            snprintf(each, sizeof each, "%zu %zu %zu %zu %zu", alone[0].evals, alone[1].evals, alone[2].evals,
                     alone[3].evals, alone[4].evals);
            if (five.outcome != ISO_OPT_OPTIMAL) {
                printf("  %-34s %5zu %9zu %11s   (over five: %s, not counted)\n", base, one.evals, five.evals, each,
                       iso_opt_outcome_name((iso_opt_outcome)five.outcome));
            } else {
                double ratio = five.opt_ms / one.opt_ms;
                printf("  %-34s %5zu %9zu %11s %8.2fx %7.2fx %9.2fx\n", base, one.evals, five.evals, each,
                       five.eval_ms / one.eval_ms, ratio, five.opt_ms / max_ms);
                if (nr < sizeof r_sorted / sizeof *r_sorted) r_sorted[nr++] = ratio;
                n_met += ratio <= 5.0;
            }
            free(t);
            free(rt);
        }
        globfree(&gl);
    }
    if (nr) {
        qsort(r_sorted, nr, sizeof *r_sorted, cmp);
        printf("survey: tuning over five / nominal tuning <= 5x on %zu of %zu problems; median %.2fx, range "
               "%.2f-%.2fx\n", n_met, nr, nr % 2 ? r_sorted[nr / 2] : 0.5 * (r_sorted[nr / 2 - 1] + r_sorted[nr / 2]),
               r_sorted[0], r_sorted[nr - 1]);
    }
    return 0;
}

/* The bundled robust problem (tune-case01-robust.yaml: the bar weight and a
 * worst-case static deflection term; static deflection, E(1/rev), E(N/rev),
 * a weighted E(2N/rev), the modes, travel and the instability margin over
 * five conditions) as written, and the same problem at one condition:
 * every item's `over:` (and `aggregate:`) set to that condition alone
 * (`over: [name]`), or, for the nominal, removed with the conditions
 * themselves. NULL if the text is not the expected one. */
static char *one_condition_text(const char *s, const char *name)
{
    char *r = malloc(strlen(s) + 64 * 16 + 1), *w = r;
    int in_conds = 0;
    for (const char *p = s; *p;) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        if (!strncmp(p, "  conditions:", 13)) {
            in_conds = 1;
        } else if (in_conds && !strncmp(p, "    - {name:", 12)) {
            /* the conditions' list: kept unless the nominal alone */
        } else {
            in_conds = 0;
        }
        const char *ov = NULL;
        for (const char *q = p; q + 7 <= p + n && !ov; q++)
            if (!strncmp(q, ", over:", 7)) ov = q;
        if (in_conds && !name) {
            /* dropped */
        } else if (ov) {
            memcpy(w, p, (size_t)(ov - p));
            w += ov - p;
            if (name) w += sprintf(w, ", over: [%s]", name);
            *w++ = '}';
            *w++ = '\n';
        } else {
            memcpy(w, p, n);
            w += n;
            *w++ = '\n';
        }
        p += n + (e != NULL);
    }
    *w = 0;
    return r;
}

static int robust_example(const char *root)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/problems/kaman1968/tune-case01-robust.yaml", root);
    char *t = tu_read_file(path);
    if (!t) {
        fprintf(stderr, "bench_robust: cannot read %s\n", path);
        return 1;
    }
    static const char *names[5] = {"nominal", "rpm95", "fuel", "aft_cg", "payload"};
    figures five, alone[5];
    int rc = bench(t, "case01-robust (5 conditions)", &five);
    double max_ms = 0;
    size_t imax = 0;
    for (int k = 0; k < 5 && !rc; k++) {
        char *tk = one_condition_text(t, k ? names[k] : NULL), label[64];
        snprintf(label, sizeof label, "case01-robust (%s alone)", names[k]);
        rc |= bench(tk, label, &alone[k]);
        free(tk);
        if (alone[k].opt_ms > max_ms) {
            max_ms = alone[k].opt_ms;
            imax = (size_t)k;
        }
    }
    if (!rc) {
        printf("bundled robust problem, 5 conditions / the same problem at its nominal condition: iso_optimize %.2fx "
               "(target <= 5x), per evaluation %.2fx, evaluations %zu / %zu; / the costliest one-condition "
               "tuning (%s alone): %.2fx\n",
               five.opt_ms / alone[0].opt_ms, five.eval_ms / alone[0].eval_ms, five.evals, alone[0].evals,
               names[imax], five.opt_ms / max_ms);
    }
    free(t);
    return rc;
}

int main(int argc, char **argv)
{
    char path[4096];
    const char *root = argc > 1 ? argv[1] : ".";
    snprintf(path, sizeof path, "%s/problems/kaman1968/tune-case01.yaml", root);
    char *t = tu_read_file(path);
    snprintf(path, sizeof path, "%s/problems/kaman1968/tune-case27-compound.yaml", root);
    char *c = tu_read_file(path);
    if (!t || !c) {
        fprintf(stderr, "bench_robust: cannot read the problems under %s\n", root);
        return 1;
    }
    char *rt = robust_text(t), *c1 = compound_text(c, 0), *c5 = compound_text(c, 1);
    if (!c1 || !c5) {
        fprintf(stderr, "bench_robust: the compound problem's conditions changed\n");
        return 1;
    }
    figures one, five, k1, k5, single[5];
    int rc = robust_example(root);
    rc |= bench(t, "tune-case01 (1 condition)", &one) | bench(rt, "tune-case01 (5 conditions)", &five);
    if (!rc)
        printf("tune-case01's constraints alone, 5 conditions / its nominal (symmetric: SLSQP leaves Kx at its "
               "start): iso_optimize %.2fx, per evaluation %.2fx\n", five.opt_ms / one.opt_ms, five.eval_ms / one.eval_ms);
    /* The same constraints under each condition alone: how much of the ratio
     * is the path (evaluations) that the conditions' own optima take, and how
     * much the evaluation (docs/robust.md). The cg-shifted conditions couple
     * Kx into the active 1/rev constraints and make SLSQP walk a nearly flat
     * direction, alone as much as together. */
    static const char *names[5] = {"nominal", "rpm95", "fuel", "aft_cg", "payload"};
    double sum_ms = 0, max_ms = 0;
    size_t sum_ev = 0, imax = 0;
    for (int k = 0; k < 5 && !rc; k++) {
        char over[32], label[64];
        snprintf(over, sizeof over, "[%s]", names[k]);
        snprintf(label, sizeof label, "tune-case01 (%s alone)", names[k]);
        char *sk = robust_text_over(t, over);
        rc |= bench(sk, label, &single[k]);
        free(sk);
        sum_ms += single[k].opt_ms;
        sum_ev += single[k].evals;
        if (single[k].opt_ms > max_ms) {
            max_ms = single[k].opt_ms;
            imax = (size_t)k;
        }
    }
    if (!rc) {
        printf("evaluations: 5 conditions %zu, 1 condition %zu (%.2fx); each condition alone:", five.evals, one.evals,
               (double)five.evals / (double)one.evals);
        for (int k = 0; k < 5; k++) printf(" %s %zu", names[k], single[k].evals);
        printf(" (sum %zu)\n", sum_ev);
        printf("robust tuning / the costliest one-condition tuning (%s alone): iso_optimize %.2fx, per evaluation "
               "%.2fx; / the five one-condition tunings together: %.2fx\n",
               names[imax], five.opt_ms / max_ms, five.eval_ms / single[imax].eval_ms, five.opt_ms / sum_ms);
    }
    rc |= bench(c1, "case27-compound (1 condition)", &k1) | bench(c5, "case27-compound (5 conditions)", &k5);
    if (!rc)
        printf("compound problem, 5 conditions / 1 condition: iso_optimize %.2fx, per evaluation %.2fx\n",
               k5.opt_ms / k1.opt_ms, k5.eval_ms / k1.eval_ms);
    if (!rc) rc = survey(root);
    free(t);
    free(rt);
    free(c);
    free(c1);
    free(c5);
    return rc;
}
