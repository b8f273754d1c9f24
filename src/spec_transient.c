/* The spec's `transient:` section: the inputs of `isotune transient` and
 * the isolators' allowed travel (docs/spec.md, "transient"). */
#include "spec_internal.h"

#include <math.h>
#include <string.h>

static const spec_key transient_keys[] = {
    {"input", 0, "sin2 or ramp"},
    {"duration", 0, "the input's duration T (a time, s)"},
    {"load_factor", 0, "the load factor n in g (a number, any sign)"},
    {"dofs", 0, "all or z,pitch"},
    {"method", 0, "auto, modal or newmark"},
    {"steps_per_period", 0, "steps per shortest period, >= 2"},
    {"eta_frequency", 0, "the frequency at which a loss factor eta becomes viscous damping (a frequency)"},
    {"allowed_travel", 0, "each isolator's allowed travel (a length)"},
};

void spec_parse_transient(spec_ctx *c, ynode *t)
{
    iso_spec_transient *tr = &c->sp->transient;
    spec_keys T = SPEC_KEYS(transient_keys);
    spec_need_map(c, t, "transient inputs {input, duration, load_factor, dofs, allowed_travel}");
    memset(tr, 0, sizeof *tr);
    tr->present = 1;
    ynode *v;
    if ((v = spec_get(c, t, T, "input"))) {
        size_t o = spec_path_push(c, "input");
        const char *s = spec_scalar(c, v, "sin2 or ramp");
        if (!strcmp(s, "sin2")) tr->input = ISO_TRANSIENT_SIN2;
        else if (!strcmp(s, "ramp")) tr->input = ISO_TRANSIENT_RAMP;
        else SPEC_FAIL(c, v, "expected sin2 or ramp, got \"%s\"", s);
        tr->input_given = 1;
        spec_path_pop(c, o);
    }
    if ((v = spec_get(c, t, T, "duration"))) {
        SPEC_WITH_KEY(c, "duration", tr->duration_s = spec_positive(c, v, (iso_dimension){0, 0, 1}));
        char eb[96];
        if (!(tr->duration_s <= 1e6))
            SPEC_FAILK(c, v, "duration", "must be at most 1e6 s (got %s)",
                       spec_echo_qty(c, v, (iso_dimension){0, 0, 1}, eb, sizeof eb));
        tr->duration_given = 1;
    }
    if ((v = spec_get(c, t, T, "load_factor"))) {
        SPEC_WITH_KEY(c, "load_factor", tr->load_factor_g = spec_quantity(c, v, SPEC_D_NONE));
        if (!isfinite(tr->load_factor_g))
            SPEC_FAILK(c, v, "load_factor", "must be finite");
        if (tr->load_factor_g == 0)
            SPEC_FAILK(c, v, "load_factor", "must not be 0 (a load factor in g, any sign: 3 for a pull-up, -0.5 "
                       "for a push-over)");
        tr->load_given = 1;
    }
    if ((v = spec_get(c, t, T, "dofs"))) {
        size_t o = spec_path_push(c, "dofs");
        const char *s = spec_scalar(c, v, "all or z,pitch");
        if (!strcmp(s, "all")) tr->dofs = ISO_TRANSIENT_DOF_ALL;
        else if (!strcmp(s, "z,pitch")) tr->dofs = ISO_TRANSIENT_DOF_Z_PITCH;
        else SPEC_FAIL(c, v, "expected all or z,pitch, got \"%s\"", s);
        tr->dofs_given = 1;
        spec_path_pop(c, o);
    }
    if ((v = spec_get(c, t, T, "method"))) {
        size_t o = spec_path_push(c, "method");
        const char *s = spec_scalar(c, v, "auto, modal or newmark");
        if (!strcmp(s, "auto")) tr->method = ISO_TRANSIENT_AUTO;
        else if (!strcmp(s, "modal")) tr->method = ISO_TRANSIENT_MODAL;
        else if (!strcmp(s, "newmark")) tr->method = ISO_TRANSIENT_NEWMARK;
        else SPEC_FAIL(c, v, "expected auto, modal or newmark, got \"%s\"", s);
        tr->method_given = 1;
        spec_path_pop(c, o);
    }
    if ((v = spec_get(c, t, T, "steps_per_period"))) {
        SPEC_WITH_KEY(c, "steps_per_period", tr->steps_per_period = spec_quantity(c, v, SPEC_D_NONE));
        /* iso_transient_settings_validate's range, here at the key (the
         * run refused it later without a location) */
        if (!(tr->steps_per_period >= 2 && tr->steps_per_period <= 1e6))
            SPEC_FAILK(c, v, "steps_per_period", "must be 2 to 1e6 (got %s)", v->str);
        tr->steps_given = 1;
    }
    if ((v = spec_get(c, t, T, "eta_frequency")))
    {
        SPEC_WITH_KEY(c, "eta_frequency", tr->eta_omega = spec_rev_frequency(c, v, ISO_HZ, NULL, 0));
        if (!(tr->eta_omega > 0) || !isfinite(tr->eta_omega))
            SPEC_FAILK(c, v, "eta_frequency", "must be a positive frequency (got %s)", v->str);
    }
    if ((v = spec_get(c, t, T, "allowed_travel")))
        SPEC_WITH_KEY(c, "allowed_travel", tr->allowed_travel_m = spec_positive(c, v, SPEC_D_LEN));
    spec_finish(c, t, T);
}

const iso_spec_transient *iso_spec_transient_section(const iso_spec *spec)
{
    return spec ? &spec->transient : NULL;
}
