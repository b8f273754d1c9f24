/* iso_solve and iso_solution: the whole steady-state analysis of one design
 * as a value. Modes and effectivities come from an iso_solver (solver.c, the
 * direct method over frf.c); static deflection, weights and notches from the
 * model; the notches' TR figures from an iso_tr (bench.c). The solution owns
 * its arrays; iso_solution_free releases them. */
#include "internal.h"
#include "lapack.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void iso_case_default_harmonics(iso_case *c)
{
    static const struct {
        const char *label;
        int per_rev_of_n; /* multiple of N; 0 means 1/rev */
    } h[] = {{"1/rev", 0}, {"N/rev", 1}, {"2N/rev", 2}, {"3N/rev", 3}, {"4N/rev", 4}};
    c->n_harmonics = 5;
    for (size_t i = 0; i < 5; i++) {
        iso_fmt(c->harmonics[i].label, sizeof c->harmonics[i].label, "%s", h[i].label);
        double mult = h[i].per_rev_of_n == 0 ? 1.0 : (double)(h[i].per_rev_of_n * c->blades);
        c->harmonics[i].omega = mult * c->rotor_omega;
    }
}

void iso_solution_free(iso_solution *s)
{
    if (!s) return;
    free(s->frequency_hz);
    free(s->dominant);
    free(s->energy_fraction);
    free(s->elements);
    free(s->notch_hz);
    free(s->tr_at_notch);
    memset(s, 0, sizeof *s);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* nu / Omega = sqrt(a b m_b / I_b): the centrifugal force m_b Omega^2 (a + b)
 * on the blade cg, swung by a lag angle zeta, has the moment arm a b zeta /
 * (a + b) about the hinge, so the restoring moment is m_b a b Omega^2 zeta
 * against the inertia I_b. */
double iso_lag_frequency_ratio(double a, double b, double m_b, double I_b)
{
    if (!(a >= 0) || !(b > 0) || !(m_b > 0) || !(I_b > 0) || !isfinite(a) || !isfinite(b) ||
        !isfinite(m_b) || !isfinite(I_b))
        return NAN;
    return sqrt(a * b * m_b / I_b);
}

/* The 1968 mechanical-instability check (Table XXIII): the regressing lag
 * mode, seen in the fixed frame at Omega - nu, meets the hub's in-plane mode
 * omega_h when Omega = omega_h + nu, with nu held at its operating value:
 *   center / Omega_op = omega_h / Omega_op + nu / Omega_op. */
static void mechanical_instability(iso_solution *out, const iso_case *c)
{
    long best = -1;
    for (size_t r = 0; r < out->n_elastic; r++) {
        int d = out->dominant[r];
        if (d != ISO_X && d != ISO_PITCH && d != ISO_Y && d != ISO_ROLL) continue;
        /* frequency_hz is ascending, so the first in-plane mode is the lower of the
         * lowest x/pitch and the lowest y/roll one. */
        best = (long)r;
        break;
    }
    out->inplane_hub_mode = best;
    if (!(c->rotor_omega > 0) || !isfinite(c->rotor_omega)) {
        /* No operating speed to normalise on (a case built without a rotor). */
        out->inplane_hub_frequency_per_rev = out->lag_frequency_per_rev = NAN;
        out->instability_center_per_rev = out->operating_top_per_rev = NAN;
        out->instability_margin = out->operating_bottom_per_rev = NAN;
        out->lag_default = !(c->lag_omega > 0);
        return;
    }
    out->inplane_hub_frequency_per_rev =
        best >= 0 ? out->frequency_hz[best] * ISO_HZ / c->rotor_omega : NAN;
    out->lag_default = !(c->lag_omega > 0);
    out->lag_frequency_per_rev =
        out->lag_default ? ISO_LAG_PER_REV_DEFAULT : c->lag_omega / c->rotor_omega;
    out->instability_center_per_rev = out->inplane_hub_frequency_per_rev + out->lag_frequency_per_rev;
    out->operating_top_per_rev =
        c->speed_range[1] > 0 ? c->speed_range[1] / c->rotor_omega : 1.0;
    out->instability_margin = out->instability_center_per_rev / out->operating_top_per_rev - 1.0;
    out->operating_bottom_per_rev =
        c->speed_range[0] > 0 ? c->speed_range[0] / c->rotor_omega : 1.0;
}

const char *iso_instability_position(const iso_solution *s)
{
    if (!s || !isfinite(s->instability_center_per_rev) || !isfinite(s->instability_margin)) return NULL;
    if (s->instability_margin > 0) return "above";
    /* A center under the bottom of the range is crossed on run-up and
     * shut-down, not at an operating speed: not the same finding as one
     * inside it. */
    if (isfinite(s->operating_bottom_per_rev) &&
        s->instability_center_per_rev < s->operating_bottom_per_rev)
        return "below";
    return "inside";
}

iso_status iso_solve(const iso_model *model, const iso_case *c,
                     const iso_analysis_settings *settings, iso_solution *out, char *msg,
                     size_t ms)
{
    if (!out) return ISO_ERR_INVALID;
    memset(out, 0, sizeof *out);
    if (!model || !c || model->n == 0) {
        iso_fmt(msg, ms, "iso_solve needs a built model and a case");
        return ISO_ERR_INVALID;
    }
    if (!(c->gravity > 0) || !isfinite(c->gravity) || c->n_harmonics > ISO_MAX_HARMONICS) {
        iso_fmt(msg, ms, "case: gravity must be positive and at most %d harmonics",
                ISO_MAX_HARMONICS);
        return ISO_ERR_INVALID;
    }
    /* The fields the instability and per-rev figures divide by: an
     * unchecked 0 or NaN gave ISO_OK with NaN figures (and a reversed
     * speed range a margin far too safe). */
    if (c->blades < 1 || !(c->rotor_omega > 0) || !isfinite(c->rotor_omega)) {
        iso_fmt(msg, ms, "case: blades must be >= 1 (got %d) and rotor_omega positive and finite (got %g rad/s)",
                c->blades, c->rotor_omega);
        return ISO_ERR_INVALID;
    }
    if (!(c->lag_omega >= 0) || !isfinite(c->lag_omega)) {
        iso_fmt(msg, ms, "case: lag_omega must be 0 (the 0.200/rev default) or positive (got %g rad/s)", c->lag_omega);
        return ISO_ERR_INVALID;
    }
    if (!(c->speed_range[0] >= 0) || !(c->speed_range[1] >= c->speed_range[0]) || !isfinite(c->speed_range[1])) {
        iso_fmt(msg, ms, "case: speed_range must be 0 0 (not given) or 0 <= low <= high, finite (got %g %g rad/s)",
                c->speed_range[0], c->speed_range[1]);
        return ISO_ERR_INVALID;
    }
    iso_status st = ISO_OK;
    iso_solver *sv = iso_solver_create(model, settings, &c->excitation, &st, msg, ms);
    if (!sv) return st;
    size_t n = model->n, ne = n - sv->n_rigid;
    out->ndof = n;
    out->n_rigid = sv->n_rigid;
    out->n_elastic = ne;
    out->modal_available = sv->has_modal;
    out->frequency_hz = malloc((ne ? ne : 1) * sizeof *out->frequency_hz);
    out->dominant = malloc((ne ? ne : 1) * sizeof *out->dominant);
    out->energy_fraction = malloc((ne ? ne : 1) * ISO_NDIR * sizeof *out->energy_fraction);
    out->n_elements = model->n_el;
    out->elements = calloc(model->n_el, sizeof *out->elements);
    out->notch_hz = malloc((2 * model->n_el + 1) * sizeof *out->notch_hz);
    out->tr_at_notch = malloc(4 * (2 * model->n_el + 1) * sizeof *out->tr_at_notch);
    if (!out->frequency_hz || !out->dominant || !out->energy_fraction || !out->elements ||
        !out->notch_hz || !out->tr_at_notch) {
        iso_solver_destroy(sv);
        iso_fmt(msg, ms, "out of memory");
        return ISO_ERR_NOMEM;
    }
    for (size_t r = 0; r < ne; r++) {
        size_t k = sv->n_rigid + r;
        out->frequency_hz[r] = sqrt(fmax(sv->lambda[k], 0.0)) / ISO_HZ;
        out->dominant[r] = iso_solver_mode_dominant(sv, k, out->energy_fraction + r * ISO_NDIR);
    }
    mechanical_instability(out, c);
    out->n_harmonics = c->n_harmonics;
    for (size_t h = 0; h < c->n_harmonics; h++) {
        out->harmonics[h] = c->harmonics[h];
        st = iso_solver_effectivity(sv, ISO_METHOD_DIRECT, c->harmonics[h].omega,
                                    out->effectivity[h], out->excited[h]);
        if (st != ISO_OK) {
            iso_fmt(msg, ms, "harmonic %s: %s", c->harmonics[h].label, sv->msg);
            iso_solver_destroy(sv);
            return st;
        }
    }
    iso_solver_destroy(sv);

    /* Static deflection delta = m_F g / sum_i k_i e_iz^2: the lower body's
     * weight over the total vertical rate. */
    out->vertical_rate_n_per_m = iso_model_vertical_rate(model);
    out->static_deflection_m = out->vertical_rate_n_per_m > 0
                                   ? model->def.lower.mass * c->gravity / out->vertical_rate_n_per_m
                                   : INFINITY;
    out->isolator_mass_kg = iso_model_isolator_mass(model);
    out->isolator_weight_n = out->isolator_mass_kg * c->gravity;
    out->gross_weight_n = model->def.reference.mass * c->gravity;
    out->isolator_weight_fraction = out->isolator_weight_n / out->gross_weight_n;
    size_t nn = 0;
    for (size_t i = 0; i < model->n_el; i++) {
        iso_element_result *er = &out->elements[i];
        const iso_element *e = &model->el[i];
        iso_fmt(er->name, sizeof er->name, "%s", e->name);
        er->kind = e->kind;
        er->mass = iso_model_bar_mass(model, i);
        double w[2];
        er->n_notches = iso_model_notches(model, i, w);
        for (int k = 0; k < er->n_notches; k++) {
            er->notch_hz[k] = w[k] / ISO_HZ;
            out->notch_hz[nn++] = er->notch_hz[k];
        }
    }
    /* Distinct notches, ascending: identical isolators share one (equal to
     * 1e-9 relative). */
    qsort(out->notch_hz, nn, sizeof *out->notch_hz, cmp_double);
    size_t k = 0;
    for (size_t i = 0; i < nn; i++)
        if (k == 0 || fabs(out->notch_hz[i] - out->notch_hz[k - 1]) > 1e-9 * out->notch_hz[i])
            out->notch_hz[k++] = out->notch_hz[i];
    out->n_notches = k;
    double *t = out->tr_at_notch;
    out->bucket_width_fraction = t + k;
    out->bucket_lo_hz = t + 2 * k;
    out->bucket_hi_hz = t + 3 * k;
    for (size_t i = 0; i < 4 * k; i++) t[i] = NAN;
    iso_analysis_settings def;
    if (!settings) iso_analysis_settings_default(&def);
    if (settings ? settings->tr_figures : def.tr_figures) {
        iso_tr *tr = iso_tr_create();
        for (size_t q = 0; tr && q < k; q++) {
            /* The first bar with this notch stands for the identical ones. */
            for (size_t i = 0; i < model->n_el; i++) {
                const iso_element_result *er = &out->elements[i];
                int has = 0, which = 0;
                for (int w = 0; w < er->n_notches; w++)
                    if (fabs(er->notch_hz[w] - out->notch_hz[q]) <= 1e-9 * out->notch_hz[q]) {
                        has = 1;
                        which = w;
                    }
                if (!has) continue;
                iso_tr_result r;
                if (iso_tr_setup_element(tr, model, i, -1) == ISO_OK &&
                    iso_tr_analyze(tr, NULL, &r) == ISO_OK && which < r.n_notches) {
                    out->tr_at_notch[q] = r.tr_at_notch[which];
                    out->bucket_width_fraction[q] = r.bucket_width_fraction[which];
                    out->bucket_lo_hz[q] = r.bucket_lo_hz[which];
                    out->bucket_hi_hz[q] = r.bucket_hi_hz[which];
                }
                break;
            }
        }
        iso_tr_destroy(tr);
    }
    return ISO_OK;
}

/* Each element's static deflection at 1 g: the lower body hangs under its
 * weight on the isolators from the upper body, which the rotor holds (the
 * 1968 static deflection, without the bars' inertia). With the upper body
 * fixed, the lower body's 6 DOF u (at its cg) solve
 *     K_FF u = f,   f = (0, 0, -m_F g, 0, 0, 0),
 * K_FF the lower block of K, and element i deflects d_i = t_i . q = -gb_i . u
 * (a = 0). Symmetric layouts give d_i = delta_s e_z,i with
 * delta_s = m_F g / sum_k k_k e_z,k^2; an offset cg or an uneven layout
 * splits the load, which the one delta_s did not resolve.
 * K_FF is singular where no isolator resists a motion of the lower body:
 * a layout of vertical isolators only, which the transient command's
 * z,pitch (1968 plane) model runs, leaves x, y and yaw free. A motion v
 * with K_FF v = 0 deflects no isolator (v^T K_FF v = sum k (gb . v)^2), so
 * the deflections are those of the least-norm solution: K_FF is
 * diagonally scaled (S K S with unit diagonal, S = diag(1/sqrt(K_jj))),
 * split by dsyev and solved on the eigenvalues above eig_tol of the largest
 * (of at most 6; settings travel_free_eig_tol). 0 when the weight itself
 * has a component along a free motion (the lower body would fall:
 * |P_null S f| > load_tol |S f|, settings travel_free_load_tol) or on a
 * LAPACK failure. */
static int static_share(const iso_model *m, double g, size_t i, double eig_tol, double load_tol, double *d)
{
    size_t n = m->n, o = ISO_BODY_DOF;
    double A[36], S[6], w[6], work[6 * 34], f[6] = {0, 0, -m->def.lower.mass * g, 0, 0, 0}, u[6] = {0};
    for (size_t r = 0; r < 6; r++) {
        double kd = m->K[(o + r) + n * (o + r)];
        S[r] = kd > 0 ? 1 / sqrt(kd) : 1;
    }
    for (size_t c = 0; c < 6; c++)
        for (size_t r = 0; r < 6; r++) A[r + 6 * c] = S[r] * m->K[(o + r) + n * (o + c)] * S[c];
    int six = 6, lwork = 6 * 34, info = 0;
    dsyev_("V", "U", &six, A, &six, w, work, &lwork, &info);
    if (info != 0) return 0;
    double fs[6], fn = 0, fnull = 0;
    for (int r = 0; r < 6; r++) {
        fs[r] = S[r] * f[r];
        fn += fs[r] * fs[r];
    }
    for (int k = 0; k < 6; k++) {
        const double *v = A + 6 * k;
        double c = 0;
        for (int r = 0; r < 6; r++) c += v[r] * fs[r];
        if (!(w[k] > eig_tol * w[5])) {
            fnull += c * c;
            continue;
        }
        for (int r = 0; r < 6; r++) u[r] += S[r] * v[r] * c / w[k];
    }
    if (!(w[5] > 0) || fnull > load_tol * load_tol * fn) return 0;
    double ga[6], gb[6];
    iso_element_rows(&m->el[i], m->def.upper.cg, m->def.lower.cg, ga, gb);
    double s = 0;
    for (int k = 0; k < 6; k++) s -= gb[k] * u[k];
    *d = s;
    return isfinite(s);
}

/* The travel check. Static: each element's share of the lower body's
 * weight (static_share). Gusts: the model is linear in n, so the run at n
 * scales to any load factor: d(n') = (n'/n) d(n). */
iso_status iso_transient_travel(const iso_model *m, const iso_case *c,
                                const iso_transient_result *r, size_t i, double allowed_m,
                                const iso_transient_settings *s, iso_travel_check *out)
{
    if (!out) return ISO_ERR_INVALID;
    memset(out, 0, sizeof *out);
    out->margin_m = NAN;
    out->bottoms = -1;
    iso_transient_settings dflt;
    if (!s) {
        iso_transient_settings_default(&dflt);
        s = &dflt;
    }
    if (!m || !c || !r || m->n == 0 || i >= r->n_elements || i >= m->n_el || !r->in_model ||
        !(r->gross_weight_n > 0) || r->load_n == 0 || !(allowed_m >= 0) ||
        iso_transient_settings_validate(s, NULL, 0) != ISO_OK)
        return ISO_ERR_INVALID;
    double n_run = r->load_n / r->gross_weight_n;
    /* Without a static equilibrium of the lower body on the isolators the
     * 0-2 g envelope has no value, but the run's gusts do: the check goes on
     * with them as a lower bound of what is required (it can say bottoms,
     * never clear). */
    int have_static =
        static_share(m, c->gravity, i, s->travel_free_eig_tol, s->travel_free_load_tol, &out->static_1g_m);
    if (!have_static) out->static_1g_m = NAN;
    out->envelope_m = ISO_TRAVEL_ENVELOPE_G * out->static_1g_m;
    /* The signed extreme of the run, not the steady figure's sign times the
     * travel: the two differ where the largest lobe is the ringing's on the
     * other side (a pulse short against the period). */
    double peak = r->excursion_m ? r->excursion_m[i]
                                 : r->travel_m[i] * (r->steady_deflection_m[i] < 0 ? -1.0 : 1.0);
    out->gust_up_m = ISO_TRAVEL_GUST_UP_G / n_run * peak;
    out->gust_down_m = ISO_TRAVEL_GUST_DOWN_G / n_run * peak;
    out->required_m = fmax(fabs(out->gust_up_m), fabs(out->gust_down_m));
    if (have_static) out->required_m = fmax(fabs(out->envelope_m), out->required_m);
    out->allowed_m = allowed_m;
    out->static_unknown = !have_static;
    if (r->in_model[i] && allowed_m > 0) {
        out->margin_m = allowed_m - out->required_m;
        out->bottoms = out->required_m > allowed_m ? 1 : have_static ? 0 : -1;
    }
    return ISO_OK;
}

/* ---- The damping trade ---------------------------------------------------- */

void iso_damping_settings_default(iso_damping_settings *s)
{
    memset(s, 0, sizeof *s);
    s->direction = ISO_Z;
    s->n_points = 2000;
    s->log_spacing = 1;
}

iso_status iso_damping_trade(const iso_model_def *def, const iso_case *c,
                             const iso_analysis_settings *settings,
                             const iso_damping_settings *ds, size_t n, const double *values,
                             iso_damping_point *out, char *msg, size_t ms)
{
    iso_damping_settings dflt;
    if (!ds) {
        iso_damping_settings_default(&dflt);
        ds = &dflt;
    }
    if (!def || !c || !out || (n && !values) || !def->elements || def->n_elements == 0) {
        iso_fmt(msg, ms, "iso_damping_trade needs a design, a case, values and out");
        return ISO_ERR_INVALID;
    }
    /* n_points at most 1e8: np * 6 doubles must not wrap (it did at 2^61). */
    if (ds->direction < 0 || ds->direction >= ISO_NDIR || ds->n_points < 2 || ds->n_points > 100000000 ||
        !(c->rotor_omega > 0) || !(c->rotor_omega <= ISO_OMEGA_MAX) || c->blades < 1) {
        iso_fmt(msg, ms, "damping trade: bad direction, points (2 to 1e8) or rotor");
        return ISO_ERR_INVALID;
    }
    /* 0 is N/rev; anything else not a frequency is an error, not N/rev. */
    if (!(ds->omega_notch >= 0) || !(ds->omega_notch <= ISO_OMEGA_MAX)) {
        iso_fmt(msg, ms, "damping trade: omega_notch must be 0 (N/rev) or 0 < omega <= 1e100 rad/s (got %g)",
                ds->omega_notch);
        return ISO_ERR_INVALID;
    }
    double wn = c->blades * c->rotor_omega;
    double w_notch = ds->omega_notch > 0 ? ds->omega_notch : wn;
    double f0 = ds->f_lo_hz, f1 = ds->f_hi_hz;
    if (f0 == 0 && f1 == 0) {
        f0 = 0.1 * wn / ISO_HZ;
        f1 = 3.0 * wn / ISO_HZ;
    }
    if (!(f0 > 0) || !(f1 > f0) || !(f1 * ISO_HZ <= ISO_OMEGA_MAX)) {
        iso_fmt(msg, ms, "damping trade: the sweep needs 0 < f_lo_hz < f_hi_hz");
        return ISO_ERR_INVALID;
    }
    for (size_t v = 0; v < n; v++)
        if (!(values[v] >= 0) || !isfinite(values[v])) {
            iso_fmt(msg, ms, "damping value %zu must be finite and >= 0 (got %g)", v + 1, values[v]);
            return ISO_ERR_INVALID;
        }
    size_t np = ds->n_points, ne = def->n_elements;
    iso_element *el = malloc(ne * sizeof *el);
    double *w = malloc(np * sizeof *w), *E = malloc(np * ISO_NDIR * sizeof *E);
    iso_model *m = iso_model_create();
    iso_status st = ISO_OK;
    if (!el || !w || !E || !m) {
        iso_fmt(msg, ms, "out of memory");
        st = ISO_ERR_NOMEM;
        goto done;
    }
    for (size_t k = 0; k < np; k++) {
        double t = (double)k / (double)(np - 1);
        double f = ds->log_spacing ? f0 * pow(f1 / f0, t) : f0 + (f1 - f0) * t;
        w[k] = f * ISO_HZ;
    }
    iso_model_def d = *def;
    d.elements = el;
    for (size_t v = 0; v < n; v++) {
        memcpy(el, def->elements, ne * sizeof *el);
        for (size_t i = 0; i < ne; i++) {
            if (!ds->all_elements && el[i].kind == ISO_ELEMENT_SPRING) continue;
            if (ds->viscous) el[i].c = values[v];
            else el[i].eta = values[v];
            if (ds->absorbers && el[i].kind == ISO_ELEMENT_DUAL_BAR) {
                if (ds->viscous) el[i].c3 = values[v];
                else el[i].eta3 = values[v];
            }
        }
        iso_damping_point *p = &out[v];
        memset(p, 0, sizeof *p);
        p->value = values[v];
        if ((st = iso_model_build(m, &d)) != ISO_OK) {
            iso_fmt(msg, ms, "damping %g: %s", values[v], iso_model_message(m));
            goto done;
        }
        char smsg[512] = "";
        iso_solver *sv = iso_solver_create(m, settings, &c->excitation, &st, smsg, sizeof smsg);
        if (!sv) {
            iso_fmt(msg, ms, "damping %g: %s", values[v], smsg);
            goto done;
        }
        double En[ISO_NDIR];
        int ex[ISO_NDIR];
        st = iso_solver_effectivity(sv, ISO_METHOD_DIRECT, w_notch, En, ex);
        if (st == ISO_OK && !ex[ds->direction]) {
            iso_fmt(msg, ms, "damping trade: the case does not excite %s",
                    iso_direction_name(ds->direction));
            st = ISO_ERR_INVALID;
            iso_solver_destroy(sv);
            goto done;
        }
        if (st == ISO_OK) st = iso_solver_sweep(sv, ISO_METHOD_DIRECT, np, w, E, NULL);
        if (st != ISO_OK) {
            iso_fmt(msg, ms, "damping %g: %s", values[v], iso_solver_message(sv));
            iso_solver_destroy(sv);
            goto done;
        }
        iso_solver_destroy(sv);
        int dd = ds->direction;
        p->effectivity_notch = En[dd];
        p->min_effectivity = INFINITY;
        for (size_t k = 0; k < np; k++) {
            double e = E[k * ISO_NDIR + dd];
            if (e < p->min_effectivity) {
                p->min_effectivity = e;
                p->min_hz = w[k] / ISO_HZ;
            }
            /* A resonance: a local minimum of E below 1 (amplification). */
            if (k > 0 && k + 1 < np && e < 1 && e < E[(k - 1) * ISO_NDIR + dd] &&
                e <= E[(k + 1) * ISO_NDIR + dd] && p->n_peaks < ISO_DAMPING_MAX_PEAKS) {
                p->peak_hz[p->n_peaks] = w[k] / ISO_HZ;
                p->peak_effectivity[p->n_peaks++] = e;
            }
        }
    }
done:
    iso_model_destroy(m);
    free(el);
    free(w);
    free(E);
    return st;
}
