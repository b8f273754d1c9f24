/* SIGINT and SIGTERM for the commands that can stop cleanly (optimize,
 * pareto, the workers of their -j pools).
 *
 * The library installs no handler; it only asks (iso_opt_settings.interrupt)
 * whether to stop. These handlers set that flag:
 *   - CLI_SIG_TOP (a command in the main process): the first signal sets the
 *     flag, the run stops at its next check and the command prints the best
 *     point so far with status "interrupted" and exits 128 + N (130 SIGINT,
 *     143 SIGTERM); a second signal exits at once with 128 + N (_exit: no
 *     output, no --out).
 *   - CLI_SIG_TASK (a pool worker whose result is worth keeping: a Pareto
 *     chain, a multistart start): every signal only sets the flag; the pool's
 *     parent escalates to SIGKILL on the user's second signal.
 * Inside a pool task, CLI_SIG_TOP installs nothing: a batch case dies by the
 * signal and is computed again when the batch resumes. In a rank's
 * in-process task (a batch case on a rank > 0 under MPI) it is CLI_SIG_TASK
 * instead: the case stops at its next check and is computed again. */
#ifndef ISO_CLI_SIGNALS_H
#define ISO_CLI_SIGNALS_H

enum { CLI_SIG_TOP = 0, CLI_SIG_TASK = 1 };

/* Install the handlers (saving the old ones); 1 if installed. */
int cli_signals_begin(int mode);
/* Restore what cli_signals_begin saved (no-op if it installed nothing). */
void cli_signals_end(void);
/* The first signal received since cli_signals_begin, or 0. */
int cli_signal_pending(void);
/* Note a stop signal that arrived elsewhere (a pool run's own handler), so
 * that the next one exits at once. */
void cli_signal_note(int sig);
/* For iso_opt_settings.interrupt: nonzero once a signal arrived. */
int cli_signals_interrupt(void *ctx);

#endif
