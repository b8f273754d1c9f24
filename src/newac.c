/* A new aircraft from its gross weight (`isotune new`, docs/new.md): the
 * 1968 Kaman DAVI family's statistical relations, fitted here from the
 * compiled table of its inputs (newac_table.h), and the starting spec that
 * follows from them. */
#include "internal.h"
#include "newac_table.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The family's gravity: its weights are its masses times 32.2 ft/s^2. */
#define NEWAC_G_FT 32.2
/* slug ft^2 in kg m^2. */
#define NEWAC_SLUGFT2 (ISO_SLUG * ISO_FT * ISO_FT)
/* The compound cases' rotor speed range (the 1968 report: 85-100 %) and the
 * speed their bars are tuned at, mid-range. */
#define NEWAC_RANGE_LOW 0.85
#define NEWAC_COMPOUND_TUNE 0.925

static const struct {
    const char *name, *column, *unit;
} relation_info[ISO_NEWAC_N_RELATIONS] = {
    {"rotor speed", "rotor_rpm", "rpm"},
    {"upper-body weight", "m_R_slug x 32.2", "lb"},
    {"aircraft roll inertia", "I_Sx_slugft2", "slug ft^2"},
    {"aircraft pitch inertia", "I_Sy_slugft2", "slug ft^2"},
    {"aircraft yaw inertia", "I_Sz_slugft2", "slug ft^2"},
    {"upper-body roll inertia", "I_Rx_slugft2", "slug ft^2"},
    {"upper-body pitch inertia", "I_Ry_slugft2", "slug ft^2"},
    {"upper-body yaw inertia", "I_Rz_slugft2", "slug ft^2"},
    {"hub height above the aircraft cg", "hub_z_sys_ft", "ft"},
    {"hub height above the upper-body cg", "hub_z_upper_ft", "ft"},
    {"isolator half spacing", "iso_y_ft (largest |y|)", "ft"},
};

static int per_config(iso_newac_relation r)
{
    return r == ISO_NEWAC_UPPER_WEIGHT || r == ISO_NEWAC_I_RX || r == ISO_NEWAC_I_RY ||
           r == ISO_NEWAC_I_RZ;
}

static double relation_value(const newac_case *c, iso_newac_relation r)
{
    switch (r) {
    case ISO_NEWAC_ROTOR_RPM: return c->rotor_rpm;
    case ISO_NEWAC_UPPER_WEIGHT: return c->m_R_slug * NEWAC_G_FT;
    case ISO_NEWAC_I_SX: return c->I_S_slugft2[0];
    case ISO_NEWAC_I_SY: return c->I_S_slugft2[1];
    case ISO_NEWAC_I_SZ: return c->I_S_slugft2[2];
    case ISO_NEWAC_I_RX: return c->I_R_slugft2[0];
    case ISO_NEWAC_I_RY: return c->I_R_slugft2[1];
    case ISO_NEWAC_I_RZ: return c->I_R_slugft2[2];
    case ISO_NEWAC_HUB_Z: return c->hub_sys_ft[2];
    case ISO_NEWAC_HUB_ABOVE_UPPER: return c->hub_upper_ft[2];
    case ISO_NEWAC_ISO_SPACING: return c->iso_half_y_ft;
    default: return NAN;
    }
}

/* The sample of a relation: the steady cases of the family (HS or CS; the
 * transient cases repeat steady aircraft), one point per distinct aircraft:
 * per gross weight, and per config where the relation depends on it. The
 * first case of each gross weight stands for the others, which share its
 * aircraft columns (tests/test_newac.c checks that every case is within the
 * fit's scatter). */
static size_t relation_sample(iso_newac_relation r, iso_newac_config config, int compound,
                              double *gw, double *y, size_t cap)
{
    const char *code = compound ? "CS" : "HS";
    const char *upper = config == ISO_NEWAC_RET ? "RET" : "RT";
    size_t n = 0;
    for (size_t i = 0; i < NEWAC_FAMILY_N; i++) {
        const newac_case *c = &newac_family[i];
        if (strcmp(c->code, code) || (per_config(r) && strcmp(c->upper, upper))) continue;
        size_t k = 0;
        while (k < n && gw[k] != c->gross_weight_lb) k++;
        if (k < n || n == cap) continue;
        gw[n] = c->gross_weight_lb;
        y[n] = relation_value(c, r);
        n++;
    }
    return n;
}

iso_status iso_newac_fit_relation(iso_newac_relation r, iso_newac_config config, int compound,
                                  iso_newac_fit *out, char *msg, size_t msg_size)
{
    if (msg && msg_size) msg[0] = 0;
    if (!out) {
        iso_fmt(msg, msg_size, "no fit to fill");
        return ISO_ERR_INVALID;
    }
    if ((int)r < 0 || r >= ISO_NEWAC_N_RELATIONS) {
        iso_fmt(msg, msg_size, "unknown relation %d", (int)r);
        return ISO_ERR_INVALID;
    }
    if (config != ISO_NEWAC_RT && config != ISO_NEWAC_RET) {
        iso_fmt(msg, msg_size, "config must be RT or RET (got %d)", (int)config);
        return ISO_ERR_INVALID;
    }
    memset(out, 0, sizeof *out);
    out->name = relation_info[r].name;
    out->column = relation_info[r].column;
    out->unit = relation_info[r].unit;
    double gw[NEWAC_FAMILY_N], y[NEWAC_FAMILY_N];
    size_t n = relation_sample(r, config, compound != 0, gw, y, NEWAC_FAMILY_N);
    if (n == 0) {
        iso_fmt(msg, msg_size, "%s: no case of the family to fit", out->name);
        return ISO_ERR_INVALID;
    }
    out->n = n;
    out->gw_min_lb = out->gw_max_lb = gw[0];
    for (size_t i = 1; i < n; i++) {
        if (gw[i] < out->gw_min_lb) out->gw_min_lb = gw[i];
        if (gw[i] > out->gw_max_lb) out->gw_max_lb = gw[i];
    }
    if (n == 1) {
        /* One aircraft cannot set a slope: the helicopters' exponent, with
         * the line through the point, ln c = ln y - b ln GW. */
        iso_newac_fit h;
        iso_status st = iso_newac_fit_relation(r, config, 0, &h, msg, msg_size);
        if (st != ISO_OK) return st;
        out->exponent = h.exponent;
        out->coefficient = exp(log(y[0]) - h.exponent * log(gw[0]));
        out->exponent_borrowed = 1;
        return ISO_OK;
    }
    /* Least squares of ln y on ln GW, u = ln GW, v = ln y:
     *   b = sum (u - u_mean)(v - v_mean) / sum (u - u_mean)^2,
     *   ln c = v_mean - b u_mean,
     *   scatter = sqrt(sum r_i^2 / n), r_i = v_i - ln c - b u_i. */
    double um = 0, vm = 0;
    for (size_t i = 0; i < n; i++) {
        um += log(gw[i]);
        vm += log(y[i]);
    }
    um /= (double)n;
    vm /= (double)n;
    double suu = 0, suv = 0;
    for (size_t i = 0; i < n; i++) {
        double du = log(gw[i]) - um;
        suu += du * du;
        suv += du * (log(y[i]) - vm);
    }
    if (!(suu > 0)) {
        iso_fmt(msg, msg_size, "%s: the family has one gross weight only", out->name);
        return ISO_ERR_INVALID;
    }
    double b = suv / suu, lnc = vm - b * um, ss = 0;
    for (size_t i = 0; i < n; i++) {
        double ri = log(y[i]) - lnc - b * log(gw[i]);
        ss += ri * ri;
    }
    out->exponent = b;
    out->coefficient = exp(lnc);
    out->scatter = sqrt(ss / (double)n);
    return ISO_OK;
}

double iso_newac_fit_eval(const iso_newac_fit *fit, double gw_lb)
{
    if (!fit) return NAN;
    return fit->coefficient * pow(gw_lb, fit->exponent);
}

void iso_newac_settings_default(iso_newac_settings *s)
{
    memset(s, 0, sizeof *s);
    s->config = ISO_NEWAC_RT;
    s->static_deflection = 0.10 * ISO_IN;
}

iso_status iso_newac_settings_validate(const iso_newac_settings *s, char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0;
    if (!s) {
        iso_fmt(msg, ms, "no settings");
        return ISO_ERR_INVALID;
    }
    if (!(s->gross_weight >= 1 * ISO_LBF && s->gross_weight <= 1e9 * ISO_LBF)) {
        iso_fmt(msg, ms, "gross_weight must be from 1 lbf to 1e9 lbf (got %.6g lbf)", s->gross_weight / ISO_LBF);
        return ISO_ERR_INVALID;
    }
    if (s->blades < 1 || s->blades > 64) {
        iso_fmt(msg, ms, "blades must be an integer from 1 to 64 (the spec's rotor.blades range) (got %d)", s->blades);
        return ISO_ERR_INVALID;
    }
    if (!(s->rotor_omega == 0 || (s->rotor_omega >= 1 * ISO_RPM && s->rotor_omega <= 1e5 * ISO_RPM))) {
        iso_fmt(msg, ms, "rotor_omega must be 0 (from the family) or from 1 to 100000 rpm (got %g rad/s)",
                s->rotor_omega);
        return ISO_ERR_INVALID;
    }
    if (s->config != ISO_NEWAC_RT && s->config != ISO_NEWAC_RET) {
        iso_fmt(msg, ms, "config must be RT or RET (got %d)", (int)s->config);
        return ISO_ERR_INVALID;
    }
    if (s->compound != 0 && s->compound != 1) {
        iso_fmt(msg, ms, "compound must be 0 or 1 (got %d)", s->compound);
        return ISO_ERR_INVALID;
    }
    if (!(s->static_deflection > 0 && s->static_deflection <= 1)) {
        iso_fmt(msg, ms, "static_deflection must be > 0 and <= 1 m (got %g m)", s->static_deflection);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

static int ends_with_word(const char *s, const char *end, const char *word, const char **num_end)
{
    size_t n = strlen(word);
    const char *e = end;
    if ((size_t)(e - s) < n || strncmp(e - n, word, n)) return 0;
    e -= n;
    if (e > s && !isspace((unsigned char)e[-1]) && !isdigit((unsigned char)e[-1]) && e[-1] != '.') return 0;
    *num_end = e;
    return 1;
}

iso_status iso_newac_parse_gross_weight(const char *text, double *newtons, char *msg, size_t ms)
{
    static const char expects[] =
        "a gross weight such as \"16800 lbf\", \"7620 kgf\", \"74.7 kN\" or a bare number in lb";
    if (msg && ms) msg[0] = 0;
    if (!text || !newtons) {
        iso_fmt(msg, ms, "expected %s", expects);
        return ISO_ERR_INVALID;
    }
    const char *s = text, *e = text + strlen(text);
    while (*s && isspace((unsigned char)*s)) s++;
    while (e > s && isspace((unsigned char)e[-1])) e--;
    /* kgf is not a unit of the spec language; it is common for weights. */
    const char *ne;
    if (ends_with_word(s, e, "kgf", &ne)) {
        char buf[64], *end;
        size_t len = (size_t)(ne - s);
        if (len == 0 || len >= sizeof buf) goto bad;
        memcpy(buf, s, len);
        buf[len] = 0;
        double v = strtod(buf, &end);
        while (*end && isspace((unsigned char)*end)) end++;
        if (end == buf || *end || !isfinite(v)) goto bad;
        *newtons = v * ISO_G0;
        return ISO_OK;
    }
    char m2[256];
    iso_dimension force = {1, 1, -2}, mass = {1, 0, 0};
    double v;
    if (iso_units_parse(text, force, ISO_LBF, &v, m2, sizeof m2) == ISO_OK) {
        *newtons = v;
        return ISO_OK;
    }
    if (iso_units_parse(text, mass, NAN, &v, NULL, 0) == ISO_OK && isfinite(v)) {
        *newtons = v * ISO_G0;
        return ISO_OK;
    }
    iso_fmt(msg, ms, "expected %s (%s)", expects, m2);
    return ISO_ERR_INVALID;
bad:
    iso_fmt(msg, ms, "expected %s (got \"%s\")", expects, text);
    return ISO_ERR_INVALID;
}

static void add_warning(iso_newac_design *d, const char *fmt, ...)
{
    size_t len = strlen(d->warning);
    if (len && len + 2 < sizeof d->warning) {
        strcpy(d->warning + len, "; ");
        len += 2;
    }
    va_list ap;
    va_start(ap, fmt);
    iso_vfmt(d->warning + len, sizeof d->warning - len, fmt, ap);
    va_end(ap);
}

iso_status iso_newac_design_make(const iso_newac_settings *s, iso_newac_design *d, char *msg, size_t ms)
{
    iso_status st = iso_newac_settings_validate(s, msg, ms);
    if (st != ISO_OK) return st;
    if (!d) {
        iso_fmt(msg, ms, "no design to fill");
        return ISO_ERR_INVALID;
    }
    memset(d, 0, sizeof *d);
    for (int r = 0; r < ISO_NEWAC_N_RELATIONS; r++)
        if ((st = iso_newac_fit_relation((iso_newac_relation)r, s->config, s->compound, &d->fit[r], msg, ms)) !=
            ISO_OK)
            return st;
    const double gw = s->gross_weight / ISO_LBF;
    double y[ISO_NEWAC_N_RELATIONS];
    for (int r = 0; r < ISO_NEWAC_N_RELATIONS; r++) y[r] = iso_newac_fit_eval(&d->fit[r], gw);
    d->gross_weight_n = s->gross_weight;
    d->gravity = NEWAC_G_FT * ISO_FT;
    d->rotor_omega_fit = y[ISO_NEWAC_ROTOR_RPM] * ISO_RPM;
    d->rotor_omega_given = s->rotor_omega > 0;
    d->rotor_omega = d->rotor_omega_given ? s->rotor_omega : d->rotor_omega_fit;
    d->upper_weight_n = y[ISO_NEWAC_UPPER_WEIGHT] * ISO_LBF;
    d->lower_weight_n = d->gross_weight_n - d->upper_weight_n;
    for (int k = 0; k < 3; k++) {
        d->aircraft_inertia[k] = y[ISO_NEWAC_I_SX + k] * NEWAC_SLUGFT2;
        d->upper_inertia[k] = y[ISO_NEWAC_I_RX + k] * NEWAC_SLUGFT2;
    }
    d->hub_z = y[ISO_NEWAC_HUB_Z] * ISO_FT;
    d->upper_cg_z = (y[ISO_NEWAC_HUB_Z] - y[ISO_NEWAC_HUB_ABOVE_UPPER]) * ISO_FT;
    d->spacing = y[ISO_NEWAC_ISO_SPACING] * ISO_FT;
    /* Static deflection as the library defines it (docs/spec.md): the lower
     * body's weight over the total vertical rate, delta_s = W_F / (4 K). */
    d->static_deflection = s->static_deflection;
    d->k = d->lower_weight_n / (4 * s->static_deflection);
    /* Kx: the in-plane mounts carry no static load; the longitudinal
     * relative mode, omega_x^2 = 4 Kx / m_e (m_e = m_R m_F / (m_R + m_F), the
     * two bodies' relative mass), is put at the geometric mean of the
     * lowest natural frequency the criteria allow (1.05/rev) and the
     * highest that still isolates at N/rev (N/rev / sqrt 2). */
    {
        double mr = d->upper_weight_n / d->gravity, mf = d->lower_weight_n / d->gravity;
        double me = mr * mf / (mr + mf);
        double wx = sqrt(1.05 * s->blades / sqrt(2.0)) * d->rotor_omega;
        d->kx = me * wx * wx / 4;
        /* inside the design variable's bounds [0.01 K, 100 K] */
        if (d->kx < 0.02 * d->k) d->kx = 0.02 * d->k;
        if (d->kx > 50 * d->k) d->kx = 50 * d->k;
    }
    /* R/r: the family's most common value (its bars are all uniform). */
    int best = 0;
    for (size_t i = 0; i < NEWAC_FAMILY_N; i++) {
        int cnt = 0;
        for (size_t k = 0; k < NEWAC_FAMILY_N; k++) cnt += newac_family[k].R_over_r == newac_family[i].R_over_r;
        if (cnt > best) {
            best = cnt;
            d->rho = newac_family[i].R_over_r;
        }
    }
    d->rho_cases = best;
    d->j = (1 - d->rho) * (1 - d->rho) / 3;
    double wn = s->blades * d->rotor_omega;
    d->tune_omega = s->compound ? NEWAC_COMPOUND_TUNE * wn : wn;
    /* Tuning rule: omega_t^2 = K / (M [rho(rho - 1) + j]). */
    d->bar_mass = d->k / (d->tune_omega * d->tune_omega * (d->rho * (d->rho - 1) + d->j));
    if (!(d->upper_weight_n < d->gross_weight_n) || !(d->upper_cg_z > 0)) {
        iso_fmt(msg, ms, "the family's relations give no valid aircraft at %g lb", gw);
        return ISO_ERR_INVALID;
    }
    /* The family's range is the helicopters' (the compound relations take
     * their exponents). */
    iso_newac_fit hh;
    const iso_newac_fit *h = &d->fit[ISO_NEWAC_I_SX];
    if (s->compound) {
        if ((st = iso_newac_fit_relation(ISO_NEWAC_I_SX, s->config, 0, &hh, msg, ms)) != ISO_OK) return st;
        h = &hh;
    }
    if (gw < h->gw_min_lb * (1 - 1e-12) || gw > h->gw_max_lb * (1 + 1e-12)) {
        d->extrapolated = 1;
        add_warning(d, "gross weight %.6g lb is outside the 1968 family's %.6g-%.6g lb: the relations are extrapolated",
                    gw, h->gw_min_lb, h->gw_max_lb);
    }
    int bmin = 1000, bmax = 0;
    for (size_t i = 0; i < NEWAC_FAMILY_N; i++)
        if (!strcmp(newac_family[i].code, s->compound ? "CS" : "HS")) {
            if (newac_family[i].blades < bmin) bmin = newac_family[i].blades;
            if (newac_family[i].blades > bmax) bmax = newac_family[i].blades;
        }
    if (s->blades < bmin || s->blades > bmax)
        add_warning(d, "%d blades is outside the 1968 %s family's %d-%d", s->blades,
                    s->compound ? "compound" : "helicopter", bmin, bmax);
    /* A given rpm far from the family's moves N/rev, and the bar mass goes
     * as 1 / (N Omega)^2: at 1 rpm the bars would weigh 300 x the aircraft. */
    if (d->rotor_omega_given && (d->rotor_omega < 0.5 * d->rotor_omega_fit || d->rotor_omega > 2 * d->rotor_omega_fit))
        add_warning(d, "%.6g rpm is %.3g x the family's %.6g rpm at this weight: the bars scale as 1/rpm^2",
                    d->rotor_omega / ISO_RPM, d->rotor_omega / d->rotor_omega_fit, d->rotor_omega_fit / ISO_RPM);
    double bars_w = 4 * d->bar_mass * d->gravity;
    if (bars_w > 0.1 * d->gross_weight_n)
        add_warning(d, "the four bars weigh %.4g lb, %.3g %% of the gross weight: no practical isolator",
                    bars_w / ISO_LBF, 100 * bars_w / d->gross_weight_n);
    return ISO_OK;
}

/* ---- The spec text ------------------------------------------------------ */

static void fit_comment(FILE *f, const char *indent, const char *what, const iso_newac_fit *fit)
{
    fprintf(f, "%s# %s = %.6g GW^%.5f %s (", indent, what, fit->coefficient, fit->exponent, fit->unit);
    if (fit->exponent_borrowed)
        fprintf(f, "n = 1: the compound aircraft at %.6g lb, with the helicopters' exponent; scatter unknown)\n",
                fit->gw_min_lb);
    else
        fprintf(f, "n = %zu, %.6g-%.6g lb, scatter +-%.2f %%)\n", fit->n, fit->gw_min_lb, fit->gw_max_lb,
                100 * (exp(fit->scatter) - 1));
}

static void write_text(FILE *f, const iso_newac_settings *s, const iso_newac_design *d)
{
    const double gw = d->gross_weight_n / ISO_LBF, ft = ISO_FT, i2 = NEWAC_SLUGFT2;
    const char *cfg = s->config == ISO_NEWAC_RET ? "RET" : "RT";
    const char *cfg_long = s->config == ISO_NEWAC_RET ? "rotor + engine + transmission" : "rotor + transmission";
    const double rpm = d->rotor_omega / ISO_RPM, a = d->spacing / ft;
    const double kl = d->k / (ISO_LBF / ft), kxl = d->kx / (ISO_LBF / ft);
    const double wf = d->lower_weight_n / ISO_LBF;
    const double bar_w = d->bar_mass * d->gravity / ISO_LBF;

    fprintf(f, "# A new %s generated by isotune %s (isotune new): a starting spec.\n",
            s->compound ? "compound helicopter" : "helicopter", iso_version());
    fprintf(f, "#   gross weight %.10g lb, %d blades, upper body %s (%s)%s\n", gw, s->blades, cfg, cfg_long,
            s->compound ? ", compound" : "");
    if (d->warning[0]) fprintf(f, "# WARNING: %s.\n", d->warning);
    fprintf(f,
            "# Every value below comes from a statistical relation y = c GW^b (GW the gross\n"
            "# weight in lb) fitted by least squares of ln y on ln GW to the 1968 Kaman DAVI\n"
            "# family (USAAVLABS TR 68-46, 38 cases; the project's transcription in\n"
            "# tests/data/kaman1968/inputs.csv), one point per distinct %s aircraft\n"
            "# (codes %s), or from a rule of the family. Scatter: the rms of the log\n"
            "# residuals as a +-%% factor. See docs/new.md.\n",
            s->compound ? "compound" : "helicopter", s->compound ? "CS" : "HS");
    if (s->compound)
        fprintf(f, "# The compound family is one aircraft (20,000 lb): its relations take the\n"
                   "# helicopters' exponents through that point.\n");
    fprintf(f,
            "# The start design: four two-dimensional DAVIs tuned to %s at %.3g in static\n"
            "# deflection; the design section tunes R/r, K, Kx and the isolator height for\n"
            "# the least bar weight under the 1968 criteria (isotune optimize).\n\n",
            s->compound ? "0.925 N/rev (mid-range)" : "N/rev", d->static_deflection / ISO_IN);
    fprintf(f, "isotune: 1\n");
    fprintf(f, "name: \"New %s: %.6g lb, %d blades, %s\"\n", s->compound ? "compound" : "helicopter", gw,
            s->blades, cfg);
    fprintf(f, "units: imperial\n");
    fprintf(f, "# the family's gravity: its masses are its weights over 32.2 ft/s^2\n");
    fprintf(f, "gravity: \"32.2 ft/s^2\"\n");
    if (d->rotor_omega_given) {
        fprintf(f, "# rotor speed: given; the family's relation gives %.6g rpm:\n", d->rotor_omega_fit / ISO_RPM);
        fit_comment(f, "", "rpm", &d->fit[ISO_NEWAC_ROTOR_RPM]);
    } else {
        fit_comment(f, "", "rotor speed: rpm", &d->fit[ISO_NEWAC_ROTOR_RPM]);
    }
    if (s->compound)
        fprintf(f, "# speed_range: the 1968 compound's 85-100 %% of the rotor speed\n"
                   "rotor: {blades: %d, speed: \"%.6g rpm\", speed_range: [\"%.6g rpm\", \"%.6g rpm\"]}\n",
                s->blades, rpm, NEWAC_RANGE_LOW * rpm, rpm);
    else
        fprintf(f, "rotor: {blades: %d, speed: \"%.6g rpm\"}\n", s->blades, rpm);

    fprintf(f, "aircraft:\n  weight: \"%.10g lbf\"\n", gw);
    fprintf(f, "  # inertia about the aircraft cg, slug ft^2:\n");
    fit_comment(f, "  ", "xx", &d->fit[ISO_NEWAC_I_SX]);
    fit_comment(f, "  ", "yy", &d->fit[ISO_NEWAC_I_SY]);
    fit_comment(f, "  ", "zz", &d->fit[ISO_NEWAC_I_SZ]);
    fprintf(f, "  inertia: {xx: %.6g, yy: %.6g, zz: %.6g}\n", d->aircraft_inertia[0] / i2,
            d->aircraft_inertia[1] / i2, d->aircraft_inertia[2] / i2);
    fprintf(f, "  parallel_axis: diagonal                  # the 1968 program: no products of inertia\n");
    fprintf(f, "upper:\n");
    fprintf(f, "  # upper body %s:\n", cfg);
    fit_comment(f, "  ", "weight", &d->fit[ISO_NEWAC_UPPER_WEIGHT]);
    fprintf(f, "  weight: \"%.6g lbf\"                 # %.4g %% of the gross weight\n", d->upper_weight_n / ISO_LBF,
            100 * d->upper_weight_n / d->gross_weight_n);
    fprintf(f, "  # inertia about the upper-body cg, slug ft^2:\n");
    fit_comment(f, "  ", "xx", &d->fit[ISO_NEWAC_I_RX]);
    fit_comment(f, "  ", "yy", &d->fit[ISO_NEWAC_I_RY]);
    fit_comment(f, "  ", "zz", &d->fit[ISO_NEWAC_I_RZ]);
    fprintf(f, "  inertia: {xx: %.6g, yy: %.6g, zz: %.6g}\n", d->upper_inertia[0] / i2, d->upper_inertia[1] / i2,
            d->upper_inertia[2] / i2);
    fprintf(f, "  # cg, ft from the aircraft cg: the hub height less the hub's height above\n"
               "  # the upper cg (both below); under the hub (the family's RT cases; its RET\n"
               "  # cases move it -2 to +1 ft in x with no relation to the gross weight)\n");
    fprintf(f, "  cg: [0, 0, %.6g]\n", d->upper_cg_z / ft);
    fit_comment(f, "", "hub height above the aircraft cg", &d->fit[ISO_NEWAC_HUB_Z]);
    fit_comment(f, "", "hub height above the upper cg", &d->fit[ISO_NEWAC_HUB_ABOVE_UPPER]);
    fprintf(f, "hub: [0, 0, %.6g]\n", d->hub_z / ft);
    fprintf(f, "isolators:\n");
    fprintf(f, "  # Four two-dimensional DAVIs (davi2d, as in every 1968 case) at (+-a, +-a, -a)\n"
               "  # from the upper cg (the family's square layout):\n");
    fit_comment(f, "  ", "a", &d->fit[ISO_NEWAC_ISO_SPACING]);
    fprintf(f, "  # K, each, vertical and lateral: the total vertical rate 4 K = W_F / delta_s,\n"
               "  #   W_F = %.6g lbf the lower body's weight (gross - upper), delta_s = %.6g in\n"
               "  #   (the static deflection as isotune reports it)\n",
            wf, d->static_deflection / ISO_IN);
    fprintf(f, "  # Kx, each, longitudinal: 4 Kx = m_e omega_x^2, the bodies' relative x mode\n"
               "  #   (m_e = m_R m_F / (m_R + m_F)) at sqrt(1.05 x N / sqrt 2) = %.4g per rev, between\n"
               "  #   the lowest mode the criteria allow and the highest that isolates at N/rev\n"
               "  #   (held within 0.02-50 x K; the family's Kx/K spans 0.15 to 52 with no\n"
               "  #   relation to the gross weight).\n"
               "  #   With the lateral springs these are the in-plane mounts: no relative motion\n"
               "  #   is left free (isotune check)\n",
            sqrt(1.05 * s->blades / sqrt(2.0)));
    fprintf(f, "  # rho = R/r: %.6g, the family's most common value (%d of its %zu cases);\n"
               "  #   j = (1 - rho)^2 / 3, a uniform bar (as every 1968 bar)\n",
            d->rho, d->rho_cases, (size_t)NEWAC_FAMILY_N);
    if (s->compound)
        fprintf(f, "  # tune: 0.925 N/rev = %.6g Hz, mid-range (the 1968 compound bars are tuned\n"
                   "  #   inside the 85-100 %% range): the bar mass follows K, R/r and j,\n",
                d->tune_omega / ISO_HZ);
    else
        fprintf(f, "  # tune: N/rev = %.6g Hz: the bar mass follows K, R/r and j,\n", d->tune_omega / ISO_HZ);
    fprintf(f, "  #   M = K / (omega^2 [rho (rho - 1) + j]) = %.6g slug each, %.6g lbf for the four\n",
            d->bar_mass / ISO_SLUG, 4 * bar_w);
    fprintf(f, "  - type: davi2d\n    name: DAVI\n    relative_to: upper_cg\n");
    fprintf(f, "    at: [[%.6g, %.6g, %.6g], [%.6g, %.6g, %.6g], [%.6g, %.6g, %.6g], [%.6g, %.6g, %.6g]]\n", -a, -a,
            -a, a, -a, -a, a, a, -a, -a, a, -a);
    fprintf(f, "    K: \"%.6g lbf/ft\"\n", kl);
    fprintf(f, "    Kx: \"%.6g lbf/ft\"\n", kxl);
    fprintf(f, "    rho: %.6g\n", d->rho);
    fprintf(f, "    j: %.6g\n", d->j);
    if (s->compound)
        fprintf(f, "    tune: \"%.6g Hz\"\n", d->tune_omega / ISO_HZ);
    else
        fprintf(f, "    tune: N/rev\n");

    const char *over = s->compound ? ", over: all" : "";
    fprintf(f, "# The tuning problem (docs/spec.md, \"Design problems\"), as the 1968 study posed it:\n"
               "# minimise the bar weight under its criteria. Variables: R/r with a uniform bar,\n"
               "# K (0.2-5 x the start) and Kx (0.01-100 x K) per DAVI, log-scaled, and the common\n"
               "# isolator height (3 a below the upper cg to level with it).\n%s",
            s->compound ? "# The criteria hold at both ends of the rpm range (two conditions: 100 % and 85 %).\n"
                        : "");
    fprintf(f, "design:\n");
    if (s->compound)
        fprintf(f, "  conditions:\n    - {name: nominal}\n    - {name: rpm85, speed: %.2f}\n", NEWAC_RANGE_LOW);
    fprintf(f, "  variables:\n");
    fprintf(f, "    - {name: R_over_r, field: rho, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], bounds: [-12, -2], j: uniform}\n");
    fprintf(f, "    - {name: K, field: K, elements: [\"DAVI-* vert\", \"DAVI-* lat\"], range: [0.2, 5], scale: log}\n");
    fprintf(f, "    - {name: Kx, field: K, elements: [\"DAVI-* long\"], bounds: [\"%.6g lbf/ft\", \"%.6g lbf/ft\"], scale: log}\n",
            0.01 * kl, 100 * kl);
    fprintf(f, "    - {name: z, field: z, elements: [\"DAVI-*\"], relative_to: upper_cg, bounds: [%.6g, 0]}\n", -3 * a);
    fprintf(f, "objective: isolator_weight                 # total bar weight (min)\n");
    fprintf(f, "constraints:                               # the 1968 criteria\n");
    fprintf(f, "  - {quantity: static_deflection, max: \"%.6g in\"%s}\n", d->static_deflection / ISO_IN, over);
    fprintf(f, "  - {quantity: effectivity, at: [1/rev], directions: [pitch, x, z, y, roll], min: 0.90%s}\n", over);
    fprintf(f, "  - {quantity: effectivity, at: [N/rev], directions: [pitch, x], min: 1.0%s}\n", over);
    fprintf(f, "  - {quantity: effectivity, at: [2N/rev, 3N/rev, 4N/rev], directions: [pitch, x, z, y, roll], min: 1.0%s}\n",
            over);
    fprintf(f, "  - {quantity: natural_frequencies, min: 1.05, of: 1/rev%s}\n", over);
    fprintf(f, "optimizer: {algorithm: \"nlopt:LD_SLSQP\", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}\n");
}

/* The spec text of s, unchecked (iso_newac_spec_text checks it). */
static iso_status spec_text_raw(const iso_newac_settings *s, char **text, size_t *len, char *msg, size_t ms);

/* Whether the text loads and its model builds; why not in msg. */
static int text_builds(const char *text, size_t len, char *msg, size_t ms)
{
    iso_spec *sp = iso_spec_create();
    iso_model *m = iso_model_create();
    int ok = 0;
    if (!sp || !m)
        iso_fmt(msg, ms, "out of memory");
    else if (iso_spec_load_string(sp, text, len, "new", NULL) != ISO_OK) {
        /* "new:L:C: key: ..." points into text the user never saw: keep the key. */
        const char *e = iso_spec_message(sp), *k = e;
        if (!strncmp(k, "new:", 4)) {
            k += 4;
            while (*k && *k != ' ') k++;
            if (*k == ' ') k++;
        }
        iso_fmt(msg, ms, "%s", *k ? k : e);
    }
    else if (iso_model_build(m, iso_spec_model_def(sp)) != ISO_OK)
        iso_fmt(msg, ms, "%s", iso_model_message(m));
    else
        ok = 1;
    iso_model_destroy(m);
    iso_spec_destroy(sp);
    return ok;
}

/* Whether the spec of s at gross weight w builds. */
static int builds_at(const iso_newac_settings *s, double w)
{
    iso_newac_settings t = *s;
    t.gross_weight = w;
    char *text = NULL, m[512];
    size_t n = 0;
    int ok = spec_text_raw(&t, &text, &n, m, sizeof m) == ISO_OK && text_builds(text, n, m, sizeof m);
    free(text);
    return ok;
}

iso_status iso_newac_spec_text(const iso_newac_settings *s, char **text, size_t *len, char *msg, size_t ms)
{
    iso_status st = spec_text_raw(s, text, len, msg, ms);
    if (st != ISO_OK) return st;
    /* The fitted power laws have different exponents, so far outside the
     * family they can give an aircraft whose lower body (the aircraft less
     * the upper body) has a negative inertia: at 100 lb, 3 blades, the
     * roll inertia is -0.04 slug ft^2. Such a spec would be refused by
     * solve; refuse it here, and say where the relations stop giving a
     * model (by bisection towards the family's range, where they do). */
    char why[512];
    if (text_builds(*text, len ? *len : strlen(*text), why, sizeof why)) return ISO_OK;
    free(*text);
    *text = NULL;
    if (len) *len = 0;
    double w = s->gross_weight, inside = w < 2000 * ISO_LBF ? 2000 * ISO_LBF : 100000 * ISO_LBF;
    double bad = w, good = inside;
    if (builds_at(s, good)) {
        for (int it = 0; it < 40 && fabs(good - bad) > 1e-3 * fabs(good); it++) {
            double mid = sqrt(bad * good); /* geometric: the relations are power laws */
            if (builds_at(s, mid)) good = mid;
            else bad = mid;
        }
        iso_fmt(msg, ms, "gross_weight %.6g lbf: %s about %.4g lbf the 1968 relations, extrapolated, give a model "
                "that does not build (with these options): %s", w / ISO_LBF, w < inside ? "below" : "above",
                good / ISO_LBF, why);
    } else {
        iso_fmt(msg, ms, "gross_weight %.6g lbf: the generated spec does not build (%s)", w / ISO_LBF, why);
    }
    return ISO_ERR_INVALID;
}

static iso_status spec_text_raw(const iso_newac_settings *s, char **text, size_t *len, char *msg, size_t ms)
{
    if (text) *text = NULL;
    if (len) *len = 0;
    if (msg && ms) msg[0] = 0;
    if (!text) {
        iso_fmt(msg, ms, "no text pointer");
        return ISO_ERR_INVALID;
    }
    iso_newac_design d;
    iso_status st = iso_newac_design_make(s, &d, msg, ms);
    if (st != ISO_OK) return st;
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    if (!f) {
        iso_fmt(msg, ms, "out of memory");
        return ISO_ERR_NOMEM;
    }
    write_text(f, s, &d);
    int bad = ferror(f);
    if (fclose(f) != 0 || bad || !buf) {
        free(buf);
        iso_fmt(msg, ms, "out of memory");
        return ISO_ERR_NOMEM;
    }
    *text = buf;
    if (len) *len = n;
    return ISO_OK;
}

iso_status iso_newac_write_spec(const iso_newac_settings *s, FILE *out, char *msg, size_t ms)
{
    if (!out) {
        iso_fmt(msg, ms, "no output stream");
        return ISO_ERR_INVALID;
    }
    char *text;
    size_t n;
    iso_status st = iso_newac_spec_text(s, &text, &n, msg, ms);
    if (st != ISO_OK) return st;
    size_t w = fwrite(text, 1, n, out);
    free(text);
    if (w != n || ferror(out)) {
        iso_fmt(msg, ms, "could not write the spec");
        return ISO_ERR_IO;
    }
    return ISO_OK;
}
