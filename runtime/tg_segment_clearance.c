/* Clearance along a segment (tg_segment_clearance.h). */
#include "tg_segment_clearance.h"

#include "tg_finite.h"
#include "tg_math.h"
#include "tg_model.h"

#include <math.h>

double tg_segment_time_fraction(double va, double vb, double tau) {
  const double v2 = va * va + tau * (vb * vb - va * va);
  const double den = va + sqrt(v2 > 0.0 ? v2 : 0.0);
  return den > 0.0 ? tau * (va + vb) / den : tau;
}

int tg_segment_near(const tg_obstacle *obs, const double a[3], const double b[3], double ta,
                    double tb, double level, double grow) {
  int k;
  for (k = 0; k < 3; ++k) /* the min/max below would drop a NaN */
    if (!tg_is_finite(a[k]) || !tg_is_finite(b[k]) || !tg_is_finite(ta) || !tg_is_finite(tb)) return 1;
  for (k = 0; k < 3; ++k) {
    const double w = obs->semi_axes[k] * tg_exp(level / obs->exponents[k]);
    const double ca = obs->center[k] + obs->velocity[k] * ta;
    const double cb = obs->center[k] + obs->velocity[k] * tb;
    const double seg_lo = (a[k] < b[k] ? a[k] : b[k]) - grow;
    const double seg_hi = (a[k] < b[k] ? b[k] : a[k]) + grow;
    const double c_lo = ca < cb ? ca : cb, c_hi = ca < cb ? cb : ca;
    /* relative coordinate x - c lies in [seg_lo - c_hi, seg_hi - c_lo];
     * a NaN in w fails both tests (then: may be near) */
    if (seg_lo - c_hi > w || seg_hi - c_lo < -w) return 0;
  }
  return 1;
}

/* h at arc fraction tau; grad may be NULL. */
static double clearance_at(const tg_obstacle *obs, const double a[3], const double b[3], double ta,
                           double tb, double va, double vb, double tau, double grad[3]) {
  double p[3];
  int k;
  for (k = 0; k < 3; ++k) p[k] = a[k] + tau * (b[k] - a[k]);
  return tg_obstacle_clearance(obs, p, ta + (tb - ta) * tg_segment_time_fraction(va, vb, tau), grad);
}

double tg_segment_min_clearance(const tg_obstacle *obs, const double a[3], const double b[3],
                                double ta, double tb, double va, double vb, double *tau_out,
                                double grad[3]) {
  const double golden = 0.6180339887498949;
  double best_h = 0.0, best_tau = 0.0, lo, hi, x1, x2, h1, h2;
  int k, it;
  for (k = 0; k <= TG_SEGMENT_GRID; ++k) {
    const double tau = (double)k / (double)TG_SEGMENT_GRID;
    const double h = clearance_at(obs, a, b, ta, tb, va, vb, tau, NULL);
    if (tg_is_nan(h)) return h;
    if (k == 0 || h < best_h) {
      best_h = h;
      best_tau = tau;
    }
  }
  /* the minimum of a unimodal function lies next to its smallest sample */
  lo = best_tau - 1.0 / TG_SEGMENT_GRID;
  hi = best_tau + 1.0 / TG_SEGMENT_GRID;
  if (lo < 0.0) lo = 0.0;
  if (hi > 1.0) hi = 1.0;
  x1 = hi - golden * (hi - lo);
  x2 = lo + golden * (hi - lo);
  h1 = clearance_at(obs, a, b, ta, tb, va, vb, x1, NULL);
  h2 = clearance_at(obs, a, b, ta, tb, va, vb, x2, NULL);
  for (it = 0; it < TG_SEGMENT_GOLDEN_STEPS; ++it) {
    if (tg_is_nan(h1) || tg_is_nan(h2)) return tg_is_nan(h1) ? h1 : h2;
    if (h1 < h2) {
      hi = x2;
      x2 = x1;
      h2 = h1;
      x1 = hi - golden * (hi - lo);
      h1 = clearance_at(obs, a, b, ta, tb, va, vb, x1, NULL);
    } else {
      lo = x1;
      x1 = x2;
      h1 = h2;
      x2 = lo + golden * (hi - lo);
      h2 = clearance_at(obs, a, b, ta, tb, va, vb, x2, NULL);
    }
  }
  if (h1 < best_h) {
    best_h = h1;
    best_tau = x1;
  }
  if (h2 < best_h) {
    best_h = h2;
    best_tau = x2;
  }
  if (tau_out) *tau_out = best_tau;
  if (grad) best_h = clearance_at(obs, a, b, ta, tb, va, vb, best_tau, grad);
  return best_h;
}
