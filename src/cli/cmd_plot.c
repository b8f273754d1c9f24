/* isotune plot: the figure of a saved JSON result (solve, sweep,
 * transmissibility, pareto, transient, resonance --json; a batch's `collect --json` or
 * its directory), so that a long run can be drawn again (plot.h). */
#include "plot.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static const char *opath, *spec_path, *units_name;
static const char *const unit_choices[] = {"si", "imperial", NULL};
static const cli_opt opts[] = {
    {"--out", CLI_STRING, &opath, 0, 0, 0, NULL, NULL},
    {"--spec", CLI_STRING, &spec_path, 0, 0, 0, NULL, NULL},
    {"--units", CLI_CHOICE, &units_name, 0, 0, 0, unit_choices, "si or imperial"},
};
const cli_command cli_plot_cmd = {
    "plot", "RESULT.json|BATCH_DIR [--out FILE.svg|.png|.pdf] [--spec SPEC] [--units si|imperial]",
    "draw the figure of a saved result (the JSON of solve, sweep, transmissibility, pareto,\n"
    "      transient, resonance (its Coleman diagram), or a batch directory / its collect --json)\n"
    "      with gnuplot; FILE.gp and FILE.dat\n"
    "      go beside it (default: RESULT.svg). --spec adds what the JSON lacks (a solve's\n"
    "      effectivity curve, a sweep's harmonics) and its units; default units SI",
    opts, sizeof opts / sizeof opts[0], 1, 1};

/* The rows of a batch directory: each DIR/<stem>.json result. */
static json_object *dir_rows(const char *dir)
{
    DIR *d = opendir(dir);
    json_object *rows = json_object_new_array();
    if (!d || !rows) {
        if (d) closedir(d);
        json_object_put(rows);
        return NULL;
    }
    struct dirent *e;
    /* sorted by name: the figure's data does not depend on readdir's order */
    char **names = NULL;
    size_t n = 0, cap = 0;
    while ((e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (e->d_name[0] == '.' || l < 6 || strcmp(e->d_name + l - 5, ".json") ||
            (l > 11 && !strcmp(e->d_name + l - 11, ".error.json")))
            continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            char **t = realloc(names, cap * sizeof *t);
            if (!t) break;
            names = t;
        }
        if (!(names[n] = strdup(e->d_name))) break;
        n++;
    }
    closedir(d);
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char *t = names[j];
            names[j] = names[j - 1];
            names[j - 1] = t;
        }
    for (size_t i = 0; i < n; i++) {
        size_t len = strlen(dir) + strlen(names[i]) + 2;
        char *p = malloc(len);
        json_object *r = p ? (snprintf(p, len, "%s/%s", dir, names[i]), json_object_from_file(p)) : NULL;
        json_object *gw, *fr;
        if (r && json_object_object_get_ex(r, "gross_weight_n", &gw) &&
            json_object_object_get_ex(r, "isolator_weight_fraction", &fr)) {
            json_object *row = json_object_new_object();
            names[i][strlen(names[i]) - 5] = 0;
            json_object_object_add(row, "case", json_object_new_string(names[i]));
            json_object_object_add(row, "gross_weight_n", json_object_get(gw));
            json_object_object_add(row, "isolator_weight_fraction", json_object_get(fr));
            json_object_array_add(rows, row);
        }
        json_object_put(r);
        free(p);
        free(names[i]);
    }
    free(names);
    return rows;
}

int cmd_plot(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_plot_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    struct stat sb;
    int is_dir = stat(path, &sb) == 0 && S_ISDIR(sb.st_mode);
    char *out = NULL;
    if (opath) {
        if ((rc = cli_plot_check_input(&cli_plot_cmd, opath, path))) return rc;
    } else {
        /* RESULT.json -> RESULT.svg; DIR -> DIR/summary.svg */
        size_t n = strlen(path);
        out = malloc(n + 16);
        if (!out) return EXIT_OUTPUT;
        if (is_dir) {
            snprintf(out, n + 16, "%s/summary.svg", path);
        } else {
            const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
            size_t stem = dot && (!slash || dot > slash + 1) ? (size_t)(dot - path) : n;
            snprintf(out, n + 16, "%.*s.svg", (int)stem, path);
        }
        if ((rc = cli_plot_check_input(&cli_plot_cmd, out, path))) {
            free(out);
            return rc;
        }
    }
    json_object *res = is_dir ? dir_rows(path) : json_object_from_file(path);
    if (!res) {
        fprintf(stderr, "isotune plot: %s: %s\n", path,
                is_dir ? "cannot read the directory" : json_util_get_last_err() ? json_util_get_last_err()
                                                                               : "not a JSON file");
        free(out);
        return EXIT_INPUT;
    }
    iso_unit_system units = ISO_UNITS_SI;
    iso_spec *spec = NULL;
    iso_model *model = NULL;
    if (spec_path) {
        if ((rc = cli_load(spec_path, &spec, &model))) goto done;
        units = iso_spec_units(spec);
        /* a solve's curve, a sweep's or an aircraft TR's harmonics */
        int is_obj = json_object_is_type(res, json_type_object);
        int has_f = is_obj && json_object_object_get_ex(res, "frequency_hz", NULL);
        int is_solve = is_obj && json_object_object_get_ex(res, "harmonics_hz", NULL) &&
                       json_object_object_get_ex(res, "effectivity", NULL) && !has_f;
        if ((has_f || is_solve) && !iso_spec_bench(spec) &&
            (rc = cli_plot_add_spec("plot", res, spec, model, is_solve)))
            goto done;
    }
    if (units_name) units = strcmp(units_name, "imperial") ? ISO_UNITS_SI : ISO_UNITS_IMPERIAL;
    rc = cli_plot_json("plot", opath ? opath : out, res, units);
done:
    json_object_put(res);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    free(out);
    return rc;
}
