/* A flight-code style caller of the runtime: everything static (the
 * workspace sized at compile time by the spec's public header), the example
 * scenario of problems/scenarios/example.json written out. Built by
 * test_cli_flightcode.cpp with the sanitizers; prints the status word and exits
 * 0 only when the solve says feasible. */
#include <stdio.h>
#include <string.h>

#include "trajgen_solver.h" /* generated/ascent_n30/: ascent_n30_... */

#define HALF_PI 1.5707963267948966

static const tg_obstacle obstacles[4] = {
    {{30, 3, 10}, {7, 6, 8}, {2, 2, 2}, {0, 0, 0}},
    {{72, -4, 12}, {6, 8, 10}, {4, 4, 2}, {0, 0, 0}},
    /* speed 3.5 heading +pi/2, path angle 0 */
    {{50, -22, 10}, {6, 6, 6}, {2, 2, 2}, {0, 3.5, 0}},
    /* speed 1.5 heading -pi/2, path angle -0.1: (0, -1.5 cos 0.1, -1.5 sin 0.1) */
    {{88, 16, 14}, {5, 5, 5}, {2, 2, 2}, {0, -1.4925062479170388, -0.14975012497024223}},
};

static tg_point points[ASCENT_N30_TRAJECTORY_POINTS];
static double workspace[ASCENT_N30_WORKSPACE_DOUBLES];

int main(void) {
  tg_scenario sc;
  tg_solve_info info;
  int status;
  memset(&sc, 0, sizeof sc);
  sc.start[0] = 0; sc.start[1] = 0; sc.start[2] = 10; sc.start[3] = 8;
  sc.goal[0] = 100; sc.goal[1] = 0; sc.goal[2] = 10;
  sc.reference[0] = 0; sc.reference[1] = 10;
  sc.n_obstacles = 4;
  sc.obstacles = obstacles;
  if (ascent_n30_points() != ASCENT_N30_N || ascent_n30_workspace_size() > sizeof workspace) return 3;
  status = ascent_n30_solve_with(workspace, sizeof workspace, NULL, &sc, points, &info, NULL, NULL);
  printf("%s %d %.17g\n", tg_status_name(status), info.iterations, info.cost);
  return strcmp(tg_status_name(status), "feasible") == 0 ? 0 : 1;
}
