/* isotune damping: the damping trade (the 1968 Figure 29 family): notch
 * depth and resonance peaks against the isolators' damping. Its own command
 * rather than a `sweep` mode: its rows are damping values with derived
 * figures, not one curve against frequency, and sweep's output stays as it is. */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double f0, f1;
static long npoints;
static int linear, csv, json, all_elements, absorbers;
static const char *eta_list, *c_list, *dir_name, *opath, *at_text;
static const char *const dirs[] = {"x", "y", "z", "roll", "pitch", "yaw", NULL};
static const cli_opt opts[] = {
    {"--eta", CLI_STRING, &eta_list, 0, 0, 0, NULL, NULL},
    {"--c", CLI_STRING, &c_list, 0, 0, 0, NULL, NULL},
    {"--all-elements", CLI_FLAG, &all_elements, 0, 0, 0, NULL, NULL},
    {"--absorbers", CLI_FLAG, &absorbers, 0, 0, 0, NULL, NULL},
    {"--at", CLI_STRING, &at_text, 0, 0, 0, NULL, NULL},
    {"--direction", CLI_CHOICE, &dir_name, 0, 0, 0, dirs, "x, y, z, roll, pitch or yaw"},
    {"--from", CLI_DOUBLE, &f0, 0, INFINITY, 1, NULL, "a frequency in Hz > 0"},
    {"--to", CLI_DOUBLE, &f1, 0, INFINITY, 1, NULL, "a frequency in Hz > 0"},
    {"--points", CLI_INT, &npoints, 2, 1e7, 0, NULL, "an integer from 2 to 10000000"},
    {"--linear", CLI_FLAG, &linear, 0, 0, 0, NULL, NULL},
    {"--csv", CLI_FLAG, &csv, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"-o", CLI_STRING, &opath, 0, 0, 0, NULL, NULL},
};
const cli_command cli_damping_cmd = {
    "damping", "SPEC --eta LIST | --c LIST [--all-elements] [--absorbers] [--direction D]\n"
               "             [--at F] [--from HZ --to HZ] [--points N] [--linear] [--csv|--json] [-o FILE]",
    "damping trade (1968 Figure 29): for each loss factor (--eta 0,0.01,0.05) or viscous C\n"
    "      (--c, in the unit the table shows: the spec's own C unit, else lb s/ft or N s/m)\n"
    "      applied to every bar (--all-elements: every element; --absorbers: the dual bars'\n"
    "      absorbers too, eta3 or C3, which otherwise keep the spec's), the effectivity at\n"
    "      one frequency (--at F: Hz, rpm, rad/s or a harmonic; default N/rev, the notch\n"
    "      depth of bars tuned to N/rev; bars tuned elsewhere need --at their notch), the\n"
    "      minimum over the sweep and the resonance peaks (local minima with E < 1).\n"
    "      Defaults: --direction z, sweep 0.1 to 3 x N/rev, 2000 log-spaced points",
    opts, sizeof opts / sizeof opts[0], 1, 1};

/* "0,0.01,0.05" -> values; NULL after a message when malformed. */
static double *parse_list(const char *s, size_t *n, double scale)
{
    size_t cap = 1;
    for (const char *p = s; *p; p++) cap += *p == ',';
    double *v = malloc(cap * sizeof *v);
    if (!v) return NULL;
    *n = 0;
    const char *p = s;
    for (;;) {
        char *end;
        errno = 0;
        double x = strtod(p, &end);
        if (end == p || errno || !isfinite(x) || x < 0 || (*end && *end != ',')) {
            free(v);
            *n = 0;
            return NULL;
        }
        v[(*n)++] = x * scale;
        if (!*end) break;
        p = end + 1;
    }
    return v;
}

int cmd_damping(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_damping_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (!eta_list == !c_list) return cli_usage_error(&cli_damping_cmd, "needs one of --eta LIST or --c LIST");
    if (csv && json) return cli_usage_error(&cli_damping_cmd, "--csv and --json exclude each other");
    if ((f0 > 0) != (f1 > 0)) return cli_usage_error(&cli_damping_cmd, "--from and --to go together");
    if (f0 > 0 && !(f1 > f0)) return cli_usage_error(&cli_damping_cmd, "--to (%g) must be above --from (%g)", f1, f0);
    if (f0 > 0 && ((rc = cli_check_freq(&cli_damping_cmd, "--from", "", f0)) ||
                   (rc = cli_check_freq(&cli_damping_cmd, "--to", "", f1))))
        return rc;
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    if (!model) {
        fprintf(stderr, "isotune damping: %s is a bench rig; the damping trade needs an aircraft "
                        "spec (use transmissibility for one unit)\n", path);
        iso_spec_destroy(spec);
        return EXIT_INPUT;
    }
    iso_model_destroy(model);
    double at_hz = 0;
    if (at_text) {
        cli_freq fa;
        if (cli_freq_parse(at_text, &fa)) {
            iso_spec_destroy(spec);
            return cli_usage_error(&cli_damping_cmd, "--at expects %s, got '%s'", cli_freq_expects, at_text);
        }
        at_hz = cli_freq_hz(&fa, iso_spec_case(spec));
        if ((rc = cli_check_freq(&cli_damping_cmd, "--at", at_text, at_hz))) {
            iso_spec_destroy(spec);
            return rc;
        }
    }
    /* --c is in the unit the table shows C in: the spec's own damping unit
     * (its first C, "30 lbf*s/in"), else lb s/ft or N s/m. */
    double cscale = 1.0;
    (void)iso_spec_display_unit(spec, "damping", &cscale);
    size_t n = 0;
    double *values = parse_list(eta_list ? eta_list : c_list, &n, eta_list ? 1.0 : cscale);
    iso_damping_point *pts = NULL;
    if (!values) {
        iso_spec_destroy(spec);
        return cli_usage_error(&cli_damping_cmd, "%s expects a comma-separated list of numbers >= 0, got '%s'",
                               eta_list ? "--eta" : "--c", eta_list ? eta_list : c_list);
    }
    iso_damping_settings s;
    iso_damping_settings_default(&s);
    s.viscous = c_list != NULL;
    s.all_elements = all_elements;
    s.absorbers = absorbers;
    if (dir_name)
        for (int d = 0; d < ISO_NDIR; d++)
            if (!strcmp(dir_name, iso_direction_name(d))) s.direction = d;
    if (at_hz > 0) s.omega_notch = at_hz * ISO_HZ;
    if (f0 > 0) s.f_lo_hz = f0, s.f_hi_hz = f1;
    if (npoints) s.n_points = (size_t)npoints;
    s.log_spacing = !linear;
    pts = calloc(n, sizeof *pts);
    if (!pts) {
        fprintf(stderr, "isotune: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    char msg[1024];
    const iso_case *cs = iso_spec_case(spec);
    iso_status st = iso_damping_trade(iso_spec_model_def(spec), cs, NULL, &s, n, values, pts, msg,
                                      sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, msg);
        rc = cli_exit_code(st);
        goto done;
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "damping", opath))) goto done;
    st = json  ? iso_report_damping_json(out.f, spec, cs, &s, n, pts)
         : csv ? iso_report_damping_csv(out.f, &s, n, pts)
               : iso_report_damping_text(out.f, spec, cs, &s, n, pts);
    rc = cli_out_finish(&out, "damping", st);
done:
    free(values);
    free(pts);
    iso_spec_destroy(spec);
    return rc;
}
