/* iso_model: validates a model definition and assembles M, K, C, K_I, the
 * unit hub loads, the response rows and the rigid (unisolated) reference.
 * Elements themselves (preparation, notches, tuning, rows) are element.c. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

iso_model *iso_model_create(void)
{
    iso_model *m = iso_calloc(1, sizeof *m);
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
    if (!iso_finite3(b->cg)) {
        iso_fmt(m->msg, sizeof m->msg, "%s: cg must be finite", what);
        return ISO_ERR_INVALID;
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
        /* One tuning mass moving along two directions: its kinetic energy is
         * the sum of the two bars' terms only when it is the same mass M, at
         * the same point, along orthogonal directions (physics.md, the
         * two-dimensional DAVI). Anything else would be counted once in the
         * weight and twice, differently, in M. */
        const iso_element *o = &m->el[e->shares_mass_with];
        const char *on = o->name[0] ? o->name : "(unnamed)";
        double dp = 0, scale = 1;
        for (int a = 0; a < 3; a++) {
            dp = fmax(dp, fabs(e->point[a] - o->point[a]));
            scale = fmax(scale, fmax(fabs(e->point[a]), fabs(o->point[a])));
        }
        double cosang = iso_dot3(e->dir, o->dir);
        if (!(fabs(e->mass - o->mass) <= 1e-9 * fmax(e->mass, o->mass))) {
            iso_fmt(m->msg, sizeof m->msg,
                    "element %zu (%s) shares its tuning mass with %s, but its M is %.6g kg and %s's is "
                    "%.6g kg: a shared mass is one mass (give both the same mass, K, R/r, j and tuning)",
                    i, nm, on, e->mass, on, o->mass);
            return ISO_ERR_INVALID;
        }
        if (!(dp <= 1e-9 * scale)) {
            iso_fmt(m->msg, sizeof m->msg,
                    "element %zu (%s) shares its tuning mass with %s, but the two are %.6g m apart: a shared "
                    "mass sits at one point", i, nm, on, dp);
            return ISO_ERR_INVALID;
        }
        if (!(fabs(cosang) <= 1e-9)) {
            iso_fmt(m->msg, sizeof m->msg,
                    "element %zu (%s) shares its tuning mass with %s, but their directions are not orthogonal "
                    "(cosine %.6g): one mass splits into two bars only along orthogonal directions",
                    i, nm, on, cosang);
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
    if (!iso_finite3(def->hub) || !iso_finite3(def->response_point)) {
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
        m->el = iso_malloc(ne * sizeof *m->el);
        m->dual_dof = iso_calloc(ne, sizeof *m->dual_dof);
        m->M = iso_calloc(n * n, sizeof *m->M);
        m->K = iso_calloc(n * n, sizeof *m->K);
        m->C = iso_calloc(n * n, sizeof *m->C);
        m->KI = iso_calloc(n * n, sizeof *m->KI);
        m->hub_load = iso_calloc(ISO_NDIR * n, sizeof *m->hub_load);
        m->resp_row = iso_calloc(ISO_NDIR * n, sizeof *m->resp_row);
        m->scratch = iso_calloc(3 * n, sizeof *m->scratch);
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
        memset(ga, 0, 3 * n * sizeof *ga);
        /* a = G(P - c_R, e) q_R,  b = G(P - c_F, e) q_F */
        iso_element_rows(e, cR, cF, ga, gb + ISO_BODY_DOF);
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
    iso_fmt(m->msg, sizeof m->msg, "out of memory");
    return ISO_ERR_NOMEM;
}

size_t iso_model_ndof(const iso_model *m) { return m ? m->n : 0; }
const double *iso_model_mass_matrix(const iso_model *m) { return m ? m->M : NULL; }
const double *iso_model_stiffness_matrix(const iso_model *m) { return m ? m->K : NULL; }
const double *iso_model_damping_matrix(const iso_model *m) { return m ? m->C : NULL; }
const double *iso_model_loss_matrix(const iso_model *m) { return m ? m->KI : NULL; }
long iso_model_find_element(const iso_model *m, const char *name)
{
    return m && m->n ? iso_element_find(m->el, m->n_el, name) : -1;
}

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

