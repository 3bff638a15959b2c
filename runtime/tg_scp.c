/* The SCP loop (docs/scp_subproblem.md): exact-penalty (l1) sequential
 * convex programming with a box trust region around the emitted QP solver.
 * Spec-specific: compiled with generated/<name>/tg_layout.h and tg_qp.h. */
#include "tg_names.h" /* first: this spec's C names (generated/<name>/) */

#include <math.h>
#include <string.h>

#include "tg_corridor.h"
#include "tg_finite.h"
#include "tg_flown_path.h"
#include "tg_math.h"
#include "tg_layout.h"
#include "tg_model.h"
#include "tg_qp.h"
#include "tg_recover.h"
#include "tg_runtime.h"
#include "tg_segment_clearance.h"

#define TG_NT (TG_N + 2) /* points P_0 ... P_{N+1} */
/* Trust-radius factor after a step that needed the second-order correction. */
#ifndef TG_SOC_SHRINK
#define TG_SOC_SHRINK 0.65
#endif
/* Below this worst violation the loop tries feasibility projections; each
 * must cut the violation by TG_POLISH_FACTOR to be kept. */
#ifndef TG_POLISH_START
#define TG_POLISH_START 0.3
#endif
#ifndef TG_POLISH_FACTOR
#define TG_POLISH_FACTOR 0.5
#endif
/* Share of the cost kept in a projection (0: pure feasibility; 0.2 made
 * the projections fail and cost 5 feasible solves in 30). */
#ifndef TG_POLISH_COST
#define TG_POLISH_COST 0.0
#endif
#ifndef TG_POLISH_PROXIMAL
#define TG_POLISH_PROXIMAL 1.0
#endif
/* The first QPs of an attempt are taken without the ratio test (the
 * paper's full steps): the first step moves the path out of the obstacles
 * through the exit half-spaces and its spacing errors, which the l1 merit
 * would reject, are what the next steps remove. */
/* Cost passes after the first verified point (each: one plain step and
 * its projections; at most TG_MAX_COST_PASSES, ending early by the rule
 * below) and the trust radius of their plain step, m. 0 returns the first
 * verified point (fastest: median 5 QP solves against 12, J_G p90 +29 %). */
#ifndef TG_COST_PASSES
#define TG_COST_PASSES 8
#endif
/* A cost pass stops, before its projections, when its QP predicts less
 * than this share of 1 + J_G: the verified point is then within ~0.1 % of
 * the local optimum (seeds 101..300: every one of 180 within 0.1 % of 8
 * full passes, at a median of 12 QP solves instead of 24; 3e-3: 11 QPs,
 * worst +8.3 %; stopping also when a pass gained < 1e-3: worst +24 %). */
#ifndef TG_COST_PASS_STOP
#define TG_COST_PASS_STOP 1e-3
#endif
#ifndef TG_COST_RADIUS
#define TG_COST_RADIUS 2.0
#endif
#ifndef TG_FREE_STEPS
#define TG_FREE_STEPS 2
#endif
/* An attempt that is still clearly infeasible after this many QPs restarts. */
#ifndef TG_FLAT_WINDOW
#define TG_FLAT_WINDOW 2
#endif
#define TG_FLAT_WINDOW_SLOTS 8 /* >= TG_FLAT_WINDOW */
#ifndef TG_STALL_ITERATIONS
#define TG_STALL_ITERATIONS 8
#endif
/* An accepted step that removes less than this share of the penalised
 * violation counts as slow; three in a row is a stall. */
/* The first TG_PATIENT_ATTEMPTS attempts (the best-ranked start shape and
 * the corridor's) are given up later: after TG_PATIENT_STALL_ITERATIONS QPs,
 * a flat worst violation over TG_PATIENT_FLAT_WINDOW passes, or steps that
 * remove less than TG_PATIENT_SLOW_PROGRESS of it (measured: some of them
 * converge after 10-50 QPs that the eager rules cut; docs/scp_subproblem.md,
 * "The corridor start"). */
#ifndef TG_PATIENT_ATTEMPTS
#define TG_PATIENT_ATTEMPTS 2
#endif
#define TG_PATIENT_FLAT_WINDOW 6 /* <= TG_FLAT_WINDOW_SLOTS */
#define TG_PATIENT_STALL_ITERATIONS 25
#define TG_PATIENT_SLOW_PROGRESS 0.005
#ifndef TG_SLOW_PROGRESS
#define TG_SLOW_PROGRESS 0.02
#endif
/* Start shapes (see initial_point) and how many of them one solve may try. */
#define TG_LATERAL_SHAPES 7
#define TG_VERTICAL_SHAPES 3
#define TG_START_SHAPES (TG_LATERAL_SHAPES * TG_VERTICAL_SHAPES)
/* 10 attempts (was 6): the dense fields (seeds 29, 59, 84) are solved by
 * their 7th-10th shape; the easy ones never restart, so the median is unchanged. */
#ifndef TG_MAX_ATTEMPTS
#define TG_MAX_ATTEMPTS 10
#endif
/* The attempt that starts from the corridor search's path (tg_corridor.h)
 * instead of the next start shape (-1: none): the second, so a scenario
 * whose first start succeeds never pays for the search. The search asks for
 * TG_CORRIDOR_MARGIN (h units) above each obstacle's level; its corners are
 * rounded by TG_CORRIDOR_SMOOTHING sweeps (smooth_points). Measured in
 * docs/scp_subproblem.md, "The corridor start". */
#ifndef TG_CORRIDOR_ATTEMPT
#define TG_CORRIDOR_ATTEMPT 1
#endif
#ifndef TG_CORRIDOR_MARGIN
#define TG_CORRIDOR_MARGIN 0.5
#endif
#ifndef TG_CORRIDOR_SMOOTHING
#define TG_CORRIDOR_SMOOTHING 8
#endif
/* 1: when every attempt has stalled, the least violating point of them all
 * is continued with the rest of the iteration limit (resume_best). */
#ifndef TG_RESUME_BEST
#define TG_RESUME_BEST 1
#endif

/* The flown-path check (docs/scp_subproblem.md, "The flown path"): the
 * verified point to be returned is flown (tg_flown_path.h) and must keep
 * h >= TG_FLOWN_CLEAR_LEVEL (tg_runtime.h) from every obstacle. When it does
 * not, at most TG_FLOWN_ROUNDS repairs: each raises the clearance level of
 * the obstacles the flown path came too near (monotone, per obstacle, this
 * solve only, at most TG_FLOWN_EXTRA_MAX above the spec's level) to the
 * plan's own smallest clearance of that obstacle plus the flown deficit plus
 * TG_FLOWN_PAD, and goes on with the SCP from that point under the raised
 * levels (feasibility projections first, kept while they lower the worst
 * violation; no restart from another start shape: a stall ends the round;
 * then the cost passes of the settings); what it verifies there also holds
 * at the spec's levels, and is flown again. */
/* TG_FLOWN_ROUNDS: tg_runtime.h (the WCET composition counts its checks). */
#ifndef TG_FLOWN_PAD
#define TG_FLOWN_PAD 0.05
#endif
#define TG_FLOWN_EXTRA_MAX 5.0
/* Cost passes after a repair round's first verified point (they may bring
 * the plan back towards the obstacle, down to the raised level). */
#ifndef TG_FLOWN_COST_PASSES
#define TG_FLOWN_COST_PASSES TG_MAX_COST_PASSES
#endif
/* A repair round's projection is kept when it cuts the worst violation by
 * this factor (TG_POLISH_FACTOR otherwise). */
#ifndef TG_FLOWN_POLISH_FACTOR
#define TG_FLOWN_POLISH_FACTOR 1.0
#endif
/* A raised level stays this far below the start's (and a stationary
 * obstacle's goal) clearance, which no plan can exceed. */
#define TG_FLOWN_END_GAP 1e-3

/* Input limits (docs/spec.md; the host's validator uses the same values:
 * generator/spec/scenario.hpp). Inside them no clearance, time or cost of
 * a point within the state bounds can overflow. */
#define TG_MIN_SEMI_AXIS 1e-3
#define TG_MAX_SEMI_AXIS 1e6
#define TG_MAX_OBSTACLE_CENTER 1e6
#define TG_MAX_OBSTACLE_SPEED 1e3
#define TG_MIN_EXPONENT 2.0
#define TG_MAX_EXPONENT 100.0
#define TG_MAX_REFERENCE 1e6
#define TG_MAX_TRUST_RADIUS 1e6
#define TG_MAX_PENALTY 1e12
#define TG_MAX_COST_PASSES 8
#define TG_SCP_MAX_ITERATIONS_BOUND 1000
/* The most a budget can ask for: every QP of the longest solve at its bound. */
#define TG_QP_BUDGET_MAX (TG_SCP_MAX_ITERATIONS_BOUND * TG_QP_MAX_ITERATIONS_BOUND)

/* Rows the trust region cannot reach (docs/scp_subproblem.md, "Rows the
 * trust region cannot reach"): a row g.x <= h is left out of a QP (written
 * as an idle row, 0 <= h) when g.x + TG_SCREEN_DELTA |g|_1 <= h at every
 * x of the QP's box; after the solve the answer must lie in the box
 * widened by TG_SCREEN_DELTA (m, m/s), which proves every such row holds
 * there. 0 turns the screen off. */
#ifndef TG_SCREEN_ROWS
#define TG_SCREEN_ROWS 1
#endif
#define TG_SCREEN_DELTA 1e-4
/* For tests only: 1 treats every screened answer that left rows out as if
 * it were outside the box, so the re-solve with the whole QP runs after
 * each such solve (tests/test_cli_screen_resolve.cpp). */
#ifndef TG_SCREEN_FORCE_RESOLVE
#define TG_SCREEN_FORCE_RESOLVE 0
#endif

/* Array sizes that stay valid C99 when a count is zero. */
#define TG_SLOT_TABLE (TG_N * (TG_SLOTS > 0 ? TG_SLOTS : 1))
#define TG_OBSTACLE_TABLE (TG_CAPACITY > 0 ? TG_CAPACITY : 1)
#define TG_SEGMENT_SLOT_TABLE ((TG_N + 1) * (TG_SEGMENT_SLOTS > 0 ? TG_SEGMENT_SLOTS : 1))
/* slot_class of an obstacle that may not take a slot (screened out) */
#define TG_SLOT_SKIP 254
/* An obstacle that held a slot keeps it while its margin over the trust
 * region (below) stays under this, in units of h = ln S: the rule that
 * stops two obstacles from trading one slot back and forth. */
#ifndef TG_SLOT_RELEASE
#define TG_SLOT_RELEASE 0.5
#endif

/* Scratch of the loop that holds nothing while a QP is solved, nor from one
 * QP to the next (each use fills it first): it lives over the private part
 * of the QP workspace, which holds nothing between solves either (tg_qp.h,
 * TG_QP_SCRATCH_OFFSET). */
typedef struct {
  double row_lin[TG_QP_M], row_true[TG_QP_M]; /* row values of the second-order correction */
  double scratch_x[TG_QP_N];
  double t_keep[TG_NT];
  tg_point check_points[TG_NT];      /* scratch of the final check */
  double flown[TG_FLOWN_SCRATCH_DOUBLES]; /* scratch of the flown-path check */
  tg_corridor_scratch corridor;           /* scratch of the corridor search */
  double corners[3 * TG_CORRIDOR_CORNERS];
  double corridor_reach[3 * TG_OBSTACLE_TABLE];
} tg_scp_scratch;

/* The QP workspace; between solves, its results and the loop's scratch. */
typedef union {
  tg_qp_workspace qp;
  struct {
    char results[TG_QP_SCRATCH_OFFSET]; /* x y z s of the last solve, read after it */
    tg_scp_scratch s;
  } between_solves;
} tg_qp_region;

/* The runtime's whole state: caller-owned through tg_solve_with. */
typedef struct {
  tg_qp_region u;
  tg_qp_data data;
  tg_qp_settings qp_settings;
  double pts[3 * TG_NT], v[TG_NT];   /* current iterate, start and goal included */
  double tpts[3 * TG_NT], tv[TG_NT]; /* trial point */
  double bpts[3 * TG_NT], bv[TG_NT]; /* least violating point of all attempts */
  double fpts[3 * TG_NT], fv[TG_NT]; /* cheapest point that passed the final check */
  double t[TG_NT];                   /* times of the current iterate (frozen in the QP) */
  double scratch_t[TG_NT];
  int shape_order[TG_START_SHAPES];
  double lambda[TG_N]; /* multipliers of the spacing equations, last QP */
  double lambda_prev[TG_N]; /* the multipliers the last QP was built with */
  /* Obstacle slots (docs/scp_subproblem.md, "Obstacle slots"): the obstacle
   * held by slot k of point i (-1: idle), kept from one QP to the next. */
  int slot_obstacle[TG_SLOT_TABLE];
  int segment_slot_obstacle[TG_SEGMENT_SLOT_TABLE]; /* the same per segment */
  double obs_h[TG_OBSTACLE_TABLE], obs_gh[3 * TG_OBSTACLE_TABLE]; /* h, grad h at one point */
  double obs_tau[TG_OBSTACLE_TABLE]; /* arc fraction of a segment's smallest clearance */
  double obs_level[TG_OBSTACLE_TABLE]; /* tg_clearance_level of each obstacle, this solve */
  double slot_margin[TG_OBSTACLE_TABLE];  /* scratch of the assignment */
  unsigned char slot_class[TG_OBSTACLE_TABLE];
  /* The flown-path check and repair (docs/scp_subproblem.md, "The flown
   * path"): each obstacle's smallest h along the flown path, its extra
   * clearance level this solve (0 until a repair raises it), and the verified
   * point returned when no repair gets clear. */
  double flown_h[TG_OBSTACLE_TABLE];
  double level_extra[TG_OBSTACLE_TABLE];
  double rpts[3 * TG_NT], rv[TG_NT];
  /* The interior-point budget (settings.qp_iteration_budget, 0: none). */
  int qp_budget, qp_max_per_solve, budget_spent;
} tg_scp_workspace;

/* The generator's model of this struct (TG_RUNTIME_WORKSPACE_BYTES, tg_layout.h;
 * generator/model/runtime_workspace.cpp) may not be smaller than it, so a
 * buffer sized by the macro is always enough; equal on the host (tested). A
 * field added here without the model stops the build. */
typedef char tg_workspace_model_is_enough[(sizeof(tg_scp_workspace) <= TG_RUNTIME_WORKSPACE_BYTES) ? 1 : -1];

/* The structure the generator emitted (tg_layout.h) is the one this file
 * writes: the QP's sizes (tg_qp.h) and the order of each row family's local
 * variables, which the model's derivatives (tg_model.h) fill in. */
#define TG_STATIC_CHECK(name, cond) typedef char tg_static_check_##name[(cond) ? 1 : -1]
TG_STATIC_CHECK(qp_sizes, TG_QP_N == TG_NVAR && TG_QP_M == TG_NROW && TG_QP_P == TG_N);
TG_STATIC_CHECK(segment_rows, TG_SEGMENT_ROWS == TG_SEG_ROWS && TG_SEGMENT_LOCALS == TG_SEG_LOCALS + 1 &&
                                  TG_SEGMENT_L_SLACK == TG_SEG_LOCALS);
TG_STATIC_CHECK(segment_locals, TG_SEGMENT_L_PREV2 == TG_L_PREV2 && TG_SEGMENT_L_PREV == TG_L_PREV &&
                                    TG_SEGMENT_L_CUR == TG_L_CUR && TG_SEGMENT_L_SPEED_PREV == TG_L_VPREV &&
                                    TG_SEGMENT_L_SPEED_CUR == TG_L_VCUR);
/* tg_spacing's gradient: P_{i-1}, P_i, P_{i+1}; tg_segment_time's Jacobian:
 * P_{i-1}, P_i, v_{i-1}, v_i */
TG_STATIC_CHECK(spacing_locals, TG_SPACING_L_PREV == 0 && TG_SPACING_L_CUR == 3 && TG_SPACING_L_NEXT == 6 &&
                                    TG_SPACING_L_SLACK == 9 && TG_SPACING_LOCALS == 10);
TG_STATIC_CHECK(time_locals, TG_TIME_L_PREV == 0 && TG_TIME_L_CUR == 3 && TG_TIME_L_SPEED_PREV == 6 &&
                                 TG_TIME_L_SPEED_CUR == 7 && TG_TIME_LOCALS == 10);
TG_STATIC_CHECK(clearance_locals, TG_CLEARANCE_LOCALS == 5 && TG_SEGMENT_CLEARANCE_LOCALS == 9);

/* min and max that pass a NaN on from either argument (never drop it). */
static double min2(double a, double b) { return (a < b || tg_is_nan(a)) ? a : b; }
static double max2(double a, double b) { return (a > b || tg_is_nan(a)) ? a : b; }

static void spec_params(tg_params *p) {
  p->n_points = TG_N;
  p->mass = TG_MASS;
  p->air_density = TG_AIR_DENSITY;
  p->wing_area = TG_WING_AREA;
  p->gravity = TG_GRAVITY;
  p->cd0 = TG_CD0;
  p->cl_alpha = TG_CL_ALPHA;
  p->k_induced = TG_K_INDUCED;
  p->alpha_max = TG_ALPHA_MAX;
  p->bank_max = TG_BANK_MAX;
  p->thrust_max = TG_THRUST_MAX;
  p->lo[0] = TG_X_LO; p->hi[0] = TG_X_HI;
  p->lo[1] = TG_Y_LO; p->hi[1] = TG_Y_HI;
  p->lo[2] = TG_Z_LO; p->hi[2] = TG_Z_HI;
  p->lo[3] = TG_V_LO; p->hi[3] = TG_V_HI;
  p->gamma_lo = TG_GAMMA_LO;
  p->gamma_hi = TG_GAMMA_HI;
  p->kappa = TG_KAPPA;
  p->beta = TG_BETA;
  p->eta = TG_ETA;
  p->robustness = TG_ROBUSTNESS;
  p->eps_s = TG_EPS_S;
  p->eps_c = TG_EPS_C;
  p->standoff = TG_STANDOFF;
  /* Always: "feasible" means clear along the segments too, also when the
   * QP has no rows for them (segment_slots 0, the paper's problem). */
  p->segment_clearance = 1;
  p->level_extra = NULL; /* the geometric problem's own levels (a flown repair sets them) */
}

int tg_points(void) { return TG_N; }
int tg_obstacle_capacity(void) { return TG_CAPACITY; }
size_t tg_workspace_size(void) { return sizeof(tg_scp_workspace); }

void tg_spec_vehicle(tg_vehicle *veh) {
  veh->mass = TG_MASS;
  veh->air_density = TG_AIR_DENSITY;
  veh->wing_area = TG_WING_AREA;
  veh->gravity = TG_GRAVITY;
  veh->cd0 = TG_CD0;
  veh->k_induced = TG_K_INDUCED;
  veh->cl_alpha = TG_CL_ALPHA;
  veh->alpha_max = TG_ALPHA_MAX;
  veh->bank_max = TG_BANK_MAX;
  veh->thrust_max = TG_THRUST_MAX;
}

void tg_default_settings(tg_scp_settings *s) {
  s->max_iterations = TG_SCP_MAX_ITERATIONS;
  s->trust_radius = TG_SCP_TRUST_RADIUS;
  s->trust_radius_min = 1e-6;
  s->trust_radius_max = 4.0 * TG_SCP_TRUST_RADIUS;
  s->penalty = TG_SCP_PENALTY;
  s->feasibility_tolerance = TG_SCP_TOLERANCE;
  s->optimality_tolerance = 1e-3;
  s->proximal = 1e-2;
  s->clearance_margin = 1e-4;
  s->second_order_correction = 1;
  s->qp_max_iterations = 0; /* 0: the solver's default */
  s->cost_passes = TG_COST_PASSES;
  s->qp_iteration_budget = 0;
}

/* QP variable of coordinate c (x y z v) of point k; -1 for fixed data
 * (tg_layout.h's rule, checked against the generator's in tg_layout.c). */
static int var_index(int k, int c) { return TG_VAR_INDEX(k, c); }

/* Entries [offset, offset + count) of block b (a point's or a segment's) of
 * a position table stored by runs (tg_layout.h) into out. */
static void layout_row(const tg_layout_runs *t, int b, int offset, int count, tg_layout_pos_t *out) {
  const int r = t->run[b], k = b - t->first[r];
  const tg_layout_pos_t *base = &t->base[r * t->width + offset], *step = &t->step[r * t->width + offset];
  int l;
  for (l = 0; l < count; ++l) out[l] = (tg_layout_pos_t)(base[l] + k * step[l]);
}

/* Clearance row of point i inside obstacle obs, as g . P - dh_dt t >= rhs'
 * (written like the linearised h): the tangent half-space of the level set
 * h = eps where the point leaves it moving perpendicular to the path, in
 * the direction the obstacle's h grows fastest. Linearising h itself deep
 * inside a high-exponent obstacle says almost nothing about where its
 * surface is (the ratio test then keeps the steps short); the half-space
 * is exact on the surface, conservative off it, and the perpendicular
 * direction is the same for every point of a straight path through the
 * obstacle, so the path is pushed to one side as a whole instead of being
 * squeezed along itself. Scaled so the row's value at the iterate equals
 * the true violation eps - h0 (the merit's measure). Returns 0 when no exit
 * is found (the caller then linearises h). */
static int exit_halfspace(const tg_obstacle *obs, const double *pts, int i, double t, double eps,
                          double h0, double g[3], double *dh_dt, double *rhs) {
  const double *p = &pts[3 * i];
  double tau[3], u[3], q[3], n[3], tt = 0.0, uu = 0.0, un = 0.0, depth = 0.0, scale;
  int k;
  for (k = 0; k < 3; ++k) {
    tau[k] = pts[3 * (i + 1) + k] - pts[3 * (i - 1) + k];
    tt += tau[k] * tau[k];
  }
  if (!(tt > 0.0)) return 0;
  for (k = 0; k < 3; ++k) un += g[k] * tau[k];
  for (k = 0; k < 3; ++k) {
    u[k] = g[k] - un / tt * tau[k];
    uu += u[k] * u[k];
  }
  if (!(uu > 1e-24)) return 0;
  uu = sqrt(uu);
  for (k = 0; k < 3; ++k) u[k] /= uu;
  if (!tg_clearance_exit(obs, p, t, u, eps, q, n)) return 0;
  for (k = 0; k < 3; ++k) depth += n[k] * (q[k] - p[k]);
  if (!(depth > 1e-9)) return 0;
  scale = (eps - h0) / depth;
  *rhs = 0.0;
  for (k = 0; k < 3; ++k) {
    g[k] = scale * n[k];
    *rhs -= g[k] * q[k];
  }
  *dh_dt = tg_clearance_rate(obs, g);
  return 1;
}

/* Every number a clearance row is built from is finite. */
static int clearance_finite(double h, const double gh[3], double dh_dt, double t) {
  return tg_is_finite(h) && tg_is_finite(gh[0]) && tg_is_finite(gh[1]) && tg_is_finite(gh[2]) &&
         tg_is_finite(dh_dt) && tg_is_finite(t);
}

/* Assigns to point i's TG_SLOTS clearance rows the obstacles that matter
 * most there, from the clearances h and gradients gh of every obstacle at
 * the iterate (ws->obs_h, ws->obs_gh, filled by assemble, which needs them
 * for the robustness term anyway). An obstacle's margin is the smallest
 * clearance its linearisation allows over the box trust region, h - eps -
 * radius |grad h|_1. Priority, in this order: violated now (h < eps: it must
 * enter, so a violated obstacle left out gets a slot at the next QP); could
 * be violated within the trust region (margin < 0); held a slot at the last
 * QP and its margin is still below TG_SLOT_RELEASE (it stays until clear by
 * that margin, so two obstacles cannot trade a slot back and forth);
 * everything else. Within a class, a slot's last holder first, then the
 * smaller margin, then the lower index: deterministic. The final check tests
 * every obstacle at every point, so correctness never rests on this choice,
 * only the speed of getting there. */
static void assign_slots(tg_scp_workspace *ws, const tg_scenario *sc, int *slot, int n_slots,
                         double radius, double margin) {
  int j, k;
  for (j = 0; j < sc->n_obstacles; ++j) {
    const double *gh = &ws->obs_gh[3 * j], eps = ws->obs_level[j] + margin;
    if (ws->slot_class[j] == TG_SLOT_SKIP) continue; /* the caller screened it out */
    double h = ws->obs_h[j], m = h - eps - radius * (fabs(gh[0]) + fabs(gh[1]) + fabs(gh[2]));
    int held = 0;
    for (k = 0; k < n_slots; ++k) held |= slot[k] == j;
    if (!(tg_is_finite(h) && tg_is_finite(m))) { /* overflowed: treat as most violated */
      h = -TG_NONFINITE_VIOLATION;
      m = -TG_NONFINITE_VIOLATION;
    }
    ws->slot_margin[j] = m;
    /* class * 2 + (0 for a last holder): smaller is more urgent */
    ws->slot_class[j] = (unsigned char)(2 * (h < eps ? 0 : m < 0.0 ? 1 : (held && m < TG_SLOT_RELEASE) ? 2 : 3) +
                                        (held ? 0 : 1));
  }
  for (k = 0; k < n_slots; ++k) {
    int best = -1;
    for (j = 0; j < sc->n_obstacles; ++j) {
      if (ws->slot_class[j] >= TG_SLOT_SKIP) continue; /* screened out, or taken by an earlier slot */
      if (best < 0 || ws->slot_class[j] < ws->slot_class[best] ||
          (ws->slot_class[j] == ws->slot_class[best] && ws->slot_margin[j] < ws->slot_margin[best]))
        best = j;
    }
    slot[k] = best;
    if (best >= 0) ws->slot_class[best] = 255;
  }
}

/* Every slot idle: the state before the first QP of an attempt. */
static void clear_slots(tg_scp_workspace *ws) {
  int k;
  for (k = 0; k < TG_SLOT_TABLE; ++k) ws->slot_obstacle[k] = -1;
  for (k = 0; k < TG_SEGMENT_SLOT_TABLE; ++k) ws->segment_slot_obstacle[k] = -1;
}

/* Segment i's clearance rows (docs/scp_subproblem.md, "Segment clearance"):
 * each of its TG_SEGMENT_SLOTS rows holds one obstacle's smallest clearance
 * along the segment, linearised at its minimiser P* = (1 - tau) P_{i-1} +
 * tau P_i, reached at t* = (1 - f) t_{i-1} + f t_i (f frozen with tau): by
 * the envelope theorem the gradient of the minimum is the gradient there.
 * The slots are assigned like the points' (assign_slots) among the
 * obstacles a box screen finds within TG_SLOT_RELEASE of the segment now
 * and those that already hold one of its slots; with reassign == 0 only
 * the holders are recomputed (the second-order correction's rows must line
 * up with the QP it corrects). Shares the segment's slack. */
static void segment_clearance_rows(tg_scp_workspace *ws, tg_qp_data *d, const double *pts,
                                   const double *vv, int i, int reassign, const tg_scenario *sc,
                                   double radius, double margin) {
  int *slot = &ws->segment_slot_obstacle[(i - 1) * TG_SEGMENT_SLOTS];
  const double *pa = &pts[3 * (i - 1)], *pb = &pts[3 * i];
  const double ta = ws->t[i - 1], tb = ws->t[i];
  int j, k, a;
  for (j = 0; j < sc->n_obstacles; ++j) {
    const tg_obstacle *o = &sc->obstacles[j];
    int held = 0;
    for (k = 0; k < TG_SEGMENT_SLOTS; ++k) held |= slot[k] == j;
    ws->slot_class[j] = TG_SLOT_SKIP;
    if (!held && !(reassign && tg_segment_near(o, pa, pb, ta, tb, ws->obs_level[j] + margin + TG_SLOT_RELEASE,
                                                0.0)))
      continue;
    ws->slot_class[j] = 0;
    ws->obs_h[j] = tg_segment_min_clearance(o, pa, pb, ta, tb, vv[i - 1], vv[i], &ws->obs_tau[j],
                                            &ws->obs_gh[3 * j]);
  }
  if (reassign) assign_slots(ws, sc, slot, TG_SEGMENT_SLOTS, radius, margin);
  for (k = 0; k < TG_SEGMENT_SLOTS; ++k) {
    const int row = TG_ROW_SEGMENT_CLEARANCE + (i - 1) * TG_SEGMENT_SLOTS + k;
    tg_layout_pos_t pos[TG_SEGMENT_CLEARANCE_LOCALS];
    double h0, tau, f, dh_dt, rhs, eps;
    const double *gh;
    j = slot[k];
    if (j < 0 || j >= sc->n_obstacles) { /* idle slot: 0 <= 1 */
      d->h[row] = 1.0;
      continue;
    }
    layout_row(&tg_layout_segment_clearance_pos, i - 1, k * TG_SEGMENT_CLEARANCE_LOCALS, TG_SEGMENT_CLEARANCE_LOCALS,
               pos);
    eps = ws->obs_level[j] + margin;
    h0 = ws->obs_h[j];
    tau = ws->obs_tau[j];
    gh = &ws->obs_gh[3 * j];
    f = tg_segment_time_fraction(vv[i - 1], vv[i], tau);
    dh_dt = tg_clearance_rate(&sc->obstacles[j], gh);
    if (!clearance_finite(h0, gh, dh_dt, ta + (tb - ta) * f) || !tg_is_finite(tau)) {
      d->G[pos[TG_SEGMENT_CLEARANCE_L_SLACK]] = -1.0; /* violated, as for a point: slack >= 1 */
      d->h[row] = -1.0;
      continue;
    }
    /* as the point rows: S linearised outside the clearance, h inside */
    rhs = h0 >= eps ? 1.0 - tg_exp(eps - h0) : h0 - eps;
    for (a = 0; a < 3; ++a) {
      const double wa = (1.0 - tau) * gh[a], wb = tau * gh[a];
      if (pos[TG_SEGMENT_CLEARANCE_L_FROM + a] >= 0) {
        d->G[pos[TG_SEGMENT_CLEARANCE_L_FROM + a]] = -wa;
        rhs -= wa * pa[a];
      }
      if (pos[TG_SEGMENT_CLEARANCE_L_TO + a] >= 0) {
        d->G[pos[TG_SEGMENT_CLEARANCE_L_TO + a]] = -wb;
        rhs -= wb * pb[a];
      }
    }
    if (pos[TG_SEGMENT_CLEARANCE_L_TIME_FROM] >= 0) {
      d->G[pos[TG_SEGMENT_CLEARANCE_L_TIME_FROM]] = -(1.0 - f) * dh_dt;
      rhs -= (1.0 - f) * dh_dt * ta;
    }
    if (pos[TG_SEGMENT_CLEARANCE_L_TIME_TO] >= 0) {
      d->G[pos[TG_SEGMENT_CLEARANCE_L_TIME_TO]] = -f * dh_dt;
      rhs -= f * dh_dt * tb;
    }
    d->G[pos[TG_SEGMENT_CLEARANCE_L_SLACK]] = -1.0;
    d->h[row] = rhs;
  }
}

/* The QP of one SCP step linearised at (pts, vv) with t frozen at ws->t
 * (recomputed from (pts, vv) first when refresh_times). */
static void assemble(tg_scp_workspace *ws, tg_qp_data *d, const double *pts, const double *vv,
                     int refresh_times, int reassign, const tg_params *prm, const tg_scenario *sc,
                     double radius, double mu, double rho, double margin, double cs) {
  /* The QP asks for a little more clearance than the check: the time lag of
   * moving obstacles (t frozen in the model) then errs on the safe side. */
  int i, j, c, r, l, k;
  memset(d, 0, sizeof *d);
  if (refresh_times) tg_point_times(pts, vv, TG_NT, ws->t);

  /* Cost: proximal term, lateral and vertical deviation, spacing chain. */
  for (i = 1; i <= TG_N; ++i)
    for (c = 0; c < 4; ++c) {
      const int x = var_index(i, c);
      const double w0 = c < 3 ? pts[3 * i + c] : vv[i];
      d->P[tg_layout_p_diag_pos[x]] += mu;
      d->q[x] -= mu * w0;
    }
  for (i = 1; i <= TG_N; ++i) {
    d->P[tg_layout_p_diag_pos[var_index(i, 1)]] += cs * 2.0 * prm->beta;
    d->q[var_index(i, 1)] -= cs * 2.0 * prm->beta * sc->reference[0];
    d->P[tg_layout_p_diag_pos[var_index(i, 2)]] += cs * 2.0 * prm->eta;
    d->q[var_index(i, 2)] -= cs * 2.0 * prm->eta * sc->reference[1];
  }
  /* Segment k carries 2 kappa |d_k|^2 / 2 of the cost and, SQP-style, the
   * curvature the spacing equations give the Lagrangian with the last QP's
   * multipliers, omega_k/2 |d_k - d_k0|^2 (omega_k = 2 (lambda_{k-1} -
   * lambda_k), clipped so the sum stays convex): the l1 merit's curvature
   * along the curved spacing constraints is then modelled, so long steps
   * pass the ratio test. */
  for (i = 1; i <= TG_N + 1; ++i) {
    const double lam_prev = i >= 2 ? ws->lambda[i - 2] : 0.0;
    const double lam_next = i <= TG_N ? ws->lambda[i - 1] : 0.0;
    double omega = 2.0 * (lam_prev - lam_next);
    if (2.0 * prm->kappa + omega < 0.2 * prm->kappa) omega = -1.8 * prm->kappa;
    omega *= cs;
    for (c = 0; c < 3; ++c) {
      const int xa = var_index(i - 1, c), xb = var_index(i, c);
      const double weight = cs * 2.0 * prm->kappa + omega;
      const double d0 = pts[3 * i + c] - pts[3 * (i - 1) + c];
      if (xa >= 0) d->P[tg_layout_p_diag_pos[xa]] += weight;
      if (xb >= 0) d->P[tg_layout_p_diag_pos[xb]] += weight;
      if (xa >= 0 && xb >= 0) d->P[tg_layout_p_chain_pos[3 * (i - 2) + c]] -= weight;
      if (xa >= 0 && xb < 0) d->q[xa] -= weight * pts[3 * i + c];
      if (xb >= 0 && xa < 0) d->q[xb] -= weight * pts[3 * (i - 1) + c];
      /* the omega part's linear term, so it adds no first-order change */
      if (xa >= 0) d->q[xa] += omega * d0;
      if (xb >= 0) d->q[xb] -= omega * d0;
    }
  }
  for (k = 0; k < TG_N_SLACKS; ++k) d->q[TG_NW + k] = rho;

  /* Obstacles: the robustness term of every obstacle (cost only), and one
   * clearance row per slot for the obstacle assigned to it. */
  for (i = 1; i <= TG_N; ++i) {
    const double *p = &pts[3 * i];
    for (j = 0; j < sc->n_obstacles; ++j) {
      double *gh = &ws->obs_gh[3 * j], gr[3], hr[9], h0, dh_dt;
      int a, b;
      h0 = ws->obs_h[j] = tg_obstacle_clearance(&sc->obstacles[j], p, ws->t[i], gh);
      dh_dt = tg_clearance_rate(&sc->obstacles[j], gh);
      if (!clearance_finite(h0, gh, dh_dt, ws->t[i])) continue; /* its slot row says "violated" */
      tg_robustness(cs * prm->robustness, h0, gh, gr, hr);
      d->q[TG_VAR_TIME + i - 1] += tg_clearance_rate(&sc->obstacles[j], gr); /* dr/dt, same rule */
      for (a = 0; a < 3; ++a) {
        double hp = 0.0;
        for (b = 0; b < 3; ++b) hp += hr[3 * a + b] * p[b];
        d->q[var_index(i, a)] += gr[a] - hp;
        for (b = a; b < 3; ++b) d->P[tg_layout_p_block_pos[9 * (i - 1) + 3 * a + b]] += hr[3 * a + b];
      }
    }
    if (reassign) {
      memset(ws->slot_class, 0, sizeof ws->slot_class); /* every obstacle may take a slot */
      assign_slots(ws, sc, &ws->slot_obstacle[(i - 1) * TG_SLOTS], TG_SLOTS, radius, margin);
    }
    for (k = 0; k < TG_SLOTS; ++k) {
      const int row = TG_ROW_CLEARANCE + (i - 1) * TG_SLOTS + k;
      tg_layout_pos_t pos[TG_CLEARANCE_LOCALS];
      double gh[3], h0, rhs, dh_dt, eps;
      int a;
      j = ws->slot_obstacle[(i - 1) * TG_SLOTS + k];
      if (j < 0 || j >= sc->n_obstacles) { /* idle slot: 0 <= 1 */
        d->h[row] = 1.0;
        continue;
      }
      layout_row(&tg_layout_clearance_pos, i - 1, k * TG_CLEARANCE_LOCALS, TG_CLEARANCE_LOCALS, pos);
      eps = ws->obs_level[j] + margin;
      /* the clearance computed above; gh is a copy: exit_halfspace rewrites it */
      h0 = ws->obs_h[j];
      for (a = 0; a < 3; ++a) gh[a] = ws->obs_gh[3 * j + a];
      /* h moves with t through the obstacle's centre: dh/dt = -grad h . v_o */
      dh_dt = tg_clearance_rate(&sc->obstacles[j], gh);
      if (!clearance_finite(h0, gh, dh_dt, ws->t[i])) {
        /* A clearance that overflowed is violated, not unknown: the row
         * becomes "slack >= 1", which no step can satisfy without paying
         * the penalty. */
        d->G[pos[TG_CLEARANCE_L_SLACK]] = -1.0;
        d->h[row] = -1.0;
        continue;
      }
      /* Outside the clearance, linearise S >= e^eps_s (S convex: the
       * linearisation is conservative, a clear point stays clear at frozen
       * t); inside, linearise h = ln S >= eps_s (well scaled when deep). */
      if (h0 < eps && exit_halfspace(&sc->obstacles[j], pts, i, ws->t[i], eps, h0, gh, &dh_dt, &rhs)) {
        /* inside: the tangent half-space at the exit point (see exit_halfspace) */
      } else {
        rhs = h0 >= eps ? 1.0 - tg_exp(eps - h0) : h0 - eps;
        for (a = 0; a < 3; ++a) rhs -= gh[a] * p[a];
      }
      for (a = 0; a < 3; ++a) d->G[pos[TG_CLEARANCE_L_POINT + a]] = -gh[a];
      d->G[pos[TG_CLEARANCE_L_SLACK]] = -1.0;
      d->G[pos[TG_CLEARANCE_L_TIME]] = -dh_dt;
      d->h[row] = rhs - dh_dt * ws->t[i];
    }
  }

  /* Segments: clearance between the points, path angle and Table 4 rows. */
  for (i = 1; i <= TG_N + 1 && TG_SEGMENT_SLOTS > 0; ++i)
    segment_clearance_rows(ws, d, pts, vv, i, reassign, sc, radius, margin);
  for (i = 1; i <= TG_N + 1; ++i) {
    double g[TG_SEG_ROWS], jac[TG_SEG_ROWS][TG_SEG_LOCALS], local[TG_SEG_LOCALS];
    for (c = 0; c < 3; ++c) {
      local[TG_L_PREV2 + c] = i >= 2 ? pts[3 * (i - 2) + c] : 0.0;
      local[TG_L_PREV + c] = pts[3 * (i - 1) + c];
      local[TG_L_CUR + c] = pts[3 * i + c];
    }
    local[TG_L_VPREV] = vv[i - 1];
    local[TG_L_VCUR] = vv[i];
    tg_segment_constraints(prm, i >= 2 ? &pts[3 * (i - 2)] : NULL, &pts[3 * (i - 1)],
                           &pts[3 * i], vv[i - 1], vv[i], sc->start[4], sc->start[5], g,
                           jac, NULL);
    for (r = 0; r < TG_SEG_ROWS; ++r) {
      tg_layout_pos_t pos[TG_SEGMENT_LOCALS];
      double rhs = -g[r];
      layout_row(&tg_layout_segment_pos, i - 1, r * TG_SEGMENT_LOCALS, TG_SEGMENT_LOCALS, pos);
      for (l = 0; l < TG_SEG_LOCALS; ++l)
        if (pos[l] >= 0) {
          d->G[pos[l]] += jac[r][l]; /* += : v_{N+1} and v_N share a column */
          rhs += jac[r][l] * local[l];
        }
      d->G[pos[TG_SEGMENT_L_SLACK]] = -1.0;
      d->h[TG_ROW_SEGMENT + (i - 1) * TG_SEGMENT_ROWS + r] = rhs;
    }
  }

  /* Equal spacing, |c + J d| <= s as two rows. */
  for (i = 1; i <= TG_N; ++i) {
    double grad[9];
    const double *p0 = &pts[3 * (i - 1)];
    const double c0 = tg_spacing(p0, &pts[3 * i], &pts[3 * (i + 1)], grad);
    double lin = 0.0;
    for (r = 0; r < 2; ++r) {
      tg_layout_pos_t pos[TG_SPACING_LOCALS];
      const double sgn = r == 0 ? 1.0 : -1.0;
      layout_row(&tg_layout_spacing_pos, i - 1, r * TG_SPACING_LOCALS, TG_SPACING_LOCALS, pos);
      lin = 0.0;
      for (l = 0; l < 9; ++l)
        if (pos[l] >= 0) {
          d->G[pos[l]] = sgn * grad[l];
          lin += grad[l] * p0[l];
        }
      d->G[pos[TG_SPACING_L_SLACK]] = -1.0;
      d->h[TG_ROW_SPACING + 2 * (i - 1) + r] = sgn * (lin - c0);
    }
  }

  /* Time equations t_i - t_{i-1} = dt_i (Eq. 13), linearised: moving
   * obstacles then see how every point and speed shifts t_i. */
  for (i = 1; i <= TG_N; ++i) {
    tg_layout_pos_t pos[TG_TIME_LOCALS];
    double jac[8], local[8], rhs;
    const double dt0 = tg_segment_time(&pts[3 * (i - 1)], &pts[3 * i], vv[i - 1], vv[i], jac);
    layout_row(&tg_layout_time_pos, i - 1, 0, TG_TIME_LOCALS, pos);
    for (c = 0; c < 3; ++c) {
      local[c] = pts[3 * (i - 1) + c];
      local[3 + c] = pts[3 * i + c];
    }
    local[6] = vv[i - 1];
    local[7] = vv[i];
    rhs = dt0;
    for (l = 0; l < 8; ++l)
      if (pos[l] >= 0) {
        d->A[pos[l]] -= jac[l];
        rhs -= jac[l] * local[l];
      }
    if (pos[TG_TIME_L_TIME_PREV] >= 0) d->A[pos[TG_TIME_L_TIME_PREV]] -= 1.0;
    d->A[pos[TG_TIME_L_TIME_CUR]] += 1.0;
    d->b[i - 1] = rhs;
  }

  /* Slacks >= 0; state bounds intersected with the trust region. */
  for (k = 0; k < TG_N_SLACKS; ++k) {
    d->G[tg_layout_slack_pos[k]] = -1.0;
    d->h[TG_ROW_SLACK + k] = 0.0;
  }
  for (i = 1; i <= TG_N; ++i)
    for (c = 0; c < 4; ++c) {
      const int x = var_index(i, c);
      const double w0 = c < 3 ? pts[3 * i + c] : vv[i];
      d->G[tg_layout_lower_pos[x]] = -1.0;
      d->h[TG_ROW_LOWER + x] = -max2(prm->lo[c], w0 - radius);
      d->G[tg_layout_upper_pos[x]] = 1.0;
      d->h[TG_ROW_UPPER + x] = min2(prm->hi[c], w0 + radius);
    }
}

/* 1/2 x'Px + q'x with P stored as its upper triangle. */
static double qp_objective(const tg_qp_data *d, const double *x) {
  double f = 0.0;
  int col, k;
  for (col = 0; col < TG_QP_N; ++col) {
    f += d->q[col] * x[col];
    for (k = tg_qp_P_colptr[col]; k < tg_qp_P_colptr[col + 1]; ++k) {
      const int row = tg_qp_P_rowind[k];
      const double term = d->P[k] * x[row] * x[col];
      f += row == col ? 0.5 * term : term;
    }
  }
  return f;
}

/* out = G x - h, row by row. */
static void row_values(const tg_qp_data *d, const double *x, double *out) {
  int col, k;
  for (k = 0; k < TG_QP_M; ++k) out[k] = -d->h[k];
  for (col = 0; col < TG_QP_N; ++col)
    for (k = tg_qp_G_colptr[col]; k < tg_qp_G_colptr[col + 1]; ++k)
      out[tg_qp_G_rowind[k]] += d->G[k] * x[col];
}

/* The screen (TG_SCREEN_ROWS above). Over the QP's box — a point's x, y, z,
 * v within its lower and upper rows (the state bounds intersected with the
 * trust region), slacks >= 0, times free — the largest value of each row
 * before the slack rows is the sum of max(g lo, g hi) over its entries
 * (+inf with a time entry or a positive slack entry); a row whose largest
 * value plus TG_SCREEN_DELTA |g|_1 is at most h cannot bind anywhere in
 * the box: its entries are zeroed and h is kept (raised to 0 if below), so
 * the QP solver sees an idle row and skips it. The lower, upper and slack
 * rows are never touched. Returns how many rows were left out. Uses the
 * second-order correction's row buffers as scratch (free here). */
static int screen_rows(tg_scp_workspace *ws, tg_qp_data *d) {
  tg_scp_scratch *scr = &ws->u.between_solves.s;
  double *most = scr->row_lin, *l1 = scr->row_true;
  int col, k, r, dropped = 0;
  if (!TG_SCREEN_ROWS) return 0;
  for (r = 0; r < TG_ROW_SLACK; ++r) most[r] = l1[r] = 0.0;
  for (col = 0; col < TG_QP_N; ++col) {
    const int box = col < TG_NW, slack = !box && col < TG_NW + TG_N_SLACKS;
    const double lo = box ? -d->h[TG_ROW_LOWER + col] : slack ? 0.0 : -HUGE_VAL;
    const double hi = box ? d->h[TG_ROW_UPPER + col] : HUGE_VAL;
    for (k = tg_qp_G_colptr[col]; k < tg_qp_G_colptr[col + 1]; ++k) {
      const double g = d->G[k];
      r = tg_qp_G_rowind[k];
      if (r >= TG_ROW_SLACK || g == 0.0) continue;
      most[r] += g > 0.0 ? g * hi : g * lo;
      l1[r] += fabs(g);
    }
  }
  for (r = 0; r < TG_ROW_SLACK; ++r) {
    if (!(l1[r] > 0.0 && tg_is_finite(most[r]) && most[r] + TG_SCREEN_DELTA * l1[r] <= d->h[r])) {
      l1[r] = 0.0; /* kept */
      continue;
    }
    l1[r] = 1.0; /* left out */
    if (d->h[r] < 0.0) d->h[r] = 0.0;
    ++dropped;
  }
  if (dropped)
    for (k = 0; k < TG_QP_G_NNZ; ++k) {
      r = tg_qp_G_rowind[k];
      if (r < TG_ROW_SLACK && l1[r] > 0.0) d->G[k] = 0.0;
    }
  return dropped;
}

/* After a screened solve: the answer lies in the box widened by
 * TG_SCREEN_DELTA (slacks >= -TG_SCREEN_DELTA), so every row the screen
 * left out holds at it. The box rows are never screened: d still has them. */
static int screened_answer_holds(const tg_scp_workspace *ws, const tg_qp_data *d) {
  const double *x = ws->u.qp.x;
  int col;
  for (col = 0; col < TG_NW; ++col)
    if (!(x[col] >= -d->h[TG_ROW_LOWER + col] - TG_SCREEN_DELTA && x[col] <= d->h[TG_ROW_UPPER + col] + TG_SCREEN_DELTA))
      return 0;
  for (col = TG_NW; col < TG_NW + TG_N_SLACKS; ++col)
    if (!(x[col] >= -TG_SCREEN_DELTA)) return 0;
  return 1;
}

/* An evaluation with no non-finite value in it (tg_evaluate turns those
 * into TG_NONFINITE_VIOLATION): only such a trial point may be stepped to. */
static int evaluation_usable(const tg_evaluation *e) {
  return e->cost < TG_NONFINITE_VIOLATION && e->worst < TG_NONFINITE_VIOLATION;
}

/* QP vector of a point (pts, vv) with zero slacks. */
static void point_to_x(const double *pts, const double *vv, double *x) {
  int i, c;
  for (i = 0; i < TG_QP_N; ++i) x[i] = 0.0;
  for (i = 1; i <= TG_N; ++i) {
    for (c = 0; c < 3; ++c) x[var_index(i, c)] = pts[3 * i + c];
    x[var_index(i, 3)] = vv[i];
  }
}

/* Trial point from the QP solution; returns the step's infinity norm. */
static double take_trial(tg_scp_workspace *ws) {
  double step = 0.0;
  int i, c;
  memcpy(ws->tpts, ws->pts, sizeof ws->pts);
  memcpy(ws->tv, ws->v, sizeof ws->v);
  for (i = 1; i <= TG_N; ++i) {
    for (c = 0; c < 3; ++c) {
      ws->tpts[3 * i + c] = ws->u.qp.x[var_index(i, c)];
      step = max2(step, fabs(ws->tpts[3 * i + c] - ws->pts[3 * i + c]));
    }
    ws->tv[i] = ws->u.qp.x[var_index(i, 3)];
    step = max2(step, fabs(ws->tv[i] - ws->v[i]));
  }
  ws->tv[TG_N + 1] = ws->tv[TG_N];
  return step;
}

/* The scenario rules of docs/spec.md, the same that the host's validator
 * applies (tests/test_runtime_input_rules.cpp feeds each to both). Written
 * as "not within" so that a NaN breaks every rule it touches. */
static int within(double x, double lo, double hi) { return tg_is_finite(x) && x >= lo && x <= hi; }

static int bad_obstacle(const tg_obstacle *o) {
  double speed2 = 0.0;
  int k;
  for (k = 0; k < 3; ++k) {
    if (!within(o->center[k], -TG_MAX_OBSTACLE_CENTER, TG_MAX_OBSTACLE_CENTER)) return 1;
    if (!within(o->semi_axes[k], TG_MIN_SEMI_AXIS, TG_MAX_SEMI_AXIS)) return 1;
    if (!within(o->exponents[k], TG_MIN_EXPONENT, TG_MAX_EXPONENT)) return 1;
    if (!within(o->velocity[k], -TG_MAX_OBSTACLE_SPEED, TG_MAX_OBSTACLE_SPEED)) return 1;
    speed2 += o->velocity[k] * o->velocity[k];
  }
  /* the host gives speed, heading and path angle: allow its rounding */
  return !(speed2 <= TG_MAX_OBSTACLE_SPEED * TG_MAX_OBSTACLE_SPEED * (1.0 + 1e-12));
}

/* Clearance of the start at t = 0 (every obstacle) and of the goal
 * (stationary obstacles; a moving one's arrival time is unknown). */
static int endpoint_blocked(const tg_params *prm, const tg_obstacle *o, const tg_scenario *sc) {
  const int moving = o->velocity[0] != 0.0 || o->velocity[1] != 0.0 || o->velocity[2] != 0.0;
  const double level = tg_clearance_level(prm, o);
  if (!(tg_obstacle_clearance(o, sc->start, 0.0, NULL) >= level)) return 1;
  return !moving && !(tg_obstacle_clearance(o, sc->goal, 0.0, NULL) >= level);
}

static int bad_scenario(const tg_scenario *sc) {
  const double half_pi = 1.5707963267948966, pi = 3.141592653589793;
  tg_params prm; /* the clearance levels of the end-point rule */
  int j;
  spec_params(&prm);
  if (!sc || sc->n_obstacles < 0 || sc->n_obstacles > TG_CAPACITY) return 1;
  if (sc->n_obstacles > 0 && !sc->obstacles) return 1;
  if (!within(sc->start[0], TG_X_LO, TG_X_HI) || !within(sc->start[1], TG_Y_LO, TG_Y_HI) ||
      !within(sc->start[2], TG_Z_LO, TG_Z_HI) || !within(sc->start[3], TG_V_LO, TG_V_HI) ||
      !within(sc->start[4], TG_GAMMA_LO, TG_GAMMA_HI) || !within(sc->start[5], TG_PSI_LO, TG_PSI_HI))
    return 1;
  if (!(sc->start[3] > 0.0) || !(sc->start[4] > -half_pi && sc->start[4] < half_pi) ||
      !within(sc->start[5], -pi, pi))
    return 1;
  if (!within(sc->goal[0], TG_X_LO, TG_X_HI) || !within(sc->goal[1], TG_Y_LO, TG_Y_HI) ||
      !within(sc->goal[2], TG_Z_LO, TG_Z_HI))
    return 1;
  if (sc->goal[0] == sc->start[0] && sc->goal[1] == sc->start[1] && sc->goal[2] == sc->start[2])
    return 1;
  if (!within(sc->reference[0], -TG_MAX_REFERENCE, TG_MAX_REFERENCE) ||
      !within(sc->reference[1], -TG_MAX_REFERENCE, TG_MAX_REFERENCE))
    return 1;
  for (j = 0; j < sc->n_obstacles; ++j)
    if (bad_obstacle(&sc->obstacles[j]) || endpoint_blocked(&prm, &sc->obstacles[j], sc)) return 1;
  return 0;
}

/* Settings outside these ranges are refused (docs/spec.md, "Runtime
 * settings"); every loop bound they set is then within its hard bound. */
static int bad_settings(const tg_scp_settings *s) {
  if (s->max_iterations < 1 || s->max_iterations > TG_SCP_MAX_ITERATIONS_BOUND) return 1;
  if (!within(s->trust_radius, 0.0, TG_MAX_TRUST_RADIUS) || !(s->trust_radius > 0.0)) return 1;
  if (!within(s->trust_radius_min, 0.0, s->trust_radius) || !(s->trust_radius_min > 0.0)) return 1;
  if (!within(s->trust_radius_max, s->trust_radius, 4.0 * TG_MAX_TRUST_RADIUS)) return 1;
  if (!within(s->penalty, 0.0, TG_MAX_PENALTY) || !(s->penalty > 0.0)) return 1;
  if (!within(s->feasibility_tolerance, 1e-14, 1e-6)) return 1;
  if (!within(s->optimality_tolerance, 0.0, 1.0) || !(s->optimality_tolerance > 0.0)) return 1;
  if (!within(s->proximal, 0.0, 1e6)) return 1;
  if (!within(s->clearance_margin, 0.0, 1.0)) return 1;
  if (s->second_order_correction != 0 && s->second_order_correction != 1) return 1;
  if (s->qp_max_iterations < 0 || s->qp_max_iterations > TG_QP_MAX_ITERATIONS_BOUND) return 1;
  if (s->cost_passes < 0 || s->cost_passes > TG_MAX_COST_PASSES) return 1;
  if (s->qp_iteration_budget < 0 || s->qp_iteration_budget > TG_QP_BUDGET_MAX) return 1;
  return 0;
}

/* The paper's start: points equally spaced from start to goal, v = v_min. */
/* Start paths: the paper's straight line bent by smooth bulges
 * A sin^2(pi s) (zero slope at both ends, so the initial heading and path
 * angle stay flyable), lateral x vertical amplitudes in metres. The SCP
 * starts from the one with the smallest merit and, after a stall, moves on
 * to the next best: a cheap way out of local minima of the violation that a
 * straight line through a dense obstacle field runs into. */
static const double tg_lateral_bulge[TG_LATERAL_SHAPES] = {0.0, 10.0, -10.0, 20.0, -20.0, 30.0, -30.0};
static const double tg_vertical_bulge[TG_VERTICAL_SHAPES] = {0.0, 10.0, -5.0};

static void initial_point(tg_scp_workspace *ws, const tg_scenario *sc, int shape) {
  const double ay = tg_lateral_bulge[shape % TG_LATERAL_SHAPES];
  const double az = tg_vertical_bulge[shape / TG_LATERAL_SHAPES];
  const double lo[3] = {TG_X_LO, TG_Y_LO, TG_Z_LO}, hi[3] = {TG_X_HI, TG_Y_HI, TG_Z_HI};
  int i, c;
  for (i = 0; i < TG_NT; ++i) {
    const double s = (double)i / (double)(TG_N + 1), b = tg_sin(3.14159265358979323846 * s);
    for (c = 0; c < 3; ++c) {
      double x = sc->start[c] + s * (sc->goal[c] - sc->start[c]);
      if (c == 1) x += ay * b * b;
      if (c == 2) x += az * b * b;
      ws->pts[3 * i + c] = min2(max2(x, lo[c]), hi[c]);
    }
    ws->v[i] = TG_V_LO;
  }
  for (c = 0; c < 3; ++c) { /* exact end points, whatever the rounding above */
    ws->pts[c] = sc->start[c];
    ws->pts[3 * (TG_N + 1) + c] = sc->goal[c];
  }
  ws->v[0] = sc->start[3];
  ws->v[TG_N + 1] = ws->v[TG_N];
}

/* `passes` sweeps of Laplacian smoothing over the interior points (the ends
 * stay): rounds the corridor's corners, which no turn-rate bound allows, over
 * a few points without moving the path far from its side of each obstacle. */
static void smooth_points(double *pts, int passes) {
  int pass, i, c;
  for (pass = 0; pass < passes; ++pass)
    for (c = 0; c < 3; ++c) {
      double before = pts[c]; /* the previous point's value before this sweep */
      for (i = 1; i <= TG_N; ++i) {
        const double here = pts[3 * i + c];
        pts[3 * i + c] = 0.5 * here + 0.25 * (before + pts[3 * (i + 1) + c]);
        before = here;
      }
    }
}

/* The corridor search's path as the current point (flown at v_lo, like the
 * start shapes); 0 when the search finds none (the point is untouched). */
static int corridor_point(tg_scp_workspace *ws, const tg_scenario *sc) {
  tg_corridor_scratch *cs = &ws->u.between_solves.s.corridor;
  double *corners = ws->u.between_solves.s.corners;
  int i;
  cs->box_lo[0] = TG_X_LO;
  cs->box_lo[1] = TG_Y_LO;
  cs->box_lo[2] = TG_Z_LO;
  cs->box_hi[0] = TG_X_HI;
  cs->box_hi[1] = TG_Y_HI;
  cs->box_hi[2] = TG_Z_HI;
  if (tg_corridor_path(sc, ws->obs_level, TG_CORRIDOR_MARGIN, TG_V_LO, cs, ws->u.between_solves.s.corridor_reach,
                       corners) < 0)
    return 0;
  tg_polyline_resample(corners, TG_CORRIDOR_CORNERS, TG_NT, ws->pts);
  smooth_points(ws->pts, TG_CORRIDOR_SMOOTHING);
  for (i = 0; i < TG_NT; ++i) ws->v[i] = TG_V_LO;
  ws->v[0] = sc->start[3];
  ws->v[TG_N + 1] = ws->v[TG_N];
  return 1;
}

/* Start shapes ordered by merit (stable: ties keep the straight line first). */
static void rank_start_shapes(tg_scp_workspace *ws, const tg_params *prm, const tg_scenario *sc,
                              double rho) {
  double merit[TG_START_SHAPES];
  tg_params points_only = *prm; /* a ranking: the points' violation is enough, and cheaper */
  int k, a, b;
  points_only.segment_clearance = 0;
  for (k = 0; k < TG_START_SHAPES; ++k) {
    tg_evaluation e;
    initial_point(ws, sc, k);
    tg_evaluate(&points_only, sc, ws->pts, ws->v, ws->scratch_t, NULL, &e);
    merit[k] = e.cost + rho * e.l1;
    ws->shape_order[k] = k;
  }
  for (a = 1; a < TG_START_SHAPES; ++a) /* insertion sort, fixed bounds */
    for (b = a; b > 0 && merit[ws->shape_order[b]] < merit[ws->shape_order[b - 1]]; --b) {
      const int t = ws->shape_order[b];
      ws->shape_order[b] = ws->shape_order[b - 1];
      ws->shape_order[b - 1] = t;
    }
}

static void write_points(const tg_scp_workspace *ws, const tg_scenario *sc, tg_point *out,
                         int *recover_status) {
  tg_vehicle veh;
  int i;
  memset(out, 0, sizeof(tg_point) * TG_NT);
  for (i = 0; i < TG_NT; ++i) {
    out[i].x = ws->pts[3 * i];
    out[i].y = ws->pts[3 * i + 1];
    out[i].z = ws->pts[3 * i + 2];
    out[i].v = ws->v[i];
  }
  tg_spec_vehicle(&veh);
  *recover_status = tg_recover(out, TG_NT, &veh, sc->start[4], sc->start[5]);
}

/* The recovered original controls within their bounds (1e-6): Table 4 is
 * only sufficient for them up to the margin of docs/scp_subproblem.md, so
 * the claim is checked, not assumed. */
static int controls_within_bounds(const tg_point *pts) {
  const double tol = 1e-6;
  int i;
  for (i = 0; i < TG_NT; ++i) {
    if (!(pts[i].thrust >= -tol && pts[i].thrust <= TG_THRUST_MAX + tol)) return 0;
    if (!(pts[i].alpha >= -tol && pts[i].alpha <= TG_ALPHA_MAX + tol)) return 0;
    if (!(fabs(pts[i].bank) <= TG_BANK_MAX + tol)) return 0;
  }
  return 1;
}

/* Every number of every returned point is finite. */
static int points_finite(const tg_point *pts) {
  int i;
  for (i = 0; i < TG_NT; ++i) {
    const tg_point *p = &pts[i];
    const double f[13] = {p->t, p->x, p->y, p->z, p->v, p->gamma, p->psi, p->a, p->omega_gamma,
                          p->omega_psi, p->thrust, p->bank, p->alpha};
    int k;
    for (k = 0; k < 13; ++k)
      if (!tg_is_finite(f[k])) return 0;
  }
  return 1;
}

/* The gate of TG_STATUS_FEASIBLE, written so that a NaN or Inf anywhere -
 * in the evaluation, the recovery or any returned number - fails it. */
static int claim_holds(const tg_evaluation *e, const tg_point *pts, int recovered) {
  if (!(tg_is_finite(e->worst) && e->worst <= 1e-6)) return 0;
  if (!(tg_is_finite(e->cost) && e->cost < TG_NONFINITE_VIOLATION)) return 0;
  if (recovered != TG_RECOVER_OK) return 0;
  return points_finite(pts) && controls_within_bounds(pts);
}

/* The point (pts, vv) as trajectory points in the final check's scratch,
 * with the times and controls tg_recover gives them; returns its status. */
static int recover_check_points(tg_scp_workspace *ws, const tg_scenario *sc, const double *pts,
                                const double *vv) {
  tg_scp_scratch *scr = &ws->u.between_solves.s;
  tg_vehicle veh;
  int i;
  memset(scr->check_points, 0, sizeof scr->check_points);
  for (i = 0; i < TG_NT; ++i) {
    scr->check_points[i].x = pts[3 * i];
    scr->check_points[i].y = pts[3 * i + 1];
    scr->check_points[i].z = pts[3 * i + 2];
    scr->check_points[i].v = vv[i];
  }
  tg_spec_vehicle(&veh);
  return tg_recover(scr->check_points, TG_NT, &veh, sc->start[4], sc->start[5]);
}

/* The final check (formats.md tolerance plus the recovered controls) of
 * the point (pts, vv) whose evaluation is e: the only ground for "feasible". */
static int passes_final_check(tg_scp_workspace *ws, const tg_scenario *sc, const double *pts,
                              const double *vv, const tg_evaluation *e) {
  if (!(e->worst <= 1e-6)) return 0;
  if (recover_check_points(ws, sc, pts, vv) != TG_RECOVER_OK) return 0;
  return controls_within_bounds(ws->u.between_solves.s.check_points);
}

/* One QP solve of the loop, counted and shown to the observer. Returns the
 * solver's status; *usable is 1 when the answer can be stepped to (solved,
 * or stopped at its iteration limit, and finite). */
static int solve_counted(tg_scp_workspace *ws, const tg_qp_data *data, tg_qp_info *qinfo,
                         int *iterations, int *attempt_iterations, int *qp_iterations,
                         tg_qp_observer observer, void *ctx, int *usable) {
  int i, qs;
  if (ws->qp_budget > 0) {
    /* Anytime: each QP gets at most what is left of the budget; once it is
     * spent no QP runs and the loop ends with the best point it has. */
    const int left = ws->qp_budget - *qp_iterations;
    if (left <= 0) {
      ws->budget_spent = 1;
      *usable = 0;
      return -1; /* no QP status: nothing was solved */
    }
    ws->qp_settings.max_iterations = left < ws->qp_max_per_solve ? left : ws->qp_max_per_solve;
  }
  qs = tg_qp_solve(&ws->u.qp, data, &ws->qp_settings, qinfo);
  ++*iterations;
  ++*attempt_iterations;
  *qp_iterations += qinfo->iterations;
  if (observer) observer(ctx, data->P, data->q, data->A, data->b, data->G, data->h, ws->u.qp.x, qs);
  *usable = qs == TG_QP_SOLVED || qs == TG_QP_MAX_ITERATIONS;
  for (i = 0; i < TG_QP_N && *usable; ++i)
    if (!tg_is_finite(ws->u.qp.x[i])) *usable = 0;
  return qs;
}

int tg_check_input(const tg_scenario *scenario, const tg_scp_settings *settings) {
  tg_scp_settings defaults;
  if (!settings) {
    tg_default_settings(&defaults);
    settings = &defaults;
  }
  return bad_scenario(scenario) || bad_settings(settings) ? TG_STATUS_BAD_INPUT : 0;
}

/* The loop's state, shared by the phases of tg_solve_with below. */
typedef struct {
  tg_scp_workspace *ws;
  const tg_scenario *sc;
  tg_scp_settings set;
  tg_params prm;
  tg_qp_observer observer;
  void *ctx;
  tg_evaluation cur, trial, truth; /* at the iterate (model times), trial point, iterate (true times) */
  tg_qp_info qinfo;
  double radius, merit;
  int status, qp_iterations, iterations;
  int stopped, attempt, attempt_iterations, slow;
  double best_worst, feasible_cost; /* least violation seen; cost of the verified point kept */
  int have_feasible, polish;
  double polish_failed_at, worst_history[TG_FLAT_WINDOW_SLOTS];
  int flat, attempt_steps; /* loop passes of this attempt */
  int cost_passes, cost_step, cost_phase;
  /* this pass: the step's predicted and actual merit decrease, its length,
   * whether the QP could be used, whether the attempt is stuck, whether
   * the second-order correction ran */
  double pred, ared, step;
  int ok, stalled, soc_used;
  /* the flown-path check of the returned point (tg_solve_info) */
  int flown_status, flown_rounds;
  double flown_min_h;
  int repairing; /* a flown repair round: projections from the start, no restarts */
  int resumed; /* every attempt tried: the least violating point, continued without restarts */
  int corridor_used; /* an attempt started from the corridor's path (it took no start shape) */
} tg_loop;

/* What a phase asks of the loop after it. */
enum { TG_PASS_DONE = 0, TG_PASS_NEXT = 1, TG_PASS_END = 2 };

static void solve_in_loop(tg_loop *L, const tg_qp_data *data, int *usable) {
  solve_counted(L->ws, data, &L->qinfo, &L->iterations, &L->attempt_iterations, &L->qp_iterations,
                L->observer, L->ctx, usable);
}

/* The arguments of one step's QP (assemble), to build it again. */
typedef struct {
  const double *pts, *v;
  double radius, mu, cs;
} tg_qp_build;

static void build_qp(tg_loop *L, const tg_qp_build *b, int reassign) {
  assemble(L->ws, &L->ws->data, b->pts, b->v, 1, reassign, &L->prm, L->sc, b->radius, b->mu, L->set.penalty,
           L->set.clearance_margin, b->cs);
}

/* Solves ws->data with the rows the trust region cannot reach left out
 * (screen_rows). When the answer is usable but outside the box (so a row
 * left out might not hold), the QP is built again whole (same slots) and
 * solved once more: at most one re-solve. again == NULL (the second-order
 * correction, whose data cannot be rebuilt after its solve): the answer is
 * then not used. */
static void solve_screened(tg_loop *L, const tg_qp_build *again, int *usable) {
  tg_scp_workspace *ws = L->ws;
  const int dropped = screen_rows(ws, &ws->data);
  solve_in_loop(L, &ws->data, usable);
  if (!dropped || !*usable || (!TG_SCREEN_FORCE_RESOLVE && screened_answer_holds(ws, &ws->data))) return;
  if (!again) {
    *usable = 0;
    return;
  }
  build_qp(L, again, 0);
  solve_in_loop(L, &ws->data, usable);
}

/* Multipliers of the spacing equations of the QP just solved; the ones it
 * was built with go to lambda_prev. */
static void keep_spacing_multipliers(tg_scp_workspace *ws) {
  int i;
  memcpy(ws->lambda_prev, ws->lambda, sizeof ws->lambda);
  for (i = 0; i < TG_N; ++i)
    ws->lambda[i] = ws->u.qp.z[TG_ROW_SPACING + 2 * i] - ws->u.qp.z[TG_ROW_SPACING + 2 * i + 1];
}

static void swap_multipliers(tg_scp_workspace *ws) {
  int i;
  for (i = 0; i < TG_N; ++i) {
    const double keep = ws->lambda[i];
    ws->lambda[i] = ws->lambda_prev[i];
    ws->lambda_prev[i] = keep;
  }
}

static void accept_trial(tg_scp_workspace *ws) {
  memcpy(ws->pts, ws->tpts, sizeof ws->pts);
  memcpy(ws->v, ws->tv, sizeof ws->v);
}

/* Cost pass: one plain step for the cost from the verified point (short
 * radius, no ratio test), then projections back onto the constraints; the
 * cheapest verified point is what gets returned. */
static double objective_at_iterate(tg_scp_workspace *ws);

static int cost_pass_step(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  tg_qp_build b;
  L->cost_step = 0;
  b.pts = ws->pts;
  b.v = ws->v;
  b.radius = min2(L->radius, TG_COST_RADIUS);
  b.mu = L->set.proximal;
  b.cs = 1.0;
  build_qp(L, &b, 1);
  solve_screened(L, &b, &L->ok);
  if (!L->ok) return TG_PASS_END;
  keep_spacing_multipliers(ws);
  take_trial(ws);
  /* The model promises too little: the verified point is (near) a local
   * optimum, and the pass would cost its projections for nothing. */
  if (objective_at_iterate(ws) - qp_objective(&ws->data, ws->u.qp.x) <
      TG_COST_PASS_STOP * (1.0 + fabs(L->feasible_cost)))
    return TG_PASS_END;
  accept_trial(ws);
  tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->truth);
  L->polish = 1;
  L->status = TG_STATUS_ITERATION_LIMIT;
  return TG_PASS_NEXT;
}

/* Nearly feasible: a feasibility projection (cost off, proximal only) is
 * Gauss-Newton on the constraints and converges fast; the cost's pull is
 * what keeps the plain SCP steps long and their linearisation errors large
 * near the end. Kept while it cuts the worst violation. */
static void projection_step(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  tg_qp_build b;
  b.pts = ws->pts;
  b.v = ws->v;
  b.radius = max2(L->radius, 1.0);
  b.mu = TG_POLISH_PROXIMAL;
  b.cs = TG_POLISH_COST;
  build_qp(L, &b, 1);
  solve_screened(L, &b, &L->ok);
  if (L->ok) {
    L->step = take_trial(ws);
    tg_evaluate(&L->prm, L->sc, ws->tpts, ws->tv, ws->scratch_t, NULL, &L->trial);
    L->ok = evaluation_usable(&L->trial) &&
            L->trial.worst < (L->repairing ? TG_FLOWN_POLISH_FACTOR : TG_POLISH_FACTOR) * L->truth.worst;
  }
  if (L->ok) {
    accept_trial(ws);
    L->truth = L->trial;
    /* Feasibility is the claim: stop once the final check passes with half
     * its tolerance to spare (the projection's next step would only shave
     * the last digits). */
    if (L->truth.worst <= L->set.feasibility_tolerance ||
        (L->truth.worst <= 0.5e-6 && passes_final_check(ws, L->sc, ws->pts, ws->v, &L->truth))) {
      L->status = TG_STATUS_FEASIBLE;
      if (L->cost_passes > 0 && L->iterations + 2 < L->set.max_iterations) {
        --L->cost_passes;
        L->cost_step = 1;
        L->cost_phase = 1;
      } else {
        L->stopped = 1;
      }
    }
  } else {
    L->polish = 0; /* back to the plain SCP until the violation halves */
    L->polish_failed_at = L->truth.worst;
    L->ok = 1;
  }
  L->cur = L->truth;
}

/* The QP objective at the iterate with zero slacks (and the iterate's times). */
static double objective_at_iterate(tg_scp_workspace *ws) {
  tg_scp_scratch *scr = &ws->u.between_solves.s;
  double *at_w = scr->scratch_x;
  int i, c;
  memcpy(at_w, ws->u.qp.x, sizeof scr->scratch_x);
  for (i = 1; i <= TG_N; ++i) {
    for (c = 0; c < 3; ++c) at_w[var_index(i, c)] = ws->pts[3 * i + c];
    at_w[var_index(i, 3)] = ws->v[i];
  }
  for (i = TG_NW; i < TG_QP_N; ++i) at_w[i] = 0.0;
  for (i = 1; i <= TG_N; ++i) at_w[TG_VAR_TIME + i - 1] = ws->t[i];
  return qp_objective(&ws->data, at_w);
}

/* Second-order correction: the same QP with each row shifted by its
 * linearisation error at the trial point (curved spacing and angle rows
 * otherwise reject good steps, the Maratos effect). Updates the trial
 * point, ared and step when its QP is usable; returns the new ratio. */
static double second_order_correction(tg_loop *L, double ratio) {
  tg_scp_workspace *ws = L->ws;
  tg_scp_scratch *scr = &ws->u.between_solves.s;
  int usable2, i;
  L->soc_used = 1;
  /* true rows at the trial point and its true times: its QP, assembled in
   * place of this one (no second QP's worth of RAM) with the same slots, so
   * the rows line up */
  memcpy(scr->t_keep, ws->t, sizeof ws->t);
  assemble(ws, &ws->data, ws->tpts, ws->tv, 1, 0, &L->prm, L->sc, L->radius, L->set.proximal,
           L->set.penalty, L->set.clearance_margin, 1.0);
  point_to_x(ws->tpts, ws->tv, scr->scratch_x);
  for (i = 1; i <= TG_N; ++i) scr->scratch_x[TG_VAR_TIME + i - 1] = ws->t[i];
  row_values(&ws->data, scr->scratch_x, scr->row_true);
  /* this step's QP again, bit for bit: the same point, slots, radius and
   * the multipliers it was built with (the solve has replaced them) */
  swap_multipliers(ws);
  assemble(ws, &ws->data, ws->pts, ws->v, 1, 0, &L->prm, L->sc, L->radius, L->set.proximal,
           L->set.penalty, L->set.clearance_margin, 1.0);
  swap_multipliers(ws);
  memcpy(ws->t, scr->t_keep, sizeof ws->t);
  /* linearised rows at the QP's answer (its own linearised times), on the
   * whole QP just rebuilt (the solved one had its screened rows left out) */
  memcpy(scr->scratch_x, ws->u.qp.x, sizeof scr->scratch_x);
  for (i = TG_NW; i < TG_NW + TG_N_SLACKS; ++i) scr->scratch_x[i] = 0.0;
  row_values(&ws->data, scr->scratch_x, scr->row_lin);
  for (i = 0; i < TG_ROW_SLACK; ++i) ws->data.h[i] -= scr->row_true[i] - scr->row_lin[i];
  solve_screened(L, NULL, &usable2);
  if (usable2) { /* solved or at its limit, and finite */
    const double step2 = take_trial(ws);
    tg_evaluate(&L->prm, L->sc, ws->tpts, ws->tv, ws->scratch_t, NULL, &L->trial);
    L->ared = L->merit - (L->trial.cost + L->set.penalty * L->trial.l1);
    ratio = L->ared / L->pred;
    L->step = max2(L->step, step2);
  }
  return ratio;
}

/* A plain SCP step: the QP for merit decrease, accepted by the ratio of
 * actual to predicted decrease with a box trust region. */
static void trust_region_step(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  const tg_scp_settings *set = &L->set;
  double obj_x, obj_w, ratio;
  tg_qp_build b;
  b.pts = ws->pts;
  b.v = ws->v;
  b.radius = L->radius;
  b.mu = set->proximal;
  b.cs = 1.0;
  build_qp(L, &b, 1);
  /* The merit at the iterate's true times (the QP models how t moves). */
  tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, ws->t, &L->cur);
  L->merit = L->cur.cost + set->penalty * L->cur.l1;
  solve_screened(L, &b, &L->ok);
  if (!L->ok) {
    L->radius *= 0.25;
    if (L->radius < set->trust_radius_min) { L->status = TG_STATUS_QP_FAILURE; L->stalled = 1; }
    return;
  }
  keep_spacing_multipliers(ws);
  /* Trial point and the model's predicted decrease of the merit. */
  L->step = take_trial(ws);
  obj_x = qp_objective(&ws->data, ws->u.qp.x);
  obj_w = objective_at_iterate(ws);
  L->pred = set->penalty * L->cur.l1 - (obj_x - obj_w);
  tg_evaluate(&L->prm, L->sc, ws->tpts, ws->tv, ws->scratch_t, NULL, &L->trial);
  L->ared = L->merit - (L->trial.cost + set->penalty * L->trial.l1);
  /* Until feasible, only a much smaller predicted decrease means "stuck". */
  if (L->pred <= (L->cur.worst <= set->feasibility_tolerance ? 1.0 : 1e-4) *
                     set->optimality_tolerance * (1.0 + fabs(L->merit))) {
    /* The model sees no useful decrease: stationary for the merit. Take the
     * step if it does not hurt (it may finish off feasibility). */
    if (L->ared >= 0.0 && evaluation_usable(&L->trial)) accept_trial(ws);
    tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->truth);
    if (L->truth.worst <= set->feasibility_tolerance) { L->status = TG_STATUS_FEASIBLE; L->stopped = 1; }
    else if (L->step <= set->trust_radius_min) { L->status = TG_STATUS_INFEASIBLE; L->stalled = 1; }
    else L->radius = max2(0.5 * L->step, set->trust_radius_min);
    return;
  }
  ratio = L->ared / L->pred;
  {
    const int free_step = L->attempt_iterations <= TG_FREE_STEPS;
    if (!(ratio >= 0.1 && evaluation_usable(&L->trial)) && !free_step &&
        L->iterations < set->max_iterations && set->second_order_correction)
      ratio = second_order_correction(L, ratio);
    if ((ratio >= 0.1 || free_step) && evaluation_usable(&L->trial)) {
      accept_trial(ws);
      if (L->soc_used) L->radius *= TG_SOC_SHRINK; /* the plain step failed: model trusted too far */
      else if (ratio > 0.75 && L->step > 0.9 * L->radius) L->radius = min2(2.0 * L->radius, set->trust_radius_max);
      else if (ratio < 0.25) L->radius = 0.5 * L->radius;
      tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->truth);
      if (L->truth.worst <= set->feasibility_tolerance &&
          (L->ared <= set->optimality_tolerance * (1.0 + fabs(L->merit)) || L->step <= 1e-3)) {
        L->status = TG_STATUS_FEASIBLE;
        L->stopped = 1;
      }
    } else {
      L->radius = 0.25 * min2(L->radius, L->step);
      if (L->radius < set->trust_radius_min) { L->status = TG_STATUS_INFEASIBLE; L->stalled = 1; }
    }
  }
}

/* Keeps the cheapest iterate that passes the final check (whatever happens
 * later, the solve can honestly return it as feasible) and the least
 * violating one. */
static void keep_best(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  if (L->truth.worst <= 1e-6 && (!L->have_feasible || L->truth.cost < L->feasible_cost) &&
      passes_final_check(ws, L->sc, ws->pts, ws->v, &L->truth)) {
    L->have_feasible = 1;
    L->feasible_cost = L->truth.cost;
    memcpy(ws->fpts, ws->pts, sizeof ws->pts);
    memcpy(ws->fv, ws->v, sizeof ws->v);
  }
  if (L->truth.worst < L->best_worst) {
    L->best_worst = L->truth.worst;
    memcpy(ws->bpts, ws->pts, sizeof ws->pts);
    memcpy(ws->bv, ws->v, sizeof ws->v);
  }
}

/* Is the attempt stuck in a local minimum of the violation? */
static void detect_stall(tg_loop *L) {
  const double worst = L->truth.worst;
  const int patient = L->attempt < TG_PATIENT_ATTEMPTS;
  const int window = patient ? TG_PATIENT_FLAT_WINDOW : TG_FLAT_WINDOW;
  /* Slow progress while clearly infeasible: a local minimum of the violation. */
  if (L->ok && worst > 1e-2 &&
      !(L->ared > (patient ? TG_PATIENT_SLOW_PROGRESS : TG_SLOW_PROGRESS) * L->set.penalty * L->cur.l1))
    ++L->slow;
  else L->slow = 0;
  /* The worst violation of an attempt that will get there falls fast
   * (measured: by half or more per QP); one that has not fallen by 10% over
   * TG_FLAT_WINDOW QPs sits in a local minimum. */
  if (L->attempt_steps >= window && worst > 1e-2 &&
      worst > 0.9 * L->worst_history[(L->attempt_steps - window) % TG_FLAT_WINDOW_SLOTS])
    ++L->flat;
  L->worst_history[L->attempt_steps % TG_FLAT_WINDOW_SLOTS] = worst;
  ++L->attempt_steps;
  if (!L->stopped && worst > 1e-2 &&
      ((!L->resumed && (L->attempt_iterations >= (patient ? TG_PATIENT_STALL_ITERATIONS : TG_STALL_ITERATIONS) || L->slow >= 3 || L->flat > 0)) ||
       L->radius < 1e-3 * L->set.trust_radius))
    L->stalled = 1;
  /* Nearly feasible but the trust region has collapsed: the last violations
   * sit where the constraints conflict (measured: a segment's clearance
   * against its turn-rate bound next to the goal), and crawling on at this
   * radius spends the whole iteration limit. */
  if (!L->stopped && worst > L->set.feasibility_tolerance && L->radius < 1e-3 * L->set.trust_radius)
    L->stalled = 1;
}

/* A fresh attempt's loop state at the current point: every slot idle, no
 * multipliers, the initial trust radius, no stall counted. */
static void fresh_attempt_state(tg_loop *L) {
  L->attempt_iterations = 0;
  L->slow = 0;
  L->flat = 0;
  L->attempt_steps = 0;
  L->polish = 1;
  clear_slots(L->ws);
  memset(L->ws->lambda, 0, sizeof L->ws->lambda);
  L->radius = L->set.trust_radius;
}

/* Starts attempt L->attempt from its start shape (the corridor's path at
 * TG_CORRIDOR_ATTEMPT). */
static void start_attempt(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  if (L->attempt == TG_CORRIDOR_ATTEMPT && corridor_point(ws, L->sc)) L->corridor_used = 1;
  else /* the start shapes in merit order */
    initial_point(ws, L->sc, ws->shape_order[L->attempt - L->corridor_used]);
  fresh_attempt_state(L);
}

/* Every start stalled: go back to the least violating point of them all and
 * continue it with the rest of the iteration limit, restarted only when the
 * trust region collapses (the stall rules above give up on an attempt after
 * a few slow QPs; measured, some converge when let run: seeds 26, 41, 100). */
static void resume_best(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  L->resumed = 1;
  memcpy(ws->pts, ws->bpts, sizeof ws->pts);
  memcpy(ws->v, ws->bv, sizeof ws->v);
  fresh_attempt_state(L);
  tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->truth);
  L->status = TG_STATUS_ITERATION_LIMIT;
}

/* Stuck in a local minimum of the violation: start over around another side
 * of the obstacles, keeping the best point so far; no restart once a
 * verified point exists. */
static void restart_if_stalled(tg_loop *L) {
  if (L->stalled && !L->stopped && (L->have_feasible || L->repairing)) L->stopped = 1;
  if (!L->stalled || L->stopped) return;
  if (L->attempt + 1 < TG_MAX_ATTEMPTS) {
    ++L->attempt;
    start_attempt(L);
    tg_evaluate(&L->prm, L->sc, L->ws->pts, L->ws->v, L->ws->scratch_t, NULL, &L->truth);
    L->status = TG_STATUS_ITERATION_LIMIT;
  } else if (TG_RESUME_BEST && !L->resumed) {
    resume_best(L);
  } else {
    L->stopped = 1;
  }
}

/* Feasibility projections now? Near feasibility; and in a flown repair
 * round whenever they are on: its start is verified but for the raised
 * levels, which a cost-free projection reaches fastest. */
static int polish_now(const tg_loop *L) {
  return L->polish && (L->truth.worst <= TG_POLISH_START || L->repairing);
}

/* The loop: each pass solves one QP (two with the second-order correction);
 * the iteration limit (<= TG_SCP_MAX_ITERATIONS_BOUND, refused above it)
 * bounds it. */
static void run_loop(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  while (L->iterations < L->set.max_iterations && !L->stopped && !ws->budget_spent) {
    int next;
    L->pred = L->ared = L->step = 0.0;
    L->ok = 1;
    L->stalled = L->soc_used = 0;
    if (!L->polish && L->truth.worst < 0.5 * L->polish_failed_at) L->polish = 1;
    if (L->cost_phase && !L->cost_step && !polish_now(L)) break;
    if (L->cost_step) {
      next = cost_pass_step(L);
      if (next == TG_PASS_END) break;
      continue;
    }
    if (polish_now(L)) projection_step(L);
    else trust_region_step(L);
    detect_stall(L);
    keep_best(L);
    restart_if_stalled(L);
  }
}

/* Flies the verified point (pts, vv): its controls recovered (into the final
 * check's scratch), Eq. 1 integrated, each obstacle's flown minimum in
 * ws->flown_h. Returns 1 when the flown path keeps h >= TG_FLOWN_CLEAR_LEVEL
 * from every obstacle; *min_h gets its smallest h (below
 * TG_FLOWN_SCREEN_LEVEL exact, else TG_FLOWN_SCREEN_LEVEL) and *status the
 * TG_FLOWN_* word. */
static int flown_clear(tg_scp_workspace *ws, const tg_scenario *sc, const double *pts,
                       const double *vv, double *min_h, int *status) {
  tg_scp_scratch *scr = &ws->u.between_solves.s;
  tg_flown_summary fs;
  tg_vehicle veh;
  (void)recover_check_points(ws, sc, pts, vv); /* a verified point: its recovery passed the final check */
  tg_spec_vehicle(&veh);
  tg_flown_path(&veh, sc->start, scr->check_points, TG_NT, sc->obstacles, sc->n_obstacles,
                TG_FLOWN_SCREEN_LEVEL, ws->flown_h, scr->flown, &fs);
  *min_h = fs.min_h < TG_FLOWN_SCREEN_LEVEL || tg_is_nan(fs.min_h) ? fs.min_h : TG_FLOWN_SCREEN_LEVEL;
  if (!fs.ok || tg_is_nan(fs.min_h)) *status = TG_FLOWN_BROKE;
  else if (fs.min_h >= TG_FLOWN_CLEAR_LEVEL) *status = TG_FLOWN_CLEAR;
  else if (fs.min_h >= 0.0) *status = TG_FLOWN_NEAR;
  else *status = TG_FLOWN_ENTERS;
  return *status == TG_FLOWN_CLEAR;
}

/* Raises the level of every obstacle whose flown minimum (ws->flown_h, of
 * the verified point (pts, vv)) is below TG_FLOWN_CLEAR_LEVEL: to the
 * plan's smallest clearance of it (points and segments, true times) plus
 * the flown deficit plus TG_FLOWN_PAD, never lower than before, at most
 * TG_FLOWN_EXTRA_MAX above the spec's level and TG_FLOWN_END_GAP below the
 * start's clearance (and a stationary obstacle's goal clearance). Returns
 * how many levels rose. */
static int raise_levels(tg_loop *L, const double *pts, const double *vv) {
  tg_scp_workspace *ws = L->ws;
  const tg_scenario *sc = L->sc;
  int i, j, raised = 0;
  tg_point_times(pts, vv, TG_NT, ws->scratch_t);
  for (j = 0; j < sc->n_obstacles; ++j) {
    const tg_obstacle *o = &sc->obstacles[j];
    const double base = tg_clearance_level(&L->prm, o);
    const int moving = o->velocity[0] != 0.0 || o->velocity[1] != 0.0 || o->velocity[2] != 0.0;
    double plan = HUGE_VAL, cap, extra;
    if (!(ws->flown_h[j] < TG_FLOWN_CLEAR_LEVEL)) continue; /* clear (a NaN: nothing to aim at) */
    for (i = 1; i <= TG_N; ++i)
      plan = min2(plan, tg_obstacle_clearance(o, &pts[3 * i], ws->scratch_t[i], NULL));
    for (i = 1; i <= TG_N + 1; ++i)
      plan = min2(plan, tg_segment_min_clearance(o, &pts[3 * (i - 1)], &pts[3 * i], ws->scratch_t[i - 1],
                                                 ws->scratch_t[i], vv[i - 1], vv[i], NULL, NULL));
    extra = plan + (TG_FLOWN_CLEAR_LEVEL - ws->flown_h[j]) + TG_FLOWN_PAD - base;
    cap = tg_obstacle_clearance(o, sc->start, 0.0, NULL);
    if (!moving) cap = min2(cap, tg_obstacle_clearance(o, sc->goal, 0.0, NULL));
    cap = min2(cap - TG_FLOWN_END_GAP - base, TG_FLOWN_EXTRA_MAX);
    extra = min2(extra, cap);
    if (!(tg_is_finite(extra) && extra > ws->level_extra[j] + 1e-9)) continue;
    ws->level_extra[j] = extra;
    ws->obs_level[j] = base + extra;
    ++raised;
  }
  return raised;
}

/* The flown-path check and repair (TG_FLOWN_ROUNDS above) of the verified
 * point the loop kept. When no round gets a verified point whose flown path
 * is clear, the verified point with the largest flown minimum is returned
 * (it is feasible: formats.md's claim, and the segments; the flown figures
 * say it is not clear, tg_solve_info). */
static void flown_repair(tg_loop *L) {
  tg_scp_workspace *ws = L->ws;
  double kept_min_h;
  int kept_status, clear, j;
  L->flown_status = TG_FLOWN_UNCHECKED;
  L->flown_min_h = 0.0;
  L->flown_rounds = 0;
  if (!L->have_feasible) return;
  clear = flown_clear(ws, L->sc, ws->fpts, ws->fv, &L->flown_min_h, &L->flown_status);
  if (clear) return;
  memcpy(ws->rpts, ws->fpts, sizeof ws->rpts);
  memcpy(ws->rv, ws->fv, sizeof ws->rv);
  kept_min_h = L->flown_min_h;
  kept_status = L->flown_status;
  for (j = 0; j < L->sc->n_obstacles; ++j) ws->level_extra[j] = 0.0;
  while (!clear && L->flown_rounds < TG_FLOWN_ROUNDS && L->iterations < L->set.max_iterations &&
         !ws->budget_spent && raise_levels(L, ws->fpts, ws->fv) > 0) {
    ++L->flown_rounds;
    L->prm.level_extra = ws->level_extra;
    /* on from the verified point, now short of the raised levels */
    memcpy(ws->pts, ws->fpts, sizeof ws->pts);
    memcpy(ws->v, ws->fv, sizeof ws->v);
    L->have_feasible = 0;
    L->stopped = 0;
    L->status = TG_STATUS_ITERATION_LIMIT;
    L->cost_phase = L->cost_step = 0;
    L->cost_passes = L->set.cost_passes < TG_FLOWN_COST_PASSES ? L->set.cost_passes : TG_FLOWN_COST_PASSES;
    L->polish = 1;
    L->radius = L->set.trust_radius;
    L->attempt_iterations = TG_FREE_STEPS + 1; /* ratio-tested steps: it starts verified */
    L->slow = L->flat = L->attempt_steps = 0;
    L->repairing = 1;
    tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->truth);
    L->best_worst = L->truth.worst;
    memcpy(ws->bpts, ws->pts, sizeof ws->pts);
    memcpy(ws->bv, ws->v, sizeof ws->v);
    run_loop(L);
    if (!L->have_feasible) break;
    clear = flown_clear(ws, L->sc, ws->fpts, ws->fv, &L->flown_min_h, &L->flown_status);
    if (!clear && !tg_is_nan(L->flown_min_h) && (tg_is_nan(kept_min_h) || L->flown_min_h > kept_min_h)) {
      memcpy(ws->rpts, ws->fpts, sizeof ws->rpts);
      memcpy(ws->rv, ws->fv, sizeof ws->rv);
      kept_min_h = L->flown_min_h;
      kept_status = L->flown_status;
    }
  }
  L->repairing = 0;
  L->prm.level_extra = NULL; /* the claim is judged at the spec's levels */
  if (!clear) {
    memcpy(ws->fpts, ws->rpts, sizeof ws->fpts);
    memcpy(ws->fv, ws->rv, sizeof ws->fv);
    L->have_feasible = 1;
    L->flown_min_h = kept_min_h;
    L->flown_status = kept_status;
  }
}

/* The point to return - the cheapest verified one, else the least violating
 * - and its status: whatever stopped the loop, only the final check may
 * claim feasibility. */
static int finish(tg_loop *L, tg_point *points, tg_solve_info *info) {
  tg_scp_workspace *ws = L->ws;
  int recovered;
  if (L->have_feasible) {
    memcpy(ws->pts, ws->fpts, sizeof ws->pts);
    memcpy(ws->v, ws->fv, sizeof ws->v);
  } else if (!(L->status == TG_STATUS_FEASIBLE && L->stopped)) {
    tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->truth);
    if (L->best_worst < L->truth.worst) {
      memcpy(ws->pts, ws->bpts, sizeof ws->pts);
      memcpy(ws->v, ws->bv, sizeof ws->v);
    }
  }
  if (ws->budget_spent && L->status != TG_STATUS_FEASIBLE) L->status = TG_STATUS_ITERATION_LIMIT;
  tg_evaluate(&L->prm, L->sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->cur);
  write_points(ws, L->sc, points, &recovered);
  if (claim_holds(&L->cur, points, recovered)) L->status = TG_STATUS_FEASIBLE;
  else if (L->status == TG_STATUS_FEASIBLE) L->status = TG_STATUS_INFEASIBLE;
  if (L->status != TG_STATUS_FEASIBLE) { /* the flown figures describe a feasible answer only */
    L->flown_status = TG_FLOWN_UNCHECKED;
    L->flown_min_h = 0.0;
  }
  if (info) {
    info->status = L->status;
    info->iterations = L->iterations;
    info->qp_iterations = L->qp_iterations;
    info->cost = L->cur.cost;
    info->max_violation = L->cur.worst;
    info->flown_min_h = L->flown_min_h;
    info->flown_status = L->flown_status;
    info->flown_repairs = L->flown_rounds;
  }
  return L->status;
}

int tg_solve_with(void *workspace, size_t workspace_bytes, const tg_scp_settings *settings,
                  const tg_scenario *sc, tg_point *points, tg_solve_info *info,
                  tg_qp_observer observer, void *ctx) {
  tg_scp_workspace *ws = (tg_scp_workspace *)workspace;
  tg_loop loop, *L = &loop;

  if (info) memset(info, 0, sizeof *info);
  if (!ws || workspace_bytes < sizeof(tg_scp_workspace) || (size_t)ws % sizeof(double) != 0 ||
      !points || tg_check_input(sc, settings) != 0) {
    if (info) info->status = TG_STATUS_BAD_INPUT;
    return TG_STATUS_BAD_INPUT;
  }
  memset(L, 0, sizeof *L);
  L->ws = ws;
  L->sc = sc;
  L->observer = observer;
  L->ctx = ctx;
  L->status = TG_STATUS_ITERATION_LIMIT;
  if (settings) L->set = *settings; else tg_default_settings(&L->set);
  L->cost_passes = L->set.cost_passes;
  spec_params(&L->prm);
  tg_qp_default_settings(&ws->qp_settings);
  if (L->set.qp_max_iterations > 0) ws->qp_settings.max_iterations = L->set.qp_max_iterations;
  ws->qp_max_per_solve = ws->qp_settings.max_iterations;
  ws->qp_budget = L->set.qp_iteration_budget;
  ws->budget_spent = 0;

  {
    int j;
    for (j = 0; j < sc->n_obstacles; ++j) ws->obs_level[j] = tg_clearance_level(&L->prm, &sc->obstacles[j]);
  }
  rank_start_shapes(ws, &L->prm, sc, L->set.penalty);
  start_attempt(L);
  memcpy(ws->bpts, ws->pts, sizeof ws->pts);
  memcpy(ws->bv, ws->v, sizeof ws->v);
  tg_evaluate(&L->prm, sc, ws->pts, ws->v, ws->scratch_t, NULL, &L->truth);
  L->best_worst = L->truth.worst;
  if (passes_final_check(ws, sc, ws->pts, ws->v, &L->truth)) {
    L->have_feasible = 1;
    L->feasible_cost = L->truth.cost;
    memcpy(ws->fpts, ws->pts, sizeof ws->pts);
    memcpy(ws->fv, ws->v, sizeof ws->v);
  }

  run_loop(L);
  flown_repair(L);
  return finish(L, points, info);
}
