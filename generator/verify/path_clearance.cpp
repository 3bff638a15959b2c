#include "verify/path_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "verify/kinematics.hpp"

namespace trajgen {

Vec3 StraightSegment::point_at(double tau) const {
  return {from[0] + tau * (to[0] - from[0]), from[1] + tau * (to[1] - from[1]), from[2] + tau * (to[2] - from[2])};
}

double StraightSegment::time_at(double tau) const {
  if (tau == 0.0) return t0;  // also when v0 = 0 (0/0 below)
  const double v_here = std::sqrt(v0 * v0 + tau * (v1 * v1 - v0 * v0));
  return t0 + dt * tau * (v0 + v1) / (v0 + v_here);
}

ObstacleTrack::ObstacleTrack(const Obstacle& o) : c0_(o.center), vel_{0, 0, 0}, moving_(o.moving) {
  if (moving_) {
    // As obstacle_center: speed * cos(heading) * cos(path_angle) * t, left to right.
    const double cg = std::cos(o.path_angle);
    vel_ = {o.speed * std::cos(o.heading) * cg, o.speed * std::sin(o.heading) * cg, o.speed * std::sin(o.path_angle)};
  }
}

Box segment_box(const StraightSegment& s) {
  Box b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = std::min(s.from[k], s.to[k]);
    b.hi[k] = std::max(s.from[k], s.to[k]);
  }
  return b;
}

bool screen_far(const Obstacle& o, const Box& positions, double ta, double tb, double level) {
  // The centre moves on a straight line, so over [ta, tb] each coordinate
  // stays between its values at the two ends.
  const Vec3 ca = obstacle_center(o, ta), cb = obstacle_center(o, tb);
  for (int k = 0; k < 3; ++k) {
    const double c_lo = std::min(ca[k], cb[k]), c_hi = std::max(ca[k], cb[k]);
    // Offsets p_k - c_k(t) lie in [lo, hi].
    const double lo = positions.lo[k] - c_hi, hi = positions.hi[k] - c_lo;
    // S <= e^level needs |offset_k / a_k|^{p_k} <= e^level, |offset_k| <= r.
    const double r = o.semi_axes[k] * std::exp(level / o.exponents[k]);
    // Rounding of the offsets (coordinates up to ~1e6) and of r: inflate.
    const double scale = 1.0 + std::max({std::fabs(positions.lo[k]), std::fabs(positions.hi[k]),
                                         std::fabs(c_lo), std::fabs(c_hi)});
    const double r_safe = r * (1.0 + 1e-9) + 1e-9 * scale;
    // NaN compares false: no skip.
    if (lo > r_safe || hi < -r_safe) return true;
  }
  return false;
}

IntervalMinimum minimise_on_interval(const std::function<double(double)>& g, double a, double b,
                                     int samples) {
  samples = std::max(samples, 2);
  std::vector<double> u(samples + 1), v(samples + 1);
  IntervalMinimum best;
  best.value = std::numeric_limits<double>::infinity();
  best.at = a;
  bool nan = false;
  for (int k = 0; k <= samples; ++k) {
    u[k] = k == samples ? b : a + (b - a) * k / samples;
    v[k] = g(u[k]);
    if (std::isnan(v[k])) nan = true;
    if (v[k] < best.value) { best.value = v[k]; best.at = u[k]; }
  }
  best.evaluations = samples + 1;
  if (nan) {
    best.value = std::numeric_limits<double>::quiet_NaN();
    return best;
  }
  if (best.value == -std::numeric_limits<double>::infinity()) return best;  // at a centre
  // Discrete local minima, the smallest four.
  std::vector<int> basins;
  for (int k = 0; k <= samples; ++k)
    if ((k == 0 || v[k] <= v[k - 1]) && (k == samples || v[k] <= v[k + 1])) basins.push_back(k);
  std::sort(basins.begin(), basins.end(), [&](int x, int y) { return v[x] < v[y]; });
  if (basins.size() > 4) basins.resize(4);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);  // 0.618...
  const double width = 1e-10 * (b - a);
  for (int k : basins) {
    double lo = u[std::max(k - 1, 0)], hi = u[std::min(k + 1, samples)];
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double f1 = g(x1), f2 = g(x2);
    best.evaluations += 2;
    for (int iter = 0; iter < 200 && hi - lo > width; ++iter) {
      if (std::isnan(f1) || std::isnan(f2)) {
        best.value = std::numeric_limits<double>::quiet_NaN();
        return best;
      }
      if (f1 < best.value) { best.value = f1; best.at = x1; }
      if (f2 < best.value) { best.value = f2; best.at = x2; }
      if (f1 <= f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - phi * (hi - lo);
        f1 = g(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + phi * (hi - lo);
        f2 = g(x2);
      }
      ++best.evaluations;
    }
    if (std::isnan(f1) || std::isnan(f2)) {
      best.value = std::numeric_limits<double>::quiet_NaN();
      return best;
    }
    if (f1 < best.value) { best.value = f1; best.at = x1; }
    if (f2 < best.value) { best.value = f2; best.at = x2; }
  }
  return best;
}

SegmentMinimum segment_minimum(const StraightSegment& s, const Obstacle& o, int samples) {
  const ObstacleTrack track(o);
  const auto h = [&](double tau) { return obstacle_log_distance(o, track.at(s.time_at(tau)), s.point_at(tau)); };
  const IntervalMinimum m = minimise_on_interval(h, 0.0, 1.0, samples);
  SegmentMinimum out;
  out.h = m.value;
  out.tau = m.at;
  out.t = s.time_at(m.at);
  out.position = s.point_at(m.at);
  return out;
}

}  // namespace trajgen
