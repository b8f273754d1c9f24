/*
 * api_model.c: build an isotune model entirely through the C API (no YAML),
 * solve it, and sweep the effectivity.
 *
 * The aircraft is the Kaman 1968 study's case 1 (problems/kaman1968/case01.yaml):
 * a 2000 lb helicopter, 2 blades at 413 rpm, the rotor + transmission (upper
 * body R) carried on four two-dimensional DAVIs. Everything the library sees
 * is SI, so the imperial numbers of the report are converted here, once.
 *
 * usage: api_model [problems/kaman1968/case01.yaml]
 *
 * The spec file is the cross-check: the model built here by hand must give
 * the same six natural frequencies as the same aircraft loaded through
 * iso_spec. Exit status 0 when every check passes, 1 otherwise; the last line
 * is "N passed, N failed".
 */
#include <isotune.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Exact conversion factors (the ones the spec module uses). */
#define SLUG 14.593902937206364 /* kg */
#define FT 0.3048               /* m */
#define LBF 4.4482216152605     /* N */
#define SLUG_FT2 (SLUG * FT * FT)

static int n_pass, n_fail;

static void check(int ok, const char *what)
{
    if (ok) n_pass++;
    else {
        n_fail++;
        printf("FAIL: %s\n", what);
    }
}

static int close_rel(double a, double b, double rel) { return fabs(a - b) <= rel * fabs(b); }

static int finish(void)
{
    printf("%d passed, %d failed\n", n_pass, n_fail);
    return n_fail ? EXIT_FAILURE : EXIT_SUCCESS;
}

/* A diagonal inertia tensor (column-major 3x3). */
static void diag_inertia(iso_body *b, double xx, double yy, double zz)
{
    memset(b->inertia, 0, sizeof b->inertia);
    b->inertia[0] = xx;
    b->inertia[4] = yy;
    b->inertia[8] = zz;
}

/*
 * The 1968 report gives the whole aircraft S and the upper body R; the lower
 * body F (the fuselage, where effectivity is read) is what is left over
 * (docs/spec.md, "Bodies"):
 *   m_F = m_S - m_R,   m_S c_S = m_R c_R + m_F c_F,
 *   I_F = I_S - [I_R + pa(m_R, c_R - c_S)] - pa(m_F, c_F - c_S).
 * The 1968 program kept only the diagonal parallel-axis terms
 * (parallel_axis: diagonal in the spec): pa_xx = m (dy^2 + dz^2), etc. With
 * both cgs on the z axis the products would be zero here anyway.
 */
static void derive_lower(const iso_body *S, const iso_body *R, iso_body *F)
{
    F->mass = S->mass - R->mass;
    double dR[3], dF[3];
    for (int i = 0; i < 3; i++) {
        F->cg[i] = (S->mass * S->cg[i] - R->mass * R->cg[i]) / F->mass;
        dR[i] = R->cg[i] - S->cg[i];
        dF[i] = F->cg[i] - S->cg[i];
    }
    memset(F->inertia, 0, sizeof F->inertia);
    for (int a = 0; a < 3; a++) {
        int b = (a + 1) % 3, c = (a + 2) % 3; /* the two other axes */
        double paR = R->mass * (dR[b] * dR[b] + dR[c] * dR[c]);
        double paF = F->mass * (dF[b] * dF[b] + dF[c] * dF[c]);
        F->inertia[4 * a] = S->inertia[4 * a] - R->inertia[4 * a] - paR - paF;
    }
}

/*
 * Case 1 as an iso_model_def. elements must hold 12 entries (3 per DAVI).
 * tune_omega > 0 tunes every bar to that frequency (the library derives the
 * mass from omega_A^2 = K / (M [rho(rho-1) + j])); tune_omega = 0 uses the
 * report's printed weight instead, which is what the spec file does.
 */
static void case01_def(iso_model_def *def, iso_element *elements, double gravity, double tune_omega)
{
    memset(def, 0, sizeof *def);

    /* The whole aircraft, about its own cg, which is the datum origin. */
    def->reference.mass = 62.11 * SLUG;
    diag_inertia(&def->reference, 140 * SLUG_FT2, 524 * SLUG_FT2, 492 * SLUG_FT2);

    /* Rotor + transmission, 1.5 ft above the aircraft cg. */
    def->upper.mass = 12.42 * SLUG;
    diag_inertia(&def->upper, 3.56 * SLUG_FT2, 3.6 * SLUG_FT2, 0.13 * SLUG_FT2);
    def->upper.cg[2] = 1.5 * FT;

    derive_lower(&def->reference, &def->upper, &def->lower);

    /* Hub 2 ft above the aircraft cg; effectivity is read at the aircraft cg
     * (the spec's default response point). */
    def->hub[2] = 2 * FT;

    /*
     * Four DAVIs at (+-1, +-1, -1) ft from the upper body's cg, in the spec's
     * order. Each 1968 two-dimensional DAVI is three elements:
     *   - a vertical bar + spring (dir z),
     *   - a lateral bar + spring (dir y) on the same bar: it shares the
     *     vertical bar's tuning mass, so the isolator weight counts it once,
     *   - a stiff longitudinal spring (dir x) with no bar.
     */
    static const double at[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const double K = 95996.375 * LBF / FT; /* each bar's spring, N/m */
    const double Kx = 5000000 * LBF / FT;  /* each longitudinal spring */
    const double M = 4.1699 * LBF / gravity; /* printed weight per DAVI, kg */
    for (int p = 0; p < 4; p++) {
        double P[3] = {at[p][0] * FT, at[p][1] * FT, def->upper.cg[2] - 1 * FT};
        iso_element *v = &elements[3 * p], *l = v + 1, *x = v + 2;

        iso_element_default(v, ISO_ELEMENT_BAR);
        snprintf(v->name, sizeof v->name, "DAVI-%d vert", p + 1);
        memcpy(v->point, P, sizeof P);
        v->dir[0] = 0, v->dir[1] = 0, v->dir[2] = 1;
        v->k = K;
        v->rho = -8; /* R/r: the tuning mass sits 8 pivot spacings out, behind the input pivot */
        v->j = 27;   /* bar inertia about its own cg, I0 / (M r^2) */
        if (tune_omega > 0) v->tune_omega = tune_omega; /* mass derived on build */
        else v->mass = M;

        *l = *v; /* same bar, same spring rate, turned to y */
        snprintf(l->name, sizeof l->name, "DAVI-%d lat", p + 1);
        l->dir[1] = 1, l->dir[2] = 0;
        l->shares_mass_with = 3 * p; /* index of the vertical bar */

        iso_element_default(x, ISO_ELEMENT_SPRING);
        snprintf(x->name, sizeof x->name, "DAVI-%d long", p + 1);
        memcpy(x->point, P, sizeof P);
        x->dir[0] = 1, x->dir[2] = 0;
        x->k = Kx;
    }
    def->n_elements = 12;
    def->elements = elements;
}

static void print_solution(const iso_solution *s)
{
    printf("Natural frequencies (%zu elastic modes, %zu rigid-body modes at 0 Hz)\n", s->n_elastic,
           s->n_rigid);
    for (size_t r = 0; r < s->n_elastic; r++)
        printf("  %zu  %10.4f Hz  %s\n", r + 1, s->frequency_hz[r], iso_direction_name(s->dominant[r]));
    printf("\nEffectivity at the aircraft cg (unisolated / isolated)\n  harmonic        Hz");
    for (int d = 0; d < ISO_NDIR; d++) printf("  %8s", iso_direction_name(d));
    printf("\n");
    for (size_t h = 0; h < s->n_harmonics; h++) {
        printf("  %-8s %9.4f", s->harmonics[h].label, s->harmonics[h].omega / (2 * PI));
        for (int d = 0; d < ISO_NDIR; d++) {
            if (!s->excited[h][d]) printf("  %8s", "-");       /* not excited by its hub force */
            else if (isinf(s->effectivity[h][d])) printf("  %8s", "notch"); /* exactly tuned */
            else printf("  %8.3f", s->effectivity[h][d]);
        }
        printf("\n");
    }
    printf("\nStatic deflection %.6f in, isolator weight %.4f lb\n", s->static_deflection_m / 0.0254,
           s->isolator_weight_n / LBF);
}

/* Frequencies of the same aircraft loaded from the spec file. */
static int spec_frequencies(const char *path, double hz[6])
{
    int ok = 0;
    iso_spec *spec = iso_spec_create();
    iso_model *model = iso_model_create();
    iso_solution sol;
    memset(&sol, 0, sizeof sol);
    char msg[1024] = "";
    iso_status st;
    if (!spec || !model) fprintf(stderr, "api_model: out of memory\n");
    else if ((st = iso_spec_load_file(spec, path, NULL)) != ISO_OK)
        fprintf(stderr, "api_model: %s: %s\n", iso_status_string(st), iso_spec_message(spec));
    else if (iso_spec_bench(spec))
        fprintf(stderr, "api_model: %s is a bench spec, not case 1\n", path);
    else if ((st = iso_model_build(model, iso_spec_model_def(spec))) != ISO_OK)
        fprintf(stderr, "api_model: %s: %s\n", path, iso_model_message(model));
    else if ((st = iso_solve(model, iso_spec_case(spec), NULL, &sol, msg, sizeof msg)) != ISO_OK)
        fprintf(stderr, "api_model: %s: %s\n", path, msg);
    else if (sol.n_elastic != 6)
        fprintf(stderr, "api_model: %s: %zu elastic modes, expected 6\n", path, sol.n_elastic);
    else {
        memcpy(hz, sol.frequency_hz, 6 * sizeof *hz);
        ok = 1;
    }
    iso_solution_free(&sol); /* also required after a failed iso_solve */
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return ok;
}

int main(int argc, char **argv)
{
    const char *spec_path = argc > 1 ? argv[1] : "problems/kaman1968/case01.yaml";
    const double gravity = 32.2 * FT;                /* the 1968 report's g, m/s^2 */
    const double rotor_omega = 413 * 2 * PI / 60;    /* 413 rpm in rad/s */
    const double n_rev = 2 * rotor_omega;            /* N/rev: 2 blades */

    iso_element elements[12];
    iso_model_def def;
    case01_def(&def, elements, gravity, 0);

    /* The rotor and what to report: the default harmonics 1/rev, N/rev,
     * 2N/rev, 3N/rev, 4N/rev, under one unit hub force per direction (the
     * 1968 convention). */
    iso_case cs;
    memset(&cs, 0, sizeof cs);
    cs.blades = 2;
    cs.rotor_omega = rotor_omega;
    cs.gravity = gravity;
    cs.excitation.kind = ISO_EXCITATION_UNIT_HUB_FORCES;
    iso_case_default_harmonics(&cs);

    iso_model *model = iso_model_create();
    iso_model *tuned = iso_model_create();
    iso_solver *solver = NULL;
    iso_solution sol, sol_t;
    memset(&sol, 0, sizeof sol); /* so iso_solution_free is safe on every path */
    memset(&sol_t, 0, sizeof sol_t);
    char msg[1024] = "";
    iso_status st;
    if (!model || !tuned) {
        fprintf(stderr, "api_model: out of memory\n");
        check(0, "create models");
        goto done;
    }

    /* Build: validates the definition and assembles M, K. The def (and its
     * elements) is copied, so it could be reused or freed afterwards. */
    st = iso_model_build(model, &def);
    check(st == ISO_OK, "iso_model_build (printed weight)");
    if (st != ISO_OK) {
        fprintf(stderr, "api_model: build: %s: %s\n", iso_status_string(st), iso_model_message(model));
        goto done;
    }
    printf("Kaman 1968 case 1 built through the C API: %zu DOF, %zu elements\n\n",
           iso_model_ndof(model), iso_model_n_elements(model));

    st = iso_solve(model, &cs, NULL, &sol, msg, sizeof msg);
    check(st == ISO_OK, "iso_solve (printed weight)");
    if (st != ISO_OK) {
        fprintf(stderr, "api_model: solve: %s: %s\n", iso_status_string(st), msg);
        goto done;
    }
    print_solution(&sol);

    /* Cross-check 1: the same six frequencies as the spec file. */
    double hz[6];
    int have = spec_frequencies(spec_path, hz);
    check(have, "load and solve the spec file");
    if (have) {
        int agree = sol.n_elastic == 6;
        for (size_t r = 0; agree && r < 6; r++) {
            if (!close_rel(sol.frequency_hz[r], hz[r], 1e-6)) {
                printf("  mode %zu: API %.9g Hz, spec %.9g Hz\n", r + 1, sol.frequency_hz[r], hz[r]);
                agree = 0;
            }
        }
        check(agree, "natural frequencies agree with the spec file to 1e-6");
        if (agree) printf("\nNatural frequencies agree with %s to 1e-6\n", spec_path);
    }
    /* Cross-check 2: the printed weight adds up: 4 x 4.1699 lb, the lateral
     * bars' shared masses counted once. */
    check(close_rel(sol.isolator_weight_n / LBF, 4 * 4.1699, 1e-9), "isolator weight 16.6796 lb");

    /* A frequency sweep through the solver object: its workspace is allocated
     * once, so each point costs no allocation. The model is undamped, so the
     * modal method (sum over modes) applies; it must agree with the direct
     * LU solution. */
    solver = iso_solver_create(model, NULL, &cs.excitation, &st, msg, sizeof msg);
    check(solver != NULL, "iso_solver_create");
    if (!solver) {
        fprintf(stderr, "api_model: solver: %s: %s\n", iso_status_string(st), msg);
        goto done;
    }
    check(iso_solver_has_modal(solver), "modal method available (undamped model)");
    enum { NSWEEP = 5 };
    double w[NSWEEP], E[NSWEEP * ISO_NDIR], Ed[NSWEEP * ISO_NDIR];
    for (int k = 0; k < NSWEEP; k++) w[k] = n_rev * (0.9 + 0.05 * k); /* 0.9 ... 1.1 N/rev */
    size_t n_done = 0;
    st = iso_solver_sweep(solver, ISO_METHOD_MODAL, NSWEEP, w, E, &n_done);
    check(st == ISO_OK && n_done == NSWEEP, "iso_solver_sweep (modal)");
    if (st != ISO_OK) {
        fprintf(stderr, "api_model: sweep: %s: %s (after %zu points)\n", iso_status_string(st),
                iso_solver_message(solver), n_done);
        goto done;
    }
    st = iso_solver_sweep(solver, ISO_METHOD_DIRECT, NSWEEP, w, Ed, &n_done);
    check(st == ISO_OK, "iso_solver_sweep (direct)");
    if (st != ISO_OK) {
        fprintf(stderr, "api_model: sweep: %s: %s\n", iso_status_string(st), iso_solver_message(solver));
        goto done;
    }
    int excited[ISO_NDIR];
    double E0[ISO_NDIR];
    /* Which directions the unit hub forces excite (yaw is not: no hub force
     * has a moment about z through this geometry). */
    st = iso_solver_effectivity(solver, ISO_METHOD_MODAL, w[0], E0, excited);
    check(st == ISO_OK, "iso_solver_effectivity");
    if (st != ISO_OK) {
        fprintf(stderr, "api_model: effectivity: %s\n", iso_solver_message(solver));
        goto done;
    }
    int same = 1;
    printf("\nSweep around N/rev (modal method)\n   f/N/rev        Hz");
    for (int d = 0; d < ISO_NDIR; d++) printf("  %8s", iso_direction_name(d));
    printf("\n");
    for (int k = 0; k < NSWEEP; k++) {
        printf("  %8.2f %9.4f", w[k] / n_rev, w[k] / (2 * PI));
        for (int d = 0; d < ISO_NDIR; d++) {
            double e = E[k * ISO_NDIR + d], ed = Ed[k * ISO_NDIR + d];
            if (!excited[d]) printf("  %8s", "-");
            else printf("  %8.3f", e);
            if (excited[d] && !close_rel(e, ed, 1e-6)) same = 0;
        }
        printf("\n");
    }
    check(same, "modal and direct sweeps agree to 1e-6");

    /* The alternative: bars tuned exactly to N/rev instead of the printed
     * weight. The library derives each bar's mass on build; the notch then
     * sits on N/rev and the bars transmit no force there. */
    case01_def(&def, elements, gravity, n_rev);
    st = iso_model_build(tuned, &def);
    check(st == ISO_OK, "iso_model_build (tuned to N/rev)");
    if (st != ISO_OK) {
        fprintf(stderr, "api_model: build: %s: %s\n", iso_status_string(st), iso_model_message(tuned));
        goto done;
    }
    double notch[2];
    int nn = iso_model_notches(tuned, 0, notch);
    check(nn == 1 && close_rel(notch[0], n_rev, 1e-12), "tuned bar's notch is N/rev");
    st = iso_solve(tuned, &cs, NULL, &sol_t, msg, sizeof msg);
    check(st == ISO_OK, "iso_solve (tuned to N/rev)");
    if (st != ISO_OK) {
        fprintf(stderr, "api_model: solve: %s: %s\n", iso_status_string(st), msg);
        goto done;
    }
    printf("\nBars tuned to N/rev instead: bar mass %.4f lb each (printed 4.1699), "
           "isolator weight %.4f lb\n",
           iso_model_bar_mass(tuned, 0) * gravity / LBF, sol_t.isolator_weight_n / LBF);
    size_t hn = 1; /* default harmonics: 1/rev, N/rev, ... */
    printf("  N/rev effectivity:");
    for (int d = 0; d < ISO_NDIR; d++) {
        double e = sol_t.effectivity[hn][d];
        if (!sol_t.excited[hn][d]) printf("  %s -", iso_direction_name(d));
        else if (isinf(e)) printf("  %s notch", iso_direction_name(d));
        else printf("  %s %.4g", iso_direction_name(d), e);
    }
    printf("\n");
    /* Exact tuning must isolate z at N/rev at least as well as the printed
     * weight (whose notch is 13.772 Hz, 0.04 % above N/rev). */
    check(!strcmp(sol_t.harmonics[hn].label, "N/rev") &&
              sol_t.effectivity[hn][ISO_Z] >= sol.effectivity[hn][ISO_Z],
          "exact tuning improves E_z at N/rev");

done:
    iso_solution_free(&sol);
    iso_solution_free(&sol_t);
    iso_solver_destroy(solver);
    iso_model_destroy(tuned);
    iso_model_destroy(model);
    return finish();
}
