/* The corridor start (tg_corridor.h). */
#include "tg_corridor.h"

#include "tg_finite.h" /* refuses -ffast-math, like the rest of the runtime */
#include "tg_math.h"
#include "tg_model.h"

#include <math.h>
#include <stddef.h>

/* Soft-wall weight (m of detour per unit of h missing) and its cap per
 * obstacle and point (h can be very negative deep inside a body). */
#define TG_CORRIDOR_WEIGHT 100.0
#define TG_CORRIDOR_CAP 10.0
/* Cell size: the line's length over these. */
#define TG_CORRIDOR_LATERAL_DIVISOR 20.0
#define TG_CORRIDOR_VERTICAL_DIVISOR 25.0


typedef struct {
  double origin[3], along[3], lateral[3], vertical[3]; /* the start and the frame */
  double length, lateral_step, vertical_step;
} tg_corridor_frame;

static void corridor_frame(const tg_scenario *sc, tg_corridor_frame *f) {
  double d[3], hz;
  int k;
  for (k = 0; k < 3; ++k) {
    f->origin[k] = sc->start[k];
    d[k] = sc->goal[k] - sc->start[k];
  }
  f->length = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (k = 0; k < 3; ++k) f->along[k] = d[k] / f->length;
  hz = sqrt(f->along[0] * f->along[0] + f->along[1] * f->along[1]);
  if (hz > 1e-9) { /* horizontal, across the line */
    f->lateral[0] = -f->along[1] / hz;
    f->lateral[1] = f->along[0] / hz;
  } else { /* a vertical line: any horizontal direction */
    f->lateral[0] = 0.0;
    f->lateral[1] = 1.0;
  }
  f->lateral[2] = 0.0;
  f->vertical[0] = f->along[1] * f->lateral[2] - f->along[2] * f->lateral[1];
  f->vertical[1] = f->along[2] * f->lateral[0] - f->along[0] * f->lateral[2];
  f->vertical[2] = f->along[0] * f->lateral[1] - f->along[1] * f->lateral[0];
  f->lateral_step = f->length / TG_CORRIDOR_LATERAL_DIVISOR;
  f->vertical_step = f->length / TG_CORRIDOR_VERTICAL_DIVISOR;
}

/* Position of cell c of plane `layer` (1 ... TG_CORRIDOR_LAYERS). */
static void cell_position(const tg_corridor_frame *f, int layer, int c, double p[3]) {
  const double s = f->length * (double)layer / (double)(TG_CORRIDOR_LAYERS + 1);
  const double u = f->lateral_step * (double)(c % TG_CORRIDOR_COLUMNS - TG_CORRIDOR_HALF_LATERAL);
  const double w = f->vertical_step * (double)(c / TG_CORRIDOR_COLUMNS - TG_CORRIDOR_HALF_VERTICAL);
  int k;
  for (k = 0; k < 3; ++k) p[k] = f->origin[k] + s * f->along[k] + u * f->lateral[k] + w * f->vertical[k];
}

static int inside_box(const tg_corridor_scratch *s, const double p[3]) {
  int k;
  for (k = 0; k < 3; ++k)
    if (!(p[k] >= s->box_lo[k] && p[k] <= s->box_hi[k])) return 0;
  return 1;
}

/* The soft wall at point p, time t; *evaluations counts the h evaluated.
 * Screen: S < e^H needs |r_k|^p_k < e^H on every axis, so a point outside
 * the box |p_k - c_k| < reach_k = a_k e^(H / p_k) has h >= H and costs
 * nothing (reach: 3 per obstacle, computed once per search). */
static double wall(const tg_scenario *sc, const double *level, double margin, const double *reach, const double p[3],
                   double t, long *evaluations) {
  double sum = 0.0;
  int j, k;
  for (j = 0; j < sc->n_obstacles; ++j) {
    const tg_obstacle *o = &sc->obstacles[j];
    int near = 1;
    for (k = 0; k < 3 && near; ++k)
      if (fabs(p[k] - (o->center[k] + o->velocity[k] * t)) >= reach[3 * j + k]) near = 0;
    if (near) {
      const double H = level[j] + margin, h = tg_obstacle_clearance(o, p, t, NULL);
      ++*evaluations;
      if (h < H) sum += TG_CORRIDOR_WEIGHT * (H - h < TG_CORRIDOR_CAP ? H - h : TG_CORRIDOR_CAP);
    }
  }
  return sum;
}

/* Cost of the edge a -> b leaving a at time ta: its length and the wall at
 * its midpoint and end; *tb its arrival time. */
static double edge_cost(const tg_scenario *sc, const double *level, double margin, const double *reach, double speed,
                        const double a[3], double ta, const double b[3], double *tb, long *evaluations) {
  double mid[3], len2 = 0.0, len;
  int k;
  for (k = 0; k < 3; ++k) {
    mid[k] = 0.5 * (a[k] + b[k]);
    len2 += (b[k] - a[k]) * (b[k] - a[k]);
  }
  len = sqrt(len2);
  *tb = ta + len / speed;
  return len + wall(sc, level, margin, reach, mid, 0.5 * (ta + *tb), evaluations) +
         wall(sc, level, margin, reach, b, *tb, evaluations);
}

/* Move m: (lateral, vertical) cell offsets from the previous plane. */
static int move_lateral(int m) { return m % (2 * TG_CORRIDOR_LATERAL_MOVE + 1) - TG_CORRIDOR_LATERAL_MOVE; }
static int move_vertical(int m) { return m / (2 * TG_CORRIDOR_LATERAL_MOVE + 1) - TG_CORRIDOR_VERTICAL_MOVE; }

/* The cell that move m reaches from c, or -1 off the grid. */
static int move_target(int c, int m) {
  const int col = c % TG_CORRIDOR_COLUMNS + move_lateral(m), row = c / TG_CORRIDOR_COLUMNS + move_vertical(m);
  if (col < 0 || col >= TG_CORRIDOR_COLUMNS || row < 0 || row >= TG_CORRIDOR_ROWS) return -1;
  return row * TG_CORRIDOR_COLUMNS + col;
}

/* The start and the goal are the centre cells of planes 0 and
 * TG_CORRIDOR_LAYERS + 1, the only cells those planes have. */
#define TG_CORRIDOR_CENTRE (TG_CORRIDOR_HALF_VERTICAL * TG_CORRIDOR_COLUMNS + TG_CORRIDOR_HALF_LATERAL)

/* May a path use cell c of plane `layer` (its position into p)? */
static int usable_cell(const tg_corridor_frame *f, const tg_corridor_scratch *s, int layer, int c, double p[3]) {
  if (layer == 0 || layer == TG_CORRIDOR_LAYERS + 1) return c == TG_CORRIDOR_CENTRE;
  cell_position(f, layer, c, p);
  return inside_box(s, p);
}

long tg_corridor_path(const tg_scenario *sc, const double *level, double margin, double speed,
                      tg_corridor_scratch *s, double *reach, double *corners) {
  tg_corridor_frame f;
  long evaluations = 0;
  double p[3], q[3];
  int layer, c, m, k, cur = 0;
  corridor_frame(sc, &f);
  if (!(f.length > 0.0) || !(speed > 0.0)) return -1;
  for (c = 0; c < sc->n_obstacles; ++c)
    for (k = 0; k < 3; ++k)
      reach[3 * c + k] = sc->obstacles[c].semi_axes[k] * tg_exp((level[c] + margin) / sc->obstacles[c].exponents[k]);
  for (c = 0; c < TG_CORRIDOR_CELLS; ++c) s->cost[cur][c] = c == TG_CORRIDOR_CENTRE ? 0.0 : -1.0; /* -1: unreached */
  s->time[cur][TG_CORRIDOR_CENTRE] = 0.0;
  /* Plane by plane: every reached cell of the previous plane, every move. */
  for (layer = 1; layer <= TG_CORRIDOR_LAYERS + 1; ++layer) {
    const int prev = cur;
    cur = 1 - cur;
    for (c = 0; c < TG_CORRIDOR_CELLS; ++c) s->cost[cur][c] = -1.0;
    for (c = 0; c < TG_CORRIDOR_CELLS; ++c) {
      if (s->cost[prev][c] < 0.0) continue;
      if (layer == 1) for (k = 0; k < 3; ++k) p[k] = sc->start[k];
      else cell_position(&f, layer - 1, c, p);
      for (m = 0; m < TG_CORRIDOR_MOVES; ++m) {
        const int to = move_target(c, m);
        double t, e;
        if (to < 0 || !usable_cell(&f, s, layer, to, q)) continue;
        if (layer == TG_CORRIDOR_LAYERS + 1) for (k = 0; k < 3; ++k) q[k] = sc->goal[k];
        e = s->cost[prev][c] + edge_cost(sc, level, margin, reach, speed, p, s->time[prev][c], q, &t, &evaluations);
        if (s->cost[cur][to] < 0.0 || e < s->cost[cur][to]) {
          s->cost[cur][to] = e;
          s->time[cur][to] = t;
          s->move[layer - 1][to] = (signed char)m;
        }
      }
    }
  }
  if (s->cost[cur][TG_CORRIDOR_CENTRE] < 0.0) return -1; /* the goal is not reached */
  /* Back along the moves from the goal: the corners. */
  for (layer = TG_CORRIDOR_LAYERS + 1, c = TG_CORRIDOR_CENTRE; layer >= 1; --layer) {
    if (layer <= TG_CORRIDOR_LAYERS) cell_position(&f, layer, c, &corners[3 * layer]);
    c = move_target(c, (TG_CORRIDOR_MOVES - 1) - s->move[layer - 1][c]); /* the opposite move */
  }
  for (k = 0; k < 3; ++k) {
    corners[k] = sc->start[k];
    corners[3 * (TG_CORRIDOR_CORNERS - 1) + k] = sc->goal[k];
  }
  return evaluations;
}

static double corner_distance(const double *corners, int i) {
  double d2 = 0.0;
  int k;
  for (k = 0; k < 3; ++k) d2 += (corners[3 * (i + 1) + k] - corners[3 * i + k]) * (corners[3 * (i + 1) + k] - corners[3 * i + k]);
  return sqrt(d2);
}

void tg_polyline_resample(const double *corners, int m, int n, double *pts) {
  double total = 0.0, walked = 0.0, len;
  int i, seg = 0, k;
  for (i = 0; i + 1 < m; ++i) total += corner_distance(corners, i);
  for (k = 0; k < 3; ++k) {
    pts[k] = corners[k];
    pts[3 * (n - 1) + k] = corners[3 * (m - 1) + k];
  }
  len = corner_distance(corners, 0);
  for (i = 1; i + 1 < n; ++i) {
    const double target = total * (double)i / (double)(n - 1);
    double u;
    while (walked + len < target && seg + 2 < m) { /* m - 2 advances in all */
      walked += len;
      ++seg;
      len = corner_distance(corners, seg);
    }
    u = len > 0.0 ? (target - walked) / len : 0.0;
    if (u > 1.0) u = 1.0;
    for (k = 0; k < 3; ++k) pts[3 * i + k] = corners[3 * seg + k] + u * (corners[3 * (seg + 1) + k] - corners[3 * seg + k]);
  }
}
