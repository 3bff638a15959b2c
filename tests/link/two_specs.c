/* Two specs in one program (issue 10): built three times by tests/CMakeLists.txt,
 * with the ascent_n10 solver only (-DTG_WITH_N10), the ascent_n30 solver only
 * (-DTG_WITH_N30) and both; tests/link/compare.cmake checks that the program
 * with both links, prints exactly what the two single-spec programs print,
 * and that both solves are feasible. Solves problems/scenarios/example.json
 * (written out; the moving obstacles through tg_obstacle_velocity), each
 * spec in its own static workspace sized by its public header. */
#include <stdio.h>
#include <string.h>

#ifdef TG_WITH_N10
#include "ascent_n10/trajgen_solver.h"
#endif
#ifdef TG_WITH_N30
#include "ascent_n30/trajgen_solver.h"
#endif

#include "../example_scenario.h"


/* Every number of the answer, exactly; returns 1 when feasible. */
static int report(const char *spec, int status, const tg_solve_info *info, const tg_point *p, int count) {
  int i;
  printf("%s %s iterations %d qp_iterations %d cost %.17g\n", spec, tg_status_name(status), info->iterations,
         info->qp_iterations, info->cost);
  for (i = 0; i < count; ++i)
    printf("%s %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", spec, i, p[i].t, p[i].x,
           p[i].y, p[i].z, p[i].v, p[i].gamma, p[i].psi, p[i].thrust, p[i].bank, p[i].alpha);
  return status == TG_STATUS_FEASIBLE;
}

static tg_obstacle obstacles[4];
static tg_scenario scenario;

#ifdef TG_WITH_N10
static double ws10[ASCENT_N10_WORKSPACE_DOUBLES];
static tg_point pts10[ASCENT_N10_TRAJECTORY_POINTS];
#endif
#ifdef TG_WITH_N30
static double ws30[ASCENT_N30_WORKSPACE_DOUBLES];
static tg_point pts30[ASCENT_N30_TRAJECTORY_POINTS];
#endif

int main(void) {
  int feasible = 1;
  tg_solve_info info;
  tg_example_scenario(&scenario, obstacles);
#ifdef TG_WITH_N10
  if (ascent_n10_points() != ASCENT_N10_N || ascent_n10_workspace_size() > sizeof ws10) return 3;
  feasible &= report("ascent_n10",
                     ascent_n10_solve_with(ws10, sizeof ws10, NULL, &scenario, pts10, &info, NULL, NULL), &info,
                     pts10, ASCENT_N10_TRAJECTORY_POINTS);
#endif
#ifdef TG_WITH_N30
  if (ascent_n30_points() != ASCENT_N30_N || ascent_n30_workspace_size() > sizeof ws30) return 3;
  feasible &= report("ascent_n30",
                     ascent_n30_solve_with(ws30, sizeof ws30, NULL, &scenario, pts30, &info, NULL, NULL), &info,
                     pts30, ASCENT_N30_TRAJECTORY_POINTS);
#endif
  return feasible ? 0 : 1;
}
