// The hard scenario generator (hard_scenario.hpp). The order of the draws is
// part of the contract: changing it changes the committed reference answers
// (bench/results/hard_reference.json).
#include "spec/hard_scenario.hpp"

#include <cmath>
#include <fmt/format.h>

#include "spec/random_stream.hpp"
#include "spec/scenario_frame.hpp"

namespace trajgen {
namespace {

constexpr double kPi = 3.141592653589793;
using L = HardScenarioLimits;

// An obstacle, its shape drawn from the hard ranges: semi-axes log-uniform
// (median 8.7 m in the paper's frame: uniform ones filled the corridor so
// that no start found a way through 20 of 20 scenarios), exponents uniform.
Obstacle draw_shape(RandomStream& rng, const ScenarioFrame& f) {
  Obstacle o;
  for (int a = 0; a < 3; ++a)
    o.semi_axes[a] =
        std::exp(rng.uniform(std::log(f.length(a, L::kMinSemiAxis)), std::log(f.length(a, L::kMaxSemiAxis))));
  for (std::size_t a = 0; a < 3; ++a) o.exponents[a] = rng.uniform(L::kMinExponent, L::kMaxExponent);
  return o;
}

std::array<double, 3> on_line(const Scenario& s, double f) {
  return {s.x0 + f * (s.xg - s.x0), s.y0 + f * (s.yg - s.y0), s.z0 + f * (s.zg - s.z0)};
}

// Does o keep the start (at t = 0) and, if stationary, the goal clear?
bool ends_clear(const Scenario& s, const Obstacle& o, const Spec& spec) {
  Scenario one = s;
  one.obstacles = {o};
  return first_obstacle_blocking_endpoints(one, spec.clearance, spec.standoff) < 0;
}

// A stationary obstacle in the corridor around the line.
Obstacle stationary(const Scenario& s, RandomStream& rng, const ScenarioFrame& f) {
  Obstacle o = draw_shape(rng, f);
  const auto c = on_line(s, rng.uniform(0.1, 0.9));
  o.center = {c[0], c[1] + rng.uniform(f.length(1, -35), f.length(1, 35)),
              c[2] + rng.uniform(f.length(2, -15), f.length(2, 25))};
  return o;
}

// A moving obstacle whose centre is on the line at fraction f at time t_c,
// t_c near when a vehicle within the spec's speed bounds gets there.
Obstacle crossing(const Scenario& s, RandomStream& rng, const ScenarioFrame& fr) {
  Obstacle o = draw_shape(rng, fr);
  const double f = rng.uniform(L::kMinCrossFraction, L::kMaxCrossFraction);
  const double length = std::sqrt((s.xg - s.x0) * (s.xg - s.x0) + (s.yg - s.y0) * (s.yg - s.y0) +
                                  (s.zg - s.z0) * (s.zg - s.z0));
  const double arrival = f * length / rng.uniform(fr.v_lo(), fr.v_hi());
  const double tc = std::fmin(std::fmax(arrival + rng.uniform(fr.time(-1.0), fr.time(1.0)), fr.time(L::kMinCrossTime)),
                              fr.time(L::kMaxCrossTime));
  o.moving = true;
  o.speed = rng.uniform(fr.speed(1.0), fr.speed(5.0));
  // Mostly across the line (heading within 60 deg of +-y), gently up or down.
  o.heading = (rng.unit() < 0.5 ? 0.5 : -0.5) * kPi + rng.uniform(-kPi / 3, kPi / 3);
  o.path_angle = rng.uniform(-0.3, 0.3);
  const auto at = on_line(s, f);
  const auto v = o.velocity();
  for (std::size_t a = 0; a < 3; ++a) o.center[a] = at[a] - v[a] * tc;
  return o;
}

// A stationary obstacle whose centre is within kNearDistance of the start
// or the goal; pushed away along its direction from that end until clear.
Obstacle near_end(const Scenario& s, RandomStream& rng, const Spec& spec, const ScenarioFrame& f) {
  Obstacle o = draw_shape(rng, f);
  const bool at_start = rng.unit() < 0.5;
  const std::array<double, 3> end = at_start ? std::array<double, 3>{s.x0, s.y0, s.z0}
                                             : std::array<double, 3>{s.xg, s.yg, s.zg};
  const double heading = rng.uniform(-kPi, kPi), elevation = rng.uniform(-0.6, 0.6);
  const std::array<double, 3> dir = {std::cos(heading) * std::cos(elevation),
                                     std::sin(heading) * std::cos(elevation), std::sin(elevation)};
  // Shrink the body until some distance below kNearDistance keeps the end
  // clear (distances in the paper's frame, stretched per axis).
  for (int shrink = 0; shrink < 40; ++shrink) {
    for (double d = 2.0; d <= L::kNearDistance - 1.0; d += 0.5) {
      for (int a = 0; a < 3; ++a) o.center[a] = end[a] + f.length(a, d * dir[a]);
      if (ends_clear(s, o, spec)) return o;
    }
    for (int a = 0; a < 3; ++a) o.semi_axes[a] = std::fmax(f.length(a, L::kMinSemiAxis), 0.85 * o.semi_axes[a]);
  }
  return o;  // not clear: the caller redraws
}

}  // namespace

bool line_crossing(const Scenario& s, const Obstacle& o, double& time, double& fraction) {
  if (!o.moving || o.speed == 0.0) return false;
  const std::array<double, 3> p0 = {s.x0, s.y0, s.z0};
  const std::array<double, 3> d = {s.xg - s.x0, s.yg - s.y0, s.zg - s.z0};
  const auto v = o.velocity();
  // min over (t, f) of |c + v t - p0 - f d|^2: a 2x2 linear system.
  std::array<double, 3> w;
  for (std::size_t a = 0; a < 3; ++a) w[a] = o.center[a] - p0[a];
  auto dot = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  const double vv = dot(v, v), dd = dot(d, d), vd = dot(v, d), wv = dot(w, v), wd = dot(w, d);
  const double det = vv * dd - vd * vd;
  if (!(std::fabs(det) > 1e-12 * vv * dd)) return false;  // parallel to the line
  time = (-wv * dd + wd * vd) / det;
  fraction = (wd + time * vd) / dd;
  double miss = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    const double r = w[a] + v[a] * time - fraction * d[a];
    miss += r * r;
  }
  return std::sqrt(miss) <= 1e-6;
}

Scenario hard_scenario_valid(unsigned long long seed, const Spec& spec) {
  const ScenarioFrame frame(spec.state_bounds);
  const Scenario ends = frame.endpoints();
  validate_scenario(ends, &spec);  // within the bounds by construction; checked all the same
  if (spec.obstacle_capacity < L::kMaxObstacles)
    throw InputError(fmt::format("obstacle_capacity: hard scenarios have up to {} obstacles; spec \"{}\" has room "
                                 "for {}", L::kMaxObstacles, spec.name, spec.obstacle_capacity));
  RandomStream rng(seed);
  Scenario s = ends;
  const int total = rng.uniform_int(L::kMinObstacles, L::kMaxObstacles);
  const int moving = rng.uniform_int(L::kMinMoving, L::kMaxMoving);
  const int near = rng.uniform_int(L::kMinNearEnds, L::kMaxNearEnds);
  constexpr int kMaxDraws = 1000;  // per obstacle
  auto add = [&](auto&& draw) {
    for (int k = 0; k < kMaxDraws; ++k) {
      const Obstacle o = draw();
      if (ends_clear(s, o, spec)) {
        s.obstacles.push_back(o);
        return;
      }
    }
    throw InputError(fmt::format("clearance: no hard obstacle clear of the start and goal in {} draws (seed {})",
                                 kMaxDraws, seed));
  };
  for (int k = 0; k < near; ++k) add([&] { return near_end(s, rng, spec, frame); });
  for (int k = 0; k < moving; ++k) add([&] { return crossing(s, rng, frame); });
  for (int k = near + moving; k < total; ++k) add([&] { return stationary(s, rng, frame); });
  validate_scenario(s, &spec);
  return s;
}

}  // namespace trajgen
