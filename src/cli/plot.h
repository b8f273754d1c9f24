/* Figures (--plot FILE.svg on solve, sweep, transmissibility, pareto,
 * transient and batch; `isotune plot RESULT.json`), drawn by gnuplot
 * (docs/plots.md). Every figure is made from the JSON result the command
 * prints (the --plot hooks render it in memory, and add what the figure needs
 * that the JSON lacks: the harmonics of a sweep, the effectivity curve of a
 * solve). Beside FILE.svg go FILE.gp, the gnuplot script, and FILE.dat, its
 * data, so that `gnuplot FILE.gp` draws the same figure again after the user
 * restyles it. The library never runs a program; this is the CLI layer. */
#ifndef ISO_CLI_PLOT_H
#define ISO_CLI_PLOT_H

#include "cli.h"

#include <json-c/json.h>

/* A --plot path: .svg, .png or .pdf (case-insensitive). 0 when it is one of
 * them, else prints why and returns EXIT_USAGE. Called before any work. */
int cli_plot_check(const cli_command *cmd, const char *path);
/* cli_plot_check, and none of the figure's files (FILE, FILE.gp, FILE.dat)
 * is the command's input (input may be NULL or "-"): the figure would
 * destroy the spec or result it is drawn from. */
int cli_plot_check_input(const cli_command *cmd, const char *path, const char *input);

/* Draw the figure of a command's JSON result res (kind detected from its
 * keys, or its "command" member) into path, in units (lengths in in or mm,
 * forces in lb or N). Writes path's .gp and .dat first (atomically), then
 * runs gnuplot, whose figure is renamed into place. Returns 0; EXIT_INPUT
 * when res is no result it can draw; EXIT_OUTPUT when a file cannot be
 * written, gnuplot is missing ("gnuplot not found (apt-get install
 * gnuplot-nox)") or fails, or out of memory. Messages name cmd. */
int cli_plot_json(const char *cmd, const char *path, json_object *res, iso_unit_system units);

/* Add to res what the effectivity figure needs from the spec: "harmonics_hz"
 * (label -> Hz) if res has none and, with want_sweep and a model, "sweep"
 * ({"frequency_hz": [...], "effectivity": {dir: [...]}}, 0.1 to 5 N/rev, log
 * spaced, by the library's sweep). Returns 0 or an exit code (message
 * printed). */
int cli_plot_add_spec(const char *cmd, json_object *res, const iso_spec *spec, const iso_model *model,
                      int want_sweep);

/* The --plot hooks: each renders the command's JSON report in memory and
 * draws it (cli_plot_json). Return 0 or an exit code (message printed). */
int cli_plot_solve(const char *path, const iso_spec *spec, const iso_model *model, const iso_solution *sol);
int cli_plot_sweep(const char *path, const iso_spec *spec, iso_method method, size_t n, const double *omega,
                   const double *E, const int excited[ISO_NDIR]);
int cli_plot_tr(const char *path, const iso_spec *spec, const char *element, const iso_tr_result *r, size_t n,
                const double *omega, const double *tr);
int cli_plot_pareto(const char *path, const iso_spec *spec, iso_pareto *pa);
int cli_plot_transient(const char *path, const iso_spec *spec, const iso_model *model,
                       const iso_transient_settings *s, const iso_transient_result *r, double allowed_travel_m);
/* batch: rows is the JSON array of the summary rows (`isotune collect
 * --json`); taken over (released here). Units: the first case's spec's. */
int cli_plot_batch(const char *path, json_object *rows);

#endif
