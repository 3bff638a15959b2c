/* The runtime's elementary functions (tg_math.h).
 *
 * Each reduces its argument exactly or nearly so (Cody-Waite constants whose
 * products with the reduction integer are exact) to a small interval and sums
 * a Taylor series there, truncated where its remainder is below 1e-17 of the
 * result; every constant is a hexadecimal literal, so no decimal conversion
 * can differ between compilers. */
#include "tg_math.h"

#include "tg_finite.h" /* refuses -ffast-math, like the rest of the runtime */

#include <stdint.h>
#include <string.h>

/* No fused multiply-adds (see tg_math.h); GCC has no such pragma and takes
 * -ffp-contract=off (trajgen_add_solver sets it; -std=c99 implies it). */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static double from_bits(uint64_t bits) {
  double x;
  memcpy(&x, &bits, sizeof x);
  return x;
}

static uint64_t to_bits(double x) {
  uint64_t bits;
  memcpy(&bits, &x, sizeof bits);
  return bits;
}

#define POSITIVE_INFINITY from_bits(0x7ff0000000000000u)
#define QUIET_NAN from_bits(0x7ff8000000000000u)

/* Powers of two in decimal where they are compared (cppcheck misreads
 * hexadecimal floating literals in comparisons); each is exact. */
#define TWO_POW_M54 5.5511151231257827021181583404541015625e-17
#define TWO_POW_M26 1.490116119384765625e-8
#define TWO_POW_52 4503599627370496.0

/* Nearest integer of v, |v| < 2^31 (ties away from zero). */
static int32_t round_to_int(double v) { return (int32_t)(v < 0.0 ? v - 0.5 : v + 0.5); }

/* ln 2 = LN2_HI + LN2_LO, LN2_HI with 32 significant bits: k * LN2_HI is
 * exact for |k| < 2^21. */
#define LN2_HI 0x1.62e42fee00000p-1
#define LN2_LO 0x1.a39ef35793c76p-33
#define INV_LN2 0x1.71547652b82fep+0
#define HALF_LN2 0x1.62e42fefa39efp-2
/* exp(x) overflows above this, is below half the smallest subnormal under
 * the other. */
#define EXP_OVERFLOW 0x1.62e42fefa39efp+9
#define EXP_UNDERFLOW -0x1.74910d52d3052p+9

/* e^r - 1 for |r| <= ln2/2 (+ rounding): Taylor to r^14, remainder
 * r^15/15! < 3e-19 of r. */
static double expm1_series(double r) {
  double p = 0x1.93974a8c07c9dp-37;      /* 1/14! */
  p = 0x1.6124613a86d09p-33 + r * p;     /* 1/13! */
  p = 0x1.1eed8eff8d898p-29 + r * p;     /* 1/12! */
  p = 0x1.ae64567f544e4p-26 + r * p;     /* 1/11! */
  p = 0x1.27e4fb7789f5cp-22 + r * p;     /* 1/10! */
  p = 0x1.71de3a556c734p-19 + r * p;     /* 1/9! */
  p = 0x1.a01a01a01a01ap-16 + r * p;     /* 1/8! */
  p = 0x1.a01a01a01a01ap-13 + r * p;     /* 1/7! */
  p = 0x1.6c16c16c16c17p-10 + r * p;     /* 1/6! */
  p = 0x1.1111111111111p-7 + r * p;      /* 1/5! */
  p = 0x1.5555555555555p-5 + r * p;      /* 1/4! */
  p = 0x1.5555555555555p-3 + r * p;      /* 1/3! */
  p = 0.5 + r * p;
  return r + (r * r) * p;
}

/* y * 2^k for y in [0.7, 1.5] and k in [-1076, 1025], one rounding. */
static double scale_by_power_of_two(double y, int32_t k) {
  if (k > 1000) {
    y *= 0x1p1000;
    k -= 1000;
  } else if (k < -1000) {
    y *= 0x1p-1000;
    k += 1000;
  }
  return y * from_bits((uint64_t)(k + 1023) << 52);
}

double tg_exp(double x) {
  int32_t k;
  double fk, r;
  if (tg_is_nan(x)) return x + x;
  if (x > EXP_OVERFLOW) return POSITIVE_INFINITY;
  if (x < EXP_UNDERFLOW) return 0.0;
  /* x = k ln2 + r, |r| <= ln2/2: exp(x) = 2^k (1 + expm1(r)) */
  k = round_to_int(x * INV_LN2);
  fk = (double)k;
  r = (x - fk * LN2_HI) - fk * LN2_LO;
  return scale_by_power_of_two(1.0 + expm1_series(r), k);
}

double tg_expm1(double x) {
  int32_t k;
  double fk, r, p, two_k;
  if (tg_is_nan(x)) return x + x;
  if (x > -TWO_POW_M54 && x < TWO_POW_M54) return x; /* x + x^2/2 rounds to x; keeps -0 */
  if (x > -HALF_LN2 && x < HALF_LN2) return expm1_series(x);
  if (x < -40.0) return -1.0; /* e^-40 < 2^-57 */
  if (x > 40.0) return tg_exp(x) - 1.0; /* the 1 is below half an ulp */
  /* e^x - 1 = 2^k (1 + p) - 1 = (2^k - 1) + 2^k p, with 2^k - 1 and 2^k p
   * exact for |k| <= 58: one rounding in the sum */
  k = round_to_int(x * INV_LN2);
  fk = (double)k;
  r = (x - fk * LN2_HI) - fk * LN2_LO;
  p = expm1_series(r);
  two_k = from_bits((uint64_t)(k + 1023) << 52);
  return (two_k - 1.0) + two_k * p;
}

double tg_log(double x) {
  int32_t e = 0;
  uint64_t bits;
  double m, f, s, z, p;
  if (tg_is_nan(x)) return x + x;
  if (x < 0.0) return QUIET_NAN;
  if (x == 0.0) return -POSITIVE_INFINITY;
  if (!tg_is_finite(x)) return x;
  if (x < 0x1p-1022) { /* subnormal: make it normal */
    x *= 0x1p54;
    e = -54;
  }
  /* x = 2^e m, m in [sqrt(2)/2, sqrt(2)) */
  bits = to_bits(x);
  e += (int32_t)((bits >> 52) & 0x7ffu) - 1023;
  m = from_bits((bits & 0xfffffffffffffu) | 0x3ff0000000000000u);
  if (m > 0x1.6a09e667f3bcdp+0) {
    m *= 0.5;
    ++e;
  }
  /* log m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716: the odd
   * series 2 (s + s^3/3 + ...) to s^25, remainder below 1e-19 of 2s */
  f = m - 1.0; /* exact */
  s = f / (2.0 + f);
  z = s * s;
  p = 0x1.47ae147ae147bp-4;       /* 2/25 */
  p = 0x1.642c8590b2164p-4 + z * p; /* 2/23 */
  p = 0x1.8618618618618p-4 + z * p; /* 2/21 */
  p = 0x1.af286bca1af28p-4 + z * p; /* 2/19 */
  p = 0x1.e1e1e1e1e1e1ep-4 + z * p; /* 2/17 */
  p = 0x1.1111111111111p-3 + z * p; /* 2/15 */
  p = 0x1.3b13b13b13b14p-3 + z * p; /* 2/13 */
  p = 0x1.745d1745d1746p-3 + z * p; /* 2/11 */
  p = 0x1.c71c71c71c71cp-3 + z * p; /* 2/9 */
  p = 0x1.2492492492492p-2 + z * p; /* 2/7 */
  p = 0x1.999999999999ap-2 + z * p; /* 2/5 */
  p = 0x1.5555555555555p-1 + z * p; /* 2/3 */
  {
    const double fe = (double)e;
    return fe * LN2_HI + ((2.0 * s + s * (z * p)) + fe * LN2_LO);
  }
}

/* pi/2 = PIO2_1 + PIO2_2 + PIO2_3, the first two with 33 significant bits:
 * k * PIO2_1 and k * PIO2_2 are exact for |k| < 2^20. */
#define PIO2_1 0x1.921fb544p+0
#define PIO2_2 0x1.0b4611a6p-34
#define PIO2_3 0x1.3198a2e037073p-69
#define TWO_OVER_PI 0x1.45f306dc9c883p-1

/* x = k pi/2 + r with |r| <= pi/4 (+ rounding); returns k. */
static int32_t reduce_quarter_turns(double x, double *r) {
  const int32_t k = round_to_int(x * TWO_OVER_PI);
  const double fk = (double)k;
  *r = ((x - fk * PIO2_1) - fk * PIO2_2) - fk * PIO2_3;
  return k;
}

/* sin r for |r| <= pi/4: Taylor to r^17, remainder r^19/19! < 1e-19 of r. */
static double sin_series(double r) {
  const double z = r * r;
  double p = 0x1.952c77030ad4ap-49;  /* 1/17! */
  p = -0x1.ae7f3e733b81fp-41 + z * p; /* -1/15! */
  p = 0x1.6124613a86d09p-33 + z * p;  /* 1/13! */
  p = -0x1.ae64567f544e4p-26 + z * p; /* -1/11! */
  p = 0x1.71de3a556c734p-19 + z * p;  /* 1/9! */
  p = -0x1.a01a01a01a01ap-13 + z * p; /* -1/7! */
  p = 0x1.1111111111111p-7 + z * p;   /* 1/5! */
  p = -0x1.5555555555555p-3 + z * p;  /* -1/3! */
  return r + (r * z) * p;
}

/* cos r for |r| <= pi/4: Taylor to r^18, remainder r^20/20! < 1e-20. */
static double cos_series(double r) {
  const double z = r * r;
  double p = -0x1.6827863b97d97p-53; /* -1/18! */
  p = 0x1.ae7f3e733b81fp-45 + z * p;  /* 1/16! */
  p = -0x1.93974a8c07c9dp-37 + z * p; /* -1/14! */
  p = 0x1.1eed8eff8d898p-29 + z * p;  /* 1/12! */
  p = -0x1.27e4fb7789f5cp-22 + z * p; /* -1/10! */
  p = 0x1.a01a01a01a01ap-16 + z * p;  /* 1/8! */
  p = -0x1.6c16c16c16c17p-10 + z * p; /* -1/6! */
  p = 0x1.5555555555555p-5 + z * p;   /* 1/4! */
  return 1.0 - (0.5 * z - (z * z) * p);
}

static int trig_argument_usable(double x) {
  return x >= -TG_TRIG_MAX_ARGUMENT && x <= TG_TRIG_MAX_ARGUMENT; /* false for NaN */
}

double tg_sin(double x) {
  double r;
  int32_t k;
  if (!trig_argument_usable(x)) return tg_is_nan(x) ? x + x : QUIET_NAN;
  if (x > -TWO_POW_M26 && x < TWO_POW_M26) return x; /* x - x^3/6 rounds to x; keeps -0 */
  k = reduce_quarter_turns(x, &r);
  switch (k & 3) {
    case 0: return sin_series(r);
    case 1: return cos_series(r);
    case 2: return -sin_series(r);
    default: return -cos_series(r);
  }
}

double tg_cos(double x) {
  double r;
  int32_t k;
  if (!trig_argument_usable(x)) return tg_is_nan(x) ? x + x : QUIET_NAN;
  k = reduce_quarter_turns(x, &r);
  switch (k & 3) {
    case 0: return cos_series(r);
    case 1: return -sin_series(r);
    case 2: return -cos_series(r);
    default: return sin_series(r);
  }
}

#define PIO4_HI 0x1.921fb54442d18p-1
#define PIO4_LO 0x1.1a62633145c07p-55
#define PIO2_HI 0x1.921fb54442d18p+0
#define PIO2_LO 0x1.1a62633145c07p-54
#define PI_HI 0x1.921fb54442d18p+1
#define PI_LO 0x1.1a62633145c07p-53

/* atan t for t in [0, 1]: atan t = atan c + atan u, u = (t - c) / (1 + c t)
 * with c the nearest of 0, 1/4, 1/2, 3/4, 1 (t - c exact), |u| <= 1/8;
 * atan u by its Taylor series to u^19, remainder below 1e-19 of u. */
static double atan_unit(double t) {
  double base_hi, base_lo, u, z, p;
  if (t < 0.125) {
    base_hi = 0.0;
    base_lo = 0.0;
    u = t;
  } else if (t < 0.375) {
    base_hi = 0x1.f5b75f92c80ddp-3; /* atan(1/4) */
    base_lo = 0x1.8ab6e3cf7afbdp-57;
    u = (t - 0.25) / (1.0 + 0.25 * t);
  } else if (t < 0.625) {
    base_hi = 0x1.dac670561bb4fp-2; /* atan(1/2) */
    base_lo = 0x1.a2b7f222f65e2p-56;
    u = (t - 0.5) / (1.0 + 0.5 * t);
  } else if (t < 0.875) {
    base_hi = 0x1.4978fa3269ee1p-1; /* atan(3/4) */
    base_lo = 0x1.2419a87f2a458p-56;
    u = (t - 0.75) / (1.0 + 0.75 * t);
  } else {
    base_hi = PIO4_HI;
    base_lo = PIO4_LO;
    u = (t - 1.0) / (t + 1.0);
  }
  z = u * u;
  p = 0x1.af286bca1af28p-5;          /* 1/19 */
  p = -0x1.e1e1e1e1e1e1ep-5 + z * p; /* -1/17 */
  p = 0x1.1111111111111p-4 + z * p;  /* 1/15 */
  p = -0x1.3b13b13b13b14p-4 + z * p; /* -1/13 */
  p = 0x1.745d1745d1746p-4 + z * p;  /* 1/11 */
  p = -0x1.c71c71c71c71cp-4 + z * p; /* -1/9 */
  p = 0x1.2492492492492p-3 + z * p;  /* 1/7 */
  p = -0x1.999999999999ap-3 + z * p; /* -1/5 */
  p = 0x1.5555555555555p-2 + z * p;  /* 1/3 */
  return base_hi + (u + (base_lo - (u * z) * p));
}

double tg_atan2(double y, double x) {
  const uint64_t sign = (uint64_t)1 << 63;
  const int y_negative = (to_bits(y) & sign) != 0, x_negative = (to_bits(x) & sign) != 0;
  const double ay = from_bits(to_bits(y) & ~sign), ax = from_bits(to_bits(x) & ~sign);
  double a;
  if (tg_is_nan(x) || tg_is_nan(y)) return x + y;
  if (ay == 0.0) {
    a = x_negative ? PI_HI : 0.0; /* atan2(+-0, -0) = +-pi, atan2(+-0, +0) = +-0 */
  } else if (!tg_is_finite(ay)) {
    a = !tg_is_finite(ax) ? (x_negative ? 3.0 * PIO4_HI : PIO4_HI) : PIO2_HI;
  } else if (!tg_is_finite(ax)) {
    a = x_negative ? PI_HI : 0.0;
  } else {
    if (ay <= ax) {
      a = atan_unit(ay / ax);
    } else {
      a = PIO2_HI - (atan_unit(ax / ay) - PIO2_LO);
    }
    if (x_negative) a = PI_HI - (a - PI_LO);
  }
  return y_negative ? -a : a;
}

#define TWO_PI_VALUE (2.0 * 3.14159265358979323846)

double tg_wrap_angle(double angle) {
  const double pi = 3.14159265358979323846;
  if (!(angle > -3.0 * pi && angle < 3.0 * pi)) {
    /* more than a turn out (differences of atan2 results never are):
     * subtract the nearest whole number of turns first */
    const double turns = angle / TWO_PI_VALUE;
    if (!(turns > -TWO_POW_52 && turns < TWO_POW_52)) return QUIET_NAN;
    angle -= TWO_PI_VALUE * (double)(int64_t)(turns < 0.0 ? turns - 0.5 : turns + 0.5);
  }
  if (angle > pi) angle -= TWO_PI_VALUE;
  if (angle <= -pi) angle += TWO_PI_VALUE;
  return angle;
}
