/* isotune check: validate a spec, a design problem as optimize would, and
 * ground-resonance inputs as resonance would. */
#include "cli.h"

#include <stdio.h>

const cli_command cli_check_cmd = {
    "check", "SPEC",
    "validate a spec only: read it, build its model and its modes, for a design problem\n"
    "      set it up and evaluate its start, and for ground-resonance inputs (rotor.blade,\n"
    "      landing_gear) set up the resonance analysis and solve it at the operating speed (what\n"
    "      solve, optimize or resonance would refuse, check refuses with the same exit code)",
    NULL, 0, 1, 1};

/* What optimize does before it runs: problem setup (which evaluates the
 * start design) and the spec's optimizer settings. */
static int check_design(const char *path, const iso_spec *spec, size_t *n, size_t *m)
{
    int rc = 0;
    iso_problem *p = cli_problem_setup("check", path, spec, &rc);
    if (!p) return rc;
    *n = iso_problem_n_vars(p);
    *m = iso_problem_n_constraints(p);
    iso_problem_destroy(p);
    iso_opt_settings set;
    char msg[512];
    iso_spec_optimizer_settings(spec, &set);
    iso_status st = iso_opt_settings_validate(&set, msg, sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune check: %s: optimizer: %s\n", path, msg);
        return cli_exit_code(st);
    }
    return EXIT_OK;
}

/* What solve does first: the modes of an aircraft model (a mechanism or a
 * singular M is refused here), or the bench unit's preparation. */
static int check_model(const char *path, const iso_spec *spec, const iso_model *model)
{
    iso_status st;
    char msg[1024] = "out of memory";
    if (model) {
        iso_solver *sv = iso_solver_create(model, NULL, &iso_spec_case(spec)->excitation, &st, msg, sizeof msg);
        iso_solver_destroy(sv);
        if (sv) return EXIT_OK;
    } else {
        iso_tr *tr = iso_tr_create();
        st = tr ? iso_tr_setup_bench(tr, iso_spec_bench(spec)) : ISO_ERR_NOMEM;
        if (tr && st != ISO_OK) snprintf(msg, sizeof msg, "%s", iso_tr_message(tr));
        iso_tr_destroy(tr);
        if (st == ISO_OK) return EXIT_OK;
    }
    fprintf(stderr, "isotune check: %s: %s\n", path, msg);
    return cli_exit_code(st);
}

/* A spec with ground-resonance inputs: what `isotune resonance` would
 * refuse before and at its first speeds, with its message and exit code:
 * the inputs (at least 2 blades), the analyser's setup (the blades in the
 * upper body, the coupled mass matrix; Floquet for 2 blades) and the
 * eigensolve at the operating speed and the operating range's ends. Not a
 * one-bladed rotor whose blade only gives the lag frequency (no
 * lag_stiffness, lag_damper or landing_gear): solve takes it, and only
 * resonance refuses it. *coupled:
 * the coupled system's size (0: not set up). */
static int check_resonance(const char *path, const iso_spec *spec, const iso_model *model, size_t *coupled)
{
    const iso_spec_resonance *sr = iso_spec_resonance_section(spec);
    *coupled = 0;
    if (!model || !sr || !sr->present) return EXIT_OK;
    int asked = sr->def.n_gear || sr->damper_given || sr->stiffness_given;
    if (sr->def.blades < 2 && !asked) return EXIT_OK;
    int rc = cli_resonance_inputs(path, spec);
    iso_resonance *r = NULL;
    if (!rc) rc = cli_resonance_setup(path, spec, model, NULL, &r);
    if (rc) return rc;
    const iso_case *c = iso_spec_case(spec);
    double w[3] = {c->rotor_omega, c->speed_range[0], c->speed_range[1]};
    for (int k = 0; k < 3 && !rc; k++) {
        if (!(w[k] > 0) || (k && w[k] == w[0])) continue;
        iso_status st = iso_resonance_eigen(r, w[k], NULL, NULL, NULL);
        if (st != ISO_OK) {
            fprintf(stderr, "isotune: %s: %s\n", path, iso_resonance_message(r));
            rc = cli_exit_code(st);
        }
    }
    if (!rc) *coupled = iso_resonance_size(r);
    iso_resonance_destroy(r);
    return rc;
}

int cmd_check(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_check_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    size_t n = 0, m = 0, coupled = 0;
    int design = iso_spec_has_design(spec);
    rc = check_model(path, spec, model);
    if (!rc && design) rc = check_design(path, spec, &n, &m);
    if (!rc) rc = check_resonance(path, spec, model, &coupled);
    if (!rc) {
        if (model)
            printf("%s: ok (%zu elements, %zu DOF", path, iso_model_n_elements(model), iso_model_ndof(model));
        else
            printf("%s: ok (bench rig", path);
        if (design) printf("; design problem: %zu variables, %zu constraints", n, m);
        if (coupled) printf("; ground resonance: %zu coupled DOF", coupled);
        printf(")\n");
        rc = cli_flush_stdout("check");
    }
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
