/* Text and CSV renderers of every report: text in the spec's units
 * (imperial or SI), CSV in SI with 9 significant digits. */
#include "report.h"
#include "design.h"
#include "spec_units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void fmt_eff(char *buf, size_t n, double E, int excited)
{
    if (!excited)
        snprintf(buf, n, "%s", "-");
    else if (isinf(E))
        snprintf(buf, n, "%s", "notch");
    else if (E >= 1000)
        snprintf(buf, n, "%.4g", E);
    else
        snprintf(buf, n, "%.3f", E);
}

iso_status iso_report_solution_text(FILE *out, const iso_spec *spec, const iso_solution *s)
{
    if (!out || !s) return ISO_ERR_INVALID;
    iso_disp_units u = iso_display_units(spec);
    if (spec && iso_spec_name(spec)[0]) fprintf(out, "%s\n\n", iso_spec_name(spec));
    fprintf(out, "Natural frequencies (%zu elastic modes; %zu rigid-body modes at 0 Hz)\n",
            s->n_elastic, s->n_rigid);
    for (size_t r = 0; r < s->n_elastic; r++)
        fprintf(out, "  %2zu  %10.4f Hz  %-5s (%.0f %% of kinetic energy)\n", r + 1,
                s->frequency_hz[r], iso_direction_name(s->dominant[r]), 100 * iso_mode_dominant_share(s, r));
    fprintf(out, "\nEffectivity (unisolated / isolated response at the response point)\n");
    fprintf(out, "  %-8s %9s", "harmonic", "Hz");
    for (int d = 0; d < ISO_NDIR; d++) fprintf(out, " %9s", iso_direction_name(d));
    fprintf(out, "\n");
    for (size_t h = 0; h < s->n_harmonics; h++) {
        fprintf(out, "  %-8s %9.4f", s->harmonics[h].label, s->harmonics[h].omega / ISO_HZ);
        for (int d = 0; d < ISO_NDIR; d++) {
            char b[32];
            fmt_eff(b, sizeof b, s->effectivity[h][d], s->excited[h][d]);
            fprintf(out, " %9s", b);
        }
        fprintf(out, "\n");
    }
    fprintf(out, "  (- : direction not excited; notch : above effectivity_max)\n\n");
    fprintf(out, "Static deflection      %.5g %s\n", s->static_deflection_m / u.defl_f, u.defl);
    fprintf(out, "Vertical spring rate   %.7g %s\n", s->vertical_rate_n_per_m / u.stiff_f, u.stiff);
    fprintf(out, "Isolator weight        %.6g %s (%.3f %% of gross weight %.6g %s)\n",
            s->isolator_weight_n / u.force_f, u.force, 100 * s->isolator_weight_fraction,
            s->gross_weight_n / u.force_f, u.force);
    fprintf(out, "Notch frequencies     ");
    for (size_t i = 0; i < s->n_notches; i++) fprintf(out, " %.6g Hz", s->notch_hz[i]);
    fprintf(out, "%s\n", s->n_notches ? "" : " none");
    for (size_t i = 0; i < s->n_notches && s->tr_at_notch; i++) {
        fprintf(out, "  notch %.6g Hz: TR %.4g", s->notch_hz[i], s->tr_at_notch[i]);
        /* No bucket at all: TR at the notch is above the level (damping), so
         * there are no edges to print (they are NAN, not numbers). */
        if (isfinite(s->bucket_width_fraction[i]) &&
            !(isfinite(s->bucket_lo_hz[i]) && isfinite(s->bucket_hi_hz[i])))
            fprintf(out, ", no bucket (TR stays above 0.1 at the notch)\n");
        else if (isfinite(s->bucket_width_fraction[i]))
            fprintf(out, ", bucket at TR 0.1: %.2f %% (%.5g to %.5g Hz)\n",
                    100 * s->bucket_width_fraction[i], s->bucket_lo_hz[i], s->bucket_hi_hz[i]);
        else
            fprintf(out, ", bucket at TR 0.1: edge outside the search range\n");
    }
    return iso_report_status(out);
}

iso_status iso_report_published_text(FILE *out, const iso_spec *spec, const iso_model *model,
                                     int *n_differ)
{
    if (n_differ) *n_differ = 0;
    if (!out || !spec) return ISO_ERR_INVALID;
    size_t n = iso_spec_n_published(spec);
    int failed = 0;
    if (n) fprintf(out, "\nPublished figures stated in the spec\n");
    for (size_t i = 0; i < n; i++) {
        iso_pub_row row;
        iso_published_row(spec, model, i, &row);
        failed += !row.pass;
        if (row.st != ISO_OK)
            fprintf(out, "  %-44s %-16s could not evaluate: %s\n", row.what, row.stmt, row.msg);
        else if (isinf(row.observed)) /* an exact notch, an undamped resonance */
            fprintf(out, "  %-44s %-16s computed %-10s %s\n", row.what, row.stmt, "unbounded",
                    row.pass ? "ok" : "DIFFERS");
        else if (row.pass)
            fprintf(out, "  %-44s %-16s computed %-10.4g ok\n", row.what, row.stmt, row.observed);
        else {
            /* Every digit: 4 could round a value just outside the statement
             * onto its bound (0.1169977 shown as 0.117 beside ">= 0.117"). */
            char num[40];
            iso_fmt_num(num, row.observed);
            fprintf(out, "  %-44s %-16s computed %-10s DIFFERS\n", row.what, row.stmt, num);
        }
        const iso_published *p = iso_spec_published(spec, i);
        if (p->source[0]) fprintf(out, "      source: %s\n", p->source);
    }
    if (n_differ) *n_differ = failed;
    return iso_report_status(out);
}

/* The flag after the margin: none above the range; a center under its
 * bottom is crossed on run-up, not run at, and says so. */
static const char *position_flag(const iso_solution *s)
{
    const char *pos = iso_instability_position(s);
    if (!pos || !strcmp(pos, "above")) return "";
    if (!strcmp(pos, "below")) return "  BELOW THE RANGE (crossed on run-up and shut-down)";
    return "  INSIDE THE RANGE";
}

/* The 1968 Table XXIII line of a solution. */
static void mechanical_instability_text(FILE *out, const iso_solution *s)
{
    if (!isfinite(s->instability_center_per_rev)) {
        fprintf(out, "Mechanical instability  no in-plane hub mode\n");
        return;
    }
    fprintf(out,
            "Mechanical instability  center at %.4f x operating rpm (in-plane hub %.4f/rev, %s "
            "mode %.5g Hz, + lag %.4f/rev%s);\n"
            "                        margin %+.1f %% over the operating range (top %.4f)%s\n",
            s->instability_center_per_rev, s->inplane_hub_frequency_per_rev,
            iso_direction_name(s->dominant[s->inplane_hub_mode]),
            s->frequency_hz[s->inplane_hub_mode], s->lag_frequency_per_rev,
            s->lag_default ? ", the 1968 default" : "", 100 * s->instability_margin,
            s->operating_top_per_rev, position_flag(s));
}

iso_status iso_report_solve_text(FILE *out, const iso_spec *spec, const iso_model *model,
                                 const iso_solution *s)
{
    if (!out || !spec || !model || !s) return ISO_ERR_INVALID;
    iso_status st = iso_report_solution_text(out, spec, s);
    if (st != ISO_OK) return st;
    mechanical_instability_text(out, s);
    return iso_report_published_text(out, spec, model, NULL);
}

iso_status iso_report_modes_text(FILE *out, const iso_spec *spec, const iso_solution *s)
{
    if (!out || !s) return ISO_ERR_INVALID;
    fprintf(out, "%s\n", spec ? iso_spec_name(spec) : "");
    /* A model with dual bars adds the absorbers' share. */
    int abs_col = s->ndof > 2 * ISO_BODY_DOF;
    fprintf(out, "  mode  frequency_hz  dominant   x     y     z     roll  pitch yaw  %s(kinetic energy fractions)\n",
            abs_col ? "absorber " : "");
    for (size_t r = 0; r < s->n_elastic; r++) {
        fprintf(out, "  %4zu  %12.5f  %-8s", r + 1, s->frequency_hz[r], iso_direction_name(s->dominant[r]));
        double b = 0;
        for (int d = 0; d < ISO_NDIR; d++) {
            fprintf(out, " %5.3f", s->energy_fraction[r * ISO_NDIR + d]);
            b += s->energy_fraction[r * ISO_NDIR + d];
        }
        if (abs_col) fprintf(out, " %5.3f", 1 - b);
        fprintf(out, "\n");
    }
    return iso_report_status(out);
}

/* Mode shapes, one row per elastic mode: each coordinate of q (upper and
 * lower body x y z roll pitch yaw, then any dual-bar z3) with translations
 * in the spec's length unit and rotations in rad, scaled so that the
 * largest magnitude is 1 (the sign of the largest is +). */
iso_status iso_report_modes_shapes_text(FILE *out, const iso_spec *spec, const iso_solver *solver,
                                        const iso_solution *s)
{
    if (!out || !solver || !s) return ISO_ERR_INVALID;
    size_t n = iso_solver_n_modes(solver);
    if (n != s->ndof || s->n_rigid + s->n_elastic > n) return ISO_ERR_INVALID;
    iso_status st = iso_report_modes_text(out, spec, s);
    if (st != ISO_OK) return st;
    iso_disp_units u = iso_display_units(spec);
    fprintf(out, "\n  mode shapes (translations in %s, rotations in rad; each scaled to a largest entry of 1)\n",
            u.len);
    fprintf(out, "  %4s ", "mode");
    for (size_t i = 0; i < n; i++) {
        char nm[32];
        if (i < 2 * ISO_BODY_DOF)
            snprintf(nm, sizeof nm, "%c.%s", i < ISO_BODY_DOF ? 'U' : 'L', iso_direction_name((int)(i % ISO_BODY_DOF)));
        else
            snprintf(nm, sizeof nm, "z3#%zu", i - 2 * ISO_BODY_DOF + 1);
        fprintf(out, " %7s", nm);
    }
    fprintf(out, "\n");
    for (size_t r = 0; r < s->n_elastic; r++) {
        const double *phi = iso_solver_mode_shape(solver, s->n_rigid + r);
        double big = 0;
        for (size_t i = 0; i < n; i++) {
            int rot = i < 2 * ISO_BODY_DOF && i % ISO_BODY_DOF >= 3;
            double a = rot ? phi[i] : phi[i] / u.len_f;
            if (fabs(a) > fabs(big)) big = a;
        }
        fprintf(out, "  %4zu ", r + 1);
        for (size_t i = 0; i < n; i++) {
            int rot = i < 2 * ISO_BODY_DOF && i % ISO_BODY_DOF >= 3;
            double a = big != 0 ? (rot ? phi[i] : phi[i] / u.len_f) / big : 0;
            /* -0.000 would read as a sign where there is none. */
            if (fabs(a) < 5e-4) fprintf(out, " %7s", "0");
            else fprintf(out, " %+7.3f", a);
        }
        fprintf(out, "\n");
    }
    return iso_report_status(out);
}

iso_status iso_report_sweep_csv(FILE *out, size_t n, const double *omega, const double *E,
                                const int excited[ISO_NDIR])
{
    if (!out || (n && (!omega || !E)) || !excited) return ISO_ERR_INVALID;
    fputs("frequency_hz,E_x,E_y,E_z,E_roll,E_pitch,E_yaw\n", out);
    return iso_sweep_csv_rows(out, n, omega, NULL, E, excited);
}

iso_status iso_report_sweep_text(FILE *out, const iso_spec *spec, iso_method method, size_t n,
                                 const double *omega, const double *E, const int excited[ISO_NDIR])
{
    if (!out || (n && (!omega || !E)) || !excited) return ISO_ERR_INVALID;
    if (spec && iso_spec_name(spec)[0]) fprintf(out, "%s\n", iso_spec_name(spec));
    fprintf(out, "Effectivity against frequency, %zu points (%s method)\n", n,
            method == ISO_METHOD_MODAL ? "modal" : "direct");
    fprintf(out, "  %12s", "Hz");
    for (int d = 0; d < ISO_NDIR; d++) fprintf(out, " %9s", iso_direction_name(d));
    fprintf(out, "\n");
    for (size_t k = 0; k < n; k++) {
        fprintf(out, "  %12.6g", omega[k] / ISO_HZ);
        for (int d = 0; d < ISO_NDIR; d++) {
            char b[32];
            fmt_eff(b, sizeof b, E[k * ISO_NDIR + d], excited[d]);
            fprintf(out, " %9s", b);
        }
        fprintf(out, "\n");
    }
    fprintf(out, "  (- : direction not excited; notch : above effectivity_max)\n");
    return iso_report_status(out);
}

/* The figures of an iso_tr_result; resonances outside [lo, hi] Hz are not
 * listed. */
static void tr_figures_text(FILE *out, const iso_tr_result *r, double lo_hz, double hi_hz)
{
    for (int i = 0; i < r->n_notches; i++) {
        fprintf(out, "  notch %d   %10.4f Hz   TR %.4g (%.1f %% isolation)\n", i + 1, r->notch_hz[i],
                r->tr_at_notch[i], 100 * (1 - r->tr_at_notch[i]));
        if (isfinite(r->bucket_width_fraction[i]) &&
            !(isfinite(r->bucket_lo_hz[i]) && isfinite(r->bucket_hi_hz[i]))) {
            fprintf(out, "            no bucket: TR stays above 0.1 at the notch\n");
        } else if (isfinite(r->bucket_width_fraction[i])) {
            fprintf(out, "            bucket at TR 0.1: %.2f %% of the notch, %.4f to %.4f Hz\n",
                    100 * r->bucket_width_fraction[i], r->bucket_lo_hz[i], r->bucket_hi_hz[i]);
        } else {
            /* An edge not found within the search range (the notch frequency
             * /1.5 to x1.5, and not past the geometric mid-point to another notch). */
            char lo[32], hi[32];
            if (isfinite(r->bucket_lo_hz[i])) snprintf(lo, sizeof lo, "%.4f Hz", r->bucket_lo_hz[i]);
            else snprintf(lo, sizeof lo, "below the range");
            if (isfinite(r->bucket_hi_hz[i])) snprintf(hi, sizeof hi, "%.4f Hz", r->bucket_hi_hz[i]);
            else snprintf(hi, sizeof hi, "above the range");
            fprintf(out, "            bucket at TR 0.1: open (TR stays under 0.1 from %s to %s)\n", lo, hi);
        }
    }
    size_t outside = 0;
    for (size_t i = 0; i < r->n_resonances; i++) {
        if (r->resonance_hz[i] < lo_hz || r->resonance_hz[i] > hi_hz) {
            outside++;
            continue;
        }
        fprintf(out, "  resonance %10.4f Hz   TR ", r->resonance_hz[i]);
        if (isfinite(r->tr_at_resonance[i])) fprintf(out, "%.4g\n", r->tr_at_resonance[i]);
        else fprintf(out, "unbounded (undamped)\n");
    }
    /* The JSON lists every resonance; the text those of the sweep. */
    if (outside)
        fprintf(out, "  (%zu more resonance%s outside the sweep; --json lists them all)\n", outside,
                outside > 1 ? "s" : "");
}

static iso_status tr_csv(FILE *out, size_t n, const double *omega, const double *hz, const double *tr)
{
    if (!out || (n && ((!omega && !hz) || !tr))) return ISO_ERR_INVALID;
    fputs("frequency_hz,tr,phase_deg\n", out);
    char line[128];
    for (size_t k = 0; k < n; k++) {
        char *p = line;
        p += iso_fmt_g9(p, hz ? hz[k] : omega[k] / ISO_HZ);
        *p++ = ',';
        p += iso_fmt_g9(p, hypot(tr[2 * k], tr[2 * k + 1]));
        *p++ = ',';
        p += iso_fmt_g9(p, atan2(tr[2 * k + 1], tr[2 * k]) * 180 / ISO_PI);
        *p++ = '\n';
        if (fwrite(line, 1, (size_t)(p - line), out) != (size_t)(p - line)) return ISO_ERR_IO;
    }
    return iso_report_status(out);
}

iso_status iso_report_tr_csv(FILE *out, size_t n, const double *omega, const double *tr)
{
    return tr_csv(out, n, omega, NULL, tr);
}

iso_status iso_report_tr_csv_hz(FILE *out, size_t n, const double *hz, const double *tr)
{
    return tr_csv(out, n, NULL, hz, tr);
}

iso_status iso_report_tr_text(FILE *out, const iso_spec *spec, const char *element,
                              const iso_tr_result *r, size_t n, const double *omega, const double *tr)
{
    if (!out || !r || !n || !omega || !tr) return ISO_ERR_INVALID;
    double f0 = omega[0] / ISO_HZ, f1 = omega[n - 1] / ISO_HZ;
    fprintf(out, "%s\nTransmissibility across %s (output / input motion), %zu points %g-%g Hz\n",
            spec ? iso_spec_name(spec) : "", element ? element : "the unit", n, f0, f1);
    tr_figures_text(out, r, f0, f1);
    double best = INFINITY, at = 0;
    for (size_t k = 0; k < n; k++) {
        double m = hypot(tr[2 * k], tr[2 * k + 1]);
        if (m < best) {
            best = m;
            at = omega[k] / ISO_HZ;
        }
    }
    fprintf(out, "  lowest TR on the sweep: %.4g at %.4f Hz\n", best, at);
    return iso_report_status(out);
}

iso_status iso_report_bench_text(FILE *out, const iso_spec *spec, const iso_tr *tr,
                                 const iso_tr_result *r)
{
    const iso_bench_def *b = spec ? iso_spec_bench(spec) : NULL;
    if (!out || !b || !tr || !r || !iso_tr_unit(tr)) return ISO_ERR_INVALID;
    /* In the spec's units: imperial shows weights (at the spec's g) and
     * rates per inch, each in the unit the user wrote for its kind if any
     * (a rig's figures are quoted as lb and lb/in). */
    int imp = iso_spec_units(spec) == ISO_UNITS_IMPERIAL;
    double g = iso_spec_case(spec)->gravity;
    double mf = imp ? g / ISO_LBF : 1.0, kf = imp ? ISO_IN / ISO_LBF : 1.0;
    const char *mu = imp ? "lb" : "kg", *ku = imp ? "lb/in" : "N/m";
    const char *wu;
    double wf;
    if (spec_units_first(spec, SU_STIFF, &wu, &wf)) {
        ku = wu;
        kf = 1 / wf;
    }
    if (imp && spec_units_first(spec, SU_FORCE, &wu, &wf)) {
        mu = wu;
        mf = g / wf;
    } else if (!imp && spec_units_first(spec, SU_MASS, &wu, &wf)) {
        mu = wu;
        mf = 1 / wf;
    }
    fprintf(out, "%s\n\nBench rig: one unit between %.6g %s (input) and %.6g %s (output)\n",
            iso_spec_name(spec), b->input_mass * mf, mu, b->output_mass * mf, mu);
    const iso_element *u = iso_tr_unit(tr);
    if (u->kind != ISO_ELEMENT_SPRING)
        fprintf(out, "Unit: K %.6g %s, bar %.6g %s, R/r %g, j %g, eta %g", u->k * kf, ku, u->mass * mf,
                mu, u->rho, u->j, u->eta);
    else
        fprintf(out, "Unit: spring K %.6g %s, eta %g", u->k * kf, ku, u->eta);
    if (u->kind == ISO_ELEMENT_DUAL_BAR)
        fprintf(out, "; M3 %.6g %s on K3 %.6g %s at lambda %g", u->m3 * mf, mu, u->k3 * kf, ku,
                u->lambda);
    fprintf(out, "\nTransmissibility TR = output motion / input motion\n");
    tr_figures_text(out, r, 0, INFINITY);
    return iso_report_published_text(out, spec, NULL, NULL);
}

static void effectivity_cell(char *b, size_t n, double e)
{
    if (isinf(e)) snprintf(b, n, "notch");
    else snprintf(b, n, "%.3g", e);
}

iso_status iso_report_optimize_text(FILE *out, const iso_spec *spec, iso_problem *p,
                                    const iso_opt_result *r)
{
    if (!out || !spec || !p || !r || !r->x || r->n != iso_problem_n_vars(p) ||
        r->m != iso_problem_n_constraints(p))
        return ISO_ERR_INVALID;
    iso_opt_view v;
    iso_status st = iso_opt_view_take(&v, spec, p, r);
    if (st != ISO_OK) return st;
    size_t n = r->n, m = r->m;
    fprintf(out, "%s\n%s: %s (%s)\n%zu evaluations, %.3f s\n\n", iso_spec_name(spec), r->algorithm,
            iso_opt_outcome_name(r->outcome), r->reason, r->evaluations, r->seconds);
    fprintf(out, "  %-26s %16s %16s  (spec units)\n", "design variable", "start", "optimum");
    for (size_t k = 0; k < n; k++) {
        double fu;
        const char *u = iso_display_var_unit(spec, p, k, &fu);
        double s0 = iso_problem_var_value(p, k, v.x0[k]), s1 = iso_problem_var_value(p, k, r->x[k]);
        int ab = r->at_bound ? r->at_bound[k] : 0, fx = r->fixed && r->fixed[k];
        fprintf(out, "  %-26s %16.7g %16.7g %s%s\n", iso_problem_var_name(p, k), s0 / fu, s1 / fu, u,
                fx ? "  (fixed: equal bounds)" : ab < 0 ? "  (at lower bound)" : ab > 0 ? "  (at upper bound)" : "");
    }
    /* Flat directions: the objective and the active constraints do not
     * change along them, so the optimum is not unique there. */
    for (size_t j = 0; j < r->n_flat && r->flat; j++) {
        const double *w = r->flat + j * n;
        size_t nz = 0, k1 = 0;
        for (size_t k = 0; k < n; k++)
            if (w[k] != 0) {
                nz++;
                k1 = k;
            }
        if (nz == 1) {
            fprintf(out, "  flat: %s: the objective and the active constraints do not depend on it",
                    iso_problem_var_name(p, k1));
            double *b = r->flat_whole_range && r->flat_whole_range[j] ? malloc(2 * n * sizeof *b) : NULL;
            if (b) { /* the variable's bounds, in spec units */
                iso_problem_bounds(p, b, b + n);
                double fu;
                const char *uk = iso_display_var_unit(spec, p, k1, &fu);
                double lo = iso_problem_var_value(p, k1, b[k1]) / fu, hi = iso_problem_var_value(p, k1, b[n + k1]) / fu;
                fprintf(out, "; any value in [%.7g, %.7g] %s is optimal", fmin(lo, hi), fmax(lo, hi), uk);
                free(b);
            }
            fprintf(out, "\n");
        } else {
            fprintf(out, "  flat direction (weights in range-scaled variables):");
            for (size_t k = 0; k < n; k++)
                if (w[k] != 0) fprintf(out, " %+.3f %s", w[k], iso_problem_var_name(p, k));
            fprintf(out, ": the objective and the active constraints do not change along it\n");
        }
    }
    /* One weighted term of a length or a force: unscaled in the spec's unit
     * (the objective is weight x value); else SI (a sum of unlike terms). */
    const design_desc *dd = iso_spec_design(spec);
    const iso_disp_units du = iso_display_units(spec);
    const char *ou = "SI";
    double of = 1;
    if (dd && dd->n_obj == 1 && dd->obj[0].qd && dd->obj[0].weight == 1 &&
        (dd->obj[0].qd->unit == QU_LENGTH || dd->obj[0].qd->unit == QU_FORCE)) {
        ou = dd->obj[0].qd->unit == QU_LENGTH ? du.defl : du.force;
        of = dd->obj[0].qd->unit == QU_LENGTH ? du.defl_f : du.force_f;
    } else if (dd && dd->n_obj >= 1) {
        /* Terms of one plain kind (-ln E, a ratio) have no unit: say none
         * rather than "SI", as the JSON's objective_unit "" does. */
        int plain = 1;
        for (size_t i = 0; i < dd->n_obj; i++) plain &= dd->obj[i].qd && dd->obj[i].qd->unit == QU_NONE;
        if (plain) ou = "(a plain number)";
    }
    /* Only weight-like terms are scaled by their start value; -ln E terms
     * are not, so "1 at the start" holds only when the start reads 1. */
    int scaled1 = fabs(fabs(v.f0) - 1) <= 1e-12;
    fprintf(out, "\n  %-26s %16.7g %16.7g (%s; unscaled %.7g -> %.7g %s)\n", "objective", v.f0, r->f,
            scaled1 ? "scaled: 1 at the start" : "as the optimizer sees it", v.obj0 / of, v.obj1 / of, ou);
    const iso_disp_units cu = iso_display_units(spec);
    size_t n_sens = 0;
    fprintf(out, "\n  %-44s %12s %12s %10s  (deflections in %s, forces in %s)\n", "constraint", "value", "limit",
            "margin", cu.defl, cu.force);
    for (size_t i = 0; i < m; i++) {
        double val, lim;
        int lower;
        (void)iso_display_constraint(spec, p, i, r->g, &val, &lim, &lower);
        double margin = lower ? (val - lim) / fabs(lim) : (lim - val) / fabs(lim);
        fprintf(out, "  %-44s %12.6g %12.6g %+9.2f%%%s", iso_problem_constraint_name(p, i), val, lim,
                100 * margin, r->g[i] > -1e-6 ? (r->g[i] > 1e-6 ? "  VIOLATED" : "  active") : "");
        if (v.sens && v.sens[i].multiplier > 0 && isfinite(v.sens[i].elasticity)) {
            fprintf(out, "  %+.4g %%/%%", v.sens[i].elasticity);
            n_sens++;
        }
        fprintf(out, "\n");
    }
    if (n_sens)
        fprintf(out, "  (%%/%%: the optimum objective's change in %% per 1 %% rise of the limit, from the KKT\n"
                     "   multipliers: first order, while the same constraints stay active)\n");
    if (r->travel_unchecked)
        fprintf(out, "\n  travel: not checked by time integration at this design (%s)\n", r->travel_unchecked_why);
    if (r->n_travel && r->travel) {
        /* The travel constraints' closed-form envelope against the same
         * figure by time integration (iso_opt_result_travel). */
        fprintf(out, "\n  travel by time integration at this design (every DOF, the model's damping, %.4g steps per\n"
                     "  shortest period; the constraint's value is a closed-form envelope; %s)\n",
                r->travel_steps_per_period, cu.defl);
        int w = 10;
        for (size_t i = 0; i < r->n_travel; i++) {
            size_t l = strlen(iso_problem_constraint_name(p, r->travel[i].constraint));
            if ((int)l > w) w = (int)l;
        }
        fprintf(out, "  %-*s %12s %12s %12s %9s %11s\n", w, "constraint", "envelope", "integrated", "limit", "at, s",
                "calibrated");
        for (size_t i = 0; i < r->n_travel; i++) {
            const iso_opt_travel *t = &r->travel[i];
            char kb[24] = "";
            if (t->kappa != 1) snprintf(kb, sizeof kb, "x%.6f", t->kappa);
            fprintf(out, "  %-*s %12.6g %12.6g %12.6g %9.4g %11s%s\n", w, iso_problem_constraint_name(p, t->constraint),
                    t->envelope_m / cu.defl_f, t->integrated_m / cu.defl_f, t->limit_m / cu.defl_f, t->at_s, kb,
                    t->exceeds ? "  EXCEEDS" : "");
        }
        if (r->travel_rounds)
            fprintf(out, "  the optimizer met the envelope, calibrated to the time integration where it understated "
                         "it (the constraint's value is the calibrated x the envelope), in %zu re-run%s\n",
                    r->travel_rounds, r->travel_rounds == 1 ? "" : "s");
        if (r->travel_exceeds)
            fprintf(out, "  %zu of %zu travel figures exceed their limit by time integration: the envelope "
                         "understates them\n",
                    r->travel_exceeds, r->n_travel);
    }
    if (v.before_ok && v.after_ok) {
        const iso_solution *b = &v.before, *a = &v.after;
        fprintf(out, "\n  %-26s", "natural frequencies, Hz");
        for (size_t k = 0; k < a->n_elastic; k++) fprintf(out, " %8.3f", b->frequency_hz[k]);
        fprintf(out, "  (start)\n  %-26s", "");
        for (size_t k = 0; k < a->n_elastic; k++) fprintf(out, " %8.3f", a->frequency_hz[k]);
        fprintf(out, "  (optimum)\n\n  effectivity (start -> optimum)\n");
        for (size_t h = 0; h < a->n_harmonics; h++) {
            fprintf(out, "  %-8s", a->harmonics[h].label);
            for (int dd = 0; dd < ISO_NDIR; dd++) {
                if (!a->excited[h][dd]) continue;
                char b0[16], b1[16];
                effectivity_cell(b0, sizeof b0, b->effectivity[h][dd]);
                effectivity_cell(b1, sizeof b1, a->effectivity[h][dd]);
                fprintf(out, "  %s %s->%s", iso_direction_name(dd), b0, b1);
            }
            fprintf(out, "\n");
        }
        iso_disp_units u = iso_display_units(spec);
        fprintf(out, "\n  static deflection %.4g -> %.4g %s, tuning-mass weight %.5g -> %.5g %s\n",
                b->static_deflection_m / u.defl_f, a->static_deflection_m / u.defl_f, u.defl,
                b->isolator_weight_n / u.force_f, a->isolator_weight_n / u.force_f, u.force);
    }
    if (r->starts > 0 && r->optima) {
        /* Multistart: what the evidence supports, one row per distinct
         * objective value (optima within multistart_f_tol of the row's
         * first; the JSON lists every optimum), with the design of its best
         * optimum in spec units and the objective unscaled (SI) and scaled. */
        fprintf(out, "\n  best of %zu starts: %zu distinct optima, %zu distinct values, %zu starts "
                     "infeasible; stopped: %s; objective in %s\n",
                r->starts, r->n_optima, r->n_values, r->starts_infeasible, r->stop_rule, ou);
        fprintf(out, "  one row per distinct value, as the reason counts the best: optima = distinct designs at it,\n"
                     "  found = starts that ended at them, first = the first of those starts; design: the row's best\n");
        fprintf(out, "  %3s %-9s %14s %12s %9s %7s %6s %6s", "#", "status", "objective", "scaled", "KKT res", "optima",
                "found", "first");
        for (size_t k = 0; k < n; k++) fprintf(out, " %12.12s", iso_problem_var_name(p, k));
        fprintf(out, "\n");
        size_t row = 0, j = 0;
        while (j < r->n_optima && row < 12) {
            const iso_opt_optimum *q = &r->optima[j];
            size_t e = j + 1, found = q->count, first = q->first_start;
            while (e < r->n_optima && r->optima[e].value_index == q->value_index) {
                found += r->optima[e].count;
                if (r->optima[e].first_start < first) first = r->optima[e].first_start;
                e++;
            }
            double fq;
            double obj = iso_problem_eval(p, q->x, &fq, NULL, NULL, NULL) == ISO_OK ? iso_problem_objective_si(p) : NAN;
            fprintf(out, "  %3zu %-9s %14.7g %12.7g %9.2g %7zu %6zu %6zu", ++row, iso_opt_outcome_name(q->outcome), obj / of,
                    q->f, q->kkt_residual, e - j, found, first);
            for (size_t k = 0; k < n; k++) {
                double fu;
                (void)iso_display_var_unit(spec, p, k, &fu);
                fprintf(out, " %12.6g", iso_problem_var_value(p, k, q->x[k]) / fu);
            }
            fprintf(out, "\n");
            j = e;
        }
        if (j < r->n_optima) fprintf(out, "  ... %zu more optima (the JSON lists all)\n", r->n_optima - j);
        double fl;
        (void)iso_problem_eval(p, r->x, &fl, NULL, NULL, NULL); /* p's model stays r->x's */
    }
    fprintf(out, "\n");
    iso_opt_view_free(&v);
    return iso_report_status(out);
}

iso_status iso_report_optimize_header(FILE *out, iso_problem *p, const iso_opt_result *r)
{
    if (!out || !p || !r || !r->x || r->n != iso_problem_n_vars(p)) return ISO_ERR_INVALID;
    double f;
    double obj = iso_problem_eval(p, r->x, &f, NULL, NULL, NULL) == ISO_OK ? iso_problem_objective_si(p)
                                                                         : NAN;
    fprintf(out, "# isotune %s optimize: status %s, algorithm %s\n", iso_version(),
            iso_opt_outcome_name(r->outcome), r->algorithm);
    fprintf(out, "#   objective %.17g (SI; scaled %.17g), max violation %.3g, %zu evaluations, %.3f s\n",
            obj, r->f, r->max_violation, r->evaluations, r->seconds);
    fprintf(out, "#   reason: %s\n", r->reason);
    if (r->travel_exceeds)
        fprintf(out, "#   travel: %zu of %zu travel figures exceed their limit by time integration\n",
                r->travel_exceeds, r->n_travel);
    return iso_report_status(out);
}

/* ---- isotune transient ---------------------------------------------------- */

/* CSV field: quoted when it holds a comma, a quote or a line break. */
static void csv_name(FILE *out, const char *name, const char *suffix)
{
    if (strpbrk(name, ",\"\r\n")) {
        fputc('"', out);
        for (const char *p = name; *p; p++) {
            if (*p == '"') fputc('"', out);
            fputc(*p, out);
        }
        fprintf(out, "%s\"", suffix);
    } else
        fprintf(out, "%s%s", name, suffix);
}

iso_status iso_report_transient_csv(FILE *out, const iso_model *model,
                                    const iso_transient_result *r)
{
    if (!out || !model || !r || !r->time_s || r->n_elements != iso_model_n_elements(model))
        return ISO_ERR_INVALID;
    fprintf(out, "time_s,pitch_deg");
    for (size_t i = 0; i < r->n_elements; i++)
        if (r->in_model[i]) {
            fputc(',', out);
            csv_name(out, iso_model_element(model, i)->name, "_m");
        }
    fputc('\n', out);
    char b[32];
    for (size_t k = 0; k < r->n_steps; k++) {
        iso_fmt_g9(b, r->time_s[k]);
        fputs(b, out);
        fputc(',', out);
        iso_fmt_g9(b, r->pitch_rad[k] * 180 / ISO_PI);
        fputs(b, out);
        for (size_t i = 0; i < r->n_elements; i++)
            if (r->in_model[i]) {
                fputc(',', out);
                iso_fmt_g9(b, r->deflection_m[i * r->n_steps + k]);
                fputs(b, out);
            }
        if (fputc('\n', out) == EOF) break;
    }
    return iso_report_status(out);
}

iso_status iso_report_transient_text(FILE *out, const iso_spec *spec, const iso_model *model,
                                     const iso_transient_settings *s,
                                     const iso_transient_result *r, double allowed_travel_m)
{
    if (!out || !model || !s || !r || r->n_elements != iso_model_n_elements(model))
        return ISO_ERR_INVALID;
    iso_disp_units u = iso_display_units(spec);
    const double deg = 180 / ISO_PI;
    double n = r->gross_weight_n > 0 ? r->load_n / r->gross_weight_n : NAN;
    if (spec && iso_spec_name(spec)[0]) fprintf(out, "%s\n\n", iso_spec_name(spec));
    /* "ramp of 0.6 s to +3 g, then held"; "1/2 sin^2 pulse of 0.6 s at +3 g"
     * (the ramp read "ramp (held) pulse of 0.6 s at +3 g"). */
    fprintf(out, r->input == ISO_TRANSIENT_RAMP ? "Transient: ramp of %g s to %+g g, then held (hub load %.6g %s on GW %.6g %s)\n"
                                                : "Transient: 1/2 sin^2 pulse of %g s at %+g g (hub load %.6g %s on GW %.6g %s)\n",
            r->duration_s, n,
            r->load_n / u.force_f, u.force, r->gross_weight_n / u.force_f, u.force);
    fprintf(out, "  DOF %s (%zu, %zu rigid), method %s, dt %.4g s, %zu steps to %.4g s; elastic "
                 "modes %.4g to %.4g Hz\n",
            r->dofs == ISO_TRANSIENT_DOF_Z_PITCH ? "z,pitch (the 1968 plane model)" : "all",
            r->ndof, r->n_rigid, r->method == ISO_TRANSIENT_NEWMARK ? "newmark" : "modal (exact)",
            r->dt_s, r->n_steps, r->sim_time_s, r->lowest_hz, r->highest_hz);
    if (isfinite(r->eta_omega_rad_s))
        fprintf(out, "  Structural damping (eta) enters as viscous K_I / omega_eq, omega_eq = %.4g Hz "
                     "(transient.eta_frequency sets it)\n", r->eta_omega_rad_s / ISO_HZ);
    fprintf(out, "\n");
    const iso_element *eg = iso_model_element(model, r->governing);
    fprintf(out, "Steady deflection     %+.6g %s (%s)\n", r->steady_m / u.defl_f, u.defl,
            eg ? eg->name : "?");
    fprintf(out, "Vibratory deflection  %.6g %s\n", r->vibratory_m / u.defl_f, u.defl);
    fprintf(out, "Relative pitch        %+.6g deg steady, %.6g deg vibratory (+: upper body nose down)\n\n",
            r->steady_pitch_rad * deg, r->vibratory_pitch_rad * deg);
    fprintf(out, "  %-20s %11s %11s %11s %11s %11s %11s  (%s)\n", "isolator", "steady", "vibratory",
            "2 g static", "+3.0 g", "-0.5 g", "required", u.defl);
    int dropped = 0, unchecked = 0;
    for (size_t i = 0; i < r->n_elements; i++) {
        if (!r->in_model[i]) {
            dropped++;
            continue;
        }
        iso_travel_check tc;
        int have = spec && iso_transient_travel(model, iso_spec_case(spec), r, i,
                                                allowed_travel_m, s, &tc) == ISO_OK;
        unchecked += have && tc.static_unknown;
        fprintf(out, "  %-20s %+11.6f %11.6f", iso_model_element(model, i)->name,
                r->steady_deflection_m[i] / u.defl_f, r->vibratory_deflection_m[i] / u.defl_f);
        if (have) {
            if (tc.static_unknown) fprintf(out, " %11s", "-");
            else fprintf(out, " %+11.6f", tc.envelope_m / u.defl_f);
            fprintf(out, " %+11.6f %+11.6f %11.6f%s", tc.gust_up_m / u.defl_f, tc.gust_down_m / u.defl_f,
                    tc.required_m / u.defl_f, tc.static_unknown ? "+" : "");
            if (tc.bottoms >= 0)
                fprintf(out, "  %s (margin %+.4g %s)", tc.bottoms ? "BOTTOMS" : "clear",
                        tc.margin_m / u.defl_f, u.defl);
        }
        fputc('\n', out);
    }
    if (dropped)
        fprintf(out, "  (%d elements not in the %s model: in-plane members)\n", dropped,
                r->dofs == ISO_TRANSIENT_DOF_Z_PITCH ? "z,pitch" : "retained");
    if (unchecked)
        fprintf(out, "  NO STATIC SHARE for %d isolator%s (-): the isolators do not hold the lower body's weight in "
                     "static equilibrium (it has a free motion under its weight), so the 0-2 g envelope has no value;\n"
                     "  required+ is the gusts' alone, a lower bound: BOTTOMS where they exceed the travel, never "
                     "clear\n", unchecked, unchecked == 1 ? "" : "s");
    if (allowed_travel_m > 0)
        fprintf(out, "Allowed travel        %.6g %s either way from the unloaded position\n",
                allowed_travel_m / u.defl_f, u.defl);
    else
        fprintf(out, "Allowed travel        not given (transient: {allowed_travel: ...} in the "
                     "spec)\n");
    return iso_report_status(out);
}

/* ---- isotune damping ------------------------------------------------------ */

iso_status iso_report_damping_csv(FILE *out, const iso_damping_settings *s, size_t n,
                                  const iso_damping_point *p)
{
    if (!out || !s || (n && !p)) return ISO_ERR_INVALID;
    size_t np = 0;
    for (size_t v = 0; v < n; v++) np = p[v].n_peaks > np ? p[v].n_peaks : np;
    fprintf(out, "%s,effectivity_at_frequency,min_effectivity,min_hz", s->viscous ? "c_n_s_per_m" : "loss_factor");
    for (size_t k = 0; k < np; k++) fprintf(out, ",peak%zu_hz,peak%zu_effectivity", k + 1, k + 1);
    fputc('\n', out);
    char b[32];
    for (size_t v = 0; v < n; v++) {
        const double row[4] = {p[v].value, p[v].effectivity_notch, p[v].min_effectivity, p[v].min_hz};
        for (int j = 0; j < 4; j++) {
            iso_fmt_g9(b, row[j]);
            fprintf(out, "%s%s", j ? "," : "", b);
        }
        for (size_t k = 0; k < np; k++) {
            if (k < p[v].n_peaks) {
                iso_fmt_g9(b, p[v].peak_hz[k]);
                fprintf(out, ",%s", b);
                iso_fmt_g9(b, p[v].peak_effectivity[k]);
                fprintf(out, ",%s", b);
            } else
                fputs(",,", out);
        }
        fputc('\n', out);
    }
    return iso_report_status(out);
}

iso_status iso_report_damping_text(FILE *out, const iso_spec *spec, const iso_case *c,
                                   const iso_damping_settings *s, size_t n,
                                   const iso_damping_point *p)
{
    if (!out || !c || !s || (n && !p)) return ISO_ERR_INVALID;
    iso_disp_units u = iso_display_units(spec);
    double wn = c->blades * c->rotor_omega;
    if (spec && iso_spec_name(spec)[0]) fprintf(out, "%s\n\n", iso_spec_name(spec));
    /* The figure is E at one frequency (N/rev unless omega_notch says
     * otherwise): the notch depth only when the bars notch there, so the
     * column names the frequency, not "the notch". */
    double w_at = s->omega_notch > 0 ? s->omega_notch : wn;
    int at_nrev = fabs(w_at - wn) <= 1e-12 * wn;
    char col[40];
    if (at_nrev) snprintf(col, sizeof col, "E at N/rev");
    else snprintf(col, sizeof col, "E at %.4g Hz", w_at / ISO_HZ);
    fprintf(out, "Damping trade, direction %s: %s%s%s applied to %s; E at %.5g Hz%s, sweep "
                 "%.5g to %.5g Hz (%zu points)\n",
            iso_direction_name(s->direction),
            s->viscous ? "viscous C (" : "loss factor eta", s->viscous ? u.damp : "", s->viscous ? ")" : "",
            s->absorbers ? (s->all_elements ? "every element and absorber" : "every bar and absorber")
                         : (s->all_elements ? "every element" : "every bar"),
            w_at / ISO_HZ, at_nrev ? " (N/rev)" : "",
            s->f_lo_hz > 0 ? s->f_lo_hz : 0.1 * wn / ISO_HZ,
            s->f_hi_hz > 0 ? s->f_hi_hz : 3.0 * wn / ISO_HZ, s->n_points);
    fprintf(out, "  %12s %14s %12s %10s  resonance peaks (Hz: E)\n", s->viscous ? "C" : "eta",
            col, "min E", "at Hz");
    for (size_t v = 0; v < n; v++) {
        char eb[32];
        if (isinf(p[v].effectivity_notch)) snprintf(eb, sizeof eb, "notch");
        else snprintf(eb, sizeof eb, "%.5g", p[v].effectivity_notch);
        /* C is SI inside; shown in the spec's damping unit (force/velocity). */
        double val = s->viscous ? p[v].value / u.damp_f : p[v].value;
        fprintf(out, "  %12.6g %14s %12.5g %10.5g ", val, eb, p[v].min_effectivity, p[v].min_hz);
        for (size_t k = 0; k < p[v].n_peaks; k++)
            fprintf(out, " %.5g: %.4g", p[v].peak_hz[k], p[v].peak_effectivity[k]);
        fputc('\n', out);
    }
    return iso_report_status(out);
}

/* ---- Pareto front (isotune pareto, --csv) ------------------------------- */

/* A quantity's display unit in the spec's system: deflections in in or mm,
 * forces in lb or N (the optimize report's). */
static double pareto_disp(const iso_spec *spec, const char *q, const char **unit)
{
    iso_disp_units u = iso_display_units(spec);
    const char *s = iso_pareto_unit_suffix(q);
    if (!strcmp(s, "m")) {
        *unit = u.defl;
        return u.defl_f;
    }
    if (!strcmp(s, "n")) {
        *unit = u.force;
        return u.force_f;
    }
    *unit = "";
    return 1;
}

static void pareto_csv_field(FILE *out, double v)
{
    char b[40];
    if (isfinite(v)) {
        iso_fmt_g9(b, v);
        fputs(b, out);
    }
}

iso_status iso_report_pareto_csv(FILE *out, iso_pareto *pa, const char *const *spec_paths)
{
    const iso_pareto_summary *S = iso_pareto_summary_of(pa);
    const iso_pareto_settings *set = iso_pareto_settings_of(pa);
    iso_problem *p = iso_pareto_problem(pa);
    if (!out || !S || !set || !p) return ISO_ERR_INVALID;
    size_t n = iso_problem_n_vars(p);
    char key[96];
    fprintf(out, "index,status,limit_%s,on_front,duplicate", iso_pareto_unit_suffix(set->objectives[1]));
    for (int k = 0; k < 2; k++) {
        const char *jk = iso_quantity_json_key(set->objectives[k]);
        fprintf(out, ",%s", jk ? jk : set->objectives[k]);
    }
    iso_pareto_slope_key(set, key, sizeof key);
    fprintf(out, ",%s", key);
    for (size_t k = 0; k < n; k++) {
        iso_pareto_var_key(pa, k, key, sizeof key);
        fprintf(out, ",%s", key);
    }
    fputs(",spec\n", out);
    for (size_t i = 0; i < S->n_points; i++) {
        const iso_pareto_point *q = iso_pareto_point_at(pa, i);
        fprintf(out, "%zu,%s,", i, q->ran ? iso_opt_outcome_name(q->outcome) : "not run");
        pareto_csv_field(out, q->limit);
        fprintf(out, ",%d,%d", q->on_front, q->duplicate);
        for (int k = 0; k < 2; k++) {
            fputc(',', out);
            pareto_csv_field(out, q->value[k]);
        }
        fputc(',', out);
        pareto_csv_field(out, q->trade);
        for (size_t k = 0; k < n; k++) {
            fputc(',', out);
            if (q->ran) pareto_csv_field(out, iso_problem_var_value(p, k, q->x[k]));
        }
        fputc(',', out);
        /* RFC 4180 quoting for a path with a comma, quote or newline. */
        const char *sp = spec_paths ? spec_paths[i] : NULL;
        if (sp && strpbrk(sp, ",\"\n\r")) {
            fputc('"', out);
            for (const char *c = sp; *c; c++) {
                if (*c == '"') fputc('"', out);
                fputc(*c, out);
            }
            fputc('"', out);
        } else if (sp) {
            fputs(sp, out);
        }
        fputc('\n', out);
    }
    return iso_report_status(out);
}

iso_status iso_report_pareto_text(FILE *out, const iso_spec *spec, iso_pareto *pa, const char *const *spec_paths)
{
    const iso_pareto_summary *S = iso_pareto_summary_of(pa);
    const iso_pareto_settings *set = iso_pareto_settings_of(pa);
    if (!out || !S || !set) return ISO_ERR_INVALID;
    const char *A = set->objectives[0], *B = set->objectives[1], *ua, *ub;
    double fa = pareto_disp(spec, A, &ua), fb = pareto_disp(spec, B, &ub);
    if (spec && iso_spec_name(spec)[0]) fprintf(out, "%s\n", iso_spec_name(spec));
    fprintf(out, "Pareto front: minimise %s subject to %s <= limit (epsilon constraint), %zu limits in %zu "
            "chain%s\n", A, B, S->n_points, S->n_chains, S->n_chains == 1 ? "" : "s");
    fprintf(out, "  limits %.6g to %.6g %s (%s)\n", S->range[0] / fb, S->range[1] / fb, ub,
            S->range_from_anchors ? "from the anchors" : "as given");
    if (S->replaced[0])
        fprintf(out, "  the sweep's limit replaces the spec's constraint \"%s\"\n", S->replaced);
    if (S->n_kept) {
        fprintf(out, "  %s on %s stay%s in force, and the front stops where %s:", S->n_kept == 1 ? "another constraint" : "other constraints",
                set->objectives[1], S->n_kept == 1 ? "s" : "", S->n_kept == 1 ? "it binds" : "they bind");
        for (size_t k = 0; k < S->n_kept && k < ISO_PARETO_MAX_KEPT; k++) fprintf(out, "%s \"%s\"", k ? "," : "", S->kept[k]);
        fprintf(out, "%s\n", S->n_kept > ISO_PARETO_MAX_KEPT ? ", ..." : "");
    }
    for (int k = 0; k < 2; k++)
        fprintf(out, "  anchor, %s alone: %s, %s %.6g %s, %s %.6g %s\n", set->objectives[k],
                iso_opt_outcome_name(S->anchor_outcome[k]), A, S->anchor_value[k][0] / fa, ua, B,
                S->anchor_value[k][1] / fb, ub);
    fprintf(out, "\n  %3s %12s %18s %18s %12s  %-10s %s\n", "#", "limit", A, B, "dA/dB", "status", "");
    char ul[32], ua2[32], ub2[32], us[48];
    snprintf(ul, sizeof ul, "(%s)", ub);
    snprintf(ua2, sizeof ua2, "(%s)", ua);
    snprintf(ub2, sizeof ub2, "(%s)", ub);
    snprintf(us, sizeof us, "(%s/%s)", ua[0] ? ua : "1", ub[0] ? ub : "1");
    fprintf(out, "  %3s %12s %18s %18s %12s\n", "", ul, ua2, ub2, us);
    for (size_t i = 0; i < S->n_points; i++) {
        const iso_pareto_point *q = iso_pareto_point_at(pa, i);
        char rp[96] = "";
        if (q->repaired) {
            const char *sep = q->on_front || q->duplicate ? ", " : "";
            if (q->repaired_from == ISO_PARETO_FROM_ANCHOR(0) || q->repaired_from == ISO_PARETO_FROM_ANCHOR(1))
                snprintf(rp, sizeof rp, "%srepaired from the %s anchor", sep,
                         q->repaired_from == ISO_PARETO_FROM_ANCHOR(0) ? A : B);
            else
                snprintf(rp, sizeof rp, "%srepaired from point %zu", sep, q->repaired_from);
        }
        char sl[24] = "-";
        if (isfinite(q->trade)) snprintf(sl, sizeof sl, "%.6g", q->trade * fb / fa);
        fprintf(out, "  %3zu %12.6g %18.8g %18.8g %12s  %-10s %s%s%s%s\n", i, q->limit / fb, q->value[0] / fa,
                q->value[1] / fb, sl, q->ran ? iso_opt_outcome_name(q->outcome) : "not run",
                q->on_front ? "front" : "", q->duplicate ? (q->on_front ? ", limit not active" : "limit not active (duplicate)") : "",
                i == S->knee ? ", knee" : "", rp);
    }
    fprintf(out, "\n  %zu of %zu points on the front", S->n_front, S->n_points);
    if (S->n_duplicates) fprintf(out, ", %zu with the limit not active", S->n_duplicates);
    if (S->n_not_feasible) fprintf(out, ", %zu not feasible", S->n_not_feasible);
    fprintf(out, "; %zu evaluations\n", S->evaluations);
    if (S->n_repaired)
        fprintf(out, "  repaired: %zu point%s whose chain optimum was worse than a computed design feasible for its "
                "limit, re-run from that design (%zu re-run%s); each point is a local optimum\n", S->n_repaired,
                S->n_repaired == 1 ? "" : "s", S->repair_runs, S->repair_runs == 1 ? "" : "s");
    if (S->interrupted)
        fprintf(out, "  interrupted: the points computed so far, as their chains left them (the repair did not run, so "
                     "the front need not be monotone); the point marked interrupted is the best of its run so far, not "
                     "an optimum, and the points marked not run were not computed\n");
    if (S->n_front_travel_unchecked)
        fprintf(out, "  travel: %zu front point%s not checked by time integration (%s)\n", S->n_front_travel_unchecked,
                S->n_front_travel_unchecked == 1 ? "" : "s", S->travel_unchecked_why);
    if (S->n_front_travel_exceeds) {
        fprintf(out, "  travel: %zu front point%s exceed%s a travel limit by time integration (the optimizer met the "
                     "closed-form envelope): point%s",
                S->n_front_travel_exceeds, S->n_front_travel_exceeds == 1 ? "" : "s",
                S->n_front_travel_exceeds == 1 ? "s" : "", S->n_front_travel_exceeds == 1 ? "" : "s");
        for (size_t i = 0, k = 0; i < S->n_points; i++) {
            const iso_pareto_point *q = iso_pareto_point_at(pa, i);
            if (q->travel_exceeds > 0) fprintf(out, "%s %zu (%ld)", k++ ? "," : "", i, q->travel_exceeds);
        }
        fprintf(out, "\n");
    }
    if (isfinite(S->hypervolume))
        fprintf(out, "  hypervolume %.9g %s x %s against the reference point (%.6g %s, %.6g %s): %s\n",
                S->hypervolume / (fa * fb), ua, ub, S->reference[0] / fa, ua, S->reference[1] / fb, ub,
                S->reference_default ? "1.1 x the worst of each objective over the front" : "as given");
    if (S->knee != ISO_NOT_FOUND) {
        const iso_pareto_point *q = iso_pareto_point_at(pa, S->knee);
        fprintf(out, "  knee: point %zu (%.6g %s, %.6g %s), %.4g from the line through the two extreme front "
                "points (objectives normalised over the front)\n", S->knee, q->value[0] / fa, ua, q->value[1] / fb,
                ub, S->knee_distance);
    } else {
        fprintf(out, "  knee: none (fewer than 3 front points, or no point below the line through the extremes)\n");
    }
    if (spec_paths) {
        size_t first = S->n_points;
        for (size_t i = 0; i < S->n_points && first == S->n_points; i++)
            if (spec_paths[i]) first = i;
        if (first < S->n_points) fprintf(out, "  tuned specs: %s ...\n", spec_paths[first]);
    }
    return iso_report_status(out);
}
