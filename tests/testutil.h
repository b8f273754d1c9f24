/* Minimal test harness: observed vs expected on failure, and a closing
 * "N passed, N failed" line. */
#ifndef ISO_TESTUTIL_H
#define ISO_TESTUTIL_H

#include "isotune.h"

#include <stddef.h>

extern int tu_pass, tu_fail;
extern const char *tu_srcroot;

/* Record a check; prints "FAIL: what" with details when !ok. */
int tu_check(int ok, const char *what, ...);
/* |obs - exp| <= rel * |exp| (+ abs); prints both values on failure. */
int tu_close(double obs, double exp, double rel, double abs, const char *what, ...);
/* Init from argv (argv[1] = source root); returns 0 */
void tu_init(int argc, char **argv);
/* Print the summary line; returns the process exit code. */
int tu_done(void);
/* The whole file as a NUL-terminated string (caller frees), or NULL. */
char *tu_read_file(const char *path);
/* s with the first occurrence of a replaced by b (a new string the caller
 * frees), or NULL when s is NULL or a is not in s. */
char *tu_replace(const char *s, const char *a, const char *b);
/* Exact gradients of a design problem against 4th-order central differences
 * (h = 1e-4 in the scaled variables) at its start and at one interior point:
 * a tu_check per point (worst <= 1e-6; objective relative to max(|g|, 1e-3),
 * constraint rows to their largest entry, with a roundoff floor for zero
 * rows). Prints each entry off by more than 1e-6. Returns the worst. */
/* The fourth-order central difference (h = 1e-4, scaled x) of f and of every
 * constraint along variable k at x, against the exact gr[k] and column k of
 * jac (evaluated at x): the worst relative error, each mismatch above 1e-6
 * printed with label. x is restored. */
double tu_fd_component(iso_problem *p, double *x, size_t k, const double *gr, const double *g,
                       const double *jac, const char *label);
double tu_gradient_check(iso_problem *p, const char *label);
/* srcroot-relative path into a static buffer (one at a time). */
const char *tu_path(const char *rel);

/* One-axis rig as a two-body model: upper mass M1 and lower mass M2 on the
 * z axis joined only by a vertical bar (K, eta, M_B, rho, j) at z = 0.5;
 * horizontal springs hold the other five directions without touching z.
 * Fills d and el[0..6] (el must outlive d). */
void tu_rig(iso_model_def *d, iso_element el[7], double M1, double M2, double K, double eta,
            double MB, double rho, double j);

#endif
