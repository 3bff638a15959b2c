/* The optimal-control problem's functions at the LGL nodes (problem.md
 * Sec. 4, docs/ocp.md), with analytic derivatives: the simplified dynamics
 * (Eq. 8), the collocation defects D X - (t_f/2) f(X, U), the cost of Eq. 3
 * by LGL quadrature, and clearance at a node's time. The node times are
 * t_i = t_f (tau_i + 1) / 2 (t_0 = 0), so every moving obstacle, and so the
 * cost and the clearance, depend on t_f too.
 *
 * Unknowns, node-major: state X_i = (x, y, z, v, gamma, psi) at
 * x[TG_OCP_NX i + k], simplified control U_i = (a, omega_gamma, omega_psi)
 * at u[TG_OCP_NU i + k], i = 0..N; and t_f. Independent of the spec's
 * sizes (N is an argument), so host tests can call them.
 *
 * C99, no dynamic memory, no recursion, loops bounded by N and the obstacle
 * count; uses the runtime's own sin and cos (tg_math.h). */
#ifndef TG_OCP_MODEL_H
#define TG_OCP_MODEL_H

#include "tg_model.h"
#include "tg_types.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { TG_OCP_X = 0, TG_OCP_Y = 1, TG_OCP_Z = 2, TG_OCP_V = 3, TG_OCP_GAMMA = 4, TG_OCP_PSI = 5,
       TG_OCP_NX = 6 };
enum { TG_OCP_A = 0, TG_OCP_WG = 1, TG_OCP_WP = 2, TG_OCP_NU = 3 };

/* The LGL grid of degree n (n + 1 nodes), as the generator computes it
 * (generator/ocp/lgl.hpp): tau[n+1] ascending from -1 to 1, weights w[n+1],
 * differentiation matrix d[(n+1)(n+1)] row-major. */
typedef struct {
  int n;
  const double *tau, *w, *d;
} tg_lgl_grid;

/* Table 5: the weights of Eq. 3. */
typedef struct {
  double beta, eta, robustness;
} tg_ocp_weights;

/* Eq. 8: f = (v cos psi cos gamma, v sin psi cos gamma, v sin gamma, a,
 * omega_gamma, omega_psi). fx (may be NULL) = df/dX, row-major [6][6];
 * fu (may be NULL) = df/dU, [6][3]. */
void tg_ocp_dynamics(const double x[TG_OCP_NX], const double u[TG_OCP_NU], double f[TG_OCP_NX],
                     double fx[TG_OCP_NX * TG_OCP_NX], double fu[TG_OCP_NX * TG_OCP_NU]);

/* t_i = t_f (tau_i + 1) / 2. */
double tg_ocp_node_time(double tau, double tf);

/* The defects, node-major: defect[6 i + k] = sum_j D_ij X_{j,k} - (tf/2) f_k(X_i, U_i). */
void tg_ocp_defects(const tg_lgl_grid *g, const double *x, const double *u, double tf, double *defect);

/* Node i's defect rows (6) depend on X_j through D_ij (times the identity,
 * constant) and, at j = i only, through -(tf/2) f(X_i, U_i), whose
 * derivatives are: jx = -(tf/2) df/dX [6][6], ju = -(tf/2) df/dU [6][3],
 * jt = d/dtf = -f/2 [6]. The full Jacobian is the sum of the two parts. */
void tg_ocp_defect_node_jacobian(const double x[TG_OCP_NX], const double u[TG_OCP_NU], double tf,
                                 double jx[TG_OCP_NX * TG_OCP_NX], double ju[TG_OCP_NX * TG_OCP_NU],
                                 double jt[TG_OCP_NX]);

/* Eq. 3's integrand at state x and time t: beta (y - y_d)^2 + eta (z - z_d)^2
 * + the robustness term of every obstacle (Eq. 7, tg_robustness: bounded
 * inside obstacles). grad_p (may be NULL): d/d(x, y, z); d_t (may be NULL):
 * d/dt, through the moving obstacles' centres. */
double tg_ocp_running_cost(const tg_ocp_weights *wt, const tg_scenario *sc, const double x[TG_OCP_NX],
                           double t, double grad_p[3], double *d_t);

/* Eq. 3 by LGL quadrature, J = (tf/2) sum_i w_i L(X_i, t_i). gx (may be
 * NULL): dJ/dX, node-major [6 (n+1)] (zero but for x, y, z); g_tf (may be
 * NULL): dJ/dtf, with t_i's dependence on tf. */
double tg_ocp_cost(const tg_lgl_grid *g, const tg_ocp_weights *wt, const tg_scenario *sc, const double *x,
                   double tf, double *gx, double *g_tf);

/* Clearance of obstacle obs at node position p, at the node time
 * tf (tau + 1)/2: h = ln S (Eq. 2), its gradient wrt p (grad_p, may be NULL)
 * and its derivative wrt tf (d_tf, may be NULL). Row h >= level of Eq. 5. */
double tg_ocp_node_clearance(const tg_obstacle *obs, const double p[3], double tau, double tf,
                             double grad_p[3], double *d_tf);

/* The control bounds of one node as g <= 0, in tg_control_rows's order
 * (tg_model.h): a_lo - a, a - a_hi, wg_lo - omega_gamma, omega_gamma - wg_hi,
 * -wp_hi - omega_psi, omega_psi - wp_hi, at the node's own state (v, gamma).
 * Rows 0 and 1 are each the larger of Table 4's row and the exact-thrust row
 * (ties: Table 4), so that the thrust Eq. 9 gives at the node lies in
 * [0, T_max] while Table 4, formats.md's "feasible", holds too
 * (docs/control_bounds.md); rows 2..5 are Table 4's. jx (may be NULL):
 * d/dX [6][6]; ju (may be NULL): d/dU [6][3]. A NaN or Inf in v, gamma or
 * U makes every row TG_NONFINITE_VIOLATION (tg_finite.h), Jacobians 0.
 * prm: the vehicle, control bounds and eps_c (the other fields are not read). */
void tg_ocp_node_control_rows(const tg_params *prm, const double x[TG_OCP_NX], const double u[TG_OCP_NU],
                              double g[6], double jx[6 * TG_OCP_NX], double ju[6 * TG_OCP_NU]);

#ifdef __cplusplus
}
#endif

#endif
