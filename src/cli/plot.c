/* Figures by gnuplot (plot.h, docs/plots.md). One figure = a script FILE.gp
 * and its data FILE.dat, both written here, then `gnuplot -e "out='TMP'"
 * FILE.gp`, and TMP renamed to FILE.svg: the figure appears whole or not at
 * all, and the script alone (without -e) writes FILE.svg, found beside the
 * script wherever gnuplot is started. */
#include "plot.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

typedef enum { FMT_SVG, FMT_PNG, FMT_PDF, FMT_BAD } plot_format;

static plot_format format_of(const char *path)
{
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash) || dot == path || (slash && dot == slash + 1)) return FMT_BAD;
    if (!strcasecmp(dot, ".svg")) return FMT_SVG;
    if (!strcasecmp(dot, ".png")) return FMT_PNG;
    if (!strcasecmp(dot, ".pdf")) return FMT_PDF;
    return FMT_BAD;
}

/* The option that named the figure: `isotune plot --out`, else --plot. */
#define FIG_OPT(cmd) (strcmp((cmd), "plot") ? "--plot" : "--out")

int cli_plot_check(const cli_command *cmd, const char *path)
{
    const char *opt = FIG_OPT(cmd->name);
    if (!path || !path[0]) return cli_usage_error(cmd, "%s needs a file name (FILE.svg, .png or .pdf)", opt);
    if (format_of(path) == FMT_BAD)
        return cli_usage_error(cmd, "%s %s: the figure's format is given by its extension: .svg, .png or .pdf",
                               opt, path);
    return 0;
}

static char *path_with(const char *path, const char *ext);

int cli_plot_check_input(const cli_command *cmd, const char *path, const char *input)
{
    int rc = cli_plot_check(cmd, path);
    if (rc || !input || !strcmp(input, "-")) return rc;
    char *gp = path_with(path, ".gp"), *dat = path_with(path, ".dat");
    const char *hit = cli_same_file(path, input) ? path : gp && cli_same_file(gp, input) ? gp
                      : dat && cli_same_file(dat, input) ? dat : NULL;
    if (hit) rc = cli_usage_error(cmd, "the figure's file %s is the input %s (the same file): choose another figure name", hit, input);
    free(gp);
    free(dat);
    return rc;
}

/* ---- JSON access -------------------------------------------------------- */

static json_object *jget(json_object *o, const char *key)
{
    json_object *v = NULL;
    if (o && json_object_is_type(o, json_type_object) && json_object_object_get_ex(o, key, &v)) return v;
    return NULL;
}

static int jisnum(json_object *v)
{
    return v && (json_object_is_type(v, json_type_double) || json_object_is_type(v, json_type_int));
}

/* The number at key (NAN when absent or not a number). */
static double jnum(json_object *o, const char *key)
{
    json_object *v = jget(o, key);
    return jisnum(v) ? json_object_get_double(v) : NAN;
}

static double jat(json_object *a, size_t i)
{
    json_object *v = a ? json_object_array_get_idx(a, i) : NULL;
    return jisnum(v) ? json_object_get_double(v) : NAN;
}

static json_object *jarr(json_object *o, const char *key)
{
    json_object *v = jget(o, key);
    return v && json_object_is_type(v, json_type_array) ? v : NULL;
}

static size_t jlen(json_object *a)
{
    return a ? json_object_array_length(a) : 0;
}

static const char *jstr(json_object *o, const char *key)
{
    json_object *v = jget(o, key);
    return v && json_object_is_type(v, json_type_string) ? json_object_get_string(v) : NULL;
}

/* ---- Units of the figure -------------------------------------------------- */

typedef struct {
    double len;     /* metres per unit of length */
    double force;   /* newtons per unit of force */
    const char *len_name, *force_name;
} plot_units;

static plot_units units_of(iso_unit_system u)
{
    if (u == ISO_UNITS_IMPERIAL) return (plot_units){ISO_IN, ISO_LBF, "in", "lb"};
    return (plot_units){1e-3, 1, "mm", "N"};
}

/* A quantity key of the JSON ("static_deflection_m", "isolator_weight_n"):
 * its factor to the figure's unit and the axis label. */
static double key_scale(const char *key, const plot_units *u, char *label, size_t size)
{
    size_t n = strlen(key);
    double f = 1;
    const char *unit = "";
    if (n > 2 && !strcmp(key + n - 2, "_m")) {
        n -= 2, f = 1 / u->len, unit = u->len_name;
    } else if (n > 2 && !strcmp(key + n - 2, "_n")) {
        n -= 2, f = 1 / u->force, unit = u->force_name;
    }
    int w = snprintf(label, size, "%.*s", (int)n, key);
    for (int i = 0; i < w && (size_t)i < size; i++)
        if (label[i] == '_') label[i] = ' ';
    if (unit[0] && (size_t)w < size) snprintf(label + w, size - (size_t)w, " (%s)", unit);
    return f;
}

/* ---- The two files and gnuplot ------------------------------------------ */

typedef struct {
    const char *cmd, *path;
    plot_format fmt;
    char *gp_path, *dat_path, *base_gp, *base_dat, *base_out;
    cli_out gp, dat;
    int open;
    int blocks; /* data blocks written (gnuplot's `index`) */
} fig;

static char *path_with(const char *path, const char *ext)
{
    const char *dot = strrchr(path, '.');
    size_t n = dot ? (size_t)(dot - path) : strlen(path);
    char *s = malloc(n + strlen(ext) + 1);
    if (!s) return NULL;
    memcpy(s, path, n);
    strcpy(s + n, ext);
    return s;
}

static const char *base_of(const char *p)
{
    const char *s = strrchr(p, '/');
    return s ? s + 1 : p;
}

/* A gnuplot string literal: single quotes, where only '' is special. */
static void gp_str(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; s++) {
        if (*s == '\'') fputc('\'', f);
        if (*s == '\n') continue;
        fputc(*s, f);
    }
    fputc('\'', f);
}

static void fig_free(fig *F)
{
    free(F->gp_path);
    free(F->dat_path);
}

static int nomem(const char *cmd)
{
    fprintf(stderr, "isotune %s: out of memory\n", cmd);
    return EXIT_OUTPUT;
}

/* Open FILE.gp and FILE.dat and write the script's head: where its files
 * are, the terminal, the common style. */
static int fig_open(fig *F, const char *cmd, const char *path, const char *what, const char *name)
{
    memset(F, 0, sizeof *F);
    F->cmd = cmd;
    F->path = path;
    F->fmt = format_of(path);
    if (F->fmt == FMT_BAD) {
        fprintf(stderr, "isotune %s: %s %s: the figure's format is given by its extension: .svg, .png or .pdf\n",
                cmd, FIG_OPT(cmd), path);
        return EXIT_USAGE;
    }
    F->gp_path = path_with(path, ".gp");
    F->dat_path = path_with(path, ".dat");
    if (!F->gp_path || !F->dat_path) {
        fig_free(F);
        return nomem(cmd);
    }
    if (!strcmp(F->gp_path, path)) {
        fprintf(stderr, "isotune %s: %s %s: the figure would overwrite its script\n", cmd, FIG_OPT(cmd), path);
        fig_free(F);
        return EXIT_USAGE;
    }
    int rc = cli_out_open(&F->gp, cmd, F->gp_path);
    if (rc) {
        fig_free(F);
        return rc;
    }
    if ((rc = cli_out_open(&F->dat, cmd, F->dat_path))) {
        cli_out_commit(&F->gp, cmd, 0);
        fig_free(F);
        return rc;
    }
    F->open = 1;
    const char *bg = base_of(F->gp_path), *bd = base_of(F->dat_path), *bo = base_of(path);
    FILE *g = F->gp.f;
    fprintf(g, "# isotune figure: %s", what);
    if (name) fprintf(g, " of \"%s\"", name);
    fprintf(g, " (isotune %s).\n# Data: %s. Restyle freely, then run `gnuplot %s` to draw %s again.\n", iso_version(),
            bd, bg, bo);
    fprintf(g, "# The files are found beside this script wherever gnuplot is started;\n"
               "# `gnuplot -e \"out='other.svg'\" %s` writes the figure elsewhere.\n", bg);
    fprintf(g, "me = ");
    gp_str(g, bg);
    fprintf(g, "\nhere = (strstrt(ARG0, me) > 1) ? ARG0[1:strstrt(ARG0, me) - 1] : ''\ndat = here.");
    gp_str(g, bd);
    fprintf(g, "\nif (!exists('out')) out = here.");
    gp_str(g, bo);
    fprintf(g, "\n");
    switch (F->fmt) {
    case FMT_SVG:
        fprintf(g, "set terminal svg size 960,600 dynamic background rgb 'white' font 'sans,13'\n");
        break;
    case FMT_PNG:
        fprintf(g, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                   "    set terminal pngcairo size 1200,750 background rgb 'white' font 'sans,12'\n"
                   "} else {\n"
                   "    set terminal png size 1200,750 background rgb 'white'\n}\n");
        break;
    default:
        fprintf(g, "if (strstrt(GPVAL_TERMINALS, 'pdfcairo') == 0) {\n"
                   "    print 'this gnuplot has no pdfcairo terminal: draw an .svg or .png instead'\n"
                   "    exit status 3\n}\n"
                   "set terminal pdfcairo size 8in,5in font 'sans,10'\n");
        break;
    }
    fprintf(g, "set output out\nset datafile missing '?'\nset encoding utf8\n"
               "set grid xtics ytics mxtics mytics lc rgb '#dddddd' lw 1 dt 1\n"
               "set border lw 1.2\nset key box lc rgb '#bbbbbb'\n");
    if (name) {
        fprintf(g, "set title ");
        gp_str(g, name);
        fprintf(g, " noenhanced\n");
    }
    fprintf(F->dat.f, "# isotune %s: data of %s (blocks separated by two blank lines: gnuplot `index`)\n",
            iso_version(), bg);
    return 0;
}

/* Start data block (index F->blocks) with a comment naming its columns. */
static int fig_block(fig *F, const char *columns)
{
    if (F->blocks) fprintf(F->dat.f, "\n\n");
    fprintf(F->dat.f, "# index %d: %s\n", F->blocks, columns);
    return F->blocks++;
}

static void dat_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, " %.10g", v);
    else fprintf(f, " ?");
}

/* Spawn gnuplot on the script (stdout/stderr passed through). */
static int run_gnuplot(fig *F)
{
    size_t n = strlen(F->path);
    char *tmp = malloc(n + 32);
    char *arg = malloc(2 * n + 64);
    if (!tmp || !arg) {
        free(tmp);
        free(arg);
        return nomem(F->cmd);
    }
    /* The extension stays last: the terminal does not depend on it, but a
     * viewer of a half-written file might. */
    snprintf(tmp, n + 32, "%.*s.tmp%ld%s", (int)(strrchr(F->path, '.') - F->path), F->path, (long)getpid(),
             strrchr(F->path, '.'));
    char *a = arg;
    a += sprintf(a, "out='");
    for (const char *s = tmp; *s; s++) {
        if (*s == '\'') *a++ = '\'';
        *a++ = *s;
    }
    strcpy(a, "'");
    char *argv[] = {"gnuplot", "-e", arg, F->gp_path, NULL};
    pid_t pid;
    int e = posix_spawnp(&pid, "gnuplot", NULL, NULL, argv, environ);
    int rc = 0, status = 0;
    if (e == 0) {
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    }
    if (e == ENOENT || (e == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 127)) {
        fprintf(stderr, "isotune %s: gnuplot not found (apt-get install gnuplot-nox); %s and %s are written, "
                        "`gnuplot %s` draws %s\n", F->cmd, F->gp_path, F->dat_path, F->gp_path, F->path);
        rc = EXIT_OUTPUT;
    } else if (e != 0) {
        fprintf(stderr, "isotune %s: cannot run gnuplot: %s\n", F->cmd, strerror(e));
        rc = EXIT_OUTPUT;
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "isotune %s: gnuplot failed on %s (%s %d); no figure written\n", F->cmd, F->gp_path,
                WIFEXITED(status) ? "exit status" : "signal",
                WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
        rc = EXIT_OUTPUT;
    } else if (rename(tmp, F->path) != 0) {
        fprintf(stderr, "isotune %s: cannot write %s: %s\n", F->cmd, F->path, strerror(errno));
        rc = EXIT_OUTPUT;
    }
    if (rc) remove(tmp);
    free(tmp);
    free(arg);
    return rc;
}

/* Commit both files; ok == 0 discards them. Then gnuplot. */
static int fig_close(fig *F, int ok)
{
    int rc = 0;
    if (F->open) {
        /* A failed write (ferror) is not a discard: the commit reports it
         * with its reason and exit 4. */
        int r1 = cli_out_commit(&F->dat, F->cmd, ok);
        int r2 = cli_out_commit(&F->gp, F->cmd, ok && !r1);
        rc = r1 ? r1 : r2;
        F->open = 0;
        if (ok && !rc) rc = run_gnuplot(F);
    }
    fig_free(F);
    return rc;
}

/* ---- Pieces of the figures ------------------------------------------------ */

static const char *const dir_names[ISO_NDIR] = {"x", "y", "z", "roll", "pitch", "yaw"};
static const char *const dir_colors[ISO_NDIR] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
static const char *const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                      "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
#define N_PALETTE (sizeof palette / sizeof palette[0])

/* Vertical dotted lines at the harmonics inside [f0, f1] with their labels
 * above the plot (the 1968 figures). Returns how many. */
static int mark_harmonics(FILE *g, json_object *harm, double f0, double f1)
{
    int n = 0;
    if (!harm || !json_object_is_type(harm, json_type_object)) return 0;
    json_object_object_foreach(harm, label, v)
    {
        if (!jisnum(v)) continue;
        double f = json_object_get_double(v);
        if (!(f >= f0 * 0.999999 && f <= f1 * 1.000001)) continue;
        fprintf(g, "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 3 lw 1.5 lc rgb '#555555' back\n", f, f);
        fprintf(g, "set label ");
        gp_str(g, label);
        fprintf(g, " at %.10g, graph 1 offset 0, char 0.7 center tc rgb '#333333' noenhanced\n", f);
        n++;
    }
    return n;
}

/* Range of a JSON number array (finite, > 0 when positive). */
static int arr_range(json_object *a, int positive, double *lo, double *hi)
{
    *lo = INFINITY, *hi = -INFINITY;
    for (size_t i = 0; i < jlen(a); i++) {
        double v = jat(a, i);
        if (!isfinite(v) || (positive && !(v > 0))) continue;
        if (v < *lo) *lo = v;
        if (v > *hi) *hi = v;
    }
    return *lo <= *hi;
}

/* Tics 1, 2, 5 per decade on a log axis that spans less than three decades
 * (gnuplot's own give one or two numbers there). */
static void log_tics(FILE *g, const char *axis, double lo, double hi)
{
    if (!(lo > 0) || !(hi > lo) || hi / lo > 1e3) return;
    fprintf(g, "set %stics (", axis);
    int n = 0;
    static const double m[] = {1, 2, 5};
    for (int k = (int)floor(log10(lo)) - 1; k <= (int)ceil(log10(hi)); k++)
        for (int i = 0; i < 3; i++) {
            double v = m[i] * pow(10, k);
            if (v < lo * 0.999 || v > hi * 1.001) continue;
            fprintf(g, "%s%.6g", n++ ? ", " : "", v);
        }
    fprintf(g, ")\nset m%stics 10\n", axis);
}

/* Above the plot: the harmonics' labels, then the title. */
static void top_margin(FILE *g, int harmonics)
{
    if (harmonics) fprintf(g, "set tmargin 5\nset title offset 0, 1\n");
    else fprintf(g, "set tmargin 3\n");
}

/* ---- Effectivity (solve, sweep) ------------------------------------------- */

/* A notch is the cap (effectivity_max) in JSON, listed in effectivity_notches:
 * drawn as a gap in the line (a point there would only stretch the axis)
 * and a dashed vertical line (effectivity_block). */
static double effectivity_cap(void)
{
    iso_analysis_settings as;
    iso_analysis_settings_default(&as);
    return as.effectivity_max;
}

/* The curves of a sweep object {"frequency_hz", "effectivity": {dir: []}}:
 * one data block, a column per direction with any value; cols[d] receives
 * the column (0: none). */
static int effectivity_block(fig *F, json_object *sw, int cols[ISO_NDIR], double *f0, double *f1)
{
    json_object *fr = jarr(sw, "frequency_hz"), *eff = jget(sw, "effectivity");
    json_object *E[ISO_NDIR];
    int any = 0, c = 2;
    char head[256] = "frequency_hz";
    for (int d = 0; d < ISO_NDIR; d++) {
        E[d] = jarr(eff, dir_names[d]);
        double lo, hi;
        cols[d] = 0;
        if (E[d] && jlen(E[d]) == jlen(fr) && arr_range(E[d], 1, &lo, &hi)) {
            cols[d] = c++;
            any = 1;
            strcat(head, " E_");
            strcat(head, dir_names[d]);
        }
    }
    if (!any || !arr_range(fr, 1, f0, f1)) return -1;
    int ix = fig_block(F, head);
    const double cap = effectivity_cap();
    size_t notches = 0;
    for (size_t k = 0; k < jlen(fr); k++) {
        double f = jat(fr, k);
        dat_num(F->dat.f, f);
        for (int d = 0; d < ISO_NDIR; d++)
            if (cols[d]) {
                double e = jat(E[d], k);
                if (!(e >= cap)) {
                    dat_num(F->dat.f, e);
                    continue;
                }
                /* An exact notch (E infinite) at a sweep point. As '?'
                 * (missing) gnuplot joined its neighbours across it and drew
                 * no notch at all; NaN (undefined) ends this direction's line
                 * there and leaves the others whole. A dashed line in the
                 * direction's colour marks the notch, up through the plot. */
                fprintf(F->dat.f, " NaN");
                if (isfinite(f)) {
                    fprintf(F->gp.f, "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lw 2 lc rgb '%s' "
                                     "front\n", f, f, dir_colors[d]);
                    notches++;
                }
            }
        fputc('\n', F->dat.f);
    }
    if (notches)
        fprintf(F->gp.f, "set label 'dashed, in its colour: an exact notch at a sweep point (E infinite)' at graph 0.01, "
                         "graph 0.03 left front tc rgb '#444444'\n");
    return ix;
}

static int draw_effectivity(const char *cmd, const char *path, json_object *res, int is_solve)
{
    json_object *sw = is_solve ? jget(res, "sweep") : res;
    json_object *harm = jget(res, "harmonics_hz");
    json_object *table = is_solve ? jget(res, "effectivity") : NULL;
    fig F;
    int rc = fig_open(&F, cmd, path, is_solve ? "effectivity against frequency (solve)" : "effectivity sweep",
                      jstr(res, "name"));
    if (rc) return rc;
    FILE *g = F.gp.f;
    int cols[ISO_NDIR];
    double f0 = INFINITY, f1 = -INFINITY;
    int ix = sw ? effectivity_block(&F, sw, cols, &f0, &f1) : -1;
    /* The points at the harmonics (solve): frequency, effectivity, colour. */
    int ip = -1, npts = 0;
    if (table && harm) {
        json_object_object_foreach(harm, label, hv)
        {
            json_object *row = jget(table, label);
            for (int d = 0; d < ISO_NDIR && jisnum(hv); d++) {
                double e = jnum(row, dir_names[d]);
                if (!(e > 0) || !isfinite(e) || e >= effectivity_cap()) continue;
                if (ip < 0) ip = fig_block(&F, "frequency_hz effectivity colour (the table at the harmonics)");
                double f = json_object_get_double(hv);
                fprintf(F.dat.f, "%.10g %.10g 0x%s\n", f, e, dir_colors[d] + 1);
                if (f < f0) f0 = f;
                if (f > f1) f1 = f;
                npts++;
            }
        }
    }
    if (ix < 0 && ip < 0) {
        fprintf(stderr, "isotune %s: %s: the result has no effectivity to draw\n", cmd, path);
        fig_close(&F, 0);
        return EXIT_INPUT;
    }
    fprintf(g, "set logscale xy\nset format x '%%g'\nset format y '%%g'\n"
               "set xlabel 'frequency (Hz)'\nset ylabel 'effectivity (unisolated / isolated response)'\n"
               "set xrange [%.10g:%.10g]\n", f0, f1);
    log_tics(g, "x", f0, f1);
    top_margin(g, mark_harmonics(g, harm, f0, f1));
    fprintf(g, "set key outside right top\n");
    fprintf(g, "set arrow from graph 0, first 1 to graph 1, first 1 nohead lw 1 lc rgb '#888888' back\n");
    fprintf(g, "plot \\\n");
    int first = 1;
    for (int d = 0; ix >= 0 && d < ISO_NDIR; d++) {
        if (!cols[d]) continue;
        fprintf(g, "%s  dat index %d using 1:%d with lines lw 2 lc rgb '%s' title '%s'", first ? "" : ", \\\n", ix,
                cols[d], dir_colors[d], dir_names[d]);
        first = 0;
    }
    if (ip >= 0)
        fprintf(g, "%s  dat index %d using 1:2:3 with points pt 7 ps 1.2 lc rgb variable title 'at the harmonics'",
                first ? "" : ", \\\n", ip);
    fprintf(g, "\n");
    return fig_close(&F, 1);
}

/* ---- Transmissibility ----------------------------------------------------- */

static int draw_tr(const char *cmd, const char *path, json_object *res)
{
    json_object *fr = jarr(res, "frequency_hz"), *tr = jarr(res, "tr");
    double f0, f1, t0, t1;
    if (!fr || !tr || jlen(fr) != jlen(tr) || !arr_range(fr, 1, &f0, &f1) || !arr_range(tr, 1, &t0, &t1)) {
        fprintf(stderr, "isotune %s: %s: the result has no TR sweep to draw\n", cmd, path);
        return EXIT_INPUT;
    }
    const char *el = jstr(res, "element"), *name = jstr(res, "name");
    char title[512];
    snprintf(title, sizeof title, "%s%s%s", name ? name : "", name && el ? ": " : "", el ? el : "");
    fig F;
    int rc = fig_open(&F, cmd, path, "transmissibility", title[0] ? title : NULL);
    if (rc) return rc;
    FILE *g = F.gp.f;
    int ix = fig_block(&F, "frequency_hz tr");
    for (size_t k = 0; k < jlen(fr); k++) {
        dat_num(F.dat.f, jat(fr, k));
        dat_num(F.dat.f, jat(tr, k));
        fputc('\n', F.dat.f);
    }
    /* The notch dips to ~1e-18 when undamped: keep the curve's shape. */
    double ylo = fmax(t0 / 2, 1e-4), yhi = fmax(t1 * 2, 2);
    fprintf(g, "set logscale xy\nset format x '%%g'\nset format y '%%g'\nset xlabel 'frequency (Hz)'\n"
               "set ylabel 'transmissibility |TR|'\nset xrange [%.10g:%.10g]\nset yrange [%.10g:%.10g]\n",
            f0, f1, ylo, yhi);
    /* The bucket: where TR <= 0.1 around each notch. */
    json_object *blo = jarr(res, "bucket_lo_hz"), *bhi = jarr(res, "bucket_hi_hz"), *bw = jarr(res, "bucket_width_fraction");
    fprintf(g, "set arrow from graph 0, first 0.1 to graph 1, first 0.1 nohead dt 2 lw 1.5 lc rgb '#2ca02c' back\n"
               "set label 'TR 0.1' at graph 0.01, first 0.1 offset 0, char 0.6 tc rgb '#2ca02c'\n");
    for (size_t i = 0; i < jlen(blo) && i < jlen(bhi); i++) {
        double lo = jat(blo, i), hi = jat(bhi, i), w = jat(bw, i);
        if (!isfinite(lo) || !isfinite(hi)) continue;
        fprintf(g, "set object rect from %.10g, graph 0 to %.10g, graph 1 fc rgb '#2ca02c' "
                   "fs transparent solid 0.18 noborder behind\n", fmax(lo, f0), fmin(hi, f1));
        if (isfinite(w))
            fprintf(g, "set label 'bucket %.1f %%' at %.10g, first 0.1 left offset char 0.6, char -0.9 "
                       "tc rgb '#1a6e1a'\n", 100 * w, fmin(hi, f1));
    }
    json_object *nf = jarr(res, "notch_frequencies_hz");
    for (size_t i = 0; i < jlen(nf); i++) {
        double f = jat(nf, i);
        if (!(f >= f0 && f <= f1)) continue;
        fprintf(g, "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lw 1.2 lc rgb '#1f77b4' back\n", f, f);
        fprintf(g, "set label 'notch %.4g Hz' at %.10g, graph 0.04 left offset char 0.5, 0 tc rgb '#1f77b4'\n", f, f);
    }
    json_object *rf = jarr(res, "resonance_frequencies_hz"), *rt = jarr(res, "tr_at_resonance");
    int ir = -1;
    char lab[256] = "";
    double lf = NAN, lt = NAN;
    /* Resonances within 5 % of the first of a group share one label. */
    for (size_t i = 0; i <= jlen(rf); i++) {
        double f = i < jlen(rf) ? jat(rf, i) : NAN, t = i < jlen(rf) ? jat(rt, i) : NAN;
        int in = f >= f0 && f <= f1 && t > 0;
        if (lab[0] && (!in || f > lf * 1.05)) {
            fprintf(g, "set label '%s Hz' at %.10g, %.10g offset char 0.8, char 0.4 font ',10' tc rgb '#d62728'\n",
                    lab, lf, lt);
            lab[0] = 0;
        }
        if (!in) continue;
        if (ir < 0) ir = fig_block(&F, "resonance_hz tr");
        fprintf(F.dat.f, "%.10g %.10g\n", f, fmin(t, yhi));
        size_t l = strlen(lab);
        if (!l) lf = f, lt = fmin(t, yhi);
        snprintf(lab + l, sizeof lab - l, "%s%.4g", l ? ", " : "", f);
    }
    log_tics(g, "x", f0, f1);
    log_tics(g, "y", ylo, yhi);
    top_margin(g, mark_harmonics(g, jget(res, "harmonics_hz"), f0, f1));
    fprintf(g, "set key outside right top\n");
    fprintf(g, "plot \\\n  dat index %d using 1:2 with lines lw 2 lc rgb '#000000' title 'TR'", ix);
    if (ir >= 0)
        fprintf(g, ", \\\n  dat index %d using 1:2 with points pt 9 ps 1.5 lc rgb '#d62728' title 'resonances'", ir);
    fprintf(g, "\n");
    return fig_close(&F, 1);
}

/* ---- Pareto front ----------------------------------------------------------- */

/* Kaman 1968, Table IX: case 6 at R/r = -4 with the bar's I0 fixed: tuning
 * weight (lb) at static deflection (in). Drawn when the result is that study
 * (its name says "Table IX"), with the objectives weight and deflection. */
static const double table9_in[] = {0.050, 0.075, 0.100, 0.125};
static const double table9_lb[] = {91.602, 61.077, 45.800, 36.640};

static int draw_pareto(const char *cmd, const char *path, json_object *res, const plot_units *u)
{
    json_object *obj = jarr(res, "objectives"), *pts = jarr(res, "points");
    const char *ky = jstr(json_object_array_get_idx(obj, 0), "key");
    const char *kx = jstr(json_object_array_get_idx(obj, 1), "key");
    if (!ky || !kx || !pts) {
        fprintf(stderr, "isotune %s: %s: the result has no Pareto front to draw\n", cmd, path);
        return EXIT_INPUT;
    }
    char lx[128], ly[128];
    double sx = key_scale(kx, u, lx, sizeof lx), sy = key_scale(ky, u, ly, sizeof ly);
    const char *name = jstr(res, "name");
    fig F;
    int rc = fig_open(&F, cmd, path, "Pareto front", name);
    if (rc) return rc;
    FILE *g = F.gp.f;
    char head[320];
    snprintf(head, sizeof head, "%s %s (points on the front, by the swept quantity)", lx, ly);
    /* Front points sorted by x: the chains are in limit order already. */
    /* Three series: the front, the feasible points off it (dominated or
     * duplicates), and the points whose run ended without a feasible design
     * (infeasible, failed): those violate their limit, so drawing them as
     * "not on the front" would show an unmet limit as a met one. */
    int ifr = -1, ioff = -1, ibad = -1, iknee = -1, it9 = -1;
    static const char *const series[3] = {NULL, "the feasible points not on the front",
                                          "the points without a feasible design (limit not met)"};
    for (int pass = 0; pass < 3; pass++) {
        int open = -1;
        for (size_t i = 0; i < jlen(pts); i++) {
            json_object *p = json_object_array_get_idx(pts, i);
            json_object *on = jget(p, "on_front");
            int front = on && json_object_get_boolean(on);
            const char *st = jstr(p, "status");
            int feasible = st && (!strcmp(st, "optimal") || !strcmp(st, "feasible"));
            int cls = front ? 0 : feasible ? 1 : 2;
            double x = jnum(p, kx), y = jnum(p, ky);
            if (!isfinite(x) || !isfinite(y) || cls != pass) continue;
            if (open < 0) open = fig_block(&F, pass == 0 ? head : series[pass]);
            fprintf(F.dat.f, "%.10g %.10g\n", x * sx, y * sy);
        }
        if (pass == 0) ifr = open;
        else if (pass == 1) ioff = open;
        else ibad = open;
    }
    json_object *knee = jget(res, "knee");
    double kidx = jnum(knee, "index");
    if (isfinite(kidx) && kidx >= 0 && (size_t)kidx < jlen(pts)) {
        json_object *p = json_object_array_get_idx(pts, (size_t)kidx);
        double x = jnum(p, kx), y = jnum(p, ky);
        if (isfinite(x) && isfinite(y)) {
            iknee = fig_block(&F, "the knee");
            fprintf(F.dat.f, "%.10g %.10g\n", x * sx, y * sy);
            fprintf(g, "set label 'knee' at %.10g, %.10g offset char 1.2, char 0.8 tc rgb '#d62728'\n", x * sx, y * sy);
        }
    }
    if (name && strstr(name, "Table IX") && !strcmp(kx, "static_deflection_m") && !strcmp(ky, "isolator_weight_n")) {
        it9 = fig_block(&F, "Kaman 1968 Table IX: static deflection, tuning weight");
        for (size_t i = 0; i < sizeof table9_in / sizeof table9_in[0]; i++)
            fprintf(F.dat.f, "%.10g %.10g\n", table9_in[i] * ISO_IN * sx, table9_lb[i] * ISO_LBF * sy);
    }
    if (ifr < 0 && ioff < 0 && ibad < 0) {
        fprintf(stderr, "isotune %s: %s: the front has no point to draw\n", cmd, path);
        fig_close(&F, 0);
        return EXIT_INPUT;
    }
    fprintf(g, "set xlabel '%s' noenhanced\nset ylabel '%s' noenhanced\nset key top right\nset offsets graph 0.05, graph 0.05, graph 0.08, "
               "graph 0.08\n", lx, ly);
    fprintf(g, "plot \\\n");
    int first = 1;
#define SEP (first ? (first = 0, "") : ", \\\n")
    if (ifr >= 0)
        fprintf(g, "%s  dat index %d using 1:2 with linespoints lw 2 pt 7 ps 1.1 lc rgb '#1f77b4' title 'front'", SEP,
                ifr);
    if (ioff >= 0)
        fprintf(g, "%s  dat index %d using 1:2 with points pt 6 ps 1.1 lc rgb '#7f7f7f' title 'not on the front'", SEP,
                ioff);
    if (ibad >= 0)
        fprintf(g, "%s  dat index %d using 1:2 with points pt 2 ps 1.3 lw 2 lc rgb '#d62728' title 'limit not met "
                   "(no feasible design)'", SEP, ibad);
    if (it9 >= 0)
        fprintf(g, "%s  dat index %d using 1:2 with points pt 4 ps 2.2 lw 2 lc rgb '#ff7f0e' title 'Kaman 1968, Table IX'",
                SEP, it9);
    if (iknee >= 0)
        fprintf(g, "%s  dat index %d using 1:2 with points pt 6 ps 3.6 lw 2 lc rgb '#d62728' title 'knee'", SEP, iknee);
#undef SEP
    fprintf(g, "\n");
    return fig_close(&F, 1);
}

/* ---- Transient -------------------------------------------------------------- */

static int draw_transient(const char *cmd, const char *path, json_object *res, const plot_units *u)
{
    json_object *h = jget(res, "history"), *t = jarr(h, "time_s"), *iso = jarr(h, "isolators");
    if (!t || !jlen(iso)) {
        fprintf(stderr, "isotune %s: %s: the result has no deflection history to draw (isotune transient --json "
                        "writes one)\n", cmd, path);
        return EXIT_INPUT;
    }
    json_object *set = jget(res, "settings");
    char title[512];
    const char *name = jstr(res, "name"), *input = jstr(set, "input");
    snprintf(title, sizeof title, "%s%s%s %+g g", name ? name : "", name ? ": " : "",
             input && !strcmp(input, "ramp") ? "ramp" : "1/2 sin\xc2\xb2 pulse" /* UTF-8 superscript 2 */, jnum(set, "load_g"));
    fig F;
    int rc = fig_open(&F, cmd, path, "transient deflection", title);
    if (rc) return rc;
    FILE *g = F.gp.f;
    size_t ni = jlen(iso);
    char head[64];
    snprintf(head, sizeof head, "time_s, then deflection (%s) of each isolator", u->len_name);
    int ix = fig_block(&F, head);
    for (size_t k = 0; k < jlen(t); k++) {
        dat_num(F.dat.f, jat(t, k));
        for (size_t i = 0; i < ni; i++)
            dat_num(F.dat.f, jat(jarr(json_object_array_get_idx(iso, i), "deflection_m"), k) / u->len);
        fputc('\n', F.dat.f);
    }
    double allowed = jnum(res, "allowed_travel_m");
    if (isfinite(allowed) && allowed > 0)
        fprintf(g, "set arrow from graph 0, first %.10g to graph 1, first %.10g nohead dt 2 lw 1.5 lc rgb '#d62728'\n"
                   "set label 'allowed travel' at graph 0.01, first %.10g offset 0, char 0.6 tc rgb '#d62728'\n",
                allowed / u->len, allowed / u->len, allowed / u->len);
    fprintf(g, "set autoscale xfix\nset xlabel 'time (s)'\nset ylabel 'isolator deflection (%s, + extension)'\nset key outside right top\n"
               "set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#888888' back\n",
            u->len_name);
    fprintf(g, "plot \\\n");
    for (size_t i = 0; i < ni; i++) {
        const char *nm = jstr(json_object_array_get_idx(iso, i), "name");
        char def[32];
        snprintf(def, sizeof def, "isolator %zu", i + 1);
        /* dashes as well as colours: a symmetric aircraft's curves coincide */
        fprintf(g, "%s  dat index %d using 1:%zu with lines lw 2 dt %zu lc rgb '%s' title ", i ? ", \\\n" : "", ix,
                i + 2, i % 4 + 1, palette[i % N_PALETTE]);
        gp_str(g, nm ? nm : def);
        fprintf(g, " noenhanced");
    }
    fprintf(g, "\n");
    return fig_close(&F, 1);
}

/* ---- Ground resonance: the Coleman diagram ------------------------------------ */

/* `isotune resonance --json`: top, every mode's frequency against rotor
 * speed, the lag modes (lag share at least the report's lag_share setting)
 * highlighted and the regressing lag (the point's lag_mode_hz) as a line;
 * bottom, the damping ratios, the zero line and the least regressing-lag
 * damping of the operating range marked. Both panels shade the operating
 * range and the unstable ranges (red). Rotor speed in rpm, frequency in Hz,
 * whatever the units. */
static int draw_resonance(const char *cmd, const char *path, json_object *res)
{
    json_object *pts = jarr(res, "points"), *rot = jget(res, "rotor"), *op = jget(res, "operating");
    json_object *orng = jarr(rot, "operating_range_rad_per_s"), *ur = jarr(res, "unstable_ranges");
    double share = jnum(jget(res, "settings"), "lag_share");
    size_t np = jlen(pts), nmodes = 0;
    const char *method = jstr(res, "method");
    if (method && !strcmp(method, "floquet")) {
        /* Floquet's frequencies are defined only modulo the rotor speed and
         * it has no damping ratios: no Coleman diagram to draw */
        fprintf(stderr, "isotune %s: %s: a Floquet result (a two-bladed rotor): its exponents' frequencies are "
                        "defined only modulo the rotor speed, so there is no Coleman diagram to draw (read "
                        "points[].max_real_per_s)\n", cmd, path);
        return EXIT_INPUT;
    }
    for (size_t i = 0; i < np; i++) nmodes += jlen(jarr(json_object_array_get_idx(pts, i), "modes"));
    if (!np || !nmodes) {
        fprintf(stderr, "isotune %s: %s: the result has no modes to draw (isotune resonance --json writes them at "
                        "each rotor speed)\n", cmd, path);
        return EXIT_INPUT;
    }
    if (!isfinite(share)) share = 0.2; /* iso_resonance_settings_default's */
    fig F;
    int rc = fig_open(&F, cmd, path, "Coleman diagram (ground resonance)", jstr(res, "name"));
    if (rc) return rc;
    FILE *g = F.gp.f, *d = F.dat.f;
    const double rpm = ISO_RPM;
    double x0 = INFINITY, x1 = -INFINITY, flag = 0, zmin = 0, zlag = 0;
    int ia = fig_block(&F, "rotor_speed_rpm frequency_hz damping_ratio real_per_s lag_share (every mode at each "
                           "speed: points[].modes)");
    for (size_t i = 0; i < np; i++) {
        json_object *p = json_object_array_get_idx(pts, i), *ms = jarr(p, "modes");
        double w = jnum(p, "rotor_speed_rad_per_s") / rpm;
        if (isfinite(w)) x0 = fmin(x0, w), x1 = fmax(x1, w);
        for (size_t k = 0; k < jlen(ms); k++) {
            json_object *m = json_object_array_get_idx(ms, k);
            double z = jnum(m, "damping_ratio");
            dat_num(d, w);
            dat_num(d, jnum(m, "frequency_hz"));
            dat_num(d, z);
            dat_num(d, jnum(m, "real_per_s"));
            dat_num(d, jnum(m, "lag_share"));
            fputc('\n', d);
            if (isfinite(z)) zmin = fmin(zmin, z);
        }
    }
    char head[160];
    snprintf(head, sizeof head, "rotor_speed_rpm frequency_hz damping_ratio (the lag modes: lag_share >= %g)", share);
    int il = fig_block(&F, head);
    for (size_t i = 0; i < np; i++) {
        json_object *p = json_object_array_get_idx(pts, i), *ms = jarr(p, "modes");
        double w = jnum(p, "rotor_speed_rad_per_s") / rpm;
        for (size_t k = 0; k < jlen(ms); k++) {
            json_object *m = json_object_array_get_idx(ms, k);
            double f = jnum(m, "frequency_hz");
            if (!(jnum(m, "lag_share") >= share)) continue;
            dat_num(d, w);
            dat_num(d, f);
            dat_num(d, jnum(m, "damping_ratio"));
            fputc('\n', d);
            if (isfinite(f)) flag = fmax(flag, f);
        }
    }
    int ir = fig_block(&F, "rotor_speed_rpm lag_mode_hz lag_damping_ratio (the regressing lag at each speed; ? none)");
    for (size_t i = 0; i < np; i++) {
        json_object *p = json_object_array_get_idx(pts, i);
        double z = jnum(p, "lag_damping_ratio");
        double f = jnum(p, "lag_mode_hz");
        dat_num(d, jnum(p, "rotor_speed_rad_per_s") / rpm);
        dat_num(d, f);
        dat_num(d, z);
        fputc('\n', d);
        /* no regressing-lag mode here: a blank line ends the line there
         * (gnuplot joins the points on either side of a '?' row, a mode
         * drawn across speeds that have none) */
        if (!(isfinite(f) && isfinite(z)) && i + 1 < np) fputc('\n', d);
        if (isfinite(z)) zlag = fmax(zlag, z);
    }
    int iz = -1;
    double zl = jnum(op, "least_lag_damping_ratio"), wl = jnum(op, "least_lag_damping_at_rad_per_s") / rpm;
    double fl = jnum(op, "lag_mode_frequency_hz");
    if (isfinite(zl) && isfinite(wl)) {
        iz = fig_block(&F, "rotor_speed_rpm lag_mode_frequency_hz least_lag_damping_ratio (the operating range's "
                           "least regressing-lag damping)");
        dat_num(d, wl);
        dat_num(d, fl);
        dat_num(d, zl);
        fputc('\n', d);
    }
    /* the shading, in both panels: the operating range and the unstable
     * ranges */
    double lo = jat(orng, 0) / rpm, hi = jat(orng, 1) / rpm;
    /* an operating range outside the sweep (--from 1.3) and its least
     * damping, solved there, are on the axis too: clipped away, the
     * diagram showed no operating range and no circle */
    if (isfinite(lo)) x0 = fmin(x0, lo), x1 = fmax(x1, lo);
    if (isfinite(hi)) x0 = fmin(x0, hi), x1 = fmax(x1, hi);
    if (!(x1 > x0)) x0 = x0 * 0.9, x1 = x1 * 1.1 + 1;
    fprintf(g, "set xrange [%.10g:%.10g]\nset key outside right top\nset lmargin 10\nset rmargin 34\n", x0, x1);
    if (isfinite(lo) && isfinite(hi) && hi > lo)
        fprintf(g, "set object rect from %.10g, graph 0 to %.10g, graph 1 fc rgb '#1f77b4' fs transparent solid 0.15 "
                   "noborder behind\n", lo, hi);
    else if (isfinite(lo))
        fprintf(g, "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lw 1.5 lc rgb '#1f77b4' back\n", lo, lo);
    for (size_t k = 0; k < jlen(ur); k++) {
        json_object *u = json_object_array_get_idx(ur, k);
        double a = jnum(u, "from_rad_per_s") / rpm, b = jnum(u, "to_rad_per_s") / rpm;
        if (!isfinite(a) || !isfinite(b)) continue;
        fprintf(g, "set object rect from %.10g, graph 0 to %.10g, graph 1 fc rgb '#d62728' fs transparent solid 0.18 "
                   "noborder behind\n", fmax(a, x0), fmin(b, x1));
    }
    /* More ranges than the JSON lists (ranges_truncated): the rest would
     * look stable. Shade them from the points' own unstable flags, past the
     * last listed range (each edge half-way between the sweep points on
     * either side of it, not bisected), and say so. */
    json_object *tr = jget(res, "ranges_truncated");
    if (tr && json_object_get_boolean(tr) && pts) {
        double last = -INFINITY, a = NAN, b = NAN;
        for (size_t k = 0; k < jlen(ur); k++)
            last = fmax(last, jnum(json_object_array_get_idx(ur, k), "to_rad_per_s") / rpm);
        size_t extra = 0;
        double prev = NAN; /* the point before, stable */
        for (size_t k = 0; k <= jlen(pts); k++) {
            json_object *q = k < jlen(pts) ? json_object_array_get_idx(pts, k) : NULL;
            json_object *un = q ? jget(q, "unstable") : NULL;
            double w = q ? jnum(q, "rotor_speed_rad_per_s") / rpm : NAN;
            int bad = un && json_object_get_boolean(un) && w > last;
            if (bad) {
                /* each edge half-way to the stable neighbour (the range
                 * ends between the two): a range of one sweep point, the
                 * common case among more than 16, had zero width, drawn as
                 * nothing */
                if (isnan(a)) a = isnan(prev) ? w : 0.5 * (prev + w);
                b = w;
                continue;
            }
            if (!isnan(a) && isfinite(w)) b = 0.5 * (b + w);
            prev = w;
            if (!isnan(a)) {
                fprintf(g, "set object rect from %.10g, graph 0 to %.10g, graph 1 fc rgb '#d62728' fs transparent "
                           "solid 0.18 noborder behind\n", fmax(a, x0), fmin(b, x1));
                extra++;
            }
            a = b = NAN;
        }
        fprintf(g, "set label 'more unstable ranges than the report lists: %zu more shaded from the sweep points "
                   "(edges not bisected)' at graph 0.01, graph 0.97 left front tc rgb '#d62728'\n", extra);
    }
    fprintf(g, "set multiplot layout 2,1\n");
    /* top: frequencies; the axis ends a tenth above the highest lag mode
     * (modes above it are in the data, clipped here) */
    if (isfinite(lo))
        fprintf(g, "set label 'operating' at %.10g, graph 1 center offset 0, char 0.6 tc rgb '#1f77b4'\n",
                hi > lo ? 0.5 * (lo + hi) : lo);
    fprintf(g, "set format x ''\nset ylabel 'mode frequency (Hz, fixed frame)'\n");
    if (flag > 0) fprintf(g, "set yrange [0:%.10g]\n", 1.1 * flag);
    else fprintf(g, "set yrange [0:*]\n");
    fprintf(g, "plot \\\n  dat index %d using 1:2 with points pt 7 ps 0.3 lc rgb '#9a9a9a' title 'modes', \\\n"
               "  dat index %d using 1:2 with points pt 7 ps 0.45 lc rgb '#ff7f0e' title 'lag modes (lag share >= %g)', "
               "\\\n  dat index %d using 1:2 with lines lw 2 lc rgb '#d62728' title 'regressing lag'\n",
            ia, il, share, ir);
    /* bottom: damping ratios, from below the least (an unstable mode's is
     * negative) to half again the regressing lag's largest */
    double ztop = fmin(fmax(0.05, 1.5 * zlag), 1.05), zbot = fmin(-0.01, 1.1 * zmin);
    fprintf(g, "unset title\nunset label\nset format x '%%g'\nset xlabel 'rotor speed (rpm)'\n"
               "set ylabel 'damping ratio -Re/|lambda|'\nset yrange [%.10g:%.10g]\n"
               "set arrow from graph 0, first 0 to graph 1, first 0 nohead lw 1.2 lc rgb '#555555' front\n",
            zbot, ztop);
    fprintf(g, "plot \\\n  dat index %d using 1:3 with points pt 7 ps 0.3 lc rgb '#9a9a9a' title 'modes', \\\n"
               "  dat index %d using 1:3 with points pt 7 ps 0.45 lc rgb '#ff7f0e' title 'lag modes', \\\n"
               "  dat index %d using 1:3 with lines lw 2 lc rgb '#d62728' title 'regressing lag'",
            ia, il, ir);
    if (iz >= 0)
        fprintf(g, ", \\\n  dat index %d using 1:3 with points pt 6 ps 2.4 lw 2 lc rgb '#000000' title "
                   "'least lag damping %.3g'", iz, zl);
    fprintf(g, "\nunset multiplot\n");
    return fig_close(&F, 1);
}

/* ---- Batch summary ---------------------------------------------------------- */

/* A case's label: "case07" -> "7", else the stem. */
static void case_label(char *buf, size_t size, const char *c)
{
    if (!c) c = "?";
    if (!strncmp(c, "case", 4) && c[4] && strspn(c + 4, "0123456789") == strlen(c + 4)) {
        c += 4;
        while (c[0] == '0' && c[1]) c++;
    }
    size_t k = 0;
    for (; *c && k + 1 < size; c++)
        if (*c != '"' && *c != '\'' && !isspace((unsigned char)*c)) buf[k++] = *c;
    buf[k] = 0;
}

static int draw_batch(const char *cmd, const char *path, json_object *rows, const plot_units *u)
{
    size_t n = jlen(rows), used = 0;
    double *W = malloc((n ? n : 1) * sizeof *W), *fr = malloc((n ? n : 1) * sizeof *fr);
    char(*lab)[96] = malloc((n ? n : 1) * sizeof *lab);
    if (!W || !fr || !lab) {
        free(W), free(fr), free(lab);
        return nomem(cmd);
    }
    /* Cases at the same point share one label ("1, 33"). */
    for (size_t i = 0; i < n; i++) {
        json_object *r = json_object_array_get_idx(rows, i);
        double w = jnum(r, "gross_weight_n") / u->force, f = 100 * jnum(r, "isolator_weight_fraction");
        if (!(w > 0) || !isfinite(w) || !isfinite(f)) continue;
        char one[64];
        case_label(one, sizeof one, jstr(r, "case"));
        size_t j = 0;
        while (j < used && !(fabs(W[j] - w) <= 1e-6 * w && fabs(fr[j] - f) <= 1e-4 * fmax(fabs(f), 1e-9))) j++;
        if (j == used) {
            W[used] = w, fr[used] = f;
            snprintf(lab[used++], sizeof lab[0], "%s", one);
        } else {
            size_t l = strlen(lab[j]);
            snprintf(lab[j] + l, sizeof lab[0] - l, ",%s", one);
        }
    }
    fig F;
    int rc = used ? fig_open(&F, cmd, path, "batch summary: isolator weight fraction against gross weight", NULL) : 0;
    if (!used) {
        fprintf(stderr, "isotune %s: %s: no case has a gross weight and an isolator weight fraction (a batch of "
                        "--task solve has)\n", cmd, path);
        rc = EXIT_INPUT;
    }
    if (rc) {
        free(W), free(fr), free(lab);
        return rc;
    }
    FILE *g = F.gp.f;
    char head[96];
    snprintf(head, sizeof head, "gross_weight (%s) isolator_weight_fraction (%%) cases", u->force_name);
    int ix = fig_block(&F, head);
    double w0 = INFINITY, w1 = 0;
    for (size_t j = 0; j < used; j++) {
        fprintf(F.dat.f, "%.10g %.10g \"%s\"\n", W[j], fr[j], lab[j]);
        w0 = fmin(w0, W[j]), w1 = fmax(w1, W[j]);
    }
    fprintf(g, "set title 'Isolator weight over gross weight: %zu cases'\n", n);
    fprintf(g, "set logscale x\nset format x '%%g'\nset xlabel 'gross weight (%s)'\n"
               "set ylabel 'isolator weight (%% of gross weight)'\nset key top right\nset yrange [0:*]\n",
            u->force_name);
    if (w1 > w0) {
        fprintf(g, "set xrange [%.10g:%.10g]\n", w0 / 1.25, w1 * 1.25);
        log_tics(g, "x", w0 / 1.25, w1 * 1.25);
    }
    fprintf(g, "plot \\\n  dat index %d using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'cases'", ix);
    if (used <= 80)
        fprintf(g, ", \\\n  dat index %d using 1:2:3 with labels left offset char 0.9, 0 font ',9' tc rgb '#555555' "
                   "noenhanced notitle", ix);
    fprintf(g, "\n");
    free(W), free(fr), free(lab);
    return fig_close(&F, 1);
}

/* ---- Kinds and entry points ------------------------------------------------- */

int cli_plot_json(const char *cmd, const char *path, json_object *res, iso_unit_system units)
{
    plot_units u = units_of(units);
    const char *c = jstr(res, "command");
    if (res && json_object_is_type(res, json_type_array)) return draw_batch(cmd, path, res, &u);
    if (!res || !json_object_is_type(res, json_type_object)) {
        fprintf(stderr, "isotune %s: not an isotune result (a JSON object or a batch's array of rows)\n", cmd);
        return EXIT_INPUT;
    }
    if ((c && !strcmp(c, "batch")) || jarr(res, "cases")) return draw_batch(cmd, path, jarr(res, "cases"), &u);
    const char *an = jstr(res, "analysis");
    if ((c && !strcmp(c, "resonance")) || (an && strstr(an, "resonance") && jarr(res, "unstable_ranges")))
        return draw_resonance(cmd, path, res);
    if ((c && !strcmp(c, "pareto")) || (jarr(res, "points") && jarr(res, "objectives")))
        return draw_pareto(cmd, path, res, &u);
    if ((c && !strcmp(c, "transient")) || jget(res, "history") || jget(res, "travel_status"))
        return draw_transient(cmd, path, res, &u);
    if ((c && (!strcmp(c, "transmissibility") || !strcmp(c, "tr"))) || jarr(res, "tr"))
        return draw_tr(cmd, path, res);
    if ((c && !strcmp(c, "sweep")) || (jarr(res, "frequency_hz") && jget(res, "effectivity")))
        return draw_effectivity(cmd, path, res, 0);
    if ((c && !strcmp(c, "solve")) || (jget(res, "harmonics_hz") && jget(res, "effectivity")))
        return draw_effectivity(cmd, path, res, 1);
    fprintf(stderr, "isotune %s: not a result of solve, sweep, transmissibility, pareto, transient, resonance or "
                    "batch (no keys it knows)\n", cmd);
    return EXIT_INPUT;
}

static json_object *new_nums(size_t n, const double *v, size_t stride, double scale)
{
    json_object *a = json_object_new_array_ext((int)n);
    if (!a) return NULL;
    for (size_t k = 0; k < n; k++) {
        double x = v[k * stride] * scale;
        if (json_object_array_add(a, isfinite(x) ? json_object_new_double(x) : NULL)) {
            json_object_put(a);
            return NULL;
        }
    }
    return a;
}

int cli_plot_add_spec(const char *cmd, json_object *res, const iso_spec *spec, const iso_model *model,
                      int want_sweep)
{
    const iso_case *cs = iso_spec_case(spec);
    if (!cs || !res) return 0;
    if (!jget(res, "harmonics_hz")) {
        json_object *h = json_object_new_object();
        if (!h) return nomem(cmd);
        for (size_t i = 0; i < cs->n_harmonics; i++)
            json_object_object_add(h, cs->harmonics[i].label, json_object_new_double(cs->harmonics[i].omega / ISO_HZ));
        json_object_object_add(res, "harmonics_hz", h);
    }
    if (!want_sweep || !model || jget(res, "sweep")) return 0;
    /* 0.1 to 5 N/rev, log spaced: fine enough to show the N/rev notch. */
    double nrev = cs->blades * cs->rotor_omega / ISO_HZ;
    size_t n = 1201;
    iso_status st;
    char msg[1024];
    iso_solver *sv = iso_solver_create(model, NULL, &cs->excitation, &st, msg, sizeof msg);
    if (!sv) {
        fprintf(stderr, "isotune %s: the sweep for the figure: %s\n", cmd, msg);
        return cli_exit_code(st);
    }
    iso_method m = iso_solver_has_modal(sv) ? ISO_METHOD_MODAL : ISO_METHOD_DIRECT;
    double *w = cli_sweep_omegas(0.1 * nrev, 5 * nrev, n, 1), *E = malloc(n * ISO_NDIR * sizeof *E);
    int excited[ISO_NDIR];
    double E0[ISO_NDIR];
    int rc = 0;
    if (!w || !E) {
        rc = nomem(cmd);
    } else if ((st = iso_solver_effectivity(sv, m, w[0], E0, excited)) != ISO_OK ||
               (st = iso_solver_sweep(sv, m, n, w, E, NULL)) != ISO_OK) {
        fprintf(stderr, "isotune %s: the sweep for the figure: %s\n", cmd, iso_solver_message(sv));
        rc = cli_exit_code(st);
    } else {
        json_object *s = json_object_new_object(), *e = json_object_new_object();
        json_object *fr = new_nums(n, w, 1, 1 / ISO_HZ);
        if (!s || !e || !fr) {
            json_object_put(s), json_object_put(e), json_object_put(fr);
            rc = nomem(cmd);
        } else {
            json_object_object_add(s, "frequency_hz", fr);
            for (int d = 0; d < ISO_NDIR; d++)
                json_object_object_add(e, dir_names[d], excited[d] ? new_nums(n, E + d, ISO_NDIR, 1) : NULL);
            json_object_object_add(s, "effectivity", e);
            json_object_object_add(res, "sweep", s);
        }
    }
    free(w);
    free(E);
    iso_solver_destroy(sv);
    return rc;
}

/* A report rendered in memory and parsed back. */
typedef struct {
    char *buf;
    size_t len;
    FILE *f;
} memout;

static int mem_open(memout *m, const char *cmd)
{
    m->buf = NULL;
    m->len = 0;
    m->f = open_memstream(&m->buf, &m->len);
    return m->f ? 0 : nomem(cmd);
}

static json_object *mem_json(memout *m, const char *cmd, iso_status st, int *rc)
{
    int bad = fclose(m->f) != 0;
    json_object *o = NULL;
    if (st == ISO_OK && !bad && m->buf) o = json_tokener_parse(m->buf);
    free(m->buf);
    if (!o) {
        *rc = EXIT_OUTPUT;
        if (st == ISO_ERR_NOMEM || bad) fprintf(stderr, "isotune %s: out of memory\n", cmd);
        else fprintf(stderr, "isotune %s: --plot: the result could not be prepared for the figure\n", cmd);
    }
    return o;
}

int cli_plot_solve(const char *path, const iso_spec *spec, const iso_model *model, const iso_solution *sol)
{
    memout m;
    int rc = mem_open(&m, "solve");
    if (rc) return rc;
    json_object *o = mem_json(&m, "solve", iso_report_solve_json(m.f, spec, model, sol), &rc);
    if (!o) return rc;
    if (!(rc = cli_plot_add_spec("solve", o, spec, model, 1)))
        rc = cli_plot_json("solve", path, o, iso_spec_units(spec));
    json_object_put(o);
    return rc;
}

int cli_plot_sweep(const char *path, const iso_spec *spec, iso_method method, size_t n, const double *omega,
                   const double *E, const int excited[ISO_NDIR])
{
    memout m;
    int rc = mem_open(&m, "sweep");
    if (rc) return rc;
    json_object *o = mem_json(&m, "sweep", iso_report_sweep_json(m.f, method, n, omega, E, excited), &rc);
    if (!o) return rc;
    json_object_object_add(o, "name", json_object_new_string(iso_spec_name(spec) ? iso_spec_name(spec) : ""));
    if (!(rc = cli_plot_add_spec("sweep", o, spec, NULL, 0)))
        rc = cli_plot_json("sweep", path, o, iso_spec_units(spec));
    json_object_put(o);
    return rc;
}

int cli_plot_tr(const char *path, const iso_spec *spec, const char *element, const iso_tr_result *r, size_t n,
                const double *omega, const double *tr)
{
    memout m;
    int rc = mem_open(&m, "transmissibility");
    if (rc) return rc;
    json_object *o = mem_json(&m, "transmissibility", iso_report_tr_json(m.f, element, r, n, omega, tr), &rc);
    if (!o) return rc;
    if (iso_spec_name(spec) && !jget(o, "name")) json_object_object_add(o, "name", json_object_new_string(iso_spec_name(spec)));
    /* An aircraft's harmonics; a bench rig has none. */
    if (!iso_spec_bench(spec)) rc = cli_plot_add_spec("transmissibility", o, spec, NULL, 0);
    if (!rc) rc = cli_plot_json("transmissibility", path, o, iso_spec_units(spec));
    json_object_put(o);
    return rc;
}

int cli_plot_pareto(const char *path, const iso_spec *spec, iso_pareto *pa)
{
    memout m;
    int rc = mem_open(&m, "pareto");
    if (rc) return rc;
    json_object *o = mem_json(&m, "pareto", iso_report_pareto_json(m.f, spec, pa, NULL), &rc);
    if (!o) return rc;
    rc = cli_plot_json("pareto", path, o, iso_spec_units(spec));
    json_object_put(o);
    return rc;
}

int cli_plot_transient(const char *path, const iso_spec *spec, const iso_model *model,
                       const iso_transient_settings *s, const iso_transient_result *r, double allowed_travel_m)
{
    memout m;
    int rc = mem_open(&m, "transient");
    if (rc) return rc;
    json_object *o = mem_json(&m, "transient", iso_report_transient_json(m.f, spec, model, s, r, allowed_travel_m), &rc);
    if (!o) return rc;
    rc = cli_plot_json("transient", path, o, iso_spec_units(spec));
    json_object_put(o);
    return rc;
}

int cli_plot_batch(const char *path, json_object *rows)
{
    iso_unit_system u = ISO_UNITS_SI;
    const char *first = jstr(json_object_array_get_idx(rows, 0), "spec");
    iso_spec *spec = first ? iso_spec_create() : NULL;
    if (spec && iso_spec_load_file(spec, first, NULL) == ISO_OK) u = iso_spec_units(spec);
    iso_spec_destroy(spec);
    int rc = rows ? cli_plot_json("batch", path, rows, u) : nomem("batch");
    json_object_put(rows);
    return rc;
}
