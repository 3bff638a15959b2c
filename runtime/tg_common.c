/* The spec-independent part of the public interface (tg_runtime.h): status
 * words and the obstacle motion helper. Compiled once per program (the
 * common runtime library, trajgen_runtime), whatever the number of specs. */
#include "tg_finite.h" /* refuses -ffast-math, like every runtime source */
#include "tg_math.h"
#include "tg_runtime.h"


const char *tg_status_name(int status) {
  switch (status) {
    case TG_STATUS_FEASIBLE: return "feasible";
    case TG_STATUS_INFEASIBLE: return "infeasible";
    case TG_STATUS_ITERATION_LIMIT: return "iteration_limit";
    case TG_STATUS_QP_FAILURE: return "qp_failure";
    case TG_STATUS_BAD_INPUT: return "bad_input";
    default: return "unknown";
  }
}

void tg_obstacle_velocity(double speed, double heading, double path_angle, double velocity[3]) {
  /* The host's Obstacle::velocity() (generator/spec/obstacle.cpp), operation
   * for operation, so both give the same bits. */
  const double horizontal = speed * tg_cos(path_angle);
  if (!velocity) return;
  velocity[0] = horizontal * tg_cos(heading);
  velocity[1] = horizontal * tg_sin(heading);
  velocity[2] = speed * tg_sin(path_angle);
}
