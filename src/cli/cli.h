/* The isotune command: what its commands share (src/cli/util.c). Each
 * command lives in its own cmd_*.c; main.c only dispatches. */
#ifndef ISO_CLI_H
#define ISO_CLI_H

#include "isotune.h"

#include <stdio.h>


/* Exit codes (docs/exit-codes.md, `isotune --help`). */
enum {
    EXIT_OK = 0,
    EXIT_USAGE = 1,      /* bad command line */
    EXIT_INPUT = 2,      /* the spec cannot be read or is invalid */
    EXIT_UNSOLVABLE = 3, /* the model cannot be solved (singular, mechanism, LAPACK) */
    EXIT_OUTPUT = 4,     /* output could not be written, or out of memory */
    EXIT_INFEASIBLE = 5, /* optimize: no feasible point found */
    EXIT_FAILED = 6,     /* optimize: the optimizer failed */
    EXIT_SOME_FAILED = 7, /* batch: some cases failed (the others are done) */
    EXIT_NOT_PROVEN = 8,  /* optimize: feasible, not proven optimal (result written) */
    EXIT_UNSUPPORTED = 9, /* the requested method does not apply to this model, or is not available */
    EXIT_PUBLISHED_DIFFERS = 10, /* solve: a published: figure is not reproduced (the report is written) */
    EXIT_RESONANCE_UNSTABLE = 11, /* resonance: unstable in the operating range (the report is written) */
    EXIT_TRAVEL_EXCEEDS = 12, /* optimize: optimal or feasible, but a travel figure by time integration exceeds its limit */
    EXIT_SIGNAL = 128     /* stopped by signal S, exit 128 + S (130 SIGINT, 143 SIGTERM) */
};

/* The exit-code table of the usage text and README. */
extern const char cli_exit_help[];

/* Exit code of a library status that stopped a command (reading, building,
 * solving, setting up). */
int cli_exit_code(iso_status st);
/* Exit code of a status returned while writing a report or an output file:
 * 0 for ISO_OK, else EXIT_OUTPUT. */
int cli_output_exit(iso_status st);
/* Exit code of an optimizer outcome; for ISO_OPT_FEASIBLE prints a warning
 * line on stderr ("stopped without a convergence proof"). */
int cli_outcome_exit(iso_opt_outcome outcome, const char *reason);
/* After a report: EXIT_PUBLISHED_DIFFERS (with a line on stderr naming how
 * many and the first) when a figure of the spec's published: list is not
 * reproduced; model is NULL for a bench spec. 0 otherwise (also when none
 * is listed). A figure that cannot be evaluated counts as not reproduced. */
int cli_published_exit(const char *cmd, const iso_spec *spec, const iso_model *model);

/* ---- The one option parser -------------------------------------------- */

typedef enum {
    CLI_FLAG,   /* int *: set to 1 */
    CLI_STRING, /* const char **: the argument */
    CLI_CHOICE, /* const char **: one of `choices` (NULL-terminated) */
    CLI_DOUBLE, /* double *: finite, lo <= v <= hi (lo_open: lo < v) */
    CLI_INT     /* long *: an integer, lo <= v <= hi */
} cli_opt_kind;

typedef struct {
    const char *name; /* "--from", "-o" */
    cli_opt_kind kind;
    void *dest;
    double lo, hi;
    int lo_open;
    const char *const *choices;
    const char *expects; /* for messages: "a frequency in Hz > 0" */
} cli_opt;

/* A command's command line: its name (for messages), its options (n), its
 * usage synopsis ("SPEC --from HZ ..."), its one-line description, and
 * how many positional arguments it takes (npos_min..npos_max). */
typedef struct {
    const char *name;
    const char *synopsis;
    const char *description;
    const cli_opt *opts;
    size_t n_opts;
    int npos_min, npos_max;
} cli_command;

/* Parse argv (the arguments after the command name). Positional arguments go
 * to pos[] (npos_max entries, unused ones NULL). Returns -1 after printing the
 * command's help for --help/-h (exit 0), EXIT_USAGE after printing why on
 * stderr, else 0. "--" ends the options. */
int cli_parse(const cli_command *cmd, int argc, char **argv, const char **pos);
/* Print "isotune NAME: " and the message on stderr; returns EXIT_USAGE. */
int cli_usage_error(const cli_command *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void cli_print_help(const cli_command *cmd, FILE *f);

/* ---- Input ------------------------------------------------------------- */

/* Load spec + build model (a bench spec has no model: *model NULL); on
 * failure print the message to stderr and return the exit code (0 on
 * success). */
int cli_load(const char *path, iso_spec **spec, iso_model **model);
/* 1 when a and b name one existing file (device and inode: symlinks and hard
 * links too). */
int cli_same_file(const char *a, const char *b);
/* The same without the mechanism check (transient: its z/pitch model has
 * no in-plane members, so an in-plane mechanism of the full model is not
 * one of the run's); cli_check_mechanisms makes it for the full model:
 * EXIT_UNSOLVABLE with the message at the spec's isolators, else 0. */
int cli_load_unchecked(const char *path, iso_spec **spec, iso_model **model);
int cli_check_mechanisms(const char *path, const iso_spec *spec, const iso_model *model);
/* A model that cannot be solved (a mechanism, modes spread too wide, M not
 * positive definite) is a property of the isolators: msg on stderr at the
 * spec's isolators list, "isotune: PATH:LINE:COL: isolators: msg".
 * Returns EXIT_UNSOLVABLE. */
int cli_isolators_error(const char *path, const iso_spec *spec, const char *msg);

/* The design problem of a loaded spec, set up (and its start evaluated).
 * On failure prints "isotune CMD: PATH: why" on stderr, sets *rc to the exit
 * code and returns NULL. */
iso_problem *cli_problem_setup(const char *cmd, const char *path, const iso_spec *spec, int *rc);

/* A frequency option: a number and its unit, "1/rev" and "5N/rev" being
 * the rotor's harmonics (known once the spec is loaded). */
typedef enum { CLI_FREQ_HZ, CLI_FREQ_RPM, CLI_FREQ_RAD_S, CLI_FREQ_PER_REV, CLI_FREQ_PER_NREV } cli_freq_unit;
typedef struct {
    double value; /* > 0, finite */
    cli_freq_unit unit;
} cli_freq;
/* What a frequency option expects, for messages. */
extern const char cli_freq_expects[];
/* Parse "12", "12 Hz", "700 rpm", "40 rad/s", "1/rev", "0.5/rev", "N/rev",
 * "5N/rev", "0.5 N/rev". Returns 0, or -1 when malformed (no message). */
int cli_freq_parse(const char *text, cli_freq *f);
/* The frequency in Hz for the case's rotor (rotor_omega, blades). */
double cli_freq_hz(const cli_freq *f, const iso_case *cs);
/* The frequencies a command evaluates (docs/output.md). */
#define CLI_FREQ_MIN_HZ 1e-9
#define CLI_FREQ_MAX_HZ 1e9
/* hz (given as text by option opt, NULL: a default) is within
 * CLI_FREQ_MIN_HZ .. CLI_FREQ_MAX_HZ; else prints why, blaming the option,
 * and returns EXIT_USAGE. 0 if fine. */
int cli_check_freq(const cli_command *cmd, const char *opt, const char *text, double hz);

/* The n frequencies (Hz) of a sweep from f0 to f1 (linear, or geometric
 * with logsp), the last exactly f1: sweep's and transmissibility's
 * frequency column. cli_sweep_omegas: the same as rad/s (malloc'd; NULL
 * when out of memory). */
void cli_sweep_hz(double f0, double f1, size_t n, int logsp, double *hz);
double *cli_sweep_omegas(double f0, double f1, size_t n, int logsp);

/* ---- Output: stdout, or a file written atomically ---------------------- */

typedef struct {
    FILE *f;
    char *tmp;        /* temporary path (NULL: stdout or a non-regular file) */
    char *real;       /* path resolved when it is a symbolic link, else NULL */
    const char *path; /* final path */
    int tmp_slot;     /* its entry in the signal handler's list, or -1 */
} cli_out;

/* Remove every temporary output file still open (async-signal-safe: the
 * handlers call it before the process ends on a signal). */
void cli_out_unlink_temps(void);

/* Open path for writing (NULL or "-": stdout). A file is written to a
 * temporary file in the same directory and renamed over path by
 * cli_out_commit, so no partial file ever appears under path (a device or
 * FIFO such as /dev/null is written in place). Returns 0 or EXIT_OUTPUT
 * (message printed). */
int cli_out_open(cli_out *o, const char *cmd, const char *path);
/* Finish: ok != 0 flushes, fsyncs and renames the file into place (stdout:
 * flushes); ok == 0, or any failure, removes the temporary file. Returns 0,
 * or EXIT_OUTPUT with a message. */
int cli_out_commit(cli_out *o, const char *cmd, int ok);

/* Finish a report that returned st: commit on ISO_OK, else say why on
 * stderr ("isotune CMD: writing PATH: No space left on device", "out of
 * memory") and remove the temporary file. Returns 0 or EXIT_OUTPUT. */
int cli_out_finish(cli_out *o, const char *cmd, iso_status st);

/* "isotune CMD: writing PATH: strerror(err)" on stderr (path NULL: standard
 * output; cmd NULL: "isotune: ..."). */
void cli_write_error(const char *cmd, const char *path, int err);

/* Flush standard output now (a command that printed to it directly);
 * a failure is reported with its reason. Returns 0 or EXIT_OUTPUT. */
int cli_flush_stdout(const char *cmd);

/* The end of every command (main): flush and close standard output; a
 * failure not yet reported is, with its reason. Returns rc, or EXIT_OUTPUT
 * for a failure when rc was 0. */
int cli_finish_stdout(int rc);

/* ---- Commands ---------------------------------------------------------- */

int cmd_solve(int argc, char **argv);
int cmd_modes(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_tr(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_optimize(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_pareto(int argc, char **argv); extern const cli_command cli_pareto_cmd; /* cmd_pareto.c */
int cmd_transient(int argc, char **argv);
int cmd_damping(int argc, char **argv);
extern const cli_command cli_transient_cmd, cli_damping_cmd;
int cmd_resonance(int argc, char **argv);
/* What `isotune resonance` refuses in a spec before it computes (shared
 * with check, so that both say the same): no rotor.blade, fewer than 3
 * blades. 0 or EXIT_INPUT, the message printed. */
int cli_resonance_inputs(const char *path, const iso_spec *spec);
/* The analyser of spec's model with settings s (NULL: the defaults), set
 * up as `isotune resonance` does; 0 with *out (iso_resonance_destroy it),
 * else the exit code, the message printed. */
int cli_resonance_setup(const char *path, const iso_spec *spec, const iso_model *model,
                        const iso_resonance_settings *s, iso_resonance **out);
extern const cli_command cli_resonance_cmd;
int cmd_batch(int argc, char **argv);
int cmd_collect(int argc, char **argv);
int cmd_plot(int argc, char **argv); extern const cli_command cli_plot_cmd; /* cmd_plot.c */
int cmd_new(int argc, char **argv); extern const cli_command cli_new_cmd; /* cmd_new.c */

extern const cli_command cli_solve_cmd, cli_modes_cmd, cli_sweep_cmd, cli_tr_cmd, cli_check_cmd,
    cli_optimize_cmd, cli_bench_cmd, cli_batch_cmd, cli_collect_cmd;

#endif
