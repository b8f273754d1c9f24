/* Shortest round-trip double -> decimal (src/dtoa.h). Two algorithms that
 * give the same digits, the shortest decimal in the rounding interval and,
 * of several, the closest to v (the even one on a tie):
 *
 * - Dragonbox (J. Jeon, 2020; to_decimal_db below) for every normal double
 *   whose significand is not a power of two: one 64 x 128-bit product on
 *   its common path. It took a number of a sweep's CSV from 19.7 to 15.7 ns
 *   (its digit search from 15 to 9 ns), docs/speed.md.
 * - Schubfach (R. Giulietti, "The Schubfach way to render doubles", 2020,
 *   the algorithm of Java's Double.toString since JDK 19; to_decimal) for
 *   the subnormals and the 2,046 powers of two, whose interval is narrower
 *   below: three 126-bit products, few branches, and no special case for
 *   the asymmetric interval. It was isotune's only algorithm before, and
 *   the two were compared on 1.7e8 doubles (random bit patterns, sweep-like
 *   magnitudes, runs of consecutive doubles, every power of ten +-200 ulps,
 *   dyadic and short decimals, significands next to 2^52 and 2^53 at every
 *   exponent) with no difference.
 *
 * Both beat printf("%.17g") + strtod trials, ~0.5 us a number, which
 * dominated a 100,000-point sweep written to CSV.
 *
 * Schubfach: a finite v > 0 is c 2^q (c < 2^53). Its rounding interval R_v,
 * the reals that round to v, is [v - 2^(q-1), v + 2^(q-1)] (2^(q-2) below
 * at a power of two), closed when c is even. With k = floor(log10(v)) or
 * so, the candidates are s 10^k and (s+1) 10^k, s = floor(v 10^-k), and one
 * digit fewer (s' = floor(s/10)); the shortest candidate inside R_v wins,
 * the closer to v on a tie of length. v 10^-k and the interval's ends are
 * computed with 4x scaled integers cb, cbl, cbr and one 126-bit g ~ 10^-k:
 * vb = g cb 2^h / 2^127 rounded to odd ("rop"), exact enough that every
 * comparison below is the comparison of the exact reals (paper, section 9). */
#include "dtoa.h"

#include <stdint.h>
#include <string.h>

#include "dtoa_table.h"

__extension__ typedef unsigned __int128 u128;

#define C_MIN (1ULL << 52)
#define Q_MIN (-1074)
#define MASK63 ((1ULL << 63) - 1)

/* floor(e log10(2)), floor(e log10(2) + log10(3/4)), floor(e log2(10)):
 * exact for |e| < 1,700 (checked by tools/gen_dtoa_table.py's derivation;
 * >> of a negative int64 is an arithmetic shift on every compiler isotune
 * supports, gcc and clang). */
static inline int flog10pow2(int e) { return (int)(((int64_t)e * 661971961083LL) >> 41); }
static inline int flog10_34pow2(int e) { return (int)(((int64_t)e * 661971961083LL - 274743187321LL) >> 41); }
static inline int flog2pow10(int e) { return (int)(((int64_t)e * 913124641741LL) >> 38); }

static inline uint64_t mulhi(uint64_t a, uint64_t b)
{
    return (uint64_t)(((u128)a * b) >> 64);
}

/* floor(g cp / 2^127) with its last bit set when the division is inexact
 * (round to odd), g = g1 2^63 + g0. */
static inline uint64_t rop(uint64_t g1, uint64_t g0, uint64_t cp)
{
    uint64_t x1 = mulhi(g0, cp);
    uint64_t y0 = g1 * cp;
    uint64_t y1 = mulhi(g1, cp);
    uint64_t z = (y0 >> 1) + x1;
    uint64_t vbp = y1 + (z >> 63);
    return vbp | (((z & MASK63) + MASK63) >> 63);
}

/* The decimal f 10^e chosen for c 2^q. */
static inline __attribute__((always_inline)) void to_decimal(int q, uint64_t c, uint64_t *f, int *e)
{
    uint64_t out = c & 1;
    uint64_t cb = c << 2, cbr = cb + 2, cbl;
    int k;
    if (c != C_MIN || q == Q_MIN) {
        cbl = cb - 2;
        k = flog10pow2(q);
    } else { /* a power of two: the interval is narrower below */
        cbl = cb - 1;
        k = flog10_34pow2(q);
    }
    int h = q + flog2pow10(-k) + 2;
    uint64_t g1 = iso_dtoa_g[k - ISO_DTOA_K_MIN][0], g0 = iso_dtoa_g[k - ISO_DTOA_K_MIN][1];
    uint64_t vb = rop(g1, g0, cb << h);
    uint64_t vbl = rop(g1, g0, cbl << h);
    uint64_t vbr = rop(g1, g0, cbr << h);
    uint64_t s = vb >> 2;
    /* s >= 100 for every normal double; a subnormal can have s = 10..99,
     * and then one digit fewer is still worth a try (the interval is under
     * 5 units of 10^k wide, so at most one multiple of ten lies in it). */
    if (s >= 10) {
        /* One digit fewer: u' = 10 floor(s/10), w' = u' + 10. */
        uint64_t sp10 = 10 * (s / 10), tp10 = sp10 + 10;
        int upin = vbl + out <= sp10 << 2;
        int wpin = (tp10 << 2) + out <= vbr;
        if (upin != wpin) {
            *f = upin ? sp10 : tp10;
            *e = k;
            return;
        }
    }
    uint64_t t = s + 1;
    int uin = vbl + out <= s << 2;
    int win = (t << 2) + out <= vbr;
    if (uin != win) {
        *f = uin ? s : t;
        *e = k;
        return;
    }
    /* Both in R_v: the closer to v, the even one on a tie. */
    int64_t cmp = (int64_t)(vb - ((s + t) << 1));
    *f = cmp < 0 || (cmp == 0 && (s & 1) == 0) ? s : t;
    *e = k;
}

/* Dragonbox (J. Jeon, "The Dragonbox algorithm: a new floating-point
 * binary-to-decimal conversion algorithm", 2020; ported from the reference
 * code, github.com/jk-jeon/dragonbox, with its default policies: nearest,
 * ties to even, both ways) for a normal v = c 2^q whose c is not 2^52.
 *
 * With kappa = 2, m = floor(q log10 2) - kappa, phi = phi_{-m} (src/
 * dtoa_table.h, ~10^-m 2^(127 - floor(-m log2 10))) and beta = q +
 * floor(-m log2 10) (1..3):
 *   z     = floor(((2c + 1) 2^beta) phi / 2^128) = floor((c + 1/2) 2^q 10^-m),
 *           the right end of R_v in units of 10^m (the upper 64 bits of the
 *           product; the paper proves them exact);
 *   delta = floor(phi / 2^(127 - beta)) = floor(2^q 10^-m), R_v's width.
 * s = floor(z / 1000), in units of 10^(m + 3), is in R_v when r = z mod
 * 1000 < delta; r = 0 is the right end itself, out when c is odd and z is
 * exact, and r = delta puts the left end in question, settled exactly by
 * db_parity. Otherwise the answer has units of 10^(m + 2): 10 s +
 * floor((r - delta/2 + 50) / 100), one less when that division is exact
 * and the parity of floor(c 2^q 10^-m) says it overshot, or on a tie
 * (to the even one). */
static inline __attribute__((always_inline)) void db_parity(uint64_t two_f, uint64_t ph, uint64_t pl,
                                                           int beta, int *parity, int *integer)
{
    /* the lower 128 bits of two_f phi: bit 64 - beta of its upper word is
     * the parity of the integer part of two_f phi 2^(beta - 128); the bits
     * below it, its fraction */
    u128 lo = (u128)two_f * pl;
    uint64_t h = two_f * ph + (uint64_t)(lo >> 64), l = (uint64_t)lo;
    *parity = (int)((h >> (64 - beta)) & 1);
    *integer = ((h << beta) | (l >> (64 - beta))) == 0;
}

static inline __attribute__((always_inline)) void to_decimal_db(int q, uint64_t c, uint64_t *f, int *e)
{
    uint64_t two_fc = c << 1;
    int include = (c & 1) == 0; /* both ends of R_v (nearest-even) */
    int minus_k = ((q * 315653) >> 20) - 2;     /* floor(q log10 2) - kappa */
    int beta = q + ((-minus_k * 1741647) >> 19); /* q + floor(-minus_k log2 10) */
    const uint64_t *phi = iso_dtoa_phi[-minus_k - ISO_DTOA_PHI_K_MIN];
    uint64_t ph = phi[0], pl = phi[1];
    uint32_t delta = (uint32_t)(ph >> (63 - beta));
    uint64_t u = (two_fc | 1) << beta;
    u128 zr = (u128)u * ph + (((u128)u * pl) >> 64);
    uint64_t z = (uint64_t)(zr >> 64);
    int z_integer = (uint64_t)zr == 0;
    /* z / 1000 for z < 2^54 1000 (the reference's magic number) */
    uint64_t sig = (uint64_t)(((u128)z * 4722366482869645214ULL) >> 64) >> 8;
    uint32_t r = (uint32_t)(z - 1000 * sig);
    if (r < delta) {
        if ((r | (uint32_t)!z_integer | (uint32_t)include) == 0) { /* z itself is the excluded right end */
            sig--;
            r = 1000;
            goto one_more;
        }
    } else if (r > delta) {
        goto one_more;
    } else {
        /* r = delta: is the left end inside? */
        int xp, xi;
        db_parity(two_fc - 1, ph, pl, beta, &xp, &xi);
        if (!(xp | (xi & include))) goto one_more;
    }
    *f = sig; /* trailing zeros: the caller strips them */
    *e = minus_k + 3;
    return;
one_more:
    sig *= 10;
    {
        uint32_t dist = r - (delta / 2) + 50;
        int approx_parity = ((dist ^ 50) & 1) != 0;
        /* dist / 100 and whether it divides, for dist <= 1000 */
        uint32_t prod = dist * 656;
        int divisible = (prod & 0xffff) < 656;
        sig += prod >> 16;
        if (divisible) {
            int yp, yi;
            db_parity(two_fc, ph, pl, beta, &yp, &yi);
            if (yp != approx_parity)
                sig--;
            else if ((sig & 1) & (uint64_t)yi) /* a tie: the even one */
                sig--;
        }
    }
    *f = sig;
    *e = minus_k + 2;
}

static const uint64_t pow10_u64[20] = {1ULL,
                                       10ULL,
                                       100ULL,
                                       1000ULL,
                                       10000ULL,
                                       100000ULL,
                                       1000000ULL,
                                       10000000ULL,
                                       100000000ULL,
                                       1000000000ULL,
                                       10000000000ULL,
                                       100000000000ULL,
                                       1000000000000ULL,
                                       10000000000000ULL,
                                       100000000000000ULL,
                                       1000000000000000ULL,
                                       10000000000000000ULL,
                                       100000000000000000ULL,
                                       1000000000000000000ULL,
                                       10000000000000000000ULL};

/* iso_dtoa_digits, inlined into iso_dtoa_shortest (a call per number was
 * ~10 % of a sweep's CSV). */
static inline __attribute__((always_inline)) int digits_of(double v, unsigned long long *digits,
                                                           int *exp10, int schubfach_only)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    uint64_t t = bits & (C_MIN - 1);
    int bq = (int)(bits >> 52) & 0x7ff;
    uint64_t f;
    int e;
    if (bq == 0 && t == 0) {
        *digits = 0;
        *exp10 = 0;
        return 1;
    }
    if (bq != 0) {
        int mq = 1075 - bq; /* v = c 2^-mq */
        uint64_t c = C_MIN | t;
        if (mq > 0 && mq < 53 && ((c >> mq) << mq) == c) {
            f = c >> mq; /* an integer below 2^53: its own digits */
            e = 0;
        } else if (t != 0 && !schubfach_only) {
            to_decimal_db(-mq, c, &f, &e);
        } else {
            to_decimal(-mq, c, &f, &e);
        }
    } else {
        /* Subnormal. The two least have one-digit forms that the
         * algorithm's scaling by 10 (the paper's C_TINY, for Java's two
         * digits at least) would miss: 5e-324 and 1e-323. */
        if (t < 3) {
            f = t == 1 ? 5 : 1;
            e = t == 1 ? -324 : -323;
        } else {
            to_decimal(Q_MIN, t, &f, &e);
        }
    }
    /* Strip the trailing zeros; at most 17 digits remain. */
    while (f % 10 == 0) {
        f /= 10;
        e++;
    }
    /* Digits from the bit length: t = floor(bits log10(2)) is nd or nd - 1. */
    int lg = ((64 - __builtin_clzll(f)) * 1233) >> 12;
    int nd = lg + (f >= pow10_u64[lg]);
    *digits = f;
    *exp10 = e;
    return nd;
}

int iso_dtoa_digits(double v, unsigned long long *digits, int *exp10)
{
    return digits_of(v, digits, exp10, 0);
}

int iso_dtoa_digits_schubfach(double v, unsigned long long *digits, int *exp10)
{
    return digits_of(v, digits, exp10, 1);
}

static const char two_digits[201] = "00010203040506070809101112131415161718192021222324"
                                    "25262728293031323334353637383940414243444546474849"
                                    "50515253545556575859606162636465666768697071727374"
                                    "75767778798081828384858687888990919293949596979899";

/* Eight digits of x < 10^8, with leading zeros, as eight characters packed
 * in a uint64_t, first digit in the lowest byte, without divisions:
 * y = x 2^32 / 10^6 in 32.32 fixed point (the multiplier rounded up and one
 * unit added, so y is never below the exact value and the fraction's error
 * stays under 1/10^6 of it); each multiplication of the fraction by 100 then
 * brings the next two digits into the integer part. Checked for every
 * x < 10^8 (exhaustively, when it was written). */
static inline uint64_t digits8(uint32_t x)
{
    uint64_t y = (((uint64_t)x * 4503599628ULL) >> 20) + 1; /* 4503599628 = ceil(2^52 / 10^6) */
    uint16_t d[4];
    memcpy(&d[0], two_digits + 2 * (y >> 32), 2);
    y = (y & 0xffffffffULL) * 100;
    memcpy(&d[1], two_digits + 2 * (y >> 32), 2);
    y = (y & 0xffffffffULL) * 100;
    memcpy(&d[2], two_digits + 2 * (y >> 32), 2);
    y = (y & 0xffffffffULL) * 100;
    memcpy(&d[3], two_digits + 2 * (y >> 32), 2);
    uint64_t v;
    memcpy(&v, d, 8);
    return v;
}

/* f = hi 10^8 + lo, lo < 10^8: the split of every digit writer (and, applied
 * to hi, the 17th digit's). */
static inline uint64_t div1e8(uint64_t f, uint32_t *lo)
{
    uint64_t hi = f / 100000000;
    *lo = (uint32_t)(f - hi * 100000000);
    return hi;
}

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
/* The k (1..8) digits of x < 10^k at p: the packed eight with the leading
 * zeros shifted out, stored as 8 bytes (p[k..7] get zero bytes, which the
 * caller overwrites or leaves past the end). */
static inline void store_k(char *p, uint32_t x, int k)
{
    uint64_t v = digits8(x) >> (8 * (8 - k));
    memcpy(p, &v, 8);
}

/* The nd (1..17) digits of f at d[0..nd-1], with fixed-size stores, no
 * loop: up to 8 bytes past d + nd are written (within ISO_DTOA_BUFSIZE for
 * every layout of iso_dtoa_shortest: at most buf + 24). */
static inline void write_digits(char *d, uint64_t f, int nd)
{
    if (nd <= 8) {
        store_k(d, (uint32_t)f, nd);
        return;
    }
    uint32_t lo, h8;
    uint64_t hi = div1e8(f, &lo);
    int k = nd - 8;
    if (k == 9) { /* 17 digits */
        *d++ = (char)('0' + div1e8(hi, &h8));
        hi = h8;
        k = 8;
    }
    store_k(d, (uint32_t)hi, k);
    uint64_t v = digits8(lo);
    memcpy(d + k, &v, 8);
}
#else
/* The nd digits of f at d[0..nd-1], from the right (any byte order). */
static inline void write_digits(char *d, uint64_t f, int nd)
{
    char *p = d + nd;
    while (f >= 100000000) {
        p -= 8;
        uint64_t v = digits8((uint32_t)(f % 100000000));
        for (int i = 0; i < 8; i++) p[i] = (char)(v >> (8 * i));
        f /= 100000000;
    }
    uint32_t x = (uint32_t)f;
    while (x >= 100) {
        p -= 2;
        memcpy(p, two_digits + 2 * (x % 100), 2);
        x /= 100;
    }
    if (x >= 10) {
        p -= 2;
        memcpy(p, two_digits + 2 * x, 2);
    } else {
        *--p = (char)('0' + x);
    }
}
#endif

#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#define ISO_DTOA_SSE2 1

/* The 8 digits of x < 10^8 as eight 16-bit lanes, first digit in lane 0:
 * W. Mula's SSE2 method ("SSE: conversion integers to decimal
 * representation", 2011), as in RapidJSON's itoa. abcd = x / 10^4 by a
 * multiply-shift (0xd1b71759 = ceil(2^45 / 10^4)); each 4-digit group,
 * times 4, goes to four lanes and is divided there by 10^3, 10^2, 10 and 1
 * with two mulhi (8389 / 2^23, 5243 / 2^19, 13108 / 2^17, 32768 / 2^15);
 * a lane minus 10 times the lane before it is one digit. Checked for every
 * x < 10^8, as either half of digits16 (when it was written). */
static inline __m128i digits8_sse2(uint32_t x)
{
    const __m128i div10000 = _mm_set1_epi32((int)0xd1b71759);
    const __m128i k10000 = _mm_set1_epi32(10000);
    const __m128i divp = _mm_set_epi16((short)32768, 13108, 5243, 8389, (short)32768, 13108, 5243, 8389);
    const __m128i shp = _mm_set_epi16((short)(1 << 15), 1 << 13, 1 << 11, 1 << 7, (short)(1 << 15),
                                      1 << 13, 1 << 11, 1 << 7);
    __m128i v = _mm_cvtsi32_si128((int)x);
    __m128i abcd = _mm_srli_epi64(_mm_mul_epu32(v, div10000), 45);
    __m128i efgh = _mm_sub_epi32(v, _mm_mul_epu32(abcd, k10000));
    __m128i v1 = _mm_slli_epi64(_mm_unpacklo_epi16(abcd, efgh), 2);
    __m128i v2 = _mm_unpacklo_epi16(v1, v1);
    v2 = _mm_unpacklo_epi32(v2, v2);
    __m128i v4 = _mm_mulhi_epu16(_mm_mulhi_epu16(v2, divp), shp);
    return _mm_sub_epi16(v4, _mm_slli_epi64(_mm_mullo_epi16(v4, _mm_set1_epi16(10)), 16));
}

/* The 16 digit characters of hi 10^8 + lo (hi, lo < 10^8), first in byte 0. */
static inline __m128i digits16_sse2(uint32_t hi, uint32_t lo)
{
    return _mm_add_epi8(_mm_packus_epi16(digits8_sse2(hi), digits8_sse2(lo)), _mm_set1_epi8('0'));
}

/* The nd digits of f (nd = 16 or 17) with a '.' after the first j (1..6
 * for 16 digits, 1..7 for 17), at p[0..nd]; up to p + 17 is written. Most
 * of the numbers of a sweep's CSV (94 % of case 1's) have 16 or 17 digits,
 * and this path costs about half the scalar digit writer's instructions.
 * The 16 digits are stored one byte on; then their first 8, with the point
 * put in among them in a register, are stored over the start. Nothing is
 * read back from memory (a reload across the stores could not be
 * forwarded from the store buffer). */
static inline void put16_point(char *p, uint64_t f, int nd, int j)
{
    uint32_t lo, h8;
    uint64_t hi = div1e8(f, &lo);
    if (nd == 17) {
        *p++ = (char)('0' + div1e8(hi, &h8));
        hi = h8;
        j--;
    }
    __m128i D = digits16_sse2((uint32_t)hi, lo);
    _mm_storeu_si128((__m128i *)(void *)(p + 1), D);
    uint64_t X = (uint64_t)_mm_cvtsi128_si64(D);
    /* X's first j bytes, '.', then X's bytes from j on, one byte on */
    uint64_t low = j ? ~0ULL >> (64 - 8 * j) : 0;
    uint64_t R = (X & low) | ((uint64_t)'.' << (8 * j)) | ((X << 8) & (~0ULL << (8 * j + 8)));
    memcpy(p, &R, 8);
}
#endif

int iso_dtoa_shortest(char *buf, double v)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    char *p = buf;
    if (((bits >> 52) & 0x7ff) == 0x7ff) {
        const char *s = (bits & (C_MIN - 1)) ? "nan" : (bits >> 63) ? "-inf" : "inf";
        size_t n = strlen(s);
        memcpy(buf, s, n + 1);
        return (int)n;
    }
    if (bits >> 63) *p++ = '-';
    unsigned long long f;
    int e;
    int nd = digits_of(v, &f, &e, 0);
    int E = e + nd - 1; /* exponent of the first digit */
    int P = nd > 15 ? nd : 15;
    if (E < -4 || E >= P) {
        /* d.ddde+XX, as printf writes it */
#ifdef ISO_DTOA_SSE2
        if (nd >= 16) {
            put16_point(p, f, nd, 1);
            p += nd + 1;
        } else
#endif
        {
            write_digits(p + 1, f, nd);
            p[0] = p[1];
            if (nd > 1) {
                p[1] = '.';
                p += nd + 1;
            } else {
                p += 1;
            }
        }
        *p++ = 'e';
        int x = E;
        if (x < 0) {
            *p++ = '-';
            x = -x;
        } else {
            *p++ = '+';
        }
        if (x >= 100) {
            *p++ = (char)('0' + x / 100);
            x %= 100;
        }
        memcpy(p, two_digits + 2 * x, 2);
        p += 2;
    } else if (E < 0) {
        /* 0.000ddd */
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -E - 1; i++) *p++ = '0';
        write_digits(p, f, nd);
        p += nd;
    } else if (nd <= E + 1) {
        /* an integer: ddd000 */
        write_digits(p, f, nd);
        p += nd;
        for (int i = nd; i <= E; i++) *p++ = '0';
#ifdef ISO_DTOA_SSE2
    } else if (nd >= 16 && E + 1 <= nd - 10) {
        /* ddd.ddd with at most 6 (16 digits) or 7 (17) before the point */
        put16_point(p, f, nd, E + 1);
        p += nd + 1;
#endif
    } else {
        /* ddd.ddd: the digits, then the fraction (nd - E - 1 <= 16 digits)
         * moved right by one. With E < 8 a fixed 16-byte move stays inside
         * the ISO_DTOA_BUFSIZE buffer (at most buf + 25; the bytes past the
         * digits it carries along land after the NUL) and compiles to two
         * loads and stores instead of a memmove call. */
        write_digits(p, f, nd);
        if (E < 8) {
            char tmp[16];
            memcpy(tmp, p + E + 1, 16);
            memcpy(p + E + 2, tmp, 16);
        } else {
            memmove(p + E + 2, p + E + 1, (size_t)(nd - E - 1));
        }
        p[E + 1] = '.';
        p += nd + 1;
    }
    *p = 0;
    return (int)(p - buf);
}
