/* problems/scenarios/example.json written out as C data, for the C test
 * programs that solve it without the host's JSON reader (tests/link,
 * tests/m7); the moving obstacles' velocities come from their speed and
 * heading through tg_obstacle_velocity, as a flight caller would get them.
 * Include after a spec's public header (it declares the tg_ types). */
#ifndef TG_EXAMPLE_SCENARIO_H
#define TG_EXAMPLE_SCENARIO_H

#include <string.h>

#define TG_EXAMPLE_OBSTACLES 4

static void tg_example_scenario(tg_scenario *sc, tg_obstacle obstacles[TG_EXAMPLE_OBSTACLES]) {
  static const double centers[4][3] = {{25, 3, 10}, {72, -6, 10}, {50, -24, 10}, {80, 15, 10}};
  static const double axes[4][3] = {{6, 6, 8}, {6, 8, 10}, {5, 5, 5}, {5, 5, 5}};
  static const double exps[4][3] = {{2, 2, 2}, {4, 4, 2}, {2, 2, 2}, {2, 2, 2}};
  const double half_pi = 1.5707963267948966;
  int i, k;
  memset(sc, 0, sizeof *sc);
  memset(obstacles, 0, TG_EXAMPLE_OBSTACLES * sizeof obstacles[0]);
  for (i = 0; i < TG_EXAMPLE_OBSTACLES; ++i)
    for (k = 0; k < 3; ++k) {
      obstacles[i].center[k] = centers[i][k];
      obstacles[i].semi_axes[k] = axes[i][k];
      obstacles[i].exponents[k] = exps[i][k];
    }
  tg_obstacle_velocity(4.0, half_pi, 0.0, obstacles[2].velocity);
  tg_obstacle_velocity(2.0, -half_pi, 0.0, obstacles[3].velocity);
  sc->start[2] = 10;
  sc->start[3] = 8;
  sc->goal[0] = 100;
  sc->goal[2] = 10;
  sc->reference[1] = 10;
  sc->n_obstacles = TG_EXAMPLE_OBSTACLES;
  sc->obstacles = obstacles;
}

#endif
