/* The shortest round-trip number writer (src/dtoa.c):
 *  - strtod of its output gives the same double back, bit for bit, on N
 *    random bit patterns (seeded xorshift; N = 10^7, or ISOTUNE_DTOA_COUNT,
 *    which the sanitizer builds set lower) and on everyday magnitudes;
 *  - it is the shortest: no decimal with one digit fewer reads back to the
 *    same double (the two neighbours of v at that precision are tried), on
 *    every tenth of them; and on a sample its digit count is the first p
 *    of %.{1..17}g that round-trips (at most that at powers of two, where
 *    a shorter non-nearest decimal can exist);
 *  - the notation is printf's %.15g whenever 15 digits suffice (byte for
 *    byte), %.{16,17}g otherwise (checked on the proved tenth, and on every
 *    sweep-like number below);
 *  - the edge cases: +-0, subnormals (the least, 5e-324), DBL_MIN, DBL_MAX,
 *    every power of ten 1e-323 .. 1e308 (one digit), integers, powers of two,
 *    non-finite values. */
#include "dtoa.h"
#include "testutil.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng = 0x2545F4914F6CDD1Dull;
static uint64_t next_u64(void)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 2685821657736338717ull;
}

/* A random bit pattern as a double (any class, nan and inf included). */
static double random_bits(void)
{
    uint64_t b = next_u64();
    double v;
    memcpy(&v, &b, sizeof v);
    return v;
}

/* (1 + 9 u) 10^x, u uniform in [0, 1), x uniform in lo .. lo + span - 1,
 * and a random sign when signed_: a sweep's kind of number. */
static double decade_value(int lo, int span, int signed_)
{
    double u = (double)(next_u64() >> 11) / 9007199254740992.0;
    int x = (int)(next_u64() % (uint64_t)span) + lo;
    double v = (1 + 9 * u) * pow(10, x);
    return signed_ && (next_u64() & 1) ? -v : v;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Reads back from d 10^e? */
static int reads_back(unsigned long long d, int e, double v)
{
    char s[48];
    snprintf(s, sizeof s, "%llue%d", d, e);
    return strtod(s, NULL) == fabs(v);
}

/* No decimal of nd - 1 digits lies in v's rounding interval: it is convex
 * and holds v, so it suffices that neither neighbour of v at nd - 1 digits
 * (the correctly rounded one, M, and M -+ 1 in its last digit) reads back. */
static int no_shorter(double v, int nd)
{
    if (nd <= 1) return 1;
    int p = nd - 1;
    char s[64];
    snprintf(s, sizeof s, "%.*e", p - 1, fabs(v));
    char *ep = strchr(s, 'e');
    int x = atoi(ep + 1);
    unsigned long long M = 0;
    for (char *c = s; c < ep; c++)
        if (*c >= '0' && *c <= '9') M = 10 * M + (unsigned long long)(*c - '0');
    int e = x - (p - 1);
    return !reads_back(M, e, v) && !reads_back(M + 1, e, v) && (M == 0 || !reads_back(M - 1, e, v));
}

/* The first p of %.{1..17}g that reads back. */
static int printf_shortest(double v)
{
    char s[48];
    for (int p = 1; p <= 17; p++) {
        snprintf(s, sizeof s, "%.*g", p, v);
        if (strtod(s, NULL) == v) return p;
    }
    return 99;
}

static int is_pow2(double v)
{
    uint64_t b;
    memcpy(&b, &v, sizeof b);
    return (b & ((1ULL << 52) - 1)) == 0;
}

static int nfail_report = 0;

/* One value through every check; full: also the shortest proof. */
static int check_one(double v, int full)
{
    char buf[ISO_DTOA_BUFSIZE];
    int len = iso_dtoa_shortest(buf, v);
    double back = strtod(buf, NULL);
    int ok = len == (int)strlen(buf) && same_bits(back, v);
    unsigned long long d;
    int e, nd = 0;
    if (ok) {
        nd = iso_dtoa_digits(v, &d, &e);
        ok = (v == 0 || d % 10 != 0) && reads_back(d, e, v);
    }
    if (ok && full) ok = no_shorter(v, nd);
    if (ok && nd <= 15 && fabs(v) >= DBL_MIN) {
        char want[48];
        snprintf(want, sizeof want, "%.15g", v);
        ok = strcmp(buf, want) == 0;
    }
    /* 16 and 17 digits (the SSE2 path of src/dtoa.c): printf's %.{nd}g,
     * whose nd digits are the correctly rounded ones, as the nearest
     * shortest are; except at a power of two, whose interval is narrower
     * below, so that printf's nearest can lie outside it. */
    uint64_t vb;
    memcpy(&vb, &v, sizeof vb);
    if (ok && full && nd >= 16 && fabs(v) >= DBL_MIN && (vb & ((1ULL << 52) - 1)) != 0) {
        char want[48];
        snprintf(want, sizeof want, "%.*g", nd, v);
        ok = strcmp(buf, want) == 0;
    }
    if (!ok && nfail_report++ < 10) {
        uint64_t b;
        memcpy(&b, &v, sizeof b);
        tu_check(0, "%.17g (bits %016llx): wrote \"%s\" (%d digits), read back %.17g", v,
                 (unsigned long long)b, buf, nd, back);
    }
    return ok;
}

static void test_random(long count)
{
    long bad = 0, n = 0, proved = 0;
    for (long i = 0; i < count; i++) {
        double v = random_bits();
        if (!isfinite(v)) continue;
        int full = i % 10 == 0;
        n++;
        proved += full;
        if (!check_one(v, full)) bad++;
    }
    tu_check(bad == 0 && n > count * 9 / 10,
             "%ld random bit patterns read back bit for bit, %%.15g notation when 15 digits do, %ld of them "
             "proved shortest (%ld fail)",
             n, proved, bad);

    /* Everyday magnitudes, 1e-12 .. 1e12: what a sweep writes. */
    bad = 0;
    long m = count / 10;
    for (long i = 0; i < m; i++) {
        double v = decade_value(-12, 25, 1);
        if (!check_one(v, i % 10 == 0)) bad++;
    }
    tu_check(bad == 0, "%ld everyday magnitudes (1e-12 .. 1e12) read back and are shortest (%ld fail)", m, bad);

    /* What a sweep's CSV holds: 16 and 17 digits with 0..7 before the
     * point (the SSE2 path), every one against printf's notation. */
    bad = 0;
    for (long i = 0; i < m; i++) {
        double v = decade_value(-5, 14, 1);
        if (!check_one(v, 1)) bad++;
    }
    tu_check(bad == 0, "%ld numbers 1e-5 .. 1e9 read back, are shortest and are printf's %%.{nd}g (%ld fail)", m,
             bad);
}

/* Two algorithms that must agree: the scaled-significand path (iso_dtoa_digits, every normal
 * double but the powers of two) and Schubfach (iso_dtoa_digits_schubfach),
 * on random bit patterns, sweep-like magnitudes and runs of consecutive
 * doubles from 1.0, 1e-300 and 1e300. */
static void test_two_algorithms(long count)
{
    long bad = 0, n = 0;
    double starts[] = {1.0, 1e-300, 1e300, 123.456};
    for (long i = 0; i < 3 * count; i++) {
        double v;
        if (i < count) {
            v = random_bits();
        } else if (i < 2 * count) {
            v = decade_value(-12, 25, 0);
        } else {
            uint64_t b;
            memcpy(&b, &starts[i % 4], sizeof b);
            b += (uint64_t)(i - 2 * count) / 4;
            memcpy(&v, &b, sizeof v);
        }
        if (!isfinite(v)) continue;
        unsigned long long d1, d2;
        int e1, e2;
        int n1 = iso_dtoa_digits(v, &d1, &e1), n2 = iso_dtoa_digits_schubfach(v, &d2, &e2);
        n++;
        if (n1 != n2 || d1 != d2 || e1 != e2) {
            if (bad++ < 5)
                tu_check(0, "%.17g: scaled %llue%d, Schubfach %llue%d", v, d1, e1, d2, e2);
        }
    }
    tu_check(bad == 0, "scaled-significand path = Schubfach on %ld doubles (%ld differ)", n, bad);
}

/* The two places where the scaled-significand path (src/dtoa.c,
 * to_decimal_sc and put_fixed_sc) could go wrong unseen by random bits:
 *  - exact ties at the last digit. v = c 2^q with 10 v 10^k = N + 1/2
 *    exactly (k = -floor(q log10 2) - 1, 10^k exact for 0 <= k <= 55):
 *    c = 2^(-q-k-2) times an odd number. Its 17 digits end on a tie that
 *    goes to the even digit (printf rounds the exact value the same way);
 *    the ones whose fraction is 1/4 take the path's one special case.
 *  - the fixed notation of few-digit numbers, whose trailing zeros and
 *    digit count come from the digit vector, m 10^-j for every m < 10^4
 *    times a power of ten, E = -5..8, against printf's %.15g.
 * Both also against Schubfach's digits. */
static void test_ties_and_short(void)
{
    long bad = 0, n = 0, quarter = 0;
    for (int q = -186; q <= -1; q++) {
        int k = -(int)floor(q * log10(2.0)) - 1;
        int j = -q - k - 2; /* c = 2^j m, m odd */
        if (k < 0 || k > 55 || j < 0 || j > 52) continue;
        for (int i = 0; i < 2000; i++) {
            uint64_t m = (next_u64() >> (11 + j)) | 1, c = (m << j) | (1ULL << 52);
            double v = ldexp((double)c, q);
            /* 10 v 10^k = m 5^(k+1) / 2: its fraction of v 10^k is 1/4 (a
             * tie at 2.5) when m = 1 mod 4, else 3/4 (at 7.5) */
            quarter += (m & 3) == 1;
            n++;
            unsigned long long d1, d2;
            int e1, e2;
            int n1 = iso_dtoa_digits(v, &d1, &e1), n2 = iso_dtoa_digits_schubfach(v, &d2, &e2);
            if (n1 != n2 || d1 != d2 || e1 != e2 || !check_one(v, 1)) {
                if (bad++ < 5) tu_check(0, "tie %.17g: %llue%d, Schubfach %llue%d", v, d1, e1, d2, e2);
            }
        }
    }
    tu_check(bad == 0 && n > 100000 && quarter > n / 3,
             "%ld exact ties at the last digit (%ld at 2.5): Schubfach's digits, printf's %%.{nd}g (%ld fail)", n,
             quarter, bad);

    bad = 0;
    n = 0;
    for (int x = -8; x <= 8; x++) {
        for (int m = 1; m < 10000; m++) {
            char s[32], buf[ISO_DTOA_BUFSIZE], want[48];
            snprintf(s, sizeof s, "%de%d", m, x);
            double v = strtod(s, NULL);
            iso_dtoa_shortest(buf, v);
            snprintf(want, sizeof want, "%.15g", v);
            unsigned long long d1, d2;
            int e1, e2;
            iso_dtoa_digits(v, &d1, &e1);
            iso_dtoa_digits_schubfach(v, &d2, &e2);
            n++;
            if (strcmp(buf, want) || d1 != d2 || e1 != e2) {
                if (bad++ < 5) tu_check(0, "%s: wrote \"%s\", %%.15g \"%s\"", s, buf, want);
            }
        }
    }
    tu_check(bad == 0, "%ld short decimals m 10^x (m < 10^4, x = -8..8) as %%.15g writes them (%ld fail)", n, bad);
}

/* The two copies of the writer (src/dtoa.c): the SSSE3 one that this
 * machine may run and the baseline one, byte for byte, on random bit
 * patterns, sweep-like numbers (first-digit exponent -5..8, where the
 * fixed-notation writer works) and short decimals. */
static void test_two_copies(long count)
{
    long bad = 0;
    for (long i = 0; i < 3 * count; i++) {
        double v;
        if (i < count) {
            v = random_bits();
        } else if (i < 2 * count) {
            v = decade_value(-5, 14, 1);
        } else {
            char s[32];
            snprintf(s, sizeof s, "%llue%d", (unsigned long long)(next_u64() % 100000), (int)(next_u64() % 15) - 10);
            v = strtod(s, NULL);
        }
        char a[ISO_DTOA_BUFSIZE], b[ISO_DTOA_BUFSIZE];
        int la = iso_dtoa_shortest(a, v), lb = iso_dtoa_shortest_baseline(b, v);
        if (la != lb || strcmp(a, b)) {
            if (bad++ < 5) tu_check(0, "%.17g: \"%s\", baseline copy \"%s\"", v, a, b);
        }
    }
    tu_check(bad == 0, "the writer's two copies (SSSE3 where the CPU has it, and baseline) agree on %ld doubles "
                       "(%ld differ)",
             3 * count, bad);
}

/* The digit count against the %.{1..17}g search. */
static void test_against_printf(long count)
{
    long bad = 0, shorter = 0;
    for (long i = 0; i < count; i++) {
        double v = random_bits();
        if (!isfinite(v) || v == 0) continue;
        unsigned long long d;
        int e;
        int nd = iso_dtoa_digits(v, &d, &e);
        int p = printf_shortest(v);
        if (nd < p && is_pow2(v)) shorter++;
        else if (nd != p) {
            if (bad++ < 5) tu_check(0, "%.17g: %d digits, %%.%dg is the first that reads back", v, nd, p);
        }
    }
    tu_check(bad == 0, "%ld random doubles: as many digits as the shortest %%.{1..17}g that reads back (%ld fail)",
             count, bad);
    /* The powers of two, where printf's nearest p-digit decimal can fall
     * outside the narrower lower half-interval. */
    bad = 0;
    for (int x = -1074; x <= 1023; x++) {
        double v = ldexp(1.0, x);
        unsigned long long d;
        int e;
        int nd = iso_dtoa_digits(v, &d, &e);
        if (nd > printf_shortest(v) || !check_one(v, 1)) bad++;
        else if (nd < printf_shortest(v)) shorter++;
    }
    tu_check(bad == 0, "every power of two 2^-1074 .. 2^1023: reads back, shortest, never more digits than "
                       "%%.{1..17}g (%ld fail; %ld with fewer digits than printf's nearest)",
             bad, shorter);
}

static void expect(double v, const char *want)
{
    char buf[ISO_DTOA_BUFSIZE];
    iso_dtoa_shortest(buf, v);
    tu_check(strcmp(buf, want) == 0 && (!isfinite(v) || check_one(v, 1)), "%.17g: observed \"%s\", expected \"%s\"",
             v, buf, want);
}

static void test_edges(void)
{
    expect(0.0, "0");
    expect(-0.0, "-0");
    expect(1.0, "1");
    expect(-1.0, "-1");
    expect(0.1, "0.1");
    expect(0.3, "0.3");
    expect(1.0 / 3, "0.3333333333333333");
    expect(2.0 / 3, "0.6666666666666666");
    expect(100, "100");
    expect(1e14, "100000000000000");
    expect(1e15, "1e+15");
    expect(123456789012345680.0, "1.2345678901234568e+17");
    expect(1.5e-5, "1.5e-05");
    expect(0.0001, "0.0001");
    expect(5e-324, "5e-324");
    expect(-5e-324, "-5e-324");
    expect(1e-323, "1e-323");
    expect(DBL_TRUE_MIN * 3, "1.5e-323");
    expect(DBL_MIN, "2.2250738585072014e-308");
    expect(-DBL_MAX, "-1.7976931348623157e+308");
    expect(DBL_MAX, "1.7976931348623157e+308");
    expect(nextafter(DBL_MIN, 0), "2.225073858507201e-308");
    expect(9007199254740992.0, "9007199254740992");
    expect(9007199254740994.0, "9007199254740994");
    expect(1e23, "1e+23");
    expect(5e-310, "5e-310");
    expect(ldexp(1.0, 957), "1.218164251425e+288"); /* 13 digits; %.16g does not read back */
    expect(INFINITY, "inf");
    expect(-INFINITY, "-inf");
    expect(NAN, "nan");

    /* Every power of ten: strtod("1e<k>") is written with one digit. */
    int bad = 0;
    for (int k = -323; k <= 308; k++) {
        char s[16], buf[ISO_DTOA_BUFSIZE];
        snprintf(s, sizeof s, "1e%d", k);
        double v = strtod(s, NULL);
        unsigned long long d;
        int e;
        iso_dtoa_digits(v, &d, &e);
        iso_dtoa_shortest(buf, v);
        if (d != 1 || e != k || !check_one(v, 1)) {
            if (bad++ < 5) tu_check(0, "1e%d: \"%s\" (digits %llu, exponent %d)", k, buf, d, e);
        }
    }
    tu_check(bad == 0, "every power of ten 1e-323 .. 1e308 written with one digit (%d fail)", bad);

    /* Integers print as printf's %.17g does (no exponent below 1e15). */
    bad = 0;
    for (long i = -100000; i <= 100000; i++) {
        char buf[ISO_DTOA_BUFSIZE], want[32];
        double v = (double)(i * 1234567);
        iso_dtoa_shortest(buf, v);
        snprintf(want, sizeof want, "%.17g", v);
        if (strcmp(buf, want) || !check_one(v, 0)) {
            if (bad++ < 5) tu_check(0, "integer %s: \"%s\"", want, buf);
        }
    }
    tu_check(bad == 0, "200,001 integers up to 1.2e11 as %%.17g writes them (%d fail)", bad);

    /* The subnormals: the first thousand, and random ones. */
    bad = 0;
    for (uint64_t b = 1; b < 1000; b++) {
        double v;
        memcpy(&v, &b, sizeof v);
        if (!check_one(v, 1)) bad++;
    }
    for (int i = 0; i < 100000; i++) {
        uint64_t b = next_u64() & ((1ULL << 52) - 1);
        double v;
        memcpy(&v, &b, sizeof v);
        if (!check_one(v, 1)) bad++;
    }
    tu_check(bad == 0, "101,000 subnormals read back and are shortest (%d fail)", bad);
}

int main(int argc, char **argv)
{
    tu_init(argc, argv);
    long count = 10000000;
    const char *env = getenv("ISOTUNE_DTOA_COUNT");
    if (env && atol(env) > 0) count = atol(env);
    printf("shortest round-trip formatter, %ld random doubles:\n", count);
    test_edges();
    test_random(count);
    test_two_algorithms(count / 10 > 1000 ? count / 10 : 1000);
    test_ties_and_short();
    test_two_copies(count / 10 > 1000 ? count / 10 : 1000);
    test_against_printf(count / 50 > 1000 ? count / 50 : 1000);
    return tu_done();
}
