/* The OCP's SCP subproblem written into the emitted QP (docs/ocp.md, "The
 * runtime SCP loop, first piece"): at a point (X, U, t_f) the linearised
 * defects, boundary conditions, node clearance and control rows, the
 * trust-region box and the convexified Eq. 3 cost go into tg_qp_data through
 * the position tables of tg_ocp_layout.h, with the functions of
 * tg_ocp_model.h. The loop around it (steps, trust-region update, merit, the
 * final check) is not written yet.
 *
 * Spec-dependent: compiled with one generated/<ocp spec>/ folder (its
 * tg_ocp_layout.h, tg_qp.h, tg_names.h), so it lives in runtime/ocp/, where
 * the geometric solvers' rule (every .c file of runtime/) does not pick it
 * up. Every name with linkage is renamed by the spec's tg_names.h.
 *
 * Unknowns as tg_ocp_model.h has them: x[6 (N+1)] node-major, u[3 (N+1)],
 * tf. C99, no dynamic memory, loops bounded by the sizes and the obstacle
 * count. */
#ifndef TG_OCP_SCP_H
#define TG_OCP_SCP_H

#include "tg_ocp_layout.h" /* first: tg_names.h */
#include "tg_qp.h"
#include "tg_model.h"
#include "tg_ocp_model.h"

/* What a subproblem needs besides the point. */
typedef struct {
  tg_params prm;          /* vehicle, control bounds, eps_c, standoff (tg_ocp_spec_params) */
  tg_ocp_weights weights; /* Table 5 */
  double trust_radius;    /* half-width of the box around the point (states' units, s for t_f) ... */
  double trust_scale[TG_OCP_NODE_UNKNOWNS + 1]; /* ... times this per node unknown (x y z v gamma psi a
                                                   omega_gamma omega_psi) and, last, t_f (defaults 1) */
  double penalty;         /* cost of every virtual control and slack */
  double proximal;        /* weight of (w - w0)^2 / 2 on every node unknown and t_f */
} tg_ocp_subproblem;

/* The spec's parameters (tg_ocp_layout.h's constants) and defaults: the
 * spec's trust radius and penalty, every trust scale 1, proximal weight 1e-6. */
void tg_ocp_default_subproblem(tg_ocp_subproblem *sp);

/* The obstacles of the clearance slots at a point: for every node 1..N the
 * TG_OCP_SLOTS obstacles of smallest margin h - level at the node's time
 * (ties: the lower index), slot_obstacle[(i - 1) TG_OCP_SLOTS + k], -1 for
 * an empty slot (fewer obstacles than slots). */
void tg_ocp_assign_slots(const tg_ocp_subproblem *sp, const tg_scenario *sc, const double *x, double tf,
                         int *slot_obstacle);

/* Fills every value of *qp at the point (x, u, tf): A, b, G, h, P, q in the
 * pattern of tg_qp.h. Returns 0, or 1 when a function of the point is not
 * finite (qp is then not usable). */
int tg_ocp_fill_qp(const tg_ocp_subproblem *sp, const tg_scenario *sc, const int *slot_obstacle, const double *x,
                   const double *u, double tf, tg_qp_data *qp);

/* The node unknowns and t_f of a QP solution w. */
void tg_ocp_unpack(const double *w, double *x, double *u, double *tf);

#endif
