/* Worker processes for batch cases and Pareto chains (see pool.h). */
#include "pool.h"

#include "mpi.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static volatile sig_atomic_t g_signal;  /* the first stopping signal */
static volatile sig_atomic_t g_count;   /* how many arrived */
static int g_interrupted;
/* Inside a task (a forked child, or a rank's in-process task): a pool run
 * there (pareto's chains inside a batch case) is local, never MPI.
 * 2: a rank's in-process task (mpi_serve). */
static int g_in_task;
/* The stop signal a rank > 0 received while serving (0: none). */
static volatile sig_atomic_t g_worker_sig;

static void on_signal(int sig)
{
    if (!g_signal) g_signal = sig;
    g_count++;
}

int cli_pool_interrupted(void) { return g_interrupted; }
int cli_pool_stopping(void) { return g_signal; }
int cli_pool_in_task(void) { return g_in_task != 0; }
int cli_pool_in_rank_task(void) { return g_in_task == 2; }
int cli_pool_worker_signal(void) { return g_worker_sig; }
int cli_pool_signals(void) { return g_count; }

/* A child's end: its task's exit code, or, for a task that stopped on our
 * SIGTERM/SIGINT and returned 128 + N (a command run as the task: pareto in
 * a batch case), death by that signal, so that the parent sees a task
 * killed by the stop (not a failure to record). */
static void child_exit(int r)
{
    fflush(NULL);
    if (r == 128 + SIGINT || r == 128 + SIGTERM) {
        signal(r - 128, SIG_DFL);
        raise(r - 128);
    }
    _exit(r < 0 || r > 125 ? 125 : r);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct {
    pid_t pid;
    size_t task;
    double start;
    int term_sent;
} slot;

static int decode(int status, int timed_out)
{
    if (timed_out) return CLI_TASK_TIMEOUT;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return CLI_TASK_KILLED;
}


/* One task in a child of its own, waited for with the time limit: what a
 * rank > 0 does when a time limit must be enforced (an in-process task
 * cannot be stopped). */
static int run_forked(size_t task, cli_task_fn fn, void *user, double timeout_s)
{
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) return CLI_TASK_FORK_FAILED;
    if (pid == 0) {
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        g_in_task = 1;
        child_exit(fn(task, user));
    }
    double t0 = now_s();
    int timed_out = 0;
    for (;;) {
        int status;
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid) return decode(status, timed_out);
        if (w < 0 && errno != EINTR) return CLI_TASK_KILLED;
        if (!timed_out && timeout_s > 0 && now_s() - t0 > timeout_s) {
            kill(pid, SIGKILL);
            timed_out = 1;
        }
        struct timespec nap = {0, 1000000};
        nanosleep(&nap, NULL);
    }
}

/* A rank > 0 under MPI: ask rank 0 for tasks until it says stop, run each
 * (in-process, or forked when there is a time limit), report its exit code. */
static void on_worker_signal(int sig)
{
    /* The first signal is noted: the task in process stops at its next
     * check if its command can (signals.c), else finishes, and rank 0
     * stops handing out work (mpirun forwards the signal to every rank); a
     * second one ends the rank at once. */
    if (!g_worker_sig) g_worker_sig = sig;
    if (g_count++) {
        signal(sig, SIG_DFL);
        raise(sig);
    }
}

static void mpi_serve(cli_task_fn fn, void *user, const cli_pool_opts *opts)
{
    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_worker_signal;
    sigemptyset(&sa.sa_mask);
    g_count = 0;
    g_worker_sig = 0;
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    cli_mpi_send(0, CLI_MPI_READY, 0, 0);
    for (;;) {
        int src, tag;
        long a, b;
        /* Poll with a nap: a blocking MPI_Recv busy-waits in Open MPI and
         * would take a core from the ranks that compute. */
        while (!cli_mpi_poll(&src, &tag, &a, &b)) {
            struct timespec nap = {0, 1000000};
            nanosleep(&nap, NULL);
        }
        if (tag == CLI_MPI_STOP) break;
        if (tag != CLI_MPI_TASK) continue;
        g_in_task = opts->timeout_s > 0 ? 1 : 2;
        int r = opts->timeout_s > 0 ? run_forked((size_t)a, fn, user, opts->timeout_s) : fn((size_t)a, user);
        g_in_task = 0;
        fflush(NULL);
        cli_mpi_send(0, CLI_MPI_RESULT, a, r);
    }
    fflush(NULL);
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
}

int cli_pool_run(size_t n, cli_task_fn fn, void *user, const cli_pool_opts *opts, int *rc)
{
    cli_pool_opts def = {1, 0, NULL, NULL, 0};
    if (!opts) opts = &def;
    /* Under mpirun, the first run starts MPI (a no-op otherwise): every
     * rank of an SPMD command gets here at the same point, so a command
     * that uses the pool (pareto) needs no MPI code of its own. */
    int use_mpi = opts->mpi && !g_in_task;
    if (use_mpi) cli_mpi_init();
    int nranks = use_mpi ? cli_mpi_size() : 1;
    for (size_t i = 0; i < n; i++) rc[i] = CLI_TASK_NOT_RUN;
    if (nranks > 1 && cli_mpi_rank() != 0) {
        /* Serve, then learn every task's exit code and the stop from rank 0,
         * so that this rank goes on as rank 0 does. */
        mpi_serve(fn, user, opts);
        int sig = 0;
        cli_mpi_bcast_results(rc, n, &sig);
        g_interrupted = sig != 0;
        return sig;
    }
    g_signal = 0;
    g_count = 0;
    g_interrupted = 0;

    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);

    size_t done = 0;
    if (opts->jobs <= 0 && nranks == 1) {
        /* In-process: no isolation, for debugging. */
        /* Restored, not cleared: this run may itself be inside a task. */
        int outer = g_in_task;
        for (size_t t = 0; t < n && !g_signal; t++) {
            g_in_task = 1;
            rc[t] = fn(t, user);
            g_in_task = outer;
            done++;
            if (opts->done) opts->done(t, rc[t], done, n, opts->done_user);
        }
    } else {
        /* Local slots (forked children) and, under MPI, one slot per rank
         * > 0 (remote[r]: its task + 1, 0 when idle, -1 before it is ready). */
        size_t jobs = opts->jobs > 0 ? (size_t)opts->jobs : 1, next = 0, running = 0, remote_running = 0;
        slot *s = calloc(jobs, sizeof *s);
        long *remote = nranks > 1 ? calloc((size_t)nranks, sizeof *remote) : NULL;
        if (!s || (nranks > 1 && !remote)) {
            /* The other ranks wait for us: end the job rather than hang. */
            if (nranks > 1) {
                fprintf(stderr, "isotune: out of memory\n");
                cli_mpi_abort(4);
            }
            for (size_t t = 0; t < n; t++) rc[t] = CLI_TASK_FORK_FAILED;
            free(s);
            s = NULL;
            n = 0;
        }
        for (int r = 1; r < nranks && remote; r++) remote[r] = -1;
        while (s) {
            int busy = 0; /* something happened: loop again without a nap */
            /* Start tasks in free slots, unless a signal asked us to stop. */
            for (size_t k = 0; k < jobs && next < n && !g_signal; k++) {
                if (s[k].pid) continue;
                fflush(NULL); /* the child must not repeat the parent's buffered output */
                pid_t pid = fork();
                if (pid < 0) {
                    rc[next] = CLI_TASK_FORK_FAILED;
                    done++;
                    if (opts->done) opts->done(next, rc[next], done, n, opts->done_user);
                    next++;
                    continue;
                }
                if (pid == 0) {
                    signal(SIGINT, SIG_DFL);
                    signal(SIGTERM, SIG_DFL);
                    g_in_task = 1;
                    child_exit(fn(next, user));
                }
                s[k] = (slot){pid, next, now_s(), 0};
                next++;
                running++;
            }
            for (int r = 1; r < nranks && next < n && !g_signal; r++) {
                if (remote[r] != 0) continue;
                cli_mpi_send(r, CLI_MPI_TASK, (long)next, 0);
                remote[r] = (long)next + 1;
                next++;
                remote_running++;
            }
            if (running == 0 && remote_running == 0 && (next >= n || g_signal)) break;
            /* Forward a stop to the children: SIGTERM first, SIGKILL on a
             * second signal. A rank's task in process cannot be stopped: the
             * first signal waits for it, a second gives it up. */
            if (g_signal) {
                for (size_t k = 0; k < jobs; k++) {
                    if (!s[k].pid) continue;
                    if (g_count > 1) kill(s[k].pid, SIGKILL);
                    else if (!s[k].term_sent) {
                        kill(s[k].pid, SIGTERM);
                        s[k].term_sent = 1;
                    }
                }
                if (g_count > 1 && remote_running) {
                    for (int r = 1; r < nranks; r++)
                        if (remote[r] > 0) {
                            size_t t = (size_t)(remote[r] - 1);
                            rc[t] = CLI_TASK_KILLED;
                            done++;
                            if (opts->done) opts->done(t, rc[t], done, n, opts->done_user);
                            remote[r] = -2; /* lost */
                        }
                    remote_running = 0;
                    if (running == 0) break;
                }
            }
            int status;
            pid_t pid = running ? waitpid(-1, &status, WNOHANG) : 0;
            if (pid > 0) {
                for (size_t k = 0; k < jobs; k++)
                    if (s[k].pid == pid) {
                        int timed_out = s[k].term_sent == 2;
                        rc[s[k].task] = g_signal && !WIFEXITED(status) ? CLI_TASK_KILLED
                                                                      : decode(status, timed_out);
                        done++;
                        if (opts->done) opts->done(s[k].task, rc[s[k].task], done, n, opts->done_user);
                        s[k].pid = 0;
                        running--;
                        break;
                    }
                busy = 1;
            } else if (pid < 0 && errno != EINTR && errno != ECHILD) {
                break;
            }
            int src, tag;
            long a, b;
            while (nranks > 1 && cli_mpi_poll(&src, &tag, &a, &b)) {
                busy = 1;
                if (src <= 0 || src >= nranks) continue;
                if (tag == CLI_MPI_READY && remote[src] == -1) remote[src] = 0;
                if (tag == CLI_MPI_RESULT && remote[src] > 0 && a == remote[src] - 1 && a >= 0 && (size_t)a < n) {
                    rc[a] = (int)b;
                    done++;
                    if (opts->done) opts->done((size_t)a, rc[a], done, n, opts->done_user);
                    remote[src] = 0;
                    remote_running--;
                }
            }
            if (busy) continue;
            /* Time limits: a task past its limit is killed and marked. */
            if (opts->timeout_s > 0) {
                double t = now_s();
                for (size_t k = 0; k < jobs; k++)
                    if (s[k].pid && !s[k].term_sent && t - s[k].start > opts->timeout_s) {
                        kill(s[k].pid, SIGKILL);
                        s[k].term_sent = 2;
                    }
            }
            struct timespec nap = {0, 1000000}; /* 1 ms: negligible next to any task */
            nanosleep(&nap, NULL);
        }
        /* Every rank > 0 ends when told; a busy one reads this after its task. */
        int lost = 0;
        for (int r = 1; r < nranks && remote; r++) {
            cli_mpi_send(r, CLI_MPI_STOP, 0, 0);
            lost |= remote[r] == -2;
        }
        if (nranks > 1 && remote) {
            int sig = g_signal;
            /* A rank whose task was given up cannot join: the job ends at
             * our exit (MPI_Abort with 128 + the signal). */
            if (lost) cli_mpi_abort_at_exit(128 + sig);
            else cli_mpi_bcast_results(rc, n, &sig);
        }
        free(s);
        free(remote);
    }
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    g_interrupted = g_signal != 0;
    return g_signal;
}
