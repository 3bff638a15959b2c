/* trajgen_add_solver(... SPEC ... OBJECT) inside this build (the way a
 * project that add_subdirectory()s trajgen uses it): ascent_n5 is generated
 * at build time into the build folder and linked as an OBJECT library.
 * Exits 0 when its public header and its entry points agree. */
#include <ascent_n5/trajgen_solver.h>

int main(void) {
  tg_scp_settings settings;
  tg_scenario empty = {{0, 0, 10, 8, 0, 0}, {100, 0, 10}, {0, 10}, 0, 0};
  ascent_n5_default_settings(&settings);
  if (ascent_n5_points() != ASCENT_N5_N || ASCENT_N5_TRAJECTORY_POINTS != ASCENT_N5_N + 2) return 1;
  if (ascent_n5_obstacle_capacity() != ASCENT_N5_OBSTACLE_CAPACITY) return 2;
  if (ascent_n5_workspace_size() > ASCENT_N5_WORKSPACE_BYTES || ASCENT_N5_WORKSPACE_DOUBLES * 8 < ASCENT_N5_WORKSPACE_BYTES)
    return 3;
  if (ascent_n5_check_input(&empty, &settings) != 0) return 4;
  return 0;
}
