/* isotune transmissibility: TR across a bench unit or an aircraft isolator. */
#include "cli.h"
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double f0, f1;
static long npoints;
static int logsp, csv, json;
static const char *elname, *load, *opath, *plot;
static const char *const axes[] = {"x", "y", "z", NULL};
static const cli_opt opts[] = {
    {"--from", CLI_DOUBLE, &f0, 0, INFINITY, 1, NULL, "a frequency in Hz > 0"},
    {"--to", CLI_DOUBLE, &f1, 0, INFINITY, 1, NULL, "a frequency in Hz > 0"},
    {"--points", CLI_INT, &npoints, 1, 1e8, 0, NULL, "an integer from 1 to 100000000"},
    {"--log", CLI_FLAG, &logsp, 0, 0, 0, NULL, NULL},
    {"--csv", CLI_FLAG, &csv, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"--element", CLI_STRING, &elname, 0, 0, 0, NULL, NULL},
    {"--load", CLI_CHOICE, &load, 0, 0, 0, axes, "x, y or z"},
    {"-o", CLI_STRING, &opath, 0, 0, 0, NULL, NULL},
    {"--plot", CLI_STRING, &plot, 0, 0, 0, NULL, NULL},
};
const cli_command cli_tr_cmd = {
    "transmissibility", "SPEC --from HZ --to HZ --points N [--log] [--csv|--json]\n"
                        "             [--element NAME] [--load x|y|z] [-o FILE]\n"
                        "             [--plot FILE.svg]   (alias: tr)",
    "TR across a bench unit or an aircraft isolator: notches, TR at each, bucket width at\n"
    "      TR 0.1, resonances",
    opts, sizeof opts / sizeof opts[0], 1, 1};

int cmd_tr(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_tr_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (plot && (rc = cli_plot_check_input(&cli_tr_cmd, plot, path))) return rc;
    if (!f0 || !f1 || !npoints)
        return cli_usage_error(&cli_tr_cmd, "needs --from, --to and --points");
    if (!(f1 >= f0)) return cli_usage_error(&cli_tr_cmd, "--to (%g) must not be below --from (%g)", f1, f0);
    if (csv && json) return cli_usage_error(&cli_tr_cmd, "--csv and --json exclude each other");
    if ((rc = cli_check_freq(&cli_tr_cmd, "--from", "", f0)) || (rc = cli_check_freq(&cli_tr_cmd, "--to", "", f1)))
        return rc;
    int axis = load ? load[0] - 'x' : -1; /* ISO_X..ISO_Z */
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    iso_tr *tr = iso_tr_create();
    size_t n = (size_t)npoints;
    double *w = NULL, *v = NULL;
    iso_status st = ISO_OK;
    const char *which = "bench unit";
    if (!tr) {
        st = ISO_ERR_NOMEM;
    } else if (iso_spec_bench(spec)) {
        st = iso_tr_setup_bench(tr, iso_spec_bench(spec));
    } else {
        long el = iso_model_find_element(model, elname);
        if (el < 0) {
            fprintf(stderr, "isotune transmissibility: %s: %s\n", path,
                    elname ? "no element of that name (see isotune solve --json, \"elements\")"
                           : "the model has no bar; name an element with --element");
            rc = EXIT_USAGE;
            goto done;
        }
        which = iso_model_element(model, (size_t)el)->name;
        st = iso_tr_setup_element(tr, model, (size_t)el, axis);
    }
    iso_tr_result r;
    if (st == ISO_OK) {
        w = cli_sweep_omegas(f0, f1, n, logsp);
        v = malloc(2 * n * sizeof *v);
        if (!w || !v) st = ISO_ERR_NOMEM;
    }
    if (st == ISO_OK) st = iso_tr_sweep(tr, n, w, v);
    /* TR not a number at every frequency: the load does not deflect the
     * element at all (0/0), which no frequency range mends. */
    size_t n_nan = 0;
    for (size_t k = 0; k < n && st == ISO_OK; k++) n_nan += isnan(v[2 * k]) || isnan(v[2 * k + 1]);
    if (st == ISO_OK && n_nan == n && !iso_spec_bench(spec)) {
        const iso_element *e = iso_model_element(model, (size_t)iso_model_find_element(model, elname));
        rc = cli_usage_error(&cli_tr_cmd, "a hub load along %s does not deflect \"%s\" (dir [%g, %g, %g]): TR is 0/0 at "
                                          "every frequency; choose --load along the element's direction",
                             load ? load : "the element's axis", which, e ? e->dir[0] : NAN, e ? e->dir[1] : NAN,
                             e ? e->dir[2] : NAN);
        goto done;
    }
    /* An end where TR is not a number is beyond the model: the command
     * line's fault (exit 1), not the spec's. */
    for (int e = 0; e < 2 && st == ISO_OK; e++) {
        size_t k = e ? n - 1 : 0;
        if (isnan(v[2 * k]) || isnan(v[2 * k + 1])) {
            rc = cli_usage_error(&cli_tr_cmd, "%s %g Hz is beyond what the model can be evaluated at (TR is "
                                              "not a number there)", e ? "--to" : "--from", e ? f1 : f0);
            goto done;
        }
    }
    if (st == ISO_OK) st = iso_tr_analyze(tr, NULL, &r);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, st == ISO_ERR_NOMEM ? "out of memory" : iso_tr_message(tr));
        rc = cli_exit_code(st);
        goto done;
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "transmissibility", opath))) goto done;
    /* The frequency column as asked for: the grid in Hz, --to exactly. */
    double *hz = malloc((n ? n : 1) * sizeof *hz);
    if (!hz) {
        fprintf(stderr, "isotune: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    cli_sweep_hz(f0, f1, n, logsp, hz);
    st = json  ? iso_report_tr_json_hz(out.f, which, &r, n, hz, v)
         : csv ? iso_report_tr_csv_hz(out.f, n, hz, v)
               : iso_report_tr_text(out.f, spec, which, &r, n, w, v);
    free(hz);
    rc = cli_out_finish(&out, "transmissibility", st);
    if (!rc && plot) rc = cli_plot_tr(plot, spec, which, &r, n, w, v);
done:
    free(w);
    free(v);
    iso_tr_destroy(tr);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
