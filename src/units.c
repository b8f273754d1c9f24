/* Quantities with units ("383985.5 lbf/ft") to SI values. */
#include "internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *name;
    double factor; /* SI value of one unit */
    int m, l, t;
} unit_def;

/* The factors are isotune.h's unit constants (exact definitions, with sources). */
static const unit_def units[] = {
    {"kg", 1.0, 1, 0, 0},
    {"slug", ISO_SLUG, 1, 0, 0},
    {"lbm", ISO_LBM, 1, 0, 0},
    {"m", 1.0, 0, 1, 0},
    {"cm", 0.01, 0, 1, 0},
    {"mm", 0.001, 0, 1, 0},
    {"ft", ISO_FT, 0, 1, 0},
    {"in", ISO_IN, 0, 1, 0},
    {"s", 1.0, 0, 0, 1},
    {"ms", 1e-3, 0, 0, 1},
    {"min", 60.0, 0, 0, 1},
    {"N", 1.0, 1, 1, -2},
    {"kN", 1e3, 1, 1, -2},
    {"lbf", ISO_LBF, 1, 1, -2},
    {"lb", ISO_LBF, 1, 1, -2},
    {"kip", 1e3 * ISO_LBF, 1, 1, -2},
    {"Hz", ISO_HZ, 0, 0, -1},
    {"cps", ISO_HZ, 0, 0, -1},
    {"rpm", ISO_RPM, 0, 0, -1},
    {"rad", 1.0, 0, 0, 0},
    /* Spellings engineers write for the same units. */
    {"lbs", ISO_LBF, 1, 1, -2},
    {"kips", 1e3 * ISO_LBF, 1, 1, -2},
    {"slugs", ISO_SLUG, 1, 0, 0},
    {"MN", 1e6, 1, 1, -2},
    {"sec", 1.0, 0, 0, 1},
    {"hz", ISO_HZ, 0, 0, -1},
    {"RPM", ISO_RPM, 0, 0, -1},
    {"rev", ISO_HZ, 0, 0, 0}, /* one revolution, 2 pi rad: rev/min is rpm */
};

#define KNOWN_UNITS                                                                                          \
    "kg slug slugs lbm m cm mm ft in s sec ms min N kN MN lbf lb lbs kip kips Hz hz cps rpm RPM rad rev"
#define UNIT_FORMS                                                                                           \
    "a unit is names joined by '*', a space, '-' or a middle dot, one '/', and powers ^2, ^-1, 2, ²: "       \
    "lbf/in, N s/m, lbf-s/in, slug ft^2, kg*m^2"

/* A superscript digit (¹ ² ³ in UTF-8) at s: its value, else 0. */
static int superscript_at(const char *s)
{
    const unsigned char *u = (const unsigned char *)s;
    if (u[0] != 0xC2) return 0;
    return u[1] == 0xB9 ? 1 : u[1] == 0xB2 ? 2 : u[1] == 0xB3 ? 3 : 0;
}

static const char *dim_name(iso_dimension d)
{
    static const struct {
        int m, l, t;
        const char *name;
    } names[] = {
        {0, 0, 0, "a plain number"},         {1, 0, 0, "a mass"},
        {0, 1, 0, "a length"},               {0, 0, 1, "a time"},
        {1, 1, -2, "a force"},               {1, 0, -2, "a stiffness (force/length)"},
        {1, 0, -1, "a damping rate (force*time/length)"},
        {1, 2, 0, "an inertia (mass*length^2)"},
        {0, 0, -1, "a frequency"},           {0, 1, -2, "an acceleration"},
        {1, 2, -2, "a moment (force*length)"},
        /* rotor.blade.lag_damper: it read "expected a quantity of another
         * dimension" */
        {1, 2, -1, "a rotational damping rate (moment*time per radian: lbf ft s/rad, N m s/rad)"},
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (names[i].m == d.m && names[i].l == d.l && names[i].t == d.t) return names[i].name;
    return "a quantity of another dimension";
}

/* Parse one unit term at *p (name plus optional exponent); advance *p. */
static int parse_term(const char **p, int sign, double *factor, iso_dimension *dim, char *msg,
                      size_t ms)
{
    const char *s = *p;
    size_t len = 0;
    while (isalpha((unsigned char)s[len])) len++;
    if (len == 0) {
        iso_fmt(msg, ms, "unit expected at \"%s\" (%s)", s, UNIT_FORMS);
        return 0;
    }
    const unit_def *u = NULL;
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strlen(units[i].name) == len && strncmp(units[i].name, s, len) == 0) u = &units[i];
    if (!u) {
        iso_fmt(msg, ms,
                "unknown unit \"%.*s\" (known, case-sensitive: " KNOWN_UNITS ")", (int)len, s);
        return 0;
    }
    s += len;
    int ex = 1;
    if (*s == '^') {
        s++;
        int neg = 0;
        if (*s == '-') {
            neg = 1;
            s++;
        }
        if (!isdigit((unsigned char)*s)) {
            iso_fmt(msg, ms, "exponent expected after '^'");
            return 0;
        }
        long lx = strtol(s, (char **)&s, 10); /* as long: (int) of 4294967297 was 1 */
        if (lx > 9) {
            iso_fmt(msg, ms, "unit exponent %ld is too large", lx);
            return 0;
        }
        ex = (int)lx;
        if (neg) ex = -ex;
    } else if (isdigit((unsigned char)*s)) {
        ex = *s - '0';
        s++;
    } else if (superscript_at(s)) {
        ex = superscript_at(s);
        s += 2;
    } else if ((unsigned char)s[0] == 0xE2 && (unsigned char)s[1] == 0x81 && (unsigned char)s[2] == 0xBB &&
               superscript_at(s + 3)) { /* superscript minus: ft⁻¹, s⁻² */
        ex = -superscript_at(s + 3);
        s += 5;
    }
    ex *= sign;
    *factor *= pow(u->factor, ex);
    dim->m += u->m * ex;
    dim->l += u->l * ex;
    dim->t += u->t * ex;
    *p = s;
    return 1;
}

static int parse_unit(const char *s, double *factor, iso_dimension *dim, char *msg, size_t ms)
{
    *factor = 1.0;
    dim->m = dim->l = dim->t = 0;
    int sign = 1, any = 0;
    for (;;) {
        while (*s == ' ' || *s == '*' || *s == '\t') s++;
        if ((unsigned char)s[0] == 0xC2 && (unsigned char)s[1] == 0xB7) { /* middle dot */
            s += 2;
            continue;
        }
        if (*s == 0) break;
        if (*s == '/') {
            if (sign < 0) {
                iso_fmt(msg, ms, "only one '/' is allowed in a unit");
                return 0;
            }
            sign = -1;
            s++;
            continue;
        }
        if (!parse_term(&s, sign, factor, dim, msg, ms)) return 0;
        any = 1;
        /* A hyphen between two names is a product, as in lbf-s/in or
         * slug-ft^2 (a minus sign only ever follows '^'). */
        if (*s == '-' && isalpha((unsigned char)s[1])) s++;
    }
    if (!any) {
        iso_fmt(msg, ms, "empty unit");
        return 0;
    }
    return 1;
}

iso_status iso_units_parse(const char *text, iso_dimension expected, double bare, double *si,
                           char *msg, size_t ms)
{
    if (!text || !si) {
        iso_fmt(msg, ms, "no value");
        return ISO_ERR_SPEC;
    }
    const char *s = text;
    while (*s == ' ' || *s == '\t') s++;
    /* Only plain decimal numbers: strtod would also take hex, "inf" and "nan". */
    const char *q = s;
    if (*q == '+' || *q == '-') q++;
    /* strncmp, not memcmp: it stops at the terminator of a shorter text
     * ("8"), where memcmp may read all 3 bytes past it. */
    if (!strncmp(q, "\xE2\x88\x92", 3) || !strncmp(q, "\xE2\x80\x93", 3)) { /* U+2212 minus, U+2013 en dash */
        iso_fmt(msg, ms, "expected a number, got \"%s\": its minus sign is a typographic one (U+%s); write '-'", text,
                q[1] == '\x88' ? "2212" : "2013");
        return ISO_ERR_SPEC;
    }
    if (!isdigit((unsigned char)*q) && !(*q == '.' && isdigit((unsigned char)q[1]))) {
        iso_fmt(msg, ms, "expected a number%s, got \"%s\"",
                expected.m || expected.l || expected.t ? " with an optional unit" : "", text);
        return ISO_ERR_SPEC;
    }
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    /* A number below the doubles' range reads as 0 (or a subnormal): out
     * of range, not a silent 0 ("1e-400 lbf*s/ft" was no damping). */
    if (errno == ERANGE && v == 0) {
        iso_fmt(msg, ms, "number \"%s\" is out of the range isotune accepts (it underflows to 0)", text);
        return ISO_ERR_SPEC;
    }
    if (end == s || (end > s + 1 && (end[-1] == 'x' || end[-1] == 'X'))) {
        iso_fmt(msg, ms, "expected a number, got \"%s\"", text);
        return ISO_ERR_SPEC;
    }
    for (const char *c = s; c < end; c++)
        if (*c == 'x' || *c == 'X' || *c == 'p' || *c == 'P') {
            iso_fmt(msg, ms, "expected a decimal number, got \"%s\"", text);
            return ISO_ERR_SPEC;
        }
    if ((*end == '_' || *end == ',') && isdigit((unsigned char)end[1]) && end > s && isdigit((unsigned char)end[-1])) {
        iso_fmt(msg, ms, "expected a number without digit separators ('%c'), got \"%s\"", *end, text);
        return ISO_ERR_SPEC;
    }
    if (!isfinite(v)) {
        iso_fmt(msg, ms, "number \"%s\" is out of range", text);
        return ISO_ERR_SPEC;
    }
    while (*end == ' ' || *end == '\t') end++;
    if (*end == 0) {
        *si = v * bare;
        return ISO_OK;
    }
    double f;
    iso_dimension d;
    char sub[256];
    if (!parse_unit(end, &f, &d, sub, sizeof sub)) {
        iso_fmt(msg, ms, "%s in \"%s\"", sub, text);
        return ISO_ERR_SPEC;
    }
    if (d.m != expected.m || d.l != expected.l || d.t != expected.t) {
        /* A mass in pounds is the natural slip: lb is lbf here. */
        int mass_in_lb = expected.m == 1 && expected.l == 0 && expected.t == 0 && d.m == 1 && d.l == 1 &&
                         d.t == -2 && strstr(end, "lb") && !strstr(end, "lbm");
        int weight_in_mass = expected.m == 1 && expected.l == 1 && expected.t == -2 && d.m == 1 && d.l == 0 &&
                             d.t == 0;
        iso_fmt(msg, ms, "expected %s, got %s (\"%s\")%s", dim_name(expected), dim_name(d), text,
                mass_in_lb ? ": lb and lbs are pounds-force here, as in the 1968 report; write a mass in "
                             "pounds as lbm, or give the weight (weight:, weight3:) in lb"
                : weight_in_mass ? ": a force (a weight too) is in lbf, lb or N; give a mass under mass: (or M3:)"
                                 : "");
        return ISO_ERR_SPEC;
    }
    /* A frequency written as 1/s (s^-1, /min) does not say cycles or
     * radians: it was read as rad/s, 2 pi from what "413 /min" means. */
    if (expected.m == 0 && expected.l == 0 && expected.t == -1 && !strstr(end, "Hz") && !strstr(end, "hz") &&
        !strstr(end, "cps") && !strstr(end, "rpm") && !strstr(end, "RPM") && !strstr(end, "rad") &&
        !strstr(end, "rev")) {
        iso_fmt(msg, ms, "a frequency needs Hz, cps, rpm or rad/s (or rev/min, rev/s): \"%s\" (an inverse time) could be cycles or "
                "radians per unit time", text);
        return ISO_ERR_SPEC;
    }
    *si = v * f;
    if (!isfinite(*si)) {
        iso_fmt(msg, ms, "value \"%s\" is out of range", text);
        return ISO_ERR_SPEC;
    }
    return ISO_OK;
}
