/* The isotune command: shared pieces of its subcommands. */
#ifndef ISO_CLI_H
#define ISO_CLI_H

#include "isotune.h"

#include <stdio.h>

/* Exit codes (documented in README, "Exit codes"). */
enum {
    EXIT_OK = 0,
    EXIT_USAGE = 1,     /* bad command line */
    EXIT_INPUT = 2,     /* the spec cannot be read or is invalid */
    EXIT_UNSOLVABLE = 3,/* the model cannot be solved (singular, mechanism, LAPACK) */
    EXIT_OUTPUT = 4     /* output could not be written, or out of memory */
};

/* Map a library status to an exit code. */
int cli_exit_code(iso_status st);

/* Load spec + build model; on failure print the message to stderr and return
 * the exit code (0 on success). */
int cli_load(const char *path, iso_spec **spec, iso_model **model);

/* Fast, locale-free "%.9g"-like formatting of a finite double into buf
 * (at least 32 bytes); returns the length. */
int cli_fmt_double(char *buf, double v);

int cli_bench(int argc, char **argv);
int cli_transmissibility(int argc, char **argv);
int cli_optimize(int argc, char **argv);
/* solve on a bench spec */
int cli_report_bench(const iso_spec *spec, int json);
/* Published figures: text to out and/or entries appended to a json-c array
 * (either may be NULL); returns how many do not hold. */
struct json_object;
int cli_published(const iso_spec *spec, const iso_model *model, FILE *out, struct json_object *arr);

#endif
