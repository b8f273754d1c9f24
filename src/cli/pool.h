/* A pool of worker processes for the commands that run many independent
 * tasks (batch cases, Pareto chains).
 *
 * Why processes and not threads: MUMPS inside Ipopt 3.11 is not thread-safe,
 * and a task that crashes or hangs must not take the others with it. Each
 * task runs in a child made by fork(2), so it sees everything the parent had
 * set up (loaded specs, problems) without serialising it; it reports back by
 * the files it writes and by its exit code.
 *
 * Dispatch is dynamic: a free slot takes the next task in index order, so a
 * global-algorithm case that costs 100x a solve does not hold back the rest.
 * What a task computes must not depend on which worker ran it or when: that
 * is what makes -j 1 and -j N give identical results.
 *
 * Under MPI (opts.mpi set, and launched by mpirun/srun with more than one
 * rank; the first such cli_pool_run calls cli_mpi_init, so a command needs
 * no MPI code of its own; see mpi.h) the
 * tasks are spread over the ranks too: rank 0 hands them out one at a time
 * (dynamic, as above) to its own `jobs` forked children and to every other
 * rank. A rank > 0 runs its tasks in-process: Open MPI does not support
 * fork() under every transport (a child shares the parent's registered
 * memory with InfiniBand/UCX), so a rank forks only when a time limit must
 * be enforced (timeout_s > 0: an in-process task cannot be stopped). Rank 0
 * keeps forking its local children because it must go on dispatching while
 * a task runs; they never call MPI and end with _exit. What a task leaves
 * must then be files on a file system that every rank sees, and its exit
 * code (sent to rank 0). Every rank runs the whole command (SPMD, see
 * mpi.h) and calls cli_pool_run with the same n: a rank > 0 serves tasks
 * until rank 0's run is over, then returns with every task's exit code and
 * the stop signal as rank 0 has them (the done callback runs on rank 0
 * only), so the command goes on alike on every rank and may use the pool
 * again. A run inside a task (pareto's chains in a batch case) is local. */
#ifndef ISO_CLI_POOL_H
#define ISO_CLI_POOL_H

#include <stddef.h>

/* Runs in the child for task `task` (0-based). Returns the task's exit code
 * (0..125). The child exits with it; anything it printed is its own. */
typedef int (*cli_task_fn)(size_t task, void *user);

/* Called in the parent after each task ends (may be NULL). */
typedef void (*cli_task_done_fn)(size_t task, int rc, size_t n_done, size_t n_total, void *user);

/* Exit codes a task can get without returning one itself. */
enum {
    CLI_TASK_NOT_RUN = -1,   /* never started (stopped by a signal first) */
    CLI_TASK_KILLED = -2,    /* killed by a signal, or stopped by ours */
    CLI_TASK_TIMEOUT = -3,   /* ran past timeout_s and was killed */
    CLI_TASK_FORK_FAILED = -4
};

typedef struct {
    int jobs;           /* worker processes at once, >= 1; 0 runs in-process (debugging) */
    double timeout_s;   /* per task; 0 = none */
    cli_task_done_fn done;
    void *done_user;
    /* 1: spread the tasks over the MPI ranks when launched by mpirun/srun.
     * Only for tasks that report through files every rank sees and their
     * exit code (not through pipes or memory shared with the parent). */
    int mpi;
} cli_pool_opts;

/* Run tasks 0..n-1 (under MPI on rank 0; see above). rc (n entries) receives each task's exit code or one of
 * the CLI_TASK_* values. SIGINT and SIGTERM during the run stop it: no new
 * task starts, the running ones are sent SIGTERM and reaped, and their rc is
 * CLI_TASK_KILLED; a second signal sends SIGKILL at once. Under MPI the
 * first signal waits for the tasks in flight on other ranks; a second gives
 * them up (CLI_TASK_KILLED), and the job then ends at rank 0's exit
 * (MPI_Abort with 128 + the signal). Returns 0 when the
 * run finished, or the signal number that stopped it. */
int cli_pool_run(size_t n, cli_task_fn fn, void *user, const cli_pool_opts *opts, int *rc);

/* 1 after cli_pool_run was stopped by a signal (for messages). */
int cli_pool_interrupted(void);
/* During cli_pool_run (in a done callback): the signal that is stopping
 * the run, or 0. */
int cli_pool_stopping(void);
/* 1 inside a task (a forked worker, or a rank's in-process task). */
int cli_pool_in_task(void);
/* 1 inside a rank's in-process task (a rank > 0 under MPI, no time limit). */
int cli_pool_in_rank_task(void);
/* On a rank > 0: the first stop signal it received while serving, or 0. */
int cli_pool_worker_signal(void);
/* Stop signals the last (or current) cli_pool_run received: 2 or more means
 * the user asked twice (the children got SIGKILL). */
int cli_pool_signals(void);
/* A task returning 128 + SIGINT / SIGTERM (it stopped on the signal) makes its
 * child die by that signal: the parent records it as CLI_TASK_KILLED. */

#endif
