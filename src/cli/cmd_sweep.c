/* isotune sweep: effectivity per direction against frequency. */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS, MADV_HUGEPAGE, MADV_POPULATE_WRITE */
#include "cli.h"
#include "plot.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

/* The default sweep (docs/output.md "Sweep defaults"): the 1968 figures'
 * span around the blade-passage harmonic, log-spaced. */
#define DEFAULT_FROM "0.1N/rev"
#define DEFAULT_TO "5N/rev"
#define DEFAULT_POINTS 400

static const char *from_text, *to_text;
static long npoints;
static int logsp, linear, csv, json, text;
static long jobs;
static const char *method_name, *opath, *plot;
static const char *const methods[] = {"direct", "modal", NULL};
static const cli_opt opts[] = {
    {"--from", CLI_STRING, &from_text, 0, 0, 0, NULL, NULL},
    {"--to", CLI_STRING, &to_text, 0, 0, 0, NULL, NULL},
    {"--points", CLI_INT, &npoints, 1, 1e8, 0, NULL, "an integer from 1 to 100000000"},
    {"--log", CLI_FLAG, &logsp, 0, 0, 0, NULL, NULL},
    {"--linear", CLI_FLAG, &linear, 0, 0, 0, NULL, NULL},
    {"--csv", CLI_FLAG, &csv, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"--text", CLI_FLAG, &text, 0, 0, 0, NULL, NULL},
    {"--method", CLI_CHOICE, &method_name, 0, 0, 0, methods, "direct or modal"},
    {"-o", CLI_STRING, &opath, 0, 0, 0, NULL, NULL},
    {"--plot", CLI_STRING, &plot, 0, 0, 0, NULL, NULL},
    {"-j", CLI_INT, &jobs, 1, 64, 0, NULL, "an integer from 1 to 64"},
};
const cli_command cli_sweep_cmd = {
    "sweep", "SPEC [--from F] [--to F] [--points N] [--log|--linear] [--csv|--json|--text]\n"
             "             [--method direct|modal] [-j N] [-o FILE] [--plot FILE.svg]",
    "effectivity per direction against frequency (CSV by default). A frequency F is Hz\n"
    "      (12, \"12 Hz\"), \"700 rpm\", \"40 rad/s\" or a rotor harmonic (\"1/rev\", \"0.5N/rev\",\n"
    "      \"5N/rev\"). Defaults: --from " DEFAULT_FROM " --to " DEFAULT_TO " --points 400, log-spaced\n"
    "      when neither --from nor --to is given (else linear; --log, --linear choose). -j N: the\n"
    "      CSV is computed and formatted by N threads (default: the online CPUs, at most 4);\n"
    "      the output is the same bytes for every N",
    opts, sizeof opts / sizeof opts[0], 1, 1};

static double f0, f1; /* Hz */

/* The frequency of point k of n, Hz (cli_sweep_omegas' formula, and --to at
 * the end). */
static double freq_at(size_t k, size_t n)
{
    double t = n > 1 ? (double)k / (double)(n - 1) : 0.0;
    if (k + 1 == n && n > 1) return f1; /* the last point is --to exactly */
    return logsp ? f0 * pow(f1 / f0, t) : f0 + (f1 - f0) * t;
}

/* Points k0..k0+m-1 of n: their frequencies (hz, Hz; w, rad/s) and
 * effectivities E (m x 6) on the solver sv. */
static iso_status sweep_piece(iso_solver *sv, iso_method method, size_t k0, size_t m, size_t n, double *hz,
                              double *w, double *E)
{
    for (size_t k = 0; k < m; k++) {
        hz[k] = freq_at(k0 + k, n);
        w[k] = ISO_HZ * hz[k];
    }
    return iso_solver_sweep(sv, method, m, w, E, NULL);
}

/* The sweep's ends can be evaluated: an end where the solver refuses the
 * frequency or gives nan is the option's fault (exit 1), not the spec's. */
static int check_end(iso_solver *sv, iso_method method, const char *opt, const char *txt, double hz,
                     int *excited)
{
    double E[ISO_NDIR];
    iso_status st = iso_solver_effectivity(sv, method, ISO_HZ * hz, E, excited);
    int bad = st == ISO_ERR_INVALID;
    for (int d = 0; d < ISO_NDIR && st == ISO_OK; d++) bad |= excited[d] && isnan(E[d]);
    if (!bad) return st == ISO_OK ? 0 : -1;
    return cli_usage_error(&cli_sweep_cmd, "%s %s (%.6g Hz) is beyond what the model can be evaluated at "
                                           "(the effectivity is not a number there)",
                           opt ? opt : "the default frequency", txt, hz);
}

enum { CHUNK = 1024 };
/* The threads' chunks are larger: each hand-over wakes a thread, and a
 * wake-up costs tens of microseconds on a virtual machine. Their slots are
 * in one huge page where the kernel gives one (pool_mem_alloc below); with
 * 4 KiB pages, 2,048-point chunks were faster, because every fresh page
 * costs ~4.6 us here (docs/speed.md, "Fresh memory"). */
enum { TCHUNK = 4096 };

/* CSV, computed and written CHUNK points at a time: the arrays stay in
 * cache, and a long sweep needs no memory of its own. */
static int sweep_csv_chunked(iso_solver *sv, iso_method method, const char *path, size_t n,
                             const int excited[ISO_NDIR])
{
    double hz[CHUNK], w[CHUNK], E[CHUNK * ISO_NDIR];
    cli_out out;
    int rc = cli_out_open(&out, "sweep", opath);
    if (rc) return rc;
    iso_status st = iso_report_sweep_csv(out.f, 0, NULL, NULL, excited);
    for (size_t k0 = 0; k0 < n && st == ISO_OK; k0 += CHUNK) {
        size_t m = n - k0 < CHUNK ? n - k0 : CHUNK;
        st = sweep_piece(sv, method, k0, m, n, hz, w, E);
        if (st != ISO_OK) {
            fprintf(stderr, "isotune: %s: %s\n", path, iso_solver_message(sv));
            cli_out_commit(&out, "sweep", 0);
            return cli_exit_code(st);
        }
        st = iso_report_sweep_csv_rows(out.f, m, hz, E, excited);
    }
    return cli_out_finish(&out, "sweep", st);
}

/* The same CSV from J threads (the main thread writes the header and
 * waits). Chunk c is computed and formatted by thread c % J into the buffer
 * (c / J) % 2 of its two. Whichever thread finds the next chunk in order ready, with no other
 * thread writing, writes it and every chunk after it that is ready. So
 * there is no writer thread of its own: J threads use J CPUs. (A third
 * thread on two CPUs cost more than it saved.) The bytes are those of
 * sweep_csv_chunked whatever J is: a point's value does not depend on the
 * chunk it is in (iso_solver_sweep). Each thread has its own solver,
 * because the solver's workspace and message are per handle. */
typedef struct {
    char *buf;
    size_t len;
    int ready;       /* 1: formatted, not yet written */
    iso_status st;   /* of the chunk's sweep */
} csv_slot;

typedef struct csv_pool csv_pool;
typedef struct {
    pthread_t th;
    csv_pool *P;
    size_t index;
    iso_solver *sv;
    pthread_cond_t cv; /* one of this thread's slots was written */
    csv_slot slot[2];
    double hz[CHUNK], w[CHUNK], E[CHUNK * ISO_NDIR]; /* a quarter chunk at a time */
    char msg[1024];
} csv_worker;

struct csv_pool {
    pthread_mutex_t mu;
    int stop;            /* a failure: every thread ends */
    int writing;         /* a thread is writing (outside the lock) */
    size_t next;         /* the next chunk to write */
    size_t n, nchunk, J;
    size_t piece;        /* points a chunk (<= TCHUNK) */
    iso_method method;
    const int *excited;
    csv_worker *W;
    FILE *out;
    iso_status fail;     /* the first failing chunk's status, in order */
    const char *fail_msg;
    int werr;            /* errno of a failed write */
};

static csv_slot *slot_of(csv_pool *P, size_t c) { return &P->W[c % P->J].slot[(c / P->J) & 1]; }

static void pool_stop_locked(csv_pool *P)
{
    P->stop = 1;
    for (size_t t = 0; t < P->J; t++) pthread_cond_signal(&P->W[t].cv);
}

/* With P->mu held: write the ready chunks from P->next on, unless another
 * thread is at it. */
static void drain_locked(csv_pool *P)
{
    while (!P->writing && !P->stop && P->next < P->nchunk && slot_of(P, P->next)->ready) {
        size_t c = P->next;
        csv_slot *sl = slot_of(P, c);
        if (sl->st != ISO_OK) {
            P->fail = sl->st;
            P->fail_msg = P->W[c % P->J].msg;
            pool_stop_locked(P);
            return;
        }
        P->writing = 1;
        pthread_mutex_unlock(&P->mu);
        int ok = fwrite(sl->buf, 1, sl->len, P->out) == sl->len;
        int err = errno;
        pthread_mutex_lock(&P->mu);
        P->writing = 0;
        if (!ok) {
            P->werr = err;
            P->fail = ISO_ERR_IO;
            pool_stop_locked(P);
            return;
        }
        sl->ready = 0;
        P->next = c + 1;
        pthread_cond_signal(&P->W[c % P->J].cv);
    }
}

static void *csv_work(void *arg)
{
    csv_worker *W = arg;
    csv_pool *P = W->P;
    for (size_t c = W->index; c < P->nchunk; c += P->J) {
        csv_slot *sl = &W->slot[(c / P->J) & 1];
        pthread_mutex_lock(&P->mu);
        while (sl->ready && !P->stop) pthread_cond_wait(&W->cv, &P->mu);
        int stop = P->stop;
        pthread_mutex_unlock(&P->mu);
        if (stop) break;
        size_t c0 = c * P->piece, c1 = P->n - c0 < P->piece ? P->n : c0 + P->piece;
        iso_status st = ISO_OK;
        sl->len = 0;
        for (size_t k0 = c0; k0 < c1 && st == ISO_OK; k0 += CHUNK) {
            size_t m = c1 - k0 < CHUNK ? c1 - k0 : CHUNK;
            st = sweep_piece(W->sv, P->method, k0, m, P->n, W->hz, W->w, W->E);
            if (st == ISO_OK)
                sl->len += iso_report_sweep_csv_format(sl->buf + sl->len, m, W->hz, W->E, P->excited);
            else
                snprintf(W->msg, sizeof W->msg, "%s", iso_solver_message(W->sv));
        }
        pthread_mutex_lock(&P->mu);
        sl->st = st;
        sl->ready = 1;
        drain_locked(P);
        pthread_mutex_unlock(&P->mu);
        if (st != ISO_OK) break;
    }
    return NULL;
}

/* The workers and their slots, in one mapping.
 *
 * Fresh memory is dear on a virtual machine: the first write to a 4 KiB page
 * costs ~8.7 us here, ~4.6 us when populated in advance, and the slots of a
 * 100,000-point sweep touch some 230 such pages (docs/speed.md, "Fresh
 * memory"). One transparent huge page takes 0.17 ms for all 2 MiB. So on
 * x86-64 the mapping is aligned to 2 MiB and advised MADV_HUGEPAGE; with
 * two threads, the workers and their four slots fit in one huge page. Where
 * the kernel gives no huge page (THP off, fragmented memory), the same
 * advice leaves 4 KiB pages, and MADV_POPULATE_WRITE (Linux 5.14) still
 * maps them in one go. Both are hints: a kernel that refuses them leaves
 * an ordinary mapping, faulted as it is written. */
#define SLOT_BYTES ((size_t)TCHUNK * ISO_SWEEP_CSV_ROW_MAX)
#define HUGE_BYTES ((size_t)2 << 20)
#if defined(MAP_ANONYMOUS) && defined(__x86_64__) && defined(MADV_HUGEPAGE)
#define POOL_MMAP 1 /* else calloc */
#endif

typedef struct {
    char *base; /* the mapping (or the malloc block) */
    size_t len;
} pool_mem;

/* Zeroed memory for J workers and 2 J slots; NULL when there is none. */
static csv_worker *pool_mem_alloc(pool_mem *m, size_t J)
{
    size_t head = (J * sizeof(csv_worker) + 63) / 64 * 64, need = head + 2 * J * SLOT_BYTES;
#ifdef POOL_MMAP
    size_t len = (need + HUGE_BYTES - 1) / HUGE_BYTES * HUGE_BYTES;
    char *raw = mmap(NULL, len + HUGE_BYTES, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) return NULL;
    char *a = (char *)(((uintptr_t)raw + HUGE_BYTES - 1) & ~(uintptr_t)(HUGE_BYTES - 1));
    /* keep exactly [a, a + len): the huge page's alignment */
    if (a > raw) munmap(raw, (size_t)(a - raw));
    if (raw + len + HUGE_BYTES > a + len) munmap(a + len, (size_t)(raw + len + HUGE_BYTES - (a + len)));
    (void)madvise(a, len, MADV_HUGEPAGE);
#ifdef MADV_POPULATE_WRITE
    (void)madvise(a, len, MADV_POPULATE_WRITE);
#endif
#else
    size_t len = need;
    char *a = calloc(1, len);
    if (!a) return NULL;
#endif
    m->base = a;
    m->len = len;
    csv_worker *W = (csv_worker *)(void *)a;
    for (size_t t = 0; t < J; t++)
        for (int b = 0; b < 2; b++) W[t].slot[b].buf = a + head + (2 * t + (size_t)b) * SLOT_BYTES;
    return W;
}

static void pool_mem_free(pool_mem *m)
{
    if (!m->base) return;
#ifdef POOL_MMAP
    munmap(m->base, m->len);
#else
    free(m->base);
#endif
    m->base = NULL;
}

/* Returns -1 when the threads could not be set up (the caller falls back to
 * one thread), else the exit code. */
static int sweep_csv_threads(const iso_model *model, const iso_excitation *exc, iso_method method,
                             const char *path, size_t n, const int excited[ISO_NDIR], size_t J)
{
    csv_pool P = {.n = n, .nchunk = (n + TCHUNK - 1) / TCHUNK, .method = method, .excited = excited};
    if (J > P.nchunk) J = P.nchunk;
    /* As many chunks for every thread, of equal size: with TCHUNK each,
     * the last round left one thread a chunk more than the others. */
    P.nchunk = (P.nchunk + J - 1) / J * J;
    P.piece = (n + P.nchunk - 1) / P.nchunk;
    P.nchunk = (n + P.piece - 1) / P.piece;
    pool_mem mem = {0};
    csv_worker *W = pool_mem_alloc(&mem, J);
    if (!W) return -1;
    size_t started = 0;
    int rc = -1;
    pthread_mutex_init(&P.mu, NULL);
    P.J = J;
    P.W = W;
    for (size_t t = 0; t < J; t++) pthread_cond_init(&W[t].cv, NULL);
    for (size_t t = 0; t < J; t++) {
        iso_status st;
        W[t].P = &P;
        W[t].index = t;
        W[t].sv = iso_solver_create(model, NULL, exc, &st, NULL, 0);
        if (!W[t].sv) goto cleanup;
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "sweep", opath))) goto cleanup;
    P.out = out.f;
    /* The threads start under the lock, so none computes before the header
     * is out or the start has failed; this thread then only waits. (As
     * thread 0 itself it ran 2-3 ms slower here: the scheduler first put the
     * new thread on this busy CPU.) */
    pthread_mutex_lock(&P.mu);
    for (; started < J; started++)
        if (pthread_create(&W[started].th, NULL, csv_work, &W[started]) != 0) break;
    if (started < J) { /* fewer threads than asked (the chunks need all J): redo it on one */
        pool_stop_locked(&P);
        pthread_mutex_unlock(&P.mu);
        for (size_t t = 0; t < started; t++) pthread_join(W[t].th, NULL);
        started = 0;
        cli_out_commit(&out, "sweep", 0); /* nothing was written */
        rc = -1;
        goto cleanup;
    }
    iso_status st = iso_report_sweep_csv(out.f, 0, NULL, NULL, excited);
    if (st != ISO_OK) {
        P.werr = errno;
        pool_stop_locked(&P);
    }
    pthread_mutex_unlock(&P.mu);
    for (size_t t = 0; t < started; t++) pthread_join(W[t].th, NULL);
    started = 0;
    if (st == ISO_OK && P.fail == ISO_ERR_IO) st = ISO_ERR_IO;
    if (P.fail != ISO_OK && P.fail != ISO_ERR_IO) {
        fprintf(stderr, "isotune: %s: %s\n", path, P.fail_msg);
        cli_out_commit(&out, "sweep", 0);
        rc = cli_exit_code(P.fail);
    } else {
        errno = P.werr; /* cli_out_finish names the failed write's reason */
        rc = cli_out_finish(&out, "sweep", st);
    }
cleanup:
    for (size_t t = 0; t < started; t++) pthread_join(W[t].th, NULL);
    for (size_t t = 0; t < J; t++) {
        iso_solver_destroy(W[t].sv);
        pthread_cond_destroy(&W[t].cv);
    }
    pool_mem_free(&mem);
    pthread_mutex_destroy(&P.mu);
    return rc;
}

/* -j's default: the online CPUs, at most 4 (past that the writing, one
 * thread at a time, is the limit). */
static size_t default_jobs(void)
{
    long c = sysconf(_SC_NPROCESSORS_ONLN);
    return c < 1 ? 1 : c > 4 ? 4 : (size_t)c;
}

int cmd_sweep(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_sweep_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (plot && (rc = cli_plot_check_input(&cli_sweep_cmd, plot, path))) return rc;
    cli_freq ff, ft;
    const char *from_opt = from_text ? "--from" : NULL, *to_opt = to_text ? "--to" : NULL;
    if (!from_text && !to_text && !linear) logsp = 1;
    if (!from_text) from_text = DEFAULT_FROM;
    if (!to_text) to_text = DEFAULT_TO;
    if (cli_freq_parse(from_text, &ff))
        return cli_usage_error(&cli_sweep_cmd, "--from expects %s, got '%s'", cli_freq_expects, from_text);
    if (cli_freq_parse(to_text, &ft))
        return cli_usage_error(&cli_sweep_cmd, "--to expects %s, got '%s'", cli_freq_expects, to_text);
    if (!npoints) npoints = DEFAULT_POINTS;
    if (logsp && linear) return cli_usage_error(&cli_sweep_cmd, "--log and --linear exclude each other");
    if (csv + json + text > 1) return cli_usage_error(&cli_sweep_cmd, "--csv, --json and --text exclude each other");
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    if (!model) {
        fprintf(stderr, "isotune sweep: %s is a bench rig; use transmissibility\n", path);
        iso_spec_destroy(spec);
        return EXIT_INPUT;
    }
    iso_status st;
    char msg[1024];
    const iso_case *cs = iso_spec_case(spec);
    iso_solver *sv = NULL;
    size_t n = (size_t)npoints;
    double *w = NULL, *hz = NULL, *E = NULL;
    f0 = cli_freq_hz(&ff, cs);
    f1 = cli_freq_hz(&ft, cs);
    if ((rc = cli_check_freq(&cli_sweep_cmd, from_opt, from_text, f0)) ||
        (rc = cli_check_freq(&cli_sweep_cmd, to_opt, to_text, f1)))
        goto done;
    if (!(f1 >= f0)) {
        rc = cli_usage_error(&cli_sweep_cmd, "--to %s (%.6g Hz) must not be below --from %s (%.6g Hz)", to_text,
                             f1, from_text, f0);
        goto done;
    }
    sv = iso_solver_create(model, NULL, &cs->excitation, &st, msg, sizeof msg);
    if (!sv) {
        fprintf(stderr, "isotune: %s: %s\n", path, msg);
        rc = cli_exit_code(st);
        goto done;
    }
    iso_method method = iso_solver_has_modal(sv) ? ISO_METHOD_MODAL : ISO_METHOD_DIRECT;
    if (method_name) method = strcmp(method_name, "modal") == 0 ? ISO_METHOD_MODAL : ISO_METHOD_DIRECT;
    int excited[ISO_NDIR];
    /* The ends first: a frequency the model cannot take is the command
     * line's error; a solver failure there is reported as the sweep's. */
    int e0 = check_end(sv, method, from_opt, from_text, freq_at(0, n), excited);
    int e1 = e0 > 0 ? 0 : check_end(sv, method, to_opt, to_text, freq_at(n - 1, n), excited);
    if (e0 > 0 || e1 > 0) {
        rc = e0 > 0 ? e0 : e1;
        goto done;
    }
    st = iso_solver_effectivity(sv, method, ISO_HZ * freq_at(0, n), (double[ISO_NDIR]){0}, excited);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_solver_message(sv));
        rc = cli_exit_code(st);
        goto done;
    }
    if (!json && !text && !plot) { /* a figure needs the whole sweep in memory */
        size_t J = jobs ? (size_t)jobs : default_jobs();
        rc = -1;
        if (J > 1 && n > TCHUNK) rc = sweep_csv_threads(model, &cs->excitation, method, path, n, excited, J);
        if (rc < 0) rc = sweep_csv_chunked(sv, method, path, n, excited);
        goto done;
    }
    w = malloc(n * sizeof *w);
    hz = malloc(n * sizeof *hz);
    E = malloc(n * ISO_NDIR * sizeof *E);
    if (!w || !hz || !E) {
        fprintf(stderr, "isotune sweep: out of memory (%zu points)\n", n);
        rc = EXIT_OUTPUT;
        goto done;
    }
    st = sweep_piece(sv, method, 0, n, n, hz, w, E);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune: %s: %s\n", path, iso_solver_message(sv));
        rc = cli_exit_code(st);
        goto done;
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "sweep", opath))) goto done;
    if (json) st = iso_report_sweep_json_hz(out.f, method, n, hz, E, excited);
    else if (text) st = iso_report_sweep_text(out.f, spec, method, n, w, E, excited);
    else if ((st = iso_report_sweep_csv(out.f, 0, NULL, NULL, excited)) == ISO_OK)
        st = iso_report_sweep_csv_rows(out.f, n, hz, E, excited);
    rc = cli_out_finish(&out, "sweep", st);
    if (!rc && plot) rc = cli_plot_sweep(plot, spec, method, n, w, E, excited);
done:
    free(w);
    free(hz);
    free(E);
    iso_solver_destroy(sv);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
