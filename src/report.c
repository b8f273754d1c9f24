/* Reports of a solution: JSON (SI, json-c) and text (the spec's units). */
#include "internal.h"

#include <json-c/json.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Shortest "%.Ng" that reads back to the same double, so JSON keeps every
 * bit without json-c's process-global format setting. */
static json_object *jnum(double v)
{
    if (!isfinite(v)) return NULL; /* JSON null: infinite effectivity, not excited */
    char buf[40];
    for (int p = 15; p <= 17; p++) {
        snprintf(buf, sizeof buf, "%.*g", p, v);
        if (strtod(buf, NULL) == v) break;
    }
    return json_object_new_double_s(v, buf);
}

static const char *kind_name(iso_element_kind k)
{
    return k == ISO_ELEMENT_SPRING ? "spring" : k == ISO_ELEMENT_BAR ? "bar" : "dual_bar";
}

static json_object *solution_json(const iso_spec *spec, const iso_solution *s)
{
    json_object *o = json_object_new_object();
    json_object_object_add(o, "isotune_version", json_object_new_string(iso_version()));
    if (spec && iso_spec_name(spec)[0])
        json_object_object_add(o, "name", json_object_new_string(iso_spec_name(spec)));
    json_object_object_add(o, "ndof", json_object_new_int((int)s->ndof));
    json_object_object_add(o, "rigid_body_modes", json_object_new_int((int)s->n_rigid));
    json_object *nf = json_object_new_array();
    json_object *modes = json_object_new_array();
    for (size_t r = 0; r < s->n_elastic; r++) {
        json_object_array_add(nf, jnum(s->frequency_hz[r]));
        json_object *m = json_object_new_object();
        json_object_object_add(m, "frequency_hz", jnum(s->frequency_hz[r]));
        json_object_object_add(m, "dominant", json_object_new_string(iso_direction_name(s->dominant[r])));
        json_object *ef = json_object_new_object();
        for (int d = 0; d < ISO_NDIR; d++)
            json_object_object_add(ef, iso_direction_name(d), jnum(s->energy_fraction[r * ISO_NDIR + d]));
        json_object_object_add(m, "energy_fraction", ef);
        json_object_array_add(modes, m);
    }
    json_object_object_add(o, "natural_frequencies_hz", nf);
    json_object_object_add(o, "modes", modes);
    json_object *hz = json_object_new_object();
    json_object *eff = json_object_new_object();
    for (size_t h = 0; h < s->n_harmonics; h++) {
        json_object_object_add(hz, s->harmonics[h].label, jnum(s->harmonics[h].omega / (2 * ISO_PI)));
        json_object *e = json_object_new_object();
        for (int d = 0; d < ISO_NDIR; d++)
            json_object_object_add(e, iso_direction_name(d),
                                   s->excited[h][d] ? jnum(s->effectivity[h][d]) : NULL);
        json_object_object_add(eff, s->harmonics[h].label, e);
    }
    json_object_object_add(o, "harmonics_hz", hz);
    json_object_object_add(o, "effectivity", eff);
    json_object_object_add(o, "static_deflection_m", jnum(s->static_deflection_m));
    json_object_object_add(o, "vertical_rate_n_per_m", jnum(s->vertical_rate_n_per_m));
    json_object_object_add(o, "isolator_mass_kg", jnum(s->isolator_mass_kg));
    json_object_object_add(o, "isolator_weight_n", jnum(s->isolator_weight_n));
    json_object_object_add(o, "gross_weight_n", jnum(s->gross_weight_n));
    json_object_object_add(o, "isolator_weight_fraction", jnum(s->isolator_weight_fraction));
    json_object *nh = json_object_new_array();
    for (size_t i = 0; i < s->n_notches; i++) json_object_array_add(nh, jnum(s->notch_hz[i]));
    json_object_object_add(o, "notch_frequencies_hz", nh);
    const char *trk[4] = {"tr_at_notch", "bucket_width_fraction", "bucket_lo_hz", "bucket_hi_hz"};
    const double *trv[4] = {s->tr_at_notch, s->bucket_width_fraction, s->bucket_lo_hz, s->bucket_hi_hz};
    for (int w = 0; w < 4; w++) {
        json_object *a = json_object_new_array();
        for (size_t i = 0; i < s->n_notches; i++) json_object_array_add(a, trv[w] ? jnum(trv[w][i]) : NULL);
        json_object_object_add(o, trk[w], a);
    }
    json_object *els = json_object_new_array();
    for (size_t i = 0; i < s->n_elements; i++) {
        const iso_element_result *er = &s->elements[i];
        json_object *e = json_object_new_object();
        json_object_object_add(e, "name", json_object_new_string(er->name));
        json_object_object_add(e, "kind", json_object_new_string(kind_name(er->kind)));
        if (er->kind != ISO_ELEMENT_SPRING) {
            json_object_object_add(e, "bar_mass_kg", jnum(er->mass));
            json_object *n = json_object_new_array();
            for (int k = 0; k < er->n_notches; k++) json_object_array_add(n, jnum(er->notch_hz[k]));
            json_object_object_add(e, "notch_hz", n);
        }
        json_object_array_add(els, e);
    }
    json_object_object_add(o, "elements", els);
    json_object_object_add(o, "modal_method_available", json_object_new_boolean(s->modal_available));
    return o;
}

iso_status iso_report_solution_json(FILE *out, const iso_spec *spec, const iso_solution *s)
{
    if (!out || !s) return ISO_ERR_INVALID;
    json_object *o = solution_json(spec, s);
    if (!o) return ISO_ERR_NOMEM;
    const char *txt = json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED |
                                                            JSON_C_TO_STRING_NOSLASHESCAPE);
    int bad = fputs(txt, out) < 0 || fputc('\n', out) < 0;
    json_object_put(o);
    return bad ? ISO_ERR_IO : ISO_OK;
}

/* Display units of a spec's system. */
typedef struct {
    const char *len, *defl, *force, *mass, *stiff;
    double len_f, defl_f, force_f, mass_f, stiff_f; /* SI value of one display unit */
} disp_units;

static disp_units display_units(const iso_spec *spec)
{
    disp_units u;
    if (spec && iso_spec_units(spec) == ISO_UNITS_IMPERIAL) {
        u = (disp_units){"ft", "in", "lb", "slug", "lb/ft",
                         0.3048, 0.0254, 4.4482216152605, 4.4482216152605 / 0.3048,
                         4.4482216152605 / 0.3048};
    } else {
        u = (disp_units){"m", "mm", "N", "kg", "N/m", 1.0, 0.001, 1.0, 1.0, 1.0};
    }
    return u;
}

static void fmt_eff(char *buf, size_t n, double E, int excited)
{
    if (!excited)
        snprintf(buf, n, "%s", "-");
    else if (isinf(E))
        snprintf(buf, n, "%s", "notch");
    else if (E >= 1000)
        snprintf(buf, n, "%.4g", E);
    else
        snprintf(buf, n, "%.3f", E);
}

iso_status iso_report_solution_text(FILE *out, const iso_spec *spec, const iso_solution *s)
{
    if (!out || !s) return ISO_ERR_INVALID;
    disp_units u = display_units(spec);
    if (spec && iso_spec_name(spec)[0]) fprintf(out, "%s\n\n", iso_spec_name(spec));
    fprintf(out, "Natural frequencies (%zu elastic modes; %zu rigid-body modes at 0 Hz)\n",
            s->n_elastic, s->n_rigid);
    for (size_t r = 0; r < s->n_elastic; r++)
        fprintf(out, "  %2zu  %10.4f Hz  %-5s (%.0f %% of kinetic energy)\n", r + 1,
                s->frequency_hz[r], iso_direction_name(s->dominant[r]),
                100 * s->energy_fraction[r * ISO_NDIR + s->dominant[r]]);
    fprintf(out, "\nEffectivity (unisolated / isolated response at the aircraft cg)\n");
    fprintf(out, "  %-8s %9s", "harmonic", "Hz");
    for (int d = 0; d < ISO_NDIR; d++) fprintf(out, " %9s", iso_direction_name(d));
    fprintf(out, "\n");
    for (size_t h = 0; h < s->n_harmonics; h++) {
        fprintf(out, "  %-8s %9.4f", s->harmonics[h].label, s->harmonics[h].omega / (2 * ISO_PI));
        for (int d = 0; d < ISO_NDIR; d++) {
            char b[32];
            fmt_eff(b, sizeof b, s->effectivity[h][d], s->excited[h][d]);
            fprintf(out, " %9s", b);
        }
        fprintf(out, "\n");
    }
    fprintf(out, "  (- : direction not excited; notch : above effectivity_max)\n\n");
    fprintf(out, "Static deflection      %.5g %s\n", s->static_deflection_m / u.defl_f, u.defl);
    fprintf(out, "Vertical spring rate   %.7g %s\n", s->vertical_rate_n_per_m / u.stiff_f, u.stiff);
    fprintf(out, "Isolator weight        %.6g %s (%.3f %% of gross weight %.6g %s)\n",
            s->isolator_weight_n / u.force_f, u.force, 100 * s->isolator_weight_fraction,
            s->gross_weight_n / u.force_f, u.force);
    fprintf(out, "Notch frequencies     ");
    for (size_t i = 0; i < s->n_notches; i++) fprintf(out, " %.6g Hz", s->notch_hz[i]);
    fprintf(out, "%s\n", s->n_notches ? "" : " none");
    for (size_t i = 0; i < s->n_notches && s->tr_at_notch; i++) {
        fprintf(out, "  notch %.6g Hz: TR %.4g", s->notch_hz[i], s->tr_at_notch[i]);
        if (isfinite(s->bucket_width_fraction[i]))
            fprintf(out, ", bucket at TR 0.1: %.2f %% (%.5g to %.5g Hz)\n",
                    100 * s->bucket_width_fraction[i], s->bucket_lo_hz[i], s->bucket_hi_hz[i]);
        else
            fprintf(out, ", bucket at TR 0.1: edge outside the search range\n");
    }
    return ferror(out) ? ISO_ERR_IO : ISO_OK;
}
