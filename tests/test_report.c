/* Reports (report.c, report_json.c, report_text.c).
 *  - The one JSON number writer: 10^5 random doubles (random bit patterns
 *    and everyday magnitudes) and the edge cases (zeros, subnormals, powers
 *    of ten, DBL_MAX, integers near 2^53) read back bit for bit, as the
 *    shortest of %.15g/%.16g/%.17g or fewer digits where those read back
 *    too (test_dtoa proves the shortest); non-finite numbers are null.
 *  - Each report's JSON parses and carries the library's own numbers
 *    exactly (iso_solve, the solver's mode shapes, iso_solver_sweep,
 *    iso_tr_analyze, iso_optimize on bundled problems); CSV to 9 digits; the
 *    text reports show their figures; bad arguments and write errors return
 *    their statuses. */
#include "dtoa.h"
#include "report.h"
#include "testutil.h"

#include <float.h>
#include <json-c/json.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* ---- helpers --------------------------------------------------------- */

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static uint64_t next_u64(void)
{
    /* xorshift64*: deterministic, no libc rand state. */
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 2685821657736338717ull;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* The text a report wrote into f (malloc'd, NUL-terminated). */
static char *slurp(FILE *f)
{
    long n = ftell(f);
    if (n < 0) return NULL;
    char *s = malloc((size_t)n + 1);
    if (!s) return NULL;
    rewind(f);
    size_t got = fread(s, 1, (size_t)n, f);
    s[got] = 0;
    return s;
}

/* Run a report into a temporary file; returns its text (or NULL) and its status. */
#define CAPTURE(st, text, call)                                                                    \
    do {                                                                                           \
        FILE *out = tmpfile();                                                                     \
        (st) = out ? (call) : ISO_ERR_IO;                                                          \
        (text) = out ? slurp(out) : NULL;                                                          \
        if (out) fclose(out);                                                                      \
    } while (0)

static json_object *parse(const char *text, const char *what)
{
    json_object *o = text ? json_tokener_parse(text) : NULL;
    tu_check(o != NULL, "%s: the JSON parses", what);
    return o;
}

static json_object *key(json_object *o, const char *k)
{
    json_object *v = NULL;
    if (o) json_object_object_get_ex(o, k, &v);
    return v;
}

static json_object *at(json_object *a, size_t i)
{
    return a && json_object_is_type(a, json_type_array) && i < json_object_array_length(a)
               ? json_object_array_get_idx(a, i)
               : NULL;
}

/* A JSON number equal to v bit for bit (null where v is not finite). */
static int num_is(json_object *o, double v)
{
    if (!isfinite(v)) return o == NULL;
    if (!o || !(json_object_is_type(o, json_type_double) || json_object_is_type(o, json_type_int))) return 0;
    return same_bits(json_object_get_double(o), v) || (v == 0 && json_object_get_double(o) == 0);
}

/* ---- the number writer ------------------------------------------------ */

/* The text iso_json_num gives v, serialised by json-c. */
static const char *num_text(double v, json_object **hold)
{
    *hold = iso_json_num(v);
    return *hold ? json_object_to_json_string(*hold) : "null";
}

/* Read back bit for bit, shortest of 15/16/17 digits, and through json-c's
 * own parser. Returns 1 if all hold. */
static int round_trip(double v, int report)
{
    json_object *o;
    const char *s = num_text(v, &o);
    double back = strtod(s, NULL);
    int ok = same_bits(back, v);
    char want[40];
    int p;
    for (p = 15; p <= 17; p++) {
        snprintf(want, sizeof want, "%.*g", p, v);
        if (strtod(want, NULL) == v) break;
    }
    if (v == 0 && signbit(v)) snprintf(want, sizeof want, "-0.0");
    /* The shortest round-trip writer (src/dtoa.c, tests/test_dtoa.c): the
     * same text as the first of %.15g/%.16g/%.17g that reads back, except
     * where fewer digits read back too (subnormals, powers of two): then
     * fewer digits than that. */
    int nd_s = 0, nd_w = 0;
    for (const char *c = s; *c && *c != 'e'; c++) nd_s += *c >= '0' && *c <= '9';
    for (const char *c = want; *c && *c != 'e'; c++) nd_w += *c >= '0' && *c <= '9';
    int shorter = ok && nd_s < nd_w && (fabs(v) < DBL_MIN || p > 15);
    ok = ok && (strcmp(s, want) == 0 || shorter);
    json_object *parsed = json_tokener_parse(s);
    ok = ok && parsed && same_bits(json_object_get_double(parsed), v);
    if (!ok && report) {
        uint64_t bits;
        memcpy(&bits, &v, sizeof bits);
        tu_check(0, "number %.17g (bits %016llx): written \"%s\", read back %.17g, shortest \"%s\"", v,
                 (unsigned long long)bits, s, back, want);
    }
    json_object_put(parsed);
    json_object_put(o);
    return ok;
}

static void test_numbers(void)
{
    printf("the JSON number writer:\n");
    int bad = 0, n = 0;
    for (int i = 0; i < 100000; i++) {
        double v;
        if (i % 2 == 0) {
            uint64_t b = next_u64();
            memcpy(&v, &b, sizeof v);
            if (!isfinite(v)) continue;
        } else {
            /* Everyday magnitudes: uniform mantissa, exponent 1e-12 ... 1e12. */
            double u = (double)(next_u64() >> 11) / 9007199254740992.0;
            int e = (int)(next_u64() % 25) - 12;
            v = (1 + 9 * u) * pow(10, e) * ((next_u64() & 1) ? -1 : 1);
        }
        n++;
        if (!round_trip(v, bad < 5)) bad++;
    }
    tu_check(bad == 0 && n > 90000, "%d random doubles read back bit for bit, shortest form (%d do not)", n, bad);

    const double edge[] = {0.0, -0.0, 1.0, -1.0, 0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3, 100, 1e15, 1e16, 1e17,
                           1e21, 1e22, 1e23, 1e-5, 1e-7, 1e-300, 1e300, 123456789012345678.0,
                           9007199254740992.0, 9007199254740993.0, 9007199254740991.0,
                           DBL_MAX, -DBL_MAX, DBL_MIN, -DBL_MIN, DBL_EPSILON, 1 + DBL_EPSILON,
                           4.9406564584124654e-324, 2.2250738585072009e-308, 1.5e-323, 1e-310,
                           5e-324 * 12345, 2.5, 0.5, 1e-320, 3.141592653589793, 2.718281828459045};
    int eb = 0;
    for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) eb += !round_trip(edge[i], 1);
    for (int e = -323; e <= 308; e++) {
        char p10[16];
        snprintf(p10, sizeof p10, "1e%d", e); /* the double nearest 10^e */
        eb += !round_trip(strtod(p10, NULL), 1);
        eb += !round_trip(-strtod(p10, NULL), 1);
    }
    for (int e = -1074; e <= 1023; e++) eb += !round_trip(ldexp(1, e), 1); /* asymmetric intervals */
    tu_check(eb == 0, "edge cases (zeros, subnormals, powers of ten and of two, DBL_MAX): %d fail", eb);

    json_object *o;
    tu_check(!strcmp(num_text(0.1, &o), "0.1"), "0.1 is written \"0.1\"");
    json_object_put(o);
    tu_check(!strcmp(num_text(100, &o), "100"), "100 is written \"100\"");
    json_object_put(o);
    const char *nz = num_text(-0.0, &o);
    tu_check(!strcmp(nz, "-0.0"), "-0 keeps its sign through JSON readers: \"%s\"", nz);
    json_object_put(o);
    const char *mx = num_text(DBL_MAX, &o);
    tu_check(!strcmp(mx, "1.7976931348623157e+308"), "DBL_MAX: \"%s\"", mx);
    json_object_put(o);
    tu_check(iso_json_num(NAN) == NULL && iso_json_num(INFINITY) == NULL && iso_json_num(-INFINITY) == NULL,
             "NaN and infinities are null");
}

/* ---- solve, modes ------------------------------------------------------ */

typedef struct {
    iso_spec *spec;
    iso_model *model;
} loaded;

static int load(const char *rel, loaded *L)
{
    L->spec = iso_spec_create();
    L->model = iso_model_create();
    if (iso_spec_load_file(L->spec, tu_path(rel), NULL) != ISO_OK) {
        tu_check(0, "load %s: %s", rel, iso_spec_message(L->spec));
        return 0;
    }
    if (!iso_spec_bench(L->spec) && iso_model_build(L->model, iso_spec_model_def(L->spec)) != ISO_OK) {
        tu_check(0, "build %s: %s", rel, iso_model_message(L->model));
        return 0;
    }
    return 1;
}

static void unload(loaded *L)
{
    iso_model_destroy(L->model);
    iso_spec_destroy(L->spec);
}

static void test_solve(void)
{
    printf("solve and modes (case 1):\n");
    loaded L;
    if (!load("problems/kaman1968/case01.yaml", &L)) return unload(&L);
    iso_solution s;
    char msg[512];
    iso_status st = iso_solve(L.model, iso_spec_case(L.spec), NULL, &s, msg, sizeof msg);
    if (!tu_check(st == ISO_OK, "iso_solve: %s", msg)) return unload(&L);
    char *text;
    CAPTURE(st, text, iso_report_solve_json(out, L.spec, L.model, &s));
    tu_check(st == ISO_OK, "iso_report_solve_json: %s", iso_status_string(st));
    json_object *o = parse(text, "solve JSON");
    int ok = 1;
    json_object *nf = key(o, "natural_frequencies_hz"), *modes = key(o, "modes");
    ok = nf && json_object_array_length(nf) == s.n_elastic;
    for (size_t r = 0; ok && r < s.n_elastic; r++) {
        ok = num_is(at(nf, r), s.frequency_hz[r]) && num_is(key(at(modes, r), "frequency_hz"), s.frequency_hz[r]);
        for (int d = 0; ok && d < ISO_NDIR; d++)
            ok = num_is(key(key(at(modes, r), "energy_fraction"), iso_direction_name(d)),
                        s.energy_fraction[r * ISO_NDIR + d]);
    }
    tu_check(ok, "solve JSON: %zu natural frequencies and energy fractions equal iso_solve's bit for bit", s.n_elastic);
    ok = 1;
    size_t nnull = 0, ncap = 0;
    for (size_t h = 0; h < s.n_harmonics; h++)
        for (int d = 0; d < ISO_NDIR; d++) {
            json_object *e = key(key(key(o, "effectivity"), s.harmonics[h].label), iso_direction_name(d));
            if (!s.excited[h][d]) {
                ok = ok && e == NULL;
                nnull++;
            } else if (isinf(s.effectivity[h][d])) {
                /* A notch: the cap, never null (null is "not excited"). */
                ok = ok && num_is(e, 1e12);
                ncap++;
            } else
                ok = ok && num_is(e, s.effectivity[h][d]);
        }
    tu_check(ok, "solve JSON: effectivity of %zu harmonics x 6 directions exact, %zu not excited are null",
             s.n_harmonics, nnull);
    json_object *en = key(o, "effectivity_notches");
    tu_check(en && json_object_is_type(en, json_type_array) && json_object_array_length(en) == ncap,
             "solve JSON: effectivity_notches lists the %zu notches (at the cap 1e12)", ncap);
    tu_check(num_is(key(o, "static_deflection_m"), s.static_deflection_m) &&
                 num_is(key(o, "isolator_weight_n"), s.isolator_weight_n) &&
                 num_is(key(o, "isolator_weight_fraction"), s.isolator_weight_fraction) &&
                 num_is(key(o, "vertical_rate_n_per_m"), s.vertical_rate_n_per_m) &&
                 num_is(key(o, "gross_weight_n"), s.gross_weight_n),
             "solve JSON: deflection %.17g m, weight %.17g N, rate, gross weight exact", s.static_deflection_m,
             s.isolator_weight_n);
    ok = json_object_array_length(key(o, "notch_frequencies_hz")) == s.n_notches;
    for (size_t i = 0; ok && i < s.n_notches; i++)
        ok = num_is(at(key(o, "notch_frequencies_hz"), i), s.notch_hz[i]) &&
             num_is(at(key(o, "tr_at_notch"), i), s.tr_at_notch[i]) &&
             num_is(at(key(o, "bucket_width_fraction"), i), s.bucket_width_fraction[i]);
    tu_check(ok && s.n_notches > 0, "solve JSON: %zu notches with TR and bucket exact", s.n_notches);
    json_object *pub = key(o, "published");
    tu_check(pub && json_object_array_length(pub) == iso_spec_n_published(L.spec),
             "solve JSON: \"published\" lists the spec's %zu figures", iso_spec_n_published(L.spec));
    tu_check(!strcmp(json_object_get_string(key(o, "isotune_version")), iso_version()) &&
                 !strcmp(json_object_get_string(key(o, "name")), iso_spec_name(L.spec)),
             "solve JSON: version and name");
    json_object_put(o);
    free(text);

    /* iso_report_solution_json: the same document without "published". */
    CAPTURE(st, text, iso_report_solution_json(out, L.spec, &s));
    o = parse(text, "solution JSON");
    tu_check(st == ISO_OK && o && !key(o, "published") && num_is(at(key(o, "natural_frequencies_hz"), 0), s.frequency_hz[0]),
             "solution JSON: the solution, no \"published\"");
    json_object_put(o);
    free(text);

    CAPTURE(st, text, iso_report_solve_text(out, L.spec, L.model, &s));
    char want[64];
    snprintf(want, sizeof want, "%10.4f Hz", s.frequency_hz[0]);
    tu_check(st == ISO_OK && text && strstr(text, "Natural frequencies") && strstr(text, want) &&
                 strstr(text, "at the response point"),
             "solve text: natural frequencies (\"%s\") and effectivity", want);
    free(text);

    /* Modes: the solver's mass-normalised shapes, exactly. */
    iso_solver *sv = iso_solver_create(L.model, NULL, NULL, &st, msg, sizeof msg);
    if (tu_check(sv != NULL, "solver: %s", msg)) {
        CAPTURE(st, text, iso_report_modes_json(out, sv, &s));
        o = parse(text, "modes JSON");
        size_t n = iso_model_ndof(L.model);
        ok = st == ISO_OK && json_object_array_length(key(o, "modes")) == s.n_elastic &&
             json_object_array_length(key(o, "dof_order")) == n;
        for (size_t r = 0; ok && r < s.n_elastic; r++) {
            const double *phi = iso_solver_mode_shape(sv, s.n_rigid + r);
            json_object *sh = key(at(key(o, "modes"), r), "shape_mass_normalized");
            for (size_t i = 0; ok && i < n; i++) ok = num_is(at(sh, i), phi[i]);
        }
        tu_check(ok, "modes JSON: %zu shapes of %zu coordinates equal the solver's bit for bit", s.n_elastic, n);
        tu_check(o && !strcmp(json_object_get_string(at(key(o, "dof_order"), 0)), "upper x") &&
                     !strcmp(json_object_get_string(at(key(o, "dof_order"), 11)), "lower yaw"),
                 "modes JSON: dof_order names q");
        json_object_put(o);
        free(text);
        CAPTURE(st, text, iso_report_modes_text(out, L.spec, &s));
        snprintf(want, sizeof want, "%12.5f", s.frequency_hz[0]);
        tu_check(st == ISO_OK && text && strstr(text, want), "modes text shows %s Hz", want);
        free(text);

        /* Sweep: JSON exact, CSV to 9 digits, text table. */
        enum { NP = 40 };
        double w[NP], E[NP * ISO_NDIR], E0[ISO_NDIR];
        int ex[ISO_NDIR];
        for (int k = 0; k < NP; k++) w[k] = 2 * ISO_PI * (1 + 99.0 * k / (NP - 1));
        iso_solver_effectivity(sv, ISO_METHOD_DIRECT, w[0], E0, ex);
        st = iso_solver_sweep(sv, ISO_METHOD_DIRECT, NP, w, E, NULL);
        tu_check(st == ISO_OK, "sweep");
        CAPTURE(st, text, iso_report_sweep_json(out, ISO_METHOD_DIRECT, NP, w, E, ex));
        o = parse(text, "sweep JSON");
        ok = st == ISO_OK && !strcmp(json_object_get_string(key(o, "method")), "direct");
        for (int k = 0; ok && k < NP; k++) {
            ok = num_is(at(key(o, "frequency_hz"), (size_t)k), w[k] / (2 * ISO_PI));
            for (int d = 0; ok && d < ISO_NDIR; d++) {
                json_object *e = at(key(key(o, "effectivity"), iso_direction_name(d)), (size_t)k);
                ok = ex[d] ? num_is(e, E[k * ISO_NDIR + d]) : e == NULL;
            }
        }
        tu_check(ok, "sweep JSON: %d points x 6 directions exact (not excited: null)", NP);
        tu_check(text && strchr(text, '\n') == text + strlen(text) - 1,
                 "sweep JSON is one line");
        json_object_put(o);
        free(text);
        CAPTURE(st, text, iso_report_sweep_csv(out, NP, w, E, ex));
        ok = st == ISO_OK && text && !strncmp(text, "frequency_hz,E_x,E_y,E_z,E_roll,E_pitch,E_yaw\n", 46);
        double worst = 0;
        char *line = text ? strchr(text, '\n') : NULL;
        for (int k = 0; ok && k < NP && line; k++) {
            char *p = line + 1;
            double f = strtod(p, &p);
            worst = fmax(worst, fabs(f / (w[k] / (2 * ISO_PI)) - 1));
            for (int d = 0; d < ISO_NDIR; d++) {
                ok = ok && *p == ',';
                p++;
                if (!ex[d]) {
                    ok = ok && (*p == ',' || *p == '\n');
                    continue;
                }
                double v = strtod(p, &p);
                worst = fmax(worst, fabs(v / E[k * ISO_NDIR + d] - 1));
            }
            line = strchr(p, '\n');
        }
        tu_check(ok && worst < 5.1e-9, "sweep CSV: header, empty fields where not excited, values to 9 digits "
                                       "(worst relative %.2g)", worst);
        free(text);
        {
            /* The buffer form (sweep -j) writes the bytes of the stream form,
             * in one piece or in two, and stays within its bound. */
            double hz[NP];
            for (int k = 0; k < NP; k++) hz[k] = w[k] / (2 * ISO_PI);
            CAPTURE(st, text, iso_report_sweep_csv_rows(out, NP, hz, E, ex));
            size_t cap = (size_t)NP * ISO_SWEEP_CSV_ROW_MAX;
            char *buf = malloc(cap + 1);
            size_t n1 = iso_report_sweep_csv_format(buf, 17, hz, E, ex);
            size_t n2 = iso_report_sweep_csv_format(buf + n1, NP - 17, hz + 17, E + 17 * ISO_NDIR, ex);
            buf[n1 + n2] = 0;
            tu_check(st == ISO_OK && text && n1 + n2 == strlen(text) && !strcmp(buf, text) && n1 + n2 <= cap,
                     "iso_report_sweep_csv_format (17 + 23 rows, %zu bytes) = iso_report_sweep_csv_rows (%zu)",
                     n1 + n2, text ? strlen(text) : 0);
            tu_check(iso_report_sweep_csv_format(NULL, 1, hz, E, ex) == 0 &&
                         iso_report_sweep_csv_format(buf, 0, hz, E, ex) == 0,
                     "iso_report_sweep_csv_format: NULL buffer or no rows write nothing");
            /* Every pattern of excited directions (64), against the row
             * built field by field with iso_dtoa_shortest: the row writer
             * puts each run of written fields through one iso_dtoa_list. */
            {
                int bad = 0;
                double hz1 = 12.345678901234567, E1[ISO_NDIR] = {0.5, 1.0 / 3, 2.5e-7, 123456.78, -0.0, 1e300};
                for (int m = 0; m < 64; m++) {
                    int exm[ISO_NDIR];
                    char want[ISO_SWEEP_CSV_ROW_MAX + 1], *q = want;
                    q += iso_dtoa_shortest(q, hz1);
                    for (int d = 0; d < ISO_NDIR; d++) {
                        exm[d] = (m >> d) & 1;
                        *q++ = ',';
                        if (exm[d]) q += iso_dtoa_shortest(q, E1[d]);
                    }
                    *q++ = '\n';
                    *q = 0;
                    size_t nm = iso_report_sweep_csv_format(buf, 1, &hz1, E1, exm);
                    buf[nm] = 0;
                    if (nm != (size_t)(q - want) || strcmp(buf, want)) {
                        if (bad++ < 3) tu_check(0, "excited pattern %d: row \"%s\", expected \"%s\"", m, buf, want);
                    }
                }
                tu_check(bad == 0, "a CSV row for each of the 64 patterns of excited directions = the fields "
                                   "written one by one (%d differ)",
                         bad);
            }
            /* The row bound holds for the longest numbers. */
            double hzl = -2.2250738585072014e-308, El[ISO_NDIR];
            int exl[ISO_NDIR] = {1, 1, 1, 1, 1, 1};
            for (int d = 0; d < ISO_NDIR; d++) El[d] = -1.2345678901234567e-300;
            size_t nl = iso_report_sweep_csv_format(buf, 1, &hzl, El, exl);
            tu_check(nl <= ISO_SWEEP_CSV_ROW_MAX, "longest row %zu bytes <= ISO_SWEEP_CSV_ROW_MAX %d", nl,
                     ISO_SWEEP_CSV_ROW_MAX);
            free(buf);
            free(text);
        }
        CAPTURE(st, text, iso_report_sweep_text(out, L.spec, ISO_METHOD_DIRECT, NP, w, E, ex));
        tu_check(st == ISO_OK && text && strstr(text, "40 points (direct method)"), "sweep text");
        free(text);
        /* An exact notch (infinite E): the cap in JSON, listed in
         * effectivity_notches (null means only "not excited"); inf in CSV. */
        double Ei[ISO_NDIR] = {INFINITY, 1, 2, 3, 4, 5};
        int exi[ISO_NDIR] = {1, 1, 1, 1, 1, 0};
        CAPTURE(st, text, iso_report_sweep_json(out, ISO_METHOD_MODAL, 1, w, Ei, exi));
        o = parse(text, "sweep JSON, a notch");
        json_object *nl = key(o, "effectivity_notches"), *n0 = at(nl, 0);
        tu_check(o && num_is(at(key(key(o, "effectivity"), "x"), 0), 1e12) &&
                     num_is(at(key(key(o, "effectivity"), "y"), 0), 1) &&
                     at(key(key(o, "effectivity"), "yaw"), 0) == NULL && nl &&
                     json_object_array_length(nl) == 1 && num_is(key(n0, "index"), 0) &&
                     !strcmp(json_object_get_string(key(n0, "direction")), "x"),
                 "sweep JSON: an exact notch is the cap 1e12 and listed in effectivity_notches; "
                 "a direction not excited is null");
        json_object_put(o);
        free(text);
        CAPTURE(st, text, iso_report_sweep_csv(out, 1, w, Ei, exi));
        tu_check(text && strstr(text, ",inf,1,2,3,4,\n"), "sweep CSV: \"inf\" at a notch, empty where not excited: %s",
                 text ? text : "(null)");
        free(text);
    }
    iso_solver_destroy(sv);
    iso_solution_free(&s);
    unload(&L);
}

/* ---- transmissibility and the bench report ----------------------------- */

static void test_tr(void)
{
    printf("transmissibility and bench (bo105 dual bench):\n");
    loaded L;
    if (!load("problems/iris/bo105-dual-bench.yaml", &L)) return unload(&L);
    iso_tr *tr = iso_tr_create();
    enum { NP = 60 };
    double w[NP], v[2 * NP];
    for (int k = 0; k < NP; k++) w[k] = 2 * ISO_PI * (10 + 70.0 * k / (NP - 1));
    iso_tr_result r;
    iso_status st = iso_tr_setup_bench(tr, iso_spec_bench(L.spec));
    if (st == ISO_OK) st = iso_tr_sweep(tr, NP, w, v);
    if (st == ISO_OK) st = iso_tr_analyze(tr, NULL, &r);
    if (!tu_check(st == ISO_OK, "TR: %s", iso_tr_message(tr))) {
        iso_tr_destroy(tr);
        return unload(&L);
    }
    char *text;
    CAPTURE(st, text, iso_report_tr_json(out, "bench unit", &r, NP, w, v));
    json_object *o = parse(text, "TR JSON");
    int ok = st == ISO_OK && (int)json_object_array_length(key(o, "notch_frequencies_hz")) == r.n_notches &&
             r.n_notches == 2;
    for (int i = 0; ok && i < r.n_notches; i++)
        ok = num_is(at(key(o, "notch_frequencies_hz"), (size_t)i), r.notch_hz[i]) &&
             num_is(at(key(o, "tr_at_notch"), (size_t)i), r.tr_at_notch[i]) &&
             num_is(at(key(o, "bucket_width_fraction"), (size_t)i), r.bucket_width_fraction[i]) &&
             num_is(at(at(key(o, "bucket_edges_hz"), (size_t)i), 0), r.bucket_lo_hz[i]) &&
             num_is(at(at(key(o, "bucket_edges_hz"), (size_t)i), 1), r.bucket_hi_hz[i]);
    tu_check(ok, "TR JSON: %d notches, TR, buckets and edges exact", r.n_notches);
    ok = json_object_array_length(key(o, "resonance_frequencies_hz")) == r.n_resonances;
    for (size_t i = 0; ok && i < r.n_resonances; i++)
        ok = num_is(at(key(o, "resonance_frequencies_hz"), i), r.resonance_hz[i]) &&
             num_is(at(key(o, "tr_at_resonance"), i), r.tr_at_resonance[i]);
    tu_check(ok, "TR JSON: %zu resonances exact", r.n_resonances);
    ok = 1;
    for (int k = 0; ok && k < NP; k++)
        ok = num_is(at(key(o, "tr"), (size_t)k), hypot(v[2 * k], v[2 * k + 1])) &&
             num_is(at(key(o, "phase_deg"), (size_t)k), atan2(v[2 * k + 1], v[2 * k]) * 180 / ISO_PI) &&
             num_is(at(key(o, "frequency_hz"), (size_t)k), w[k] / (2 * ISO_PI));
    tu_check(ok && !strcmp(json_object_get_string(key(o, "element")), "bench unit"),
             "TR JSON: the %d-point sweep (|TR|, phase) exact, element named", NP);
    json_object_put(o);
    free(text);
    CAPTURE(st, text, iso_report_tr_csv(out, NP, w, v));
    tu_check(st == ISO_OK && text && !strncmp(text, "frequency_hz,tr,phase_deg\n10,", 29), "TR CSV: header, first row");
    free(text);
    CAPTURE(st, text, iso_report_tr_text(out, L.spec, "bench unit", &r, NP, w, v));
    char want[80];
    snprintf(want, sizeof want, "notch 1   %10.4f Hz", r.notch_hz[0]);
    tu_check(st == ISO_OK && text && strstr(text, want) && strstr(text, "lowest TR on the sweep") &&
                 strstr(text, "60 points 10-80 Hz"),
             "TR text: \"%s\", range, lowest TR", want);
    free(text);

    CAPTURE(st, text, iso_report_bench_json(out, L.spec, tr, &r));
    o = parse(text, "bench JSON");
    const iso_element *u = iso_tr_unit(tr);
    ok = st == ISO_OK && num_is(key(o, "bar_mass_kg"), u->mass) && num_is(key(o, "m3_kg"), u->m3) &&
         num_is(key(o, "k3_n_per_m"), u->k3) && num_is(at(key(o, "notch_frequencies_hz"), 1), r.notch_hz[1]);
    tu_check(ok, "bench JSON: bar mass %.17g kg, M3, K3, notches exact", u->mass);
    json_object *pub = key(o, "published");
    size_t np = iso_spec_n_published(L.spec);
    ok = pub && json_object_array_length(pub) == np && np > 0;
    for (size_t i = 0; ok && i < np; i++) {
        const iso_published *p = iso_spec_published(L.spec, i);
        double obs;
        int pass;
        iso_published_evaluate(L.spec, NULL, p, &obs, &pass, NULL, 0);
        ok = num_is(key(at(pub, i), "computed"), obs) && json_object_get_boolean(key(at(pub, i), "pass")) == pass;
    }
    tu_check(ok, "bench JSON: %zu published figures as iso_published_evaluate computes them", np);
    json_object_put(o);
    free(text);
    int differ = -1;
    CAPTURE(st, text, iso_report_published_text(out, L.spec, NULL, &differ));
    tu_check(st == ISO_OK && differ == 0 && text && strstr(text, "Published figures stated in the spec") &&
                 !strstr(text, "DIFFERS"),
             "published text: every figure ok (%d differ)", differ);
    free(text);
    CAPTURE(st, text, iso_report_bench_text(out, L.spec, tr, &r));
    tu_check(st == ISO_OK && text && strstr(text, "Bench rig: one unit between") && strstr(text, want),
             "bench text");
    free(text);
    iso_tr_destroy(tr);
    unload(&L);
}

/* ---- optimize ------------------------------------------------------------ */

static void test_optimize(void)
{
    printf("optimize (tune-case04, SLSQP):\n");
    loaded L;
    if (!load("problems/kaman1968/tune-case04.yaml", &L)) return unload(&L);
    iso_problem *p = iso_problem_create();
    iso_status st = iso_problem_setup(p, L.spec);
    if (!tu_check(st == ISO_OK, "setup: %s", iso_problem_message(p))) {
        iso_problem_destroy(p);
        return unload(&L);
    }
    iso_opt_settings set;
    iso_spec_optimizer_settings(L.spec, &set);
    iso_opt_result r;
    char msg[512];
    st = iso_optimize(p, &set, &r, msg, sizeof msg);
    if (!tu_check(st == ISO_OK, "optimize: %s", msg)) {
        iso_opt_result_free(&r);
        iso_problem_destroy(p);
        return unload(&L);
    }
    size_t n = r.n, m = r.m;
    double f, *x0 = malloc(n * sizeof *x0);
    iso_problem_start(p, x0);
    iso_problem_eval(p, x0, &f, NULL, NULL, NULL);
    double obj0 = iso_problem_objective_si(p);
    iso_problem_eval(p, r.x, &f, NULL, NULL, NULL);
    double obj1 = iso_problem_objective_si(p);
    char *text;
    CAPTURE(st, text, iso_report_optimize_json(out, L.spec, p, &r));
    json_object *o = parse(text, "optimize JSON");
    tu_check(st == ISO_OK && !strcmp(json_object_get_string(key(o, "status")), iso_opt_outcome_name(r.outcome)) &&
                 !strcmp(json_object_get_string(key(o, "algorithm")), r.algorithm) &&
                 !strcmp(json_object_get_string(key(o, "reason")), r.reason),
             "optimize JSON: status %s, algorithm, reason", iso_opt_outcome_name(r.outcome));
    tu_check(num_is(key(o, "objective_value"), obj1) && num_is(key(o, "objective_value_start"), obj0) &&
                 num_is(key(o, "max_violation"), r.max_violation) && num_is(key(o, "seconds"), r.seconds) &&
                 json_object_get_int64(key(o, "evaluations")) == (int64_t)r.evaluations,
             "optimize JSON: objective %.17g (start %.17g), violation, seconds, evaluations exact", obj1, obj0);
    int ok = 1;
    /* Keys carry the SI unit: name_<unit> (K_n_per_m, z_m), plain numbers bare. */
    for (size_t k = 0; ok && k < n; k++) {
        const char *u = iso_problem_var_unit(p, k);
        char vk[96];
        snprintf(vk, sizeof vk, "%s%s", iso_problem_var_name(p, k),
                 !u[0] ? "" : strchr(u, '*') ? "_n_s_per_m" : strchr(u, '/') ? "_n_per_m" : !strcmp(u, "Hz") ? "_rad_per_s"
                 : (!strcmp(u, "kg") || !strcmp(u, "slug")) ? "_kg" : "_m");
        ok = num_is(key(key(o, "design"), vk), iso_problem_var_value(p, k, r.x[k])) &&
             num_is(key(key(o, "design_start"), vk), iso_problem_var_value(p, k, x0[k]));
        if (!ok) tu_check(0, "optimize JSON: design key %s", vk);
    }
    tu_check(ok, "optimize JSON: %zu design variables at the optimum and the start exact, keys with their units", n);
    ok = json_object_array_length(key(o, "constraints")) == m;
    for (size_t i = 0; ok && i < m; i++) {
        double v, lim;
        int lower;
        iso_problem_constraint_report(p, i, r.g, &v, &lim, &lower);
        json_object *c = at(key(o, "constraints"), i);
        ok = num_is(key(c, "g"), r.g[i]) && num_is(key(c, "value"), v) && num_is(key(c, "limit"), lim) &&
             !strcmp(json_object_get_string(key(c, "name")), iso_problem_constraint_name(p, i)) &&
             !strcmp(json_object_get_string(key(c, "kind")), lower ? "min" : "max") &&
             json_object_get_boolean(key(c, "active")) == (r.g[i] > -1e-6) && key(c, "multiplier") == NULL;
    }
    tu_check(ok, "optimize JSON: %zu constraints (g, value, limit, kind, activity; NLopt multipliers null)", m);
    /* The figures at the optimum are iso_solve's of the problem's model there. */
    iso_problem_eval(p, r.x, &f, NULL, NULL, NULL);
    iso_analysis_settings as;
    iso_analysis_settings_default(&as);
    as.tr_figures = 0;
    iso_solution s;
    st = iso_solve(iso_problem_model(p), iso_spec_case(L.spec), &as, &s, NULL, 0);
    tu_check(st == ISO_OK && num_is(key(o, "static_deflection_m"), s.static_deflection_m) &&
                 num_is(key(o, "isolator_weight_n"), s.isolator_weight_n) &&
                 num_is(at(key(o, "natural_frequencies_hz"), 0), s.frequency_hz[0]),
             "optimize JSON: deflection %.17g m, weight %.17g N, frequencies at the optimum exact",
             s.static_deflection_m, s.isolator_weight_n);
    iso_solution_free(&s);
    json_object_put(o);
    free(text);

    CAPTURE(st, text, iso_report_optimize_text(out, L.spec, p, &r));
    tu_check(st == ISO_OK && text && strstr(text, "design variable") && strstr(text, "active") &&
                 strstr(text, "static deflection"),
             "optimize text: variables, constraints, figures");
    free(text);
    CAPTURE(st, text, iso_report_optimize_header(out, p, &r));
    char want[128];
    snprintf(want, sizeof want, "# isotune %s optimize: status %s, algorithm %s\n", iso_version(),
             iso_opt_outcome_name(r.outcome), r.algorithm);
    int lines = 0;
    for (const char *c = text; c && *c; c++) lines += *c == '\n';
    int comments = text != NULL;
    for (const char *c = text; c && *c; c = strchr(c, '\n') ? strchr(c, '\n') + 1 : c + strlen(c))
        comments = comments && *c == '#';
    tu_check(st == ISO_OK && text && !strncmp(text, want, strlen(want)) && strstr(text, "max violation") &&
                 strstr(text, "evaluations") && comments && lines == 3,
             "optimize header: 3 YAML comment lines with status, algorithm, figures: %s", text ? text : "");
    free(text);
    free(x0);
    iso_opt_result_free(&r);
    iso_problem_destroy(p);
    unload(&L);
}

/* ---- statuses ------------------------------------------------------------ */

static void test_errors(void)
{
    printf("statuses:\n");
    iso_solution s;
    memset(&s, 0, sizeof s);
    int ex[ISO_NDIR] = {0};
    double w = 1, E[ISO_NDIR] = {0};
    FILE *out = tmpfile();
    tu_check(iso_report_solution_json(NULL, NULL, &s) == ISO_ERR_INVALID &&
                 iso_report_solution_json(out, NULL, NULL) == ISO_ERR_INVALID &&
                 iso_report_solve_json(out, NULL, NULL, &s) == ISO_ERR_INVALID &&
                 iso_report_modes_json(out, NULL, &s) == ISO_ERR_INVALID &&
                 iso_report_sweep_json(out, ISO_METHOD_DIRECT, 1, NULL, E, ex) == ISO_ERR_INVALID &&
                 iso_report_sweep_csv(out, 1, &w, NULL, ex) == ISO_ERR_INVALID &&
                 iso_report_tr_json(out, NULL, NULL, 0, NULL, NULL) == ISO_ERR_INVALID &&
                 iso_report_tr_text(out, NULL, NULL, NULL, 0, NULL, NULL) == ISO_ERR_INVALID &&
                 iso_report_bench_json(out, NULL, NULL, NULL) == ISO_ERR_INVALID &&
                 iso_report_optimize_json(out, NULL, NULL, NULL) == ISO_ERR_INVALID &&
                 iso_report_optimize_header(out, NULL, NULL) == ISO_ERR_INVALID &&
                 iso_report_published_text(out, NULL, NULL, NULL) == ISO_ERR_INVALID,
             "NULL arguments: ISO_ERR_INVALID");
    if (out) fclose(out);
    /* A stream that cannot be written: ISO_ERR_IO, never "no memory". */
    FILE *ro = fopen(tu_path("problems/kaman1968/case01.yaml"), "r");
    if (tu_check(ro != NULL, "open a read-only stream")) {
        iso_status a = iso_report_sweep_json(ro, ISO_METHOD_DIRECT, 1, &w, E, ex);
        clearerr(ro);
        iso_status b = iso_report_sweep_csv(ro, 1, &w, E, ex);
        clearerr(ro);
        iso_status c = iso_report_solution_text(ro, NULL, &s);
        tu_check(a == ISO_ERR_IO && b == ISO_ERR_IO && c == ISO_ERR_IO, "write errors: ISO_ERR_IO (%s, %s, %s)",
                 iso_status_string(a), iso_status_string(b), iso_status_string(c));
        fclose(ro);
    }
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_numbers();
    test_solve();
    test_tr();
    test_optimize();
    test_errors();
    return tu_done();
}
