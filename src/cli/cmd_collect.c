/* isotune collect: one CSV or JSON over the cases of a batch directory; and
 * what batch shares with it (batch.h): hashes, case records, figures, rows. */
/* realpath */
#define _XOPEN_SOURCE 700
#include "batch.h"
#include "cli.h"
#include "../dtoa.h" /* the library's number writer (private, linked in) */

#include <dirent.h>
#include <errno.h>
#include <json-c/json.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

uint64_t batch_fnv1a(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        h ^= b[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

int batch_spec_hash(const char *spec, const char *task, uint64_t *out)
{
    return batch_spec_hash_version(spec, task, iso_build_id(), out);
}

void batch_spec_id(const char *spec, char *buf, size_t n)
{
    char *r = realpath(spec, NULL);
    snprintf(buf, n, "%s", r ? r : spec);
    free(r);
}

int batch_spec_hash_version(const char *spec, const char *task, const char *version, uint64_t *out)
{
    FILE *f = fopen(spec, "rb");
    if (!f) return -1;
    uint64_t h = BATCH_FNV_INIT;
    unsigned char buf[65536];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0) h = batch_fnv1a(h, buf, k);
    int bad = ferror(f);
    fclose(f);
    if (bad) return -1;
    h = batch_fnv1a(h, "", 1);
    h = batch_fnv1a(h, task, strlen(task));
    h = batch_fnv1a(h, "", 1);
    h = batch_fnv1a(h, version, strlen(version));
    *out = h;
    return 0;
}

int batch_read_done(const char *dir, const char *stem, batch_done *d)
{
    char path[8192];
    snprintf(path, sizeof path, "%s/%s.done", dir, stem);
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    memset(d, 0, sizeof *d);
    d->exit_code = INT_MIN;
    char line[8192];
    int have_hash = 0, have_magic = 0;
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = 0;
        char *v = strchr(line, ' ');
        if (!v) continue;
        *v++ = 0;
        if (!strcmp(line, "isotune-batch")) have_magic = 1;
        else if (!strcmp(line, "hash")) {
            char *end;
            errno = 0;
            d->hash = strtoull(v, &end, 16);
            have_hash = !*end && end != v && !errno;
        } else if (!strcmp(line, "task")) snprintf(d->task, sizeof d->task, "%s", v);
        else if (!strcmp(line, "status")) snprintf(d->status, sizeof d->status, "%s", v);
        else if (!strcmp(line, "exit_code")) d->exit_code = atoi(v);
        else if (!strcmp(line, "spec")) snprintf(d->spec, sizeof d->spec, "%s", v);
        else if (!strcmp(line, "path")) snprintf(d->path, sizeof d->path, "%s", v);
        else if (!strcmp(line, "version")) snprintf(d->version, sizeof d->version, "%s", v);
        else if (!strcmp(line, "message")) snprintf(d->message, sizeof d->message, "%s", v);
    }
    fclose(f);
    return have_magic && have_hash && d->task[0] && d->status[0] ? 0 : -1;
}

void *batch_read_error(const char *dir, const char *stem)
{
    char path[8192];
    snprintf(path, sizeof path, "%s/%s.error.json", dir, stem);
    json_object *o = json_object_from_file(path), *c;
    if (o && json_object_is_type(o, json_type_object) && json_object_object_get_ex(o, "case", &c) &&
        json_object_is_type(c, json_type_string) && !strcmp(json_object_get_string(c), stem))
        return o;
    json_object_put(o);
    return NULL;
}

const char *batch_status_name(int rc)
{
    switch (rc) {
    case EXIT_OK: return "ok";
    case EXIT_USAGE: return "usage_error";
    case EXIT_INPUT: return "invalid_input";
    case EXIT_UNSOLVABLE: return "unsolvable";
    case EXIT_OUTPUT: return "output_error";
    case EXIT_INFEASIBLE: return "infeasible";
    case EXIT_FAILED: return "failed";
    case EXIT_NOT_PROVEN: return "not_proven";
    case EXIT_PUBLISHED_DIFFERS: return "published_differs";
    case EXIT_UNSUPPORTED: return "unsupported";
    case EXIT_RESONANCE_UNSTABLE: return "unstable";
    case EXIT_TRAVEL_EXCEEDS: return "travel_exceeds";
    case -1: return "pending";
    case -2: return "killed";
    case -3: return "timeout";
    case -4: return "fork_failed";
    default: return "crashed"; /* BATCH_RC_CRASHED, or a code no command gives */
    }
}

/* ---- Headline figures --------------------------------------------------- */

/* A column: its name (units in it), the tasks it belongs to, and where in the
 * command's JSON it is ("a.b.0": key a, key b, element 0; "#a": the length
 * of array a; "#a.k": how many elements of a have k true). */
typedef struct {
    unsigned task;
    const char *name, *path;
    double scale; /* 0: the number as written; else times this (rad/s to rpm) */
} figure;

#define RAD_S_TO_RPM (60 / (2 * ISO_PI))

static const figure figures[] = {
    {1, "static_deflection_m", "static_deflection_m", 0},
    {1, "vertical_rate_n_per_m", "vertical_rate_n_per_m", 0},
    {1, "isolator_weight_n", "isolator_weight_n", 0},
    {1, "isolator_weight_fraction", "isolator_weight_fraction", 0},
    {1, "gross_weight_n", "gross_weight_n", 0},
    {1, "f1_hz", "natural_frequencies_hz.0", 0},
    {1, "notch_hz", "notch_frequencies_hz.0", 0},
    {1, "E_x_Nrev_ratio", "effectivity.N/rev.x", 0},
    {1, "E_y_Nrev_ratio", "effectivity.N/rev.y", 0},
    {1, "E_z_Nrev_ratio", "effectivity.N/rev.z", 0},
    {1, "E_roll_Nrev_ratio", "effectivity.N/rev.roll", 0},
    {1, "E_pitch_Nrev_ratio", "effectivity.N/rev.pitch", 0},
    {1, "E_z_1rev_ratio", "effectivity.1/rev.z", 0},
    {2, "outcome", "status", 0},
    {2, "algorithm", "algorithm", 0},
    {2, "objective_value", "objective_value", 0},
    {2, "objective_value_start", "objective_value_start", 0},
    /* the two objective columns are in the objective's own unit (N, m, or
     * none for a ratio): a column of mixed units needs its unit beside it */
    {2, "objective_unit", "objective_unit", 0},
    {2, "opt_isolator_weight_n", "isolator_weight_n", 0},
    {2, "opt_static_deflection_m", "static_deflection_m", 0},
    {2, "max_violation", "max_violation", 0},
    {2, "evaluations", "evaluations", 0},
    {2, "opt_E_z_Nrev_ratio", "effectivity.N/rev.z", 0},
    {4, "hypervolume", "hypervolume", 0},
    {4, "points", "#points", 0},
    {4, "points_on_front", "#points.on_front", 0},
    /* resonance: the operating range's verdict and the first unstable range */
    {8, "unstable_in_operating", "operating.unstable", 0},
    {8, "least_lag_damping_ratio", "operating.least_lag_damping_ratio", 0},
    {8, "least_lag_damping_at_rpm", "operating.least_lag_damping_at_rad_per_s", RAD_S_TO_RPM},
    {8, "margin_fraction", "operating.margin_fraction", 0},
    {8, "unstable_ranges", "#unstable_ranges", 0},
    {8, "first_unstable_from_rpm", "unstable_ranges.0.from_rad_per_s", RAD_S_TO_RPM},
    {8, "first_unstable_to_rpm", "unstable_ranges.0.to_rad_per_s", RAD_S_TO_RPM},
    /* whether those edges are the sweep's ends, not found edges: the range
     * may reach past them (the weak damper's 123.9 rpm, the sweep's start) */
    {8, "first_unstable_from_is_sweep_end", "unstable_ranges.0.from_is_sweep_end", 0},
    {8, "first_unstable_to_is_sweep_end", "unstable_ranges.0.to_is_sweep_end", 0},
    /* the travel constraints checked by time integration (exit 12): how
     * many travel figures exceed their limit at the optimum, and how many
     * front points have one that does; last, so the earlier columns keep
     * their places */
    {2, "travel_exceeds", "travel_verification.exceeds", 0},
    {4, "front_travel_exceeds", "n_front_travel_exceeds", 0},
};
#define N_FIGURES (sizeof figures / sizeof figures[0])

int batch_task_bit(const char *task)
{
    if (!strcmp(task, "solve")) return 1;
    if (!strcmp(task, "optimize")) return 2;
    if (!strcmp(task, "pareto")) return 4;
    if (!strcmp(task, "resonance")) return 8;
    return 0;
}

/* A column's name: solve's names are plain; optimize repeats some of them
 * with "opt_" so that a mixed directory keeps the two apart. With one task
 * only, the plain name is used. */
static const char *column_name(const figure *g, unsigned mask)
{
    if (mask == 2 && !strncmp(g->name, "opt_", 4)) return g->name + 4;
    return g->name;
}

static json_object *walk(json_object *o, const char *path)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *tok = buf, *next; tok && o; tok = next) {
        next = strchr(tok, '.');
        if (next) *next++ = 0;
        if (json_object_is_type(o, json_type_array)) {
            char *end;
            long i = strtol(tok, &end, 10);
            o = *end || i < 0 || (size_t)i >= json_object_array_length(o) ? NULL
                                                                          : json_object_array_get_idx(o, (size_t)i);
        } else if (!json_object_object_get_ex(o, tok, &o)) {
            o = NULL;
        }
    }
    return o;
}

/* "effectivity.N/rev.z" and "effectivity.1/rev.z" name the harmonic by
 * what it is, not by how the spec wrote it: a spec may list N/rev as
 * "2/rev" (two blades), "4/rev" (four) or "28 Hz", and 1/rev as "1.0/rev".
 * When the effectivity has no key of that name, the harmonic is the one in
 * harmonics_hz whose frequency is N x (or 1 x) rotor.speed_hz, so the
 * column is not left empty (which reads "not excited") for a harmonic the
 * report has. Returns that harmonic's effectivity object and sets *rest to
 * the path below it (the label itself may hold a '.'), or NULL. */
static json_object *resolve_harmonic(json_object *root, const char *path, const char **rest,
                                     const char **label)
{
    static const char pre[] = "effectivity.";
    size_t lp = sizeof pre - 1;
    if (strncmp(path, pre, lp)) return NULL;
    const char *h = path + lp, *dot = strchr(h, '.');
    int nrev = !strncmp(h, "N/rev.", 6), onerev = !strncmp(h, "1/rev.", 6);
    if (!dot || (!nrev && !onerev)) return NULL;
    json_object *eff, *hz, *rot, *v, *jb, *js;
    char lab[8];
    snprintf(lab, sizeof lab, "%.*s", (int)(dot - h), h);
    if (!json_object_object_get_ex(root, "effectivity", &eff) || json_object_object_get_ex(eff, lab, &v) ||
        !json_object_object_get_ex(root, "harmonics_hz", &hz) || !json_object_is_type(hz, json_type_object) ||
        !json_object_object_get_ex(root, "rotor", &rot) || !json_object_object_get_ex(rot, "blades", &jb) ||
        !json_object_object_get_ex(rot, "speed_hz", &js))
        return NULL;
    double want = (nrev ? json_object_get_double(jb) : 1.0) * json_object_get_double(js);
    if (!(want > 0)) return NULL;
    json_object_object_foreach(hz, key, val)
    {
        if (fabs(json_object_get_double(val) - want) <= 1e-9 * want && json_object_object_get_ex(eff, key, &v)) {
            *rest = dot + 1;
            *label = key;
            return v;
        }
    }
    return NULL;
}

/* Whether "effectivity.H.D" (H the harmonic's label in the JSON: label
 * when resolve_harmonic found it, else the path's) is an exact notch, one
 * the command lists in effectivity_notches ({"harmonic": H, "direction":
 * D}); its value is then the cap 1e12. */
static int is_notch(json_object *root, const char *path, const char *label)
{
    static const char pre[] = "effectivity.";
    size_t lp = sizeof pre - 1;
    const char *dir = strrchr(path, '.');
    json_object *list;
    if (strncmp(path, pre, lp) || !dir || dir < path + lp ||
        !json_object_object_get_ex(root, "effectivity_notches", &list) ||
        !json_object_is_type(list, json_type_array))
        return 0;
    char lab[128];
    if (label) snprintf(lab, sizeof lab, "%s", label);
    else snprintf(lab, sizeof lab, "%.*s", (int)(dir - path - lp), path + lp);
    dir++;
    for (size_t i = 0, n = json_object_array_length(list); i < n; i++) {
        json_object *e = json_object_array_get_idx(list, i), *h, *d;
        if (json_object_object_get_ex(e, "harmonic", &h) && json_object_object_get_ex(e, "direction", &d) &&
            json_object_is_type(h, json_type_string) && json_object_is_type(d, json_type_string) &&
            !strcmp(json_object_get_string(h), lab) && !strcmp(json_object_get_string(d), dir))
            return 1;
    }
    return 0;
}

static void cell_of(json_object *root, const char *path, double scale, batch_cell *c)
{
    c->text = NULL;
    c->is_string = 0;
    c->is_notch = 0;

    if (path[0] == '#') {
        char arr[128];
        const char *key = strchr(path, '.');
        snprintf(arr, sizeof arr, "%.*s", key ? (int)(key - path - 1) : (int)strlen(path + 1), path + 1);
        json_object *a = walk(root, arr);
        if (!a || !json_object_is_type(a, json_type_array)) return;
        size_t n = json_object_array_length(a), k = 0;
        for (size_t i = 0; i < n; i++) {
            json_object *v;
            if (!key) k++;
            else if (json_object_object_get_ex(json_object_array_get_idx(a, i), key + 1, &v) &&
                     json_object_get_boolean(v))
                k++;
        }
        char num[32];
        snprintf(num, sizeof num, "%zu", k);
        c->text = strdup(num);
        return;
    }
    const char *rest = NULL, *label = NULL;
    json_object *hv = resolve_harmonic(root, path, &rest, &label);
    json_object *v = hv ? walk(hv, rest) : walk(root, path);
    if (!v) return;
    c->is_notch = is_notch(root, path, label);
    switch (json_object_get_type(v)) {
    case json_type_string:
        c->text = strdup(json_object_get_string(v));
        c->is_string = 1;
        break;
    case json_type_int:
    case json_type_double:
        if (scale != 0) {
            /* another unit: the scaled number's shortest round-trip
             * decimal, as the commands write numbers */
            char num[ISO_DTOA_BUFSIZE];
            iso_dtoa_shortest(num, json_object_get_double(v) * scale);
            c->text = strdup(num);
            break;
        }
        /* fall through */
    case json_type_boolean:
        /* The number as the command wrote it (json-c keeps the text). */
        c->text = strdup(json_object_to_json_string_ext(v, JSON_C_TO_STRING_PLAIN));
        break;
    default: break;
    }
}

char *batch_read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, len = 0;
    char *s = malloc(cap);
    size_t k;
    while (s && (k = fread(s + len, 1, cap - len - 1, f)) > 0) {
        len += k;
        if (cap - len < 2) {
            char *t = realloc(s, cap *= 2);
            if (!t) {
                free(s);
                s = NULL;
            }
            s = t;
        }
    }
    fclose(f);
    if (s) s[len] = 0;
    return s;
}

void batch_row_free(batch_row *r)
{
    if (r->cells)
        for (size_t i = 0; i < N_FIGURES; i++) free(r->cells[i].text);
    free(r->cells);
    free(r->message);
    r->cells = NULL;
    r->message = NULL;
    for (int k = 0; k < 3; k++) {
        if (r->own[k] && r->spec == r->own[k]) r->spec = NULL;
        if (r->own[k] && r->task == r->own[k]) r->task = NULL;
        if (r->own[k] && r->status == r->own[k]) r->status = NULL;
        free(r->own[k]);
        r->own[k] = NULL;
    }
}

static const char *own(batch_row *r, int k, const char *s)
{
    free(r->own[k]);
    r->own[k] = strdup(s);
    return r->own[k];
}

static int has_report(int code)
{
    return code == EXIT_OK || code == EXIT_NOT_PROVEN || code == EXIT_PUBLISHED_DIFFERS || code == EXIT_INFEASIBLE ||
           code == EXIT_FAILED || code == EXIT_RESONANCE_UNSTABLE || code == EXIT_TRAVEL_EXCEEDS;
}

int batch_row_from_dir(const char *dir, batch_row *r, unsigned mask, const uint64_t *hash)
{
    batch_row_free(r);
    r->has_result = r->has_error = 0;
    r->cells = calloc(N_FIGURES, sizeof *r->cells);
    batch_done d;
    int told = 0, load_result = 0;
    json_object *err = NULL, *v;
    if (batch_read_done(dir, r->stem, &d) == 0) {
        uint64_t today;
        int stale;
        if (hash) {
            stale = *hash != d.hash;
        } else {
            const char *spec = d.path[0] ? d.path : d.spec;
            stale = d.version[0] && spec[0] && batch_spec_hash_version(spec, d.task, d.version, &today) == 0 &&
                    today != d.hash;
        }
        if (!r->spec && d.spec[0]) r->spec = own(r, 0, d.spec);
        if (!r->task) r->task = own(r, 1, d.task);
        told = 1;
        if (stale) {
            /* Not this spec's result: as if never computed. */
            r->status = own(r, 2, "pending");
            r->exit_code = INT_MIN;
            return told;
        }
        r->status = own(r, 2, d.status);
        r->exit_code = d.exit_code;
        load_result = has_report(d.exit_code);
        if (d.message[0]) r->message = strdup(d.message);
        err = batch_read_error(dir, r->stem); /* a failure that is final (2, 3, 5, 6, 9) */
    } else if ((err = batch_read_error(dir, r->stem))) {
        told = 1;
        r->exit_code = INT_MIN;
        if (json_object_object_get_ex(err, "status", &v) && json_object_is_type(v, json_type_string))
            r->status = own(r, 2, json_object_get_string(v));
        if (!r->task && json_object_object_get_ex(err, "task", &v) && json_object_is_type(v, json_type_string))
            r->task = own(r, 1, json_object_get_string(v));
        if (!r->spec && json_object_object_get_ex(err, "spec", &v) && json_object_is_type(v, json_type_string))
            r->spec = own(r, 0, json_object_get_string(v));
        if (json_object_object_get_ex(err, "exit_code", &v) && json_object_is_type(v, json_type_int))
            r->exit_code = json_object_get_int(v);
    }
    if (err) {
        r->has_error = 1;
        if (json_object_object_get_ex(err, "message", &v) && json_object_is_type(v, json_type_string)) {
            free(r->message);
            r->message = strdup(json_object_get_string(v));
        }
        json_object_put(err);
    }
    char path[8192];
    snprintf(path, sizeof path, "%s/%s.json", dir, r->stem);
    json_object *root = load_result ? json_object_from_file(path) : NULL;
    if (root) {
        r->has_result = 1;
        /* Only the row's own task's columns: in a mixed directory a solve
         * case has no opt_ figures, an optimize case no solve figures. */
        unsigned own_bit = r->task ? (unsigned)batch_task_bit(r->task) : 0;
        if (!own_bit) own_bit = mask;
        for (size_t i = 0; i < N_FIGURES && r->cells; i++)
            if (figures[i].task & mask & own_bit) cell_of(root, figures[i].path, figures[i].scale, &r->cells[i]);
        json_object_put(root);
    }
    return told;
}

/* ---- CSV and JSON -------------------------------------------------------- */

static void csv_field(FILE *f, const char *s)
{
    if (!s) return;
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static const char *const fixed_cols[] = {"case", "spec", "task", "status", "exit_code", "result", "message"};

void batch_csv_header(FILE *f, unsigned mask)
{
    for (size_t i = 0; i < sizeof fixed_cols / sizeof fixed_cols[0]; i++)
        fprintf(f, "%s%s", i ? "," : "", fixed_cols[i]);
    for (size_t i = 0; i < N_FIGURES; i++)
        if (figures[i].task & mask) fprintf(f, ",%s", column_name(&figures[i], mask));
    fputc('\n', f);
}

void batch_csv_row(FILE *f, const batch_row *r, unsigned mask)
{
    char result[4200] = "", code[16] = "";
    if (r->has_result) snprintf(result, sizeof result, "%s.json", r->stem);
    else if (r->has_error) snprintf(result, sizeof result, "%s.error.json", r->stem);
    if (r->exit_code != INT_MIN) snprintf(code, sizeof code, "%d", r->exit_code);
    csv_field(f, r->stem);
    fputc(',', f);
    csv_field(f, r->spec);
    fputc(',', f);
    csv_field(f, r->task);
    fputc(',', f);
    csv_field(f, r->status);
    fputc(',', f);
    csv_field(f, code);
    fputc(',', f);
    csv_field(f, result);
    fputc(',', f);
    csv_field(f, r->message);
    for (size_t i = 0; i < N_FIGURES; i++)
        if (figures[i].task & mask) {
            fputc(',', f);
            /* an exact notch is inf, as in sweep --csv (docs/output.md) */
            if (r->cells) csv_field(f, r->cells[i].text && r->cells[i].is_notch ? "inf" : r->cells[i].text);
        }
    fputc('\n', f);
}

void *batch_json_row(const batch_row *r, unsigned mask)
{
    json_object *o = json_object_new_object();
    if (!o) return NULL;
    char name[4200];
    int bad = 0;
    bad |= json_object_object_add(o, "case", json_object_new_string(r->stem));
    bad |= json_object_object_add(o, "spec", r->spec ? json_object_new_string(r->spec) : NULL);
    bad |= json_object_object_add(o, "task", json_object_new_string(r->task));
    bad |= json_object_object_add(o, "status", json_object_new_string(r->status));
    bad |= json_object_object_add(o, "exit_code", r->exit_code != INT_MIN ? json_object_new_int(r->exit_code) : NULL);
    snprintf(name, sizeof name, "%s.json", r->stem);
    bad |= json_object_object_add(o, "result", r->has_result ? json_object_new_string(name) : NULL);
    snprintf(name, sizeof name, "%s.error.json", r->stem);
    bad |= json_object_object_add(o, "error", r->has_error ? json_object_new_string(name) : NULL);
    bad |= json_object_object_add(o, "message", r->message ? json_object_new_string(r->message) : NULL);
    for (size_t i = 0; i < N_FIGURES; i++) {
        if (!(figures[i].task & mask)) continue;
        const batch_cell *c = r->cells ? &r->cells[i] : NULL;
        json_object *v = NULL;
        if (c && c->text) {
            if (c->is_string) v = json_object_new_string(c->text);
            else if (!strcmp(c->text, "true") || !strcmp(c->text, "false"))
                v = json_object_new_boolean(c->text[0] == 't');
            else v = json_object_new_double_s(strtod(c->text, NULL), c->text);
            if (!v) bad = 1;
        }
        bad |= json_object_object_add(o, column_name(&figures[i], mask), v);
    }
    if (bad) {
        json_object_put(o);
        return NULL;
    }
    return o;
}


/* The summary after each case: a temporary file renamed into place, but
 * not fsynced (three fsyncs per case would make the parent the bottleneck of
 * a batch of short cases); any rerun or `collect` rebuilds it from the
 * records, which are synced. */
static int open_quick(cli_out *o, const char *cmd, const char *path)
{
    size_t len = strlen(path) + 16;
    const char *slash = strrchr(path, '/');
    size_t dlen = slash ? (size_t)(slash - path) + 1 : 0;
    o->f = NULL;
    o->real = NULL;
    o->path = path;
    if (!(o->tmp = malloc(len))) {
        fprintf(stderr, "isotune %s: out of memory\n", cmd);
        return EXIT_OUTPUT;
    }
    snprintf(o->tmp, len, "%.*s.%s.XXXXXX", (int)dlen, path, path + dlen);
    int fd = mkstemp(o->tmp);
    mode_t um = umask(0);
    umask(um);
    if (fd < 0 || fchmod(fd, 0666 & ~um) != 0 || !(o->f = fdopen(fd, "w"))) {
        fprintf(stderr, "isotune %s: cannot write %s: %s\n", cmd, path, strerror(errno));
        if (fd >= 0) {
            close(fd);
            unlink(o->tmp);
        }
        free(o->tmp);
        o->tmp = NULL;
        return EXIT_OUTPUT;
    }
    return EXIT_OK;
}

static int commit_quick(cli_out *o, const char *cmd, int ok)
{
    int bad = fflush(o->f) != 0 || ferror(o->f);
    int e = errno;
    if (fclose(o->f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (ok && !bad && rename(o->tmp, o->path) != 0) {
        bad = 1;
        e = errno;
    }
    if (!ok || bad) unlink(o->tmp);
    if (ok && bad) fprintf(stderr, "isotune %s: cannot write %s: %s\n", cmd, o->path, strerror(e));
    free(o->tmp);
    o->tmp = NULL;
    o->f = NULL;
    return ok && bad ? EXIT_OUTPUT : EXIT_OK;
}

int batch_write_file(const char *path, const char *text, int durable)
{
    cli_out out;
    int rc = durable ? cli_out_open(&out, "batch", path) : open_quick(&out, "batch", path);
    if (rc) return rc;
    fputs(text, out.f);
    return durable ? cli_out_commit(&out, "batch", 1) : commit_quick(&out, "batch", 1);
}

int batch_write_summary(const char *path, const char *cmd, batch_row *rows, size_t n, unsigned mask, int json,
                        int durable)
{
    cli_out out;
    int quick = !durable && path;
    int rc = quick ? open_quick(&out, cmd, path) : cli_out_open(&out, cmd, path);
    if (rc) return rc;
    if (json) {
        json_object *a = json_object_new_array();
        int bad = !a;
        for (size_t i = 0; i < n && !bad; i++) {
            json_object *o = batch_json_row(&rows[i], mask);
            if (!o || json_object_array_add(a, o)) {
                json_object_put(o);
                bad = 1;
            }
        }
        const char *s = bad ? NULL : json_object_to_json_string_ext(a, JSON_C_TO_STRING_PRETTY |
                                                                         JSON_C_TO_STRING_SPACED |
                                                                         JSON_C_TO_STRING_NOSLASHESCAPE);
        if (s) fprintf(out.f, "%s\n", s);
        json_object_put(a);
        if (!s) {
            fprintf(stderr, "isotune %s: out of memory\n", cmd);
            if (quick) commit_quick(&out, cmd, 0);
            else cli_out_commit(&out, cmd, 0);
            return EXIT_OUTPUT;
        }
    } else {
        batch_csv_header(out.f, mask);
        for (size_t i = 0; i < n; i++) batch_csv_row(out.f, &rows[i], mask);
    }
    return quick ? commit_quick(&out, cmd, 1) : cli_out_commit(&out, cmd, 1);
}

/* ---- isotune collect ---------------------------------------------------- */

static const char *outp;
static int json;
static const cli_opt opts[] = {
    {"-o", CLI_STRING, &outp, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
};
const cli_command cli_collect_cmd = {
    "collect", "DIR [--json] [-o FILE]",
    "one CSV (or with --json one JSON array) over the cases of a batch directory: status,\n"
    "      exit code, result file, message and headline figures (units in the names)",
    opts, sizeof opts / sizeof opts[0], 1, 1};

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int ends_with(const char *s, const char *suf)
{
    size_t n = strlen(s), k = strlen(suf);
    return n > k && !strcmp(s + n - k, suf);
}

int cmd_collect(int argc, char **argv)
{
    const char *dir;
    int rc = cli_parse(&cli_collect_cmd, argc, argv, &dir);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    size_t n_rows = 0;
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "isotune collect: cannot read %s: %s\n", dir, strerror(errno));
        return EXIT_INPUT;
    }
    /* The cases: every <stem>.done, and every <stem>.error.json without one
     * (a case that timed out, crashed, was killed or interrupted). */
    char **stems = NULL;
    size_t n = 0, cap = 0;
    struct dirent *e;
    rc = 0;
    while ((e = readdir(d))) {
        const char *nm = e->d_name;
        if (nm[0] == '.') continue;
        size_t len = strlen(nm), k;
        if (ends_with(nm, ".done")) k = len - 5;
        else if (ends_with(nm, ".error.json")) k = len - 11;
        else continue;
        if (n == cap) {
            char **t = realloc(stems, (cap = cap ? 2 * cap : 64) * sizeof *t);
            if (!t) {
                rc = EXIT_OUTPUT;
                break;
            }
            stems = t;
        }
        if (!(stems[n] = strndup(nm, k))) {
            rc = EXIT_OUTPUT;
            break;
        }
        n++;
    }
    closedir(d);
    if (rc) {
        fprintf(stderr, "isotune collect: out of memory\n");
        for (size_t i = 0; i < n; i++) free(stems[i]);
        free(stems);
        return rc;
    }
    /* Sorted by case (bytewise), as summary.csv is. */
    if (n) qsort(stems, n, sizeof *stems, by_name);
    size_t m = 0; /* drop the duplicates (a .done and an .error.json) */
    for (size_t i = 0; i < n; i++) {
        if (m && !strcmp(stems[m - 1], stems[i])) free(stems[i]);
        else stems[m++] = stems[i];
    }
    n = m;
    batch_row *rows = calloc(n ? n : 1, sizeof *rows);
    unsigned mask = 0;
    if (!rows) {
        fprintf(stderr, "isotune collect: out of memory\n");
        rc = EXIT_OUTPUT;
        goto done;
    }
    /* A row for each stem that a record or its own error file tells: an
     * X.error.json that is not case X's (the result of a case "X.error"
     * written by an older isotune) is no case. Twice: the figures' columns
     * are known once every row's task is. */
    m = 0;
    for (size_t i = 0; i < n; i++) {
        batch_row *r = &rows[m];
        memset(r, 0, sizeof *r);
        r->stem = stems[i];
        if (batch_row_from_dir(dir, r, 0, NULL) && r->task && r->status) {
            mask |= (unsigned)batch_task_bit(r->task);
            m++;
        } else {
            batch_row_free(r);
        }
    }
    for (size_t i = 0; i < m; i++) {
        rows[i].spec = rows[i].task = rows[i].status = NULL;
        batch_row_from_dir(dir, &rows[i], mask, NULL);
    }
    rc = batch_write_summary(outp, "collect", rows, m, mask, json, 1);
    n_rows = m;
done:
    for (size_t i = 0; rows && i < n_rows; i++) batch_row_free(&rows[i]);
    for (size_t i = 0; i < n; i++) free(stems[i]);
    free(stems);
    free(rows);
    return rc;
}
