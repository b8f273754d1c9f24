/* isotune resonance: the damped Coleman ground-resonance check (N >= 3
 * blades; Floquet's monodromy of individual blades for N = 2)
 * (docs/resonance.md) over a sweep of rotor speeds. A thin layer: the
 * analysis is iso_resonance_* (src/resonance.c), the reports
 * iso_report_resonance_* (src/report_resonance.c). */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *from_text, *to_text, *opath;
static long npoints, fsteps;
static double eta_hz;
static int json;
static const cli_opt opts[] = {
    {"--from", CLI_STRING, &from_text, 0, 0, 0, NULL, NULL},
    {"--to", CLI_STRING, &to_text, 0, 0, 0, NULL, NULL},
    {"--points", CLI_INT, &npoints, 2, 1e6, 0, NULL, "an integer from 2 to 1000000"},
    {"--eta-frequency", CLI_DOUBLE, &eta_hz, 0, 1e9, 1, NULL, "a frequency in Hz > 0"},
    {"--floquet-steps", CLI_INT, &fsteps, 16, 1e6, 0, NULL, "an integer from 16 to 1000000"},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"-o", CLI_STRING, &opath, 0, 0, 0, NULL, NULL},
};
const cli_command cli_resonance_cmd = {
    "resonance", "SPEC [--from F] [--to F] [--points N] [--eta-frequency HZ] [--floquet-steps N] [--json] [-o FILE]",
    "ground resonance (Coleman): damped complex eigenvalues of the structure, the landing gear\n"
    "      and the rotor's cyclic lag modes over rotor speeds --from to --to (fractions of the\n"
    "      operating speed, or rpm: \"150 rpm\"; default 0.3 to 1.5, 241 points); the unstable\n"
    "      ranges, the least regressing-lag damping ratio in the operating range and the margin.\n"
    "      A two-bladed rotor (not isotropic) by Floquet: the monodromy matrix of the individual\n"
    "      blades over a revolution (--floquet-steps per revolution, default 256), the least decay\n"
    "      rate instead of a damping ratio. Needs rotor.blade (a lag_damper) and, on the ground,\n"
    "      landing_gear. Loss factors are left out, or viscous K_I/omega at --eta-frequency.\n"
    "      Exit 11 when unstable in the operating range (the report is written)",
    opts, sizeof opts / sizeof opts[0], 1, 1};

/* "0.3" (a fraction) or "150 rpm" over the operating speed W; -1 if bad. */
static double fraction(const char *t, double W)
{
    char *end;
    errno = 0;
    double v = strtod(t, &end);
    if (end == t || errno || !isfinite(v) || !(v > 0)) return -1;
    while (*end == ' ') end++;
    if (!*end) return v;
    if (!strcmp(end, "rpm")) return v * ISO_RPM / W;
    return -1;
}

int cli_resonance_inputs(const char *path, const iso_spec *spec)
{
    const iso_spec_resonance *sr = iso_spec_resonance_section(spec);
    if (!sr || !sr->present) {
        fprintf(stderr, "isotune: %s: rotor: the ground-resonance check needs rotor.blade {mass, hinge_offset, "
                        "cg_from_hinge, inertia, lag_damper}: a lag frequency alone gives neither the blade's first "
                        "moment nor its inertia\n", path);
        return EXIT_INPUT;
    }
    if (sr->def.blades < 2) {
        fprintf(stderr, "isotune: %s: rotor.blades: the ground-resonance check needs at least 2 blades (got %d): "
                        "a one-bladed rotor's centrifugal force is an unbalanced rotating load, so the hub is not at "
                        "rest in equilibrium\n", path, sr->def.blades);
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

int cli_resonance_setup(const char *path, const iso_spec *spec, const iso_model *model,
                        const iso_resonance_settings *s, iso_resonance **out)
{
    *out = NULL;
    iso_resonance *r = iso_resonance_create();
    if (!r) {
        fprintf(stderr, "isotune: out of memory\n");
        return EXIT_OUTPUT;
    }
    iso_status st = iso_resonance_setup(r, model, &iso_spec_resonance_section(spec)->def, s);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_resonance_message(r));
        iso_resonance_destroy(r);
        return cli_exit_code(st);
    }
    *out = r;
    return EXIT_OK;
}

int cmd_resonance(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_resonance_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    iso_resonance *r = NULL;
    iso_resonance_result res;
    memset(&res, 0, sizeof res);
    if (iso_spec_bench(spec)) {
        fprintf(stderr, "isotune resonance: %s is a bench rig; the ground-resonance check needs an aircraft\n", path);
        rc = EXIT_INPUT;
        goto done;
    }
    const iso_case *c = iso_spec_case(spec);
    const iso_spec_resonance *sr = iso_spec_resonance_section(spec);
    if ((rc = cli_resonance_inputs(path, spec))) goto done;
    iso_resonance_settings s;
    iso_resonance_settings_default(&s);
    double W = c->rotor_omega;
    if (from_text && !((s.from = fraction(from_text, W)) > 0)) {
        rc = cli_usage_error(&cli_resonance_cmd, "--from expects a fraction of the operating speed > 0 or a speed "
                                                 "in rpm (\"150 rpm\"), got '%s'", from_text);
        goto done;
    }
    if (to_text && !((s.to = fraction(to_text, W)) > 0)) {
        rc = cli_usage_error(&cli_resonance_cmd, "--to expects a fraction of the operating speed > 0 or a speed in "
                                                 "rpm (\"600 rpm\"), got '%s'", to_text);
        goto done;
    }
    if (!(s.to > s.from)) {
        rc = cli_usage_error(&cli_resonance_cmd, "--to (%g x operating) must be above --from (%g x operating)", s.to,
                             s.from);
        goto done;
    }
    if (npoints) s.points = (size_t)npoints;
    if (eta_hz > 0) s.eta_omega = eta_hz * ISO_HZ;
    if (fsteps) s.floquet_steps = (size_t)fsteps;
    char msg[512];
    if (iso_resonance_settings_validate(&s, msg, sizeof msg) != ISO_OK) {
        rc = cli_usage_error(&cli_resonance_cmd, "%s", msg);
        goto done;
    }
    if ((rc = cli_resonance_setup(path, spec, model, &s, &r))) goto done;
    iso_status st = iso_resonance_sweep(r, c, &res);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_resonance_message(r));
        rc = cli_exit_code(st);
        goto done;
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "resonance", opath))) goto done;
    st = json ? iso_report_resonance_json(out.f, spec, &sr->def, &s, &res)
              : iso_report_resonance_text(out.f, spec, &sr->def, &s, &res);
    rc = cli_out_finish(&out, "resonance", st);
    if (!rc && res.unstable_in_operating) {
        fprintf(stderr, "isotune resonance: %s: unstable in the operating range (ground resonance)\n", path);
        rc = EXIT_RESONANCE_UNSTABLE;
    }
done:
    iso_resonance_result_free(&res);
    iso_resonance_destroy(r);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
