/* iso_tr (bench analysis) and dual-bar tuning.
 *  - One-axis rig: TR equals the closed form of docs/physics.md to 1e-12 over a sweep,
 *    and equals the 12-DOF model's element TR of the same rig (two methods).
 *  - Dual bar: the notches are the roots of the notch quadratic, tuning by
 *    targets hits the targets to 1e-12, TR vanishes there (undamped), M3 -> 0
 *    recovers the single-frequency unit, unreachable targets are refused.
 *  - Notches do not move with either mass; bucket edges satisfy |TR| = 0.1 and
 *    the undamped closed form; TR at the notch follows the complex-K form.
 *  - Every problems/iris YAML file solves and meets the figures it states. */
#include "internal.h"
#include "isotune.h"
#include "testutil.h"

#include <complex.h>
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define LBF 4.4482216152605
#define FT 0.3048
#define SLUG (LBF / FT)

static iso_bench_def rig(double M1, double M2, double K, double eta, double MB, double rho,
                         double j)
{
    iso_bench_def d;
    memset(&d, 0, sizeof d);
    d.input_mass = M1;
    d.output_mass = M2;
    iso_element_default(&d.unit, ISO_ELEMENT_BAR);
    d.unit.k = K;
    d.unit.eta = eta;
    d.unit.mass = MB;
    d.unit.rho = rho;
    d.unit.j = j;
    return d;
}

static double complex tr_closed(double w, double M2, double K, double eta, double MB, double rho,
                                double j)
{
    /* TR = (K(1+i eta) - w^2 M_B [rho(rho-1) + j]) / (K(1+i eta) - w^2 (M2 + M_B (rho^2 + j))) */
    double complex Kc = K * (1 + I * eta);
    return (Kc - w * w * MB * (rho * (rho - 1) + j)) / (Kc - w * w * (M2 + MB * (rho * rho + j)));
}

static double tr_mag(iso_tr *t, double w)
{
    double v[2];
    iso_tr_eval(t, w, v);
    return hypot(v[0], v[1]);
}

/* The optimizer's forward-mode TR (iso_bench_tr_dual) and the sweep's
 * value-only TR are the same formula written twice: they must agree. */
static void dual_matches_value(void)
{
    static const dparb zero;
    iso_bench_def d = rig(120, 453.6, 1.03693e7, 0.0354, 14.1, -4, 0.5);
    d.unit.kind = ISO_ELEMENT_DUAL_BAR;
    d.unit.m3 = 5.4;
    d.unit.k3 = 5.9e5;
    d.unit.lambda = 3;
    d.unit.eta3 = 0.01;
    d.unit.c = 40;
    for (int kind = 0; kind < 3; kind++) {
        iso_bench_def b = d;
        if (kind == 1) b.unit.kind = ISO_ELEMENT_BAR;
        if (kind == 2) b.unit.kind = ISO_ELEMENT_SPRING;
        iso_tr *t = iso_tr_create();
        tu_check(iso_tr_setup_bench(t, &b) == ISO_OK, "setup: %s", iso_tr_message(t));
        double worst = 0;
        for (int k = 0; k < 500; k++) {
            double w = 2 * PI * (1 + 0.2 * k), v[2], dv[4];
            iso_tr_eval(t, w, v);
            iso_bench_tr_dual(&b, iso_tr_unit(t), w, &zero, 0, dv);
            worst = fmax(worst, hypot(dv[0] - v[0], dv[1] - v[1]) / fmax(hypot(v[0], v[1]), 1e-12));
        }
        tu_check(worst <= 1e-13, "dual TR value = sweep TR (unit kind %d): %.3g", kind, worst);
        iso_tr_destroy(t);
    }
}

static void closed_form(void)
{
    const double M2 = 2500 * LBF / 9.80665, K = 45000 * LBF / 0.0254;
    const double etas[2] = {0, 0.03}, js[2] = {0, 2.0};
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            iso_bench_def d = rig(300, M2, K, etas[a], 30, -5, js[b]);
            iso_tr *t = iso_tr_create();
            tu_check(iso_tr_setup_bench(t, &d) == ISO_OK, "rig setup: %s", iso_tr_message(t));
            double worst = 0;
            for (int k = 0; k < 1000; k++) {
                double w = 2 * PI * (0.5 + 120.0 * (k + 0.5) / 1000);
                double v[2];
                iso_tr_eval(t, w, v);
                double complex c = tr_closed(w, M2, K, etas[a], 30, -5, js[b]);
                worst = fmax(worst, cabs(v[0] + I * v[1] - c) / fmax(cabs(c), 1e-3));
            }
            tu_check(worst <= 1e-12, "bench TR vs closed form (eta %g, j %g): %.3g", etas[a], js[b],
                     worst);
            iso_tr_destroy(t);
        }
}

/* The same rig as a 12-DOF two-body model (horizontal springs hold the other
 * five directions without touching z): its element TR must equal the bench's. */
static void bench_vs_model(void)
{
    const double M1 = 320, M2 = 1130, K = 7.9e6, MB = 7.8, rho = -8, eta = 0.02;
    iso_model_def d;
    iso_element el[7];
    tu_rig(&d, el, M1, M2, K, eta, MB, rho, 0);
    iso_model *m = iso_model_create();
    tu_check(iso_model_build(m, &d) == ISO_OK, "rig model: %s", iso_model_message(m));
    iso_tr *tm = iso_tr_create(), *tb = iso_tr_create();
    tu_check(iso_tr_setup_element(tm, m, 0, -1) == ISO_OK, "element TR setup: %s", iso_tr_message(tm));
    iso_bench_def bd = rig(M1, M2, K, eta, MB, rho, 0);
    iso_tr_setup_bench(tb, &bd);
    double worst = 0;
    for (int k = 0; k < 300; k++) {
        double w = 2 * PI * (1 + 0.3 * k);
        double a[2], b[2];
        if (iso_tr_eval(tm, w, a) != ISO_OK) continue;
        iso_tr_eval(tb, w, b);
        worst = fmax(worst, hypot(a[0] - b[0], a[1] - b[1]) / fmax(hypot(b[0], b[1]), 1e-3));
    }
    tu_check(worst <= 1e-9, "element TR in the 12-DOF model vs bench rig: %.3g", worst);
    iso_tr_result rm, rb;
    iso_tr_analyze(tm, NULL, &rm);
    iso_tr_analyze(tb, NULL, &rb);
    tu_close(rm.bucket_width_fraction[0], rb.bucket_width_fraction[0], 1e-9, 0,
             "bucket width: model vs bench");
    iso_tr_destroy(tm);
    iso_tr_destroy(tb);
    iso_model_destroy(m);
}

static void buckets_and_damping(void)
{
    const double M2 = 453.6, K = 1.0e7, MB = 17, rho = -4;
    double mu = MB * rho * (rho - 1), D = M2 + MB * rho * rho;
    /* Undamped edges: K - s mu = +-0.1 (K - s D) -> s = 0.9 K/(mu - 0.1 D), 1.1 K/(mu + 0.1 D). */
    iso_bench_def d = rig(120, M2, K, 0, MB, rho, 0);
    iso_tr *t = iso_tr_create();
    iso_tr_setup_bench(t, &d);
    iso_tr_result r;
    tu_check(iso_tr_analyze(t, NULL, &r) == ISO_OK, "analyze");
    double wa = sqrt(K / mu);
    double lo = sqrt(1.1 * K / (mu + 0.1 * D)), hi = sqrt(0.9 * K / (mu - 0.1 * D));
    tu_close(r.notch_hz[0] * 2 * PI, wa, 1e-14, 0, "notch closed form");
    tu_check(r.tr_at_notch[0] <= 1e-12, "undamped TR at the notch %.3g", r.tr_at_notch[0]);
    tu_close(r.bucket_lo_hz[0] * 2 * PI, lo, 1e-10, 0, "lower bucket edge, closed form");
    tu_close(r.bucket_hi_hz[0] * 2 * PI, hi, 1e-10, 0, "upper bucket edge, closed form");
    tu_close(tr_mag(t, r.bucket_lo_hz[0] * 2 * PI), 0.1, 1e-9, 0, "|TR| = 0.1 at the lower edge");
    tu_close(tr_mag(t, r.bucket_hi_hz[0] * 2 * PI), 0.1, 1e-9, 0, "|TR| = 0.1 at the upper edge");
    tu_close(r.bucket_width_fraction[0], (hi - lo) / wa, 1e-10, 0, "bucket width closed form");
    /* Resonance (input held): K / D. */
    tu_close(r.resonance_hz[0] * 2 * PI, sqrt(K / D), 1e-13, 0, "rig resonance K/D");
    tu_check(isnan(r.tr_at_resonance[0]) || r.tr_at_resonance[0] > 1e6,
             "undamped resonance peak unbounded");
    iso_tr_destroy(t);

    /* Loss factor: |TR(omega_A)| = eta K / |K(1 + i eta) - omega_A^2 D|, growing with eta. */
    double prev = 0;
    for (int k = 1; k <= 6; k++) {
        double eta = 0.01 * k;
        iso_bench_def dd = rig(120, M2, K, eta, MB, rho, 0);
        iso_tr *tt = iso_tr_create();
        iso_tr_setup_bench(tt, &dd);
        iso_tr_result rr;
        iso_tr_analyze(tt, NULL, &rr);
        double expect = eta * K / cabs(K * (1 + I * eta) - wa * wa * D);
        tu_close(rr.tr_at_notch[0], expect, 1e-12, 0, "TR at the notch with eta %g", eta);
        tu_check(rr.tr_at_notch[0] > prev, "TR at the notch grows with eta");
        prev = rr.tr_at_notch[0];
        iso_tr_destroy(tt);
    }
}

/* Notch independence from both masses: the |TR| minimum found numerically
 * (golden section) sits at the closed-form notch whatever M1 and M2 are. */
static void notch_independent_of_masses(void)
{
    const double K = 1.0e7, MB = 17, rho = -4, mu = MB * rho * (rho - 1);
    double wa = sqrt(K / mu);
    const double M2s[3] = {300, 900, 4000}, M1s[2] = {50, 5000};
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 2; b++) {
            iso_bench_def d = rig(M1s[b], M2s[a], K, 0.02, MB, rho, 0);
            iso_tr *t = iso_tr_create();
            iso_tr_setup_bench(t, &d);
            double lo = 0.9 * wa, hi = 1.1 * wa, g = 0.6180339887498949;
            for (int it = 0; it < 200; it++) {
                double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
                if (tr_mag(t, x1) < tr_mag(t, x2)) hi = x2;
                else lo = x1;
            }
            /* With damping the minimum shifts by O(eta^2); undamped it is exact. */
            tu_close(0.5 * (lo + hi), wa, 1e-3, 0, "TR minimum at the notch (M1 %g, M2 %g)", M1s[b], M2s[a]);
            iso_tr_destroy(t);
        }
    /* The aircraft model: E_z's notch does not move with the lower body's mass. */
    iso_spec *sp = iso_spec_create();
    if (iso_spec_load_file(sp, tu_path("problems/iris/yuh61a.yaml"), NULL) == ISO_OK) {
        iso_model_def d = *iso_spec_model_def(sp);
        double wn = 0;
        for (int v = 0; v < 2; v++) {
            if (v) d.lower.mass *= 1.7;
            iso_model *m = iso_model_create();
            iso_model_build(m, &d);
            double w[2];
            iso_model_notches(m, 0, w);
            if (v == 0) wn = w[0];
            else tu_close(w[0], wn, 1e-15, 0, "aircraft notch with a 70 %% heavier airframe");
            iso_tr *t = iso_tr_create();
            iso_tr_setup_element(t, m, 0, ISO_Z);
            tu_check(tr_mag(t, w[0]) <= 0.01, "aircraft TR small at the notch (variant %d)", v);
            iso_tr_destroy(t);
            iso_model_destroy(m);
        }
    } else
        tu_check(0, "yuh61a.yaml loads: %s", iso_spec_message(sp));
    iso_spec_destroy(sp);
}

/* Bucket width against the bar's effective inertia I_B / r^2 = mu at a fixed
 * notch (K = omega_A^2 mu) and airframe mass: with r = D/mu the undamped
 * width is sqrt(0.9/(1 - 0.1 r)) - sqrt(1.1/(1 + 0.1 r)), increasing in r, and
 * r - 1 = (M2 + M_B rho)/mu falls as mu grows. So a larger I_B narrows the
 * bucket here (issue 3 expected the opposite; see the notes). At fixed mu, a
 * bar with its mass further out (|rho| up, M_B down) raises D and widens it. */
static void bucket_vs_inertia(void)
{
    const double M2 = 453.6, wa = 2 * PI * 28.27;
    double prev = INFINITY;
    for (int k = 0; k < 6; k++) {
        double rho = -4, MB = 5.0 + 6.0 * k, mu = MB * rho * (rho - 1), K = wa * wa * mu;
        iso_bench_def d = rig(120, M2, K, 0, MB, rho, 0);
        iso_tr *t = iso_tr_create();
        iso_tr_setup_bench(t, &d);
        iso_tr_result r;
        iso_tr_analyze(t, NULL, &r);
        double rr = (M2 + MB * rho * rho) / mu;
        double closed = sqrt(0.9 / (1 - 0.1 * rr)) - sqrt(1.1 / (1 + 0.1 * rr));
        tu_close(r.bucket_width_fraction[0], closed, 1e-9, 0, "bucket width at r = %.3f", rr);
        tu_check(r.bucket_width_fraction[0] < prev, "bucket narrows as I_B grows at a fixed notch");
        prev = r.bucket_width_fraction[0];
        iso_tr_destroy(t);
    }
    prev = 0;
    const double mu = 300;
    for (int k = 0; k < 5; k++) {
        double rho = -2.0 - 2.0 * k, MB = mu / (rho * (rho - 1)), K = wa * wa * mu;
        iso_bench_def d = rig(120, M2, K, 0, MB, rho, 0);
        iso_tr *t = iso_tr_create();
        iso_tr_setup_bench(t, &d);
        iso_tr_result r;
        iso_tr_analyze(t, NULL, &r);
        tu_check(r.bucket_width_fraction[0] > prev, "at fixed mu the bucket widens with |R/r| (%g)", rho);
        prev = r.bucket_width_fraction[0];
        iso_tr_destroy(t);
    }
}

static void dual_bar(void)
{
    const double K = 1.03693e7, rho = -4, j = 0, lam = 3, M2 = 453.6;
    const double w1 = 2 * PI * 28.2667, w2 = 2 * PI * 56.5333;
    for (int mode = 0; mode < 2; mode++) {
        iso_element e;
        iso_element_default(&e, ISO_ELEMENT_DUAL_BAR);
        e.k = K;
        e.rho = rho;
        e.j = j;
        e.lambda = lam;
        if (mode == 0) e.m3 = 5.44; /* M3 given */
        else e.k3 = 5.0e5;          /* K3 given */
        double M, m3, k3;
        char msg[512];
        iso_status st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
        if (!tu_check(st == ISO_OK, "dual tune (%s given): %s", mode ? "K3" : "M3", msg)) continue;
        /* Roots of M3 mu s^2 - [K M3 + K3 (mu + M3 lambda(lambda-1))] s + K K3 = 0 are the targets. */
        double mu = M * (rho * (rho - 1) + j), c = lam * (lam - 1);
        for (int k = 0; k < 2; k++) {
            double s = k ? w2 * w2 : w1 * w1;
            double q = m3 * mu * s * s - (K * m3 + k3 * (mu + m3 * c)) * s + K * k3;
            double scale = m3 * mu * s * s + (K * m3 + k3 * (mu + m3 * c)) * s + K * k3;
            tu_check(fabs(q) <= 1e-12 * scale, "notch quadratic residual at target %d: %.3g", k, q / scale);
        }
        iso_bench_def d;
        memset(&d, 0, sizeof d);
        d.input_mass = 120;
        d.output_mass = M2;
        d.unit = e;
        d.unit.mass = M;
        d.unit.m3 = m3;
        d.unit.k3 = k3;
        iso_tr *t = iso_tr_create();
        tu_check(iso_tr_setup_bench(t, &d) == ISO_OK, "dual rig: %s", iso_tr_message(t));
        iso_tr_result r;
        iso_tr_analyze(t, NULL, &r);
        tu_check(r.n_notches == 2, "two notches");
        tu_close(r.notch_hz[0] * 2 * PI, w1, 1e-12, 0, "first notch at the target");
        tu_close(r.notch_hz[1] * 2 * PI, w2, 1e-12, 0, "second notch at the target");
        tu_check(r.tr_at_notch[0] <= 1e-9 && r.tr_at_notch[1] <= 1e-9,
                 "undamped TR vanishes at both notches (%.3g, %.3g)", r.tr_at_notch[0], r.tr_at_notch[1]);
        tu_check(r.n_resonances == 2, "a dual rig has two TR resonances");
        iso_tr_destroy(t);
        /* Tuned through the model (tune_omega, tune_omega2) gives the same masses. */
        iso_bench_def d2 = d;
        d2.unit = e;
        d2.unit.tune_omega = w1;
        d2.unit.tune_omega2 = w2;
        iso_tr *t2 = iso_tr_create();
        tu_check(iso_tr_setup_bench(t2, &d2) == ISO_OK, "dual rig tuned by targets: %s", iso_tr_message(t2));
        tu_close(iso_tr_unit(t2)->mass, M, 1e-14, 0, "bar mass from targets");
        tu_close(iso_tr_unit(t2)->k3, k3, 1e-14, 0, "K3 from targets");
        iso_tr_destroy(t2);
    }
    /* M3 -> 0 recovers the single-frequency unit (away from the absorber's own notch). */
    {
        const double MB = 16.4;
        iso_bench_def s = rig(120, M2, K, 0.02, MB, rho, j);
        iso_bench_def dd = s;
        dd.unit.kind = ISO_ELEMENT_DUAL_BAR;
        dd.unit.m3 = 1e-9 * MB;
        dd.unit.k3 = dd.unit.m3 * w2 * w2;
        dd.unit.lambda = lam;
        iso_tr *ts = iso_tr_create(), *td = iso_tr_create();
        iso_tr_setup_bench(ts, &s);
        iso_tr_setup_bench(td, &dd);
        double worst = 0;
        for (int k = 0; k < 400; k++) {
            double w = 2 * PI * (1 + 0.1 * k);
            if (fabs(w / w2 - 1) < 0.02) continue;
            double a[2], b[2];
            iso_tr_eval(ts, w, a);
            iso_tr_eval(td, w, b);
            worst = fmax(worst, hypot(a[0] - b[0], a[1] - b[1]) / fmax(hypot(a[0], a[1]), 1e-3));
        }
        tu_check(worst <= 1e-6, "M3 -> 0 recovers the single unit: %.3g", worst);
        iso_tr_destroy(ts);
        iso_tr_destroy(td);
    }
    /* Unreachable targets: M3 above the bound (S - 2 sqrt(P)) K / (c P) is refused,
     * just below it is accepted. */
    {
        iso_element e;
        iso_element_default(&e, ISO_ELEMENT_DUAL_BAR);
        e.k = K;
        e.rho = rho;
        e.lambda = lam;
        double s1 = w1 * w1, s2 = w2 * w2, P = s1 * s2, S = s1 + s2, c = lam * (lam - 1);
        double bound = (S - 2 * sqrt(P)) * K / (c * P);
        double M, m3, k3;
        char msg[512] = "";
        e.m3 = 1.01 * bound;
        tu_check(iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg) == ISO_ERR_INVALID &&
                     strstr(msg, "unreachable") && strstr(msg, "must be below"),
                 "M3 above the bound refused: %s", msg);
        e.m3 = 0.99 * bound;
        tu_check(iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg) == ISO_OK,
                 "M3 below the bound accepted: %s", msg);
        e.m3 = 0;
        e.k3 = 0;
        tu_check(iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg) == ISO_ERR_INVALID,
                 "neither M3 nor K3 refused");
    }
}

static void problems(void)
{
    DIR *dir = opendir(tu_path("problems/iris"));
    if (!tu_check(dir != NULL, "problems/iris exists")) return;
    struct dirent *de;
    int files = 0, figures = 0;
    while ((de = readdir(dir))) {
        size_t L = strlen(de->d_name);
        if (L < 6 || strcmp(de->d_name + L - 5, ".yaml")) continue;
        char rel[512];
        snprintf(rel, sizeof rel, "problems/iris/%s", de->d_name);
        iso_spec *sp = iso_spec_create();
        iso_model *m = NULL;
        files++;
        if (!tu_check(iso_spec_load_file(sp, tu_path(rel), NULL) == ISO_OK, "%s: %s", rel,
                      iso_spec_message(sp))) {
            iso_spec_destroy(sp);
            continue;
        }
        if (!iso_spec_bench(sp)) {
            m = iso_model_create();
            tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "%s builds: %s", rel,
                     iso_model_message(m));
            iso_solution s;
            char msg[256];
            tu_check(iso_solve(m, iso_spec_case(sp), NULL, &s, msg, sizeof msg) == ISO_OK,
                     "%s solves: %s", rel, msg);
            iso_solution_free(&s);
        }
        for (size_t i = 0; i < iso_spec_n_published(sp); i++) {
            const iso_published *p = iso_spec_published(sp, i);
            double obs;
            int pass;
            char msg[512] = "";
            iso_status st = iso_published_evaluate(sp, m, p, &obs, &pass, msg, sizeof msg);
            tu_check(st == ISO_OK && pass, "%s line %d: %s = %.5g does not meet %s %g (tol %g): %s",
                     rel, p->line, p->figure, obs,
                     p->kind == ISO_PUB_VALUE ? "value" : p->kind == ISO_PUB_MIN ? "min" : "max",
                     p->value, p->tolerance, msg);
            figures++;
        }
        iso_model_destroy(m);
        iso_spec_destroy(sp);
    }
    closedir(dir);
    tu_check(files >= 5, "at least five IRIS problems (%d)", files);
    tu_check(figures >= 10, "at least ten published figures checked (%d)", figures);
    printf("IRIS problems: %d files, %d published figures checked\n", files, figures);
}

/* Two dual-bar edge cases, each against TR itself (undamped rig):
 * - K3 given with c K3 / K <= -1 (lambda 0.5, K3 = 5 K): one positive root
 *   of the tuning quadratic exists ("above"); it must tune both targets,
 *   and "below" must be refused (it used to refuse both, as "too large");
 * - M3 at the input pivot (lambda 0): on a rig with the input held the
 *   absorber's root K3/M3 cancels against the held system's pole, so TR has
 *   one notch only; at the output pivot (lambda 1) it is a true zero. */
static void dual_bar_edges(void)
{
    const double K = 1.03693e7, rho = -4, M2 = 453.6;
    const double w1 = 2 * PI * 28.2667, w2 = 2 * PI * 56.5333;
    iso_element e;
    iso_element_default(&e, ISO_ELEMENT_DUAL_BAR);
    e.k = K;
    e.rho = rho;
    e.j = 0;
    e.lambda = 0.5;
    e.k3 = 5 * K;
    double M, m3, k3;
    char msg[512] = "";
    iso_status st = iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg);
    if (tu_check(st == ISO_OK, "K3 = 5 K at lambda 0.5 (c K3/K = -1.25) tunes: %s", msg)) {
        iso_bench_def d;
        memset(&d, 0, sizeof d);
        d.input_mass = 120;
        d.output_mass = M2;
        d.unit = e;
        d.unit.mass = M;
        d.unit.m3 = m3;
        d.unit.k3 = k3;
        iso_tr *t = iso_tr_create();
        iso_tr_setup_bench(t, &d);
        iso_tr_result r;
        iso_tr_analyze(t, NULL, &r);
        tu_check(r.n_notches == 2, "two notches (%d)", r.n_notches);
        tu_close(r.notch_hz[0] * 2 * PI, w1, 1e-12, 0, "c K3/K <= -1: first notch at the target");
        tu_close(r.notch_hz[1] * 2 * PI, w2, 1e-12, 0, "c K3/K <= -1: second notch at the target");
        tu_check(r.tr_at_notch[0] <= 1e-9 && r.tr_at_notch[1] <= 1e-9, "TR vanishes at both (%.3g, %.3g)",
                 r.tr_at_notch[0], r.tr_at_notch[1]);
        tu_check(k3 / m3 > K / (M * rho * (rho - 1)), "the absorber is above the bar (p %.6g > a %.6g)",
                 k3 / m3, K / (M * rho * (rho - 1)));
        iso_tr_destroy(t);
    }
    e.absorber_below = 1;
    tu_check(iso_dual_bar_tune(&e, w1, w2, &M, &m3, &k3, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "absorber below is impossible") && strstr(msg, "<= -1"),
             "c K3/K <= -1: below refused: %s", msg);
    for (int piv = 0; piv < 2; piv++) {
        iso_bench_def d;
        memset(&d, 0, sizeof d);
        d.input_mass = 120;
        d.output_mass = M2;
        iso_element_default(&d.unit, ISO_ELEMENT_DUAL_BAR);
        d.unit.k = K;
        d.unit.rho = rho;
        d.unit.mass = 14.15;
        d.unit.lambda = piv;
        d.unit.m3 = 5.44;
        d.unit.k3 = 5.44 * w2 * w2 * 0.86;
        double wp = sqrt(d.unit.k3 / d.unit.m3);
        iso_tr *t = iso_tr_create();
        iso_tr_setup_bench(t, &d);
        iso_tr_result r;
        iso_tr_analyze(t, NULL, &r);
        double tr[2];
        iso_tr_eval(t, wp * (1 + 1e-9), tr);
        double at_p = hypot(tr[0], tr[1]);
        if (piv == 0)
            tu_check(r.n_notches == 1 && at_p > 0.1 && fabs(r.notch_hz[0] * 2 * PI - wp) > 0.01 * wp,
                     "lambda 0: one notch (%d), TR at K3/M3 is %.3g (no zero there)", r.n_notches, at_p);
        else
            tu_check(r.n_notches == 2 && at_p < 1e-6,
                     "lambda 1: two notches (%d), TR at K3/M3 is %.3g (a zero)", r.n_notches, at_p);
        iso_tr_destroy(t);
    }
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    dual_matches_value();
    closed_form();
    bench_vs_model();
    buckets_and_damping();
    notch_independent_of_masses();
    bucket_vs_inertia();
    dual_bar();
    dual_bar_edges();
    problems();
    iso_tr_destroy(NULL);
    return tu_done();
}
