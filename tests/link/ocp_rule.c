/* trajgen_add_solver(... GENERATED generated/ocp_n30): the committed
 * optimal-control folder and runtime/ocp/ as a library of this build. Exits 0
 * when the public sizes agree with the library's and a solve without
 * obstacles (straight level flight is the optimum, cost 0) is feasible. */
#include <ocp_n30/trajgen_ocp_solver.h>

#include "tg_ocp_solve.h"

static double workspace[TG_OCP_WORKSPACE_BYTES / sizeof(double) + 1];
static tg_point nodes[OCP_N30_NODES];

int main(void) {
  tg_scenario level = {{0, 0, 10, 8, 0, 0}, {100, 0, 10}, {0, 10}, 0, 0};
  tg_ocp_info info;
  if (ocp_n30_ocp_nodes() != OCP_N30_NODES || TG_OCP_NODES != OCP_N30_NODES) return 1;
  if (ocp_n30_ocp_workspace_size() > sizeof workspace) return 2;
  if (ocp_n30_ocp_solve_with(workspace, sizeof workspace, NULL, &level, NULL, 0, nodes, &info) !=
      TG_OCP_STATUS_FEASIBLE)
    return 3;
  return info.cost < 1e-9 ? 0 : 4;
}
