// Where generated scenarios fly (issue 10, item 4): the geometry of the
// paper's scenarios (problem.md Sec. 5) placed in a spec's state bounds, so
// that the Monte Carlo, adversarial and hard generators and `trajgen bench`
// work for any spec, not only for one whose bounds hold the paper's start
// and goal.
//
// The paper states its scenarios in its own state bounds (Table 2): x in
// [-1, 110], y in [-50, 50], z in [0, 50] m, v in [8, 12] m/s (StateBounds{},
// spec.hpp). A frame maps
//   a position on axis a      affinely, paper bounds -> spec bounds:
//                             lo_a + (p - paper_lo_a) * scale[a],
//                             scale[a] = (hi_a - lo_a) / (paper_hi_a - paper_lo_a);
//   a length along axis a     (an offset, a semi-axis) by scale[a];
//   a speed                   by v_lo / 8 (the start speed is v_lo, as in the paper);
//   a time                    by scale[x] / (v_lo / 8): the time to fly the
//                             course at the same relative speed.
// Headings, angles, exponents, fractions of the course and the input rules'
// own limits (kMaxSemiAxis ...) are not scaled. For the paper's bounds every
// ratio is exactly 1 and every mapped constant is the paper's own double, so
// the draws are the paper's bit for bit (tests/test_spec_scenario_golden.cpp).
#pragma once
#include <array>

#include "spec/scenario.hpp"
#include "spec/spec.hpp"

namespace trajgen {

class ScenarioFrame {
 public:
  // The frame of these state bounds; StateBounds{} (the paper's) gives the
  // paper's own frame.
  explicit ScenarioFrame(const StateBounds& bounds = StateBounds{});

  // Paper position p on axis (0 x, 1 y, 2 z) in the spec's frame.
  double position(int axis, double p) const { return lo_[axis] + (p - paper_lo_[axis]) * scale_[axis]; }
  // A paper length along axis.
  double length(int axis, double paper) const { return paper * scale_[axis]; }
  double speed(double paper) const { return paper * speed_scale_; }
  double time(double paper) const { return paper * time_scale_; }
  // The vehicle's speed range (the spec's v bounds).
  double v_lo() const { return v_lo_; }
  double v_hi() const { return v_hi_; }

  // The scenario's fixed parts, no obstacles: the paper's start (0, 0, 10)
  // at v_lo, level (gamma0 = psi0 = 0, or the bound nearest 0) and goal
  // (100, 0, 10), in this frame; the reference line through the start along x.
  Scenario endpoints() const;

 private:
  std::array<double, 3> lo_{}, paper_lo_{}, scale_{};
  double speed_scale_ = 1, time_scale_ = 1;
  double v_lo_ = 8, v_hi_ = 12;
  double gamma0_ = 0, psi0_ = 0;
};

}  // namespace trajgen
