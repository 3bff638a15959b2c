/* The runtime's elementary functions (tg_math.h).
 *
 * Each reduces its argument exactly or nearly so (Cody-Waite constants whose
 * products with the reduction integer are exact; for exp and log also a table
 * of 2^(j/32) and of log(j/128), each value as a pair of doubles) to a small
 * interval and sums a Taylor series there, truncated where its remainder is
 * below 1e-17 of the result; every constant is a hexadecimal literal or an
 * exactly representable decimal, so no decimal conversion can differ between
 * compilers. */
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

/* 2^(j/32) = EXP2_TABLE[j][0] + EXP2_TABLE[j][1], j = 0..31 */
static const double EXP2_TABLE[32][2] = {
    {0x1.0000000000000p+0, 0.0},
    {0x1.059b0d3158574p+0, 0x1.d73e2a475b465p-55},
    {0x1.0b5586cf9890fp+0, 0x1.8a62e4adc610bp-54},
    {0x1.11301d0125b51p+0, -0x1.6c51039449b3ap-54},
    {0x1.172b83c7d517bp+0, -0x1.19041b9d78a76p-55},
    {0x1.1d4873168b9aap+0, 0x1.e016e00a2643cp-54},
    {0x1.2387a6e756238p+0, 0x1.9b07eb6c70573p-54},
    {0x1.29e9df51fdee1p+0, 0x1.612e8afad1255p-55},
    {0x1.306fe0a31b715p+0, 0x1.6f46ad23182e4p-55},
    {0x1.371a7373aa9cbp+0, -0x1.63aeabf42eae2p-54},
    {0x1.3dea64c123422p+0, 0x1.ada0911f09ebcp-55},
    {0x1.44e086061892dp+0, 0x1.89b7a04ef80d0p-59},
    {0x1.4bfdad5362a27p+0, 0x1.d4397afec42e2p-56},
    {0x1.5342b569d4f82p+0, -0x1.07abe1db13cadp-55},
    {0x1.5ab07dd485429p+0, 0x1.6324c054647adp-54},
    {0x1.6247eb03a5585p+0, -0x1.383c17e40b497p-54},
    {0x1.6a09e667f3bcdp+0, -0x1.bdd3413b26456p-54},
    {0x1.71f75e8ec5f74p+0, -0x1.16e4786887a99p-55},
    {0x1.7a11473eb0187p+0, -0x1.41577ee04992fp-55},
    {0x1.82589994cce13p+0, -0x1.d4c1dd41532d8p-54},
    {0x1.8ace5422aa0dbp+0, 0x1.6e9f156864b27p-54},
    {0x1.93737b0cdc5e5p+0, -0x1.75fc781b57ebcp-57},
    {0x1.9c49182a3f090p+0, 0x1.c7c46b071f2bep-56},
    {0x1.a5503b23e255dp+0, -0x1.d2f6edb8d41e1p-54},
    {0x1.ae89f995ad3adp+0, 0x1.7a1cd345dcc81p-54},
    {0x1.b7f76f2fb5e47p+0, -0x1.5584f7e54ac3bp-56},
    {0x1.c199bdd85529cp+0, 0x1.11065895048ddp-55},
    {0x1.cb720dcef9069p+0, 0x1.503cbd1e949dbp-56},
    {0x1.d5818dcfba487p+0, 0x1.2ed02d75b3707p-55},
    {0x1.dfc97337b9b5fp+0, -0x1.1a5cd4f184b5cp-54},
    {0x1.ea4afa2a490dap+0, -0x1.e9c23179c2893p-54},
    {0x1.f50765b6e4540p+0, 0x1.9d3e12dd8a18bp-54},
};
/* log(j/128) = LOG_TABLE[j - 90][0] + LOG_TABLE[j - 90][1], j = 90..182 */
static const double LOG_TABLE[93][2] = {
    {-0x1.68ac83e9c6a14p-2, -0x1.a64eadd740178p-58}, /* 90 */
    {-0x1.5d5bddf595f30p-2, 0x1.6541148cbb8a2p-56}, /* 91 */
    {-0x1.522ae0738a3d8p-2, 0x1.8f7e9b38a6979p-57}, /* 92 */
    {-0x1.4718dc271c41bp-2, -0x1.8fb4c14c56eefp-60}, /* 93 */
    {-0x1.3c25277333184p-2, 0x1.2ad27e50a8ec6p-56}, /* 94 */
    {-0x1.314f1e1d35ce4p-2, 0x1.3d69909e5c3dcp-56}, /* 95 */
    {-0x1.269621134db92p-2, -0x1.e0efadd9db02bp-56}, /* 96 */
    {-0x1.1bf99635a6b95p-2, 0x1.12aeb84249223p-57}, /* 97 */
    {-0x1.1178e8227e47cp-2, 0x1.0e63a5f01c691p-57}, /* 98 */
    {-0x1.07138604d5862p-2, -0x1.cdb16ed4e9138p-56}, /* 99 */
    {-0x1.f991c6cb3b379p-3, -0x1.f665066f980a2p-57}, /* 100 */
    {-0x1.e530effe71012p-3, -0x1.2276041f43042p-59}, /* 101 */
    {-0x1.d1037f2655e7bp-3, -0x1.60629242471a2p-57}, /* 102 */
    {-0x1.bd087383bd8adp-3, -0x1.dd355f6a516d7p-60}, /* 103 */
    {-0x1.a93ed3c8ad9e3p-3, -0x1.bcafa9de97203p-57}, /* 104 */
    {-0x1.95a5adcf7017fp-3, -0x1.142c507fb7a3dp-58}, /* 105 */
    {-0x1.823c16551a3c2p-3, 0x1.1232ce70be781p-57}, /* 106 */
    {-0x1.6f0128b756abcp-3, 0x1.8de59c21e166cp-57}, /* 107 */
    {-0x1.5bf406b543db2p-3, 0x1.1f5b44c0df7e7p-61}, /* 108 */
    {-0x1.4913d8333b561p-3, 0x1.0d5604930f135p-58}, /* 109 */
    {-0x1.365fcb0159016p-3, -0x1.7d411a5b944adp-58}, /* 110 */
    {-0x1.23d712a49c202p-3, 0x1.6e38161051d69p-57}, /* 111 */
    {-0x1.1178e8227e47cp-3, 0x1.0e63a5f01c691p-58}, /* 112 */
    {-0x1.fe89139dbd566p-4, 0x1.ac9f4215f9393p-58}, /* 113 */
    {-0x1.da727638446a2p-4, -0x1.401fa71733019p-58}, /* 114 */
    {-0x1.b6ac88dad5b1cp-4, 0x1.0057eed1ca59fp-59}, /* 115 */
    {-0x1.9335e5d594989p-4, 0x1.478a85704ccb7p-58}, /* 116 */
    {-0x1.700d30aeac0e1p-4, 0x1.72566212cdd05p-61}, /* 117 */
    {-0x1.4d3115d207eacp-4, -0x1.769f42c7842ccp-58}, /* 118 */
    {-0x1.2aa04a44717a5p-4, 0x1.d15d38d2fa3f7p-58}, /* 119 */
    {-0x1.08598b59e3a07p-4, 0x1.dd7009902bf32p-58}, /* 120 */
    {-0x1.ccb73cdddb2ccp-5, 0x1.e48fb0500efd4p-59}, /* 121 */
    {-0x1.894aa149fb343p-5, -0x1.a8be97660a23dp-60}, /* 122 */
    {-0x1.466aed42de3eap-5, 0x1.cdd6f7f4a137ep-59}, /* 123 */
    {-0x1.0415d89e74444p-5, -0x1.c05cf1d753622p-59}, /* 124 */
    {-0x1.8492528c8cabfp-6, 0x1.d192d0619fa67p-60}, /* 125 */
    {-0x1.0205658935847p-6, -0x1.27c8e8416e71fp-60}, /* 126 */
    {-0x1.010157588de71p-7, -0x1.46662d417ced0p-62}, /* 127 */
    {0.0, 0.0}, /* 128 */
    {0x1.fe02a6b106789p-8, -0x1.e44b7e3711ebfp-67}, /* 129 */
    {0x1.fc0a8b0fc03e4p-7, -0x1.83092c59642a1p-62}, /* 130 */
    {0x1.7b91b07d5b11bp-6, -0x1.5b602ace3a510p-60}, /* 131 */
    {0x1.f829b0e783300p-6, 0x1.33e3f04f1ef23p-60}, /* 132 */
    {0x1.39e87b9febd60p-5, -0x1.5bfa937f551bbp-59}, /* 133 */
    {0x1.77458f632dcfcp-5, 0x1.18d3ca87b9296p-59}, /* 134 */
    {0x1.b42dd711971bfp-5, -0x1.eb9759c130499p-60}, /* 135 */
    {0x1.f0a30c01162a6p-5, 0x1.85f325c5bbacdp-59}, /* 136 */
    {0x1.16536eea37ae1p-4, -0x1.79da3e8c22cdap-60}, /* 137 */
    {0x1.341d7961bd1d1p-4, -0x1.b599f227becbbp-58}, /* 138 */
    {0x1.51b073f06183fp-4, 0x1.a49e39a1a8be4p-58}, /* 139 */
    {0x1.6f0d28ae56b4cp-4, -0x1.906d99184b992p-58}, /* 140 */
    {0x1.8c345d6319b21p-4, -0x1.4a697ab3424a9p-61}, /* 141 */
    {0x1.a926d3a4ad563p-4, 0x1.942f48aa70ea9p-58}, /* 142 */
    {0x1.c5e548f5bc743p-4, 0x1.5d617ef8161b1p-60}, /* 143 */
    {0x1.e27076e2af2e6p-4, -0x1.61578001e0162p-60}, /* 144 */
    {0x1.fec9131dbeabbp-4, -0x1.5746b9981b36cp-58}, /* 145 */
    {0x1.0d77e7cd08e59p-3, 0x1.9a5dc5e9030acp-57}, /* 146 */
    {0x1.1b72ad52f67a0p-3, 0x1.483023472cd74p-58}, /* 147 */
    {0x1.29552f81ff523p-3, 0x1.301771c407dbfp-57}, /* 148 */
    {0x1.371fc201e8f74p-3, 0x1.de6cb62af18a0p-58}, /* 149 */
    {0x1.44d2b6ccb7d1ep-3, 0x1.9f4f6543e1f88p-57}, /* 150 */
    {0x1.526e5e3a1b438p-3, -0x1.746ff8a470d3ap-57}, /* 151 */
    {0x1.5ff3070a793d4p-3, -0x1.bc60efafc6f6ep-58}, /* 152 */
    {0x1.6d60fe719d21dp-3, -0x1.caae268ecd179p-57}, /* 153 */
    {0x1.7ab890210d909p-3, 0x1.be36b2d6a0608p-59}, /* 154 */
    {0x1.87fa06520c911p-3, -0x1.bf7fdbfa08d9ap-57}, /* 155 */
    {0x1.9525a9cf456b4p-3, 0x1.d904c1d4e2e26p-57}, /* 156 */
    {0x1.a23bc1fe2b563p-3, 0x1.93711b07a998cp-59}, /* 157 */
    {0x1.af3c94e80bff3p-3, -0x1.398cff3641985p-58}, /* 158 */
    {0x1.bc286742d8cd6p-3, 0x1.4fce744870f55p-58}, /* 159 */
    {0x1.c8ff7c79a9a22p-3, -0x1.4f689f8434012p-57}, /* 160 */
    {0x1.d5c216b4fbb91p-3, 0x1.6e443597e4d40p-57}, /* 161 */
    {0x1.e27076e2af2e6p-3, -0x1.61578001e0162p-59}, /* 162 */
    {0x1.ef0adcbdc5936p-3, 0x1.48637950dc20dp-57}, /* 163 */
    {0x1.fb9186d5e3e2bp-3, -0x1.caaae64f21acbp-57}, /* 164 */
    {0x1.0402594b4d041p-2, -0x1.28ec217a5022dp-57}, /* 165 */
    {0x1.0a324e27390e3p-2, 0x1.7dcfde8061c03p-56}, /* 166 */
    {0x1.1058bf9ae4ad5p-2, 0x1.89fa0ab4cb31dp-58}, /* 167 */
    {0x1.1675cababa60ep-2, 0x1.ce63eab883717p-61}, /* 168 */
    {0x1.1c898c16999fbp-2, -0x1.0e5c62aff1c44p-60}, /* 169 */
    {0x1.22941fbcf7966p-2, -0x1.76f5eb09628afp-56}, /* 170 */
    {0x1.2895a13de86a3p-2, 0x1.7ad24c13f040ep-56}, /* 171 */
    {0x1.2e8e2bae11d31p-2, -0x1.8f4cdb95ebdf9p-56}, /* 172 */
    {0x1.347dd9a987d55p-2, -0x1.4dd4c580919f8p-57}, /* 173 */
    {0x1.3a64c556945eap-2, -0x1.c68651945f97cp-57}, /* 174 */
    {0x1.404308686a7e4p-2, -0x1.0bcfb6082ce6dp-56}, /* 175 */
    {0x1.4618bc21c5ec2p-2, 0x1.f42decdeccf1dp-56}, /* 176 */
    {0x1.4be5f957778a1p-2, -0x1.259b35b04813dp-57}, /* 177 */
    {0x1.51aad872df82dp-2, 0x1.3927ac19f55e3p-59}, /* 178 */
    {0x1.5767717455a6cp-2, 0x1.526adb283660cp-56}, /* 179 */
    {0x1.5d1bdbf5809cap-2, 0x1.4236383dc7fe1p-56}, /* 180 */
    {0x1.62c82f2b9c795p-2, 0x1.7b7af915300e5p-57}, /* 181 */
    {0x1.686c81e9b14afp-2, -0x1.ddea0f7f58e3dp-57}, /* 182 */
};

/* e^r - 1 for |r| <= ln2/64 (+ rounding): Taylor to r^6, remainder
 * r^7/7! < 4e-18. */
static double expm1_small(double r) {
  double p = 0x1.6c16c16c16c17p-10;  /* 1/6! */
  p = 0x1.1111111111111p-7 + r * p;  /* 1/5! */
  p = 0x1.5555555555555p-5 + r * p;  /* 1/4! */
  p = 0x1.5555555555555p-3 + r * p;  /* 1/3! */
  p = 0.5 + r * p;
  return r + (r * r) * p;
}

/* e^r - 1 for |r| <= ln2/2: Taylor to r^14, remainder r^15/15! < 3e-19 of
 * r (tg_expm1 near 0, where the table's split would lose bits). */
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

/* 2^k for k in [-1022, 1023]. */
static double power_of_two(int32_t k) { return from_bits((uint64_t)(k + 1023) << 52); }

/* x = (32 k + j) ln2/32 + r, |r| <= ln2/64; returns 32 k + j. LN2_HI/32
 * times an integer below 2^16 in magnitude is exact. */
static int32_t reduce_by_32nd_ln2(double x, double *r) {
  const int32_t n = round_to_int(x * (32.0 * INV_LN2));
  const double fn = (double)n;
  *r = (x - fn * (LN2_HI / 32.0)) - fn * (LN2_LO / 32.0);
  return n;
}

double tg_exp(double x) {
  int32_t n, j, k;
  double r, t_hi, y;
  if (tg_is_nan(x)) return x + x;
  if (x > EXP_OVERFLOW) return POSITIVE_INFINITY;
  if (x < EXP_UNDERFLOW) return 0.0;
  /* exp(x) = 2^k 2^(j/32) e^r */
  n = reduce_by_32nd_ln2(x, &r);
  j = n & 31;
  k = (n - j) / 32; /* exact: floor(n / 32) */
  t_hi = EXP2_TABLE[j][0];
  y = t_hi + (t_hi * expm1_small(r) + EXP2_TABLE[j][1]); /* in [1, 2.03) */
  /* 2^k y in one rounding: scale in two steps where 2^k is not normal */
  if (k > 1000) return (y * 0x1p1000) * power_of_two(k - 1000);
  if (k < -1000) return (y * 0x1p-1000) * power_of_two(k + 1000);
  return y * power_of_two(k);
}

double tg_expm1(double x) {
  int32_t n, j, k;
  double r, t_hi, two_k;
  if (tg_is_nan(x)) return x + x;
  if (x > -TWO_POW_M54 && x < TWO_POW_M54) return x; /* x + x^2/2 rounds to x; keeps -0 */
  if (x > -HALF_LN2 && x < HALF_LN2) return expm1_series(x);
  if (x < -40.0) return -1.0;           /* e^-40 < 2^-57 */
  if (x > 40.0) return tg_exp(x) - 1.0; /* the 1 is below half an ulp */
  /* e^x - 1 = 2^k (T + T p) - 1 = (2^k T_hi - 1) + 2^k (T_lo + T_hi p):
   * 2^k T_hi - 1 is exact or rounded once, |k| <= 58 */
  n = reduce_by_32nd_ln2(x, &r);
  j = n & 31;
  k = (n - j) / 32;
  t_hi = EXP2_TABLE[j][0];
  two_k = power_of_two(k);
  return (two_k * t_hi - 1.0) + two_k * (EXP2_TABLE[j][1] + t_hi * expm1_small(r));
}

double tg_log(double x) {
  int32_t e = 0, j;
  uint64_t bits;
  double m, c, s, z, p;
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
  /* m = c (1 + d), c = j/128 the nearest: log m = log c + 2 atanh(s),
   * s = (m - c) / (m + c) (m - c exact), |s| <= 0.0028: the odd series to
   * s^7, remainder below 1e-20 of 2s */
  j = round_to_int(m * 128.0);
  c = (double)j * 0.0078125;
  s = (m - c) / (m + c);
  z = s * s;
  p = 0x1.2492492492492p-2;         /* 2/7 */
  p = 0x1.999999999999ap-2 + z * p; /* 2/5 */
  p = 0x1.5555555555555p-1 + z * p; /* 2/3 */
  {
    const double fe = (double)e;
    return (fe * LN2_HI + LOG_TABLE[j - 90][0]) + ((2.0 * s + s * (z * p)) + (LOG_TABLE[j - 90][1] + fe * LN2_LO));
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
