/* iso_tr: transmissibility TR = b / a across one isolator (bench rig or an
 * element of an aircraft model), its notches, buckets and resonances. */
#include "internal.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { TR_NONE = 0, TR_BENCH, TR_ELEMENT };

struct iso_tr {
    char msg[ISO_MSG_MAX];
    int mode;
    iso_bench_def bench;       /* prepared unit (TR_BENCH) */
    const iso_model *model;    /* TR_ELEMENT */
    iso_solver *solver;
    iso_element el;            /* the element as built */
    size_t n;
    double *ga, *gb;           /* rows of a and b over q */
    double *f, *q;             /* complex interleaved load and response */
    int axis;
};

void iso_tr_settings_default(iso_tr_settings *s)
{
    s->tr_level = 0.1;
    s->search_ratio = 1.5;
    s->step_ratio = 1.0005;
    s->rel_tol = 1e-12;
}

iso_status iso_tr_settings_validate(const iso_tr_settings *s, char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0; /* no stale text on success, as the other validators */
    if (!s) {
        iso_fmt(msg, ms, "settings are NULL");
        return ISO_ERR_INVALID;
    }
    if (!(s->tr_level > 0) || !isfinite(s->tr_level)) {
        iso_fmt(msg, ms, "tr_level must be positive (got %g)", s->tr_level);
        return ISO_ERR_INVALID;
    }
    if (!(s->search_ratio > 1) || !isfinite(s->search_ratio)) {
        iso_fmt(msg, ms, "search_ratio must be > 1 (got %g)", s->search_ratio);
        return ISO_ERR_INVALID;
    }
    if (!(s->step_ratio > 1) || !(s->step_ratio < s->search_ratio)) {
        iso_fmt(msg, ms, "step_ratio must be in (1, search_ratio) (got %g)", s->step_ratio);
        return ISO_ERR_INVALID;
    }
    if (!(s->rel_tol > 0) || !(s->rel_tol < 1e-2)) {
        iso_fmt(msg, ms, "rel_tol must be in (0, 1e-2) (got %g)", s->rel_tol);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

iso_tr *iso_tr_create(void) { return calloc(1, sizeof(iso_tr)); }

static void tr_clear(iso_tr *t)
{
    iso_solver_destroy(t->solver);
    free(t->ga);
    free(t->q);
    t->solver = NULL;
    t->ga = t->gb = t->f = t->q = NULL;
    t->mode = TR_NONE;
    t->model = NULL;
}

void iso_tr_destroy(iso_tr *t)
{
    if (!t) return;
    tr_clear(t);
    free(t);
}

const char *iso_tr_message(const iso_tr *t) { return t ? t->msg : ""; }

const iso_element *iso_tr_unit(const iso_tr *t)
{
    if (!t) return NULL;
    return t->mode == TR_BENCH ? &t->bench.unit : t->mode == TR_ELEMENT ? &t->el : NULL;
}

iso_status iso_tr_setup_bench(iso_tr *t, const iso_bench_def *def)
{
    if (!t) return ISO_ERR_INVALID;
    tr_clear(t);
    t->msg[0] = 0;
    if (!def || !(def->input_mass > 0) || !(def->output_mass > 0) || !isfinite(def->input_mass) ||
        !isfinite(def->output_mass)) {
        iso_fmt(t->msg, sizeof t->msg, "bench rig: both masses must be positive and finite");
        return ISO_ERR_INVALID;
    }
    t->bench = *def;
    t->bench.unit.dir[0] = t->bench.unit.dir[1] = 0;
    t->bench.unit.dir[2] = 1;
    iso_status st = iso_element_prepare(&t->bench.unit, 0, t->msg, sizeof t->msg);
    if (st != ISO_OK) return st;
    t->mode = TR_BENCH;
    return ISO_OK;
}

iso_status iso_tr_setup_element(iso_tr *t, const iso_model *m, size_t element, int axis)
{
    if (!t) return ISO_ERR_INVALID;
    tr_clear(t);
    t->msg[0] = 0;
    if (!m || m->n == 0 || element >= m->n_el) {
        iso_fmt(t->msg, sizeof t->msg, "transmissibility needs a built model and a valid element");
        return ISO_ERR_INVALID;
    }
    const iso_element *e = &m->el[element];
    if (axis < 0) {
        axis = 0;
        for (int k = 1; k < 3; k++)
            if (fabs(e->dir[k]) > fabs(e->dir[axis])) axis = k;
    }
    if (axis > 2) {
        iso_fmt(t->msg, sizeof t->msg, "load axis must be x, y or z");
        return ISO_ERR_INVALID;
    }
    size_t n = m->n;
    t->ga = calloc(2 * n, sizeof *t->ga);
    t->q = calloc(4 * n, sizeof *t->q);
    if (!t->ga || !t->q) {
        tr_clear(t);
        iso_fmt(t->msg, sizeof t->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    t->gb = t->ga + n;
    t->f = t->q + 2 * n;
    iso_status st;
    t->solver = iso_solver_create(m, NULL, NULL, &st, t->msg, sizeof t->msg);
    if (!t->solver) {
        tr_clear(t);
        return st;
    }
    /* a = G(P - c_R, e) q_R,  b = G(P - c_F, e) q_F */
    iso_element_rows(e, m->def.upper.cg, m->def.lower.cg, t->ga, t->gb + ISO_BODY_DOF);
    const double *h = m->hub_load + (size_t)axis * n;
    for (size_t i = 0; i < n; i++) t->f[2 * i] = h[i];
    t->model = m;
    t->el = *e;
    t->n = n;
    t->axis = axis;
    t->mode = TR_ELEMENT;
    return ISO_OK;
}

typedef struct {
    double complex v, d;
} dcx;

/* x y, likewise without __muldc3's inf/NaN recovery. */
static double complex cmul(double complex x, double complex y)
{
    return (creal(x) * creal(y) - cimag(x) * cimag(y)) +
           (creal(x) * cimag(y) + cimag(x) * creal(y)) * _Complex_I;
}
static dcx dmul(dcx a, dcx b) { return (dcx){cmul(a.v, b.v), cmul(a.d, b.v) + cmul(a.v, b.d)}; }
/* x / y as x conj(y) / |y|^2: C's complex division (__divdc3) also guards
 * inf and NaN operands, which cost more than the whole rig formula; |y| is a
 * dynamic stiffness here, never near the overflow range. */
static double complex cdiv(double complex x, double complex y)
{
    double yr = creal(y), yi = cimag(y), q = yr * yr + yi * yi;
    return ((creal(x) * yr + cimag(x) * yi) + (cimag(x) * yr - creal(x) * yi) * _Complex_I) / q;
}
static dcx ddiv(dcx a, dcx b)
{
    double complex v = cdiv(a.v, b.v);
    return (dcx){v, cdiv(a.d - cmul(v, b.d), b.v)};
}
static dcx dadd(dcx a, dcx b) { return (dcx){a.v + b.v, a.d + b.d}; }
static dcx dsub(dcx a, dcx b) { return (dcx){a.v - b.v, a.d - b.d}; }
static dcx dre(double v, double d) { return (dcx){v, d}; }

/* Bench rig, input motion a = 1 imposed, local coordinates (a, b, z3):
 *   A(omega) = K_loc(1 + i eta) + i omega C_loc - omega^2 M_loc,  M_loc(b,b) += M2,
 *   [A_bb A_bz; A_zb A_zz] [b; z3] = -[A_ba; A_za],  TR = b,
 * evaluated in dual numbers: each quantity carries its derivative along
 * (dt, dw), so one formula gives TR and, for the optimizer, dTR. */
static dcx tr_dual(const iso_bench_def *b, const iso_element *u, double w, const dparb *dt, double dw)
{
    const double complex J = _Complex_I;
    dcx W2 = dre(w * w, 2 * w * dw);
    dcx kc = {u->k * (1 + J * u->eta) + J * w * u->c,
              dt->dk * (1 + J * u->eta) + J * u->k * dt->deta + J * (dw * u->c + w * dt->dc)};
    double Mb = u->kind == ISO_ELEMENT_SPRING ? 0 : u->mass, rho = u->rho, j = u->j;
    dcx m_ba = dre(Mb * (rho * (1 - rho) - j), dt->dM * (rho * (1 - rho) - j) + Mb * ((1 - 2 * rho) * dt->drho - dt->dj));
    dcx m_bb = dre(b->output_mass + Mb * (rho * rho + j), dt->dM * (rho * rho + j) + Mb * (2 * rho * dt->drho + dt->dj));
    dcx A_ba = dsub(dre(0, 0), dadd(kc, dmul(W2, m_ba)));
    dcx A_bb = dsub(kc, dmul(W2, m_bb));
    if (u->kind != ISO_ELEMENT_DUAL_BAR) return ddiv(dsub(dre(0, 0), A_ba), A_bb);
    double lam = u->lambda, M3 = u->m3;
    dcx t1 = dre(M3 * lam * (1 - lam), dt->dm3 * lam * (1 - lam) + M3 * (1 - 2 * lam) * dt->dlam);
    dcx t2 = dre(M3 * lam * lam, dt->dm3 * lam * lam + M3 * 2 * lam * dt->dlam);
    A_ba = dsub(A_ba, dmul(W2, t1));
    A_bb = dsub(A_bb, dmul(W2, t2));
    dcx A_bz = dsub(dre(0, 0), dmul(W2, dre(M3 * lam, dt->dm3 * lam + M3 * dt->dlam)));
    dcx A_za = dsub(dre(0, 0), dmul(W2, dre(M3 * (1 - lam), dt->dm3 * (1 - lam) - M3 * dt->dlam)));
    dcx k3c = {u->k3 * (1 + J * u->eta3) + J * w * u->c3,
               dt->dk3 * (1 + J * u->eta3) + J * u->k3 * dt->deta3 + J * (dw * u->c3 + w * dt->dc3)};
    dcx A_zz = dsub(k3c, dmul(W2, dre(M3, dt->dm3)));
    dcx num = dadd(dsub(dre(0, 0), dmul(A_ba, A_zz)), dmul(A_bz, A_za));
    dcx den = dsub(dmul(A_bb, A_zz), dmul(A_bz, A_bz));
    return ddiv(num, den);
}

void iso_bench_tr_dual(const iso_bench_def *b, const iso_element *u, double w, const dparb *dt,
                       double dw, double out[4])
{
    dcx r = tr_dual(b, u, w, dt, dw);
    out[0] = creal(r.v);
    out[1] = cimag(r.v);
    out[2] = creal(r.d);
    out[3] = cimag(r.d);
}

/* The same formula as tr_dual, values only: the TR sweep and the bucket-edge
 * marching are frequency loops, and the dual numbers would double their
 * cost. tests/test_bench.c checks that the two agree. */
static double complex bench_tr(const iso_bench_def *d, double w)
{
    const iso_element *e = &d->unit;
    const double complex J = _Complex_I;
    double w2 = w * w;
    double complex k = e->k * (1 + J * e->eta) + J * w * e->c;
    double Mb = e->kind == ISO_ELEMENT_SPRING ? 0 : e->mass, rho = e->rho, j = e->j;
    double m_ba = Mb * (rho * (1 - rho) - j), m_bb = d->output_mass + Mb * (rho * rho + j);
    double complex A_ba = -k - w2 * m_ba, A_bb = k - w2 * m_bb;
    if (e->kind != ISO_ELEMENT_DUAL_BAR) return cdiv(-A_ba, A_bb);
    /* M3 moves (1 - lambda) a + lambda b + z3. */
    double lam = e->lambda, M3 = e->m3;
    double complex k3 = e->k3 * (1 + J * e->eta3) + J * w * e->c3;
    A_ba -= w2 * M3 * lam * (1 - lam);
    A_bb -= w2 * M3 * lam * lam;
    double A_bz = -w2 * M3 * lam, A_za = -w2 * M3 * (1 - lam);
    double complex A_zz = k3 - w2 * M3;
    /* Cramer: b = (-A_ba A_zz + A_bz A_za) / (A_bb A_zz - A_bz^2) (A_zb = A_bz). */
    return cdiv(-cmul(A_ba, A_zz) + A_bz * A_za, cmul(A_bb, A_zz) - A_bz * A_bz);
}

iso_status iso_tr_eval(iso_tr *t, double w, double out[2])
{
    if (!t || !out || !(w > 0) || !isfinite(w)) {
        if (t) iso_fmt(t->msg, sizeof t->msg, "transmissibility needs omega > 0");
        return ISO_ERR_INVALID;
    }
    if (t->mode == TR_BENCH) {
        double complex tr = bench_tr(&t->bench, w);
        out[0] = creal(tr);
        out[1] = cimag(tr);
        return ISO_OK;
    }
    if (t->mode != TR_ELEMENT) {
        iso_fmt(t->msg, sizeof t->msg, "transmissibility is not set up");
        return ISO_ERR_INVALID;
    }
    iso_status st = iso_solver_response(t->solver, ISO_METHOD_DIRECT, w, t->f, t->q);
    if (st != ISO_OK) {
        iso_fmt(t->msg, sizeof t->msg, "%s", iso_solver_message(t->solver));
        return st;
    }
    double ar = 0, ai = 0, br = 0, bi = 0;
    for (size_t i = 0; i < t->n; i++) {
        ar += t->ga[i] * t->q[2 * i];
        ai += t->ga[i] * t->q[2 * i + 1];
        br += t->gb[i] * t->q[2 * i];
        bi += t->gb[i] * t->q[2 * i + 1];
    }
    double complex tr = (br + I * bi) / (ar + I * ai);
    out[0] = creal(tr);
    out[1] = cimag(tr);
    return ISO_OK;
}

iso_status iso_tr_sweep(iso_tr *t, size_t n, const double *w, double *out)
{
    if (!t || (n && (!w || !out))) return ISO_ERR_INVALID;
    for (size_t k = 0; k < n; k++) {
        iso_status st = iso_tr_eval(t, w[k], out + 2 * k);
        if (st != ISO_OK) return st;
    }
    return ISO_OK;
}

static double tr_abs(iso_tr *t, double w, iso_status *st)
{
    double v[2];
    *st = iso_tr_eval(t, w, v);
    return hypot(v[0], v[1]);
}

/* First crossing of |TR| = level marching from w0 by ratio r (r < 1 goes
 * down) up to the limit, then bisection. NAN if none before the limit. */
static double find_edge(iso_tr *t, double w0, double r, double limit, const iso_tr_settings *s,
                        iso_status *st)
{
    double inside = w0, w = w0;
    *st = ISO_OK;
    for (;;) {
        double next = w * r;
        if ((r > 1 && next > limit) || (r < 1 && next < limit)) {
            next = limit;
            if (next == w) return NAN;
        }
        double v = tr_abs(t, next, st);
        if (*st != ISO_OK) return NAN;
        if (v >= s->tr_level) {
            double lo = inside, hi = next;
            while (fabs(hi - lo) > s->rel_tol * fabs(hi)) {
                double mid = 0.5 * (lo + hi);
                double vm = tr_abs(t, mid, st);
                if (*st != ISO_OK) return NAN;
                if (vm >= s->tr_level) hi = mid;
                else lo = mid;
            }
            return 0.5 * (lo + hi);
        }
        inside = next;
        w = next;
        if (w == limit) return NAN;
    }
}

iso_status iso_tr_analyze(iso_tr *t, const iso_tr_settings *settings, iso_tr_result *out)
{
    if (!t || !out) return ISO_ERR_INVALID;
    memset(out, 0, sizeof *out);
    iso_tr_settings s;
    if (settings) s = *settings;
    else iso_tr_settings_default(&s);
    if (iso_tr_settings_validate(&s, t->msg, sizeof t->msg) != ISO_OK) return ISO_ERR_INVALID;
    if (t->mode == TR_NONE) {
        iso_fmt(t->msg, sizeof t->msg, "transmissibility is not set up");
        return ISO_ERR_INVALID;
    }
    const iso_element *e = t->mode == TR_BENCH ? &t->bench.unit : &t->el;
    double wn[2];
    int nn = iso_element_notches(e, wn);
    /* On a rig the input motion is held. With M3 at the input pivot
     * (lambda = 0) its coupling A_bz = -w^2 M3 lambda vanishes, and the
     * absorber's root p = K3/M3 of the notch quadratic is also a root of the
     * denominator A_bb A_zz - A_bz^2: TR = -A_ba/A_bb has no zero there. In
     * an aircraft the same absorber pins the upper attachment, so the
     * element's notch list keeps it. */
    if (t->mode == TR_BENCH && e->kind == ISO_ELEMENT_DUAL_BAR && e->lambda == 0 && nn > 0) {
        double wp = sqrt(e->k3 / e->m3);
        int drop = nn == 2 && fabs(wn[0] - wp) < fabs(wn[1] - wp) ? 0 : nn - 1;
        if (fabs(wn[drop] - wp) <= 1e-9 * wp) {
            if (drop == 0) wn[0] = wn[1];
            nn--;
        }
    }
    out->n_notches = nn;
    const double hz = 1.0 / ISO_HZ;
    iso_status st;
    for (int k = 0; k < nn; k++) {
        out->notch_hz[k] = wn[k] * hz;
        double v = tr_abs(t, wn[k], &st);
        if (st != ISO_OK) return st;
        out->tr_at_notch[k] = v;
        out->bucket_lo_hz[k] = out->bucket_hi_hz[k] = NAN;
        if (v >= s.tr_level) {
            out->bucket_width_fraction[k] = 0; /* damping fills the notch above the level */
            continue;
        }
        double lo_lim = wn[k] / s.search_ratio, hi_lim = wn[k] * s.search_ratio;
        if (k > 0) lo_lim = fmax(lo_lim, sqrt(wn[k - 1] * wn[k]));
        if (k + 1 < nn) hi_lim = fmin(hi_lim, sqrt(wn[k] * wn[k + 1]));
        double lo = find_edge(t, wn[k], 1.0 / s.step_ratio, lo_lim, &s, &st);
        if (st != ISO_OK) return st;
        double hi = find_edge(t, wn[k], s.step_ratio, hi_lim, &s, &st);
        if (st != ISO_OK) return st;
        out->bucket_lo_hz[k] = lo * hz;
        out->bucket_hi_hz[k] = hi * hz;
        out->bucket_width_fraction[k] = (hi - lo) / wn[k]; /* NAN if an edge is missing */
    }
    /* Resonances. */
    if (t->mode == TR_BENCH) {
        /* Input held: the (b, z3) subsystem, undamped: det(K_sub - s M_sub) = 0. */
        const iso_bench_def *d = &t->bench;
        double Mb = e->kind == ISO_ELEMENT_SPRING ? 0 : e->mass;
        double m11 = d->output_mass + Mb * (e->rho * e->rho + e->j);
        double roots[2];
        int nr = 0;
        if (e->kind != ISO_ELEMENT_DUAL_BAR) {
            roots[nr++] = e->k / m11;
        } else {
            double lam = e->lambda;
            m11 += e->m3 * lam * lam;
            double m12 = e->m3 * lam, m22 = e->m3;
            double a = m11 * m22 - m12 * m12, b = -(e->k * m22 + e->k3 * m11), c = e->k * e->k3;
            double disc = sqrt(fmax(b * b - 4 * a * c, 0));
            double q = -0.5 * (b - disc); /* b < 0 */
            roots[nr++] = c / q;
            roots[nr++] = q / a;
        }
        for (int k = 0; k < nr; k++) {
            double w = sqrt(roots[k]);
            out->resonance_hz[out->n_resonances] = w * hz;
            double v = tr_abs(t, w, &st);
            out->tr_at_resonance[out->n_resonances++] =
                (st == ISO_OK && isfinite(v) && v < 1e12) ? v : NAN;
        }
    } else {
        size_t n = iso_solver_n_modes(t->solver), nr = iso_solver_n_rigid(t->solver);
        for (size_t r = nr; r < n && out->n_resonances < ISO_TR_MAX_RES; r++) {
            double w = sqrt(fmax(iso_solver_eigenvalue(t->solver, r), 0));
            out->resonance_hz[out->n_resonances] = w * hz;
            /* Just off the eigenvalue: exactly on it an undamped A(omega) is singular. */
            double v = tr_abs(t, w * (1 + 1e-9), &st);
            out->tr_at_resonance[out->n_resonances++] = (st == ISO_OK && isfinite(v)) ? v : NAN;
        }
    }
    return ISO_OK;
}
