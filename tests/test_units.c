/* iso_units_parse: conversions to SI, dimension checks, malformed input.
 * Reference factors: NIST SP 811 (ft = 0.3048 m, in = 0.0254 m,
 * lbf = 4.4482216152605 N exactly, slug = lbf s^2/ft). Tolerance 1e-15. */
#include "isotune.h" /* the one definition of the unit constants, checked below */
#include "isotune.h"
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LBF 4.4482216152605
#define FT 0.3048
#define SLUG (LBF / FT)
#define PI 3.14159265358979323846

static const iso_dimension MASS = {1, 0, 0}, LEN = {0, 1, 0}, STIFF = {1, 0, -2},
                           FREQ = {0, 0, -1}, INERTIA = {1, 2, 0}, ACC = {0, 1, -2},
                           DAMP = {1, 0, -1}, FORCE = {1, 1, -2}, NONE = {0, 0, 0};

static void ok(const char *text, iso_dimension d, double bare, double expect)
{
    double v = NAN;
    char msg[256] = "";
    iso_status st = iso_units_parse(text, d, bare, &v, msg, sizeof msg);
    if (tu_check(st == ISO_OK, "\"%s\" parses (%s)", text, msg))
        tu_close(v, expect, 1e-15, 0, "\"%s\" in SI", text);
}

static void bad(const char *text, iso_dimension d, const char *needle)
{
    double v = 0;
    char msg[256] = "";
    iso_status st = iso_units_parse(text, d, 1.0, &v, msg, sizeof msg);
    tu_check(st == ISO_ERR_SPEC, "\"%s\" is refused (status %d)", text, (int)st);
    tu_check(strstr(msg, needle) != NULL, "\"%s\": message \"%s\" contains \"%s\"", text, msg,
             needle);
}

/* Texts shorter than the 3-byte typographic minus, each in a buffer of its
 * exact size (as the YAML reader's scalars are): the check for U+2212 must
 * stop at the terminator. The ASan run reads past it otherwise (2a5aefe's
 * memcmp did, on every spec: "-8", "1"). */
static void test_short_texts(void)
{
    static const char *const texts[] = {"8", "-8", "+1", "1", ".5", "-", "", "\xE2", "-\xE2\x88"};
    static const int valid[] = {1, 1, 1, 1, 1, 0, 0, 0, 0};
    for (size_t k = 0; k < sizeof texts / sizeof texts[0]; k++) {
        size_t n = strlen(texts[k]) + 1;
        char *s = malloc(n);
        if (!tu_check(s != NULL, "malloc")) return;
        memcpy(s, texts[k], n);
        double v = NAN;
        char msg[256] = "";
        iso_status st = iso_units_parse(s, NONE, 1, &v, msg, sizeof msg);
        tu_check(valid[k] ? st == ISO_OK : st == ISO_ERR_SPEC, "\"%s\" in an exact buffer: status %d (%s)",
                 texts[k], (int)st, msg);
        free(s);
    }
}

/* The unit constants of isotune.h against the definitions, written out independently here. */
static void test_constants(void)
{
    tu_close(ISO_FT, 0.3048, 0, 0, "ISO_FT (m)");
    tu_close(ISO_IN, 0.0254, 0, 0, "ISO_IN (m)");
    tu_close(12 * ISO_IN, 0.3048, 1e-15, 0, "12 ISO_IN = ft (m)");
    tu_close(ISO_LBM, 0.45359237, 0, 0, "ISO_LBM (kg)");
    tu_close(ISO_G0, 9.80665, 0, 0, "ISO_G0 (m/s^2)");
    tu_close(ISO_LBF, 0.45359237 * 9.80665, 1e-16, 0, "ISO_LBF = lbm g0 (N)");
    tu_close(ISO_SLUG, 14.593902937206364, 1e-15, 0, "ISO_SLUG (kg)");
    tu_close(ISO_PI, 4 * atan(1.0), 0, 0, "ISO_PI");
    tu_close(ISO_HZ, 2 * 4 * atan(1.0), 0, 0, "ISO_HZ (rad/s per Hz)");
    tu_close(ISO_RPM, 2 * 4 * atan(1.0) / 60, 1e-16, 0, "ISO_RPM (rad/s per rpm)");
    ok("1 slug", MASS, 1, ISO_SLUG);
    ok("1 lbf", FORCE, 1, ISO_LBF);
    ok("60 rpm", FREQ, 1, ISO_HZ);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    test_constants();
    test_short_texts();
    ok("383985.5 lbf/ft", STIFF, 1, 383985.5 * LBF / FT);
    ok("45000 lbf/in", STIFF, 1, 45000 * LBF / 0.0254);
    ok("1.2e5 N/m", STIFF, 1, 1.2e5);
    ok("0.1296 slug", MASS, 1, 0.1296 * SLUG);
    ok("2.5 kg", MASS, 1, 2.5);
    ok("1 lbm", MASS, 1, 0.45359237);
    ok("2.0 ft", LEN, 1, 2 * FT);
    ok("30 mm", LEN, 1, 0.03);
    ok("28 Hz", FREQ, 1, 2 * PI * 28);
    ok("28 cps", FREQ, 1, 2 * PI * 28);
    ok("413 rpm", FREQ, 1, 413 * 2 * PI / 60);
    ok("100 rad/s", FREQ, 1, 100);
    ok("524 slug ft^2", INERTIA, 1, 524 * SLUG * FT * FT);
    ok("524 slug*ft2", INERTIA, 1, 524 * SLUG * FT * FT);
    ok("524 slug\xc2\xb7" "ft\xc2\xb2", INERTIA, 1, 524 * SLUG * FT * FT);
    ok("10 kg m^2", INERTIA, 1, 10);
    ok("32.2 ft/s^2", ACC, 1, 32.2 * FT);
    ok("9.80665 m/s^2", ACC, 1, 9.80665);
    ok("12 lbf*s/ft", DAMP, 1, 12 * LBF / FT);
    ok("2000 lb", FORCE, 1, 2000 * LBF);
    ok("3 kip", FORCE, 1, 3000 * LBF);
    ok("-8", NONE, 1, -8);
    ok("  16.333  ", NONE, 1, 16.333);
    /* Bare numbers take the caller's factor (the spec's unit system). */
    ok("2", LEN, FT, 2 * FT);
    ok(".5", LEN, 1, 0.5);
    /* Round trip ft -> m -> ft is exact to rounding. */
    {
        double v;
        iso_units_parse("95996.375 lbf/ft", STIFF, 1, &v, NULL, 0);
        tu_close(v / (LBF / FT), 95996.375, 1e-15, 0, "lbf/ft round trip");
    }
    /* The spellings engineers write (hyphen products, plurals, superscript
     * minus): each the same value as the canonical form. */
    ok("12 lbf-s/in", DAMP, 1, 12 * LBF / 0.0254);
    ok("12 lbf*s/in", DAMP, 1, 12 * LBF / 0.0254);
    ok("12 lbf s/in", DAMP, 1, 12 * LBF / 0.0254);
    ok("524 slug-ft^2", INERTIA, 1, 524 * SLUG * FT * FT);
    ok("524 slug-ft2", INERTIA, 1, 524 * SLUG * FT * FT);
    ok("524 lb-ft-s^2", INERTIA, 1, 524 * LBF * FT);
    ok("95996.375 lbf ft\xe2\x81\xbb\xc2\xb9", STIFF, 1, 95996.375 * LBF / FT);
    ok("32.2 ft s\xe2\x81\xbb\xc2\xb2", ACC, 1, 32.2 * FT);
    ok("2000 lbs", FORCE, 1, 2000 * LBF);
    ok("3 kips", FORCE, 1, 3000 * LBF);
    ok("62.11 slugs", MASS, 1, 62.11 * SLUG);
    ok("8000 lbs/in", STIFF, 1, 8000 * LBF / 0.0254);
    ok("1.4 MN/m", STIFF, 1, 1.4e6);
    ok("386.4 in/sec^2", ACC, 1, 386.4 * 0.0254);
    ok("413 RPM", FREQ, 1, 413 * 2 * PI / 60);
    ok("413 rev/min", FREQ, 1, 413 * 2 * PI / 60);
    ok("6.9 rev/s", FREQ, 1, 6.9 * 2 * PI);
    ok("28 hz", FREQ, 1, 2 * PI * 28);
    ok("8000 lbf / in", STIFF, 1, 8000 * LBF / 0.0254);
    bad("95_996.375 lbf/ft", STIFF, "digit separators");
    bad("95,996.375 lbf/ft", STIFF, "digit separators (',')");
    bad("\xE2\x88\x92" "8", NONE, "write '-'");
    bad("12 lbf-", FORCE, "unit expected");
    bad("12 %", NONE, "a unit is names joined by");
    bad("413 /min", FREQ, "rev/min");
    bad("12 ft", STIFF, "expected a stiffness (force/length), got a length");
    bad("3 lbf/ft", MASS, "expected a mass");
    bad("12 furlong", LEN, "unknown unit \"furlong\"");
    bad("nan", LEN, "expected a number");
    bad("inf", LEN, "expected a number");
    bad("1e999", LEN, "out of range");
    bad("0x10", NONE, "decimal");
    bad("", NONE, "expected a number");
    bad("lbf", FORCE, "expected a number");
    bad("12 lbf/ft/s", DAMP, "only one '/'");
    bad("12 ft^", LEN, "exponent expected");
    bad("1 ft^99", LEN, "too large");
    return tu_done();
}
