// The paper's Monte Carlo scenarios (problem.md Sec. 5). The order of the
// draws is part of the contract (docs/spec.md): changing it changes every
// seeded experiment.
#include <fmt/format.h>

#include "spec/random_stream.hpp"
#include "spec/scenario.hpp"

namespace trajgen {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;

Obstacle draw_obstacle(RandomStream& rng, bool moving) {
  Obstacle o;
  o.center = {rng.uniform(30, 80), rng.uniform(-40, 40), rng.uniform(0, 30)};
  o.semi_axes = {rng.uniform(5, 15), rng.uniform(5, 15), rng.uniform(5, 15)};
  o.exponents = {rng.uniform(2, 10), rng.uniform(2, 10), rng.uniform(2, 10)};
  if (moving) {
    o.moving = true;
    o.speed = rng.uniform(1, 5);
    o.heading = rng.uniform(-kPi, kPi);
    o.path_angle = rng.uniform(-kHalfPi, kHalfPi);
  }
  return o;
}

Scenario draw_scenario(RandomStream& rng) {
  Scenario s = paper_endpoints();
  const int stationary = rng.uniform_int(4, 10);
  const int moving = rng.uniform_int(4, 10);
  for (int k = 0; k < stationary; ++k) s.obstacles.push_back(draw_obstacle(rng, false));
  for (int k = 0; k < moving; ++k) s.obstacles.push_back(draw_obstacle(rng, true));
  return s;
}

}  // namespace

Scenario paper_endpoints() {
  Scenario s;
  s.x0 = 0, s.y0 = 0, s.z0 = 10, s.v0 = 8, s.gamma0 = 0, s.psi0 = 0;
  s.xg = 100, s.yg = 0, s.zg = 10;
  s.y_ref = 0, s.z_ref = 10;
  return s;
}

Scenario random_scenario(unsigned long long seed) {
  RandomStream rng(seed);
  return draw_scenario(rng);
}

Scenario random_scenario_valid(unsigned long long seed, const Spec& spec) {
  validate_scenario(paper_endpoints(), &spec);  // a spec that refuses the fixed parts never will accept
  if (spec.obstacle_capacity < 8)
    throw InputError(fmt::format("obstacle_capacity: random scenarios have 8 to 20 obstacles; spec \"{}\" has room for {}",
                                 spec.name, spec.obstacle_capacity));
  RandomStream rng(seed);
  constexpr int kMaxDraws = 10000;
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    Scenario s = draw_scenario(rng);
    if (s.obstacles.size() > static_cast<std::size_t>(spec.obstacle_capacity)) continue;
    if (first_obstacle_blocking_endpoints(s, spec.clearance, spec.standoff) >= 0) continue;
    return s;
  }
  throw InputError(fmt::format("clearance: no random scenario with a clear start and goal in {} draws from seed {}",
                               kMaxDraws, seed));
}

}  // namespace trajgen
