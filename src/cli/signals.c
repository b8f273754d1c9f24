/* SIGINT / SIGTERM: a flag for the optimizer's interrupt seam (signals.h). */
#include "signals.h"

#include "cli.h"

#include "pool.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

static volatile sig_atomic_t g_sig;
static int g_mode, g_installed;
static struct sigaction g_old_int, g_old_term;

/* Async-signal-safe: a store, and for the second signal at the top the
 * temporary output files removed (unlink) and _exit. */
static void on_signal(int sig)
{
    if (g_sig && g_mode == CLI_SIG_TOP) {
        cli_out_unlink_temps();
        _exit(128 + sig);
    }
    if (!g_sig) g_sig = sig;
}

int cli_signals_begin(int mode)
{
    g_sig = 0;
    g_mode = mode;
    if (mode == CLI_SIG_TOP && cli_pool_in_task()) {
        if (!cli_pool_in_rank_task()) return 0;
        /* A rank's in-process batch case: it cannot be killed alone, and
         * mpirun SIGKILLs the whole job about 2 s after forwarding a signal
         * (rank 0 would then write no summary). So it stops at its next
         * check, as a pool task does, also on a signal that came before. */
        g_mode = mode = CLI_SIG_TASK;
        g_sig = cli_pool_worker_signal();
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    if (sigaction(SIGINT, &sa, &g_old_int) != 0) return 0;
    if (sigaction(SIGTERM, &sa, &g_old_term) != 0) {
        sigaction(SIGINT, &g_old_int, NULL);
        return 0;
    }
    g_installed = 1;
    return 1;
}

void cli_signals_end(void)
{
    if (!g_installed) return;
    sigaction(SIGINT, &g_old_int, NULL);
    sigaction(SIGTERM, &g_old_term, NULL);
    g_installed = 0;
}

int cli_signal_pending(void) { return g_sig; }

void cli_signal_note(int sig)
{
    if (sig && !g_sig) g_sig = sig;
}

int cli_signals_interrupt(void *ctx)
{
    (void)ctx;
    return g_sig != 0;
}
