/* The OCP's SCP loop (tg_ocp_solve.h). The ideas are the geometric loop's
 * (runtime/tg_scp.c: l1 merit, predicted decrease of the QP model, ratio
 * test, box radius update, the cheapest verified point kept), written again
 * for the OCP's unknowns rather than shared: tg_scp.c keeps them in its own
 * static state and must stay bit-identical. */
#include "tg_ocp_solve.h"

#include "tg_finite.h"
#include "tg_model.h"
#include "tg_ocp_start.h"
#include "tg_recover.h"

#include <math.h>
#include <string.h>

/* The warm start's controls (tg_ocp_start.h): the slopes of the interpolated states. */
#ifndef TG_OCP_WARM_CONTROLS_DEFAULT
#define TG_OCP_WARM_CONTROLS_DEFAULT TG_OCP_WARM_CONTROLS_SLOPES
#endif

/* Input limits: the geometric runtime's (tg_scp.c, docs/spec.md). */
#define TG_OCP_MAX_TRUST_RADIUS 1e6
#define TG_OCP_MAX_PENALTY 1e12
#define TG_OCP_MIN_SEMI_AXIS 1e-3

/* Ratio test and radius update (tg_scp.c's numbers). */
#define TG_OCP_ACCEPT_RATIO 0.1
#define TG_OCP_GOOD_RATIO 0.75
#define TG_OCP_POOR_RATIO 0.25
/* A step this short (states' units) from a feasible point ends the solve. */
#define TG_OCP_SHORT_STEP 1e-6
/* Feasibility projections below this violation (the larger of the largest
 * defect and the largest other row); one is kept when it at least halves
 * it (tg_scp.c's TG_POLISH_START, TG_POLISH_FACTOR), or when it lowers it
 * to within the final tolerances: the halving rule tells a stalled
 * projection, and one that lands there has done its job (before, a
 * projection from 1.35e-6 to 0.9e-6 was refused and plain steps then spent
 * 8 QPs shrinking the radius to get there). */
#define TG_OCP_POLISH_START 0.3
#define TG_OCP_POLISH_FACTOR 0.5
/* Cost passes from a verified point (tg_scp.c's cost passes, the idea
 * copied): one step for the cost without the ratio test, then projections
 * back to a verified point; at most TG_OCP_COST_PASSES of them, the first
 * with radius TG_OCP_COST_RADIUS, doubled after a pass that lowered the
 * cost, halved (and the pass undone) after one that did not, ended below
 * TG_OCP_COST_RADIUS_MIN, when the model predicts a relative decrease
 * below TG_OCP_COST_PASS_STOP, or after a pass that lowered the cost by
 * less than TG_OCP_COST_PASS_GAIN (1 + |cost|): the passes converge
 * linearly (no constraint curvature in the QP), and the last of twelve
 * passes had gained ~0.3 % each over the iterations of the whole solve
 * (docs/ocp.md, "Cost passes"). Each pass's restoration steps start from
 * the radius of its cost step, not from one an earlier rejection shrank
 * (1e-3 had cost 10 plain steps of doubling to undo a step of 8). */
#define TG_OCP_COST_PASSES 12
#ifndef TG_OCP_COST_PASS_GAIN
#define TG_OCP_COST_PASS_GAIN 3e-4
#endif
#define TG_OCP_COST_RADIUS 2.0
#define TG_OCP_COST_RADIUS_MIN 1e-3
#define TG_OCP_COST_PASS_STOP 1e-3

/* Penalty steering. The l1 merit's minimisers are feasible only while the
 * penalty exceeds the multipliers, and Eq. 3's scale varies by orders of
 * magnitude between scenarios (the robustness term near deep obstacles), so
 * the spec's penalty can leave the loop at an infeasible minimiser of the
 * merit (measured: 6 of the 95 warm starts whose geometric answer is
 * feasible, seeds 1..100 at 1000; all 6 solved at 10^4). So while no point
 * has passed the final check, a stall multiplies the penalty (merit and
 * QP) by TG_OCP_PENALTY_GROWTH, at most TG_OCP_PENALTY_RAISES times (0:
 * the loop before steering, bit for bit), and starts over from the start
 * point (raise_penalty): on the model seeing no decrease at an infeasible
 * point, the radius collapsing, or the l1 violation not halving in
 * TG_OCP_STALL_WINDOW iterations. A warm start only: from the straight
 * line the loop makes slow, steady progress that the window cuts short
 * (measured on unseen seeds 101..200: warm 90 -> 98 feasible, none lost,
 * the others bit for bit; cold 53 -> 48, so the cold start is not steered;
 * docs/ocp.md, "Penalty steering"). */
#define TG_OCP_PENALTY_GROWTH 10.0
#ifndef TG_OCP_PENALTY_RAISES
#define TG_OCP_PENALTY_RAISES 2
#endif
#define TG_OCP_STALL_WINDOW 10

/* Between the nodes (docs/ocp.md, "Between the nodes"). The OCP constrains
 * the nodes only, and its collocation polynomial -- the transcription's own
 * path, which the answer flies to about a centimetre -- can cut a body
 * between two clear nodes (measured before this: 7 of the 97 warm answers
 * of seeds 1..100 entered one when flown; after it 2). So the verified point to be
 * returned is sampled at TG_OCP_BETWEEN_SAMPLES instants inside every
 * interval and searched around the smallest sample (between_nodes), and
 * where the polynomial comes within h < TG_OCP_BETWEEN_CLEAR
 * of an obstacle, at most TG_OCP_BETWEEN_ROUNDS repairs each raise that
 * obstacle's level at the nodes for this solve (monotone, at most
 * TG_OCP_BETWEEN_EXTRA_MAX above the spec's) to the nodes' own smallest
 * clearance of it plus the deficit plus TG_OCP_BETWEEN_PAD, and go on with
 * the SCP from that point (projections kept while they lower the violation,
 * at most TG_OCP_BETWEEN_COST_PASSES cost passes, no steering); a round
 * that finds no verified point keeps the one before. Every point returned
 * as feasible passed the final check at the spec's levels. Measured in
 * docs/ocp.md, "Between the nodes". */
#define TG_OCP_BETWEEN_SAMPLES 8
#ifndef TG_OCP_BETWEEN_GOLDEN_STEPS
#define TG_OCP_BETWEEN_GOLDEN_STEPS 20
#endif
#ifndef TG_OCP_BETWEEN_ROUNDS
#define TG_OCP_BETWEEN_ROUNDS 3
#endif
#ifndef TG_OCP_BETWEEN_CLEAR
#define TG_OCP_BETWEEN_CLEAR 0.1
#endif
#define TG_OCP_BETWEEN_PAD 0.05
#ifndef TG_OCP_BETWEEN_EXTRA_MAX
#define TG_OCP_BETWEEN_EXTRA_MAX 3.0
#endif
#ifndef TG_OCP_BETWEEN_COST_PASSES
#define TG_OCP_BETWEEN_COST_PASSES 2
#endif

/* The box's half-width per unknown is the radius (metres of position)
 * times its scale: x y z, v, gamma psi, a, omega_gamma omega_psi, t_f. One
 * radius for all in the states' own units let a step of 0.25 m turn the
 * angles by 0.25 rad, whose defects' curvature (v (t_f/2) dpsi^2 / 2 per
 * node) then rejected every step near a solution. The controls enter the
 * defects linearly (only the control rows curve in them), so their box is wide. */
static const double tg_ocp_trust_scale[TG_OCP_NODE_UNKNOWNS + 1] = {1.0, 1.0, 1.0, 0.2, 0.05, 0.05,
                                                                    1.0, 0.5, 0.5, 0.5};

static double abs1(double a) { return a < 0.0 ? -a : a; }
static double min2(double a, double b) { return a < b ? a : b; }
static double max2(double a, double b) { return a > b ? a : b; }

size_t tg_ocp_workspace_size(void) { return sizeof(tg_ocp_workspace); }

void tg_ocp_default_settings(tg_ocp_settings *s) {
  tg_qp_settings q;
  tg_qp_default_settings(&q);
  memset(s, 0, sizeof *s);
  s->max_iterations = TG_OCP_SCP_MAX_ITERATIONS;
  s->qp_budget = 0;
  s->trust_radius = TG_OCP_SCP_TRUST_RADIUS;
  s->trust_radius_min = 1e-6;
  s->penalty = TG_OCP_SCP_PENALTY;
  s->tolerance = TG_OCP_SCP_TOLERANCE;
  s->defect_tolerance = TG_OCP_SCP_DEFECT_TOLERANCE;
  s->feasibility_tolerance = 1e-6;
  s->qp_max_iterations = q.max_iterations;
  s->warm_controls = TG_OCP_WARM_CONTROLS_DEFAULT;
  s->clear_between = 0;
}

const char *tg_ocp_status_name(int status) {
  switch (status) {
    case TG_OCP_STATUS_FEASIBLE: return "feasible";
    case TG_OCP_STATUS_INFEASIBLE: return "infeasible";
    case TG_OCP_STATUS_ITERATION_LIMIT: return "iteration_limit";
    case TG_OCP_STATUS_QP_FAILURE: return "qp_failure";
    case TG_OCP_STATUS_BAD_INPUT: return "bad_input";
    case TG_OCP_STATUS_BUDGET_SPENT: return "budget_spent";
    case TG_OCP_STATUS_ENTERS_BETWEEN: return "enters_between_nodes";
    default: return "unknown";
  }
}

/* The merit's parts at a point, all obstacles at every node. */
typedef struct {
  double cost;       /* Eq. 3 */
  double l1;         /* sum |defects| + |start, goal| + per node the largest clearance and control violation */
  double defect_max; /* largest |defect| */
  double worst;      /* largest violation of every row but the defects */
} tg_ocp_eval;

static double state_lo(int k) {
  static const double lo[TG_OCP_NX] = {TG_OCP_X_LO, TG_OCP_Y_LO, TG_OCP_Z_LO, TG_OCP_V_LO, TG_OCP_GAMMA_LO,
                                       TG_OCP_PSI_LO};
  return lo[k];
}
static double state_hi(int k) {
  static const double hi[TG_OCP_NX] = {TG_OCP_X_HI, TG_OCP_Y_HI, TG_OCP_Z_HI, TG_OCP_V_HI, TG_OCP_GAMMA_HI,
                                       TG_OCP_PSI_HI};
  return hi[k];
}

/* The largest clearance violation level - h of node i over every obstacle
 * (0 when clear; TG_NONFINITE_VIOLATION for a non-finite h). */
static double node_clearance_violation(const tg_params *prm, const tg_scenario *sc, const double *x, int i,
                                       double tf) {
  double worst = 0.0;
  int j;
  for (j = 0; j < sc->n_obstacles; ++j) {
    const tg_obstacle *obs = &sc->obstacles[j];
    const double h = tg_ocp_node_clearance(obs, &x[TG_OCP_NX * i], tg_ocp_lgl_grid.tau[i], tf, NULL, NULL);
    worst = tg_worse(worst, tg_evaluation_level(prm, obs, j) - h);
  }
  return worst;
}

/* The largest control-row violation of node i (0 when within). */
static double node_control_violation(const tg_params *prm, const double *x, const double *u, int i) {
  double g[TG_OCP_CONTROL_ROWS], worst = 0.0;
  int r;
  tg_ocp_node_control_rows(prm, &x[TG_OCP_NX * i], &u[TG_OCP_NU * i], g, NULL, NULL);
  for (r = 0; r < TG_OCP_CONTROL_ROWS; ++r) worst = tg_worse(worst, g[r]);
  return worst;
}

/* The merit's measure: the l1 sum the QP's virtual controls and shared
 * slacks model (one clearance and one control slack per node: the node's
 * largest violation), plus the boundary conditions the QP holds exactly. */
static void evaluate(const tg_ocp_subproblem *sp, const tg_scenario *sc, const double *x, const double *u,
                     double tf, double *defect, tg_ocp_eval *e) {
  int i, k;
  e->cost = tg_violation(tg_ocp_cost(&tg_ocp_lgl_grid, &sp->weights, sc, x, tf, NULL, NULL));
  e->l1 = 0.0;
  e->defect_max = 0.0;
  e->worst = 0.0;
  tg_ocp_defects(&tg_ocp_lgl_grid, x, u, tf, defect);
  for (k = 0; k < TG_OCP_NX * TG_OCP_NODES; ++k) {
    const double d = tg_violation(abs1(defect[k]));
    e->l1 += d;
    e->defect_max = tg_worse(e->defect_max, d);
  }
  for (k = 0; k < TG_OCP_NX; ++k) {
    const double d = tg_violation(abs1(x[k] - sc->start[k]));
    e->l1 += d;
    e->worst = tg_worse(e->worst, d);
  }
  for (k = 0; k < 3; ++k) {
    const double d = tg_violation(abs1(x[TG_OCP_NX * TG_OCP_N + k] - sc->goal[k]));
    e->l1 += d;
    e->worst = tg_worse(e->worst, d);
  }
  for (i = 0; i < TG_OCP_NODES; ++i) {
    const double c = i > 0 ? node_clearance_violation(&sp->prm, sc, x, i, tf) : 0.0; /* node 0: the start, fixed */
    const double r = node_control_violation(&sp->prm, x, u, i);
    e->l1 += c + r;
    e->worst = tg_worse(e->worst, tg_worse(c, r));
  }
  e->l1 = tg_violation(e->l1);
}

static double merit(double penalty, const tg_ocp_eval *e) { return e->cost + penalty * e->l1; }

/* 1/2 w'Pw + q'w, P stored as its upper triangle (tg_qp.h's pattern). */
static double qp_objective(const tg_qp_data *d, const double *w) {
  double value = 0.0;
  int c, t;
  for (c = 0; c < TG_QP_N; ++c) {
    value += d->q[c] * w[c];
    for (t = tg_qp_P_colptr[c]; t < tg_qp_P_colptr[c + 1]; ++t) {
      const int r = tg_qp_P_rowind[t];
      const double pw = d->P[t] * w[r] * w[c];
      value += r == c ? 0.5 * pw : pw;
    }
  }
  return value;
}

/* The point as QP unknowns, every virtual control and slack 0. */
static void pack(const double *x, const double *u, double tf, double *w) {
  int i, k;
  for (k = 0; k < TG_QP_N; ++k) w[k] = 0.0;
  for (i = 0; i < TG_OCP_NODES; ++i) {
    for (k = 0; k < TG_OCP_NX; ++k) w[TG_OCP_VAR_NODE(i, k)] = x[TG_OCP_NX * i + k];
    for (k = 0; k < TG_OCP_NU; ++k) w[TG_OCP_VAR_NODE(i, TG_OCP_NX + k)] = u[TG_OCP_NU * i + k];
  }
  w[TG_OCP_VAR_TF] = tf;
}

static void spec_vehicle(const tg_params *p, tg_vehicle *veh) {
  veh->mass = p->mass;
  veh->air_density = p->air_density;
  veh->wing_area = p->wing_area;
  veh->gravity = p->gravity;
  veh->cd0 = p->cd0;
  veh->k_induced = p->k_induced;
  veh->cl_alpha = p->cl_alpha;
  veh->alpha_max = p->alpha_max;
  veh->bank_max = p->bank_max;
  veh->thrust_max = p->thrust_max;
}

static int within(double v, double lo, double hi, double tol) { return tg_is_finite(v) && v >= lo - tol && v <= hi + tol; }

int tg_ocp_final_check(const tg_ocp_settings *s, const tg_scenario *sc, const double *x, const double *u,
                       double tf, double *thrust, double *bank, double *alpha, double *defect_max,
                       double *max_violation) {
  tg_ocp_subproblem sp;
  tg_vehicle veh;
  double defect[TG_OCP_NX * TG_OCP_NODES];
  tg_ocp_eval e;
  const double tol = s->feasibility_tolerance;
  int i, k, ok = 1;
  tg_ocp_default_subproblem(&sp);
  spec_vehicle(&sp.prm, &veh);
  /* boundary conditions, clearance of every obstacle at every node (node 0
   * too), control rows, defects */
  evaluate(&sp, sc, x, u, tf, defect, &e);
  e.worst = tg_worse(e.worst, node_clearance_violation(&sp.prm, sc, x, 0, tf));
  /* state bounds and final_time, as violations */
  for (i = 0; i < TG_OCP_NODES; ++i)
    for (k = 0; k < TG_OCP_NX; ++k) {
      const double v = x[TG_OCP_NX * i + k];
      e.worst = tg_worse(e.worst, tg_worse(state_lo(k) - v, v - state_hi(k)));
    }
  e.worst = tg_worse(e.worst, tg_worse(TG_OCP_FINAL_TIME_LO - tf, tf - TG_OCP_FINAL_TIME_HI));
  ok = e.defect_max <= s->defect_tolerance && e.worst <= tol;
  /* the original controls at every node: Eq. 9 must be solvable there and
   * give thrust, bank, alpha within their bounds */
  for (i = 0; i < TG_OCP_NODES; ++i) {
    double orig[3];
    const int failed = tg_recover_node_controls(&veh, x[TG_OCP_NX * i + TG_OCP_V], x[TG_OCP_NX * i + TG_OCP_GAMMA],
                                                &u[TG_OCP_NU * i], orig);
    if (thrust) thrust[i] = orig[0];
    if (bank) bank[i] = orig[1];
    if (alpha) alpha[i] = orig[2];
    ok = ok && !failed && within(orig[0], 0.0, veh.thrust_max, tol) && within(orig[1], -veh.bank_max, veh.bank_max, tol) &&
         within(orig[2], 0.0, veh.alpha_max, tol);
  }
  if (defect_max) *defect_max = e.defect_max;
  if (max_violation) *max_violation = e.worst;
  return ok && tg_is_finite(e.cost);
}

/* The scenario rules the loop relies on (the host's validator is stricter). */
static int bad_scenario(const tg_scenario *sc) {
  int j, k, bad = 0;
  if (!sc || sc->n_obstacles < 0 || sc->n_obstacles > TG_OCP_CAPACITY) return 1;
  if (sc->n_obstacles > 0 && !sc->obstacles) return 1;
  for (k = 0; k < 6; ++k) bad |= !tg_is_finite(sc->start[k]);
  for (k = 0; k < 3; ++k) bad |= !tg_is_finite(sc->goal[k]);
  for (k = 0; k < 2; ++k) bad |= !tg_is_finite(sc->reference[k]);
  for (j = 0; j < sc->n_obstacles; ++j)
    for (k = 0; k < 3; ++k) {
      const tg_obstacle *o = &sc->obstacles[j];
      bad |= !tg_is_finite(o->center[k]) || !tg_is_finite(o->velocity[k]) || !tg_is_finite(o->exponents[k]);
      bad |= !(o->semi_axes[k] >= TG_OCP_MIN_SEMI_AXIS) || !tg_is_finite(o->semi_axes[k]) || !(o->exponents[k] >= 1.0);
    }
  return bad;
}

static int bad_settings(const tg_ocp_settings *s) {
  return !(s->trust_radius > 0.0 && s->trust_radius <= TG_OCP_MAX_TRUST_RADIUS) ||
         !(s->trust_radius_min > 0.0 && s->trust_radius_min <= s->trust_radius) ||
         !(s->penalty > 0.0 && s->penalty <= TG_OCP_MAX_PENALTY) || !(s->tolerance >= 0.0 && s->tolerance < 1.0) ||
         !(s->defect_tolerance > 0.0 && s->defect_tolerance < 1.0) ||
         !(s->feasibility_tolerance > 0.0 && s->feasibility_tolerance < 1.0) || s->qp_budget < 0 ||
         s->qp_max_iterations < 1 ||
         (s->warm_controls != TG_OCP_WARM_CONTROLS_KNOTS && s->warm_controls != TG_OCP_WARM_CONTROLS_SLOPES) ||
         (s->clear_between != 0 && s->clear_between != 1);
}

/* The loop's state beside the workspace. */
typedef struct {
  tg_ocp_workspace *ws;
  const tg_ocp_settings *set;
  const tg_scenario *sc;
  tg_ocp_eval cur, trial;
  double radius, step, pred, ared;
  int iterations, qp_iterations, status, stopped;
  int have_feasible, have_best;
  double feasible_cost, best_l1;
  int polish, cost_passes, in_pass;
  double polish_failed_at, cost_radius, pass_start_cost;
  double penalty;     /* of the merit and the QP: the spec's, raised by steering */
  int penalty_raises; /* so far, <= TG_OCP_PENALTY_RAISES */
  int between_repairs;   /* rounds of the between-node repair so far */
  double between_min_h;  /* the returned point's smallest h between its nodes */
  double stall_l1;    /* the l1 violation when the stall window began */
  int stall_since;    /* the iteration it began at */
  const tg_point *warm; /* the start (n_warm 0: the cold one), for a steering restart */
  int n_warm;
  int repairing;        /* a between-node repair round: no steering */
} tg_ocp_loop;

/* The violation the projections cut: the largest defect or other row. */
static double violation(const tg_ocp_eval *e) { return tg_worse(e->defect_max, e->worst); }

static void accept_trial(tg_ocp_workspace *ws) {
  memcpy(ws->x, ws->tx, sizeof ws->x);
  memcpy(ws->u, ws->tu, sizeof ws->u);
  ws->tf = ws->ttf;
}

/* The cheapest iterate that passes the final check, and the least violating. */
static void keep_best(tg_ocp_loop *L) {
  tg_ocp_workspace *ws = L->ws;
  if (L->cur.defect_max <= L->set->defect_tolerance && L->cur.worst <= L->set->feasibility_tolerance &&
      (!L->have_feasible || L->cur.cost < L->feasible_cost) &&
      tg_ocp_final_check(L->set, L->sc, ws->x, ws->u, ws->tf, NULL, NULL, NULL, NULL, NULL)) {
    L->have_feasible = 1;
    L->feasible_cost = L->cur.cost;
    memcpy(ws->fx, ws->x, sizeof ws->x);
    memcpy(ws->fu, ws->u, sizeof ws->u);
    ws->ftf = ws->tf;
  }
  if (!L->have_best || L->cur.l1 < L->best_l1) {
    L->have_best = 1;
    L->best_l1 = L->cur.l1;
    memcpy(ws->bx, ws->x, sizeof ws->x);
    memcpy(ws->bu, ws->u, sizeof ws->u);
    ws->btf = ws->tf;
  }
}

static int quick_feasible(const tg_ocp_loop *L) {
  return L->cur.defect_max <= L->set->defect_tolerance && L->cur.worst <= L->set->feasibility_tolerance;
}

/* A round of the loop begins from ws->x, u, tf: nothing verified in it
 * yet, the spec's radius, projections allowed, cost_passes cost passes
 * ahead, a fresh stall window. */
static void begin_round(tg_ocp_loop *L, int cost_passes) {
  tg_ocp_workspace *ws = L->ws;
  L->have_feasible = 0;
  L->stopped = 0;
  L->status = TG_OCP_STATUS_ITERATION_LIMIT;
  L->radius = L->set->trust_radius;
  L->polish = 1;
  L->polish_failed_at = 0.0;
  L->in_pass = 0;
  L->cost_passes = cost_passes;
  L->cost_radius = TG_OCP_COST_RADIUS;
  evaluate(&ws->sp, L->sc, ws->x, ws->u, ws->tf, ws->defect, &L->cur);
  L->stall_l1 = L->cur.l1;
  L->stall_since = L->iterations;
}

/* Steering (above): a larger penalty, a fresh radius and the start point
 * again, when still allowed and nothing has passed the final check. Going
 * on from the stalled point under the larger penalty solved none of the 6
 * (the first iterations under the small one had led the path where it
 * cannot be made feasible); starting over solved all 6. Returns 1 when it
 * raised. */
static int raise_penalty(tg_ocp_loop *L) {
  tg_ocp_workspace *ws = L->ws;
  if (L->have_feasible || L->n_warm == 0 || L->repairing || L->penalty_raises >= TG_OCP_PENALTY_RAISES ||
      !(L->penalty * TG_OCP_PENALTY_GROWTH <= TG_OCP_MAX_PENALTY))
    return 0;
  ++L->penalty_raises;
  L->penalty *= TG_OCP_PENALTY_GROWTH;
  ws->sp.penalty = L->penalty;
  /* the start succeeded once with these inputs, so it does again */
  tg_ocp_warm_start(&tg_ocp_lgl_grid, L->warm, L->n_warm, L->set->warm_controls, ws->warm_scratch, ws->x, ws->u,
                    &ws->tf);
  begin_round(L, TG_OCP_COST_PASSES);
  return 1;
}

/* The stall window: the l1 violation has not halved in TG_OCP_STALL_WINDOW
 * iterations without a point passing the final check. */
static void steer_on_stall(tg_ocp_loop *L) {
  if (L->have_feasible) return;
  if (L->cur.l1 < 0.5 * L->stall_l1) {
    L->stall_l1 = L->cur.l1;
    L->stall_since = L->iterations;
  } else if (L->iterations - L->stall_since >= TG_OCP_STALL_WINDOW) {
    if (!raise_penalty(L)) {
      L->stall_l1 = L->cur.l1;
      L->stall_since = L->iterations;
    }
  }
}

/* The clearance row of a node inside obstacle obs (h < level), replaced by
 * the tangent half-space of the level set where the node leaves it moving
 * perpendicular to the path (tg_scp.c's exit_halfspace, the idea copied:
 * linearising h deep inside an obstacle says little about where its surface
 * is; the half-space is exact on the surface and conservative off it).
 * Scaled so that its value at the iterate is the true margin h - level:
 * margin(p, tf) = g . (p - q(t_i)), the exit point q moving with the
 * obstacle, d margin/d tf = -g . v_o (tau_i + 1)/2; written as
 * tg_ocp_fill_qp's rows, -g . p - rate tf - s <= -g . q0 - rate tf0.
 * Leaves the row as it was when no exit is found. */
static void exit_row(const tg_ocp_subproblem *sp, const tg_obstacle *obs, int j, const double *x, int i, double tf,
                     const tg_ocp_layout_pos_t *pos, int row, tg_qp_data *qp) {
  const double *p = &x[TG_OCP_NX * i];
  const double *prev = &x[TG_OCP_NX * (i - 1)];
  const double *next = &x[TG_OCP_NX * (i < TG_OCP_N ? i + 1 : i)];
  const double tau = tg_ocp_lgl_grid.tau[i], level = tg_evaluation_level(&sp->prm, obs, j);
  double gh[3], tan[3], u[3], q[3], n[3], g[3], tt = 0.0, un = 0.0, uu = 0.0, depth = 0.0, scale, rate, rhs;
  const double h0 = tg_ocp_node_clearance(obs, p, tau, tf, gh, NULL);
  int k;
  if (!(h0 < level)) return;
  for (k = 0; k < 3; ++k) {
    tan[k] = next[k] - prev[k];
    tt += tan[k] * tan[k];
  }
  if (!(tt > 0.0)) return;
  for (k = 0; k < 3; ++k) un += gh[k] * tan[k];
  for (k = 0; k < 3; ++k) {
    u[k] = gh[k] - un / tt * tan[k];
    uu += u[k] * u[k];
  }
  if (!(uu > 1e-24)) return;
  uu = sqrt(uu);
  for (k = 0; k < 3; ++k) u[k] /= uu;
  if (!tg_clearance_exit(obs, p, tg_ocp_node_time(tau, tf), u, level, q, n)) return;
  for (k = 0; k < 3; ++k) depth += n[k] * (q[k] - p[k]);
  if (!(depth > 1e-9)) return;
  scale = (level - h0) / depth;
  for (k = 0; k < 3; ++k) g[k] = scale * n[k];
  rate = tg_clearance_rate(obs, g) * 0.5 * (tau + 1.0);
  rhs = -rate * tf;
  for (k = 0; k < 3; ++k) rhs -= g[k] * q[k];
  if (!tg_is_finite(rhs) || !tg_is_finite(rate)) return;
  for (k = 0; k < 3; ++k) qp->G[pos[TG_OCP_CLEARANCE_L_POINT + k]] = -g[k];
  qp->G[pos[TG_OCP_CLEARANCE_L_TF]] = -rate;
  qp->h[row] = rhs;
}

/* Every slot whose node is inside its obstacle gets the exit half-space. */
static void exit_rows(const tg_ocp_workspace *ws, const tg_scenario *sc, tg_qp_data *qp) {
  int i, k;
  for (i = 1; i < TG_OCP_NODES; ++i)
    for (k = 0; k < TG_OCP_SLOTS; ++k) {
      const int slot = (i - 1) * TG_OCP_SLOTS + k, j = ws->slots[slot];
      if (j < 0 || j >= sc->n_obstacles) continue;
      exit_row(&ws->sp, &sc->obstacles[j], j, ws->x, i, ws->tf,
               &tg_ocp_layout_clearance_pos[slot * TG_OCP_CLEARANCE_LOCALS], TG_OCP_ROW_CLEARANCE + slot, qp);
    }
}

/* A feasibility projection (tg_scp.c's projection_step, the idea copied):
 * the cost replaced by (w - w0)^2 / 2 on the node unknowns and t_f, the
 * penalty kept on the virtual controls and slacks: Gauss-Newton on the
 * constraints, which converges fast near feasibility, where the cost's pull
 * keeps the plain steps' linearisation errors from vanishing. */
static void projection_cost(tg_qp_data *qp, const double *w0) {
  int e;
  for (e = 0; e < TG_QP_P_NNZ; ++e) qp->P[e] = 0.0;
  for (e = 0; e < TG_OCP_N_PRIMARY; ++e) {
    qp->P[tg_ocp_layout_p_diag_pos[e]] = 1.0;
    qp->q[e] = -w0[e];
  }
}

/* One QP of the loop: slots at the iterate, the subproblem, the solve within
 * what is left of the budget. Returns 1 when its answer can be stepped to
 * (solved or at its iteration limit, and finite); the trial point is then
 * in ws->tx, tu, ttf. */
static int solve_subproblem(tg_ocp_loop *L, int projection, double *obj_step) {
  tg_ocp_workspace *ws = L->ws;
  tg_qp_info info;
  int qs, k, usable;
  ws->sp.trust_radius = projection ? max2(L->radius, 1.0) : L->radius;
  tg_ocp_assign_slots(&ws->sp, L->sc, ws->x, ws->tf, ws->slots);
  if (tg_ocp_fill_qp(&ws->sp, L->sc, ws->slots, ws->x, ws->u, ws->tf, &ws->data) != 0) return 0;
  exit_rows(ws, L->sc, &ws->data);
  pack(ws->x, ws->u, ws->tf, ws->w0);
  if (projection) projection_cost(&ws->data, ws->w0);
  if (L->set->qp_budget > 0) {
    const int left = L->set->qp_budget - L->qp_iterations;
    ws->qp_settings.max_iterations = left < L->set->qp_max_iterations ? left : L->set->qp_max_iterations;
  }
  qs = tg_qp_solve(&ws->qp, &ws->data, &ws->qp_settings, &info);
  ++L->iterations;
  L->qp_iterations += info.iterations;
  usable = qs == TG_QP_SOLVED || qs == TG_QP_MAX_ITERATIONS;
  for (k = 0; k < TG_QP_N && usable; ++k) usable = tg_is_finite(ws->qp.x[k]);
  if (!usable) return 0;
  tg_ocp_unpack(ws->qp.x, ws->tx, ws->tu, &ws->ttf);
  /* the step's infinity norm over the node unknowns and t_f, in radius units */
  L->step = 0.0;
  for (k = 0; k < TG_OCP_N_PRIMARY; ++k)
    L->step = max2(L->step, abs1(ws->qp.x[k] - ws->w0[k]) /
                                tg_ocp_trust_scale[k == TG_OCP_VAR_TF ? TG_OCP_NODE_UNKNOWNS : k % TG_OCP_NODE_UNKNOWNS]);
  /* the model's change: QP objective at the answer minus at the iterate */
  *obj_step = qp_objective(&ws->data, ws->qp.x) - qp_objective(&ws->data, ws->w0);
  return 1;
}

/* One trust-region step: the QP for merit decrease, accepted by the ratio
 * of actual to predicted decrease (tg_scp.c's trust_region_step, without its
 * second-order correction and projections). */
static void trust_region_step(tg_ocp_loop *L) {
  tg_ocp_workspace *ws = L->ws;
  const tg_ocp_settings *s = L->set;
  const double m0 = merit(L->penalty, &L->cur);
  const double small = s->tolerance * (1.0 + abs1(m0));
  double obj_step = 0.0, ratio;
  if (!solve_subproblem(L, 0, &obj_step)) {
    L->radius *= 0.25;
    if (L->radius < s->trust_radius_min) {
      L->status = TG_OCP_STATUS_QP_FAILURE;
      L->stopped = 1;
    }
    return;
  }
  evaluate(&ws->sp, L->sc, ws->tx, ws->tu, ws->ttf, ws->defect, &L->trial);
  L->pred = L->penalty * L->cur.l1 - obj_step;
  L->ared = m0 - merit(L->penalty, &L->trial);
  if (L->pred <= small) {
    /* the model sees no useful decrease: stationary for the merit; take the
     * step if it does not hurt */
    if (L->ared >= 0.0) {
      accept_trial(ws);
      L->cur = L->trial;
    }
    if (quick_feasible(L)) {
      L->status = TG_OCP_STATUS_FEASIBLE;
      L->stopped = 1;
    } else if (raise_penalty(L)) {
      /* stationary for the merit at an infeasible point: steer */
    } else if (L->step <= s->trust_radius_min) {
      L->status = TG_OCP_STATUS_INFEASIBLE;
      L->stopped = 1;
    } else {
      L->radius = max2(0.5 * L->step, s->trust_radius_min);
    }
    return;
  }
  ratio = L->ared / L->pred;
  if (ratio >= TG_OCP_ACCEPT_RATIO) {
    accept_trial(ws);
    L->cur = L->trial;
    if (ratio > TG_OCP_GOOD_RATIO && L->step > 0.9 * L->radius) L->radius = min2(2.0 * L->radius, TG_OCP_MAX_TRUST_RADIUS);
    else if (ratio < TG_OCP_POOR_RATIO) L->radius *= 0.5;
    if (quick_feasible(L) && (L->ared <= small || L->step <= TG_OCP_SHORT_STEP)) {
      L->status = TG_OCP_STATUS_FEASIBLE;
      L->stopped = 1;
    }
  } else {
    L->radius = 0.25 * min2(L->radius, L->step);
    if (L->radius < s->trust_radius_min && !raise_penalty(L)) {
      L->status = TG_OCP_STATUS_INFEASIBLE;
      L->stopped = 1;
    }
  }
}

/* A feasibility projection, kept when it at least halves the violation;
 * else projections pause until the violation has halved by other steps. */
static void projection_step(tg_ocp_loop *L) {
  tg_ocp_workspace *ws = L->ws;
  const double v0 = violation(&L->cur);
  double obj_step = 0.0;
  int ok = solve_subproblem(L, 1, &obj_step);
  if (ok) {
    evaluate(&ws->sp, L->sc, ws->tx, ws->tu, ws->ttf, ws->defect, &L->trial);
    /* in a between-node repair round every projection that lowers the
     * violation is kept (the geometric loop's flown-repair rule) */
    ok = tg_is_finite(L->trial.cost) &&
         (violation(&L->trial) < (L->repairing ? 1.0 : TG_OCP_POLISH_FACTOR) * v0 ||
          (violation(&L->trial) < v0 && L->trial.defect_max <= L->set->defect_tolerance &&
           L->trial.worst <= L->set->feasibility_tolerance));
  }
  if (ok) {
    accept_trial(ws);
    L->cur = L->trial;
  } else {
    L->polish = 0;
    L->polish_failed_at = v0;
  }
}

/* At a verified point: judge the pass that led here (a lower cost doubles
 * the radius; else the pass is undone, back to the cheapest verified point,
 * and the radius halves), then start the next one. Returns 0 when the
 * passes are over (the solve ends). */
static int cost_pass(tg_ocp_loop *L) {
  tg_ocp_workspace *ws = L->ws;
  double obj_step = 0.0, saved_radius;
  if (L->in_pass) {
    L->in_pass = 0;
    if (L->cur.cost < L->pass_start_cost) {
      if (L->pass_start_cost - L->cur.cost < TG_OCP_COST_PASS_GAIN * (1.0 + abs1(L->pass_start_cost))) return 0;
      L->cost_radius = min2(2.0 * L->cost_radius, L->set->trust_radius);
    } else {
      L->cost_radius *= 0.5;
      memcpy(ws->x, ws->fx, sizeof ws->x);
      memcpy(ws->u, ws->fu, sizeof ws->u);
      ws->tf = ws->ftf;
      evaluate(&ws->sp, L->sc, ws->x, ws->u, ws->tf, ws->defect, &L->cur);
    }
  }
  if (L->cost_passes-- <= 0 || L->cost_radius < TG_OCP_COST_RADIUS_MIN) return 0;
  saved_radius = L->radius;
  L->radius = L->cost_radius;
  if (!solve_subproblem(L, 0, &obj_step)) {
    L->radius = saved_radius;
    L->cost_radius *= 0.5;
    return 1;
  }
  L->radius = saved_radius;
  L->pred = L->penalty * L->cur.l1 - obj_step;
  /* the model, its optimum inside the box, promises too little: (near) a local optimum */
  if (L->step < 0.9 * L->cost_radius && L->pred < TG_OCP_COST_PASS_STOP * (1.0 + abs1(L->cur.cost))) return 0;
  L->pass_start_cost = L->cur.cost;
  evaluate(&ws->sp, L->sc, ws->tx, ws->tu, ws->ttf, ws->defect, &L->trial);
  if (!tg_is_finite(L->trial.cost) || !(L->trial.l1 < TG_NONFINITE_VIOLATION)) {
    L->cost_radius *= 0.5;
    return 1;
  }
  accept_trial(ws);
  L->cur = L->trial;
  L->in_pass = 1;
  L->polish = 1;
  /* the restoration undoes a step of the cost step's length: its radius */
  L->radius = L->cost_radius;
  return 1;
}

/* The nodes of (x, u, tf) as points, with the recovered controls, and the
 * info's figures; the status is the caller's (a feasible point passed the
 * final check already). */
static void write_result(const tg_ocp_settings *s, const tg_scenario *sc, const double *x, const double *u,
                         double tf, tg_point *nodes, tg_ocp_info *info) {
  tg_ocp_subproblem sp;
  double thrust[TG_OCP_NODES], bank[TG_OCP_NODES], alpha[TG_OCP_NODES];
  int i;
  tg_ocp_default_subproblem(&sp);
  info->final_time = tf;
  info->cost = tg_ocp_cost(&tg_ocp_lgl_grid, &sp.weights, sc, x, tf, NULL, NULL);
  if (!tg_ocp_final_check(s, sc, x, u, tf, thrust, bank, alpha, &info->defect_max, &info->max_violation) &&
      info->status == TG_OCP_STATUS_FEASIBLE)
    info->status = TG_OCP_STATUS_INFEASIBLE; /* never reached: a feasible point passed this check */
  for (i = 0; i < TG_OCP_NODES; ++i) {
    const double *xi = &x[TG_OCP_NX * i], *ui = &u[TG_OCP_NU * i];
    tg_point *p = &nodes[i];
    p->t = tg_ocp_node_time(tg_ocp_lgl_grid.tau[i], tf);
    p->x = xi[TG_OCP_X];
    p->y = xi[TG_OCP_Y];
    p->z = xi[TG_OCP_Z];
    p->v = xi[TG_OCP_V];
    p->gamma = xi[TG_OCP_GAMMA];
    p->psi = xi[TG_OCP_PSI];
    p->a = ui[TG_OCP_A];
    p->omega_gamma = ui[TG_OCP_WG];
    p->omega_psi = ui[TG_OCP_WP];
    p->thrust = thrust[i];
    p->bank = bank[i];
    p->alpha = alpha[i];
  }
}

/* The loop: one QP per pass, until stopped, the iteration limit or the QP budget. */
static void run_loop(tg_ocp_loop *L) {
  const tg_ocp_settings *s = L->set;
  while (L->iterations < s->max_iterations && !L->stopped) {
    const double v = violation(&L->cur);
    if (s->qp_budget > 0 && L->qp_iterations >= s->qp_budget) {
      L->status = TG_OCP_STATUS_BUDGET_SPENT;
      break;
    }
    if (!L->polish && v < 0.5 * L->polish_failed_at) L->polish = 1;
    if (quick_feasible(L) && L->have_feasible) {
      if (!cost_pass(L)) {
        L->status = TG_OCP_STATUS_FEASIBLE;
        break;
      }
    } else if (L->polish && (v <= TG_OCP_POLISH_START || L->repairing)) {
      projection_step(L);
    } else {
      trust_region_step(L);
    }
    keep_best(L);
    steer_on_stall(L);
  }
}

/* Position of the collocation polynomial at tau (barycentric Lagrange
 * through the nodes, weights b, tau not a node). */
static void polynomial_position(const double *x, const double *b, double tau, double p[3]) {
  double num[3] = {0.0, 0.0, 0.0}, den = 0.0;
  int j, k;
  for (j = 0; j < TG_OCP_NODES; ++j) {
    const double c = b[j] / (tau - tg_ocp_lgl_grid.tau[j]);
    for (k = 0; k < 3; ++k) num[k] += c * x[TG_OCP_NX * j + k];
    den += c;
  }
  for (k = 0; k < 3; ++k) p[k] = num[k] / den;
}

/* A clearance between the nodes as the check counts it: a non-finite h is
 * -TG_NONFINITE_VIOLATION (a deep dip, never a clear path). */
static double dip_value(double h) { return tg_is_finite(h) ? h : -TG_NONFINITE_VIOLATION; }

/* h of obstacle obs on the polynomial at tau (not a node), as dip_value. */
static double polynomial_clearance(const tg_obstacle *obs, const double *x, const double *b, double tau, double tf) {
  double p[3];
  polynomial_position(x, b, tau, p);
  return dip_value(tg_ocp_node_clearance(obs, p, tau, tf, NULL, NULL));
}

/* The smallest h of obs on the polynomial in (lo, hi), a bracket of its
 * minimum: golden-section search, TG_OCP_BETWEEN_GOLDEN_STEPS steps. */
static double golden_minimum(const tg_obstacle *obs, const double *x, const double *b, double tf, double lo,
                             double hi) {
  const double g = 0.6180339887498949;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double h1 = polynomial_clearance(obs, x, b, x1, tf), h2 = polynomial_clearance(obs, x, b, x2, tf);
  int it;
  for (it = 0; it < TG_OCP_BETWEEN_GOLDEN_STEPS; ++it) {
    if (h1 < h2) {
      hi = x2;
      x2 = x1;
      h2 = h1;
      x1 = hi - g * (hi - lo);
      h1 = polynomial_clearance(obs, x, b, x1, tf);
    } else {
      lo = x1;
      x1 = x2;
      h1 = h2;
      x2 = lo + g * (hi - lo);
      h2 = polynomial_clearance(obs, x, b, x2, tf);
    }
  }
  return min2(h1, h2);
}

/* The smallest clearance h of each obstacle along the polynomial between
 * the nodes of (x, tf), into min_h; returns the smallest of them. Per
 * interval and obstacle: TG_OCP_BETWEEN_SAMPLES instants inside it, then a
 * golden-section search between the neighbours of the smallest sample (h
 * is unimodal along a short arc past a convex body), so that a small body
 * the samples straddle is found too: on 300 adversarial scenarios the
 * samples alone had reported 17 of the answers that entered a body when
 * flown as clear (seed 234: 170 for a flown -0.84). */
static double between_nodes(const tg_scenario *sc, const double *x, double tf, double *min_h) {
  double b[TG_OCP_NODES], best_h[TG_OCP_CAPACITY], worst = TG_NONFINITE_VIOLATION;
  const double *tau = tg_ocp_lgl_grid.tau;
  int best_q[TG_OCP_CAPACITY];
  int i, j, q;
  /* the barycentric weights from D's first row: D_0j = (b_j / b_0) / (tau_0 - tau_j) */
  b[0] = 1.0;
  for (j = 1; j < TG_OCP_NODES; ++j) b[j] = tg_ocp_lgl_grid.d[j] * (tau[0] - tau[j]);
  for (j = 0; j < sc->n_obstacles; ++j) min_h[j] = TG_NONFINITE_VIOLATION;
  for (i = 1; i < TG_OCP_NODES; ++i) {
    const double step = (tau[i] - tau[i - 1]) / (TG_OCP_BETWEEN_SAMPLES + 1.0);
    for (j = 0; j < TG_OCP_CAPACITY; ++j) { /* the whole capacity: n_obstacles <= it */
      best_h[j] = TG_NONFINITE_VIOLATION;
      best_q[j] = 1;
    }
    for (q = 1; q <= TG_OCP_BETWEEN_SAMPLES; ++q) {
      const double t = tau[i - 1] + (tau[i] - tau[i - 1]) * q / (TG_OCP_BETWEEN_SAMPLES + 1.0);
      double p[3];
      polynomial_position(x, b, t, p);
      for (j = 0; j < sc->n_obstacles; ++j) {
        const double h = dip_value(tg_ocp_node_clearance(&sc->obstacles[j], p, t, tf, NULL, NULL));
        if (h < best_h[j]) {
          best_h[j] = h;
          best_q[j] = q;
        }
      }
    }
    for (j = 0; j < sc->n_obstacles; ++j) {
      double h = best_h[j];
      if (TG_OCP_BETWEEN_GOLDEN_STEPS > 0)
        h = min2(h, golden_minimum(&sc->obstacles[j], x, b, tf, tau[i - 1] + step * (best_q[j] - 1),
                                   tau[i - 1] + step * (best_q[j] + 1)));
      if (h < min_h[j]) min_h[j] = h;
      if (h < worst) worst = h;
    }
  }
  return worst;
}

/* One repair's levels: every obstacle the polynomial between the verified
 * nodes came within TG_OCP_BETWEEN_CLEAR of gets level = the nodes' own
 * smallest h of it + the deficit + TG_OCP_BETWEEN_PAD (as an extra over the
 * spec's level, monotone, capped). Returns how many were raised. */
static int raise_between_levels(tg_ocp_loop *L, const double *min_h) {
  tg_ocp_workspace *ws = L->ws;
  int raised = 0, i, j;
  for (j = 0; j < L->sc->n_obstacles; ++j) {
    const tg_obstacle *obs = &L->sc->obstacles[j];
    double nodes_h = TG_NONFINITE_VIOLATION, extra;
    if (!(min_h[j] < TG_OCP_BETWEEN_CLEAR)) continue;
    for (i = 1; i < TG_OCP_NODES; ++i) {
      const double h = tg_ocp_node_clearance(obs, &ws->fx[TG_OCP_NX * i], tg_ocp_lgl_grid.tau[i], ws->ftf, NULL, NULL);
      if (h < nodes_h) nodes_h = h;
    }
    extra = nodes_h + (TG_OCP_BETWEEN_CLEAR - min_h[j]) + TG_OCP_BETWEEN_PAD - tg_clearance_level(&ws->sp.prm, obs);
    if (extra > TG_OCP_BETWEEN_EXTRA_MAX) extra = TG_OCP_BETWEEN_EXTRA_MAX;
    if (!(tg_is_finite(extra) && extra > ws->level_extra[j] + 1e-9)) continue;
    ws->level_extra[j] = extra;
    ++raised;
  }
  return raised;
}

/* The repairs (above), from the cheapest verified point, while it cuts an
 * obstacle between its nodes and the iteration limit allows. */
static void repair_between_nodes(tg_ocp_loop *L) {
  tg_ocp_workspace *ws = L->ws;
  const tg_ocp_settings *s = L->set;
  double min_h[TG_OCP_CAPACITY];
  int j;
  for (j = 0; j < TG_OCP_CAPACITY; ++j) ws->level_extra[j] = 0.0;
  while (L->have_feasible && L->between_repairs < TG_OCP_BETWEEN_ROUNDS && L->iterations < s->max_iterations &&
         L->status != TG_OCP_STATUS_BUDGET_SPENT) {
    L->between_min_h = between_nodes(L->sc, ws->fx, ws->ftf, min_h);
    if (!(L->between_min_h < TG_OCP_BETWEEN_CLEAR) || !raise_between_levels(L, min_h)) return;
    ++L->between_repairs;
    /* keep the verified point; go on from it under the raised levels */
    memcpy(ws->kx, ws->fx, sizeof ws->kx);
    memcpy(ws->ku, ws->fu, sizeof ws->ku);
    ws->ktf = ws->ftf;
    memcpy(ws->x, ws->fx, sizeof ws->x);
    memcpy(ws->u, ws->fu, sizeof ws->u);
    ws->tf = ws->ftf;
    ws->sp.prm.level_extra = ws->level_extra;
    L->repairing = 1;
    begin_round(L, TG_OCP_BETWEEN_COST_PASSES);
    run_loop(L);
    if (!L->have_feasible) { /* none under the raised levels: the one before */
      memcpy(ws->fx, ws->kx, sizeof ws->fx);
      memcpy(ws->fu, ws->ku, sizeof ws->fu);
      ws->ftf = ws->ktf;
      L->have_feasible = 1;
      break;
    }
  }
  if (L->have_feasible) L->between_min_h = between_nodes(L->sc, ws->fx, ws->ftf, min_h);
}

int tg_ocp_nodes(void) { return TG_OCP_NODES; }

int tg_ocp_solve_with(void *wsp, size_t bytes, const tg_ocp_settings *settings, const tg_scenario *sc,
                      const tg_point *warm, int n_warm, tg_point *nodes, tg_ocp_info *out) {
  tg_ocp_workspace *ws = (tg_ocp_workspace *)wsp;
  tg_ocp_settings s;
  tg_ocp_loop L;
  int start_failed;
  if (!out || !nodes) return TG_OCP_STATUS_BAD_INPUT;
  memset(out, 0, sizeof *out);
  out->status = TG_OCP_STATUS_BAD_INPUT;
  if (settings) s = *settings;
  else tg_ocp_default_settings(&s);
  if (!ws || bytes < sizeof *ws || bad_scenario(sc) || bad_settings(&s) || n_warm < 0 ||
      n_warm > TG_OCP_WARM_MAX_POINTS || (n_warm > 0 && !warm))
    return out->status;
  if (s.max_iterations < 1) s.max_iterations = 1;
  if (s.max_iterations > TG_OCP_MAX_ITERATIONS_BOUND) s.max_iterations = TG_OCP_MAX_ITERATIONS_BOUND;

  memset(ws, 0, sizeof *ws);
  tg_ocp_default_subproblem(&ws->sp);
  ws->sp.penalty = s.penalty;
  {
    int k;
    for (k = 0; k <= TG_OCP_NODE_UNKNOWNS; ++k) ws->sp.trust_scale[k] = tg_ocp_trust_scale[k];
  }
  tg_qp_default_settings(&ws->qp_settings);
  ws->qp_settings.max_iterations = s.qp_max_iterations;
  if (n_warm > 0)
    start_failed = tg_ocp_warm_start(&tg_ocp_lgl_grid, warm, n_warm, s.warm_controls, ws->warm_scratch, ws->x,
                                     ws->u, &ws->tf) != 0;
  else
    start_failed = tg_ocp_cold_start(&tg_ocp_lgl_grid, sc, TG_OCP_FINAL_TIME_LO, TG_OCP_FINAL_TIME_HI, ws->x, ws->u,
                                     &ws->tf) != 0;
  if (start_failed) return out->status;

  memset(&L, 0, sizeof L);
  L.ws = ws;
  L.set = &s;
  L.sc = sc;
  L.penalty = s.penalty;
  L.warm = warm;
  L.n_warm = n_warm;
  begin_round(&L, TG_OCP_COST_PASSES);
  keep_best(&L);
  run_loop(&L);
  repair_between_nodes(&L);

  out->iterations = L.iterations;
  out->qp_iterations = L.qp_iterations;
  out->between_repairs = L.between_repairs;
  out->between_min_h = L.have_feasible ? L.between_min_h : 0.0;
  if (L.have_feasible) {
    /* the verified nodes either way; the stricter claim when asked for */
    out->status = s.clear_between && !(L.between_min_h >= 0.0) ? TG_OCP_STATUS_ENTERS_BETWEEN : TG_OCP_STATUS_FEASIBLE;
    write_result(&s, sc, ws->fx, ws->fu, ws->ftf, nodes, out);
  } else {
    /* stationary but the check failed, or stopped: the least violating point */
    out->status = L.status == TG_OCP_STATUS_FEASIBLE ? TG_OCP_STATUS_INFEASIBLE : L.status;
    write_result(&s, sc, ws->bx, ws->bu, ws->btf, nodes, out);
  }
  return out->status;
}
