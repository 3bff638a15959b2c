/* Geometric problem functions and their analytic derivatives (tg_model.h). */
#include "tg_model.h"

#include "tg_finite.h"
#include "tg_math.h"
#include "tg_segment_clearance.h"

#include <math.h>
#include <string.h>

/* A segment shorter than this (m), or this close to vertical, is degenerate:
 * guards keep every value finite; such points are never feasible. */
#define TG_MIN_LENGTH 1e-9
#define TG_MIN_RATIO 1e-9

void tg_segment_geometry(const double a[3], const double b[3], tg_segment_geom *out) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  double hz2 = dx * dx + dy * dy, hz, ds2, ds;
  if (hz2 < TG_MIN_RATIO * TG_MIN_RATIO) hz2 = TG_MIN_RATIO * TG_MIN_RATIO;
  hz = sqrt(hz2);
  ds2 = hz2 + dz * dz;
  ds = sqrt(ds2);
  if (ds < TG_MIN_LENGTH) ds = TG_MIN_LENGTH;
  out->ds = ds;
  out->gamma = tg_atan2(dz, hz);
  out->psi = tg_atan2(dy, dx);
  out->d_ds[0] = dx / ds;
  out->d_ds[1] = dy / ds;
  out->d_ds[2] = dz / ds;
  /* gamma = atan2(dz, hz): d/d(dx) = -dz dx / (hz ds^2), d/d(dz) = hz / ds^2 */
  out->d_gamma[0] = -dz * dx / (hz * ds2);
  out->d_gamma[1] = -dz * dy / (hz * ds2);
  out->d_gamma[2] = hz / ds2;
  out->d_psi[0] = -dy / hz2;
  out->d_psi[1] = dx / hz2;
  out->d_psi[2] = 0.0;
}

/* Adds s * D (a derivative wrt d_cur = P_i - P_{i-1}) into a local row. */
static void add_cur(double *row, const double D[3], double s) {
  int k;
  for (k = 0; k < 3; ++k) {
    row[TG_L_CUR + k] += s * D[k];
    row[TG_L_PREV + k] -= s * D[k];
  }
}
/* Same for d_prev = P_{i-1} - P_{i-2}. */
static void add_prev(double *row, const double D[3], double s) {
  int k;
  for (k = 0; k < 3; ++k) {
    row[TG_L_PREV + k] += s * D[k];
    row[TG_L_PREV2 + k] -= s * D[k];
  }
}

void tg_control_rows(const tg_params *prm, double v, double gamma, double acc, double wg,
                     double wp, int exact_thrust, tg_state_rows *o) {
  const double M = prm->mass, grav = prm->gravity, ec = prm->eps_c;
  const double rs = prm->air_density * prm->wing_area;
  const double c1 = 0.5 * rs * prm->cd0 / M;
  const double c2 = prm->alpha_max * tg_cos(prm->bank_max) * rs * prm->cl_alpha / (2.0 * M);
  /* bounds divide by v; v >= v_min > 0 when feasible */
  const double vs = v > 1e-6 ? v : 1e-6, dvs = v > 1e-6 ? 1.0 : 0.0;
  const double sg = tg_sin(gamma), cg = tg_cos(gamma);
  double a_lo = -(c1 * vs * vs + grav * sg);
  double alo_v = -2.0 * c1 * vs * dvs, alo_g = -grav * cg, alo_wg = 0.0, alo_wp = 0.0;
  double a_hi, ahi_v, ahi_g, ahi_wg = 0.0, ahi_wp = 0.0;
  int r;
  for (r = 0; r < 6; ++r) o->d_v[r] = o->d_gamma[r] = o->d_wg[r] = o->d_wp[r] = 0.0;
  if (!exact_thrust) {
    a_hi = prm->thrust_max / M - c1 * vs * vs - grav * sg;
    ahi_v = -2.0 * c1 * vs * dvs;
    ahi_g = -grav * cg;
  } else {
    /* a_hi* = (T_max cos(abar) - Q CD0 - K (M F)^2 / Q - M g sin gamma) / M,
     * a_lo* = -(Q CD0 + K (M F)^2 / Q + M g sin gamma) / M,
     * Q = rho S v^2 / 2, F = |(v wg + g cos gamma, v cos gamma wp)|,
     * abar = M F / (Q CLa) >= alpha: a <= a_hi* suffices for T <= T_max,
     * a >= a_lo* is exact for T >= 0 (docs/control_bounds.md). */
    const double Q = 0.5 * rs * vs * vs, dQ_v = rs * vs * dvs;
    const double A = vs * wg + grav * cg, B = vs * cg * wp;
    const double F2 = A * A + B * B, F = sqrt(F2);
    const double abar = M * F / (Q * prm->cl_alpha);
    /* sin(abar) / F, finite as F -> 0 */
    const double sin_over_f = F > 1e-150 ? tg_sin(abar) / F : M / (Q * prm->cl_alpha);
    const double kk = prm->k_induced * M; /* K (M F)^2 / (Q M) = kk F^2 / Q */
    /* d F^2 / d(v, gamma, wg, wp) */
    const double dF2_v = 2.0 * (A * wg + B * cg * wp) * dvs;
    const double dF2_g = 2.0 * (-A * grav * sg - B * vs * sg * wp);
    const double dF2_wg = 2.0 * A * vs, dF2_wp = 2.0 * B * vs * cg;
    /* d cos(abar) = -sin(abar) dabar, dabar = M/CLa (dF/Q - F dQ/Q^2),
     * dF = dF2 / (2F): so -sin(abar)/F * M/(CLa Q) (dF2/2 - F2 dQ/Q) */
    const double w = -sin_over_f * M / (prm->cl_alpha * Q);
    const double tm = prm->thrust_max / M;
    a_hi = tm * tg_cos(abar) - c1 * vs * vs - kk * F2 / Q - grav * sg;
    ahi_v = tm * w * (0.5 * dF2_v - F2 * dQ_v / Q) - 2.0 * c1 * vs * dvs -
            kk * (dF2_v / Q - F2 * dQ_v / (Q * Q));
    ahi_g = tm * w * 0.5 * dF2_g - kk * dF2_g / Q - grav * cg;
    ahi_wg = tm * w * 0.5 * dF2_wg - kk * dF2_wg / Q;
    ahi_wp = tm * w * 0.5 * dF2_wp - kk * dF2_wp / Q;
    /* Table 4's a_lo leaves out the induced drag, which also slows the
     * vehicle: with it the bound is T >= 0 exactly, not a sufficient part. */
    a_lo -= kk * F2 / Q;
    alo_v -= kk * (dF2_v / Q - F2 * dQ_v / (Q * Q));
    alo_g -= kk * dF2_g / Q;
    alo_wg -= kk * dF2_wg / Q;
    alo_wp -= kk * dF2_wp / Q;
  }
  o->g[0] = a_lo - acc;
  o->d_v[0] = alo_v;
  o->d_gamma[0] = alo_g;
  o->d_wg[0] = alo_wg;
  o->d_wp[0] = alo_wp;
  o->g[1] = acc - a_hi;
  o->d_v[1] = -ahi_v;
  o->d_gamma[1] = -ahi_g;
  o->d_wg[1] = -ahi_wg;
  o->d_wp[1] = -ahi_wp;
  /* omega_gamma: lo = -g cos(gamma)/v + ec, hi = c2 v - g cos(gamma)/v */
  o->g[2] = -grav * cg / vs + ec - wg;
  o->d_v[2] = grav * cg / (vs * vs) * dvs;
  o->d_gamma[2] = grav * sg / vs;
  o->d_wg[2] = -1.0;
  o->g[3] = wg - (c2 * vs - grav * cg / vs);
  o->d_v[3] = -(c2 + grav * cg / (vs * vs)) * dvs;
  o->d_gamma[3] = -grav * sg / vs;
  o->d_wg[3] = 1.0;
  /* omega_psi: |wp| <= ec / cos(gamma); cos(gamma) > 0 since |gamma| < pi/2
   * by construction of atan2(dz, hz > 0), and so for the mean of two such */
  o->g[4] = -ec / cg - wp;
  o->d_gamma[4] = -ec * sg / (cg * cg);
  o->d_wp[4] = -1.0;
  o->g[5] = wp - ec / cg;
  o->d_gamma[5] = -ec * sg / (cg * cg);
  o->d_wp[5] = 1.0;
}

void tg_segment_constraints(const tg_params *prm, const double *prev, const double a[3],
                            const double b[3], double va, double vb, double gamma0,
                            double psi0, double g[TG_SEG_ROWS],
                            double jac[TG_SEG_ROWS][TG_SEG_LOCALS], double kin[3]) {
  /* acc enters row 2 with -1 and row 3 with +1; rows 4..7 not directly */
  static const double d_acc_sign[6] = {-1.0, 1.0, 0.0, 0.0, 0.0, 0.0};
  tg_segment_geom cur, prv;
  tg_state_rows end, mid;
  double ds, k, acc, dgam, dpsi, wg, wp, vbar, gbar;
  int use_mid[6];
  int r, l;

  tg_segment_geometry(a, b, &cur);
  if (prev) {
    tg_segment_geometry(prev, a, &prv);
  } else {
    memset(&prv, 0, sizeof prv); /* gamma0, psi0 are data: zero derivatives */
    prv.gamma = gamma0;
    prv.psi = psi0;
  }
  ds = cur.ds;
  k = (va + vb) / (2.0 * ds);
  acc = (vb * vb - va * va) / (2.0 * ds);
  dgam = cur.gamma - prv.gamma;
  dpsi = tg_wrap_angle(cur.psi - prv.psi);
  wg = dgam * k;
  wp = dpsi * k;
  /* The midpoint state, at which the controls are recovered (tg_recover.h). */
  vbar = 0.5 * (va + vb);
  gbar = 0.5 * (cur.gamma + prv.gamma);
  /* Table 4 at the end state keeps formats.md's "feasible"; the midpoint
   * rows, with the thrust bounds a_lo*, a_hi*, make the recovered controls
   * lie in their bounds (docs/control_bounds.md). Each row is the larger. */
  tg_control_rows(prm, vb, cur.gamma, acc, wg, wp, 0, &end);
  tg_control_rows(prm, vbar, gbar, acc, wg, wp, 1, &mid);

  g[0] = prm->gamma_lo - cur.gamma;
  g[1] = cur.gamma - prm->gamma_hi;
  for (r = 0; r < 6; ++r) {
    use_mid[r] = mid.g[r] > end.g[r]; /* ties: the end row */
    g[2 + r] = use_mid[r] ? mid.g[r] : end.g[r];
  }
  if (kin) {
    kin[0] = acc;
    kin[1] = wg;
    kin[2] = wp;
  }
  if (!jac) return;

  {
    /* Derivatives of the segment's quantities with respect to the locals. */
    double D_acc[TG_SEG_LOCALS], D_wg[TG_SEG_LOCALS], D_wp[TG_SEG_LOCALS];
    double D_gcur[TG_SEG_LOCALS], D_gbar[TG_SEG_LOCALS];
    double dk_dd[3], dacc_dd[3];
    const double dk_dv = 1.0 / (2.0 * ds);
    for (l = 0; l < TG_SEG_LOCALS; ++l)
      D_acc[l] = D_wg[l] = D_wp[l] = D_gcur[l] = D_gbar[l] = 0.0;
    for (l = 0; l < 3; ++l) {
      dk_dd[l] = -k / ds * cur.d_ds[l];
      dacc_dd[l] = -acc / ds * cur.d_ds[l];
    }
    add_cur(D_acc, dacc_dd, 1.0);
    D_acc[TG_L_VCUR] += vb / ds;
    D_acc[TG_L_VPREV] += -va / ds;
    add_cur(D_gcur, cur.d_gamma, 1.0);
    add_cur(D_gbar, cur.d_gamma, 0.5);
    add_prev(D_gbar, prv.d_gamma, 0.5);
    /* wg = (gamma_i - gamma_{i-1}) k, wp = wrap(psi_i - psi_{i-1}) k */
    add_cur(D_wg, cur.d_gamma, k);
    add_prev(D_wg, prv.d_gamma, -k);
    add_cur(D_wg, dk_dd, dgam);
    D_wg[TG_L_VCUR] += dgam * dk_dv;
    D_wg[TG_L_VPREV] += dgam * dk_dv;
    add_cur(D_wp, cur.d_psi, k);
    add_prev(D_wp, prv.d_psi, -k);
    add_cur(D_wp, dk_dd, dpsi);
    D_wp[TG_L_VCUR] += dpsi * dk_dv;
    D_wp[TG_L_VPREV] += dpsi * dk_dv;

    for (r = 0; r < TG_SEG_ROWS; ++r)
      for (l = 0; l < TG_SEG_LOCALS; ++l) jac[r][l] = 0.0;
    for (l = 0; l < TG_SEG_LOCALS; ++l) {
      jac[0][l] = -D_gcur[l];
      jac[1][l] = D_gcur[l];
    }
    for (r = 0; r < 6; ++r) {
      const tg_state_rows *s = use_mid[r] ? &mid : &end;
      const double *D_gam = use_mid[r] ? D_gbar : D_gcur;
      double *row = jac[2 + r];
      for (l = 0; l < TG_SEG_LOCALS; ++l)
        row[l] = d_acc_sign[r] * D_acc[l] + s->d_gamma[r] * D_gam[l] + s->d_wg[r] * D_wg[l] +
                 s->d_wp[r] * D_wp[l];
      if (use_mid[r]) {
        row[TG_L_VCUR] += 0.5 * s->d_v[r];
        row[TG_L_VPREV] += 0.5 * s->d_v[r];
      } else {
        row[TG_L_VCUR] += s->d_v[r];
      }
    }
  }
}

double tg_spacing(const double p0[3], const double p1[3], const double p2[3], double grad[9]) {
  double c = 0.0;
  int k;
  for (k = 0; k < 3; ++k) {
    const double d1 = p1[k] - p0[k], d2 = p2[k] - p1[k];
    c += d2 * d2 - d1 * d1;
    if (grad) {
      grad[k] = 2.0 * d1;
      grad[3 + k] = -2.0 * d2 - 2.0 * d1;
      grad[6 + k] = 2.0 * d2;
    }
  }
  return c;
}

double tg_segment_time(const double a[3], const double b[3], double va, double vb, double grad[8]) {
  tg_segment_geom sg;
  double vs = va + vb;
  int c;
  if (vs < 1e-9) vs = 1e-9;
  tg_segment_geometry(a, b, &sg);
  if (grad) {
    for (c = 0; c < 3; ++c) {
      grad[c] = -2.0 * sg.d_ds[c] / vs;
      grad[3 + c] = 2.0 * sg.d_ds[c] / vs;
    }
    grad[6] = grad[7] = -2.0 * sg.ds / (vs * vs);
  }
  return 2.0 * sg.ds / vs;
}

double tg_clearance_level(const tg_params *prm, const tg_obstacle *obs) {
  const double *a = obs->semi_axes, *p = obs->exponents;
  double a_min = a[0], p_max = p[0], m;
  int k;
  if (!(prm->standoff > 0.0)) return prm->eps_s;
  for (k = 1; k < 3; ++k) {
    if (a[k] < a_min) a_min = a[k];
    if (p[k] > p_max) p_max = p[k];
  }
  m = p_max * tg_log(1.0 + prm->standoff / a_min);
  if (!(p[0] == p[1] && p[1] == p[2])) m += tg_log(2.0);
  return m > prm->eps_s ? m : prm->eps_s;
}

double tg_evaluation_level(const tg_params *prm, const tg_obstacle *obs, int j) {
  const double level = tg_clearance_level(prm, obs);
  return prm->level_extra ? level + prm->level_extra[j] : level;
}

double tg_clearance_rate(const tg_obstacle *obs, const double grad_h[3]) {
  return -(grad_h[0] * obs->velocity[0] + grad_h[1] * obs->velocity[1] +
           grad_h[2] * obs->velocity[2]);
}

double tg_obstacle_clearance(const tg_obstacle *obs, const double p[3], double t, double grad[3]) {
  double lr[3], tk[3], sign[3], top, sum = 0.0, h;
  int k;
  for (k = 0; k < 3; ++k) {
    const double c = obs->center[k] + obs->velocity[k] * t;
    const double r = (p[k] - c) / obs->semi_axes[k];
    double ar = fabs(r);
    if (ar < 1e-9) ar = 1e-9;
    sign[k] = r < 0.0 ? -1.0 : 1.0;
    lr[k] = tg_log(ar);
    tk[k] = obs->exponents[k] * lr[k];
  }
  top = tk[0];
  if (tk[1] > top) top = tk[1];
  if (tk[2] > top) top = tk[2];
  for (k = 0; k < 3; ++k) sum += tg_exp(tk[k] - top);
  h = top + tg_log(sum);
  if (grad)
    for (k = 0; k < 3; ++k) /* p |r|^(p-1) sign / (a S), as exp of logs */
      grad[k] = obs->exponents[k] * sign[k] * tg_exp(tk[k] - lr[k] - h) / obs->semi_axes[k];
  return h;
}

int tg_clearance_exit(const tg_obstacle *obs, const double p[3], double t, const double u[3],
                      double level, double q[3], double normal[3]) {
  double lo = 0.0, hi, x[3], g[3], len = 0.0;
  int k, it;
  hi = obs->semi_axes[0];
  if (obs->semi_axes[1] > hi) hi = obs->semi_axes[1];
  if (obs->semi_axes[2] > hi) hi = obs->semi_axes[2];
  hi *= 4.0;
  for (it = 0; it < 4; ++it) { /* bracket: the far end must be outside */
    for (k = 0; k < 3; ++k) x[k] = p[k] + hi * u[k];
    if (tg_obstacle_clearance(obs, x, t, NULL) >= level) break;
    lo = hi;
    hi *= 2.0;
  }
  if (it == 4) return 0;
  for (it = 0; it < 40; ++it) { /* ~1e-10 of the bracket */
    const double mid = 0.5 * (lo + hi);
    for (k = 0; k < 3; ++k) x[k] = p[k] + mid * u[k];
    if (tg_obstacle_clearance(obs, x, t, NULL) >= level) hi = mid; else lo = mid;
  }
  for (k = 0; k < 3; ++k) q[k] = p[k] + hi * u[k];
  tg_obstacle_clearance(obs, q, t, g);
  for (k = 0; k < 3; ++k) len += g[k] * g[k];
  if (!(len > 0.0)) return 0;
  len = sqrt(len);
  for (k = 0; k < 3; ++k) normal[k] = g[k] / len;
  return 1;
}

double tg_robustness(double weight, double h, const double grad_h[3], double grad[3],
                     double hess[9]) {
  const double e = 2.71828182845904523536;
  double value, slope_s, curv_s2; /* phi, dphi/dS * S, phi'' * S^2 */
  int a, b;
  if (h >= 700.0) { /* 1/S below 1e-304: the term is zero to double precision */
    value = slope_s = curv_s2 = 0.0;
  } else if (h >= 0.0) {
    const double u = tg_exp(-h), E = tg_exp(u);
    value = weight * tg_expm1(u);
    slope_s = -weight * E * u;           /* phi'(S) S = -E u^2 S = -E u */
    curv_s2 = weight * E * (u * u + 2.0 * u); /* phi''(S) S^2 */
  } else {
    const double S = tg_exp(h), d = S - 1.0;
    value = weight * ((e - 1.0) - e * d + 1.5 * e * d * d);
    slope_s = weight * (-e + 3.0 * e * d) * S;
    curv_s2 = weight * 3.0 * e * S * S;
  }
  if (grad)
    for (a = 0; a < 3; ++a) grad[a] = slope_s * grad_h[a];
  if (hess)
    for (a = 0; a < 3; ++a)
      for (b = 0; b < 3; ++b) hess[3 * a + b] = curv_s2 * grad_h[a] * grad_h[b];
  return value;
}

void tg_point_times(const double *pts, const double *v, int n_total, double *t) {
  int i;
  t[0] = 0.0;
  for (i = 1; i < n_total; ++i) {
    tg_segment_geom sg;
    const double vs = v[i - 1] + v[i];
    tg_segment_geometry(&pts[3 * (i - 1)], &pts[3 * i], &sg);
    t[i] = t[i - 1] + 2.0 * sg.ds / (vs > 1e-9 ? vs : 1e-9);
  }
}

/* Every measure below goes through tg_worse / tg_violation (tg_finite.h):
 * a NaN or Inf anywhere - a clearance that overflowed, a bound of a
 * degenerate segment, a cost term - counts as violated, never as "no
 * information", so no other obstacle's or row's violation can be erased. */
void tg_evaluate(const tg_params *prm, const tg_scenario *sc, const double *pts,
                 const double *v, double *t_scratch, const double *frozen_t,
                 tg_evaluation *out) {
  const int N = prm->n_points;
  double cost = 0.0, l1 = 0.0, worst = 0.0;
  const double *t = frozen_t;
  int i, j, r, c;
  if (!t) {
    tg_point_times(pts, v, N + 2, t_scratch);
    t = t_scratch;
  }
  for (i = 1; i <= N; ++i) {
    const double *p = &pts[3 * i];
    double group = 0.0;
    const double dy = p[1] - sc->reference[0], dz = p[2] - sc->reference[1];
    cost += prm->beta * dy * dy + prm->eta * dz * dz;
    for (j = 0; j < sc->n_obstacles; ++j) {
      const double h = tg_obstacle_clearance(&sc->obstacles[j], p, t[i], NULL);
      cost += tg_robustness(prm->robustness, h, NULL, NULL, NULL);
      group = tg_worse(group, tg_evaluation_level(prm, &sc->obstacles[j], j) - h);
    }
    group = tg_worse(group, tg_is_finite(t[i]) ? 0.0 : TG_NONFINITE_VIOLATION);
    l1 += group;
    worst = tg_worse(worst, group);
    for (c = 0; c < 4; ++c) {
      const double val = c < 3 ? p[c] : v[i];
      worst = tg_worse(worst, prm->lo[c] - val);
      worst = tg_worse(worst, val - prm->hi[c]);
    }
  }
  for (i = 1; i <= N + 1; ++i) {
    double g[TG_SEG_ROWS], group = 0.0;
    tg_segment_geom sg;
    tg_segment_geometry(&pts[3 * (i - 1)], &pts[3 * i], &sg);
    cost += prm->kappa * sg.ds * sg.ds;
    tg_segment_constraints(prm, i >= 2 ? &pts[3 * (i - 2)] : NULL, &pts[3 * (i - 1)],
                           &pts[3 * i], v[i - 1], v[i], sc->start[4], sc->start[5], g, NULL,
                           NULL);
    for (r = 0; r < TG_SEG_ROWS; ++r) group = tg_worse(group, g[r]);
    for (j = 0; j < sc->n_obstacles && prm->segment_clearance; ++j) {
      const tg_obstacle *o = &sc->obstacles[j];
      const double *a = &pts[3 * (i - 1)], *b = &pts[3 * i];
      const double level = tg_evaluation_level(prm, o, j);
      /* the screen is exact: a pair it skips has h > level all along */
      if (!tg_segment_near(o, a, b, t[i - 1], t[i], level, 0.0)) continue;
      group = tg_worse(group, level - tg_segment_min_clearance(o, a, b, t[i - 1], t[i], v[i - 1],
                                                                      v[i], NULL, NULL));
    }
    l1 += group;
    worst = tg_worse(worst, group);
  }
  for (i = 1; i <= N; ++i) {
    const double c_i = tg_spacing(&pts[3 * (i - 1)], &pts[3 * i], &pts[3 * (i + 1)], NULL);
    tg_segment_geom s1, s2;
    double scale;
    tg_segment_geometry(&pts[3 * (i - 1)], &pts[3 * i], &s1);
    tg_segment_geometry(&pts[3 * i], &pts[3 * (i + 1)], &s2);
    scale = s1.ds * s1.ds > s2.ds * s2.ds ? s1.ds * s1.ds : s2.ds * s2.ds;
    l1 += tg_violation(fabs(c_i));
    worst = tg_worse(worst, tg_is_finite(scale) ? fabs(c_i) / scale : TG_NONFINITE_VIOLATION);
  }
  /* A non-finite cost cannot be compared: it makes the point violated too. */
  if (!tg_is_finite(cost)) {
    cost = TG_NONFINITE_VIOLATION;
    worst = TG_NONFINITE_VIOLATION;
  }
  out->cost = cost;
  out->l1 = tg_violation(l1);
  out->worst = worst;
}
