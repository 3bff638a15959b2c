/* The optimal-control problem's functions at the LGL nodes (tg_ocp_model.h). */
#include "tg_ocp_model.h"

#include "tg_finite.h"
#include "tg_math.h"
#include "tg_model.h"

#include <string.h>

void tg_ocp_dynamics(const double x[TG_OCP_NX], const double u[TG_OCP_NU], double f[TG_OCP_NX],
                     double fx[TG_OCP_NX * TG_OCP_NX], double fu[TG_OCP_NX * TG_OCP_NU]) {
  const double v = x[TG_OCP_V];
  const double cg = tg_cos(x[TG_OCP_GAMMA]), sg = tg_sin(x[TG_OCP_GAMMA]);
  const double cp = tg_cos(x[TG_OCP_PSI]), sp = tg_sin(x[TG_OCP_PSI]);
  f[TG_OCP_X] = v * cp * cg;
  f[TG_OCP_Y] = v * sp * cg;
  f[TG_OCP_Z] = v * sg;
  f[TG_OCP_V] = u[TG_OCP_A];
  f[TG_OCP_GAMMA] = u[TG_OCP_WG];
  f[TG_OCP_PSI] = u[TG_OCP_WP];
  if (fx) {
    memset(fx, 0, sizeof(double) * TG_OCP_NX * TG_OCP_NX);
    fx[TG_OCP_NX * TG_OCP_X + TG_OCP_V] = cp * cg;
    fx[TG_OCP_NX * TG_OCP_X + TG_OCP_GAMMA] = -v * cp * sg;
    fx[TG_OCP_NX * TG_OCP_X + TG_OCP_PSI] = -v * sp * cg;
    fx[TG_OCP_NX * TG_OCP_Y + TG_OCP_V] = sp * cg;
    fx[TG_OCP_NX * TG_OCP_Y + TG_OCP_GAMMA] = -v * sp * sg;
    fx[TG_OCP_NX * TG_OCP_Y + TG_OCP_PSI] = v * cp * cg;
    fx[TG_OCP_NX * TG_OCP_Z + TG_OCP_V] = sg;
    fx[TG_OCP_NX * TG_OCP_Z + TG_OCP_GAMMA] = v * cg;
  }
  if (fu) {
    memset(fu, 0, sizeof(double) * TG_OCP_NX * TG_OCP_NU);
    fu[TG_OCP_NU * TG_OCP_V + TG_OCP_A] = 1.0;
    fu[TG_OCP_NU * TG_OCP_GAMMA + TG_OCP_WG] = 1.0;
    fu[TG_OCP_NU * TG_OCP_PSI + TG_OCP_WP] = 1.0;
  }
}

double tg_ocp_node_time(double tau, double tf) { return 0.5 * tf * (tau + 1.0); }

void tg_ocp_defects(const tg_lgl_grid *g, const double *x, const double *u, double tf, double *defect) {
  const int m = g->n + 1;
  int i, j, k;
  for (i = 0; i < m; ++i) {
    double f[TG_OCP_NX];
    tg_ocp_dynamics(x + TG_OCP_NX * i, u + TG_OCP_NU * i, f, NULL, NULL);
    for (k = 0; k < TG_OCP_NX; ++k) {
      double dx = 0.0; /* (D X_k)_i: the derivative in tau of the interpolant of state k */
      for (j = 0; j < m; ++j) dx += g->d[m * i + j] * x[TG_OCP_NX * j + k];
      defect[TG_OCP_NX * i + k] = dx - 0.5 * tf * f[k];
    }
  }
}

void tg_ocp_defect_node_jacobian(const double x[TG_OCP_NX], const double u[TG_OCP_NU], double tf,
                                 double jx[TG_OCP_NX * TG_OCP_NX], double ju[TG_OCP_NX * TG_OCP_NU],
                                 double jt[TG_OCP_NX]) {
  double f[TG_OCP_NX];
  int k;
  tg_ocp_dynamics(x, u, f, jx, ju);
  for (k = 0; k < TG_OCP_NX * TG_OCP_NX; ++k) jx[k] *= -0.5 * tf;
  for (k = 0; k < TG_OCP_NX * TG_OCP_NU; ++k) ju[k] *= -0.5 * tf;
  for (k = 0; k < TG_OCP_NX; ++k) jt[k] = -0.5 * f[k];
}

double tg_ocp_running_cost(const tg_ocp_weights *wt, const tg_scenario *sc, const double x[TG_OCP_NX],
                           double t, double grad_p[3], double *d_t) {
  const double dy = x[TG_OCP_Y] - sc->reference[0], dz = x[TG_OCP_Z] - sc->reference[1];
  double value = wt->beta * dy * dy + wt->eta * dz * dz, rate = 0.0;
  double g[3];
  int j, c;
  g[0] = 0.0;
  g[1] = 2.0 * wt->beta * dy;
  g[2] = 2.0 * wt->eta * dz;
  for (j = 0; j < sc->n_obstacles; ++j) {
    const tg_obstacle *obs = &sc->obstacles[j];
    double grad_h[3], grad_r[3];
    const double h = tg_obstacle_clearance(obs, x, t, grad_h);
    value += tg_robustness(wt->robustness, h, grad_h, grad_r, NULL);
    for (c = 0; c < 3; ++c) {
      g[c] += grad_r[c];
      /* r depends on t only through the centre c(t) = c0 + v_o t: dr/dt = -dr/dp . v_o */
      rate -= grad_r[c] * obs->velocity[c];
    }
  }
  if (grad_p)
    for (c = 0; c < 3; ++c) grad_p[c] = g[c];
  if (d_t) *d_t = rate;
  return value;
}

double tg_ocp_cost(const tg_lgl_grid *g, const tg_ocp_weights *wt, const tg_scenario *sc, const double *x,
                   double tf, double *gx, double *g_tf) {
  const int m = g->n + 1;
  double sum = 0.0, sum_t = 0.0;
  int i, k;
  for (i = 0; i < m; ++i) {
    double grad_p[3], d_t;
    const double *xi = x + TG_OCP_NX * i;
    const double li = tg_ocp_running_cost(wt, sc, xi, tg_ocp_node_time(g->tau[i], tf), grad_p, &d_t);
    sum += g->w[i] * li;
    /* dt_i/dtf = (tau_i + 1)/2 */
    sum_t += g->w[i] * d_t * 0.5 * (g->tau[i] + 1.0);
    if (gx) {
      for (k = 0; k < TG_OCP_NX; ++k) gx[TG_OCP_NX * i + k] = k < 3 ? 0.5 * tf * g->w[i] * grad_p[k] : 0.0;
    }
  }
  /* J = (tf/2) sum w_i L_i(tf): dJ/dtf = sum/2 + (tf/2) sum w_i dL_i/dt dt_i/dtf */
  if (g_tf) *g_tf = 0.5 * sum + 0.5 * tf * sum_t;
  return 0.5 * tf * sum;
}

double tg_ocp_node_clearance(const tg_obstacle *obs, const double p[3], double tau, double tf,
                             double grad_p[3], double *d_tf) {
  double grad_h[3];
  const double h = tg_obstacle_clearance(obs, p, tg_ocp_node_time(tau, tf), grad_h);
  int c;
  if (grad_p)
    for (c = 0; c < 3; ++c) grad_p[c] = grad_h[c];
  if (d_tf) *d_tf = tg_clearance_rate(obs, grad_h) * 0.5 * (tau + 1.0);
  return h;
}

void tg_ocp_node_control_rows(const tg_params *prm, const double x[TG_OCP_NX], const double u[TG_OCP_NU],
                              double g[6], double jx[6 * TG_OCP_NX], double ju[6 * TG_OCP_NU]) {
  tg_state_rows table4, exact;
  int r;
  if (!tg_is_finite(x[TG_OCP_V]) || !tg_is_finite(x[TG_OCP_GAMMA]) || !tg_is_finite(u[TG_OCP_A]) ||
      !tg_is_finite(u[TG_OCP_WG]) || !tg_is_finite(u[TG_OCP_WP])) {
    /* tg_control_rows floors v at 1e-6, which would turn a NaN speed into a
     * finite row: every row is violated instead (tg_finite.h) */
    for (r = 0; r < 6; ++r) g[r] = TG_NONFINITE_VIOLATION;
    if (jx) memset(jx, 0, sizeof(double) * 6 * TG_OCP_NX);
    if (ju) memset(ju, 0, sizeof(double) * 6 * TG_OCP_NU);
    return;
  }
  tg_control_rows(prm, x[TG_OCP_V], x[TG_OCP_GAMMA], u[TG_OCP_A], u[TG_OCP_WG], u[TG_OCP_WP], 0, &table4);
  tg_control_rows(prm, x[TG_OCP_V], x[TG_OCP_GAMMA], u[TG_OCP_A], u[TG_OCP_WG], u[TG_OCP_WP], 1, &exact);
  if (jx) memset(jx, 0, sizeof(double) * 6 * TG_OCP_NX);
  if (ju) memset(ju, 0, sizeof(double) * 6 * TG_OCP_NU);
  for (r = 0; r < 6; ++r) {
    /* a non-finite exact row is taken, so that no NaN is dropped (tg_finite.h) */
    const tg_state_rows *o =
        r < 2 && (!tg_is_finite(exact.g[r]) || exact.g[r] > table4.g[r]) ? &exact : &table4;
    g[r] = o->g[r];
    if (jx) {
      jx[TG_OCP_NX * r + TG_OCP_V] = o->d_v[r];
      jx[TG_OCP_NX * r + TG_OCP_GAMMA] = o->d_gamma[r];
    }
    if (ju) {
      ju[TG_OCP_NU * r + TG_OCP_A] = r == 0 ? -1.0 : (r == 1 ? 1.0 : 0.0);
      ju[TG_OCP_NU * r + TG_OCP_WG] = o->d_wg[r];
      ju[TG_OCP_NU * r + TG_OCP_WP] = o->d_wp[r];
    }
  }
}
