#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

int tu_pass, tu_fail;
const char *tu_srcroot = ".";

void tu_init(int argc, char **argv)
{
    if (argc > 1) tu_srcroot = argv[1];
}

int tu_check(int ok, const char *what, ...)
{
    if (ok) {
        tu_pass++;
        return 1;
    }
    tu_fail++;
    va_list ap;
    va_start(ap, what);
    printf("FAIL: ");
    vprintf(what, ap);
    printf("\n");
    va_end(ap);
    return 0;
}

int tu_close(double obs, double exp, double rel, double abs_tol, const char *what, ...)
{
    double tol = rel * fabs(exp) + abs_tol;
    int ok = isfinite(obs) ? fabs(obs - exp) <= tol : (obs == exp);
    if (ok) {
        tu_pass++;
        return 1;
    }
    tu_fail++;
    va_list ap;
    va_start(ap, what);
    printf("FAIL: ");
    vprintf(what, ap);
    printf(": observed %.12g, expected %.12g (tolerance %.3g, off by %.3g = %.3g relative)\n", obs,
           exp, tol, obs - exp, exp != 0 ? (obs - exp) / exp : NAN);
    va_end(ap);
    return 0;
}

const char *tu_path(const char *rel)
{
    static char buf[4096];
    snprintf(buf, sizeof buf, "%s/%s", tu_srcroot, rel);
    return buf;
}

int tu_done(void)
{
    printf("%d passed, %d failed\n", tu_pass, tu_fail);
    return tu_fail ? 1 : 0;
}

/* One-axis rig: upper mass M1 and lower mass M2 on the z axis joined only by a
 * vertical bar; horizontal springs hold the other five directions without
 * touching z. */
void tu_rig(iso_model_def *d, iso_element el[7], double M1, double M2, double K, double eta,
                double MB, double rho, double j)
{
    memset(d, 0, sizeof *d);
    iso_body up = {M1, {10, 0, 0, 0, 10, 0, 0, 0, 10}, {0, 0, 1}};
    iso_body lo = {M2, {50, 0, 0, 0, 50, 0, 0, 0, 50}, {0, 0, 0}};
    d->upper = up;
    d->lower = lo;
    d->reference.mass = M1 + M2;
    d->reference.inertia[0] = d->reference.inertia[4] = d->reference.inertia[8] = 100;
    d->hub[2] = 1;
    iso_element_default(&el[0], ISO_ELEMENT_BAR);
    el[0].point[2] = 0.5;
    el[0].k = K;
    el[0].eta = eta;
    el[0].mass = MB;
    el[0].rho = rho;
    el[0].j = j;
    /* x springs at y = +-1 (yaw) and z = 0.5 +- 1 (pitch); y springs at z = 0.5 +- 1 (roll). */
    const double pts[6][3] = {{0, 1, 0.5}, {0, -1, 0.5}, {0, 0, 1.5}, {0, 0, -0.5}, {0, 0, 1.5}, {0, 0, -0.5}};
    for (int i = 1; i < 7; i++) {
        iso_element_default(&el[i], ISO_ELEMENT_SPRING);
        memcpy(el[i].point, pts[i - 1], sizeof pts[0]);
        el[i].dir[2] = 0;
        el[i].dir[i <= 4 ? 0 : 1] = 1;
        el[i].k = 3e5;
    }
    d->n_elements = 7;
    d->elements = el;
}


char *tu_read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    if (b) b[n] = 0;
    fclose(f);
    return b;
}

char *tu_replace(const char *s, const char *a, const char *b)
{
    const char *p = s ? strstr(s, a) : NULL;
    if (!p) return NULL;
    size_t la = strlen(a), lb = strlen(b), ls = strlen(s);
    char *r = malloc(ls - la + lb + 1);
    if (!r) return NULL;
    memcpy(r, s, (size_t)(p - s));
    memcpy(r + (p - s), b, lb);
    strcpy(r + (p - s) + lb, p + la);
    return r;
}

double tu_fd_component(iso_problem *p, double *x, size_t k, const double *gr, const double *g,
                       const double *jac, const char *label)
{
    size_t n = iso_problem_n_vars(p), m = iso_problem_n_constraints(p);
    double fp[4], *gp[4], worst = 0;
    for (int s = 0; s < 4; s++) gp[s] = malloc((m + 1) * sizeof *gp[s]);
    const double h = 1e-4, off[4] = {-2, -1, 1, 2};
    double xs = x[k];
    for (int s = 0; s < 4; s++) {
        x[k] = xs + off[s] * h;
        iso_problem_eval(p, x, &fp[s], NULL, gp[s], NULL);
    }
    x[k] = xs;
    /* (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / 12h */
    double fd = (fp[0] - 8 * fp[1] + 8 * fp[2] - fp[3]) / (12 * h);
    double ef = fabs(fd - gr[k]) / fmax(fabs(gr[k]), 1e-3);
    if (ef > 1e-6)
        printf("  %s: df/d[%s]: exact %.10g, fd %.10g\n", label, iso_problem_var_name(p, k), gr[k], fd);
    worst = ef;
    for (size_t i = 0; i < m; i++) {
        double rs = 0;
        for (size_t kk = 0; kk < n; kk++) rs = fmax(rs, fabs(jac[i * n + kk]));
        double fdg = (gp[0][i] - 8 * gp[1][i] + 8 * gp[2][i] - gp[3][i]) / (12 * h);
        /* A row whose exact gradient is zero compares the difference with
         * its roundoff, which grows with |g_i|: the stencil's is at most
         * (1 + 8 + 8 + 1) eps |g_i| / (12 h) = 3.3e-12 |g_i|, so the floor
         * 1e-5 |g_i| (1e-11 |g_i| at the 1e-6 tolerance) sits 3x above it
         * (a row g = v / L - 1 with v at roundoff, such as the travel of a
         * lateral spring on a symmetric layout, reaches 1.5e-12). */
        double e = fabs(fdg - jac[i * n + k]) / fmax(rs, 1e-5 * fmax(1.0, fabs(g[i])));
        if (e > 1e-6)
            printf("  %s: d[%s]/d[%s]: exact %.10g, fd %.10g\n", label, iso_problem_constraint_name(p, i),
                   iso_problem_var_name(p, k), jac[i * n + k], fdg);
        worst = fmax(worst, e);
    }
    for (int s = 0; s < 4; s++) free(gp[s]);
    return worst;
}

double tu_gradient_check(iso_problem *p, const char *rel)
{
    double worst_all = 0;
    size_t n = iso_problem_n_vars(p), m = iso_problem_n_constraints(p);
    double *x = malloc(n * sizeof *x), *gr = malloc(n * sizeof *gr), *g = malloc((m + 1) * sizeof *g),
           *jac = malloc((m * n + 1) * sizeof *jac);
    for (int pt = 0; pt < 2; pt++) {
        iso_problem_start(p, x);
        if (pt == 1)
            for (size_t k = 0; k < n; k++) x[k] = 0.25 + 0.5 * (double)(k + 1) / (double)(n + 2);
        /* A start on a bound (x in [0, 1]) would clip the stencil: step inside. */
        for (size_t k = 0; k < n; k++) x[k] = fmin(fmax(x[k], 3e-4), 1 - 3e-4);
        double f;
        if (!tu_check(iso_problem_eval(p, x, &f, gr, g, jac) == ISO_OK, "%s: eval: %s", rel,
                      iso_problem_message(p)))
            break;
        double worst = 0;
        char label[160];
        snprintf(label, sizeof label, "%s point %d", rel, pt);
        for (size_t k = 0; k < n; k++) worst = fmax(worst, tu_fd_component(p, x, k, gr, g, jac, label));
        worst_all = fmax(worst_all, worst);
        tu_check(worst <= 1e-6, "%s point %d: gradients vs finite differences, worst %.3g", rel, pt, worst);
    }
    free(x);
    free(gr);
    free(g);
    free(jac);
    return worst_all;
}
