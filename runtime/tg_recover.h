/* Control recovery (problem.md Sec. 3, "Recovering the trajectory").
 *
 * From the points' x, y, z, v alone, fill in everything else a trajectory
 * file carries: times (Eqs. 12-13), angles (Eqs. 14-15), the simplified
 * controls (Eqs. 16-18) and the original controls thrust, bank, alpha, found
 * by solving Eq. 9 with Newton's method started from Eq. 10.
 *
 * C99, no dynamic memory, no recursion, every loop has a fixed bound.
 * Bounds are NOT checked here: the verifier does that.
 */
#ifndef TG_RECOVER_H
#define TG_RECOVER_H

#include "tg_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Newton on Eq. 9: at most this many iterations per segment, and at most
 * TG_RECOVER_MAX_HALVINGS step halvings per iteration. */
#define TG_RECOVER_MAX_NEWTON 50
#define TG_RECOVER_MAX_HALVINGS 30

/* Return codes. */
#define TG_RECOVER_OK 0
#define TG_RECOVER_BAD_INPUT (-1) /* NULL pointer, n_total < 2, bad vehicle */
/* A code c <= -2 means segment s = -1 - c (1 ... N+1, the segment from
 * P_{s-1} to P_s) was the FIRST whose recovery failed: zero length, a
 * non-positive speed sum, a (near) vertical segment, or Newton on Eq. 9 not
 * converging. All other segments are still filled in. */
#define TG_RECOVER_FAILED_SEGMENT(code) (-1 - (code))

/* points: P_0 ... P_{n_total-1} (n_total = N + 2). Reads x, y, z, v of every
 * point except v of the last one, which is set to v of the one before
 * (problem.md Sec. 3 choice, v_{N+1} := v_N). Writes t, gamma, psi, a,
 * omega_gamma, omega_psi, thrust, bank, alpha of every point.
 *
 * Conventions (formats.md): points[i] holds the state at P_i, i.e. t_i and the
 * angles gamma_i, psi_i of the segment that ARRIVES at P_i (P_0 carries gamma0
 * and psi0), and the controls of the segment i+1 that LEAVES P_i; the last
 * point repeats the controls of segment N+1.
 *
 * Eq. 9 for segment i is solved at the segment's MIDPOINT state
 * vbar_i = (v_{i-1} + v_i)/2, gbar_i = (gamma_{i-1} + gamma_i)/2
 * (gamma_0 = gamma0): a constant control flown along the segment then
 * tracks the plan far better than one solved at the end state. The SCP
 * enforces the bounds at that same state (tg_segment_constraints), so
 * the recovered (thrust, bank, alpha) lie within their bounds.
 *
 * Newton stops when every residual of Eq. 9 is below 1e-12 (1 + |target|).
 * When it fails, the segment gets the iterate with the smallest residual.
 * Returns TG_RECOVER_OK, TG_RECOVER_BAD_INPUT or a failed-segment code. */
int tg_recover(tg_point *points, int n_total, const tg_vehicle *veh,
               double gamma0, double psi0);

/* Eq. 9 solved at one state (v, gamma), as tg_recover does for a segment at
 * its midpoint: original[3] = {thrust, bank, alpha} that give the simplified
 * controls simplified[3] = {a, omega_gamma, omega_psi}. For the OCP's nodes,
 * whose controls belong to the node's own state (docs/ocp.md). Returns
 * TG_RECOVER_OK when Newton converged; otherwise 1 (original holds the
 * iterate of smallest residual). */
int tg_recover_node_controls(const tg_vehicle *veh, double v, double gamma, const double simplified[3],
                             double original[3]);

/* Eq. 9 itself: the simplified controls (a, omega_gamma, omega_psi) produced
 * by (thrust, bank, alpha) at speed v and path angle gamma. Exposed for
 * tests and for the runtime's own checks. out[3] = {a, omega_gamma,
 * omega_psi}. */
void tg_recover_simplified_controls(const tg_vehicle *veh, double v,
                                    double gamma, double thrust, double bank,
                                    double alpha, double out[3]);

#ifdef __cplusplus
}
#endif

#endif
