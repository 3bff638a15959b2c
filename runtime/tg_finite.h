/* Finiteness and violation helpers that no compiler flag can turn off.
 *
 * The "feasible" status rests on comparisons such as worst <= 1e-6; a NaN
 * fails every comparison, so a helper like max(a, b) = a > b ? a : b passes a
 * NaN on in one argument order and drops it in the other. Every violation
 * measure of the runtime therefore goes through tg_worse(), which turns a
 * non-finite value into TG_NONFINITE_VIOLATION instead of dropping it.
 *
 * Finiteness is read from the bit pattern (exponent field all ones = Inf or
 * NaN): -ffinite-math-only lets the compiler assume `x - x == 0` and
 * `x != x` away, but not a test on the bits. The runtime also refuses to
 * compile under -ffast-math / -ffinite-math-only, because libm calls and the
 * emitted solver's arithmetic may then produce values the checks never see.
 * C99; memcpy is the only library call. */
#ifndef TG_FINITE_H
#define TG_FINITE_H

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "trajgen runtime: -ffast-math / -ffinite-math-only removes the NaN and Inf checks that gate the feasible status; build without them"
#endif

#include <stdint.h>
#include <string.h>

/* A violation that stands for "not a number / overflowed": finite, so sums
 * and differences of merits stay well defined, and far above any real one. */
#define TG_NONFINITE_VIOLATION 1e20

/* 1 when x is neither Inf nor NaN (IEEE 754 binary64). */
static inline int tg_is_finite(double x) {
  uint64_t bits;
  memcpy(&bits, &x, sizeof bits);
  return ((bits >> 52) & 0x7ffu) != 0x7ffu;
}

/* 1 when x is a NaN (exponent all ones, mantissa not zero). */
static inline int tg_is_nan(double x) {
  uint64_t bits;
  memcpy(&bits, &x, sizeof bits);
  return ((bits >> 52) & 0x7ffu) == 0x7ffu && (bits & 0xfffffffffffffu) != 0u;
}

/* A violation measure made safe: non-finite -> TG_NONFINITE_VIOLATION. */
static inline double tg_violation(double v) { return tg_is_finite(v) ? v : TG_NONFINITE_VIOLATION; }

/* The larger of two violation measures; a non-finite one is never dropped. */
static inline double tg_worse(double a, double b) {
  a = tg_violation(a);
  b = tg_violation(b);
  return a > b ? a : b;
}

#endif
