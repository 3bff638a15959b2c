/* Control recovery: Eqs. 12-18 and the inversion of Eq. 9 (see tg_recover.h). */
#include "tg_recover.h"

#include "tg_finite.h" /* refuses -ffast-math, like the rest of the runtime */
#include "tg_math.h"

#include <math.h>


/* Smallest |cos gamma| for which omega_psi (divided by cos gamma) is defined. */
#define TG_MIN_COS_GAMMA 1e-9

void tg_recover_simplified_controls(const tg_vehicle *veh, double v,
                                    double gamma, double thrust, double bank,
                                    double alpha, double out[3]) {
  const double m = veh->mass;
  const double q = 0.5 * veh->air_density * v * v * veh->wing_area;
  const double cl = veh->cl_alpha * alpha;
  /* Lift plus the thrust component normal to the velocity. */
  const double lift_total = q * cl + thrust * tg_sin(alpha);
  const double drag = q * (veh->cd0 + veh->k_induced * cl * cl);
  out[0] = (-drag + thrust * tg_cos(alpha) - m * veh->gravity * tg_sin(gamma)) / m;
  out[1] = (lift_total * tg_cos(bank) - m * veh->gravity * tg_cos(gamma)) / (m * v);
  out[2] = lift_total * tg_sin(bank) / (m * v * tg_cos(gamma));
}

/* Jacobian of Eq. 9 with respect to u = (thrust, bank, alpha). */
static void eq9_jacobian(const tg_vehicle *veh, double v, double gamma,
                         const double u[3], double jac[3][3]) {
  const double m = veh->mass;
  const double q = 0.5 * veh->air_density * v * v * veh->wing_area;
  const double thrust = u[0], bank = u[1], alpha = u[2];
  const double sa = tg_sin(alpha), ca = tg_cos(alpha);
  const double sb = tg_sin(bank), cb = tg_cos(bank);
  const double lift_total = q * veh->cl_alpha * alpha + thrust * sa;
  const double dlift_dalpha = q * veh->cl_alpha + thrust * ca;
  const double mv = m * v;
  const double mvc = mv * tg_cos(gamma);
  jac[0][0] = ca / m;
  jac[0][1] = 0.0;
  jac[0][2] = (-2.0 * q * veh->k_induced * veh->cl_alpha * veh->cl_alpha * alpha
               - thrust * sa) / m;
  jac[1][0] = sa * cb / mv;
  jac[1][1] = -lift_total * sb / mv;
  jac[1][2] = dlift_dalpha * cb / mv;
  jac[2][0] = sa * sb / mvc;
  jac[2][1] = lift_total * cb / mvc;
  jac[2][2] = dlift_dalpha * sb / mvc;
}

/* Solves jac * x = rhs in place (rhs becomes x) by Gaussian elimination with
 * partial pivoting. Returns 0, or -1 for a singular matrix. */
static int solve3(double jac[3][3], double rhs[3]) {
  int col, row, k;
  for (col = 0; col < 3; ++col) {
    int pivot = col;
    for (row = col + 1; row < 3; ++row)
      if (fabs(jac[row][col]) > fabs(jac[pivot][col])) pivot = row;
    if (!(fabs(jac[pivot][col]) > 0.0)) return -1;
    if (pivot != col) {
      for (k = 0; k < 3; ++k) {
        double tmp = jac[col][k];
        jac[col][k] = jac[pivot][k];
        jac[pivot][k] = tmp;
      }
      { double tmp = rhs[col]; rhs[col] = rhs[pivot]; rhs[pivot] = tmp; }
    }
    for (row = col + 1; row < 3; ++row) {
      double f = jac[row][col] / jac[col][col];
      for (k = col; k < 3; ++k) jac[row][k] -= f * jac[col][k];
      rhs[row] -= f * rhs[col];
    }
  }
  for (col = 2; col >= 0; --col) {
    for (k = col + 1; k < 3; ++k) rhs[col] -= jac[col][k] * rhs[k];
    rhs[col] /= jac[col][col];
  }
  return 0;
}

/* Residual of Eq. 9 at u, scaled so that one tolerance fits every row;
 * returns its max norm (NaN turns into +inf so it never looks converged). */
static double eq9_residual(const tg_vehicle *veh, double v, double gamma,
                           const double u[3], const double target[3],
                           double res[3]) {
  double got[3], worst = 0.0;
  int k;
  tg_recover_simplified_controls(veh, v, gamma, u[0], u[1], u[2], got);
  for (k = 0; k < 3; ++k) {
    double r = (got[k] - target[k]) / (1.0 + fabs(target[k]));
    res[k] = got[k] - target[k];
    if (!(fabs(r) <= worst)) worst = (r == r) ? fabs(r) : HUGE_VAL;
  }
  return worst;
}

/* Original controls u = (thrust, bank, alpha) of one segment from its
 * simplified controls, at the state (v, gamma) (the segment's midpoint). Returns 0 when
 * Newton converged; u holds the best iterate either way. */
static int invert_eq9(const tg_vehicle *veh, double v, double gamma,
                      const double target[3], double u[3]) {
  const double g = veh->gravity, m = veh->mass;
  const double q = 0.5 * veh->air_density * v * v * veh->wing_area;
  const double cg = tg_cos(gamma);
  double res[3], best[3], best_norm, norm;
  int iter, k;
  /* Eq. 10 (small alpha); atan2 equals Eq. 10's atan whenever the required
   * normal force is positive, and keeps the right quadrant otherwise. */
  u[0] = m * target[0] + q * veh->cd0 + m * g * tg_sin(gamma);
  u[1] = tg_atan2(v * cg * target[2], v * target[1] + g * cg);
  u[2] = (m * v * target[1] + m * g * cg) / (tg_cos(u[1]) * (q * veh->cl_alpha + u[0]));
  norm = eq9_residual(veh, v, gamma, u, target, res);
  best_norm = norm;
  for (k = 0; k < 3; ++k) best[k] = u[k];
  for (iter = 0; iter < TG_RECOVER_MAX_NEWTON && best_norm > 1e-12; ++iter) {
    double jac[3][3], step[3], trial[3], trial_res[3], trial_norm = HUGE_VAL;
    double scale = 1.0;
    int halving;
    eq9_jacobian(veh, v, gamma, u, jac);
    for (k = 0; k < 3; ++k) step[k] = -res[k];
    if (solve3(jac, step) != 0) break;
    /* Backtracking keeps a bad start from running away. */
    for (halving = 0; halving < TG_RECOVER_MAX_HALVINGS; ++halving) {
      for (k = 0; k < 3; ++k) trial[k] = u[k] + scale * step[k];
      trial_norm = eq9_residual(veh, v, gamma, trial, target, trial_res);
      if (trial_norm < norm) break;
      scale *= 0.5;
    }
    if (!(trial_norm < norm)) break; /* no progress possible: stalled */
    for (k = 0; k < 3; ++k) { u[k] = trial[k]; res[k] = trial_res[k]; }
    norm = trial_norm;
    if (norm < best_norm) {
      best_norm = norm;
      for (k = 0; k < 3; ++k) best[k] = u[k];
    }
  }
  for (k = 0; k < 3; ++k) u[k] = best[k];
  return best_norm <= 1e-12 ? 0 : -1;
}

int tg_recover_node_controls(const tg_vehicle *veh, double v, double gamma, const double simplified[3],
                             double original[3]) {
  return invert_eq9(veh, v, gamma, simplified, original) == 0 ? TG_RECOVER_OK : 1;
}

int tg_recover(tg_point *points, int n_total, const tg_vehicle *veh,
               double gamma0, double psi0) {
  int i, first_failure = 0;
  double t = 0.0;
  if (points == 0 || veh == 0 || n_total < 2) return TG_RECOVER_BAD_INPUT;
  if (!(veh->mass > 0.0) || !(veh->air_density > 0.0) ||
      !(veh->wing_area > 0.0) || !(veh->cl_alpha > 0.0))
    return TG_RECOVER_BAD_INPUT;

  points[n_total - 1].v = points[n_total - 2].v;
  points[0].t = 0.0;
  points[0].gamma = gamma0;
  points[0].psi = psi0;

  /* Segment i joins P_{i-1} to P_i: its time and angles go to point i, its
   * controls to point i-1. */
  for (i = 1; i < n_total; ++i) {
    tg_point *from = &points[i - 1], *to = &points[i];
    const double dx = to->x - from->x, dy = to->y - from->y, dz = to->z - from->z;
    const double horizontal = sqrt(dx * dx + dy * dy);
    const double ds = sqrt(dx * dx + dy * dy + dz * dz);
    const double speed_sum = to->v + from->v;
    double target[3], u[3], v_mid, gamma_mid;
    int failed = 0;
    if (!(ds > 0.0) || !(speed_sum > 0.0)) {
      /* Nothing is defined on such a segment; keep the previous state. */
      to->t = t;
      to->gamma = from->gamma;
      to->psi = from->psi;
      from->a = from->omega_gamma = from->omega_psi = 0.0;
      from->thrust = from->bank = from->alpha = 0.0;
      failed = 1;
    } else {
      const double dt = 2.0 * ds / speed_sum;
      t += dt;
      to->t = t;
      to->gamma = tg_atan2(dz, horizontal);                       /* Eq. 15 */
      /* A vertical segment has no heading: keep the previous one. */
      to->psi = horizontal > 0.0 ? tg_atan2(dy, dx) : from->psi;  /* Eq. 14 */
      target[0] = (to->v * to->v - from->v * from->v) / (2.0 * ds);   /* 16 */
      target[1] = (to->gamma - from->gamma) / dt;                     /* 17 */
      target[2] = tg_wrap_angle(to->psi - from->psi) / dt;               /* 18 */
      from->a = target[0];
      from->omega_gamma = target[1];
      from->omega_psi = target[2];
      /* Midpoint state (tg_recover.h). */
      v_mid = 0.5 * (from->v + to->v);
      gamma_mid = 0.5 * (from->gamma + to->gamma);
      if (tg_cos(to->gamma) < TG_MIN_COS_GAMMA || tg_cos(gamma_mid) < TG_MIN_COS_GAMMA) {
        from->thrust = from->bank = from->alpha = 0.0;
        failed = 1;
      } else {
        failed = invert_eq9(veh, v_mid, gamma_mid, target, u) != 0;
        from->thrust = u[0];
        from->bank = u[1];
        from->alpha = u[2];
      }
    }
    if (failed && first_failure == 0) first_failure = i;
  }
  /* The last point repeats the controls of the segment that reaches it. */
  {
    tg_point *last = &points[n_total - 1];
    const tg_point *prev = &points[n_total - 2];
    last->a = prev->a;
    last->omega_gamma = prev->omega_gamma;
    last->omega_psi = prev->omega_psi;
    last->thrust = prev->thrust;
    last->bank = prev->bank;
    last->alpha = prev->alpha;
  }
  return first_failure == 0 ? TG_RECOVER_OK : -1 - first_failure;
}
