/* What the isotune commands share: exit codes, the option parser, loading a
 * spec, sweep frequencies and atomic output files. */
/* realpath */
#define _XOPEN_SOURCE 700

#include "cli.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

const char cli_exit_help[] =
    "exit codes:\n"
    "  0  ok; optimize: optimal (a certified KKT point)\n"
    "  1  bad command line\n"
    "  2  invalid input: the spec cannot be read, is invalid, or its design problem cannot\n"
    "     be set up\n"
    "  3  the model cannot be solved: a mechanism, modes spread too wide, a singular\n"
    "     matrix, a LAPACK failure\n"
    "  4  output could not be written, or out of memory\n"
    "  5  optimize: infeasible (no feasible point found); pareto: no point feasible, no front\n"
    "  6  optimize: failed (the optimizer broke down)\n"
    "  7  batch: some cases failed (each has DIR/<stem>.error.json; the others are done)\n"
    "  8  optimize: feasible, but not proven optimal (a limit, or the KKT check failed);\n"
    "     the report and --out are written as for 0\n"
    "  9  the requested method does not apply to this model (the modal method on a model\n"
    "     with non-proportional damping) or is not available (ipopt without libipopt)\n"
    "  10 solve: a figure of the spec's published: list is not reproduced (the report,\n"
    "     with DIFFERS on that row, is written)\n"
    "  11 resonance: unstable in the operating range (ground resonance; the report is\n"
    "     written); batch --task resonance: no case failed and some case is unstable\n"
    "  12 optimize: optimal or feasible, but a travel constraint's figure by time\n"
    "     integration at the design exceeds its limit (the envelope the optimizer met\n"
    "     understates it; the report and --out are written); batch: no case failed and\n"
    "     some case's travel exceeds; pareto: some front point's travel exceeds\n"
    "  130, 143  stopped by SIGINT, SIGTERM (128 + signal). optimize, pareto: the best point\n"
    "     so far (pareto: the points done so far) printed with status interrupted; batch:\n"
    "     the finished cases kept, a rerun resumes. A second signal exits at once\n";

/* The one status -> exit code table (docs/exit-codes.md). */
int cli_exit_code(iso_status st)
{
    switch (st) {
    case ISO_OK: return EXIT_OK;
    case ISO_ERR_IO:     /* the spec cannot be read */
    case ISO_ERR_SYNTAX:
    case ISO_ERR_SPEC:
    case ISO_ERR_INVALID: return EXIT_INPUT;
    case ISO_ERR_SINGULAR:
    case ISO_ERR_LAPACK: return EXIT_UNSOLVABLE;
    case ISO_ERR_UNSUPPORTED: return EXIT_UNSUPPORTED;
    case ISO_ERR_NOMEM:
    default: return EXIT_OUTPUT;
    }
}

int cli_output_exit(iso_status st) { return st == ISO_OK ? EXIT_OK : EXIT_OUTPUT; }

int cli_outcome_exit(iso_opt_outcome outcome, const char *reason)
{
    switch (outcome) {
    case ISO_OPT_OPTIMAL: return EXIT_OK;
    case ISO_OPT_FEASIBLE:
        fprintf(stderr, "isotune optimize: the result is feasible, but not proven optimal (%s)\n",
                reason ? reason : "");
        return EXIT_NOT_PROVEN;
    case ISO_OPT_INFEASIBLE: return EXIT_INFEASIBLE;
    case ISO_OPT_FAILED:
    default: return EXIT_FAILED;
    }
}

int cli_published_exit(const char *cmd, const iso_spec *spec, const iso_model *model)
{
    size_t n = iso_spec_n_published(spec), bad = 0, first = 0;
    double first_obs = NAN;
    for (size_t i = 0; i < n; i++) {
        double obs = NAN;
        int pass = 0;
        char m[256];
        if (iso_published_evaluate(spec, model, iso_spec_published(spec, i), &obs, &pass, m, sizeof m) != ISO_OK)
            pass = 0;
        if (!pass && bad++ == 0) {
            first = i;
            first_obs = obs;
        }
    }
    if (!bad) return EXIT_OK;
    const iso_published *p = iso_spec_published(spec, first);
    int eff = !strcmp(p->figure, "effectivity");
    fprintf(stderr, "isotune %s: %zu of %zu published figures not reproduced (first: %s%s%s%s%s at line %d, computed %.6g)\n",
            cmd, bad, n, p->figure, eff ? " " : "", eff ? iso_direction_name(p->direction) : "",
            p->at_label[0] ? " at " : "", p->at_label, p->line, first_obs);
    return EXIT_PUBLISHED_DIFFERS;
}

/* ---- Option parser ------------------------------------------------------ */

int cli_usage_error(const cli_command *cmd, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "isotune %s: ", cmd->name);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return EXIT_USAGE;
}

/* The command's output option (-o or --out), or NULL. */
static const cli_opt *output_opt(const cli_command *cmd)
{
    for (size_t j = 0; j < cmd->n_opts; j++)
        if (cmd->opts[j].kind == CLI_STRING && (!strcmp(cmd->opts[j].name, "-o") || !strcmp(cmd->opts[j].name, "--out")))
            return &cmd->opts[j];
    return NULL;
}

static int has_opt(const cli_command *cmd, const char *name)
{
    for (size_t j = 0; j < cmd->n_opts; j++)
        if (!strcmp(cmd->opts[j].name, name)) return 1;
    return 0;
}

void cli_print_help(const cli_command *cmd, FILE *f)
{
    fprintf(f, "usage: isotune %s %s\n  %s\n", cmd->name, cmd->synopsis, cmd->description);
    const cli_opt *o = output_opt(cmd);
    if (o && !has_opt(cmd, "--force"))
        fprintf(f, "  %s naming the input spec itself (the same file, by any path) is refused;\n"
                   "  --force allows it\n", o->name);
    fprintf(f, "\n%s", cli_exit_help);
}

/* What a number option expects, for its message. */
static void expects_text(const cli_opt *o, char *buf, size_t n)
{
    if (o->expects) {
        snprintf(buf, n, "%s", o->expects);
        return;
    }
    const char *what = o->kind == CLI_INT ? "an integer" : "a number";
    int has_hi = o->hi < (o->kind == CLI_INT ? 9.2e18 : INFINITY);
    if (has_hi)
        snprintf(buf, n, "%s from %.15g to %.15g", what, o->lo, o->hi);
    else
        snprintf(buf, n, "%s %s %.15g", what, o->lo_open ? ">" : ">=", o->lo);
}

static int parse_value(const cli_command *cmd, const cli_opt *o, const char *s)
{
    char ex[128];
    expects_text(o, ex, sizeof ex);
    if (o->kind == CLI_STRING) {
        *(const char **)o->dest = s;
        return 0;
    }
    if (o->kind == CLI_CHOICE) {
        for (const char *const *c = o->choices; *c; c++)
            if (!strcmp(s, *c)) {
                *(const char **)o->dest = s;
                return 0;
            }
        return cli_usage_error(cmd, "%s expects %s, got '%s'", o->name, ex, s);
    }
    char *end;
    errno = 0;
    if (o->kind == CLI_INT) {
        long v = strtol(s, &end, 10);
        int ok = end != s && *end == 0 && errno == 0;
        if (!ok && end != s && (*end == 'e' || *end == 'E' || *end == '.')) {
            /* "1e5" and "100000.0" name an integer too. */
            errno = 0;
            double d = strtod(s, &end);
            ok = *end == 0 && errno == 0 && isfinite(d) && d == floor(d) && fabs(d) < 9e18;
            v = ok ? (long)d : 0;
        }
        if (!ok || (double)v < o->lo || (double)v > o->hi)
            return cli_usage_error(cmd, "%s expects %s, got '%s'", o->name, ex, s);
        *(long *)o->dest = v;
        return 0;
    }
    double v = strtod(s, &end);
    if (end == s || *end || errno == ERANGE || !isfinite(v) || v < o->lo || v > o->hi ||
        (o->lo_open && v == o->lo))
        return cli_usage_error(cmd, "%s expects %s, got '%s'", o->name, ex, s);
    *(double *)o->dest = v;
    return 0;
}

/* Both paths name one existing file (st_dev, st_ino: symbolic links and
 * other spellings too). */
int cli_same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

int cli_parse(const cli_command *cmd, int argc, char **argv, const char **pos)
{
    int npos = 0, opts_done = 0, force = 0;
    unsigned char seen[64] = {0};
    const cli_opt *oopt = output_opt(cmd);
    const char *outp = NULL;
    int builtin_force = oopt && !has_opt(cmd, "--force");
    for (int k = 0; k < cmd->npos_max; k++) pos[k] = NULL;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!opts_done && (!strcmp(a, "--help") || !strcmp(a, "-h"))) {
            cli_print_help(cmd, stdout);
            return -1;
        }
        if (!opts_done && !strcmp(a, "--")) {
            opts_done = 1;
            continue;
        }
        if (!opts_done && builtin_force && !strcmp(a, "--force")) {
            force = 1;
            continue;
        }
        if (!opts_done && a[0] == '-' && a[1] != 0) {
            /* The value may be attached, as getopt allows: "--points=500",
             * "-j4", "-oout.csv". */
            char name[64];
            const char *attached = NULL;
            size_t j = 0;
            while (j < cmd->n_opts && strcmp(cmd->opts[j].name, a)) j++;
            if (j == cmd->n_opts) {
                const char *eq = a[1] == '-' ? strchr(a, '=') : NULL;
                size_t len = eq ? (size_t)(eq - a) : a[1] != '-' ? 2 : 0;
                if (len && len < sizeof name) {
                    memcpy(name, a, len);
                    name[len] = 0;
                    for (j = 0; j < cmd->n_opts && strcmp(cmd->opts[j].name, name); j++) {}
                    if (j < cmd->n_opts && cmd->opts[j].kind != CLI_FLAG) {
                        attached = a + len + (eq != NULL);
                        a = cmd->opts[j].name;
                    } else {
                        j = cmd->n_opts;
                    }
                }
            }
            if (j == cmd->n_opts) return cli_usage_error(cmd, "unknown option %s (see isotune %s --help)", a, cmd->name);
            const cli_opt *o = &cmd->opts[j];
            if (j < sizeof seen && seen[j]++)
                return cli_usage_error(cmd, "option %s given twice", a);
            if (o->kind == CLI_FLAG) {
                *(int *)o->dest = 1;
                continue;
            }
            if (!attached && i + 1 >= argc) return cli_usage_error(cmd, "option %s needs a value", a);
            const char *val = attached ? attached : argv[++i];
            if (o == oopt) outp = val;
            int rc = parse_value(cmd, o, val);
            if (rc) return rc;
            continue;
        }
        if (npos >= cmd->npos_max)
            return cli_usage_error(cmd, "unexpected argument '%s' (usage: isotune %s %s)", a, cmd->name,
                                   cmd->synopsis);
        pos[npos++] = a;
    }
    if (npos < cmd->npos_min)
        return cli_usage_error(cmd, "missing SPEC (usage: isotune %s %s)", cmd->name, cmd->synopsis);
    /* An output over its own input would destroy the spec it came from. */
    if (outp && strcmp(outp, "-") && !force)
        for (int k = 0; k < npos; k++)
            if (strcmp(pos[k], "-") && cli_same_file(outp, pos[k]))
                return cli_usage_error(cmd, "%s %s is the input spec %s (the same file); give --force to "
                                       "overwrite it", oopt->name, outp, pos[k]);
    return 0;
}

/* ---- Input -------------------------------------------------------------- */

static int load(const char *path, iso_spec **specp, iso_model **modelp, int mechanisms);

int cli_load(const char *path, iso_spec **specp, iso_model **modelp) { return load(path, specp, modelp, 1); }

int cli_load_unchecked(const char *path, iso_spec **specp, iso_model **modelp) { return load(path, specp, modelp, 0); }

int cli_check_mechanisms(const char *path, const iso_spec *spec, const iso_model *model)
{
    /* A mechanism is a property of the spec's isolator layout: say so at
     * the isolators list, for every command alike, before any analysis. */
    size_t n_mech = 0;
    int dirs[ISO_NDIR];
    char msg[1024];
    iso_analysis_settings as;
    iso_analysis_settings_default(&as);
    as.length_unit = iso_spec_display_unit(spec, "length", &as.length_factor);
    /* So are a mass matrix that is not numerically positive definite and
     * modes spread too wide to solve: the bodies are checked at their keys,
     * so what is left comes from the isolators' stiffnesses and bars. */
    iso_status st = iso_model_mechanisms(model, &as, &n_mech, dirs, msg, sizeof msg);
    if ((st == ISO_OK && n_mech > 0) || st == ISO_ERR_SINGULAR) return cli_isolators_error(path, spec, msg);
    return EXIT_OK;
}

int cli_isolators_error(const char *path, const iso_spec *spec, const char *msg)
{
    int col, line = iso_spec_isolators_line(spec, &col);
    fprintf(stderr, "isotune: %s:%d:%d: isolators: %s\n", path, line, col, msg);
    return EXIT_UNSOLVABLE;
}

static int load(const char *path, iso_spec **specp, iso_model **modelp, int mechanisms)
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
        return cli_exit_code(st);
    }
    if (mechanisms && cli_check_mechanisms(path, spec, model)) {
        iso_spec_destroy(spec);
        iso_model_destroy(model);
        return EXIT_UNSOLVABLE;
    }
    *specp = spec;
    *modelp = model;
    return EXIT_OK;
}

/* ---- Frequencies on the command line --------------------------------- */

const char cli_freq_expects[] =
    "a frequency > 0: Hz (12, \"12 Hz\"), \"700 rpm\", \"40 rad/s\" or a rotor harmonic "
    "(\"1/rev\", \"0.5N/rev\", \"5N/rev\")";

static const char *skip_blank(const char *s)
{
    while (*s == ' ' || *s == '\t') s++;
    return s;
}

int cli_freq_parse(const char *text, cli_freq *f)
{
    const char *s = skip_blank(text);
    char *end;
    double v = 1;
    if (*s != 'N' && *s != '/') {
        errno = 0;
        v = strtod(s, &end);
        if (end == s || errno == ERANGE || !isfinite(v) || !(v > 0)) return -1;
        s = skip_blank(end);
    }
    f->value = v;
    f->unit = CLI_FREQ_HZ;
    if (!*s) return 0;
    static const struct {
        const char *name;
        cli_freq_unit unit;
    } units[] = {{"Hz", CLI_FREQ_HZ},       {"hz", CLI_FREQ_HZ},        {"rpm", CLI_FREQ_RPM},
                 {"rad/s", CLI_FREQ_RAD_S}, {"/rev", CLI_FREQ_PER_REV}, {"N/rev", CLI_FREQ_PER_NREV}};
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
        size_t n = strlen(units[i].name);
        if (!strncmp(s, units[i].name, n) && !*skip_blank(s + n)) {
            f->unit = units[i].unit;
            return 0;
        }
    }
    return -1;
}

double cli_freq_hz(const cli_freq *f, const iso_case *cs)
{
    switch (f->unit) {
    case CLI_FREQ_RPM: return f->value / 60;
    case CLI_FREQ_RAD_S: return f->value / ISO_HZ;
    case CLI_FREQ_PER_REV: return f->value * cs->rotor_omega / ISO_HZ;
    case CLI_FREQ_PER_NREV: return f->value * cs->blades * cs->rotor_omega / ISO_HZ;
    case CLI_FREQ_HZ:
    default: return f->value;
    }
}

int cli_check_freq(const cli_command *cmd, const char *opt, const char *text, double hz)
{
    /* The model is evaluated at omega^2 and divides by it: far outside
     * 1e-9 .. 1e9 Hz its figures lose every digit long before omega^2
     * overflows (1e140 Hz gives "notch" everywhere, 1e-150 Hz nan). */
    if (hz >= CLI_FREQ_MIN_HZ && hz <= CLI_FREQ_MAX_HZ) return 0;
    char what[160];
    if (text && text[0]) snprintf(what, sizeof what, "%s (%.6g Hz)", text, hz);
    else snprintf(what, sizeof what, "%.6g Hz", hz);
    return cli_usage_error(cmd, "%s %s is out of range: frequencies from %g to %g Hz",
                           opt ? opt : "the default frequency", what, CLI_FREQ_MIN_HZ, CLI_FREQ_MAX_HZ);
}

void cli_sweep_hz(double f0, double f1, size_t n, int logsp, double *hz)
{
    for (size_t k = 0; k < n; k++) {
        double t = n > 1 ? (double)k / (double)(n - 1) : 0.0;
        hz[k] = k + 1 == n && n > 1 ? f1 : logsp ? f0 * pow(f1 / f0, t) : f0 + (f1 - f0) * t;
    }
}

double *cli_sweep_omegas(double f0, double f1, size_t n, int logsp)
{
    double *w = malloc((n ? n : 1) * sizeof *w);
    if (!w) return NULL;
    cli_sweep_hz(f0, f1, n, logsp, w);
    for (size_t k = 0; k < n; k++) w[k] *= ISO_HZ;
    return w;
}

/* ---- Atomic output ------------------------------------------------------ */

/* A result file's stdio buffer, as standard output's (main.c): a write
 * system call per 4 KiB, stdio's default for a file, cost 8 ms of a
 * 11 MB sweep on a virtual machine, where a system call is dear. */
#define OUT_BUFSIZE (1 << 16)

/* The temporary files being written, for the signal handlers: a SIGINT or
 * SIGTERM that ends the process (the default action, or the second signal
 * of an optimisation, cli_signals) must not leave ".NAME.XXXXXX" behind.
 * Fixed storage, so the handler only reads it and calls unlink. */
enum { OUT_TMP_MAX = 8, OUT_TMP_PATH = 4096 };
static char g_out_tmp[OUT_TMP_MAX][OUT_TMP_PATH];
static volatile sig_atomic_t g_out_used[OUT_TMP_MAX];

void cli_out_unlink_temps(void)
{
    for (int i = 0; i < OUT_TMP_MAX; i++)
        if (g_out_used[i]) unlink(g_out_tmp[i]);
}

/* Installed for SIGINT and SIGTERM while their action is the default: remove
 * the temporary files, then end by the signal as before. */
static void out_on_signal(int sig)
{
    cli_out_unlink_temps();
    signal(sig, SIG_DFL);
    raise(sig);
}

static int out_tmp_remember(const char *tmp)
{
    static int installed;
    if (!installed) {
        installed = 1;
        int sigs[2] = {SIGINT, SIGTERM};
        for (int k = 0; k < 2; k++) {
            struct sigaction old;
            if (sigaction(sigs[k], NULL, &old) == 0 && old.sa_handler == SIG_DFL &&
                !(old.sa_flags & SA_SIGINFO)) {
                struct sigaction sa;
                memset(&sa, 0, sizeof sa);
                sa.sa_handler = out_on_signal;
                sigemptyset(&sa.sa_mask);
                sigaction(sigs[k], &sa, NULL);
            }
        }
    }
    if (strlen(tmp) >= OUT_TMP_PATH) return -1;
    for (int i = 0; i < OUT_TMP_MAX; i++)
        if (!g_out_used[i]) {
            memcpy(g_out_tmp[i], tmp, strlen(tmp) + 1);
            g_out_used[i] = 1;
            return i;
        }
    return -1;
}

static void out_tmp_forget(cli_out *o)
{
    if (o->tmp_slot >= 0) g_out_used[o->tmp_slot] = 0;
    o->tmp_slot = -1;
}

int cli_out_open(cli_out *o, const char *cmd, const char *path)
{
    o->tmp_slot = -1;
    o->f = stdout;
    o->tmp = NULL;
    o->real = NULL;
    o->path = path;
    if (!path || !strcmp(path, "-")) {
        o->path = NULL;
        return EXIT_OK;
    }
    /* A device, a FIFO or another non-regular file (/dev/null, /dev/stdout)
     * is written in place: it cannot be replaced by a rename. */
    struct stat sb;
    if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode)) {
        if (!(o->f = fopen(path, "w"))) {
            fprintf(stderr, "isotune %s: cannot write %s: %s\n", cmd, path, strerror(errno));
            return EXIT_OUTPUT;
        }
        setvbuf(o->f, NULL, _IOFBF, OUT_BUFSIZE);
        return EXIT_OK;
    }
    /* A symbolic link keeps pointing at the file: its target is replaced. */
    if (lstat(path, &sb) == 0 && S_ISLNK(sb.st_mode)) o->real = realpath(path, NULL);
    const char *target = o->real ? o->real : path;
    /* "<dir>/.<name>.XXXXXX": the same file system, so rename is atomic. */
    const char *slash = strrchr(target, '/');
    size_t dlen = slash ? (size_t)(slash - target) + 1 : 0;
    size_t len = strlen(target) + 16;
    o->tmp = malloc(len);
    if (!o->tmp) {
        fprintf(stderr, "isotune %s: out of memory\n", cmd);
        free(o->real);
        o->real = NULL;
        o->f = NULL;
        return EXIT_OUTPUT;
    }
    snprintf(o->tmp, len, "%.*s.%s.XXXXXX", (int)dlen, target, target + dlen);
    int fd = mkstemp(o->tmp);
    if (fd < 0) {
        fprintf(stderr, "isotune %s: cannot write %s: %s\n", cmd, path, strerror(errno));
        free(o->tmp);
        free(o->real);
        o->tmp = o->real = NULL;
        o->f = NULL;
        return EXIT_OUTPUT;
    }
    o->tmp_slot = out_tmp_remember(o->tmp);
    /* mkstemp makes 0600; an output file gets the usual 0666 & ~umask. */
    mode_t um = umask(0);
    umask(um);
    if (fchmod(fd, 0666 & ~um) != 0 || !(o->f = fdopen(fd, "w"))) {
        fprintf(stderr, "isotune %s: cannot write %s: %s\n", cmd, path, strerror(errno));
        close(fd);
        unlink(o->tmp);
        out_tmp_forget(o);
        free(o->tmp);
        free(o->real);
        o->tmp = o->real = NULL;
        o->f = NULL;
        return EXIT_OUTPUT;
    }
    setvbuf(o->f, NULL, _IOFBF, OUT_BUFSIZE);
    return EXIT_OK;
}

/* Standard output's failure was already reported (cli_finish_stdout then
 * stays quiet). */
static int stdout_reported;

void cli_write_error(const char *cmd, const char *path, int err)
{
    fprintf(stderr, "isotune%s%s: writing %s: %s\n", cmd ? " " : "", cmd ? cmd : "",
            path ? path : "standard output", strerror(err ? err : EIO));
    if (!path) stdout_reported = 1;
}

/* Why the writes to f failed: errno of a last flush that fails again, else
 * hint (errno right after the failed write), else EIO. */
static int stream_errno(FILE *f, int hint)
{
    errno = 0;
    if (fflush(f) != 0 && errno) return errno;
    return hint ? hint : EIO;
}

/* Finish with a known reason: hint is the errno of the failed write, or 0. */
static int out_commit(cli_out *o, const char *cmd, int ok, int hint)
{
    if (!o->f) return EXIT_OUTPUT;
    if (!o->tmp) { /* stdout, or a non-regular file written in place */
        int err = 0;
        errno = 0;
        if (fflush(o->f) != 0) err = errno ? errno : EIO;
        else if (ferror(o->f)) err = stream_errno(o->f, hint);
        if (o->f != stdout) {
            errno = 0;
            if (fclose(o->f) != 0 && !err) err = errno ? errno : EIO;
        }
        o->f = NULL;
        if (err && ok) cli_write_error(cmd, o->path, err);
        return err ? EXIT_OUTPUT : EXIT_OK;
    }
    const char *target = o->real ? o->real : o->path;
    int err = 0;
    errno = 0;
    if (ok) {
        if (fflush(o->f) != 0) err = errno ? errno : EIO;
        else if (ferror(o->f)) err = stream_errno(o->f, hint);
        else if (fsync(fileno(o->f)) != 0) err = errno ? errno : EIO;
    }
    errno = 0;
    if (fclose(o->f) != 0 && ok && !err) err = errno ? errno : EIO;
    o->f = NULL;
    if (ok && !err && rename(o->tmp, target) != 0) err = errno;
    int rc = EXIT_OK;
    if (!ok || err) unlink(o->tmp);
    out_tmp_forget(o); /* after the rename or the unlink: no window without either */
    if (!ok || err) {
        if (ok) {
            cli_write_error(cmd, o->path, err);
            rc = EXIT_OUTPUT;
        }
    } else {
        /* The rename itself is durable once the directory is synced. */
        const char *slash = strrchr(target, '/');
        char dir[4096];
        snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - target) + 1 : 1, slash ? target : ".");
        int dfd = open(dir, O_RDONLY);
        if (dfd >= 0) {
            (void)fsync(dfd);
            close(dfd);
        }
    }
    free(o->tmp);
    free(o->real);
    o->tmp = o->real = NULL;
    return rc;
}

int cli_out_commit(cli_out *o, const char *cmd, int ok)
{
    int hint = o->f && ferror(o->f) ? errno : 0;
    return out_commit(o, cmd, ok, hint);
}

int cli_out_finish(cli_out *o, const char *cmd, iso_status st)
{
    int hint = errno; /* of the write that failed, when st is ISO_ERR_IO */
    if (st == ISO_OK) return out_commit(o, cmd, 1, 0);
    if (st == ISO_ERR_IO && o->f) {
        /* A write failed: say why, as a failed flush would. */
        int err = stream_errno(o->f, ferror(o->f) ? hint : 0);
        cli_write_error(cmd, o->path, err);
        out_commit(o, cmd, 0, 0);
        return EXIT_OUTPUT;
    }
    fprintf(stderr, "isotune %s: cannot write %s: %s\n", cmd, o->path ? o->path : "the report",
            st == ISO_ERR_NOMEM ? "out of memory" : iso_status_string(st));
    out_commit(o, cmd, 0, 0);
    return cli_output_exit(st);
}

int cli_flush_stdout(const char *cmd)
{
    errno = 0;
    if (fflush(stdout) == 0 && !ferror(stdout)) return EXIT_OK;
    if (!stdout_reported) cli_write_error(cmd, NULL, errno);
    return EXIT_OUTPUT;
}

int cli_finish_stdout(int rc)
{
    int err = 0;
    errno = 0;
    if (fflush(stdout) != 0) err = errno ? errno : EIO;
    else if (ferror(stdout)) err = EIO;
    errno = 0;
    if (fclose(stdout) != 0 && !err) err = errno ? errno : EIO;
    if (err && !stdout_reported) cli_write_error(NULL, NULL, err);
    if (err && rc == EXIT_OK) rc = EXIT_OUTPUT;
    return rc;
}

iso_problem *cli_problem_setup(const char *cmd, const char *path, const iso_spec *spec, int *rc)
{
    iso_problem *p = iso_problem_create();
    iso_status st = p ? iso_problem_setup(p, spec) : ISO_ERR_NOMEM;
    if (st == ISO_OK) return p;
    /* The library names the spec's file in some messages ("case01.yaml: the
     * spec has no design: section"): the path is printed once. */
    const char *m = p ? iso_problem_message(p) : "out of memory";
    size_t pl = strlen(path);
    if (!strncmp(m, path, pl) && m[pl] == ':' && m[pl + 1] == ' ') m += pl + 2;
    fprintf(stderr, "isotune %s: %s: %s\n", cmd, path, m);
    *rc = cli_exit_code(st);
    iso_problem_destroy(p);
    return NULL;
}
