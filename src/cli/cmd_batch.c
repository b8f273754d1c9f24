/* isotune batch: many specs through one command, in worker processes (and
 * MPI ranks), resumable, with one record per case (batch.h). */
#include "batch.h"
#include "cli.h"
#include "mpi.h"
#include "plot.h"
#include "pool.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <json-c/json.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* The pareto command comes from another part of the tree; until it is linked
 * in, --task pareto says so instead of failing to link. */
#pragma weak cmd_pareto
int cmd_pareto(int argc, char **argv);

static const char *task_name, *outdir, *shard_arg, *plot;
static long jobs = 1;
static double case_timeout;
static const char *const task_choices[] = {"solve", "optimize", "pareto", "resonance", NULL};
static const cli_opt opts[] = {
    {"--task", CLI_CHOICE, &task_name, 0, 0, 0, task_choices, "solve, optimize, pareto or resonance"},
    {"--out", CLI_STRING, &outdir, 0, 0, 0, NULL, NULL},
    {"-j", CLI_INT, &jobs, 1, 1024, 0, NULL, NULL},
    {"--case-timeout", CLI_DOUBLE, &case_timeout, 0, 1e9, 1, NULL, "a time in seconds > 0"},
    {"--shard", CLI_STRING, &shard_arg, 0, 0, 0, NULL, NULL},
    {"--plot", CLI_STRING, &plot, 0, 0, 0, NULL, NULL},
};
const cli_command cli_batch_cmd = {
    "batch", "SPEC... --task solve|optimize|pareto|resonance --out DIR [-j N] [--case-timeout S] [--shard I/N]\n"
             "             [--plot FILE.svg]",
    "run one command over many specs: DIR/<stem>.json is what `isotune TASK SPEC --json`\n"
    "      prints, a failed case writes DIR/<stem>.error.json, DIR/summary.csv has a row per\n"
    "      case; a rerun skips the finished cases. Under mpirun the cases spread over the ranks;\n"
    "      --shard I/N (or a Slurm job array) runs the cases i with i % N == I",
    opts, sizeof opts / sizeof opts[0], 1, 1};

typedef struct {
    const char *spec;
    char *id; /* batch_spec_id: what a record names the spec by */
    char *stem;
    int fixed;   /* the stem DIR's files already give this spec */
    int dropped; /* the same file as an earlier case (another path to it) */
    uint64_t hash;
    int hash_ok;
    int mine;          /* in this shard */
    int rc;            /* this run's exit code, CLI_TASK_NOT_RUN if not run */
    char status[32];
    batch_row row;
} bcase;

typedef struct {
    bcase *cases;
    size_t n;
    long *todo; /* indices into cases */
    size_t n_todo;
    const char *dir, *task;
    unsigned mask;
    int (*run)(int argc, char **argv);
    int progress;
    double t0;
    size_t n_failed;
    pid_t pid;     /* of the batch process (its rank), not of the worker */
    size_t *order; /* case indices sorted by stem: the summary's row order */
} batch;

static volatile sig_atomic_t g_sig, g_nsig;

static void on_signal(int sig)
{
    if (!g_sig) g_sig = sig;
    /* A second signal outside the pool's run: at once. */
    if (++g_nsig > 1) _exit(EXIT_SIGNAL + sig);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- Cases and stems ---------------------------------------------------- */

static int by_spec(const void *a, const void *b)
{
    return strcmp(((const bcase *)a)->spec, ((const bcase *)b)->spec);
}

/* The stem of a spec path: its file name without .yaml/.yml, and with any
 * character other than [A-Za-z0-9._-] replaced by '_'; with_dir: the name
 * of its folder first, joined with '-' ("top" for none, "." or ".."). */
static char *make_stem(const char *spec, int with_dir)
{
    const char *slash = strrchr(spec, '/');
    const char *base = slash ? slash + 1 : spec;
    size_t blen = strlen(base);
    if (blen > 5 && !strcmp(base + blen - 5, ".yaml")) blen -= 5;
    else if (blen > 4 && !strcmp(base + blen - 4, ".yml")) blen -= 4;
    const char *dir = "";
    size_t dlen = 0;
    if (with_dir) {
        /* the folder's name: the path component before the file name */
        const char *end = slash ? slash : spec, *p = end;
        while (p > spec && p[-1] != '/') p--;
        dir = p;
        dlen = (size_t)(end - p);
        if (dlen == 0 || (dlen == 1 && *p == '.') || (dlen == 2 && p[0] == '.' && p[1] == '.')) {
            dir = "top";
            dlen = 3;
        }
    }
    size_t len = dlen + 1 + blen + 16;
    char *s = malloc(len);
    if (!s) return NULL;
    if (with_dir) snprintf(s, len, "%.*s-%.*s", (int)dlen, dir, (int)blen, base);
    else snprintf(s, len, "%.*s", (int)blen, base);
    for (char *c = s; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '.' ||
              *c == '-' || *c == '_'))
            *c = '_';
    if (s[0] == '.' || s[0] == 0) s[0] = '_'; /* never a hidden file (those are our temporaries) */
    /* "<X>.error" is reserved: its result <X>.error.json would be case X's
     * error file. Deterministically "<X>_error" (made unique below). */
    size_t sl = strlen(s);
    if (sl >= 6 && !strcmp(s + sl - 6, ".error")) s[sl - 6] = '_';
    return s;
}

/* A set of strings (the stems taken), open addressing; it only grows. */
typedef struct {
    const char **v;
    size_t cap, n;
} strset;

static int set_init(strset *S, size_t n)
{
    S->cap = 16;
    while (S->cap < 4 * n + 16) S->cap *= 2;
    S->n = 0;
    S->v = calloc(S->cap, sizeof *S->v);
    return S->v ? 0 : -1;
}

static size_t set_slot(const strset *S, const char *x)
{
    size_t i = (size_t)batch_fnv1a(BATCH_FNV_INIT, x, strlen(x)) & (S->cap - 1);
    while (S->v[i] && strcmp(S->v[i], x)) i = (i + 1) & (S->cap - 1);
    return i;
}

static int set_has(const strset *S, const char *x) { return S->v[set_slot(S, x)] != NULL; }

/* x must outlive the set. Capacity: set_init's n covers every insertion. */
static void set_add(strset *S, const char *x)
{
    size_t i = set_slot(S, x);
    if (!S->v[i] && 2 * (S->n + 1) < S->cap) {
        S->v[i] = x;
        S->n++;
    }
}

/* A stem that DIR's files (a record or the case's own error file) give to
 * a spec identity. */
typedef struct {
    char *stem, *id;
} known_stem;

static int by_known(const void *a, const void *b)
{
    const known_stem *x = a, *y = b;
    int c = strcmp(x->id, y->id);
    return c ? c : strcmp(x->stem, y->stem);
}

static void free_known(known_stem *k, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        free(k[i].stem);
        free(k[i].id);
    }
    free(k);
}

/* Every stem in DIR with the spec it belongs to (sorted by identity), so
 * that a spec keeps its stem whatever else a later batch is given. */
static known_stem *read_known(const char *dir, size_t *nk)
{
    *nk = 0;
    size_t cap = 16;
    known_stem *k = malloc(cap * sizeof *k);
    DIR *d = k ? opendir(dir) : NULL;
    if (!d) return k; /* no directory yet: nothing known */
    struct dirent *e;
    while ((e = readdir(d))) {
        const char *nm = e->d_name;
        size_t len = strlen(nm), sl;
        if (nm[0] == '.') continue;
        if (len > 5 && !strcmp(nm + len - 5, ".done")) sl = len - 5;
        else if (len > 11 && !strcmp(nm + len - 11, ".error.json")) sl = len - 11;
        else continue;
        char stem[4096], id[4096] = "";
        if (sl >= sizeof stem) continue;
        memcpy(stem, nm, sl);
        stem[sl] = 0;
        /* a stem of the old collision (see make_stem) is never given again */
        if (sl >= 6 && !strcmp(stem + sl - 6, ".error")) continue;
        batch_done dn;
        json_object *err, *v;
        if (nm[sl + 1] == 'd') {
            if (batch_read_done(dir, stem, &dn) != 0) continue;
            if (dn.path[0]) snprintf(id, sizeof id, "%s", dn.path);
            else if (dn.spec[0]) batch_spec_id(dn.spec, id, sizeof id); /* an older record */
        } else if ((err = batch_read_error(dir, stem))) {
            if (json_object_object_get_ex(err, "path", &v) && json_object_is_type(v, json_type_string))
                snprintf(id, sizeof id, "%s", json_object_get_string(v));
            else if (json_object_object_get_ex(err, "spec", &v) && json_object_is_type(v, json_type_string))
                batch_spec_id(json_object_get_string(v), id, sizeof id);
            json_object_put(err);
        }
        if (!id[0]) continue;
        if (*nk == cap) {
            known_stem *t = realloc(k, (cap *= 2) * sizeof *k);
            if (!t) break;
            k = t;
        }
        if (!(k[*nk].stem = strdup(stem)) || !(k[*nk].id = strdup(id))) {
            free(k[*nk].stem);
            break;
        }
        (*nk)++;
    }
    closedir(d);
    if (*nk) qsort(k, *nk, sizeof *k, by_known);
    return k;
}

static const bcase *g_sort_cases;
static int by_stem_ix(const void *a, const void *b)
{
    return strcmp(g_sort_cases[*(const size_t *)a].stem, g_sort_cases[*(const size_t *)b].stem);
}

/* Case indices ordered by a name, then by spec path. */
static char **g_sort_names;
static int by_name_ix(const void *a, const void *b)
{
    size_t i = *(const size_t *)a, j = *(const size_t *)b;
    int c = strcmp(g_sort_names[i], g_sort_names[j]);
    return c ? c : strcmp(g_sort_cases[i].spec, g_sort_cases[j].spec);
}

/* How many of the cases not fixed have each name: cnt[i] for case i. */
static void count_names(const bcase *c, size_t n, char **names, size_t *ix, size_t *cnt)
{
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (!c[i].fixed && !c[i].dropped) ix[m++] = i;
    g_sort_cases = c;
    g_sort_names = names;
    qsort(ix, m, sizeof *ix, by_name_ix);
    for (size_t a = 0, b; a < m; a = b) {
        for (b = a + 1; b < m && !strcmp(names[ix[a]], names[ix[b]]); b++) {}
        for (size_t k = a; k < b; k++) cnt[ix[k]] = b - a;
    }
}

/* Unique stems, stable across runs into the same DIR:
 * - a spec that DIR's files already name (by its absolute path) keeps
 *   that stem, whatever else this batch is given;
 * - any other takes its file name's stem, or "<folder>-<stem>" when that is
 *   shared by several of them or already taken in DIR;
 * - a name still shared or taken gets "-2", "-3", ... (the first free one,
 *   in the order of the paths; the first keeps the bare name if free).
 * Every stem is checked against every other before it is given, so no two
 * cases ever share one. */
static int assign_stems(bcase *c, size_t n, const known_stem *k, size_t nk)
{
    size_t *ix = malloc((n ? n : 1) * sizeof *ix), *cnt = calloc(n ? n : 1, sizeof *cnt);
    char **names = calloc(n ? n : 1, sizeof *names);
    strset U = {0};
    int rc = -1;
    if (!ix || !cnt || !names || set_init(&U, n + nk)) goto out;
    for (size_t i = 0; i < nk; i++) set_add(&U, k[i].stem); /* every stem DIR holds is taken */
    for (size_t i = 0; i < n; i++) {
        if (c[i].dropped) continue;
        known_stem key = {"", c[i].id};
        /* the first of this identity's stems (by_known: then by stem) */
        size_t lo = 0, hi = nk;
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (by_known(&k[mid], &key) < 0) lo = mid + 1;
            else hi = mid;
        }
        if (lo < nk && !strcmp(k[lo].id, c[i].id)) {
            if (!(c[i].stem = strdup(k[lo].stem))) goto out;
            c[i].fixed = 1;
        } else if (!(names[i] = make_stem(c[i].spec, 0))) {
            goto out;
        }
    }
    count_names(c, n, names, ix, cnt);
    for (size_t i = 0; i < n; i++) {
        if (c[i].fixed || c[i].dropped || (cnt[i] < 2 && !set_has(&U, names[i]))) continue;
        free(names[i]);
        if (!(names[i] = make_stem(c[i].spec, 1))) goto out;
    }
    count_names(c, n, names, ix, cnt);
    /* the names that are unique and free first, so that a "-2" never takes
     * a name that a spec has of its own */
    for (size_t i = 0; i < n; i++)
        if (!c[i].fixed && !c[i].dropped && cnt[i] < 2 && !set_has(&U, names[i])) {
            c[i].stem = names[i];
            names[i] = NULL;
            set_add(&U, c[i].stem);
        }
    for (size_t i = 0; i < n; i++) { /* in path order */
        if (c[i].fixed || c[i].dropped || c[i].stem) continue;
        if (!set_has(&U, names[i])) {
            c[i].stem = names[i];
            names[i] = NULL;
        } else {
            size_t len = strlen(names[i]) + 24;
            if (!(c[i].stem = malloc(len))) goto out;
            for (size_t j = 2;; j++) {
                snprintf(c[i].stem, len, "%s-%zu", names[i], j);
                if (!set_has(&U, c[i].stem)) break;
            }
        }
        set_add(&U, c[i].stem);
    }
    rc = 0;
out:
    for (size_t i = 0; names && i < n; i++) free(names[i]);
    free(names);
    free(ix);
    free(cnt);
    free(U.v);
    return rc;
}

static int by_id(const void *a, const void *b)
{
    size_t i = *(const size_t *)a, j = *(const size_t *)b;
    int c = strcmp(g_sort_cases[i].id, g_sort_cases[j].id);
    return c ? c : strcmp(g_sort_cases[i].spec, g_sort_cases[j].spec);
}

/* Identities, and one case per file: "a.yaml" and "./a.yaml" are one case
 * (the first path in sorted order), as they are one record. */
static int identify(bcase *c, size_t n)
{
    size_t *ix = malloc((n ? n : 1) * sizeof *ix);
    if (!ix) return -1;
    for (size_t i = 0; i < n; i++) {
        char id[4096];
        batch_spec_id(c[i].spec, id, sizeof id);
        if (!(c[i].id = strdup(id))) {
            free(ix);
            return -1;
        }
        ix[i] = i;
    }
    g_sort_cases = c;
    qsort(ix, n, sizeof *ix, by_id);
    for (size_t a = 1; a < n; a++)
        if (!strcmp(c[ix[a]].id, c[ix[a - 1]].id)) c[ix[a]].dropped = 1;
    free(ix);
    return 0;
}

/* Rank 0's stems to every rank (packed into longs, "" for a dropped case):
 * the other ranks do not read DIR, which another shard may be changing, so
 * every rank names each case's files alike. */
static int share_stems(bcase *c, size_t n, int rank)
{
    if (cli_mpi_size() < 2) return 0;
    size_t len = 0, nl;
    long *v = NULL;
    if (rank == 0) {
        for (size_t i = 0; i < n; i++) len += (c[i].dropped ? 0 : strlen(c[i].stem)) + 1;
        nl = (len + sizeof(long) - 1) / sizeof(long);
        if (!(v = calloc(nl ? nl : 1, sizeof *v))) return -1;
        char *p = (char *)v;
        for (size_t i = 0; i < n; i++) {
            const char *t = c[i].dropped ? "" : c[i].stem;
            memcpy(p, t, strlen(t) + 1);
            p += strlen(t) + 1;
        }
    }
    long *r = cli_mpi_bcast_list(v, &nl);
    if (!r) return -1;
    if (rank != 0) {
        const char *p = (const char *)r, *end = p + nl * sizeof(long);
        for (size_t i = 0; i < n; i++) {
            size_t l = p < end ? strnlen(p, (size_t)(end - p)) : 0;
            c[i].stem = NULL;
            c[i].dropped = !l || p + l >= end;
            if (!c[i].dropped && !(c[i].stem = strndup(p, l))) {
                free(r);
                return -1;
            }
            p += l + 1;
        }
    }
    free(r == v ? v : r);
    if (rank != 0) free(v);
    return 0;
}

/* --shard I/N, else the Slurm job array's slice, else the whole batch. */
static int get_shard(long *I, long *N)
{
    *I = 0;
    *N = 1;
    if (shard_arg) {
        char *end;
        errno = 0;
        *I = strtol(shard_arg, &end, 10);
        if (end == shard_arg || *end != '/') return -1;
        const char *s = end + 1;
        *N = strtol(s, &end, 10);
        if (end == s || *end || errno || *N < 1 || *I < 0 || *I >= *N) return -1;
        return 0;
    }
    const char *id = getenv("SLURM_ARRAY_TASK_ID"), *count = getenv("SLURM_ARRAY_TASK_COUNT");
    if (id && count) {
        const char *mn = getenv("SLURM_ARRAY_TASK_MIN"), *st = getenv("SLURM_ARRAY_TASK_STEP");
        long i = atol(id), c = atol(count), lo = mn ? atol(mn) : 0, step = st ? atol(st) : 1;
        if (step < 1) step = 1;
        if (c < 1 || i < lo || (i - lo) / step >= c) return -2;
        *I = (i - lo) / step;
        *N = c;
    }
    return 0;
}

/* ---- Files of a case ---------------------------------------------------- */

static void case_path(char *buf, size_t n, const char *dir, const char *stem, const char *suffix)
{
    snprintf(buf, n, "%s/%s%s", dir, stem, suffix);
}

/* Remove what an interrupted run of this case left: its temporaries
 * ".<stem>.<kind>.XXXXXX" (kind: json, error.json, done, err). */
static void remove_temporaries(const char *dir, const char *stem)
{
    DIR *d = opendir(dir);
    if (!d) return;
    size_t sl = strlen(stem);
    static const char *const kinds[] = {".json.", ".error.json.", ".done.", ".err."};
    struct dirent *e;
    while ((e = readdir(d))) {
        const char *nm = e->d_name;
        if (nm[0] != '.' || strncmp(nm + 1, stem, sl)) continue;
        const char *rest = nm + 1 + sl;
        for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
            size_t kl = strlen(kinds[k]);
            if (!strncmp(rest, kinds[k], kl) && strlen(rest + kl) == 6) {
                char p[8192];
                snprintf(p, sizeof p, "%s/%s", dir, nm);
                unlink(p);
                break;
            }
        }
    }
    closedir(d);
}

/* The summary's temporaries older than a minute (or all, when no other shard
 * can be writing one): what a killed run left. */
static void remove_summary_temporaries(const char *dir, int all)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    time_t now = time(NULL);
    while ((e = readdir(d))) {
        if (strncmp(e->d_name, ".summary.csv.", 13) || strlen(e->d_name) != 19) continue;
        char p[8192];
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        struct stat sb;
        if (all || (stat(p, &sb) == 0 && now - sb.st_mtime > 60)) unlink(p);
    }
    closedir(d);
}

static char *json_text(json_object *o)
{
    const char *s = json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED |
                                                          JSON_C_TO_STRING_NOSLASHESCAPE);
    if (!s) return NULL;
    size_t n = strlen(s);
    char *t = malloc(n + 2);
    if (!t) return NULL;
    memcpy(t, s, n);
    t[n] = '\n';
    t[n + 1] = 0;
    return t;
}

/* DIR/<stem>.error.json: the case, its spec, task, status, exit code (or
 * null) and message. */
static int write_error(const batch *B, const bcase *c, const char *status, int exit_code, const char *message)
{
    char path[8192];
    case_path(path, sizeof path, B->dir, c->stem, ".error.json");
    json_object *o = json_object_new_object();
    if (!o) return EXIT_OUTPUT;
    json_object_object_add(o, "case", json_object_new_string(c->stem));
    json_object_object_add(o, "spec", json_object_new_string(c->spec));
    /* the stem's owner: a rerun given other specs keeps this stem for it */
    json_object_object_add(o, "path", json_object_new_string(c->id));
    json_object_object_add(o, "task", json_object_new_string(B->task));
    json_object_object_add(o, "status", json_object_new_string(status));
    json_object_object_add(o, "exit_code", exit_code != INT_MIN ? json_object_new_int(exit_code) : NULL);
    json_object_object_add(o, "message", json_object_new_string(message));
    char *text = json_text(o);
    json_object_put(o);
    if (!text) return EXIT_OUTPUT;
    int rc = batch_write_file(path, text, 1);
    free(text);
    return rc;
}

/* Exit codes after which a case is finished: its result is what the
 * command gives for this spec, and running it again gives the same. Others
 * (out of memory, a crash, a timeout, a signal) are tried again. */
static int final_code(int rc)
{
    return rc == EXIT_OK || rc == EXIT_NOT_PROVEN || rc == EXIT_PUBLISHED_DIFFERS || rc == EXIT_INPUT || rc == EXIT_UNSOLVABLE ||
           rc == EXIT_UNSUPPORTED || rc == EXIT_INFEASIBLE || rc == EXIT_FAILED || rc == EXIT_RESONANCE_UNSTABLE ||
           rc == EXIT_TRAVEL_EXCEEDS;
}

/* Done, with the command's report and no error file: a success, and the
 * outcomes that are results rather than failures (8: feasible, not proven
 * optimal; 10: a published figure not reproduced; 11: resonance unstable
 * in the operating range, and 12: a travel figure beyond its limit by
 * time integration, which the batch's exit code reports). */
static int done_code(int rc)
{
    return rc == EXIT_OK || rc == EXIT_NOT_PROVEN || rc == EXIT_PUBLISHED_DIFFERS || rc == EXIT_RESONANCE_UNSTABLE ||
           rc == EXIT_TRAVEL_EXCEEDS;
}

/* What a command says for an exit code when it printed nothing on stderr. */
static const char *default_message(int rc)
{
    switch (rc) {
    case EXIT_INFEASIBLE: return "optimize: infeasible (no feasible point found)";
    case EXIT_FAILED: return "optimize: failed (the optimizer broke down)";
    default: return "failed";
    }
}

static void trim(char *s)
{
    size_t n = strlen(s);
    while (n && (s[n - 1] == '\n' || s[n - 1] == '\r' || s[n - 1] == ' ')) s[--n] = 0;
}

/* ---- One case (in a worker) --------------------------------------------- */

/* Run the command as `isotune TASK SPEC --json` with stdout going to a
 * temporary file in DIR and stderr to another; then publish: the report
 * (renamed into place), the error file, and last the case record. */
static int run_case(size_t t, void *user)
{
    batch *B = user;
    bcase *c = &B->cases[B->todo[t]];
    char res[8192], done[8192], otmp[8192], etmp[8192];
    char err[8192];
    case_path(res, sizeof res, B->dir, c->stem, ".json");
    case_path(done, sizeof done, B->dir, c->stem, ".done");
    case_path(err, sizeof err, B->dir, c->stem, ".error.json");
    /* Not finished until the new record is written; and nothing of an
     * earlier run stays (a result of the spec before it changed would be
     * shown for a case that now times out, is interrupted or crashes). */
    unlink(done);
    unlink(res);
    unlink(err);
    uint64_t h = 0;
    int hash_ok = batch_spec_hash(c->spec, B->task, &h) == 0;

    snprintf(otmp, sizeof otmp, "%s/.%s.json.XXXXXX", B->dir, c->stem);
    snprintf(etmp, sizeof etmp, "%s/.%s.err.XXXXXX", B->dir, c->stem);
    int ofd = mkstemp(otmp);
    int efd = ofd >= 0 ? mkstemp(etmp) : -1;
    if (ofd < 0 || efd < 0) {
        fprintf(stderr, "isotune batch: cannot write in %s: %s\n", B->dir, strerror(errno));
        if (ofd >= 0) {
            close(ofd);
            unlink(otmp);
        }
        return EXIT_OUTPUT;
    }
    mode_t um = umask(0);
    umask(um);
    (void)fchmod(ofd, 0666 & ~um);

    int rc;
    if (!B->run) {
        dprintf(efd, "isotune batch: --task %s: this isotune has no %s command\n", B->task, B->task);
        rc = EXIT_USAGE;
    } else {
        fflush(stdout);
        fflush(stderr);
        int save1 = dup(STDOUT_FILENO), save2 = dup(STDERR_FILENO);
        dup2(ofd, STDOUT_FILENO);
        dup2(efd, STDERR_FILENO);
        /* "--": a spec named "-x.yaml" is a spec, not an option */
        char *argv[] = {"--json", "--", (char *)c->spec, NULL};
        rc = B->run(3, argv);
        if (fflush(stdout) != 0 && rc == 0) rc = EXIT_OUTPUT;
        fflush(stderr);
        clearerr(stdout);
        if (save1 >= 0) {
            dup2(save1, STDOUT_FILENO);
            close(save1);
        }
        if (save2 >= 0) {
            dup2(save2, STDERR_FILENO);
            close(save2);
        }
    }
    close(efd);
    char *msg = batch_read_text(etmp);
    unlink(etmp);
    if (msg) trim(msg);

    /* The report: for a success, and for optimize's infeasible/failed
     * outcomes, which print it too. It must be one JSON object: a command
     * that exits 0 with an empty or broken report (a rank that printed
     * nothing) is a crash, never a success. */
    int success = done_code(rc);
    int have_report = 0;
    if (success || rc == EXIT_INFEASIBLE || rc == EXIT_FAILED) {
        json_object *rep = json_object_from_file(otmp);
        have_report = rep && json_object_is_type(rep, json_type_object);
        json_object_put(rep);
    }
    if (success && !have_report) {
        char m[9000];
        snprintf(m, sizeof m, "the command exited %d but printed no valid JSON report%s%s", rc,
                 msg && *msg ? "; stderr: " : "", msg && *msg ? msg : "");
        free(msg);
        msg = strdup(m);
        rc = BATCH_RC_CRASHED;
    }
    if (have_report) {
        /* The directory is synced with the final summary. */
        if (fsync(ofd) != 0 || close(ofd) != 0 || rename(otmp, res) != 0) {
            int e = errno;
            unlink(otmp);
            free(msg);
            msg = NULL;
            char m[9000];
            snprintf(m, sizeof m, "isotune batch: cannot write %s: %s", res, strerror(e));
            rc = EXIT_OUTPUT;
            msg = strdup(m);
        }
    } else {
        close(ofd);
        unlink(otmp);
        unlink(res); /* an older result of a spec that changed */
    }
    if (rc > EXIT_SIGNAL && rc < EXIT_SIGNAL + 65) {
        /* The command stopped on the batch's own stop (pareto's chains catch
         * it): not finished, nothing recorded; the pool sees the worker die
         * by that signal and a resume computes the case again. */
    } else if (!done_code(rc)) {
        if (write_error(B, c, batch_status_name(rc), rc == BATCH_RC_CRASHED ? INT_MIN : rc,
                        msg && *msg ? msg : default_message(rc))) {
            free(msg);
            return EXIT_OUTPUT;
        }
    }
    /* 8 and 10 are done, with no error file: the line on stderr that says
     * why goes into the record (one line), for the message column. */
    char why[4200] = "";
    if ((rc == EXIT_NOT_PROVEN || rc == EXIT_PUBLISHED_DIFFERS || rc == EXIT_RESONANCE_UNSTABLE ||
         rc == EXIT_TRAVEL_EXCEEDS) && msg) {
        size_t k = 0;
        for (const char *q = msg; *q && k + 3 < sizeof why; q++) {
            if (*q == '\n') {
                why[k++] = ';';
                why[k++] = ' ';
            } else if (*q != '\r') {
                why[k++] = *q;
            }
        }
        why[k] = 0;
    }
    free(msg);
    if (final_code(rc) && hash_ok) {
        char rec[17000], host[256] = "";
        if (gethostname(host, sizeof host - 1) != 0) snprintf(host, sizeof host, "?");
        snprintf(rec, sizeof rec,
                 "isotune-batch 1\nhash %016llx\ntask %s\nversion %s\nstatus %s\nexit_code %d\nspec %s\npath %s\n"
                 "ran_on %s rank %d pid %ld\n%s%s%s",
                 (unsigned long long)h, B->task, iso_build_id(), batch_status_name(rc), rc, c->spec, c->id, host,
                 cli_mpi_rank(), (long)B->pid, why[0] ? "message " : "", why, why[0] ? "\n" : "");
        /* One fsync per case, the report's (before its rename: a report
         * is never partial). The record is renamed without one: lost or
         * torn by a crash of the machine, it does not parse or is missing,
         * and the case is only computed again. The final summary syncs the
         * directory. */
        if (batch_write_file(done, rec, 0)) return EXIT_OUTPUT;
    }
    return rc;
}

/* ---- The parent: summary and progress ----------------------------------- */

/* Stopped by our own SIGINT/SIGTERM: a forked worker that died of it, or a
 * rank's in-process case whose command stopped on it (128 + N). */
static int interrupted_rc(int rc)
{
    return (rc == CLI_TASK_KILLED && (g_sig || cli_pool_stopping())) || (rc > EXIT_SIGNAL && rc < EXIT_SIGNAL + 65);
}

/* A case's row: what DIR's files say (batch_row_from_dir, as collect reads
 * them), else what this run saw, else pending. */
static void refresh_row(batch *B, bcase *c)
{
    const char *status = "pending";
    if (c->rc != CLI_TASK_NOT_RUN) status = interrupted_rc(c->rc) ? "interrupted" : batch_status_name(c->rc);
    snprintf(c->status, sizeof c->status, "%s", status);
    c->row.stem = c->stem;
    c->row.spec = c->spec;
    c->row.task = B->task;
    c->row.status = c->status;
    c->row.exit_code = c->rc >= 0 && !interrupted_rc(c->rc) && c->rc != BATCH_RC_CRASHED ? c->rc : INT_MIN;
    batch_row_from_dir(B->dir, &c->row, B->mask, c->hash_ok ? &c->hash : NULL);
}

static int write_summary(batch *B, int durable)
{
    batch_row *rows = malloc((B->n ? B->n : 1) * sizeof *rows);
    if (!rows) return EXIT_OUTPUT;
    for (size_t i = 0; i < B->n; i++) rows[i] = B->cases[B->order[i]].row;
    char path[8192];
    snprintf(path, sizeof path, "%s/summary.csv", B->dir);
    int rc = batch_write_summary(path, "batch", rows, B->n, B->mask, 0, durable);
    free(rows);
    return rc;
}

/* 42 s, 3:07, 1:02:03 */
static void hms(double t, char *buf, size_t n)
{
    long s = (long)(t + 0.5);
    if (s < 60) snprintf(buf, n, "%ld s", s);
    else if (s < 3600) snprintf(buf, n, "%ld:%02ld", s / 60, s % 60);
    else snprintf(buf, n, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
}

static void progress(batch *B, size_t done, size_t total)
{
    if (!B->progress) return;
    double el = now_s() - B->t0;
    double eta = done ? el / (double)done * (double)(total - done) : 0;
    char bar[31];
    size_t w = total ? 30 * done / total : 30;
    for (size_t i = 0; i < 30; i++) bar[i] = i < w ? '#' : '.';
    bar[30] = 0;
    char t_el[32], t_eta[32];
    hms(el, t_el, sizeof t_el);
    hms(eta, t_eta, sizeof t_eta);
    fprintf(stderr, "\r[%s] %zu/%zu cases", bar, done, total);
    if (B->n_failed) fprintf(stderr, ", %zu failed", B->n_failed);
    fprintf(stderr, ", %s", t_el);
    if (done && done < total) fprintf(stderr, ", ETA %s  ", t_eta);
    else fprintf(stderr, "            ");
    if (done == total) fputc('\n', stderr);
    fflush(stderr);
}

static void on_done(size_t t, int rc, size_t n_done, size_t n_total, void *user)
{
    batch *B = user;
    bcase *c = &B->cases[B->todo[t]];
    c->rc = rc;
    if (rc < 0) {
        /* The worker did not finish: nothing of it may stay but a record
         * of why (a time limit, a crash; not our own stop). */
        remove_temporaries(B->dir, c->stem);
        char m[256];
        if (rc == CLI_TASK_TIMEOUT) {
            snprintf(m, sizeof m, "ran past --case-timeout %g s and was killed", case_timeout);
            write_error(B, c, "timeout", INT_MIN, m);
        } else if (rc == CLI_TASK_KILLED && !interrupted_rc(rc)) {
            write_error(B, c, "killed", INT_MIN, "the worker was killed by a signal");
        } else if (rc == CLI_TASK_FORK_FAILED) {
            write_error(B, c, "fork_failed", INT_MIN, "the worker process could not be started");
        }
    }
    if (interrupted_rc(rc)) {
        /* No record (a rerun computes it), but an error file: collect lists
         * the case as summary.csv does, not as if it never was. */
        int sg = g_sig ? (int)g_sig : cli_pool_stopping() ? cli_pool_stopping() : rc - EXIT_SIGNAL;
        char m[256];
        snprintf(m, sizeof m, "stopped by signal %d before it finished; a rerun computes it", sg);
        write_error(B, c, "interrupted", INT_MIN, m);
    }
    /* A feasible optimum without a proof is done, not failed: its report
     * is the result, and summary.csv gives its status. */
    if (!done_code(rc) && !interrupted_rc(rc)) B->n_failed++;
    refresh_row(B, c);
    write_summary(B, 0);
    progress(B, n_done, n_total);
}

static void free_batch(batch *B)
{
    for (size_t i = 0; i < B->n; i++) {
        free(B->cases[i].stem);
        free(B->cases[i].id);
        batch_row_free(&B->cases[i].row);
    }
    free(B->cases);
    free(B->todo);
    free(B->order);
}

static int mkdirs(const char *dir)
{
    char p[4096];
    if (snprintf(p, sizeof p, "%s", dir) >= (int)sizeof p) {
        errno = ENAMETOOLONG;
        return -1;
    }
    for (char *s = p + 1; *s; s++)
        if (*s == '/') {
            *s = 0;
            if (mkdir(p, 0777) != 0 && errno != EEXIST) return -1;
            *s = '/';
        }
    if (mkdir(p, 0777) != 0 && errno != EEXIST) return -1;
    struct stat sb;
    if (stat(p, &sb) != 0) return -1;
    if (!S_ISDIR(sb.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

int cmd_batch(int argc, char **argv)
{
    /* SPEC... : as many positional arguments as there are. */
    cli_command cmd = cli_batch_cmd;
    cmd.npos_max = argc > 0 ? argc : 1;
    const char **pos = calloc((size_t)cmd.npos_max, sizeof *pos);
    if (!pos) {
        fprintf(stderr, "isotune batch: out of memory\n");
        return EXIT_OUTPUT;
    }
    int rc = cli_parse(&cmd, argc, argv, pos);
    if (rc) {
        free(pos);
        return rc < 0 ? EXIT_OK : rc;
    }
    long shard_i, shard_n;
    int sh = get_shard(&shard_i, &shard_n);
    if (!task_name) rc = cli_usage_error(&cmd, "--task solve|optimize|pareto|resonance is required");
    else if (!outdir) rc = cli_usage_error(&cmd, "--out DIR is required");
    else if (plot && cli_plot_check(&cmd, plot)) rc = EXIT_USAGE;
    /* Refused before any case runs: the figure is of solve's gross weight
     * and weight fraction (docs/plots.md), which the other tasks lack. */
    else if (plot && strcmp(task_name, "solve"))
        rc = cli_usage_error(&cmd, "--plot draws the isolator weight fraction against the gross weight of "
                                   "--task solve cases; --task %s has no such figure", task_name);
    else if (sh == -1) rc = cli_usage_error(&cmd, "--shard expects I/N with 0 <= I < N, got '%s'", shard_arg);
    else if (sh == -2)
        rc = cli_usage_error(&cmd, "SLURM_ARRAY_TASK_ID=%s is outside the array (SLURM_ARRAY_TASK_MIN, _COUNT, _STEP)",
                             getenv("SLURM_ARRAY_TASK_ID"));
    if (!rc && !strcmp(task_name, "pareto") && !cmd_pareto)
        rc = cli_usage_error(&cmd, "--task pareto: this isotune has no pareto command");
    if (rc) {
        free(pos);
        return rc;
    }

    batch B;
    memset(&B, 0, sizeof B);
    B.dir = outdir;
    B.task = task_name;
    B.pid = getpid();
    B.mask = (unsigned)batch_task_bit(task_name);
    B.run = !strcmp(task_name, "solve")       ? cmd_solve
            : !strcmp(task_name, "optimize")  ? cmd_optimize
            : !strcmp(task_name, "resonance") ? cmd_resonance
                                              : cmd_pareto;

    /* The cases: the specs given, each once, in sorted order. */
    size_t np = 0;
    while (np < (size_t)cmd.npos_max && pos[np]) np++;
    /* A case is read again to resume it and hashed to know it is the same:
     * standard input can be neither (it wrote a result and no record, so
     * collect lost it and every rerun computed it again). */
    for (size_t i = 0; i < np; i++)
        if (!strcmp(pos[i], "-")) {
            free(pos);
            return cli_usage_error(&cli_batch_cmd, "'-' (standard input) cannot be a batch case: a batch reads its "
                                                   "cases again to resume them; save the spec to a file");
        }
    B.cases = calloc(np, sizeof *B.cases);
    if (!B.cases) {
        free(pos);
        fprintf(stderr, "isotune batch: out of memory\n");
        return EXIT_OUTPUT;
    }
    for (size_t i = 0; i < np; i++) B.cases[i].spec = pos[i];
    free(pos);
    qsort(B.cases, np, sizeof *B.cases, by_spec);
    for (size_t i = 0; i < np; i++)
        if (!B.n || strcmp(B.cases[B.n - 1].spec, B.cases[i].spec)) B.cases[B.n++] = B.cases[i];

    cli_mpi_init();
    int rank = cli_mpi_rank();
    /* The stems: rank 0 reads DIR, the others get them from it. */
    int bad = identify(B.cases, B.n);
    if (!bad && rank == 0) {
        size_t nk;
        known_stem *known = read_known(B.dir, &nk);
        bad = !known || assign_stems(B.cases, B.n, known, nk);
        free_known(known, nk);
    }
    if (!bad) bad = share_stems(B.cases, B.n, rank);
    if (!bad) { /* one case per file */
        size_t m = 0;
        for (size_t i = 0; i < B.n; i++) {
            if (B.cases[i].dropped) {
                free(B.cases[i].stem);
                free(B.cases[i].id);
            } else {
                B.cases[m++] = B.cases[i];
            }
        }
        B.n = m;
        bad = !(B.order = malloc((B.n ? B.n : 1) * sizeof *B.order));
    }
    if (bad) {
        fprintf(stderr, "isotune batch: out of memory\n");
        free_batch(&B);
        if (cli_mpi_size() > 1) cli_mpi_abort(EXIT_OUTPUT);
        return EXIT_OUTPUT;
    }
    /* summary.csv in the order of the stems, as collect prints them */
    for (size_t i = 0; i < B.n; i++) B.order[i] = i;
    g_sort_cases = B.cases;
    qsort(B.order, B.n, sizeof *B.order, by_stem_ix);
    /* `srun -n K isotune batch` without MPI (no --mpi=pmix, or an isotune
     * built without it) starts K independent copies: each takes its slice,
     * as if given --shard PROCID/K, instead of all running every case. */
    const char *step_n = getenv("SLURM_STEP_NUM_TASKS"), *procid = getenv("SLURM_PROCID");
    if (cli_mpi_size() == 1 && !shard_arg && shard_n == 1 && step_n && procid && atol(step_n) > 1 &&
        atol(procid) >= 0 && atol(procid) < atol(step_n)) {
        shard_i = atol(procid);
        shard_n = atol(step_n);
    }
    if (rank == 0 && mkdirs(B.dir) != 0) {
        fprintf(stderr, "isotune batch: cannot create %s: %s\n", B.dir, strerror(errno));
        free_batch(&B);
        if (cli_mpi_size() > 1) cli_mpi_abort(EXIT_OUTPUT);
        return EXIT_OUTPUT;
    }

    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);

    /* Rank 0 decides what is left to do; every rank gets the same list. */
    B.todo = malloc((B.n ? B.n : 1) * sizeof *B.todo);
    if (!B.todo) {
        fprintf(stderr, "isotune batch: out of memory\n");
        free_batch(&B);
        return EXIT_OUTPUT;
    }
    if (rank == 0) {
        remove_summary_temporaries(B.dir, shard_n == 1);
        for (size_t i = 0; i < B.n; i++) {
            bcase *c = &B.cases[i];
            c->rc = CLI_TASK_NOT_RUN;
            c->mine = (long)(i % (size_t)shard_n) == shard_i;
            c->hash_ok = batch_spec_hash(c->spec, B.task, &c->hash) == 0;
            if (c->mine) remove_temporaries(B.dir, c->stem);
            refresh_row(&B, c);
            batch_done d;
            /* Finished: a record for today's spec, and the report it
             * promises (a record without one is from a crash of the
             * machine between the two renames). */
            char res[8192];
            struct stat sb;
            case_path(res, sizeof res, B.dir, c->stem, ".json");
            int finished = c->hash_ok && batch_read_done(B.dir, c->stem, &d) == 0 && d.hash == c->hash &&
                           (!(done_code(d.exit_code) || d.exit_code == EXIT_INFEASIBLE || d.exit_code == EXIT_FAILED) ||
                            stat(res, &sb) == 0);
            if (c->mine && !finished) {
                /* To be computed: what an earlier run left of it goes now,
                 * in the parent, not in the worker (one killed at once by
                 * --case-timeout never gets that far), so that a timeout,
                 * an interrupt or a crash never shows the old result. */
                static const char *const old[] = {".done", ".json", ".error.json"};
                for (size_t k = 0; k < 3; k++) {
                    case_path(res, sizeof res, B.dir, c->stem, old[k]);
                    unlink(res);
                }
                refresh_row(&B, c);
                B.todo[B.n_todo++] = (long)i;
            }
        }
    }
    size_t nt = B.n_todo;
    long *todo = cli_mpi_bcast_list(B.todo, &nt);
    if (todo != B.todo) {
        free(B.todo);
        B.todo = todo;
        B.n_todo = nt;
    }

    int *rcs = malloc((B.n_todo ? B.n_todo : 1) * sizeof *rcs);
    if (!rcs) {
        fprintf(stderr, "isotune batch: out of memory\n");
        free_batch(&B);
        return EXIT_OUTPUT;
    }
    int stop = 0;
    if (rank == 0) {
        if ((rc = write_summary(&B, 0))) {
            free(rcs);
            free_batch(&B);
            if (cli_mpi_size() > 1) cli_mpi_abort(rc);
            return rc;
        }
        B.progress = isatty(STDERR_FILENO);
        B.t0 = now_s();
        progress(&B, 0, B.n_todo);
    }
    cli_pool_opts po = {(int)jobs, case_timeout, on_done, &B, 1};
    /* Under MPI every rank must enter the run (it is collective). */
    if (!g_sig || cli_mpi_size() > 1) stop = cli_pool_run(B.n_todo, run_case, &B, &po, rcs);
    if (rank != 0) { /* rank 0 keeps the books */
        free(rcs);
        free_batch(&B);
        sigaction(SIGINT, &old_int, NULL);
        sigaction(SIGTERM, &old_term, NULL);
        return EXIT_OK;
    }
    if (getenv("ISOTUNE_BATCH_TIME")) /* for scripts/bench_batch.sh */
        fprintf(stderr, "isotune batch: %zu cases in %.4f s\n", B.n_todo, now_s() - B.t0);
    if (!stop) stop = g_sig;
    if (stop && !g_sig) g_sig = stop;
    g_nsig = stop ? 1 : 0; /* from here, a further signal exits at once */

    /* Every case of the run that did not finish leaves no temporary. */
    for (size_t t = 0; t < B.n_todo; t++) {
        bcase *c = &B.cases[B.todo[t]];
        if (rcs[t] < 0) remove_temporaries(B.dir, c->stem);
    }
    /* The final summary: every case as the directory has it now (another
     * shard may have finished some). */
    size_t n_bad = 0, n_unstable = 0, n_travel = 0;
    for (size_t i = 0; i < B.n; i++) {
        bcase *c = &B.cases[i];
        refresh_row(&B, c);
        /* not_proven: done, with its report (a feasible optimum without a
         * proof); unstable (resonance): done, and the exit code says so */
        const char *st = c->row.status ? c->row.status : c->status;
        if (c->mine && !strcmp(st, "unstable")) n_unstable++;
        else if (c->mine && !strcmp(st, "travel_exceeds")) n_travel++;
        else if (c->mine && strcmp(st, "ok") && strcmp(st, "not_proven") && strcmp(st, "published_differs")) n_bad++;
    }
    rc = write_summary(&B, 1);
    if (B.progress && B.n_todo && stop) fputc('\n', stderr);
    if (stop) {
        fprintf(stderr, "isotune batch: stopped by signal %d; the cases in flight are not marked done "
                        "(a rerun with the same --out computes them)\n", stop);
        rc = EXIT_SIGNAL + stop;
    } else if (!rc && n_bad) {
        rc = EXIT_SOME_FAILED;
    } else if (!rc && n_unstable) {
        /* every case done, and some resonance case unstable in its
         * operating range: the command's own code (failures take 7) */
        rc = EXIT_RESONANCE_UNSTABLE;
    } else if (!rc && n_travel) {
        /* every case done, and some optimum's travel beyond its limit by
         * time integration: optimize's own code (failures take 7) */
        rc = EXIT_TRAVEL_EXCEEDS;
    }
    if (plot && !stop && rc != EXIT_OUTPUT) { /* the summary figure over every case (plot.h) */
        json_object *rows = json_object_new_array();
        for (size_t i = 0; rows && i < B.n; i++) json_object_array_add(rows, batch_json_row(&B.cases[i].row, B.mask));
        int prc = cli_plot_batch(plot, rows);
        if (prc && !rc) rc = prc;
    }
    free(rcs);
    free_batch(&B);
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    return rc;
}
