/* The runtime's elementary functions, the same bits on every IEEE 754 target.
 *
 * The C library's exp, log, sin, cos and atan2 are not correctly rounded and
 * differ between libms (glibc and newlib disagree in the last bit on about
 * one argument in ten), so a trajectory solved on the host and on the flight
 * computer drifted apart (7e-5 for ascent_n30). These are the runtime's own:
 * written with + - * / and the bits of a double only, evaluated in a fixed
 * order with fixed loop counts, so any C99 compiler that keeps IEEE binary64
 * semantics (no -ffast-math, no contraction into fused multiply-adds: the
 * build uses -ffp-contract=off) gives the same result everywhere.
 *
 * Accuracy (tests/test_runtime_math.cpp, against glibc over 2e5 arguments
 * per range): within 2 ulp. Sameness (tests/math_bits/compare_builds.sh):
 * gcc -O0 and -O2, gcc and clang for an FMA CPU give the same bits. Special values follow C99 Annex F (NaN in,
 * NaN out; exp overflow +Inf, underflow +0; log(0) = -Inf, log(x < 0) = NaN;
 * atan2's signed zeros and infinities). tg_sin and tg_cos reduce their
 * argument with a three-part pi/2: accurate for |x| <= TG_TRIG_MAX_ARGUMENT
 * radians, NaN beyond (no angle of the runtime comes near it). */
#ifndef TG_MATH_H
#define TG_MATH_H

#ifdef __cplusplus
extern "C" {
#endif

#define TG_TRIG_MAX_ARGUMENT 1e6

double tg_exp(double x);
double tg_expm1(double x); /* exp(x) - 1, accurate near 0 */
double tg_log(double x);
double tg_sin(double x);
double tg_cos(double x);
double tg_atan2(double y, double x);
/* An angle difference wrapped to (-pi, pi], so a turn through +-pi is short. */
double tg_wrap_angle(double angle);

#ifdef __cplusplus
}
#endif

#endif
