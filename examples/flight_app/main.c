/* Solves problems/scenarios/example.json with the solvers of two geometric
 * specs (ascent_n10, ascent_n30) and of the optimal-control spec ocp_n30
 * (ocp_leg.c) linked into one program; exits 0 only when all three answers
 * are feasible. Flight-code style: no dynamic memory, every buffer
 * static and sized at compile time by the specs' public headers. */
#include <stdio.h>
#include <string.h>

#include <ascent_n10/trajgen_solver.h>
#include <ascent_n30/trajgen_solver.h>

#include "ocp_leg.h"

#define HALF_PI 1.5707963267948966

static tg_obstacle obstacles[4];
static tg_scenario scenario;

static double workspace_n10[ASCENT_N10_WORKSPACE_DOUBLES];
static tg_point points_n10[ASCENT_N10_TRAJECTORY_POINTS];
static double workspace_n30[ASCENT_N30_WORKSPACE_DOUBLES];
static tg_point points_n30[ASCENT_N30_TRAJECTORY_POINTS];

/* problems/scenarios/example.json */
static void example_scenario(void) {
  static const double center[4][3] = {{25, 3, 10}, {72, -6, 10}, {50, -24, 10}, {80, 15, 10}};
  static const double semi_axes[4][3] = {{6, 6, 8}, {6, 8, 10}, {5, 5, 5}, {5, 5, 5}};
  static const double exponents[4][3] = {{2, 2, 2}, {4, 4, 2}, {2, 2, 2}, {2, 2, 2}};
  int i;
  memset(&scenario, 0, sizeof scenario);
  memset(obstacles, 0, sizeof obstacles);
  for (i = 0; i < 4; ++i) {
    memcpy(obstacles[i].center, center[i], sizeof center[i]);
    memcpy(obstacles[i].semi_axes, semi_axes[i], sizeof semi_axes[i]);
    memcpy(obstacles[i].exponents, exponents[i], sizeof exponents[i]);
  }
  /* "velocity": {"speed", "heading", "path_angle"} -> the velocity vector */
  tg_obstacle_velocity(4.0, HALF_PI, 0.0, obstacles[2].velocity);
  tg_obstacle_velocity(2.0, -HALF_PI, 0.0, obstacles[3].velocity);
  scenario.start[0] = 0;   scenario.start[1] = 0; scenario.start[2] = 10;
  scenario.start[3] = 8;   scenario.start[4] = 0; scenario.start[5] = 0;
  scenario.goal[0] = 100;  scenario.goal[1] = 0;  scenario.goal[2] = 10;
  scenario.reference[0] = 0; scenario.reference[1] = 10;
  scenario.n_obstacles = 4;
  scenario.obstacles = obstacles;
}

static int show(const char *spec, int status, const tg_solve_info *info, const tg_point *last) {
  printf("%s: %s after %d SCP iterations, cost %.6g, arrives at t = %.3f s\n", spec, tg_status_name(status),
         info->iterations, info->cost, last->t);
  return status == TG_STATUS_FEASIBLE;
}

int main(void) {
  tg_solve_info info;
  int ok = 1, status;
  example_scenario();
  if (ascent_n10_check_input(&scenario, NULL) != 0 || ascent_n30_check_input(&scenario, NULL) != 0) {
    printf("scenario refused\n");
    return 2;
  }
  status = ascent_n10_solve_with(workspace_n10, sizeof workspace_n10, NULL, &scenario, points_n10, &info, NULL,
                                 NULL);
  ok &= show("ascent_n10", status, &info, &points_n10[ASCENT_N10_TRAJECTORY_POINTS - 1]);
  status = ascent_n30_solve_with(workspace_n30, sizeof workspace_n30, NULL, &scenario, points_n30, &info, NULL,
                                 NULL);
  ok &= show("ascent_n30", status, &info, &points_n30[ASCENT_N30_TRAJECTORY_POINTS - 1]);
  ok &= flight_app_ocp_leg(&scenario);
  return ok ? 0 : 1;
}
