/* A flight-code style caller of the OCP's runtime (runtime/ocp/, with
 * generated/ocp_n30/): everything static (the workspace sized at compile
 * time by TG_OCP_WORKSPACE_BYTES), problems/scenarios/example.json written
 * out, solved cold (approach 1) and then warm from a bent copy of the cold
 * answer's nodes (the PCHIP path of approach 3). Built by
 * test_cli_flightcode.cpp with the sanitizers; prints the two status words
 * and exits 0 only when both solves say feasible. */
#include <stdio.h>
#include <string.h>

#include "tg_ocp_solve.h" /* first its tg_names.h: ocp_n30_... */

static const tg_obstacle obstacles[4] = {
    {{25, 3, 10}, {6, 6, 8}, {2, 2, 2}, {0, 0, 0}},
    {{72, -6, 10}, {6, 8, 10}, {4, 4, 2}, {0, 0, 0}},
    /* speed 4 heading +pi/2, path angle 0 */
    {{50, -24, 10}, {5, 5, 5}, {2, 2, 2}, {0, 4, 0}},
    /* speed 2 heading -pi/2, path angle 0 */
    {{80, 15, 10}, {5, 5, 5}, {2, 2, 2}, {0, -2, 0}},
};

static tg_point nodes[TG_OCP_NODES], warm[TG_OCP_NODES];
static double workspace[TG_OCP_WORKSPACE_BYTES / sizeof(double) + 1];

int main(void) {
  tg_scenario sc;
  tg_ocp_info info;
  int cold, warmed, i;
  memset(&sc, 0, sizeof sc);
  sc.start[0] = 0; sc.start[1] = 0; sc.start[2] = 10; sc.start[3] = 8;
  sc.goal[0] = 100; sc.goal[1] = 0; sc.goal[2] = 10;
  sc.reference[0] = 0; sc.reference[1] = 10;
  sc.n_obstacles = 4;
  sc.obstacles = obstacles;
  if (tg_ocp_nodes() != TG_OCP_NODES || tg_ocp_workspace_size() > sizeof workspace) return 3;
  cold = tg_ocp_solve_with(workspace, sizeof workspace, NULL, &sc, NULL, 0, nodes, &info);
  printf("%s %d %.17g\n", tg_ocp_status_name(cold), info.iterations, info.cost);
  /* the warm start reads a geometric trajectory: the cold nodes, raised 0.5 m in the middle */
  for (i = 0; i < TG_OCP_NODES; ++i) {
    warm[i] = nodes[i];
    if (i > 0 && i + 1 < TG_OCP_NODES) warm[i].z += 0.5;
  }
  warmed = tg_ocp_solve_with(workspace, sizeof workspace, NULL, &sc, warm, TG_OCP_NODES, nodes, &info);
  printf("%s %d %.17g\n", tg_ocp_status_name(warmed), info.iterations, info.cost);
  return cold == TG_OCP_STATUS_FEASIBLE && warmed == TG_OCP_STATUS_FEASIBLE ? 0 : 1;
}
