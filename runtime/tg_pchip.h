/* Monotone piecewise cubic Hermite interpolation (PCHIP; Fritsch and Carlson,
 * SIAM J. Numer. Anal. 17(2), 1980), for the warm start of the optimal-
 * control problem: the geometric trajectory's states and controls, given at
 * its points' times, are carried onto the LGL node times (docs/ocp.md).
 *
 * Slopes as SciPy's PchipInterpolator computes them (Fritsch and Butland,
 * SIAM J. Sci. Stat. Comput. 5(2), 1984): at an interior knot, 0 where the
 * neighbouring secants differ in sign or one is 0, else their weighted
 * harmonic mean; at an end, the one-sided three-point formula, set to 0 if
 * its sign differs from the end secant's and limited to 3 times that secant
 * if the first two secants differ in sign. On data that is monotone between
 * knots the interpolant is monotone too, and it never overshoots a flat
 * segment. Two knots give the straight line.
 *
 * Caller-owned arrays, no dynamic memory, loops bounded by n, only + - * /
 * and comparisons. C99. */
#ifndef TG_PCHIP_H
#define TG_PCHIP_H

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TG_PCHIP_OK = 0,
  TG_PCHIP_TOO_FEW = 1,        /* n < 2 */
  TG_PCHIP_NOT_INCREASING = 2, /* x[k + 1] <= x[k] for some k */
  TG_PCHIP_NONFINITE = 3       /* a NaN or Inf in x, y, d or t, or a slope that overflows */
};

/* The slopes d[0..n-1] at the knots (x[k], y[k]), x strictly increasing.
 * Returns TG_PCHIP_OK, or the status of the first problem found; then d is
 * left as it was if the input was refused before any slope was computed
 * (n < 2, bad x or y) and zero-filled if a slope overflowed. */
int tg_pchip_slopes(int n, const double *x, const double *y, double *d);

/* The interpolant through (x[k], y[k]) with slopes d[k] (from
 * tg_pchip_slopes) at t: *value, and, if slope is not NULL, its derivative
 * *slope. t outside [x[0], x[n-1]] is clamped to the nearer end (no
 * extrapolation: the end value and slope 0 beyond the ends; at x[0] and
 * x[n-1] themselves the one-sided slope d). At every knot the value is y[k]
 * exactly. Returns TG_PCHIP_OK or a
 * status as above; on failure nothing is written. */
int tg_pchip_eval(int n, const double *x, const double *y, const double *d, double t, double *value,
                  double *slope);

#ifdef __cplusplus
}
#endif

#endif
