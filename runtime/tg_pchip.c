/* Monotone piecewise cubic Hermite interpolation (tg_pchip.h). */
#include "tg_pchip.h"

#include "tg_finite.h" /* tg_is_finite; refuses -ffast-math */

/* -1, 0 or 1 (comparisons only; the inputs are finite here). */
static int sign_of(double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); }

static double abs_of(double v) { return v < 0.0 ? -v : v; }

/* The checks shared by both entry points; 0 when the knots are usable. */
static int check_knots(int n, const double *x, const double *y) {
  int k;
  if (n < 2) return TG_PCHIP_TOO_FEW;
  for (k = 0; k < n; ++k)
    if (!tg_is_finite(x[k]) || !tg_is_finite(y[k])) return TG_PCHIP_NONFINITE;
  for (k = 0; k + 1 < n; ++k)
    if (!(x[k + 1] > x[k])) return TG_PCHIP_NOT_INCREASING;
  return TG_PCHIP_OK;
}

/* The one-sided slope at an end: h0, m0 of the end interval, h1, m1 of its
 * neighbour (SciPy's _edge_case). */
static double end_slope(double h0, double h1, double m0, double m1) {
  const double d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (sign_of(d) != sign_of(m0)) return 0.0;
  if (sign_of(m0) != sign_of(m1) && abs_of(d) > 3.0 * abs_of(m0)) return 3.0 * m0;
  return d;
}

int tg_pchip_slopes(int n, const double *x, const double *y, double *d) {
  int k;
  const int status = check_knots(n, x, y);
  if (status != TG_PCHIP_OK) return status;
  if (n == 2) {
    d[0] = d[1] = (y[1] - y[0]) / (x[1] - x[0]);
  } else {
    for (k = 1; k + 1 < n; ++k) {
      const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
      const double m0 = (y[k] - y[k - 1]) / h0, m1 = (y[k + 1] - y[k]) / h1;
      if (sign_of(m0) * sign_of(m1) <= 0) {
        d[k] = 0.0; /* a local extremum or a flat side: no overshoot */
      } else {
        /* (w1 + w2) / d = w1 / m0 + w2 / m1: a weighted harmonic mean, which
         * lies between m0 and m1 and below 3 min(|m0|, |m1|). */
        const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
        d[k] = (w1 + w2) / (w1 / m0 + w2 / m1);
      }
    }
    {
      const double h0 = x[1] - x[0], h1 = x[2] - x[1];
      d[0] = end_slope(h0, h1, (y[1] - y[0]) / h0, (y[2] - y[1]) / h1);
    }
    {
      const double h0 = x[n - 1] - x[n - 2], h1 = x[n - 2] - x[n - 3];
      d[n - 1] = end_slope(h0, h1, (y[n - 1] - y[n - 2]) / h0, (y[n - 2] - y[n - 3]) / h1);
    }
  }
  for (k = 0; k < n; ++k)
    if (!tg_is_finite(d[k])) {
      for (k = 0; k < n; ++k) d[k] = 0.0;
      return TG_PCHIP_NONFINITE;
    }
  return TG_PCHIP_OK;
}

int tg_pchip_eval(int n, const double *x, const double *y, const double *d, double t, double *value,
                  double *slope) {
  int k, i = 0;
  double h, s, dy;
  const int status = check_knots(n, x, y);
  if (status != TG_PCHIP_OK) return status;
  if (!tg_is_finite(t)) return TG_PCHIP_NONFINITE;
  for (k = 0; k < n; ++k)
    if (!tg_is_finite(d[k])) return TG_PCHIP_NONFINITE;
  if (t < x[0]) {
    *value = y[0];
    if (slope) *slope = 0.0;
    return TG_PCHIP_OK;
  }
  if (t >= x[n - 1]) { /* the last knot exactly (y_i + dy may round otherwise) */
    *value = y[n - 1];
    if (slope) *slope = t > x[n - 1] ? 0.0 : d[n - 1];
    return TG_PCHIP_OK;
  }
  for (k = 0; k + 2 < n; ++k) /* the interval [x[i], x[i+1]] that holds t */
    if (t >= x[k + 1]) i = k + 1;
  h = x[i + 1] - x[i];
  s = (t - x[i]) / h;
  dy = y[i + 1] - y[i];
  /* Hermite basis: y_i (1+2s)(1-s)^2 + y_{i+1} s^2 (3-2s) + h d_i s (1-s)^2 + h d_{i+1} s^2 (s-1),
   * written as y_i + s^2 (3-2s) dy + h s (1-s) ((1-s) d_i - s d_{i+1}). */
  *value = y[i] + s * s * (3.0 - 2.0 * s) * dy + h * s * (1.0 - s) * ((1.0 - s) * d[i] - s * d[i + 1]);
  if (slope)
    *slope = 6.0 * s * (1.0 - s) * dy / h + (1.0 - s) * (1.0 - 3.0 * s) * d[i] + s * (3.0 * s - 2.0) * d[i + 1];
  return TG_PCHIP_OK;
}
