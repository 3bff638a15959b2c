/* Entry point of the feasible-trajectory runtime (docs/architecture.md,
 * Contract 3). tg_scp.c is compiled once per spec together with
 * generated/<name>/; the ABI below does not depend on the spec's sizes.
 *
 * Names (docs/architecture.md, "Names"): the status codes, tg_scp_settings
 * and tg_status_name are spec-independent (one copy per program). The
 * per-spec entry points below are declared here as tg_points ... tg_solve_with
 * only inside a spec's own build, where generated/<name>/tg_names.h (included
 * first) renames them to <name>_points ... <name>_solve_with; a program calls
 * those through the spec's public header, generated/<name>/trajgen_solver.h.
 *
 * C99, no dynamic memory, no recursion; worst-case work is bounded by
 * max_iterations SCP steps, each one QP solve of at most
 * TG_QP_MAX_ITERATIONS_BOUND interior-point iterations.
 *
 * Worst-case instructions of one tg_solve_with, with Q = max_iterations QP
 * solves and B interior-point iterations in all (qp_iteration_budget, else
 * Q times the per-QP limit), the QP at its default refinement and scaling:
 *     TG_RUNTIME_WCET_START_INSTR_HOST + TG_RUNTIME_WCET_FINISH_INSTR_HOST
 *   + (Q - 1) TG_RUNTIME_WCET_PER_QP_INSTR_HOST          (the runtime's own work)
 *   + (TG_FLOWN_ROUNDS + 1) TG_RUNTIME_WCET_FLOWN_CHECK_INSTR_HOST  (flown checks)
 *   + TG_RUNTIME_WCET_CORRIDOR_INSTR_HOST              (the corridor search, once)
 *   + Q TG_QP_WCET_OVERHEAD_INSTR_HOST + B TG_QP_WCET_ITERATION_INSTR_HOST  (the QPs)
 * (macros of the spec's tg_layout.h and tg_qp.h; host x86-64 gcc 12.2 -O2,
 * callgrind). The QP terms exist for the Cortex-M7 too (_M7, exact under
 * QEMU); the runtime's own work has not been measured there (it calls libm).
 * Both are calibrated measurements, not proofs: docs/benchmarks.md,
 * "Worst-case instruction counts". The flown-check term is a bound from the
 * check's loop bounds (every pair searched), ~500x what a check takes with
 * its screen (measured 1.9-2.1 M, ascent_n30 with 20 obstacles:
 * docs/scp_subproblem.md, "The flown path"); the QPs of a repair round are
 * within Q and B. */
#ifndef TG_RUNTIME_H
#define TG_RUNTIME_H

#include <stddef.h>
#include "tg_types.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TG_STATUS_FEASIBLE = 0,        /* every constraint holds at the returned points (1e-6) */
  TG_STATUS_INFEASIBLE = 1,      /* the SCP stopped (no more progress) with a violation */
  TG_STATUS_ITERATION_LIMIT = 2, /* max_iterations reached with a violation */
  TG_STATUS_QP_FAILURE = 3,      /* the QP solver failed even with a tiny trust region */
  TG_STATUS_BAD_INPUT = 4        /* NULL pointer, or a scenario or settings outside the
                                    rules of tg_check_input (NaN/Inf, ranges, capacity) */
};

/* The flown-path check of a feasible answer (docs/scp_subproblem.md, "The
 * flown path"): the plan flown open loop (Eq. 1, the recovered controls held
 * on each segment, runtime/tg_flown_path.h) must keep h >= TG_FLOWN_CLEAR_LEVEL
 * from every obstacle, else the runtime repairs it (raised clearance levels,
 * a bounded number of rounds); tg_solve_info.flown_status says how it ended. */
#define TG_FLOWN_CLEAR_LEVEL 0.02
/* Below this the flown minimum is computed exactly (the path's steps within
 * it of an obstacle are searched), above it only bounded. */
#define TG_FLOWN_SCREEN_LEVEL 0.25
/* Repair rounds at most (each one more check after the first). */
#ifndef TG_FLOWN_ROUNDS
#define TG_FLOWN_ROUNDS 3
#endif
enum {
  TG_FLOWN_UNCHECKED = 0, /* the answer is not feasible: not flown */
  TG_FLOWN_CLEAR = 1,     /* flown min h >= TG_FLOWN_CLEAR_LEVEL */
  TG_FLOWN_NEAR = 2,      /* 0 <= flown min h < TG_FLOWN_CLEAR_LEVEL: outside every body, no repair got clear */
  TG_FLOWN_ENTERS = 3,    /* flown min h < 0: the flown path enters a body, no repair got clear */
  TG_FLOWN_BROKE = 4      /* Eq. 1 broke down on the way (or a NaN) */
};

/* Tunables of the SCP loop; defaults from the spec (tg_layout.h). */
typedef struct {
  int max_iterations;           /* QP solves, accepted or not */
  double trust_radius;          /* initial box half-width, m (and m/s for speeds) */
  double trust_radius_min;      /* below this the loop gives up */
  double trust_radius_max;
  double penalty;               /* rho of the l1 merit and of the slacks */
  double feasibility_tolerance; /* worst formats.md measure the loop aims for */
  double optimality_tolerance;  /* stop when the model predicts less relative decrease */
  double proximal;              /* mu of mu/2 |w - w_k|^2 in every QP */
  double clearance_margin;      /* the QP asks for h >= eps_s + margin */
  int second_order_correction;  /* 1: re-solve a rejected step with corrected rows */
  int qp_max_iterations;        /* per QP, clipped by the solver */
  int cost_passes;              /* most cost-improving passes after the first verified
                                   point, 0..8 (default 8; they stop when a pass's QP
                                   predicts < 0.1 % gain; 0: return the first, fastest) */
  int qp_iteration_budget;      /* interior-point iterations for the whole solve, 0 = no
                                   budget: the solve stops when it is spent and returns
                                   the best verified point found, else a non-feasible
                                   status (anytime); 0 ... TG_QP_BUDGET_MAX */
} tg_scp_settings;

/* Spec-independent helpers (runtime/tg_common.c): */
/* "feasible", "infeasible", "iteration_limit", "qp_failure", "bad_input". */
const char *tg_status_name(int status);
/* The velocity vector of tg_obstacle from a scenario file's "velocity"
 * (docs/spec.md, formats.md): speed in m/s, heading psi and path angle gamma
 * in rad, v = speed (cos gamma cos psi, cos gamma sin psi, sin gamma); the
 * host's conversion bit for bit. A stationary obstacle has velocity 0. */
void tg_obstacle_velocity(double speed, double heading, double path_angle, double velocity[3]);

/* The layout of the public structs (runtime/tg_abi.c), for bindings from
 * other languages that must declare them by hand (python/trajgen.py checks
 * its ctypes declarations against it): one row per struct (field NULL,
 * size = sizeof the struct) followed by one per field (offsetof, sizeof), in
 * declaration order; tg_abi_field itself is listed too. *count, if count is
 * not NULL, receives the number of rows. */
typedef struct {
  const char *type;  /* "tg_point", ... */
  const char *field; /* "alpha", ...; NULL in the row of the whole struct */
  size_t offset;     /* offsetof(type, field); 0 in the row of the whole struct */
  size_t size;       /* sizeof the field; sizeof(type) in the row of the whole struct */
} tg_abi_field;
const tg_abi_field *tg_abi_layout(int *count);

#ifdef TG_NAMES_H /* a spec's build: tg_x below is <name>_x (tg_names.h) */
int tg_points(void);            /* N */
int tg_obstacle_capacity(void); /* most obstacles a scenario may hold (rows: TG_SLOTS per point) */
void tg_default_settings(tg_scp_settings *settings);

/* The vehicle constants of the spec, as tg_recover() wants them. */
void tg_spec_vehicle(tg_vehicle *vehicle);

/* Bytes a caller-owned workspace needs; it must be aligned like a double. */
size_t tg_workspace_size(void);

/* 0 when tg_solve_with would accept the scenario and settings (settings
 * NULL: the defaults), else TG_STATUS_BAD_INPUT. The rules are those of
 * docs/spec.md ("Scenario", "Runtime settings"), the same the host's
 * validator applies; NaN or Inf anywhere breaks them. Cheap (no solve). */
int tg_check_input(const tg_scenario *scenario, const tg_scp_settings *settings);

/* Solve with a caller-owned workspace (reentrant: several solvers may run in
 * one program). points: N+2 entries, P_0 ... P_{N+1}, all fields written.
 * info, observer, ctx may be NULL. Returns the status (also in info). */
int tg_solve_with(void *workspace, size_t workspace_bytes, const tg_scp_settings *settings,
                  const tg_scenario *scenario, tg_point *points, tg_solve_info *info,
                  tg_qp_observer observer, void *ctx);
#endif /* TG_NAMES_H */

#ifdef __cplusplus
}
#endif

#endif
