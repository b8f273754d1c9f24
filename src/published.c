/* iso_published_evaluate: compute a figure a spec states about itself. */
#include "internal.h"

#include <math.h>
#include <string.h>

/* iso_element_find's convention (exact, then prefix; "" = the first bar). */
static long find_element(const iso_model *m, const char *name)
{
    return iso_element_find(iso_model_element(m, 0), iso_model_n_elements(m), name);
}

iso_status iso_published_evaluate(const iso_spec *spec, const iso_model *model,
                                  const iso_published *p, double *observed, int *pass, char *msg,
                                  size_t ms)
{
    if (!spec || !p || !observed || !pass) return ISO_ERR_INVALID;
    *observed = NAN;
    *pass = 0;
    const iso_bench_def *bench = iso_spec_bench(spec);
    if (!bench && !model) {
        iso_fmt(msg, ms, "an aircraft spec's figures need its built model");
        return ISO_ERR_INVALID;
    }
    iso_status st = ISO_OK;
    if (!strcmp(p->figure, "effectivity")) {
        if (bench) {
            iso_fmt(msg, ms, "effectivity is a figure of an aircraft spec, not of a bench rig");
            return ISO_ERR_INVALID;
        }
        iso_solver *sv = iso_solver_create(model, NULL, &iso_spec_case(spec)->excitation, &st,
                                           msg, ms);
        if (!sv) return st;
        double E[ISO_NDIR];
        int ex[ISO_NDIR];
        st = iso_solver_effectivity(sv, ISO_METHOD_DIRECT, p->at_omega, E, ex);
        if (st != ISO_OK) iso_fmt(msg, ms, "%s", iso_solver_message(sv));
        else if (!ex[p->direction]) {
            /* Not excited: there is no effectivity to compare (it read
             * "computed 0 DIFFERS", as if the isolation were nil). */
            iso_fmt(msg, ms, "direction %s is not excited by the spec's excitation: it has no effectivity",
                    iso_direction_name(p->direction));
            st = ISO_ERR_INVALID;
        } else
            *observed = E[p->direction];
        iso_solver_destroy(sv);
    } else {
        iso_tr *tr = iso_tr_create();
        if (!tr) return ISO_ERR_NOMEM;
        if (bench)
            st = iso_tr_setup_bench(tr, bench);
        else {
            long el = find_element(model, p->element);
            if (el < 0) {
                iso_fmt(msg, ms, "published figure (line %d): no element named \"%s\"", p->line,
                        p->element[0] ? p->element : "(first bar)");
                iso_tr_destroy(tr);
                return ISO_ERR_INVALID;
            }
            st = iso_tr_setup_element(tr, model, (size_t)el, -1);
        }
        if (st == ISO_OK) {
            if (!strcmp(p->figure, "tr_at")) {
                double v[2];
                st = iso_tr_eval(tr, p->at_omega, v);
                if (st == ISO_OK) *observed = hypot(v[0], v[1]);
            } else {
                iso_tr_result r;
                st = iso_tr_analyze(tr, NULL, &r);
                if (st == ISO_OK) {
                    if (p->notch > r.n_notches) {
                        iso_fmt(msg, ms, "published figure (line %d): notch %d does not exist "
                                "(%d notches)", p->line, p->notch, r.n_notches);
                        st = ISO_ERR_INVALID;
                    } else if (!strcmp(p->figure, "tr_at_notch"))
                        *observed = r.tr_at_notch[p->notch - 1];
                    else if (isnan(r.bucket_width_fraction[p->notch - 1])) {
                        /* A bucket wider than the search: the figure is not a number. */
                        iso_fmt(msg, ms, "published figure (line %d): the bucket of notch %d (%.6g Hz) "
                                "reaches past the search range (notch / %g to notch x %g) at TR %g",
                                p->line, p->notch, r.notch_hz[p->notch - 1], 1.5, 1.5, 0.1);
                        st = ISO_ERR_INVALID;
                    } else
                        *observed = r.bucket_width_fraction[p->notch - 1];
                }
            }
        }
        if (st != ISO_OK && msg && !msg[0]) iso_fmt(msg, ms, "%s", iso_tr_message(tr));
        iso_tr_destroy(tr);
    }
    if (st != ISO_OK) return st;
    double v = *observed;
    /* Infinite is a real answer (the effectivity at an exact notch, TR at an
     * undamped resonance) and reports print it as "unbounded"; NaN is none. */
    if (isnan(v)) {
        iso_fmt(msg, ms, "published figure (line %d): %s is not defined for this design", p->line,
                p->figure);
        return ISO_ERR_INVALID;
    }
    switch (p->kind) {
    case ISO_PUB_VALUE: *pass = fabs(v - p->value) <= p->tolerance; break;
    case ISO_PUB_MIN: *pass = v >= p->value; break;
    case ISO_PUB_MAX: *pass = v <= p->value; break;
    }
    return ISO_OK;
}
