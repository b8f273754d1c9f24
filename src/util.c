/* Status text, formatting and small geometry helpers. */
#include "internal.h"
#include "build_id.h" /* generated: scripts/build_id.py */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const status_text[ISO_STATUS_COUNT] = {
    [ISO_OK] = "ok",
    [ISO_ERR_NOMEM] = "out of memory",
    [ISO_ERR_IO] = "cannot read or write a file",
    [ISO_ERR_SYNTAX] = "YAML syntax error",
    [ISO_ERR_SPEC] = "invalid spec",
    [ISO_ERR_INVALID] = "invalid argument",
    [ISO_ERR_SINGULAR] = "model cannot be solved (singular)",
    [ISO_ERR_LAPACK] = "LAPACK failure",
    [ISO_ERR_UNSUPPORTED] = "not supported for this model",
};

const char *iso_status_string(iso_status status)
{
    if ((int)status < 0 || status >= ISO_STATUS_COUNT) return "unknown status";
    return status_text[status];
}

const char *iso_version(void) { return ISOTUNE_VERSION_STRING; }

const char *iso_build_id(void) { return ISOTUNE_VERSION_STRING "+" ISOTUNE_BUILD_ID; }

const char *iso_direction_name(int d)
{
    static const char *const names[ISO_NDIR + 1] = {"x", "y", "z", "roll", "pitch", "yaw", "absorber"};
    return (d >= 0 && d <= ISO_MODE_ABSORBER) ? names[d] : "?";
}

void iso_vfmt(char *buf, size_t size, const char *fmt, va_list ap)
{
    if (!buf || size == 0) return;
    vsnprintf(buf, size, fmt, ap);
}

void iso_fmt(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    iso_vfmt(buf, size, fmt, ap);
    va_end(ap);
}

void iso_cross(const double a[3], const double b[3], double out[3])
{
    double r0 = a[1] * b[2] - a[2] * b[1];
    double r1 = a[2] * b[0] - a[0] * b[2];
    double r2 = a[0] * b[1] - a[1] * b[0];
    out[0] = r0;
    out[1] = r1;
    out[2] = r2;
}

double iso_dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* G(p, e) = [e^T, (p x e)^T] because e . (u + w x p) = e . u + w . (p x e). */
void iso_G(const double p[3], const double e[3], double row[6])
{
    double pxe[3];
    iso_cross(p, e, pxe);
    for (int i = 0; i < 3; i++) {
        row[i] = e[i];
        row[3 + i] = pxe[i];
    }
}

int iso_spd3(const double a[9])
{
    /* Leading principal minors of a symmetric matrix (Sylvester). A relative
     * threshold keeps a numerically singular inertia out. */
    double scale = fabs(a[0]) + fabs(a[4]) + fabs(a[8]);
    if (!(scale > 0) || !isfinite(scale)) return 0;
    if (fabs(a[1] - a[3]) > 1e-12 * scale || fabs(a[2] - a[6]) > 1e-12 * scale ||
        fabs(a[5] - a[7]) > 1e-12 * scale)
        return 0;
    double m1 = a[0];
    double m2 = a[0] * a[4] - a[3] * a[1];
    double m3 = a[0] * (a[4] * a[8] - a[7] * a[5]) - a[3] * (a[1] * a[8] - a[7] * a[2]) +
                a[6] * (a[1] * a[5] - a[4] * a[2]);
    return m1 > 1e-14 * scale && m2 > 1e-14 * scale * scale && m3 > 1e-14 * scale * scale * scale;
}

/* I += m (|d|^2 1 - d d^T): the inertia of a point mass at offset d. */
void iso_parallel_axis_add(double I[9], double m, const double d[3])
{
    double d2 = iso_dot3(d, d);
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) I[r + 3 * c] += m * ((r == c ? d2 : 0.0) - d[r] * d[c]);
}

double iso_body_gyration(const iso_body *b) { return sqrt((b->inertia[0] + b->inertia[4] + b->inertia[8]) / b->mass); }

void iso_body_combine(const iso_body *a, const iso_body *b, iso_body *out)
{
    iso_body r;
    memset(&r, 0, sizeof r);
    r.mass = a->mass + b->mass;
    for (int i = 0; i < 3; i++) r.cg[i] = (a->mass * a->cg[i] + b->mass * b->cg[i]) / r.mass;
    double da[3], db[3];
    for (int i = 0; i < 3; i++) {
        da[i] = a->cg[i] - r.cg[i];
        db[i] = b->cg[i] - r.cg[i];
    }
    for (int i = 0; i < 9; i++) r.inertia[i] = a->inertia[i] + b->inertia[i];
    iso_parallel_axis_add(r.inertia, a->mass, da);
    iso_parallel_axis_add(r.inertia, b->mass, db);
    *out = r;
}

int iso_finite3(const double v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

/* ------------------------------------------------------------------------ */
/* Allocation with a test hook                                              */

/* Per thread, so a test that injects failures cannot disturb another
 * thread's work; -1 = off (production never sets it). */
static _Thread_local long alloc_budget = -1;

void iso_alloc_fail_after(long n) { alloc_budget = n < 0 ? -1 : n; }

static int alloc_refused(void)
{
    if (alloc_budget < 0) return 0;
    if (alloc_budget == 0) return 1;
    alloc_budget--;
    return 0;
}

void *iso_malloc(size_t size) { return alloc_refused() ? NULL : malloc(size); }

void *iso_calloc(size_t n, size_t size) { return alloc_refused() ? NULL : calloc(n, size); }

void *iso_realloc(void *p, size_t size) { return alloc_refused() ? NULL : realloc(p, size); }
