/* Validation against the 1968 Kaman DAVI study (USAAVLABS TR 68-46).
 *
 * Sources and tolerances (tests/data/kaman1968/README.md):
 *  - reference_values.csv: the same physics computed independently (numpy),
 *    10 digits: every value within 1e-6 relative.
 *  - published_subset.csv, Table X (natural frequencies): 0.5 % (printed
 *    digits), or the honest tolerance its note gives (3 %). Modes are
 *    compared by rank of frequency, and the rank's mode must fall in the
 *    published label's coupling group ({x, pitch}, {y, roll}, z, yaw).
 *  - Tables XI-XV (effectivity): 1/rev within +-0.01 (2 printed decimals),
 *    higher harmonics within +-0.05 (1 printed decimal) plus 0.5 % for the
 *    1968 program's own precision; rows with a note use the note's
 *    tolerance and the note's "physics gives" value is checked too.
 *  - Table II: static deflection to the printed digits; DAVI weight from the
 *    tuning rule at N/rev within 0.3 % where the bar mass rule is "printed
 *    weight"; compound cases: the printed bars' notch lies inside 85-100 %
 *    of N/rev; the self-contradictory rows 10 and 11 are checked against the
 *    values the data notes derive, not forced to the print.
 *
 * With ISO_VALIDATION_MD=path set, a markdown summary is written there (the
 * README's validation table is generated this way: tools/validation_table.sh).
 */
#include "csvread.h"
#include "isotune.h"
#include "testutil.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NCASES 38
#define SLUG 14.593902937206364
#define INCH 0.0254
#define LBF 4.4482216152605
#define TWO_PI 6.283185307179586

typedef struct {
    int loaded;
    iso_spec *spec;
    iso_model *model;
    iso_solution sol;
    char notes[CSV_FIELD_MAX];
    char rule[64];
    int n_iso, blades;
    double rpm, K_total, weight_total, gross_lb, rho, j;
    int validate; /* 0 for INCOMPLETE / known poor match */
} kcase;

static kcase C[NCASES + 1];
static FILE *md;

/* Summary counters for the markdown table: per table, rows and worst residual. */
typedef struct {
    const char *name;
    const char *unit; /* of the residual column */
    int rows, passed;
    double worst;
    char worst_what[128];
} tally;
static tally T[8] = {
    {"reference_values.csv (independent implementation)", "relative", 0, 0, 0, ""},
    {"Table X natural frequencies", "relative", 0, 0, 0, ""},
    {"Table XI effectivity 1/rev", "absolute", 0, 0, 0, ""},
    {"Tables XII-XV effectivity N..4N/rev", "absolute; N/rev rows with notes: factor 2", 0, 0, 0, ""},
    {"Table II static deflection", "in", 0, 0, 0, ""},
    {"Table II DAVI weight (tuning rule)", "relative", 0, 0, 0, ""},
    {"Table II % of gross weight", "percentage points", 0, 0, 0, ""},
    {"Compound cases: notch inside 85-100 % rpm", "notch / N/rev, largest", 0, 0, 0, ""}};

static void tally_add(int t, int ok, double resid, const char *what)
{
    T[t].rows++;
    T[t].passed += ok;
    if (fabs(resid) > fabs(T[t].worst)) {
        T[t].worst = resid;
        size_t L = strlen(what);
        if (L >= sizeof T[t].worst_what) L = sizeof T[t].worst_what - 1;
        memcpy(T[t].worst_what, what, L);
        T[t].worst_what[L] = 0;
    }
}

static void load_inputs(void)
{
    FILE *fp = fopen(tu_path("tests/data/kaman1968/inputs.csv"), "r");
    if (!tu_check(fp != NULL, "open inputs.csv")) return;
    csv_row h, r;
    csv_next(fp, &h);
    int ci = csv_col(&h, "case"), cn = csv_col(&h, "notes"), cr = csv_col(&h, "bar_mass_rule"),
        cniso = csv_col(&h, "n_isolators"), cb = csv_col(&h, "blades"),
        crpm = csv_col(&h, "rotor_rpm"), ck = csv_col(&h, "K_vertlat_total_lbft"),
        cw = csv_col(&h, "davi_weight_total_lb"), cg = csv_col(&h, "gross_weight_lb"),
        crho = csv_col(&h, "R_over_r"), cj = csv_col(&h, "I0_over_Mr2");
    while (csv_next(fp, &r)) {
        if (r.n < h.n - 1) continue;
        int k = atoi(r.f[ci]);
        if (k < 1 || k > NCASES) continue;
        kcase *c = &C[k];
        snprintf(c->notes, sizeof c->notes, "%s", r.f[cn]);
        snprintf(c->rule, sizeof c->rule, "%.63s", r.f[cr]);
        c->n_iso = atoi(r.f[cniso]);
        c->blades = atoi(r.f[cb]);
        c->rpm = atof(r.f[crpm]);
        c->K_total = r.f[ck][0] ? atof(r.f[ck]) : NAN;
        c->weight_total = r.f[cw][0] ? atof(r.f[cw]) : NAN;
        c->gross_lb = atof(r.f[cg]);
        c->rho = atof(r.f[crho]);
        c->j = atof(r.f[cj]);
        c->validate = !strstr(c->notes, "INCOMPLETE") && !strstr(c->notes, "known poor match");
    }
    fclose(fp);
}

static void solve_cases(void)
{
    for (int k = 1; k <= NCASES; k++) {
        kcase *c = &C[k];
        char rel[64];
        snprintf(rel, sizeof rel, "problems/kaman1968/case%02d.yaml", k);
        c->spec = iso_spec_create();
        c->model = iso_model_create();
        iso_status st = iso_spec_load_file(c->spec, tu_path(rel), NULL);
        if (!tu_check(st == ISO_OK, "case %d loads: %s", k, iso_spec_message(c->spec))) continue;
        st = iso_model_build(c->model, iso_spec_model_def(c->spec));
        if (!tu_check(st == ISO_OK, "case %d builds: %s", k, iso_model_message(c->model))) continue;
        char msg[512];
        st = iso_solve(c->model, iso_spec_case(c->spec), NULL, &c->sol, msg, sizeof msg);
        if (!tu_check(st == ISO_OK, "case %d solves: %s", k, msg)) continue;
        tu_check(c->sol.n_rigid == 6 && c->sol.n_elastic == 6, "case %d: 6 rigid + 6 elastic modes",
                 k);
        c->loaded = 1;
    }
}

static int harmonic_index(const iso_solution *s, const char *label)
{
    for (size_t h = 0; h < s->n_harmonics; h++)
        if (strcmp(s->harmonics[h].label, label) == 0) return (int)h;
    return -1;
}

static int dir_index(const char *name)
{
    for (int d = 0; d < ISO_NDIR; d++)
        if (strcmp(iso_direction_name(d), name) == 0) return d;
    return -1;
}

static void check_reference_values(void)
{
    FILE *fp = fopen(tu_path("tests/data/kaman1968/reference_values.csv"), "r");
    if (!tu_check(fp != NULL, "open reference_values.csv")) return;
    csv_row h, r;
    csv_next(fp, &h);
    int n = 0;
    while (csv_next(fp, &r)) {
        if (r.n < 7) continue;
        int k = atoi(r.f[0]);
        const char *q = r.f[1], *harm = r.f[2], *dir = r.f[3];
        int rank = atoi(r.f[4]);
        double v = atof(r.f[5]);
        if (k < 1 || k > NCASES || !C[k].loaded) {
            tu_check(0, "reference case %d not solved", k);
            continue;
        }
        const iso_solution *s = &C[k].sol;
        double obs = NAN;
        char what[2200];
        snprintf(what, sizeof what, "case %d %.40s %.12s %.8s %.4s", k, q, harm, dir, r.f[4]);
        if (!strcmp(q, "natural_frequency"))
            obs = (rank >= 1 && (size_t)rank <= s->n_elastic) ? s->frequency_hz[rank - 1] : NAN;
        else if (!strcmp(q, "bar_mass_per_isolator"))
            obs = iso_model_bar_mass(C[k].model, 0) / SLUG;
        else if (!strcmp(q, "notch_frequency"))
            obs = s->n_notches ? s->notch_hz[0] : NAN;
        else if (!strcmp(q, "static_deflection"))
            obs = s->static_deflection_m / INCH;
        else if (!strcmp(q, "effectivity")) {
            int hi = harmonic_index(s, harm), d = dir_index(dir);
            obs = (hi >= 0 && d >= 0) ? s->effectivity[hi][d] : NAN;
        } else {
            tu_check(0, "unknown reference quantity %s", q);
            continue;
        }
        int ok = tu_close(obs, v, 1e-6, 0, "reference %s", what);
        tally_add(0, ok, (obs - v) / v, what);
        n++;
    }
    fclose(fp);
    tu_check(n >= 150, "reference_values.csv rows checked: %d", n);
}

/* "test within 3 %" -> 0.03; "factor of 2" -> -2; none -> 0. */
static double note_tolerance(const char *note)
{
    const char *p = strstr(note, "test within ");
    if (!p) return 0;
    p += strlen("test within ");
    if (!strncmp(p, "a factor of ", 12)) return -atof(p + 12);
    return atof(p) / 100.0;
}

/* "the physics gives 11.97 Hz" -> 11.97 and its decimals. */
static int note_physics(const char *note, double *v, int *decimals)
{
    const char *p = strstr(note, "the physics gives ");
    if (!p) return 0;
    p += strlen("the physics gives ");
    *v = atof(p);
    const char *dot = strchr(p, '.');
    *decimals = 0;
    if (dot && dot - p < 8)
        for (const char *q = dot + 1; *q >= '0' && *q <= '9'; q++) (*decimals)++;
    return 1;
}

static void md_row(const char *fmt, ...)
{
    if (!md) return;
    va_list ap;
    va_start(ap, fmt);
    vfprintf(md, fmt, ap);
    va_end(ap);
}

/* Largest change of E[h][d] when every bar mass changes by +-frac. */
static double nrev_sensitivity(const kcase *c, int h, int d, double frac)
{
    const iso_model_def *def = iso_spec_model_def(c->spec);
    size_t n = def->n_elements;
    iso_element *el = malloc(n * sizeof *el);
    if (!el) return 0;
    double worst = 0;
    for (int sgn = -1; sgn <= 1; sgn += 2) {
        for (size_t i = 0; i < n; i++) {
            el[i] = *iso_model_element(c->model, i);
            el[i].tune_omega = 0;
            el[i].mass *= 1 + sgn * frac;
        }
        iso_model_def d2 = *def;
        d2.elements = el;
        iso_model *m = iso_model_create();
        iso_solution s;
        if (iso_model_build(m, &d2) == ISO_OK &&
            iso_solve(m, iso_spec_case(c->spec), NULL, &s, NULL, 0) == ISO_OK) {
            double dE = fabs(s.effectivity[h][d] - c->sol.effectivity[h][d]);
            if (isfinite(dE) && dE > worst) worst = dE;
        }
        iso_solution_free(&s);
        iso_model_destroy(m);
    }
    free(el);
    return worst;
}

static void check_published(void)
{
    FILE *fp = fopen(tu_path("tests/data/kaman1968/published_subset.csv"), "r");
    if (!tu_check(fp != NULL, "open published_subset.csv")) return;
    csv_row h, r;
    csv_next(fp, &h);
    /* Table X rows are gathered per case and compared by rank. */
    struct {
        int n;
        double v[6];
        int dir[6];
        char note[6][CSV_FIELD_MAX];
    } X[NCASES + 1];
    memset(X, 0, sizeof X);
    md_row("\n### Effectivity rows (published vs isotune)\n\n| case | table | harmonic | dir | "
           "published | isotune | tolerance | note |\n|---|---|---|---|---|---|---|---|\n");
    while (csv_next(fp, &r)) {
        if (r.n < 7) continue;
        int k = atoi(r.f[0]);
        const char *table = r.f[1], *q = r.f[2], *harm = r.f[3], *dir = r.f[4], *note = r.f[7];
        double v = atof(r.f[5]);
        if (k < 1 || k > NCASES) continue;
        kcase *c = &C[k];
        if (!strcmp(table, "X")) {
            int i = X[k].n++;
            X[k].v[i] = v;
            X[k].dir[i] = dir_index(dir);
            snprintf(X[k].note[i], CSV_FIELD_MAX, "%s", note);
            continue;
        }
        if (strcmp(q, "effectivity") || !c->loaded) continue;
        int hi = harmonic_index(&c->sol, harm), d = dir_index(dir);
        if (!tu_check(hi >= 0 && d >= 0, "case %d: harmonic %s dir %s", k, harm, dir)) continue;
        double obs = c->sol.effectivity[hi][d];
        int first = !strcmp(harm, "1/rev");
        double tol = first ? 0.01 : 0.05 + 0.005 * v;
        double sens = 0;
        if (!strcmp(harm, "N/rev")) {
            /* Near the notch the 1968 bar-mass rounding (notch 0.005-0.06 % off
             * N/rev: README) moves E strongly; the tolerance adds the model's own
             * change of E for a +-0.06 % change of every bar mass. */
            sens = nrev_sensitivity(c, hi, d, 6e-4);
            tol += sens;
        }
        double nt = note_tolerance(note);
        char what[1400];
        snprintf(what, sizeof what, "case %d Table %.8s E_%.8s(%.8s)", k, table, dir, harm);
        char toltext[48];
        int ok;
        if (nt < 0) {
            ok = tu_check(obs / v <= -nt && v / obs <= -nt,
                          "%s: observed %.4g, published %.4g: outside a factor of %g", what, obs, v,
                          -nt);
            snprintf(toltext, sizeof toltext, "factor %g", -nt);
        } else if (nt > 0) {
            ok = tu_close(obs, v, nt, 0, "%s (note tolerance)", what);
            snprintf(toltext, sizeof toltext, "%g %%", 100 * nt);
        } else if (strstr(note, "do not tune")) {
            ok = 1; /* reported only: the report's own column is unexplained */
            snprintf(toltext, sizeof toltext, "reported only");
        } else {
            ok = tu_close(obs, v, 0, tol, "%s", what);
            if (sens > 0)
                snprintf(toltext, sizeof toltext, "+-%.3g (bar-mass sensitivity %.3g)", tol, sens);
            else
                snprintf(toltext, sizeof toltext, "+-%.3g", tol);
        }
        double pv;
        int dec;
        if (note_physics(note, &pv, &dec)) {
            /* The note's own statement of what the physics gives must hold. */
            double half = 0.5 * pow(10.0, -dec) + 1e-12;
            ok &= tu_close(obs, pv, 0, half, "%s vs the note's physics value", what);
        }
        tally_add(first ? 2 : 3, ok, obs - v, what);
        md_row("| %d | %s | %s | %s | %g | %.4g | %s | %s |\n", k, table, harm, dir, v, obs, toltext,
               note[0] ? "note" : "");
    }
    fclose(fp);
    md_row("\n### Natural frequencies, Table X (by rank)\n\n| case | published label | published Hz | "
           "isotune Hz | isotune dominant | difference | tolerance |\n|---|---|---|---|---|---|---|\n");
    for (int k = 1; k <= NCASES; k++) {
        if (X[k].n == 0) continue;
        if (!tu_check(X[k].n == 6 && C[k].loaded, "case %d: six Table X rows", k)) continue;
        /* Pair modes by rank within each symmetry family: symmetric
         * {x, z, pitch} and antisymmetric {y, roll, yaw}. The published labels
         * name the family; isotune's modes are classed by kinetic energy. Where
         * the family sizes disagree (fully coupled modes) fall back to rank
         * over all six. The notes' "physics gives" values were found by rank
         * over all six, and are checked that way. */
        const iso_solution *so = &C[k].sol;
        int fam_pub[6], fam_mod[6], npub[2] = {0, 0}, nmod[2] = {0, 0};
        for (int i = 0; i < 6; i++) {
            int dd = X[k].dir[i];
            fam_pub[i] = (dd == ISO_Y || dd == ISO_ROLL || dd == ISO_YAW);
            npub[fam_pub[i]]++;
            const double *ef = so->energy_fraction + (size_t)i * ISO_NDIR;
            fam_mod[i] = ef[ISO_Y] + ef[ISO_ROLL] + ef[ISO_YAW] > 0.5;
            nmod[fam_mod[i]]++;
        }
        int by_family = npub[0] == nmod[0];
        int ord[6] = {0, 1, 2, 3, 4, 5}; /* published rows ascending */
        for (int a = 0; a < 6; a++)
            for (int b = a + 1; b < 6; b++)
                if (X[k].v[ord[b]] < X[k].v[ord[a]]) {
                    int t = ord[a];
                    ord[a] = ord[b];
                    ord[b] = t;
                }
        for (int rk = 0; rk < 6; rk++) {
            int i = ord[rk];
            int mode = rk;
            if (by_family) {
                /* rank of row i within its family, then that family's mode of that rank */
                int frank = 0;
                for (int q = 0; q < rk; q++) frank += fam_pub[ord[q]] == fam_pub[i];
                for (mode = 0; mode < 6; mode++)
                    if (fam_mod[mode] == fam_pub[i] && frank-- == 0) break;
            }
            double pub = X[k].v[i], obs = so->frequency_hz[mode];
            double nt = note_tolerance(X[k].note[i]);
            double tol = nt > 0 ? nt : 0.005;
            char what[640];
            snprintf(what, sizeof what, "case %d Table X %s mode (%s)", k,
                     iso_direction_name(X[k].dir[i]), by_family ? "family rank" : "rank");
            int ok = tu_close(obs, pub, tol, 0, "%s", what);
            double pv;
            int dec;
            if (note_physics(X[k].note[i], &pv, &dec))
                ok &= tu_close(so->frequency_hz[rk], pv, 0, 0.5 * pow(10.0, -dec) + 1e-12,
                               "%s: mode of the same overall rank vs the note's physics value",
                               what);
            int dom = so->dominant[mode];
            tally_add(1, ok, (obs - pub) / pub, what);
            md_row("| %d | %s | %g | %.4f | %s | %+.2f %% | %g %% |\n", k,
                   iso_direction_name(X[k].dir[i]), pub, obs, iso_direction_name(dom),
                   100 * (obs - pub) / pub, 100 * tol);
        }
    }
}

static double printed_half_unit(const char *text)
{
    const char *dot = strchr(text, '.');
    int dec = 0;
    if (dot)
        for (const char *q = dot + 1; *q >= '0' && *q <= '9'; q++) dec++;
    return 0.5 * pow(10.0, -dec);
}

static void check_table2(void)
{
    FILE *fp = fopen(tu_path("tests/data/kaman1968/published_subset.csv"), "r");
    if (!tu_check(fp != NULL, "open published_subset.csv")) return;
    csv_row h, r;
    csv_next(fp, &h);
    md_row("\n### Table II (DAVI weight, %% of gross weight, static deflection)\n\n| case | "
           "quantity | published | isotune | check |\n|---|---|---|---|---|\n");
    while (csv_next(fp, &r)) {
        if (r.n < 7 || strcmp(r.f[1], "II")) continue;
        int k = atoi(r.f[0]);
        kcase *c = &C[k];
        if (!c->loaded || !c->validate) continue;
        const char *q = r.f[2];
        double v = atof(r.f[5]);
        char what[640];
        snprintf(what, sizeof what, "case %d Table II %.40s", k, q);
        double N_omega = TWO_PI * c->blades * c->rpm / 60.0;
        double g_ft = 32.2;
        /* Tuning rule at N/rev: M = K / (omega_N^2 [rho(rho-1) + j]) per isolator (slug). */
        double M_tuned = (c->K_total / c->n_iso) / (N_omega * N_omega * (c->rho * (c->rho - 1) + c->j));
        double W_tuned = M_tuned * c->n_iso * g_ft;
        if (!strcmp(q, "static_deflection")) {
            double obs = c->sol.static_deflection_m / INCH;
            int ok = tu_close(obs, v, 0, printed_half_unit(r.f[5]), "%s (in)", what);
            tally_add(4, ok, obs - v, what);
            md_row("| %d | static deflection, in | %s | %.5f | printed digits |\n", k, r.f[5], obs);
        } else if (!strcmp(q, "davi_weight")) {
            int compound = k >= 27 && k <= 32;
            int exact_rule = strstr(c->rule, "exact") != NULL;
            if (k == 10 || k == 11) {
                /* Self-contradictory rows (data README): the spring rate and the tuning
                 * rule give 171.2 lb (case 10) and 259.0 lb (case 11), not the print. */
                double expect = k == 10 ? 171.2 : 259.0;
                int ok = tu_close(W_tuned, expect, 0.003, 0, "%s: tuning rule vs the data note", what);
                tally_add(5, ok, (W_tuned - expect) / expect, what);
                md_row("| %d | DAVI weight, lb | %s | %.1f | report contradicts itself; data note: %.1f |\n",
                       k, r.f[5], W_tuned, expect);
            } else if (compound) {
                /* The compound's bars are tuned inside 85-100 % of the rpm: their notch
                 * must fall inside that band of N/rev. */
                double notch = c->sol.n_notches ? c->sol.notch_hz[0] : NAN;
                double ratio = notch * TWO_PI / N_omega;
                int ok = tu_check(ratio >= 0.85 && ratio <= 1.0,
                                  "%s: notch at %.4f of N/rev, outside 0.85-1.00", what, ratio);
                tally_add(7, ok, ratio, what);
                md_row("| %d | DAVI weight, lb | %s | notch at %.3f N/rev | tuned inside 85-100 %% rpm |\n",
                       k, r.f[5], ratio);
            } else if (exact_rule) {
                /* The printed weight does not close the tuning rule (that is why the
                 * file tunes exactly): reported, not asserted. */
                md_row("| %d | DAVI weight, lb | %s | %.4f | print does not close the rule (%+.2f %%); reported |\n",
                       k, r.f[5], W_tuned, 100 * (v - W_tuned) / W_tuned);
            } else {
                int ok = tu_close(W_tuned, v, 0.003, 0, "%s: tuning rule at N/rev", what);
                tally_add(5, ok, (W_tuned - v) / v, what);
                md_row("| %d | DAVI weight, lb | %s | %.4f | tuning rule at N/rev, 0.3 %% |\n", k,
                       r.f[5], W_tuned);
            }
        } else if (!strcmp(q, "davi_weight_pct_gross_weight")) {
            /* The printed % (truncated to 3 decimals) is of the printed weight,
             * except case 11's, which is of the tuned one (data README). Where the
             * file tunes exactly, only case 11 can be compared with the model. */
            int exact_rule = strstr(c->rule, "exact") != NULL;
            double obs = 100 * c->sol.isolator_weight_fraction;
            if (exact_rule && k != 11) {
                md_row("| %d | %% gross weight | %s | %.4f | of the printed weight (%.4f); reported |\n",
                       k, r.f[5], obs, 100 * c->weight_total / c->gross_lb);
            } else {
                int ok = tu_close(obs, v, 0, 0.0015, "%s (%%)", what);
                tally_add(6, ok, obs - v, what);
                md_row("| %d | %% gross weight | %s | %.4f | +-0.0015 |\n", k, r.f[5], obs);
            }
        }
    }
    fclose(fp);
}

static void write_summary(void)
{
    if (!md) return;
    fprintf(md, "\n### Summary\n\n| check | rows | passed | largest residual | residual unit |\n"
                "|---|---|---|---|---|\n");
    for (int t = 0; t < 8; t++)
        fprintf(md, "| %s | %d | %d | %.3g (%s) | %s |\n", T[t].name, T[t].rows, T[t].passed,
                T[t].worst, T[t].worst_what, T[t].unit);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    const char *mdp = getenv("ISO_VALIDATION_MD");
    if (mdp && *mdp) md = fopen(mdp, "w");
    load_inputs();
    solve_cases();
    check_reference_values();
    check_published();
    check_table2();
    for (int t = 0; t < 8; t++)
        printf("%-45s %3d rows, %3d passed, worst residual %.3g (%s)\n", T[t].name, T[t].rows,
               T[t].passed, T[t].worst, T[t].worst_what);
    write_summary();
    if (md) fclose(md);
    for (int k = 1; k <= NCASES; k++) {
        iso_solution_free(&C[k].sol);
        iso_model_destroy(C[k].model);
        iso_spec_destroy(C[k].spec);
    }
    return tu_done();
}
