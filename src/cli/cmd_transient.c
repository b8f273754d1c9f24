/* isotune transient: the isolators' deflection under a vertical load-factor
 * pulse or ramp (docs/transient.md), with the travel check against the
 * spec's allowed travel. */
#include "cli.h"
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static double duration = NAN, load_g = NAN, steps = NAN;
static int csv, json;
static const char *input_name, *dofs_name, *method_name, *opath, *plot;
static const char *const inputs[] = {"sin2", "ramp", NULL};
static const char *const dofs_choices[] = {"all", "z,pitch", NULL};
static const char *const methods[] = {"auto", "modal", "newmark", NULL};
static const cli_opt opts[] = {
    {"--input", CLI_CHOICE, &input_name, 0, 0, 0, inputs, "sin2 or ramp"},
    {"--duration", CLI_DOUBLE, &duration, 0, 1e6, 1, NULL, "a duration in s, > 0 and at most 1e6"},
    {"--load-g", CLI_DOUBLE, &load_g, -1e6, 1e6, 0, NULL, "a load factor in g (non-zero)"},
    {"--dofs", CLI_CHOICE, &dofs_name, 0, 0, 0, dofs_choices, "all or z,pitch"},
    {"--method", CLI_CHOICE, &method_name, 0, 0, 0, methods, "auto, modal or newmark"},
    {"--steps-per-period", CLI_DOUBLE, &steps, 2, 1e6, 0, NULL, "a number from 2 to 1e6"},
    {"--csv", CLI_FLAG, &csv, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"-o", CLI_STRING, &opath, 0, 0, 0, NULL, NULL},
    {"--plot", CLI_STRING, &plot, 0, 0, 0, NULL, NULL},
};
const cli_command cli_transient_cmd = {
    "transient", "SPEC --input sin2|ramp --duration S --load-g G [--dofs all|z,pitch]\n"
                 "             [--method auto|modal|newmark] [--steps-per-period N]\n"
                 "             [--json|--csv] [-o FILE] [--plot FILE.svg]",
    "isolator deflection and relative pitch under a vertical load-factor pulse (1/2 sin^2)\n"
    "      or ramp on the free aircraft; travel at 0-2 g and +3.0/-0.5 g against the spec's\n"
    "      transient.allowed_travel. Defaults: --dofs z,pitch (the 1968 plane model),\n"
    "      --method auto, --steps-per-period 20; the spec's transient: section gives the\n"
    "      rest, and these flags override it",
    opts, sizeof opts / sizeof opts[0], 1, 1};

/* The plane (z, pitch) model leaves out roll, lateral motion and the
 * in-plane members. When the aircraft couples them with the vertical load
 * (a lateral cg offset, an uneven lateral layout, inclined isolators) its
 * figures are not the aircraft's, and nothing in them shows it. Compare
 * the two models' quasi-static deflections under the held load (a ramp's
 * steady figure): more than plane_check_tol (a setting) of the largest apart at an
 * isolator, say so. A full model that cannot run (mechanisms that only
 * the plane model is free of) gives no comparison. */
static void plane_check(const iso_model *model, const iso_case *c, const iso_transient_settings *s0)
{
    iso_transient_settings q = *s0;
    q.input = ISO_TRANSIENT_RAMP;
    q.load_factor_g = 1;
    q.histories = 0;
    iso_transient *t = iso_transient_create();
    iso_transient_result ra, rp;
    memset(&ra, 0, sizeof ra);
    memset(&rp, 0, sizeof rp);
    int ok = t != NULL;
    q.dofs = ISO_TRANSIENT_DOF_ALL;
    ok = ok && iso_transient_run(t, model, c, &q, &ra) == ISO_OK;
    q.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    ok = ok && iso_transient_run(t, model, c, &q, &rp) == ISO_OK && ra.n_elements == rp.n_elements;
    if (ok) {
        double ref = 0, worst = 0;
        size_t wi = 0;
        /* The isolators the plane model reports (the in-plane members it
         * drops are not its figures; what they change is in these). */
        for (size_t i = 0; i < ra.n_elements; i++) {
            if (!rp.in_model[i]) continue;
            double da = ra.steady_deflection_m[i], dp = rp.steady_deflection_m[i];
            ref = fmax(ref, fabs(da));
            if (fabs(da - dp) > worst) {
                worst = fabs(da - dp);
                wi = i;
            }
        }
        /* A member the plane model drops (lateral, longitudinal) reads 0
         * there, so its full-model deflection is what the plane figures
         * miss: inclined vertical isolators push the upper body sideways
         * under the vertical load, the lateral and longitudinal springs
         * then deflect more than the verticals (1.5 mm against 0.94 mm)
         * while the verticals agree to 0.3 %, and comparing the kept ones
         * alone said nothing. On a symmetric aircraft they do not deflect
         * under the vertical load (0 to roundoff). */
        double dworst = 0;
        size_t di = 0;
        for (size_t i = 0; i < ra.n_elements; i++)
            if (!rp.in_model[i] && fabs(ra.steady_deflection_m[i]) > dworst) {
                dworst = fabs(ra.steady_deflection_m[i]);
                di = i;
            }
        if (ref > 0 && worst <= s0->plane_check_tol * ref && dworst > s0->plane_check_tol * ref)
            fprintf(stderr,
                    "isotune transient: warning: %s, which the z,pitch (1968 plane) model leaves out (its figures "
                    "are 0), deflects %+.6g m under the held 1 g on all DOF, %.1f %% of the largest deflection "
                    "the plane model keeps: this aircraft couples lateral or longitudinal motion with the "
                    "vertical load (inclined isolators, an uneven layout); --dofs all includes them "
                    "(docs/transient.md)\n",
                    iso_model_element(model, di)->name, ra.steady_deflection_m[di], 100 * dworst / ref);
        if (ref > 0 && worst > s0->plane_check_tol * ref) {
            const iso_element *el = iso_model_element(model, wi);
            fprintf(stderr,
                    "isotune transient: warning: the z,pitch (1968 plane) model is %.1f %% of the largest "
                    "deflection off the full model at %s (held 1 g: %+.6g m on all DOF, %+.6g m on z,pitch): "
                    "this aircraft couples roll, lateral motion or in-plane members with the vertical load "
                    "(a lateral cg offset, an uneven layout, inclined isolators); --dofs all includes them "
                    "(docs/transient.md)\n",
                    100 * worst / ref, el->name, ra.steady_deflection_m[wi], rp.steady_deflection_m[wi]);
        }
    }
    iso_transient_result_free(&ra);
    iso_transient_result_free(&rp);
    iso_transient_destroy(t);
}

int cmd_transient(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_transient_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (plot && (rc = cli_plot_check_input(&cli_transient_cmd, plot, path))) return rc;
    if (csv && json) return cli_usage_error(&cli_transient_cmd, "--csv and --json exclude each other");
    if (load_g == 0) return cli_usage_error(&cli_transient_cmd, "--load-g must not be 0");
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load_unchecked(path, &spec, &model))) return rc;
    if (!model) {
        fprintf(stderr, "isotune transient: %s is a bench rig; a transient needs an aircraft spec "
                        "(two bodies and their isolators)\n", path);
        iso_spec_destroy(spec);
        return EXIT_INPUT;
    }
    const iso_spec_transient *st_spec = iso_spec_transient_section(spec);
    iso_transient_settings s;
    iso_transient_settings_default(&s);
    /* The 1968 transient cases use the plane (z, pitch) model. */
    s.dofs = ISO_TRANSIENT_DOF_Z_PITCH;
    if (st_spec->input_given) s.input = st_spec->input;
    if (st_spec->dofs_given) s.dofs = st_spec->dofs;
    if (st_spec->method_given) s.method = st_spec->method;
    if (st_spec->steps_given) s.steps_per_period = st_spec->steps_per_period;
    if (st_spec->eta_omega > 0) s.eta_omega = st_spec->eta_omega;
    int have_T = st_spec->duration_given, have_n = st_spec->load_given;
    if (have_T) s.duration_s = st_spec->duration_s;
    if (have_n) s.load_factor_g = st_spec->load_factor_g;
    if (input_name) s.input = strcmp(input_name, "ramp") == 0 ? ISO_TRANSIENT_RAMP : ISO_TRANSIENT_SIN2;
    if (dofs_name) s.dofs = strcmp(dofs_name, "all") == 0 ? ISO_TRANSIENT_DOF_ALL : ISO_TRANSIENT_DOF_Z_PITCH;
    if (method_name)
        s.method = !strcmp(method_name, "modal")     ? ISO_TRANSIENT_MODAL
                   : !strcmp(method_name, "newmark") ? ISO_TRANSIENT_NEWMARK
                                                     : ISO_TRANSIENT_AUTO;
    if (!isnan(steps)) s.steps_per_period = steps;
    if (!isnan(duration)) s.duration_s = duration, have_T = 1;
    if (!isnan(load_g)) s.load_factor_g = load_g, have_n = 1;
    if (!have_T || !have_n) {
        iso_model_destroy(model);
        iso_spec_destroy(spec);
        return cli_usage_error(&cli_transient_cmd, "needs --duration and --load-g (or the spec's "
                                                   "transient: {duration, load_factor})");
    }
    if (s.load_factor_g == 0) {
        iso_model_destroy(model);
        iso_spec_destroy(spec);
        return cli_usage_error(&cli_transient_cmd, "the load factor must not be 0");
    }
    /* All DOF: the full model's mechanisms, named and located as for every
     * other command. z/pitch: the run checks its own (reduced) model, so an
     * x mechanism (no longitudinal springs) does not stop it. */
    if (s.dofs == ISO_TRANSIENT_DOF_ALL && (rc = cli_check_mechanisms(path, spec, model))) {
        iso_model_destroy(model);
        iso_spec_destroy(spec);
        return rc;
    }
    s.histories = json || csv || plot;
    iso_transient *t = iso_transient_create();
    iso_transient_result r;
    memset(&r, 0, sizeof r);
    if (!t) {
        fprintf(stderr, "isotune: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    iso_status st = iso_transient_run(t, model, iso_spec_case(spec), &s, &r);
    if (st == ISO_ERR_SINGULAR) {
        /* The retained system cannot be solved: as for a mechanism, a
         * property of the isolators (their rates and bars), said there. */
        rc = cli_isolators_error(path, spec, iso_transient_message(t));
        goto done;
    }
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_transient_message(t));
        rc = cli_exit_code(st);
        goto done;
    }
    if (s.dofs == ISO_TRANSIENT_DOF_Z_PITCH) plane_check(model, iso_spec_case(spec), &s);
    if (r.method == ISO_TRANSIENT_MODAL && s.refine_peaks && s.steps_per_period < 5)
        fprintf(stderr, "isotune transient: warning: %g steps per period: below 5, a peak of the response "
                        "can fall between samples, and the figures can be off by up to 20 %% (docs/transient.md)\n",
                s.steps_per_period);
    /* Newmark's average acceleration lengthens every period by (w dt)^2/12
     * (docs/transient.md). The step rule resolves the shortest retained
     * period; on the z/pitch model that is barely above the lowest, so the
     * lowest mode's phase drifts over the run, and the vibratory figures
     * (a ringing's phase at t = T) follow it: 12-28 % off at the default 20
     * steps per period on a hand-written model, -6.4 % on case 33. Say so
     * when the drift exceeds 1 % of a cycle, with the steps per period that
     * bring it under 0.1 % (the drift goes as dt^2). */
    if (r.method == ISO_TRANSIENT_NEWMARK && r.n_elastic > 0 && r.lowest_hz > 0) {
        double w = 2 * 3.14159265358979323846 * r.lowest_hz, wdt = w * r.dt_s;
        double cycles = r.lowest_hz * r.sim_time_s * wdt * wdt / 12; /* the lag, in cycles */
        if (cycles > 0.01) {
            double spp = s.steps_per_period * sqrt(cycles / 0.001);
            fprintf(stderr,
                    "isotune transient: warning: Newmark at dt = %.4g s lengthens the lowest elastic "
                    "mode's period (%.4g Hz) by %.2g %%, a phase lag of %.0f deg over the %.3g s run; the "
                    "vibratory figures depend on that phase and can be off by tens of %% (docs/transient.md): "
                    "--steps-per-period %.0f brings the lag under 0.36 deg%s\n",
                    r.dt_s, r.lowest_hz, 100 * wdt * wdt / 12, 360 * cycles, r.sim_time_s, ceil(spp),
                    s.method == ISO_TRANSIENT_NEWMARK ? ", or --method modal if the damping is proportional"
                                                      : "");
        }
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "transient", opath))) goto done;
    double travel = st_spec->allowed_travel_m;
    st = json  ? iso_report_transient_json(out.f, spec, model, &s, &r, travel)
         : csv ? iso_report_transient_csv(out.f, model, &r)
               : iso_report_transient_text(out.f, spec, model, &s, &r, travel);
    rc = cli_out_finish(&out, "transient", st);
    if (!rc && plot) rc = cli_plot_transient(plot, spec, model, &s, &r, travel);
done:
    iso_transient_result_free(&r);
    iso_transient_destroy(t);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
