// The paper's Monte Carlo scenarios (problem.md Sec. 5), placed in a spec's
// state bounds (spec/scenario_frame.hpp; the paper's own for its bounds).
// The order of the draws is part of the contract (docs/spec.md): changing it
// changes every seeded experiment.
#include <fmt/format.h>

#include "spec/random_stream.hpp"
#include "spec/scenario.hpp"
#include "spec/scenario_frame.hpp"

namespace trajgen {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;

// The paper's ranges (problem.md Sec. 5), placed in the frame.
Obstacle draw_obstacle(RandomStream& rng, const ScenarioFrame& f, bool moving) {
  Obstacle o;
  o.center = {rng.uniform(f.position(0, 30), f.position(0, 80)), rng.uniform(f.position(1, -40), f.position(1, 40)),
              rng.uniform(f.position(2, 0), f.position(2, 30))};
  o.semi_axes = {rng.uniform(f.length(0, 5), f.length(0, 15)), rng.uniform(f.length(1, 5), f.length(1, 15)),
                 rng.uniform(f.length(2, 5), f.length(2, 15))};
  o.exponents = {rng.uniform(2, 10), rng.uniform(2, 10), rng.uniform(2, 10)};
  if (moving) {
    o.moving = true;
    o.speed = rng.uniform(f.speed(1), f.speed(5));
    o.heading = rng.uniform(-kPi, kPi);
    o.path_angle = rng.uniform(-kHalfPi, kHalfPi);
  }
  return o;
}

Scenario draw_scenario(RandomStream& rng, const ScenarioFrame& f) {
  Scenario s = f.endpoints();
  const int stationary = rng.uniform_int(4, 10);
  const int moving = rng.uniform_int(4, 10);
  for (int k = 0; k < stationary; ++k) s.obstacles.push_back(draw_obstacle(rng, f, false));
  for (int k = 0; k < moving; ++k) s.obstacles.push_back(draw_obstacle(rng, f, true));
  return s;
}

}  // namespace

Scenario paper_endpoints() { return ScenarioFrame().endpoints(); }

Scenario random_scenario(unsigned long long seed) {
  RandomStream rng(seed);
  return draw_scenario(rng, ScenarioFrame());
}

Scenario random_scenario_valid(unsigned long long seed, const Spec& spec) {
  const ScenarioFrame frame(spec.state_bounds);
  validate_scenario(frame.endpoints(), &spec);  // within the bounds by construction; checked all the same
  if (spec.obstacle_capacity < 8)
    throw InputError(fmt::format("obstacle_capacity: random scenarios have 8 to 20 obstacles; spec \"{}\" has room for {}",
                                 spec.name, spec.obstacle_capacity));
  RandomStream rng(seed);
  constexpr int kMaxDraws = 10000;
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    Scenario s = draw_scenario(rng, frame);
    if (s.obstacles.size() > static_cast<std::size_t>(spec.obstacle_capacity)) continue;
    if (first_obstacle_blocking_endpoints(s, spec.clearance, spec.standoff) >= 0) continue;
    try {
      validate_scenario(s, &spec);  // e.g. a frame so small that a semi-axis falls below kMinSemiAxis
    } catch (const InputError&) {
      continue;
    }
    return s;
  }
  throw InputError(fmt::format("clearance: no valid random scenario (a clear start and goal, every value within "
                               "the input rules) in {} draws from seed {}", kMaxDraws, seed));
}

}  // namespace trajgen
