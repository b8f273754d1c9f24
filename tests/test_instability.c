/* Mechanical instability (the 1968 Table XXIII pattern, iso_solve): the
 * in-plane hub frequency, the blade lag frequency (given, computed from the
 * blade, or the 1968 default 0.200/rev), the center of instability and its
 * margin over the operating range; the lag-frequency formula's limits. */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int solve_text(const char *yaml, iso_solution *sol, iso_spec **spp)
{
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    char msg[512] = "";
    int ok = tu_check(iso_spec_load_string(sp, yaml, strlen(yaml), "inline", NULL) == ISO_OK,
                      "load: %s", iso_spec_message(sp)) &&
             tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "build: %s",
                      iso_model_message(m)) &&
             tu_check(iso_solve(m, iso_spec_case(sp), NULL, sol, msg, sizeof msg) == ISO_OK,
                      "solve: %s", msg);
    iso_model_destroy(m);
    if (spp) *spp = sp;
    else iso_spec_destroy(sp);
    return ok;
}

static int solve_file(const char *rel, iso_solution *sol, iso_spec **spp)
{
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    char msg[512] = "";
    int ok = tu_check(iso_spec_load_file(sp, tu_path(rel), NULL) == ISO_OK, "%s: %s", rel,
                      iso_spec_message(sp)) &&
             tu_check(iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK, "%s: %s", rel,
                      iso_model_message(m)) &&
             tu_check(iso_solve(m, iso_spec_case(sp), NULL, sol, msg, sizeof msg) == ISO_OK,
                      "%s: %s", rel, msg);
    iso_model_destroy(m);
    if (spp) *spp = sp;
    else iso_spec_destroy(sp);
    return ok;
}

/* Table XXIII, cases 1-3: in-plane hub frequency and center (per rev).
 * Tolerance, derived: the in-plane hub frequency is the lowest mode of the
 * coupled x/pitch or y/roll pair, whose 1968 natural frequencies carry a known
 * 1-2.5 % residual against the physics (tests/data/kaman1968/README.md,
 * published_subset.csv: "test within 3 %"). The per-rev figure is that
 * frequency over the exact operating speed, so it inherits the 3 %; the
 * center adds the exact 0.200, so its absolute tolerance is the same
 * 0.03 x in-plane. The printed 3 decimals (+-0.0005) are inside it. */
static void test_table23(void)
{
    static const struct {
        const char *rel;
        double inplane, center;
    } rows[] = {{"problems/kaman1968/case01.yaml", 1.745, 1.945},
                {"problems/kaman1968/case02.yaml", 2.310, 2.510},
                {"problems/kaman1968/case03.yaml", 2.670, 2.870}};
    for (size_t i = 0; i < 3; i++) {
        iso_solution s;
        iso_spec *sp = NULL;
        if (solve_file(rows[i].rel, &s, &sp)) {
            const iso_case *c = iso_spec_case(sp);
            printf("Table XXIII %s: in-plane %.4f/rev (published %.3f, %+.2f %%), center %.4f "
                   "(published %.3f), mode %s %.4f Hz, margin %.4f\n",
                   rows[i].rel, s.inplane_hub_frequency_per_rev, rows[i].inplane,
                   100 * (s.inplane_hub_frequency_per_rev / rows[i].inplane - 1),
                   s.instability_center_per_rev, rows[i].center,
                   iso_direction_name(s.dominant[s.inplane_hub_mode]),
                   s.frequency_hz[s.inplane_hub_mode], s.instability_margin);
            tu_close(s.inplane_hub_frequency_per_rev, rows[i].inplane, 0.03, 0,
                     "%s: in-plane hub frequency per rev", rows[i].rel);
            tu_close(s.instability_center_per_rev, rows[i].center, 0, 0.03 * rows[i].inplane,
                     "%s: center of mechanical instability per rev", rows[i].rel);
            tu_check(s.lag_default && s.lag_frequency_per_rev == 0.2,
                     "%s: no lag given: the 1968 0.200/rev (%g)", rows[i].rel,
                     s.lag_frequency_per_rev);
            /* Exact identities of the definition. */
            long r = s.inplane_hub_mode;
            tu_check(r >= 0, "%s: an in-plane mode", rows[i].rel);
            if (r >= 0) {
                tu_close(s.inplane_hub_frequency_per_rev,
                         s.frequency_hz[r] * ISO_HZ / c->rotor_omega, 1e-15, 0,
                         "%s: in-plane = f / Omega", rows[i].rel);
                int d = s.dominant[r];
                tu_check(d == ISO_X || d == ISO_Y || d == ISO_ROLL || d == ISO_PITCH,
                         "%s: the in-plane mode is x/y/roll/pitch (%s)", rows[i].rel,
                         iso_direction_name(d));
                for (long q = 0; q < r; q++)
                    tu_check(s.dominant[q] == ISO_Z || s.dominant[q] == ISO_YAW,
                             "%s: modes below it are z or yaw (%ld: %s)", rows[i].rel, q,
                             iso_direction_name(s.dominant[q]));
            }
            tu_close(s.instability_center_per_rev, s.inplane_hub_frequency_per_rev + 0.2, 1e-15,
                     0, "%s: center = in-plane + lag", rows[i].rel);
            tu_close(s.instability_margin, s.instability_center_per_rev - 1, 1e-15, 0,
                     "%s: no speed range: margin over 1.0", rows[i].rel);
        }
        iso_solution_free(&s);
        iso_spec_destroy(sp);
    }
}

/* The lag frequency formula nu/Omega = sqrt(a b m_b / I_b). */
static void test_lag_formula(void)
{
    /* Uniform blade, hinge at e R: b = L/2, I_b = m L^2 / 3, L = R (1 - e). */
    double R = 10, e = 0.035, L = R * (1 - e), m = 3;
    double r = iso_lag_frequency_ratio(e * R, L / 2, m, m * L * L / 3);
    tu_close(r, sqrt(3 * e / (2 * (1 - e))), 1e-15, 0, "uniform blade: sqrt(3e / (2(1-e)))");
    tu_close(r, 0.233247, 1e-5, 0, "uniform blade, e = 3.5 %%: 0.233/rev");
    /* A point-mass blade at b from the hinge: nu/Omega = sqrt(a / b). */
    tu_close(iso_lag_frequency_ratio(0.4, 10, 2, 2 * 100.0), 0.2, 1e-15, 0,
             "point mass: sqrt(a/b) = 0.2 at a/b = 0.04");
    tu_check(iso_lag_frequency_ratio(0, 1, 1, 1) == 0, "no hinge offset: no lag stiffness");
    tu_check(isnan(iso_lag_frequency_ratio(-1, 1, 1, 1)) && isnan(iso_lag_frequency_ratio(1, 0, 1, 1)) &&
                 isnan(iso_lag_frequency_ratio(1, 1, 0, 1)) && isnan(iso_lag_frequency_ratio(1, 1, 1, 0)) &&
                 isnan(iso_lag_frequency_ratio(NAN, 1, 1, 1)),
             "out-of-range arguments give NAN");
}

static char *case01_with(const char *rotor_line, char *buf, size_t n)
{
    /* case 1 with its rotor line replaced */
    FILE *f = fopen(tu_path("problems/kaman1968/case01.yaml"), "r");
    size_t k = 0;
    buf[0] = 0;
    if (!f) return buf;
    char line[512];
    while (fgets(line, sizeof line, f)) {
        const char *w = strncmp(line, "rotor:", 6) == 0 ? rotor_line : line;
        size_t L = strlen(w);
        if (k + L + 1 < n) {
            memcpy(buf + k, w, L);
            k += L;
        }
    }
    buf[k] = 0;
    fclose(f);
    return buf;
}

/* The spec's keys: lag_frequency per rev or in Hz, blade, speed_range. */
static void test_spec_keys(void)
{
    static char buf[8192];
    iso_solution s, s0;
    double omega = 413 * ISO_HZ / 60;
    if (!solve_file("problems/kaman1968/case01.yaml", &s0, NULL)) return;
    if (solve_text(case01_with("rotor: {blades: 2, speed: \"413 rpm\", lag_frequency: 0.25/rev}\n",
                               buf, sizeof buf),
                   &s, NULL)) {
        tu_check(!s.lag_default, "lag_frequency given: not the default");
        tu_close(s.lag_frequency_per_rev, 0.25, 1e-15, 0, "lag_frequency: 0.25/rev");
        tu_close(s.instability_center_per_rev, s0.inplane_hub_frequency_per_rev + 0.25, 1e-14, 0,
                 "center = in-plane + 0.25");
    }
    iso_solution_free(&s);
    if (solve_text(case01_with("rotor: {blades: 2, speed: \"413 rpm\", lag_frequency: \"1.5 Hz\"}\n",
                               buf, sizeof buf),
                   &s, NULL))
        tu_close(s.lag_frequency_per_rev, 1.5 * ISO_HZ / omega, 1e-14, 0,
                 "lag_frequency: 1.5 Hz over 413 rpm");
    iso_solution_free(&s);
    /* A uniform 10 ft blade, hinge at 0.35 ft: 0.233/rev. */
    if (solve_text(case01_with("rotor: {blades: 2, speed: \"413 rpm\", blade: {mass: 3, "
                               "hinge_offset: 0.35, cg_from_hinge: 4.825, inertia: 93.1225}}\n",
                               buf, sizeof buf),
                   &s, NULL))
        tu_close(s.lag_frequency_per_rev, sqrt(3 * 0.035 / (2 * 0.965)), 1e-12, 0,
                 "rotor.blade: uniform blade 0.233/rev (%g)", s.lag_frequency_per_rev);
    iso_solution_free(&s);
    /* The compound's range: the margin is taken over its top. */
    if (solve_text(case01_with("rotor: {blades: 2, speed: \"413 rpm\", speed_range: "
                               "[\"351.05 rpm\", \"454.3 rpm\"]}\n",
                               buf, sizeof buf),
                   &s, NULL)) {
        tu_close(s.operating_top_per_rev, 1.1, 1e-12, 0, "speed_range top 110 %%");
        tu_close(s.instability_margin, s.instability_center_per_rev / 1.1 - 1, 1e-14, 0,
                 "margin over the top of the range");
    }
    tu_check(s.instability_margin > 0 && !strcmp(iso_instability_position(&s), "above"),
             "center 1.94/rev over a range topping at 1.1: above (%s)", iso_instability_position(&s));
    iso_solution_free(&s);
    /* At 1000 rpm the in-plane 11.95 Hz mode is 0.717/rev: the center
     * 0.917/rev is under the operating speed. Below the bottom of the range
     * (or under a single operating speed) it is crossed on run-up, not run
     * at, and is told apart from one inside the range (both read "INSIDE
     * THE RANGE" before). */
    static const struct {
        const char *rotor, *pos;
        double bottom;
    } pcase[] = {
        {"rotor: {blades: 2, speed: \"1000 rpm\"}\n", "below", 1.0},
        {"rotor: {blades: 2, speed: \"1000 rpm\", speed_range: [\"950 rpm\", \"1050 rpm\"]}\n", "below", 0.95},
        {"rotor: {blades: 2, speed: \"1000 rpm\", speed_range: [\"900 rpm\", \"1050 rpm\"]}\n", "inside", 0.9},
    };
    for (size_t k = 0; k < sizeof pcase / sizeof pcase[0]; k++) {
        if (solve_text(case01_with(pcase[k].rotor, buf, sizeof buf), &s, NULL)) {
            const char *pos = iso_instability_position(&s);
            tu_check(s.instability_margin < 0 && pos && !strcmp(pos, pcase[k].pos),
                     "center %.4f/rev, range bottom %.4f: %s (got %s)", s.instability_center_per_rev,
                     s.operating_bottom_per_rev, pcase[k].pos, pos ? pos : "NULL");
            tu_close(s.operating_bottom_per_rev, pcase[k].bottom, 1e-14, 0, "bottom of the range %g",
                     pcase[k].bottom);
        }
        iso_solution_free(&s);
    }
    iso_spec *sp = iso_spec_create();
    case01_with("rotor: {blades: 2, speed: \"413 rpm\", lag_frequency: 0.2/rev, blade: {mass: 1, "
                "hinge_offset: 1, cg_from_hinge: 1, inertia: 1}}\n",
                buf, sizeof buf);
    iso_status st = iso_spec_load_string(sp, buf, strlen(buf), "inline", NULL);
    tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "not both"),
             "lag_frequency and blade together refused: %s", iso_spec_message(sp));
    case01_with("rotor: {blades: 2, speed: \"413 rpm\", lag_frequency: -1/rev}\n", buf, sizeof buf);
    st = iso_spec_load_string(sp, buf, strlen(buf), "inline", NULL);
    tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "lag_frequency"),
             "negative lag frequency refused at its key: %s", iso_spec_message(sp));
    iso_spec_destroy(sp);
    iso_solution_free(&s0);
}

/* ---- The damping trade (iso_damping_trade) ------------------------------- */

static int load_def(const char *rel, iso_spec **sp)
{
    *sp = iso_spec_create();
    return tu_check(iso_spec_load_file(*sp, tu_path(rel), NULL) == ISO_OK, "%s: %s", rel,
                    iso_spec_message(*sp));
}

static void test_damping_trade(void)
{
    iso_spec *sp = NULL;
    char msg[512] = "";
    iso_damping_settings ds;
    iso_damping_settings_default(&ds);
    ds.n_points = 400;
    /* Case 11: bars tuned exactly at N/rev. */
    if (load_def("problems/kaman1968/case11.yaml", &sp)) {
        const double eta[] = {0, 1e-6, 1e-4, 1e-3, 0.01, 0.02, 0.05, 0.1, 0.2};
        iso_damping_point p[9];
        iso_status st = iso_damping_trade(iso_spec_model_def(sp), iso_spec_case(sp), NULL, &ds, 9,
                                          eta, p, msg, sizeof msg);
        if (tu_check(st == ISO_OK, "case 11 damping trade: %s", msg)) {
            tu_check(isinf(p[0].effectivity_notch),
                     "eta = 0, tuned bar: E at N/rev infinite (%g)", p[0].effectivity_notch);
            /* eta -> 0: the notch deepens as 1/eta (E ~ A / eta), so it
             * recovers the undamped (infinite) notch. */
            tu_check(p[1].effectivity_notch > 1e5, "eta = 1e-6: E = %g > 1e5", p[1].effectivity_notch);
            tu_close(p[1].effectivity_notch * 1e-6, p[3].effectivity_notch * 1e-3, 1e-3, 0,
                     "E x eta constant as eta -> 0 (1e-6 vs 1e-3)");
            for (int k = 1; k < 9; k++)
                tu_check(p[k].effectivity_notch < p[k - 1].effectivity_notch,
                         "E at N/rev falls with damping: eta %g: %g < eta %g: %g", eta[k],
                         p[k].effectivity_notch, eta[k - 1], p[k - 1].effectivity_notch);
            for (int k = 1; k < 9; k++)
                tu_check(p[k].min_effectivity > p[k - 1].min_effectivity,
                         "the resonance minimum rises with damping: eta %g: %g > %g", eta[k],
                         p[k].min_effectivity, p[k - 1].min_effectivity);
            printf("case 11 damping trade (z): eta 0.01: E(N/rev) %.4g, min E %.4g at %.4g Hz; "
                   "eta 0.1: %.4g, %.4g at %.4g Hz\n",
                   p[4].effectivity_notch, p[4].min_effectivity, p[4].min_hz,
                   p[7].effectivity_notch, p[7].min_effectivity, p[7].min_hz);
        }
    }
    iso_spec_destroy(sp);
    /* Case 1: one point against iso_solver_effectivity directly, loss factor
     * and viscous; eta -> 0 recovers its (finite, printed-weight) notch. */
    if (load_def("problems/kaman1968/case01.yaml", &sp)) {
        const iso_model_def *d0 = iso_spec_model_def(sp);
        const iso_case *c = iso_spec_case(sp);
        for (int viscous = 0; viscous < 2; viscous++) {
            double v = viscous ? 250.0 : 0.05;
            ds.viscous = viscous;
            iso_damping_point p[3];
            const double vals[3] = {0, 1e-10, v};
            iso_status st = iso_damping_trade(d0, c, NULL, &ds, 3, vals, p, msg, sizeof msg);
            if (!tu_check(st == ISO_OK, "case 1 damping trade: %s", msg)) continue;
            iso_element *el = malloc(d0->n_elements * sizeof *el);
            memcpy(el, d0->elements, d0->n_elements * sizeof *el);
            size_t nbar = 0;
            for (size_t i = 0; i < d0->n_elements; i++)
                if (el[i].kind != ISO_ELEMENT_SPRING) {
                    if (viscous) el[i].c = v;
                    else el[i].eta = v;
                    nbar++;
                }
            iso_model_def d = *d0;
            d.elements = el;
            iso_model *m = iso_model_create();
            iso_status bst = iso_model_build(m, &d);
            iso_solver *sv = bst == ISO_OK ? iso_solver_create(m, NULL, &c->excitation, &st, NULL, 0)
                                           : NULL;
            double E[ISO_NDIR];
            if (tu_check(sv != NULL, "case 1 with damping: a solver") &&
                tu_check(iso_solver_effectivity(sv, ISO_METHOD_DIRECT, c->blades * c->rotor_omega,
                                                E, NULL) == ISO_OK,
                         "effectivity")) {
                tu_close(p[2].effectivity_notch, E[ISO_Z], 1e-14, 0,
                         "%s %g on the %zu bars: E_z(N/rev) equals iso_solver_effectivity",
                         viscous ? "C" : "eta", v, nbar);
            }
            tu_close(p[1].effectivity_notch, p[0].effectivity_notch, 1e-6, 0,
                     "%s 1e-10 recovers the undamped E_z(N/rev) = %g", viscous ? "C" : "eta",
                     p[0].effectivity_notch);
            tu_check(isfinite(p[0].effectivity_notch) && p[0].effectivity_notch > 100,
                     "case 1 undamped: the printed weight's notch is just off N/rev (E %g)",
                     p[0].effectivity_notch);
            /* The z resonance of the isolated system (12.356 Hz): the peak is the
             * grid point next to it (log grid ratio (30)^(1/399)). */
            double ratio = pow(30.0, 1.0 / (ds.n_points - 1));
            tu_check(p[0].n_peaks >= 1 && fabs(log(p[0].peak_hz[0] / 12.3564)) <= log(ratio),
                     "undamped z resonance peak at %g Hz, 12.356 Hz within a grid step",
                     p[0].n_peaks ? p[0].peak_hz[0] : NAN);
            iso_solver_destroy(sv);
            iso_model_destroy(m);
            free(el);
        }
        ds.viscous = 0;
        const double badv[1] = {-0.1};
        iso_damping_point p1;
        tu_check(iso_damping_trade(d0, c, NULL, &ds, 1, badv, &p1, msg, sizeof msg) == ISO_ERR_INVALID &&
                     strstr(msg, "must be finite"),
                 "a negative loss factor is refused: %s", msg);
        iso_damping_settings b = ds;
        b.n_points = 1;
        const double zero[1] = {0};
        tu_check(iso_damping_trade(d0, c, NULL, &b, 1, zero, &p1, msg, sizeof msg) == ISO_ERR_INVALID,
                 "one sweep point refused: %s", msg);
    }
    iso_spec_destroy(sp);
}

static double iso_mode_share_absorber(const iso_solution *s, size_t r)
{
    double b = 0;
    for (int d = 0; d < ISO_NDIR; d++) b += s->energy_fraction[r * ISO_NDIR + d];
    return 1 - b;
}

/* Dual bars: the absorbers' own modes (bodies nearly still) are classed
 * ISO_MODE_ABSORBER, not by the bodies' rounding-size shares, and the
 * instability check takes its in-plane hub mode among the bodies' modes.
 * bo105.yaml with its four vertical units made dual bars (K3 120 lbf/in,
 * 12 lbf absorbers): four absorber modes near 9.85 Hz lie below every body
 * mode; the lowest in-plane mode is the y mode at 15.09 Hz. Checks, per
 * mode: the class is the largest of the six directions' shares and the
 * absorbers' (1 less their sum); the directions' shares add to 1 on the
 * model without dual bars. */
static void test_absorber_modes(void)
{
    char *base = tu_read_file(tu_path("problems/iris/bo105.yaml"));
    if (!tu_check(base != NULL, "bo105.yaml")) return;
    char *a = tu_replace(base, "  - type: bar\n    name: vertical", "  - type: dual_bar\n    name: vertical");
    char *b = a ? tu_replace(a, "    tune: 4/rev\n    eta: 0.0354",
                           "    eta: 0.0354\n    lambda: 3\n    weight3: \"12 lbf\"\n    eta3: 0.01\n"
                           "    K3: \"120 lbf/in\"\n    weight: \"31.19 lbf\"") : NULL;
    iso_solution sol, s0;
    memset(&sol, 0, sizeof sol);
    memset(&s0, 0, sizeof s0);
    if (tu_check(b != NULL, "bo105 with dual bars built") && solve_text(b, &sol, NULL) &&
        solve_text(base, &s0, NULL)) {
        size_t n_abs = 0;
        long first_inplane = -1;
        for (size_t r = 0; r < sol.n_elastic; r++) {
            const double *f = sol.energy_fraction + r * ISO_NDIR;
            double sum = 0, big = 0;
            int k = 0;
            for (int d = 0; d < ISO_NDIR; d++) {
                sum += f[d];
                if (f[d] > big) big = f[d], k = d;
            }
            int want = 1 - sum > 0.9 ? ISO_MODE_ABSORBER : k; /* absorber_mode_fraction's default */
            tu_check(sol.dominant[r] == want, "dual bo105 mode %zu (%.4f Hz): class %s, expected %s", r + 1,
                     sol.frequency_hz[r], iso_direction_name(sol.dominant[r]), iso_direction_name(want));
            n_abs += sol.dominant[r] == ISO_MODE_ABSORBER;
            int d = sol.dominant[r];
            if (first_inplane < 0 && (d == ISO_X || d == ISO_Y || d == ISO_ROLL || d == ISO_PITCH))
                first_inplane = (long)r;
        }
        tu_check(n_abs == 4 && sol.dominant[0] == ISO_MODE_ABSORBER,
                 "dual bo105: four absorber modes, the lowest among them (%zu; mode 1 %s)", n_abs,
                 iso_direction_name(sol.dominant[0]));
        tu_check(sol.inplane_hub_mode == first_inplane && first_inplane >= 0 &&
                     sol.dominant[first_inplane] == ISO_Y,
                 "dual bo105: the in-plane hub mode is the lowest body y mode (mode %ld, %s)",
                 sol.inplane_hub_mode + 1,
                 sol.inplane_hub_mode >= 0 ? iso_direction_name(sol.dominant[sol.inplane_hub_mode]) : "none");
        if (sol.inplane_hub_mode >= 0)
            tu_close(sol.frequency_hz[sol.inplane_hub_mode], 15.086, 1e-3, 0,
                     "dual bo105: in-plane hub frequency (Hz), not an absorber mode's 9.84");
        /* The lateral bar a dual bar too (notches 2/rev and 4/rev, absorber
         * below): the lateral hub mode splits into two modes about half
         * absorber (52 %). They stay y modes (below absorber_mode_fraction
         * 0.9), and the lower, 13.32 Hz, is the in-plane hub mode: margin
         * +108 %, not the +214 % of the pitch mode that a class 'absorber'
         * left as the first in-plane one. */
        char *c2 = tu_replace(b, "  - type: bar\n    name: lateral", "  - type: dual_bar\n    name: lateral");
        char *c3 = c2 ? tu_replace(c2, "    tune: 4/rev\n    eta: 0.03\npublished:",
                                 "    eta: 0.03\n    lambda: 3\n    weight3: \"12 lbf\"\n    notches: [2/rev, 4/rev]\n"
                                 "    absorber: below\npublished:") : NULL;
        iso_solution s2;
        memset(&s2, 0, sizeof s2);
        if (tu_check(c3 != NULL, "bo105 with a lateral dual bar built") && solve_text(c3, &s2, NULL)) {
            /* the lowest mode with a y share above 0.3: the split hub mode */
            long split = -1;
            for (size_t r = 0; r < s2.n_elastic && split < 0; r++)
                if (s2.energy_fraction[r * ISO_NDIR + ISO_Y] > 0.3) split = (long)r;
            if (tu_check(split >= 0, "lateral dual bar: a mode with y share > 0.3")) {
                double ab = iso_mode_share_absorber(&s2, (size_t)split);
                printf("lateral dual bar: split hub mode %ld at %.4f Hz, y %.3f, absorber %.3f; margin %+.1f %%\n",
                       split + 1, s2.frequency_hz[split], s2.energy_fraction[split * ISO_NDIR + ISO_Y], ab,
                       100 * s2.instability_margin);
                tu_check(ab > 0.3 && ab < 0.9 && s2.dominant[split] == ISO_Y,
                         "lateral dual bar: the split mode is about half absorber (%.3f) and labelled y (%s)", ab,
                         iso_direction_name(s2.dominant[split]));
                tu_check(s2.inplane_hub_mode == split, "lateral dual bar: the in-plane hub mode is the split one (%ld, %ld)",
                         s2.inplane_hub_mode + 1, split + 1);
            }
            tu_close(s2.instability_margin, s2.instability_center_per_rev - 1, 1e-12, 0, "margin = center - 1");
            tu_check(s2.instability_margin < 1.2, "lateral dual bar: margin %.3f, from the split y mode (not +2.14)",
                     s2.instability_margin);
        }
        iso_solution_free(&s2);
        free(c2);
        free(c3);
        for (size_t r = 0; r < s0.n_elastic; r++) {
            double sum = 0;
            for (int d = 0; d < ISO_NDIR; d++) sum += s0.energy_fraction[r * ISO_NDIR + d];
            tu_close(sum, 1, 1e-15, 0, "bo105 (no dual bars) mode %zu: the shares add to 1", r + 1);
            tu_check(s0.dominant[r] >= 0 && s0.dominant[r] < ISO_NDIR, "bo105 mode %zu: a direction", r + 1);
        }
    }
    iso_solution_free(&sol);
    iso_solution_free(&s0);
    free(a);
    free(b);
    free(base);
}

/* The damping trade on dual bars: bo105's vertical units as dual bars
 * tuned to 4/rev (N/rev) and 8/rev, with a damped absorber (eta3 0.01).
 * eta = 0 on the bars alone leaves the absorber's damping: a finite notch
 * (about 700); with absorbers = 1 the value goes to eta3 too, and eta = 0
 * gives back the exact notch; the spec's eta3 is not changed either way. */
static void test_damping_absorbers(void)
{
    char *base = tu_read_file(tu_path("problems/iris/bo105.yaml"));
    char *a = base ? tu_replace(base, "  - type: bar\n    name: vertical", "  - type: dual_bar\n    name: vertical") : NULL;
    char *b = a ? tu_replace(a, "    tune: 4/rev\n    eta: 0.0354",
                           "    eta: 0.0354\n    lambda: 3\n    weight3: \"12 lbf\"\n    eta3: 0.01\n"
                           "    notches: [4/rev, 8/rev]") : NULL;
    iso_spec *sp = iso_spec_create();
    char msg[512] = "";
    if (tu_check(b && iso_spec_load_string(sp, b, strlen(b), "dual bo105", NULL) == ISO_OK, "dual bo105: %s",
                 iso_spec_message(sp))) {
        iso_damping_settings ds;
        iso_damping_settings_default(&ds);
        ds.n_points = 200;
        const double vals[2] = {0, 0.02};
        iso_damping_point p0[2], p1[2];
        ds.absorbers = 0;
        iso_status s0 = iso_damping_trade(iso_spec_model_def(sp), iso_spec_case(sp), NULL, &ds, 2, vals, p0, msg,
                                          sizeof msg);
        tu_check(s0 == ISO_OK, "dual bo105 trade: %s", msg);
        ds.absorbers = 1;
        iso_status s1 = iso_damping_trade(iso_spec_model_def(sp), iso_spec_case(sp), NULL, &ds, 2, vals, p1, msg,
                                          sizeof msg);
        tu_check(s1 == ISO_OK, "dual bo105 trade, absorbers: %s", msg);
        if (s0 == ISO_OK && s1 == ISO_OK) {
            printf("dual bo105 damping trade: eta 0: E(N/rev) %g (absorbers keep eta3 0.01), %g (absorbers too)\n",
                   p0[0].effectivity_notch, p1[0].effectivity_notch);
            tu_check(isfinite(p0[0].effectivity_notch) && p0[0].effectivity_notch > 100 &&
                         p0[0].effectivity_notch < 1e4,
                     "eta 0 on the bars, eta3 0.01 kept: a finite notch (%g)", p0[0].effectivity_notch);
            tu_check(isinf(p1[0].effectivity_notch), "eta 0 on bars and absorbers: the exact notch (%g)",
                     p1[0].effectivity_notch);
            tu_check(p1[1].effectivity_notch < p0[1].effectivity_notch,
                     "eta 0.02 on the absorbers too (eta3 0.02 > 0.01): a shallower notch (%g < %g)",
                     p1[1].effectivity_notch, p0[1].effectivity_notch);
        }
        const iso_model_def *d = iso_spec_model_def(sp);
        for (size_t i = 0; i < d->n_elements; i++)
            if (d->elements[i].kind == ISO_ELEMENT_DUAL_BAR)
                tu_check(d->elements[i].eta3 == 0.01, "the spec's eta3 unchanged (%g)", d->elements[i].eta3);
    }
    iso_spec_destroy(sp);
    free(a);
    free(b);
    free(base);
}

/* The damping trade's settings: n_points past 1e8 (np * 6 doubles wrapped
 * at 2^61) and an omega_notch that is not 0 or a frequency are refused. */
static void test_damping_limits(void)
{
    iso_spec *sp = NULL;
    if (load_def("problems/kaman1968/case11.yaml", &sp)) {
        iso_damping_settings ds;
        char msg[256];
        const double v = 0.01;
        iso_damping_point p;
        iso_damping_settings_default(&ds);
        ds.n_points = ((size_t)1 << 61) + 1;
        tu_check(iso_damping_trade(iso_spec_model_def(sp), iso_spec_case(sp), NULL, &ds, 1, &v, &p, msg, sizeof msg) ==
                     ISO_ERR_INVALID,
                 "damping trade: 2^61 points refused");
        iso_damping_settings_default(&ds);
        ds.omega_notch = NAN;
        tu_check(iso_damping_trade(iso_spec_model_def(sp), iso_spec_case(sp), NULL, &ds, 1, &v, &p, msg, sizeof msg) ==
                     ISO_ERR_INVALID,
                 "damping trade: omega_notch NaN refused");
        ds.omega_notch = -5;
        tu_check(iso_damping_trade(iso_spec_model_def(sp), iso_spec_case(sp), NULL, &ds, 1, &v, &p, msg, sizeof msg) ==
                     ISO_ERR_INVALID,
                 "damping trade: omega_notch -5 refused");
    }
    iso_spec_destroy(sp);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_table23();
    test_absorber_modes();
    test_lag_formula();
    test_spec_keys();
    test_damping_trade();
    test_damping_absorbers();
    test_damping_limits();
    return tu_done();
}
