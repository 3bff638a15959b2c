/* Starting points of the optimal-control problem (tg_ocp_start.h). */
#include "tg_ocp_start.h"

#include "tg_finite.h"
#include "tg_math.h"
#include "tg_pchip.h"

#include <math.h>

int tg_ocp_cold_start(const tg_lgl_grid *g, const tg_scenario *sc, double tf_lo, double tf_hi, double *x,
                      double *u, double *tf) {
  const int m = g->n + 1;
  double d[3], len2 = 0.0, len, horiz, gamma, psi, speed, t;
  int i, k;
  for (k = 0; k < 3; ++k) {
    d[k] = sc->goal[k] - sc->start[k];
    len2 += d[k] * d[k];
  }
  len = sqrt(len2);
  if (!tg_is_finite(len) || !(len > 0.0) || !tg_is_finite(sc->start[3]) || !(sc->start[3] > 0.0) ||
      !tg_is_finite(tf_lo) || !tg_is_finite(tf_hi) || !(tf_lo > 0.0) || !(tf_lo <= tf_hi))
    return 1;
  t = len / sc->start[3];
  t = t < tf_lo ? tf_lo : (t > tf_hi ? tf_hi : t);
  speed = len / t;
  horiz = sqrt(d[0] * d[0] + d[1] * d[1]);
  gamma = tg_atan2(d[2], horiz);
  psi = tg_atan2(d[1], d[0]);
  for (i = 0; i < m; ++i) {
    double *xi = x + TG_OCP_NX * i;
    const double s = 0.5 * (g->tau[i] + 1.0);
    for (k = 0; k < 3; ++k) xi[k] = i == m - 1 ? sc->goal[k] : sc->start[k] + s * d[k];
    xi[TG_OCP_V] = speed;
    xi[TG_OCP_GAMMA] = gamma;
    xi[TG_OCP_PSI] = psi;
    for (k = 0; k < TG_OCP_NU; ++k) u[TG_OCP_NU * i + k] = 0.0;
  }
  for (k = 0; k < TG_OCP_NX; ++k) x[k] = sc->start[k]; /* the initial condition, exactly */
  *tf = t;
  return 0;
}

/* Quantity q of a point: 0..5 its state, 6..8 its controls. */
static double point_value(const tg_point *p, int q) {
  switch (q) {
    case 0: return p->x;
    case 1: return p->y;
    case 2: return p->z;
    case 3: return p->v;
    case 4: return p->gamma;
    case 5: return p->psi;
    case 6: return p->a;
    case 7: return p->omega_gamma;
    default: return p->omega_psi;
  }
}

int tg_ocp_warm_start(const tg_lgl_grid *g, const tg_point *pts, int n_points, int controls, double *scratch,
                      double *x, double *u, double *tf) {
  const int m = g->n + 1;
  double *t = scratch, *y = scratch + n_points, *d = scratch + 2 * n_points;
  int q, k, i, status;
  if (n_points < 2) return TG_PCHIP_TOO_FEW;
  if (controls != TG_OCP_WARM_CONTROLS_KNOTS && controls != TG_OCP_WARM_CONTROLS_SLOPES) return TG_PCHIP_TOO_FEW;
  for (k = 0; k < n_points; ++k) t[k] = pts[k].t - pts[0].t;
  /* 9 quantities: the 6 states, then the 3 controls (knots) */
  for (q = 0; q < 9; ++q) {
    if (q >= 6 && controls == TG_OCP_WARM_CONTROLS_SLOPES) break;
    for (k = 0; k < n_points; ++k) {
      const double value = point_value(&pts[k], q);
      y[k] = q == 5 && k > 0 ? y[k - 1] + tg_wrap_angle(value - point_value(&pts[k - 1], q)) : value;
    }
    status = tg_pchip_slopes(n_points, t, y, d);
    if (status != TG_PCHIP_OK) return status;
    for (i = 0; i < m; ++i) {
      double value, slope;
      status = tg_pchip_eval(n_points, t, y, d, tg_ocp_node_time(g->tau[i], t[n_points - 1]), &value, &slope);
      if (status != TG_PCHIP_OK) return status;
      if (q < 6) {
        x[TG_OCP_NX * i + q] = value;
        /* the controls as the derivatives of v, gamma, psi */
        if (q >= 3 && controls == TG_OCP_WARM_CONTROLS_SLOPES) u[TG_OCP_NU * i + (q - 3)] = slope;
      } else {
        u[TG_OCP_NU * i + (q - 6)] = value;
      }
    }
  }
  *tf = t[n_points - 1];
  return TG_PCHIP_OK;
}
