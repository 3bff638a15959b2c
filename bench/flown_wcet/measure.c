/* Unit costs of the flown-path check (runtime/tg_flown_path.h), for its
 * worst-case instruction bound (bench/flown_wcet/run.sh, docs/benchmarks.md
 * "Worst-case instruction counts"): a level flight of N + 1 segments at
 * speed V (slow enough that every segment takes TG_FLOWN_MAX_STEPS steps)
 * flown with C obstacles on its path and the screen turned off
 * (screen_level = +inf), so that every (step, obstacle) pair is searched —
 * the check's most expensive case per pair. The program runs the check
 * once; callgrind counts the instructions of tg_flown_path and the summary
 * printed here gives the steps and the pairs searched.
 *
 *   measure N C EXPONENT MOVING    (EXPONENT: all three axes; MOVING 0/1) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "tg_flown_path.h"
#include "tg_recover.h"

#define MAX_POINTS 130
#define MAX_OBSTACLES 100

int main(int argc, char **argv) {
  static tg_point pts[MAX_POINTS];
  static tg_obstacle obs[MAX_OBSTACLES];
  static double min_h[MAX_OBSTACLES], scratch[TG_FLOWN_SCRATCH_DOUBLES];
  const tg_vehicle veh = {0.553, 1.225, 0.2135, 9.81, 0.03, 0.04502, 4.2, 0.2617993877991494,
                          0.7853981633974483, 3.7975};
  const int n = argc > 1 ? atoi(argv[1]) : 30, c = argc > 2 ? atoi(argv[2]) : 20;
  const double p = argc > 3 ? atof(argv[3]) : 2.0;
  const int moving = argc > 4 ? atoi(argv[4]) : 0;
  const double v = 8.0, length = 2.0 * v * (n + 1); /* 2 s per segment: 64 steps */
  const double start[6] = {0.0, 0.0, 10.0, v, 0.0, 0.0};
  tg_flown_summary s;
  int i;
  if (n < 1 || n + 2 > MAX_POINTS || c < 0 || c > MAX_OBSTACLES) return 2;
  for (i = 0; i < n + 2; ++i) {
    pts[i].x = length * i / (n + 1);
    pts[i].y = 0.0;
    pts[i].z = 10.0;
    pts[i].v = v;
  }
  if (tg_recover(pts, n + 2, &veh, 0.0, 0.0) != TG_RECOVER_OK) return 3;
  for (i = 0; i < c; ++i) { /* beside the path, so h stays finite and small */
    obs[i].center[0] = length * (i + 0.5) / c;
    obs[i].center[1] = 3.0;
    obs[i].center[2] = 10.0;
    obs[i].semi_axes[0] = obs[i].semi_axes[1] = obs[i].semi_axes[2] = 2.5;
    obs[i].exponents[0] = obs[i].exponents[1] = obs[i].exponents[2] = p;
    obs[i].velocity[0] = moving ? 1.0 : 0.0;
    obs[i].velocity[1] = obs[i].velocity[2] = moving ? 0.5 : 0.0;
  }
  tg_flown_path(&veh, start, pts, n + 2, obs, c, HUGE_VAL, min_h, scratch, &s);
  printf("ok %d steps %d searched %d min_h %.6g\n", s.ok, s.steps, s.searched, s.min_h);
  return s.ok ? 0 : 1;
}
