/* The flown path (docs/scp_subproblem.md, "The flown path"): the plan flown
 * open loop, as the verifier models it (generator/verify/verifier.cpp,
 * measure_flyability, the Ad integration): Eq. 1 integrated from the
 * scenario's start state (x0, y0, z0, v0, gamma0, psi0) with segment i's
 * recovered original controls (thrust, bank, alpha of points[i-1], solved by
 * tg_recover at the segment's midpoint state) held constant over
 * [t_{i-1}, t_i], the state carried on from one segment to the next, never
 * reset to the plan's. Then, for every obstacle, the smallest clearance
 * h = ln S (Eq. 2) along that path, a moving obstacle where it is at each
 * flown time.
 *
 * Integration: the classical 4th-order Runge-Kutta method, n_i equal steps on
 * segment i, n_i = min(TG_FLOWN_MAX_STEPS, smallest n with dt_i / n <=
 * TG_FLOWN_STEP). Between two steps the position is the cubic Hermite
 * interpolant of the two states' positions and velocities (Eq. 1's first
 * three rows, exact at both ends); it lies in the box of its four Bezier
 * control points, which is what the screen tests. Accuracy against the
 * verifier's RK45 (tolerance 1e-10, dense output): tests/test_runtime_flown.cpp.
 *
 * Minimum: per (segment, obstacle) a box screen on the box of the whole
 * segment's flown path, then per step on the step's box; a step the screen
 * cannot prove farther than `screen_level` is searched (TG_FLOWN_GRID + 1
 * samples, then TG_FLOWN_GOLDEN_STEPS golden-section steps on the bracket of
 * the smallest). So each obstacle's result is its flown minimum (to the
 * search) when that is below screen_level, and only known to be above
 * screen_level otherwise.
 *
 * C99, no dynamic memory, no recursion, fixed loop bounds; tg_math.h for
 * sin, cos, exp, log; sqrt is not used. */
#ifndef TG_FLOWN_PATH_H
#define TG_FLOWN_PATH_H

#include "tg_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TG_FLOWN_STEP 0.025    /* s: the longest RK4 step while n_i <= TG_FLOWN_MAX_STEPS */
#define TG_FLOWN_MAX_STEPS 64  /* RK4 steps per segment at most */
#define TG_FLOWN_GRID 4        /* samples per step of the minimum search: s = k / TG_FLOWN_GRID */
#define TG_FLOWN_GOLDEN_STEPS 20 /* 0.618^20 of a half step: ~1e-5 m */
/* Scratch of one call, doubles: per state of a segment (x y z v gamma psi and
 * its velocity dx/dt, dy/dt, dz/dt). */
#define TG_FLOWN_SCRATCH_DOUBLES (9 * (TG_FLOWN_MAX_STEPS + 1))

typedef struct {
  int ok;              /* 1: integrated to t_{N+1}, every state finite and flyable */
  int broke_segment;   /* 0, or the segment where Eq. 1 broke down (v <= 0, |cos gamma| tiny, NaN) */
  double min_h;        /* min over the obstacles of obstacle_min_h (see above); +HUGE_VAL: none searched */
  int min_obstacle;    /* where min_h is (-1: none) */
  int min_segment;
  double min_time;
  double end_state[6]; /* the flown state at t_{N+1} (or where it broke down) */
  int steps;           /* RK4 steps taken */
  int searched;        /* (step, obstacle) pairs searched */
} tg_flown_summary;

/* points: P_0 ... P_{n_total-1} as tg_recover writes them (t and the
 * controls of every segment are read, x y z of P_1 ... are not: the path is
 * the flown one). start: the scenario's x y z v gamma psi. obstacle_min_h
 * (n_obstacles entries, may be NULL): each obstacle's flown minimum as said
 * above (+HUGE_VAL when every step was screened; NaN when a clearance was
 * NaN). scratch: TG_FLOWN_SCRATCH_DOUBLES doubles. Returns out->ok; 0 also
 * for a NULL pointer or n_total < 2 (then out, if given, says ok = 0). */
int tg_flown_path(const tg_vehicle *veh, const double start[6], const tg_point *points, int n_total,
                  const tg_obstacle *obstacles, int n_obstacles, double screen_level,
                  double *obstacle_min_h, double *scratch, tg_flown_summary *out);

/* Eq. 1: the time derivative of state s = (x y z v gamma psi) under constant
 * controls (thrust, bank, alpha); exposed for the tests. */
void tg_flown_derivative(const tg_vehicle *veh, const double s[6], double thrust, double bank,
                         double alpha, double ds[6]);

#ifdef __cplusplus
}
#endif

#endif
