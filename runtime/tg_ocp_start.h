/* Starting points of the optimal-control problem (docs/ocp.md): the cold
 * start, the paper's straight line (approach 1), and the warm start from a
 * geometric trajectory by PCHIP (approach 3). Both fill node-major states
 * x[6 (N+1)], controls u[3 (N+1)] and t_f in tg_ocp_model.h's layout.
 *
 * C99, caller-owned memory, no dynamic memory, loops bounded by N and the
 * number of points; uses sqrt and the runtime's atan2 (tg_math.h). */
#ifndef TG_OCP_START_H
#define TG_OCP_START_H

#include "tg_ocp_model.h"
#include "tg_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The straight line from the scenario's start to its goal: node i at
 * start + (tau_i + 1)/2 (goal - start) (node N at the goal exactly), flown
 * at the start speed, so t_f = |goal - start| / v0, clipped to
 * [tf_lo, tf_hi] (the speed then follows: |goal - start| / t_f); the path
 * angle and heading of the line; controls 0; node 0 is the start state
 * exactly (its gamma0, psi0 too). Returns 0, or 1 when the start and the
 * goal coincide or an input is not finite (nothing usable is written then). */
int tg_ocp_cold_start(const tg_lgl_grid *g, const tg_scenario *sc, double tf_lo, double tf_hi, double *x,
                      double *u, double *tf);

/* How the warm start gets the controls at the nodes. */
enum {
  TG_OCP_WARM_CONTROLS_KNOTS = 0, /* PCHIP of the points' a, omega_gamma, omega_psi (the paper) */
  TG_OCP_WARM_CONTROLS_SLOPES = 1 /* the slopes of the interpolated v, gamma, psi: consistent with the states */
};

/* Scratch the warm start needs, in doubles, for n points. */
#define TG_OCP_WARM_SCRATCH_DOUBLES(n_points) (3 * (n_points))

/* The trajectory pts[0 .. n_points-1] (times strictly increasing from
 * pts[0].t, as a solve returns them; formats.md's points, P_0 ... P_{N+1})
 * interpolated onto the node times t_i = t_f (tau_i + 1)/2, t_f = the last
 * point's time minus the first's (times are taken relative to pts[0].t):
 * each of x, y, z, v, gamma, psi by PCHIP (tg_pchip.h), psi unwrapped along
 * the points first (so no +-pi jump is interpolated; the nodes' psi stay
 * continuous and may leave (-pi, pi]); the controls as `controls` says.
 * Nodes 0 and N are the first and last points' states exactly (psi up to
 * the unwrapping's multiple of 2 pi).
 * scratch: TG_OCP_WARM_SCRATCH_DOUBLES(n_points) doubles. Returns 0 or the
 * TG_PCHIP_* status of the first quantity that could not be interpolated
 * (fewer than 2 points, times not increasing, a non-finite value), or
 * TG_PCHIP_TOO_FEW for an unknown `controls`. */
int tg_ocp_warm_start(const tg_lgl_grid *g, const tg_point *pts, int n_points, int controls, double *scratch,
                      double *x, double *u, double *tf);

#ifdef __cplusplus
}
#endif

#endif
