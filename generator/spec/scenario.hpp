// A scenario (docs formats.md, "Scenario"): start, goal, reference line and
// obstacles. Parsed and validated against a Spec by load_scenario().
#pragma once
#include <array>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "spec/spec.hpp"

namespace trajgen {

struct Obstacle {
  std::array<double, 3> center{};     // at t = 0
  std::array<double, 3> semi_axes{};  // a, b, c > 0
  std::array<double, 3> exponents{};  // each >= 2
  bool moving = false;
  double speed = 0.0, heading = 0.0, path_angle = 0.0;  // when moving
  // Velocity vector v_o (cos psi cos gamma, sin psi cos gamma, sin gamma).
  std::array<double, 3> velocity() const;
  std::array<double, 3> center_at(double t) const;
};

struct Scenario {
  double x0 = 0, y0 = 0, z0 = 10, v0 = 8, gamma0 = 0, psi0 = 0;  // start state
  double xg = 100, yg = 0, zg = 10;                               // goal point
  double y_ref = 0, z_ref = 10;                                   // reference line
  std::vector<Obstacle> obstacles;
};

// Parse and validate (field names exactly as formats.md; unknown fields,
// NaN/Inf, wrong types, out-of-range values are refused). With a spec, also
// refuses more obstacles than its capacity, a start or goal outside the state
// bounds, a start within any obstacle's clearance at t = 0 and a goal within
// a stationary obstacle's clearance (docs/spec.md). Throws InputError;
// load_scenario prefixes the message with the file path.
Scenario parse_scenario(const nlohmann::json& j, const Spec* spec = nullptr);
Scenario load_scenario(const std::string& path, const Spec* spec = nullptr);
nlohmann::json scenario_to_json(const Scenario& s);

// The range checks of parse_scenario on a struct built in C++ (refuses
// NaN/Inf too), with the same spec-dependent checks. Throws InputError.
void validate_scenario(const Scenario& s, const Spec* spec = nullptr);

// Superellipsoid level S_j(P, t) of Eq. 2 (S <= 1 inside) and h_j = ln S.
double superellipsoid_level(const Obstacle& o, const std::array<double, 3>& point, double t);
double obstacle_clearance(const Obstacle& o, const std::array<double, 3>& point, double t);

// The clearance level obstacle o asks for: max(clearance, m) where m turns
// the metric standoff (metres from the body) into h, so h >= the level keeps
// every point at least `standoff` from the body: p ln(1 + d / a_min) for
// equal exponents, ln 2 + p_max ln(1 + d / a_min) otherwise; `clearance`
// itself when standoff is 0 (docs/scp_subproblem.md, "Standoff"). The C
// runtime computes the same (tg_clearance_level).
double clearance_level(const Obstacle& o, double clearance, double standoff);

// Index of the first obstacle whose clearance region (h < its level)
// holds the start at t = 0, or, for stationary obstacles only, the goal;
// -1 if none. Moving obstacles are not checked at the goal: the arrival
// time is only known after the solve (and Eq. 21 does not apply to P_{N+1}).
int first_obstacle_blocking_endpoints(const Scenario& s, double clearance, double standoff);

// Limits of the scenario validator (docs/spec.md).
// The C runtime refuses the same (runtime/tg_scp.c, TG_MIN_SEMI_AXIS ...).
constexpr double kMaxObstacleExponent = 100.0;
constexpr double kMinSemiAxis = 1e-3;         // m
constexpr double kMaxSemiAxis = 1e6;          // m
constexpr double kMaxObstacleCenter = 1e6;    // m, each coordinate
constexpr double kMaxObstacleSpeed = 1e3;     // m/s
constexpr double kMaxReference = 1e6;         // m, y_d and z_d
constexpr std::size_t kMaxScenarioObstacles = 1000;  // without a spec

// The paper's Monte Carlo draw (problem.md Sec. 5), deterministic in seed
// on every platform (own generator, no std:: distributions), in the paper's
// own state bounds. The draw may put the start or goal inside an obstacle;
// see random_scenario_valid.
Scenario random_scenario(unsigned long long seed);

// The first draw of seed's stream that is a valid scenario for spec (start
// and goal clear, obstacle count within capacity, every value within the
// input rules), the paper's geometry placed in the spec's state bounds
// (spec/scenario_frame.hpp): for the paper's bounds random_scenario(seed) is
// the first draw of that stream, so the two agree whenever that one is
// valid. Throws InputError if the spec has room for fewer than 8 obstacles
// or no valid draw comes within 10000 tries.
Scenario random_scenario_valid(unsigned long long seed, const Spec& spec);

// The paper's fixed parts (problem.md Sec. 5), no obstacles: start
// (0, 0, 10) at 8 m/s level along +x, goal (100, 0, 10), reference y = 0,
// z = 10 (ScenarioFrame().endpoints(); a spec's own: ScenarioFrame(bounds)).
Scenario paper_endpoints();

// Adversarial draws (generator/spec/adversarial_scenario.cpp): valid for
// the spec but at the edges of every rule, placed in the spec's state bounds
// like random_scenario_valid; the family is seed % 6.
constexpr int kAdversarialFamilies = 6;
Scenario adversarial_scenario_valid(unsigned long long seed, const Spec& spec);
const char* adversarial_family(unsigned long long seed);

}  // namespace trajgen
