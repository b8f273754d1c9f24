/* The aircraft sections of a spec: rotor and harmonics, bodies (aircraft +
 * upper, or upper + lower), hub, response point, excitation and isolators.
 * Each section's allowed keys are the table just above its reader. */
#include "spec_internal.h"
#include "spec_units.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The spec's magnitude limits for kind k in the user's unit: "1e-60 to
 * 1e+60 kg", "6.85218e-62 to 6.85218e+58 slug". */
static const char *mag_range(const spec_ctx *c, su_kind k, char *buf, size_t bs)
{
    char lo[64], hi[64];
    spec_fmt_qty(c, k, SPEC_MAG_MIN, lo, sizeof lo);
    spec_fmt_qty(c, k, SPEC_MAG_MAX, hi, sizeof hi);
    const char *u = strchr(lo, ' ');
    iso_fmt(buf, bs, "%.*s to %s", u ? (int)(u - lo) : (int)strlen(lo), lo, hi);
    return buf;
}

/* An inertia's diagonal in the user's unit: "xx=-22.9 yy=1 zz=2 slug ft^2". */
static const char *inertia_text(const spec_ctx *c, const double I[9], char *buf, size_t bs)
{
    double f;
    const char *u = spec_qty_unit(c, SU_INERTIA, &f);
    iso_fmt(buf, bs, "xx=%.6g yy=%.6g zz=%.6g %s", I[0] / f, I[4] / f, I[8] / f, u);
    return buf;
}

/* A weight as a mass, W / g, held to the magnitudes of every input (a
 * tiny weight over a large gravity would leave them). */
static double spec_weight_mass(spec_ctx *c, const ynode *w)
{
    double m = spec_positive(c, w, SPEC_D_FORCE) / c->gravity;
    char b[2][96];
    if (!(m >= SPEC_MAG_MIN && m <= SPEC_MAG_MAX))
        SPEC_FAIL(c, w, "the mass weight/gravity is %s: out of the range isotune accepts (%s)",
                  spec_fmt_qty(c, SU_MASS, m, b[0], sizeof b[0]), mag_range(c, SU_MASS, b[1], sizeof b[1]));
    return m;
}

/* ------------------------------------------------------------------------ */
/* Rotor and harmonics                                                      */

static const spec_key rotor_keys[] = {
    {"blades", 1, "the number of blades, an integer"},
    {"speed", 1, "the rotor speed (rpm, or a frequency with its unit)"},
    {"speed_range", 0, "[low, high] rotor speeds"},
    {"lag_frequency", 0, "the blade lag frequency (0.2/rev, or a frequency with its unit)"},
    {"blade", 0, "a blade {mass, hinge_offset, cg_from_hinge, inertia} for the lag frequency"},
};

static const spec_key blade_keys[] = {
    {"mass", 1, "the blade mass (slug, lbm, kg)"},
    {"hinge_offset", 1, "the lag hinge's distance from the rotor axis (a length)"},
    {"cg_from_hinge", 1, "the blade cg's distance outboard of the hinge (a length)"},
    {"inertia", 1, "the blade's lag inertia about the hinge (slug ft^2, kg m^2)"},
    {"lag_stiffness", 0, "the lag hinge's spring per blade (lbf ft/rad, N m/rad)"},
    {"lag_damper", 0, "the lag damper per blade (lbf ft s/rad, N m s/rad)"},
};

/* rotor.blade: nu = Omega sqrt(a b m_b / I_b) (iso_lag_frequency_ratio). */
static double spec_blade_lag(spec_ctx *c, ynode *bl)
{
    spec_keys T = SPEC_KEYS(blade_keys);
    spec_need_map(c, bl, "a blade {mass, hinge_offset, cg_from_hinge, inertia}");
    double m, a, b, I;
    /* spec_get names a missing key itself: called inside SPEC_WITH_KEY the
     * path said "rotor.blade.mass.mass". */
    ynode *vm = spec_get(c, bl, T, "mass"), *va = spec_get(c, bl, T, "hinge_offset"),
          *vb = spec_get(c, bl, T, "cg_from_hinge"), *vi = spec_get(c, bl, T, "inertia");
    SPEC_WITH_KEY(c, "mass", m = spec_positive(c, vm, SPEC_D_MASS));
    SPEC_WITH_KEY(c, "hinge_offset", a = spec_nonneg(c, va, SPEC_D_LEN));
    SPEC_WITH_KEY(c, "cg_from_hinge", b = spec_positive(c, vb, SPEC_D_LEN));
    SPEC_WITH_KEY(c, "inertia", I = spec_positive(c, vi, SPEC_D_INERTIA));
    /* About the hinge I_b = I_cg + m b^2 >= m b^2: less is no blade (3 slug at
     * 5 ft with 1 slug ft^2 gave 2.74/rev). */
    if (I < m * b * b * (1 - 1e-12)) {
        char q0[96], q1[96];
        SPEC_FAILK(c, vi, "inertia", "the inertia about the hinge must be at least mass x cg_from_hinge^2 = %s (got %s)",
                   spec_fmt_qty(c, SU_INERTIA, m * b * b, q0, sizeof q0), spec_fmt_qty(c, SU_INERTIA, I, q1, sizeof q1));
    }
    double r = iso_lag_frequency_ratio(a, b, m, I);
    if (!isfinite(r) || !(r > 0)) SPEC_FAIL(c, bl, "the blade gives no lag frequency");
    spec_resonance_blade(c, bl, &T, m, a, b, I);
    spec_finish(c, bl, T);
    /* a lag spring K_zeta: nu^2 Omega^2 = (K_zeta + a m b Omega^2) / I */
    double W = c->sp->cas.rotor_omega, kz = c->sp->resonance.def.lag_stiffness;
    if (kz > 0) return sqrt((kz + a * m * b * W * W) / I);
    return r * W;
}

void spec_rotor(spec_ctx *c, ynode *rot)
{
    iso_spec *s = c->sp;
    spec_keys T = SPEC_KEYS(rotor_keys);
    ynode *v;
    spec_need_map(c, rot, "a rotor {blades, speed}");
    ynode *b = spec_get(c, rot, T, "blades");
    SPEC_WITH_KEY(c, "blades", s->cas.blades = (int)spec_integer(c, b, 1, 64));
    ynode *sp = spec_get(c, rot, T, "speed");
    SPEC_WITH_KEY(c, "speed", s->cas.rotor_omega = spec_quantity_f(c, sp, SPEC_D_FREQ, ISO_RPM));
    if (!(s->cas.rotor_omega > 0)) {
        /* echoed with the unit a bare number means here (rpm) */
        char *end;
        (void)strtod(sp->str, &end);
        while (*end == ' ') end++;
        SPEC_WITH_KEY(c, "speed", SPEC_FAIL(c, sp, "must be positive (got %s%s)", sp->str, *end ? "" : " rpm"));
    }
    if ((v = spec_get(c, rot, T, "speed_range"))) {
        size_t o2 = spec_path_push(c, "speed_range");
        if (v->type != YN_SEQ || v->n != 2) SPEC_FAIL(c, v, "expected [low, high]");
        for (int i = 0; i < 2; i++)
            s->cas.speed_range[i] = spec_quantity_f(c, v->items[i], SPEC_D_FREQ, ISO_RPM);
        if (!(s->cas.speed_range[0] > 0) || !(s->cas.speed_range[1] >= s->cas.speed_range[0]))
            SPEC_FAIL(c, v, "expected 0 < low <= high");
        /* The operating range holds the operating speed: the margins are
         * taken over it (a range of 100-200 rpm at 413 rpm read +300 %). */
        double w = s->cas.rotor_omega, lo = s->cas.speed_range[0], hi = s->cas.speed_range[1];
        if (lo > w * (1 + 1e-12) || hi < w * (1 - 1e-12))
            SPEC_FAIL(c, v, "the range %.6g-%.6g rpm does not contain the speed, %.6g rpm", lo / ISO_RPM, hi / ISO_RPM,
                      w / ISO_RPM);
        spec_path_pop(c, o2);
    }
    ynode *lag = spec_get(c, rot, T, "lag_frequency"), *bl = spec_get(c, rot, T, "blade");
    if (lag && bl)
        SPEC_FAILK(c, bl, "blade", "give lag_frequency or blade, not both");
    if (lag)
        SPEC_WITH_KEY(c, "lag_frequency",
                      s->cas.lag_omega = spec_rev_frequency(c, lag, ISO_HZ, NULL, 0));
    if (bl) SPEC_WITH_KEY(c, "blade", s->cas.lag_omega = spec_blade_lag(c, bl));
    spec_finish(c, rot, T);
}

void spec_harmonics(spec_ctx *c, ynode *v)
{
    iso_spec *s = c->sp;
    if (v->type != YN_SEQ || v->n == 0) SPEC_FAIL(c, v, "expected a non-empty list of harmonics");
    if (v->n > ISO_MAX_HARMONICS) SPEC_FAIL(c, v, "at most %d harmonics", ISO_MAX_HARMONICS);
    s->cas.n_harmonics = v->n;
    for (size_t i = 0; i < v->n; i++) {
        size_t o2 = spec_path_index(c, i);
        iso_harmonic *h = &s->cas.harmonics[i];
        h->omega = spec_rev_frequency(c, v->items[i], ISO_HZ, h->label, sizeof h->label);
        /* The reports key each harmonic by its label: a repeated one lost
         * a row of the JSON. */
        /* ... and one frequency written two ways (1/rev and 1.0/rev, 2/rev
         * and N/rev on two blades) is the same row twice. */
        for (size_t k = 0; k < i; k++)
            if (!strcmp(s->cas.harmonics[k].label, h->label) ||
                fabs(s->cas.harmonics[k].omega - h->omega) <= 1e-12 * h->omega)
                SPEC_FAIL(c, v->items[i], "harmonic %s is listed twice (items %zu and %zu: %s, %.6g Hz)", h->label, k, i,
                          s->cas.harmonics[k].label, h->omega / ISO_HZ);
        spec_path_pop(c, o2);
    }
}

/* ------------------------------------------------------------------------ */
/* Bodies                                                                   */

#define KEY_MASS {"mass", 0, "a mass (slug, lbm, kg), or give weight"}
#define KEY_WEIGHT {"weight", 0, "a weight (lbf, lb, N), or give mass"}

static const spec_key body_keys[] = {
    KEY_MASS,
    KEY_WEIGHT,
    {"inertia", 1, "an inertia {xx, yy, zz, xy, xz, yz}"},
    {"cg", 0, "a point [x, y, z]"},
};

static const spec_key aircraft_body_keys[] = {
    KEY_MASS,
    KEY_WEIGHT,
    {"inertia", 1, "an inertia {xx, yy, zz, xy, xz, yz}"},
    {"cg", 0, "a point [x, y, z]"},
    {"parallel_axis", 0, "full or diagonal"},
};

static const spec_key inertia_keys[] = {
    {"xx", 1, "a moment of inertia (slug*ft^2, kg*m^2)"},
    {"yy", 1, "a moment of inertia (slug*ft^2, kg*m^2)"},
    {"zz", 1, "a moment of inertia (slug*ft^2, kg*m^2)"},
    {"xy", 0, "a product of inertia"},
    {"xz", 0, "a product of inertia"},
    {"yz", 0, "a product of inertia"},
};

/* `mass` or `weight` (divided by the spec's gravity) of mapping n, exactly one. */
static double mass_or_weight(spec_ctx *c, ynode *n, spec_keys T)
{
    ynode *m = spec_get(c, n, T, "mass"), *w = spec_get(c, n, T, "weight");
    double v = 0;
    if (m && w) SPEC_FAILK(c, w, "weight", "give mass or weight, not both");
    if (!m && !w) spec_missing_typo(c, n, T, "weight"), spec_missing_typo(c, n, T, "mass");
    if (!m && !w) SPEC_FAILK(c, n, "mass", "missing required key \"mass\" (or \"weight\")");
    if (m) SPEC_WITH_KEY(c, "mass", v = spec_positive(c, m, SPEC_D_MASS));
    if (w) SPEC_WITH_KEY(c, "weight", v = spec_weight_mass(c, w));
    return v;
}

static const spec_key mass_keys[] = {KEY_MASS, KEY_WEIGHT};

double spec_mass_or_weight(spec_ctx *c, ynode *n)
{
    spec_keys T = SPEC_KEYS(mass_keys);
    double v = mass_or_weight(c, n, T);
    spec_finish(c, n, T);
    return v;
}

static void body(spec_ctx *c, ynode *n, iso_body *b, int need_cg, const char *what, spec_keys T)
{
    spec_need_map(c, n, what);
    memset(b, 0, sizeof *b);
    b->mass = mass_or_weight(c, n, T);
    ynode *in = spec_get(c, n, T, "inertia");
    {
        spec_keys TI = SPEC_KEYS(inertia_keys);
        size_t old = spec_path_push(c, "inertia");
        spec_need_map(c, in, "an inertia {xx, yy, zz, xy, xz, yz}");
        static const int idx[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
        for (int k = 0; k < 6; k++) {
            const char *key = inertia_keys[k].key;
            ynode *v = spec_get(c, in, TI, key);
            if (!v) continue;
            double x;
            SPEC_WITH_KEY(c, key, x = spec_quantity(c, v, SPEC_D_INERTIA));
            char eb[96];
            if (k < 3 && !(x > 0))
                SPEC_FAILK(c, v, key, "moment of inertia must be positive (got %s)",
                           spec_echo_qty(c, v, SPEC_D_INERTIA, eb, sizeof eb));
            b->inertia[idx[k][0] + 3 * idx[k][1]] = x;
            b->inertia[idx[k][1] + 3 * idx[k][0]] = x;
        }
        spec_finish(c, in, TI);
        if (!iso_spd3(b->inertia)) SPEC_FAIL(c, in, "inertia matrix is not positive definite");
        spec_path_pop(c, old);
    }
    ynode *cg = spec_get(c, n, T, "cg");
    /* A body's cg is in the datum frame: the frames of the cgs are not
     * known yet while the bodies are read (relative_to: upper_cg here was
     * silently measured from the datum), and one cg relative to another is
     * circular. */
    ynode *rt = cg && cg->type == YN_MAP ? ymap_get(cg, "relative_to") : NULL;
    if (rt && !(rt->type == YN_SCALAR && !strcmp(rt->str, "datum"))) {
        spec_path_push(c, "cg");
        SPEC_FAILK(c, rt, "relative_to",
                   "a body's cg is a point in the datum frame ([x, y, z], or relative_to: datum); "
                   "relative_to is for the other points (isolators, hub, response_point)");
    }
    if (cg)
        SPEC_WITH_KEY(c, "cg", spec_point(c, cg, SPEC_FR_DATUM, b->cg));
    else if (need_cg && (spec_missing_typo(c, n, T, "cg"), 1))
        SPEC_FAILK(c, n, "cg", "missing required key \"cg\"");
    spec_finish(c, n, T);
}

/* ------------------------------------------------------------------------ */
/* Isolators                                                                */

static iso_element *new_element(spec_ctx *c, const ynode *where)
{
    iso_spec *s = c->sp;
    if (s->n_el >= c->set->max_elements)
        SPEC_FAIL(c, where, "more than %zu isolator elements (max_elements)", c->set->max_elements);
    if (s->n_el == s->cap_el) {
        size_t nc = s->cap_el ? 2 * s->cap_el : 16;
        iso_element *ne = iso_realloc(s->el, nc * sizeof *ne);
        if (!ne) SPEC_NOMEM(c, where);
        s->el = ne;
        s->cap_el = nc;
    }
    return &s->el[s->n_el++];
}

static void direction(spec_ctx *c, ynode *n, double e[3])
{
    if (n->type == YN_SCALAR) {
        const char *s = n->str;
        double sg = 1;
        e[0] = e[1] = e[2] = 0;
        /* -z is [0, 0, -1], as a user writes it; +z is z */
        if ((s[0] == '-' || s[0] == '+') && s[1] && !s[2]) sg = *s++ == '-' ? -1 : 1;
        if (!strcmp(s, "x")) e[0] = sg;
        else if (!strcmp(s, "y")) e[1] = sg;
        else if (!strcmp(s, "z")) e[2] = sg;
        else SPEC_FAIL(c, n, "expected x, y, z (or -x, -y, -z) or a vector [ex, ey, ez], got \"%s\"", n->str);
        return;
    }
    spec_vec3(c, n, SPEC_D_NONE, e);
    if (!(iso_dot3(e, e) > 0)) SPEC_FAIL(c, n, "direction must be a non-zero vector");
}

typedef struct {
    double k, cdamp, eta, rho, j, mass, tune, tune2, kx, cx, etax, m3, k3, lambda, c3, eta3;
    int absorber_below;
    double dir[3];
} iso_params;

/* One table per isolator type, aircraft and bench forms; the entries they
 * share are spelled once. */
#define KEY_TYPE {"type", 1, "spring, bar, davi2d or dual_bar"}
#define KEY_NAME {"name", 0, "a name"}
#define KEY_AT {"at", 1, "a point [x, y, z] or a list of points"}
#define KEY_RELTO {"relative_to", 0, "a frame: datum, aircraft_cg, upper_cg or lower_cg"}
#define KEY_DIR {"dir", 1, "x, y, z, -x, -y, -z or a vector [ex, ey, ez]"}
#define KEY_K {"K", 1, "a stiffness (lbf/ft, lbf/in, N/m)"}
#define KEY_C {"C", 0, "a damping rate (lbf*s/ft, N*s/m)"}
#define KEY_ETA {"eta", 0, "a structural loss factor"}
#define KEYS_BAR                                                                                  \
    {"rho", 1, "R/r, a plain number"}, {"j", 0, "I0/(M r^2), a plain number (or give I0 and r)"},  \
        {"I0", 0, "the bar's pivot inertia (slug*ft^2, kg*m^2), with r"},                         \
        {"r", 0, "the pivot spacing, a length"},                                                   \
        {"mass", 0, "the tuning mass (slug, lbm, kg)"},                                            \
        {"weight", 0, "the tuning weight (lbf, lb, N)"}
#define KEY_TUNE {"tune", 0, "the notch frequency (N/rev, 4/rev, \"28 Hz\")"}
#define KEYS_DUAL                                                                                 \
    {"M3", 0, "the second mass (slug, lbm, kg)"}, {"weight3", 0, "the second weight (lbf, N)"},    \
        {"K3", 0, "the second mass's spring (lbf/ft, N/m)"},                                       \
        {"lambda", 1, "l/r, where M3 sits on the bar"},                                            \
        {"C3", 0, "the damping of K3"}, {"eta3", 0, "the loss factor of K3"},                      \
        {"notches", 0, "two notch frequencies [low, high]"}, {"absorber", 0, "above or below"}

static const spec_key spring_keys[] = {KEY_TYPE, KEY_NAME, KEY_AT, KEY_RELTO,
                                       KEY_DIR,  KEY_K,    KEY_C,  KEY_ETA};
static const spec_key bar_keys[] = {
    KEY_TYPE, KEY_NAME, KEY_AT, KEY_RELTO, KEY_DIR, KEY_K, KEY_C, KEY_ETA, KEYS_BAR, KEY_TUNE,
    {"shares_mass_with", 0, "the name of an earlier bar"}};
static const spec_key davi_keys[] = {
    KEY_TYPE, KEY_NAME, KEY_AT, KEY_RELTO, KEY_K, KEY_C, KEY_ETA,
    {"Kx", 1, "the longitudinal spring's stiffness"}, {"Cx", 0, "its damping rate"},
    {"eta_x", 0, "its loss factor"}, KEYS_BAR, KEY_TUNE};
static const spec_key dual_keys[] = {KEY_TYPE, KEY_NAME, KEY_AT,   KEY_RELTO, KEY_DIR,
                                     KEY_K,    KEY_C,    KEY_ETA,  KEYS_BAR,  KEYS_DUAL};
static const spec_key bench_spring_keys[] = {KEY_TYPE, KEY_NAME, KEY_K, KEY_C, KEY_ETA};
static const spec_key bench_bar_keys[] = {KEY_TYPE, KEY_NAME, KEY_K,    KEY_C,
                                          KEY_ETA,  KEYS_BAR, KEY_TUNE};
static const spec_key bench_dual_keys[] = {KEY_TYPE, KEY_NAME, KEY_K,    KEY_C,
                                           KEY_ETA,  KEYS_BAR, KEYS_DUAL};

static double opt_q(spec_ctx *c, ynode *item, spec_keys T, const char *key, iso_dimension d,
                    int must_pos, double dflt)
{
    ynode *v = spec_get(c, item, T, key);
    if (!v) return dflt;
    double x;
    SPEC_WITH_KEY(c, key, x = must_pos ? spec_positive(c, v, d) : spec_nonneg(c, v, d));
    return x;
}

static double req_pos(spec_ctx *c, ynode *item, spec_keys T, const char *key, iso_dimension d)
{
    ynode *v = spec_get(c, item, T, key);
    double x;
    SPEC_WITH_KEY(c, key, x = spec_positive(c, v, d));
    return x;
}

/* The key node of the pair of map whose value is v (for an error at the key
 * itself), or v when it is not found. */
static const ynode *map_key_node(const ynode *map, const char *key, const ynode *v)
{
    for (size_t i = 0; map && map->type == YN_MAP && i < map->n; i++) {
        const ynode *k = map->items[2 * i];
        if (map->items[2 * i + 1] == v && k->type == YN_SCALAR && !strcmp(k->str, key)) return k;
    }
    return v;
}

/* Bar parameters: rho, j | I0 + r, and one of mass / weight / tune; r goes
 * with I0 only (with j it would have no effect, so it is refused). */
/* mass_mode: 1 = one of mass, weight, tune; 0 = mass or weight; 2 = none
 * (derived from the dual bar's notch targets). */
static void bar_params(spec_ctx *c, ynode *item, spec_keys T, iso_params *p, int mass_mode)
{
    int allow_tune = mass_mode == 1;
    ynode *rho = spec_get(c, item, T, "rho");
    SPEC_WITH_KEY(c, "rho", p->rho = spec_quantity(c, rho, SPEC_D_NONE));
    ynode *j = spec_get(c, item, T, "j"), *i0 = spec_get(c, item, T, "I0"),
          *r = spec_get(c, item, T, "r");
    if (j && i0) SPEC_FAILK(c, i0, "I0", "give j or I0, not both");
    ynode *m = spec_get(c, item, T, "mass"), *w = spec_get(c, item, T, "weight");
    /* A dual bar's table has no tune: look only to say why it is refused. */
    ynode *t = allow_tune ? spec_get(c, item, T, "tune") : ymap_get(item, "tune");
    int count = (m != NULL) + (w != NULL) + (t != NULL);
    if (mass_mode == 2 && count > 0)
        SPEC_FAILK(c, m ? m : w ? w : t, m ? "mass" : w ? "weight" : "tune",
                   "with notches: the bar mass is derived from the notch targets; do not give it");
    if (mass_mode != 2 && count == 0) {
        spec_missing_typo(c, item, T, "mass");
        spec_missing_typo(c, item, T, "weight");
        if (allow_tune) spec_missing_typo(c, item, T, "tune");
    }
    if (mass_mode != 2 && count != 1)
        SPEC_FAILK(c, count ? (m ? m : w) : item, count ? (m ? "mass" : "weight") : "mass",
                   "give exactly one of mass, weight%s", allow_tune ? " or tune" : "");
    if (m) SPEC_WITH_KEY(c, "mass", p->mass = spec_positive(c, m, SPEC_D_MASS));
    if (w) SPEC_WITH_KEY(c, "weight", p->mass = spec_weight_mass(c, w));
    if (t) {
        if (!allow_tune)
            SPEC_FAILK(c, t, "tune",
                       "tune is not available here (a dual bar is tuned by its notches)");
        SPEC_WITH_KEY(c, "tune", p->tune = spec_rev_frequency(c, t, ISO_HZ, NULL, 0));
    }
    if (j && r)
        SPEC_FAILK(c, map_key_node(item, "r", r), "r",
                   "r (the pivot spacing) is used only with I0 and has no effect with j: remove "
                   "it, or give I0 instead of j");
    if (j) SPEC_WITH_KEY(c, "j", p->j = spec_nonneg(c, j, SPEC_D_NONE));
    else if (i0) {
        if (!r) spec_missing_typo(c, item, T, "r");
        if (!r)
            SPEC_FAILK(c, item, "r", "missing required key \"r\": I0 needs the pivot spacing r");
        if (t || mass_mode == 2)
            SPEC_FAILK(c, i0, "I0", "with a tuned mass give j (I0 depends on the tuned mass)");
        double I0, rr;
        SPEC_WITH_KEY(c, "I0", I0 = spec_nonneg(c, i0, SPEC_D_INERTIA));
        SPEC_WITH_KEY(c, "r", rr = spec_positive(c, r, SPEC_D_LEN));
        p->j = I0 / (p->mass * rr * rr);
    } else {
        spec_missing_typo(c, item, T, "j");
        spec_missing_typo(c, item, T, "I0");
        SPEC_FAILK(c, item, "j", "missing required key \"j\" (or \"I0\" with \"r\")");
    }
    double f = p->rho * (p->rho - 1) + p->j;
    if (!(f > 0))
        SPEC_FAILK(c, rho, "rho",
                   "rho(rho-1) + j must be positive for an antiresonance (rho=%g, j=%g)", p->rho,
                   p->j);
}

/* A magnitude within the spec's limits (0 aside), as spec_quantity_f. */
static int in_range(double v) { return v == 0 || (fabs(v) >= SPEC_MAG_MIN && fabs(v) <= SPEC_MAG_MAX); }

/* Fail at key of item (its value's node, else the item). */
static void elem_fail(spec_ctx *c, ynode *item, const char *key, const char *fmt, su_kind k, double v)
#if defined(__GNUC__)
    __attribute__((noreturn))
#endif
    ;
static void elem_fail(spec_ctx *c, ynode *item, const char *key, const char *fmt, su_kind k, double v)
{
    ynode *n = item->type == YN_MAP ? ymap_get(item, key) : NULL;
    char b[2][96];
    spec_path_push(c, key);
    /* fmt: the value, then the range, each "%s" in the user's unit of kind k. */
    SPEC_FAIL(c, n ? n : item, fmt, spec_fmt_qty(c, k, v, b[0], sizeof b[0]), mag_range(c, k, b[1], sizeof b[1]));
}

/* An element's point P enters the model through the rows G(P - c, e), whose
 * moment entries are the lever arms |P - c| to the body cgs: K gains
 * k |P - c|^2 and M (bars) M_eff |P - c|^2. Both must stay within the
 * magnitudes of every input (an isolator at x = 1e30 ft printed "TR inf"). */
static void elem_lever(spec_ctx *c, ynode *item, ynode *pnode, const iso_element *e, int masses)
{
    double r2 = 0;
    const double *cg[2] = {c->cg_upper, c->cg_lower};
    for (int b = 0; b < 2; b++) {
        double d[3];
        for (int i = 0; i < 3; i++) d[i] = e->point[i] - cg[b][i];
        double q = iso_dot3(d, d);
        if (q > r2) r2 = q;
    }
    double meff = 0;
    if (masses && e->kind != ISO_ELEMENT_SPRING) {
        double r1 = (1.0 - e->rho) * (1.0 - e->rho), rr = e->rho * e->rho;
        meff = e->mass * ((r1 > rr ? r1 : rr) + e->j);
        if (e->kind == ISO_ELEMENT_DUAL_BAR) {
            double l1 = (1.0 - e->lambda) * (1.0 - e->lambda), l2 = e->lambda * e->lambda;
            meff += e->m3 * (l1 > l2 ? l1 : l2);
        }
    }
    double kr = e->k * r2, mr = meff * r2;
    if (kr <= SPEC_MAG_MAX && mr <= SPEC_MAG_MAX) return;
    ynode *n = pnode ? pnode : item;
    spec_path_push(c, "at");
    if (pnode && c->pt_index >= 0) spec_path_index(c, (size_t)c->pt_index);
    char lb[64];
    SPEC_FAIL(c, n, "the point is %s from a body cg: the isolator's %s about the cg, %s |P - c|^2 = %.6g, "
              "is above the range isotune accepts (up to %g)", spec_fmt_qty(c, SU_LEN, sqrt(r2), lb, sizeof lb),
              kr > SPEC_MAG_MAX ? "rotational stiffness" : "rotational inertia",
              kr > SPEC_MAG_MAX ? "K" : "M_eff", kr > SPEC_MAG_MAX ? kr : mr, SPEC_MAG_MAX);
}

/* Derived quantities of a new element, at the key that produced them
 * (issue 10): what iso_element_prepare derives (the tuned bar mass, a dual
 * bar's M, M3, K3) and the bar's effective masses M (1-rho)^2, M rho^2,
 * M j, M3 lambda^2 must lie within the spec's magnitudes, as every input
 * does, so that M omega^2 and K/omega^2 stay finite in the model. Then the
 * model builder's own checks (iso_element_prepare) run here with the item's
 * location, so no element error reaches the builder unlocated. */
static void elem_check(spec_ctx *c, ynode *item, ynode *pnode, const iso_element *e0)
{
    iso_element e = *e0;
    elem_lever(c, item, pnode, e0, 0);
    if (e0->kind == ISO_ELEMENT_SPRING) return;
    char why[ISO_MSG_MAX / 2];
    int tuned = e0->tune_omega > 0, by_notches = e0->kind == ISO_ELEMENT_DUAL_BAR && tuned;
    const char *mkey = by_notches ? "notches" : tuned ? "tune" : ymap_get(item, "mass") ? "mass" : "weight";
    if (tuned && !by_notches) {
        /* M = K / (omega_A^2 [rho(rho-1) + j]) */
        double f = e.rho * (e.rho - 1.0) + e.j, M = e.k / (e.tune_omega * e.tune_omega * f);
        if (!(M > 0) || !isfinite(M) || !in_range(M))
            elem_fail(c, item, "tune",
                      "the tuned bar mass K/(omega^2 (rho(rho-1) + j)) is %s: out of the range "
                      "isotune accepts (%s); check tune, K, rho and j", SU_MASS, M);
    }
    if (iso_element_prepare(&e, 0, why, sizeof why) != ISO_OK) {
        /* "element 0 (name): what": the location says which element. */
        const char *w = strstr(why, "): ");
        ynode *n = ymap_get(item, mkey);
        char uw[ISO_MSG_MAX / 2]; /* the builder's SI values in the user's units */
        spec_si_text(c, w ? w + 3 : why, uw, sizeof uw);
        spec_path_push(c, n ? mkey : "type");
        SPEC_FAIL(c, n ? n : item, "%s", uw);
    }
    if (!in_range(e.mass))
        elem_fail(c, item, mkey, "the bar mass is %s: out of the range isotune accepts (%s)",
                  SU_MASS, e.mass);
    double r1 = (1.0 - e.rho) * (1.0 - e.rho), r2 = e.rho * e.rho;
    if (!(e.mass * (r1 > r2 ? r1 : r2) <= SPEC_MAG_MAX))
        elem_fail(c, item, "rho",
                  "the bar's effective mass M max((1-rho)^2, rho^2) is %s: above the range "
                  "isotune accepts (%s)", SU_MASS, e.mass * (r1 > r2 ? r1 : r2));
    if (!(e.mass * e.j <= SPEC_MAG_MAX))
        elem_fail(c, item, ymap_get(item, "j") ? "j" : "I0",
                  "the bar's pivot inertia term M j is %s: above the range isotune accepts "
                  "(%s)", SU_MASS, e.mass * e.j);
    if (e.kind == ISO_ELEMENT_DUAL_BAR) {
        if (!in_range(e.m3))
            elem_fail(c, item, by_notches && !ymap_get(item, "M3") && !ymap_get(item, "weight3") ? "notches"
                              : ymap_get(item, "M3") ? "M3" : "weight3",
                      "M3 is %s: out of the range isotune accepts (%s)", SU_MASS, e.m3);
        if (!in_range(e.k3))
            elem_fail(c, item, by_notches && !ymap_get(item, "K3") ? "notches" : "K3",
                      "K3 is %s: out of the range isotune accepts (%s)", SU_STIFF, e.k3);
        double l1 = (1.0 - e.lambda) * (1.0 - e.lambda), l2 = e.lambda * e.lambda;
        if (!(e.m3 * (l1 > l2 ? l1 : l2) <= SPEC_MAG_MAX))
            elem_fail(c, item, "lambda",
                      "M3 max((1-lambda)^2, lambda^2) is %s: above the range isotune accepts "
                      "(%s)", SU_MASS, e.m3 * (l1 > l2 ? l1 : l2));
    }
    elem_lever(c, item, pnode, &e, 1);
}

static void add_elem(spec_ctx *c, ynode *where, ynode *pnode, iso_element_kind kind, const char *name,
                     const double P[3], const double dir[3], const iso_params *p, double k,
                     double cd, double eta, int shares)
{
    if (kind == ISO_ELEMENT_DUAL_BAR && c->n_dual++ >= ISO_MAX_DUAL_BARS) {
        ynode *at = where->type == YN_MAP ? ymap_get(where, "at") : NULL;
        if (at) spec_path_push(c, "at");
        SPEC_FAIL(c, at ? at : where,
                  "more than %d dual bars (ISO_MAX_DUAL_BARS): each adds a degree of freedom and the "
                  "cost of a solve grows about as DOF^4 (100 dual bars take 0.4 s, 300 take 13 s)",
                  ISO_MAX_DUAL_BARS);
    }
    iso_element *e = new_element(c, where);
    iso_element_default(e, kind);
    iso_fmt(e->name, sizeof e->name, "%s", name);
    memcpy(e->point, P, sizeof e->point);
    memcpy(e->dir, dir, sizeof e->dir);
    e->k = k;
    e->c = cd;
    e->eta = eta;
    if (kind != ISO_ELEMENT_SPRING) {
        e->rho = p->rho;
        e->j = p->j;
        e->mass = p->mass;
        e->tune_omega = p->tune;
        e->shares_mass_with = shares;
        if (kind == ISO_ELEMENT_DUAL_BAR) {
            e->tune_omega2 = p->tune2;
            e->absorber_below = p->absorber_below;
            e->m3 = p->m3;
            e->k3 = p->k3;
            e->lambda = p->lambda;
            e->c3 = p->c3;
            e->eta3 = p->eta3;
        }
    }
    elem_check(c, where, pnode, e);
}

/* The dual bar's own keys: M3 | weight3 | K3, notches, absorber, lambda, C3,
 * eta3. Tuned by its notches, the targets must be reachable and the asked
 * branch (absorber: above or below) must exist: iso_dual_bar_tune decides
 * both (element.c); a refusal that only `below` causes is reported at
 * absorber:, any other at notches:. */
static void dual_params(spec_ctx *c, ynode *item, spec_keys T, iso_params *p, ynode *notches)
{
    ynode *m3 = spec_get(c, item, T, "M3"), *w3 = spec_get(c, item, T, "weight3"),
          *k3 = spec_get(c, item, T, "K3");
    if (m3 && w3) SPEC_FAILK(c, w3, "weight3", "give M3 or weight3, not both");
    if (m3) SPEC_WITH_KEY(c, "M3", p->m3 = spec_positive(c, m3, SPEC_D_MASS));
    if (w3) SPEC_WITH_KEY(c, "weight3", p->m3 = spec_weight_mass(c, w3));
    if (k3) SPEC_WITH_KEY(c, "K3", p->k3 = spec_positive(c, k3, SPEC_D_STIFF));
    ynode *ab = NULL;
    if (notches) {
        /* Tuned by targets: give exactly one of M3 (weight3) and K3. */
        size_t old = spec_path_push(c, "notches");
        if (notches->type != YN_SEQ || notches->n != 2)
            SPEC_FAIL(c, notches,
                      "expected two notch frequencies [low, high], e.g. [4/rev, 8/rev]");
        p->tune = spec_rev_frequency(c, notches->items[0], ISO_HZ, NULL, 0);
        p->tune2 = spec_rev_frequency(c, notches->items[1], ISO_HZ, NULL, 0);
        if (!(p->tune2 >= p->tune)) SPEC_FAIL(c, notches, "the notches must be in ascending order");
        spec_path_pop(c, old);
        if ((p->m3 > 0) == (k3 != NULL))
            SPEC_FAILK(c, k3 ? k3 : item, k3 ? "K3" : "M3",
                       "with notches give exactly one of M3 (or weight3) and K3; the other is "
                       "derived");
        ab = spec_get(c, item, T, "absorber");
        if (ab) {
            size_t o2 = spec_path_push(c, "absorber");
            const char *t = spec_scalar(c, ab, "above or below");
            if (!strcmp(t, "below")) p->absorber_below = 1;
            else if (strcmp(t, "above")) SPEC_FAIL(c, ab, "expected above or below, got \"%s\"", t);
            spec_path_pop(c, o2);
        }
    } else {
        ynode *abx = ymap_get(item, "absorber");
        if (abx)
            SPEC_FAILK(c, abx, "absorber", "absorber: chooses the root of a bar tuned by its notches: give notches: "
                       "[low, high] too (without them M, K3 and M3 are given and there is no choice)");
        if (!(p->m3 > 0)) {
            spec_missing_typo(c, item, T, "M3");
            spec_missing_typo(c, item, T, "weight3");
            spec_missing_typo(c, item, T, "notches");
        }
        if (!(p->m3 > 0))
            SPEC_FAILK(c, item, "M3", "missing required key \"M3\" (or \"weight3\", or \"notches\")");
        if (!k3) spec_missing_typo(c, item, T, "K3");
        if (!k3) SPEC_FAILK(c, item, "K3", "missing required key \"K3\"");
    }
    ynode *lam = spec_get(c, item, T, "lambda");
    SPEC_WITH_KEY(c, "lambda", p->lambda = spec_quantity(c, lam, SPEC_D_NONE));
    p->c3 = opt_q(c, item, T, "C3", SPEC_D_DAMP, 0, 0);
    p->eta3 = opt_q(c, item, T, "eta3", SPEC_D_NONE, 0, 0);
    if (!notches) return;
    /* Reachability of the targets is a property of the input: say so here,
     * with the location, rather than at model build. */
    iso_element t;
    iso_element_default(&t, ISO_ELEMENT_DUAL_BAR);
    t.k = p->k;
    t.rho = p->rho;
    t.j = p->j;
    t.lambda = p->lambda;
    t.m3 = p->m3;
    t.k3 = p->m3 > 0 ? 0 : p->k3;
    t.absorber_below = p->absorber_below;
    double M, m3v, k3v;
    char why[512];
    if (iso_dual_bar_tune(&t, p->tune, p->tune2, &M, &m3v, &k3v, why, sizeof why) != ISO_OK) {
        char si[512];
        iso_fmt(si, sizeof si, "%s", why);
        spec_si_text(c, si, why, sizeof why); /* the builder's SI values in the user's units */
        if (t.absorber_below) {
            char other[512];
            t.absorber_below = 0;
            if (iso_dual_bar_tune(&t, p->tune, p->tune2, &M, &m3v, &k3v, other, sizeof other) ==
                ISO_OK)
                SPEC_FAILK(c, ab, "absorber", "%s", why);
        }
        SPEC_FAILK(c, notches, "notches", "%s", why);
    }
}

void spec_isolator_item(spec_ctx *c, ynode *item, size_t index, int bench)
{
    spec_need_map(c, item, bench ? "an isolator unit" : "an isolator");
    ynode *tn = spec_req(c, item, "type");
    const char *type;
    SPEC_WITH_KEY(c, "type", type = spec_scalar(c, tn, "an isolator type"));
    int is_spring = !strcmp(type, "spring"), is_bar = !strcmp(type, "bar"),
        is_davi = !strcmp(type, "davi2d"), is_dual = !strcmp(type, "dual_bar");
    if (!is_spring && !is_bar && !is_davi && !is_dual)
        SPEC_WITH_KEY(c, "type",
                      SPEC_FAIL(c, tn, "expected spring, bar, davi2d or dual_bar, got \"%s\"", type));
    if (bench && is_davi)
        SPEC_WITH_KEY(c, "type",
                      SPEC_FAIL(c, tn, "a bench unit acts on one axis: spring, bar or dual_bar"));
    spec_keys T = bench ? (is_spring ? SPEC_KEYS(bench_spring_keys)
                           : is_bar  ? SPEC_KEYS(bench_bar_keys)
                                     : SPEC_KEYS(bench_dual_keys))
                        : (is_spring ? SPEC_KEYS(spring_keys)
                           : is_bar  ? SPEC_KEYS(bar_keys)
                           : is_davi ? SPEC_KEYS(davi_keys)
                                     : SPEC_KEYS(dual_keys));
    char base[48];
    ynode *nm = spec_get(c, item, T, "name");
    if (nm)
        SPEC_WITH_KEY(c, "name", iso_fmt(base, sizeof base, "%s", spec_scalar(c, nm, "a name")));
    else
        iso_fmt(base, sizeof base, "%s%zu", type, index + 1);
    spec_frame fr = SPEC_FR_DATUM;
    ynode *rt = bench ? NULL : spec_get(c, item, T, "relative_to");
    if (rt) SPEC_WITH_KEY(c, "relative_to", fr = spec_parse_frame(c, rt));

    iso_params p;
    memset(&p, 0, sizeof p);
    p.k = req_pos(c, item, T, "K", SPEC_D_STIFF);
    p.cdamp = opt_q(c, item, T, "C", SPEC_D_DAMP, 0, 0);
    p.eta = opt_q(c, item, T, "eta", SPEC_D_NONE, 0, 0);
    if (bench) {
        p.dir[2] = 1;
    } else if (!is_davi) {
        ynode *d = spec_get(c, item, T, "dir");
        SPEC_WITH_KEY(c, "dir", direction(c, d, p.dir));
    }
    ynode *notches = is_dual ? spec_get(c, item, T, "notches") : NULL;
    if (!is_spring) bar_params(c, item, T, &p, is_dual ? (notches ? 2 : 0) : 1);
    int shares = -1;
    const char *share_name = NULL;
    int share_exact = 0;
    ynode *sh = is_bar && !bench ? spec_get(c, item, T, "shares_mass_with") : NULL;
    if (sh) {
        size_t o2 = spec_path_push(c, "shares_mass_with");
        const char *nm2 = spec_scalar(c, sh, "the name of an earlier bar");
        long e = iso_element_find(c->sp->el, c->sp->n_el, nm2);
        if (e >= 0 && c->sp->el[e].kind != ISO_ELEMENT_SPRING) shares = (int)e;
        if (shares < 0) SPEC_FAIL(c, sh, "no earlier bar is named \"%s\"", nm2);
        share_name = nm2;
        share_exact = !strcmp(c->sp->el[e].name, nm2);
        spec_path_pop(c, o2);
    }
    if (is_davi) {
        p.kx = req_pos(c, item, T, "Kx", SPEC_D_STIFF);
        p.cx = opt_q(c, item, T, "Cx", SPEC_D_DAMP, 0, 0);
        p.etax = opt_q(c, item, T, "eta_x", SPEC_D_NONE, 0, 0);
    }
    if (is_dual) dual_params(c, item, T, &p, notches);

    if (bench) {
        static const double origin[3] = {0, 0, 0};
        iso_element_kind kind = is_spring ? ISO_ELEMENT_SPRING
                                : is_bar  ? ISO_ELEMENT_BAR
                                          : ISO_ELEMENT_DUAL_BAR;
        add_elem(c, item, NULL, kind, base, origin, p.dir, &p, p.k, p.cdamp, p.eta, -1);
        spec_finish(c, item, T);
        return;
    }
    /* at: one point or a list of points (the element repeats). */
    ynode *at = spec_get(c, item, T, "at");
    size_t npts = 1;
    int list = at->type == YN_SEQ && at->n > 0 && at->items[0]->type != YN_SCALAR;
    if (list) npts = at->n;
    for (size_t k = 0; k < npts; k++) {
        double P[3];
        size_t old = spec_path_push(c, "at");
        if (list) {
            size_t o2 = spec_path_index(c, k);
            spec_point(c, at->items[k], fr, P);
            spec_path_pop(c, o2);
        } else
            spec_point(c, at, fr, P);
        spec_path_pop(c, old);
        ynode *pn = list ? at->items[k] : at;
        c->pt_index = list ? (long)k : -1;
        if (pn->type == YN_MAP && ymap_get(pn, "at")) pn = ymap_get(pn, "at");
        char name[ISO_NAME_MAX];
        if (list)
            iso_fmt(name, sizeof name, "%s-%zu", base, k + 1);
        else
            iso_fmt(name, sizeof name, "%s", base);
        if (is_davi) {
            static const double ez[3] = {0, 0, 1}, ey[3] = {0, 1, 0}, ex[3] = {1, 0, 0};
            char sub[ISO_NAME_MAX];
            size_t vert = c->sp->n_el;
            iso_fmt(sub, sizeof sub, "%.50s vert", name);
            add_elem(c, item, pn, ISO_ELEMENT_BAR, sub, P, ez, &p, p.k, p.cdamp, p.eta, -1);
            iso_fmt(sub, sizeof sub, "%.50s lat", name);
            add_elem(c, item, pn, ISO_ELEMENT_BAR, sub, P, ey, &p, p.k, p.cdamp, p.eta, (int)vert);
            iso_fmt(sub, sizeof sub, "%.50s long", name);
            add_elem(c, item, pn, ISO_ELEMENT_SPRING, sub, P, ex, &p, p.kx, p.cx, p.etax, -1);
        } else {
            iso_element_kind kind = is_spring ? ISO_ELEMENT_SPRING
                                    : is_bar  ? ISO_ELEMENT_BAR
                                              : ISO_ELEMENT_DUAL_BAR;
            /* shares_mass_with on an item of several points names an earlier
               item: point k shares the mass of that item's point k ("L" with
               "V" pairs L-k with V-k), when that element exists. A name of
               one element (exact) is that element for every point. */
            int sh_k = shares;
            if (share_name && list && !share_exact) {
                char nk[ISO_NAME_MAX + 24];
                iso_fmt(nk, sizeof nk, "%s-%zu", share_name, k + 1);
                for (size_t i = 0; i < c->sp->n_el; i++)
                    if (!strcmp(c->sp->el[i].name, nk) &&
                        c->sp->el[i].kind != ISO_ELEMENT_SPRING) {
                        sh_k = (int)i;
                        break;
                    }
            }
            add_elem(c, item, pn, kind, name, P, p.dir, &p, p.k, p.cdamp, p.eta, sh_k);
        }
    }
    spec_finish(c, item, T);
}

/* ------------------------------------------------------------------------ */
/* Excitation                                                               */

static void complex_q(spec_ctx *c, ynode *n, iso_dimension d, double *re, double *im)
{
    if (n->type == YN_SEQ) {
        if (n->n != 2) SPEC_FAIL(c, n, "a complex amplitude is [re, im]");
        *re = spec_quantity(c, n->items[0], d);
        *im = spec_quantity(c, n->items[1], d);
    } else {
        *re = spec_quantity(c, n, d);
        *im = 0;
    }
}

static const spec_key excitation_keys[] = {
    {"force", 0, "a list of 3 forces [Fx, Fy, Fz], each real or [re, im]"},
    {"moment", 0, "a list of 3 moments [Mx, My, Mz], each real or [re, im]"},
};

static void excitation(spec_ctx *c, ynode *n, iso_excitation *x)
{
    memset(x, 0, sizeof *x);
    if (n->type == YN_SCALAR) {
        if (strcmp(n->str, "unit_hub_forces") != 0)
            SPEC_FAIL(c, n, "expected unit_hub_forces or {force: [...], moment: [...]}, got \"%s\"",
                      n->str);
        x->kind = ISO_EXCITATION_UNIT_HUB_FORCES;
        return;
    }
    spec_keys T = SPEC_KEYS(excitation_keys);
    spec_need_map(c, n, "an excitation");
    x->kind = ISO_EXCITATION_HUB_LOAD;
    iso_dimension dims[2] = {SPEC_D_FORCE, SPEC_D_MOMENT};
    double *re[2] = {x->force_re, x->moment_re}, *im[2] = {x->force_im, x->moment_im};
    int any = 0;
    for (int w = 0; w < 2; w++) {
        const char *key = excitation_keys[w].key;
        ynode *v = spec_get(c, n, T, key);
        if (!v) continue;
        size_t old = spec_path_push(c, key);
        if (v->type != YN_SEQ || v->n != 3) SPEC_FAIL(c, v, "expected a list of 3 components");
        for (int i = 0; i < 3; i++) {
            size_t o2 = spec_path_index(c, (size_t)i);
            complex_q(c, v->items[i], dims[w], &re[w][i], &im[w][i]);
            if (re[w][i] != 0 || im[w][i] != 0) any = 1;
            spec_path_pop(c, o2);
        }
        spec_path_pop(c, old);
    }
    spec_finish(c, n, T);
    if (!any) SPEC_FAIL(c, n, "the hub load is zero");
}

/* Element names are unique. Names find one element (transmissibility
 * --element, a published figure's element:, shares_mass_with) by its first
 * match, so two items of one name (a copy-paste) left the second unreachable
 * there, and silently. Checked in O(n) by an open-addressing table. */
static size_t item_of(const spec_ctx *c, size_t n_items, size_t e)
{
    size_t lo = 0, hi = n_items; /* item_first[lo] <= e < item_first[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (c->item_first[mid] <= e) lo = mid;
        else hi = mid;
    }
    return lo;
}

static void unique_names(spec_ctx *c, ynode *iso)
{
    const iso_spec *s = c->sp;
    size_t cap = 16;
    while (cap < 2 * s->n_el) cap *= 2;
    c->name_tab = iso_malloc(cap * sizeof *c->name_tab);
    if (!c->name_tab) SPEC_NOMEM(c, iso);
    for (size_t i = 0; i < cap; i++) c->name_tab[i] = -1;
    for (size_t e = 0; e < s->n_el; e++) {
        const char *nm = s->el[e].name;
        uint64_t h = 1469598103934665603u; /* FNV-1a */
        for (const unsigned char *q = (const unsigned char *)nm; *q; q++) h = (h ^ *q) * 1099511628211u;
        size_t k = (size_t)h & (cap - 1);
        while (c->name_tab[k] >= 0 && strcmp(s->el[c->name_tab[k]].name, nm)) k = (k + 1) & (cap - 1);
        if (c->name_tab[k] < 0) {
            c->name_tab[k] = (long)e;
            continue;
        }
        size_t first = item_of(c, iso->n, (size_t)c->name_tab[k]), item = item_of(c, iso->n, e);
        ynode *it = iso->items[item];
        ynode *nn = it->type == YN_MAP ? ymap_get(it, "name") : NULL;
        spec_path_index(c, item);
        if (nn) spec_path_push(c, "name");
        SPEC_FAIL(c, nn ? nn : it,
                  "element name \"%s\" is already taken by isolators[%zu]: names find elements "
                  "(transmissibility --element, a published figure's element:, shares_mass_with), so "
                  "each item needs a name of its own",
                  nm, first);
    }
}

/* ------------------------------------------------------------------------ */
/* The aircraft: bodies, hub, response point, excitation, isolators         */

void spec_parse_aircraft(spec_ctx *c, ynode *root, spec_keys T)
{
    iso_spec *s = c->sp;
    ynode *v;
    ynode *air = spec_get(c, root, T, "aircraft"), *up = spec_get(c, root, T, "upper"),
          *lo = spec_get(c, root, T, "lower");
    if (!up) spec_missing_typo(c, root, T, "upper");
    if (!up) SPEC_FAILK(c, root, "upper", "missing required key \"upper\" (the upper body)");
    if (air && lo)
        SPEC_FAILK(c, lo, "lower",
                   "give aircraft + upper (lower derived) or upper + lower, not all three");
    if (!air && !lo) {
        spec_missing_typo(c, root, T, "aircraft");
        spec_missing_typo(c, root, T, "lower");
    }
    if (!air && !lo)
        SPEC_FAILK(c, root, "aircraft",
                   "missing \"aircraft\" (or \"lower\"): the lower body is undetermined");
    iso_model_def *d = &s->def;
    if (air) {
        if (air->type == YN_MAP) {
            ynode *pa = ymap_get(air, "parallel_axis");
            if (pa) {
                size_t o2 = spec_path_push(c, "aircraft.parallel_axis");
                const char *t = spec_scalar(c, pa, "full or diagonal");
                if (!strcmp(t, "diagonal")) c->pa_diagonal = 1;
                else if (strcmp(t, "full"))
                    SPEC_FAIL(c, pa, "expected full or diagonal, got \"%s\"", t);
                spec_path_pop(c, o2);
            }
        }
        SPEC_WITH_KEY(c, "aircraft",
                      body(c, air, &d->reference, 0, "the aircraft", SPEC_KEYS(aircraft_body_keys)));
        s->aircraft_form = 1;
        s->aircraft = d->reference;
        s->pa_diagonal = c->pa_diagonal;
        memcpy(c->cg_aircraft, d->reference.cg, sizeof c->cg_aircraft);
        SPEC_WITH_KEY(c, "upper", body(c, up, &d->upper, 1, "the upper body", SPEC_KEYS(body_keys)));
        /* 1968 appendix: m_F = m_S - m_R; m_S c_S = m_R c_R + m_F c_F;
         * I_F = I_S - [I_R + pa(m_R, c_R - c_S)] - pa(m_F, c_F - c_S). */
        iso_body *S = &d->reference, *R = &d->upper, *F = &d->lower;
        F->mass = S->mass - R->mass;
        if (!(F->mass > 0)) {
            ynode *um = ymap_get(up, "mass");
            const char *uk = um ? "upper.mass" : "upper.weight";
        {
            char b[2][64];
            SPEC_FAILK(c, um ? um : ymap_get(up, "weight"), uk,
                       "the upper body (%s) is not lighter than the aircraft (%s)",
                       spec_fmt_qty(c, SU_MASS, R->mass, b[0], sizeof b[0]),
                       spec_fmt_qty(c, SU_MASS, S->mass, b[1], sizeof b[1]));
        }
        }
        double dR[3], dF[3];
        for (int i = 0; i < 3; i++) {
            F->cg[i] = (S->mass * S->cg[i] - R->mass * R->cg[i]) / F->mass;
            dR[i] = R->cg[i] - S->cg[i];
            dF[i] = F->cg[i] - S->cg[i];
        }
        double pa[9] = {0};
        for (int i = 0; i < 9; i++) F->inertia[i] = S->inertia[i] - R->inertia[i];
        iso_parallel_axis_add(pa, R->mass, dR);
        iso_parallel_axis_add(pa, F->mass, dF);
        /* parallel_axis: diagonal drops the products of inertia that the cg
         * offsets create (the 1968 program's convention). */
        if (c->pa_diagonal) pa[1] = pa[2] = pa[3] = pa[5] = pa[6] = pa[7] = 0;
        for (int i = 0; i < 9; i++) F->inertia[i] -= pa[i];
        if (!iso_spd3(F->inertia)) {
            char b[1][160];
            SPEC_WITH_KEY(c, "aircraft.inertia",
                          SPEC_FAIL(c, ymap_get(air, "inertia"),
                                    "the derived lower-body inertia (aircraft minus upper body, "
                                    "parallel axes) is not positive definite: %s",
                                    inertia_text(c, F->inertia, b[0], sizeof b[0])));
        }
    } else {
        SPEC_WITH_KEY(c, "upper", body(c, up, &d->upper, 1, "the upper body", SPEC_KEYS(body_keys)));
        SPEC_WITH_KEY(c, "lower", body(c, lo, &d->lower, 1, "the lower body", SPEC_KEYS(body_keys)));
        iso_body_combine(&d->upper, &d->lower, &d->reference);
        /* I_S = I_R + I_F + pa(m_R, c_R - c_S) + pa(m_F, c_F - c_S): cgs so far
         * apart that the parallel-axis terms swamp the bodies' own inertias
         * (or leave the range) give no positive-definite aircraft inertia in
         * double precision. Blame the cg farther from the datum. */
        const iso_body *S = &d->reference;
        int ok = S->mass > 0 && isfinite(S->mass) && iso_finite3(S->cg) && iso_spd3(S->inertia);
        for (int i = 0; i < 9 && ok; i++) ok = isfinite(S->inertia[i]) && fabs(S->inertia[i]) <= SPEC_MAG_MAX;
        if (!ok) {
            int up_far = iso_dot3(d->upper.cg, d->upper.cg) >= iso_dot3(d->lower.cg, d->lower.cg);
            ynode *bn = up_far ? up : lo;
            ynode *cg = ymap_get(bn, "cg");
            double dd[3];
            for (int i = 0; i < 3; i++) dd[i] = d->upper.cg[i] - d->lower.cg[i];
            char b[3][160];
            SPEC_WITH_KEY(c, up_far ? "upper.cg" : "lower.cg",
                          SPEC_FAIL(c, cg ? cg : bn,
                                    "the bodies' cgs are %s apart: the combined aircraft inertia "
                                    "(parallel axes, %s) is not positive "
                                    "definite within the range isotune accepts (up to %s)",
                                    spec_fmt_qty(c, SU_LEN, sqrt(iso_dot3(dd, dd)), b[0], sizeof b[0]),
                                    inertia_text(c, S->inertia, b[1], sizeof b[1]),
                                    spec_fmt_qty(c, SU_INERTIA, SPEC_MAG_MAX, b[2], sizeof b[2])));
        }
        memcpy(c->cg_aircraft, d->reference.cg, sizeof c->cg_aircraft);
    }
    memcpy(c->cg_upper, d->upper.cg, sizeof c->cg_upper);
    memcpy(c->cg_lower, d->lower.cg, sizeof c->cg_lower);

    ynode *hub = spec_get(c, root, T, "hub");
    SPEC_WITH_KEY(c, "hub", spec_point(c, hub, SPEC_FR_DATUM, d->hub));
    memcpy(d->response_point, d->reference.cg, sizeof d->response_point);
    if ((v = spec_get(c, root, T, "response_point")))
        SPEC_WITH_KEY(c, "response_point", spec_point(c, v, SPEC_FR_DATUM, d->response_point));
    s->cas.excitation.kind = ISO_EXCITATION_UNIT_HUB_FORCES;
    if ((v = spec_get(c, root, T, "excitation")))
        SPEC_WITH_KEY(c, "excitation", excitation(c, v, &s->cas.excitation));

    ynode *iso = spec_get(c, root, T, "isolators");
    {
        size_t old = spec_path_push(c, "isolators");
        s->isolators_line = iso->line;
        s->isolators_col = iso->col;
        if (iso->type != YN_SEQ)
            SPEC_FAIL(c, iso, "expected a list of isolators, got %s", spec_type_name(iso));
        if (iso->n == 0) SPEC_FAIL(c, iso, "at least one isolator is needed");
        c->item_first = iso_malloc((iso->n + 1) * sizeof *c->item_first);
        if (!c->item_first) SPEC_NOMEM(c, iso);
        for (size_t i = 0; i < iso->n; i++) {
            size_t o2 = spec_path_index(c, i);
            c->item_first[i] = s->n_el;
            spec_isolator_item(c, iso->items[i], i, 0);
            spec_path_pop(c, o2);
        }
        c->item_first[iso->n] = s->n_el;
        unique_names(c, iso);
        spec_path_pop(c, old);
    }
}
