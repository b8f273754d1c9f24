#include "testutil.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

int tu_pass, tu_fail;
const char *tu_srcroot = ".";

void tu_init(int argc, char **argv)
{
    if (argc > 1) tu_srcroot = argv[1];
}

int tu_check(int ok, const char *what, ...)
{
    if (ok) {
        tu_pass++;
        return 1;
    }
    tu_fail++;
    va_list ap;
    va_start(ap, what);
    printf("FAIL: ");
    vprintf(what, ap);
    printf("\n");
    va_end(ap);
    return 0;
}

int tu_close(double obs, double exp, double rel, double abs_tol, const char *what, ...)
{
    double tol = rel * fabs(exp) + abs_tol;
    int ok = isfinite(obs) ? fabs(obs - exp) <= tol : (obs == exp);
    if (ok) {
        tu_pass++;
        return 1;
    }
    tu_fail++;
    va_list ap;
    va_start(ap, what);
    printf("FAIL: ");
    vprintf(what, ap);
    printf(": observed %.12g, expected %.12g (tolerance %.3g, off by %.3g = %.3g relative)\n", obs,
           exp, tol, obs - exp, exp != 0 ? (obs - exp) / exp : NAN);
    va_end(ap);
    return 0;
}

const char *tu_path(const char *rel)
{
    static char buf[4096];
    snprintf(buf, sizeof buf, "%s/%s", tu_srcroot, rel);
    return buf;
}

int tu_done(void)
{
    printf("%d passed, %d failed\n", tu_pass, tu_fail);
    return tu_fail ? 1 : 0;
}
