// Everything the trajectory's x, y, z, v determine (problem.md Eqs. 12-18),
// recomputed by the verifier itself, and the obstacle geometry (Eq. 2).
#pragma once
#include <array>
#include <vector>
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

// Segment i joins P_{i-1} to P_i (i = 1 ... N+1).
struct SegmentKinematics {
  double ds = 0, dt = 0;                  // Eqs. 12-13
  double gamma = 0, psi = 0;              // Eqs. 14-15
  double a = 0, omega_gamma = 0, omega_psi = 0;  // Eqs. 16-18
  // The state at which Eq. 9 is solved for the segment's original controls:
  // (v_{i-1} + v_i)/2, (gamma_{i-1} + gamma_i)/2 (docs/control_bounds.md).
  double v_mid = 0, gamma_mid = 0;
  bool defined = false;                   // false for a zero-length segment
};

struct Kinematics {
  std::vector<double> t, v, gamma, psi;    // per point P_0 ... P_{N+1}
  std::vector<SegmentKinematics> segment;  // index 1 ... N+1; [0] unused
};

// v_{N+1} := v_N; P_0's angles are the scenario's gamma0, psi0.
Kinematics recompute_kinematics(const Trajectory& trajectory, const Scenario& scenario);

// Angle difference wrapped to (-pi, pi].
double wrap_to_pi(double d);

// Centre of an obstacle at time t (straight flight, problem.md Sec. 3).
std::array<double, 3> obstacle_center(const Obstacle& o, double t);
// h = ln S (Eq. 2) at p, computed in the log domain so that neither a high
// exponent nor a far point overflows; -inf exactly at the centre.
double obstacle_log_distance(const Obstacle& o, const std::array<double, 3>& center,
                             const std::array<double, 3>& p);

// Position along segment i at time tau after leaving P_{i-1} (constant
// acceleration on the straight line, v from v_{i-1} to v_i).
std::array<double, 3> position_on_segment(const Trajectory& trajectory, const Kinematics& k,
                                          int i, double tau);

}  // namespace trajgen
