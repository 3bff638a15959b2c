// Hard scenarios (issue 9, item 4): the paper's start and goal among 10 to 20
// obstacles with semi-axes up to 25 m and exponents up to 10, several moving
// obstacles timed to cross the start-goal line about when the vehicle gets
// there, and some obstacles just clear of the start or the goal. Lengths,
// speeds and times are stated in the paper's frame and placed in the spec's
// state bounds (spec/scenario_frame.hpp): the limits below hold as written
// for the paper's bounds, scaled by the frame for others.
// Deterministic from the seed on every platform (RandomStream); every draw
// passes validate_scenario against the spec. Whether a feasible point exists
// is NOT guaranteed: bench/results/hard_reference.json says, per seed,
// whether Ipopt multistart found one.
#pragma once
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// The properties every hard scenario has (tested in tests/test_spec_hard_scenario.cpp).
struct HardScenarioLimits {
  static constexpr int kMinObstacles = 10, kMaxObstacles = 20;
  static constexpr int kMinMoving = 3, kMaxMoving = 7;       // each crossing the line
  static constexpr int kMinNearEnds = 1, kMaxNearEnds = 3;   // centre near the start or goal
  static constexpr double kMinSemiAxis = 3.0, kMaxSemiAxis = 25.0;  // m
  static constexpr double kMinExponent = 2.0, kMaxExponent = 10.0;
  // A moving obstacle's centre is on the start-goal line at a time in
  // [kMinCrossTime, kMaxCrossTime] s (the vehicle, at 8 to 12 m/s, needs 8 to
  // 13 s from start to goal), at a line fraction in [0.15, 0.85].
  static constexpr double kMinCrossTime = 1.0, kMaxCrossTime = 14.0;
  static constexpr double kMinCrossFraction = 0.15, kMaxCrossFraction = 0.85;
  // "Near": centre within this many metres of the start or goal.
  static constexpr double kNearDistance = 30.0;
};

// Needs obstacle_capacity >= 20; throws InputError (naming the field)
// otherwise.
Scenario hard_scenario_valid(unsigned long long seed, const Spec& spec);

// Where and when moving obstacle o's centre crosses the start-goal line of
// s: the time of closest approach of the centre to the line's carrier, and
// the line fraction there; false if it never comes within 1e-6 m.
bool line_crossing(const Scenario& s, const Obstacle& o, double& time, double& fraction);

}  // namespace trajgen
