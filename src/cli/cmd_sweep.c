/* isotune sweep: effectivity per direction against frequency. */
#include "cli.h"
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double f0, f1;
static long npoints;
static int logsp, csv, json, text;
static const char *method_name, *opath, *plot;
static const char *const methods[] = {"direct", "modal", NULL};
static const cli_opt opts[] = {
    {"--from", CLI_DOUBLE, &f0, 0, INFINITY, 1, NULL, "a frequency in Hz > 0"},
    {"--to", CLI_DOUBLE, &f1, 0, INFINITY, 1, NULL, "a frequency in Hz > 0"},
    {"--points", CLI_INT, &npoints, 1, 1e8, 0, NULL, "an integer from 1 to 100000000"},
    {"--log", CLI_FLAG, &logsp, 0, 0, 0, NULL, NULL},
    {"--csv", CLI_FLAG, &csv, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"--text", CLI_FLAG, &text, 0, 0, 0, NULL, NULL},
    {"--method", CLI_CHOICE, &method_name, 0, 0, 0, methods, "direct or modal"},
    {"-o", CLI_STRING, &opath, 0, 0, 0, NULL, NULL},
    {"--plot", CLI_STRING, &plot, 0, 0, 0, NULL, NULL},
};
const cli_command cli_sweep_cmd = {
    "sweep", "SPEC --from HZ --to HZ --points N [--log] [--csv|--json|--text]\n"
             "             [--method direct|modal] [-o FILE] [--plot FILE.svg]",
    "effectivity per direction against frequency (CSV by default)",
    opts, sizeof opts / sizeof opts[0], 1, 1};

int cmd_sweep(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_sweep_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (plot && (rc = cli_plot_check(&cli_sweep_cmd, plot))) return rc;
    if (!f0 || !f1 || !npoints)
        return cli_usage_error(&cli_sweep_cmd, "needs --from, --to and --points");
    if (!(f1 >= f0)) return cli_usage_error(&cli_sweep_cmd, "--to (%g) must not be below --from (%g)", f1, f0);
    if (csv + json + text > 1) return cli_usage_error(&cli_sweep_cmd, "--csv, --json and --text exclude each other");
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    if (!model) {
        fprintf(stderr, "isotune sweep: %s is a bench rig; use transmissibility\n", path);
        iso_spec_destroy(spec);
        return EXIT_USAGE;
    }
    iso_status st;
    char msg[1024];
    const iso_case *cs = iso_spec_case(spec);
    iso_solver *sv = iso_solver_create(model, NULL, &cs->excitation, &st, msg, sizeof msg);
    size_t n = (size_t)npoints;
    double *w = NULL, *E = NULL;
    if (!sv) {
        fprintf(stderr, "isotune: %s: %s\n", path, msg);
        rc = cli_exit_code(st);
        goto done;
    }
    iso_method method = iso_solver_has_modal(sv) ? ISO_METHOD_MODAL : ISO_METHOD_DIRECT;
    if (method_name) method = strcmp(method_name, "modal") == 0 ? ISO_METHOD_MODAL : ISO_METHOD_DIRECT;
    w = cli_sweep_omegas(f0, f1, n, logsp);
    E = malloc(n * ISO_NDIR * sizeof *E);
    if (!w || !E) {
        fprintf(stderr, "isotune sweep: out of memory for %zu points\n", n);
        rc = EXIT_OUTPUT;
        goto done;
    }
    int excited[ISO_NDIR];
    double E0[ISO_NDIR];
    st = iso_solver_effectivity(sv, method, w[0], E0, excited);
    if (st == ISO_OK) st = iso_solver_sweep(sv, method, n, w, E, NULL);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_solver_message(sv));
        rc = cli_exit_code(st);
        goto done;
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "sweep", opath))) goto done;
    st = json ? iso_report_sweep_json(out.f, method, n, w, E, excited)
         : text ? iso_report_sweep_text(out.f, spec, method, n, w, E, excited)
                : iso_report_sweep_csv(out.f, n, w, E, excited);
    rc = cli_out_finish(&out, "sweep", st);
    if (!rc && plot) rc = cli_plot_sweep(plot, spec, method, n, w, E, excited);
done:
    free(w);
    free(E);
    iso_solver_destroy(sv);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
