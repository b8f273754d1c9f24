/* iso_model: validates a model definition and assembles M, K, C, K_I. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void iso_element_default(iso_element *e, iso_element_kind kind)
{
    memset(e, 0, sizeof *e);
    e->kind = kind;
    e->dir[2] = 1.0;
    e->shares_mass_with = -1;
}

iso_model *iso_model_create(void)
{
    iso_model *m = calloc(1, sizeof *m);
    return m;
}

static void model_clear(iso_model *m)
{
    free(m->el);
    free(m->dual_dof);
    free(m->M);
    free(m->K);
    free(m->C);
    free(m->KI);
    free(m->hub_load);
    free(m->resp_row);
    free(m->scratch);
    m->scratch = NULL;
    m->el = NULL;
    m->dual_dof = NULL;
    m->M = m->K = m->C = m->KI = m->hub_load = m->resp_row = NULL;
    m->n = m->n_el = 0;
}

void iso_model_destroy(iso_model *m)
{
    if (!m) return;
    model_clear(m);
    free(m);
}

const char *iso_model_message(const iso_model *m) { return m ? m->msg : ""; }

static int finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

static iso_status check_body(iso_model *m, const iso_body *b, const char *what)
{
    if (!(b->mass > 0) || !isfinite(b->mass)) {
        iso_fmt(m->msg, sizeof m->msg, "%s: mass must be positive and finite (got %g kg)", what,
                b->mass);
        return ISO_ERR_INVALID;
    }
    for (int i = 0; i < 9; i++)
        if (!isfinite(b->inertia[i])) {
            iso_fmt(m->msg, sizeof m->msg, "%s: inertia must be finite", what);
            return ISO_ERR_INVALID;
        }
    if (!iso_spd3(b->inertia)) {
        iso_fmt(m->msg, sizeof m->msg,
                "%s: inertia must be symmetric positive definite (got xx=%g yy=%g zz=%g "
                "xy=%g xz=%g yz=%g kg m^2)",
                what, b->inertia[0], b->inertia[4], b->inertia[8], b->inertia[3], b->inertia[6],
                b->inertia[7]);
        return ISO_ERR_INVALID;
    }
    if (!finite3(b->cg)) {
        iso_fmt(m->msg, sizeof m->msg, "%s: cg must be finite", what);
        return ISO_ERR_INVALID;
    }
    return ISO_OK;
}

/* mu = M [rho(rho - 1) + j]: the bar's effective antiresonant mass. */
static double bar_factor(const iso_element *e) { return e->rho * (e->rho - 1.0) + e->j; }

iso_status iso_element_prepare(iso_element *e, size_t i, char *msg, size_t ms)
{
    const char *nm = e->name[0] ? e->name : "(unnamed)";
    double dn = sqrt(iso_dot3(e->dir, e->dir));
    if (!finite3(e->point)) {
        iso_fmt(msg, ms, "element %zu (%s): point must be finite", i, nm);
        return ISO_ERR_INVALID;
    }
    if (!(dn > 0) || !isfinite(dn)) {
        iso_fmt(msg, ms, "element %zu (%s): direction must be a non-zero vector",
                i, nm);
        return ISO_ERR_INVALID;
    }
    for (int k = 0; k < 3; k++) e->dir[k] /= dn;
    if (!(e->k > 0) || !isfinite(e->k)) {
        iso_fmt(msg, ms,
                "element %zu (%s): spring rate K must be positive and finite (got %g N/m)", i,
                nm, e->k);
        return ISO_ERR_INVALID;
    }
    if (!(e->c >= 0) || !isfinite(e->c) || !(e->eta >= 0) || !isfinite(e->eta)) {
        iso_fmt(msg, ms, "element %zu (%s): damping C and eta must be >= 0", i, nm);
        return ISO_ERR_INVALID;
    }
    if (e->kind == ISO_ELEMENT_SPRING) {
        e->mass = 0;
        return ISO_OK;
    }
    if (e->kind != ISO_ELEMENT_BAR && e->kind != ISO_ELEMENT_DUAL_BAR) {
        iso_fmt(msg, ms, "element %zu (%s): unknown kind %d", i, nm, (int)e->kind);
        return ISO_ERR_INVALID;
    }
    if (!isfinite(e->rho) || !isfinite(e->j) || !(e->j >= 0)) {
        iso_fmt(msg, ms, "element %zu (%s): rho must be finite and j >= 0", i, nm);
        return ISO_ERR_INVALID;
    }
    double f = bar_factor(e);
    if (!(f > 0)) {
        iso_fmt(msg, ms,
                "element %zu (%s): rho(rho-1) + j must be positive for an antiresonance "
                "(rho=%g, j=%g gives %g)",
                i, nm, e->rho, e->j, f);
        return ISO_ERR_INVALID;
    }
    if (e->kind == ISO_ELEMENT_DUAL_BAR && (e->tune_omega != 0 || e->tune_omega2 != 0)) {
        char why[ISO_MSG_MAX / 2];
        if (iso_dual_bar_tune(e, e->tune_omega, e->tune_omega2, &e->mass, &e->m3, &e->k3, why,
                              sizeof why) != ISO_OK) {
            iso_fmt(msg, ms, "element %zu (%s): %s", i, nm, why);
            return ISO_ERR_INVALID;
        }
    } else if (e->tune_omega > 0 && isfinite(e->tune_omega)) {
        /* Tuning rule: omega_A^2 = K / (M [rho(rho-1) + j])  =>  M = K / (omega_A^2 f). */
        e->mass = e->k / (e->tune_omega * e->tune_omega * f);
    } else if (e->tune_omega != 0) {
        iso_fmt(msg, ms, "element %zu (%s): tuning frequency must be positive", i,
                nm);
        return ISO_ERR_INVALID;
    }
    if (!(e->mass > 0) || !isfinite(e->mass)) {
        iso_fmt(msg, ms,
                "element %zu (%s): bar tuning mass must be positive and finite (got %g kg)", i,
                nm, e->mass);
        return ISO_ERR_INVALID;
    }
    if (e->kind == ISO_ELEMENT_DUAL_BAR) {
        if (!(e->m3 > 0) || !isfinite(e->m3) || !(e->k3 > 0) || !isfinite(e->k3) ||
            !isfinite(e->lambda) || !(e->c3 >= 0) || !isfinite(e->c3) || !(e->eta3 >= 0) ||
            !isfinite(e->eta3)) {
            iso_fmt(msg, ms,
                    "element %zu (%s): dual bar needs M3 > 0, K3 > 0, finite lambda, C3 and "
                    "eta3 >= 0",
                    i, nm);
            return ISO_ERR_INVALID;
        }
    }
    return ISO_OK;
}

static iso_status check_element(iso_model *m, iso_element *e, size_t i)
{
    const char *nm = e->name[0] ? e->name : "(unnamed)";
    iso_status st = iso_element_prepare(e, i, m->msg, sizeof m->msg);
    if (st != ISO_OK) return st;
    if (e->kind == ISO_ELEMENT_SPRING) return ISO_OK;
    if (e->shares_mass_with >= 0) {
        if ((size_t)e->shares_mass_with >= i ||
            m->el[e->shares_mass_with].kind == ISO_ELEMENT_SPRING) {
            iso_fmt(m->msg, sizeof m->msg,
                    "element %zu (%s): shares_mass_with must name an earlier bar", i, nm);
            return ISO_ERR_INVALID;
        }
    }
    return ISO_OK;
}

/* X += s * u v^T over the full n x n matrix (column-major). */
static void rank1(double *X, size_t n, double s, const double *u, const double *v)
{
    for (size_t c = 0; c < n; c++) {
        double vc = s * v[c];
        if (vc == 0) continue;
        for (size_t r = 0; r < n; r++) X[r + n * c] += u[r] * vc;
    }
}

iso_status iso_model_build(iso_model *m, const iso_model_def *def)
{
    if (!m) return ISO_ERR_INVALID;
    m->msg[0] = 0;
    if (!def || (def->n_elements > 0 && !def->elements)) {
        model_clear(m);
        iso_fmt(m->msg, sizeof m->msg, "model definition is NULL");
        return ISO_ERR_INVALID;
    }
    /* The same shape as the last build (an optimizer's next design): reuse every
     * buffer, so rebuilding allocates nothing. */
    size_t n_dual = 0;
    for (size_t i = 0; i < def->n_elements; i++) n_dual += def->elements[i].kind == ISO_ELEMENT_DUAL_BAR;
    int reuse = m->el && m->n_el == def->n_elements && m->n == 2 * ISO_BODY_DOF + n_dual;
    if (!reuse) model_clear(m);
    iso_status st;
    if ((st = check_body(m, &def->upper, "upper body")) != ISO_OK) return st;
    if ((st = check_body(m, &def->lower, "lower body")) != ISO_OK) return st;
    if ((st = check_body(m, &def->reference, "reference (unisolated) aircraft")) != ISO_OK)
        return st;
    if (!finite3(def->hub) || !finite3(def->response_point)) {
        iso_fmt(m->msg, sizeof m->msg, "hub and response point must be finite");
        return ISO_ERR_INVALID;
    }
    if (def->n_elements == 0) {
        iso_fmt(m->msg, sizeof m->msg,
                "the model has no isolator elements: the bodies are not connected");
        return ISO_ERR_SINGULAR;
    }
    size_t ne = def->n_elements;
    size_t n = 2 * ISO_BODY_DOF + n_dual;
    if (!reuse) {
        m->el = malloc(ne * sizeof *m->el);
        m->dual_dof = calloc(ne, sizeof *m->dual_dof);
        m->M = calloc(n * n, sizeof *m->M);
        m->K = calloc(n * n, sizeof *m->K);
        m->C = calloc(n * n, sizeof *m->C);
        m->KI = calloc(n * n, sizeof *m->KI);
        m->hub_load = calloc(ISO_NDIR * n, sizeof *m->hub_load);
        m->resp_row = calloc(ISO_NDIR * n, sizeof *m->resp_row);
        m->scratch = calloc(3 * n, sizeof *m->scratch);
        if (!m->el || !m->dual_dof || !m->M || !m->K || !m->C || !m->KI || !m->hub_load ||
            !m->resp_row || !m->scratch)
            goto nomem;
    } else {
        memset(m->M, 0, n * n * sizeof *m->M);
        memset(m->K, 0, n * n * sizeof *m->K);
        memset(m->C, 0, n * n * sizeof *m->C);
        memset(m->KI, 0, n * n * sizeof *m->KI);
        memset(m->hub_load, 0, ISO_NDIR * n * sizeof *m->hub_load);
        memset(m->resp_row, 0, ISO_NDIR * n * sizeof *m->resp_row);
    }
    memcpy(m->el, def->elements, ne * sizeof *m->el);
    m->n_el = ne;
    size_t nd = 2 * ISO_BODY_DOF;
    for (size_t i = 0; i < ne; i++) {
        if ((st = check_element(m, &m->el[i], i)) != ISO_OK) {
            model_clear(m);
            return st;
        }
        m->dual_dof[i] = m->el[i].kind == ISO_ELEMENT_DUAL_BAR ? nd++ : 0;
    }
    m->n = n;
    double *ga = m->scratch;
    double *gb = ga + n, *t = ga + 2 * n;
    m->def = *def;
    m->def.elements = m->el;
    const double *cR = def->upper.cg, *cF = def->lower.cg;

    /* Rigid-body blocks: diag(m I3, I_cg) for each body at its own cg. */
    const iso_body *bodies[2] = {&def->upper, &def->lower};
    for (int b = 0; b < 2; b++) {
        size_t o = (size_t)b * ISO_BODY_DOF;
        for (int i = 0; i < 3; i++) m->M[(o + i) + n * (o + i)] = bodies[b]->mass;
        for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++)
                m->M[(o + 3 + r) + n * (o + 3 + c)] = bodies[b]->inertia[r + 3 * c];
    }

    m->damped = 0;
    for (size_t i = 0; i < ne; i++) {
        const iso_element *e = &m->el[i];
        double pR[3], pF[3];
        for (int k = 0; k < 3; k++) {
            pR[k] = e->point[k] - cR[k];
            pF[k] = e->point[k] - cF[k];
        }
        memset(ga, 0, 3 * n * sizeof *ga);
        /* a = G(P - c_R, e) q_R,  b = G(P - c_F, e) q_F */
        iso_G(pR, e->dir, ga);
        iso_G(pF, e->dir, gb + ISO_BODY_DOF);
        /* d = a - b:  K += k d d^T,  C += c d d^T,  K_I += eta k d d^T */
        for (size_t r = 0; r < n; r++) t[r] = ga[r] - gb[r];
        rank1(m->K, n, e->k, t, t);
        if (e->c > 0) rank1(m->C, n, e->c, t, t);
        if (e->eta > 0) rank1(m->KI, n, e->eta * e->k, t, t);
        if (e->c > 0 || e->eta > 0) m->damped = 1;
        if (e->kind == ISO_ELEMENT_SPRING) continue;
        /* Bar: M [ (1-rho)^2 + j , rho(1-rho) - j ; rho(1-rho) - j , rho^2 + j ] in (a, b):
         * kinetic energy 1/2 M ((1-rho) a' + rho b')^2 + 1/2 M j (a' - b')^2. */
        double Mb = e->mass, rho = e->rho, j = e->j;
        for (size_t r = 0; r < n; r++) t[r] = (1.0 - rho) * ga[r] + rho * gb[r];
        rank1(m->M, n, Mb, t, t);
        for (size_t r = 0; r < n; r++) t[r] = ga[r] - gb[r];
        rank1(m->M, n, Mb * j, t, t);
        if (e->kind == ISO_ELEMENT_DUAL_BAR) {
            /* M3 moves (1 - lambda) a + lambda b + z3; spring 1/2 K3 z3^2. */
            size_t z3 = m->dual_dof[i];
            double lam = e->lambda;
            for (size_t r = 0; r < n; r++) t[r] = (1.0 - lam) * ga[r] + lam * gb[r];
            t[z3] = 1.0;
            rank1(m->M, n, e->m3, t, t);
            m->K[z3 + n * z3] += e->k3;
            m->C[z3 + n * z3] += e->c3;
            m->KI[z3 + n * z3] += e->eta3 * e->k3;
            if (e->c3 > 0 || e->eta3 > 0) m->damped = 1;
        }
    }

    /* Unit hub loads: f = [G(P_hub - c_R, e_axis)^T; 0]; moments act on w_R. */
    double ph[3];
    for (int k = 0; k < 3; k++) ph[k] = def->hub[k] - cR[k];
    for (int ax = 0; ax < 3; ax++) {
        double e[3] = {0, 0, 0}, row[6];
        e[ax] = 1;
        iso_G(ph, e, row);
        for (int k = 0; k < 6; k++) m->hub_load[(size_t)ax * n + k] = row[k];
        m->hub_load[(size_t)(3 + ax) * n + 3 + ax] = 1.0;
    }
    /* Response rows: lower body at the response point, G(p - c_F, e_d); rotations w_F. */
    double pr[3];
    for (int k = 0; k < 3; k++) pr[k] = def->response_point[k] - cF[k];
    for (int d = 0; d < 3; d++) {
        double e[3] = {0, 0, 0}, row[6];
        e[d] = 1;
        iso_G(pr, e, row);
        for (int k = 0; k < 6; k++) m->resp_row[(size_t)d * n + ISO_BODY_DOF + k] = row[k];
        m->resp_row[(size_t)(3 + d) * n + ISO_BODY_DOF + 3 + d] = 1.0;
    }

    /* Reference: M_S^{-1} = diag(1/m I3, I_S^{-1}) (inverse of the 3x3 by cofactors). */
    memset(m->Ms_inv, 0, sizeof m->Ms_inv);
    const double *I = def->reference.inertia;
    double c00 = I[4] * I[8] - I[7] * I[5], c01 = -(I[1] * I[8] - I[7] * I[2]),
           c02 = I[1] * I[5] - I[4] * I[2];
    double det = I[0] * c00 + I[3] * c01 + I[6] * c02;
    double inv[9] = {c00 / det,
                     c01 / det,
                     c02 / det,
                     -(I[3] * I[8] - I[6] * I[5]) / det,
                     (I[0] * I[8] - I[6] * I[2]) / det,
                     -(I[0] * I[5] - I[3] * I[2]) / det,
                     (I[3] * I[7] - I[6] * I[4]) / det,
                     -(I[0] * I[7] - I[6] * I[1]) / det,
                     (I[0] * I[4] - I[3] * I[1]) / det};
    for (int i = 0; i < 3; i++) m->Ms_inv[i + 6 * i] = 1.0 / def->reference.mass;
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) m->Ms_inv[(3 + r) + 6 * (3 + c)] = inv[r + 3 * c];
    return ISO_OK;
nomem:
    model_clear(m);
    iso_fmt(m->msg, sizeof m->msg, "out of memory building the model");
    return ISO_ERR_NOMEM;
}

size_t iso_model_ndof(const iso_model *m) { return m ? m->n : 0; }
const double *iso_model_mass_matrix(const iso_model *m) { return m ? m->M : NULL; }
const double *iso_model_stiffness_matrix(const iso_model *m) { return m ? m->K : NULL; }
const double *iso_model_damping_matrix(const iso_model *m) { return m ? m->C : NULL; }
const double *iso_model_loss_matrix(const iso_model *m) { return m ? m->KI : NULL; }
size_t iso_model_n_elements(const iso_model *m) { return m ? m->n_el : 0; }
int iso_model_is_damped(const iso_model *m) { return m ? m->damped : 0; }

const iso_element *iso_model_element(const iso_model *m, size_t i)
{
    return (m && i < m->n_el) ? &m->el[i] : NULL;
}

const double *iso_model_hub_load(const iso_model *m, int axis)
{
    if (!m || !m->n || axis < 0 || axis >= ISO_NDIR) return NULL;
    return m->hub_load + (size_t)axis * m->n;
}

const double *iso_model_response_row(const iso_model *m, int d)
{
    if (!m || !m->n || d < 0 || d >= ISO_NDIR) return NULL;
    return m->resp_row + (size_t)d * m->n;
}

iso_status iso_model_rigid_compliance(const iso_model *m, const double F[3], const double Mo[3],
                                      double h[ISO_NDIR])
{
    if (!m || !m->n || !F || !Mo || !h) return ISO_ERR_INVALID;
    const iso_body *S = &m->def.reference;
    /* f_S = [F; (P_hub - c_S) x F + Mo] at the reference cg; acceleration M_S^{-1} f_S. */
    double p[3], mom[3], fs[6], acc[6];
    for (int k = 0; k < 3; k++) p[k] = m->def.hub[k] - S->cg[k];
    iso_cross(p, F, mom);
    for (int k = 0; k < 3; k++) {
        fs[k] = F[k];
        fs[3 + k] = mom[k] + Mo[k];
    }
    for (int r = 0; r < 6; r++) {
        acc[r] = 0;
        for (int c = 0; c < 6; c++) acc[r] += m->Ms_inv[r + 6 * c] * fs[c];
    }
    /* Read at the response point: u + w x (p - c_S), rotations as they are. */
    double pr[3], wxp[3];
    for (int k = 0; k < 3; k++) pr[k] = m->def.response_point[k] - S->cg[k];
    iso_cross(acc + 3, pr, wxp);
    for (int k = 0; k < 3; k++) {
        h[k] = acc[k] + wxp[k];
        h[3 + k] = acc[3 + k];
    }
    return ISO_OK;
}

double iso_model_bar_mass(const iso_model *m, size_t i)
{
    if (!m || i >= m->n_el || m->el[i].kind == ISO_ELEMENT_SPRING) return 0;
    return m->el[i].mass;
}

int iso_model_notches(const iso_model *m, size_t i, double out[2])
{
    if (!m || i >= m->n_el) return 0;
    return iso_element_notches(&m->el[i], out);
}

int iso_element_notches(const iso_element *e, double out[2])
{
    if (e->kind == ISO_ELEMENT_SPRING) return 0;
    double mu = e->mass * bar_factor(e);
    if (e->kind == ISO_ELEMENT_BAR) {
        /* omega_A^2 = K / mu */
        out[0] = sqrt(e->k / mu);
        return 1;
    }
    /* M3 mu s^2 - [K M3 + K3 (mu + M3 lambda(lambda-1))] s + K K3 = 0, s = omega^2.
     * Roots by the cancellation-free form (q = -(b + sign(b) sqrt(disc))/2). */
    double a = e->m3 * mu;
    double b = -(e->k * e->m3 + e->k3 * (mu + e->m3 * e->lambda * (e->lambda - 1.0)));
    double c = e->k * e->k3;
    double disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    double q = -0.5 * (b + (b < 0 ? -1.0 : 1.0) * sqrt(disc));
    double s1 = q / a, s2 = c / q;
    int k = 0;
    double lo = s1 < s2 ? s1 : s2, hi = s1 < s2 ? s2 : s1;
    if (lo > 0) out[k++] = sqrt(lo);
    if (hi > 0) out[k++] = sqrt(hi);
    return k;
}

double iso_model_isolator_mass(const iso_model *m)
{
    if (!m) return 0;
    double s = 0;
    for (size_t i = 0; i < m->n_el; i++) {
        const iso_element *e = &m->el[i];
        if (e->kind == ISO_ELEMENT_SPRING || e->shares_mass_with >= 0) continue;
        s += e->mass;
        if (e->kind == ISO_ELEMENT_DUAL_BAR) s += e->m3;
    }
    return s;
}

double iso_model_vertical_rate(const iso_model *m)
{
    if (!m) return 0;
    double s = 0;
    for (size_t i = 0; i < m->n_el; i++) s += m->el[i].k * m->el[i].dir[2] * m->el[i].dir[2];
    return s;
}

iso_status iso_dual_bar_tune(const iso_element *e, double w1, double w2, double *mass, double *m3,
                             double *k3, char *msg, size_t ms)
{
    if (!e || !mass || !m3 || !k3) return ISO_ERR_INVALID;
    double f = bar_factor(e);
    if (!(w1 > 0) || !(w2 >= w1) || !isfinite(w2)) {
        iso_fmt(msg, ms, "dual-bar notch targets must satisfy 0 < first <= second");
        return ISO_ERR_INVALID;
    }
    if (!(f > 0) || !(e->k > 0)) {
        iso_fmt(msg, ms, "dual bar needs K > 0 and rho(rho-1) + j > 0");
        return ISO_ERR_INVALID;
    }
    double s1 = w1 * w1, s2 = w2 * w2, S = s1 + s2, P = s1 * s2;
    double c = e->lambda * (e->lambda - 1.0), K = e->k;
    double a, p; /* a = K/mu (the bar's own notch^2), p = K3/M3 (the absorber's) */
    const double hz = 1.0 / (2 * ISO_PI);
    if (e->m3 > 0) {
        /* x^2 - B x + P = 0 with B = S - c M3 P / K; real roots need B >= 2 sqrt(P). */
        double B = S - c * e->m3 * P / K;
        double disc = B * B - 4 * P;
        if (!(B > 0) || disc < -1e-12 * B * B) {
            double m3max = c > 0 ? (S - 2 * sqrt(P)) * K / (c * P) : INFINITY;
            iso_fmt(msg, ms,
                    "dual-bar notches at %.6g Hz and %.6g Hz are unreachable with M3 = %g kg, "
                    "lambda = %g, K = %g N/m: M3 lambda(lambda-1) is too large (for these "
                    "targets M3 must be below %.6g kg, or move M3 so lambda(lambda-1) is smaller)",
                    w1 * hz, w2 * hz, e->m3, e->lambda, K, m3max);
            return ISO_ERR_INVALID;
        }
        double sq = sqrt(disc > 0 ? disc : 0);
        double q = 0.5 * (B + sq); /* larger root; the smaller is P / q (no cancellation) */
        double lo = P / q, hi = q;
        a = e->absorber_below ? hi : lo;
        p = e->absorber_below ? lo : hi;
        *m3 = e->m3;
        *k3 = p * e->m3;
    } else if (e->k3 > 0) {
        /* (1 + c K3/K) a^2 - S a + P = 0. */
        double A = 1 + c * e->k3 / K;
        double disc = S * S - 4 * A * P;
        if (!(A > 0) || disc < -1e-12 * S * S) {
            iso_fmt(msg, ms,
                    "dual-bar notches at %.6g Hz and %.6g Hz are unreachable with K3 = %g N/m, "
                    "lambda = %g, K = %g N/m: c K3 / K = %g is too large (it must be at most "
                    "(s1 - s2)^2 / (4 s1 s2) = %.6g)",
                    w1 * hz, w2 * hz, e->k3, e->lambda, K, c * e->k3 / K,
                    (s1 - s2) * (s1 - s2) / (4 * P));
            return ISO_ERR_INVALID;
        }
        double sq = sqrt(disc > 0 ? disc : 0);
        double q = 0.5 * (S + sq);
        double r1 = P / q, r2 = q / A; /* roots of A a^2 - S a + P: r1 r2 = P / A */
        double alo = fmin(r1, r2), ahi = fmax(r1, r2);
        /* The absorber above means p = P/a > a, i.e. a < sqrt(P). */
        a = e->absorber_below ? ahi : alo;
        p = P / a;
        *k3 = e->k3;
        *m3 = e->k3 / p;
    } else {
        iso_fmt(msg, ms, "a dual bar tuned by its notches needs M3 (or weight3) or K3 given");
        return ISO_ERR_INVALID;
    }
    if (!(a > 0) || !(p > 0) || !isfinite(a) || !isfinite(p)) {
        iso_fmt(msg, ms, "dual-bar notches at %.6g Hz and %.6g Hz are unreachable (no positive "
                "bar and absorber frequencies)", w1 * hz, w2 * hz);
        return ISO_ERR_INVALID;
    }
    /* mu = K / a, M = mu / f */
    *mass = K / (a * f);
    return ISO_OK;
}
