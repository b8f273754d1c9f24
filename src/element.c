/* Isolator elements: preparation (validation, normalised direction, tuned
 * masses), notches, dual-bar tuning by two notch targets, the rows G(P - c, e)
 * that tie an element to the two bodies, and the one name lookup. */
#include "internal.h"

#include <math.h>
#include <string.h>

void iso_element_default(iso_element *e, iso_element_kind kind)
{
    memset(e, 0, sizeof *e);
    e->kind = kind;
    e->dir[2] = 1.0;
    e->shares_mass_with = -1;
}

/* mu = M [rho(rho - 1) + j]: the bar's effective antiresonant mass. */
static double bar_factor(const iso_element *e) { return e->rho * (e->rho - 1.0) + e->j; }

iso_status iso_element_prepare(iso_element *e, size_t i, char *msg, size_t ms)
{
    const char *nm = e->name[0] ? e->name : "(unnamed)";
    double dn = sqrt(iso_dot3(e->dir, e->dir));
    if (!iso_finite3(e->point)) {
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


/* Dual bar tuned by its notches. With s = omega^2, S = s1 + s2, P = s1 s2,
 * c = lambda(lambda - 1), a = K/mu (the bar's own notch^2, mu = M f) and
 * p = K3/M3 (the absorber's), the notch quadratic
 *   M3 mu s^2 - [K M3 + K3 (mu + M3 c)] s + K K3 = 0
 * has the roots s1, s2 iff  a p = P  and  a + p + c K3 a / K = S.
 * "absorber above" means p > a (the absorber pairs with the upper target),
 * "below" p < a; a = p = sqrt(P) is the boundary where both coincide.
 *
 * M3 given: c K3 a / K = c M3 P / K, so a + p = B = S - c M3 P / K and
 * a p = P: a and p are the two roots of x^2 - B x + P = 0, real iff
 * B >= 2 sqrt(P) (reachability). The roots are lo <= sqrt(P) <= hi with
 * lo hi = P, and a, p are just their two assignments: `below` (a = hi,
 * p = lo) exists whenever `above` does. No second bound.
 *
 * K3 given: p = P / a and A a^2 - S a + P = 0 with A = 1 + c K3 / K; real
 * iff S^2 >= 4 A P, i.e. c K3 / K <= (s2 - s1)^2 / (4 s1 s2) (reachability).
 * Here the two roots are not an exchange of a and p: f(a) = A a^2 - S a + P
 * at a = sqrt(P) is sqrt(P) [(A + 1) sqrt(P) - S]. If f(sqrt P) < 0 the roots
 * straddle sqrt(P): the larger is `below`, the smaller `above`. If
 * f(sqrt P) > 0, i.e. A > S / sqrt(P) - 1, both roots lie on one side of
 * sqrt(P), the side of the vertex S / (2 A) < S / (2 (S / sqrt(P) - 1)),
 * which is <= sqrt(P) because S >= 2 sqrt(P): both roots have a < sqrt(P),
 * both put the absorber above the bar. So `below` exists iff
 *   c K3 / K <= (sqrt(s2) - sqrt(s1))^2 / sqrt(s1 s2)
 * (equality: a = p = sqrt(P), accepted for either branch), a tighter bound
 * than reachability since (sqrt s2 + sqrt s1)^2 >= 4 sqrt(s1 s2). Between the
 * two bounds `below` is refused, naming the bound, never answered with the
 * other branch. With c <= 0 (0 <= lambda <= 1) both bounds always hold; with
 * c K3 / K <= -1 (A <= 0) one root is positive and it is `above`. */
/* x^2 - B x + P = 0: the larger root q = (B + sqrt(B^2 - 4P)) / 2 and the
 * smaller P / q (no cancellation). a is the upper root when `upper`, else
 * the lower; d a / d B = (1 +- B / sqrt(B^2 - 4P)) / 2. */
int iso_dual_bar_root(double B, double P, int upper, double *a, double *dadB)
{
    double disc = B * B - 4 * P;
    if (!(B > 0) || disc < -1e-12 * B * B) return 0;
    double sq = sqrt(disc > 0 ? disc : 0), q = 0.5 * (B + sq);
    *a = upper ? q : P / q;
    if (dadB) *dadB = sq > 0 ? 0.5 * (1 + (upper ? B : -B) / sq) : 0;
    return 1;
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
    const double hz = 1.0 / ISO_HZ;
    if (e->m3 > 0) {
        /* x^2 - B x + P = 0 with B = S - c M3 P / K; real roots need B >= 2 sqrt(P). */
        double B = S - c * e->m3 * P / K;
        if (!iso_dual_bar_root(B, P, e->absorber_below, &a, NULL)) {
            double m3max = c > 0 ? (S - 2 * sqrt(P)) * K / (c * P) : INFINITY;
            iso_fmt(msg, ms,
                    "dual-bar notches at %.6g Hz and %.6g Hz are unreachable with M3 = %g kg, "
                    "lambda = %g, K = %g N/m: M3 lambda(lambda-1) is too large (for these "
                    "targets M3 must be below %.6g kg, or move M3 so lambda(lambda-1) is smaller)",
                    w1 * hz, w2 * hz, e->m3, e->lambda, K, m3max);
            return ISO_ERR_INVALID;
        }
        p = P / a;
        *m3 = e->m3;
        *k3 = p * e->m3;
    } else if (e->k3 > 0) {
        /* (1 + c K3/K) a^2 - S a + P = 0. */
        double A = 1 + c * e->k3 / K;
        double disc = S * S - 4 * A * P;
        /* A <= 0 (0 < lambda < 1 with c K3 / K <= -1): the product of the
         * roots P / A is not positive, so exactly one root a = 2P/(S + sqrt
         * (S^2 - 4AP)) is positive; it is below P/S <= sqrt(P)/2, so the
         * absorber is above the bar, and `below` does not exist. */
        if (!(A > 0) && isfinite(A)) {
            if (e->absorber_below) {
                iso_fmt(msg, ms,
                        "absorber below is impossible for dual-bar notches at %.6g Hz and %.6g Hz "
                        "with K3 = %g N/m, lambda = %g, K = %g N/m: c K3 / K = %.6g <= -1 leaves one "
                        "positive root, with the absorber above the bar (give absorber: above, or a "
                        "smaller K3)",
                        w1 * hz, w2 * hz, e->k3, e->lambda, K, c * e->k3 / K);
                return ISO_ERR_INVALID;
            }
            a = 2 * P / (S + sqrt(disc));
            p = P / a;
            *k3 = e->k3;
            *m3 = e->k3 / p;
            *mass = K / (a * f);
            return isfinite(*mass) && *mass > 0 && isfinite(*m3) && *m3 > 0 ? ISO_OK : ISO_ERR_INVALID;
        }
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
        /* Below needs the larger root at or above sqrt(P), i.e.
         * c K3/K <= (sqrt(s2) - sqrt(s1))^2 / sqrt(s1 s2); the relative slack
         * only absorbs roundoff at the boundary a = p. */
        double below_max = (w2 - w1) * (w2 - w1) / (w1 * w2);
        if (e->absorber_below && c * e->k3 / K > below_max * (1 + 1e-12) + 1e-15) {
            iso_fmt(msg, ms,
                    "absorber below is impossible for dual-bar notches at %.6g Hz and %.6g Hz "
                    "with K3 = %g N/m, lambda = %g, K = %g N/m: c K3 / K = %.6g exceeds "
                    "(sqrt(s2) - sqrt(s1))^2 / sqrt(s1 s2) = %.6g, above which both roots put "
                    "the absorber above the bar (the targets are reachable up to "
                    "(s2 - s1)^2 / (4 s1 s2) = %.6g; give absorber: above, or a smaller K3 or "
                    "lambda(lambda-1))",
                    w1 * hz, w2 * hz, e->k3, e->lambda, K, c * e->k3 / K, below_max,
                    (s1 - s2) * (s1 - s2) / (4 * P));
            return ISO_ERR_INVALID;
        }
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

/* a = G(P - c_R, e), b = G(P - c_F, e) (iso_G: e . (u + w x p)). */
void iso_element_rows(const iso_element *e, const double cR[3], const double cF[3], double ga[6],
                      double gb[6])
{
    double pR[3], pF[3];
    for (int k = 0; k < 3; k++) {
        pR[k] = e->point[k] - cR[k];
        pF[k] = e->point[k] - cF[k];
    }
    iso_G(pR, e->dir, ga);
    iso_G(pF, e->dir, gb);
}

long iso_element_find(const iso_element *el, size_t n, const char *name)
{
    if (!el) return -1;
    if (!name || !name[0]) {
        for (size_t i = 0; i < n; i++)
            if (el[i].kind != ISO_ELEMENT_SPRING) return (long)i;
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        if (!strcmp(el[i].name, name)) return (long)i;
    size_t L = strlen(name);
    for (size_t i = 0; i < n; i++)
        if (!strncmp(el[i].name, name, L)) return (long)i;
    return -1;
}
