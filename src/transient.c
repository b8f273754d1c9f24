/* iso_transient: the response of the free two-body system to a vertical hub
 * load pulse (sin^2) or ramp, by exact modal superposition or by Newmark's
 * average-acceleration scheme (docs/transient.md). */
#include "internal.h"
#include "lapack.h"
#include "transient_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Cholesky factorisation and solve (LAPACK), for the Newmark matrix. */
void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda,
             double *b, const int *ldb, int *info);

void iso_transient_settings_default(iso_transient_settings *s)
{
    memset(s, 0, sizeof *s);
    s->input = ISO_TRANSIENT_SIN2;
    s->duration_s = 0.6;
    s->load_factor_g = 1.0;
    s->sim_time_s = 0;
    s->free_min_s = 0.5;
    s->free_periods = 5;
    s->steps_per_period = 20;
    s->dofs = ISO_TRANSIENT_DOF_ALL;
    s->method = ISO_TRANSIENT_AUTO;
    s->eta_omega = 0;
    s->rigid_mode_tol = 1e-9;
    s->strain_tol = 1e-4;
    s->min_mode_ratio = 1e-12;
    s->proportional_tol = 1e-9;
    s->vertical_tol = 1e-9;
    s->max_steps = 10000000;
    s->histories = 1;
    s->refine_peaks = 1;
    s->peak_tol_s = 1e-9;
    s->resonance_tol = 1e-3;
    s->tie_rel_tol = 1e-9;
    s->peak_window = 0;
    s->travel_free_eig_tol = 1e-10;
    s->travel_free_load_tol = 1e-8;
    s->plane_check_tol = 0.01;
}

iso_status iso_transient_settings_validate(const iso_transient_settings *s, char *msg, size_t ms)
{
    if (msg && ms) msg[0] = 0; /* no stale text on success, as the other validators */
    if (!s) {
        iso_fmt(msg, ms, "transient settings are NULL");
        return ISO_ERR_INVALID;
    }
    if (s->input != ISO_TRANSIENT_SIN2 && s->input != ISO_TRANSIENT_RAMP) {
        iso_fmt(msg, ms, "transient input %d is neither SIN2 nor RAMP", (int)s->input);
        return ISO_ERR_INVALID;
    }
    if (s->dofs != ISO_TRANSIENT_DOF_ALL && s->dofs != ISO_TRANSIENT_DOF_Z_PITCH) {
        iso_fmt(msg, ms, "transient dofs %d is neither ALL nor Z_PITCH", (int)s->dofs);
        return ISO_ERR_INVALID;
    }
    if (s->method != ISO_TRANSIENT_AUTO && s->method != ISO_TRANSIENT_MODAL &&
        s->method != ISO_TRANSIENT_NEWMARK) {
        iso_fmt(msg, ms, "transient method %d is not AUTO, MODAL or NEWMARK", (int)s->method);
        return ISO_ERR_INVALID;
    }
    struct {
        const char *name;
        double v, lo, hi;
        int lo_open;
    } f[] = {
        {"duration_s", s->duration_s, 0, 1e6, 1},
        {"free_min_s", s->free_min_s, 0, 1e6, 0},
        {"free_periods", s->free_periods, 0, 1e6, 0},
        {"steps_per_period", s->steps_per_period, 2, 1e6, 0},
        {"fixed_dt_s", s->fixed_dt_s, 0, 1e6, 0},
        {"eta_omega", s->eta_omega, 0, ISO_OMEGA_MAX, 0},
        {"rigid_mode_tol", s->rigid_mode_tol, 0, 1e-2, 1},
        {"strain_tol", s->strain_tol, 0, 1 - 1e-16, 1},
        {"min_mode_ratio", s->min_mode_ratio, 0, 1e-2, 1},
        {"proportional_tol", s->proportional_tol, 0, 1, 1},
        {"vertical_tol", s->vertical_tol, 0, 1, 0},
        {"peak_tol_s", s->peak_tol_s, 0, 1, 1},
        {"resonance_tol", s->resonance_tol, 0, 1, 0},
        {"tie_rel_tol", s->tie_rel_tol, 0, 1, 0},
        {"peak_window", s->peak_window, 0, 1, 0},
        {"travel_free_eig_tol", s->travel_free_eig_tol, 0, 1 - 1e-16, 1},
        {"travel_free_load_tol", s->travel_free_load_tol, 0, 1, 0},
        {"plane_check_tol", s->plane_check_tol, 0, 1, 0},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
        int ok = isfinite(f[i].v) || (f[i].hi == INFINITY && f[i].v == INFINITY);
        ok = ok && (f[i].lo_open ? f[i].v > f[i].lo : f[i].v >= f[i].lo) && f[i].v <= f[i].hi;
        if (!ok) {
            iso_fmt(msg, ms, "transient setting %s = %g is out of range %s%g, %g]", f[i].name,
                    f[i].v, f[i].lo_open ? "(" : "[", f[i].lo, f[i].hi);
            return ISO_ERR_INVALID;
        }
    }
    if (!isfinite(s->load_factor_g)) {
        iso_fmt(msg, ms, "transient setting load_factor_g = %g must be finite", s->load_factor_g);
        return ISO_ERR_INVALID;
    }
    if (!(s->sim_time_s == 0 || (isfinite(s->sim_time_s) && s->sim_time_s > s->duration_s))) {
        iso_fmt(msg, ms,
                "transient setting sim_time_s = %g must be 0 (the rule) or longer than "
                "duration_s = %g",
                s->sim_time_s, s->duration_s);
        return ISO_ERR_INVALID;
    }
    /* At most 1e9 samples: the histories (n_elements + 6 arrays of them)
     * must not wrap size_t (max_steps = SIZE_MAX let them, at 2^61). */
    if (s->max_steps < 2 || s->max_steps > 1000000000) {
        iso_fmt(msg, ms, "transient setting max_steps = %zu must be 2 to 1e9", s->max_steps);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

/* ------------------------------------------------------------------------ */
/* One mode in closed form                                                   */
/*                                                                          */
/*   eta'' + c eta' + omega^2 eta = p g(t),   eta(0) = eta'(0) = 0,          */
/* a = c / 2, w^2 = omega^2 - a^2. On 0 <= t <= T the solution is a          */
/* particular solution P(t) plus the free vibration that cancels P(0), P'(0); */
/* after T it is the free vibration from the state at T about the held       */
/* value (0 for sin^2, p / omega^2 for the ramp).                            */

typedef struct {
    double om, c, a, w2, wq; /* wq = sqrt|w2| */
    double p;                /* modal force at the peak load */
    int rigid;
    double xT, vT, held;     /* state at t = T, and the held value after it */
    /* Time stepping: the exact transition of the free vibration over dt,
     * [x; v]_{k+1} = A [x; v]_k, and the particular solution's constants. */
    double A11, A12, A21, A22;
    double zr, zi, p0, al, be;
    int direct;              /* near the resonance W = omega: evaluate directly */
    double hx, hv;           /* the free vibration carried by the recurrence */
} tr_mode;

/* Free vibration from (x0, v0) after time s:
 *   x = e^{-a s} [x0 C + (v0 + a x0) S],  v = e^{-a s} [v0 C - (a v0 + omega^2 x0) S]
 * with C = cos(w s), S = sin(w s)/w (under-damped), cosh/sinh (over-damped),
 * 1 and s (critical). The over-damped exponentials are combined before they
 * can overflow. */
static void free_vib(const tr_mode *m, double x0, double v0, double s, double *x, double *v)
{
    if (m->rigid) {
        *x = x0 + v0 * s;
        *v = v0;
        return;
    }
    double C, S;
    if (m->w2 > 0) {
        double E = m->a > 0 ? exp(-m->a * s) : 1.0;
        C = E * cos(m->wq * s);
        S = E * sin(m->wq * s) / m->wq;
    } else if (m->w2 < 0) {
        /* wq - a = -omega^2 / (a + wq): without the cancellation of a - wq
         * when a >> omega (a strongly over-damped mode). */
        double e1 = exp(-m->om * m->om / (m->a + m->wq) * s), e2 = exp(-(m->wq + m->a) * s);
        C = 0.5 * (e1 + e2);
        S = 0.5 * (e1 - e2) / m->wq;
    } else {
        double E = exp(-m->a * s);
        C = E;
        S = E * s;
    }
    *x = x0 * C + (v0 + m->a * x0) * S;
    *v = v0 * C - (m->a * v0 + m->om * m->om * x0) * S;
}

/* sin(x)/x, without the 0/0. */
static double sinc(double x) { return fabs(x) < 1e-4 ? 1.0 - x * x / 6.0 : sin(x) / x; }

/* The state while the input acts, 0 <= t <= T. */
static void pulse_state(const tr_mode *m, iso_transient_input in, double T, double t, double *x,
                        double *v)
{
    double p = m->p;
    if (in == ISO_TRANSIENT_RAMP) {
        /* g = t/T. Rigid: eta = p t^3 / (6T). Elastic: P = alpha t + beta with
         * alpha = p / (T omega^2), beta = -c alpha / omega^2. */
        if (m->rigid) {
            *x = p * t * t * t / (6 * T);
            *v = p * t * t / (2 * T);
            return;
        }
        double w2 = m->om * m->om, al = p / (T * w2), be = -m->c * al / w2, hx, hv;
        free_vib(m, -be, -al, t, &hx, &hv);
        *x = al * t + be + hx;
        *v = al + hv;
        return;
    }
    /* g = sin^2(pi t / T) = (1 - cos(W t)) / 2, W = 2 pi / T. */
    double W = 2 * ISO_PI / T;
    if (m->rigid) {
        /* eta = p t^2 / 4 + p (cos(W t) - 1) / (2 W^2) */
        *x = p * t * t / 4 + p * (cos(W * t) - 1) / (2 * W * W);
        *v = p * t / 2 - p * sin(W * t) / (2 * W);
        return;
    }
    double om = m->om;
    if (m->c == 0) {
        /* eta = p (1 - cos(omega t)) / (2 omega^2) - (p/2) Q,
         * Q = (cos(W t) - cos(omega t)) / (omega^2 - W^2)
         *   = 2 sin(sigma t/2) sin(delta t/2) / (sigma delta), sigma = omega + W,
         * delta = omega - W: finite and well conditioned on the resonance
         * omega = W (Q -> t sin(omega t) / (2 omega)). */
        double sg = om + W, dl = om - W;
        double sc = t * sinc(0.5 * dl * t); /* 2 sin(delta t / 2) / delta */
        double Q = sin(0.5 * sg * t) * sc / sg;
        double Qd = 0.5 * cos(0.5 * sg * t) * sc + sin(0.5 * sg * t) * cos(0.5 * dl * t) / sg;
        *x = p * (1 - cos(om * t)) / (2 * om * om) - 0.5 * p * Q;
        *v = p * sin(om * t) / (2 * om) - 0.5 * p * Qd;
        return;
    }
    /* P = p / (2 omega^2) + Re(Z e^{i W t}), Z = -(p/2) / (omega^2 - W^2 + i c W).
     * Rounding: about 1e-16 / max(|1 - (W/omega)^2|, c W / omega^2) relative. */
    double dr = om * om - W * W, di = m->c * W, dd = dr * dr + di * di;
    double zr = -0.5 * p * dr / dd, zi = 0.5 * p * di / dd;
    double cs = cos(W * t), sn = sin(W * t), p0 = p / (2 * om * om), hx, hv;
    free_vib(m, -(p0 + zr), W * zi, t, &hx, &hv);
    *x = p0 + zr * cs - zi * sn + hx;
    *v = -W * (zr * sn + zi * cs) + hv;
}

static void mode_setup(tr_mode *m, iso_transient_input in, double T, double om, double c,
                       double p, int rigid)
{
    m->rigid = rigid || !(om > 0);
    m->om = m->rigid ? 0 : om;
    m->c = m->rigid ? 0 : c;
    m->a = 0.5 * m->c;
    m->w2 = m->om * m->om - m->a * m->a;
    m->wq = sqrt(fabs(m->w2));
    m->p = p;
    pulse_state(m, in, T, T, &m->xT, &m->vT);
    m->held = (in == ISO_TRANSIENT_RAMP && !m->rigid) ? p / (m->om * m->om) : 0;
}

/* The recurrence's constants for step dt: the free-vibration transition
 *   A = [C + a S, S; -omega^2 S, C - a S]  (C, S as in free_vib, with e^{-a dt}),
 * and the particular solutions of the pulse (pulse_state). A mode whose
 * |omega^2 - W^2 + i c W| < resonance_tol omega^2 is evaluated directly each
 * step, because P + h cancels there. */
static void mode_stepper(tr_mode *m, iso_transient_input in, double T, double dt,
                         double resonance_tol)
{
    double x, v;
    free_vib(m, 1, 0, dt, &x, &v);
    m->A11 = x;
    m->A21 = v;
    free_vib(m, 0, 1, dt, &x, &v);
    m->A12 = x;
    m->A22 = v;
    m->direct = 0;
    m->zr = m->zi = m->p0 = m->al = m->be = 0;
    if (m->rigid) return;
    double w2 = m->om * m->om;
    if (in == ISO_TRANSIENT_RAMP) {
        m->al = m->p / (T * w2);
        m->be = -m->c * m->al / w2;
        m->hx = -m->be;
        m->hv = -m->al;
        return;
    }
    double W = 2 * ISO_PI / T, dr = w2 - W * W, di = m->c * W, dd = dr * dr + di * di;
    if (sqrt(dd) < resonance_tol * w2) {
        m->direct = 1;
        return;
    }
    m->zr = -0.5 * m->p * dr / dd;
    m->zi = 0.5 * m->p * di / dd;
    m->p0 = m->p / (2 * w2);
    m->hx = -(m->p0 + m->zr);
    m->hv = W * m->zi;
}

/* eta(t), eta'(t) of mode m for any t >= 0. */
static void mode_state(const tr_mode *m, iso_transient_input in, double T, double t, double *x,
                       double *v)
{
    if (t <= T) {
        pulse_state(m, in, T, t, x, v);
        return;
    }
    double s = t - T;
    if (m->rigid) {
        /* sin^2: coasting; ramp: the held load keeps accelerating the aircraft. */
        double acc = in == ISO_TRANSIENT_RAMP ? m->p : 0;
        *x = m->xT + m->vT * s + 0.5 * acc * s * s;
        *v = m->vT + acc * s;
        return;
    }
    free_vib(m, m->xT - m->held, m->vT, s, x, v);
    *x += m->held;
}

void iso_transient_mode_eval(iso_transient_input input, double T, double omega, double c,
                             double p, double t, double *eta, double *eta_dot)
{
    tr_mode m;
    mode_setup(&m, input, T, omega, c, p, !(omega > 0));
    mode_state(&m, input, T, t, eta, eta_dot);
}

/* Upper bound of |x(s)| over s >= 0 for the free vibration of m from (x0, v0):
 * under-damped, the envelope at s = 0, sqrt(x0^2 + ((v0 + a x0)/w)^2);
 * critical or over-damped, |x0| + |v0 + a x0| max_s e^{-a s} S(s)
 * <= |x0| + |v0 + a x0| / (e (a - w)). */
static double free_amplitude(const tr_mode *m, double x0, double v0)
{
    if (m->w2 > 0) {
        double y = (v0 + m->a * x0) / m->wq;
        return sqrt(x0 * x0 + y * y);
    }
    /* a - wq = omega^2 / (a + wq), without its cancellation (a >> omega
     * made it 0 and the bound NaN) */
    return fabs(x0) + fabs(v0 + m->a * x0) * (m->a + m->wq) / (exp(1.0) * m->om * m->om);
}

/* The sampled local maxima of one figure's |y_k| (over its own range of
 * samples), the TR_CAND largest: the candidates that refine() polishes. A
 * signal of several modes has beats of nearly equal height, and the best
 * sample can sit on the wrong one. */
#define TR_CAND 8
typedef struct {
    double y1, y2; /* the last two samples */
    int seen, rising;
    int n;
    double val[TR_CAND];
    size_t idx[TR_CAND];
    /* The range's first and last samples when they are local maxima: their
     * lobe can peak beyond the range's edge sample (a free vibration whose
     * first lobe straddles t = T), where no parabola ranks them, so they are
     * always refined. */
    int n_edge;
    size_t edge[2];
} cand_list;

/* ------------------------------------------------------------------------ */
/* The handle                                                                */

struct iso_transient {
    char msg[ISO_MSG_MAX];
    size_t n, n_el;        /* the retained system of the last run */
    size_t cap;            /* doubles in buf */
    double *buf;
    /* views into buf */
    double *M, *K, *C, *KI, *Phi, *Mc, *Keff, *work;
    double *lam, *f, *prow, *ga, *gb, *td, *t1;
    double *eta, *etad, *eta0, *etad0, *q, *v, *a, *q1, *v1, *a1, *rhs;
    double *rows, *D, *Dp, *held_d;
    tr_mode *modes;
    size_t cap_modes;
    cand_list *cand;       /* (ne + 1) x 3: steady, vibratory, travel */
    size_t cap_cand;
    int lwork;
    int have_system;
};

iso_transient *iso_transient_create(void) { return iso_calloc(1, sizeof(iso_transient)); }

void iso_transient_destroy(iso_transient *t)
{
    if (!t) return;
    free(t->buf);
    free(t->modes);
    free(t->cand);
    free(t);
}

const char *iso_transient_message(const iso_transient *t) { return t ? t->msg : ""; }

void iso_transient_result_free(iso_transient_result *r)
{
    if (!r) return;
    free(r->time_s);
    free(r->deflection_m);
    free(r->pitch_rad);
    free(r->kinetic_j);
    free(r->strain_j);
    free(r->work_j);
    free(r->dissipated_j);
    free(r->in_model);
    free(r->steady_deflection_m);
    free(r->vibratory_deflection_m);
    free(r->vibratory_bound_m);
    free(r->travel_m);
    free(r->excursion_m);
    memset(r, 0, sizeof *r);
}

size_t iso_transient_system(const iso_transient *t, const double **M, const double **K,
                            const double **C, const double **f, const double **rows)
{
    int ok = t && t->have_system;
    if (M) *M = ok ? t->M : NULL;
    if (K) *K = ok ? t->K : NULL;
    if (C) *C = ok ? t->C : NULL;
    if (f) *f = ok ? t->f : NULL;
    if (rows) *rows = ok ? t->rows : NULL;
    return ok ? t->n : 0;
}

/* Workspace for n DOF and ne elements, kept between runs. */
static iso_status workspace(iso_transient *t, size_t n, size_t ne)
{
    size_t lwork = 64 * n;
    size_t need = 8 * n * n + lwork + 20 * n + 2 * ne * n + ne + 8;
    if (need > t->cap) {
        double *b = iso_realloc(t->buf, need * sizeof *b);
        if (!b) return ISO_ERR_NOMEM;
        t->buf = b;
        t->cap = need;
    }
    if (n > t->cap_modes) {
        tr_mode *md = iso_realloc(t->modes, n * sizeof *md);
        if (!md) return ISO_ERR_NOMEM;
        t->modes = md;
        t->cap_modes = n;
    }
    if (3 * (ne + 1) > t->cap_cand) {
        cand_list *cl = iso_realloc(t->cand, 3 * (ne + 1) * sizeof *cl);
        if (!cl) return ISO_ERR_NOMEM;
        t->cand = cl;
        t->cap_cand = 3 * (ne + 1);
    }
    memset(t->cand, 0, 3 * (ne + 1) * sizeof *t->cand);
    memset(t->buf, 0, need * sizeof *t->buf);
    double *p = t->buf;
    double **sq[] = {&t->M, &t->K, &t->C, &t->KI, &t->Phi, &t->Mc, &t->Keff};
    for (size_t i = 0; i < sizeof sq / sizeof sq[0]; i++, p += n * n) *sq[i] = p;
    p += n * n; /* spare */
    t->work = p;
    p += lwork;
    double **vec[] = {&t->lam, &t->f,    &t->prow, &t->ga,   &t->gb,  &t->td, &t->t1,
                      &t->eta, &t->etad, &t->eta0, &t->etad0, &t->q,  &t->v,  &t->a,
                      &t->q1,  &t->v1,   &t->a1,   &t->rhs,  &t->Dp};
    for (size_t i = 0; i < sizeof vec / sizeof vec[0]; i++, p += n) *vec[i] = p;
    p += n; /* spare */
    t->rows = p;
    p += ne * n;
    t->D = p;
    p += ne * n;
    t->held_d = p; /* ne + 1: elements, then pitch */
    t->lwork = (int)lwork;
    t->n = n;
    t->n_el = ne;
    return ISO_OK;
}

/* X += s u u^T (n x n, column-major). */
static void rank1(double *X, size_t n, double s, const double *u)
{
    for (size_t c = 0; c < n; c++) {
        double uc = s * u[c];
        if (uc == 0) continue;
        for (size_t r = 0; r < n; r++) X[r + n * c] += u[r] * uc;
    }
}

/* The retained system: M, K, C, K_I, the hub load direction f, the element
 * rows and the relative-pitch row. */
static iso_status build_system(iso_transient *t, const iso_model *m,
                               const iso_transient_settings *s, int *in_model)
{
    size_t N = m->n, ne = m->n_el;
    const double *cR = m->def.upper.cg, *cF = m->def.lower.cg;
    if (s->dofs == ISO_TRANSIENT_DOF_ALL) {
        iso_status st = workspace(t, N, ne);
        if (st != ISO_OK) return st;
        memcpy(t->M, m->M, N * N * sizeof *t->M);
        memcpy(t->K, m->K, N * N * sizeof *t->K);
        memcpy(t->C, m->C, N * N * sizeof *t->C);
        memcpy(t->KI, m->KI, N * N * sizeof *t->KI);
        memcpy(t->f, m->hub_load + (size_t)ISO_Z * N, N * sizeof *t->f);
        /* t_i = [G(P - c_R, e); -G(P - c_F, e); 0]: d_i = t_i . q */
        for (size_t i = 0; i < ne; i++) {
            double ga[6], gb[6], *row = t->rows + i * N;
            iso_element_rows(&m->el[i], cR, cF, ga, gb);
            for (int k = 0; k < 6; k++) {
                row[k] = ga[k];
                row[6 + k] = -gb[k];
            }
            in_model[i] = 1;
        }
        t->prow[ISO_PITCH] = 1;
        t->prow[ISO_BODY_DOF + ISO_PITCH] = -1;
        return ISO_OK;
    }
    /* z/pitch: q_r = [z_R, pitch_R, z_F, pitch_F, z3 ...], the z3 of the dual
     * bars the plane model keeps. A body row of the vertical component of e
     * at offset p: e_z [1, -p_x] over (z, pitch). */
    size_t n = 4;
    for (size_t i = 0; i < ne; i++)
        n += m->el[i].kind == ISO_ELEMENT_DUAL_BAR && fabs(m->el[i].dir[2]) > s->vertical_tol;
    iso_status st = workspace(t, n, ne);
    if (st != ISO_OK) return st;
    t->M[0] = m->def.upper.mass;
    t->M[1 + n] = m->def.upper.inertia[4];
    t->M[2 + 2 * n] = m->def.lower.mass;
    t->M[3 + 3 * n] = m->def.lower.inertia[4];
    double *ga = t->ga, *gb = t->gb, *td = t->td, *t1 = t->t1;
    size_t z3_next = 4;
    for (size_t i = 0; i < ne; i++) {
        const iso_element *e = &m->el[i];
        double ez = e->dir[2], *row = t->rows + i * n;
        memset(ga, 0, n * sizeof *ga);
        memset(gb, 0, n * sizeof *gb);
        in_model[i] = fabs(ez) > s->vertical_tol;
        /* Dropped: not in the plane model (its row stays 0, so its history
         * and figures are 0), and neither is its absorber: kept, it would be
         * a decoupled oscillator that the load never moves, yet its
         * frequency would set the step, the free time and the damping's
         * equivalent frequency. */
        if (!in_model[i]) continue;
        size_t z3 = e->kind == ISO_ELEMENT_DUAL_BAR ? z3_next++ : 0;
        ga[0] = ez;
        ga[1] = -ez * (e->point[0] - cR[0]);
        gb[2] = ez;
        gb[3] = -ez * (e->point[0] - cF[0]);
        for (size_t r = 0; r < n; r++) td[r] = ga[r] - gb[r];
        memcpy(row, td, n * sizeof *row);
        /* K += k d d^T, C += c d d^T, K_I += eta k d d^T (as iso_model_build) */
        rank1(t->K, n, e->k, td);
        rank1(t->C, n, e->c, td);
        rank1(t->KI, n, e->eta * e->k, td);
        if (e->kind == ISO_ELEMENT_SPRING) continue;
        /* Bar: M ((1 - rho) a + rho b)^2 + M j (a - b)^2 */
        for (size_t r = 0; r < n; r++) t1[r] = (1.0 - e->rho) * ga[r] + e->rho * gb[r];
        rank1(t->M, n, e->mass, t1);
        rank1(t->M, n, e->mass * e->j, td);
        if (z3) {
            for (size_t r = 0; r < n; r++) t1[r] = (1.0 - e->lambda) * ga[r] + e->lambda * gb[r];
            t1[z3] = 1.0;
            rank1(t->M, n, e->m3, t1);
            t->K[z3 + n * z3] += e->k3;
            t->C[z3 + n * z3] += e->c3;
            t->KI[z3 + n * z3] += e->eta3 * e->k3;
        }
    }
    t->f[0] = 1;
    t->f[1] = -(m->def.hub[0] - cR[0]);
    t->prow[1] = 1;
    t->prow[3] = -1;
    return ISO_OK;
}

static double dot(const double *a, const double *b, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) s += a[i] * b[i];
    return s;
}

/* y = A x (n x n, column-major). */
static void matvec(const double *A, const double *x, double *y, size_t n)
{
    for (size_t i = 0; i < n; i++) y[i] = 0;
    for (size_t c = 0; c < n; c++) {
        double xc = x[c];
        if (xc == 0) continue;
        for (size_t i = 0; i < n; i++) y[i] += A[i + n * c] * xc;
    }
}

static double quad(const double *A, const double *x, double *tmp, size_t n)
{
    matvec(A, x, tmp, n);
    return dot(x, tmp, n);
}

static double load_g(iso_transient_input in, double T, double t)
{
    if (t >= T) return in == ISO_TRANSIENT_RAMP ? 1.0 : 0.0;
    if (in == ISO_TRANSIENT_RAMP) return t / T;
    double sn = sin(ISO_PI * t / T);
    return sn * sn;
}

/* sum_r coef_r eta_r(t) over the elastic modes (the modal solution at any t). */
static double row_at(const iso_transient *t, const double *coef, iso_transient_input in,
                     double T, size_t nr, double time)
{
    double s = 0, x, v;
    for (size_t r = nr; r < t->n; r++) {
        if (coef[r] == 0) continue;
        mode_state(&t->modes[r], in, T, time, &x, &v);
        s += coef[r] * x;
    }
    return s;
}

/* Largest |row(t) - off| on [lo, hi] by golden section, starting from the
 * sampled maximum; returns the signed row(t) - off there (or the sample). */
static double refine(const iso_transient *t, const double *coef, double off, iso_transient_input in,
                     double T, size_t nr, double lo, double hi, double sampled, double tol)
{
    const double gr = 0.6180339887498949;
    double a = lo, b = hi;
    double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
    double f1 = fabs(row_at(t, coef, in, T, nr, x1) - off);
    double f2 = fabs(row_at(t, coef, in, T, nr, x2) - off);
    for (int it = 0; it < 200 && b - a > tol; it++) {
        if (f1 > f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - gr * (b - a);
            f1 = fabs(row_at(t, coef, in, T, nr, x1) - off);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + gr * (b - a);
            f2 = fabs(row_at(t, coef, in, T, nr, x2) - off);
        }
    }
    double xm = 0.5 * (a + b), vm = row_at(t, coef, in, T, nr, xm) - off;
    return fabs(vm) > fabs(sampled) ? vm : sampled;
}

static void cand_add(cand_list *c, double y, size_t k)
{
    if (c->n < TR_CAND) {
        c->val[c->n] = y;
        c->idx[c->n++] = k;
        return;
    }
    int lo = 0;
    for (int j = 1; j < TR_CAND; j++)
        if (c->val[j] < c->val[lo]) lo = j;
    if (y > c->val[lo]) {
        c->val[lo] = y;
        c->idx[lo] = k;
    }
}

/* Sample k of the range: k - 1 is a local maximum when it rose into it and
 * y_k does not exceed it; the first sample counts as rising. Candidates are
 * ranked by the parabola through the three samples, peak
 * y0 + (y+ - y-)^2 / (8 (2 y0 - y- - y+)), which orders the beats of a
 * ringing correctly where the samples themselves can miss by 1 %. */
static void cand_sample(cand_list *c, double y, size_t k)
{
    if (c->seen && c->rising && c->y1 >= y) {
        double est = c->y1;
        if (c->seen > 1) {
            double den = 2 * c->y1 - c->y2 - y;
            if (den > 0) est += (y - c->y2) * (y - c->y2) / (8 * den);
            cand_add(c, est, k - 1);
        } else if (c->n_edge < 2 && c->y1 > 0)
            c->edge[c->n_edge++] = k - 1;
    }
    c->rising = !c->seen || y >= c->y1;
    c->y2 = c->y1;
    c->y1 = y;
    c->seen++;
}

/* The range's last sample k closes it. */
static void cand_end(cand_list *c, size_t k)
{
    if (c->seen && c->rising && c->n_edge < 2 && c->y1 > 0) c->edge[c->n_edge++] = k;
}

/* The largest refined |row - off| over the candidates within window of the
 * best one, each polished on [t_{k-1}, t_{k+1}] within [lo, hi]; starts from
 * the sampled value best (signed). */
static double refine_all(const iso_transient *t, const double *coef, double off,
                         iso_transient_input in, double T, size_t nr, double dt, double lo,
                         double hi, const cand_list *c, double best, double window, double tol)
{
    double top = 0, out = best;
    for (int j = 0; j < c->n; j++) top = fmax(top, c->val[j]);
    for (int j = 0; j < c->n + c->n_edge; j++) {
        int edge = j >= c->n;
        if (!edge && (c->val[j] < top * (1 - window) || c->val[j] == 0)) continue;
        double tk = (double)(edge ? c->edge[j - c->n] : c->idx[j]) * dt;
        double v = refine(t, coef, off, in, T, nr, fmax(lo, tk - dt), fmin(hi, tk + dt), 0, tol);
        if (fabs(v) > fabs(out)) out = v;
    }
    return out;
}

/* The sampled figures of one row: steady (largest |d| over k <= kT, signed),
 * vibratory (largest |d - held| over k > kT, signed), travel (largest |d|). */
typedef struct {
    double steady, vib, travel;
} tracker;

static void track(tracker *tk, double d, double held, size_t k, size_t kT)
{
    if (k <= kT && fabs(d) > fabs(tk->steady)) tk->steady = d;
    if (k > kT && fabs(d - held) > fabs(tk->vib)) tk->vib = d - held;
    if (fabs(d) > fabs(tk->travel)) tk->travel = d;
}

/* Feed sample k of one row to its three candidate lists: steady over
 * k <= kT (|d|), vibratory over k > kT (|d - held|), travel over all (|d|). */
static void candidates(cand_list *c, double d, double held, size_t k, size_t kT, size_t ns)
{
    if (k <= kT) {
        cand_sample(&c[0], fabs(d), k);
        if (k == kT) cand_end(&c[0], k);
    } else
        cand_sample(&c[1], fabs(d - held), k);
    cand_sample(&c[2], fabs(d), k);
    if (k == ns - 1) {
        cand_end(&c[1], k);
        cand_end(&c[2], k);
    }
}

/* iso_zero_modes' strain for the retained system: the elements' rows
 * (0 for a dropped one) and the absorbers' z3 DOFs after the bodies' DOFs
 * (6 each for all DOF, z and pitch each for z/pitch), over the size of q
 * with rotations times the reference radius of gyration (as
 * iso_model_strain). */
typedef struct {
    const iso_transient *t;
    const iso_model *m;
    int all;
} plane_strain_ctx;

static double plane_strain(const void *cv, const double *q)
{
    const plane_strain_ctx *c = cv;
    const iso_transient *t = c->t;
    const iso_body *S = &c->m->def.reference;
    double L = iso_body_gyration(S);
    size_t n = t->n, nb = c->all ? 2 * ISO_BODY_DOF : 4;
    double size2 = 0, smax = 0;
    for (size_t i = 0; i < n; i++) {
        int rot = i < nb && (c->all ? i % ISO_BODY_DOF >= 3 : i % 2 == 1);
        size2 += (rot ? L * L : 1.0) * q[i] * q[i];
    }
    for (size_t e = 0; e < c->m->n_el; e++)
        if (c->m->el[e].k > 0) smax = fmax(smax, fabs(dot(t->rows + e * n, q, n)));
    for (size_t i = nb; i < n; i++) smax = fmax(smax, fabs(q[i])); /* K3 > 0 */
    return size2 > 0 ? smax / sqrt(size2) : 0;
}

static iso_status fail(iso_transient_result *out, iso_status st)
{
    iso_transient_result_free(out);
    return st;
}

iso_status iso_transient_run(iso_transient *t, const iso_model *m, const iso_case *c,
                             const iso_transient_settings *settings, iso_transient_result *out)
{
    if (!t) return ISO_ERR_INVALID;
    t->msg[0] = 0;
    if (!out) {
        iso_fmt(t->msg, sizeof t->msg, "transient result is NULL");
        return ISO_ERR_INVALID;
    }
    memset(out, 0, sizeof *out);
    if (!m || m->n == 0 || !c) {
        iso_fmt(t->msg, sizeof t->msg, "transient needs a built model and a case");
        return ISO_ERR_INVALID;
    }
    if (!(c->gravity > 0) || !isfinite(c->gravity)) {
        iso_fmt(t->msg, sizeof t->msg, "case: gravity must be positive (got %g m/s^2)",
                c->gravity);
        return ISO_ERR_INVALID;
    }
    iso_transient_settings s;
    if (settings)
        s = *settings;
    else
        iso_transient_settings_default(&s);
    if (iso_transient_settings_validate(&s, t->msg, sizeof t->msg) != ISO_OK)
        return ISO_ERR_INVALID;
    t->have_system = 0;
    size_t ne = m->n_el;
    out->n_elements = ne;
    out->in_model = iso_calloc(ne ? ne : 1, sizeof *out->in_model);
    out->steady_deflection_m = iso_calloc(ne ? ne : 1, sizeof(double));
    out->vibratory_deflection_m = iso_calloc(ne ? ne : 1, sizeof(double));
    out->vibratory_bound_m = iso_calloc(ne ? ne : 1, sizeof(double));
    out->travel_m = iso_calloc(ne ? ne : 1, sizeof(double));
    out->excursion_m = iso_calloc(ne ? ne : 1, sizeof(double));
    if (!out->in_model || !out->steady_deflection_m || !out->vibratory_deflection_m ||
        !out->vibratory_bound_m || !out->travel_m || !out->excursion_m) {
        iso_fmt(t->msg, sizeof t->msg, "out of memory");
        return fail(out, ISO_ERR_NOMEM);
    }
    iso_status st = build_system(t, m, &s, out->in_model);
    if (st != ISO_OK) {
        iso_fmt(t->msg, sizeof t->msg, "out of memory");
        return fail(out, st);
    }
    size_t n = t->n;
    t->have_system = 1;

    /* Modes: K phi = omega^2 M phi, Phi^T M Phi = I (dsygv). */
    memcpy(t->Phi, t->K, n * n * sizeof *t->Phi);
    memcpy(t->Mc, t->M, n * n * sizeof *t->Mc);
    int itype = 1, ni = (int)n, info = 0;
    dsygv_(&itype, "V", "U", &ni, t->Phi, &ni, t->Mc, &ni, t->lam, t->work, &t->lwork, &info);
    if (info != 0) {
        if (info > ni) {
            iso_mass_not_pd_message(m, "transient: ", info, t->msg, sizeof t->msg);
            return fail(out, ISO_ERR_SINGULAR);
        }
        iso_fmt(t->msg, sizeof t->msg, "transient: dsygv failed to converge (info %d)", info);
        return fail(out, ISO_ERR_LAPACK);
    }
    double lmax = fabs(t->lam[n - 1]);
    if (!(lmax > 0) || !isfinite(lmax)) {
        iso_fmt(t->msg, sizeof t->msg, "transient: the stiffness matrix is zero or not finite");
        return fail(out, ISO_ERR_SINGULAR);
    }
    plane_strain_ctx sc = {t, m, s.dofs == ISO_TRANSIENT_DOF_ALL};
    int spread;
    size_t nr = iso_zero_modes(t->lam, t->Phi, n, s.rigid_mode_tol, s.strain_tol, s.min_mode_ratio,
                               plane_strain, &sc, &spread);
    size_t expect = s.dofs == ISO_TRANSIENT_DOF_ALL ? 6 : 2;
    if (spread) {
        char why[400];
        iso_spread_message(spread, t->lam, n, nr, s.rigid_mode_tol, s.min_mode_ratio, why, sizeof why);
        iso_fmt(t->msg, sizeof t->msg, "transient (%s DOF): %s",
                s.dofs == ISO_TRANSIENT_DOF_ALL ? "all" : "z/pitch", why);
        return fail(out, ISO_ERR_SINGULAR);
    }
    if (nr != expect) {
        /* Fewer: the rigid-body modes' eigenvalues came out above
         * rigid_mode_tol, which a bar that dwarfs the bodies does. */
        char note[300];
        const char *why = nr > expect ? "the model has a mechanism (isotune modes names it)"
                          : iso_heavy_bar_note(m, note, sizeof note)
                              ? note
                              : "their eigenvalues came out above rigid_mode_tol of the highest (an extreme "
                                "mass or stiffness, or rigid_mode_tol too small)";
        iso_fmt(t->msg, sizeof t->msg,
                "transient (%s DOF): %zu zero-frequency modes, expected the %zu rigid-body "
                "modes: %s",
                s.dofs == ISO_TRANSIENT_DOF_ALL ? "all" : "z/pitch", nr, expect, why);
        return fail(out, ISO_ERR_SINGULAR);
    }
    double om_lo = sqrt(t->lam[nr]), om_hi = sqrt(t->lam[n - 1]);

    /* Total viscous damping C + K_I / eta_omega; modal damping when
     * Phi^T C Phi is diagonal to proportional_tol. */
    /* The default omega_eq is the frequency of the elastic mode that carries
     * the most of the load's static deflection, (phi_r . f)^2 / lambda_r: the
     * mode that dominates the response. A mode the load does not move (an
     * in-plane mode of the full model under a vertical load) has no share,
     * so the DOF set and modes that stay still do not change the damping. */
    double w_eq = s.eta_omega;
    if (!(w_eq > 0)) {
        double best = -1;
        w_eq = om_lo;
        for (size_t r = nr; r < n; r++) {
            double p = dot(t->Phi + n * r, t->f, n), share = p * p / t->lam[r];
            if (share > best) best = share, w_eq = sqrt(t->lam[r]);
        }
    }
    int damped = 0, structural = 0;
    for (size_t i = 0; i < n * n; i++) {
        structural |= t->KI[i] != 0;
        if (t->KI[i] != 0 && isfinite(w_eq)) t->C[i] += t->KI[i] / w_eq;
        damped |= t->C[i] != 0;
    }
    out->eta_omega_rad_s = structural ? w_eq : NAN;
    double *cr = t->eta0, *tmp = t->rhs; /* modal damping, scratch (free before the loop) */
    int proportional = 1;
    if (damped) {
        double big = 0, off = 0;
        for (size_t r = 0; r < n; r++) {
            matvec(t->C, t->Phi + n * r, tmp, n);
            for (size_t q = 0; q < n; q++) {
                double v = dot(t->Phi + n * q, tmp, n);
                if (q == r)
                    cr[r] = v;
                else if (fabs(v) > off)
                    off = fabs(v);
                if (fabs(v) > big) big = fabs(v);
            }
        }
        proportional = off <= s.proportional_tol * big;
    } else
        for (size_t r = 0; r < n; r++) cr[r] = 0;
    iso_transient_method method = s.method;
    if (method == ISO_TRANSIENT_AUTO)
        method = proportional ? ISO_TRANSIENT_MODAL : ISO_TRANSIENT_NEWMARK;
    if (method == ISO_TRANSIENT_MODAL && !proportional) {
        iso_fmt(t->msg, sizeof t->msg,
                "transient: the modal method needs undamped or proportionally damped "
                "isolators (Phi^T C Phi is not diagonal); use the newmark or auto method");
        return fail(out, ISO_ERR_UNSUPPORTED);
    }

    /* Load F(t) = n GW g(t) f; modal forces p_r = n GW phi_r . f; deflection
     * and pitch coefficients t_i . phi_r over the elastic modes (the rigid
     * modes give t_i . phi_r = 0 exactly and are left out of these sums). */
    double T = s.duration_s, GW = m->def.reference.mass * c->gravity;
    double F0 = s.load_factor_g * GW;
    for (size_t r = 0; r < n; r++) {
        const double *phi = t->Phi + n * r;
        int rigid = r < nr;
        mode_setup(&t->modes[r], s.input, T, rigid ? 0 : sqrt(t->lam[r]), rigid ? 0 : cr[r],
                   F0 * dot(phi, t->f, n), rigid);
        for (size_t i = 0; i < ne; i++) t->D[i * n + r] = rigid ? 0 : dot(t->rows + i * n, phi, n);
        t->Dp[r] = rigid ? 0 : dot(t->prow, phi, n);
    }
    for (size_t i = 0; i <= ne; i++) {
        const double *co = i < ne ? t->D + i * n : t->Dp;
        double h = 0;
        for (size_t r = nr; r < n; r++) h += co[r] * t->modes[r].held;
        t->held_d[i] = h;
    }

    /* Step rule: dt <= P_min / steps_per_period with t = T a step. */
    double Pmin = 2 * ISO_PI / om_hi, Plo = 2 * ISO_PI / om_lo;
    double tend = s.sim_time_s > 0 ? s.sim_time_s : T + fmax(s.free_min_s, s.free_periods * Plo);
    double nTd = s.fixed_dt_s > 0 ? ceil(T / s.fixed_dt_s * (1 - 1e-12))
                                  : ceil(T / (Pmin / s.steps_per_period));
    double nAd = fmax(1, ceil((tend - T) / (T / nTd) - 1e-9));
    if (!(nTd + nAd + 1 <= (double)s.max_steps)) {
        iso_fmt(t->msg, sizeof t->msg,
                "transient: %.0f steps (dt = %g s for %g Hz at %g steps per period, over %g s) "
                "exceed max_steps = %zu",
                nTd + nAd + 1, T / nTd, om_hi / ISO_HZ, s.steps_per_period, tend, s.max_steps);
        return fail(out, ISO_ERR_INVALID);
    }
    size_t kT = (size_t)nTd, ns = (size_t)(nTd + nAd) + 1;
    double dt = T / nTd;
    out->method = method;
    out->dofs = s.dofs;
    out->input = s.input;
    out->ndof = n;
    out->n_rigid = nr;
    out->n_elastic = n - nr;
    out->lowest_hz = om_lo / ISO_HZ;
    out->highest_hz = om_hi / ISO_HZ;
    out->duration_s = T;
    out->dt_s = dt;
    out->n_steps = ns;
    out->pulse_steps = kT;
    out->sim_time_s = (double)(ns - 1) * dt;
    out->gross_weight_n = GW;
    out->load_n = F0;
    if (s.histories && ns > SIZE_MAX / sizeof(double) / (ne ? ne : 1)) {
        iso_fmt(t->msg, sizeof t->msg, "out of memory");
        return fail(out, ISO_ERR_NOMEM);
    }
    if (s.histories) {
        out->time_s = iso_malloc(ns * sizeof(double));
        out->deflection_m = iso_malloc((ne ? ne : 1) * ns * sizeof(double));
        out->pitch_rad = iso_malloc(ns * sizeof(double));
        out->kinetic_j = iso_malloc(ns * sizeof(double));
        out->strain_j = iso_malloc(ns * sizeof(double));
        out->work_j = iso_malloc(ns * sizeof(double));
        out->dissipated_j = iso_malloc(ns * sizeof(double));
        if (!out->time_s || !out->deflection_m || !out->pitch_rad || !out->kinetic_j ||
            !out->strain_j || !out->work_j || !out->dissipated_j) {
            iso_fmt(t->msg, sizeof t->msg, "out of memory");
            return fail(out, ISO_ERR_NOMEM);
        }
    }
    /* The sampled figures live in the result arrays until refined. */
    tracker pt = {0, 0, 0};
    for (size_t i = 0; i < ne; i++)
        out->steady_deflection_m[i] = out->vibratory_deflection_m[i] = out->travel_m[i] = 0;

    /* ---- time loop (allocates nothing) ---- */
    double W = 0, Ed = 0, g0 = 0, Wp = 2 * ISO_PI / T;
    int cands = method == ISO_TRANSIENT_MODAL && s.refine_peaks;
    if (method == ISO_TRANSIENT_MODAL) {
        for (size_t r = 0; r < n; r++) mode_stepper(&t->modes[r], s.input, T, dt, s.resonance_tol);
        for (size_t k = 0; k < ns; k++) {
            double tk_ = k == kT ? T : (double)k * dt;
            double ke = 0, se = 0, dw = 0, dd = 0;
            double cs = 0, sn = 0;
            if (s.input == ISO_TRANSIENT_SIN2 && k <= kT) {
                cs = cos(Wp * tk_);
                sn = sin(Wp * tk_);
            }
            for (size_t r = 0; r < n; r++) {
                tr_mode *md = &t->modes[r];
                if (md->rigid || md->direct) {
                    if (md->rigid && s.input == ISO_TRANSIENT_SIN2 && k <= kT) {
                        /* eta = p t^2 / 4 + p (cos(W t) - 1) / (2 W^2) */
                        t->eta[r] = md->p * tk_ * tk_ / 4 + md->p * (cs - 1) / (2 * Wp * Wp);
                        t->etad[r] = md->p * tk_ / 2 - md->p * sn / (2 * Wp);
                    } else
                        mode_state(md, s.input, T, tk_, &t->eta[r], &t->etad[r]);
                } else {
                    if (k == kT + 1) {
                        md->hx = md->xT - md->held;
                        md->hv = md->vT;
                    }
                    if (k > 0) {
                        double hx = md->A11 * md->hx + md->A12 * md->hv;
                        md->hv = md->A21 * md->hx + md->A22 * md->hv;
                        md->hx = hx;
                    }
                    if (k > kT) {
                        t->eta[r] = md->held + md->hx;
                        t->etad[r] = md->hv;
                    } else if (s.input == ISO_TRANSIENT_SIN2) {
                        t->eta[r] = md->p0 + md->zr * cs - md->zi * sn + md->hx;
                        t->etad[r] = -Wp * (md->zr * sn + md->zi * cs) + md->hv;
                    } else {
                        t->eta[r] = md->al * tk_ + md->be + md->hx;
                        t->etad[r] = md->al + md->hv;
                    }
                }
                ke += 0.5 * t->etad[r] * t->etad[r];
                se += 0.5 * t->modes[r].om * t->modes[r].om * t->eta[r] * t->eta[r];
                if (k > 0) {
                    double vb = 0.5 * (t->etad[r] + t->etad0[r]);
                    dw += t->modes[r].p * (t->eta[r] - t->eta0[r]);
                    dd += t->modes[r].c * vb * vb;
                }
            }
            double g1 = load_g(s.input, T, tk_);
            if (k > 0) {
                W += 0.5 * (g0 + g1) * dw;
                Ed += dt * dd;
            }
            g0 = g1;
            memcpy(t->eta0, t->eta, n * sizeof *t->eta);
            memcpy(t->etad0, t->etad, n * sizeof *t->etad);
            for (size_t i = 0; i < ne; i++) {
                const double *co = t->D + i * n;
                double d = 0;
                for (size_t r = nr; r < n; r++) d += co[r] * t->eta[r];
                tracker x = {out->steady_deflection_m[i], out->vibratory_deflection_m[i],
                             out->travel_m[i]};
                track(&x, d, t->held_d[i], k, kT);
                out->steady_deflection_m[i] = x.steady;
                out->vibratory_deflection_m[i] = x.vib;
                out->travel_m[i] = x.travel;
                if (s.histories) out->deflection_m[i * ns + k] = d;
                if (cands) candidates(t->cand + 3 * i, d, t->held_d[i], k, kT, ns);
            }
            double th = 0;
            for (size_t r = nr; r < n; r++) th += t->Dp[r] * t->eta[r];
            track(&pt, th, t->held_d[ne], k, kT);
            if (cands) candidates(t->cand + 3 * ne, th, t->held_d[ne], k, kT, ns);
            if (s.histories) {
                out->time_s[k] = tk_;
                out->pitch_rad[k] = th;
                out->kinetic_j[k] = ke;
                out->strain_j[k] = se;
                out->work_j[k] = W;
                out->dissipated_j[k] = Ed;
            }
        }
    } else {
        /* Newmark, average acceleration (beta = 1/4, gamma = 1/2), solved for
         * the new acceleration (the rigid-body travel stays out of the
         * factored system, so nothing large cancels):
         *   q* = q + dt v + dt^2/4 a,  v* = v + dt/2 a,
         *   (M + dt/2 C + dt^2/4 K) a1 = f1 - C v* - K q*,
         *   q1 = q* + dt^2/4 a1,  v1 = v* + dt/2 a1.
         * From rest with g(0) = 0 the initial acceleration M^{-1} f(0) is 0. */
        double h2 = 0.5 * dt, h4 = 0.25 * dt * dt;
        for (size_t i = 0; i < n * n; i++) t->Keff[i] = t->M[i] + h2 * t->C[i] + h4 * t->K[i];
        dpotrf_("L", &ni, t->Keff, &ni, &info);
        if (info != 0) {
            iso_fmt(t->msg, sizeof t->msg,
                    "transient: the Newmark matrix M + dt/2 C + dt^2/4 K is not positive "
                    "definite (dpotrf info %d)",
                    info);
            return fail(out, info > 0 ? ISO_ERR_SINGULAR : ISO_ERR_LAPACK);
        }
        double *q = t->q, *v = t->v, *a = t->a, *q1 = t->q1, *v1 = t->v1, *a1 = t->a1;
        double *rhs = t->rhs, *w1 = t->eta, *w2 = t->etad;
        for (size_t i = 0; i < n; i++) q[i] = v[i] = a[i] = 0;
        int one = 1;
        for (size_t k = 0; k < ns; k++) {
            double tk_ = k == kT ? T : (double)k * dt;
            double g1 = load_g(s.input, T, tk_);
            if (k > 0) {
                for (size_t i = 0; i < n; i++) {
                    q1[i] = q[i] + dt * v[i] + h4 * a[i];
                    v1[i] = v[i] + h2 * a[i];
                }
                matvec(t->K, q1, rhs, n);
                if (damped) {
                    matvec(t->C, v1, w2, n);
                    for (size_t i = 0; i < n; i++) rhs[i] += w2[i];
                }
                for (size_t i = 0; i < n; i++) rhs[i] = F0 * g1 * t->f[i] - rhs[i];
                dpotrs_("L", &ni, &one, t->Keff, &ni, rhs, &ni, &info);
                if (info != 0) {
                    iso_fmt(t->msg, sizeof t->msg, "transient: dpotrs failed (info %d)", info);
                    return fail(out, ISO_ERR_LAPACK);
                }
                double dw = 0;
                for (size_t i = 0; i < n; i++) {
                    a1[i] = rhs[i];
                    double dq = dt * v[i] + h4 * (a[i] + a1[i]);
                    q1[i] = q[i] + dq;
                    v1[i] += h2 * a1[i];
                    dw += t->f[i] * dq;
                    w1[i] = 0.5 * (v[i] + v1[i]);
                }
                W += F0 * 0.5 * (g0 + g1) * dw;
                if (damped) Ed += dt * quad(t->C, w1, w2, n);
                memcpy(q, q1, n * sizeof *q);
                memcpy(v, v1, n * sizeof *v);
                memcpy(a, a1, n * sizeof *a);
            }
            g0 = g1;
            for (size_t i = 0; i < ne; i++) {
                double d = dot(t->rows + i * n, q, n);
                tracker x = {out->steady_deflection_m[i], out->vibratory_deflection_m[i],
                             out->travel_m[i]};
                track(&x, d, t->held_d[i], k, kT);
                out->steady_deflection_m[i] = x.steady;
                out->vibratory_deflection_m[i] = x.vib;
                out->travel_m[i] = x.travel;
                if (s.histories) out->deflection_m[i * ns + k] = d;
            }
            double th = dot(t->prow, q, n);
            track(&pt, th, t->held_d[ne], k, kT);
            if (s.histories) {
                out->time_s[k] = tk_;
                out->pitch_rad[k] = th;
                out->kinetic_j[k] = 0.5 * quad(t->M, v, w2, n);
                out->strain_j[k] = 0.5 * quad(t->K, q, w2, n);
                out->work_j[k] = W;
                out->dissipated_j[k] = Ed;
            }
        }
    }

    /* Figures: refine the modal peaks between samples, the modal bound. The
     * three-sample parabola misses the peak of a sinusoid at the shortest
     * period by less than h^4 / 16, h = 2 pi dt / P_min (2.3e-4 against
     * 6.1e-4 at 20 steps per period); the candidates whose estimate is within
     * twice that of the best are refined (peak_window overrides). */
    double tmax = out->sim_time_s;
    double hh = 2 * ISO_PI * dt / Pmin;
    double window = s.peak_window > 0 ? s.peak_window : hh * hh * hh * hh / 8;
    for (size_t i = 0; i <= ne; i++) {
        const double *co = i < ne ? t->D + i * n : t->Dp;
        double held = t->held_d[i];
        double st_v = i < ne ? out->steady_deflection_m[i] : pt.steady;
        double vb_v = i < ne ? out->vibratory_deflection_m[i] : pt.vib;
        double tr_v = i < ne ? out->travel_m[i] : pt.travel;
        double bound = NAN;
        if (method == ISO_TRANSIENT_MODAL) {
            if (s.refine_peaks) {
                const cand_list *cl = t->cand + 3 * i;
                double tol = s.peak_tol_s;
                if (s.input == ISO_TRANSIENT_SIN2 && st_v != 0)
                    st_v = refine_all(t, co, 0, s.input, T, nr, dt, 0, T, &cl[0], st_v, window,
                                      tol);
                if (vb_v != 0)
                    vb_v = refine_all(t, co, held, s.input, T, nr, dt, T, tmax, &cl[1], vb_v,
                                      window, tol);
                if (s.input == ISO_TRANSIENT_SIN2) /* the two ranges cover the run */
                    tr_v = fabs(vb_v) > fabs(st_v) ? vb_v : st_v; /* signed (held = 0) */
                else if (tr_v != 0)
                    tr_v = refine_all(t, co, 0, s.input, T, nr, dt, 0, tmax, &cl[2], tr_v,
                                      window, tol);
            }
            bound = 0;
            for (size_t r = nr; r < n; r++) {
                const tr_mode *md = &t->modes[r];
                bound += fabs(co[r]) * free_amplitude(md, md->xT - md->held, md->vT);
            }
        }
        if (s.input == ISO_TRANSIENT_RAMP) st_v = held;
        if (i < ne) {
            out->steady_deflection_m[i] = st_v;
            out->vibratory_deflection_m[i] = fabs(vb_v);
            out->vibratory_bound_m[i] = bound;
            out->travel_m[i] = fabs(tr_v);
            out->excursion_m[i] = tr_v;
        } else {
            out->steady_pitch_rad = st_v;
            out->vibratory_pitch_rad = fabs(vb_v);
            out->vibratory_bound_pitch_rad = bound;
            out->travel_pitch_rad = fabs(tr_v);
        }
    }
    size_t gov = 0;
    double best = -1;
    for (size_t i = 0; i < ne; i++)
        if (out->in_model[i] && fabs(out->steady_deflection_m[i]) > best * (1 + s.tie_rel_tol)) {
            best = fabs(out->steady_deflection_m[i]);
            gov = i;
        }
    out->governing = gov;
    out->steady_m = ne ? out->steady_deflection_m[gov] : 0;
    out->vibratory_m = ne ? out->vibratory_deflection_m[gov] : 0;
    return ISO_OK;
}
