/* isotune: command-line front end over libisotune. main only dispatches;
 * each command is in its own cmd_*.c, the shared parts in util.c. */
#include "cli.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

static const struct {
    const char *name, *alias;
    const cli_command *cmd;
    int (*run)(int argc, char **argv);
} commands[] = {
    {"solve", NULL, &cli_solve_cmd, cmd_solve},
    {"modes", NULL, &cli_modes_cmd, cmd_modes},
    {"sweep", NULL, &cli_sweep_cmd, cmd_sweep},
    {"transmissibility", "tr", &cli_tr_cmd, cmd_tr},
    {"optimize", NULL, &cli_optimize_cmd, cmd_optimize},
    {"pareto", NULL, &cli_pareto_cmd, cmd_pareto},
    {"bench", NULL, &cli_bench_cmd, cmd_bench},
    {"transient", NULL, &cli_transient_cmd, cmd_transient},
    {"damping", NULL, &cli_damping_cmd, cmd_damping},
    {"resonance", NULL, &cli_resonance_cmd, cmd_resonance},
    {"check", NULL, &cli_check_cmd, cmd_check},
    {"batch", NULL, &cli_batch_cmd, cmd_batch},
    {"collect", NULL, &cli_collect_cmd, cmd_collect},
    {"plot", NULL, &cli_plot_cmd, cmd_plot},
    {"new", NULL, &cli_new_cmd, cmd_new},
};
#define N_COMMANDS (sizeof commands / sizeof commands[0])

static void usage(FILE *f)
{
    fprintf(f, "usage: isotune <command> [options]   (isotune <command> --help for one command)\n\ncommands:\n");
    for (size_t i = 0; i < N_COMMANDS; i++) {
        const cli_command *c = commands[i].cmd;
        fprintf(f, "  %s %s\n      %s\n", c->name, c->synopsis, c->description);
    }
    fprintf(f, "  version\n      print the version\n\n"
               "An option's value follows it (--points 500, -j 2) or is attached (--points=500, -j2).\n\n%s",
            cli_exit_help);
}

static int run(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return EXIT_USAGE;
    }
    const char *cmd = argv[1];
    for (size_t i = 0; i < N_COMMANDS; i++)
        if (!strcmp(cmd, commands[i].name) || (commands[i].alias && !strcmp(cmd, commands[i].alias)))
            return commands[i].run(argc - 2, argv + 2);
    if (!strcmp(cmd, "version") || !strcmp(cmd, "--version")) {
        if (argc > 2 && (!strcmp(argv[2], "--help") || !strcmp(argv[2], "-h"))) {
            usage(stdout);
            return EXIT_OK;
        }
        if (argc > 2) {
            fprintf(stderr, "isotune version: unexpected argument '%s'\n", argv[2]);
            return EXIT_USAGE;
        }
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

/* Every command's output ends here: a write error on standard output (a
 * full disk, a closed pipe) exits 4 with its reason, whatever printed it. */
int main(int argc, char **argv)
{
    /* Fully buffered in 64 KiB when not a terminal: fewer writes, and a
     * report that fits fails at the final flush, where errno says why. */
    static char obuf[1 << 16];
    if (!isatty(STDOUT_FILENO)) setvbuf(stdout, obuf, _IOFBF, sizeof obuf);
    return cli_finish_stdout(run(argc, argv));
}
