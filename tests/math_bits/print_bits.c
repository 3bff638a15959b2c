/* Prints the bit patterns of tg_exp, tg_expm1, tg_log, tg_sin, tg_cos and
 * tg_atan2 over a fixed set of arguments, one line each, for
 * tests/math_bits/compare_builds.sh: builds by other compilers, optimisation
 * levels and target features must print the same text. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "tg_math.h"

static uint64_t bits(double x) {
  uint64_t b;
  memcpy(&b, &x, sizeof b);
  return b;
}

/* xorshift64: the same arguments in every build */
static uint64_t state = 0x9e3779b97f4a7c15u;
static double uniform(double lo, double hi) {
  state ^= state << 13;
  state ^= state >> 7;
  state ^= state << 17;
  return lo + (hi - lo) * ((double)(state >> 11) / 9007199254740992.0);
}

int main(void) {
  int i;
  for (i = 0; i < 20000; ++i) {
    const double e = uniform(-700.0, 700.0), m = uniform(-40.0, 40.0), l = uniform(-300.0, 300.0);
    const double a = uniform(-100.0, 100.0), y = uniform(-5.0, 5.0), x = uniform(-5.0, 5.0);
    double lx = uniform(0.0, 1.0);
    lx = lx * lx * lx * 1e3 + 1e-300 * (double)(i + 1) + (l > 0.0 ? l : -l);
    printf("%016llx %016llx %016llx %016llx %016llx %016llx\n", (unsigned long long)bits(tg_exp(e)),
           (unsigned long long)bits(tg_expm1(m / 50.0)), (unsigned long long)bits(tg_log(lx)),
           (unsigned long long)bits(tg_sin(a)), (unsigned long long)bits(tg_cos(a)),
           (unsigned long long)bits(tg_atan2(y, x)));
  }
  return 0;
}
