/* The ocp_n30 optimal-control solver (trajgen_add_solver of an "ocp_lgl"
 * spec): its workspace static and sized at compile time. */
#include "ocp_leg.h"

#include <stdio.h>

#include "tg_ocp_solve.h" /* the folder's tg_names.h: tg_ocp_solve_with is ocp_n30_ocp_solve_with */

static double workspace[TG_OCP_WORKSPACE_BYTES / sizeof(double) + 1];
static tg_point nodes[TG_OCP_NODES];

int flight_app_ocp_leg(const tg_scenario *sc) {
  tg_ocp_info info;
  const int status = tg_ocp_solve_with(workspace, sizeof workspace, NULL, sc, NULL, 0, nodes, &info);
  printf("ocp_n30: %s after %d SCP iterations, cost %.6g, arrives at t = %.3f s\n", tg_ocp_status_name(status),
         info.iterations, info.cost, info.final_time);
  return status == TG_OCP_STATUS_FEASIBLE;
}
