/* isotune sweep: effectivity per direction against frequency. */
#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double f0, f1;
static long npoints;
static int logsp, csv, json, text;
static const char *method_name, *opath;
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
};
const cli_command cli_sweep_cmd = {
    "sweep", "SPEC --from HZ --to HZ --points N [--log] [--csv|--json|--text]\n"
             "             [--method direct|modal] [-o FILE]",
    "effectivity per direction against frequency (CSV by default)",
    opts, sizeof opts / sizeof opts[0], 1, 1};

/* The frequency of point k of n, Hz (cli_sweep_omegas' formula). */
static double freq_at(size_t k, size_t n)
{
    double t = n > 1 ? (double)k / (double)(n - 1) : 0.0;
    return logsp ? f0 * pow(f1 / f0, t) : f0 + (f1 - f0) * t;
}

enum { CHUNK = 1024 };

static int sweep_csv_chunked(iso_solver *sv, iso_method method, const char *path, size_t n)
{
    double w[CHUNK], E[CHUNK * ISO_NDIR], E0[ISO_NDIR];
    int excited[ISO_NDIR];
    w[0] = ISO_HZ * freq_at(0, n);
    iso_status st = iso_solver_effectivity(sv, method, w[0], E0, excited);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_solver_message(sv));
        return cli_exit_code(st);
    }
    cli_out out;
    int rc = cli_out_open(&out, "sweep", opath);
    if (rc) return rc;
    st = iso_report_sweep_csv(out.f, 0, NULL, NULL, excited);
    for (size_t k0 = 0; k0 < n && st == ISO_OK; k0 += CHUNK) {
        size_t m = n - k0 < CHUNK ? n - k0 : CHUNK;
        for (size_t k = 0; k < m; k++) w[k] = ISO_HZ * freq_at(k0 + k, n);
        st = iso_solver_sweep(sv, method, m, w, E, NULL);
        if (st != ISO_OK) {
            fprintf(stderr, "isotune: %s: %s\n", path, iso_solver_message(sv));
            cli_out_commit(&out, "sweep", 0);
            return cli_exit_code(st);
        }
        st = iso_report_sweep_csv_rows(out.f, m, w, E, excited);
    }
    return cli_out_finish(&out, "sweep", st);
}

int cmd_sweep(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_sweep_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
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
    if (!json && !text) {
        rc = sweep_csv_chunked(sv, method, path, n);
        goto done;
    }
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
done:
    free(w);
    free(E);
    iso_solver_destroy(sv);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
