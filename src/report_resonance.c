/* The ground-resonance reports (`isotune resonance`): JSON in SI with the
 * unit in each key (docs/json.md, "resonance"), text in the spec's units
 * (rotor speeds in rpm, frequencies in Hz, the blade in the spec's system). */
#include "report.h"
#include "json_build.h"

#include <math.h>
#include <stdint.h>
#include <string.h>


static const char *analysis_name(const iso_resonance_result *r)
{
    return r->ground ? "ground_resonance" : "air_resonance_without_aerodynamics";
}

iso_status iso_report_resonance_json(FILE *out, const iso_spec *spec, const iso_resonance_def *d,
                                     const iso_resonance_settings *s, const iso_resonance_result *r)
{
    int oom_ = 0, *oom = &oom_;
    if (!out || !d || !s || !r || (r->n_points && !r->points)) return ISO_ERR_INVALID;
    json_object *o = OBJ();
    if (!o) return ISO_ERR_NOMEM;
    double W = r->operating_omega;
    ADD(o, "isotune_version", STR(iso_version()));
    if (spec && iso_spec_name(spec)[0]) ADD(o, "name", STR(iso_spec_name(spec)));
    ADD(o, "analysis", STR(analysis_name(r)));
    /* coleman: cyclic lag coordinates, fixed-frame eigenvalues; floquet:
     * individual blades, exponents ln(mu)/T (Im defined modulo Omega) */
    ADD(o, "method", STR(r->floquet ? "floquet" : "coleman"));
    json_object *set = OBJ();
    ADD(set, "from_fraction", NUM(s->from));
    ADD(set, "to_fraction", NUM(s->to));
    ADD(set, "points", INT64((int64_t)s->points));
    ADD(set, "zero_tol", NUM(s->zero_tol));
    ADD(set, "growth_tol", NUM(s->growth_tol));
    ADD(set, "edge_tol_rad_per_s", NUM(s->edge_tol * W));
    ADD(set, "lag_share", NUM(s->lag_share));
    ADD(set, "loss_factors", STR(s->eta_omega > 0 ? "viscous" : "left_out"));
    ADD(set, "eta_frequency_hz", s->eta_omega > 0 ? NUM(s->eta_omega / ISO_HZ) : NULL);
    ADD(set, "floquet_steps_per_revolution", r->floquet ? INT64((int64_t)r->floquet_steps) : NULL);
    ADD(o, "settings", set);
    json_object *rot = OBJ();
    ADD(rot, "blades", INT64(d->blades));
    ADD(rot, "operating_speed_rad_per_s", NUM(W));
    json_object *rng = ARR();
    PUSH(rng, NUM(r->operating_lo));
    PUSH(rng, NUM(r->operating_hi));
    ADD(rot, "operating_range_rad_per_s", rng);
    ADD(rot, "lag_frequency_per_rev", NUM(r->lag_nu));
    ADD(rot, "blade_mass_kg", NUM(d->blade_mass));
    ADD(rot, "hinge_offset_m", NUM(d->hinge_offset));
    ADD(rot, "cg_from_hinge_m", NUM(d->cg_from_hinge));
    ADD(rot, "inertia_kg_m2", NUM(d->inertia));
    ADD(rot, "lag_stiffness_n_m_per_rad", NUM(d->lag_stiffness));
    ADD(rot, "lag_damper_n_m_s_per_rad", NUM(d->lag_damping));
    ADD(o, "rotor", rot);
    ADD(o, "landing_gear_points", INT64((int64_t)d->n_gear));
    json_object *ur = ARR();
    for (size_t k = 0; k < r->n_ranges; k++) {
        json_object *x = OBJ();
        ADD(x, "from_rad_per_s", NUM(r->range_lo[k]));
        ADD(x, "to_rad_per_s", NUM(r->range_hi[k]));
        ADD(x, "from_fraction", NUM(r->range_lo[k] / W));
        ADD(x, "to_fraction", NUM(r->range_hi[k] / W));
        ADD(x, "from_is_sweep_end", BOOL(r->range_lo_open[k]));
        ADD(x, "to_is_sweep_end", BOOL(r->range_hi_open[k]));
        ADD(x, "peak_growth_rate_per_s", NUM(r->range_peak[k]));
        ADD(x, "peak_at_rad_per_s", NUM(r->range_peak_omega[k]));
        PUSH(ur, x);
    }
    ADD(o, "unstable_ranges", ur);
    ADD(o, "ranges_truncated", BOOL(r->ranges_truncated));
    json_object *op = OBJ();
    ADD(op, "unstable", BOOL(r->unstable_in_operating));
    ADD(op, "least_lag_damping_ratio", NUM(r->operating_lag_zeta));
    ADD(op, "least_lag_damping_at_rad_per_s", NUM(r->operating_lag_zeta_omega));
    ADD(op, "lag_mode_frequency_hz", NUM(r->operating_lag_freq / ISO_HZ));
    /* both methods: the largest Re lambda over the operating range (minus
     * the least decay rate; Floquet's defensible figure in place of the
     * regressing-lag damping ratio, which is null there) */
    ADD(op, "max_real_per_s", NUM(r->operating_max_re));
    ADD(op, "max_real_at_rad_per_s", NUM(r->operating_max_re_omega));
    ADD(op, "margin_rad_per_s", isfinite(r->margin_omega) ? NUM(r->margin_omega) : NULL);
    ADD(op, "margin_fraction", isfinite(r->margin_omega) ? NUM(r->margin_omega / W) : NULL);
    ADD(op, "nearest_range", r->margin_range >= 0 ? INT64(r->margin_range) : NULL);
    ADD(op, "margin_is_upper_bound", BOOL(r->margin_upper_bound));
    ADD(o, "operating", op);
    json_object *pts = ARR();
    for (size_t i = 0; i < r->n_points; i++) {
        const iso_resonance_point *p = &r->points[i];
        json_object *x = OBJ();
        ADD(x, "rotor_speed_rad_per_s", NUM(p->omega));
        ADD(x, "max_real_per_s", NUM(p->max_re));
        if (r->floquet) {
            /* the principal frequency, rotating frame, in [0, Omega/2]: not
             * the fixed-frame frequency of the Coleman keys */
            ADD(x, "max_real_floquet_frequency_hz", NUM(p->max_re_im / ISO_HZ));
            ADD(x, "unstable", BOOL(p->unstable));
        } else {
            ADD(x, "max_real_mode_hz", NUM(p->max_re_im / ISO_HZ));
            ADD(x, "unstable", BOOL(p->unstable));
            ADD(x, "lag_damping_ratio", NUM(p->lag_zeta));
            ADD(x, "lag_mode_hz", NUM(p->lag_freq / ISO_HZ));
            ADD(x, "lag_share", NUM(p->lag_share));
        }
        /* every mode at this speed (the Coleman diagram's), ascending; Floquet:
         * every exponent, its principal frequency and Re only */
        json_object *ms = ARR();
        for (size_t k = 0; r->modes && k < p->n_modes; k++) {
            const iso_resonance_mode *md = &r->modes[i * r->mode_stride + k];
            json_object *y = OBJ();
            if (r->floquet) {
                ADD(y, "floquet_frequency_hz", NUM(md->freq / ISO_HZ));
                ADD(y, "real_per_s", NUM(md->re));
            } else {
                ADD(y, "frequency_hz", NUM(md->freq / ISO_HZ));
                ADD(y, "damping_ratio", NUM(md->zeta));
                ADD(y, "real_per_s", NUM(md->re));
                ADD(y, "lag_share", NUM(md->lag_share));
            }
            PUSH(ms, y);
        }
        ADD(x, "modes", ms);
        PUSH(pts, x);
    }
    ADD(o, "points", pts);
    return iso_json_emit(out, o, oom_, 1);
}

iso_status iso_report_resonance_text(FILE *out, const iso_spec *spec, const iso_resonance_def *d,
                                     const iso_resonance_settings *s, const iso_resonance_result *r)
{
    if (!out || !d || !s || !r) return ISO_ERR_INVALID;
    iso_disp_units u = iso_display_units(spec);
    int imp = spec && iso_spec_units(spec) == ISO_UNITS_IMPERIAL;
    const char *mu = imp ? "lbf ft" : "N m";
    double mf = imp ? ISO_LBF * ISO_FT : 1;
    double W = r->operating_omega, rpm = ISO_RPM;
    if (spec && iso_spec_name(spec)[0]) fprintf(out, "%s\n", iso_spec_name(spec));
    fprintf(out, "%s (%s)\n",
            r->ground ? "Ground resonance" : "Air resonance without aerodynamics (no landing gear: free-free)",
            r->floquet ? "Floquet: individual blades, monodromy over a revolution" : "Coleman, damped complex eigenvalues");
    fprintf(out, "  rotor: %d blades at %.6g rpm", d->blades, W / rpm);
    if (r->operating_hi > r->operating_lo)
        fprintf(out, " (operating %.6g to %.6g rpm)", r->operating_lo / rpm, r->operating_hi / rpm);
    fprintf(out, "; lag frequency %.4f/rev\n", r->lag_nu);
    fprintf(out, "  blade: mass %.6g %s, hinge offset %.6g %s, cg from hinge %.6g %s, inertia %.6g %s\n",
            d->blade_mass / u.mass_f, u.mass, d->hinge_offset / u.len_f, u.len, d->cg_from_hinge / u.len_f,
            u.len, d->inertia / u.inertia_f, u.inertia);
    fprintf(out, "  lag spring %.6g %s/rad, lag damper %.6g %s s/rad (per blade)\n", d->lag_stiffness / mf, mu,
            d->lag_damping / mf, mu);
    fprintf(out, "  landing gear: %zu points; isolator loss factors: ", d->n_gear);
    if (s->eta_omega > 0)
        fprintf(out, "viscous K_I/omega at %.6g Hz\n", s->eta_omega / ISO_HZ);
    else
        fprintf(out, "left out (viscous damping only)\n");
    fprintf(out, "  sweep %.6g to %.6g rpm (%.3g to %.3g x operating), %zu points; unstable where "
                 "a mode has Re(lambda) > %.3g |lambda|\n",
            s->from * W / rpm, s->to * W / rpm, s->from, s->to, s->points, s->growth_tol);
    if (r->floquet)
        fprintf(out, "  Floquet exponents lambda = ln(mu)/T of the monodromy matrix (%zu steps per revolution); "
                     "Im lambda is defined only modulo the rotor speed\n",
                r->floquet_steps);
    fprintf(out, "\nUnstable rotor-speed ranges (edges to %.2g rpm):\n", s->edge_tol * W / rpm);
    if (!r->n_ranges) fprintf(out, "  none in the sweep\n");
    for (size_t k = 0; k < r->n_ranges; k++)
        fprintf(out, "  %.6g%s to %.6g%s rpm (%.4f to %.4f x operating), peak growth %.4g 1/s at %.6g rpm\n",
                r->range_lo[k] / rpm, r->range_lo_open[k] ? " (the sweep's start)" : "", r->range_hi[k] / rpm,
                r->range_hi_open[k] ? " (the sweep's end)" : "", r->range_lo[k] / W, r->range_hi[k] / W,
                r->range_peak[k], r->range_peak_omega[k] / rpm);
    if (r->ranges_truncated) fprintf(out, "  (more ranges than %d; the rest not listed)\n", ISO_RESONANCE_MAX_RANGES);
    fprintf(out, "\nOperating range:\n");
    if (!r->unstable_in_operating)
        fprintf(out, "  stable\n");
    else if (r->margin_range >= 0)
        fprintf(out, "  UNSTABLE: unstable range %ld (%.6g to %.6g rpm) meets the operating range\n",
                r->margin_range + 1, r->range_lo[r->margin_range] / rpm, r->range_hi[r->margin_range] / rpm);
    else
        fprintf(out, "  UNSTABLE: an operating speed outside the listed ranges is unstable\n");
    if (r->floquet) {
        if (isfinite(r->operating_max_re))
            fprintf(out, "  %s %.4g 1/s (max Re lambda %.4g 1/s) at %.6g rpm; no regressing-lag "
                         "damping ratio (Floquet: the modes' frequencies are defined only modulo the rotor speed)\n",
                    r->operating_max_re > 0 ? "largest growth rate" : "least decay rate", fabs(r->operating_max_re),
                    r->operating_max_re, r->operating_max_re_omega / rpm);
    } else if (isfinite(r->operating_lag_zeta))
        fprintf(out, "  least regressing-lag damping ratio %.4g at %.6g rpm (mode at %.4g Hz)\n",
                r->operating_lag_zeta, r->operating_lag_zeta_omega / rpm, r->operating_lag_freq / ISO_HZ);
    else
        fprintf(out, "  no regressing-lag mode found\n");
    if (r->unstable_in_operating)
        fprintf(out, "  margin: none (0 rpm)\n");
    else if (isfinite(r->margin_omega))
        fprintf(out, "  margin to the nearest unstable range%s: %s%.6g rpm (%.1f %% of the operating speed)%s\n",
                r->margin_range >= 0 ? "" : " (not listed: past the first 16)", r->margin_upper_bound ? "at most " : "",
                r->margin_omega / rpm, 100 * r->margin_omega / W,
                r->margin_upper_bound ? ": that range reaches the sweep's end toward the operating range, or the operating "
                                        "range lies past the sweep's end and the speeds between were not swept" : "");
    else
        fprintf(out, "  margin: no unstable range in the sweep\n");
    return ferror(out) ? ISO_ERR_IO : ISO_OK;
}
