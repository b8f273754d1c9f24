/* Spec design problems: design variables -> model -> objective and
 * constraints, with exact gradients from the same factorisation.
 *
 * Effectivity. With A(w) = K + i w C + i K_I - w^2 M, q = A^{-1} f_L and the
 * output o = c_d^T q, E = (|h_d| / w^2) / |o|. A is complex symmetric, so the
 * adjoint l = A^{-1} c_d gives, for any design parameter p,
 *     do/dp = -l^T (dA/dp) q,     d ln E / dp = -Re(conj(o) do/dp) / |o|^2.
 * dA/dp is a sum of element terms: an element with rows a = ga.q, b = gb.q,
 * t = ga - gb and u = (1 - rho) ga + rho gb contributes
 *     K_e = k(1 + i eta) t t^T + i w c t t^T,   M_e = M (u u^T + j t t^T),
 * and its parameters (k, c, eta, M, rho, j, point P) move with the design.
 * G(P - c, e) = [e, (P - c) x e] gives dt/dP = [0, dP x e | 0, -(dP x e)].
 *
 * Natural frequencies (K v = lambda M v, v^T M v = 1):
 *     d lambda_r / dp = v_r^T (dK/dp - lambda_r dM/dp) v_r,
 * the same element terms with l = q = v_r (undamped K).
 * Bars tuned to a target keep M = K / (w_t^2 [rho(rho-1) + j]), so every
 * design change moves M with it (exact tuning by construction); a dual bar
 * tuned by its notches keeps both notches on their targets the same way,
 * its M and K3 (M3 given) or M and M3 (K3 given) following K, rho, j,
 * lambda and M3 (dual_tune_partials, dual_tune_partials_k3), and its
 * absorber M3 on K3 adds the DOF z3 and its terms to dA (dA_form). */
#include "design.h"
#include "frf.h"
#include "problem.h"
#include "quantity.h"
#include "report.h" /* iso_display_units: the names give limits in the report's units */

#include <complex.h>
#include <stdarg.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda, double *b,
             const int *ldb, int *info);

/* d(element parameters)/dv: the bar's (k, c, eta, M, rho, j, point P) and
 * a dual bar's absorber (lambda, M3, K3, eta3; C3 is not a design field). */
typedef struct {
    double dk, dc, deta, dM, drho, dj, dP[3];
    double dlam, dm3, dk3, deta3;
} dpar;

/* Some partial of t is not zero: the variable moves the element. */
static int dpar_moves(const dpar *t)
{
    return t->dk != 0 || t->dc != 0 || t->deta != 0 || t->dM != 0 || t->drho != 0 || t->dj != 0 ||
           t->dP[0] != 0 || t->dP[1] != 0 || t->dP[2] != 0 || t->dlam != 0 || t->dm3 != 0 || t->dk3 != 0 ||
           t->deta3 != 0;
}

typedef struct {
    double omega;
    int var;               /* the model variant it is factored on */
    int need_load[3];
    int need_dir[ISO_NDIR];
} harm;

/* A model variant (design.h, iso_condition): the nominal definition with
 * its lower and reference bodies changed, built with the same elements
 * every evaluation. Variant 0 is the nominal model (o->model, o->erows,
 * o->solver); its entry here holds copies of the pointers. */
typedef struct {
    double dm, cg_shift[3];
    iso_model_def def;
    iso_model *model;
    iso_solver *solver;
    double *erows;         /* 12 per element, as objective.erows */
    double rig_h[3][ISO_NDIR];
    double m_lower, delta; /* lower mass (kg); static deflection (m) this evaluation */
    int modes_used;        /* some item that reads modes takes a condition on it (else they are not solved) */
    /* travel and stroke (lower_statics): this evaluation's shared parts,
     * each valid once its flag is set (cleared every evaluation). Lff: the
     * Cholesky factor of K_FF (nf^2, nf = n - 6); then n each: q, M R_z,
     * R_z, q + a R_z, w, u_a, w + u_a, w_W, w_W - u_a / W^2, u_66; dmz (nv). */
    double *tc;
    int tc_base, tc_modal, tc_wW, tc_u66, tc_dmz, tc_info;
    double tc_mz, tc_W2;
} variant;

struct iso_objective {
    const iso_spec *spec;
    const design_desc *d;
    const iso_case *cas;
    iso_model_def def;
    iso_element *el0, *el; /* spec's elements, working copy */
    size_t ne, nv, n;      /* elements, variables, DOF */
    iso_model *model;
    iso_solver *solver;    /* modes (frequency constraints) */
    int need_modes;
    dpar *tan;             /* nv x ne */
    double *v, *dvdx;      /* SI values, dv/dx */
    /* Frequencies needing a factorisation (effectivity items), deduplicated. */
    size_t nh;
    harm *h;
    iso_frf frf;           /* A(omega) factors; 3 load + 6 adjoint right-hand sides */
    double *A, *Q, *L;     /* one block: Q 3 loads x 2n; L 6 dirs x 2n; dwork */
    double complex *dwork; /* nv: l^T dA q per variable */
    double rig_h[3][ISO_NDIR]; /* |rigid compliance| per load axis and direction */
    /* Scalar functions: objective terms then constraints; value and gradient (nv). */
    size_t nf;
    double *fv, *fg;
    double *obj_scale;      /* per objective term */
    size_t *con_first;      /* first scalar constraint of each constraint item */
    size_t *con_item;       /* item of each scalar constraint */
    int *con_index;         /* mode or bar index within its item */
    size_t *bar_idx;        /* counted bars */
    size_t n_bars;
    double m_lower, gravity;
    /* Bench problems (iso_spec_bench): the rig, its TR evaluator. */
    int bench_mode;
    iso_bench_def bench;
    iso_tr *tr;
    int n_notch;
    int reach_con;         /* index of the dual-bar reachability constraint, or -1 */
    double *erows;         /* per element: ga (6, upper slots) and gb (6, lower slots) */
    /* Effectivity reads: ln E and its gradient per (harmonic, direction),
     * slot h * ISO_NDIR + d; each item knows its harmonic (set up once). */
    double *le, *lg;
    /* Operating conditions (design.h): [0] nominal, then each item's own. */
    iso_condition *cond;
    size_t n_cond;
    size_t *cond_h;        /* the harmonic of each (item, condition) pair, from item->h0 */
    unsigned char *touched;/* per element: some variable moves it */
    size_t *evk, *nevk;    /* per element: the variables that move it (ne x nv), their count */
    double *dpe;           /* per element and variable: dP x e (ne x nv x 3), for point moves */
    variant *var;          /* n_var model variants, [0] the nominal */
    size_t n_var;
    size_t *con_cond;      /* condition (within its item) of each scalar constraint */
    double *agg_s;         /* per objective term: the soft-max scale (0: set at the first evaluation) */
    double *abuf, *aval;   /* max_nc x nv gradients, max_nc values of one term, then nv + 1 (weighted_value) */
    size_t max_nc;
    /* Mode gradients d lambda / dv (mode_form): n_var x n slots of nv, each
     * valid for this evaluation once formed (at the lambda it was formed at). */
    double *mgrad, *mgrad_lam;
    unsigned char *mgrad_ok;
    /* Per-variable workspaces, sized at setup (nv each; no limit on nv). */
    double *ddelta, *dW;   /* static deflection and weight gradients */
    dparb *btan;           /* bench: the unit's tangents per variable */
    double *dbw, *dtrn;    /* bench: bucket width and TR at notch, 2 x nv */
    double *dD, *bgr;      /* bench: reachability, an objective term */
    double *qtmp;          /* nv: one quantity's gradient (objective terms) */
    double *trv;           /* travel and stroke, per call: 3 n + 5 nv */
    double *tkappa;        /* per scalar constraint: the travel calibration factor
                              (iso_objective_travel_calibrate; NULL: all 1) */
    /* This evaluation's shared figures, read by the quantity functions. */
    double delta, W;       /* static deflection (m), isolator weight (N) */
    double bw[2], trn[2];  /* bench: bucket width fraction and |TR| per notch */
    double D;              /* bench: dual-bar reachability 1 - 4 P / B^2 */
    qty_slot *slot;        /* nf: objective terms, then scalar constraints */
    design_desc dd;        /* the problem's own design description (d = &dd): updatable */
};

/* ------------------------------------------------------------------------ */

static void obj_free(iso_objective *o)
{
    if (!o) return;
    free(o->el0);
    free(o->el);
    iso_model_destroy(o->model);
    iso_solver_destroy(o->solver);
    iso_tr_destroy(o->tr);
    free(o->tan);
    free(o->v);
    free(o->h);
    free(o->A);
    iso_frf_free(&o->frf);
    free(o->fv);
    free(o->obj_scale);
    free(o->con_first);
    free(o->con_item);
    free(o->con_index);
    free(o->bar_idx);
    free(o->erows);
    free(o->touched);
    free(o->evk);
    free(o->dpe);
    free(o->le);
    free(o->mgrad);
    free(o->mgrad_ok);
    for (size_t v = 1; v < o->n_var; v++) {
        iso_model_destroy(o->var[v].model);
        iso_solver_destroy(o->var[v].solver);
        free(o->var[v].erows);
        free(o->var[v].tc);
    }
    if (o->var) free(o->var[0].tc); /* the nominal's own (its other pointers are copies) */
    free(o->var);
    free(o->con_cond);
    free(o->agg_s);
    free(o->abuf);
    free(o->cond_h);
    free(o->cond);
    free(o->ddelta);
    free(o->trv);
    free(o->tkappa);
    free(o->btan);
    free(o->slot);
    free(o->dd.vars);
    free(o->dd.con);
    free(o->dd.obj);
    free(o);
}

void iso_objective_clear(iso_problem *p)
{
    obj_free(p->obj);
    p->obj = NULL;
}

/* A spec-caused setup error: ISO_ERR_SPEC at the item's file:line:col and
 * key path. The spec reader refuses all of these first (isotune check); the
 * setup keeps them so that a problem never runs on a spec it cannot serve. */
static iso_status spec_fail(iso_problem *p, const iso_spec *spec, int line, int col, const char *key,
                            const char *fmt, ...)
{
    char what[ISO_MSG_MAX / 2];
    va_list ap;
    va_start(ap, fmt);
    iso_vfmt(what, sizeof what, fmt, ap);
    va_end(ap);
    iso_fmt(p->msg, sizeof p->msg, "%s:%d:%d: %s%s%s", iso_spec_location_of_error(spec)->file, line, col,
            key && key[0] ? key : "", key && key[0] ? ": " : "", what);
    return ISO_ERR_SPEC;
}

/* The start must evaluate to finite figures: an optimizer cannot leave a
 * NaN, and a NaN at the start means a term the spec cannot define. */
static iso_status start_finite(iso_problem *p, const iso_objective *o)
{
    const design_desc *d = o->d;
    for (size_t i = 0; i < d->n_obj; i++)
        if (!isfinite(o->fv[i]))
            return spec_fail(p, o->spec, d->obj[i].line, d->obj[i].col, d->obj[i].key,
                             "the objective term is %g at the start design", o->fv[i]);
    for (size_t s = 0; s < p->m; s++) {
        if (isfinite(o->fv[d->n_obj + s])) continue;
        if (o->bench_mode && (int)s == o->reach_con)
            return spec_fail(p, o->spec, d->line, 0, "design", "the dual bar's reachability is %g at the start",
                             o->fv[d->n_obj + s]);
        const design_item *c = &d->con[o->con_item[s]];
        /* travel's envelope needs the pulse longer than the lowest elastic
         * mode's period (f T > 1): say which, with the period. */
        if (!strcmp(c->qd->name, "travel") && c->gust != 0) {
            const variant *va = &o->var[o->cond[o->slot[d->n_obj + s].cond].var];
            double f1 = sqrt(fmax(iso_solver_eigenvalue(va->solver, ISO_BODY_DOF), 0)) / ISO_HZ;
            if (f1 * c->duration <= 1)
                return spec_fail(p, o->spec, c->line, c->col, c->key,
                                 "%s: the pulse (duration %g s) must be longer than the lowest elastic mode's "
                                 "period, 1/f = %.4g s (f = %.4g Hz at the start design): the envelope needs f T > 1",
                                 p->cname[s], c->duration, 1 / f1, f1);
        }
        return spec_fail(p, o->spec, c->line, c->col, c->key, "%s is %g at the start design", p->cname[s],
                         o->fv[d->n_obj + s]);
    }
    return ISO_OK;
}

static double sgn(double x) { return x < 0 ? -1.0 : 1.0; }

/* v from scaled x, and dv/dx. */
static void unscale(const design_var *dv, double x, double *v, double *dvdx)
{
    if (dv->log_scale) {
        double r = log(dv->hi / dv->lo);
        *v = dv->lo * exp(x * r);
        *dvdx = *v * r;
    } else {
        *v = dv->lo + x * (dv->hi - dv->lo);
        *dvdx = dv->hi - dv->lo;
    }
}

static double scale_of(const design_var *dv, double v)
{
    if (dv->hi == dv->lo) return 0;
    if (dv->log_scale) return log(v / dv->lo) / log(dv->hi / dv->lo);
    return (v - dv->lo) / (dv->hi - dv->lo);
}

/* Apply design values to the working elements (from the spec's elements). */
static void apply(iso_objective *o)
{
    memcpy(o->el, o->el0, o->ne * sizeof *o->el);
    for (size_t k = 0; k < o->nv; k++) {
        const design_var *dv = &o->d->vars[k];
        double v = o->v[k];
        for (size_t s = 0; s < dv->n_el; s++) {
            iso_element *e = &o->el[dv->el[s]];
            const iso_element *e0 = &o->el0[dv->el[s]];
            double per = dv->total ? v / (double)dv->n_el : v;
            switch (dv->field) {
            case DV_K: e->k = per; break;
            case DV_C: e->c = per; break;
            case DV_ETA: e->eta = v; break;
            case DV_RHO:
                e->rho = v;
                if (dv->j_uniform) e->j = (1 - v) * (1 - v) / 3;
                break;
            case DV_J: e->j = v; break;
            case DV_MASS: e->mass = v; break;
            case DV_TUNE: e->tune_omega = v; break;
            case DV_LAMBDA: e->lambda = v; break;
            case DV_M3: e->m3 = v; break;
            case DV_ETA3: e->eta3 = v; break;
            case DV_X: case DV_Y: case DV_Z: {
                int a = (int)(dv->field - DV_X);
                double s0 = dv->mirror ? sgn(e0->point[a] - dv->origin) : 1.0;
                e->point[a] = dv->origin + s0 * v;
                break;
            }
            default: break;
            }
        }
    }
}

/* A dual bar tuned by its notches w1 <= w2 with M3 given keeps the closed
 * form of iso_dual_bar_tune for every design: with s_i = w_i^2,
 * S = s1 + s2, P = s1 s2 and c = lambda(lambda - 1),
 *     B = S - c M3 P / K,
 * the bar's own notch^2 a is the lower (absorber above) or upper root of
 * x^2 - B x + P (iso_dual_bar_root), p = P / a is the absorber's, and
 *     K3 = p M3,   M = K / (a f),   f = rho(rho - 1) + j.
 * Along a direction with partials dK, df, dlambda and dM3 (the notches
 * are fixed targets):
 *     dB = -P (dc M3 / K + c dM3 / K - c M3 dK / K^2),  dc = (2 lambda - 1) dlambda,
 *     da = (da/dB) dB,   dp = -P da / a^2,
 *     dK3 = dp M3 + p dM3,   dM = M (dK / K - da / a - df / f).
 * dual_tune_p gives P, dual_tune_b B and dB (a bench rig's reachability
 * 1 - 4 P / B^2 reads them too), dual_tune_partials dM and dK3; bench and
 * aircraft share them. u is the built element (M and K3 derived, the
 * targets in tune_omega, tune_omega2). */
static double dual_tune_p(const iso_element *u)
{
    double s1 = u->tune_omega * u->tune_omega, s2 = u->tune_omega2 * u->tune_omega2;
    return s1 * s2;
}

static double dual_tune_b(const iso_element *u, double dk, double dlam, double dm3, double *dB)
{
    double s1 = u->tune_omega * u->tune_omega, s2 = u->tune_omega2 * u->tune_omega2;
    double S = s1 + s2, P = s1 * s2, lam = u->lambda, c = lam * (lam - 1), dc = (2 * lam - 1) * dlam;
    double K = u->k, M3 = u->m3;
    *dB = -P * (dc * M3 / K + c * dm3 / K - c * M3 * dk / (K * K));
    return S - c * M3 * P / K;
}

static void dual_tune_partials(const iso_element *u, double dk, double df, double dlam, double dm3, double *dM,
                               double *dk3)
{
    double f = u->rho * (u->rho - 1) + u->j;
    double P = dual_tune_p(u), dB;
    double B = dual_tune_b(u, dk, dlam, dm3, &dB);
    double a = 0, dadB = 0;
    iso_dual_bar_root(B, P, u->absorber_below, &a, &dadB); /* the tuning's own closed form */
    double da = dadB * dB, p = P / a, dp = -P * da / (a * a);
    *dk3 = dp * u->m3 + p * dm3;
    *dM = u->mass * (dk / u->k - da / a - df / f);
}

/* The same with K3 given (M3 derived; K3 is not a design field): with
 * A = 1 + c K3 / K, a is the root of A a^2 - S a + P = 0 that
 * iso_dual_bar_tune takes, p = P / a, M3 = K3 / p = K3 a / P and
 * M = K / (a f), so, differentiating the quadratic at fixed targets,
 *     dA = (dc K3 - c K3 dK / K) / K,   da = -a^2 dA / (2 A a - S),
 *     dM3 = K3 da / P,   dM = M (dK / K - da / a - df / f)
 * (2 A a - S = -+sqrt(S^2 - 4 A P), not 0 while the targets are reachable:
 * the spec reader keeps the bounds box there). a is read back from the
 * built element, P M3 / K3. */
static void dual_tune_partials_k3(const iso_element *u, double dk, double df, double dlam, double *dM, double *dm3)
{
    double f = u->rho * (u->rho - 1) + u->j;
    double s1 = u->tune_omega * u->tune_omega, s2 = u->tune_omega2 * u->tune_omega2, S = s1 + s2, P = s1 * s2;
    double lam = u->lambda, c = lam * (lam - 1), dc = (2 * lam - 1) * dlam, K = u->k, K3 = u->k3;
    double A = 1 + c * K3 / K, dA = (dc * K3 - c * K3 * dk / K) / K;
    double a = P * u->m3 / K3, da = -a * a * dA / (2 * A * a - S);
    *dm3 = K3 * da / P;
    *dM = u->mass * (dk / K - da / a - df / f);
}

/* d(element parameters)/dv_k for every element (after the model is built:
 * tuned masses follow M = K / (w_t^2 f), f = rho(rho - 1) + j). */
static void tangents(iso_objective *o)
{
    memset(o->tan, 0, o->nv * o->ne * sizeof *o->tan);
    for (size_t k = 0; k < o->nv; k++) {
        const design_var *dv = &o->d->vars[k];
        for (size_t s = 0; s < dv->n_el; s++) {
            size_t ei = dv->el[s];
            const iso_element *e = iso_model_element(o->model, ei);
            const iso_element *e0 = &o->el0[ei];
            dpar *t = &o->tan[k * o->ne + ei];
            int tuned = e->kind == ISO_ELEMENT_BAR && e->tune_omega > 0;
            double f = e->rho * (e->rho - 1) + e->j;
            switch (dv->field) {
            case DV_K:
                t->dk = dv->total ? 1.0 / (double)dv->n_el : 1.0;
                if (tuned) t->dM = t->dk * e->mass / e->k;
                break;
            case DV_C: t->dc = dv->total ? 1.0 / (double)dv->n_el : 1.0; break;
            case DV_ETA: t->deta = 1; break;
            case DV_RHO:
                t->drho = 1;
                t->dj = dv->j_uniform ? -2 * (1 - e->rho) / 3 : 0;
                if (tuned) t->dM = -e->mass * (2 * e->rho - 1 + t->dj) / f;
                break;
            case DV_J:
                t->dj = 1;
                if (tuned) t->dM = -e->mass / f;
                break;
            case DV_MASS: t->dM = 1; break;
            case DV_TUNE: t->dM = -2 * e->mass / e->tune_omega; break;
            case DV_LAMBDA: t->dlam = 1; break;
            case DV_M3: t->dm3 = 1; break;
            case DV_ETA3: t->deta3 = 1; break;
            case DV_X: case DV_Y: case DV_Z: {
                int a = (int)(dv->field - DV_X);
                t->dP[a] = dv->mirror ? sgn(e0->point[a] - dv->origin) : 1.0;
                break;
            }
            default: break;
            }
            /* A dual bar tuned by its notches (its targets are not design
             * fields: the setup refuses tune) moves M and K3 (M3 given) or
             * M and M3 (K3 given) with K, rho, j, lambda and M3. */
            if (e->kind == ISO_ELEMENT_DUAL_BAR && e->tune_omega2 > 0) {
                double df = (2 * e->rho - 1) * t->drho + t->dj;
                if (e0->m3 > 0) dual_tune_partials(e, t->dk, df, t->dlam, t->dm3, &t->dM, &t->dk3);
                else dual_tune_partials_k3(e, t->dk, df, t->dlam, &t->dM, &t->dm3);
            }
        }
    }
}

static double complex cdot(const double *r, const double *z, size_t n)
{
    double re = 0, im = 0;
    for (size_t i = 0; i < n; i++) {
        re += r[i] * z[2 * i];
        im += r[i] * z[2 * i + 1];
    }
    return re + im * _Complex_I;
}

/* The element rows of the current design, once per evaluation (they change
 * with the design only): ga over the upper body's 6 DOF, gb over the lower's. */
static void cache_rows(iso_objective *o)
{
    for (size_t ei = 0; ei < o->ne; ei++) {
        o->touched[ei] = 0;
        for (size_t k = 0; k < o->nv && !o->touched[ei]; k++) {
            const dpar *t = &o->tan[k * o->ne + ei];
            o->touched[ei] = dpar_moves(t);
        }
        if (!o->touched[ei]) continue;
        /* The variables that move this element, and their point moves' dP x e. */
        const iso_element *el = iso_model_element(o->model, ei);
        o->nevk[ei] = 0;
        for (size_t k = 0; k < o->nv; k++) {
            const dpar *t = &o->tan[k * o->ne + ei];
            if (!dpar_moves(t)) continue;
            o->evk[ei * o->nv + o->nevk[ei]++] = k;
            if (t->dP[0] != 0 || t->dP[1] != 0 || t->dP[2] != 0)
                iso_cross(t->dP, el->dir, o->dpe + 3 * (ei * o->nv + k));
        }
        double *r = o->erows + 12 * ei;
        iso_element_rows(iso_model_element(o->model, ei), o->def.upper.cg, o->def.lower.cg, r, r + 6);
        /* A variant's lower cg moves the rows on the lower body. */
        for (size_t v = 1; v < o->n_var; v++) {
            double *rv = o->var[v].erows + 12 * ei;
            iso_element_rows(iso_model_element(o->model, ei), o->def.upper.cg, o->var[v].def.lower.cg, rv, rv + 6);
        }
    }
}

/* r . z over 6 entries of a complex interleaved vector starting at DOF off. */
static double complex cdot6(const double *r, const double *z, size_t off)
{
    double re = 0, im = 0;
    for (int i = 0; i < 6; i++) {
        re += r[i] * z[2 * (off + i)];
        im += r[i] * z[2 * (off + i) + 1];
    }
    return re + im * _Complex_I;
}

/* l^T (dA/dv_k) q summed over elements, for every k, at frequency w and
 * w2 = w^2, on a damped model (undamped ones and the eigenvalue form take
 * dA_form_re). l, q complex interleaved (length n). out: nv values.
 * A dual bar adds its absorber: M3 moves t3 = (1 - lambda) ga + lambda gb
 * + e_z3 (z3 = the model's dual_dof, after the bodies' 12), so with
 * lz = l[z3], l.t3 = (1 - lambda) la + lambda lb + lz and
 *     d(l.t3) = dlambda (lb - la) + (1 - lambda) l.dga + lambda l.dgb,
 *     l^T dA_3 q = [dK3 (1 + i eta3) + i K3 deta3] lz qz
 *                  - w^2 [dM3 (l.t3)(q.t3) + M3 (d(l.t3)(q.t3) + (l.t3) d(q.t3))]
 * (K_I gains eta3 K3 at z3; C3 is not a design field, so no i w dC3 lz qz).
 * K3 acts on z3 alone, so a point move reaches the absorber through t3 only. */
static void dA_form(iso_objective *o, const double *erows, const double *l, const double *q, double w, double w2,
                    double complex *out)
{
    for (size_t k = 0; k < o->nv; k++) out[k] = 0;
    for (size_t ei = 0; ei < o->ne; ei++) {
        if (!o->touched[ei]) continue;
        const iso_element *e = iso_model_element(o->model, ei);
        const double *ga = erows + 12 * ei, *gb = ga + 6;
        /* a-side and b-side projections of l and q */
        double complex la = cdot6(ga, l, 0), lb = cdot6(gb, l, ISO_BODY_DOF), qa = cdot6(ga, q, 0),
                       qb = cdot6(gb, q, ISO_BODY_DOF);
        double complex lt = la - lb, qt = qa - qb;
        double rho = e->rho, j = e->j, M = e->kind == ISO_ELEMENT_SPRING ? 0 : e->mass;
        double complex lu = (1 - rho) * la + rho * lb, qu = (1 - rho) * qa + rho * qb;
        double complex kc = e->k * (1 + _Complex_I * e->eta) + _Complex_I * w * e->c;
        /* A dual bar's absorber: l.t3 = (1 - lambda) la + lambda lb + l_z3. */
        double lam = e->lambda;
        double complex lz = 0, qz = 0, lt3 = 0, qt3 = 0;
        if (e->kind == ISO_ELEMENT_DUAL_BAR) {
            size_t z3 = o->model->dual_dof[ei];
            lz = l[2 * z3] + _Complex_I * l[2 * z3 + 1];
            qz = q[2 * z3] + _Complex_I * q[2 * z3 + 1];
            lt3 = (1 - lam) * la + lam * lb + lz;
            qt3 = (1 - lam) * qa + lam * qb + qz;
        }
        /* A point move dP turns (P - c) x e by dP x e on both bodies' rotation
         * slots: l.dga = (dP x e).l_R,rot and l.dgb = (dP x e).l_F,rot. Only
         * the variables that move the element: the others add zeros. */
        for (size_t kk = 0; kk < o->nevk[ei]; kk++) {
            size_t k = o->evk[ei * o->nv + kk];
            const dpar *t = &o->tan[k * o->ne + ei];
            double complex ldt = 0, qdt = 0, ldga = 0, qdga = 0, ldgb = 0, qdgb = 0;
            if (t->dP[0] != 0 || t->dP[1] != 0 || t->dP[2] != 0) {
                const double *r = o->dpe + 3 * (ei * o->nv + k);
                for (int a = 0; a < 3; a++) {
                    double complex lR = l[2 * (3 + a)] + _Complex_I * l[2 * (3 + a) + 1];
                    double complex lF = l[2 * (9 + a)] + _Complex_I * l[2 * (9 + a) + 1];
                    double complex qR = q[2 * (3 + a)] + _Complex_I * q[2 * (3 + a) + 1];
                    double complex qF = q[2 * (9 + a)] + _Complex_I * q[2 * (9 + a) + 1];
                    ldga += r[a] * lR;
                    ldgb += r[a] * lF;
                    qdga += r[a] * qR;
                    qdgb += r[a] * qF;
                }
                ldt = ldga - ldgb;
                qdt = qdga - qdgb;
            }
            /* du = (1 - rho) dga + rho dgb + drho (gb - ga) */
            double complex ldu = (1 - rho) * ldga + rho * ldgb - t->drho * lt;
            double complex qdu = (1 - rho) * qdga + rho * qdgb - t->drho * qt;
            double complex dkc = t->dk * (1 + _Complex_I * e->eta) + _Complex_I * e->k * t->deta +
                                 _Complex_I * w * t->dc;
            double complex dK = dkc * lt * qt + kc * (ldt * qt + lt * qdt);
            double complex dMf = 0;
            if (e->kind != ISO_ELEMENT_SPRING)
                dMf = t->dM * (lu * qu + j * lt * qt) +
                      M * (ldu * qu + lu * qdu + t->dj * lt * qt + j * (ldt * qt + lt * qdt));
            if (e->kind == ISO_ELEMENT_DUAL_BAR) {
                /* d(l.t3) = dlambda (lb - la) + (1 - lambda) l.dga + lambda l.dgb */
                double complex ldt3 = t->dlam * (lb - la) + (1 - lam) * ldga + lam * ldgb;
                double complex qdt3 = t->dlam * (qb - qa) + (1 - lam) * qdga + lam * qdgb;
                dK += (t->dk3 * (1 + _Complex_I * e->eta3) + _Complex_I * e->k3 * t->deta3) * lz * qz;
                dMf += t->dm3 * lt3 * qt3 + e->m3 * (ldt3 * qt3 + lt3 * qdt3);
            }
            out[k] += dK - w2 * dMf;
        }
    }
}

/* r . z over 6 entries of a real vector with stride s starting at DOF off. */
static double rdot6(const double *r, const double *z, size_t s, size_t off)
{
    double re = 0;
    for (int i = 0; i < 6; i++) re += r[i] * z[s * (off + i)];
    return re;
}

/* dA_form for real l and q (read with strides ls, qs: 2 for the real parts
 * of complex interleaved vectors, 1 for a mode shape), on an undamped model:
 * there A(w) = K - w^2 M and its loads are real, so q and l are real and
 * only Re(l^T dA q) enters ln E and lambda. Every complex product of the
 * general form has an operand with a zero imaginary part, so its real part
 * is the real product: the same operations in the same order give the same
 * bits as Re of dA_form at a quarter of the work, and without the complex
 * multiplications' NaN checks. out: nv real values. */
static void dA_form_re(iso_objective *o, const double *erows, const double *l, size_t ls, const double *q,
                       size_t qs, double w2, double *out)
{
    for (size_t k = 0; k < o->nv; k++) out[k] = 0;
    for (size_t ei = 0; ei < o->ne; ei++) {
        if (!o->touched[ei]) continue;
        const iso_element *e = iso_model_element(o->model, ei);
        const double *ga = erows + 12 * ei, *gb = ga + 6;
        double la = rdot6(ga, l, ls, 0), lb = rdot6(gb, l, ls, ISO_BODY_DOF), qa = rdot6(ga, q, qs, 0),
               qb = rdot6(gb, q, qs, ISO_BODY_DOF);
        double lt = la - lb, qt = qa - qb;
        double rho = e->rho, j = e->j, M = e->kind == ISO_ELEMENT_SPRING ? 0 : e->mass;
        double lu = (1 - rho) * la + rho * lb, qu = (1 - rho) * qa + rho * qb;
        double kc = e->k;
        /* A dual bar's absorber (as in dA_form; the eigenvalue form and an
         * undamped model have no K_I or C). */
        double lam = e->lambda, lz = 0, qz = 0, lt3 = 0, qt3 = 0;
        if (e->kind == ISO_ELEMENT_DUAL_BAR) {
            size_t z3 = o->model->dual_dof[ei];
            lz = l[ls * z3];
            qz = q[qs * z3];
            lt3 = (1 - lam) * la + lam * lb + lz;
            qt3 = (1 - lam) * qa + lam * qb + qz;
        }
        /* Only the variables that move the element: the others add zeros. */
        for (size_t kk = 0; kk < o->nevk[ei]; kk++) {
            size_t k = o->evk[ei * o->nv + kk];
            const dpar *t = &o->tan[k * o->ne + ei];
            double ldt = 0, qdt = 0, ldga = 0, qdga = 0, ldgb = 0, qdgb = 0;
            if (t->dP[0] != 0 || t->dP[1] != 0 || t->dP[2] != 0) {
                const double *r = o->dpe + 3 * (ei * o->nv + k);
                for (int a = 0; a < 3; a++) {
                    ldga += r[a] * l[ls * (3 + a)];
                    ldgb += r[a] * l[ls * (9 + a)];
                    qdga += r[a] * q[qs * (3 + a)];
                    qdgb += r[a] * q[qs * (9 + a)];
                }
                ldt = ldga - ldgb;
                qdt = qdga - qdgb;
            }
            double ldu = (1 - rho) * ldga + rho * ldgb - t->drho * lt;
            double qdu = (1 - rho) * qdga + rho * qdgb - t->drho * qt;
            double dK = t->dk * lt * qt + kc * (ldt * qt + lt * qdt);
            double dMf = 0;
            if (e->kind != ISO_ELEMENT_SPRING)
                dMf = t->dM * (lu * qu + j * lt * qt) +
                      M * (ldu * qu + lu * qdu + t->dj * lt * qt + j * (ldt * qt + lt * qdt));
            if (e->kind == ISO_ELEMENT_DUAL_BAR) {
                double ldt3 = t->dlam * (lb - la) + (1 - lam) * ldga + lam * ldgb;
                double qdt3 = t->dlam * (qb - qa) + (1 - lam) * qdga + lam * qdgb;
                dK += t->dk3 * lz * qz;
                dMf += t->dm3 * lt3 * qt3 + e->m3 * (ldt3 * qt3 + lt3 * qdt3);
            }
            out[k] += dK - w2 * dMf;
        }
    }
}

/* Factor A(w) and solve the needed right-hand sides: the unit hub loads
 * (responses q) and the response rows (adjoints l; A is symmetric, so
 * A^T l = c is A l = c). */
static iso_status factor_solve(iso_objective *o, const harm *h)
{
    const iso_model *m = o->var[h->var].model;
    size_t n = o->n, nr = 0;
    double *dst[3 + ISO_NDIR];
    const double *src[3 + ISO_NDIR];
    for (int l = 0; l < 3; l++)
        if (h->need_load[l]) {
            dst[nr] = o->Q + (size_t)l * 2 * n;
            src[nr++] = iso_model_hub_load(m, l);
        }
    for (int d = 0; d < ISO_NDIR; d++)
        if (h->need_dir[d]) {
            dst[nr] = o->L + (size_t)d * 2 * n;
            src[nr++] = iso_model_response_row(m, d);
        }
    /* The one frequency-response core (frf.c): real LU when undamped. */
    iso_status st = iso_frf_factor(&o->frf, m->M, m->K, m->C, m->KI, iso_model_is_damped(m), h->omega);
    if (st != ISO_OK) return st;
    return iso_frf_solve_real_rhs(&o->frf, src, dst, nr);
}


/* ln E and d lnE/dv at harmonic h, direction d (after factor_solve). */
static void log_effectivity(iso_objective *o, const harm *h, int d, double *lnE, double *grad,
                            double complex *work)
{
    size_t n = o->n;
    int L = iso_load_of_dir[d];
    const variant *va = &o->var[h->var];
    const double *q = o->Q + (size_t)L * 2 * n, *l = o->L + (size_t)d * 2 * n;
    double complex out = cdot(iso_model_response_row(va->model, d), q, n);
    double mag2 = creal(out) * creal(out) + cimag(out) * cimag(out);
    double w2 = h->omega * h->omega;
    *lnE = log(va->rig_h[L][d] / w2) - 0.5 * log(mag2);
    if (!grad) return;
    if (o->frf.real) {
        /* Undamped: q, l and o are real (dA_form_re). */
        double *wr = (double *)work;
        dA_form_re(o, va->erows, l, 2, q, 2, w2, wr);
        for (size_t k = 0; k < o->nv; k++) grad[k] = -(creal(out) * -wr[k]) / mag2 * o->dvdx[k];
        return;
    }
    dA_form(o, va->erows, l, q, h->omega, w2, work);
    for (size_t k = 0; k < o->nv; k++) {
        double complex dout = -work[k];
        /* d ln E = -Re(conj(o) do) / |o|^2, then dv/dx */
        grad[k] = -creal(conj(out) * dout) / mag2 * o->dvdx[k];
    }
}

static size_t harm_index(iso_objective *o, double omega, int var)
{
    for (size_t i = 0; i < o->nh; i++)
        if (o->h[i].var == var && fabs(o->h[i].omega - omega) <= 1e-12 * omega) return i;
    return (size_t)-1;
}


/* Scalars per quantity scalar of an item: one per condition when a
 * constraint is taken at its worst case, else one. */
static size_t item_ncs(const design_item *it) { return it->agg == COND_WORST && it->nc > 1 ? it->nc : 1; }

/* The function tables of m scalar constraints (plus the objective terms):
 * values, gradients, and each constraint's item, index within it (the
 * notch for bench items that name one) and condition. */

static iso_status alloc_functions(iso_objective *o, size_t m)
{
    const design_desc *d = o->d;
    o->con_item = calloc(m ? m : 1, sizeof *o->con_item);
    o->con_index = calloc(m ? m : 1, sizeof *o->con_index);
    o->con_cond = calloc(m ? m : 1, sizeof *o->con_cond);
    o->agg_s = calloc(d->n_obj ? d->n_obj : 1, sizeof *o->agg_s);
    if (!o->con_cond || !o->agg_s) return ISO_ERR_NOMEM;
    o->nf = d->n_obj + m;
    o->fv = calloc(o->nf * (1 + o->nv), sizeof *o->fv);
    o->obj_scale = calloc(d->n_obj ? d->n_obj : 1, sizeof *o->obj_scale);
    o->slot = calloc(o->nf ? o->nf : 1, sizeof *o->slot);
    if (!o->con_item || !o->con_index || !o->fv || !o->obj_scale || !o->slot) return ISO_ERR_NOMEM;
    o->fg = o->fv + o->nf;
    for (size_t i = 0; i < d->n_con; i++) {
        /* Condition-major: scalar r of the item is condition r / K, index r % K. */
        size_t first = o->con_first[i], cnt = o->con_first[i + 1] - first, K = cnt / item_ncs(&d->con[i]);
        for (size_t s = first; s < first + cnt; s++) {
            o->con_item[s] = i;
            o->con_index[s] = d->con[i].notch ? d->con[i].notch - 1 : (int)((s - first) % K);
            o->con_cond[s] = (s - first) / K;
        }
    }
    for (size_t i = 0; i < d->n_obj; i++) o->obj_scale[i] = 1;
    return ISO_OK;
}

/* The problem's face for the design variables: names, [0, 1] bounds, start. */
static void fill_vars(iso_problem *p, const iso_objective *o)
{
    for (size_t k = 0; k < o->nv; k++) {
        const design_var *dv = &o->d->vars[k];
        iso_fmt(p->vname[k], sizeof p->vname[k], "%s", dv->name);
        p->lo[k] = 0;
        p->hi[k] = dv->hi > dv->lo ? 1 : 0;
        p->x0[k] = scale_of(dv, dv->v0);
    }
}

/* Scalars of constraint item c (its quantity's count). */
static size_t item_count(const iso_objective *o, const design_item *c, size_t n_el_modes)
{
    switch (c->qd->count) {
    case QC_MODES: return n_el_modes;
    case QC_BARS: return o->n_bars;
    case QC_NOTCHES: return c->notch ? 1 : (size_t)o->n_notch;
    case QC_ELEMENTS: return o->ne;
    default: return 1;
    }
}

static int same_change(double dm, const double cg[3], const variant *v)
{
    return dm == v->dm && cg[0] == v->cg_shift[0] && cg[1] == v->cg_shift[1] && cg[2] == v->cg_shift[2];
}

/* The problem's operating conditions: [0] the nominal one, which every
 * item takes unless it names a set; a speed band [lo, hi] with n points is
 * n rotor-speed conditions lo + (hi - lo) k / (n - 1), taken by soft-min;
 * an item taken over the spec's conditions (over:) gets its own copies of
 * them, less those that give its quantity the same value (same speed and
 * variant as far as the quantity depends on them). The model variants: [0]
 * the nominal, then one per distinct (lower mass change, cg shift). */
static iso_status build_conditions(iso_objective *o)
{
    size_t n = 1;
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t i = 0, ni = pass ? o->dd.n_con : o->dd.n_obj; i < ni; i++) {
            const design_item *it = pass ? &o->dd.con[i] : &o->dd.obj[i];
            if (it->qd->keys & QK_BAND) n += (size_t)it->band_points;
            for (size_t k = 0; k < o->dd.n_conds; k++) n += (it->over >> k) & 1u;
        }
    o->cond = calloc(n, sizeof *o->cond);
    o->var = calloc(1 + o->dd.n_conds, sizeof *o->var);
    if (!o->cond || !o->var) return ISO_ERR_NOMEM;
    o->n_var = 1;
    int cvar[ISO_MAX_CONDITIONS];
    /* Only the conditions that some item takes get a variant: the others
     * would be built and solved every evaluation for nothing. */
    unsigned used = 0;
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t i = 0, ni = pass ? o->dd.n_con : o->dd.n_obj; i < ni; i++) {
            const design_item *it = pass ? &o->dd.con[i] : &o->dd.obj[i];
            if (!(it->qd->keys & QK_BAND)) used |= it->over;
        }
    for (size_t k = 0; k < o->dd.n_conds; k++) {
        const iso_condition *c = &o->dd.conds[k];
        cvar[k] = 0;
        if (!((used >> k) & 1u)) continue;
        size_t v = 0;
        while (v < o->n_var && !same_change(c->lower_mass_change, c->cg_shift, &o->var[v])) v++;
        if (v == o->n_var) {
            variant *va = &o->var[o->n_var++];
            va->dm = c->lower_mass_change;
            memcpy(va->cg_shift, c->cg_shift, sizeof va->cg_shift);
        }
        cvar[k] = (int)v;
    }
    o->cond[0].speed_factor = 1;
    o->cond[0].weight = 1;
    o->n_cond = 1;
    o->max_nc = 1;
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t i = 0, ni = pass ? o->dd.n_con : o->dd.n_obj; i < ni; i++) {
            design_item *it = pass ? &o->dd.con[i] : &o->dd.obj[i];
            it->c0 = 0;
            it->nc = 1;
            it->agg = COND_ONE;
            if (it->qd->keys & QK_BAND) {
                it->agg = COND_SOFTMIN;
                it->c0 = o->n_cond;
                it->nc = (size_t)it->band_points;
                for (int k = 0; k < it->band_points; k++) {
                    iso_condition *c = &o->cond[o->n_cond++];
                    c->speed_factor = it->band[0] + (it->band[1] - it->band[0]) * k / (double)(it->band_points - 1);
                    c->weight = 1;
                }
                continue;
            }
            if (!it->over) continue;
            unsigned dep = it->qd->cond_dep;
            it->agg = it->aggregate;
            it->c0 = o->n_cond;
            it->nc = 0;
            for (size_t k = 0; k < o->dd.n_conds; k++) {
                if (!((it->over >> k) & 1u)) continue;
                iso_condition c = o->dd.conds[k];
                c.var = cvar[k];
                /* A condition that gives the item's quantity the same value
                 * as an earlier one is dropped from the item, and its weight
                 * goes to that one: the weighted mean sum w_c v_c / sum w_c
                 * is then unchanged (dropping the weight with it moved the
                 * mean toward the other conditions: a 1 + 3 + 1 weighting of
                 * nominal, a speed condition of the nominal variant and a
                 * heavier one read (d_0 + d_h)/2 for the static deflection
                 * instead of (4 d_0 + d_h)/5). */
                int dup = 0;
                for (size_t j = it->c0; j < it->c0 + it->nc && !dup; j++) {
                    dup = (!(dep & QD_SPEED) || o->cond[j].speed_factor == c.speed_factor) &&
                          (!(dep & QD_VARIANT) || o->cond[j].var == c.var);
                    if (dup) o->cond[j].weight += c.weight;
                }
                if (dup) continue;
                o->cond[o->n_cond++] = c;
                it->nc++;
            }
            if (it->nc > o->max_nc) o->max_nc = it->nc;
        }
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t i = 0, ni = pass ? o->dd.n_con : o->dd.n_obj; i < ni; i++) {
            const design_item *it = pass ? &o->dd.con[i] : &o->dd.obj[i];
            if (it->qd->count != QC_MODES && !(it->qd->keys & QK_MODES)) continue;
            for (size_t c = it->c0; c < it->c0 + it->nc; c++) o->var[o->cond[c].var].modes_used = 1;
        }
    return ISO_OK;
}

/* Variant v's definition: the nominal one with its lower body moved and
 * loaded (design.h, iso_condition) and the reference aircraft rebuilt from
 * the two bodies (the spec's parallel-axis convention). */
static void variant_def(const iso_objective *o, variant *va)
{
    va->def = o->def;
    iso_body *R = &va->def.upper, *F = &va->def.lower, *S = &va->def.reference;
    for (int a = 0; a < 3; a++) F->cg[a] += va->cg_shift[a];
    F->mass += va->dm;
    iso_body air;
    int pa_diag = 0;
    if (!iso_spec_aircraft_form(o->spec, &air, &pa_diag)) pa_diag = 0;
    /* m_S = m_R + m_F, c_S = (m_R c_R + m_F c_F) / m_S,
     * I_S = I_R + I_F + pa(m_R, c_R - c_S) + pa(m_F, c_F - c_S). */
    double dR[3], dF[3], pa[9] = {0};
    S->mass = R->mass + F->mass;
    for (int a = 0; a < 3; a++) {
        S->cg[a] = (R->mass * R->cg[a] + F->mass * F->cg[a]) / S->mass;
        dR[a] = R->cg[a] - S->cg[a];
        dF[a] = F->cg[a] - S->cg[a];
    }
    iso_parallel_axis_add(pa, R->mass, dR);
    iso_parallel_axis_add(pa, F->mass, dF);
    if (pa_diag) pa[1] = pa[2] = pa[3] = pa[5] = pa[6] = pa[7] = 0;
    for (int i = 0; i < 9; i++) S->inertia[i] = R->inertia[i] + F->inertia[i] + pa[i];
    va->m_lower = F->mass;
}

/* Each scalar function's item, quantity, index and harmonic (after the
 * harmonics are set up; the dual bar's reachability has no item). */
static void fill_slots(iso_objective *o, size_t m)
{
    const design_desc *d = o->d;
    for (size_t i = 0; i < d->n_obj; i++) {
        qty_slot *sl = &o->slot[i];
        sl->it = &d->obj[i];
        sl->qd = sl->it->qd;
        sl->index = -1;
        sl->h = sl->it->h0;
        sl->cond = sl->it->c0;
    }
    for (size_t s = 0; s < m; s++) {
        qty_slot *sl = &o->slot[d->n_obj + s];
        if (o->bench_mode && (int)s == o->reach_con) continue;
        sl->it = &d->con[o->con_item[s]];
        sl->qd = sl->it->qd;
        sl->index = o->con_index[s];
        /* Worst case: this scalar's condition; weighted: all of the item's. */
        size_t j = o->bench_mode ? 0 : o->con_cond[s];
        sl->h = sl->it->h0 + (sl->qd->harmonics ? j : 0);
        sl->cond = sl->it->c0 + j;
        sl->weighted = sl->it->agg == COND_WEIGHTED && sl->it->nc > 1;
    }
}

static void name_constraints(iso_problem *p, const iso_objective *o)
{
    /* Limits in the units the report's table shows them in. */
    iso_disp_units du = iso_display_units(o->spec);
    iso_name_units nu = {du.defl, du.defl_f, du.force, du.force_f};
    for (size_t s = 0; s < p->m; s++) {
        const qty_slot *sl = &o->slot[o->d->n_obj + s];
        if (o->bench_mode && (int)s == o->reach_con) {
            iso_fmt(p->cname[s], sizeof p->cname[s], "dual-bar targets reachable: 1 - 4 s1 s2 / B^2 >= 0.02");
            continue;
        }
        const char *el = sl->qd->count == QC_BARS       ? o->el0[o->bar_idx[sl->index]].name
                         : sl->qd->count == QC_ELEMENTS ? o->el0[sl->index].name
                                                        : NULL;
        iso_quantity_name(sl->qd, sl->it, sl->index, el, &nu, p->cname[s], sizeof p->cname[s]);
        if (!sl->it->over || o->bench_mode) continue;
        size_t len = strlen(p->cname[s]);
        if (sl->weighted)
            iso_fmt(p->cname[s] + len, sizeof p->cname[s] - len, " [weighted over %zu]", sl->it->nc);
        else
            iso_fmt(p->cname[s] + len, sizeof p->cname[s] - len, " [%s]", o->cond[sl->cond].name);
    }
}

/* Objective terms marked scaled are divided by their size at the start. */
static void start_scales(iso_objective *o)
{
    for (size_t i = 0; i < o->d->n_obj; i++)
        if (o->slot[i].qd->keys & QK_SCALED) o->obj_scale[i] = fabs(o->fv[i]) > 0 ? fabs(o->fv[i]) : 1;
}

/* ------------------------------------------------------------------------ */
/* Bench problems: TR with forward-mode derivatives.                        */

/* d|TR|/dp (along dt, omega fixed) and d|TR|/domega at omega. */
static void tr_partials(const iso_objective *o, const iso_element *u, double w, const dparb *dt,
                        double *dp, double *dwp)
{
    static const dparb zero;
    double a[4], b[4];
    iso_bench_tr_dual(&o->bench, u, w, dt, 0, a);
    iso_bench_tr_dual(&o->bench, u, w, &zero, 1, b);
    double mag = hypot(a[0], a[1]);
    /* d|TR| = Re(conj(TR) dTR) / |TR| */
    *dp = (a[0] * a[2] + a[1] * a[3]) / mag;
    *dwp = (b[0] * b[2] + b[1] * b[3]) / mag;
}

/* Derivatives of the prepared unit's parameters along design variable k:
 * the direct field, then the tuned masses. A tuned bar keeps
 * M = K / (w_t^2 f); a dual bar tuned by its notches with M3 given keeps the
 * closed form of iso_dual_bar_tune (dual_tune_partials). */
static void bench_tangent(const iso_objective *o, size_t k, const iso_element *u, dparb *t)
{
    const design_var *dv = &o->d->vars[k];
    memset(t, 0, sizeof *t);
    switch (dv->field) {
    case DV_K: t->dk = 1; break;
    case DV_C: t->dc = 1; break;
    case DV_ETA: t->deta = 1; break;
    case DV_RHO:
        t->drho = 1;
        t->dj = dv->j_uniform ? -2 * (1 - u->rho) / 3 : 0;
        break;
    case DV_J: t->dj = 1; break;
    case DV_MASS: t->dM = 1; break;
    case DV_LAMBDA: t->dlam = 1; break;
    case DV_M3: t->dm3 = 1; break;
    case DV_ETA3: t->deta3 = 1; break;
    default: break;
    }
    if (u->kind == ISO_ELEMENT_SPRING) return;
    double f = u->rho * (u->rho - 1) + u->j, df = (2 * u->rho - 1) * t->drho + t->dj;
    if (u->kind == ISO_ELEMENT_BAR && u->tune_omega > 0) {
        t->dM = u->mass * (t->dk / u->k - df / f);
        return;
    }
    if (u->kind == ISO_ELEMENT_DUAL_BAR && u->tune_omega2 > 0)
        dual_tune_partials(u, t->dk, df, t->dlam, t->dm3, &t->dM, &t->dk3);
}

static void eval_functions(iso_problem *p, iso_objective *o, int want_grad, double *f, double *grad, double *g,
                           double *jac);

static iso_status bench_eval(iso_problem *p, const double *x, double *f, double *grad, double *g,
                             double *jac)
{
    iso_objective *o = p->obj;
    const design_desc *d = o->d;
    size_t nv = o->nv;
    for (size_t k = 0; k < nv; k++) unscale(&d->vars[k], fmin(fmax(x[k], 0.0), 1.0), &o->v[k], &o->dvdx[k]);
    apply(o);
    iso_bench_def b = o->bench;
    b.unit = o->el[0];
    iso_status st = iso_tr_setup_bench(o->tr, &b);
    if (st != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "design does not build: %s", iso_tr_message(o->tr));
        return st;
    }
    o->bench.output_mass = b.output_mass;
    const iso_element *u = iso_tr_unit(o->tr);
    iso_tr_result r;
    if ((st = iso_tr_analyze(o->tr, NULL, &r)) != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "%s", iso_tr_message(o->tr));
        return st;
    }
    if (r.n_notches != o->n_notch) {
        iso_fmt(p->msg, sizeof p->msg, "the design has %d notches, the start %d", r.n_notches, o->n_notch);
        return ISO_ERR_SINGULAR;
    }
    double W = o->gravity * (u->mass + (u->kind == ISO_ELEMENT_DUAL_BAR ? u->m3 : 0));
    dparb *t = o->btan;
    for (size_t k = 0; k < nv; k++) bench_tangent(o, k, u, &t[k]);
    /* Figures per notch: bucket width and TR at the notch, with gradients. */
    double bw[2], trn[2], *dbw[2] = {o->dbw, o->dbw + nv}, *dtrn[2] = {o->dtrn, o->dtrn + nv};
    for (int q = 0; q < r.n_notches; q++) {
        double wn = r.notch_hz[q] * ISO_HZ, lo = r.bucket_lo_hz[q] * ISO_HZ, hi = r.bucket_hi_hz[q] * ISO_HZ;
        bw[q] = r.bucket_width_fraction[q];
        trn[q] = r.tr_at_notch[q];
        for (size_t k = 0; k < nv; k++) {
            double dp, dw;
            tr_partials(o, u, wn, &t[k], &dp, &dw);
            dtrn[q][k] = dp * o->dvdx[k];
            dbw[q][k] = 0;
            if (isfinite(bw[q]) && bw[q] > 0) {
                /* Edge: |TR(w_e, p)| = level, so dw_e/dp = -(d|TR|/dp) / (d|TR|/dw). */
                double dpl, dwl, dph, dwh;
                tr_partials(o, u, lo, &t[k], &dpl, &dwl);
                tr_partials(o, u, hi, &t[k], &dph, &dwh);
                dbw[q][k] = (-dph / dwh + dpl / dwl) / wn * o->dvdx[k];
            }
        }
        if (!isfinite(bw[q])) {
            iso_fmt(p->msg, sizeof p->msg, "notch %d's bucket edge lies outside the search range", q + 1);
            return ISO_ERR_SINGULAR;
        }
    }
    double *dW = o->dW;
    for (size_t k = 0; k < nv; k++) dW[k] = o->gravity * (t[k].dM + t[k].dm3) * o->dvdx[k];
    /* Reachability of the dual bar's targets: D = 1 - 4 P / B^2 >= margin keeps
     * the bar's own notch and the absorber's frequency apart (at D = 0 they
     * coincide at sqrt(s1 s2) and the tuning derivatives are unbounded). */
    double D = 1, *dD = o->dD;
    memset(dD, 0, nv * sizeof *dD);
    if (o->reach_con >= 0) {
        double P = dual_tune_p(u), dB;
        double B = dual_tune_b(u, 0, 0, 0, &dB);
        D = 1 - 4 * P / (B * B);
        for (size_t k = 0; k < nv; k++) {
            dual_tune_b(u, t[k].dk, t[k].dlam, t[k].dm3, &dB);
            dD[k] = 8 * P / (B * B * B) * dB * o->dvdx[k];
        }
    }
    o->W = W;
    o->D = D;
    for (int q = 0; q < r.n_notches; q++) {
        o->bw[q] = bw[q];
        o->trn[q] = trn[q];
    }
    eval_functions(p, o, grad != NULL || jac != NULL, f, grad, g, jac);
    return ISO_OK;
}

static iso_status bench_setup(iso_problem *p, iso_objective *o)
{
    const design_desc *d = o->d;
    o->bench_mode = 1;
    o->bench = *iso_spec_bench(o->spec);
    o->ne = 1;
    o->nv = d->n_vars;
    o->gravity = o->cas->gravity;
    o->el0 = malloc(sizeof *o->el0);
    o->el = malloc(sizeof *o->el);
    o->v = calloc(2 * o->nv, sizeof *o->v);
    o->tr = iso_tr_create();
    o->ddelta = calloc(8 * o->nv, sizeof *o->ddelta);
    o->btan = calloc(o->nv, sizeof *o->btan);
    if (!o->el0 || !o->el || !o->v || !o->tr || !o->ddelta || !o->btan) return ISO_ERR_NOMEM;
    o->dvdx = o->v + o->nv;
    o->dW = o->ddelta + o->nv;
    o->dbw = o->dW + o->nv;
    o->dtrn = o->dbw + 2 * o->nv;
    o->dD = o->dtrn + 2 * o->nv;
    o->bgr = o->dD + o->nv;
    o->qtmp = o->bgr;
    o->el0[0] = o->bench.unit;
    const iso_element *e = &o->el0[0];
    int tuned = (e->kind == ISO_ELEMENT_BAR && e->tune_omega > 0) ||
                (e->kind == ISO_ELEMENT_DUAL_BAR && e->tune_omega2 > 0 && e->m3 > 0);
    if (!tuned)
        return spec_fail(p, o->spec, d->line, 0, "design", "a bench design problem needs its unit tuned (tune: for "
                         "a bar, notches: with M3 for a dual bar), so the notches stay on their targets");
    for (size_t k = 0; k < o->nv; k++) {
        dv_field fld = d->vars[k].field;
        if (DV_IS_COORD(fld) || fld == DV_TUNE || fld == DV_MASS)
            return spec_fail(p, o->spec, d->vars[k].line, d->vars[k].col, "design.variables", "%s: a bench unit's "
                             "%s is not a design field", d->vars[k].name,
                             fld == DV_TUNE ? "tuning target" : fld == DV_MASS ? "mass (it is tuned)" : "position");
    }
    o->n_notch = e->kind == ISO_ELEMENT_DUAL_BAR ? 2 : 1;
    size_t m = 0;
    o->con_first = calloc(d->n_con + 1, sizeof *o->con_first);
    if (!o->con_first) return ISO_ERR_NOMEM;
    for (size_t i = 0; i < d->n_con; i++) {
        o->con_first[i] = m;
        const design_item *c = &d->con[i];
        if (!(c->qd->con_forms & QF_BENCH))
            return spec_fail(p, o->spec, c->line, c->col, c->key, "not a figure of a bench rig");
        if (c->notch > o->n_notch)
            return spec_fail(p, o->spec, c->line, c->col, c->key, "the unit has %d notch(es)", o->n_notch);
        m += item_count(o, c, 0);
    }
    o->con_first[d->n_con] = m;
    o->reach_con = -1;
    if (e->kind == ISO_ELEMENT_DUAL_BAR) o->reach_con = (int)m++; /* automatic, last */
    iso_status st = alloc_functions(o, m);
    if (st == ISO_OK) st = iso_problem_alloc(p, o->nv, m);
    if (st != ISO_OK) return st;
    fill_vars(p, o);
    fill_slots(o, m);
    name_constraints(p, o);
    p->mode = PROBLEM_SPEC;
    double f0;
    st = bench_eval(p, p->x0, &f0, NULL, NULL, NULL);
    if (st == ISO_OK) st = start_finite(p, o);
    if (st != ISO_OK) {
        p->mode = PROBLEM_NONE;
        return st;
    }
    start_scales(o);
    return ISO_OK;
}

/* ------------------------------------------------------------------------ */


/* The problem's own copy of a design description: the spec's items and
 * variables (their element lists stay the spec's, read-only), plus room
 * for extra constraints and objective terms. */
static iso_status own_desc(iso_objective *o, const design_desc *src, const design_item *extra_con,
                           const design_item *extra_obj)
{
    design_desc *dd = &o->dd;
    *dd = *src;
    size_t nc = src->n_con + (extra_con != NULL), no = src->n_obj + (extra_obj != NULL);
    dd->vars = malloc((src->n_vars ? src->n_vars : 1) * sizeof *dd->vars);
    dd->con = malloc((nc ? nc : 1) * sizeof *dd->con);
    dd->obj = malloc((no ? no : 1) * sizeof *dd->obj);
    if (!dd->vars || !dd->con || !dd->obj) return ISO_ERR_NOMEM;
    memcpy(dd->vars, src->vars, src->n_vars * sizeof *dd->vars);
    if (src->n_con) memcpy(dd->con, src->con, src->n_con * sizeof *dd->con);
    if (src->n_obj) memcpy(dd->obj, src->obj, src->n_obj * sizeof *dd->obj);
    if (extra_con) dd->con[dd->n_con++] = *extra_con;
    if (extra_obj) dd->obj[dd->n_obj++] = *extra_obj;
    o->d = dd;
    return ISO_OK;
}

static iso_status problem_setup(iso_problem *p, const iso_spec *spec, const design_desc *src,
                                const design_item *extra_con, const design_item *extra_obj);

iso_status iso_problem_setup(iso_problem *p, const iso_spec *spec)
{
    if (!p) return ISO_ERR_INVALID;
    iso_problem_clear(p);
    p->msg[0] = 0;
    const design_desc *d = iso_spec_design(spec);
    if (!d) {
        iso_fmt(p->msg, sizeof p->msg, "%s: the spec has no design: section",
                spec ? iso_spec_location_of_error(spec)->file : "(null)");
        return ISO_ERR_INVALID;
    }
    return problem_setup(p, spec, d, NULL, NULL);
}

static iso_status problem_setup(iso_problem *p, const iso_spec *spec, const design_desc *src,
                                const design_item *extra_con, const design_item *extra_obj)
{
    iso_objective *o = calloc(1, sizeof *o);
    if (!o) {
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    p->obj = o;
    o->spec = spec;
    if (own_desc(o, src, extra_con, extra_obj) != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        iso_objective_clear(p);
        return ISO_ERR_NOMEM;
    }
    const design_desc *d = o->d;
    o->cas = iso_spec_case(spec);
    if (iso_spec_bench(spec)) {
        iso_status bs = bench_setup(p, o);
        if (bs != ISO_OK) {
            if (bs == ISO_ERR_NOMEM) iso_fmt(p->msg, sizeof p->msg, "out of memory");
            iso_objective_clear(p);
        }
        p->evals = 0;
        return bs;
    }
    o->def = *iso_spec_model_def(spec);
    o->ne = o->def.n_elements;
    o->nv = d->n_vars;
    o->gravity = o->cas->gravity;
    o->m_lower = o->def.lower.mass;
    iso_status st0;
    /* Dual bars (the spec reader refuses this first): the notch targets
     * are not design fields (tangents() holds them fixed). */
    for (size_t k = 0; k < o->nv; k++)
        for (size_t s = 0; s < d->vars[k].n_el; s++) {
            const iso_element *e = &o->def.elements[d->vars[k].el[s]];
            if (e->kind == ISO_ELEMENT_DUAL_BAR && d->vars[k].field == DV_TUNE) {
                st0 = spec_fail(p, spec, d->vars[k].line, d->vars[k].col, "design.variables",
                                "%s: \"%s\" is a dual bar: its notches are fixed targets, not design fields",
                                d->vars[k].name, e->name);
                goto fail_st0;
            }
        }
    o->el0 = malloc(o->ne * sizeof *o->el0);
    o->el = malloc(o->ne * sizeof *o->el);
    o->tan = calloc(o->nv * o->ne, sizeof *o->tan);
    o->v = calloc(2 * o->nv, sizeof *o->v);
    o->bar_idx = calloc(o->ne, sizeof *o->bar_idx);
    o->erows = calloc(12 * (o->ne ? o->ne : 1), sizeof *o->erows);
    o->touched = calloc(o->ne ? o->ne : 1, 1);
    o->evk = calloc((o->ne * o->nv + o->ne) ? o->ne * o->nv + o->ne : 1, sizeof *o->evk);
    o->dpe = calloc(3 * o->ne * o->nv + 1, sizeof *o->dpe);
    if (!o->evk || !o->dpe) goto fail_nomem;
    o->nevk = o->evk + o->ne * o->nv;
    o->model = iso_model_create();
    o->ddelta = calloc(3 * o->nv, sizeof *o->ddelta);
    if (!o->el0 || !o->el || !o->tan || !o->v || !o->bar_idx || !o->erows || !o->touched || !o->model ||
        !o->ddelta)
        goto fail_nomem;
    o->dvdx = o->v + o->nv;
    o->dW = o->ddelta + o->nv;
    o->qtmp = o->dW + o->nv;
    memcpy(o->el0, o->def.elements, o->ne * sizeof *o->el0);
    o->def.elements = o->el;
    for (size_t e = 0; e < o->ne; e++)
        if (o->el0[e].kind != ISO_ELEMENT_SPRING && o->el0[e].shares_mass_with < 0)
            o->bar_idx[o->n_bars++] = e;
    /* Start: the spec's design. */
    for (size_t k = 0; k < o->nv; k++) {
        o->v[k] = d->vars[k].v0;
        o->dvdx[k] = 1;
    }
    apply(o);
    iso_status st = iso_model_build(o->model, &o->def);
    if (st != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "the start design does not build: %s", iso_model_message(o->model));
        goto fail_st;
    }
    o->n = iso_model_ndof(o->model);
    size_t n = o->n;
    /* Rigid compliance magnitudes per load axis (unit hub forces). */
    for (int L = 0; L < 3; L++) {
        double F[3] = {0, 0, 0}, Mo[3] = {0, 0, 0}, h[ISO_NDIR];
        F[L] = 1;
        iso_model_rigid_compliance(o->model, F, Mo, h);
        for (int dd = 0; dd < ISO_NDIR; dd++) o->rig_h[L][dd] = fabs(h[dd]);
    }
    if (o->cas->excitation.kind != ISO_EXCITATION_UNIT_HUB_FORCES) {
        st = spec_fail(p, spec, d->line, 0, "design", "a design problem uses the unit hub forces excitation");
        goto fail_st;
    }
    if (build_conditions(o) != ISO_OK) goto fail_nomem;
    /* Count scalar functions: objective terms (1 each), constraints (expanded,
     * per condition at the worst case). */
    size_t n_el_modes = n - ISO_BODY_DOF;
    size_t m = 0;
    o->con_first = calloc(d->n_con + 1, sizeof *o->con_first);
    if (!o->con_first) goto fail_nomem;
    for (size_t i = 0; i < d->n_con; i++) {
        o->con_first[i] = m;
        const design_item *c = &d->con[i];
        const iso_quantity *qd = c->qd;
        if (!(qd->con_forms & QF_AIRCRAFT)) {
            st = spec_fail(p, spec, c->line, c->col, c->key, "not a figure of an aircraft");
            goto fail_st;
        }
        if ((qd->keys & QK_BARS) && o->n_bars == 0) {
            st = spec_fail(p, spec, c->line, c->col, c->key, "the model has no bars");
            goto fail_st;
        }
        m += item_count(o, c, n_el_modes) * item_ncs(c);
        if (qd->count == QC_MODES || (qd->keys & QK_MODES)) o->need_modes = 1;
    }
    o->con_first[d->n_con] = m;
    if (alloc_functions(o, m) != ISO_OK) goto fail_nomem;
    /* travel and stroke: per call 3 vectors of n and 5 gradients of nv;
     * per variant its shared parts (variant.tc) */
    o->trv = calloc(3 * n + 5 * o->nv + 1, sizeof *o->trv);
    if (!o->trv) goto fail_nomem;
    for (size_t v = 0; v < o->n_var; v++)
        if (!(o->var[v].tc = calloc((n - ISO_BODY_DOF) * (n - ISO_BODY_DOF) + 10 * n + o->nv + 1, sizeof(double))))
            goto fail_nomem;
    /* The model variants beside the nominal: built now and every evaluation
     * (same elements); their rigid compliances depend on the bodies only. */
    o->var[0].def = o->def;
    o->var[0].model = o->model;
    o->var[0].erows = o->erows;
    o->var[0].m_lower = o->m_lower;
    memcpy(o->var[0].rig_h, o->rig_h, sizeof o->rig_h);
    for (size_t v = 1; v < o->n_var; v++) {
        variant *va = &o->var[v];
        variant_def(o, va);
        va->model = iso_model_create();
        va->erows = calloc(12 * (o->ne ? o->ne : 1), sizeof *va->erows);
        if (!va->model || !va->erows) goto fail_nomem;
        if ((st = iso_model_build(va->model, &va->def)) != ISO_OK) {
            iso_fmt(p->msg, sizeof p->msg, "a condition's model variant does not build: %s",
                    iso_model_message(va->model));
            goto fail_st;
        }
        for (int L = 0; L < 3; L++) {
            double F[3] = {0, 0, 0}, Mo[3] = {0, 0, 0}, h[ISO_NDIR];
            F[L] = 1;
            iso_model_rigid_compliance(va->model, F, Mo, h);
            for (int dd = 0; dd < ISO_NDIR; dd++) va->rig_h[L][dd] = fabs(h[dd]);
        }
    }
    o->abuf = malloc((o->max_nc * (o->nv + 1) + o->nv + 1) * sizeof *o->abuf);
    if (!o->abuf) goto fail_nomem;
    o->aval = o->abuf + o->max_nc * o->nv;
    /* Harmonics to factor: each item's under each of its conditions. */
    size_t npair = 0;
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t i = 0, ni = pass ? d->n_con : d->n_obj; i < ni; i++) {
            const design_item *it = pass ? &d->con[i] : &d->obj[i];
            if (it->qd->harmonics) npair += it->nc;
        }
    o->h = calloc(npair ? npair : 1, sizeof *o->h);
    o->cond_h = calloc(npair ? npair : 1, sizeof *o->cond_h);
    if (!o->h || !o->cond_h) goto fail_nomem;
    for (size_t pass = 0, np = 0; pass < 2; pass++) {
        size_t ni = pass ? d->n_con : d->n_obj;
        for (size_t i = 0; i < ni; i++) {
            design_item *it = pass ? &o->dd.con[i] : &o->dd.obj[i];
            if (!it->qd->harmonics) continue;
            it->h0 = np;
            for (size_t c = it->c0; c < it->c0 + it->nc; c++) {
                /* the harmonic under a rotor-speed condition */
                double w = it->omega * o->cond[c].speed_factor;
                int var = o->cond[c].var;
                size_t hi = harm_index(o, w, var);
                if (hi == (size_t)-1) {
                    hi = o->nh++;
                    o->h[hi].omega = w;
                    o->h[hi].var = var;
                }
                o->cond_h[np++] = hi;
                o->h[hi].need_load[iso_load_of_dir[it->dir]] = 1;
                o->h[hi].need_dir[it->dir] = 1;
            }
        }
    }
    o->le = malloc((o->nh * ISO_NDIR * (1 + o->nv) + 1) * sizeof *o->le);
    if (!o->le) goto fail_nomem;
    o->lg = o->le + o->nh * ISO_NDIR;
    /* Each function's item, quantity and harmonic, found once here. */
    fill_slots(o, m);
    o->A = malloc((2 * 3 * n + 2 * ISO_NDIR * n + 2 * o->nv) * sizeof *o->A);
    if (!o->A || iso_frf_init(&o->frf, n, 3 + ISO_NDIR) != ISO_OK) goto fail_nomem;
    o->Q = o->A;
    o->L = o->Q + 2 * 3 * n;
    o->dwork = (double complex *)(o->L + 2 * ISO_NDIR * n);
    if (o->need_modes) {
        size_t ns = o->n_var * n;
        o->mgrad = malloc((ns * (o->nv + 1) + 1) * sizeof *o->mgrad);
        o->mgrad_ok = calloc(ns, 1);
        if (!o->mgrad || !o->mgrad_ok) goto fail_nomem;
        o->mgrad_lam = o->mgrad + ns * o->nv;
        o->solver = iso_solver_create(o->model, NULL, NULL, &st, p->msg, sizeof p->msg);
        if (!o->solver) goto fail_st;
        for (size_t v = 1; v < o->n_var; v++) {
            o->var[v].solver = iso_solver_create(o->var[v].model, NULL, NULL, &st, p->msg, sizeof p->msg);
            if (!o->var[v].solver) goto fail_st;
        }
    }
    o->var[0].solver = o->solver;
    /* The problem's face: names, bounds, start. */
    if ((st = iso_problem_alloc(p, o->nv, m)) != ISO_OK) goto fail_st;
    fill_vars(p, o);
    name_constraints(p, o);
    p->mode = PROBLEM_SPEC;
    /* Objective scales: each term's size at the start (log terms: 1). */
    double f0;
    st = iso_objective_eval(p, p->x0, &f0, NULL, NULL, NULL);
    p->evals = 0;
    if (st != ISO_OK) {
        iso_fmt(p->msg + strlen(p->msg), sizeof p->msg - strlen(p->msg), " (at the start design)");
        p->mode = PROBLEM_NONE;
        return st;
    }
    if ((st = start_finite(p, o)) != ISO_OK) {
        p->mode = PROBLEM_NONE;
        return st;
    }
    start_scales(o);
    return ISO_OK;
fail_nomem:
    iso_fmt(p->msg, sizeof p->msg, "out of memory");
    iso_objective_clear(p);
    return ISO_ERR_NOMEM;
fail_st0:
    iso_objective_clear(p);
    return st0;
fail_st:
    iso_objective_clear(p);
    return st;
}

/* Structural bar length of a bar: from the mass to the farther pivot. */
static double bar_length(double r, double rho, double *dldrho)
{
    if (rho < 0) {
        *dldrho = -r;
        return r * (1 - rho);
    }
    if (rho > 1) {
        *dldrho = r;
        return r * rho;
    }
    *dldrho = 0;
    return r;
}

/* ------------------------------------------------------------------------ */
/* Quantity values (quantity.h): each reads the state of this evaluation.   */

void iso_qv_weight(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    (void)s, (void)index;
    *v = o->W;
    if (dv) memcpy(dv, o->dW, o->nv * sizeof *dv);
}

/* The static deflection under the slot's condition: delta_c = m_F,c g / Kv,
 * so d delta_c = d delta x delta_c / delta (same Kv). */
static double cond_delta(const iso_objective *o, const qty_slot *s, double *ratio)
{
    int va = o->cond ? o->cond[s->cond].var : 0;
    *ratio = va ? o->var[va].delta / o->delta : 1;
    return va ? o->var[va].delta : o->delta;
}

void iso_qv_deflection(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    (void)index;
    double r;
    *v = cond_delta(o, s, &r);
    if (!dv) return;
    if (r == 1) memcpy(dv, o->ddelta, o->nv * sizeof *dv);
    else
        for (size_t k = 0; k < o->nv; k++) dv[k] = o->ddelta[k] * r;
}

/* ln E at the slot's harmonic, in the item's direction. */
void iso_qv_effectivity(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    (void)index;
    size_t slot = o->cond_h[s->h] * ISO_NDIR + (size_t)s->it->dir;
    *v = o->le[slot];
    if (dv) memcpy(dv, o->lg + slot * o->nv, o->nv * sizeof *dv);
}

/* Soft-min of ln E over the band: (mn - (1/b) ln sum exp(-b (ln E_j - mn)))
 * with b = 20: within ln(points)/20 of the true min, smooth. */
void iso_qv_min_effectivity(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    (void)index;
    const double b = 20;
    const design_item *it = s->it;
    const size_t *bh = o->cond_h + s->h;
    size_t nv = o->nv;
    int np = (int)it->nc;
    double mn = INFINITY, sum = 0;
    for (int kp = 0; kp < np; kp++) mn = fmin(mn, o->le[bh[kp] * ISO_NDIR + (size_t)it->dir]);
    for (int kp = 0; kp < np; kp++) sum += exp(-b * (o->le[bh[kp] * ISO_NDIR + (size_t)it->dir] - mn));
    *v = mn - log(sum) / b;
    if (dv)
        for (size_t k = 0; k < nv; k++) {
            double gk = 0;
            for (int kp = 0; kp < np; kp++) {
                size_t slot = bh[kp] * ISO_NDIR + (size_t)it->dir;
                gk += exp(-b * (o->le[slot] - mn)) / sum * o->lg[slot * nv + k];
            }
            dv[k] = gk;
        }
}

/* d lambda_r / dv = phi_r^T (dK - lambda dM) phi_r (the A form at w^2 =
 * lambda, undamped, real) of mode r of variant var, over the SI values.
 * Formed once per evaluation for each (variant, mode, lambda): the
 * frequency, separation, travel and instability scalars of every condition
 * that shares the variant (rotor-speed conditions do) read the same one. */
static const double *mode_form(iso_objective *o, int var, size_t r, double lam)
{
    size_t slot = (size_t)var * o->n + r;
    double *g = o->mgrad + slot * o->nv;
    if (o->mgrad_ok[slot] && o->mgrad_lam[slot] == lam) return g;
    const double *phi = iso_solver_mode_shape(o->var[var].solver, r);
    dA_form_re(o, o->var[var].erows, phi, 1, phi, 1, lam, g);
    o->mgrad_ok[slot] = 1;
    o->mgrad_lam[slot] = lam;
    return g;
}

/* lambda_r = w_r^2 of elastic mode index, over sf^2 under a rotor-speed
 * condition sf (the limit, a multiple of a harmonic, moves with the rotor). */
void iso_qv_frequency(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    const iso_condition *cd = &o->cond[s->cond];
    double sf2 = cd->speed_factor * cd->speed_factor;
    size_t r = ISO_BODY_DOF + (size_t)index;
    double lam = iso_solver_eigenvalue(o->var[cd->var].solver, r);
    *v = lam / sf2;
    if (!dv) return;
    const double *dl = mode_form(o, cd->var, r, lam);
    for (size_t k = 0; k < o->nv; k++) dv[k] = dl[k] / sf2; /* over SI values */
}

/* d = |f/F - k|, k the nearest integer (fixed within a half-step, so the
 * kink lies where the constraint is slack); d ratio = d lambda / (2 w F). */
void iso_qv_separation(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    const iso_condition *cd = &o->cond[s->cond];
    double F = s->it->omega * cd->speed_factor;
    size_t r = ISO_BODY_DOF + (size_t)index;
    double lam = fmax(iso_solver_eigenvalue(o->var[cd->var].solver, r), 0), w = sqrt(lam);
    double ratio = w / F, k = floor(ratio + 0.5);
    *v = fabs(ratio - k);
    if (!dv) return;
    const double *dl = mode_form(o, cd->var, r, lam);
    double sg = ratio >= k ? 1.0 : -1.0;
    for (size_t kk = 0; kk < o->nv; kk++)
        dv[kk] = sg * dl[kk] / (2 * w * F); /* over SI values */
}

/* e^2, e = (w_n - w_t) / w_t with w_n^2 = K / (M f), f = rho(rho - 1) + j:
 * d w_n = w_n / 2 (dK/K - dM/M - df/f). */
void iso_qv_notch_error(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    (void)index;
    const design_item *it = s->it;
    const iso_element *el = iso_model_element(o->model, (size_t)it->element);
    double f = el->rho * (el->rho - 1) + el->j, wn = sqrt(el->k / (el->mass * f));
    double e = (wn - it->omega) / it->omega;
    *v = e * e;
    if (dv)
        for (size_t k = 0; k < o->nv; k++) {
            const dpar *t = &o->tan[k * o->ne + (size_t)it->element];
            double df = (2 * el->rho - 1) * t->drho + t->dj;
            double dwn = 0.5 * wn * (t->dk / el->k - t->dM / el->mass - df / f);
            dv[k] = 2 * e * dwn / it->omega * o->dvdx[k];
        }
}

/* The bar length of counted bar index (bar_length: (1 - rho) r for rho < 0, rho r for rho > 1, else r). */
void iso_qv_bar_length(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    size_t e = o->bar_idx[index];
    const iso_element *el = iso_model_element(o->model, e);
    double dl;
    *v = bar_length(o->d->pivot_spacing, el->rho, &dl);
    (void)s;
    if (dv)
        for (size_t k = 0; k < o->nv; k++) dv[k] = dl * o->tan[k * o->ne + e].drho * o->dvdx[k];
}

/* The parts of travel and stroke that every element of a variant shares,
 * once per evaluation (variant.tc). Base: K_FF's Cholesky factor, M R_z,
 * m_z and the trimmed static q (K_FF q_F = -(M R_z)_F / m_z per unit hub
 * force). K_66, the lower body's block, leads K_FF, so its factor is the
 * leading 6 x 6 block of K_FF's (stroke solves on it). 0 if K_FF is not
 * positive definite. */
static int lower_statics(iso_objective *o, variant *va)
{
    size_t n = o->n, nf = n - ISO_BODY_DOF, L0 = ISO_BODY_DOF;
    double *Lff = va->tc, *q = Lff + nf * nf, *MRz = q + n, *Rz = MRz + n, *qa = Rz + n;
    if (va->tc_base) return va->tc_info == 0;
    const double *K = iso_model_stiffness_matrix(va->model), *M = iso_model_mass_matrix(va->model);
    double mz = 0;
    for (size_t i = 0; i < n; i++) Rz[i] = i == 2 || i == L0 + 2;
    for (size_t r = 0; r < n; r++) {
        MRz[r] = M[r + n * 2] + M[r + n * (L0 + 2)];
        mz += Rz[r] * MRz[r];
    }
    for (size_t c = 0; c < nf; c++)
        for (size_t r = 0; r < nf; r++) Lff[r + nf * c] = K[(L0 + r) + n * (L0 + c)];
    memset(q, 0, n * sizeof *q);
    for (size_t r = 0; r < nf; r++) q[L0 + r] = -MRz[L0 + r] / mz;
    int ni = (int)nf, one = 1, info = 0;
    dpotrf_("L", &ni, Lff, &ni, &info);
    if (info == 0) dpotrs_("L", &ni, &one, Lff, &ni, q + L0, &ni, &info);
    for (size_t i = 0; i < n; i++) qa[i] = q[i] + Rz[i] / mz;
    va->tc_mz = mz;
    va->tc_info = info;
    va->tc_base = 1;
    return info == 0;
}

/* The pulse's shared modal sums (variant.tc after the base): the elastic
 * quasi-static w = sum phi_r (phi_r^T f) / lambda_r, the rigid u_a =
 * Phi_r Phi_r^T f, w + u_a; with W2 > 0 also w_W = sum phi_r (phi_r^T f) /
 * (lambda_r - W^2) and w_W - u_a / W^2 (kept for the last W2). */
static void pulse_sums(iso_objective *o, variant *va, double W2)
{
    size_t n = o->n, nf = n - ISO_BODY_DOF;
    double *w = va->tc + nf * nf + 4 * n, *ua = w + n, *wa = ua + n, *wW = wa + n, *wWa = wW + n;
    int modal = !va->tc_modal, dyn = W2 > 0 && (!va->tc_wW || va->tc_W2 != W2);
    if (!modal && !dyn) return;
    const double *fz = iso_model_hub_load(va->model, 2);
    if (modal) memset(w, 0, 3 * n * sizeof *w);
    if (dyn) memset(wW, 0, 2 * n * sizeof *wW);
    for (size_t r = 0; r < n; r++) {
        const double *phi = iso_solver_mode_shape(va->solver, r);
        double pf = 0;
        for (size_t i = 0; i < n; i++) pf += phi[i] * fz[i];
        if (r < ISO_BODY_DOF) {
            if (modal)
                for (size_t i = 0; i < n; i++) ua[i] += phi[i] * pf;
            continue;
        }
        double lam = iso_solver_eigenvalue(va->solver, r);
        for (size_t i = 0; modal && i < n; i++) w[i] += phi[i] * pf / lam;
        for (size_t i = 0; dyn && i < n; i++) wW[i] += phi[i] * pf / (lam - W2);
    }
    if (modal)
        for (size_t i = 0; i < n; i++) wa[i] = w[i] + ua[i];
    /* (K - W^2 M)^-1 f whole: its rigid part -u_a / W^2 deflects no element
     * (so P_i takes the elastic w_W alone: the rigid part, 1/W^2 against
     * 1/lambda, would only add its roundoff), but dA moves it. */
    if (dyn)
        for (size_t i = 0; i < n; i++) wWa[i] = wW[i] - ua[i] / W2;
    va->tc_modal = 1;
    if (dyn) {
        va->tc_wW = 1;
        va->tc_W2 = W2;
    }
}

/* The tuning mass moves (1 - rho) a + rho b: relative to the airframe
 * (1 - rho)(a - b), so |1 - rho| n d_b at a load factor n, d_b the bar's own
 * static deflection at 1 g: the lower body hanging under its weight from
 * the upper body (held), the 1968 static deflection resolved per isolator
 * (the travel check's static share, iso_transient_travel):
 *     K_66 u = (0, 0, -m_F g, 0, 0, 0),   d_b = -gb . u,
 * K_66 the lower body's block of K (positive definite: the solver refuses
 * mechanisms; a dual bar's absorber spring acts on its own coordinate
 * only). A symmetric layout gives d_b = delta_s e_z,b with
 * delta_s = m_F g / K_v (static_deflection); an offset cg splits it by the
 * lever rule. With y = K_66^-1 (-gb), zero-padded u and y on the lower
 * slots and dA_form_re's form(l, q, 0) = l^T dK q,
 *     d d_b = -(dP x e) . u_rot - form(y, u, 0). */
void iso_qv_stroke(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    size_t e = o->bar_idx[index], n = o->n, nv = o->nv, nf = n - ISO_BODY_DOF, L0 = ISO_BODY_DOF;
    int vi = o->cond ? o->cond[s->cond].var : 0;
    variant *va = &o->var[vi];
    const iso_element *el = iso_model_element(va->model, e);
    double ga[6], gb[6];
    iso_element_rows(el, va->def.upper.cg, va->def.lower.cg, ga, gb);
    if (!lower_statics(o, va)) {
        *v = NAN;
        return;
    }
    double *Lff = va->tc, *u = Lff + nf * nf + 9 * n, *y = o->trv, *g = y + n;
    int six = 6, one = 1, lf = (int)nf, info = 0;
    if (!va->tc_u66) {
        memset(u, 0, n * sizeof *u);
        u[L0 + 2] = -va->def.lower.mass * o->gravity;
        dpotrs_("L", &six, &one, Lff, &lf, u + L0, &six, &info);
        va->tc_u66 = 1;
    }
    double d = 0;
    for (int r = 0; r < 6; r++) d -= gb[r] * u[L0 + r];
    double a1 = fabs(1 - el->rho), nl = s->it->load_factor;
    *v = a1 * nl * fabs(d);
    if (!dv) return;
    memset(y, 0, n * sizeof *y);
    for (int r = 0; r < 6; r++) y[L0 + r] = -gb[r];
    dpotrs_("L", &six, &one, Lff, &lf, y + L0, &six, &info);
    dA_form_re(o, va->erows, y, 1, u, 1, 0, g);
    double sd = d < 0 ? -1.0 : 1.0;
    for (size_t k = 0; k < nv; k++) {
        const dpar *t = &o->tan[k * o->ne + e];
        double dd = -g[k];
        if (t->dP[0] != 0 || t->dP[1] != 0 || t->dP[2] != 0) {
            const double *rr = o->dpe + 3 * (e * nv + k);
            for (int a = 0; a < 3; a++) dd -= rr[a] * u[L0 + 3 + a];
        }
        double da1 = -sgn(1 - el->rho) * t->drho;
        dv[k] = nl * (da1 * fabs(d) + a1 * sd * dd) * o->dvdx[k];
    }
}

/* Isolator travel of element i under the slot's condition (its model
 * variant), per unit hub force F = m_S g:
 *     travel_i = m_S g max(|n_s s_i + n_g P_i|, |n_s s_i - n_g (P_i - p_i)|, |n_s s_i|),
 * the deflection at the static load factor n_s plus the pulse's peak, or
 * its far end, under a 1/2 sin^2 pulse of n_g g and duration T.
 *
 * The static part s_i is the trimmed aircraft's: in steady flight at n_s g
 * the rotor's thrust and hub moment give the whole aircraft one uniform
 * acceleration a = F / m_z (no rotation), m_z = R_z^T M R_z the mass that
 * moves with the uniform vertical translation R_z (bars and absorbers
 * included). Measured from the upper body (q_R = 0), the lower side
 * carries its own inertia,
 *     K_FF q_F = -(M R_z)_F a,   s_i = t_F . q_F,
 * K_FF the stiffness of the lower body and the absorbers with the upper
 * body held (positive definite: the solver refuses mechanisms), t_F the
 * element's deflection row there (-gb). An offset cg splits the load by the
 * lever rule; a symmetric layout gives every vertical element
 * delta_1 = (m_F + sum_bars M rho e_z^2) a / K_v, the bars' inertial
 * reactions included (-9.1 % against m_F g / K_v for case 33's R/r = -8
 * bars). With y_F = K_FF^-1 t_F, zero-padded y and q, and dA_form_re's
 * form(l, q, w2) = l^T (dK - w2 dM) q (dK R_z = 0: a uniform translation
 * deflects no element),
 *     d s_i = dt_i . q - form(y, q + a R_z, 0) + a form(y, R_z, 1) - da y^T M R_z,
 *     da = -a dm_z / m_z,   dm_z = form(R_z, R_z, 0) - form(R_z, R_z, 1).
 *
 * The pulse acts through the hub untrimmed, as in the 1968 transients (and
 * the transient module): the free aircraft accelerates rigidly, pitching
 * when the hub is not over its cg. Its response at element i is
 *     d_i(t) = n_g sum_{r elastic} c_ir h_r(t),   c_ir = (t_i . phi_r)(phi_r^T f) / lambda_r,
 * f the unit vertical hub force, h_r each mode's response over its
 * quasi-static one as an undamped single DOF from rest: with W = 2 pi / T
 * and r_r^2 = W^2 / lambda_r,
 *     h_r(t) = 1/2 - cos(W t) / (2 (1 - r^2)) + r^2 cos(w_r t) / (2 (1 - r^2)),
 * within [-(DAF_r - 1), DAF_r], DAF_r = 1 / (1 - r_r^2) (r_r < 1: f_r T > 1
 * for every elastic mode), the peak reached at t = T/2 when
 * cos(w_r T / 2) = 1; after the pulse the free vibration's amplitude
 * r^2 |sin(pi f_r T)| / (1 - r^2) is below DAF_r. The envelope takes every
 * mode at the same end of its range:
 *     p_i = sum c_ir = t_i . P f   (P f: the elastic quasi-static response),
 *     P_i = sum c_ir DAF_r = t_i . (K - W^2 M)^-1 f,
 * the second because sum_all phi_r phi_r^T / (lambda_r - W^2) is
 * (K - W^2 M)^-1 and a rigid mode deflects no element. P_i is smooth in
 * the design (no mode is picked), exact where one mode carries the
 * element, and above its peak by at most r^2 / (1 - r^2) of it then (2.9 %
 * at f T = 6); where modes of opposite contributions c_ir share an
 * element it is an estimate, not a bound. The far end matters where the
 * pulse unloads a preloaded element (s_i and p_i of opposite signs): the
 * peak form alone fell below the static deflection it starts from.
 * Gradients: p_i by the adjoint v = G t_i of the elastic flexibility G
 * (K v = t_i, Phi_r^T M v = 0; the rigid space is fixed, so
 * d(Phi_r Phi_r^T f) lies in it, orthogonal in M to v), u_a = Phi_r Phi_r^T f:
 *     d p_i = dt_i . w - form(v, w + u_a, 0) + form(v, u_a, 1);
 * P_i by the adjoint v_W = (K - W^2 M)^-1 t_i:
 *     d P_i = dt_i . w_W - form(v_W, w_W, W^2),   w_W = (K - W^2 M)^-1 f.
 * The element starts the pulse at n_s s_i, so the travel is at least
 * m_S g |n_s s_i| (where mixed modes put both ends on its near side). It
 * has kinks where the largest |.| switches, or changes sign. */
void iso_qv_travel(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    const design_item *it = s->it;
    const iso_condition *cd = &o->cond[s->cond];
    variant *va = &o->var[cd->var];
    size_t n = o->n, nv = o->nv, ei = (size_t)index, nf = n - ISO_BODY_DOF, L0 = ISO_BODY_DOF;
    /* The rows of this design (o->erows is cached for gradients only, and
     * only for the elements a variable moves). */
    double ga[6], gb[6];
    iso_element_rows(iso_model_element(va->model, ei), va->def.upper.cg, va->def.lower.cg, ga, gb);
    /* W = 2 pi / T; no pulse (gust 0): W = 0, P_i = p_i */
    int pulse = it->gust != 0 && it->duration > 0;
    double W = pulse ? ISO_HZ / it->duration : 0, W2 = W * W;
    double lam1 = iso_solver_eigenvalue(va->solver, L0); /* the lowest elastic mode */
    if (!lower_statics(o, va) || (pulse && !(W2 < lam1))) {
        /* Outside f T > 1 for the lowest elastic mode the envelope has no
         * meaning: NaN (docs/spec.md states the range). */
        *v = NAN;
        return;
    }
    pulse_sums(o, va, W2);
    double *Lff = va->tc, *q = Lff + nf * nf, *MRz = q + n, *Rz = MRz + n, *qa = Rz + n, *w = qa + n,
           *ua = w + n, *wa = ua + n, *wW = pulse ? wa + n : w, *wWa = wa + 2 * n;
    /* The element's adjoints: v and v_W by the modes, y on K_FF. */
    double *vv = o->trv, *vW = vv + n, *y = vW + n;
    memset(vv, 0, 3 * n * sizeof *vv);
    for (size_t r = L0; r < n; r++) {
        const double *phi = iso_solver_mode_shape(va->solver, r);
        double lam = iso_solver_eigenvalue(va->solver, r), pt = 0;
        for (int k = 0; k < 6; k++) pt += ga[k] * phi[k] - gb[k] * phi[L0 + k];
        for (size_t i = 0; i < n; i++) {
            vv[i] += phi[i] * pt / lam;
            vW[i] += phi[i] * pt / (lam - W2);
        }
    }
    double pd = 0, PW = 0, sd = 0;
    for (int k = 0; k < 6; k++) {
        pd += ga[k] * w[k] - gb[k] * w[L0 + k];
        PW += ga[k] * wW[k] - gb[k] * wW[L0 + k];
        sd -= gb[k] * q[L0 + k];
    }
    double mS = va->def.upper.mass + va->def.lower.mass, load = mS * o->gravity;
    double u0 = it->load_factor * sd, u = u0 + it->gust * PW, ur = u0 - it->gust * (PW - pd);
    /* The element starts the pulse at u0 (every h_r(0) = 0): the travel is
     * never below it, also where mixed modes put both ends of the envelope
     * on its near side. 0: u, 1: ur, 2: u0. */
    int end = fabs(ur) > fabs(u) ? 1 : 0;
    if (fabs(u0) > fabs(end ? ur : u)) end = 2;
    double ue = end == 0 ? u : end == 1 ? ur : u0;
    *v = load * fabs(ue);
    if (!dv) return;
    int ni = (int)nf, one = 1, info = 0;
    for (int r = 0; r < 6; r++) y[L0 + r] = -gb[r];
    dpotrs_("L", &ni, &one, Lff, &ni, y + L0, &ni, &info);
    double mz = va->tc_mz, acc = 1 / mz, yMRz = 0;
    for (size_t i = 0; i < n; i++) yMRz += y[i] * MRz[i];
    double *g1 = y + n, *g2 = g1 + nv, *g3 = g2 + nv, *g5 = g3 + nv, *g6 = g5 + nv;
    const double *er = va->erows;
    dA_form_re(o, er, vv, 1, wa, 1, 0, g1);
    dA_form_re(o, er, vv, 1, ua, 1, 1, g2);
    if (pulse)
        dA_form_re(o, er, vW, 1, wWa, 1, W2, g6);
    else
        memset(g6, 0, nv * sizeof *g6); /* P_i = p_i below; n_g = 0 */
    for (size_t k = 0; k < nv; k++) {
        double dp = g2[k] - g1[k], dP = -g6[k];
        const dpar *t = &o->tan[k * o->ne + ei];
        if (t->dP[0] != 0 || t->dP[1] != 0 || t->dP[2] != 0) {
            const double *rr = o->dpe + 3 * (ei * nv + k);
            for (int a = 0; a < 3; a++) {
                dp += rr[a] * (w[3 + a] - w[L0 + 3 + a]);
                dP += rr[a] * (wW[3 + a] - wW[L0 + 3 + a]);
            }
        }
        g2[k] = dp; /* d p_i */
        g6[k] = dP; /* d P_i */
    }
    dA_form_re(o, er, y, 1, qa, 1, 0, g1);
    dA_form_re(o, er, y, 1, Rz, 1, 1, g3);
    /* dm_z = form(R_z, R_z, 0) - form(R_z, R_z, 1) = -form(R_z, R_z, 1)
     * (a uniform translation deflects no element: the first is 0), the same
     * for every element of the variant: once per evaluation. */
    double *dmz = wa + 4 * n;
    if (!va->tc_dmz) {
        dA_form_re(o, er, Rz, 1, Rz, 1, 1, g5);
        for (size_t k = 0; k < nv; k++) dmz[k] = -g5[k];
        va->tc_dmz = 1;
    }
    for (size_t k = 0; k < nv; k++) {
        double da = -acc * dmz[k] / mz;
        double ds = -g1[k] + acc * g3[k] - da * yMRz;
        const dpar *t = &o->tan[k * o->ne + ei];
        if (t->dP[0] != 0 || t->dP[1] != 0 || t->dP[2] != 0) {
            const double *rr = o->dpe + 3 * (ei * nv + k);
            for (int a = 0; a < 3; a++) ds -= rr[a] * q[L0 + 3 + a];
        }
        double du = it->load_factor * ds;
        if (end == 0) du += it->gust * g6[k];
        else if (end == 1) du -= it->gust * (g6[k] - g2[k]);
        dv[k] = load * (ue < 0 ? -du : du) * o->dvdx[k];
    }
}

/* Center of mechanical instability (the 1968 pattern, Table XXIII): an
 * in-plane hub mode at w_r couples with the blade lag near the rotor speed
 * at which w_r / Omega + nu = 1, and the study prints the center as
 *     c_r = w_r / (sf Omega) + nu     (per rev, sf the condition's rotor speed),
 * nu the lag frequency per rev. The value is the margin c_r - top over the
 * top of the operating range; in-plane modes are those whose kinetic energy
 * is dominantly x, pitch, y or roll (iso_solver_mode_dominant, as the solve
 * report classifies them). One scalar per elastic mode, so the minimum
 * over the in-plane modes (a kink) is never formed: the other modes give
 * 2 x the limit (g = -1) without gradient. A mode's class is fixed between
 * mode crossings, where each scalar is smooth:
 *     d c_r = d lambda_r / (2 w_r sf Omega). */
void iso_qv_instability(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    const design_item *it = s->it;
    const iso_condition *cd = &o->cond[s->cond];
    const variant *va = &o->var[cd->var];
    size_t r = ISO_BODY_DOF + (size_t)index;
    double fr[ISO_NDIR];
    int dom = iso_solver_mode_dominant(va->solver, r, fr);
    int inplane = dom == ISO_X || dom == ISO_Y || dom == ISO_ROLL || dom == ISO_PITCH;
    if (!inplane) {
        *v = 2 * it->limit;
        if (dv) memset(dv, 0, o->nv * sizeof *dv);
        return;
    }
    double Om = o->cas->rotor_omega * cd->speed_factor;
    double lam = fmax(iso_solver_eigenvalue(va->solver, r), 0), w = sqrt(lam);
    *v = w / Om + it->lag_per_rev - it->range_top;
    if (!dv) return;
    const double *dl = mode_form(o, cd->var, r, lam);
    for (size_t k = 0; k < o->nv; k++) dv[k] = dl[k] / (2 * w * Om); /* over SI values */
}

void iso_qv_bucket(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    (void)s;
    *v = o->bw[index];
    if (dv) memcpy(dv, o->dbw + (size_t)index * o->nv, o->nv * sizeof *dv);
}

void iso_qv_tr_notch(iso_objective *o, const qty_slot *s, int index, double *v, double *dv)
{
    (void)s;
    *v = o->trn[index];
    if (dv) memcpy(dv, o->dtrn + (size_t)index * o->nv, o->nv * sizeof *dv);
}

/* The weighted mean over the item's conditions of a scalar's value,
 *     v = sum_c w_c v_c / sum_c w_c,
 * and its gradient (in the value's own variables). */
static void weighted_value(iso_objective *o, const qty_slot *sl, int index, double *v, double *dv)
{
    const design_item *it = sl->it;
    double W = 0, acc = 0, *tmp = o->aval + o->max_nc; /* nv + 1, past the term buffers */
    for (size_t j = 0; j < it->nc; j++) W += o->cond[it->c0 + j].weight;
    if (dv) memset(dv, 0, o->nv * sizeof *dv);
    for (size_t j = 0; j < it->nc; j++) {
        qty_slot t = *sl;
        t.h = it->h0 + (sl->qd->harmonics ? j : 0);
        t.cond = it->c0 + j;
        t.weighted = 0;
        double vj, w = o->cond[it->c0 + j].weight / W;
        sl->qd->value(o, &t, index, &vj, dv ? tmp : NULL);
        acc += w * vj;
        if (dv)
            for (size_t k = 0; k < o->nv; k++) dv[k] += w * tmp[k];
    }
    *v = acc;
}

/* Objective term i over its conditions, in the minimised sense: with
 * u_c = sense x v_c, the weighted mean, or the worst case as the soft-max
 *     F = u_max + (s / b) ln sum_c exp(b (u_c - u_max) / s),   b = 20,
 * which is smooth and lies within s ln(n) / b above the max (at most
 * 3.5 % of s for two conditions, 8 % for five); s = 1 for ln E terms (the
 * min_effectivity convention), else |u| at the problem's start (the largest
 * over the conditions), so that b acts on relative differences.
 *     dF = sum_c exp(b (u_c - u_max) / s) du_c / sum_c exp(...). */
static double over_conditions(iso_objective *o, size_t i, const qty_slot *sl, double *gr)
{
    const design_item *it = sl->it;
    const iso_quantity *qd = sl->qd;
    size_t nv = o->nv, nc = it->nc;
    double sense = qd->obj_sense, *u = o->aval;
    for (size_t j = 0; j < nc; j++) {
        qty_slot t = *sl;
        t.h = it->h0 + (qd->harmonics ? j : 0);
        t.cond = it->c0 + j;
        double *g = o->abuf + j * nv, vj;
        qd->value(o, &t, 0, &vj, gr ? g : NULL);
        u[j] = sense * vj;
        if (gr)
            for (size_t k = 0; k < nv; k++) g[k] *= sense * ((qd->keys & QK_SI_GRADIENT) ? o->dvdx[k] : 1.0);
    }
    if (gr) memset(gr, 0, nv * sizeof *gr);
    if (it->agg == COND_WEIGHTED) {
        double W = 0, F = 0;
        for (size_t j = 0; j < nc; j++) W += o->cond[it->c0 + j].weight;
        for (size_t j = 0; j < nc; j++) {
            double w = o->cond[it->c0 + j].weight / W;
            F += w * u[j];
            if (gr)
                for (size_t k = 0; k < nv; k++) gr[k] += w * o->abuf[j * nv + k];
        }
        return F;
    }
    const double b = 20;
    double mx = -INFINITY;
    for (size_t j = 0; j < nc; j++) mx = fmax(mx, u[j]);
    if (o->agg_s[i] == 0) o->agg_s[i] = qd->gform == QG_LOG_LOWER ? 1.0 : fabs(mx) > 0 ? fabs(mx) : 1.0;
    double sc = o->agg_s[i], sum = 0;
    for (size_t j = 0; j < nc; j++) sum += exp(b * (u[j] - mx) / sc);
    if (gr)
        for (size_t j = 0; j < nc; j++) {
            double w = exp(b * (u[j] - mx) / sc) / sum;
            for (size_t k = 0; k < nv; k++) gr[k] += w * o->abuf[j * nv + k];
        }
    return mx + sc * log(sum) / b;
}

/* Objective terms and constraints from the quantity table: each term is its
 * sense times the sum of its scalars (weighted, over its start size when
 * scaled); each constraint scalar is its quantity's form g(v, limit). */
static void eval_functions(iso_problem *p, iso_objective *o, int want_grad, double *f, double *grad, double *g,
                           double *jac)
{
    const design_desc *d = o->d;
    size_t nv = o->nv;
    double fs = 0;
    if (grad) memset(grad, 0, nv * sizeof *grad);
    for (size_t i = 0; i < d->n_obj; i++) {
        const qty_slot *sl = &o->slot[i];
        const iso_quantity *qd = sl->qd;
        double val = 0, *gr = o->fg + i * nv, sense = qd->obj_sense;
        if (want_grad) memset(gr, 0, nv * sizeof *gr);
        if (!o->bench_mode && sl->it->nc > 1 && sl->it->agg != COND_SOFTMIN) {
            val = over_conditions(o, i, sl, want_grad ? gr : NULL);
            o->fv[i] = val;
            fs += sl->it->weight * val / o->obj_scale[i];
            if (grad)
                for (size_t k = 0; k < nv; k++) grad[k] += sl->it->weight * gr[k] / o->obj_scale[i];
            continue;
        }
        int nsc = qd->count == QC_NOTCHES ? o->n_notch : 1;
        for (int q = 0; q < nsc; q++) {
            if (qd->count == QC_NOTCHES && sl->it->notch && sl->it->notch != q + 1) continue;
            double v;
            qd->value(o, sl, q, &v, want_grad ? o->qtmp : NULL);
            if (want_grad && (qd->keys & QK_SI_GRADIENT))
                for (size_t k = 0; k < nv; k++) o->qtmp[k] *= o->dvdx[k];
            val += sense * v;
            if (want_grad)
                for (size_t k = 0; k < nv; k++) gr[k] += sense * o->qtmp[k];
        }
        o->fv[i] = val;
        fs += sl->it->weight * val / o->obj_scale[i];
        if (grad)
            for (size_t k = 0; k < nv; k++) grad[k] += sl->it->weight * gr[k] / o->obj_scale[i];
    }
    *f = fs;
    for (size_t s = 0; s < p->m; s++) {
        size_t fi = d->n_obj + s;
        double *gr = o->fg + fi * nv;
        if (o->bench_mode && (int)s == o->reach_con) {
            /* Reachability of the dual bar's targets: D >= margin. */
            const double margin = 0.02;
            o->fv[fi] = 1 - o->D / margin;
            if (want_grad)
                for (size_t k = 0; k < nv; k++) gr[k] = -o->dD[k] / margin;
            continue;
        }
        const qty_slot *sl = &o->slot[fi];
        double v;
        if (sl->weighted) weighted_value(o, sl, sl->index, &v, want_grad ? gr : NULL);
        else sl->qd->value(o, sl, sl->index, &v, want_grad ? gr : NULL);
        /* A travel scalar calibrated to its time integration: kappa x the
         * envelope (kappa held constant within a run). */
        if (o->tkappa && o->tkappa[s] != 1) {
            v *= o->tkappa[s];
            for (size_t k = 0; want_grad && k < nv; k++) gr[k] *= o->tkappa[s];
        }
        o->fv[fi] = iso_quantity_g(sl->qd, sl->it->limit, v, want_grad ? gr : NULL, gr, nv, o->dvdx);
    }
    if (g)
        for (size_t s = 0; s < p->m; s++) g[s] = o->fv[d->n_obj + s];
    if (jac)
        for (size_t s = 0; s < p->m; s++)
            memcpy(jac + s * nv, o->fg + (d->n_obj + s) * nv, nv * sizeof *jac);
}

iso_status iso_objective_eval(iso_problem *p, const double *x, double *f, double *grad, double *g,
                              double *jac)
{
    iso_objective *o = p->obj;
    if (o->bench_mode) return bench_eval(p, x, f, grad, g, jac);
    const design_desc *d = o->d;
    size_t nv = o->nv;
    int want_grad = grad != NULL || jac != NULL;
    for (size_t k = 0; k < nv; k++) {
        double xk = fmin(fmax(x[k], 0.0), 1.0);
        unscale(&d->vars[k], xk, &o->v[k], &o->dvdx[k]);
    }
    apply(o);
    iso_status st = iso_model_build(o->model, &o->def);
    if (st != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "design does not build: %s", iso_model_message(o->model));
        return st;
    }
    for (size_t v = 1; v < o->n_var; v++)
        if ((st = iso_model_build(o->var[v].model, &o->var[v].def)) != ISO_OK) {
            iso_fmt(p->msg, sizeof p->msg, "a condition's model variant does not build: %s",
                    iso_model_message(o->var[v].model));
            return st;
        }
    if (want_grad) {
        tangents(o);
        cache_rows(o);
    }
    /* Per-harmonic factorisations, then effectivity items read from them. */
    memset(o->fg, 0, o->nf * nv * sizeof *o->fg);
    /* Static deflection and weight (closed forms). */
    double Kv = 0;
    for (size_t e = 0; e < o->ne; e++) {
        const iso_element *el = iso_model_element(o->model, e);
        Kv += el->k * el->dir[2] * el->dir[2];
    }
    double delta = o->m_lower * o->gravity / Kv;
    double W = o->gravity * iso_model_isolator_mass(o->model);
    double *ddelta = o->ddelta, *dW = o->dW;
    for (size_t k = 0; k < nv; k++) {
        double s = 0, sw = 0;
        for (size_t e = 0; e < o->ne; e++) {
            const iso_element *el = iso_model_element(o->model, e);
            const dpar *t = &o->tan[k * o->ne + e];
            s += t->dk * el->dir[2] * el->dir[2];
            if (el->kind != ISO_ELEMENT_SPRING && el->shares_mass_with < 0) sw += t->dM;
            if (el->kind == ISO_ELEMENT_DUAL_BAR && el->shares_mass_with < 0) sw += t->dm3; /* M + M3 */
        }
        ddelta[k] = -delta / Kv * s * o->dvdx[k];
        dW[k] = o->gravity * sw * o->dvdx[k];
    }
    /* Structural bar weight: w' times the bar length (bar_length) per counted bar. */
    if (d->structure_weight > 0) {
        for (size_t b = 0; b < o->n_bars; b++) {
            const iso_element *el = iso_model_element(o->model, o->bar_idx[b]);
            double dl;
            W += d->structure_weight * bar_length(d->pivot_spacing, el->rho, &dl);
            for (size_t k = 0; k < nv; k++)
                dW[k] += d->structure_weight * dl * o->tan[k * o->ne + o->bar_idx[b]].drho * o->dvdx[k];
        }
    }
    /* Effectivities: factor each needed harmonic once and read every needed
     * direction from it; the items below take their slots. */
    for (size_t hi = 0; hi < o->nh; hi++) {
        if ((st = factor_solve(o, &o->h[hi])) != ISO_OK) {
            iso_fmt(p->msg, sizeof p->msg, "A(omega) is singular at %.6g Hz for this design",
                    o->h[hi].omega / ISO_HZ);
            return st;
        }
        for (int dd = 0; dd < ISO_NDIR; dd++) {
            if (!o->h[hi].need_dir[dd]) continue;
            size_t slot = hi * ISO_NDIR + (size_t)dd;
            log_effectivity(o, &o->h[hi], dd, &o->le[slot], want_grad ? o->lg + slot * nv : NULL,
                            o->dwork);
        }
    }
    /* Modes for frequency constraints (their gradients formed on demand). */
    for (size_t v = 0; v < o->n_var; v++) {
        variant *va = &o->var[v];
        va->tc_base = va->tc_modal = va->tc_wW = va->tc_u66 = va->tc_dmz = 0;
    }
    if (o->need_modes) {
        memset(o->mgrad_ok, 0, o->n_var * o->n);
        if (o->var[0].modes_used && (st = iso_solver_refresh(o->solver)) != ISO_OK) {
            iso_fmt(p->msg, sizeof p->msg, "modes: %s", iso_solver_message(o->solver));
            return st;
        }
        for (size_t v = 1; v < o->n_var; v++)
            if (o->var[v].modes_used && (st = iso_solver_refresh(o->var[v].solver)) != ISO_OK) {
                iso_fmt(p->msg, sizeof p->msg, "modes (a condition's variant): %s",
                        iso_solver_message(o->var[v].solver));
                return st;
            }
    }
    /* A variant's static deflection: its own lower mass over the same Kv. */
    o->var[0].delta = delta;
    for (size_t v = 1; v < o->n_var; v++) o->var[v].delta = o->var[v].m_lower * o->gravity / Kv;
    o->delta = delta;
    o->W = W;
    eval_functions(p, o, want_grad, f, grad, g, jac);
    return ISO_OK;
}

double iso_objective_var_value(const iso_problem *p, size_t k, double xk)
{
    double v, dv;
    unscale(&p->obj->d->vars[k], fmin(fmax(xk, 0.0), 1.0), &v, &dv);
    return v;
}

const char *iso_objective_var_unit(const iso_problem *p, size_t k)
{
    return p->obj->d->vars[k].unit;
}

double iso_problem_var_unit_factor(const iso_problem *p, size_t k)
{
    if (!p || k >= p->n || p->mode != PROBLEM_SPEC) return 1;
    return p->obj->d->vars[k].unit_factor;
}

/* After an evaluation: objective term t's value in SI, sense x the
 * quantity, as the term stands; a worst-case term over conditions gives
 * the true worst, max_c sense v_c, where the term itself is the soft-max
 * above it (over_conditions). Aircraft problems only. */
int iso_objective_term_softmax(const iso_problem *p, size_t t)
{
    if (!p || p->mode != PROBLEM_SPEC || t >= p->obj->d->n_obj || p->obj->bench_mode) return 0;
    const design_item *it = p->obj->slot[t].it;
    return it && it->nc > 1 && it->agg == COND_WORST;
}

iso_status iso_objective_term_worst(iso_problem *p, size_t t, double *value)
{
    if (!p || p->mode != PROBLEM_SPEC || t >= p->obj->d->n_obj || p->obj->bench_mode) return ISO_ERR_INVALID;
    iso_objective *o = p->obj;
    const qty_slot *sl = &o->slot[t];
    const design_item *it = sl->it;
    if (!(it->nc > 1 && it->agg == COND_WORST)) {
        *value = o->fv[t];
        return ISO_OK;
    }
    double mx = -INFINITY;
    for (size_t j = 0; j < it->nc; j++) {
        qty_slot c = *sl;
        c.h = it->h0 + (sl->qd->harmonics ? j : 0);
        c.cond = it->c0 + j;
        double v;
        sl->qd->value(o, &c, 0, &v, NULL);
        v *= sl->qd->obj_sense;
        mx = isnan(v) || v > mx ? v : mx;
    }
    *value = mx;
    return ISO_OK;
}

/* After an evaluation: constraint item ITEM's quantity (the item of scalar s)
 * over all of its scalars, one per operating condition taken (or the
 * weighted mean's one): the largest value in SI, evaluated from the
 * quantity itself (no cancellation through g at a far limit), and the
 * largest g; *count the number of scalars (value and gmax NULL: the count
 * alone, with no evaluation needed). Aircraft problems only
 * (ISO_ERR_INVALID otherwise). */
iso_status iso_objective_constraint_item_worst(iso_problem *p, size_t s, double *value, double *gmax, size_t *count)
{
    if (!p || p->mode != PROBLEM_SPEC || s >= p->m || p->obj->bench_mode) return ISO_ERR_INVALID;
    iso_objective *o = p->obj;
    size_t i = o->con_item[s], first = o->con_first[i], cnt = o->con_first[i + 1] - first;
    double vmax = -INFINITY, gm = -INFINITY;
    if (count) *count = cnt;
    if (!value && !gmax) return ISO_OK; /* the count alone: needs no evaluation */
    for (size_t t = first; t < first + cnt; t++) {
        const qty_slot *sl = &o->slot[o->d->n_obj + t];
        double v;
        if (sl->weighted) weighted_value(o, sl, sl->index, &v, NULL);
        else sl->qd->value(o, sl, sl->index, &v, NULL);
        /* NaN-propagating: a NaN anywhere makes the worst NaN. */
        vmax = isnan(v) || v > vmax ? v : vmax;
        double gt = o->fv[o->d->n_obj + t];
        gm = isnan(gt) || gt > gm ? gt : gm;
    }
    if (value) *value = vmax;
    if (gmax) *gmax = gm;
    return ISO_OK;
}

void iso_objective_constraint_report(const iso_problem *p, size_t s, const double *g, double *value,
                                     double *limit, int *is_lower)
{
    const iso_objective *o = p->obj;
    if (o->bench_mode && (int)s == o->reach_con) {
        if (value) *value = 0.02 * (1 - g[s]);
        if (limit) *limit = 0.02;
        if (is_lower) *is_lower = 1;
        return;
    }
    const qty_slot *sl = &o->slot[o->d->n_obj + s];
    iso_quantity_report(sl->qd, sl->it->limit, g[s], iso_spec_units(o->spec) == ISO_UNITS_IMPERIAL, value, limit,
                        is_lower);
}

const iso_model *iso_problem_model(const iso_problem *p)
{
    return p && p->mode == PROBLEM_SPEC ? p->obj->model : NULL;
}

double iso_problem_objective_si(const iso_problem *p)
{
    if (!p || p->mode != PROBLEM_SPEC) return NAN;
    const iso_objective *o = p->obj;
    double v = 0;
    for (size_t i = 0; i < o->d->n_obj; i++) v += o->d->obj[i].weight * o->fv[i];
    return v;
}

void iso_objective_view(const iso_problem *p, iso_design_view *v)
{
    const iso_objective *o = p->obj;
    v->spec = o->spec;
    v->cas = o->cas;
    v->d = o->d;
    v->nv = o->nv;
    v->ne = o->ne;
    v->v = o->v;
    v->def = &o->def;
    v->el = o->el;
    v->model = o->model;
    v->bench_mode = o->bench_mode;
    v->bench = &o->bench;
}

/* ------------------------------------------------------------------------ */
/* Updates (no allocation: they change the problem's own design
 * description, the scaled bounds/start and the constraint names in
 * place), additions and copies (these set up anew).                       */

size_t iso_problem_n_objective_terms(const iso_problem *p)
{
    return p && p->mode == PROBLEM_SPEC ? p->obj->d->n_obj : 0;
}

double iso_objective_size(const iso_problem *p)
{
    double s = 0;
    if (p && p->mode == PROBLEM_SPEC)
        for (size_t i = 0; i < p->obj->d->n_obj; i++) s += fabs(p->obj->d->obj[i].weight);
    return s > 0 && isfinite(s) ? s : 1;
}

size_t iso_objective_active_terms(const iso_problem *p)
{
    size_t n = 0;
    if (p && p->mode == PROBLEM_SPEC)
        for (size_t i = 0; i < p->obj->d->n_obj; i++) n += p->obj->d->obj[i].weight != 0;
    return n;
}

size_t iso_problem_find_objective_term(const iso_problem *p, const char *quantity)
{
    const iso_quantity *qd = iso_quantity_find(quantity);
    if (!p || p->mode != PROBLEM_SPEC || !qd) return ISO_NOT_FOUND;
    for (size_t i = 0; i < p->obj->d->n_obj; i++)
        if (p->obj->d->obj[i].qd == qd) return i;
    return ISO_NOT_FOUND;
}

size_t iso_problem_find_constraint(const iso_problem *p, const char *quantity)
{
    const iso_quantity *qd = iso_quantity_find(quantity);
    if (!p || p->mode != PROBLEM_SPEC || !qd) return ISO_NOT_FOUND;
    const iso_objective *o = p->obj;
    for (size_t s = 0; s < p->m; s++) {
        const qty_slot *sl = &o->slot[o->d->n_obj + s];
        if (sl->qd == qd) return s;
    }
    return ISO_NOT_FOUND;
}

double iso_problem_constraint_limit(const iso_problem *p, size_t i)
{
    if (!p || p->mode != PROBLEM_SPEC || i >= p->m) return NAN;
    const qty_slot *sl = &p->obj->slot[p->obj->d->n_obj + i];
    return sl->it ? sl->it->limit : NAN;
}

double iso_problem_constraint_dg_dlnlimit(const iso_problem *p, size_t i, double g)
{
    if (!p || p->mode != PROBLEM_SPEC || i >= p->m) return NAN;
    const qty_slot *sl = &p->obj->slot[p->obj->d->n_obj + i];
    return sl->it && sl->qd ? iso_quantity_dg_dlnlimit(sl->qd, g) : NAN;
}

const char *iso_problem_constraint_quantity(const iso_problem *p, size_t i)
{
    if (!p || p->mode != PROBLEM_SPEC || i >= p->m) return "";
    const qty_slot *sl = &p->obj->slot[p->obj->d->n_obj + i];
    return sl->qd ? sl->qd->name : "";
}

iso_status iso_problem_update_objective_weight(iso_problem *p, size_t term, double w)
{
    if (!p) return ISO_ERR_INVALID;
    p->msg[0] = 0;
    if (p->mode != PROBLEM_SPEC || term >= p->obj->d->n_obj || !isfinite(w) || w < 0) {
        iso_fmt(p->msg, sizeof p->msg, "update_objective_weight: need a spec problem, term < %zu and a finite "
                "weight >= 0", p->mode == PROBLEM_SPEC ? p->obj->d->n_obj : 0);
        return ISO_ERR_INVALID;
    }
    p->obj->dd.obj[term].weight = w;
    return ISO_OK;
}

iso_status iso_problem_update_constraint_limit(iso_problem *p, size_t i, double limit_si)
{
    if (!p) return ISO_ERR_INVALID;
    p->msg[0] = 0;
    if (p->mode != PROBLEM_SPEC || i >= p->m) {
        iso_fmt(p->msg, sizeof p->msg, "update_constraint_limit: need a spec problem and i < %zu", p->m);
        return ISO_ERR_INVALID;
    }
    iso_objective *o = p->obj;
    const qty_slot *sl = &o->slot[o->d->n_obj + i];
    if (!sl->it) {
        iso_fmt(p->msg, sizeof p->msg, "constraint %zu (%s) has a fixed limit", i, p->cname[i]);
        return ISO_ERR_INVALID;
    }
    if (!isfinite(limit_si) || !(limit_si > 0) || ((sl->qd->keys & QK_BELOW_HALF) && !(limit_si < 0.5))) {
        iso_fmt(p->msg, sizeof p->msg, "constraint %zu (%s): the limit must be finite and positive%s (got %g)", i,
                sl->qd->name, sl->qd->keys & QK_BELOW_HALF ? ", below 0.5" : "", limit_si);
        return ISO_ERR_INVALID;
    }
    o->dd.con[o->con_item[i]].limit = limit_si;
    name_constraints(p, o);
    return ISO_OK;
}

iso_status iso_problem_update_bounds(iso_problem *p, size_t k, double lo_si, double hi_si)
{
    if (!p) return ISO_ERR_INVALID;
    p->msg[0] = 0;
    if (p->mode == PROBLEM_NONE || k >= p->n || !isfinite(lo_si) || !isfinite(hi_si) || !(lo_si <= hi_si)) {
        iso_fmt(p->msg, sizeof p->msg, "update_bounds: need a set-up problem, k < %zu and finite lo <= hi", p->n);
        return ISO_ERR_INVALID;
    }
    if (p->mode == PROBLEM_CALLBACK) {
        p->lo[k] = lo_si;
        p->hi[k] = hi_si;
        p->x0[k] = fmin(fmax(p->x0[k], lo_si), hi_si);
        return ISO_OK;
    }
    design_var *v = &p->obj->dd.vars[k];
    if (v->log_scale && !(lo_si > 0)) {
        iso_fmt(p->msg, sizeof p->msg, "variable %s: scale: log needs positive bounds", v->name);
        return ISO_ERR_INVALID;
    }
    v->lo = lo_si;
    v->hi = hi_si;
    v->v0 = fmin(fmax(v->v0, lo_si), hi_si);
    p->lo[k] = 0;
    p->hi[k] = hi_si > lo_si ? 1 : 0;
    p->x0[k] = scale_of(v, v->v0);
    return ISO_OK;
}

iso_status iso_problem_update_start(iso_problem *p, const double *x0)
{
    if (!p) return ISO_ERR_INVALID;
    p->msg[0] = 0;
    if (p->mode == PROBLEM_NONE || !x0) {
        iso_fmt(p->msg, sizeof p->msg, "update_start: need a set-up problem and a start");
        return ISO_ERR_INVALID;
    }
    for (size_t k = 0; k < p->n; k++)
        if (!(x0[k] >= p->lo[k]) || !(x0[k] <= p->hi[k])) {
            iso_fmt(p->msg, sizeof p->msg, "update_start: x0[%zu] = %g lies outside [%g, %g]", k, x0[k], p->lo[k],
                    p->hi[k]);
            return ISO_ERR_INVALID;
        }
    for (size_t k = 0; k < p->n; k++) {
        p->x0[k] = x0[k];
        if (p->mode == PROBLEM_SPEC) {
            double dv;
            unscale(&p->obj->dd.vars[k], x0[k], &p->obj->dd.vars[k].v0, &dv);
        }
    }
    return ISO_OK;
}

/* Set up dst from src's own description (plus an extra item), keeping the
 * objective's scales (the sizes of its terms at the spec's start; an added
 * term, last, takes its own). */
static iso_status resetup(iso_problem *dst, const iso_problem *src, const design_item *extra_con,
                          const design_item *extra_obj)
{
    const iso_objective *o = src->obj;
    iso_status st = problem_setup(dst, o->spec, o->d, extra_con, extra_obj);
    if (st != ISO_OK) return st;
    memcpy(dst->obj->obj_scale, o->obj_scale, o->d->n_obj * sizeof *o->obj_scale);
    memcpy(dst->obj->agg_s, o->agg_s, o->d->n_obj * sizeof *o->agg_s);
    memcpy(dst->x0, src->x0, src->n * sizeof *src->x0);
    return ISO_OK;
}

/* Why quantity qd cannot be a constraint of problem o by a limit alone
 * (iso_problem_add_constraint), or NULL when it can. */
static const char *limit_alone_refusal(const iso_objective *o, const iso_quantity *qd)
{
    unsigned form = o->bench_mode ? QF_BENCH : QF_AIRCRAFT;
    if (!(qd->con_forms & form))
        return o->bench_mode ? "a bench rig (bench:) has no such quantity"
                             : "it is a quantity of bench rigs, not of an aircraft";
    if (qd->keys & (QK_AT_DIRECTION | QK_OF | QK_LOAD_FACTOR | QK_GUST | QK_LAG))
        return "it needs keys that a limit alone does not give (state it in the spec's constraints)";
    if ((qd->keys & QK_PIVOT) && !(o->d->pivot_spacing > 0)) return "it needs design.pivot_spacing";
    if ((qd->keys & QK_BARS) && o->n_bars == 0) return "the model has no bar";
    return NULL;
}

iso_status iso_problem_add_constraint(iso_problem *p, const char *quantity, double limit_si, size_t *first)
{
    if (!p) return ISO_ERR_INVALID;
    p->msg[0] = 0;
    const iso_quantity *qd = iso_quantity_find(quantity);
    if (p->mode != PROBLEM_SPEC || !qd) {
        iso_fmt(p->msg, sizeof p->msg, "add_constraint: need a spec problem and a quantity of the table (got \"%s\")",
                quantity ? quantity : "(null)");
        return ISO_ERR_INVALID;
    }
    iso_objective *o = p->obj;
    /* Say which of the reasons it is, and what can be constrained instead:
     * a bench rig has no static deflection, and "it is not a constraint of
     * this problem's form" told the user neither. */
    const char *why = limit_alone_refusal(o, qd);
    if (why) {
        char alt[256] = "";
        size_t len = 0;
        for (size_t i = 0; i < iso_quantity_count(); i++) {
            const iso_quantity *q = iso_quantity_at(i);
            if (limit_alone_refusal(o, q)) continue;
            int w = snprintf(alt + len, sizeof alt - len, "%s%s", len ? ", " : "", q->name);
            if (w < 0 || (size_t)w >= sizeof alt - len) break;
            len += (size_t)w;
        }
        iso_fmt(p->msg, sizeof p->msg, "add_constraint: %s cannot be constrained here by a limit alone: %s; this problem "
                "can limit %s", qd->name, why, alt[0] ? alt : "none by a limit alone");
        return ISO_ERR_INVALID;
    }
    if (!isfinite(limit_si) || !(limit_si > 0) || ((qd->keys & QK_BELOW_HALF) && !(limit_si < 0.5))) {
        iso_fmt(p->msg, sizeof p->msg, "add_constraint: %s: the limit must be finite and positive (got %g)", qd->name,
                limit_si);
        return ISO_ERR_INVALID;
    }
    design_item it;
    memset(&it, 0, sizeof it);
    it.qd = qd;
    it.limit = limit_si;
    it.is_min = iso_quantity_lower(qd);
    it.weight = 1;
    it.element = -1;
    iso_fmt(it.key, sizeof it.key, "added constraints[%zu]", o->d->n_con);
    iso_problem *t = iso_problem_create();
    if (!t) {
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    iso_status st = resetup(t, p, &it, NULL);
    if (st != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "%s", t->msg);
        iso_problem_destroy(t);
        return st;
    }
    size_t evals = p->evals, idx = t->obj->con_first[t->obj->d->n_con - 1];
    iso_problem_clear(p);
    *p = *t;
    free(t);
    p->evals = evals;
    p->msg[0] = 0;
    if (first) *first = idx;
    return ISO_OK;
}

iso_status iso_problem_add_objective_term(iso_problem *p, const char *quantity, double weight, size_t *term)
{
    if (!p) return ISO_ERR_INVALID;
    p->msg[0] = 0;
    const iso_quantity *qd = iso_quantity_find(quantity);
    if (p->mode != PROBLEM_SPEC || !qd || !isfinite(weight) || weight < 0) {
        iso_fmt(p->msg, sizeof p->msg, "add_objective_term: need a spec problem, a quantity of the table (got \"%s\") "
                "and a finite weight >= 0", quantity ? quantity : "(null)");
        return ISO_ERR_INVALID;
    }
    iso_objective *o = p->obj;
    unsigned form = o->bench_mode ? QF_BENCH : QF_AIRCRAFT;
    if (!qd->obj_sense || !(qd->obj_forms & form) || (qd->keys & (QK_AT_DIRECTION | QK_BAND | QK_TARGET_BAR))) {
        iso_fmt(p->msg, sizeof p->msg, "add_objective_term: %s cannot be an objective term here by a weight alone (it "
                "is not an objective of this problem's form, or it needs keys: give it in the spec)", qd->name);
        return ISO_ERR_INVALID;
    }
    design_item it;
    memset(&it, 0, sizeof it);
    it.qd = qd;
    it.weight = weight;
    it.element = -1;
    iso_fmt(it.key, sizeof it.key, "added objective[%zu]", o->d->n_obj);
    iso_problem *t = iso_problem_create();
    if (!t) {
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    iso_status st = resetup(t, p, NULL, &it);
    if (st != ISO_OK) {
        iso_fmt(p->msg, sizeof p->msg, "%s", t->msg);
        iso_problem_destroy(t);
        return st;
    }
    size_t evals = p->evals, idx = t->obj->d->n_obj - 1;
    iso_problem_clear(p);
    *p = *t;
    free(t);
    p->evals = evals;
    p->msg[0] = 0;
    if (term) *term = idx;
    return ISO_OK;
}

iso_problem *iso_problem_copy(const iso_problem *p, iso_status *st)
{
    iso_status s = ISO_ERR_INVALID;
    iso_problem *c = NULL;
    if (!p || p->mode == PROBLEM_NONE) goto done;
    c = iso_problem_create();
    if (!c) {
        s = ISO_ERR_NOMEM;
        goto done;
    }
    if (p->mode == PROBLEM_CALLBACK) {
        s = iso_problem_setup_callback(c, p->n, p->m, p->lo, p->hi, p->x0, p->fn, p->user);
        if (s == ISO_OK) {
            memcpy(c->vname, p->vname, p->n * sizeof *p->vname);
            memcpy(c->cname, p->cname, p->m * sizeof *p->cname);
        }
    } else
        s = resetup(c, p, NULL, NULL);
    if (s != ISO_OK) {
        iso_problem_destroy(c);
        c = NULL;
    }
done:
    if (st) *st = s;
    return c;
}

/* ------------------------------------------------------------------------ */
/* travel, verified by time integration (iso_opt_result_travel)            */

/* The travel scalar's figure by time integration under its condition c:
 *     m_S g max_k |n_s s_i + n_g d_i(t_k) / F|,
 * d_i(t) the element's deflection in the transient module's response to
 * the 1/2 sin^2 pulse of 1 g (the hub force F = GW at its peak), every DOF
 * and the model's damping (what `isotune transient --dofs all` computes),
 * sampled at its steps; s_i the same trimmed static part as the envelope
 * (iso_qv_travel). The pulse's response is linear in n_g, so one run per
 * variant serves every element. *at: the time of the largest sample. */
static iso_status travel_integrated(iso_objective *o, iso_transient *tr, const iso_transient_settings *ts,
                                    iso_transient_result *res, const design_item **res_it, const design_item *it,
                                    size_t cond, size_t ei, double *value, double *at, char *msg, size_t ms)
{
    size_t vi = (size_t)o->cond[cond].var, n = o->n, L0 = ISO_BODY_DOF;
    variant *va = &o->var[vi];
    double ga[6], gb[6];
    iso_element_rows(iso_model_element(va->model, ei), va->def.upper.cg, va->def.lower.cg, ga, gb);
    if (!lower_statics(o, va)) {
        iso_fmt(msg, ms, "the lower body's stiffness K_FF is not positive definite");
        return ISO_ERR_SINGULAR;
    }
    const double *q = va->tc + (n - L0) * (n - L0);
    double sd = 0;
    for (int k = 0; k < 6; k++) sd -= gb[k] * q[L0 + k];
    double load = (va->def.upper.mass + va->def.lower.mass) * o->gravity, u0 = it->load_factor * sd;
    *at = 0;
    if (!(it->gust != 0 && it->duration > 0)) { /* no pulse: the static part alone, as the envelope */
        *value = load * fabs(u0);
        return ISO_OK;
    }
    iso_transient_result *r = &res[vi];
    if (res_it[vi] != it) {
        iso_transient_result_free(r);
        res_it[vi] = NULL;
        iso_transient_settings s = *ts;
        s.input = ISO_TRANSIENT_SIN2;
        s.duration_s = it->duration;
        s.load_factor_g = 1;
        s.dofs = ISO_TRANSIENT_DOF_ALL;
        s.histories = 1;
        /* The spec's transient.eta_frequency, as `isotune transient` takes
         * it, unless the caller gave one: the loss factors' equivalent
         * viscous damping (without it the check read VF-1 +3.9 % against
         * the transient command at eta 0.2, eta_frequency 3 Hz). */
        const iso_spec_transient *sp = o->spec ? iso_spec_transient_section(o->spec) : NULL;
        if (!(s.eta_omega > 0) && sp && sp->eta_omega > 0) s.eta_omega = sp->eta_omega;
        iso_status st = iso_transient_run(tr, va->model, o->cas, &s, r);
        if (st != ISO_OK) {
            /* its messages mostly say "transient: " already */
            const char *tm = iso_transient_message(tr);
            iso_fmt(msg, ms, "%s%s", strncmp(tm, "transient: ", 11) ? "transient: " : "", tm);
            return st;
        }
        res_it[vi] = it;
    }
    const double *d = r->deflection_m + ei * r->n_steps;
    double best = fabs(u0), F = r->load_n;
    for (size_t k = 0; k < r->n_steps; k++) {
        double u = fabs(u0 + it->gust * d[k] / F);
        if (u > best) {
            best = u;
            *at = r->time_s[k];
        }
    }
    *value = load * best;
    return ISO_OK;
}

void iso_objective_travel_settings(const iso_transient_settings *ts, iso_transient_settings *s)
{
    if (ts) {
        *s = *ts;
        return;
    }
    iso_transient_settings_default(s);
    s->steps_per_period = ISO_OPT_TRAVEL_STEPS;
}

iso_status iso_objective_travel_verify(iso_problem *p, const double *x, const iso_transient_settings *ts_in, double tol,
                                       iso_opt_travel *rows, size_t cap, size_t *n_rows)
{
    iso_transient_settings ts0, *ts = &ts0;
    iso_objective_travel_settings(ts_in, &ts0);
    *n_rows = 0;
    if (!p || p->mode != PROBLEM_SPEC || p->obj->bench_mode) return ISO_OK;
    iso_objective *o = p->obj;
    size_t cnt = 0;
    for (size_t s = 0; s < p->m; s++) cnt += !strcmp(o->slot[o->d->n_obj + s].qd->name, "travel");
    if (!cnt) return ISO_OK;
    double f;
    iso_status st = iso_objective_eval(p, x, &f, NULL, NULL, NULL);
    if (st != ISO_OK) return st;
    iso_transient *tr = iso_transient_create();
    iso_transient_result *res = calloc(o->n_var, sizeof *res);
    const design_item **res_it = calloc(o->n_var, sizeof *res_it);
    if (!tr || !res || !res_it) {
        iso_transient_destroy(tr);
        free(res);
        free(res_it);
        iso_fmt(p->msg, sizeof p->msg, "out of memory");
        return ISO_ERR_NOMEM;
    }
    for (size_t s = 0; s < p->m && st == ISO_OK; s++) {
        const qty_slot *sl = &o->slot[o->d->n_obj + s];
        if (strcmp(sl->qd->name, "travel")) continue;
        const design_item *it = sl->it;
        iso_opt_travel t;
        t.constraint = s;
        t.limit_m = it->limit;
        if (sl->weighted) weighted_value(o, sl, sl->index, &t.envelope_m, NULL);
        else sl->qd->value(o, sl, sl->index, &t.envelope_m, NULL);
        /* aggregate: weighted bounds the conditions' weighted mean: the
         * integrated figure is the same mean (and has no one time). */
        size_t c0 = sl->weighted ? it->c0 : sl->cond, nc = sl->weighted ? it->nc : 1;
        double W = 0, acc = 0, at = 0;
        for (size_t j = 0; j < nc; j++) W += o->cond[c0 + j].weight;
        for (size_t j = 0; j < nc && st == ISO_OK; j++) {
            double v = NAN;
            char m[ISO_MSG_MAX - 96];
            st = travel_integrated(o, tr, ts, res, res_it, it, c0 + j, (size_t)sl->index, &v, &at, m, sizeof m);
            if (st != ISO_OK)
                iso_fmt(p->msg, sizeof p->msg, "travel by time integration (%s): %s",
                        iso_problem_constraint_name(p, s), m);
            acc += (nc > 1 ? o->cond[c0 + j].weight / W : 1) * v;
        }
        t.integrated_m = acc;
        t.at_s = nc > 1 ? NAN : at;
        t.exceeds = t.integrated_m > t.limit_m * (1 + tol);
        t.kappa = iso_objective_travel_kappa(p, s);
        if (rows && *n_rows < cap) rows[*n_rows] = t;
        ++*n_rows;
    }
    for (size_t v = 0; v < o->n_var; v++) iso_transient_result_free(&res[v]);
    free(res);
    free(res_it);
    iso_transient_destroy(tr);
    return st;
}

double iso_objective_travel_kappa(const iso_problem *p, size_t s)
{
    if (!p || p->mode != PROBLEM_SPEC || s >= p->m || !p->obj->tkappa) return 1;
    return p->obj->tkappa[s];
}

iso_status iso_objective_travel_calibrate(iso_problem *p, size_t s, double kappa)
{
    if (!p || p->mode != PROBLEM_SPEC || p->obj->bench_mode || s >= p->m || !(kappa >= 1) || !isfinite(kappa) ||
        strcmp(p->obj->slot[p->obj->d->n_obj + s].qd->name, "travel"))
        return ISO_ERR_INVALID;
    iso_objective *o = p->obj;
    if (!o->tkappa) {
        if (!(o->tkappa = malloc(p->m * sizeof *o->tkappa))) return ISO_ERR_NOMEM;
        for (size_t i = 0; i < p->m; i++) o->tkappa[i] = 1;
    }
    o->tkappa[s] = kappa;
    return ISO_OK;
}
