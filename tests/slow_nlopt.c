/* Test-only, loaded with LD_PRELOAD by test_signals.sh: every NLopt
 * objective is wrapped so that each evaluation sleeps SLOW_NLOPT_US
 * microseconds (default 2000, all of it, signals or not), and the first evaluation of the process
 * creates the file SLOW_NLOPT_MARKER (if set): the test sends its signal
 * once the optimizer is known to be running, not after a guessed sleep. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <nlopt.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

typedef struct {
    nlopt_func f;
    void *data;
} wrap;

/* A ring of wrappers: runs are sequential in a process, and a slot is
 * reused only 256 runs later. */
static wrap g_ring[256];
static unsigned g_next;
static int g_marked;

static double slow_objective(unsigned n, const double *x, double *grad, void *data)
{
    wrap *w = data;
    if (!g_marked) {
        g_marked = 1;
        const char *m = getenv("SLOW_NLOPT_MARKER");
        if (m && m[0]) {
            int fd = open(m, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0) close(fd);
        }
    }
    const char *us = getenv("SLOW_NLOPT_US");
    long t = us ? atol(us) : 2000;
    /* the whole time, even across the signal the test sends (EINTR) */
    struct timespec ts = {t / 1000000, (t % 1000000) * 1000}, rem;
    while (nanosleep(&ts, &rem) != 0 && errno == EINTR) ts = rem;
    return w->f(n, x, grad, w->data);
}

nlopt_result nlopt_set_min_objective(nlopt_opt opt, nlopt_func f, void *f_data)
{
    nlopt_result (*real)(nlopt_opt, nlopt_func, void *);
    *(void **)&real = dlsym(RTLD_NEXT, "nlopt_set_min_objective");
    if (!real) return NLOPT_FAILURE;
    wrap *w = &g_ring[g_next++ % 256];
    w->f = f;
    w->data = f_data;
    return real(opt, slow_objective, w);
}
