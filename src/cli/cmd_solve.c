/* isotune solve: the full report of an aircraft spec, or of a bench rig. */
#include "cli.h"
#include "plot.h"

#include <stdio.h>

static int json;
static const char *plot;
static const cli_opt opts[] = {{"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"--plot", CLI_STRING, &plot, 0, 0, 0, NULL, NULL}};
const cli_command cli_solve_cmd = {
    "solve", "SPEC [--json] [--plot FILE.svg]",
    "natural frequencies, effectivity, static deflection, isolator weight, notches, published\n"
    "      figures (a bench spec: its unit's notches, buckets and resonances)",
    opts, sizeof opts / sizeof opts[0], 1, 1};

/* A bench rig: the TR figures of its one unit. */
static int solve_bench(const iso_spec *spec)
{
    iso_tr *tr = iso_tr_create();
    if (!tr) {
        fprintf(stderr, "isotune: out of memory\n");
        return EXIT_OUTPUT;
    }
    iso_tr_result r;
    iso_status st = iso_tr_setup_bench(tr, iso_spec_bench(spec));
    if (st == ISO_OK) st = iso_tr_analyze(tr, NULL, &r);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s\n", iso_tr_message(tr));
        iso_tr_destroy(tr);
        return cli_exit_code(st);
    }
    cli_out out;
    int rc = cli_out_open(&out, "solve", NULL);
    if (!rc) {
        st = json ? iso_report_bench_json(out.f, spec, tr, &r) : iso_report_bench_text(out.f, spec, tr, &r);
        rc = cli_out_finish(&out, "solve", st);
    }
    if (!rc) rc = cli_published_exit("solve", spec, NULL);
    iso_tr_destroy(tr);
    return rc;
}

int cmd_solve(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_solve_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (plot && (rc = cli_plot_check_input(&cli_solve_cmd, plot, path))) return rc;
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    if (iso_spec_bench(spec)) {
        rc = plot ? cli_usage_error(&cli_solve_cmd, "--plot: a bench rig has no effectivity; use transmissibility --plot")
                  : solve_bench(spec);
        iso_spec_destroy(spec);
        return rc;
    }
    iso_solution sol;
    char msg[1024];
    iso_status st = iso_solve(model, iso_spec_case(spec), NULL, &sol, msg, sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, msg);
        rc = cli_exit_code(st);
    } else {
        cli_out out;
        if (!(rc = cli_out_open(&out, "solve", NULL))) {
            st = json ? iso_report_solve_json(out.f, spec, model, &sol)
                      : iso_report_solve_text(out.f, spec, model, &sol);
            rc = cli_out_finish(&out, "solve", st);
        }
        if (!rc && plot) rc = cli_plot_solve(plot, spec, model, &sol);
        if (!rc) rc = cli_published_exit("solve", spec, model);
    }
    iso_solution_free(&sol);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
