/* isotune: command-line front end over libisotune. */
#include "cli.h"

#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define PI 3.14159265358979323846

static void usage(FILE *f)
{
    fprintf(f,
            "usage: isotune <command> [options]\n"
            "\n"
            "commands:\n"
            "  solve SPEC [--json]            natural frequencies, effectivity, static deflection,\n"
            "                                 isolator weight, notches\n"
            "  modes SPEC [--json]            natural frequencies and mode shapes\n"
            "  sweep SPEC --from HZ --to HZ --points N [--log] [--csv|--json]\n"
            "             [--method direct|modal] [-o FILE]\n"
            "                                 effectivity per direction against frequency\n"
            "  transmissibility SPEC --from HZ --to HZ --points N [--log] [--csv|--json]\n"
            "             [--element NAME] [--load x|y|z] [-o FILE]\n"
            "                                 TR across a bench unit or an aircraft isolator: notches,\n"
            "                                 TR at each, bucket width at TR 0.1, resonances\n"
            "  optimize SPEC [--algorithm ipopt|nlopt:LD_SLSQP|nlopt:LD_MMA|nlopt:LN_COBYLA|\n"
            "             nlopt:GN_ISRES|nlopt:GN_DIRECT_L|nlopt:AUGLAG|nlopt:MLSL] [--out TUNED.yaml]\n"
            "             [--json] [--max-evaluations N] [--seed N]\n"
            "                                 tune the design: variables, objective, constraints\n"
            "  bench [SPEC]                   timing of the frequency sweep (us per point)\n"
            "  check SPEC                     validate a spec only\n"
            "  version                        print the version\n"
            "\n"
            "exit codes: 0 ok, 1 usage, 2 invalid input, 3 model cannot be solved, 4 output error\n");
}

int cli_exit_code(iso_status st)
{
    switch (st) {
    case ISO_OK: return EXIT_OK;
    case ISO_ERR_IO:
    case ISO_ERR_SYNTAX:
    case ISO_ERR_SPEC: return EXIT_INPUT;
    case ISO_ERR_SINGULAR:
    case ISO_ERR_LAPACK:
    case ISO_ERR_UNSUPPORTED: return EXIT_UNSOLVABLE;
    case ISO_ERR_INVALID: return EXIT_INPUT;
    default: return EXIT_OUTPUT;
    }
}

int cli_load(const char *path, iso_spec **specp, iso_model **modelp)
{
    *specp = NULL;
    *modelp = NULL;
    iso_spec *spec = iso_spec_create();
    iso_model *model = iso_model_create();
    if (!spec || !model) {
        fprintf(stderr, "isotune: out of memory\n");
        iso_spec_destroy(spec);
        iso_model_destroy(model);
        return EXIT_OUTPUT;
    }
    iso_status st = iso_spec_load_file(spec, path, NULL);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s\n", iso_spec_message(spec));
        iso_spec_destroy(spec);
        iso_model_destroy(model);
        return cli_exit_code(st);
    }
    if (iso_spec_bench(spec)) { /* a bench rig has no two-body model */
        iso_model_destroy(model);
        *specp = spec;
        return EXIT_OK;
    }
    st = iso_model_build(model, iso_spec_model_def(spec));
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_model_message(model));
        iso_spec_destroy(spec);
        iso_model_destroy(model);
        return st == ISO_ERR_INVALID ? EXIT_INPUT : cli_exit_code(st);
    }
    *specp = spec;
    *modelp = model;
    return EXIT_OK;
}

/* Scientific notation with 9 significant digits from integer arithmetic:
 * glibc's printf costs ~0.3 us per double, which would dominate a 100,000
 * point sweep written to CSV. */
int cli_fmt_double(char *buf, double v)
{
    if (v == 0) {
        memcpy(buf, "0", 2);
        return 1;
    }
    if (!isfinite(v)) {
        const char *s = isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
        strcpy(buf, s);
        return (int)strlen(s);
    }
    char *p = buf;
    if (v < 0) {
        *p++ = '-';
        v = -v;
    }
    /* Exact powers of ten up to 1e22 avoid pow() for the usual magnitudes. */
    static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    int e = (int)floor(log10(v));
    int sh = 8 - e;
    double scaled = (sh >= 0 && sh <= 22) ? v * p10[sh] : (sh < 0 && sh >= -22) ? v / p10[-sh] : v * pow(10.0, sh);
    unsigned long long m = (unsigned long long)llround(scaled);
    if (m >= 1000000000ULL) {
        m = (m + 5) / 10;
        e++;
    } else if (m < 100000000ULL) {
        m *= 10;
        e--;
    }
    char dig[9];
    for (int i = 8; i >= 0; i--) {
        dig[i] = (char)('0' + m % 10);
        m /= 10;
    }
    int nd = 9;
    while (nd > 1 && dig[nd - 1] == '0') nd--;
    if (e >= -4 && e < 9) {
        /* Positional form. */
        if (e < 0) {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -e - 1; i++) *p++ = '0';
            for (int i = 0; i < nd; i++) *p++ = dig[i];
        } else {
            for (int i = 0; i <= e; i++) *p++ = i < nd ? dig[i] : '0';
            if (nd > e + 1) {
                *p++ = '.';
                for (int i = e + 1; i < nd; i++) *p++ = dig[i];
            }
        }
    } else {
        *p++ = dig[0];
        if (nd > 1) {
            *p++ = '.';
            for (int i = 1; i < nd; i++) *p++ = dig[i];
        }
        *p++ = 'e';
        if (e < 0) {
            *p++ = '-';
            e = -e;
        } else
            *p++ = '+';
        if (e >= 100) *p++ = (char)('0' + e / 100);
        *p++ = (char)('0' + (e / 10) % 10);
        *p++ = (char)('0' + e % 10);
    }
    *p = 0;
    return (int)(p - buf);
}

static int has_flag(int argc, char **argv, const char *flag)
{
    for (int i = 0; i < argc; i++)
        if (strcmp(argv[i], flag) == 0) return 1;
    return 0;
}

static const char *flag_value(int argc, char **argv, const char *flag)
{
    for (int i = 0; i + 1 < argc; i++)
        if (strcmp(argv[i], flag) == 0) return argv[i + 1];
    return NULL;
}

/* Reject options this command does not know. known: NULL-terminated; those
 * in with_value take an argument. */
static int check_options(int argc, char **argv, const char *const *known,
                         const char *const *with_value, const char *cmd)
{
    for (int i = 0; i < argc; i++) {
        if (argv[i][0] != '-' || argv[i][1] == 0) continue;
        int ok = 0;
        for (const char *const *k = known; *k; k++)
            if (!strcmp(argv[i], *k)) ok = 1;
        for (const char *const *k = with_value; *k; k++)
            if (!strcmp(argv[i], *k)) {
                ok = 1;
                if (i + 1 >= argc) {
                    fprintf(stderr, "isotune %s: option %s needs a value\n", cmd, argv[i]);
                    return 0;
                }
                i++;
            }
        if (!ok) {
            fprintf(stderr, "isotune %s: unknown option %s\n", cmd, argv[i]);
            return 0;
        }
    }
    return 1;
}

static const char *first_positional(int argc, char **argv, const char *const *with_value)
{
    for (int i = 0; i < argc; i++) {
        int takes = 0;
        for (const char *const *k = with_value; *k; k++)
            if (!strcmp(argv[i], *k)) takes = 1;
        if (takes) {
            i++;
            continue;
        }
        if (argv[i][0] != '-' || argv[i][1] == 0) return argv[i];
    }
    return NULL;
}

static int cmd_solve(int argc, char **argv, int modes_only)
{
    static const char *const known[] = {"--json", NULL}, *const withv[] = {NULL};
    const char *cmd = modes_only ? "modes" : "solve";
    if (!check_options(argc, argv, known, withv, cmd)) return EXIT_USAGE;
    const char *path = first_positional(argc, argv, withv);
    if (!path) {
        fprintf(stderr, "isotune %s: missing SPEC\n", cmd);
        return EXIT_USAGE;
    }
    int json = has_flag(argc, argv, "--json");
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(path, &spec, &model);
    if (rc) return rc;
    if (iso_spec_bench(spec)) {
        rc = modes_only ? (fprintf(stderr, "isotune modes: %s is a bench rig; use solve or "
                                           "transmissibility\n", path), EXIT_USAGE)
                        : cli_report_bench(spec, json);
        iso_spec_destroy(spec);
        return rc;
    }
    iso_solution sol;
    char msg[1024];
    iso_status st = iso_solve(model, iso_spec_case(spec), NULL, &sol, msg, sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, msg);
        rc = cli_exit_code(st);
    } else if (modes_only) {
        if (json) {
            json_object *o = json_object_new_object();
            json_object *nf = json_object_new_array(), *ms = json_object_new_array();
            iso_solver *sv = iso_solver_create(model, NULL, NULL, &st, msg, sizeof msg);
            size_t n = iso_model_ndof(model);
            for (size_t r = 0; r < sol.n_elastic && sv; r++) {
                json_object_array_add(nf, json_object_new_double(sol.frequency_hz[r]));
                json_object *m = json_object_new_object();
                json_object_object_add(m, "frequency_hz", json_object_new_double(sol.frequency_hz[r]));
                json_object_object_add(m, "dominant", json_object_new_string(iso_direction_name(sol.dominant[r])));
                const double *phi = iso_solver_mode_shape(sv, sol.n_rigid + r);
                json_object *sh = json_object_new_array();
                for (size_t i = 0; i < n; i++) json_object_array_add(sh, json_object_new_double(phi[i]));
                json_object_object_add(m, "shape_mass_normalized", sh);
                json_object_array_add(ms, m);
            }
            iso_solver_destroy(sv);
            json_object_object_add(o, "natural_frequencies_hz", nf);
            json_object_object_add(o, "modes", ms);
            /* The coordinates of each shape entry, in order. */
            json_object *dof = json_object_new_array();
            for (size_t i = 0; i < n; i++) {
                char nm[48];
                if (i < 12)
                    snprintf(nm, sizeof nm, "%s %s", i < 6 ? "upper" : "lower", iso_direction_name((int)(i % 6)));
                else
                    snprintf(nm, sizeof nm, "dual bar z3 #%zu", i - 11);
                json_object_array_add(dof, json_object_new_string(nm));
            }
            json_object_object_add(o, "dof_order", dof);
            if (puts(json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED)) < 0)
                rc = EXIT_OUTPUT;
            json_object_put(o);
        } else {
            printf("%s\n", iso_spec_name(spec));
            printf("  mode  frequency_hz  dominant   x     y     z     roll  pitch yaw  (kinetic energy fractions)\n");
            for (size_t r = 0; r < sol.n_elastic; r++) {
                printf("  %4zu  %12.5f  %-8s", r + 1, sol.frequency_hz[r], iso_direction_name(sol.dominant[r]));
                for (int d = 0; d < ISO_NDIR; d++) printf(" %5.3f", sol.energy_fraction[r * ISO_NDIR + d]);
                printf("\n");
            }
        }
    } else if (json) {
        /* The library's JSON, with the spec's published-figure checks added. */
        char *buf = NULL;
        size_t len = 0;
        FILE *mem = open_memstream(&buf, &len);
        st = mem ? iso_report_solution_json(mem, spec, &sol) : ISO_ERR_NOMEM;
        if (mem) fclose(mem);
        json_object *o = st == ISO_OK ? json_tokener_parse(buf) : NULL;
        free(buf);
        if (!o) rc = EXIT_OUTPUT;
        else {
            json_object *pa = json_object_new_array();
            cli_published(spec, model, NULL, pa);
            json_object_object_add(o, "published", pa);
            if (puts(json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED |
                                                           JSON_C_TO_STRING_NOSLASHESCAPE)) < 0)
                rc = EXIT_OUTPUT;
            json_object_put(o);
        }
    } else {
        st = iso_report_solution_text(stdout, spec, &sol);
        if (st != ISO_OK) rc = EXIT_OUTPUT;
        cli_published(spec, model, stdout, NULL);
    }
    iso_solution_free(&sol);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    if (fflush(stdout) != 0) rc = EXIT_OUTPUT;
    return rc;
}

static int parse_double_arg(const char *s, const char *name, double *out)
{
    char *end;
    double v = s ? strtod(s, &end) : NAN;
    if (!s || *end || !isfinite(v)) {
        fprintf(stderr, "isotune sweep: %s needs a finite number\n", name);
        return 0;
    }
    *out = v;
    return 1;
}

static int cmd_sweep(int argc, char **argv)
{
    static const char *const known[] = {"--log", "--csv", "--json", NULL};
    static const char *const withv[] = {"--from", "--to", "--points", "--method", "-o", NULL};
    if (!check_options(argc, argv, known, withv, "sweep")) return EXIT_USAGE;
    const char *path = first_positional(argc, argv, withv);
    double f0, f1, np;
    if (!path) {
        fprintf(stderr, "isotune sweep: missing SPEC\n");
        return EXIT_USAGE;
    }
    if (!parse_double_arg(flag_value(argc, argv, "--from"), "--from", &f0) ||
        !parse_double_arg(flag_value(argc, argv, "--to"), "--to", &f1) ||
        !parse_double_arg(flag_value(argc, argv, "--points"), "--points", &np))
        return EXIT_USAGE;
    if (!(f0 > 0) || !(f1 >= f0) || !(np >= 1) || np > 1e8 || np != floor(np)) {
        fprintf(stderr, "isotune sweep: need 0 < --from <= --to and 1 <= --points <= 1e8 (integer)\n");
        return EXIT_USAGE;
    }
    int logsp = has_flag(argc, argv, "--log"), json = has_flag(argc, argv, "--json");
    if (json && has_flag(argc, argv, "--csv")) {
        fprintf(stderr, "isotune sweep: --csv and --json exclude each other\n");
        return EXIT_USAGE;
    }
    const char *meth = flag_value(argc, argv, "--method");
    if (meth && strcmp(meth, "direct") && strcmp(meth, "modal")) {
        fprintf(stderr, "isotune sweep: --method is direct or modal\n");
        return EXIT_USAGE;
    }
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(path, &spec, &model);
    if (rc) return rc;
    iso_status st;
    char msg[1024];
    const iso_case *cs = iso_spec_case(spec);
    iso_solver *sv = iso_solver_create(model, NULL, &cs->excitation, &st, msg, sizeof msg);
    if (!sv) {
        fprintf(stderr, "isotune: %s: %s\n", path, msg);
        iso_model_destroy(model);
        iso_spec_destroy(spec);
        return cli_exit_code(st);
    }
    iso_method method = iso_solver_has_modal(sv) ? ISO_METHOD_MODAL : ISO_METHOD_DIRECT;
    if (meth) method = strcmp(meth, "modal") == 0 ? ISO_METHOD_MODAL : ISO_METHOD_DIRECT;
    size_t n = (size_t)np;
    double *w = malloc(n * sizeof *w), *E = malloc(n * ISO_NDIR * sizeof *E);
    if (!w || !E) {
        fprintf(stderr, "isotune: out of memory for %zu points\n", n);
        rc = EXIT_OUTPUT;
        goto done;
    }
    for (size_t k = 0; k < n; k++) {
        double t = n > 1 ? (double)k / (double)(n - 1) : 0.0;
        double f = logsp ? f0 * pow(f1 / f0, t) : f0 + (f1 - f0) * t;
        w[k] = 2 * PI * f;
    }
    int excited[ISO_NDIR];
    double E0[ISO_NDIR];
    st = iso_solver_effectivity(sv, method, w[0], E0, excited);
    size_t done_n = 0;
    if (st == ISO_OK) st = iso_solver_sweep(sv, method, n, w, E, &done_n);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_solver_message(sv));
        rc = cli_exit_code(st);
        goto done;
    }
    FILE *out = stdout;
    const char *opath = flag_value(argc, argv, "-o");
    if (opath && !(out = fopen(opath, "w"))) {
        fprintf(stderr, "isotune sweep: cannot write %s\n", opath);
        rc = EXIT_OUTPUT;
        goto done;
    }
    if (json) {
        json_object *o = json_object_new_object();
        json_object *fr = json_object_new_array_ext((int)n);
        for (size_t k = 0; k < n; k++) json_object_array_add(fr, json_object_new_double(w[k] / (2 * PI)));
        json_object_object_add(o, "frequency_hz", fr);
        json_object *eff = json_object_new_object();
        for (int d = 0; d < ISO_NDIR; d++) {
            json_object *a = json_object_new_array_ext((int)n);
            for (size_t k = 0; k < n; k++) {
                double v = E[k * ISO_NDIR + d];
                json_object_array_add(a, excited[d] && isfinite(v) ? json_object_new_double(v) : NULL);
            }
            json_object_object_add(eff, iso_direction_name(d), a);
        }
        json_object_object_add(o, "effectivity", eff);
        json_object_object_add(o, "method", json_object_new_string(method == ISO_METHOD_MODAL ? "modal" : "direct"));
        if (fputs(json_object_to_json_string_ext(o, JSON_C_TO_STRING_PLAIN), out) < 0 || fputc('\n', out) < 0)
            rc = EXIT_OUTPUT;
        json_object_put(o);
    } else {
        /* CSV; an empty field is a direction that is not excited, "inf" a notch. */
        fputs("frequency_hz,E_x,E_y,E_z,E_roll,E_pitch,E_yaw\n", out);
        char line[512];
        for (size_t k = 0; k < n; k++) {
            char *p = line;
            p += cli_fmt_double(p, w[k] / (2 * PI));
            for (int d = 0; d < ISO_NDIR; d++) {
                *p++ = ',';
                if (excited[d]) p += cli_fmt_double(p, E[k * ISO_NDIR + d]);
            }
            *p++ = '\n';
            fwrite(line, 1, (size_t)(p - line), out);
        }
    }
    if (ferror(out)) rc = EXIT_OUTPUT;
    if (out != stdout && fclose(out) != 0) rc = EXIT_OUTPUT;
done:
    free(w);
    free(E);
    iso_solver_destroy(sv);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    if (fflush(stdout) != 0) rc = EXIT_OUTPUT;
    return rc;
}

static int cmd_check(int argc, char **argv)
{
    if (argc < 1) {
        fprintf(stderr, "isotune check: missing SPEC\n");
        return EXIT_USAGE;
    }
    iso_spec *spec;
    iso_model *model;
    int rc = cli_load(argv[0], &spec, &model);
    if (rc) return rc;
    printf("%s: ok (%zu elements, %zu DOF)\n", argv[0], iso_model_n_elements(model), iso_model_ndof(model));
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return EXIT_OK;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return EXIT_USAGE;
    }
    const char *cmd = argv[1];
    for (int i = 2; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return EXIT_OK;
        }
    if (!strcmp(cmd, "solve")) return cmd_solve(argc - 2, argv + 2, 0);
    if (!strcmp(cmd, "modes")) return cmd_solve(argc - 2, argv + 2, 1);
    if (!strcmp(cmd, "sweep")) return cmd_sweep(argc - 2, argv + 2);
    if (!strcmp(cmd, "bench")) return cli_bench(argc - 2, argv + 2);
    if (!strcmp(cmd, "check")) return cmd_check(argc - 2, argv + 2);
    if (!strcmp(cmd, "optimize")) return cli_optimize(argc - 2, argv + 2);
    if (!strcmp(cmd, "transmissibility") || !strcmp(cmd, "tr"))
        return cli_transmissibility(argc - 2, argv + 2);
    if (!strcmp(cmd, "version") || !strcmp(cmd, "--version")) {
        printf("isotune %s\n", iso_version());
        return EXIT_OK;
    }
    if (!strcmp(cmd, "help") || !strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        usage(stdout);
        return EXIT_OK;
    }
    fprintf(stderr, "isotune: unknown command \"%s\"\n", cmd);
    usage(stderr);
    return EXIT_USAGE;
}
