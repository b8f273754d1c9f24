/* MPI for the commands that spread tasks (batch, pareto), behind a small
 * interface so the rest of the CLI compiles without MPI headers. Built with
 * MPI when meson finds Open MPI (option `mpi`, ISOTUNE_HAVE_MPI); otherwise
 * every function is a stub and the size is 1.
 *
 * MPI is loaded and started only when the process was launched by mpirun or srun (the
 * launcher's environment variables are set): a plain `isotune batch` never
 * touches MPI, and a singleton behaves as without it. */
#ifndef ISO_CLI_MPI_H
#define ISO_CLI_MPI_H

#include <stddef.h>

/* Start MPI when launched by mpirun/srun (idempotent). MPI_Finalize runs at
 * exit (atexit) on every rank. Every rank runs the whole command (SPMD):
 * cli_pool_run spreads the tasks and gives every rank the same exit codes
 * back; on ranks > 0 stdout goes to /dev/null, so only rank 0's output is
 * seen (stderr stays, for errors). Returns 0, or -1 when MPI_Init failed
 * (message printed; the command then runs without MPI). Open MPI is loaded
 * (dlopen libmpi.so.40) only then; when it cannot be, the process prints why
 * and exits with 1. */
int cli_mpi_init(void);
/* This rank (0 without MPI) and the number of ranks (1 without MPI). */
int cli_mpi_rank(void);
int cli_mpi_size(void);
/* 1 when built with MPI support. */
int cli_mpi_built(void);

/* Messages of the pool's dispatch: two longs per message, a tag. */
enum { CLI_MPI_READY = 1, CLI_MPI_TASK = 2, CLI_MPI_STOP = 3, CLI_MPI_RESULT = 4 };
void cli_mpi_send(int dst, int tag, long a, long b);
/* Non-blocking: 1 and the message (source, tag, a, b) when one is waiting
 * (from any rank), else 0. */
int cli_mpi_poll(int *src, int *tag, long *a, long *b);
/* Rank 0's list of n values to every rank: on rank 0 *n and v are input; on
 * the others *n is set and v (malloc'd, caller frees) returned. NULL when out
 * of memory. Collective. */
long *cli_mpi_bcast_list(long *v, size_t *n);
/* Rank 0's exit codes rc[0..n-1] and *sig to every rank. Collective. */
void cli_mpi_bcast_results(int *rc, size_t n, int *sig);
/* End the job now: MPI_Abort with code (every rank). */
void cli_mpi_abort(int code);
/* At exit, MPI_Abort(code) instead of MPI_Finalize: another rank is still
 * in a task that was given up, and cannot finalize with us. */
void cli_mpi_abort_at_exit(int code);

#endif
