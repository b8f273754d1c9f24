/* test_spec: the YAML spec parser (src/spec.c, src/yamltree.c).
 *
 *  1. Every tests/data/bad/NAME.yaml carries its expectation in its first lines:
 *       # expect-status: ISO_ERR_SPEC
 *       # expect-exit: 2
 *       # expect-where: LINE:COL      (0:0 if none)
 *       # expect-key: rotor.blades    (empty if none)
 *       # expect-message: must be between
 *     and optionally, anywhere, "# parser-issue: ..." (a known shortcoming of
 *     the parser: the expectation is what a human needs, so the file fails
 *     until src/ is fixed). Model/solve statuses (ISO_ERR_SINGULAR, ...) are
 *     checked by building the model and running iso_solve.
 *  2. Hostile inputs built in memory: a 2,000,000-number hub, a 200,000-point
 *     at: list, an alias bomb, deep nesting, empty input, a missing file.
 *  3. Positive checks: every problems/kaman1968/case*.yaml loads and builds;
 *     si vs imperial, weight vs mass, relative_to frames, davi2d repetition
 *     and naming, tune: N/rev, explicit upper + lower vs the aircraft form.
 *  4. Regressions: a dual bar's `absorber: below` past its bound is refused at
 *     absorber: (never answered with the other branch); out of memory at every
 *     allocation of a load is ISO_ERR_NOMEM "out of memory", never I/O.
 *
 * argv[1] is the source root. Ends with "N passed, N failed".
 */
#include "internal.h" /* iso_alloc_fail_after */
#include "spec_units.h" /* spec_fmt_qty, spec_si_text */
#include "isotune.h"
#include "testutil.h"

#include <ctype.h>
#include <dirent.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SLUG 14.593902937206 /* kg */
#define FT 0.3048            /* m */
#define LBF 4.4482216152605  /* N */
#define PI 3.14159265358979323846

/* ------------------------------------------------------------------------ */
/* Small helpers                                                             */

typedef struct {
    char *s;
    size_t n, cap;
} sbuf;

static void sb_add(sbuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int len = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (len < 0) return;
    if (b->n + (size_t)len + 1 > b->cap) {
        size_t nc = b->cap ? b->cap : 4096;
        while (nc < b->n + (size_t)len + 1) nc *= 2;
        char *ns = realloc(b->s, nc);
        if (!ns) {
            fprintf(stderr, "test_spec: out of memory\n");
            exit(2);
        }
        b->s = ns;
        b->cap = nc;
    }
    va_start(ap, fmt);
    vsnprintf(b->s + b->n, b->cap - b->n, fmt, ap);
    va_end(ap);
    b->n += (size_t)len;
}

static void sb_free(sbuf *b)
{
    free(b->s);
    b->s = NULL;
    b->n = b->cap = 0;
}

static char *read_text(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    sbuf b = {0};
    char chunk[8192];
    size_t got;
    sb_add(&b, "%s", "");
    while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
        sb_add(&b, "%.*s", (int)got, chunk);
    }
    fclose(f);
    if (len) *len = b.n;
    return b.s;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Sorted names in dir starting with prefix and ending with suffix. */
static size_t list_dir(const char *dir, const char *prefix, const char *suffix, char ***out)
{
    *out = NULL;
    DIR *d = opendir(dir);
    if (!d) return 0;
    size_t n = 0, cap = 0;
    char **names = NULL;
    struct dirent *e;
    size_t lp = strlen(prefix), ls = strlen(suffix);
    while ((e = readdir(d))) {
        size_t L = strlen(e->d_name);
        if (L < lp + ls || strncmp(e->d_name, prefix, lp) || strcmp(e->d_name + L - ls, suffix))
            continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            names = realloc(names, cap * sizeof *names);
            if (!names) exit(2);
        }
        names[n] = malloc(L + 1);
        if (!names[n]) exit(2);
        memcpy(names[n], e->d_name, L + 1);
        n++;
    }
    closedir(d);
    if (n) qsort(names, n, sizeof *names, cmp_str);
    *out = names;
    return n;
}

static void free_names(char **names, size_t n)
{
    for (size_t i = 0; i < n; i++) free(names[i]);
    free(names);
}

/* Case-insensitive: does word occur in s with no letter/digit on either side? */
static int has_word(const char *s, const char *word)
{
    size_t L = strlen(word);
    for (const char *p = s; *p; p++) {
        size_t i = 0;
        while (i < L && p[i] && tolower((unsigned char)p[i]) == tolower((unsigned char)word[i])) i++;
        if (i < L) continue;
        int before = p > s && isalnum((unsigned char)p[-1]);
        int after = isalnum((unsigned char)p[L]);
        if (!before && !after) return 1;
    }
    return 0;
}

static const char *const status_names[] = {
    "ISO_OK",          "ISO_ERR_NOMEM",    "ISO_ERR_IO",    "ISO_ERR_SYNTAX",     "ISO_ERR_SPEC",
    "ISO_ERR_INVALID", "ISO_ERR_SINGULAR", "ISO_ERR_LAPACK", "ISO_ERR_UNSUPPORTED",
};
typedef char status_names_complete[sizeof status_names / sizeof status_names[0] ==
                                           ISO_STATUS_COUNT
                                       ? 1
                                       : -1];

static const char *status_name(int st)
{
    return st >= 0 && st < ISO_STATUS_COUNT ? status_names[st] : "?";
}

static int status_from_name(const char *s)
{
    for (int i = 0; i < ISO_STATUS_COUNT; i++)
        if (!strcmp(s, status_names[i])) return i;
    return -1;
}

/* Statuses that only the model build or the solver can produce. */
static int is_model_status(int st)
{
    return st == ISO_ERR_SINGULAR || st == ISO_ERR_INVALID || st == ISO_ERR_LAPACK ||
           st == ISO_ERR_UNSUPPORTED;
}

static iso_status load_mem(iso_spec *sp, const char *text, const char *name,
                           const iso_spec_settings *set)
{
    return iso_spec_load_string(sp, text, strlen(text), name, set);
}

/* Worst entry of |A - B| relative to the largest |B| entry. */
static void compare_matrices(const char *what, const double *A, const double *B, size_t n,
                             double rel)
{
    if (!tu_check(A && B, "%s: matrices missing (observed %p, expected %p)", what, (void *)A,
                  (void *)B))
        return;
    double big = 0, worst = 0;
    size_t wi = 0;
    for (size_t i = 0; i < n * n; i++)
        if (fabs(B[i]) > big) big = fabs(B[i]);
    for (size_t i = 0; i < n * n; i++) {
        double d = fabs(A[i] - B[i]);
        if (d > worst || isnan(d)) {
            worst = isnan(d) ? INFINITY : d;
            wi = i;
        }
    }
    tu_check(big > 0 && worst <= rel * big,
             "%s: entry (%zu,%zu) observed %.17g, expected %.17g (off by %.3g of the largest "
             "entry %.6g; tolerance %.0e)",
             what, wi % n, wi / n, A[wi], B[wi], big > 0 ? worst / big : INFINITY, big, rel);
}

/* Load text and build; returns the model (NULL on failure, after reporting). */
static iso_model *build_mem(iso_spec *sp, const char *text, const char *name)
{
    iso_status st = load_mem(sp, text, name, NULL);
    if (!tu_check(st == ISO_OK, "%s: load: observed %s (%s), expected ISO_OK", name,
                  status_name(st), iso_spec_message(sp)))
        return NULL;
    iso_model *m = iso_model_create();
    st = iso_model_build(m, iso_spec_model_def(sp));
    if (!tu_check(st == ISO_OK, "%s: build: observed %s (%s), expected ISO_OK", name,
                  status_name(st), iso_model_message(m))) {
        iso_model_destroy(m);
        return NULL;
    }
    return m;
}

static iso_model *build_file(iso_spec *sp, const char *path)
{
    iso_status st = iso_spec_load_file(sp, path, NULL);
    if (!tu_check(st == ISO_OK, "%s: load: observed %s (%s), expected ISO_OK", path,
                  status_name(st), iso_spec_message(sp)))
        return NULL;
    iso_model *m = iso_model_create();
    st = iso_model_build(m, iso_spec_model_def(sp));
    if (!tu_check(st == ISO_OK, "%s: build: observed %s (%s), expected ISO_OK", path,
                  status_name(st), iso_model_message(m))) {
        iso_model_destroy(m);
        return NULL;
    }
    return m;
}

/* ------------------------------------------------------------------------ */
/* 1. Bad specs                                                              */

typedef struct {
    int status, exit_code, line, col;
    char key[256], msg[512], issue[1024];
    int have; /* bit per expect-* header found */
} expectation;

static void trim_copy(char *dst, size_t size, const char *src, size_t len)
{
    while (len && (*src == ' ' || *src == '\t')) src++, len--;
    while (len && (src[len - 1] == ' ' || src[len - 1] == '\t' || src[len - 1] == '\r')) len--;
    if (len >= size) len = size - 1;
    memcpy(dst, src, len);
    dst[len] = 0;
}

/* Parse the header; returns 0 (and says why) if it is incomplete. */
static int parse_expectation(const char *name, const char *text, expectation *e)
{
    memset(e, 0, sizeof *e);
    e->status = -1;
    static const char *const tags[5] = {"# expect-status:", "# expect-exit:", "# expect-where:",
                                        "# expect-key:", "# expect-message:"};
    const char *p = text;
    int lineno = 0;
    while (*p) {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) : strlen(p);
        lineno++;
        char val[1024];
        for (int t = 0; t < 5; t++) {
            size_t tl = strlen(tags[t]);
            if (lineno <= 12 && len >= tl && !strncmp(p, tags[t], tl)) {
                trim_copy(val, sizeof val, p + tl, len - tl);
                e->have |= 1 << t;
                if (t == 0) e->status = status_from_name(val);
                if (t == 1) e->exit_code = atoi(val);
                if (t == 2 && sscanf(val, "%d:%d", &e->line, &e->col) != 2) e->line = e->col = -1;
                if (t == 3) snprintf(e->key, sizeof e->key, "%.255s", val);
                if (t == 4) snprintf(e->msg, sizeof e->msg, "%.511s", val);
            }
        }
        static const char issue_tag[] = "# parser-issue:";
        if (len >= sizeof issue_tag - 1 && !strncmp(p, issue_tag, sizeof issue_tag - 1))
            trim_copy(e->issue, sizeof e->issue, p + sizeof issue_tag - 1,
                      len - (sizeof issue_tag - 1));
        p = eol ? eol + 1 : p + len;
    }
    int ok = tu_check(e->have == 31, "%s: incomplete header (expect-status, -exit, -where, -key, "
                                     "-message needed in the first lines)",
                      name);
    ok &= tu_check(e->status >= 0, "%s: unknown expect-status", name);
    ok &= tu_check(e->line >= 0 && e->col >= 0, "%s: expect-where must be LINE:COL", name);
    ok &= tu_check(e->msg[0] != 0, "%s: expect-message is empty", name);
    return ok;
}

/* The spec text without its header and note comments (for the nan/inf check). */
static void strip_header(const char *text, sbuf *out)
{
    const char *p = text;
    sb_add(out, "%s", "");
    while (*p) {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) + 1 : strlen(p);
        if (strncmp(p, "# expect-", 9) && strncmp(p, "# defect:", 9) &&
            strncmp(p, "# parser-issue:", 15))
            sb_add(out, "%.*s", (int)len, p);
        p += len;
    }
}

static void check_bad_file(const char *dir, const char *name)
{
    char path[8192];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    char *text = read_text(path, NULL);
    if (!tu_check(text != NULL, "%s: cannot read", path)) return;
    expectation e;
    if (!parse_expectation(name, text, &e)) {
        free(text);
        return;
    }
    sbuf body = {0};
    strip_header(text, &body);

    iso_spec *sp = iso_spec_create();
    iso_model *model = NULL;
    iso_status st = iso_spec_load_file(sp, path, NULL);
    const char *stage = "iso_spec_load_file";
    char smsg[1024] = "";
    const char *msg = iso_spec_message(sp);
    const iso_spec_location *loc = iso_spec_location_of_error(sp);
    if (st == ISO_OK && is_model_status(e.status)) {
        model = iso_model_create();
        st = iso_model_build(model, iso_spec_model_def(sp));
        stage = "iso_model_build";
        msg = iso_model_message(model);
        if (st == ISO_OK) {
            iso_solution sol;
            st = iso_solve(model, iso_spec_case(sp), NULL, &sol, smsg, sizeof smsg);
            iso_solution_free(&sol);
            stage = "iso_solve";
            msg = smsg;
        }
    }
    int spec_stage = !strcmp(stage, "iso_spec_load_file");
    int fails = tu_fail;

    tu_check((int)st == e.status, "%s: status: observed %s, expected %s (%s: \"%s\")", name,
             status_name(st), status_name(e.status), stage, msg);

    /* Location: the prefix "<path>:<line>:<col>: " and the location struct. */
    const char *rest = msg;
    if (!strncmp(msg, path, strlen(path))) rest = msg + strlen(path);
    if (e.line || e.col) {
        char prefix[8300];
        snprintf(prefix, sizeof prefix, "%s:%d:%d: ", path, e.line, e.col);
        int ok = spec_stage && !strncmp(msg, prefix, strlen(prefix)) && loc &&
                 loc->line == e.line && loc->column == e.col && !strcmp(loc->file, path);
        tu_check(ok, "%s: location: observed %d:%d (message \"%s\"), expected %d:%d (prefix \"%s\")",
                 name, loc ? loc->line : -1, loc ? loc->column : -1, msg, e.line, e.col, prefix);
    } else {
        int ok = loc && loc->line == 0 && loc->column == 0;
        if (spec_stage) {
            char prefix[8300];
            snprintf(prefix, sizeof prefix, "%s: ", path);
            ok = ok && !strncmp(msg, prefix, strlen(prefix));
        }
        tu_check(ok, "%s: location: observed %d:%d (message \"%s\"), expected none (0:0)", name,
                 loc ? loc->line : -1, loc ? loc->column : -1, msg);
    }

    /* Key path. */
    const char *okey = loc ? loc->key : "";
    tu_check(!strcmp(okey, e.key) && (!e.key[0] || strstr(rest, e.key)),
             "%s: key: observed \"%s\" (message \"%s\"), expected \"%s\" named in the message",
             name, okey, msg, e.key);

    /* Message text (after the file name, which may itself contain words). */
    tu_check(strstr(rest, e.msg) != NULL, "%s: message: observed \"%s\", expected to contain \"%s\"",
             name, msg, e.msg);

    /* No nan/inf printed unless the input had it. */
    static const char *const words[] = {"nan", "inf", "infinity"};
    for (int w = 0; w < 3; w++)
        tu_check(!has_word(rest, words[w]) || has_word(body.s, words[w]),
                 "%s: message prints \"%s\" but the input has none: \"%s\"", name, words[w], msg);

    if (tu_fail != fails && e.issue[0]) printf("  known parser issue (%s): %s\n", name, e.issue);
    iso_model_destroy(model);
    iso_spec_destroy(sp);
    sb_free(&body);
    free(text);
}

static void test_bad_files(void)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", tu_path("tests/data/bad"));
    char **names;
    size_t n = list_dir(dir, "", ".yaml", &names);
    tu_check(n >= 30, "at least 30 bad specs in %s: observed %zu", dir, n);
    for (size_t i = 0; i < n; i++) check_bad_file(dir, names[i]);
    free_names(names, n);
}

/* ------------------------------------------------------------------------ */
/* 2. Hostile inputs in memory                                               */

static const char HEAD[] = "isotune: 1\n"
                           "units: imperial\n"
                           "gravity: \"32.2 ft/s^2\"\n"
                           "rotor: {blades: 2, speed: \"413 rpm\"}\n"
                           "aircraft:\n"
                           "  mass: \"62.11 slug\"\n"
                           "  inertia: {xx: 140, yy: 524, zz: 492}\n"
                           "upper:\n"
                           "  mass: \"12.42 slug\"\n"
                           "  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}\n"
                           "  cg: [0, 0, 1.5]\n";
static const char HUB[] = "hub: [0, 0, 2]\n";
static const char DAVI[] = "isolators:\n"
                           "  - type: davi2d\n"
                           "    name: DAVI\n"
                           "    relative_to: upper_cg\n"
                           "    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]\n"
                           "    K: \"95996.375 lbf/ft\"\n"
                           "    Kx: \"5000000 lbf/ft\"\n"
                           "    rho: -8\n"
                           "    j: 27\n"
                           "    weight: \"4.1699 lbf\"\n";

static void test_huge_hub(void)
{
    sbuf b = {0};
    sb_add(&b, "%s", HEAD);
    sb_add(&b, "hub: [");
    for (long i = 0; i < 2000000; i++) sb_add(&b, i ? ", 0" : "0");
    sb_add(&b, "]\n%s", DAVI);
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_string(sp, b.s, b.n, "<huge-hub>", NULL);
    const char *m = iso_spec_message(sp);
    tu_check(st == ISO_ERR_SPEC && !strncmp(m, "<huge-hub>:", 11) &&
                 (strstr(m, "too large") || strstr(m, "expected a list of 3 numbers")),
             "hub with 2,000,000 numbers: observed %s \"%s\", expected ISO_ERR_SPEC with \"too "
             "large\" or \"expected a list of 3 numbers\"",
             status_name(st), m);
    printf("INFO: hub with 2,000,000 numbers (default limits): %s: %s\n", status_name(st), m);

    /* With the node limit raised, the hub check itself must refuse it. */
    iso_spec_settings set;
    iso_spec_settings_default(&set);
    set.max_nodes = 5000000;
    st = iso_spec_load_string(sp, b.s, b.n, "<huge-hub>", &set);
    m = iso_spec_message(sp);
    tu_check(st == ISO_ERR_SPEC && strstr(m, "expected a list of 3 numbers") &&
                 !strcmp(iso_spec_location_of_error(sp)->key, "hub"),
             "hub with 2,000,000 numbers (max_nodes 5e6): observed %s \"%s\" key \"%s\", expected "
             "ISO_ERR_SPEC, key hub, \"expected a list of 3 numbers\"",
             status_name(st), m, iso_spec_location_of_error(sp)->key);
    printf("INFO: hub with 2,000,000 numbers (max_nodes 5e6): %s: %s\n", status_name(st), m);
    iso_spec_destroy(sp);
    sb_free(&b);
}

static void test_huge_at(void)
{
    const size_t npts = 200000;
    sbuf b = {0};
    sb_add(&b, "%s%s", HEAD, HUB);
    sb_add(&b, "isolators:\n  - type: davi2d\n    name: D\n    relative_to: upper_cg\n    at: [");
    for (size_t i = 0; i < npts; i++) sb_add(&b, i ? ", [%zu, 0, -1]" : "[%zu, 0, -1]", i % 7);
    sb_add(&b, "]\n    K: \"1000 lbf/ft\"\n    Kx: \"1000 lbf/ft\"\n    rho: -8\n    j: 27\n"
               "    weight: \"0.01 lbf\"\n");
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_string(sp, b.s, b.n, "<huge-at>", NULL);
    const char *m = iso_spec_message(sp);
    tu_check(st == ISO_OK || (st == ISO_ERR_SPEC && !strncmp(m, "<huge-at>:", 10) &&
                              (strstr(m, "isolator elements") || strstr(m, "too large"))),
             "at: with 200,000 points: observed %s \"%s\", expected ISO_OK or a clear refusal",
             status_name(st), m);
    if (st == ISO_OK)
        printf("INFO: at: with 200,000 points (default limits) loads: %zu elements\n",
               iso_spec_model_def(sp)->n_elements);
    else
        printf("INFO: at: with 200,000 points (default limits): %s: %s\n", status_name(st), m);

    /* With max_elements raised it must load and build: 3 elements per point. */
    iso_spec_settings set;
    iso_spec_settings_default(&set);
    set.max_elements = 1000000;
    st = iso_spec_load_string(sp, b.s, b.n, "<huge-at>", &set);
    if (tu_check(st == ISO_OK, "at: with 200,000 points (max_elements 1e6): observed %s \"%s\", "
                               "expected ISO_OK",
                 status_name(st), iso_spec_message(sp))) {
        iso_model *model = iso_model_create();
        st = iso_model_build(model, iso_spec_model_def(sp));
        tu_check(st == ISO_OK && iso_model_n_elements(model) == 3 * npts,
                 "at: with 200,000 points: build observed %s (%s), %zu elements, expected ISO_OK "
                 "and %zu",
                 status_name(st), iso_model_message(model), iso_model_n_elements(model), 3 * npts);
        if (st == ISO_OK) {
            const iso_element *last = iso_model_element(model, 3 * npts - 1);
            tu_check(last && !strcmp(last->name, "D-200000 long"),
                     "at: with 200,000 points: last element name observed \"%s\", expected "
                     "\"D-200000 long\"",
                     last ? last->name : "(none)");
        }
        iso_model_destroy(model);
    }
    iso_spec_destroy(sp);
    sb_free(&b);
}

static void test_alias_bomb(void)
{
    sbuf b = {0};
    sb_add(&b, "%s%s", HEAD, HUB);
    sb_add(&b, "lol:\n  l0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n");
    for (int i = 1; i < 9; i++) {
        sb_add(&b, "  l%d: &a%d [", i, i);
        for (int k = 0; k < 9; k++) sb_add(&b, k ? ", *a%d" : "*a%d", i - 1);
        sb_add(&b, "]\n");
    }
    sb_add(&b, "%s", DAVI);
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_string(sp, b.s, b.n, "<bomb>", NULL);
    const char *m = iso_spec_message(sp);
    tu_check(st == ISO_ERR_SPEC && strstr(m, "too large") && !strncmp(m, "<bomb>:", 7),
             "alias bomb (9 levels of 9 aliases): observed %s \"%s\", expected ISO_ERR_SPEC "
             "\"too large\"",
             status_name(st), m);

    /* The same with an anchor used as a mapping value many times but small: fine. */
    sb_free(&b);
    sb_add(&b, "%s", HEAD);
    sb_add(&b, "hub: &p [0, 0, 2]\nresponse_point: *p\n%s", DAVI);
    st = load_mem(sp, b.s, "<alias-ok>", NULL);
    tu_check(st == ISO_OK && iso_spec_model_def(sp)->response_point[2] == 2 * FT,
             "a benign alias (response_point: *p): observed %s \"%s\", expected ISO_OK",
             status_name(st), iso_spec_message(sp));
    iso_spec_destroy(sp);
    sb_free(&b);
}

static void test_small_hostile(void)
{
    iso_spec *sp = iso_spec_create();
    iso_status st;

    st = iso_spec_load_string(sp, "", 0, "<empty>", NULL);
    tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "empty"),
             "empty input: observed %s \"%s\", expected ISO_ERR_SPEC \"empty\"", status_name(st),
             iso_spec_message(sp));
    st = load_mem(sp, "\n   \n\n", "<blank>", NULL);
    tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "empty"),
             "blank input: observed %s \"%s\", expected ISO_ERR_SPEC \"empty\"", status_name(st),
             iso_spec_message(sp));
    st = iso_spec_load_string(sp, NULL, 0, "<null>", NULL);
    tu_check(st == ISO_ERR_INVALID, "NULL text: observed %s, expected ISO_ERR_INVALID",
             status_name(st));

    /* Deep nesting. */
    sbuf b = {0};
    sb_add(&b, "%s", HEAD);
    sb_add(&b, "hub: ");
    for (int i = 0; i < 300; i++) sb_add(&b, "[");
    for (int i = 0; i < 300; i++) sb_add(&b, "]");
    sb_add(&b, "\n%s", DAVI);
    st = load_mem(sp, b.s, "<deep>", NULL);
    tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "nesting"),
             "300 nested lists: observed %s \"%s\", expected ISO_ERR_SPEC \"nesting\"",
             status_name(st), iso_spec_message(sp));
    sb_free(&b);

    /* A missing file. */
    const char *missing = tu_path("tests/data/bad/no-such-file.yaml");
    char mpath[4096];
    snprintf(mpath, sizeof mpath, "%s", missing);
    st = iso_spec_load_file(sp, mpath, NULL);
    tu_check(st == ISO_ERR_IO && strstr(iso_spec_message(sp), "cannot open") &&
                 !strncmp(iso_spec_message(sp), mpath, strlen(mpath)),
             "missing file: observed %s \"%s\", expected ISO_ERR_IO \"%s: cannot open\"",
             status_name(st), iso_spec_message(sp), mpath);

    /* A failed load leaves no model behind; a good load after it works. */
    tu_check(iso_spec_model_def(sp) == NULL && iso_spec_case(sp) == NULL,
             "after a failed load: model_def/case observed non-NULL, expected NULL");
    sb_add(&b, "%s%s%s", HEAD, HUB, DAVI);
    st = load_mem(sp, b.s, "<good>", NULL);
    tu_check(st == ISO_OK && iso_spec_model_def(sp) && iso_spec_message(sp)[0] == 0,
             "reload after failure: observed %s \"%s\", expected ISO_OK and no message",
             status_name(st), iso_spec_message(sp));
    sb_free(&b);
    iso_spec_destroy(sp);
}

/* ------------------------------------------------------------------------ */
/* 3. Positive checks                                                        */

static void test_kaman_cases(void)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", tu_path("problems/kaman1968"));
    char **names;
    size_t n = list_dir(dir, "case", ".yaml", &names);
    tu_check(n >= 1, "problems/kaman1968/case*.yaml: observed %zu files, expected some", n);
    for (size_t i = 0; i < n; i++) {
        char path[4200];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        iso_spec *sp = iso_spec_create();
        iso_model *m = build_file(sp, path);
        if (m) tu_check(iso_model_ndof(m) >= 12, "%s: ndof observed %zu, expected >= 12", path,
                        iso_model_ndof(m));
        iso_model_destroy(m);
        iso_spec_destroy(sp);
    }
    free_names(names, n);
}

/* case01 in SI units, converted by hand. */
static void test_si_equivalence(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s", tu_path("problems/kaman1968/case01.yaml"));
    iso_spec *a = iso_spec_create(), *b = iso_spec_create();
    iso_model *ma = build_file(a, path);
    double IN = SLUG * FT * FT; /* slug ft^2 in kg m^2 */
    sbuf s = {0};
    sb_add(&s, "isotune: 1\nunits: si\ngravity: %.17g\n", 32.2 * FT);
    sb_add(&s, "rotor: {blades: 2, speed: 413}\n");
    sb_add(&s, "aircraft:\n  mass: %.17g\n  inertia: {xx: %.17g, yy: %.17g, zz: %.17g}\n",
           62.11 * SLUG, 140 * IN, 524 * IN, 492 * IN);
    sb_add(&s, "upper:\n  mass: %.17g\n  inertia: {xx: %.17g, yy: %.17g, zz: %.17g}\n"
               "  cg: [0, 0, %.17g]\n",
           12.42 * SLUG, 3.56 * IN, 3.6 * IN, 0.13 * IN, 1.5 * FT);
    sb_add(&s, "hub: [0, 0, %.17g]\n", 2 * FT);
    sb_add(&s, "isolators:\n  - type: davi2d\n    name: DAVI\n    relative_to: upper_cg\n");
    sb_add(&s, "    at: [[-%.17g, -%.17g, -%.17g], [%.17g, -%.17g, -%.17g], [%.17g, %.17g, -%.17g], "
               "[-%.17g, %.17g, -%.17g]]\n",
           FT, FT, FT, FT, FT, FT, FT, FT, FT, FT, FT, FT);
    sb_add(&s, "    K: %.17g\n    Kx: %.17g\n    rho: -8\n    j: 27\n    weight: %.17g\n",
           95996.375 * LBF / FT, 5000000 * LBF / FT, 4.1699 * LBF);
    iso_model *mb = build_mem(b, s.s, "<case01-si>");
    if (ma && mb) {
        tu_check(iso_spec_units(b) == ISO_UNITS_SI && iso_spec_units(a) == ISO_UNITS_IMPERIAL,
                 "units: observed %d/%d, expected imperial/si", (int)iso_spec_units(a),
                 (int)iso_spec_units(b));
        size_t n = iso_model_ndof(ma);
        if (tu_check(n == iso_model_ndof(mb), "si vs imperial: ndof observed %zu, expected %zu",
                     iso_model_ndof(mb), n)) {
            compare_matrices("si vs imperial: mass matrix", iso_model_mass_matrix(mb),
                             iso_model_mass_matrix(ma), n, 1e-12);
            compare_matrices("si vs imperial: stiffness matrix", iso_model_stiffness_matrix(mb),
                             iso_model_stiffness_matrix(ma), n, 1e-12);
        }
        tu_close(iso_model_isolator_mass(mb), iso_model_isolator_mass(ma), 1e-12, 0,
                 "si vs imperial: isolator mass");
        tu_close(iso_spec_case(b)->rotor_omega, iso_spec_case(a)->rotor_omega, 1e-12, 0,
                 "si vs imperial: rotor omega (bare rpm)");
        tu_close(iso_spec_case(b)->gravity, iso_spec_case(a)->gravity, 1e-12, 0,
                 "si vs imperial: gravity");
        tu_close(iso_spec_case(a)->rotor_omega, 413 * 2 * PI / 60, 1e-12, 0,
                 "case01: rotor omega from \"413 rpm\"");
        tu_close(iso_spec_model_def(a)->reference.mass, 62.11 * SLUG, 1e-12, 0,
                 "case01: aircraft mass from \"62.11 slug\"");
    }
    iso_model_destroy(ma);
    iso_model_destroy(mb);
    iso_spec_destroy(a);
    iso_spec_destroy(b);
    sb_free(&s);
}

static void test_weight_vs_mass(void)
{
    iso_spec *a = iso_spec_create(), *b = iso_spec_create();
    sbuf s = {0}, t = {0};
    const char *rest = "  inertia: {xx: 140, yy: 524, zz: 492}\n";
    sb_add(&s, "isotune: 1\ngravity: \"32.2 ft/s^2\"\nrotor: {blades: 2, speed: 413}\n"
               "aircraft:\n  weight: \"2000 lbf\"\n%s"
               "upper:\n  weight: \"400 lb\"\n  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}\n"
               "  cg: [0, 0, 1.5]\n%s",
           rest, HUB);
    sb_add(&t, "isotune: 1\ngravity: \"32.2 ft/s^2\"\nrotor: {blades: 2, speed: 413}\n"
               "aircraft:\n  mass: %.17g\n%s"
               "upper:\n  mass: \"%.17g slug\"\n  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}\n"
               "  cg: [0, 0, 1.5]\n%s",
           2000 / 32.2, rest, 400 / 32.2, HUB);
    sb_add(&s, "%s", DAVI); /* weight: "4.1699 lbf" */
    sb_add(&t, "%s", DAVI);
    /* the bar: weight 4.1699 lbf -> mass 4.1699/32.2 slug */
    char *p = strstr(t.s, "weight: \"4.1699 lbf\"");
    if (p) {
        char repl[64];
        snprintf(repl, sizeof repl, "mass: %.17g", 4.1699 / 32.2);
        sbuf u = {0};
        sb_add(&u, "%.*s%s%s", (int)(p - t.s), t.s, repl, p + strlen("weight: \"4.1699 lbf\""));
        sb_free(&t);
        t = u;
    }
    iso_model *ma = build_mem(a, s.s, "<weights>"), *mb = build_mem(b, t.s, "<masses>");
    if (ma && mb) {
        size_t n = iso_model_ndof(ma);
        compare_matrices("weight vs mass: mass matrix", iso_model_mass_matrix(ma),
                         iso_model_mass_matrix(mb), n, 1e-12);
        tu_close(iso_spec_model_def(a)->reference.mass, 2000 * LBF / (32.2 * FT), 1e-12, 0,
                 "weight 2000 lbf / gravity 32.2 ft/s^2: aircraft mass (kg)");
        tu_close(iso_spec_model_def(a)->upper.mass, iso_spec_model_def(b)->upper.mass, 1e-12, 0,
                 "weight vs mass: upper mass (\"lb\" = lbf)");
        tu_close(iso_model_bar_mass(ma, 0), iso_model_bar_mass(mb, 0), 1e-12, 0,
                 "weight vs mass: bar tuning mass");
    }
    iso_model_destroy(ma);
    iso_model_destroy(mb);

    /* Default gravity 9.80665 m/s^2. */
    sb_free(&s);
    sb_add(&s, "isotune: 1\nunits: si\nrotor: {blades: 4, speed: \"300 rpm\"}\n"
               "aircraft: {weight: \"980.665 N\", inertia: {xx: 100, yy: 100, zz: 30}}\n"
               "upper: {weight: \"0.196133 kN\", inertia: {xx: 1, yy: 1, zz: 1}, cg: [0, 0, 0.5]}\n"
               "hub: [0, 0, 1.5]\n"
               "isolators:\n  - {type: spring, at: [[1, 0, 0.5], [-1, 0, 0.5], [0, 1, 0.5]], "
               "dir: z, K: 1e6}\n");
    iso_status st = load_mem(a, s.s, "<default-gravity>", NULL);
    if (tu_check(st == ISO_OK, "default gravity spec: observed %s \"%s\", expected ISO_OK",
                 status_name(st), iso_spec_message(a))) {
        tu_close(iso_spec_model_def(a)->reference.mass, 100, 1e-12, 0,
                 "weight 980.665 N with the default gravity: mass (kg)");
        tu_close(iso_spec_model_def(a)->upper.mass, 20, 1e-12, 0,
                 "weight 0.196133 kN with the default gravity: mass (kg)");
        tu_close(iso_spec_case(a)->gravity, 9.80665, 1e-15, 0, "default gravity");
    }
    iso_spec_destroy(a);
    iso_spec_destroy(b);
    sb_free(&s);
    sb_free(&t);
}

static void check_point(const iso_model_def *d, size_t i, const char *name, const double want[3])
{
    if (!tu_check(d && i < d->n_elements, "relative_to: element %zu (%s) missing", i, name))
        return;
    const iso_element *e = &d->elements[i];
    tu_check(!strcmp(e->name, name), "relative_to: element %zu name observed \"%s\", expected \"%s\"",
             i, e->name, name);
    for (int k = 0; k < 3; k++)
        tu_close(e->point[k], want[k], 1e-12, 1e-15, "relative_to: %s point[%d] (m)", name, k);
}

static void test_relative_to(void)
{
    iso_spec *sp = iso_spec_create();
    const char *text =
        "isotune: 1\nrotor: {blades: 2, speed: 413}\n"
        "aircraft:\n  mass: \"62.11 slug\"\n  inertia: {xx: 140, yy: 524, zz: 492}\n"
        "  cg: [0.5, 0, 0]\n"
        "upper:\n  mass: \"12.42 slug\"\n  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}\n"
        "  cg: [0, 0, 1.5]\n"
        "hub: {relative_to: upper_cg, at: [0, 0, 0.5]}\n"
        "response_point: {relative_to: lower_cg, at: [1, 0, 0]}\n"
        "isolators:\n"
        "  - {type: spring, name: P, at: {relative_to: upper_cg, at: [1, 2, 3]}, dir: z, K: 1000}\n"
        "  - type: spring\n    name: Q\n    relative_to: lower_cg\n"
        "    at: [[1, 0, 0], {relative_to: datum, at: [4, 5, 6]}]\n    dir: x\n    K: 1000\n"
        "  - {type: spring, name: A, at: {relative_to: aircraft_cg, at: [0, 1, 0]}, dir: y, K: 1000}\n"
        "  - {type: spring, name: D, at: [7, 8, 9], dir: [1, 1, 1], K: 1000}\n";
    iso_status st = load_mem(sp, text, "<relative_to>", NULL);
    if (tu_check(st == ISO_OK, "relative_to spec: observed %s \"%s\", expected ISO_OK",
                 status_name(st), iso_spec_message(sp))) {
        const iso_model_def *d = iso_spec_model_def(sp);
        double mS = 62.11, mR = 12.42, mF = mS - mR;
        double cF[3] = {(mS * 0.5) / mF, 0, (-mR * 1.5) / mF}; /* ft */
        double P[3] = {1 * FT, 2 * FT, (3 + 1.5) * FT};
        double Q1[3] = {(1 + cF[0]) * FT, cF[1] * FT, cF[2] * FT};
        double Q2[3] = {4 * FT, 5 * FT, 6 * FT};
        double A[3] = {0.5 * FT, 1 * FT, 0};
        double D[3] = {7 * FT, 8 * FT, 9 * FT};
        tu_check(d->n_elements == 5, "relative_to: elements observed %zu, expected 5",
                 d->n_elements);
        check_point(d, 0, "P", P);
        check_point(d, 1, "Q-1", Q1);
        check_point(d, 2, "Q-2", Q2);
        check_point(d, 3, "A", A);
        check_point(d, 4, "D", D);
        for (int k = 0; k < 3; k++) {
            tu_close(d->lower.cg[k], cF[k] * FT, 1e-12, 1e-15, "derived lower cg[%d] (m)", k);
            tu_close(d->hub[k], (k == 2 ? 2.0 : 0.0) * FT, 1e-12, 1e-15,
                     "hub relative_to upper_cg [%d]", k);
            tu_close(d->response_point[k], (cF[k] + (k == 0)) * FT, 1e-12, 1e-15,
                     "response_point relative_to lower_cg [%d]", k);
        }
    }
    iso_spec_destroy(sp);
}

static void test_davi_repetition(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s", tu_path("problems/kaman1968/case01.yaml"));
    iso_spec *sp = iso_spec_create();
    iso_model *m = build_file(sp, path);
    if (m && tu_check(iso_model_n_elements(m) == 12,
                      "case01 davi2d at 4 points: elements observed %zu, expected 12",
                      iso_model_n_elements(m))) {
        static const char *const sfx[3] = {"vert", "lat", "long"};
        static const iso_element_kind kinds[3] = {ISO_ELEMENT_BAR, ISO_ELEMENT_BAR,
                                                  ISO_ELEMENT_SPRING};
        static const int axis[3] = {2, 1, 0};
        static const double off[4][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}};
        const double *cgR = iso_spec_model_def(sp)->upper.cg;
        for (size_t p = 0; p < 4; p++)
            for (size_t k = 0; k < 3; k++) {
                size_t i = 3 * p + k;
                const iso_element *e = iso_model_element(m, i);
                char want[64];
                snprintf(want, sizeof want, "DAVI-%zu %s", p + 1, sfx[k]);
                tu_check(e && !strcmp(e->name, want), "davi2d element %zu: name observed \"%s\", "
                                                      "expected \"%s\"",
                         i, e ? e->name : "(none)", want);
                if (!e) continue;
                tu_check(e->kind == kinds[k], "%s: kind observed %d, expected %d", want,
                         (int)e->kind, (int)kinds[k]);
                for (int c = 0; c < 3; c++) {
                    tu_close(e->dir[c], c == axis[k] ? 1.0 : 0.0, 0, 1e-15, "%s: dir[%d]", want, c);
                    tu_close(e->point[c], cgR[c] + off[p][c] * FT, 1e-12, 1e-15,
                             "%s: point[%d] = upper cg + offset", want, c);
                }
                if (k == 1)
                    tu_check(e->shares_mass_with == (int)(3 * p),
                             "%s: shares_mass_with observed %d, expected %zu", want,
                             e->shares_mass_with, 3 * p);
                if (k < 2)
                    tu_close(e->k, 95996.375 * LBF / FT, 1e-12, 0, "%s: K (N/m)", want);
                else
                    tu_close(e->k, 5000000 * LBF / FT, 1e-12, 0, "%s: Kx (N/m)", want);
            }
        tu_close(iso_model_isolator_mass(m), 4 * 4.1699 * LBF / (32.2 * FT), 1e-12, 0,
                 "case01: isolator mass counts each shared tuning mass once");
    }
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

/* shares_mass_with on an item of several points pairs them point by point:
   a hand-written two-dimensional DAVI (a vertical and a lateral bar item at
   the same four points) shares each point's mass, as davi2d does. It read
   "L" as the first element it prefixes (V-1) for every point, and the build
   refused L-2 as "2 m apart" from V-1. */
static void test_shares_per_point(void)
{
    static const char *const text =
        "isotune: 1\nunits: si\nrotor: {blades: 4, speed: \"300 rpm\"}\n"
        "upper: {mass: 1000, inertia: {xx: 300, yy: 400, zz: 100}, cg: [0, 0, 1.5]}\n"
        "lower: {mass: 4000, inertia: {xx: 3000, yy: 9000, zz: 8000}, cg: [0, 0, 0]}\n"
        "hub: [0, 0, 3]\nisolators:\n"
        "  - {type: bar, name: V, dir: z, relative_to: upper_cg, at: [[1,1,-1],[1,-1,-1],"
        "[-1,-1,-1],[-1,1,-1]], K: 3e6, rho: -6, j: 2, tune: N/rev}\n"
        "  - {type: bar, name: L, dir: y, relative_to: upper_cg, at: [[1,1,-1],[1,-1,-1],"
        "[-1,-1,-1],[-1,1,-1]], K: 3e6, rho: -6, j: 2, tune: N/rev, shares_mass_with: V}\n"
        "  - {type: bar, name: W, dir: x, relative_to: upper_cg, at: [1,1,-1], K: 3e6, rho: -6,"
        " j: 2, tune: N/rev, shares_mass_with: V-1}\n"
        "  - {type: spring, name: X, dir: x, relative_to: upper_cg, at: [[1,1,-1],[-1,-1,-1]],"
        " K: 3e7}\n";
    iso_spec *sp = iso_spec_create();
    iso_model *m = build_mem(sp, text, "<shares-per-point>");
    if (m) {
        for (size_t k = 0; k < 4; k++) {
            const iso_element *e = iso_model_element(m, 4 + k);
            tu_check(e && e->shares_mass_with == (int)k,
                     "L-%zu: shares_mass_with observed %d, expected %zu (V-%zu)", k + 1,
                     e ? e->shares_mass_with : -9, k, k + 1);
        }
        const iso_element *w = iso_model_element(m, 8);
        tu_check(w && w->shares_mass_with == 0,
                 "W (one point, shares_mass_with: V-1): observed %d, expected 0",
                 w ? w->shares_mass_with : -9);
        double om = 40 * 3.14159265358979323846; /* N/rev: 4 x 300 rpm */
        double M = 3e6 / (om * om * 44);  /* rho(rho - 1) + j = 42 + 2 */
        tu_close(iso_model_isolator_mass(m), 4 * M, 1e-14, 0,
                 "isolator mass: the four V masses, each shared by L-k (and V-1 by W)");
    }
    iso_model_destroy(m);
    iso_spec_destroy(sp);
}

static void test_tune(void)
{
    static const struct {
        const char *tune;
        double mult; /* of the rotor speed 413 rpm; 0: absolute Hz in hz */
        double hz;
    } cases[] = {
        {"N/rev", 2, 0}, {"2N/rev", 4, 0}, {"4/rev", 4, 0}, {"1/rev", 1, 0},
        {"\"28 Hz\"", 0, 28}, {"28", 0, 28}, {"\"1680 rpm\"", 0, 28},
    };
    double rotor = 413 * 2 * PI / 60;
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        sbuf s = {0};
        sb_add(&s, "%s%s", HEAD, HUB);
        sb_add(&s, "isolators:\n  - type: bar\n    name: B\n    relative_to: upper_cg\n"
                   "    at: [0, 0, -1]\n    dir: z\n    K: \"383985.5 lbf/ft\"\n    rho: -8\n"
                   "    j: 27\n    tune: %s\n"
                   "  - type: davi2d\n    name: V\n    relative_to: upper_cg\n"
                   "    at: [[1, 1, -1], [-1, -1, -1]]\n    K: \"1000 lbf/ft\"\n"
                   "    Kx: \"1000 lbf/ft\"\n    rho: -6\n    j: 20\n    tune: %s\n",
               cases[c].tune, cases[c].tune);
        char name[64];
        snprintf(name, sizeof name, "<tune %s>", cases[c].tune);
        iso_spec *sp = iso_spec_create();
        iso_model *m = build_mem(sp, s.s, name);
        if (m) {
            double want = cases[c].mult > 0 ? cases[c].mult * rotor : 2 * PI * cases[c].hz;
            size_t idx[3] = {0, 1, 2}; /* the bar, V-1 vert, V-1 lat */
            for (int k = 0; k < 3; k++) {
                double w[2] = {0, 0};
                int nn = iso_model_notches(m, idx[k], w);
                tu_check(nn == 1, "%s: element %zu notches observed %d, expected 1", name, idx[k], nn);
                tu_close(w[0], want, 1e-12, 0, "%s: element %zu notch (rad/s)", name, idx[k]);
            }
        }
        iso_model_destroy(m);
        iso_spec_destroy(sp);
        sb_free(&s);
    }
}

/* The explicit upper + lower form with case01's lower body computed by hand
 * (docs/spec.md): m_F = m_S - m_R, c_F from m_S c_S = m_R c_R + m_F c_F,
 * I_F = I_S - [I_R + pa(m_R, c_R - c_S)] - pa(m_F, c_F - c_S). With c_S = 0
 * and c_R = [0, 0, 1.5] the offsets are along z: pa adds m d_z^2 to xx, yy. */
static void test_explicit_bodies(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s", tu_path("problems/kaman1968/case01.yaml"));
    double mS = 62.11, mR = 12.42, mF = mS - mR, cR = 1.5, cF = -mR * cR / mF;
    double xx = 140 - 3.56 - mR * cR * cR - mF * cF * cF;
    double yy = 524 - 3.6 - mR * cR * cR - mF * cF * cF;
    double zz = 492 - 0.13;
    sbuf s = {0};
    sb_add(&s, "isotune: 1\nunits: imperial\ngravity: \"32.2 ft/s^2\"\n"
               "rotor: {blades: 2, speed: \"413 rpm\"}\n"
               "upper:\n  mass: \"12.42 slug\"\n  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}\n"
               "  cg: [0, 0, 1.5]\n"
               "lower:\n  mass: \"%.17g slug\"\n  inertia: {xx: %.17g, yy: %.17g, zz: %.17g}\n"
               "  cg: [0, 0, %.17g]\n%s%s",
           mF, xx, yy, zz, cF, HUB, DAVI);
    iso_spec *a = iso_spec_create(), *b = iso_spec_create();
    iso_model *ma = build_file(a, path), *mb = build_mem(b, s.s, "<case01-explicit>");
    if (ma && mb) {
        const iso_model_def *da = iso_spec_model_def(a), *db = iso_spec_model_def(b);
        tu_close(db->lower.mass, da->lower.mass, 1e-12, 0, "explicit vs derived: lower mass");
        for (int k = 0; k < 3; k++)
            tu_close(db->lower.cg[k], da->lower.cg[k], 1e-12, 1e-15,
                     "explicit vs derived: lower cg[%d]", k);
        compare_matrices("explicit vs derived: lower inertia", db->lower.inertia,
                         da->lower.inertia, 3, 1e-12);
        tu_close(db->reference.mass, da->reference.mass, 1e-12, 0,
                 "explicit form: combined mass = aircraft mass");
        compare_matrices("explicit form: combined inertia = aircraft inertia",
                         db->reference.inertia, da->reference.inertia, 3, 1e-12);
        for (int k = 0; k < 3; k++)
            tu_close(db->reference.cg[k], da->reference.cg[k], 1e-12, 1e-12,
                     "explicit form: combined cg[%d] = aircraft cg", k);
        size_t n = iso_model_ndof(ma);
        if (tu_check(n == iso_model_ndof(mb), "explicit vs derived: ndof observed %zu, expected %zu",
                     iso_model_ndof(mb), n)) {
            compare_matrices("explicit vs derived: mass matrix", iso_model_mass_matrix(mb),
                             iso_model_mass_matrix(ma), n, 1e-12);
            compare_matrices("explicit vs derived: stiffness matrix",
                             iso_model_stiffness_matrix(mb), iso_model_stiffness_matrix(ma), n,
                             1e-12);
        }
    }
    iso_model_destroy(ma);
    iso_model_destroy(mb);
    iso_spec_destroy(a);
    iso_spec_destroy(b);
    sb_free(&s);
}


/* ------------------------------------------------------------------------ */
/* 4. Regressions                                                            */

/* Issue 7's rig (tests/data/bad/dual_below_impossible.yaml): notches 10 and
 * 20 Hz, K = 1e5 N/m, K3 = 27,000 N/m, lambda = 2. */
static void test_dual_below(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s", tu_path("tests/data/bad/dual_below_impossible.yaml"));
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_file(sp, path, NULL);
    const char *m = iso_spec_message(sp);
    const iso_spec_location *loc = iso_spec_location_of_error(sp);
    tu_check(st == ISO_ERR_SPEC, "dual bar below past its bound: status observed %s, expected "
             "ISO_ERR_SPEC (\"%s\")", status_name(st), m);
    tu_check(strstr(m, "absorber below is impossible") &&
                 strstr(m, "c K3 / K = 0.54 exceeds (sqrt(s2) - sqrt(s1))^2 / sqrt(s1 s2) = 0.5,") &&
                 strstr(m, "(s2 - s1)^2 / (4 s1 s2) = 0.5625"),
             "dual bar below past its bound: message observed \"%s\", expected both bounds named",
             m);
    tu_check(loc->line == 22 && loc->column == 15 && !strcmp(loc->key, "bench.unit.absorber"),
             "dual bar below past its bound: at %d:%d key \"%s\", expected 22:15 "
             "bench.unit.absorber", loc->line, loc->column, loc->key);

    /* The same rig with absorber: above loads, and its absorber is above. */
    char *text = read_text(path, NULL);
    if (tu_check(text != NULL, "%s: cannot read", path)) {
        char *ab = strstr(text, "absorber: below");
        if (tu_check(ab != NULL, "dual_below_impossible.yaml has absorber: below")) {
            memcpy(ab, "absorber: above", 15);
            st = load_mem(sp, text, "<dual-above>", NULL);
            if (tu_check(st == ISO_OK, "the rig with absorber: above: observed %s \"%s\", expected "
                         "ISO_OK", status_name(st), iso_spec_message(sp))) {
                iso_tr *tr = iso_tr_create();
                st = iso_tr_setup_bench(tr, iso_spec_bench(sp));
                if (tu_check(st == ISO_OK, "rig with absorber above: TR setup %s (%s)",
                             status_name(st), iso_tr_message(tr))) {
                    const iso_element *u = &iso_spec_bench(sp)->unit;
                    tu_check(u->absorber_below == 0 && u->k3 == 27000,
                             "rig with absorber above: unit keeps K3 = 27000 N/m (observed %g)",
                             u->k3);
                }
                iso_tr_destroy(tr);
            }
            /* An aircraft-form dual bar: the refusal sits at its absorber: key too. */
            sbuf b = {0};
            sb_add(&b, "%s%s", HEAD, HUB);
            sb_add(&b, "isolators:\n"
                       "  - {type: spring, at: [[1, 0, 0.5], [-1, 0, 0.5], [0, 1, 0.5]], dir: z, K: 1e6}\n"
                       "  - {type: spring, at: [[1, 0, 0.5], [0, 1, 0.5]], dir: x, K: 1e6}\n"
                       "  - {type: spring, at: [[1, 0, 0.5]], dir: y, K: 1e6}\n"
                       "  - type: dual_bar\n    at: [0, 0, 0.5]\n    dir: z\n"
                       "    K: \"1e5 N/m\"\n    rho: -4\n    j: 0\n    lambda: 2\n"
                       "    K3: \"27000 N/m\"\n    notches: [\"10 Hz\", \"20 Hz\"]\n"
                       "    absorber: below\n");
            st = load_mem(sp, b.s, "<dual-below-aircraft>", NULL);
            loc = iso_spec_location_of_error(sp);
            tu_check(st == ISO_ERR_SPEC && !strcmp(loc->key, "isolators[3].absorber") &&
                         loc->line == 26 && loc->column == 15 &&
                         strstr(iso_spec_message(sp), "below is impossible"),
                     "aircraft dual bar below past its bound: observed %s at %d:%d key \"%s\" "
                     "\"%s\", expected ISO_ERR_SPEC at 26:15 isolators[3].absorber",
                     status_name(st), loc->line, loc->column, loc->key, iso_spec_message(sp));
            sb_free(&b);
        }
        free(text);
    }
    iso_spec_destroy(sp);
}

/* Every allocation of a load failing in turn: each must report
 * ISO_ERR_NOMEM "out of memory" and leave nothing loaded; the count of
 * allocations is the n at which the load first succeeds. */
static void nomem_sweep(const char *rel, int from_string)
{
    char path[4096];
    snprintf(path, sizeof path, "%s", tu_path(rel));
    size_t len = 0;
    char *text = from_string ? read_text(path, &len) : NULL;
    if (from_string && !tu_check(text != NULL, "%s: cannot read", path)) return;
    iso_spec *sp = iso_spec_create();
    int n, bad = 0, io = 0;
    const int cap = 200000;
    for (n = 0; n < cap; n++) {
        iso_alloc_fail_after(n);
        iso_status st = from_string ? iso_spec_load_string(sp, text, len, path, NULL)
                                    : iso_spec_load_file(sp, path, NULL);
        iso_alloc_fail_after(-1);
        if (st == ISO_OK) break;
        io += st == ISO_ERR_IO;
        if (!(st == ISO_ERR_NOMEM && !strcmp(iso_spec_message(sp), "out of memory") &&
              !iso_spec_case(sp))) {
            if (bad++ < 5)
                tu_check(0, "%s (%s): allocation %d failing: observed %s \"%s\", expected "
                         "ISO_ERR_NOMEM \"out of memory\" and nothing loaded", rel,
                         from_string ? "string" : "file", n, status_name(st), iso_spec_message(sp));
        }
    }
    tu_check(n > 10 && n < cap && bad == 0 && io == 0,
             "%s (%s): every one of its %d allocations failing gives ISO_ERR_NOMEM (%d other, %d "
             "I/O)", rel, from_string ? "string" : "file", n, bad, io);
    printf("INFO: %s (%s): %d allocations, each failure ISO_ERR_NOMEM\n", rel,
           from_string ? "string" : "file", n);
    iso_spec_destroy(sp);
    free(text);
}

static void test_nomem(void)
{
    nomem_sweep("problems/kaman1968/case01.yaml", 0);
    nomem_sweep("problems/iris/bo105-dual-bench.yaml", 0);
    nomem_sweep("problems/iris/yuh61a-tune.yaml", 1);
    iso_alloc_fail_after(0);
    iso_spec *none = iso_spec_create();
    iso_alloc_fail_after(-1);
    tu_check(none == NULL, "iso_spec_create without memory returns NULL");
    iso_spec_destroy(none);
}

/* ------------------------------------------------------------------------ */
/* 5. Issue 10 / 11: the dual-bar limit, typo suggestions                     */

/* Load HEAD HUB DAVI + extra; status, message and key out. */
static iso_status load_extra(const char *extra, char *msg, size_t ms, char *key, size_t ks)
{
    sbuf b = {0};
    sb_add(&b, "%s%s%s%s", HEAD, HUB, DAVI, extra);
    iso_spec *sp = iso_spec_create();
    iso_status st = iso_spec_load_string(sp, b.s, b.n, "<extra>", NULL);
    snprintf(msg, ms, "%s", iso_spec_message(sp));
    snprintf(key, ks, "%s", iso_spec_location_of_error(sp)->key);
    iso_spec_destroy(sp);
    sb_free(&b);
    return st;
}

static void test_dual_bar_limit(void)
{
    char msg[1024], key[256];
    for (int n = ISO_MAX_DUAL_BARS; n <= ISO_MAX_DUAL_BARS + 1; n++) {
        sbuf b = {0};
        sb_add(&b, "  - {type: dual_bar, name: iris, dir: z, relative_to: upper_cg, K: \"5000 lbf/in\", "
                   "rho: -4, j: 0, lambda: 3, weight3: \"2 lbf\", notches: [N/rev, 2N/rev], at: [");
        for (int i = 0; i < n; i++) sb_add(&b, "%s[%g, 0, -1]", i ? ", " : "", 0.001 * i);
        sb_add(&b, "]}\n");
        iso_status st = load_extra(b.s, msg, sizeof msg, key, sizeof key);
        if (n == ISO_MAX_DUAL_BARS)
            tu_check(st == ISO_OK, "%d dual bars (the limit): observed %s \"%s\", expected ISO_OK", n,
                     status_name(st), msg);
        else
            tu_check(st == ISO_ERR_SPEC && !strcmp(key, "isolators[1].at") &&
                         strstr(msg, "more than 100 dual bars (ISO_MAX_DUAL_BARS)"),
                     "%d dual bars: observed %s key \"%s\" \"%s\", expected ISO_ERR_SPEC at "
                     "isolators[1].at, \"more than 100 dual bars\"", n, status_name(st), key, msg);
        sb_free(&b);
    }
}

/* r (the pivot spacing) goes with I0 only: given with j it had no effect
 * (validated, then ignored), and is now refused at the r: key itself, for a
 * bar, a tuned bar and a dual bar (the davi2d case is
 * tests/data/bad/r_with_j.yaml); with I0 it is still read. The extra item
 * is line 23 of the text load_extra builds. */
static void test_r_with_j(void)
{
    static const char *const T[] = {
        "  - {type: bar, name: b, at: [0, 0, -1], dir: z, K: \"5000 lbf/in\", rho: -4, j: 0, r: \"0.1 ft\", "
        "weight: \"2 lbf\"}\n",
        "  - {type: bar, name: b, at: [0, 0, -1], dir: z, K: \"5000 lbf/in\", rho: -4, r: 0.1, j: 0, "
        "tune: N/rev}\n",
        "  - {type: dual_bar, name: iris, dir: z, relative_to: upper_cg, K: \"5000 lbf/in\", rho: -4, j: 0, "
        "r: \"0.1 ft\", lambda: 3, weight3: \"2 lbf\", notches: [N/rev, 2N/rev], at: [0, 0, -1]}\n",
    };
    char msg[1024], key[256], where[64];
    for (size_t i = 0; i < sizeof T / sizeof T[0]; i++) {
        iso_status st = load_extra(T[i], msg, sizeof msg, key, sizeof key);
        snprintf(where, sizeof where, "<extra>:23:%d: ", (int)(strstr(T[i], " r: ") - T[i]) + 2);
        tu_check(st == ISO_ERR_SPEC && !strcmp(key, "isolators[1].r") && !strncmp(msg, where, strlen(where)) &&
                     strstr(msg, "r (the pivot spacing) is used only with I0 and has no effect with j: remove it, "
                                 "or give I0 instead of j"),
                 "r with j (%zu): observed %s key \"%s\" \"%s\", expected ISO_ERR_SPEC at %sisolators[1].r, "
                 "\"used only with I0\"", i, status_name(st), key, msg, where);
    }
    /* With I0, r is the pivot spacing: j = I0/(M r^2) = 0.5/(M 0.1^2). */
    iso_status st = load_extra("  - {type: bar, name: b, at: [0, 0, -1], dir: z, K: \"5000 lbf/in\", rho: -4, "
                               "I0: \"0.5 slug ft^2\", r: \"0.1 ft\", mass: \"2 slug\"}\n",
                               msg, sizeof msg, key, sizeof key);
    tu_check(st == ISO_OK, "r with I0: observed %s \"%s\", expected ISO_OK", status_name(st), msg);
    /* Through a merge key: at the r: key in the anchored text, named. */
    sbuf b = {0};
    sb_add(&b, "%sx-base: &bb {rho: -4, r: 0.1}\n%s%s", HEAD, HUB, DAVI);
    sb_add(&b, "  - {<<: *bb, type: bar, name: b, at: [0, 0, -1], dir: z, K: 5000, j: 0, mass: 2}\n");
    iso_spec *sp = iso_spec_create();
    st = iso_spec_load_string(sp, b.s, b.n, "<merge>", NULL);
    const char *m = iso_spec_message(sp);
    tu_check(st == ISO_ERR_SPEC && !strcmp(iso_spec_location_of_error(sp)->key, "isolators[1].r") &&
                 !strncmp(m, "<merge>:12:23: ", 15) && strstr(m, "used only with I0") &&
                 strstr(m, "(read through the merge key <<: *bb at 24:"),
             "r with j through a merge key: observed %s key \"%s\" \"%s\", expected ISO_ERR_SPEC at "
             "<merge>:12:23: isolators[1].r, read through the merge key <<: *bb at 24:",
             status_name(st), iso_spec_location_of_error(sp)->key, m);
    iso_spec_destroy(sp);
    sb_free(&b);
}

static void test_typos(void)
{
    static const struct {
        const char *extra, *key, *want; /* want NULL: no suggestion */
    } T[] = {
        /* one-letter keys match only by case: x is not a typo of K */
        {"  - {type: spring, name: s, at: [0, 0, 0], dir: z, K: 1000, x: 1}\n", "isolators[1].x", NULL},
        {"  - {type: spring, name: s, at: [0, 0, 0], dir: z, K: 1000, Eta: 0.1}\n", "isolators[1].Eta",
         "unknown key \"Eta\": did you mean \"eta\"?"},
        {"  - {type: spring, name: s, at: [0, 0, 0], dir: z, k: 1000}\n", "isolators[1].k",
         "unknown key \"k\": did you mean \"K\"?"},
        /* too far from dir (5 edits): the missing key is the error */
        {"  - {type: spring, name: s, at: [0, 0, 0], drection: z, K: 1000}\n", "isolators[1].dir",
         "missing required key \"dir\""},
        {"  - {type: spring, name: s, at: [0, 0, 0], dri: z, K: 1000}\n", "isolators[1].dri",
         "unknown key \"dri\": did you mean \"dir\"?"},
        {"  - {type: spring, name: s, at: [0, 0, 0], dir: z, K: 1000, relative_too: datum}\n",
         "isolators[1].relative_too", "unknown key \"relative_too\": did you mean \"relative_to\"?"},
        {"excitaton: unit_hub_forces\n", "excitaton", "unknown key \"excitaton\": did you mean \"excitation\"?"},
    };
    char msg[1024], key[256];
    for (size_t i = 0; i < sizeof T / sizeof T[0]; i++) {
        iso_status st = load_extra(T[i].extra, msg, sizeof msg, key, sizeof key);
        int ok = st == ISO_ERR_SPEC && !strcmp(key, T[i].key) &&
                 (strstr(msg, "unknown key") || (T[i].want && strstr(T[i].want, "missing"))) &&
                 (T[i].want ? strstr(msg, T[i].want) != NULL : strstr(msg, "did you mean") == NULL);
        tu_check(ok, "typo %zu: observed %s key \"%s\" \"%s\", expected ISO_ERR_SPEC at %s with %s%s%s", i,
                 status_name(st), key, msg, T[i].key, T[i].want ? "\"" : "", T[i].want ? T[i].want : "no suggestion",
                 T[i].want ? "\"" : "");
    }
}

/* Error messages in the spec's units (issue 11, docs/units.md): the
 * formatter gives a value in the unit first written for its kind, else the
 * units: system's; the builder's SI messages are rewritten value by value,
 * and stay as they are for an SI spec. */
static void test_error_units(void)
{
    static const char imp[] = "isotune: 1\nunits: imperial\ngravity: \"32.2 ft/s^2\"\n"
                              "rotor: {blades: 2, speed: \"413 rpm\"}\n"
                              "aircraft: {mass: 62.11, inertia: {xx: 140, yy: 524, zz: 492}}\n"
                              "upper: {mass: 12.42, inertia: {xx: 3.56, yy: 3.6, zz: 0.13}, cg: [0, 0, 1.5]}\n"
                              "hub: [0, 0, 2]\n"
                              "isolators:\n  - {type: spring, name: S, at: [0, 0, 1], dir: z, K: \"8000 lbf/in\"}\n";
    static const char si[] = "isotune: 1\nunits: si\n"
                             "rotor: {blades: 2, speed: \"413 rpm\"}\n"
                             "aircraft: {mass: 906, inertia: {xx: 190, yy: 710, zz: 667}}\n"
                             "upper: {mass: 181, inertia: {xx: 4.8, yy: 4.9, zz: 0.18}, cg: [0, 0, 0.46]}\n"
                             "hub: [0, 0, 0.6]\n"
                             "isolators:\n  - {type: spring, name: S, at: [0, 0, 0.3], dir: z, K: \"1.4e6 N/m\"}\n";
    static const char builder[] = "mass must be positive and finite (got 0 kg); M3 = 14.5939 kg, "
                                  "K = 1.40102e+06 N/m, C = 14.5939 N s/m, F = 4.44822 N, "
                                  "(got xx=-31.19 yy=2 zz=3 xy=0 xz=0 yz=0 kg m^2), 10 Hz, K3/M3 2 kgx";
    struct {
        const char *text, *what;
        const char *mass, *inertia, *stiff, *len, *force, *out;
    } t[] = {
        {imp, "imperial", "1 slug", "-23.0046 slug ft^2", "8000 lbf/in", "1 ft", "1 lbf",
         "mass must be positive and finite (got 0 slug); M3 = 1 slug, K = 8000 lbf/in, C = 1 lbf s/ft, "
         "F = 1 lbf, (got xx=-23.005 yy=1.4751 zz=2.2127 xy=0 xz=0 yz=0 slug ft^2), 10 Hz, K3/M3 2 kgx"},
        {si, "si", "14.5939 kg", "-31.19 kg m^2", "1.40101e+06 N/m", "0.3048 m", "4.44822 N", builder},
    };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        iso_spec *s = iso_spec_create();
        iso_status st = iso_spec_load_string(s, t[i].text, strlen(t[i].text), "<error-units>", NULL);
        if (!tu_check(st == ISO_OK, "%s error-units spec loads (%s)", t[i].what, iso_spec_message(s))) {
            iso_spec_destroy(s);
            continue;
        }
        spec_ctx c;
        memset(&c, 0, sizeof c);
        c.sp = s;
        char b[256];
        spec_fmt_qty(&c, SU_MASS, SLUG, b, sizeof b);
        tu_check(!strcmp(b, t[i].mass), "%s: one slug reads \"%s\", expected \"%s\"", t[i].what, b, t[i].mass);
        spec_fmt_qty(&c, SU_INERTIA, -31.19, b, sizeof b);
        tu_check(!strcmp(b, t[i].inertia), "%s: -31.19 kg m^2 reads \"%s\", expected \"%s\"", t[i].what, b,
                 t[i].inertia);
        spec_fmt_qty(&c, SU_STIFF, 8000 * LBF / 0.0254, b, sizeof b);
        tu_check(!strcmp(b, t[i].stiff), "%s: 8000 lbf/in reads \"%s\" (the unit written), expected \"%s\"",
                 t[i].what, b, t[i].stiff);
        spec_fmt_qty(&c, SU_LEN, FT, b, sizeof b);
        tu_check(!strcmp(b, t[i].len), "%s: one ft reads \"%s\", expected \"%s\"", t[i].what, b, t[i].len);
        spec_fmt_qty(&c, SU_FORCE, LBF, b, sizeof b);
        tu_check(!strcmp(b, t[i].force), "%s: one lbf reads \"%s\", expected \"%s\"", t[i].what, b, t[i].force);
        char o[512];
        spec_si_text(&c, builder, o, sizeof o);
        tu_check(!strcmp(o, t[i].out), "%s: builder message\n  observed \"%s\"\n  expected \"%s\"", t[i].what, o,
                 t[i].out);
        iso_spec_destroy(s);
    }
}

/* text reads as case01 does: the same matrices and isolator mass (exactly,
 * to 1e-14: one value written two ways, or by an alias or a merge key). */
static void same_as_case01(const char *label, const char *text)
{
    iso_spec *a = iso_spec_create(), *b = iso_spec_create();
    iso_model *ma = build_file(a, tu_path("problems/kaman1968/case01.yaml"));
    iso_model *mb = build_mem(b, text, label);
    if (ma && mb) {
        size_t n = iso_model_ndof(ma);
        if (tu_check(n == iso_model_ndof(mb), "%s: ndof observed %zu, expected %zu", label, iso_model_ndof(mb), n)) {
            char what[256];
            snprintf(what, sizeof what, "%s: mass matrix", label);
            compare_matrices(what, iso_model_mass_matrix(mb), iso_model_mass_matrix(ma), n, 1e-14);
            snprintf(what, sizeof what, "%s: stiffness matrix", label);
            compare_matrices(what, iso_model_stiffness_matrix(mb), iso_model_stiffness_matrix(ma), n, 1e-14);
        }
        tu_close(iso_model_isolator_mass(mb), iso_model_isolator_mass(ma), 1e-14, 0, "%s: isolator mass", label);
        tu_close(iso_spec_case(b)->rotor_omega, iso_spec_case(a)->rotor_omega, 1e-14, 0, "%s: rotor speed", label);
        tu_close(iso_spec_case(b)->gravity, iso_spec_case(a)->gravity, 1e-14, 0, "%s: gravity", label);
    }
    iso_model_destroy(ma);
    iso_model_destroy(mb);
    iso_spec_destroy(a);
    iso_spec_destroy(b);
}

/* case01's text with each (a, b) applied once (NULL, after a failed check,
 * if one does not apply). */
static char *case01_with(const char *const (*subs)[2], size_t n)
{
    char *s = tu_read_file(tu_path("problems/kaman1968/case01.yaml"));
    for (size_t i = 0; s && i < n; i++) {
        char *t = tu_replace(s, subs[i][0], subs[i][1]);
        if (!t) tu_check(0, "edit %zu (\"%s\") of case01 applies", i, subs[i][0]);
        free(s);
        s = t;
    }
    return s;
}

#define CASE01_WITH(label, ...)                                                                                  \
    do {                                                                                                         \
        static const char *const subs_[][2] = {__VA_ARGS__};                                                     \
        char *t_ = case01_with(subs_, sizeof subs_ / sizeof subs_[0]);                                           \
        if (t_) same_as_case01(label, t_);                                                                       \
        free(t_);                                                                                                \
    } while (0)

/* YAML 1.1 merge keys (<<: *base, <<: [*a, *b]): the merged pairs are read,
 * a pair of the mapping itself wins, an earlier source wins over a later one;
 * a top-level key that only holds anchors for them is not an unknown key.
 * (They were refused: "isolators[0].type: missing required key".) */
static void test_merge_keys(void)
{
    CASE01_WITH("merge key: one base",
                {"isolators:\n  - type: davi2d\n",
                 "defaults:\n  davi: &davi {type: davi2d, relative_to: upper_cg, rho: -8, j: 27}\n"
                 "isolators:\n  - <<: *davi\n"},
                {"    relative_to: upper_cg\n", ""}, {"    rho: -8\n    j: 27\n", ""});
    CASE01_WITH("merge key: a list, own pairs and earlier sources win",
                {"    rho: -8\n    j: 27\n", "    rho: -8\n    <<: [{rho: -9, j: 27}, {j: 28, rho: -7}]\n"});
    CASE01_WITH("merge key: a base mapping with its own merge",
                {"hub: [0, 0, 2]\n", "hub: [0, 0, 2]\nx-base: &b0 {rho: -8}\nx-bar: &b1 {<<: *b0, j: 27}\n"},
                {"    rho: -8\n    j: 27\n", "    <<: *b1\n"});
    /* A merged key is read as the mapping's own: an unknown one is refused. */
    static const char *const bad[][2] = {{"rho: -8\n", "rho: -8\n    <<: {rho: -9, Kq: 3}\n"}};
    char *t = case01_with(bad, 1);
    iso_spec *sp = iso_spec_create();
    iso_status st = t ? load_mem(sp, t, "<merge-unknown>", NULL) : ISO_ERR_INVALID;
    tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "unknown key \"Kq\""),
             "a merged unknown key is an unknown key: observed %s \"%s\"", status_name(st), iso_spec_message(sp));
    free(t);
    iso_spec_destroy(sp);
}

/* f and g of the problem of text at its start shifted by 0.3 of each range. */
static int eval_shifted(const char *text, const char *label, double *f, double *g, size_t gmax, size_t *m)
{
    iso_spec *sp = iso_spec_create();
    iso_problem *p = iso_problem_create();
    int ok = 0;
    iso_status st = load_mem(sp, text, label, NULL);
    if (tu_check(st == ISO_OK, "%s: load: observed %s \"%s\"", label, status_name(st), iso_spec_message(sp)) &&
        tu_check(iso_problem_setup(p, sp) == ISO_OK, "%s: setup: %s", label, iso_problem_message(p))) {
        size_t n = iso_problem_n_vars(p);
        *m = iso_problem_n_constraints(p);
        double x[64], lo[64], hi[64];
        if (tu_check(n <= 64 && *m <= gmax, "%s: %zu variables, %zu constraints", label, n, *m)) {
            iso_problem_start(p, x);
            iso_problem_bounds(p, lo, hi);
            for (size_t k = 0; k < n; k++) x[k] += 0.3 * (hi[k] - x[k]);
            ok = iso_problem_eval(p, x, f, NULL, g, NULL) == ISO_OK;
        }
    }
    iso_problem_destroy(p);
    iso_spec_destroy(sp);
    return ok;
}

/* YAML 1.1's booleans (mirror: yes, total: on) read as true and false do
 * (they were refused: "expected true or false"), and a plain number with a
 * leading zero (YAML 1.1 octal) is refused, not read as decimal. */
static void test_yaml11_scalars(void)
{
    char *src = tu_read_file(tu_path("problems/kaman1968/tune-case01-layout.yaml"));
    const char *forms[][2] = {{"mirror: true", "mirror: yes"}, {"mirror: true", "mirror: On"},
                              {"mirror: true", "mirror: 'true'"}};
    double f0 = 0, g0[256], f1 = 0, g1[256];
    size_t m0 = 0, m1 = 0;
    if (src && eval_shifted(src, "tune-case01-layout", &f0, g0, 256, &m0))
        for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++) {
            char *a = tu_replace(src, forms[i][0], forms[i][1]), *b = a ? tu_replace(a, forms[i][0], forms[i][1]) : NULL;
            if (b && eval_shifted(b, forms[i][1], &f1, g1, 256, &m1)) {
                int same = m1 == m0 && f1 == f0;
                for (size_t k = 0; same && k < m0; k++) same = g1[k] == g0[k];
                tu_check(same, "%s reads as mirror: true (f %.17g vs %.17g, %zu vs %zu constraints)", forms[i][1], f1,
                         f0, m1, m0);
            }
            free(a);
            free(b);
        }
    /* no reads as false: the same refusal (a linked x needs mirror). */
    char *a = src ? tu_replace(src, "mirror: true", "mirror: no") : NULL;
    char *b = src ? tu_replace(src, "mirror: true", "mirror: false") : NULL;
    if (a && b) {
        iso_spec *sa = iso_spec_create(), *sb = iso_spec_create();
        iso_status sta = load_mem(sa, a, "<l>", NULL), stb = load_mem(sb, b, "<l>", NULL);
        tu_check(sta == stb && !strcmp(iso_spec_message(sa), iso_spec_message(sb)),
                 "mirror: no reads as mirror: false: observed %s \"%s\", expected %s \"%s\"", status_name(sta),
                 iso_spec_message(sa), status_name(stb), iso_spec_message(sb));
        iso_spec_destroy(sa);
        iso_spec_destroy(sb);
    }
    free(a);
    free(b);
    free(src);
    iso_spec *sp = iso_spec_create();
    const char *octal[][2] = {{"j: 27", "j: 033"}, {"blades: 2,", "blades: 02,"}, {"rho: -8", "rho: -010"}};
    for (size_t i = 0; i < sizeof octal / sizeof octal[0]; i++) {
        char *t = case01_with(&octal[i], 1);
        iso_status st = t ? load_mem(sp, t, octal[i][1], NULL) : ISO_ERR_INVALID;
        tu_check(st == ISO_ERR_SPEC && strstr(iso_spec_message(sp), "leading zero"),
                 "%s is refused (octal in YAML 1.1): observed %s \"%s\"", octal[i][1], status_name(st),
                 iso_spec_message(sp));
        free(t);
    }
    CASE01_WITH("units: Imperial", {"units: imperial", "units: Imperial"});
    CASE01_WITH("quoted \"027\" and 0.5e2 forms", {"j: 27", "j: \"027\""}, {"rho: -8", "rho: -0008.0"});
    iso_spec_destroy(sp);
}

/* Block scalars (| and >) keep a final line break; a number written so is
 * the number (j: |\n 27 was refused: 'unit expected at "\n"'). */
static void test_block_scalars(void)
{
    CASE01_WITH("numbers as block scalars", {"j: 27", "j: |\n      27"}, {"rho: -8", "rho: >\n      -8\n"},
                {"K: \"95996.375 lbf/ft\"                  # each, vertical and lateral; total 383985.5 lbf/ft over 4",
                 "K: >  # folded\n      95996.375 lbf/ft"}, {"blades: 2,", "blades: !!int 2,"});
}

/* Harmonics written with spaces or '*' ("2 N/rev", "3*N/rev", "1 /rev") are
 * 2N/rev, 3N/rev and 1/rev, labels too (they were refused: "bad harmonic"). */
static void test_harmonic_spellings(void)
{
    static const char *const subs[][2] = {
        {"hub: [0, 0, 2]", "harmonics: [1 /rev, 1N/rev, 2 N/rev, 3*N/rev, \"4 * N/rev\"]\nhub: [0, 0, 2]"}};
    static const char *const want[] = {"1/rev", "1N/rev", "2N/rev", "3N/rev", "4N/rev"};
    char *t = case01_with(subs, 1);
    iso_spec *a = iso_spec_create(), *b = iso_spec_create();
    iso_status st = t ? load_mem(b, t, "<harmonics>", NULL) : ISO_ERR_INVALID;
    if (tu_check(st == ISO_OK, "harmonics with spaces: observed %s \"%s\"", status_name(st), iso_spec_message(b)) &&
        tu_check(iso_spec_load_file(a, tu_path("problems/kaman1968/case01.yaml"), NULL) == ISO_OK, "case01 loads")) {
        const iso_case *ca = iso_spec_case(a), *cb = iso_spec_case(b);
        if (tu_check(cb->n_harmonics == 5 && ca->n_harmonics == 5, "5 harmonics (observed %zu)", (size_t)cb->n_harmonics))
            for (size_t k = 0; k < 5; k++) {
                tu_close(cb->harmonics[k].omega, ca->harmonics[k].omega, 1e-15, 0, "harmonic %zu", k);
                tu_check(!strcmp(cb->harmonics[k].label, want[k]), "harmonic %zu label: observed \"%s\", expected \"%s\"",
                         k, cb->harmonics[k].label, want[k]);
            }
    }
    free(t);
    iso_spec_destroy(a);
    iso_spec_destroy(b);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_bad_files();
    test_huge_hub();
    test_huge_at();
    test_alias_bomb();
    test_small_hostile();
    test_kaman_cases();
    test_si_equivalence();
    test_weight_vs_mass();
    test_relative_to();
    test_davi_repetition();
    test_shares_per_point();
    test_tune();
    test_explicit_bodies();
    test_dual_below();
    test_nomem();
    test_dual_bar_limit();
    test_r_with_j();
    test_typos();
    test_error_units();
    test_merge_keys();
    test_yaml11_scalars();
    test_block_scalars();
    test_harmonic_spellings();
    return tu_done();
}
