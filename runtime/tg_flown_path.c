/* The flown path and its clearance (tg_flown_path.h). */
#include "tg_flown_path.h"

#include "tg_finite.h" /* refuses -ffast-math, like the rest of the runtime */
#include "tg_math.h"
#include "tg_model.h"

#include <math.h>

/* Below these Eq. 1 is not defined (gamma_dot divides by v, psi_dot by
 * v cos gamma): the flight has broken down. */
#define TG_FLOWN_MIN_SPEED 1e-9
#define TG_FLOWN_MIN_COS_GAMMA 1e-9

/* One segment's constant controls, with their trigonometry done once. */
typedef struct {
  double thrust_along;  /* T cos(alpha) */
  double thrust_normal; /* T sin(alpha) */
  double cl;            /* C_L = C_La alpha */
  double cos_bank, sin_bank;
} tg_flown_controls;

static void controls_of(const tg_vehicle *veh, double thrust, double bank, double alpha,
                        tg_flown_controls *c) {
  c->thrust_along = thrust * tg_cos(alpha);
  c->thrust_normal = thrust * tg_sin(alpha);
  c->cl = veh->cl_alpha * alpha;
  c->cos_bank = tg_cos(bank);
  c->sin_bank = tg_sin(bank);
}

/* Eq. 1 (problem.md Sec. 1), the verifier's FlightModel::derivative. */
static void rhs(const tg_vehicle *veh, const tg_flown_controls *c, const double s[6], double d[6]) {
  const double v = s[3];
  const double cg = tg_cos(s[4]), sg = tg_sin(s[4]), cp = tg_cos(s[5]), sp = tg_sin(s[5]);
  const double q = 0.5 * veh->air_density * v * v * veh->wing_area;
  const double lift = q * c->cl;
  const double drag = q * (veh->cd0 + veh->k_induced * c->cl * c->cl);
  const double normal = lift + c->thrust_normal;
  const double m = veh->mass;
  d[0] = v * cp * cg;
  d[1] = v * sp * cg;
  d[2] = v * sg;
  d[3] = (-drag + c->thrust_along - m * veh->gravity * sg) / m;
  d[4] = (normal * c->cos_bank - m * veh->gravity * cg) / (m * v);
  d[5] = normal * c->sin_bank / (m * v * cg);
}

void tg_flown_derivative(const tg_vehicle *veh, const double s[6], double thrust, double bank,
                         double alpha, double ds[6]) {
  tg_flown_controls c;
  controls_of(veh, thrust, bank, alpha, &c);
  rhs(veh, &c, s, ds);
}

/* A state Eq. 1 can go on from. */
static int flyable(const double s[6]) {
  int k;
  for (k = 0; k < 6; ++k)
    if (!tg_is_finite(s[k])) return 0;
  return s[3] > TG_FLOWN_MIN_SPEED && tg_cos(s[4]) > TG_FLOWN_MIN_COS_GAMMA;
}

/* One classical RK4 step of length h, in place. */
static void rk4_step(const tg_vehicle *veh, const tg_flown_controls *c, double s[6], double h) {
  double k1[6], k2[6], k3[6], k4[6], y[6];
  int k;
  rhs(veh, c, s, k1);
  for (k = 0; k < 6; ++k) y[k] = s[k] + 0.5 * h * k1[k];
  rhs(veh, c, y, k2);
  for (k = 0; k < 6; ++k) y[k] = s[k] + 0.5 * h * k2[k];
  rhs(veh, c, y, k3);
  for (k = 0; k < 6; ++k) y[k] = s[k] + h * k3[k];
  rhs(veh, c, y, k4);
  for (k = 0; k < 6; ++k) s[k] += h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
}

/* Steps on a segment of duration dt: the smallest n <= TG_FLOWN_MAX_STEPS
 * with dt / n <= TG_FLOWN_STEP, else TG_FLOWN_MAX_STEPS. */
static int steps_for(double dt) {
  const double r = dt / TG_FLOWN_STEP;
  if (!(r >= 0.0)) return 1; /* NaN or negative: the caller stops */
  if (r >= (double)(TG_FLOWN_MAX_STEPS - 1)) return TG_FLOWN_MAX_STEPS;
  return (int)r + 1;
}

/* Stored per state: x y z v gamma psi, then the velocity dx/dt dy/dt dz/dt. */
static void store(double *slot, const double s[6]) {
  const double cg = tg_cos(s[4]);
  int k;
  for (k = 0; k < 6; ++k) slot[k] = s[k];
  slot[6] = s[3] * tg_cos(s[5]) * cg;
  slot[7] = s[3] * tg_sin(s[5]) * cg;
  slot[8] = s[3] * tg_sin(s[4]);
}

/* The position at fraction u in [0, 1] of the step from state a to state b
 * of length h (cubic Hermite). */
static void hermite(const double *a, const double *b, double h, double u, double p[3]) {
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0, h10 = u3 - 2.0 * u2 + u;
  const double h01 = -2.0 * u3 + 3.0 * u2, h11 = u3 - u2;
  int k;
  for (k = 0; k < 3; ++k) p[k] = h00 * a[k] + h10 * h * a[6 + k] + h01 * b[k] + h11 * h * b[6 + k];
}

/* Box of the step's Bezier control points a, a + h va / 3, b - h vb / 3, b:
 * the Hermite curve lies in it (convex hull property). */
static void step_box(const double *a, const double *b, double h, double lo[3], double hi[3]) {
  int k;
  for (k = 0; k < 3; ++k) {
    const double c[4] = {a[k], a[k] + h * a[6 + k] / 3.0, b[k] - h * b[6 + k] / 3.0, b[k]};
    int m;
    lo[k] = hi[k] = c[0];
    for (m = 1; m < 4; ++m) {
      if (c[m] < lo[k]) lo[k] = c[m];
      if (c[m] > hi[k]) hi[k] = c[m];
    }
  }
}

/* 0 when every point of the box [lo, hi] is provably at h > level of obs at
 * every time in [ta, tb] (S <= e^level needs |x_k - c_k| <= w_k =
 * a_k e^(level / p_k) on every axis; the centre moves on a straight line, so
 * over [ta, tb] it stays in the box of its two ends; w inflated against
 * rounding); 1 when it may not be, also for any NaN. */
static int box_near(const tg_obstacle *obs, const double w[3], const double lo[3], const double hi[3],
                    double ta, double tb) {
  int k;
  for (k = 0; k < 3; ++k) {
    const double ca = obs->center[k] + obs->velocity[k] * ta;
    const double cb = obs->center[k] + obs->velocity[k] * tb;
    const double c_lo = ca < cb ? ca : cb, c_hi = ca < cb ? cb : ca;
    const double scale = 1.0 + fabs(lo[k]) + fabs(hi[k]) + fabs(c_lo) + fabs(c_hi);
    const double ws = w[k] * (1.0 + 1e-9) + 1e-12 * scale;
    /* NaN anywhere fails both tests: may be near */
    if (lo[k] - c_hi > ws || hi[k] - c_lo < -ws) return 0;
  }
  return 1;
}

/* h of obs on the step a -> b (length h, from time t0) at fraction u. */
static double clearance_on_step(const tg_obstacle *obs, const double *a, const double *b, double h,
                                double t0, double u) {
  double p[3];
  hermite(a, b, h, u, p);
  return tg_obstacle_clearance(obs, p, t0 + h * u, NULL);
}

/* The smallest h of obs over one step: samples, then golden section on the
 * bracket of the smallest. A NaN is returned as NaN. *u_out its fraction. */
static double step_minimum(const tg_obstacle *obs, const double *a, const double *b, double h,
                           double t0, double *u_out) {
  const double golden = 0.6180339887498949;
  double best_h = 0.0, best_u = 0.0, lo, hi, x1, x2, h1, h2;
  int k, it;
  for (k = 0; k <= TG_FLOWN_GRID; ++k) {
    const double u = (double)k / (double)TG_FLOWN_GRID;
    const double v = clearance_on_step(obs, a, b, h, t0, u);
    if (tg_is_nan(v)) return v;
    if (k == 0 || v < best_h) {
      best_h = v;
      best_u = u;
    }
  }
  lo = best_u - 1.0 / TG_FLOWN_GRID;
  hi = best_u + 1.0 / TG_FLOWN_GRID;
  if (lo < 0.0) lo = 0.0;
  if (hi > 1.0) hi = 1.0;
  x1 = hi - golden * (hi - lo);
  x2 = lo + golden * (hi - lo);
  h1 = clearance_on_step(obs, a, b, h, t0, x1);
  h2 = clearance_on_step(obs, a, b, h, t0, x2);
  for (it = 0; it < TG_FLOWN_GOLDEN_STEPS; ++it) {
    if (tg_is_nan(h1) || tg_is_nan(h2)) return tg_is_nan(h1) ? h1 : h2;
    if (h1 < h2) {
      hi = x2;
      x2 = x1;
      h2 = h1;
      x1 = hi - golden * (hi - lo);
      h1 = clearance_on_step(obs, a, b, h, t0, x1);
    } else {
      lo = x1;
      x1 = x2;
      h1 = h2;
      x2 = lo + golden * (hi - lo);
      h2 = clearance_on_step(obs, a, b, h, t0, x2);
    }
  }
  if (tg_is_nan(h1) || tg_is_nan(h2)) return tg_is_nan(h1) ? h1 : h2;
  if (h1 < best_h) {
    best_h = h1;
    best_u = x1;
  }
  if (h2 < best_h) {
    best_h = h2;
    best_u = x2;
  }
  *u_out = best_u;
  return best_h;
}

/* The smaller, a NaN in either winning (it must never be dropped). */
static double min_keep_nan(double a, double b) {
  if (tg_is_nan(a)) return a;
  if (tg_is_nan(b)) return b;
  return b < a ? b : a;
}

/* Clearance of the flown segment i, states S[0 .. n] (stride 9) at times
 * ta + k h (the last one at tb exactly), against every obstacle. */
static void analyse_segment(const tg_obstacle *obstacles, int n_obstacles, double level, const double *S,
                            int n, double h, double ta, double tb, int i, double *obstacle_min_h,
                            tg_flown_summary *out) {
  double seg_lo[3], seg_hi[3];
  int j, k, c;
  for (c = 0; c < 3; ++c) seg_lo[c] = seg_hi[c] = S[c];
  for (k = 0; k < n; ++k) {
    double lo[3], hi[3];
    step_box(&S[9 * k], &S[9 * (k + 1)], h, lo, hi);
    for (c = 0; c < 3; ++c) {
      if (!(lo[c] >= seg_lo[c])) seg_lo[c] = lo[c]; /* a NaN is taken: then "near" */
      if (!(hi[c] <= seg_hi[c])) seg_hi[c] = hi[c];
    }
  }
  for (j = 0; j < n_obstacles; ++j) {
    const tg_obstacle *o = &obstacles[j];
    double w[3], seg_min = HUGE_VAL;
    for (c = 0; c < 3; ++c) w[c] = o->semi_axes[c] * tg_exp(level / o->exponents[c]);
    if (!box_near(o, w, seg_lo, seg_hi, ta, tb)) continue;
    for (k = 0; k < n; ++k) {
      const double *a = &S[9 * k], *b = &S[9 * (k + 1)];
      const double t0 = ta + h * k, t1 = k + 1 == n ? tb : ta + h * (k + 1);
      double lo[3], hi[3], u = 0.0, m;
      step_box(a, b, h, lo, hi);
      if (!box_near(o, w, lo, hi, t0, t1)) continue;
      ++out->searched;
      m = step_minimum(o, a, b, h, t0, &u);
      if (tg_is_nan(m) || m < seg_min) {
        seg_min = m;
        if (tg_is_nan(out->min_h) || !(m >= out->min_h)) {
          out->min_h = m;
          out->min_obstacle = j;
          out->min_segment = i;
          out->min_time = t0 + h * u;
        }
        if (tg_is_nan(m)) break;
      }
    }
    if (obstacle_min_h) obstacle_min_h[j] = min_keep_nan(obstacle_min_h[j], seg_min);
  }
}

int tg_flown_path(const tg_vehicle *veh, const double start[6], const tg_point *points, int n_total,
                  const tg_obstacle *obstacles, int n_obstacles, double screen_level,
                  double *obstacle_min_h, double *scratch, tg_flown_summary *out) {
  double s[6];
  int i, j, k;
  if (!out) return 0;
  out->ok = 0;
  out->broke_segment = 0;
  out->min_h = HUGE_VAL;
  out->min_obstacle = out->min_segment = -1;
  out->min_time = 0.0;
  out->steps = out->searched = 0;
  if (!veh || !start || !points || !scratch || n_total < 2 || n_obstacles < 0 ||
      (n_obstacles > 0 && !obstacles))
    return 0;
  for (k = 0; k < 6; ++k) out->end_state[k] = s[k] = start[k];
  if (obstacle_min_h)
    for (j = 0; j < n_obstacles; ++j) obstacle_min_h[j] = HUGE_VAL;
  if (!flyable(s)) {
    out->broke_segment = 1;
    return 0;
  }
  for (i = 1; i < n_total; ++i) {
    const tg_point *from = &points[i - 1];
    const double ta = from->t, tb = points[i].t, dt = tb - ta;
    const int n = steps_for(dt);
    const double h = dt / n;
    tg_flown_controls c;
    int done = 0;
    if (!(tg_is_finite(dt) && dt >= 0.0)) {
      out->broke_segment = i;
      return 0;
    }
    controls_of(veh, from->thrust, from->bank, from->alpha, &c);
    store(&scratch[0], s);
    for (k = 0; k < n; ++k) {
      rk4_step(veh, &c, s, h);
      ++out->steps;
      if (!flyable(s)) break;
      store(&scratch[9 * (k + 1)], s);
      ++done;
    }
    /* what was flown until a breakdown still counts */
    if (done > 0) analyse_segment(obstacles, n_obstacles, screen_level, scratch, done, h, ta,
                                  done == n ? tb : ta + h * done, i, obstacle_min_h, out);
    for (k = 0; k < 6; ++k) out->end_state[k] = scratch[9 * done + k];
    if (done < n) {
      out->broke_segment = i;
      return 0;
    }
  }
  out->ok = 1;
  return 1;
}
