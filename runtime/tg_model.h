/* The geometric problem's functions (problem.md Sec. 3) with analytic
 * derivatives: segment kinematics (Eqs. 12-18), the Table 4 bounds, equal
 * spacing (Eq. 20), obstacle clearance (Eqs. 2, 21) and the robustness term
 * (Eq. 7). Independent of the spec's sizes, so host tests can call them.
 *
 * C99, no dynamic memory, no recursion, fixed loop bounds; uses libm. */
#ifndef TG_MODEL_H
#define TG_MODEL_H

#include "tg_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Everything of the spec the functions need (sizes excluded). */
typedef struct {
  int n_points; /* N */
  double mass, air_density, wing_area, gravity, cd0, cl_alpha, k_induced;
  double alpha_max, bank_max, thrust_max;
  double lo[4], hi[4]; /* state bounds of x y z v */
  double gamma_lo, gamma_hi;
  double kappa, beta, eta, robustness;
  double eps_s, eps_c;
  double standoff; /* metres from every body the clearance must also keep (spec "standoff") */
  int segment_clearance; /* 1: the segments' clearance counts too (the runtime's setting) */
  /* NULL, or per obstacle a level added to tg_clearance_level in tg_evaluate:
   * the flown-path repair's raised levels (docs/scp_subproblem.md, "The flown
   * path"); NULL gives the geometric problem's own levels. */
  const double *level_extra;
} tg_params;

/* Local variables of a segment's derivatives, in this order. */
enum { TG_L_PREV2 = 0, TG_L_PREV = 3, TG_L_CUR = 6, TG_L_VPREV = 9, TG_L_VCUR = 10,
       TG_SEG_LOCALS = 11, TG_SEG_ROWS = 8 };

/* Segment from a to b (Eqs. 12, 14, 15) and the derivatives of its length,
 * path angle and heading with respect to d = b - a. */
typedef struct {
  double ds, gamma, psi;
  double d_ds[3], d_gamma[3], d_psi[3];
} tg_segment_geom;
void tg_segment_geometry(const double a[3], const double b[3], tg_segment_geom *out);

/* Rows 2..7 of the segment constraints (below) at one state (v, gamma), for
 * the segment's simplified controls (acc, wg, wp), as g <= 0: a_lo - acc,
 * acc - a_hi, wg_lo - wg, wg - wg_hi, -wp_hi - wp, wp - wp_hi, with Table 4's
 * bounds at (v, gamma), except that exact_thrust = 1 replaces a_lo, a_hi by
 * the thrust bounds a_lo*, a_hi*(v, gamma, wg, wp) of docs/control_bounds.md
 * (Eq. 9 solved at (v, gamma) then needs 0 <= thrust <= T_max). Partials
 * with respect to v, gamma, wg, wp; d/d acc is -1 (row 2), +1 (row 3). */
typedef struct {
  double g[6];
  double d_v[6], d_gamma[6], d_wg[6], d_wp[6];
} tg_state_rows;
void tg_control_rows(const tg_params *prm, double v, double gamma, double acc, double wg,
                     double wp, int exact_thrust, tg_state_rows *out);

/* The 8 constraints of the segment from a = P_{i-1} to b = P_i, as g <= 0:
 * gamma_lo - gamma, gamma - gamma_hi, a_lo - a, a - a_hi,
 * wg_lo - omega_gamma, omega_gamma - wg_hi, -wp_hi - omega_psi,
 * omega_psi - wp_hi. Rows 2..7 are each max(end, mid): "end" is the row
 * with Table 4's bounds at (vb, gamma_i) (formats.md's "feasible"), "mid"
 * the same row at the midpoint state (vbar, gbar) = ((va + vb)/2,
 * (gamma_{i-1} + gamma_i)/2) where tg_recover solves Eq. 9, with a_lo, a_hi
 * there replaced by the thrust bounds a_lo*, a_hi*(v, gamma, omega_gamma,
 * omega_psi); so the recovered thrust, bank and alpha lie in their bounds
 * (docs/control_bounds.md). The Jacobian row is the larger one's (ties: end).
 * prev = P_{i-2}, or NULL for the first segment: then gamma0, psi0 are the
 * previous angles. jac (may be NULL): [8][TG_SEG_LOCALS] wrt
 * (P_{i-2}, P_{i-1}, P_i, v_{i-1}, v_i). kin (may be NULL): {a, omega_gamma,
 * omega_psi}. */
void tg_segment_constraints(const tg_params *prm, const double *prev, const double a[3],
                            const double b[3], double va, double vb, double gamma0,
                            double psi0, double g[TG_SEG_ROWS],
                            double jac[TG_SEG_ROWS][TG_SEG_LOCALS], double kin[3]);

/* Equal spacing of Eq. 20: c = |p2 - p1|^2 - |p1 - p0|^2 and dc/d(p0, p1, p2). */
double tg_spacing(const double p0[3], const double p1[3], const double p2[3], double grad[9]);

/* Flight time of the segment a -> b (Eq. 13), dt = 2 |b - a| / (va + vb), and
 * its derivatives wrt (a, b, va, vb) in grad[8] (may be NULL). */
double tg_segment_time(const double a[3], const double b[3], double va, double vb, double grad[8]);

/* The clearance level obstacle obs asks for, eps_j = max(eps_s, m_j): m_j
 * turns the metric standoff d = prm->standoff into h, so that h >= eps_j
 * keeps every point at least d from the body (docs/scp_subproblem.md,
 * "Standoff"): p ln(1 + d/a_min) when the three exponents are equal,
 * ln 2 + p_max ln(1 + d/a_min) otherwise; eps_s when d = 0. */
double tg_clearance_level(const tg_params *prm, const tg_obstacle *obs);

/* The level tg_evaluate asks of obstacle j: tg_clearance_level, plus
 * prm->level_extra[j] when prm->level_extra is not NULL. */
double tg_evaluation_level(const tg_params *prm, const tg_obstacle *obs, int j);

/* dh/dt at fixed p: the obstacle's centre moves, dh/dt = -dh/dp . v_o. */
double tg_clearance_rate(const tg_obstacle *obs, const double grad_h[3]);

/* Clearance h = ln S of Eq. 2 at point p, time t (computed as a log-sum-exp so
 * nothing overflows; |(p - c)/a| is floored at 1e-9), and dh/dp with t held
 * fixed (grad may be NULL). */
double tg_obstacle_clearance(const tg_obstacle *obs, const double p[3], double t, double grad[3]);

/* For p inside the level set {h < level} at time t: walk from p along the
 * unit direction u to the level set (bisection; the end kept is on or just
 * outside it, so the half-space below is conservative). q = exit point,
 * normal = unit outward normal of the level set at q. Since the level set
 * is convex, every point of {normal . (x - q) >= 0} has h >= level: a
 * linear clearance constraint that is valid however deep p is. Returns 0
 * (q, normal untouched) when no exit is found within a few obstacle sizes. */
int tg_clearance_exit(const tg_obstacle *obs, const double p[3], double t, const double u[3],
                      double level, double q[3], double normal[3]);

/* Robustness term of one obstacle, phi(S) = weight (exp(1/S) - 1) for S >= 1,
 * extended below S = 1 by its quadratic Taylor polynomial in S (same value,
 * slope and curvature at S = 1; feasible points have S >= e^eps_s > 1, so the
 * extension never changes the cost there) so it stays bounded inside obstacles.
 * Input h = ln S and dh/dp. grad = d phi/dp; hess = phi''(S) dS/dp dS/dp'
 * (the PSD part; the dropped phi'(S) Hess S is NSD). grad, hess may be NULL. */
double tg_robustness(double weight, double h, const double grad_h[3], double grad[3],
                     double hess[9]);

/* Times t_i (Eq. 13) of pts[n_total][3], speeds v[n_total]. */
void tg_point_times(const double *pts, const double *v, int n_total, double *t);

/* J_G (Eq. 19) and the violations of every constraint at the true times:
 * l1 = sum over groups (point clearance: max over obstacles; segment: max of
 * its 8 rows and, with prm->segment_clearance, of eps_s minus each
 * obstacle's smallest clearance along it (tg_segment_clearance.h); spacing: |c_i|) of the group's violation, the measure the SCP
 * merit uses; worst = the largest formats.md measure (absolute, except the
 * relative spacing), the segment rows taken as tg_segment_constraints gives
 * them (with the midpoint rows: stricter than formats.md).
 * pts[N+2][3], v[N+2] (v[N+1] must equal v[N]).
 * frozen_t: NULL for the true times (computed into t_scratch), else the times
 * at which to place moving obstacles (the SCP's model holds t fixed). */
typedef struct {
  double cost, l1, worst;
} tg_evaluation;
void tg_evaluate(const tg_params *prm, const tg_scenario *sc, const double *pts,
                 const double *v, double *t_scratch, const double *frozen_t,
                 tg_evaluation *out);

#ifdef __cplusplus
}
#endif

#endif
