/* The corridor search's worst case, for its unit costs (run.sh): obstacles
 * so large that the box screen passes every (point, obstacle) pair, so every
 * edge of the grid evaluates every obstacle at its midpoint and its end.
 * Prints: obstacles, edges costed, clearance evaluations. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tg_corridor.h"

int main(int argc, char **argv) {
  const int n_obstacles = argc > 1 ? atoi(argv[1]) : 20;
  const double exponent = argc > 2 ? atof(argv[2]) : 2.0;
  const int moving = argc > 3 ? atoi(argv[3]) : 0;
  static tg_obstacle obstacles[1000];
  static double level[1000], reach[3 * 1000];
  static tg_corridor_scratch s;
  double corners[3 * TG_CORRIDOR_CORNERS];
  tg_scenario sc;
  long evaluations;
  int j, k;
  if (n_obstacles < 0 || n_obstacles > 1000) return 2;
  memset(&sc, 0, sizeof sc);
  sc.start[2] = 10.0;
  sc.start[3] = 8.0;
  sc.goal[0] = 100.0;
  sc.goal[2] = 10.0;
  for (j = 0; j < n_obstacles; ++j) { /* centred far off the grid, huge: near every point, none inside */
    for (k = 0; k < 3; ++k) {
      obstacles[j].semi_axes[k] = 1000.0;
      obstacles[j].exponents[k] = exponent;
      obstacles[j].velocity[k] = moving ? 0.5 : 0.0;
    }
    obstacles[j].center[0] = 50.0;
    obstacles[j].center[1] = 1e4 + j;
    obstacles[j].center[2] = 10.0;
    level[j] = 1e3; /* h below the level everywhere: every evaluated pair adds to the wall */
  }
  sc.n_obstacles = n_obstacles;
  sc.obstacles = obstacles;
  for (k = 0; k < 3; ++k) {
    s.box_lo[k] = -1e9; /* every cell usable */
    s.box_hi[k] = 1e9;
  }
  evaluations = tg_corridor_path(&sc, level, 0.5, 8.0, &s, reach, corners);
  if (evaluations < 0) return 1;
  /* edges: every evaluation pair is two points of one edge */
  printf("%d %ld %ld\n", n_obstacles, n_obstacles > 0 ? evaluations / (2 * n_obstacles) : 0L, evaluations);
  return 0;
}
