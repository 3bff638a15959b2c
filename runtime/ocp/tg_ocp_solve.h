/* The OCP's SCP loop (docs/ocp.md, "The SCP loop"): from a start point (the
 * cold straight line, or a geometric trajectory by PCHIP) it solves the
 * LGL-collocated simplified optimal-control problem (problem.md Sec. 4) by
 * exact-penalty (l1) sequential convex programming around the emitted QP:
 * slots assigned at every iterate, the subproblem of tg_ocp_scp.h, a box
 * trust region judged by the ratio of the merit's actual to predicted
 * decrease, and a final check of every constraint at every node for every
 * obstacle before "feasible" is claimed.
 *
 * Spec-dependent like tg_ocp_scp.c (generated/<ocp spec>/ headers); every
 * name with linkage is renamed by the spec's tg_names.h. C99, caller-owned
 * workspace, no dynamic memory, every loop bounded (TG_OCP_MAX_ITERATIONS_BOUND
 * SCP iterations, the QP solver's own bound per QP). */
#ifndef TG_OCP_SOLVE_H
#define TG_OCP_SOLVE_H

#include <stddef.h>

#include "tg_ocp_scp.h" /* first: tg_names.h */
#include "tg_ocp_start.h"
#include "tg_ocp_types.h"
#include "tg_types.h"

/* The most SCP iterations a solve may ask for (max_iterations is clipped to it). */
#define TG_OCP_MAX_ITERATIONS_BOUND 200
/* The most points a warm start's geometric trajectory may have. */
#define TG_OCP_WARM_MAX_POINTS 256

/* The whole state of a solve; the caller owns it (tg_ocp_workspace_size
 * bytes, any alignment of a double). Not initialised by the caller. */
typedef struct {
  tg_qp_workspace qp;
  tg_qp_data data;
  tg_qp_settings qp_settings;
  tg_ocp_subproblem sp;
  int slots[TG_OCP_N * (TG_OCP_SLOTS > 0 ? TG_OCP_SLOTS : 1)];
  /* the iterate, the trial, the best point passing the final check, the least violating */
  double x[TG_OCP_NX * TG_OCP_NODES], u[TG_OCP_NU * TG_OCP_NODES], tf;
  double tx[TG_OCP_NX * TG_OCP_NODES], tu[TG_OCP_NU * TG_OCP_NODES], ttf;
  double fx[TG_OCP_NX * TG_OCP_NODES], fu[TG_OCP_NU * TG_OCP_NODES], ftf;
  double bx[TG_OCP_NX * TG_OCP_NODES], bu[TG_OCP_NU * TG_OCP_NODES], btf;
  /* the verified point a between-node repair round started from, and the
   * raised clearance levels of the rounds (added to the spec's, per obstacle) */
  double kx[TG_OCP_NX * TG_OCP_NODES], ku[TG_OCP_NU * TG_OCP_NODES], ktf;
  double level_extra[TG_OCP_CAPACITY];
  double defect[TG_OCP_NX * TG_OCP_NODES];
  double w0[TG_QP_N]; /* the iterate as QP unknowns, slacks 0 */
  double warm_scratch[TG_OCP_WARM_SCRATCH_DOUBLES(TG_OCP_WARM_MAX_POINTS)];
} tg_ocp_workspace;

#define TG_OCP_WORKSPACE_BYTES sizeof(tg_ocp_workspace)
size_t tg_ocp_workspace_size(void);

/* The spec's SCP settings (tg_ocp_layout.h) and the loop's defaults. */
void tg_ocp_default_settings(tg_ocp_settings *s);

/* N + 1, the number of nodes a solve returns. */
int tg_ocp_nodes(void);

/* Solves from a start point: warm = NULL (or n_warm = 0) the cold start
 * (tg_ocp_cold_start, approach 1), else the geometric trajectory
 * warm[0 .. n_warm-1] by PCHIP (tg_ocp_warm_start, approach 3; n_warm at
 * most TG_OCP_WARM_MAX_POINTS). settings NULL: the defaults. ws: bytes of
 * memory at least tg_ocp_workspace_size(). Writes the TG_OCP_NODES nodes
 * (node i: t_i, the state, U_i as a, omega_gamma, omega_psi, and the
 * original controls recovered from U_i at the node's own state by Eq. 9)
 * and *info; info->status is TG_OCP_STATUS_FEASIBLE only when the final
 * check passed at the returned nodes. Returns info->status. Same inputs,
 * same bits. */
int tg_ocp_solve_with(void *ws, size_t bytes, const tg_ocp_settings *settings, const tg_scenario *sc,
                      const tg_point *warm, int n_warm, tg_point *nodes, tg_ocp_info *info);

/* The final check of a point (x, u, tf) against formats.md's claim for OCP
 * files: X_0 = start, node N's position = goal, the state bounds and
 * final_time, the clearance of every obstacle at every node at its time,
 * the node control rows, Eq. 9's recovery converging with thrust, bank and
 * alpha in their bounds (written to thrust, bank, alpha: NULL for none),
 * every |defect| <= defect_tolerance. *defect_max and *max_violation get the
 * largest defect and the largest other violation. Returns 1 when it passes. */
int tg_ocp_final_check(const tg_ocp_settings *s, const tg_scenario *sc, const double *x, const double *u,
                       double tf, double *thrust, double *bank, double *alpha, double *defect_max,
                       double *max_violation);

/* "feasible", "infeasible", "iteration_limit", "qp_failure", "bad_input",
 * "budget_spent", "unknown". */
const char *tg_ocp_status_name(int status);

#endif
