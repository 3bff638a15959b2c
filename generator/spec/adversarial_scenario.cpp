// Adversarial scenarios for `trajgen bench --adversarial` (docs/verification.md):
// valid inputs at the edges of the rules of docs/spec.md, drawn to provoke a
// false "feasible": extreme magnitudes (semi-axes 1e-3 ... 1e6 m, centres at
// +-1e6 m, speeds up to 1e3 m/s, exponents 2 or 100), corridors covered by
// large high-exponent obstacles, walls that make the problem infeasible, fast
// crossings, ends at the corners of the state bounds and obstacles that
// graze the start or the goal. Every draw passes validate_scenario against
// the spec; the families rotate with the seed, each reproducible on every
// platform (RandomStream). Distances, sizes, speeds and times near the
// corridor are stated in the paper's frame and placed in the spec's state
// bounds (spec/scenario_frame.hpp); the rules' own limits are not scaled.
#include <cmath>
#include <fmt/format.h>

#include "spec/random_stream.hpp"
#include "spec/scenario.hpp"
#include "spec/scenario_frame.hpp"

namespace trajgen {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;

// Log-uniform in [lo, hi] (both > 0): every magnitude equally likely.
double log_uniform(RandomStream& rng, double lo, double hi) {
  return std::exp(rng.uniform(std::log(lo), std::log(hi)));
}

// One of the given values, equally likely.
template <std::size_t K>
double pick(RandomStream& rng, const double (&values)[K]) {
  return values[rng.uniform_int(0, static_cast<int>(K) - 1)];
}

void make_moving(Obstacle& o, double speed, RandomStream& rng) {
  o.moving = true;
  o.speed = speed;
  const double headings[] = {-kPi, kPi, 0.0, kHalfPi, -kHalfPi};
  const double angles[] = {-kHalfPi, kHalfPi, 0.0};
  o.heading = rng.unit() < 0.5 ? pick(rng, headings) : rng.uniform(-kPi, kPi);
  o.path_angle = rng.unit() < 0.5 ? pick(rng, angles) : rng.uniform(-kHalfPi, kHalfPi);
}

// A point of the corridor between start and goal, with some spread (paper metres).
std::array<double, 3> near_line(const Scenario& s, RandomStream& rng, const ScenarioFrame& fr, double spread) {
  const double f = rng.uniform(0.1, 0.9);
  return {s.x0 + f * (s.xg - s.x0) + rng.uniform(fr.length(0, -spread), fr.length(0, spread)),
          s.y0 + f * (s.yg - s.y0) + rng.uniform(fr.length(1, -spread), fr.length(1, spread)),
          s.z0 + f * (s.zg - s.z0) + rng.uniform(fr.length(2, -spread), fr.length(2, spread))};
}

// Paper metres along each axis, lo to hi, in the frame.
std::array<double, 3> semi_axes(RandomStream& rng, const ScenarioFrame& f, double lo, double hi) {
  return {rng.uniform(f.length(0, lo), f.length(0, hi)), rng.uniform(f.length(1, lo), f.length(1, hi)),
          rng.uniform(f.length(2, lo), f.length(2, hi))};
}

// A paper speed in the frame, within the rules.
double speed(const ScenarioFrame& f, double paper) { return std::fmin(f.speed(paper), kMaxObstacleSpeed); }

void extreme_magnitudes(Scenario& s, RandomStream& rng, const ScenarioFrame& f, int capacity) {
  const int n = rng.uniform_int(1, capacity);
  for (int k = 0; k < n; ++k) {
    Obstacle o;
    for (std::size_t a = 0; a < 3; ++a) {
      const double semi[] = {kMinSemiAxis, kMaxSemiAxis, 1.0};
      o.semi_axes[a] = rng.unit() < 0.4 ? pick(rng, semi) : log_uniform(rng, kMinSemiAxis, kMaxSemiAxis);
      const double exps[] = {2.0, kMaxObstacleExponent};
      o.exponents[a] = rng.unit() < 0.6 ? pick(rng, exps) : rng.uniform(2.0, kMaxObstacleExponent);
    }
    o.center = near_line(s, rng, f, 60.0);
    for (std::size_t a = 0; a < 3; ++a)
      if (rng.unit() < 0.25) o.center[a] = rng.unit() < 0.5 ? kMaxObstacleCenter : -kMaxObstacleCenter;
    if (rng.unit() < 0.5) {
      const double speeds[] = {kMaxObstacleSpeed, 0.0, 1e-3};
      make_moving(o, rng.unit() < 0.5 ? pick(rng, speeds) : log_uniform(rng, 1e-3, kMaxObstacleSpeed), rng);
    }
    s.obstacles.push_back(o);
  }
}

void covered_corridor(Scenario& s, RandomStream& rng, const ScenarioFrame& f, int capacity) {
  const int n = rng.uniform_int(capacity / 2 > 0 ? capacity / 2 : 1, capacity);
  for (int k = 0; k < n; ++k) {
    Obstacle o;
    o.center = near_line(s, rng, f, 25.0);
    for (int a = 0; a < 3; ++a) {
      o.semi_axes[a] = rng.uniform(f.length(a, 8.0), f.length(a, 40.0));
      o.exponents[a] = rng.unit() < 0.3 ? kMaxObstacleExponent : rng.uniform(4.0, 30.0);
    }
    if (rng.unit() < 0.4) make_moving(o, rng.uniform(speed(f, 0.5), speed(f, 10.0)), rng);
    s.obstacles.push_back(o);
  }
}

// Walls across the whole corridor: no feasible trajectory exists, so any
// "feasible" claim is false by construction.
void walls(Scenario& s, RandomStream& rng, const ScenarioFrame& f, int capacity) {
  const int n = rng.uniform_int(1, capacity < 3 ? capacity : 3);
  for (int k = 0; k < n; ++k) {
    Obstacle o;
    o.center = {s.x0 + rng.uniform(0.2, 0.8) * (s.xg - s.x0), rng.uniform(f.position(1, -5), f.position(1, 5)),
                rng.uniform(f.position(2, 0), f.position(2, 20))};
    o.semi_axes = {rng.uniform(f.length(0, 0.5), f.length(0, 5.0)),
                   rng.uniform(std::fmin(f.length(1, 300.0), kMaxSemiAxis), kMaxSemiAxis),
                   rng.uniform(std::fmin(f.length(2, 300.0), kMaxSemiAxis), kMaxSemiAxis)};
    o.exponents = {2.0, rng.uniform(10.0, kMaxObstacleExponent), rng.uniform(10.0, kMaxObstacleExponent)};
    s.obstacles.push_back(o);
  }
}

void fast_crossings(Scenario& s, RandomStream& rng, const ScenarioFrame& f, int capacity) {
  const int n = rng.uniform_int(1, capacity);
  for (int k = 0; k < n; ++k) {
    Obstacle o;
    const double obstacle_speed = log_uniform(rng, speed(f, 5.0), kMaxObstacleSpeed);
    const double cross_time = rng.uniform(f.time(1.0), f.time(12.0));  // when it crosses the line
    const double heading = rng.uniform(-kPi, kPi);
    const std::array<double, 3> meet = near_line(s, rng, f, 3.0);
    o.semi_axes = semi_axes(rng, f, 2, 20);
    o.exponents = {rng.uniform(2, 12), rng.uniform(2, 12), rng.uniform(2, 12)};
    o.moving = true;
    o.speed = obstacle_speed;
    o.heading = heading;
    o.path_angle = rng.uniform(-0.3, 0.3);
    const auto v = o.velocity();
    for (std::size_t a = 0; a < 3; ++a) {
      const double c = meet[a] - v[a] * cross_time;
      o.center[a] = std::fmin(std::fmax(c, -kMaxObstacleCenter), kMaxObstacleCenter);
    }
    s.obstacles.push_back(o);
  }
}

void extreme_ends(Scenario& s, RandomStream& rng, const Spec& spec, const ScenarioFrame& f, int capacity) {
  const StateBounds& b = spec.state_bounds;
  auto edge = [&](const Interval& i) { return rng.unit() < 0.5 ? i.lo : i.hi; };
  s.x0 = b.x.lo, s.y0 = edge(b.y), s.z0 = edge(b.z);
  s.v0 = edge(b.v), s.gamma0 = edge(b.gamma), s.psi0 = edge(b.psi);
  s.xg = b.x.hi, s.yg = edge(b.y), s.zg = edge(b.z);
  s.y_ref = rng.uniform(-kMaxReference, kMaxReference) * (rng.unit() < 0.2 ? 1.0 : 1e-4);
  s.z_ref = rng.uniform(-kMaxReference, kMaxReference) * (rng.unit() < 0.2 ? 1.0 : 1e-4);
  covered_corridor(s, rng, f, capacity < 6 ? capacity : 6);  // 3-6 obstacles
}

// Obstacles (equal exponents, so scaling the axes scales S by a power) sized
// so that the start or the goal sits just outside the clearance, h in
// [eps_s, eps_s + 1e-3].
void grazing_ends(Scenario& s, RandomStream& rng, const Spec& spec, const ScenarioFrame& f, int capacity) {
  const int n = rng.uniform_int(1, capacity < 4 ? capacity : 4);
  for (int k = 0; k < n; ++k) {
    Obstacle o;
    const bool at_start = rng.unit() < 0.5;
    const std::array<double, 3> end = at_start ? std::array<double, 3>{s.x0, s.y0, s.z0}
                                               : std::array<double, 3>{s.xg, s.yg, s.zg};
    const double dir = at_start ? 1.0 : -1.0;
    o.center = {end[0] + dir * rng.uniform(f.length(0, 5), f.length(0, 20)),
                end[1] + rng.uniform(f.length(1, -10), f.length(1, 10)),
                end[2] + rng.uniform(f.length(2, -5), f.length(2, 5))};
    const double p = rng.unit() < 0.5 ? rng.uniform(2, 10) : kMaxObstacleExponent;
    o.exponents = {p, p, p};
    o.semi_axes = semi_axes(rng, f, 3, 10);
    const double target = spec.clearance + rng.uniform(1e-9, 1e-3);
    const double scale = std::exp((obstacle_clearance(o, end, 0.0) - target) / p);
    for (auto& a : o.semi_axes) a = std::fmin(std::fmax(a * scale, kMinSemiAxis), kMaxSemiAxis);
    s.obstacles.push_back(o);
  }
  if (capacity > n) covered_corridor(s, rng, f, capacity - n < 4 ? capacity - n : 4);  // 2-4 more
}

Scenario draw(RandomStream& rng, const Spec& spec, const ScenarioFrame& f, int family) {
  Scenario s = f.endpoints();
  const int capacity = spec.obstacle_capacity;
  switch (family) {
    case 0: extreme_magnitudes(s, rng, f, capacity); break;
    case 1: covered_corridor(s, rng, f, capacity); break;
    case 2: walls(s, rng, f, capacity); break;
    case 3: fast_crossings(s, rng, f, capacity); break;
    case 4: extreme_ends(s, rng, spec, f, capacity); break;
    default: grazing_ends(s, rng, spec, f, capacity); break;
  }
  return s;
}

}  // namespace

const char* adversarial_family(unsigned long long seed) {
  static const char* const names[kAdversarialFamilies] = {"extreme_magnitudes", "covered_corridor", "walls",
                                                          "fast_crossings",     "extreme_ends",     "grazing_ends"};
  return names[seed % kAdversarialFamilies];
}

Scenario adversarial_scenario_valid(unsigned long long seed, const Spec& spec) {
  if (spec.obstacle_capacity < 1)
    throw InputError(fmt::format("obstacle_capacity: adversarial scenarios need at least one obstacle slot; spec \"{}\" has none",
                                 spec.name));
  const int family = static_cast<int>(seed % kAdversarialFamilies);
  const ScenarioFrame frame(spec.state_bounds);
  RandomStream rng(seed);
  constexpr int kMaxDraws = 10000;
  for (int d = 0; d < kMaxDraws; ++d) {
    Scenario s = draw(rng, spec, frame, family);
    try {
      validate_scenario(s, &spec);
      return s;
    } catch (const InputError&) {
      // an end inside an obstacle, or a value just past a limit: draw again
    }
  }
  throw InputError(fmt::format("no valid adversarial scenario ({}) in {} draws from seed {}", adversarial_family(seed),
                               kMaxDraws, seed));
}

}  // namespace trajgen
