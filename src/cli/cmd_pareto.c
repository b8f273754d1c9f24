/* isotune pareto: the front of two design quantities by an epsilon-constraint
 * sweep (library: iso_pareto). The anchors run here; the chains of points
 * run in worker processes (pool.h), each writing its chain as a text file
 * (exact hexadecimal floats) into the run's work directory, written to a
 * temporary name and renamed; this process reads them back and finishes.
 * Chains are fixed by the settings, not by -j, so -j 1 and -j N print the
 * same bytes.
 *
 * Resume (--out DIR): a worker whose chain finished with no point
 * interrupted also keeps it as DIR/.pareto-done/chain-NNNN.txt (atomic),
 * headed by the run's key: a hash of the spec's bytes, the sweep's
 * settings and the version. A rerun into DIR reads every chain whose file
 * carries today's key and reads back whole (iso_pareto_chain_read checks
 * the chain against today's anchors and sweep), and runs the others; the
 * anchors always run again (two optimizations, deterministic). */
#include "batch.h" /* batch_spec_hash, batch_fnv1a: the resume key */
#include "cli.h"
#include "plot.h"
#include "mpi.h"
#include "pool.h"
#include "signals.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *objectives_s, *range_s, *outdir, *plot;
static uint64_t resume_key;      /* the run's key (resume); 0: no resume */
static unsigned char *resumed;   /* per chain: read from DIR/.pareto-done, not run */
static long points = -1, jobs = 1, chain = -1;
static int json, csv;
static const cli_opt opts[] = {
    {"--objectives", CLI_STRING, &objectives_s, 0, 0, 0, NULL, NULL},
    {"--points", CLI_INT, &points, 2, 10000, 0, NULL, NULL},
    {"--range", CLI_STRING, &range_s, 0, 0, 0, NULL, NULL},
    {"--chain", CLI_INT, &chain, 1, 10000, 0, NULL, NULL},
    {"--out", CLI_STRING, &outdir, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"--csv", CLI_FLAG, &csv, 0, 0, 0, NULL, NULL},
    {"-j", CLI_INT, &jobs, 1, 1024, 0, NULL, NULL},
    {"--plot", CLI_STRING, &plot, 0, 0, 0, NULL, NULL},
};
const cli_command cli_pareto_cmd = {
    "pareto",
    "SPEC [--objectives A,B] [--points N] [--range \"LO:HI\"] [--chain N] [--out DIR]\n"
    "             [--json|--csv] [-j N] [--plot FILE.svg]",
    "the Pareto front of two design quantities (default isolator_weight,static_deflection):\n"
    "      minimise A with B <= limit, over N limits (default 21) in LO:HI (values with units,\n"
    "      e.g. \"0.03 in:0.2 in\"; default: from minimising each alone). The spec's\n"
    "      study.pareto section gives the same settings; flags override it. --out DIR writes\n"
    "      each point's tuned spec; -j N runs the chains of points in N processes",
    opts, sizeof opts / sizeof opts[0], 1, 1};

typedef struct {
    iso_pareto *pa;
    const char *work;
} run_ctx;

static void chain_path(char *buf, size_t size, const char *work, size_t c, int tmp)
{
    snprintf(buf, size, "%s/chain-%04zu.txt%s", work, c, tmp ? ".tmp" : "");
}

static void spec_path(char *buf, size_t size, size_t i)
{
    snprintf(buf, size, "%s/point-%03zu.yaml", outdir, i);
}

/* Point i's tuned spec, DIR/point-NNN.yaml, written atomically (temporary
 * file, fsync, rename). */
static int write_spec(iso_pareto *pa, size_t i)
{
    char path[PATH_MAX];
    spec_path(path, sizeof path, i);
    cli_out o;
    int rc = cli_out_open(&o, "pareto", path);
    if (rc) return rc;
    iso_status st = iso_pareto_write_point_spec(pa, i, o.f);
    if (st != ISO_OK && st != ISO_ERR_IO && st != ISO_ERR_NOMEM) {
        fprintf(stderr, "isotune pareto: cannot write %s: %s\n", path, iso_pareto_message(pa));
        cli_out_commit(&o, "pareto", 0);
        return cli_exit_code(st);
    }
    return cli_out_finish(&o, "pareto", st);
}

static void done_path(char *buf, size_t size, size_t c, int tmp)
{
    snprintf(buf, size, "%s/.pareto-done/chain-%04zu.txt%s", outdir, c, tmp ? ".tmp" : "");
}

/* The resume key: the spec's bytes, the version (batch_spec_hash), and the
 * sweep's settings that the spec's bytes do not fix (the command line's). */
static uint64_t spec_key0; /* the spec's hash taken before it was loaded */
static int spec_key0_ok;
static int run_key(const char *spec, const iso_pareto_settings *s, uint64_t *key)
{
    uint64_t h;
    if (batch_spec_hash(spec, "pareto", &h) != 0) return -1;
    /* The file is hashed again here, after the anchors (minutes on a large
     * spec): if it was edited since it was loaded, its bytes are not the
     * ones this run computed from, and a rerun with them would resume this
     * run's chains. No key then: nothing is kept or resumed. */
    if (!spec_key0_ok || h != spec_key0) return -1;
    char buf[512];
    int n = snprintf(buf, sizeof buf, "%s\n%s\n%d\n%d\n%a %a\n%a %a\n%a\n%d\n%d", s->objectives[0],
                     s->objectives[1], s->points, s->chain, s->range[0], s->range[1], s->reference[0],
                     s->reference[1], s->active_tol, s->repair_passes, (int)s->chain_start);
    h = batch_fnv1a(h, buf, (size_t)n < sizeof buf ? (size_t)n : sizeof buf);
    *key = h ? h : 1;
    return 0;
}

/* In the worker, after chain c finished with no point interrupted: keep it
 * for a rerun (temporary file, fsync, rename: a crash leaves the old file
 * or the new one). A chain that cannot be kept is only not resumable. */
static int keep_chain(iso_pareto *pa, size_t c)
{
    size_t first, count;
    iso_pareto_chain_span(pa, c, &first, &count);
    for (size_t i = first; i < first + count; i++) {
        const iso_pareto_point *pt = iso_pareto_point_at(pa, i);
        if (!pt->ran || pt->outcome == ISO_OPT_INTERRUPTED) return 0;
    }
    char dir[PATH_MAX], tmp[PATH_MAX], fin[PATH_MAX];
    snprintf(dir, sizeof dir, "%s/.pareto-done", outdir);
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) return 0;
    done_path(tmp, sizeof tmp, c, 1);
    done_path(fin, sizeof fin, c, 0);
    FILE *f = fopen(tmp, "w");
    if (!f) return 0;
    fprintf(f, "isotune-pareto-done 1 %016llx\n", (unsigned long long)resume_key);
    int bad = iso_pareto_chain_write(pa, c, f) != ISO_OK;
    bad |= fflush(f) != 0 || fsync(fileno(f)) != 0;
    bad |= fclose(f) != 0;
    if (bad || rename(tmp, fin) != 0) remove(tmp);
    return 0;
}

/* After the run (rank 0): DIR/point-NNN.yaml files that are not this run's
 * point specs, i.e. an earlier run's: an index past this run's points (it
 * had more), or a point of this run with no design (interrupted, or its
 * chain did not come back). They read as this sweep's tuned specs
 * ("point 6 of 9" beside a 5-point run's 0 to 4). */
static void remove_stale_specs(iso_pareto *pa)
{
    DIR *d = opendir(outdir);
    if (!d) return;
    size_t np = iso_pareto_n_points(pa);
    struct dirent *e;
    while ((e = readdir(d))) {
        const char *nm = e->d_name;
        if (strncmp(nm, "point-", 6)) continue;
        size_t nd = strspn(nm + 6, "0123456789");
        if (nd < 3 || strcmp(nm + 6 + nd, ".yaml")) continue;
        char *end;
        unsigned long long i = strtoull(nm + 6, &end, 10);
        char want[PATH_MAX], have[PATH_MAX];
        spec_path(want, sizeof want, (size_t)i);
        snprintf(have, sizeof have, "%s/%s", outdir, nm);
        if (*end != '.' || strcmp(want, have)) continue; /* a name pareto does not write (point-0007.yaml) */
        const iso_pareto_point *pt = i < np ? iso_pareto_point_at(pa, (size_t)i) : NULL;
        if (pt && pt->ran && pt->outcome != ISO_OPT_INTERRUPTED) continue;
        unlink(have);
    }
    closedir(d);
}

/* Before the pool: chain c from DIR/.pareto-done when its key is today's
 * and it reads back whole against today's anchors; 1 if read. */
static int resume_chain(iso_pareto *pa, size_t c)
{
    char path[PATH_MAX], magic[32];
    done_path(path, sizeof path, c, 0);
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    unsigned version = 0;
    unsigned long long key = 0;
    int ok = fscanf(f, "%31s %u %llx", magic, &version, &key) == 3 && !strcmp(magic, "isotune-pareto-done") &&
             version == 1 && key == (unsigned long long)resume_key;
    /* Every point line must have run and not be interrupted (keep_chain
     * writes no other) before iso_pareto_chain_read sees it: reading an
     * interrupted point marks the whole sweep interrupted (as it must for a
     * chain the pool brings back after a signal), which a rejected chain
     * cannot undo, so the rerun ran every chain and still exited 130 with
     * status interrupted; a point that had not run was resumed as done. */
    long start = ok ? ftell(f) : -1;
    char line[256];
    while (ok && start >= 0 && fgets(line, sizeof line, f)) {
        size_t idx;
        int ran, oc;
        if (line[0] < '0' || line[0] > '9') continue; /* the chain's header, "end" */
        ok = sscanf(line, "%zu %d %d", &idx, &ran, &oc) == 3 && ran == 1 && oc != (int)ISO_OPT_INTERRUPTED;
        while (!strchr(line, '\n') && fgets(line, sizeof line, f)) {} /* the rest of a long line */
    }
    ok = ok && start >= 0 && fseek(f, start, SEEK_SET) == 0;
    ok = ok && iso_pareto_chain_read(pa, c, f) == ISO_OK;
    fclose(f);
    if (!ok) return 0;
    size_t first, count;
    iso_pareto_chain_span(pa, c, &first, &count);
    for (size_t i = first; i < first + count; i++)
        if (iso_pareto_point_at(pa, i)->outcome == ISO_OPT_INTERRUPTED) return 0;
    return 1;
}

/* In the worker: run chain c, write its points' tuned specs (--out: the
 * fsyncs of the workers overlap), and leave its points in the work
 * directory, complete or not at all (temporary file, rename). */
static int run_chain_task(size_t c, void *user)
{
    run_ctx *r = user;
    /* The pool forwards a stop as SIGTERM: the point in flight stops at its
     * next evaluation and the chain is written up to it. A resumed chain's
     * points are already in r->pa (read before the pool). */
    iso_status st = ISO_OK;
    if (!(resumed && resumed[c])) {
        cli_signals_begin(CLI_SIG_TASK);
        st = iso_pareto_run_chain(r->pa, c);
        cli_signals_end();
    }
    if (st != ISO_OK) {
        fprintf(stderr, "isotune pareto: chain %zu: %s\n", c, iso_pareto_message(r->pa));
        return cli_exit_code(st);
    }
    if (outdir) {
        size_t first, count;
        iso_pareto_chain_span(r->pa, c, &first, &count);
        for (size_t i = first; i < first + count; i++) {
            const iso_pareto_point *pt = iso_pareto_point_at(r->pa, i);
            if (!pt->ran || pt->outcome == ISO_OPT_INTERRUPTED) continue; /* no design to write */
            int rc = write_spec(r->pa, i);
            if (rc) return rc;
        }
    }
    char tmp[PATH_MAX], fin[PATH_MAX];
    chain_path(tmp, sizeof tmp, r->work, c, 1);
    chain_path(fin, sizeof fin, r->work, c, 0);
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "isotune pareto: %s: %s\n", tmp, strerror(errno));
        return EXIT_OUTPUT;
    }
    int bad = iso_pareto_chain_write(r->pa, c, f) != ISO_OK;
    bad |= fflush(f) != 0; /* scratch: rename makes it appear whole; no fsync needed */
    bad |= fclose(f) != 0;
    if (bad || rename(tmp, fin) != 0) {
        fprintf(stderr, "isotune pareto: cannot write %s: %s\n", fin, strerror(errno));
        remove(tmp);
        return EXIT_OUTPUT;
    }
    return outdir && resume_key && !(resumed && resumed[c]) ? keep_chain(r->pa, c) : 0;
}

static void progress(size_t task, int rc, size_t done, size_t total, void *user)
{
    (void)task, (void)rc, (void)user;
    fprintf(stderr, "\risotune pareto: %zu of %zu chains done", done, total);
    if (done == total) fputc('\n', stderr);
}

/* Bare numbers in the spec's units (its constraints' limits: ft or m for
 * lengths, lbf or N for forces). */
static int parse_range(const iso_spec *spec, const char *q, double out[2])
{
    const char *colon = strchr(range_s, ':');
    if (!colon || strchr(colon + 1, ':'))
        return cli_usage_error(&cli_pareto_cmd, "--range: expected LO:HI, got \"%s\"", range_s);
    int imperial = iso_spec_units(spec) == ISO_UNITS_IMPERIAL;
    iso_dimension d = {0, 0, 0};
    double bare = 1;
    if (!strcmp(q, "static_deflection")) {
        d = (iso_dimension){0, 1, 0};
        bare = imperial ? ISO_FT : 1;
    } else if (!strcmp(q, "isolator_weight")) {
        d = (iso_dimension){1, 1, -2};
        bare = imperial ? ISO_LBF : 1;
    }
    char part[2][128];
    size_t n0 = (size_t)(colon - range_s);
    if (n0 >= sizeof part[0] || strlen(colon + 1) >= sizeof part[1])
        return cli_usage_error(&cli_pareto_cmd, "--range: too long");
    memcpy(part[0], range_s, n0);
    part[0][n0] = 0;
    snprintf(part[1], sizeof part[1], "%s", colon + 1);
    for (int k = 0; k < 2; k++) {
        char msg[256];
        if (iso_units_parse(part[k], d, bare, &out[k], msg, sizeof msg) != ISO_OK)
            return cli_usage_error(&cli_pareto_cmd, "--range: \"%s\": %s", part[k], msg);
    }
    if (!(out[0] > 0 && out[0] < out[1]))
        return cli_usage_error(&cli_pareto_cmd, "--range: expected 0 < LO < HI, got \"%s\"", range_s);
    return 0;
}

/* 1 when the chains spread over MPI ranks. Never inside a pool task (a
 * batch case, in a forked worker or in a rank's own process): the other
 * ranks are not running this command, so a collective call would hang and
 * a rank > 0 would print nothing; nested, the command is the plain one. */
static int mpi_world(void)
{
    if (cli_pool_in_task()) return 0;
    cli_mpi_init();
    return cli_mpi_size() > 1;
}

/* The work directory of this run: DIR/.pareto-work-ID, or a new one under
 * $TMPDIR. ID is this process's pid, or under MPI rank 0's, so that every
 * rank writes its chains where rank 0 reads them (a shared file system). */
static long run_id(void)
{
    long id = (long)getpid();
    if (mpi_world()) {
        size_t one = 1;
        long *v = cli_mpi_bcast_list(&id, &one);
        if (cli_mpi_rank() > 0 && v) {
            id = v[0];
            free(v);
        }
    }
    return id;
}

static int make_work(char *work, size_t size)
{
    long id = run_id();
    if (outdir) {
        if (mkdir(outdir, 0777) != 0 && errno != EEXIST) {
            fprintf(stderr, "isotune pareto: cannot create %s: %s\n", outdir, strerror(errno));
            return EXIT_OUTPUT;
        }
        snprintf(work, size, "%s/.pareto-work-%ld", outdir, id);
        if (mkdir(work, 0777) != 0 && errno != EEXIST) {
            fprintf(stderr, "isotune pareto: cannot create %s: %s\n", work, strerror(errno));
            return EXIT_OUTPUT;
        }
        return 0;
    }
    const char *t = getenv("TMPDIR");
    if (mpi_world()) {
        snprintf(work, size, "%s/isotune-pareto-%ld", t && t[0] ? t : "/tmp", id);
        if (mkdir(work, 0700) == 0 || errno == EEXIST) return 0;
        fprintf(stderr, "isotune pareto: cannot create a work directory %s: %s\n", work, strerror(errno));
        return EXIT_OUTPUT;
    }
    snprintf(work, size, "%s/isotune-pareto-XXXXXX", t && t[0] ? t : "/tmp");
    if (!mkdtemp(work)) {
        fprintf(stderr, "isotune pareto: cannot create a work directory %s: %s\n", work, strerror(errno));
        return EXIT_OUTPUT;
    }
    return 0;
}

static void remove_work(const char *work, size_t n_chains)
{
    char p[PATH_MAX];
    for (size_t c = 0; c < n_chains; c++) {
        chain_path(p, sizeof p, work, c, 0);
        remove(p);
        chain_path(p, sizeof p, work, c, 1);
        remove(p);
    }
    rmdir(work);
}

int cmd_pareto(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_pareto_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (plot && (rc = cli_plot_check_input(&cli_pareto_cmd, plot, path))) return rc;
    if (json && csv) return cli_usage_error(&cli_pareto_cmd, "give --json or --csv, not both");
    iso_spec *spec;
    iso_model *model;
    spec_key0_ok = outdir && batch_spec_hash(path, "pareto", &spec_key0) == 0;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    iso_problem *p = NULL;
    iso_pareto *pa = NULL;
    char **paths = NULL;
    char work[PATH_MAX] = "";
    size_t n_chains = 0;
    if (!iso_spec_has_design(spec)) {
        fprintf(stderr, "isotune pareto: %s: the spec has no design: section (variables to trade)\n", path);
        rc = EXIT_INPUT;
        goto done;
    }
    iso_status st;
    if (!(p = cli_problem_setup("pareto", path, spec, &rc))) goto done;
    if (!(pa = iso_pareto_create())) {
        fprintf(stderr, "isotune pareto: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    /* The spec's settings are input (exit 2 if invalid), the command line's
     * overrides are usage (exit 1). */
    iso_pareto_settings set;
    char msg[1024];
    iso_spec_pareto_settings(spec, &set);
    if ((st = iso_pareto_settings_validate(&set, msg, sizeof msg)) != ISO_OK) {
        fprintf(stderr, "isotune pareto: %s: study.pareto: %s\n", path, msg);
        rc = cli_exit_code(st);
        goto done;
    }
    if (objectives_s) {
        const char *comma = strchr(objectives_s, ',');
        size_t na = comma ? (size_t)(comma - objectives_s) : 0;
        if (!comma || na >= sizeof set.objectives[0] || strlen(comma + 1) >= sizeof set.objectives[1]) {
            rc = cli_usage_error(&cli_pareto_cmd, "--objectives: expected A,B (two quantities), got \"%s\"", objectives_s);
            goto done;
        }
        char prev_b[sizeof set.objectives[1]];
        memcpy(prev_b, set.objectives[1], sizeof prev_b);
        memcpy(set.objectives[0], objectives_s, na);
        set.objectives[0][na] = 0;
        snprintf(set.objectives[1], sizeof set.objectives[1], "%s", comma + 1);
        /* The spec's range and reference belong to its own quantities. */
        if (strcmp(prev_b, set.objectives[1])) set.range[0] = set.range[1] = NAN;
        set.reference[0] = set.reference[1] = NAN;
    }
    if (points > 0) set.points = (int)points;
    if (chain > 0) set.chain = (int)chain;
    if (range_s && (rc = parse_range(spec, set.objectives[1], set.range))) goto done;
    if (iso_pareto_settings_validate(&set, msg, sizeof msg) != ISO_OK) {
        rc = cli_usage_error(&cli_pareto_cmd, "%s", msg);
        goto done;
    }
    /* SIGINT/SIGTERM from here stop the sweep (signals.h): the points done
     * so far and the one in flight (status interrupted) are printed. */
    cli_signals_begin(CLI_SIG_TOP);
    set.opt.interrupt = cli_signals_interrupt;
    if ((st = iso_pareto_setup(pa, p, &set)) != ISO_OK || (st = iso_pareto_anchors(pa)) != ISO_OK) {
        fprintf(stderr, "isotune pareto: %s: %s\n", path, iso_pareto_message(pa));
        rc = cli_signal_pending() ? EXIT_SIGNAL + cli_signal_pending() : cli_exit_code(st);
        goto done;
    }
    if (iso_pareto_summary_of(pa)->interrupted || cli_signal_pending()) {
        int sg = cli_signal_pending() ? cli_signal_pending() : SIGINT;
        fprintf(stderr, "isotune pareto: %s: interrupted by signal %d during the anchors: no point of the front "
                        "was computed\n", path, sg);
        rc = EXIT_SIGNAL + sg;
        goto done;
    }
    n_chains = iso_pareto_n_chains(pa);
    if ((rc = make_work(work, sizeof work))) {
        work[0] = 0;
        goto done;
    }
    run_ctx ctx = {pa, work};
    int *trc = calloc(n_chains, sizeof *trc);
    resumed = calloc(n_chains ? n_chains : 1, 1);
    if (outdir && run_key(path, &set, &resume_key) != 0) resume_key = 0;
    if (trc && resumed && outdir && resume_key) {
        size_t nr = 0;
        for (size_t c = 0; c < n_chains; c++) nr += (resumed[c] = (unsigned char)resume_chain(pa, c));
        /* A chain that did not read back whole may have left part of it in
         * pa: it runs again from its start, which overwrites every point. */
        if (nr)
            fprintf(stderr, "isotune pareto: resumed %zu of %zu chains from %s/.pareto-done\n", nr, n_chains,
                    outdir);
    }
    if (!trc || !resumed) {
        free(trc);
        fprintf(stderr, "isotune pareto: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    /* .mpi: under mpirun the chains spread over the ranks too; each reports
     * through its chain file and exit code only. */
    cli_pool_opts po = {(int)jobs, 0, isatty(STDERR_FILENO) ? progress : NULL, NULL, 1};
    int sig = cli_pool_run(n_chains, run_chain_task, &ctx, &po, trc);
    if (mpi_world() && cli_mpi_rank() > 0) {
        /* Rank 0 reads the chains and prints the front; the others are done
         * (and must not remove the work directory under it). */
        free(trc);
        work[0] = 0;
        rc = sig ? 128 + sig : EXIT_OK;
        goto done;
    }
    if (sig) {
        /* A second signal: at once. The first: the chains that came back
         * (finished, or ended at their interrupted point) make the result. */
        if (cli_pool_signals() > 1) _exit(EXIT_SIGNAL + sig);
        cli_signal_note(sig);
    }
    /* Every chain back from its file; a chain that could not run stops the
     * command with its worker's exit code (after a signal, the chains that
     * did not come back are left out: their points did not run). */
    for (size_t c = 0; c < n_chains && !rc; c++) {
        if (sig && trc[c] != 0) continue;
        if (trc[c] != 0) {
            fprintf(stderr, "isotune pareto: chain %zu did not finish (%s %d)\n", c,
                    trc[c] > 0 ? "exit code" : "pool status", trc[c]);
            rc = trc[c] > 0 ? trc[c] : EXIT_FAILED;
            break;
        }
        char cp[PATH_MAX];
        chain_path(cp, sizeof cp, work, c, 0);
        FILE *f = fopen(cp, "r");
        st = f ? iso_pareto_chain_read(pa, c, f) : ISO_ERR_IO;
        if (f) fclose(f);
        if (st != ISO_OK) {
            fprintf(stderr, "isotune pareto: %s: %s\n", cp, f ? iso_pareto_message(pa) : strerror(errno));
            rc = EXIT_OUTPUT;
        }
    }
    free(trc);
    if (rc) goto done;
    if ((st = iso_pareto_finish(pa)) != ISO_OK) {
        fprintf(stderr, "isotune pareto: %s\n", iso_pareto_message(pa));
        rc = cli_exit_code(st);
        goto done;
    }
    size_t np = iso_pareto_n_points(pa);
    /* The repair ran here, after the workers wrote their points' specs: a
     * repaired point's spec is written again, with the repaired design. */
    for (size_t i = 0; outdir && i < np && !rc; i++)
        if (iso_pareto_point_at(pa, i)->repaired) rc = write_spec(pa, i);
    if (rc) goto done;
    if (outdir) remove_stale_specs(pa);
    if (outdir) {
        paths = calloc(np, sizeof *paths);
        if (!paths) {
            fprintf(stderr, "isotune pareto: out of memory\n");
            rc = EXIT_OUTPUT;
            goto done;
        }
        for (size_t i = 0; i < np; i++) {
            /* a point with no design has no spec (none written, an earlier
             * run's removed): no path in any report, as the JSON's null */
            const iso_pareto_point *pt = iso_pareto_point_at(pa, i);
            if (!pt->ran || pt->outcome == ISO_OPT_INTERRUPTED) continue;
            if (!(paths[i] = malloc(PATH_MAX))) {
                fprintf(stderr, "isotune pareto: out of memory\n");
                rc = EXIT_OUTPUT;
                goto done;
            }
            spec_path(paths[i], PATH_MAX, i);
        }
    }
    cli_out out;
    if ((rc = cli_out_open(&out, "pareto", NULL))) goto done;
    const char *const *cp = (const char *const *)paths;
    st = json  ? iso_report_pareto_json(out.f, spec, pa, cp)
         : csv ? iso_report_pareto_csv(out.f, pa, cp)
               : iso_report_pareto_text(out.f, spec, pa, cp);
    rc = cli_out_finish(&out, "pareto", st);
    if (!rc && plot) rc = cli_plot_pareto(plot, spec, pa);
    /* A sweep in which no point found a feasible design has no front: that
     * is the outcome optimize calls infeasible, not a front. */
    if (!rc && !sig && !iso_pareto_summary_of(pa)->interrupted && iso_pareto_summary_of(pa)->n_front == 0) {
        fprintf(stderr, "isotune pareto: %s: none of the %zu points has a feasible design: no front (exit %d)\n",
                path, np, EXIT_INFEASIBLE);
        rc = EXIT_INFEASIBLE;
    }
    if (!rc && iso_pareto_summary_of(pa)->n_front_travel_unchecked) {
        /* as optimize warns: an unchecked design is not one without travel */
        size_t k = iso_pareto_summary_of(pa)->n_front_travel_unchecked;
        fprintf(stderr, "isotune pareto: %s: warning: the travel constraints of %zu front point%s are not checked by "
                        "time integration: %s\n", path, k, k == 1 ? "" : "s",
                iso_pareto_summary_of(pa)->travel_unchecked_why);
    }
    if (!rc && !sig && !iso_pareto_summary_of(pa)->interrupted && iso_pareto_summary_of(pa)->n_front_travel_exceeds) {
        size_t k = iso_pareto_summary_of(pa)->n_front_travel_exceeds;
        fprintf(stderr, "isotune pareto: %s: %zu front point%s exceed%s a travel limit by time integration (exit %d)\n",
                path, k, k == 1 ? "" : "s", k == 1 ? "s" : "", EXIT_TRAVEL_EXCEEDS);
        rc = EXIT_TRAVEL_EXCEEDS;
    }
    if (!rc && (sig || iso_pareto_summary_of(pa)->interrupted)) {
        int sg = sig ? sig : cli_signal_pending() ? cli_signal_pending() : SIGINT;
        fprintf(stderr, "isotune pareto: interrupted by signal %d: the points computed so far are reported "
                        "(status interrupted)\n", sg);
        rc = EXIT_SIGNAL + sg;
    }
done:
    cli_signals_end();
    free(resumed);
    resumed = NULL;
    if (work[0]) remove_work(work, n_chains);
    if (paths)
        for (size_t i = 0; i < iso_pareto_n_points(pa); i++) free(paths[i]);
    free(paths);
    iso_pareto_destroy(pa);
    iso_problem_destroy(p);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
