/* Private: the project's one double -> text writer (src/dtoa.c). Every
 * number isotune writes in CSV, JSON and the transient histories goes
 * through it: the shortest decimal that strtod reads back to the same
 * double (docs/output.md "Numbers"). */
#ifndef ISO_DTOA_H
#define ISO_DTOA_H

#include <stddef.h>

/* Bytes a buffer of iso_dtoa_shortest must hold: "-2.2250738585072014e-308"
 * is 24 characters and its NUL; 32 leaves room. */
#define ISO_DTOA_BUFSIZE 32

/* Write v to buf (ISO_DTOA_BUFSIZE bytes) as the shortest decimal that
 * reads back (strtod, round to nearest) to exactly v; among several of that
 * length, the one closest to v. The notation is printf's %.Pg with
 * P = max(15, digits): "0.1", "100", "1.5e-05", "1e+20", "-0"; for every
 * normal double whose shortest form has at most 15 digits this is exactly
 * what "%.15g" prints. "nan", "inf" and "-inf" for the non-finite values.
 * Returns the length (without the NUL, which is written). Never fails, never
 * allocates, thread-safe. */
int iso_dtoa_shortest(char *buf, double v);

/* v[0..n-1] as iso_dtoa_shortest writes them, each followed by the byte
 * sep, at buf, which must hold (n - 1) * (ISO_DTOA_BUFSIZE - 7) +
 * ISO_DTOA_BUFSIZE bytes (a number takes at most 24 characters and its
 * separator; the last one may write scratch bytes up to a whole buffer on).
 * Returns the bytes written; no NUL. The same text as n calls of
 * iso_dtoa_shortest, faster. Never fails, never allocates, thread-safe. */
size_t iso_dtoa_list(char *buf, const double *v, size_t n, char sep);

/* The shortest digits of v as an integer and an exponent: |v| reads back
 * from digits * 10^exp10 (digits has no trailing zero; 0 for +-0). v must
 * be finite. Returns the number of decimal digits of digits (1 for 0). */
int iso_dtoa_digits(double v, unsigned long long *digits, int *exp10);

/* The same digits by Schubfach alone, which iso_dtoa_digits uses only for
 * subnormals and powers of two (a faster path does the rest; src/dtoa.c). For
 * the tests: the two algorithms must agree on every double. */
int iso_dtoa_digits_schubfach(double v, unsigned long long *digits, int *exp10);

/* iso_dtoa_shortest as written without the SSSE3 copy that x86-64 CPUs
 * with SSSE3 get (src/dtoa.c): the same text. For the tests, so that both
 * copies are checked on any machine. */
int iso_dtoa_shortest_baseline(char *buf, double v);

#endif
