/* iso_model: assembly identities. M and K symmetric, M positive definite,
 * K annihilates rigid motions of the whole system, the bar masses add to the
 * system's translational mass, and the tuning rule's closed form. Dual-bar
 * tuning: the "below" branch exists only under its own bound (K3 given) and,
 * when accepted, really is below (seeded random rigs); out of memory at every
 * allocation of a build is ISO_ERR_NOMEM "out of memory". */
#include "internal.h" /* iso_alloc_fail_after, iso_element_rows */
#include "isotune.h"
#include "testutil.h"

#include <stdint.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SLUG 14.593902937206364
#define LBF 4.4482216152605
#define FT 0.3048
#define PI 3.14159265358979323846

static double maxabs(const double *a, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        if (fabs(a[i]) > m) m = fabs(a[i]);
    return m;
}

/* Cholesky of a copy: 1 if positive definite. */
static int chol_pd(const double *A, size_t n)
{
    double *L = malloc(n * n * sizeof *L);
    memcpy(L, A, n * n * sizeof *L);
    int ok = 1;
    for (size_t j = 0; j < n && ok; j++) {
        double d = L[j + n * j];
        for (size_t k = 0; k < j; k++) d -= L[j + n * k] * L[j + n * k];
        if (!(d > 0)) {
            ok = 0;
            break;
        }
        d = sqrt(d);
        L[j + n * j] = d;
        for (size_t i = j + 1; i < n; i++) {
            double s = L[i + n * j];
            for (size_t k = 0; k < j; k++) s -= L[i + n * k] * L[j + n * k];
            L[i + n * j] = s / d;
        }
    }
    free(L);
    return ok;
}

/* Rigid motion of the whole system: translation u and small rotation w about
 * the datum origin: each body at its cg moves [u + w x c; w]. */
static void rigid_motion(const iso_model_def *d, size_t n, const double u[3], const double w[3],
                         double *q)
{
    memset(q, 0, n * sizeof *q);
    const double *cg[2] = {d->upper.cg, d->lower.cg};
    for (int b = 0; b < 2; b++) {
        const double *c = cg[b];
        double wxc[3] = {w[1] * c[2] - w[2] * c[1], w[2] * c[0] - w[0] * c[2],
                         w[0] * c[1] - w[1] * c[0]};
        for (int i = 0; i < 3; i++) {
            q[6 * b + i] = u[i] + wxc[i];
            q[6 * b + 3 + i] = w[i];
        }
    }
}

static void check_problem(const char *rel)
{
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    if (!tu_check(iso_spec_load_file(sp, tu_path(rel), NULL) == ISO_OK, "%s loads: %s", rel,
                  iso_spec_message(sp)) ||
        !tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "%s builds: %s", rel,
                  iso_model_message(m))) {
        iso_model_destroy(m);
        iso_spec_destroy(sp);
        return;
    }
    const iso_model_def *d = iso_spec_model_def(sp);
    size_t n = iso_model_ndof(m);
    const double *M = iso_model_mass_matrix(m), *K = iso_model_stiffness_matrix(m);
    double sM = maxabs(M, n * n), sK = maxabs(K, n * n);
    double asymM = 0, asymK = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            asymM = fmax(asymM, fabs(M[i + n * j] - M[j + n * i]));
            asymK = fmax(asymK, fabs(K[i + n * j] - K[j + n * i]));
        }
    tu_check(asymM <= 1e-14 * sM, "%s: M symmetric (%.3g)", rel, asymM / sM);
    tu_check(asymK <= 1e-14 * sK, "%s: K symmetric (%.3g)", rel, asymK / sK);
    tu_check(chol_pd(M, n), "%s: M positive definite", rel);

    /* K q_rigid = 0 for the six rigid motions (to roundoff of K's entries). */
    double *q = malloc(n * sizeof *q), *Kq = malloc(n * sizeof *Kq);
    for (int k = 0; k < 6; k++) {
        double u[3] = {0, 0, 0}, w[3] = {0, 0, 0};
        if (k < 3) u[k] = 1;
        else w[k - 3] = 1;
        rigid_motion(d, n, u, w, q);
        double qn = maxabs(q, n);
        for (size_t i = 0; i < n; i++) {
            Kq[i] = 0;
            for (size_t j = 0; j < n; j++) Kq[i] += K[i + n * j] * q[j];
        }
        tu_check(maxabs(Kq, n) <= 1e-12 * sK * qn, "%s: K annihilates rigid motion %d (%.3g)", rel,
                 k, maxabs(Kq, n) / (sK * qn));
        /* Translational mass: q^T M q = m_R + m_F + the bars moving along u. */
        if (k < 3) {
            double qMq = 0;
            for (size_t i = 0; i < n; i++)
                for (size_t j = 0; j < n; j++) qMq += q[i] * M[i + n * j] * q[j];
            double expect = d->upper.mass + d->lower.mass;
            for (size_t e = 0; e < iso_model_n_elements(m); e++) {
                const iso_element *el = iso_model_element(m, e);
                /* A bar's mass moves (1 - rho) a + rho b = a along its direction. */
                if (el->kind != ISO_ELEMENT_SPRING)
                    expect += el->mass * el->dir[k] * el->dir[k] +
                              (el->kind == ISO_ELEMENT_DUAL_BAR ? el->m3 * el->dir[k] * el->dir[k] : 0);
            }
            tu_close(qMq, expect, 1e-12, 0, "%s: translational mass along %s", rel,
                     iso_direction_name(k));
        }
    }
    free(q);
    free(Kq);

    /* Notch closed form: omega_A^2 = K / (M [rho(rho - 1) + j]). */
    for (size_t e = 0; e < iso_model_n_elements(m); e++) {
        const iso_element *el = iso_model_element(m, e);
        if (el->kind != ISO_ELEMENT_BAR) continue;
        double w[2];
        int nn = iso_model_notches(m, e, w);
        double expect = sqrt(el->k / (el->mass * (el->rho * (el->rho - 1) + el->j)));
        tu_check(nn == 1, "%s: a bar has one notch", rel);
        tu_close(w[0], expect, 1e-14, 0, "%s: notch of %s", rel, el->name);
        if (el->tune_omega > 0) tu_close(w[0], el->tune_omega, 1e-14, 0, "%s: tuned notch", rel);
    }
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}


/* ------------------------------------------------------------------------ */
/* Dual-bar tuning by two notches                                            */

/* A dual bar of stiffness K, rho, j, lambda with the tuned M, M3, K3: the
 * bar's own notch^2 a = K/mu and the absorber's p = K3/M3. */
static void dual_freqs(const iso_element *e, double M, double m3, double k3, double *a, double *p)
{
    *a = e->k / (M * (e->rho * (e->rho - 1) + e->j));
    *p = k3 / m3;
}

/* Tune e to (w1, w2), then check its notches land on the targets. */
static int dual_check_notches(iso_element *e, double w1, double w2, double M, double m3, double k3,
                              const char *what)
{
    iso_element t = *e;
    t.mass = M;
    t.m3 = m3;
    t.k3 = k3;
    t.tune_omega = t.tune_omega2 = 0;
    double w[2] = {0, 0};
    int nn = iso_element_notches(&t, w);
    int ok = tu_check(nn == 2, "%s: notches observed %d, expected 2", what, nn);
    ok &= tu_close(w[0], w1, 1e-8, 0, "%s: first notch (rad/s)", what);
    ok &= tu_close(w[1], w2, 1e-8, 0, "%s: second notch (rad/s)", what);
    return ok;
}

/* Issue 7's rig: notches 10 and 20 Hz, K = 1e5 N/m, K3 = 27,000 N/m,
 * lambda = 2: c K3/K = 0.54 lies between (sqrt s2 - sqrt s1)^2/sqrt(s1 s2)
 * = 0.5 and the reachability bound (s2 - s1)^2/(4 s1 s2) = 0.5625. */
static void test_dual_below_issue_rig(void)
{
    iso_element e;
    iso_element_default(&e, ISO_ELEMENT_DUAL_BAR);
    e.k = 1e5;
    e.rho = -4;
    e.j = 0;
    e.lambda = 2;
    e.k3 = 27000;
    double w1 = 2 * PI * 10, w2 = 2 * PI * 20, M, m3, k3, a, p;
    char msg[1024] = "";
    e.absorber_below = 1;
    iso_status st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
    tu_check(st == ISO_ERR_INVALID, "issue rig, below: status observed %d, expected ISO_ERR_INVALID "
             "(%s)", (int)st, msg);
    tu_check(strstr(msg, "(sqrt(s2) - sqrt(s1))^2 / sqrt(s1 s2) = 0.5,") &&
                 strstr(msg, "c K3 / K = 0.54 ") && strstr(msg, "below"),
             "issue rig, below: message names the bound 0.5 and c K3/K = 0.54: observed \"%s\"",
             msg);
    e.absorber_below = 0;
    msg[0] = 0;
    st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
    if (tu_check(st == ISO_OK, "issue rig, above: status observed %d (%s), expected ISO_OK", (int)st,
                 msg)) {
        dual_freqs(&e, M, m3, k3, &a, &p);
        tu_check(p > a, "issue rig, above: absorber K3/M3 = %.9g above the bar's K/mu = %.9g", p, a);
        tu_close(k3, 27000, 0, 0, "issue rig, above: K3 kept (N/m)");
        dual_check_notches(&e, w1, w2, M, m3, k3, "issue rig, above");
    }
    /* Just under the below bound (c K3/K = 0.499) below exists again. */
    e.absorber_below = 1;
    e.k3 = 0.499 * e.k / 2;
    st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
    if (tu_check(st == ISO_OK, "c K3/K = 0.499, below: status observed %d (%s), expected ISO_OK",
                 (int)st, msg)) {
        dual_freqs(&e, M, m3, k3, &a, &p);
        tu_check(p < a, "c K3/K = 0.499, below: absorber K3/M3 = %.9g below K/mu = %.9g", p, a);
        dual_check_notches(&e, w1, w2, M, m3, k3, "c K3/K = 0.499, below");
    }
    /* The model build refuses the same element (prepare calls the tuning). */
    e.k3 = 27000;
    e.m3 = 0;
    e.tune_omega = w1;
    e.tune_omega2 = w2;
    st = iso_element_prepare(&e, 0, msg, sizeof msg);
    tu_check(st == ISO_ERR_INVALID && strstr(msg, "below is impossible"),
             "issue rig through iso_element_prepare: observed %d \"%s\", expected ISO_ERR_INVALID "
             "\"below is impossible\"", (int)st, msg);
}

static uint64_t rng_state = 0x20261215u;
static double urand(void)
{
    /* xorshift64*: deterministic across platforms */
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ull) >> 11) / 9007199254740992.0;
}

/* Random rigs: whenever `below` is accepted the absorber's K3/M3 is the lower
 * of the pair (p <= a) and the notches are the targets; whenever it is
 * refused with K3 given, c K3/K is past (sqrt s2 - sqrt s1)^2/sqrt(s1 s2).
 * With M3 given, `below` exists whenever `above` does. */
static void test_dual_random_rigs(void)
{
    int n_rigs = 400, accepted = 0, refused_between = 0, unreachable = 0, m3_pairs = 0;
    for (int r = 0; r < n_rigs; r++) {
        iso_element e;
        iso_element_default(&e, ISO_ELEMENT_DUAL_BAR);
        double f1 = 5 + 45 * urand(), f2 = f1 * (1.05 + 3 * urand());
        double w1 = 2 * PI * f1, w2 = 2 * PI * f2, s1 = w1 * w1, s2 = w2 * w2;
        e.k = pow(10, 4 + 3 * urand());
        e.rho = -1 - 8 * urand();
        e.j = 10 * urand();
        e.lambda = -1 + 5 * urand();
        double c = e.lambda * (e.lambda - 1);
        double reach = (s2 - s1) * (s2 - s1) / (4 * s1 * s2);
        double bound = (w2 - w1) * (w2 - w1) / (w1 * w2);
        char what[128], msg[1024];
        double M, m3, k3, a, p;
        /* K3 given: spread c K3/K over [0, 1.2 reach] when c > 0. */
        double x = (c > 0 ? 1.2 * reach * urand() : -0.9 * urand());
        if (fabs(c) < 1e-3) continue;
        e.k3 = x * e.k / c;
        if (!(e.k3 > 0)) e.k3 = e.k * urand();
        x = c * e.k3 / e.k;
        if (fabs(x - bound) < 1e-6 * bound || fabs(x - reach) < 1e-6 * reach) continue;
        e.m3 = 0;
        e.absorber_below = 1;
        snprintf(what, sizeof what, "rig %d (%.4g, %.4g Hz, c K3/K %.4g, below bound %.4g, reach %.4g)",
                 r, f1, f2, x, bound, reach);
        msg[0] = 0;
        iso_status st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
        if (x > reach) {
            unreachable++;
            tu_check(st == ISO_ERR_INVALID && strstr(msg, "unreachable"),
                     "%s, below: observed %d \"%s\", expected ISO_ERR_INVALID unreachable", what,
                     (int)st, msg);
        } else if (x > bound) {
            refused_between++;
            tu_check(st == ISO_ERR_INVALID && strstr(msg, "below is impossible") &&
                         strstr(msg, "(sqrt(s2) - sqrt(s1))^2 / sqrt(s1 s2)"),
                     "%s, below: observed %d \"%s\", expected ISO_ERR_INVALID naming the bound",
                     what, (int)st, msg);
        } else if (tu_check(st == ISO_OK, "%s, below: observed %d \"%s\", expected ISO_OK", what,
                            (int)st, msg)) {
            accepted++;
            dual_freqs(&e, M, m3, k3, &a, &p);
            tu_check(p <= a * (1 + 1e-12), "%s, below: K3/M3 = %.12g is the lower of (K/mu = %.12g)",
                     what, p, a);
            dual_check_notches(&e, w1, w2, M, m3, k3, what);
        }
        if (x <= reach) {
            e.absorber_below = 0;
            st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
            if (tu_check(st == ISO_OK, "%s, above: observed %d \"%s\", expected ISO_OK", what,
                         (int)st, msg)) {
                dual_freqs(&e, M, m3, k3, &a, &p);
                tu_check(p >= a * (1 - 1e-12), "%s, above: K3/M3 = %.12g above K/mu = %.12g", what,
                         p, a);
            }
        }
        /* M3 given, reachable: B = S - c M3 P/K >= 2 sqrt(P). */
        double S = s1 + s2, P = s1 * s2;
        double m3max = c > 0 ? (S - 2 * sqrt(P)) * e.k / (c * P) : 10 * e.k / s1;
        e.k3 = 0;
        e.m3 = m3max * (0.02 + 0.95 * urand());
        double pa[2] = {0, 0}, aa[2] = {0, 0};
        int ok2 = 1;
        for (int below = 0; below < 2; below++) {
            e.absorber_below = below;
            st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
            ok2 &= tu_check(st == ISO_OK, "%s, M3 = %.6g given, %s: observed %d \"%s\", expected "
                            "ISO_OK", what, e.m3, below ? "below" : "above", (int)st, msg);
            if (st != ISO_OK) continue;
            dual_freqs(&e, M, m3, k3, &aa[below], &pa[below]);
            ok2 &= dual_check_notches(&e, w1, w2, M, m3, k3, what);
        }
        if (ok2) {
            m3_pairs++;
            tu_check(pa[1] <= aa[1] * (1 + 1e-12) && pa[0] >= aa[0] * (1 - 1e-12),
                     "%s, M3 given: below has K3/M3 %.9g <= K/mu %.9g, above %.9g >= %.9g", what,
                     pa[1], aa[1], pa[0], aa[0]);
            /* The two branches exchange a and p. */
            tu_close(aa[1], pa[0], 1e-9, 0, "%s, M3 given: below's a = above's p", what);
            tu_close(pa[1], aa[0], 1e-9, 0, "%s, M3 given: below's p = above's a", what);
        }
    }
    printf("INFO: dual-bar random rigs (K3 given): %d below accepted, %d refused between the "
           "bounds, %d unreachable; %d M3-given rigs with both branches\n",
           accepted, refused_between, unreachable, m3_pairs);
    tu_check(accepted > 50 && refused_between > 5 && unreachable > 5 && m3_pairs > 100,
             "random rigs cover every case: %d accepted, %d between, %d unreachable, %d M3 pairs",
             accepted, refused_between, unreachable, m3_pairs);
}

/* ------------------------------------------------------------------------ */
/* Element rows and lookup                                                   */

static void test_element_rows_and_find(void)
{
    iso_element el[4];
    iso_element_default(&el[0], ISO_ELEMENT_SPRING);
    iso_element_default(&el[1], ISO_ELEMENT_BAR);
    iso_element_default(&el[2], ISO_ELEMENT_BAR);
    iso_element_default(&el[3], ISO_ELEMENT_BAR);
    snprintf(el[0].name, sizeof el[0].name, "S");
    snprintf(el[1].name, sizeof el[1].name, "DAVI-1 vert");
    snprintf(el[2].name, sizeof el[2].name, "DAVI-1");
    snprintf(el[3].name, sizeof el[3].name, "DAVI-2 vert");
    tu_check(iso_element_find(el, 4, "DAVI-1") == 2, "find: exact match wins over a prefix: %ld",
             iso_element_find(el, 4, "DAVI-1"));
    tu_check(iso_element_find(el, 4, "DAVI-2") == 3, "find: prefix: %ld",
             iso_element_find(el, 4, "DAVI-2"));
    tu_check(iso_element_find(el, 4, "DAVI") == 1, "find: first prefix match: %ld",
             iso_element_find(el, 4, "DAVI"));
    tu_check(iso_element_find(el, 4, "") == 1 && iso_element_find(el, 4, NULL) == 1,
             "find: \"\" and NULL are the first bar");
    tu_check(iso_element_find(el, 4, "X") == -1 && iso_element_find(el, 1, "") == -1,
             "find: no match is -1");

    /* Rows: e . (u + w x p) at p = P - c. */
    iso_element *e = &el[1];
    e->point[0] = 1;
    e->point[1] = 2;
    e->point[2] = 3;
    e->dir[0] = 0;
    e->dir[1] = 0.6;
    e->dir[2] = 0.8;
    double cR[3] = {0.5, 0, 1}, cF[3] = {0, -1, 0}, ga[6], gb[6];
    iso_element_rows(e, cR, cF, ga, gb);
    double pR[3] = {0.5, 2, 2}, pF[3] = {1, 3, 3};
    double want_a[6] = {0, 0.6, 0.8, pR[1] * 0.8 - pR[2] * 0.6, pR[2] * 0 - pR[0] * 0.8,
                        pR[0] * 0.6 - pR[1] * 0};
    double want_b[6] = {0, 0.6, 0.8, pF[1] * 0.8 - pF[2] * 0.6, pF[2] * 0 - pF[0] * 0.8,
                        pF[0] * 0.6 - pF[1] * 0};
    for (int k = 0; k < 6; k++) {
        tu_close(ga[k], want_a[k], 1e-15, 1e-15, "rows: ga[%d] = G(P - c_R, e)", k);
        tu_close(gb[k], want_b[k], 1e-15, 1e-15, "rows: gb[%d] = G(P - c_F, e)", k);
    }
}

/* ------------------------------------------------------------------------ */
/* Out of memory                                                             */

static void test_build_nomem(void)
{
    iso_spec *sp = iso_spec_create();
    if (!tu_check(iso_spec_load_file(sp, tu_path("problems/kaman1968/case01.yaml"), NULL) == ISO_OK,
                  "case01 loads: %s", iso_spec_message(sp))) {
        iso_spec_destroy(sp);
        return;
    }
    int n, bad = 0;
    for (n = 0; n < 1000; n++) {
        iso_model *m = iso_model_create();
        if (!m) {
            bad++;
            break;
        }
        iso_alloc_fail_after(n);
        iso_status st = iso_model_build(m, iso_spec_model_def(sp));
        iso_alloc_fail_after(-1);
        if (st == ISO_OK) {
            iso_model_destroy(m);
            break;
        }
        if (!tu_check(st == ISO_ERR_NOMEM && !strcmp(iso_model_message(m), "out of memory") &&
                          iso_model_ndof(m) == 0,
                      "build with allocation %d failing: observed %d \"%s\" (ndof %zu), expected "
                      "ISO_ERR_NOMEM \"out of memory\", no model", n, (int)st,
                      iso_model_message(m), iso_model_ndof(m)))
            bad++;
        iso_model_destroy(m);
    }
    tu_check(n > 0 && n < 1000 && bad == 0,
             "case01 build: every one of its %d allocations failing gives ISO_ERR_NOMEM", n);
    iso_alloc_fail_after(0);
    iso_model *none = iso_model_create();
    iso_alloc_fail_after(-1);
    tu_check(none == NULL, "iso_model_create without memory returns NULL");
    iso_model_destroy(none);
    iso_spec_destroy(sp);
}

/* The public lookup on a built model: every (unique) name finds its own
 * element, "" the first bar, a prefix the first element it begins. */
static void test_model_find_element(void)
{
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    if (iso_spec_load_file(sp, tu_path("problems/kaman1968/case01.yaml"), NULL) != ISO_OK ||
        iso_model_build(m, iso_spec_model_def(sp)) != ISO_OK) {
        tu_check(0, "case01 loads and builds: %s", iso_spec_message(sp));
        goto done;
    }
    size_t n = iso_model_n_elements(m), found = 0;
    long first_bar = -1, first_prefix = -1;
    for (size_t i = 0; i < n; i++) {
        const iso_element *e = iso_model_element(m, i);
        if (iso_model_find_element(m, e->name) == (long)i) found++;
        if (first_bar < 0 && e->kind != ISO_ELEMENT_SPRING) first_bar = (long)i;
        if (first_prefix < 0 && !strncmp(e->name, "DAVI-2", 6)) first_prefix = (long)i;
    }
    tu_check(found == n, "model find: %zu of %zu names find their element", found, n);
    tu_check(iso_model_find_element(m, "") == first_bar && first_bar >= 0,
             "model find: \"\" is the first bar: %ld, expected %ld", iso_model_find_element(m, ""), first_bar);
    tu_check(iso_model_find_element(m, "DAVI-2") == first_prefix && first_prefix >= 0,
             "model find: prefix DAVI-2: %ld, expected %ld", iso_model_find_element(m, "DAVI-2"), first_prefix);
    tu_check(iso_model_find_element(m, "no such") == -1 && iso_model_find_element(NULL, "") == -1,
             "model find: no match and NULL model are -1");
done:
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_dual_below_issue_rig();
    test_dual_random_rigs();
    test_element_rows_and_find();
    test_model_find_element();
    test_build_nomem();
    char rel[64];
    for (int k = 1; k <= 38; k++) {
        snprintf(rel, sizeof rel, "problems/kaman1968/case%02d.yaml", k);
        check_problem(rel);
    }

    /* design-notes check (docs/physics.md): case 1, K_total = 383,985.5 lb/ft over 4 DAVIs, N/rev =
     * 2 x 413/60 Hz, rho = -8, j = 27: M = 0.1296 slug per DAVI, 16.68 lb in
     * total (published 16.6796 lb; tolerance: the 4 printed digits of M). */
    {
        iso_element e;
        iso_element_default(&e, ISO_ELEMENT_BAR);
        e.k = 383985.5 / 4 * LBF / FT;
        e.rho = -8;
        e.j = 27;
        e.tune_omega = 2 * PI * 2 * 413 / 60.0;
        iso_model_def d;
        memset(&d, 0, sizeof d);
        iso_body b = {1, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}};
        d.upper = d.lower = d.reference = b;
        d.n_elements = 1;
        d.elements = &e;
        iso_model *m = iso_model_create();
        tu_check(iso_model_build(m, &d) == ISO_OK, "one-bar model builds: %s", iso_model_message(m));
        double M = iso_model_bar_mass(m, 0) / SLUG;
        tu_close(M, 0.1296, 0, 0.00005, "case 1 bar mass per DAVI, slug");
        /* The design notes' "16.68 lb" does not follow from its own M = 0.1296 (that is
         * 16.69 lb); exact tuning gives 16.692 lb, 0.075 % above the published
         * 16.6796 lb (the 1968 bars sit a hair above N/rev). */
        tu_close(4 * M * 32.2, 16.6796, 0.001, 0, "case 1 total DAVI weight, lb (g = 32.2 ft/s^2)");
        tu_close(iso_model_isolator_mass(m), iso_model_bar_mass(m, 0), 1e-15, 0, "isolator mass");

        /* Invalid definitions are refused with the field named. */
        e.rho = 0.5;
        e.j = 0; /* rho(rho-1) + j < 0 */
        tu_check(iso_model_build(m, &d) == ISO_ERR_INVALID &&
                     strstr(iso_model_message(m), "rho(rho-1) + j") != NULL,
                 "bar with rho(rho-1)+j < 0 refused: %s", iso_model_message(m));
        e.rho = -8;
        e.j = 27;
        e.k = -1;
        tu_check(iso_model_build(m, &d) == ISO_ERR_INVALID &&
                     strstr(iso_model_message(m), "spring rate") != NULL,
                 "negative K refused: %s", iso_model_message(m));
        e.k = 1e5;
        d.lower.inertia[0] = -1;
        tu_check(iso_model_build(m, &d) == ISO_ERR_INVALID &&
                     strstr(iso_model_message(m), "lower body: inertia") != NULL,
                 "negative inertia refused: %s", iso_model_message(m));
        d.lower.inertia[0] = 1;
        d.n_elements = 0;
        tu_check(iso_model_build(m, &d) == ISO_ERR_SINGULAR, "no elements: singular");
        tu_check(iso_model_ndof(m) == 0, "failed build leaves no model");
        iso_model_destroy(m);
        iso_model_destroy(NULL);
    }
    return tu_done();
}
