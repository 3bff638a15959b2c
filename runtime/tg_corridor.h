/* A coarse global start (issue 9, docs/scp_subproblem.md "The corridor
 * start"): a shortest path through a layered grid between the start and the
 * goal, around the obstacles (moving ones at the times the path reaches
 * them), for the SCP to start from when its first start stalls in a local
 * minimum of the violation. A local SCP step cannot move the path to the
 * other side of an obstacle or through the one gap of a dense field; the
 * search can.
 *
 * The grid: TG_CORRIDOR_LAYERS planes across the start-goal line, equally
 * spaced along it; on each a (2 TG_CORRIDOR_HALF_LATERAL + 1) x
 * (2 TG_CORRIDOR_HALF_VERTICAL + 1) grid of cells, lateral (horizontal,
 * across the line) and vertical offsets in steps of the line's length / 20
 * and / 25. A path goes start -> one cell per plane -> goal, moving at most
 * TG_CORRIDOR_LATERAL_MOVE cells sideways and TG_CORRIDOR_VERTICAL_MOVE up
 * or down from plane to plane (so its heading and path angle stay moderate);
 * cells outside the state bounds are not used. An edge costs its length plus,
 * at its midpoint and its end, TG_CORRIDOR_WEIGHT x (level + margin - h),
 * capped, for every obstacle with h below its level plus the margin there:
 * a soft wall, so the search always returns a path (the cheapest), and the
 * SCP and the final check decide feasibility. Times along the path are its
 * arc length / the speed given (the SCP's starts fly at v_lo).
 *
 * Dynamic programming plane by plane (exact for this cost when obstacles do
 * not move; with moving ones each cell keeps the time of its best path),
 * ties to the first move in a fixed order: deterministic. C99, no dynamic
 * memory, fixed loop bounds: layers x cells x moves x 2 points x obstacles
 * clearance evaluations at most, most skipped by a box screen. */
#ifndef TG_CORRIDOR_H
#define TG_CORRIDOR_H

#include "tg_types.h"

#define TG_CORRIDOR_LAYERS 9
#define TG_CORRIDOR_HALF_LATERAL 8
#define TG_CORRIDOR_HALF_VERTICAL 5
#define TG_CORRIDOR_LATERAL_MOVE 2
#define TG_CORRIDOR_VERTICAL_MOVE 1
#define TG_CORRIDOR_COLUMNS (2 * TG_CORRIDOR_HALF_LATERAL + 1)
#define TG_CORRIDOR_ROWS (2 * TG_CORRIDOR_HALF_VERTICAL + 1)
#define TG_CORRIDOR_CELLS (TG_CORRIDOR_COLUMNS * TG_CORRIDOR_ROWS)
#define TG_CORRIDOR_MOVES ((2 * TG_CORRIDOR_LATERAL_MOVE + 1) * (2 * TG_CORRIDOR_VERTICAL_MOVE + 1))
/* The path's corners: the start, one per plane, the goal. */
#define TG_CORRIDOR_CORNERS (TG_CORRIDOR_LAYERS + 2)

/* Scratch of one search (the caller's; no value survives the call). */
typedef struct {
  double cost[2][TG_CORRIDOR_CELLS]; /* best path cost to each cell, previous and this plane */
  double time[2][TG_CORRIDOR_CELLS]; /* its arrival time */
  signed char move[TG_CORRIDOR_LAYERS + 1][TG_CORRIDOR_CELLS]; /* the move into each reached cell, planes 1 ... goal */
  double box_lo[3], box_hi[3];        /* state bounds of the positions */
} tg_corridor_scratch;

/* The cheapest corridor path from sc->start to sc->goal: its corners, x y z
 * each, into corners[3 TG_CORRIDOR_CORNERS] (the first is the start, the
 * last the goal, exactly). level[j] is obstacle j's clearance level (h units),
 * margin the extra clearance the search asks for, speed the speed that turns
 * arc length into time (> 0); s->box_lo/box_hi must hold the position bounds;
 * reach[3 sc->n_obstacles] is scratch (each obstacle's screen). Returns the
 * number of clearance evaluations made (>= 0), or -1 when no path exists
 * within the bounds (corners untouched). */
long tg_corridor_path(const tg_scenario *sc, const double *level, double margin, double speed,
                      tg_corridor_scratch *s, double *reach, double *corners);

/* n points equally spaced in arc length along the polyline corners[3 m]
 * (m >= 2), the first and the last exactly the polyline's ends, into
 * pts[3 n] (n >= 2). */
void tg_polyline_resample(const double *corners, int m, int n, double *pts);

#endif
