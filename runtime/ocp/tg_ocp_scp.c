/* The OCP's SCP subproblem into the emitted QP (tg_ocp_scp.h). */
#include "tg_ocp_scp.h"

#include "tg_finite.h"

#include <string.h>

void tg_ocp_default_subproblem(tg_ocp_subproblem *sp) {
  tg_params *p = &sp->prm;
  int i;
  memset(sp, 0, sizeof *sp);
  p->n_points = TG_OCP_N;
  p->mass = TG_OCP_MASS;
  p->air_density = TG_OCP_AIR_DENSITY;
  p->wing_area = TG_OCP_WING_AREA;
  p->gravity = TG_OCP_GRAVITY;
  p->cd0 = TG_OCP_CD0;
  p->cl_alpha = TG_OCP_CL_ALPHA;
  p->k_induced = TG_OCP_K_INDUCED;
  p->alpha_max = TG_OCP_ALPHA_MAX;
  p->bank_max = TG_OCP_BANK_MAX;
  p->thrust_max = TG_OCP_THRUST_MAX;
  p->lo[0] = TG_OCP_X_LO;
  p->hi[0] = TG_OCP_X_HI;
  p->lo[1] = TG_OCP_Y_LO;
  p->hi[1] = TG_OCP_Y_HI;
  p->lo[2] = TG_OCP_Z_LO;
  p->hi[2] = TG_OCP_Z_HI;
  p->lo[3] = TG_OCP_V_LO;
  p->hi[3] = TG_OCP_V_HI;
  p->gamma_lo = TG_OCP_GAMMA_LO;
  p->gamma_hi = TG_OCP_GAMMA_HI;
  p->beta = TG_OCP_BETA;
  p->eta = TG_OCP_ETA;
  p->robustness = TG_OCP_ROBUSTNESS;
  p->eps_s = TG_OCP_EPS_S;
  p->eps_c = TG_OCP_EPS_C;
  p->standoff = TG_OCP_STANDOFF;
  sp->weights.beta = TG_OCP_BETA;
  sp->weights.eta = TG_OCP_ETA;
  sp->weights.robustness = TG_OCP_ROBUSTNESS;
  sp->trust_radius = TG_OCP_SCP_TRUST_RADIUS;
  sp->penalty = TG_OCP_SCP_PENALTY;
  sp->proximal = 1e-6;
  for (i = 0; i <= TG_OCP_NODE_UNKNOWNS; ++i) sp->trust_scale[i] = 1.0;
}

/* Clearance margin h - level of obstacle j at node i; a non-finite one
 * comes first. */
static double node_margin(const tg_ocp_subproblem *sp, const tg_scenario *sc, int j, const double *x, int i,
                          double tf) {
  const tg_obstacle *obs = &sc->obstacles[j];
  const double m = tg_ocp_node_clearance(obs, &x[TG_OCP_NX * i], tg_ocp_lgl_grid.tau[i], tf, NULL, NULL) -
                   tg_evaluation_level(&sp->prm, obs, j);
  return tg_is_finite(m) ? m : -TG_NONFINITE_VIOLATION;
}

void tg_ocp_assign_slots(const tg_ocp_subproblem *sp, const tg_scenario *sc, const double *x, double tf,
                         int *slot_obstacle) {
  int i, k, j;
  for (i = 1; i < TG_OCP_NODES; ++i) {
    int *slots = &slot_obstacle[(i - 1) * TG_OCP_SLOTS];
    for (k = 0; k < TG_OCP_SLOTS; ++k) {
      /* the obstacle of smallest margin not yet in a slot of this node */
      int best = -1;
      double best_margin = 0.0;
      for (j = 0; j < sc->n_obstacles; ++j) {
        int taken = 0, s;
        double m;
        for (s = 0; s < k; ++s) taken |= slots[s] == j;
        if (taken) continue;
        m = node_margin(sp, sc, j, x, i, tf);
        if (best < 0 || m < best_margin) {
          best = j;
          best_margin = m;
        }
      }
      slots[k] = best;
    }
  }
}

/* The box of one primary unknown: bounds intersected with the trust region;
 * an empty intersection (the point beyond a bound by more than the radius)
 * collapses onto the bound. */
static void box(double w0, double lo, double hi, double r, double *lower, double *upper) {
  double l = w0 - r > lo ? w0 - r : lo;
  double u = w0 + r < hi ? w0 + r : hi;
  if (l > u) l = u = w0 < lo ? lo : hi;
  *lower = l;
  *upper = u;
}

/* The robustness term's Hessian at node i into P's position block of the
 * node: (tf/2) w_i sum_j phi''(S_j) dS_j/dp dS_j/dp', the PSD part
 * tg_robustness gives (its dropped part phi'(S) Hess S is NSD), so P stays
 * PSD and the QP convex. The block's entries are stored once (upper
 * triangle; its diagonal is P's diagonal). Returns 1 on a non-finite entry. */
static int add_robustness_hessian(const tg_ocp_subproblem *sp, const tg_scenario *sc, const double *x, int i,
                                  double tf, tg_qp_data *qp) {
  const tg_lgl_grid *g = &tg_ocp_lgl_grid;
  const double scale = 0.5 * tf * g->w[i];
  double block[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  int j, a, b, bad = 0;
  for (j = 0; j < sc->n_obstacles; ++j) {
    double gh[3], hess[9];
    const double h = tg_ocp_node_clearance(&sc->obstacles[j], &x[TG_OCP_NX * i], g->tau[i], tf, gh, NULL);
    (void)tg_robustness(sp->weights.robustness, h, gh, NULL, hess);
    for (a = 0; a < 9; ++a) block[a] += hess[a];
  }
  for (a = 0; a < 3; ++a)
    for (b = a; b < 3; ++b) {
      const int pos = tg_ocp_layout_p_block_pos[(3 * i + a) * 3 + b];
      const double v = scale * block[3 * a + b];
      bad |= !tg_is_finite(v);
      if (pos >= 0) qp->P[pos] += v;
    }
  return bad;
}

int tg_ocp_fill_qp(const tg_ocp_subproblem *sp, const tg_scenario *sc, const int *slot_obstacle, const double *x,
                   const double *u, double tf, tg_qp_data *qp) {
  static const double state_lo[TG_OCP_NX] = {TG_OCP_X_LO, TG_OCP_Y_LO, TG_OCP_Z_LO,
                                             TG_OCP_V_LO, TG_OCP_GAMMA_LO, TG_OCP_PSI_LO};
  static const double state_hi[TG_OCP_NX] = {TG_OCP_X_HI, TG_OCP_Y_HI, TG_OCP_Z_HI,
                                             TG_OCP_V_HI, TG_OCP_GAMMA_HI, TG_OCP_PSI_HI};
  const tg_lgl_grid *g = &tg_ocp_lgl_grid;
  const double r = sp->trust_radius;
  double defect[TG_OCP_NX * TG_OCP_NODES];
  double gx[TG_OCP_NX * TG_OCP_NODES];
  double w0[TG_OCP_N_PRIMARY];
  double g_tf = 0.0, cost;
  int i, j, k, l, e;
  int bad = 0;

  memset(qp, 0, sizeof *qp);
  for (i = 0; i < TG_OCP_NODES; ++i) {
    for (k = 0; k < TG_OCP_NX; ++k) w0[TG_OCP_VAR_NODE(i, k)] = x[TG_OCP_NX * i + k];
    for (k = 0; k < TG_OCP_NU; ++k) w0[TG_OCP_VAR_NODE(i, TG_OCP_NX + k)] = u[TG_OCP_NU * i + k];
  }
  w0[TG_OCP_VAR_TF] = tf;
  for (e = 0; e < TG_OCP_N_PRIMARY; ++e) bad |= !tg_is_finite(w0[e]);
  if (bad) return 1;

  /* Defects: D X - (tf/2) f + nu+ - nu- = 0 linearised, in absolute
   * unknowns: J w + nu+ - nu- = J w0 - defect(w0). */
  tg_ocp_defects(g, x, u, tf, defect);
  for (i = 0; i < TG_OCP_NODES; ++i) {
    double jx[TG_OCP_NX * TG_OCP_NX], ju[TG_OCP_NX * TG_OCP_NU], jt[TG_OCP_NX];
    tg_ocp_defect_node_jacobian(&x[TG_OCP_NX * i], &u[TG_OCP_NU * i], tf, jx, ju, jt);
    for (k = 0; k < TG_OCP_NX; ++k) {
      const int row = TG_OCP_ROW_DEFECT + TG_OCP_NX * i + k;
      const int at = TG_OCP_NX * i + k;
      double jw = 0.0;
      for (j = 0; j < TG_OCP_NODES; ++j) {
        const int pos = tg_ocp_layout_defect_d_pos[(i * TG_OCP_NODES + j) * TG_OCP_NX + k];
        if (pos < 0) continue;
        qp->A[pos] = g->d[i * TG_OCP_NODES + j];
        jw += qp->A[pos] * x[TG_OCP_NX * j + k];
      }
      for (l = 0; l < TG_OCP_NODE_UNKNOWNS; ++l) {
        const int pos = tg_ocp_layout_defect_local_pos[at * TG_OCP_NODE_UNKNOWNS + l];
        if (pos < 0) continue;
        qp->A[pos] = l < TG_OCP_NX ? jx[TG_OCP_NX * k + l] : ju[TG_OCP_NU * k + (l - TG_OCP_NX)];
        jw += qp->A[pos] * w0[TG_OCP_VAR_NODE(i, l)];
      }
      qp->A[tg_ocp_layout_defect_tf_pos[at]] = jt[k];
      jw += jt[k] * tf;
      qp->A[tg_ocp_layout_defect_nu_plus_pos[at]] = 1.0;
      qp->A[tg_ocp_layout_defect_nu_minus_pos[at]] = -1.0;
      qp->b[row] = jw - defect[at];
      bad |= !tg_is_finite(qp->b[row]);
    }
  }
  /* X_0 = start, position_N = goal. */
  for (k = 0; k < TG_OCP_NX; ++k) {
    qp->A[tg_ocp_layout_start_pos[k]] = 1.0;
    qp->b[TG_OCP_ROW_START + k] = sc->start[k];
  }
  for (k = 0; k < 3; ++k) {
    qp->A[tg_ocp_layout_goal_pos[k]] = 1.0;
    qp->b[TG_OCP_ROW_GOAL + k] = sc->goal[k];
  }

  /* Clearance h(p, tf) + s >= level at nodes 1..N, linearised, as
   * -dh/dp p - dh/dtf tf - s <= h0 - dh/dp p0 - dh/dtf tf0 - level. An
   * empty slot keeps only -s <= 0. */
  for (i = 1; i < TG_OCP_NODES; ++i)
    for (k = 0; k < TG_OCP_SLOTS; ++k) {
      const int slot = (i - 1) * TG_OCP_SLOTS + k;
      const tg_ocp_layout_pos_t *pos = &tg_ocp_layout_clearance_pos[slot * TG_OCP_CLEARANCE_LOCALS];
      const int obstacle = slot_obstacle[slot];
      qp->G[pos[TG_OCP_CLEARANCE_L_SLACK]] = -1.0;
      if (obstacle >= 0 && obstacle < sc->n_obstacles) {
        const tg_obstacle *obs = &sc->obstacles[obstacle];
        const double *p0 = &x[TG_OCP_NX * i];
        double gp[3], dtf, rhs;
        const double h0 = tg_ocp_node_clearance(obs, p0, g->tau[i], tf, gp, &dtf);
        rhs = h0 - dtf * tf - tg_evaluation_level(&sp->prm, obs, obstacle);
        for (l = 0; l < 3; ++l) {
          qp->G[pos[TG_OCP_CLEARANCE_L_POINT + l]] = -gp[l];
          rhs -= gp[l] * p0[l];
        }
        qp->G[pos[TG_OCP_CLEARANCE_L_TF]] = -dtf;
        qp->h[TG_OCP_ROW_CLEARANCE + slot] = rhs;
        bad |= !tg_is_finite(rhs);
      }
    }

  /* Control rows g(X_i, U_i) - c_i <= 0 linearised:
   * jx X + ju U - c <= jx X0 + ju U0 - g0. */
  for (i = 0; i < TG_OCP_NODES; ++i) {
    double gr[TG_OCP_CONTROL_ROWS], jx[TG_OCP_CONTROL_ROWS * TG_OCP_NX], ju[TG_OCP_CONTROL_ROWS * TG_OCP_NU];
    tg_ocp_node_control_rows(&sp->prm, &x[TG_OCP_NX * i], &u[TG_OCP_NU * i], gr, jx, ju);
    for (k = 0; k < TG_OCP_CONTROL_ROWS; ++k) {
      const tg_ocp_layout_pos_t *pos = &tg_ocp_layout_control_pos[(TG_OCP_CONTROL_ROWS * i + k) * TG_OCP_CONTROL_LOCALS];
      double rhs = -gr[k];
      bad |= gr[k] >= TG_NONFINITE_VIOLATION;
      for (l = 0; l < TG_OCP_NODE_UNKNOWNS; ++l) {
        const double v = l < TG_OCP_NX ? jx[TG_OCP_NX * k + l] : ju[TG_OCP_NU * k + (l - TG_OCP_NX)];
        if (pos[l] < 0) continue;
        qp->G[pos[l]] = v;
        rhs += v * w0[TG_OCP_VAR_NODE(i, l)];
      }
      qp->G[pos[TG_OCP_CONTROL_L_SLACK]] = -1.0;
      qp->h[TG_OCP_ROW_CONTROL + TG_OCP_CONTROL_ROWS * i + k] = rhs;
      bad |= !tg_is_finite(rhs);
    }
  }

  /* Every virtual control and slack >= 0. */
  for (e = 0; e < TG_OCP_N_SLACKS; ++e) qp->G[tg_ocp_layout_slack_pos[e]] = -1.0;

  /* The box: state bounds and t_f's bounds intersected with the trust
   * region (radius times the unknown's trust scale); the controls' bounds
   * are the control rows, so only the trust region boxes them. */
  for (e = 0; e < TG_OCP_N_PRIMARY; ++e) {
    double lo = -TG_NONFINITE_VIOLATION, hi = TG_NONFINITE_VIOLATION, lower, upper;
    if (e == TG_OCP_VAR_TF) {
      lo = TG_OCP_FINAL_TIME_LO;
      hi = TG_OCP_FINAL_TIME_HI;
    } else if (e % TG_OCP_NODE_UNKNOWNS < TG_OCP_NX) {
      lo = state_lo[e % TG_OCP_NODE_UNKNOWNS];
      hi = state_hi[e % TG_OCP_NODE_UNKNOWNS];
    }
    box(w0[e], lo, hi, r * sp->trust_scale[e == TG_OCP_VAR_TF ? TG_OCP_NODE_UNKNOWNS : e % TG_OCP_NODE_UNKNOWNS],
        &lower, &upper);
    qp->G[tg_ocp_layout_lower_pos[e]] = -1.0;
    qp->h[TG_OCP_ROW_LOWER + e] = -lower;
    qp->G[tg_ocp_layout_upper_pos[e]] = 1.0;
    qp->h[TG_OCP_ROW_UPPER + e] = upper;
  }

  /* Cost: Eq. 3 by quadrature, its gradient at the point and the exact
   * Hessian of the tracking terms (tf w_i 2 beta / 2 on y, likewise eta on
   * z), the robustness term's PSD Hessian in the position blocks
   * (add_robustness_hessian), a proximal term on every primary unknown, the penalty
   * on every virtual control and slack: q = grad - P w0 on the primaries. */
  cost = tg_ocp_cost(g, &sp->weights, sc, x, tf, gx, &g_tf);
  bad |= !tg_is_finite(cost);
  for (e = 0; e < TG_OCP_NVAR; ++e) qp->P[tg_ocp_layout_p_diag_pos[e]] = e < TG_OCP_N_PRIMARY ? sp->proximal : 0.0;
  for (i = 0; i < TG_OCP_NODES; ++i) {
    qp->P[tg_ocp_layout_p_diag_pos[TG_OCP_VAR_NODE(i, TG_OCP_Y)]] += tf * g->w[i] * sp->weights.beta;
    qp->P[tg_ocp_layout_p_diag_pos[TG_OCP_VAR_NODE(i, TG_OCP_Z)]] += tf * g->w[i] * sp->weights.eta;
    bad |= add_robustness_hessian(sp, sc, x, i, tf, qp);
  }
  for (e = 0; e < TG_OCP_N_PRIMARY; ++e) {
    const double grad = e == TG_OCP_VAR_TF ? g_tf
                        : e % TG_OCP_NODE_UNKNOWNS < TG_OCP_NX
                            ? gx[TG_OCP_NX * (e / TG_OCP_NODE_UNKNOWNS) + e % TG_OCP_NODE_UNKNOWNS]
                            : 0.0;
    qp->q[e] = grad - qp->P[tg_ocp_layout_p_diag_pos[e]] * w0[e];
    bad |= !tg_is_finite(qp->q[e]);
  }
  /* q = grad - P w0 for the position blocks' off-diagonal entries too */
  for (i = 0; i < TG_OCP_NODES; ++i)
    for (k = 0; k < 3; ++k)
      for (l = 0; l < 3; ++l) {
        const int pos = tg_ocp_layout_p_block_pos[(3 * i + k) * 3 + l];
        if (k == l || pos < 0) continue;
        qp->q[TG_OCP_VAR_NODE(i, k)] -= qp->P[pos] * w0[TG_OCP_VAR_NODE(i, l)];
      }
  for (e = TG_OCP_N_PRIMARY; e < TG_OCP_NVAR; ++e) qp->q[e] = sp->penalty;
  return bad ? 1 : 0;
}

void tg_ocp_unpack(const double *w, double *x, double *u, double *tf) {
  int i, k;
  for (i = 0; i < TG_OCP_NODES; ++i) {
    for (k = 0; k < TG_OCP_NX; ++k) x[TG_OCP_NX * i + k] = w[TG_OCP_VAR_NODE(i, k)];
    for (k = 0; k < TG_OCP_NU; ++k) u[TG_OCP_NU * i + k] = w[TG_OCP_VAR_NODE(i, TG_OCP_NX + k)];
  }
  *tf = w[TG_OCP_VAR_TF];
}
