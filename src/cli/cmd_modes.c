/* isotune modes: natural frequencies, energy fractions and mode shapes. */
#include "cli.h"

#include <stdio.h>

static int json;
static const cli_opt opts[] = {{"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL}};
const cli_command cli_modes_cmd = {
    "modes", "SPEC [--json]",
    "natural frequencies with kinetic-energy fractions; --json adds the mass-normalised shapes",
    opts, sizeof opts / sizeof opts[0], 1, 1};

int cmd_modes(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_modes_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    if (iso_spec_bench(spec)) {
        fprintf(stderr, "isotune modes: %s is a bench rig; use solve or transmissibility\n", path);
        iso_spec_destroy(spec);
        return EXIT_INPUT;
    }
    iso_solution sol;
    char msg[1024];
    iso_solver *sv = NULL;
    iso_status st = iso_solve(model, iso_spec_case(spec), NULL, &sol, msg, sizeof msg);
    if (st == ISO_OK) sv = iso_solver_create(model, NULL, NULL, &st, msg, sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, msg);
        rc = cli_exit_code(st);
    } else {
        cli_out out;
        if (!(rc = cli_out_open(&out, "modes", NULL))) {
            st = json ? iso_report_modes_json(out.f, sv, &sol) : iso_report_modes_shapes_text(out.f, spec, sv, &sol);
            rc = cli_out_finish(&out, "modes", st);
        }
    }
    iso_solver_destroy(sv);
    iso_solution_free(&sol);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
