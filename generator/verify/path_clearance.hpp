// Clearance along a path, not only at its points: the straight segments of
// the plan (flown at constant acceleration) and the flown path of Eq. 1.
// Moving obstacles are taken where they are at each sample's own time.
// Method, accuracy and the screen's proof: docs/verification.md.
#pragma once
#include <array>
#include <functional>
#include "spec/scenario.hpp"

namespace trajgen {

using Vec3 = std::array<double, 3>;

// A (segment, obstacle) pair is skipped when the screen proves h - eps_s >
// this everywhere along it (docs/verification.md).
constexpr double kSegmentScreenMargin = 1.0;

// Segment i of the plan: P_{i-1} to P_i in a straight line, speed from v0 to
// v1 at constant acceleration, leaving `from` at t0 and taking dt.
struct StraightSegment {
  Vec3 from{}, to{};
  double t0 = 0, dt = 0, v0 = 0, v1 = 0;
  // The point at arc fraction tau in [0, 1]: from + tau (to - from).
  Vec3 point_at(double tau) const;
  // Its time: t0 + dt tau (v0 + v1) / (v0 + sqrt(v0^2 + tau (v1^2 - v0^2)))
  // (constant acceleration; written so that v1 = v0 is not a special case).
  double time_at(double tau) const;
};

// obstacle_center(o, t) with the trigonometry done once: the same products
// in the same order, so the same bits.
class ObstacleTrack {
 public:
  explicit ObstacleTrack(const Obstacle& o);
  Vec3 at(double t) const {
    if (!moving_) return c0_;
    return {c0_[0] + vel_[0] * t, c0_[1] + vel_[1] * t, c0_[2] + vel_[2] * t};
  }

 private:
  Vec3 c0_, vel_;
  bool moving_;
};

// An axis-aligned box (lo <= hi per axis).
struct Box {
  Vec3 lo{}, hi{};
};

// The screen. True only when it is proven that h_j > level at every (p, t)
// with p in `positions` and t in [ta, tb]: for some axis k the offset
// p_k - c_k(t) stays outside [-r_k, r_k], r_k = a_k e^{level / p_k} (slightly
// inflated against rounding), and S <= e^level implies |offset_k| <= r_k on
// every axis. False (no skip) whenever in doubt, including NaN and overflow.
bool screen_far(const Obstacle& o, const Box& positions, double ta, double tb, double level);
// The box spanned by a straight segment (its two ends).
Box segment_box(const StraightSegment& s);

// min of g over [a, b]: `samples` equal intervals (samples + 1 values), then a
// golden-section search on the bracket [u_{k-1}, u_{k+1}] around each of the
// (at most 4 smallest) discrete local minima, to a bracket of 1e-12 (b - a).
// The result is a value g actually takes (an upper bound on the true minimum,
// equal to it up to the refinement when the minimum's basin is sampled).
// A NaN anywhere makes the value NaN.
struct IntervalMinimum {
  double value = 0;  // min g
  double at = 0;     // argmin
  int evaluations = 0;
};
IntervalMinimum minimise_on_interval(const std::function<double(double)>& g, double a, double b,
                                     int samples);

// min over the segment (tau in [0, 1], ends included) of h_j = ln S_j at the
// sample's own time, >= 256 samples plus refinement.
struct SegmentMinimum {
  double h = 0;    // min h_j
  double tau = 0;  // where (arc fraction)
  double t = 0;    // and when
  Vec3 position{};
};
constexpr int kSegmentSamples = 256;
SegmentMinimum segment_minimum(const StraightSegment& s, const Obstacle& o, int samples = kSegmentSamples);

}  // namespace trajgen
