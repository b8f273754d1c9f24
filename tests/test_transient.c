/* iso_transient: the closed-form single-mode response against the Duhamel
 * integral, a two-body model with one vertical mode against its closed form,
 * the energy balance, Newmark's second-order convergence, modal against
 * Newmark, the z/pitch reduction, and the 1968 case 33 rows. */
#include "isotune.h"
#include "internal.h"
#include "testutil.h"
#include "transient_internal.h"

#include <json-c/json.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define IN 0.0254

/* ------------------------------------------------------------------------ */
/* The Duhamel integral, independently: eta(t) = int_0^t p g(tau) h(t - tau),
 * h the impulse response e^{-a s} S(s) and h' = e^{-a s} (C(s) - a S(s)),
 * by composite Simpson on 2N intervals per piece (the kink of g at T split). */

static double g_of(iso_transient_input in, double T, double t)
{
    if (t >= T) return in == ISO_TRANSIENT_RAMP ? 1.0 : 0.0;
    if (in == ISO_TRANSIENT_RAMP) return t / T;
    double s = sin(PI * t / T);
    return s * s;
}

static void impulse(double om, double c, double s, double *h, double *hd)
{
    double a = 0.5 * c, w2 = om * om - a * a, E = exp(-a * s), C, S;
    if (om == 0) {
        *h = s;
        *hd = 1;
        return;
    }
    if (w2 > 0) {
        double w = sqrt(w2);
        C = cos(w * s);
        S = sin(w * s) / w;
    } else if (w2 < 0) {
        double w = sqrt(-w2);
        C = cosh(w * s);
        S = sinh(w * s) / w;
    } else {
        C = 1;
        S = s;
    }
    *h = E * S;
    *hd = E * (C - a * S);
}

static void duhamel(iso_transient_input in, double T, double om, double c, double p, double t,
                    double *x, double *v)
{
    double ends[3] = {0, t < T ? t : T, t}, sx = 0, sv = 0;
    for (int piece = 0; piece < 2; piece++) {
        double lo = ends[piece], hi = ends[piece + 1], px = 0, pv = 0;
        if (!(hi > lo)) continue;
        const int N = 20000;
        double hs = (hi - lo) / (2 * N);
        for (int i = 0; i <= 2 * N; i++) {
            double tau = lo + i * hs, w = (i == 0 || i == 2 * N) ? 1 : (i % 2 ? 4 : 2), h, hd;
            impulse(om, c, t - tau, &h, &hd);
            double gv = g_of(in, T, tau);
            px += w * gv * h;
            pv += w * gv * hd;
        }
        sx += px * hs / 3;
        sv += pv * hs / 3;
    }
    *x = p * sx;
    *v = p * sv;
}

static void test_single_mode(void)
{
    const double T = 0.6, W = 2 * PI / T;
    struct {
        const char *what;
        double om, zeta;
    } cases[] = {
        {"undamped, f T = 7.4", 2 * PI * 12.356, 0},
        {"damped zeta 0.05", 2 * PI * 12.356, 0.05},
        {"undamped, on the resonance omega = W", W, 0},
        {"undamped, omega = W (1 + 1e-7)", W * (1 + 1e-7), 0},
        {"damped zeta 1e-3 at omega = W", W, 1e-3},
        {"critically damped", 2 * PI * 3, 1},
        {"over-damped zeta 2", 2 * PI * 3, 2},
        {"slow mode, f T = 0.3", W * 0.3, 0.02},
        {"rigid", 0, 0},
    };
    double worst = 0;
    for (int in = 0; in < 2; in++)
        for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
            double om = cases[k].om, c = 2 * cases[k].zeta * om, p = 3.7;
            double times[] = {0.013, 0.2, 0.31, 0.6, 0.61, 0.9, 1.7};
            double scale_x = 0, scale_v = 0, ex[7], ev[7], ox[7], ov[7];
            for (int i = 0; i < 7; i++) {
                duhamel((iso_transient_input)in, T, om, c, p, times[i], &ex[i], &ev[i]);
                iso_transient_mode_eval((iso_transient_input)in, T, om, c, p, times[i], &ox[i],
                                        &ov[i]);
                scale_x = fmax(scale_x, fabs(ex[i]));
                scale_v = fmax(scale_v, fabs(ev[i]));
            }
            for (int i = 0; i < 7; i++) {
                double e = fabs(ox[i] - ex[i]) / scale_x;
                worst = fmax(worst, e);
                tu_close(ox[i], ex[i], 0, 1e-9 * scale_x, "%s, %s: eta(%g) against Duhamel",
                         in ? "ramp" : "sin^2", cases[k].what, times[i]);
                tu_close(ov[i], ev[i], 0, 1e-9 * scale_v, "%s, %s: eta'(%g) against Duhamel",
                         in ? "ramp" : "sin^2", cases[k].what, times[i]);
            }
        }
    printf("single mode: closed form vs Duhamel (Simpson, 40000 intervals), worst %.2g of the "
           "peak\n",
           worst);
}

/* ------------------------------------------------------------------------ */
/* A two-body model whose vertical motion is one elastic mode: upper mass m1
 * at z = 1 and lower m2 at z = 0, four vertical springs k/4 at (+-1, +-1,
 * 0.5), x springs at (0, +-1, 0.5) and y springs at (+-1, 0, 0.5); the hub
 * is on the axis. By symmetry the vertical load excites only the relative
 * heave u = z_R - z_F: u'' + c_u u' + omega^2 u = (F / m1) g(t),
 * omega^2 = k (m1 + m2) / (m1 m2). Every element has c = alpha k
 * (proportional damping), so c_u = alpha omega^2. */
typedef struct {
    iso_model_def def;
    iso_element el[8];
} rig2;

static void rig2_make(rig2 *r, double m1, double m2, double k, double alpha, double kh)
{
    memset(r, 0, sizeof *r);
    iso_body up = {m1, {20, 0, 0, 0, 25, 0, 0, 0, 30}, {0, 0, 1}};
    iso_body lo = {m2, {80, 0, 0, 0, 90, 0, 0, 0, 100}, {0, 0, 0}};
    r->def.upper = up;
    r->def.lower = lo;
    iso_body_combine(&up, &lo, &r->def.reference);
    r->def.hub[2] = 1.5;
    double px[4] = {-1, 1, 1, -1}, py[4] = {-1, -1, 1, 1};
    for (int i = 0; i < 4; i++) {
        iso_element *e = &r->el[i];
        iso_element_default(e, ISO_ELEMENT_SPRING);
        e->point[0] = px[i];
        e->point[1] = py[i];
        e->point[2] = 0.5;
        e->k = k / 4;
        e->c = alpha * e->k;
        snprintf(e->name, sizeof e->name, "vert%d", i + 1);
    }
    for (int i = 0; i < 4; i++) {
        iso_element *e = &r->el[4 + i];
        iso_element_default(e, ISO_ELEMENT_SPRING);
        int isx = i < 2;
        e->dir[0] = isx;
        e->dir[1] = !isx;
        e->dir[2] = 0;
        e->point[isx ? 1 : 0] = (i % 2) ? 1 : -1;
        e->point[2] = 0.5;
        e->k = kh;
        e->c = alpha * e->k;
        snprintf(e->name, sizeof e->name, "%s%d", isx ? "long" : "lat", i % 2 + 1);
    }
    r->def.n_elements = 8;
    r->def.elements = r->el;
}

static iso_case unit_case(void)
{
    iso_case c;
    memset(&c, 0, sizeof c);
    c.blades = 2;
    c.rotor_omega = 40;
    c.gravity = 9.80665;
    return c;
}

static void test_two_body(void)
{
    const double m1 = 300, m2 = 1200, k = 2.0e6;
    for (int damp = 0; damp < 3; damp++)
        for (int in = 0; in < 2; in++)
            for (int dofs = 0; dofs < 2; dofs++) {
                /* damp 2: undamped with the pulse on the resonance, W = omega
                 * (the closed form evaluated at every step) */
                double alpha = damp == 1 ? 4e-4 : 0;
                double om0 = sqrt(k * (m1 + m2) / (m1 * m2));
                double T = damp == 2 ? 2 * PI / om0 : 0.25;
                rig2 r;
                rig2_make(&r, m1, m2, k, alpha, 5e6);
                iso_model *m = iso_model_create();
                if (!tu_check(iso_model_build(m, &r.def) == ISO_OK, "rig2 build: %s",
                              iso_model_message(m))) {
                    iso_model_destroy(m);
                    return;
                }
                iso_case c = unit_case();
                iso_transient_settings s;
                iso_transient_settings_default(&s);
                s.input = (iso_transient_input)in;
                s.dofs = (iso_transient_dofs)dofs;
                s.duration_s = T;
                s.load_factor_g = 2.5;
                s.sim_time_s = 0.9;
                iso_transient *t = iso_transient_create();
                iso_transient_result res;
                const char *lbl = in ? "ramp" : "sin^2";
                const char *dl = dofs ? "z/pitch" : "all DOF";
                iso_status st = iso_transient_run(t, m, &c, &s, &res);
                if (tu_check(st == ISO_OK, "rig2 %s %s: %s", lbl, dl, iso_transient_message(t))) {
                    double om = sqrt(k * (m1 + m2) / (m1 * m2)), cu = alpha * om * om;
                    double F = 2.5 * (m1 + m2) * 9.80665, p = F / m1;
                    tu_check(res.method == ISO_TRANSIENT_MODAL, "rig2 %s %s: modal chosen", lbl,
                             dl);
                    tu_check(res.n_rigid == (dofs ? 2u : 6u), "rig2 %s %s: rigid modes %zu", lbl,
                             dl, res.n_rigid);
                    double worst = 0, peak = 0;
                    for (size_t kk = 0; kk < res.n_steps; kk++) {
                        double x, v;
                        iso_transient_mode_eval(s.input, T, om, cu, p, res.time_s[kk], &x, &v);
                        peak = fmax(peak, fabs(x));
                        for (int e = 0; e < 4; e++)
                            worst = fmax(worst, fabs(res.deflection_m[e * res.n_steps + kk] - x));
                    }
                    tu_close(worst, 0, 0, 1e-10 * peak,
                             "rig2 %s %s %s: history against the closed form (max error)", lbl,
                             dl, damp == 1 ? "damped" : damp ? "resonant pulse" : "undamped");
                    /* sampled against the independent Duhamel integral at a few steps */
                    for (size_t kk = 0; kk < res.n_steps; kk += res.n_steps / 7) {
                        double x, v;
                        duhamel(s.input, T, om, cu, p, res.time_s[kk], &x, &v);
                        tu_close(res.deflection_m[kk], x, 0, 1e-9 * peak,
                                 "rig2 %s %s: d(%g) against Duhamel", lbl, dl, res.time_s[kk]);
                    }
                    tu_close(res.steady_pitch_rad, 0, 0, 1e-12, "rig2 %s %s: no pitch", lbl, dl);
                    if (damp != 1) {
                        double xst = p / (om * om), fT = om * T / (2 * PI);
                        if (in == 0) {
                            /* residual amplitude x_st r^2/|1 - r^2| |sin(pi f T)|, r = 1/(f T) */
                            double r2 = 1 / (fT * fT);
                            /* on the resonance (f T = 1): the limit pi x_st / 2 */
                            double vib = damp == 2 ? PI * xst / 2
                                                   : xst * r2 / fabs(1 - r2) * fabs(sin(PI * fT));
                            tu_close(res.vibratory_deflection_m[0], vib, 1e-8, 0,
                                     "rig2 sin^2 %s: vibratory (envelope) closed form", dl);
                            tu_close(res.vibratory_bound_m[0], vib, 1e-10, 0,
                                     "rig2 sin^2 %s: vibratory bound (one mode) closed form", dl);
                        } else {
                            double vib = xst * 2 * fabs(sin(om * T / 2)) / (om * T);
                            tu_close(res.steady_deflection_m[0], xst, 1e-12, 0,
                                     "rig2 ramp %s: steady = held quasi-static", dl);
                            /* (on the resonance the ramp leaves no vibration: 0) */
                            tu_close(res.vibratory_deflection_m[0], vib, 1e-8, 1e-10 * xst,
                                     "rig2 ramp %s: vibratory closed form", dl);
                            tu_close(res.vibratory_bound_m[0], vib, 1e-10, 1e-10 * xst,
                                     "rig2 ramp %s: vibratory bound closed form", dl);
                        }
                    }
                }
                iso_transient_result_free(&res);
                iso_transient_destroy(t);
                iso_model_destroy(m);
            }
}

/* ------------------------------------------------------------------------ */
/* Case 33 and its variants */

/* A bundled spec and its model (both created, to destroy, whatever the
 * outcome). */
static int load_case(const char *rel, iso_spec **sp, iso_model **m)
{
    *sp = iso_spec_create();
    *m = iso_model_create();
    return tu_check(iso_spec_load_file(*sp, tu_path(rel), NULL) == ISO_OK, "%s: %s", rel,
                    iso_spec_message(*sp)) &&
           tu_check(iso_model_build(*m, iso_spec_model_def(*sp)) == ISO_OK, "%s: %s", rel,
                    iso_model_message(*m));
}

static int load33(iso_spec **sp, iso_model **m) { return load_case("problems/kaman1968/case33.yaml", sp, m); }

/* A copy of d's elements for a test to change (the caller frees it). */
static iso_element *elements_copy(const iso_model_def *d)
{
    iso_element *el = malloc(d->n_elements * sizeof *el);
    if (el) memcpy(el, d->elements, d->n_elements * sizeof *el);
    return el;
}

/* m rebuilt from d with the elements el (a changed elements_copy). */
static int rebuild(iso_model *m, const iso_model_def *d, const iso_element *el, const char *what)
{
    iso_model_def dd = *d;
    dd.elements = el;
    return tu_check(iso_model_build(m, &dd) == ISO_OK, "%s: builds: %s", what, iso_model_message(m));
}

static iso_status run(iso_transient *t, const iso_model *m, const iso_case *c,
                      const iso_transient_settings *s, iso_transient_result *r, const char *what)
{
    iso_status st = iso_transient_run(t, m, c, s, r);
    tu_check(st == ISO_OK, "%s: %s", what, iso_transient_message(t));
    return st;
}

/* Published, USAAVLABS TR 68-46, case 33 (the case 1 isolators), 1/2 sin^2
 * pulse of T = 0.6 s. */
static void test_case33(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load33(&sp, &m)) goto out;
    const iso_case *c = iso_spec_case(sp);
    iso_transient *t = iso_transient_create();
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    iso_transient_result r3, rm, rz;
    s.load_factor_g = 3.0;
    if (run(t, m, c, &s, &r3, "case 33 +3 g") != ISO_OK) goto out;
    s.load_factor_g = -0.5;
    if (run(t, m, c, &s, &rm, "case 33 -0.5 g") != ISO_OK) goto out;
    s.load_factor_g = 3.0;
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    if (run(t, m, c, &s, &rz, "case 33 +3 g z/pitch") != ISO_OK) goto out;
    tu_check(r3.method == ISO_TRANSIENT_MODAL, "case 33: undamped, modal");
    tu_close(r3.gross_weight_n, 2000 * 4.4482216152605, 1e-4, 0, "case 33: GW = 2000 lbf");
    const iso_element *eg = iso_model_element(m, r3.governing);
    tu_check(eg && fabs(eg->dir[2]) == 1, "case 33: governing element is a vertical bar (%s)",
             eg ? eg->name : "?");
    tu_check(r3.governing == 0, "case 33: four tied vertical bars, the first governs (%zu)",
             r3.governing);
    /* The vertical mode, and f T in the 6-14 range the phase argument needs. */
    double fz = rz.lowest_hz, fT = fz * 0.6;
    tu_check(fT > 6 && fT < 14, "case 33: f T = %g in (6, 14)", fT);
    /* Tolerances: steady 0.2 % (observed +0.07 %); vibratory 3 % (observed
     * +2.3 %, within 0.6 % of f: d ln(vib)/d ln f = 4.4 here; docs/transient.md). */
    printf("case 33 +3.0 g: steady %.6f in (published 0.137760), vibratory %.6f in (0.002380); "
           "bound %.6f in; f_z = %.4f Hz, f T = %.3f\n",
           r3.steady_m / IN, r3.vibratory_m / IN, r3.vibratory_bound_m[r3.governing] / IN, fz,
           fT);
    printf("case 33 -0.5 g: steady %.6f in (published -0.022968), vibratory %.6f in "
           "(0.000399)\n",
           rm.steady_m / IN, rm.vibratory_m / IN);
    tu_close(r3.steady_m / IN, 0.137760, 2e-3, 0, "case 33 +3 g: steady deflection (in)");
    tu_close(r3.vibratory_m / IN, 0.002380, 3e-2, 0, "case 33 +3 g: vibratory deflection (in)");
    tu_close(rm.steady_m / IN, -0.022968, 2e-3, 0, "case 33 -0.5 g: steady deflection (in)");
    tu_close(rm.vibratory_m / IN, 0.000399, 3e-2, 0, "case 33 -0.5 g: vibratory deflection (in)");
    tu_check(rm.steady_m < 0 && r3.steady_m > 0,
             "case 33: +3 g extends the isolators (d > 0), -0.5 g compresses them (%g, %g)",
             r3.steady_m, rm.steady_m);
    /* Linearity in n. */
    tu_close(rm.steady_m, -r3.steady_m / 6, 1e-12, 0, "case 33: steady(-0.5 g) = -steady(3 g)/6");
    tu_close(rm.vibratory_m, r3.vibratory_m / 6, 1e-9, 0,
             "case 33: vibratory(-0.5 g) = vibratory(3 g)/6");
    for (size_t k = 0; k < r3.n_steps; k += 97)
        tu_close(rm.deflection_m[k], -r3.deflection_m[k] / 6, 1e-12, 1e-18,
                 "case 33: history linear in n at step %zu", k);
    /* The vertical load on the symmetry axis: the DOF set cannot change it. */
    tu_close(rz.steady_m, r3.steady_m, 1e-9, 0, "case 33: z/pitch steady = all-DOF steady");
    tu_close(rz.vibratory_m, r3.vibratory_m, 1e-7, 0,
             "case 33: z/pitch vibratory = all-DOF vibratory");
    tu_close(r3.steady_pitch_rad, 0, 0, 1e-12, "case 33: no relative pitch");
    tu_check(r3.vibratory_bound_m[r3.governing] >= r3.vibratory_m * (1 - 1e-12),
             "case 33: the modal bound is at least the envelope (%g >= %g)",
             r3.vibratory_bound_m[r3.governing], r3.vibratory_m);
    /* Sensitivity of the vibratory value to f (docs/transient.md): one mode,
     * A ~ r^2/(1 - r^2) |sin(pi f T)|, so d ln A / d ln f = pi f T cot(pi f T) - 2/(1 - r^2). */
    {
        double r2 = 1 / (fT * fT);
        double sens = PI * fT / tan(PI * fT) - 2 / (1 - r2);
        printf("case 33: d ln(vibratory) / d ln f = %.3f: the 2.3 %% gap is %.2f %% of f\n", sens,
               100 * log(0.002380 / (r3.vibratory_m / IN)) / sens);
        tu_check(sens > 3 && sens < 6, "case 33: vibratory sensitivity %g", sens);
    }
    /* Observation, not an assertion (docs/transient.md): a fixed-step
     * average-acceleration run at dt = 2.5 ms lands on the table. */
    {
        iso_transient_settings sf = s;
        sf.method = ISO_TRANSIENT_NEWMARK;
        sf.fixed_dt_s = 0.0025;
        iso_transient_result a, b;
        sf.load_factor_g = 3.0;
        iso_status s1 = run(t, m, c, &sf, &a, "case 33 Newmark dt 2.5 ms");
        sf.load_factor_g = -0.5;
        iso_status s2 = run(t, m, c, &sf, &b, "case 33 Newmark dt 2.5 ms, -0.5 g");
        if (s1 == ISO_OK && s2 == ISO_OK) {
            tu_close(a.dt_s, 0.0025, 1e-12, 0, "fixed_dt_s sets the step");
            printf("case 33, Newmark at a fixed dt = 2.5 ms (observation): +3 g %.6f / %.6f in, "
                   "-0.5 g %.6f / %.6f in\n",
                   a.steady_m / IN, a.vibratory_m / IN, b.steady_m / IN, b.vibratory_m / IN);
        }
        iso_transient_result_free(&a);
        iso_transient_result_free(&b);
    }
    /* Z/pitch for vertical elements is the row/column selection of M and of K
     * without the in-plane members: check on case 33 against a model built
     * without its longitudinal springs. */
    {
        const double *Mr, *Kr;
        size_t nr = iso_transient_system(t, &Mr, &Kr, NULL, NULL, NULL);
        const iso_model_def *d = iso_spec_model_def(sp);
        iso_element *el = malloc(d->n_elements * sizeof *el);
        size_t ne = 0;
        for (size_t i = 0; i < d->n_elements; i++)
            if (d->elements[i].kind != ISO_ELEMENT_SPRING) el[ne++] = d->elements[i];
        iso_model_def d2 = *d;
        d2.elements = el;
        d2.n_elements = ne;
        for (size_t i = 0; i < ne; i++) el[i].shares_mass_with = -1;
        iso_model *m2 = iso_model_create();
        iso_model_build(m2, &d2);
        const double *M = iso_model_mass_matrix(m2), *K = iso_model_stiffness_matrix(m2);
        size_t N = iso_model_ndof(m2);
        size_t sel[4] = {ISO_Z, ISO_PITCH, 6 + ISO_Z, 6 + ISO_PITCH};
        double em = 0, ek = 0, sm = 0, sk = 0;
        if (tu_check(nr == 4 && N == 12, "z/pitch size %zu, full %zu", nr, N)) {
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++) {
                    em = fmax(em, fabs(Mr[a + 4 * b] - M[sel[a] + N * sel[b]]));
                    ek = fmax(ek, fabs(Kr[a + 4 * b] - K[sel[a] + N * sel[b]]));
                    sm = fmax(sm, fabs(M[sel[a] + N * sel[b]]));
                    sk = fmax(sk, fabs(K[sel[a] + N * sel[b]]));
                }
            tu_close(em, 0, 0, 1e-13 * sm, "z/pitch M = selected rows/columns of M");
            tu_close(ek, 0, 0, 1e-13 * sk,
                     "z/pitch K = selected rows/columns of K without the longitudinal springs");
        }
        /* Without its longitudinal springs the full model has a mechanism (x),
         * the z/pitch model does not need them. */
        iso_transient_result rr;
        iso_transient_settings s2 = s;
        s2.dofs = ISO_TRANSIENT_DOF_ALL;
        iso_status st = iso_transient_run(t, m2, c, &s2, &rr);
        tu_check(st == ISO_ERR_SINGULAR, "no longitudinal springs, all DOF: mechanism (%d: %s)",
                 (int)st, iso_transient_message(t));
        iso_transient_result_free(&rr);
        s2.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
        st = iso_transient_run(t, m2, c, &s2, &rr);
        if (tu_check(st == ISO_OK, "no longitudinal springs, z/pitch: %s",
                     iso_transient_message(t)))
            tu_close(rr.steady_m, rz.steady_m, 1e-12, 0,
                     "z/pitch: the longitudinal springs do not enter");
        iso_transient_result_free(&rr);
        iso_model_destroy(m2);
        free(el);
    }
    iso_transient_result_free(&r3);
    iso_transient_result_free(&rm);
    iso_transient_result_free(&rz);
    iso_transient_destroy(t);
out:
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* ------------------------------------------------------------------------ */
/* Energy, convergence, modal against Newmark */

/* A case 33 variant with a pitch-exciting hub offset and the given damping
 * per element (c_i = alpha k_i: proportional; or a damper on one bar only). */
static iso_model *model33(const iso_spec *sp, double alpha, double lone_c, double hub_x)
{
    const iso_model_def *d = iso_spec_model_def(sp);
    iso_element *el = malloc(d->n_elements * sizeof *el);
    memcpy(el, d->elements, d->n_elements * sizeof *el);
    for (size_t i = 0; i < d->n_elements; i++) el[i].c = alpha * el[i].k;
    el[0].c += lone_c;
    iso_model_def d2 = *d;
    d2.elements = el;
    d2.hub[0] += hub_x;
    iso_model *m = iso_model_create();
    iso_status st = iso_model_build(m, &d2);
    free(el);
    if (st != ISO_OK) {
        iso_model_destroy(m);
        return NULL;
    }
    return m;
}

static double max_err(const iso_transient_result *a, const iso_transient_result *b, double *peak)
{
    double e = 0, p = 0;
    size_t n = a->n_steps < b->n_steps ? a->n_steps : b->n_steps;
    for (size_t i = 0; i < a->n_elements; i++)
        for (size_t k = 0; k < n; k++) {
            e = fmax(e, fabs(a->deflection_m[i * a->n_steps + k] - b->deflection_m[i * b->n_steps + k]));
            p = fmax(p, fabs(b->deflection_m[i * b->n_steps + k]));
        }
    if (peak) *peak = p;
    return e;
}

static void test_energy_convergence(void)
{
    iso_spec *sp;
    iso_model *m0;
    if (!load33(&sp, &m0)) goto out0;
    const iso_case *c = iso_spec_case(sp);
    iso_transient *t = iso_transient_create();
    iso_model *mu = model33(sp, 0, 0, 0.4);       /* undamped, pitch excited */
    iso_model *mp = model33(sp, 2e-4, 0, 0.4);    /* proportional */
    iso_model *mn = model33(sp, 0, 3e4, 0.4);     /* one damper: not proportional */
    if (!tu_check(mu && mp && mn, "case 33 variants build")) goto out;
    for (int in = 0; in < 2; in++)
        for (int dofs = 0; dofs < 2; dofs++) {
            const char *lbl = in ? "ramp" : "sin^2", *dl = dofs ? "z/pitch" : "all DOF";
            iso_transient_settings s;
            iso_transient_settings_default(&s);
            s.input = (iso_transient_input)in;
            s.dofs = (iso_transient_dofs)dofs;
            s.load_factor_g = 3;
            s.duration_s = 0.3;
            s.sim_time_s = 0.8;
            /* Energy: Newmark's discrete balance holds at every step. */
            const iso_model *ms[2] = {mu, mn};
            for (int w = 0; w < 2; w++) {
                iso_transient_result r;
                s.method = ISO_TRANSIENT_NEWMARK;
                if (run(t, ms[w], c, &s, &r, "newmark energy") == ISO_OK) {
                    double worst = 0, big = 0;
                    for (size_t k = 0; k < r.n_steps; k++) {
                        double e = r.kinetic_j[k] + r.strain_j[k] + r.dissipated_j[k];
                        worst = fmax(worst, fabs(r.work_j[k] - e));
                        big = fmax(big, fabs(r.work_j[k]));
                    }
                    tu_close(worst, 0, 0, 1e-10 * big,
                             "%s %s %s Newmark: work = kinetic + strain + dissipated at every "
                             "step",
                             lbl, dl, w ? "damped" : "undamped");
                    if (w) tu_check(r.dissipated_j[r.n_steps - 1] > 0, "damped: dissipates");
                }
                iso_transient_result_free(&r);
            }
            /* Modal: exact states, the work by the same trapezoid: O(dt^2). */
            double err[2];
            for (int h = 0; h < 2; h++) {
                iso_transient_result r;
                s.method = ISO_TRANSIENT_MODAL;
                s.steps_per_period = h ? 40 : 20;
                err[h] = NAN;
                if (run(t, mu, c, &s, &r, "modal energy") == ISO_OK) {
                    double worst = 0, big = 0;
                    for (size_t k = 0; k < r.n_steps; k++) {
                        double e = r.kinetic_j[k] + r.strain_j[k];
                        worst = fmax(worst, fabs(r.work_j[k] - e));
                        big = fmax(big, fabs(r.work_j[k]));
                    }
                    err[h] = worst / big;
                }
                iso_transient_result_free(&r);
            }
            s.steps_per_period = 20;
            tu_close(err[0], 0, 0, 1e-3, "%s %s modal: work quadrature vs energy (20 steps)",
                     lbl, dl);
            printf("%s %s modal: |work - energy| / work = %.3g (20 steps/period), %.3g (40)\n",
                   lbl, dl, err[0], err[1]);
            if (err[0] > 1e-12)
                tu_check(err[0] / err[1] > 3 && err[0] / err[1] < 5,
                         "%s %s modal: work quadrature second order (ratio %g)", lbl, dl,
                         err[0] / err[1]);

            /* Newmark converges to the exact modal history at second order. */
            double e[3];
            int spp[3] = {20, 40, 80};
            for (int h = 0; h < 3; h++) {
                iso_transient_result a, b;
                s.steps_per_period = spp[h];
                s.method = ISO_TRANSIENT_NEWMARK;
                iso_status s1 = run(t, mu, c, &s, &a, "newmark");
                s.method = ISO_TRANSIENT_MODAL;
                iso_status s2 = run(t, mu, c, &s, &b, "modal");
                e[h] = (s1 == ISO_OK && s2 == ISO_OK) ? max_err(&a, &b, NULL) : NAN;
                iso_transient_result_free(&a);
                iso_transient_result_free(&b);
            }
            printf("%s %s Newmark error %.3g, %.3g, %.3g m at 20, 40, 80 steps/period: ratios "
                   "%.3f, %.3f\n",
                   lbl, dl, e[0], e[1], e[2], e[0] / e[1], e[1] / e[2]);
            tu_check(e[0] / e[1] > 3.5 && e[0] / e[1] < 4.5 && e[1] / e[2] > 3.5 &&
                         e[1] / e[2] < 4.5,
                     "%s %s Newmark second order: ratios %g %g", lbl, dl, e[0] / e[1],
                     e[1] / e[2]);
            /* Modal against Newmark, fine steps: undamped and proportional. */
            const iso_model *mm[2] = {mu, mp};
            for (int w = 0; w < 2; w++) {
                iso_transient_result a, b;
                s.steps_per_period = 400;
                s.method = ISO_TRANSIENT_NEWMARK;
                iso_status s1 = run(t, mm[w], c, &s, &a, "newmark fine");
                s.method = ISO_TRANSIENT_AUTO;
                iso_status s2 = run(t, mm[w], c, &s, &b, "auto fine");
                if (s1 == ISO_OK && s2 == ISO_OK) {
                    double pk, er = max_err(&a, &b, &pk);
                    tu_check(b.method == ISO_TRANSIENT_MODAL, "%s: auto picks modal", dl);
                    tu_close(er, 0, 0, 1e-4 * pk, "%s %s %s: modal vs Newmark (400 steps)", lbl,
                             dl, w ? "proportional" : "undamped");
                    tu_close(a.steady_m, b.steady_m, 1e-4, 0, "%s %s: steady modal vs Newmark",
                             lbl, dl);
                    tu_close(a.vibratory_m, b.vibratory_m, 2e-3, 0,
                             "%s %s: vibratory modal vs Newmark", lbl, dl);
                    tu_close(a.steady_pitch_rad, b.steady_pitch_rad, 1e-3, 0,
                             "%s %s: pitch modal vs Newmark", lbl, dl);
                    tu_check(fabs(b.steady_pitch_rad) > 1e-6, "%s %s: the offset hub pitches",
                             lbl, dl);
                }
                iso_transient_result_free(&a);
                iso_transient_result_free(&b);
            }
            s.steps_per_period = 20;
            /* Non-proportional damping: auto takes Newmark, modal refuses. */
            {
                iso_transient_result a;
                s.method = ISO_TRANSIENT_AUTO;
                if (run(t, mn, c, &s, &a, "auto non-proportional") == ISO_OK)
                    tu_check(a.method == ISO_TRANSIENT_NEWMARK, "%s: auto picks Newmark", dl);
                iso_transient_result_free(&a);
                s.method = ISO_TRANSIENT_MODAL;
                iso_status st = iso_transient_run(t, mn, c, &s, &a);
                tu_check(st == ISO_ERR_UNSUPPORTED, "%s: modal refuses non-proportional (%d)",
                         dl, (int)st);
                iso_transient_result_free(&a);
            }
        }
out:
    iso_model_destroy(mu);
    iso_model_destroy(mp);
    iso_model_destroy(mn);
    iso_transient_destroy(t);
out0:
    iso_model_destroy(m0);
    iso_spec_destroy(sp);
}

/* Dual bars: case 33 with its vertical bars made dual-frequency bars (M3 on
 * K3 at l/r = lambda), so each adds a coordinate z3, kept by both DOF sets. */
static void test_dual_bar(void)
{
    iso_spec *sp;
    iso_model *m0;
    if (!load33(&sp, &m0)) goto out0;
    const iso_model_def *d = iso_spec_model_def(sp);
    iso_element *el = elements_copy(d);
    size_t nd = 0;
    for (size_t i = 0; i < d->n_elements; i++)
        if (el[i].kind == ISO_ELEMENT_BAR && fabs(el[i].dir[2]) > 0.5) {
            el[i].kind = ISO_ELEMENT_DUAL_BAR;
            el[i].m3 = 2 * el[i].mass;
            el[i].k3 = 0.05 * el[i].k;
            el[i].lambda = 0.5;
            nd++;
        }
    iso_model_def d2 = *d;
    d2.elements = el;
    iso_model *m = iso_model_create();
    iso_transient *t = iso_transient_create();
    if (tu_check(iso_model_build(m, &d2) == ISO_OK, "dual-bar case 33: %s", iso_model_message(m))) {
        iso_transient_settings s;
        iso_transient_settings_default(&s);
        s.load_factor_g = 3;
        s.sim_time_s = 1.2;
        iso_transient_result ra, rz, rn;
        iso_status s1 = run(t, m, iso_spec_case(sp), &s, &ra, "dual all DOF");
        s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
        iso_status s2 = run(t, m, iso_spec_case(sp), &s, &rz, "dual z/pitch");
        iso_transient_result rf;
        s.steps_per_period = 400;
        iso_status s4 = run(t, m, iso_spec_case(sp), &s, &rf, "dual z/pitch modal, 400 steps");
        s.method = ISO_TRANSIENT_NEWMARK;
        iso_status s3 = run(t, m, iso_spec_case(sp), &s, &rn, "dual z/pitch Newmark");
        if (s1 == ISO_OK && s2 == ISO_OK && s3 == ISO_OK && s4 == ISO_OK) {
            tu_check(ra.ndof == 12 + nd && rz.ndof == 4 + nd, "dual: %zu and %zu DOF", ra.ndof,
                     rz.ndof);
            tu_close(rz.steady_m, ra.steady_m, 1e-9, 0, "dual: z/pitch steady = all DOF");
            /* several modes ring with beats of nearly equal height: the
             * candidates refined make the figure independent of the grid */
            tu_close(rz.vibratory_m, ra.vibratory_m, 1e-9, 0, "dual: z/pitch vibratory = all DOF");
            tu_close(rf.vibratory_m, rz.vibratory_m, 1e-9, 0,
                     "dual: vibratory at 400 steps/period = at 20 (grid-independent)");
            tu_close(rf.steady_m, rz.steady_m, 1e-12, 0,
                     "dual: steady at 400 steps/period = at 20 (grid-independent)");
            double pk, er = max_err(&rn, &rf, &pk);
            tu_close(er, 0, 0, 1e-4 * pk, "dual: modal vs Newmark (400 steps)");
            tu_check(fabs(ra.steady_m - 0.137859 * IN) > 1e-4 * IN,
                     "dual: the absorber changes the response (%g in)", ra.steady_m / IN);
        }
        iso_transient_result_free(&ra);
        iso_transient_result_free(&rz);
        iso_transient_result_free(&rn);
        iso_transient_result_free(&rf);
    }
    iso_transient_destroy(t);
    iso_model_destroy(m);
    free(el);
out0:
    iso_model_destroy(m0);
    iso_spec_destroy(sp);
}

/* ------------------------------------------------------------------------ */
/* Settings, step rule, reuse, out of memory */

static void test_settings_and_api(void)
{
    iso_transient_settings s, b;
    iso_transient_settings_default(&s);
    char msg[256];
    tu_check(iso_transient_settings_validate(&s, msg, sizeof msg) == ISO_OK, "defaults: %s",
             msg);
    tu_check(s.steps_per_period == 20 && s.free_min_s == 0.5 && s.free_periods == 5,
             "defaults: 20 steps/period, T + max(0.5 s, 5 periods)");
    tu_check(s.travel_free_eig_tol == 1e-10 && s.travel_free_load_tol == 1e-8,
             "defaults: the travel check's free-motion cut 1e-10, free-load tolerance 1e-8 (%g, %g)",
             s.travel_free_eig_tol, s.travel_free_load_tol);
    b = s;
    b.duration_s = 0;
    tu_check(iso_transient_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "duration_s"),
             "duration 0 refused: %s", msg);
    b = s;
    b.steps_per_period = 1;
    tu_check(iso_transient_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "steps_per_period"),
             "1 step per period refused: %s", msg);
    b = s;
    b.sim_time_s = 0.3;
    tu_check(iso_transient_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "sim_time_s"),
             "sim time shorter than T refused: %s", msg);
    b = s;
    b.load_factor_g = NAN;
    tu_check(iso_transient_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "load_factor_g"),
             "NaN load factor refused: %s", msg);
    b = s;
    b.input = (iso_transient_input)7;
    tu_check(iso_transient_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID,
             "unknown input refused");

    iso_spec *sp;
    iso_model *m;
    if (!load33(&sp, &m)) goto out;
    const iso_case *c = iso_spec_case(sp);
    iso_transient *t = iso_transient_create();
    iso_transient_result r1, r2, r3;
    /* Step rule and the simulated-time rule. */
    if (run(t, m, c, &s, &r1, "defaults") == ISO_OK) {
        double Pmin = 1 / r1.highest_hz, Plo = 1 / r1.lowest_hz;
        tu_check(r1.dt_s <= Pmin / 20 * (1 + 1e-12) && r1.dt_s > Pmin / 21,
                 "dt %g within one step of P_min/20 = %g", r1.dt_s, Pmin / 20);
        tu_close(r1.pulse_steps * r1.dt_s, 0.6, 1e-14, 0, "t = T is a step");
        double tend = 0.6 + fmax(0.5, 5 * Plo);
        tu_check(r1.sim_time_s >= tend - 1e-12 && r1.sim_time_s < tend + r1.dt_s,
                 "simulated time %g covers T + max(0.5 s, 5 periods) = %g", r1.sim_time_s, tend);
        tu_close(r1.time_s[r1.n_steps - 1], r1.sim_time_s, 1e-12, 0, "last sample");
    }
    /* Reuse: the same run twice on one handle; histories off gives the same figures. */
    if (run(t, m, c, &s, &r2, "again") == ISO_OK && r1.n_steps)
        tu_check(!memcmp(r1.deflection_m, r2.deflection_m,
                         r1.n_elements * r1.n_steps * sizeof(double)),
                 "a second run on the same handle is identical");
    b = s;
    b.histories = 0;
    if (run(t, m, c, &b, &r3, "no histories") == ISO_OK) {
        tu_check(r3.time_s == NULL && r3.deflection_m == NULL, "histories off: none stored");
        tu_check(r3.steady_m == r1.steady_m && r3.vibratory_m == r1.vibratory_m,
                 "histories off: same figures");
    }
    iso_transient_result_free(&r1);
    iso_transient_result_free(&r2);
    iso_transient_result_free(&r3);
    /* Too many steps. */
    b = s;
    b.max_steps = 1000;
    tu_check(iso_transient_run(t, m, c, &b, &r1) == ISO_ERR_INVALID &&
                 strstr(iso_transient_message(t), "max_steps"),
             "max_steps refused: %s", iso_transient_message(t));
    iso_transient_result_free(&r1);
    /* Bad arguments. */
    tu_check(iso_transient_run(t, NULL, c, &s, &r1) == ISO_ERR_INVALID, "NULL model");
    iso_transient_result_free(&r1);
    iso_case c0 = *c;
    c0.gravity = 0;
    tu_check(iso_transient_run(t, m, &c0, &s, &r1) == ISO_ERR_INVALID, "zero gravity");
    iso_transient_result_free(&r1);
    tu_check(iso_transient_run(NULL, m, c, &s, &r1) == ISO_ERR_INVALID, "NULL handle");
    /* Every allocation failure is ISO_ERR_NOMEM "out of memory". */
    {
        int nomem_ok = 1, reached_ok = 0;
        for (long k = 0; k < 200 && !reached_ok; k++) {
            iso_alloc_fail_after(k);
            iso_transient *t2 = iso_transient_create();
            iso_status st = ISO_ERR_NOMEM;
            if (t2) st = iso_transient_run(t2, m, c, &s, &r1);
            iso_alloc_fail_after(-1);
            if (st == ISO_OK)
                reached_ok = 1;
            else if (st != ISO_ERR_NOMEM ||
                     (t2 && strcmp(iso_transient_message(t2), "out of memory")))
                nomem_ok = 0;
            iso_transient_result_free(&r1);
            iso_transient_destroy(t2);
        }
        tu_check(nomem_ok && reached_ok, "allocation failures give ISO_ERR_NOMEM \"out of memory\"");
    }
    iso_transient_destroy(t);
    iso_transient_destroy(NULL);
    iso_transient_result_free(NULL);
out:
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* ------------------------------------------------------------------------ */
/* The travel check and the transient reports (isotune transient) */

static double json_num(json_object *o, const char *key)
{
    json_object *v;
    return json_object_object_get_ex(o, key, &v) && v ? json_object_get_double(v) : NAN;
}

static void test_travel_and_reports(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load33(&sp, &m)) goto out;
    const iso_case *c = iso_spec_case(sp);
    iso_transient *t = iso_transient_create();
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    iso_transient_result r3, r1;
    memset(&r1, 0, sizeof r1);
    s.load_factor_g = 3.0;
    if (run(t, m, c, &s, &r3, "case 33 +3 g z/pitch") != ISO_OK) goto out3;
    s.load_factor_g = 1.0;
    if (run(t, m, c, &s, &r1, "case 33 +1 g z/pitch") != ISO_OK) goto out3;
    iso_solution sol;
    char msg[256];
    if (!tu_check(iso_solve(m, c, NULL, &sol, msg, sizeof msg) == ISO_OK, "solve: %s", msg))
        goto out3;
    iso_travel_check a, b;
    size_t g = r3.governing;
    tu_check(iso_transient_travel(m, c, &r3, g, 0.1 * IN, NULL, &a) == ISO_OK &&
                 iso_transient_travel(m, c, &r1, g, 0.2 * IN, NULL, &b) == ISO_OK,
             "travel check runs");
    /* The stated load factors do not depend on the run's: linear in n. */
    tu_close(a.gust_up_m, r3.steady_deflection_m[g], 1e-15, 0, "gust +3 g = the run at 3 g");
    tu_close(b.gust_up_m, a.gust_up_m, 1e-12, 0, "gust +3 g from a 1 g run = from a 3 g run");
    tu_close(b.gust_down_m, -a.gust_up_m / 6, 1e-12, 0, "gust -0.5 g = -1/6 of +3 g");
    tu_close(a.static_1g_m, sol.static_deflection_m, 1e-15, 0,
             "static 1 g = the solution's static deflection (vertical bar)");
    tu_close(a.envelope_m, 2 * sol.static_deflection_m, 1e-15, 0, "0-2 g envelope: 2 x static");
    tu_close(a.required_m, fmax(fabs(a.envelope_m), fabs(a.gust_up_m)), 1e-15, 0,
             "required: the largest of the three");
    printf("case 33 travel: static %.6f in, 2 g %.6f in, +3 g %.6f in, -0.5 g %.6f in\n",
           a.static_1g_m / IN, a.envelope_m / IN, a.gust_up_m / IN, a.gust_down_m / IN);
    tu_check(a.bottoms == 1 && a.margin_m < 0, "0.1 in allowed: bottoms (margin %g in)",
             a.margin_m / IN);
    tu_check(b.bottoms == 0 && b.margin_m > 0, "0.2 in allowed: clear (margin %g in)",
             b.margin_m / IN);
    iso_travel_check z;
    tu_check(iso_transient_travel(m, c, &r3, g, 0, NULL, &z) == ISO_OK && z.bottoms == -1 &&
                 isnan(z.margin_m),
             "no allowed travel: no status");
    tu_check(iso_transient_travel(m, c, &r3, r3.n_elements, 0, NULL, &z) == ISO_ERR_INVALID,
             "element out of range refused");
    /* The JSON report carries the library's figures exactly (shortest
     * round-trip numbers). */
    FILE *f = tmpfile();
    if (tu_check(f != NULL, "tmpfile")) {
        tu_check(iso_report_transient_json(f, sp, m, &s, &r3, 0.1 * IN) == ISO_OK, "JSON report");
        long len = ftell(f);
        rewind(f);
        char *buf = malloc((size_t)len + 1);
        size_t got = buf ? fread(buf, 1, (size_t)len, f) : 0;
        json_object *o = NULL;
        if (buf) {
            buf[got] = 0;
            o = json_tokener_parse(buf);
        }
        if (tu_check(o != NULL, "JSON parses")) {
            tu_check(json_num(o, "steady_deflection_m") == r3.steady_m &&
                         json_num(o, "vibratory_deflection_m") == r3.vibratory_m,
                     "JSON steady/vibratory = the library's (%.17g %.17g)",
                     json_num(o, "steady_deflection_m"), json_num(o, "vibratory_deflection_m"));
            tu_check(json_num(o, "pitch_deg") == r3.steady_pitch_rad * 180 / ISO_PI, "JSON pitch_deg");
            json_object *isos, *x, *tc, *st;
            if (tu_check(json_object_object_get_ex(o, "isolators", &isos) &&
                             json_object_array_length(isos) == r3.n_elements,
                         "JSON isolators: one per element")) {
                x = json_object_array_get_idx(isos, g);
                tu_check(json_num(x, "travel_m") == r3.travel_m[g], "JSON travel_m");
                tu_check(json_object_object_get_ex(x, "travel_check", &tc) &&
                             json_object_object_get_ex(tc, "status", &st) && st &&
                             !strcmp(json_object_get_string(st), "bottoms") &&
                             json_num(tc, "margin_m") == a.margin_m,
                         "JSON travel_check: bottoms with the margin");
            }
            json_object_put(o);
        }
        free(buf);
        fclose(f);
    }
    /* CSV needs histories. */
    iso_transient_result nh;
    s.histories = 0;
    s.load_factor_g = 3;
    if (run(t, m, c, &s, &nh, "no histories") == ISO_OK) {
        FILE *g2 = tmpfile();
        if (g2) {
            tu_check(iso_report_transient_csv(g2, m, &nh) == ISO_ERR_INVALID,
                     "CSV without histories: ISO_ERR_INVALID");
            tu_check(iso_report_transient_text(g2, sp, m, &s, &nh, 0) == ISO_OK,
                     "text without histories: ok");
            fclose(g2);
        }
    }
    iso_transient_result_free(&nh);
    iso_solution_free(&sol);
out3:
    iso_transient_result_free(&r3);
    iso_transient_result_free(&r1);
    iso_transient_destroy(t);
out:
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* The sign of the relative pitch (docs/physics.md, "Axes"): a rotation
 * theta moves a point p by theta x p, so for two vertical (e = +z) isolators
 * i, j of the plane model d_i - d_j = -theta (x_i - x_j): positive theta is
 * nose (+x) down. Case 17 (offset upper cg, isolators at x = -1 and +3 ft
 * from it) under +3 g: the forward (+x) isolators extend more, so theta < 0
 * (the upper body nose up relative to the fuselage), at every sample. */
static void test_pitch_sign(void)
{
    iso_spec *sp;
    iso_model *m;
    iso_transient *t = iso_transient_create();
    iso_transient_result r;
    memset(&r, 0, sizeof r);
    if (!load_case("problems/kaman1968/case17.yaml", &sp, &m)) goto out;
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    s.load_factor_g = 3.0;
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    if (run(t, m, iso_spec_case(sp), &s, &r, "case 17 +3 g z/pitch") != ISO_OK) goto out;
    size_t fwd = SIZE_MAX, aft = SIZE_MAX;
    for (size_t i = 0; i < r.n_elements; i++) {
        const iso_element *e = iso_model_element(m, i);
        if (!r.in_model[i] || e->dir[2] != 1) continue;
        if (fwd == SIZE_MAX || e->point[0] > iso_model_element(m, fwd)->point[0]) fwd = i;
        if (aft == SIZE_MAX || e->point[0] < iso_model_element(m, aft)->point[0]) aft = i;
    }
    if (!tu_check(fwd != SIZE_MAX && aft != SIZE_MAX && fwd != aft, "case 17: a forward and an aft vertical isolator"))
        goto out;
    double dx = iso_model_element(m, fwd)->point[0] - iso_model_element(m, aft)->point[0];
    tu_close(dx, 4 * 0.3048, 1e-12, 0, "case 17: the isolators 4 ft apart");
    double worst = 0;
    for (size_t k = 0; k < r.n_steps; k++) {
        double th = -(r.deflection_m[fwd * r.n_steps + k] - r.deflection_m[aft * r.n_steps + k]) / dx;
        worst = fmax(worst, fabs(r.pitch_rad[k] - th));
    }
    tu_close(worst, 0, 0, 1e-12 * fabs(r.steady_pitch_rad), "case 17: pitch = -(d_fwd - d_aft)/(x_fwd - x_aft) at every sample");
    tu_check(r.steady_deflection_m[fwd] > r.steady_deflection_m[aft] && r.steady_pitch_rad < 0,
             "case 17 +3 g: the forward isolators extend more (%g > %g in) and the pitch is negative, nose up (%g deg)",
             r.steady_deflection_m[fwd] / IN, r.steady_deflection_m[aft] / IN, r.steady_pitch_rad * 180 / ISO_PI);
    /* The travel check's static share of each isolator: the lower body in
     * equilibrium under its weight, -sum_i k_i d_i gb_i = (0, 0, -m_F g, 0,
     * 0, 0) (K_FF = sum k gb gb^T), and split front to rear by the offset
     * (one delta_s for all did not resolve it). */
    {
        double F[6] = {0}, dmin = INFINITY, dmax = -INFINITY;
        const iso_case *c = iso_spec_case(sp);
        int ok = 1;
        for (size_t i = 0; i < r.n_elements && ok; i++) {
            const iso_element *e = iso_model_element(m, i);
            iso_travel_check tc;
            if (!r.in_model[i]) continue;
            ok = iso_transient_travel(m, c, &r, i, 0, NULL, &tc) == ISO_OK;
            double ga[6], gb[6];
            iso_element_rows(e, m->def.upper.cg, m->def.lower.cg, ga, gb);
            for (int k = 0; k < 6; k++) F[k] -= e->k * tc.static_1g_m * gb[k];
            if (e->dir[2] == 1) {
                dmin = fmin(dmin, tc.static_1g_m);
                dmax = fmax(dmax, tc.static_1g_m);
            }
        }
        double W = m->def.lower.mass * c->gravity, worst = 0;
        for (int k = 0; k < 6; k++) worst = fmax(worst, fabs(F[k] - (k == 2 ? -W : 0)));
        tu_check(ok, "case 17: travel checks run");
        tu_close(worst, 0, 0, 1e-12 * W, "case 17: the static shares hold the lower body's weight (force and moment)");
        tu_check(dmax > 1.2 * dmin, "case 17: the static shares differ front to rear (%.6f to %.6f in)", dmin / IN,
                 dmax / IN);
    }
out:
    iso_transient_result_free(&r);
    iso_transient_destroy(t);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

static iso_status run_text(const char *yaml, const iso_transient_settings *s, iso_transient_result *r,
                           const char *what)
{
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    iso_transient *t = iso_transient_create();
    iso_status st = ISO_ERR_INVALID;
    if (tu_check(yaml && iso_spec_load_string(sp, yaml, strlen(yaml), what, NULL) == ISO_OK, "%s: %s", what,
                 iso_spec_message(sp)) &&
        tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "%s: %s", what, iso_model_message(m)))
        st = run(t, m, iso_spec_case(sp), s, r, what);
    iso_transient_destroy(t);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    return st;
}

/* Structural damping in the time domain, C += K_I / omega_eq, with omega_eq
 * by default the mode carrying the largest share of the load's static
 * deflection: the DOF set does not move it.
 *  - Case 33 with eta 0.05 on its DAVIs: the all-DOF model's lowest elastic
 *    mode is the 11.95 Hz pitch mode, which a vertical load on the axis
 *    never moves; omega_eq is the vertical mode in both DOF sets, and the
 *    vibratory deflections agree (they differed by 0.9 % when omega_eq was
 *    the lowest mode); a given eta_omega is used as given.
 *  - bo105 with its lateral bar a dual bar: the plane model drops the bar
 *    and its absorber (a kept absorber was a decoupled 9.9 Hz oscillator
 *    that set omega_eq, the free time and the step), so it has 4 DOF and
 *    the same figures as with the lateral element a plain bar. */
static void test_eta_frequency(void)
{
    char *base = tu_read_file(tu_path("problems/kaman1968/case33.yaml"));
    char *e = tu_replace(base, "    j: 27\n", "    j: 27\n    eta: 0.05\n");
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    s.load_factor_g = 3.0;
    iso_transient_result ra, rz, rg;
    memset(&ra, 0, sizeof ra);
    memset(&rz, 0, sizeof rz);
    memset(&rg, 0, sizeof rg);
    s.dofs = ISO_TRANSIENT_DOF_ALL;
    iso_status s1 = run_text(e, &s, &ra, "case 33, eta 0.05, all DOF");
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    iso_status s2 = run_text(e, &s, &rz, "case 33, eta 0.05, z/pitch");
    s.eta_omega = 2 * ISO_PI * 20;
    iso_status s3 = run_text(e, &s, &rg, "case 33, eta 0.05, z/pitch, eta_omega 20 Hz");
    if (s1 == ISO_OK && s2 == ISO_OK && s3 == ISO_OK) {
        printf("case 33, eta 0.05: omega_eq %.4f Hz (all DOF, lowest elastic %.4f Hz) and %.4f Hz (z/pitch); "
               "vibratory %.7f / %.7f in\n", ra.eta_omega_rad_s / ISO_HZ, ra.lowest_hz, rz.eta_omega_rad_s / ISO_HZ,
               ra.vibratory_m / IN, rz.vibratory_m / IN);
        tu_check(ra.lowest_hz < 12.0, "case 33 all DOF: the lowest elastic mode (%g Hz) is the pitch mode",
                 ra.lowest_hz);
        tu_close(ra.eta_omega_rad_s, rz.eta_omega_rad_s, 1e-9, 0, "case 33: omega_eq the same in both DOF sets");
        tu_close(rz.eta_omega_rad_s / ISO_HZ, rz.lowest_hz, 1e-12, 0, "case 33 z/pitch: omega_eq the vertical mode");
        tu_close(ra.vibratory_m, rz.vibratory_m, 1e-3, 0, "case 33, eta 0.05: vibratory, all DOF vs z/pitch");
        tu_close(ra.steady_m, rz.steady_m, 1e-4, 0, "case 33, eta 0.05: steady, all DOF vs z/pitch");
        tu_close(rg.eta_omega_rad_s, 2 * ISO_PI * 20, 1e-15, 0, "case 33: eta_omega used as given");
        tu_check(fabs(rg.vibratory_m - rz.vibratory_m) > 1e-3 * rz.vibratory_m,
                 "case 33: eta_omega changes the damped response (%g vs %g)", rg.vibratory_m, rz.vibratory_m);
    }
    iso_transient_result_free(&ra);
    iso_transient_result_free(&rz);
    iso_transient_result_free(&rg);
    free(e);
    free(base);

    char *b0 = tu_read_file(tu_path("problems/iris/bo105.yaml"));
    char *b1 = tu_replace(b0, "  - type: bar\n    name: lateral", "  - type: dual_bar\n    name: lateral");
    char *b2 = tu_replace(b1, "    tune: 4/rev\n    eta: 0.03\npublished:",
                        "    eta: 0.03\n    lambda: 3\n    K3: \"60 lbf/in\"\n    weight3: \"6 lbf\"\n"
                        "    weight: \"18 lbf\"\npublished:");
    char *b3 = tu_replace(b0, "    tune: 4/rev\n    eta: 0.03\npublished:", "    eta: 0.03\n    weight: \"18 lbf\"\npublished:");
    iso_transient_result rd, rb;
    memset(&rd, 0, sizeof rd);
    memset(&rb, 0, sizeof rb);
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    s.load_factor_g = 3.0;
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    if (tu_check(b2 && b3, "bo105 variants built") &&
        run_text(b2, &s, &rd, "bo105, lateral dual bar, z/pitch") == ISO_OK &&
        run_text(b3, &s, &rb, "bo105, lateral plain bar, z/pitch") == ISO_OK) {
        tu_check(rd.ndof == 4 && rb.ndof == 4, "bo105 z/pitch: 4 DOF with the lateral dual bar dropped (%zu, %zu)",
                 rd.ndof, rb.ndof);
        tu_close(rd.lowest_hz, rb.lowest_hz, 1e-12, 0, "bo105 z/pitch: lowest elastic mode, dual vs plain lateral");
        tu_close(rd.vibratory_m, rb.vibratory_m, 1e-12, 0, "bo105 z/pitch: vibratory, dual vs plain lateral");
        tu_close(rd.steady_m, rb.steady_m, 1e-12, 0, "bo105 z/pitch: steady, dual vs plain lateral");
    }
    iso_transient_result_free(&rd);
    iso_transient_result_free(&rb);
    free(b0);
    free(b1);
    free(b2);
    free(b3);
}

/* Modal peaks between samples: case 17 (+3 g, 0.6 s), whose largest
 * free-vibration peak at DAVI-1 is 4 ms after T, in a lobe that straddles
 * t = T. The first and last samples of each range are always refined, so
 * the figures are the same from 5 steps per period up (they were 1.5 % low
 * at 5-10 steps per period: the edge sample had no parabola to rank it). */
static void test_edge_peaks(void)
{
    iso_spec *sp;
    iso_model *m;
    iso_transient *t = iso_transient_create();
    if (load_case("problems/kaman1968/case17.yaml", &sp, &m)) {
        static const double S[] = {400, 40, 20, 10, 5};
        double ref[2] = {0, 0};
        for (size_t k = 0; k < sizeof S / sizeof S[0]; k++) {
            iso_transient_settings s;
            iso_transient_settings_default(&s);
            s.duration_s = 0.6;
            s.load_factor_g = 3.0;
            s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
            s.method = ISO_TRANSIENT_MODAL;
            s.histories = 0;
            s.steps_per_period = S[k];
            iso_transient_result r;
            memset(&r, 0, sizeof r);
            if (run(t, m, iso_spec_case(sp), &s, &r, "case 17 modal") == ISO_OK) {
                double v = fabs(r.vibratory_deflection_m[0]), p = fabs(r.vibratory_pitch_rad);
                if (k == 0) {
                    ref[0] = v, ref[1] = p;
                    printf("case 17 modal, 400 steps per period: DAVI-1 vibratory %.8f in, pitch %.8f deg\n", v / IN,
                           p * 180 / ISO_PI);
                } else {
                    tu_close(v, ref[0], 1e-9, 0, "case 17 DAVI-1 vibratory at %g steps per period vs 400", S[k]);
                    tu_close(p, ref[1], 1e-9, 0, "case 17 vibratory pitch at %g steps per period vs 400", S[k]);
                }
            }
            iso_transient_result_free(&r);
        }
    }
    iso_transient_destroy(t);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* Settings at their limits: a tiny eta_omega over-damps every mode (the
 * free-vibration bound was NaN from a - wq = 0); eta_omega = inf and
 * max_steps past 1e9 (the histories' sizes wrapped) are refused. */
static void test_api_limits(void)
{
    char *base = tu_read_file(tu_path("problems/kaman1968/case33.yaml"));
    char *e = tu_replace(base, "    j: 27\n", "    j: 27\n    eta: 0.05\n");
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    s.load_factor_g = 3.0;
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    s.eta_omega = 1e-8;
    iso_transient_result r;
    memset(&r, 0, sizeof r);
    if (run_text(e, &s, &r, "case 33, eta 0.05, eta_omega 1e-8") == ISO_OK) {
        tu_check(r.method == ISO_TRANSIENT_MODAL, "over-damped: modal");
        for (size_t i = 0; i < r.n_elements; i++)
            if (r.in_model[i])
                tu_check(isfinite(r.vibratory_bound_m[i]) && r.vibratory_bound_m[i] >= fabs(r.vibratory_deflection_m[i]) &&
                             r.steady_deflection_m[i] >= 0,
                         "over-damped element %zu: bound %g >= vibratory %g, steady %g >= 0", i, r.vibratory_bound_m[i],
                         r.vibratory_deflection_m[i], r.steady_deflection_m[i]);
    }
    iso_transient_result_free(&r);
    char msg[256];
    s.eta_omega = INFINITY;
    tu_check(iso_transient_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID, "eta_omega inf refused");
    s.eta_omega = 0;
    s.max_steps = SIZE_MAX;
    tu_check(iso_transient_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID, "max_steps SIZE_MAX refused");
    free(e);
    free(base);
}

/* Modes below rigid_mode_tol that strain an isolator are elastic (strain_tol):
 * case 33's bars at j = 1e9 put the plane model's two elastic modes at 3e-13
 * of the highest eigenvalue, and the run counted them as rigid and refused a
 * "mechanism". By hand, each bar's relative motion then carries M j (1.9e9
 * kg, the bodies do not count beside it) on its spring K, so z and pitch
 * both have omega^2 = K / (M j). */
static void test_heavy_bars(void)
{
    iso_spec *sp;
    iso_model *m;
    iso_transient *t = iso_transient_create();
    iso_transient_result r;
    memset(&r, 0, sizeof r);
    if (!load33(&sp, &m)) goto out;
    const iso_model_def *d = iso_spec_model_def(sp);
    iso_element *el = elements_copy(d);
    double K = 0, M = 0;
    for (size_t i = 0; i < d->n_elements; i++)
        if (el[i].kind != ISO_ELEMENT_SPRING) {
            el[i].j = 1e9;
            K = el[i].k;
            M = el[i].mass;
        }
    rebuild(m, d, el, "heavy bars");
    free(el);
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    s.load_factor_g = 3.0;
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    s.histories = 0;
    tu_check(s.strain_tol == 1e-4, "strain_tol defaults to 1e-4 (%g)", s.strain_tol);
    if (run(t, m, iso_spec_case(sp), &s, &r, "heavy bars, z/pitch") != ISO_OK) goto out;
    double f0 = sqrt(K / (M * 1e9)) / (2 * PI);
    tu_check(r.n_rigid == 2, "heavy bars: 2 rigid modes (%zu)", r.n_rigid);
    tu_close(r.lowest_hz, f0, 1e-5, 0, "heavy bars: the lowest elastic mode at sqrt(K/(M j))");
    tu_close(r.highest_hz, f0, 1e-5, 0, "heavy bars: the highest elastic mode at sqrt(K/(M j))");
    iso_transient_result_free(&r);
    s.strain_tol = 1;
    tu_check(iso_transient_run(t, m, iso_spec_case(sp), &s, &r) == ISO_ERR_INVALID &&
                 strstr(iso_transient_message(t), "strain_tol") != NULL,
             "strain_tol = 1 refused: %s", iso_transient_message(t));
out:
    iso_transient_result_free(&r);
    iso_transient_destroy(t);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* The same in all DOF: case 33's longitudinal springs made a near-rigid
 * link (7.3e14 N/m) put the vertical and pitch modes at 2e-10 of the
 * highest eigenvalue, and the run refused them as a mechanism. Once Kx is
 * this stiff the vertical response hardly depends on it: the steady and
 * vibratory deflections equal those with Kx = 7.3e11 N/m (within
 * rigid_mode_tol's spread), to 1e-6 and 1e-5. The reference link is not
 * quite rigid: it moves the modes by about K / Kx = 2e-6, and the
 * vibratory residual, which goes as sin(pi f T), by as much. */
static void test_stiff_link(void)
{
    iso_spec *sp;
    iso_model *m;
    iso_transient *t = iso_transient_create();
    iso_transient_result r[2];
    memset(r, 0, sizeof r);
    iso_element *el = NULL;
    if (!load33(&sp, &m)) goto out;
    const iso_model_def *d = iso_spec_model_def(sp);
    el = elements_copy(d);
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.6;
    s.load_factor_g = 3.0;
    s.histories = 0;
    s.method = ISO_TRANSIENT_MODAL;
    s.fixed_dt_s = 0.6 / 200; /* the same steps whatever the x modes' frequency */
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < d->n_elements; i++)
            if (el[i].kind == ISO_ELEMENT_SPRING && fabs(el[i].dir[0]) > 0.5) el[i].k = pass ? 7.3e14 : 7.3e11;
        rebuild(m, d, el, "stiff link");
        if (run(t, m, iso_spec_case(sp), &s, &r[pass], pass ? "Kx 7.3e14 N/m" : "Kx 7.3e11 N/m") != ISO_OK)
            goto out;
    }
    tu_check(r[1].n_rigid == 6, "stiff link: 6 rigid modes (%zu)", r[1].n_rigid);
    for (size_t i = 0; i < r[0].n_elements; i++) {
        if (fabs(iso_model_element(m, i)->dir[2]) < 0.5) continue;
        tu_close(r[1].steady_deflection_m[i], r[0].steady_deflection_m[i], 1e-6, 0,
                 "stiff link: element %zu steady deflection as with Kx 7.3e11", i);
        tu_close(r[1].vibratory_deflection_m[i], r[0].vibratory_deflection_m[i], 1e-5, 0,
                 "stiff link: element %zu vibratory deflection as with Kx 7.3e11", i);
    }
out:
    free(el);
    iso_transient_result_free(&r[0]);
    iso_transient_result_free(&r[1]);
    iso_transient_destroy(t);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* The travel check's gusts take the sign of the run's largest excursion.
 * Case 17 (offset cg), all DOF, a 0.02 s pulse (shorter than the periods):
 * the longitudinal springs' steady figure is positive (+1.17e-6 m), but
 * their largest lobe is the ringing's negative one (-1.42e-6 m against
 * +1.34e-6 m). The gusts were the steady figure's sign times the travel,
 * +1.42e-6 m at +3.0 g: a deflection of the wrong sign. */
static void test_travel_sign(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load_case("problems/kaman1968/case17.yaml", &sp, &m)) goto out;
    const iso_case *c = iso_spec_case(sp);
    iso_transient *t = iso_transient_create();
    for (int w = 0; w < 3; w++) {
        iso_transient_settings s;
        iso_transient_settings_default(&s);
        s.duration_s = 0.02;
        s.load_factor_g = 3.0;
        s.dofs = ISO_TRANSIENT_DOF_ALL;
        if (w == 1) s.refine_peaks = 0;
        if (w == 2) {
            s.method = ISO_TRANSIENT_NEWMARK;
            s.steps_per_period = 80;
        }
        const char *lbl = w == 0 ? "modal" : w == 1 ? "modal, sampled" : "newmark";
        iso_transient_result r;
        if (run(t, m, c, &s, &r, "case 17 0.02 s pulse") != ISO_OK) {
            iso_transient_result_free(&r);
            continue;
        }
        long lg = iso_model_find_element(m, "DAVI-1 long");
        int opposite = 0;
        for (size_t i = 0; i < r.n_elements; i++) {
            if (!r.in_model[i] || r.travel_m[i] < 1e-12) continue;
            const double *h = r.deflection_m + i * r.n_steps;
            double hi = 0, lo = 0;
            for (size_t k = 0; k < r.n_steps; k++) {
                hi = fmax(hi, h[k]);
                lo = fmin(lo, h[k]);
            }
            double ex = r.excursion_m[i];
            tu_close(fabs(ex), r.travel_m[i], 0, 0, "%s %s: |excursion| = travel", lbl,
                     iso_model_element(m, i)->name);
            /* Where the sampled lobes differ by 1 %, the excursion is on the larger side. */
            if (fabs(hi + lo) > 0.01 * (hi - lo))
                tu_check((ex > 0) == (hi > -lo), "%s %s: excursion %.4e on the side of the larger lobe "
                         "(sampled %.4e, %.4e)", lbl, iso_model_element(m, i)->name, ex, hi, lo);
            if ((ex < 0) != (r.steady_deflection_m[i] < 0)) opposite++;
            iso_travel_check tc;
            if (tu_check(iso_transient_travel(m, c, &r, i, 0, NULL, &tc) == ISO_OK, "travel check")) {
                tu_close(tc.gust_up_m, ex, 1e-15, 0, "%s %s: +3.0 g gust = the excursion at +3 g", lbl,
                         iso_model_element(m, i)->name);
                tu_close(tc.gust_down_m, -ex / 6, 1e-15, 0, "%s %s: -0.5 g gust = -1/6 of it", lbl,
                         iso_model_element(m, i)->name);
            }
        }
        if (tu_check(lg >= 0, "DAVI-1 long")) {
            size_t i = (size_t)lg;
            tu_check(r.steady_deflection_m[i] > 0 && r.excursion_m[i] < 0,
                     "%s DAVI-1 long: steady %+.4e m, largest excursion %+.4e m (the ringing's "
                     "negative lobe)", lbl, r.steady_deflection_m[i], r.excursion_m[i]);
        }
        tu_check(opposite >= 4, "%s: %d elements whose extreme is opposite to their steady figure",
                 lbl, opposite);
        iso_transient_result_free(&r);
    }
    iso_transient_destroy(t);
out:
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* The travel check on a layout of vertical isolators only, uneven rates and
 * an offset lower cg: the z,pitch (1968 plane) model runs it, and K_FF with
 * the upper body fixed is singular in x, y and yaw (no isolator resists
 * them). The static shares are then the z, roll, pitch equilibrium's,
 * solved here by Cramer's rule on the 3 x 3 system
 *     sum_i k_i r_i r_i^T q = (-m_F g, 0, 0),  r_i = (1, y_i, -x_i),
 * d_i = -r_i . q (x_i, y_i from the lower cg). The check was dropped
 * silently (static_share's LU failed on the zero pivots) and a bottoming
 * isolator read nothing. */
static void test_travel_vertical_only(void)
{
    static const char *yaml =
        "isotune: 1\nname: vertical only\nunits: imperial\ngravity: \"32.2 ft/s^2\"\n"
        "rotor: {blades: 4, speed: \"300 rpm\"}\n"
        "upper: {weight: \"1500 lbf\", inertia: {xx: 60, yy: 70, zz: 15}, cg: [0.2, 0, 2.2]}\n"
        "lower: {weight: \"6000 lbf\", inertia: {xx: 1400, yy: 5200, zz: 4800, xz: 120}, cg: [0.9, 0.4, -0.3]}\n"
        "hub: [0.3, 0, 4.0]\nresponse_point: [-4, 1.5, -1]\nexcitation: {force: [0, 0, 100]}\n"
        "harmonics: [\"N/rev\"]\n"
        "isolators:\n"
        "  - {type: spring, name: s1, dir: z, relative_to: upper_cg, at: [1.5, 1.0, -1.0], K: \"40000 lbf/in\"}\n"
        "  - {type: spring, name: s2, dir: z, relative_to: upper_cg, at: [1.2, -1.1, -1.2], K: \"25000 lbf/in\"}\n"
        "  - {type: spring, name: s3, dir: z, relative_to: upper_cg, at: [-1.4, -0.9, -0.9], K: \"60000 lbf/in\"}\n"
        "  - {type: spring, name: s4, dir: z, relative_to: upper_cg, at: [-1.0, 1.3, -1.0], K: \"30000 lbf/in\"}\n";
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    iso_transient *t = iso_transient_create();
    iso_transient_result r;
    memset(&r, 0, sizeof r);
    if (!tu_check(iso_spec_load_string(sp, yaml, strlen(yaml), "vertical only", NULL) == ISO_OK, "vertical only: %s",
                  iso_spec_message(sp)) ||
        !tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "vertical only: %s", iso_model_message(m)))
        goto out;
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    s.duration_s = 0.1;
    s.load_factor_g = 1;
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    if (run(t, m, iso_spec_case(sp), &s, &r, "vertical only") != ISO_OK) goto out;
    const iso_model_def *d = iso_spec_model_def(sp);
    double A[3][3] = {{0}}, rr[4][3], W = d->lower.mass * iso_spec_case(sp)->gravity;
    for (size_t i = 0; i < 4; i++) {
        const iso_element *e = iso_model_element(m, i);
        rr[i][0] = 1;
        rr[i][1] = e->point[1] - d->lower.cg[1];
        rr[i][2] = -(e->point[0] - d->lower.cg[0]);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) A[a][b] += e->k * rr[i][a] * rr[i][b];
    }
#define DET3(M) ((M)[0][0] * ((M)[1][1] * (M)[2][2] - (M)[1][2] * (M)[2][1]) - \
                 (M)[0][1] * ((M)[1][0] * (M)[2][2] - (M)[1][2] * (M)[2][0]) + \
                 (M)[0][2] * ((M)[1][0] * (M)[2][1] - (M)[1][1] * (M)[2][0]))
    double det = DET3(A), q[3];
    for (int c = 0; c < 3; c++) {
        double B[3][3];
        memcpy(B, A, sizeof B);
        for (int a = 0; a < 3; a++) B[a][c] = a == 0 ? -W : 0;
        q[c] = DET3(B) / det;
    }
#undef DET3
    for (size_t i = 0; i < 4; i++) {
        iso_travel_check tc;
        iso_status st = iso_transient_travel(m, iso_spec_case(sp), &r, i, 0.05 * IN, NULL, &tc);
        if (!tu_check(st == ISO_OK, "vertical only %s: the travel check runs (status %d)", iso_model_element(m, i)->name,
                      (int)st))
            continue;
        double want = -(rr[i][0] * q[0] + rr[i][1] * q[1] + rr[i][2] * q[2]);
        tu_close(tc.static_1g_m, want, 1e-12, 0, "vertical only %s: static share = the 3 x 3 z, roll, pitch solve",
                 iso_model_element(m, i)->name);
    }
    /* s1 carries 0.0754 in at 1 g (0.1508 in at 2 g), over the 0.05 in allowed */
    iso_travel_check tc;
    if (tu_check(iso_transient_travel(m, iso_spec_case(sp), &r, 0, 0.05 * IN, NULL, &tc) == ISO_OK, "vertical only s1"))
        tu_check(tc.bottoms == 1, "vertical only s1: bottoms at 2 g static %.6f in against 0.05 in",
                 tc.envelope_m / IN);
    /* The static share's two thresholds are settings (travel_free_eig_tol,
     * travel_free_load_tol). The run's own settings (the defaults) give the
     * bits of NULL. K_FF has three free motions here (x, y, yaw) and three
     * stiff ones (z, roll, pitch): a cut of 0.999 of the largest scaled
     * eigenvalue takes the two smaller stiff ones as free too, the weight
     * has a component along them, and the share is unknown (the gusts
     * alone, never clear); a free-load tolerance of 1 then takes the
     * least-norm share on the one motion kept, a finite value that differs
     * from the 3 x 3 solve's. */
    iso_travel_check t0, t1, t2, t3;
    iso_transient_settings ts = s;
    if (tu_check(iso_transient_travel(m, iso_spec_case(sp), &r, 0, 0.05 * IN, NULL, &t0) == ISO_OK &&
                     iso_transient_travel(m, iso_spec_case(sp), &r, 0, 0.05 * IN, &ts, &t1) == ISO_OK,
                 "vertical only s1: the travel check with the run's settings")) {
        tu_check(memcmp(&t0, &t1, sizeof t0) == 0 && !t1.static_unknown,
                 "vertical only s1: the run's settings (the defaults) give NULL's check (static %.9g vs %.9g in)",
                 t1.static_1g_m / IN, t0.static_1g_m / IN);
        ts.travel_free_eig_tol = 0.999;
        if (tu_check(iso_transient_travel(m, iso_spec_case(sp), &r, 0, 0.05 * IN, &ts, &t2) == ISO_OK,
                     "vertical only s1, travel_free_eig_tol 0.999"))
            tu_check(t2.static_unknown == 1 && isnan(t2.static_1g_m) && isnan(t2.envelope_m) &&
                         t2.required_m == fmax(fabs(t2.gust_up_m), fabs(t2.gust_down_m)) && t2.bottoms != 0,
                     "vertical only s1, travel_free_eig_tol 0.999: static unknown (unknown %d, static %g, required "
                     "%g in, bottoms %d)",
                     t2.static_unknown, t2.static_1g_m, t2.required_m / IN, t2.bottoms);
        ts.travel_free_load_tol = 1;
        if (tu_check(iso_transient_travel(m, iso_spec_case(sp), &r, 0, 0.05 * IN, &ts, &t3) == ISO_OK,
                     "vertical only s1, travel_free_eig_tol 0.999, travel_free_load_tol 1"))
            tu_check(!t3.static_unknown && isfinite(t3.static_1g_m) &&
                         fabs(t3.static_1g_m - t0.static_1g_m) > 1e-3 * fabs(t0.static_1g_m),
                     "vertical only s1, free-load tolerance 1: a share again, on the one motion kept (%.9g in, "
                     "the 3 x 3 solve %.9g in)",
                     t3.static_1g_m / IN, t0.static_1g_m / IN);
        printf("INFO: vertical only s1: static share %.9g in (defaults), unknown %d (cut 0.999), %.9g in (cut "
               "0.999, free load 1)\n",
               t0.static_1g_m / IN, t2.static_unknown, t3.static_1g_m / IN);
    }
    /* Out of range: refused by the validator, and by the check. */
    const struct {
        double eig, load;
        const char *field;
    } bad[] = {{0, 1e-8, "travel_free_eig_tol"}, {1, 1e-8, "travel_free_eig_tol"},
               {NAN, 1e-8, "travel_free_eig_tol"}, {1e-10, -1e-9, "travel_free_load_tol"},
               {1e-10, 1.5, "travel_free_load_tol"}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        char msg[256];
        iso_transient_settings b = s;
        b.travel_free_eig_tol = bad[k].eig;
        b.travel_free_load_tol = bad[k].load;
        iso_travel_check tb;
        tu_check(iso_transient_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID &&
                     strstr(msg, bad[k].field) &&
                     iso_transient_travel(m, iso_spec_case(sp), &r, 0, 0.05 * IN, &b, &tb) == ISO_ERR_INVALID,
                 "%s = %g / %g refused: %s", bad[k].field, bad[k].eig, bad[k].load, msg);
    }
out:
    iso_transient_result_free(&r);
    iso_transient_destroy(t);
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* The ramp's quasi-static deflection at 1 g is the travel quantity's
 * delta_1 (docs/spec.md, "travel"; objective.c, iso_qv_travel), exactly:
 *     delta_1 = g (m_S / m_z) (m_F + sum_bars M rho e_z^2) / K_v,
 * m_z = m_R + m_F + sum_bars M e_z^2. Case 33: 0.045453 in (docs/transient.md
 * printed 0.04544), against the static deflection's 0.050002 in. */
static void test_ramp_quasi_static(void)
{
    iso_spec *sp;
    iso_model *m;
    if (!load33(&sp, &m)) goto out;
    const iso_case *c = iso_spec_case(sp);
    const iso_model_def *d = iso_spec_model_def(sp);
    double mS = d->upper.mass + d->lower.mass, mz = mS, B = d->lower.mass, Kv = 0;
    for (size_t e = 0; e < iso_model_n_elements(m); e++) {
        const iso_element *el = iso_model_element(m, e);
        double ez2 = el->dir[2] * el->dir[2];
        Kv += el->k * ez2;
        if (el->kind == ISO_ELEMENT_SPRING) continue;
        mz += el->mass * ez2;
        B += el->mass * el->rho * ez2;
    }
    double d1 = c->gravity * (mS / mz) * B / Kv;
    tu_close(d1 / IN, 0.045453, 1e-5, 0, "case 33: delta_1 %.6f in", d1 / IN);
    iso_transient *t = iso_transient_create();
    for (int dofs = 0; dofs < 2; dofs++) {
        iso_transient_settings s;
        iso_transient_settings_default(&s);
        s.input = ISO_TRANSIENT_RAMP;
        s.duration_s = 0.6;
        s.load_factor_g = 1.0;
        s.dofs = (iso_transient_dofs)dofs;
        s.histories = 0;
        iso_transient_result r;
        if (run(t, m, c, &s, &r, "case 33 ramp 1 g") == ISO_OK)
            tu_close(r.steady_m, d1, 1e-12, 0, "case 33 ramp 1 g %s: quasi-static %.6f in = delta_1",
                     dofs ? "z/pitch" : "all DOF", r.steady_m / IN);
        iso_transient_result_free(&r);
    }
    iso_transient_destroy(t);
out:
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_single_mode();
    test_two_body();
    test_case33();
    test_pitch_sign();
    test_heavy_bars();
    test_stiff_link();
    test_eta_frequency();
    test_edge_peaks();
    test_energy_convergence();
    test_dual_bar();
    test_settings_and_api();
    test_travel_and_reports();
    test_travel_sign();
    test_travel_vertical_only();
    test_ramp_quasi_static();
    test_api_limits();
    return tu_done();
}
