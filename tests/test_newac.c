/* iso_newac (`isotune new`): the compiled family table against inputs.csv,
 * the fitted relations, their reproduction of the 38 cases' inputs, and the
 * generated specs (load, solve, no mechanism, optimize). */
#include "csvread.h"
#include "newac_table.h"
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int col(const csv_row *h, const char *name)
{
    int i = csv_col(h, name);
    if (i < 0) tu_check(0, "inputs.csv has column %s", name);
    return i < 0 ? 0 : i;
}

static double half_spacing(const char *list)
{
    double m = 0;
    char buf[CSV_FIELD_MAX];
    snprintf(buf, sizeof buf, "%s", list);
    for (char *t = strtok(buf, ";"); t; t = strtok(NULL, ";"))
        if (fabs(strtod(t, NULL)) > m) m = fabs(strtod(t, NULL));
    return m;
}

/* The table equals the CSV, field by field (the same decimal text gives
 * the same double). */
static void test_table(void)
{
    FILE *fp = fopen(tu_path("tests/data/kaman1968/inputs.csv"), "r");
    if (!tu_check(fp != NULL, "open inputs.csv")) return;
    csv_row h, r;
    csv_next(fp, &h);
    size_t n = 0;
    int bad = 0;
    while (csv_next(fp, &r)) {
        if (r.n < 2) continue;
        if (n >= NEWAC_FAMILY_N) {
            n++;
            continue;
        }
        const newac_case *c = &newac_family[n];
        const double *x[] = {&c->gross_weight_lb, &c->rotor_rpm, &c->m_S_slug, &c->m_R_slug,
                             &c->I_S_slugft2[0], &c->I_S_slugft2[1], &c->I_S_slugft2[2],
                             &c->I_R_slugft2[0], &c->I_R_slugft2[1], &c->I_R_slugft2[2],
                             &c->hub_sys_ft[0], &c->hub_sys_ft[1], &c->hub_sys_ft[2],
                             &c->hub_upper_ft[0], &c->hub_upper_ft[1], &c->hub_upper_ft[2],
                             &c->R_over_r, &c->I0_over_Mr2};
        const char *names[] = {"gross_weight_lb", "rotor_rpm", "m_S_slug", "m_R_slug",
                               "I_Sx_slugft2", "I_Sy_slugft2", "I_Sz_slugft2",
                               "I_Rx_slugft2", "I_Ry_slugft2", "I_Rz_slugft2",
                               "hub_x_sys_ft", "hub_y_sys_ft", "hub_z_sys_ft",
                               "hub_x_upper_ft", "hub_y_upper_ft", "hub_z_upper_ft",
                               "R_over_r", "I0_over_Mr2"};
        for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
            double v = strtod(r.f[col(&h, names[k])], NULL);
            if (v != *x[k]) {
                bad++;
                tu_check(0, "table case %d %s: %.17g, CSV %.17g", c->case_no, names[k], *x[k], v);
            }
        }
        bad += c->case_no != atoi(r.f[col(&h, "case")]) || strcmp(c->code, r.f[col(&h, "code")]) ||
               strcmp(c->upper, r.f[col(&h, "upper_body")]) || c->blades != atoi(r.f[col(&h, "blades")]) ||
               c->n_isolators != atoi(r.f[col(&h, "n_isolators")]) ||
               c->iso_half_x_ft != half_spacing(r.f[col(&h, "iso_x_ft")]) ||
               c->iso_half_y_ft != half_spacing(r.f[col(&h, "iso_y_ft")]) ||
               c->iso_half_z_ft != half_spacing(r.f[col(&h, "iso_z_ft")]);
        n++;
    }
    fclose(fp);
    tu_check(n == NEWAC_FAMILY_N && n == 38, "table rows %zu, CSV rows %zu (38)", (size_t)NEWAC_FAMILY_N, n);
    tu_check(bad == 0, "table equals inputs.csv (%d fields differ)", bad);
}

/* The fits themselves (regression values, least squares over 5 aircraft). */
static void test_fits(void)
{
    iso_newac_fit f;
    char msg[256];
    tu_check(iso_newac_fit_relation(ISO_NEWAC_ROTOR_RPM, ISO_NEWAC_RT, 0, &f, msg, sizeof msg) == ISO_OK, "rpm fit");
    tu_check(f.n == 5 && f.gw_min_lb == 2000 && f.gw_max_lb == 100000, "rpm fit over 5 aircraft, 2000-100000 lb (n %zu)", f.n);
    tu_close(f.exponent, -0.28403664986943844, 1e-9, 0, "rpm exponent");
    tu_close(f.coefficient, 3585.2944685940606, 1e-9, 0, "rpm coefficient");
    tu_close(f.scatter, 0.0019, 0.05, 0, "rpm scatter (rms log residual)");
    /* The family scales every inertia with GW^2 and uses one upper-body
     * fraction: 0.200 (RT), 0.247 (RET). */
    for (int r = ISO_NEWAC_I_SX; r <= ISO_NEWAC_I_RZ; r++)
        for (int cfg = 0; cfg < 2; cfg++) {
            iso_newac_fit_relation((iso_newac_relation)r, (iso_newac_config)cfg, 0, &f, NULL, 0);
            tu_close(f.exponent, 2, 1e-3, 0, "%s (%s) exponent", f.name, cfg ? "RET" : "RT");
            tu_check(f.scatter < 1e-3, "%s scatter %g < 0.1 %%", f.name, f.scatter);
        }
    iso_newac_fit_relation(ISO_NEWAC_UPPER_WEIGHT, ISO_NEWAC_RT, 0, &f, NULL, 0);
    tu_close(iso_newac_fit_eval(&f, 10000) / 10000, 0.2, 1e-4, 0, "RT upper-body fraction");
    iso_newac_fit_relation(ISO_NEWAC_UPPER_WEIGHT, ISO_NEWAC_RET, 0, &f, NULL, 0);
    tu_close(iso_newac_fit_eval(&f, 10000) / 10000, 0.247, 1e-3, 0, "RET upper-body fraction");
    iso_newac_fit_relation(ISO_NEWAC_HUB_Z, ISO_NEWAC_RT, 0, &f, NULL, 0);
    tu_close(f.exponent, 0.27660969258643653, 1e-9, 0, "hub height exponent");
    tu_close(f.scatter, 0.0843, 0.01, 0, "hub height scatter");
    iso_newac_fit_relation(ISO_NEWAC_HUB_ABOVE_UPPER, ISO_NEWAC_RT, 0, &f, NULL, 0);
    tu_close(f.exponent, 0.27451473928519166, 1e-9, 0, "hub above upper cg exponent");
    tu_close(f.scatter, 0.2031, 0.01, 0, "hub above upper cg scatter");
    iso_newac_fit_relation(ISO_NEWAC_ISO_SPACING, ISO_NEWAC_RT, 0, &f, NULL, 0);
    tu_close(f.exponent, 0.28248870678860644, 1e-9, 0, "isolator spacing exponent");
    tu_close(f.scatter, 0.1888, 0.01, 0, "isolator spacing scatter");
    /* Compound: one aircraft, the helicopters' exponent through it. */
    iso_newac_fit_relation(ISO_NEWAC_ROTOR_RPM, ISO_NEWAC_RT, 1, &f, NULL, 0);
    tu_check(f.n == 1 && f.exponent_borrowed && f.scatter == 0, "compound rpm: n = 1, borrowed exponent");
    tu_close(f.exponent, -0.28403664986943844, 1e-12, 0, "compound rpm exponent = the helicopters'");
    tu_close(iso_newac_fit_eval(&f, 20000), 210, 1e-12, 0, "compound rpm at 20000 lb");
    tu_check(iso_newac_fit_relation(ISO_NEWAC_N_RELATIONS, ISO_NEWAC_RT, 0, &f, msg, sizeof msg) == ISO_ERR_INVALID,
             "unknown relation refused (%s)", msg);
    tu_check(iso_newac_fit_relation(ISO_NEWAC_ROTOR_RPM, (iso_newac_config)7, 0, &f, msg, sizeof msg) == ISO_ERR_INVALID,
             "unknown config refused (%s)", msg);
}

/* Every case of the family, at its gross weight, config and family
 * (compound: CS, CT), reproduces its published inputs. Tolerance rule, per
 * relation: |ln(generated / published)| <= 3 s + 0.005, s the relation's rms
 * log residual (0 for the compound's one-point relations) and 0.005 for the
 * printed digits (the inputs print 3 to 5 significant digits). A case
 * outside is an outlier; the outliers are listed and counted. */
static void test_reproduce(void)
{
    int checked = 0, outliers = 0, x_offsets = 0;
    for (size_t i = 0; i < NEWAC_FAMILY_N; i++) {
        const newac_case *c = &newac_family[i];
        iso_newac_settings s;
        iso_newac_settings_default(&s);
        s.gross_weight = c->gross_weight_lb * ISO_LBF;
        s.blades = c->blades;
        s.config = strcmp(c->upper, "RET") ? ISO_NEWAC_RT : ISO_NEWAC_RET;
        s.compound = c->code[0] == 'C';
        iso_newac_design d;
        char msg[256];
        if (!tu_check(iso_newac_design_make(&s, &d, msg, sizeof msg) == ISO_OK, "case %d design: %s", c->case_no, msg))
            continue;
        const double i2 = ISO_SLUG * ISO_FT * ISO_FT;
        struct {
            iso_newac_relation r;
            double gen, pub;
        } v[] = {
            {ISO_NEWAC_ROTOR_RPM, d.rotor_omega_fit / ISO_RPM, c->rotor_rpm},
            {ISO_NEWAC_UPPER_WEIGHT, d.upper_weight_n / ISO_LBF, c->m_R_slug * 32.2},
            {ISO_NEWAC_I_SX, d.aircraft_inertia[0] / i2, c->I_S_slugft2[0]},
            {ISO_NEWAC_I_SY, d.aircraft_inertia[1] / i2, c->I_S_slugft2[1]},
            {ISO_NEWAC_I_SZ, d.aircraft_inertia[2] / i2, c->I_S_slugft2[2]},
            {ISO_NEWAC_I_RX, d.upper_inertia[0] / i2, c->I_R_slugft2[0]},
            {ISO_NEWAC_I_RY, d.upper_inertia[1] / i2, c->I_R_slugft2[1]},
            {ISO_NEWAC_I_RZ, d.upper_inertia[2] / i2, c->I_R_slugft2[2]},
            {ISO_NEWAC_HUB_Z, d.hub_z / ISO_FT, c->hub_sys_ft[2]},
            {ISO_NEWAC_HUB_ABOVE_UPPER, (d.hub_z - d.upper_cg_z) / ISO_FT, c->hub_upper_ft[2]},
            {ISO_NEWAC_ISO_SPACING, d.spacing / ISO_FT, c->iso_half_y_ft},
        };
        for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
            const iso_newac_fit *f = &d.fit[v[k].r];
            double res = log(v[k].gen / v[k].pub), tol = 3 * f->scatter + 0.005;
            checked++;
            if (!(fabs(res) <= tol)) {
                outliers++;
                printf("  outlier: case %d (%s %s, %g lb) %s: generated %.6g, published %.6g (%+.1f %%; "
                       "tolerance 3 x %.4f + 0.005 = %.4f in ln)\n",
                       c->case_no, c->code, c->upper, c->gross_weight_lb, f->name, v[k].gen, v[k].pub,
                       100 * (v[k].gen / v[k].pub - 1), f->scatter, tol);
            }
        }
        /* What no relation covers: the family's upper cg sits under the hub
         * except in RET cases, where it moves in x with no relation to the
         * gross weight; the generated cg is under the hub. */
        double x_pub = c->hub_sys_ft[0] - c->hub_upper_ft[0];
        if (x_pub != 0) x_offsets++;
        /* The same four DAVIs, rho and j rule as every case. */
        tu_check(c->n_isolators == 4 && fabs(c->I0_over_Mr2 - (1 - c->R_over_r) * (1 - c->R_over_r) / 3) < 1e-3,
                 "case %d: 4 isolators, uniform bars (j = (1 - rho)^2/3)", c->case_no);
    }
    printf("  reproduction: %d values over 38 cases, %d outliers\n", checked, outliers);
    tu_check(checked == 38 * 11, "11 relations checked at 38 cases (%d)", checked);
    /* 0 outliers: the inertias and upper-body weights are exact power laws
     * of the family (scatter <= 0.07 %), the rpm within 0.3 %; the heights
     * and the spacing scatter 8-23 %, and every case, the transient case 34
     * too (its hub 1 ft above the upper cg against 0.5 ft in case 4 at the
     * same weight: -0.60 in ln, 3 s + 0.005 = 0.614), lies inside 3 s. */
    tu_check(outliers == 0, "outliers at 3 s + 0.005: %d (expected 0)", outliers);
    tu_check(x_offsets == 14, "cases whose upper cg is off the hub in x (not generated): %d (cases 14-24, 30-32: 14)",
             x_offsets);
}

/* Settings, the gross-weight parser, warnings. */
static void test_settings(void)
{
    iso_newac_settings s;
    char msg[256];
    iso_newac_settings_default(&s);
    tu_check(s.gross_weight == 0 && s.blades == 0 && s.rotor_omega == 0 && s.config == ISO_NEWAC_RT &&
                 s.compound == 0,
             "defaults: gross weight and blades unset, rpm from the family, RT, helicopter");
    tu_close(s.static_deflection, 0.10 * ISO_IN, 1e-15, 0, "default static deflection 0.10 in");
    tu_check(iso_newac_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "gross_weight"),
             "unset gross weight refused (%s)", msg);
    s.gross_weight = 16800 * ISO_LBF;
    tu_check(iso_newac_settings_validate(&s, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "blades"),
             "unset blades refused (%s)", msg);
    s.blades = 4;
    tu_check(iso_newac_settings_validate(&s, msg, sizeof msg) == ISO_OK, "valid settings (%s)", msg);
    iso_newac_settings b = s;
    b.rotor_omega = -1;
    tu_check(iso_newac_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "rotor_omega"),
             "negative rpm refused (%s)", msg);
    b = s;
    b.gross_weight = NAN;
    tu_check(iso_newac_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID, "nan gross weight refused");
    b = s;
    b.config = (iso_newac_config)2;
    tu_check(iso_newac_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID && strstr(msg, "config"),
             "bad config refused (%s)", msg);
    b = s;
    b.static_deflection = 0;
    tu_check(iso_newac_settings_validate(&b, msg, sizeof msg) == ISO_ERR_INVALID &&
                 strstr(msg, "static_deflection"),
             "zero static deflection refused (%s)", msg);

    struct {
        const char *text;
        double n;
    } ok[] = {{"16800 lbf", 16800 * ISO_LBF}, {"16800", 16800 * ISO_LBF}, {"16800 lb", 16800 * ISO_LBF},
              {"7620 kgf", 7620 * ISO_G0},    {" 7620kgf ", 7620 * ISO_G0}, {"74.7 kN", 74700},
              {"7620 kg", 7620 * ISO_G0},     {"8.4 kip", 8400 * ISO_LBF}};
    for (size_t k = 0; k < sizeof ok / sizeof ok[0]; k++) {
        double w = 0;
        iso_status st = iso_newac_parse_gross_weight(ok[k].text, &w, msg, sizeof msg);
        tu_check(st == ISO_OK, "parse \"%s\" (%s)", ok[k].text, st == ISO_OK ? "" : msg);
        tu_close(w, ok[k].n, 1e-12, 0, "\"%s\" in N", ok[k].text);
    }
    const char *bad[] = {"", "abc", "12 ft", "kgf", "nan", "16800 lbf/ft", "1e999 lbf", "12 kgf x", "inf"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        double w = 0;
        iso_status st = iso_newac_parse_gross_weight(bad[k], &w, msg, sizeof msg);
        tu_check(st == ISO_ERR_INVALID && strstr(msg, "gross weight"), "\"%s\" refused (%s)", bad[k], msg);
    }

    iso_newac_design d;
    tu_check(iso_newac_design_make(&s, &d, msg, sizeof msg) == ISO_OK && !d.extrapolated && !d.warning[0],
             "16800 lb, 4 blades: no warning ('%s')", d.warning);
    /* The start rules. */
    tu_close(d.lower_weight_n / (4 * d.k), 0.10 * ISO_IN, 1e-12, 0, "static deflection W_F / 4K = 0.10 in");
    {
        double mr = d.upper_weight_n / d.gravity, mf = d.lower_weight_n / d.gravity, me = mr * mf / (mr + mf);
        tu_close(sqrt(4 * d.kx / me) / d.rotor_omega, sqrt(1.05 * 4 / sqrt(2.0)), 1e-12, 0,
                 "Kx: the relative x mode at sqrt(1.05 x N/sqrt 2) per rev");
    }
    tu_check(d.rho == -6 && d.rho_cases == 22, "R/r -6, the family's most common (%g, %d cases)", d.rho, d.rho_cases);
    tu_close(d.j, 49.0 / 3, 1e-15, 0, "j uniform");
    double wt = d.tune_omega;
    tu_close(d.bar_mass * wt * wt * (d.rho * (d.rho - 1) + d.j), d.k, 1e-12, 0, "bar mass from the tuning rule");
    tu_close(d.tune_omega, 4 * d.rotor_omega, 1e-15, 0, "tuned to N/rev");
    b = s;
    b.gross_weight = 500 * ISO_LBF;
    tu_check(iso_newac_design_make(&b, &d, msg, sizeof msg) == ISO_OK && d.extrapolated &&
                 strstr(d.warning, "outside the 1968 family's 2000-100000 lb"),
             "500 lb: extrapolation warning ('%s')", d.warning);
    char *text = NULL;
    tu_check(iso_newac_spec_text(&b, &text, NULL, msg, sizeof msg) == ISO_OK && text && strstr(text, "# WARNING: gross weight 500 lb"),
             "500 lb: warning in the header");
    free(text);
    /* 100 lb: the relations give a lower body with a negative roll inertia;
     * refused, naming the lightest weight that builds. That weight is
     * checked from both sides: the spec at 1.01 x it loads and builds, the
     * spec at 0.99 x it is refused. */
    b = s;
    b.gross_weight = 100 * ISO_LBF;
    text = NULL;
    iso_status st = iso_newac_spec_text(&b, &text, NULL, msg, sizeof msg);
    const char *from = strstr(msg, "below about ");
    double w_min = from ? atof(from + 12) : NAN;
    tu_check(st == ISO_ERR_INVALID && !text && strstr(msg, "gross_weight 100 lbf") &&
                 strstr(msg, "lower-body inertia") && strstr(msg, "not positive definite") && w_min > 100 &&
                 w_min < 2000,
             "100 lb: refused, with the lightest weight that builds (%s)", msg);
    if (w_min > 100 && w_min < 2000) {
        for (int side = 0; side < 2; side++) {
            b.gross_weight = w_min * (side ? 1.01 : 0.99) * ISO_LBF;
            text = NULL;
            st = iso_newac_spec_text(&b, &text, NULL, msg, sizeof msg);
            int builds = 0;
            if (st == ISO_OK) {
                iso_spec *sp = iso_spec_create();
                iso_model *m = iso_model_create();
                builds = iso_spec_load_string(sp, text, strlen(text), "w", NULL) == ISO_OK &&
                         iso_model_build(m, iso_spec_model_def(sp)) == ISO_OK;
                iso_model_destroy(m);
                iso_spec_destroy(sp);
            }
            tu_check(side ? st == ISO_OK && builds : st == ISO_ERR_INVALID,
                     "%.4g lb (%s the stated %.4g lb): %s", b.gross_weight / ISO_LBF, side ? "above" : "below", w_min,
                     side ? "written and builds" : "refused");
            free(text);
        }
    }
    b = s;
    b.blades = 9;
    tu_check(iso_newac_design_make(&b, &d, msg, sizeof msg) == ISO_OK && !d.extrapolated &&
                 strstr(d.warning, "9 blades is outside the 1968 helicopter family's 2-7"),
             "9 blades: warning ('%s')", d.warning);
    b = s;
    b.compound = 1;
    tu_check(iso_newac_design_make(&b, &d, msg, sizeof msg) == ISO_OK, "compound design");
    tu_close(d.tune_omega, 0.925 * 4 * d.rotor_omega, 1e-15, 0, "compound: tuned mid-range, 0.925 N/rev");
    b.rotor_omega = 258 * ISO_RPM;
    iso_newac_design_make(&b, &d, msg, sizeof msg);
    tu_check(d.rotor_omega_given && d.rotor_omega == 258 * ISO_RPM && d.rotor_omega_fit != d.rotor_omega,
             "given rpm used, the relation's kept");
    tu_check(iso_newac_spec_text(NULL, &text, NULL, msg, sizeof msg) == ISO_ERR_INVALID && text == NULL,
             "NULL settings refused");
    tu_check(iso_newac_write_spec(&s, NULL, msg, sizeof msg) == ISO_ERR_INVALID, "NULL stream refused");
}

/* A generated spec: loads, matches its design, has no mechanism, solves with
 * E(N/rev) > 1 (finite in x and pitch; the tuned bars' notch in z, y, roll
 * for a helicopter), and optionally optimizes to "optimal". */
static int start_below_one; /* starts with E(N/rev) <= 1 in x or pitch */

static void check_spec(double gw_lb, int blades, iso_newac_config cfg, int compound, int optimize)
{
    char label[96];
    snprintf(label, sizeof label, "%g lb, %d blades, %s%s", gw_lb, blades, cfg ? "RET" : "RT",
             compound ? ", compound" : "");
    iso_newac_settings s;
    iso_newac_settings_default(&s);
    s.gross_weight = gw_lb * ISO_LBF;
    s.blades = blades;
    s.config = cfg;
    s.compound = compound;
    char msg[1024], *text = NULL;
    size_t len = 0;
    iso_newac_design d;
    if (!tu_check(iso_newac_design_make(&s, &d, msg, sizeof msg) == ISO_OK &&
                      iso_newac_spec_text(&s, &text, &len, msg, sizeof msg) == ISO_OK && text && len == strlen(text),
                  "%s: spec text (%s)", label, msg))
        return;
    iso_spec *spec = iso_spec_create();
    iso_model *m = iso_model_create();
    iso_problem *p = NULL;
    iso_solution sol;
    memset(&sol, 0, sizeof sol);
    iso_status st = iso_spec_load_string(spec, text, len, "<new>", NULL);
    if (!tu_check(st == ISO_OK, "%s: loads (%s)", label, iso_spec_message(spec))) goto done;
    const iso_model_def *def = iso_spec_model_def(spec);
    const iso_case *c = iso_spec_case(spec);
    tu_check(def->n_elements == 12 && iso_spec_has_design(spec), "%s: 12 elements and a design", label);
    tu_close(c->rotor_omega, d.rotor_omega, 1e-5, 0, "%s: rotor speed", label);
    tu_close(def->upper.mass + def->lower.mass, d.gross_weight_n / d.gravity, 1e-9, 0, "%s: total mass", label);
    tu_close(def->upper.mass, d.upper_weight_n / d.gravity, 1e-5, 0, "%s: upper mass", label);
    tu_close(def->upper.inertia[0], d.upper_inertia[0], 1e-5, 0, "%s: upper Ixx", label);
    tu_close(def->reference.inertia[4], d.aircraft_inertia[1], 1e-5, 0, "%s: aircraft Iyy", label);
    tu_close(def->hub[2], d.hub_z, 1e-5, 0, "%s: hub z", label);
    tu_close(def->upper.cg[2], d.upper_cg_z, 1e-5, 0, "%s: upper cg z", label);
    tu_close(def->elements[0].k, d.k, 1e-5, 0, "%s: K", label);
    tu_close(def->elements[0].point[2], d.upper_cg_z - d.spacing, 1e-5, 1e-9, "%s: isolator height", label);
    if (!tu_check(iso_model_build(m, def) == ISO_OK, "%s: builds (%s)", label, iso_model_message(m))) goto done;
    size_t nmech = 9;
    int dirs[ISO_NDIR];
    st = iso_model_mechanisms(m, NULL, &nmech, dirs, msg, sizeof msg);
    tu_check(st == ISO_OK && nmech == 0, "%s: no mechanism (%zu: %s)", label, nmech, msg);
    st = iso_solve(m, c, NULL, &sol, msg, sizeof msg);
    if (!tu_check(st == ISO_OK, "%s: solves (%s)", label, msg)) goto done;
    tu_close(sol.static_deflection_m, 0.10 * ISO_IN, 1e-5, 0, "%s: static deflection 0.10 in", label);
    tu_close(sol.isolator_mass_kg, 4 * d.bar_mass, 1e-5, 0, "%s: bar mass from the tuning rule", label);
    int h = 1; /* N/rev */
    tu_check(!strcmp(sol.harmonics[h].label, "N/rev"), "%s: harmonic 1 is N/rev", label);
    const int fin[] = {ISO_X, ISO_PITCH}, tuned[] = {ISO_Z, ISO_Y, ISO_ROLL};
    for (int k = 0; k < 2; k++) {
        double E = sol.effectivity[h][fin[k]];
        tu_check(isfinite(E), "%s: E_%s(N/rev) = %g finite", label, iso_direction_name(fin[k]), E);
        if (!(E > 1)) {
            start_below_one++;
            printf("  start below 1: %s: E_%s(N/rev) = %.4g (elastic mode 5, pitch here, at %.4g Hz, N/rev %.4g Hz)\n",
                   label, iso_direction_name(fin[k]), E, sol.frequency_hz[4], sol.harmonics[h].omega / ISO_HZ);
        }
    }
    for (int k = 0; k < 3; k++) {
        double E = sol.effectivity[h][tuned[k]];
        /* Helicopter: exact tuning, a notch (INFINITY); compound: tuned at
         * 0.925 N/rev, finite. */
        tu_check(E > 1 && (compound ? isfinite(E) : isinf(E)), "%s: E_%s(N/rev) = %g (%s)", label,
                 iso_direction_name(tuned[k]), E, compound ? "finite > 1" : "the notch");
    }
    if (optimize) {
        p = iso_problem_create();
        st = iso_problem_setup(p, spec);
        if (!tu_check(st == ISO_OK, "%s: problem setup (%s)", label, iso_problem_message(p))) goto done;
        iso_opt_settings os;
        iso_spec_optimizer_settings(spec, &os);
        iso_opt_result r;
        st = iso_optimize(p, &os, &r, msg, sizeof msg);
        tu_check(st == ISO_OK && r.outcome == ISO_OPT_OPTIMAL, "%s: optimize optimal (%s: %s)", label,
                 st == ISO_OK ? iso_opt_outcome_name(r.outcome) : msg, r.reason);
        tu_check(r.max_violation <= 1e-6 && r.f <= 1 + 1e-9, "%s: feasible and no heavier than the start (f %g)",
                 label, r.f);
        iso_opt_result_free(&r);
    }
done:
    iso_solution_free(&sol);
    iso_problem_destroy(p);
    iso_model_destroy(m);
    iso_spec_destroy(spec);
    free(text);
}

static void test_api_null(void)
{
    tu_check(isnan(iso_newac_fit_eval(NULL, 16800)), "fit_eval(NULL): NAN, not a crash");
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_table();
    test_fits();
    test_reproduce();
    test_settings();
    /* optimize: the brief's gross weights, both configs, 4 blades; other
     * blade counts at 16,800 lb; the compound at its 1968 blade counts. */
    const double gws[] = {2000, 5000, 16800, 40000};
    for (size_t i = 0; i < 4; i++)
        for (int cfg = 0; cfg < 2; cfg++) check_spec(gws[i], 4, (iso_newac_config)cfg, 0, 1);
    for (int b = 2; b <= 7; b++) check_spec(16800, b, ISO_NEWAC_RT, 0, 1);
    for (int b = 4; b <= 6; b++) check_spec(20000, b, ISO_NEWAC_RT, 1, 1);
    check_spec(20000, 4, ISO_NEWAC_RET, 1, 1);
    check_spec(16800, 4, ISO_NEWAC_RT, 1, 1);
    check_spec(2000, 2, ISO_NEWAC_RT, 0, 1);
    /* extrapolated: loads, solves, no mechanism */
    check_spec(500, 3, ISO_NEWAC_RT, 0, 0);
    check_spec(300000, 6, ISO_NEWAC_RET, 0, 0);
    /* the 1968 gross weights at each case's blades and config */
    for (size_t i = 0; i < NEWAC_FAMILY_N; i++) {
        const newac_case *c = &newac_family[i];
        check_spec(c->gross_weight_lb, c->blades, strcmp(c->upper, "RET") ? ISO_NEWAC_RT : ISO_NEWAC_RET,
                   c->code[0] == 'C', 0);
    }
    /* The start's E(N/rev) in x and pitch exceeds 1 except where the
     * upper body's pitch mode on the vertical springs (set by the 0.10 in
     * rule, the spacing and the inertias) falls just below N/rev: 2000 lb
     * with 2 blades (cases 1 and 33, and the optimize run above: the
     * optimizer restores E >= 1) and 500 lb with 3 blades (extrapolated). */
    tu_check(start_below_one == 4, "starts with E(N/rev) <= 1 in x or pitch: %d (expected 4: 2000 lb 2 blades x 3, "
             "500 lb 3 blades)", start_below_one);
    test_api_null();
    return tu_done();
}
