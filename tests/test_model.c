/* iso_model: assembly identities. M and K symmetric, M positive definite,
 * K annihilates rigid motions of the whole system, the bar masses add to the
 * system's translational mass, and the tuning rule's closed form. */
#include "isotune.h"
#include "testutil.h"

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

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    char rel[64];
    for (int k = 1; k <= 38; k++) {
        snprintf(rel, sizeof rel, "problems/kaman1968/case%02d.yaml", k);
        check_problem(rel);
    }

    /* DESIGN.md check: case 1, K_total = 383,985.5 lb/ft over 4 DAVIs, N/rev =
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
        /* DESIGN.md's "16.68 lb" does not follow from its own M = 0.1296 (that is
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
