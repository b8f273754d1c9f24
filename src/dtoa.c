/* Shortest round-trip double -> decimal (src/dtoa.h). Two algorithms that
 * give the same digits, the shortest decimal in the rounding interval and,
 * of several, the closest to v (the even one on a tie):
 *
 * - the scaled-significand path (to_decimal_sc below: Schubfach's
 *   candidates from one 64 x 128-bit product, as in Zmij) for every normal
 *   double whose significand is not a power of two, with a fixed-notation
 *   writer of its own on x86-64 (put_fixed_sc) for the numbers whose first
 *   digit's exponent is -4..6, in two copies, SSSE3 and baseline. It took a
 *   number of a sweep's CSV from 18.1 ns (Dragonbox's digit search, with
 *   the former writer) to 13.6 ns, and to 12.6 ns with SSSE3 (docs/
 *   output.md).
 * - Schubfach (R. Giulietti, "The Schubfach way to render doubles", 2020,
 *   the algorithm of Java's Double.toString since JDK 19; to_decimal) for
 *   the subnormals and the 2,046 powers of two, whose interval is narrower
 *   below: three 126-bit products, few branches, and no special case for
 *   the asymmetric interval. It was isotune's only algorithm before, and it
 *   is the check of the other (test_dtoa; docs/output.md, "Numbers").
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

/* The scaled-significand path (to_decimal_sc) for every normal double
 * whose significand is not a power of two: Schubfach's candidates, found
 * with one 64 x 128-bit product and no division, as in Zmij (V. Zverovich,
 * 2025, github.com/vitaut/zmij, whose correctness for exactly this
 * arithmetic is machine-checked there), with X. JunBo's scaling to the
 * shorter candidate.
 *
 * For v = c 2^q, c in (2^52, 2^53), let e10 = floor(q log10 2) and
 * k = -e10 - 1, so that w = v 10^k has 15 or 16 digits before its point
 * and v's ulp is 10^k 2^q in [0.1, 1) units of w:
 *   P     = floor(k log2 10), p = p_k ~ 10^k 2^(127 - P) (src/dtoa_table.h,
 *           rounded down), s = q + P + 10 (6..9);
 *   hi 2^64 + lo = floor(p (c 2^s) / 2^64), so that hi ~ w 2^9:
 *   n     = floor(w) = hi >> 9, and fr = w's fraction in units of 2^-64;
 *   h     = floor(p / 2^(64 + 10 - s)) ~ half an ulp in the same units, one
 *           more when c is even (the interval is closed then).
 * The interval [v - ulp/2, v + ulp/2] is narrower than one unit of w, so it
 * holds at most one integer: n + 1 when fr + h carries past 2^64, n when
 * h > fr. That one is the shorter candidate, and the shortest once its
 * trailing zeros go. Otherwise the answer has one digit more, 10 n + d with
 * d = floor(10 fr / 2^64 + 1/2 + 6/2^64), the nearest of that length (the
 * interval is at least one such unit wide, so it holds it); fr = 2^62 is
 * the one exact tie, 2.5, which goes to the even 2. Both tests and d stay
 * exact in spite of the product's truncation and p's rounding: the errors
 * are a unit or two of 2^-64, and the nearest decision boundaries are
 * further off (Zmij's proof; checked here against Schubfach on 10^9
 * doubles, and in test_dtoa). Returns d, or 0 for the shorter candidate
 * (then *n already counts the carry): either way the answer is 10 n + d in
 * units of 10^e10, and the shorter one's trailing zero goes with the
 * others. */
static inline __attribute__((always_inline)) int to_decimal_sc(int q, uint64_t c, uint64_t *n, int *e10)
{
    /* floor(q log10 2) and floor(k log2 10) in 32 bits, exact over these
     * ranges (q = -1074..971, k = -293..323; tools/gen_dtoa_table.py) */
    int e = (q * 315653) >> 20, k = -e - 1;
    int s = q + ((k * 217707) >> 16) + 10;
    const uint64_t *pk = iso_dtoa_p10[k - ISO_DTOA_P10_K_MIN];
    uint64_t ph = pk[0], pl = pk[1], x = c << s;
    u128 a = (u128)ph * x;
    uint64_t lo = (uint64_t)a + mulhi(pl, x);
    uint64_t hi = (uint64_t)(a >> 64) + (lo < (uint64_t)a);
    uint64_t fr = (hi << 55) | (lo >> 9);
    uint64_t h = (ph >> (10 - s)) + (1 - (c & 1));
    int up = fr + h < fr, down = h > fr;
    int d = (int)(((u128)fr * 10 + ((1ULL << 63) + 6)) >> 64);
    if (__builtin_expect(fr == 1ULL << 62, 0)) d = 2;
    *n = (hi >> 9) + (uint64_t)up;
    *e10 = e;
    /* (no branch: which of the two it is, is a coin toss on most data) */
    return d & -!(up | down);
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

/* f 10^e without f's trailing zeros (f > 0, at most 17 digits remain);
 * returns their number. */
static inline int trim(unsigned long long *f, int *e)
{
    while (*f % 10 == 0) {
        *f /= 10;
        ++*e;
    }
    /* Digits from the bit length: t = floor(bits log10(2)) is nd or nd - 1. */
    int lg = ((64 - __builtin_clzll(*f)) * 1233) >> 12;
    return lg + (*f >= pow10_u64[lg]);
}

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
            int d = to_decimal_sc(-mq, c, &f, &e);
            f = 10 * f + (uint64_t)d;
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
    unsigned long long ff = f;
    int nd = trim(&ff, &e);
    *digits = ff;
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
#include <tmmintrin.h>
#define ISO_DTOA_SSE2 1

/* The 16 digit characters of f < 10^16, first in byte 0, and in *nz a bit
 * for each nonzero digit (bit i for byte i). Three divide steps in SSE2
 * lanes, each a multiply-shift quotient q and a remainder put beside it:
 * f = a 10^8 + b (scalar), then in each 64-bit lane x = x1 10^4 + x0 as
 * x + q (2^32 - 10^4) = x0 + x1 2^32 (q = floor(x 3518437209 / 2^45),
 * 3518437209 = ceil(2^45 / 10^4)); a reversal of the four 32-bit lanes
 * puts the groups in reading order; in each, y = y1 100 + y0 (y1 =
 * floor(y 5243 / 2^19)) with y1 in the low 16 bits; in each 16-bit lane,
 * z = 10 z1 + z0 (z1 = floor(z 6554 / 2^16)) as (z << 8) - z1 (10 2^8 - 1)
 * = z1 + z0 2^8, the first digit in the low byte. The same steps as Zmij's
 * SSE2 path; each quotient was checked over its whole input range (every
 * x < 10^8, y < 10^4, z < 100) when it was written. */
static inline __m128i digits16_sse2(uint64_t f, unsigned *nz)
{
    uint32_t lo;
    uint64_t hi = div1e8(f, &lo);
    __m128i x = _mm_set_epi64x((long long)hi, (long long)lo);
    __m128i q = _mm_srli_epi64(_mm_mul_epu32(x, _mm_set1_epi64x(3518437209LL)), 45);
    __m128i y = _mm_add_epi64(x, _mm_mul_epu32(q, _mm_set1_epi64x((1LL << 32) - 10000)));
    y = _mm_shuffle_epi32(y, _MM_SHUFFLE(0, 1, 2, 3));
    __m128i y1 = _mm_srli_epi16(_mm_mulhi_epu16(y, _mm_set1_epi32(5243)), 3);
    __m128i y0 = _mm_sub_epi16(y, _mm_mullo_epi16(y1, _mm_set1_epi32(100)));
    __m128i z = _mm_or_si128(_mm_slli_epi32(y0, 16), y1);
    __m128i z1 = _mm_mulhi_epu16(z, _mm_set1_epi16(6554));
    __m128i d = _mm_sub_epi16(_mm_slli_epi16(z, 8), _mm_mullo_epi16(z1, _mm_set1_epi16(10 * 256 - 1)));
    *nz = (unsigned)_mm_movemask_epi8(_mm_cmpgt_epi8(d, _mm_setzero_si128()));
    return _mm_add_epi8(d, _mm_set1_epi8('0'));
}

/* X's first j (0..7) bytes, '.', then X's bytes from j on, one byte on. */
static inline uint64_t point_at(uint64_t X, int j)
{
    uint64_t low = j ? ~0ULL >> (64 - 8 * j) : 0;
    return (X & low) | ((uint64_t)'.' << (8 * j)) | ((X << 8) & ((~0ULL << (8 * j)) << 8));
}

/* The 16 digit characters D at p[0..16] with a '.' after the first j (1..7):
 * the E >= 0 layout of put_fixed_sc. Two ways: SSE2 (here) stores D one
 * byte on and then its first 8 bytes with the point put in, in a register,
 * over the start; SSSE3 (point16_ssse3 below) shuffles the point in. */
typedef void point16_fn(char *p, __m128i D, int j);

static inline __attribute__((always_inline)) void point16_sse2(char *p, __m128i D, int j)
{
    _mm_storeu_si128((__m128i *)(void *)(p + 1), D);
    uint64_t R = point_at((uint64_t)_mm_cvtsi128_si64(D), j);
    memcpy(p, &R, 8);
}

/* The nd digits of f (nd = 16 or 17) with a '.' after the first j (1..6
 * for 16 digits, 1..7 for 17), at p[0..nd]; up to p + 17 is written. Nothing
 * is read back from memory (a reload across the stores could not be
 * forwarded from the store buffer). */
static inline void put16_point(char *p, uint64_t f, int nd, int j)
{
    if (nd == 17) {
        uint64_t first = f / 10000000000000000ULL;
        *p++ = (char)('0' + first);
        f -= first * 10000000000000000ULL;
        j--;
    }
    unsigned nz;
    point16_sse2(p, digits16_sse2(f, &nz), j);
}

/* The fixed notation of to_decimal_sc's n, d and e10 when its first digit's
 * exponent E is -4..6 (what a sweep's numbers have), at p; returns the
 * length, or -1 for another E (the caller then lays it out). No loop, and
 * a branch only on the sign of E: the trailing zeros and the digit count
 * come from the digit vector's nonzero mask. When n has 15 digits, 10 n + d
 * has 16; else n's 16 are followed by d as a 17th. */
static inline __attribute__((always_inline)) int put_fixed_sc(char *p, uint64_t n, int d, int e10,
                                                              point16_fn *point16)
{
    int lz = n < 1000000000000000ULL;
    uint64_t F = lz ? 10 * n + (uint64_t)d : n, d17 = lz ? 0 : (uint64_t)d;
    int E = e10 + 16 - lz;
    if ((unsigned)(E + 4) > 10u) return -1;
    unsigned nz;
    __m128i D = digits16_sse2(F, &nz);
    nz |= (unsigned)(d17 != 0) << 16;
    int nd = 32 - __builtin_clz(nz);
    if (E >= 0) {
        /* ddd.ddd, or ddd000 (the point then falls past the end) */
        point16(p, D, E + 1);
        p[17] = (char)('0' + d17);
        return nd > E + 1 ? nd + 1 : E + 1;
    }
    /* 0.000ddd */
    memcpy(p, "0.000000", 8);
    _mm_storeu_si128((__m128i *)(void *)(p + 1 - E), D);
    p[17 - E] = (char)('0' + d17);
    return 1 - E + nd;
}
#endif

#ifndef ISO_DTOA_SSE2
typedef void point16_fn(void); /* no fixed writer of its own: no point16 */
static inline void point16_sse2(void) {}
#endif

/* iso_dtoa_shortest without its NUL, returning the end, with the fixed
 * writer's point16 (a constant in each copy below, so it inlines). The
 * end, not the length, and no NUL in a list: 0.5 ns a number. */
static inline __attribute__((always_inline)) char *shortest(char *buf, double v, point16_fn *point16)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    char *p = buf;
    if (((bits >> 52) & 0x7ff) == 0x7ff) {
        const char *s = (bits & (C_MIN - 1)) ? "nan" : (bits >> 63) ? "-inf" : "inf";
        size_t n = strlen(s);
        memcpy(buf, s, n);
        return buf + n;
    }
    if (bits >> 63) *p++ = '-';
    unsigned long long f;
    int e, nd;
#ifndef ISO_DTOA_SSE2
    (void)point16;
#else
    int bq = (int)(bits >> 52) & 0x7ff;
    uint64_t t = bits & (C_MIN - 1);
    if (bq != 0 && t != 0) {
        uint64_t n;
        int e10, d = to_decimal_sc(bq - 1075, C_MIN | t, &n, &e10);
        int len = put_fixed_sc(p, n, d, e10, point16);
        if (len >= 0) return p + len;
        f = 10 * n + (uint64_t)d;
        e = e10;
        nd = trim(&f, &e);
    } else
#endif
        nd = digits_of(v, &f, &e, 0);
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
    return p;
}

/* shortest's text with its NUL; returns its length */
static inline __attribute__((always_inline)) int terminated(char *buf, char *end)
{
    *end = 0;
    return (int)(end - buf);
}

/* iso_dtoa_list's loop, for each copy */
static inline __attribute__((always_inline)) size_t list(char *buf, const double *v, size_t n, char sep,
                                                         point16_fn *point16)
{
    char *p = buf;
    for (size_t i = 0; i < n; i++) {
        p = shortest(p, v[i], point16);
        *p++ = sep;
    }
    return (size_t)(p - buf);
}

#ifdef ISO_DTOA_SSE2
/* The SSSE3 copy (Intel since Core 2, 2006; AMD since Bobcat and
 * Bulldozer, 2011): the point
 * goes in with one byte shuffle, from a table of the 8 shuffles. 13.6 ->
 * 12.6 ns a number of a sweep's CSV (docs/output.md). Chosen per call
 * from the CPU's feature word (libgcc's __builtin_cpu_supports, set up
 * before main): a load and a predicted branch. */
#define X 0x80
static const unsigned char point_shuffle[8][16] = {
    {X, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14},  {0, X, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14},
    {0, 1, X, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14},  {0, 1, 2, X, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14},
    {0, 1, 2, 3, X, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14},  {0, 1, 2, 3, 4, X, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14},
    {0, 1, 2, 3, 4, 5, X, 6, 7, 8, 9, 10, 11, 12, 13, 14},  {0, 1, 2, 3, 4, 5, 6, X, 7, 8, 9, 10, 11, 12, 13, 14}};
#undef X
/* (function attributes, not a target pragma: clang ignores the pragma) */
#define ISO_SSSE3 __attribute__((target("ssse3")))
static inline __attribute__((always_inline)) ISO_SSSE3 void point16_ssse3(char *p, __m128i D, int j)
{
    __m128i sh = _mm_loadu_si128((const __m128i *)(const void *)point_shuffle[j]);
    /* the zeroed byte (index 0x80) becomes the point */
    __m128i dot = _mm_and_si128(_mm_cmplt_epi8(sh, _mm_setzero_si128()), _mm_set1_epi8('.'));
    _mm_storeu_si128((__m128i *)(void *)p, _mm_or_si128(_mm_shuffle_epi8(D, sh), dot));
    p[16] = (char)(_mm_extract_epi16(D, 7) >> 8);
}

ISO_SSSE3 static int shortest_ssse3(char *buf, double v) { return terminated(buf, shortest(buf, v, point16_ssse3)); }

ISO_SSSE3 static size_t list_ssse3(char *buf, const double *v, size_t n, char sep)
{
    return list(buf, v, n, sep, point16_ssse3);
}
#undef ISO_SSSE3
#endif

int iso_dtoa_shortest_baseline(char *buf, double v) { return terminated(buf, shortest(buf, v, point16_sse2)); }

int iso_dtoa_shortest(char *buf, double v)
{
#ifdef ISO_DTOA_SSE2
    if (__builtin_cpu_supports("ssse3")) return shortest_ssse3(buf, v);
#endif
    return terminated(buf, shortest(buf, v, point16_sse2));
}

/* The loop inside, so that the writer inlines into it and the CPU is asked
 * once: ~1 ns a number less than a call a number (docs/output.md). */
size_t iso_dtoa_list(char *buf, const double *v, size_t n, char sep)
{
#ifdef ISO_DTOA_SSE2
    if (__builtin_cpu_supports("ssse3")) return list_ssse3(buf, v, n, sep);
#endif
    return list(buf, v, n, sep, point16_sse2);
}
