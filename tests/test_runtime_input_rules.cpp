// One set of input rules in the host and in C (docs/spec.md): every rule of
// the scenario validator is fed, just inside and just outside its limit, to
// both validate_scenario(s, &spec) and the runtime's tg_check_input, and
// both must agree with each other and with what the rule says.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "test_runtime_support.hpp"
extern "C" {
#include "tg_qp.h"
}

using namespace trajgen;

namespace {

const Spec& paper_spec() {
  static const Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  return spec;
}

// Start, goal and two obstacles well clear of both ends.
Scenario base() {
  Scenario s;
  s.x0 = 0; s.y0 = 0; s.z0 = 10; s.v0 = 9; s.gamma0 = 0; s.psi0 = 0;
  s.xg = 100; s.yg = 0; s.zg = 10;
  s.y_ref = 0; s.z_ref = 10;
  Obstacle a;
  a.center = {50, 8, 10};
  a.semi_axes = {6, 6, 6};
  a.exponents = {2, 2, 2};
  Obstacle b = a;
  b.center = {30, -20, 10};
  b.moving = true;
  b.speed = 2; b.heading = 1.2; b.path_angle = 0.1;
  s.obstacles = {a, b};
  return s;
}

struct Rule {
  std::string what;
  std::function<void(Scenario&)> change;
  bool valid;
};

std::vector<Rule> rules() {
  const double nan = std::nan(""), inf = INFINITY, pi = 3.141592653589793;
  std::vector<Rule> r;
  auto add = [&](std::string what, std::function<void(Scenario&)> f, bool valid) {
    r.push_back({std::move(what), std::move(f), valid});
  };
  add("base scenario", [](Scenario&) {}, true);
  // semi-axes in [1e-3, 1e6]
  add("semi-axis 1e-3", [](Scenario& s) { s.obstacles[0].semi_axes[1] = 1e-3; }, true);
  add("semi-axis 0.99e-3", [](Scenario& s) { s.obstacles[0].semi_axes[1] = 0.99e-3; }, false);
  add("semi-axis 1e-308", [](Scenario& s) { s.obstacles[0].semi_axes[0] = 1e-308; }, false);
  add("semi-axis 0", [](Scenario& s) { s.obstacles[0].semi_axes[0] = 0; }, false);
  add("semi-axis -1", [](Scenario& s) { s.obstacles[0].semi_axes[0] = -1; }, false);
  add("semi-axis 1e6 (a bar high above)", [](Scenario& s) {
    s.obstacles[0].center = {50, 0, 45};
    s.obstacles[0].semi_axes = {3, 1e6, 3};
  }, true);
  add("semi-axis 1.01e6", [](Scenario& s) {
    s.obstacles[0].center = {50, 0, 45};
    s.obstacles[0].semi_axes = {3, 1.01e6, 3};
  }, false);
  add("semi-axis NaN", [nan](Scenario& s) { s.obstacles[1].semi_axes[2] = nan; }, false);
  // centre coordinates in [-1e6, 1e6]
  add("centre x 1e6", [](Scenario& s) { s.obstacles[0].center[0] = 1e6; }, true);
  add("centre x -1e6", [](Scenario& s) { s.obstacles[0].center[0] = -1e6; }, true);
  add("centre x 1.0001e6", [](Scenario& s) { s.obstacles[0].center[0] = 1.0001e6; }, false);
  add("centre y -1e308", [](Scenario& s) { s.obstacles[0].center[1] = -1e308; }, false);
  add("centre z inf", [inf](Scenario& s) { s.obstacles[1].center[2] = inf; }, false);
  add("centre NaN", [nan](Scenario& s) { s.obstacles[1].center[0] = nan; }, false);
  // exponents in [2, 100]
  add("exponent 2", [](Scenario& s) { s.obstacles[0].exponents[2] = 2; }, true);
  add("exponent 1.99", [](Scenario& s) { s.obstacles[0].exponents[2] = 1.99; }, false);
  add("exponent 100", [](Scenario& s) { s.obstacles[0].exponents = {100, 100, 100}; }, true);
  add("exponent 100.5", [](Scenario& s) { s.obstacles[0].exponents[0] = 100.5; }, false);
  add("exponent 1e308", [](Scenario& s) { s.obstacles[0].exponents[0] = 1e308; }, false);
  // speed in [0, 1e3]
  add("speed 0", [](Scenario& s) { s.obstacles[1].speed = 0; }, true);
  add("speed 1e3", [](Scenario& s) { s.obstacles[1].speed = 1e3; }, true);
  add("speed 1e3 straight up", [pi](Scenario& s) {
    s.obstacles[1].speed = 1e3;
    s.obstacles[1].path_angle = pi / 2;
  }, true);
  add("speed 1000.01", [](Scenario& s) { s.obstacles[1].speed = 1000.01; }, false);
  add("speed 1e308", [](Scenario& s) { s.obstacles[1].speed = 1e308; }, false);
  add("speed NaN", [nan](Scenario& s) { s.obstacles[1].speed = nan; }, false);
  // reference in [-1e6, 1e6]
  add("reference y 1e6", [](Scenario& s) { s.y_ref = 1e6; }, true);
  add("reference z -1.1e6", [](Scenario& s) { s.z_ref = -1.1e6; }, false);
  add("reference NaN", [nan](Scenario& s) { s.y_ref = nan; }, false);
  // start and goal within the state bounds (spec: x [-1, 110], y [-50, 50],
  // z [0, 50], v [8, 12], gamma +-pi/4, psi +-pi)
  add("start x at x_lo", [](Scenario& s) { s.x0 = -1; }, true);
  add("start x below x_lo", [](Scenario& s) { s.x0 = -1.01; }, false);
  add("start y above y_hi", [](Scenario& s) { s.y0 = 50.5; }, false);
  add("start z below z_lo", [](Scenario& s) { s.z0 = -0.1; }, false);
  add("start v = v_lo", [](Scenario& s) { s.v0 = 8; }, true);
  add("start v = v_hi", [](Scenario& s) { s.v0 = 12; }, true);
  add("start v below v_lo", [](Scenario& s) { s.v0 = 7.99; }, false);
  add("start v above v_hi", [](Scenario& s) { s.v0 = 12.01; }, false);
  add("start v 0", [](Scenario& s) { s.v0 = 0; }, false);
  add("start v NaN", [nan](Scenario& s) { s.v0 = nan; }, false);
  add("start gamma at gamma_hi", [](Scenario& s) { s.gamma0 = 0.7853981633974483; }, true);
  add("start gamma above gamma_hi", [](Scenario& s) { s.gamma0 = 0.79; }, false);
  add("start psi pi", [pi](Scenario& s) { s.psi0 = pi; }, true);
  add("start psi 3.2", [](Scenario& s) { s.psi0 = 3.2; }, false);
  add("start x inf", [inf](Scenario& s) { s.x0 = inf; }, false);
  add("goal x above x_hi", [](Scenario& s) { s.xg = 110.5; }, false);
  add("goal z above z_hi", [](Scenario& s) { s.zg = 51; }, false);
  add("goal NaN", [nan](Scenario& s) { s.yg = nan; }, false);
  add("goal equal to the start", [](Scenario& s) { s.xg = s.x0; s.yg = s.y0; s.zg = s.z0; }, false);
  // ends against the obstacles' clearance
  add("start inside a stationary obstacle", [](Scenario& s) { s.obstacles[0].center = {2, 0, 10}; }, false);
  add("start inside a moving obstacle at t = 0", [](Scenario& s) { s.obstacles[1].center = {0, 3, 10}; }, false);
  add("start deep inside a p = 10 obstacle", [](Scenario& s) {
    s.obstacles[0].center = {0, 0, 10};
    s.obstacles[0].exponents = {10, 10, 10};
  }, false);
  add("goal inside a stationary obstacle", [](Scenario& s) { s.obstacles[0].center = {98, 0, 10}; }, false);
  add("goal inside a moving obstacle's start position", [](Scenario& s) { s.obstacles[1].center = {98, 0, 10}; }, true);
  // capacity
  add("20 obstacles (the capacity)", [](Scenario& s) {
    while (s.obstacles.size() < 20) s.obstacles.push_back(s.obstacles[0]);
  }, true);
  add("21 obstacles", [](Scenario& s) {
    while (s.obstacles.size() < 21) s.obstacles.push_back(s.obstacles[0]);
  }, false);
  return r;
}

bool host_accepts(const Scenario& s, std::string& why) {
  try {
    validate_scenario(s, &paper_spec());
    return true;
  } catch (const InputError& e) {
    why = e.what();
    return false;
  }
}

}  // namespace

TEST_CASE("host validator and C runtime accept and refuse the same scenarios", "[runtime]") {
  int refused = 0;
  for (const Rule& rule : rules()) {
    Scenario s = base();
    rule.change(s);
    std::string why;
    const bool host = host_accepts(s, why);
    rt_test::CScenario c = rt_test::to_c(s);
    const bool runtime = tg_check_input(&c.sc, nullptr) == 0;
    INFO(rule.what << " (host: " << (host ? "accepted" : why) << ")");
    CHECK(host == rule.valid);
    CHECK(runtime == rule.valid);
    refused += !rule.valid;
  }
  CHECK(refused >= 30);
}

TEST_CASE("tg_solve_with applies the same rules as tg_check_input", "[runtime]") {
  std::vector<double> ws(tg_workspace_size() / sizeof(double) + 1);
  for (const Rule& rule : rules()) {
    if (rule.valid) continue;  // a valid one would run a whole solve
    Scenario s = base();
    rule.change(s);
    rt_test::CScenario c = rt_test::to_c(s);
    std::vector<tg_point> pts(static_cast<std::size_t>(tg_points() + 2));
    tg_solve_info info{};
    INFO(rule.what);
    CHECK(tg_solve_with(ws.data(), ws.size() * sizeof(double), nullptr, &c.sc, pts.data(), &info, nullptr,
                        nullptr) == TG_STATUS_BAD_INPUT);
  }
}

TEST_CASE("settings that are NaN, negative or out of range are refused, never clipped", "[runtime]") {
  struct Setting {
    std::string what;
    std::function<void(tg_scp_settings&)> change;
    bool valid;
  };
  const double nan = std::nan("");
  const std::vector<Setting> settings{
      {"defaults", [](tg_scp_settings&) {}, true},
      {"max_iterations 1", [](tg_scp_settings& s) { s.max_iterations = 1; }, true},
      {"max_iterations 1000", [](tg_scp_settings& s) { s.max_iterations = 1000; }, true},
      {"max_iterations 0", [](tg_scp_settings& s) { s.max_iterations = 0; }, false},
      {"max_iterations 1001", [](tg_scp_settings& s) { s.max_iterations = 1001; }, false},
      {"max_iterations -5", [](tg_scp_settings& s) { s.max_iterations = -5; }, false},
      {"trust_radius NaN", [nan](tg_scp_settings& s) { s.trust_radius = nan; }, false},
      {"trust_radius 0", [](tg_scp_settings& s) { s.trust_radius = 0; }, false},
      {"trust_radius 2e6", [](tg_scp_settings& s) { s.trust_radius = 2e6; s.trust_radius_max = 4e6; }, false},
      {"trust_radius 1e6", [](tg_scp_settings& s) { s.trust_radius = 1e6; s.trust_radius_max = 4e6; }, true},
      {"trust_radius_min above trust_radius", [](tg_scp_settings& s) { s.trust_radius_min = 2 * s.trust_radius; }, false},
      {"trust_radius_min 0", [](tg_scp_settings& s) { s.trust_radius_min = 0; }, false},
      {"trust_radius_max below trust_radius", [](tg_scp_settings& s) { s.trust_radius_max = 0.5 * s.trust_radius; }, false},
      {"trust_radius_max inf", [](tg_scp_settings& s) { s.trust_radius_max = INFINITY; }, false},
      {"penalty -1", [](tg_scp_settings& s) { s.penalty = -1; }, false},
      {"penalty 1e12", [](tg_scp_settings& s) { s.penalty = 1e12; }, true},
      {"penalty 2e12", [](tg_scp_settings& s) { s.penalty = 2e12; }, false},
      {"feasibility_tolerance 1e-6", [](tg_scp_settings& s) { s.feasibility_tolerance = 1e-6; }, true},
      {"feasibility_tolerance 1e-5", [](tg_scp_settings& s) { s.feasibility_tolerance = 1e-5; }, false},
      {"feasibility_tolerance NaN", [nan](tg_scp_settings& s) { s.feasibility_tolerance = nan; }, false},
      {"optimality_tolerance 0", [](tg_scp_settings& s) { s.optimality_tolerance = 0; }, false},
      {"optimality_tolerance 2", [](tg_scp_settings& s) { s.optimality_tolerance = 2; }, false},
      {"proximal -1e-3", [](tg_scp_settings& s) { s.proximal = -1e-3; }, false},
      {"proximal 0", [](tg_scp_settings& s) { s.proximal = 0; }, true},
      {"clearance_margin NaN", [nan](tg_scp_settings& s) { s.clearance_margin = nan; }, false},
      {"clearance_margin -1e-4", [](tg_scp_settings& s) { s.clearance_margin = -1e-4; }, false},
      {"second_order_correction 2", [](tg_scp_settings& s) { s.second_order_correction = 2; }, false},
      {"qp_max_iterations -1", [](tg_scp_settings& s) { s.qp_max_iterations = -1; }, false},
      {"qp_max_iterations bound", [](tg_scp_settings& s) { s.qp_max_iterations = TG_QP_MAX_ITERATIONS_BOUND; }, true},
      {"qp_max_iterations bound + 1", [](tg_scp_settings& s) { s.qp_max_iterations = TG_QP_MAX_ITERATIONS_BOUND + 1; }, false},
      {"cost_passes 8", [](tg_scp_settings& s) { s.cost_passes = 8; }, true},
      {"cost_passes 9", [](tg_scp_settings& s) { s.cost_passes = 9; }, false},
      {"cost_passes -1", [](tg_scp_settings& s) { s.cost_passes = -1; }, false},
      {"qp_iteration_budget 0 (none)", [](tg_scp_settings& s) { s.qp_iteration_budget = 0; }, true},
      {"qp_iteration_budget 100000", [](tg_scp_settings& s) { s.qp_iteration_budget = 100000; }, true},
      {"qp_iteration_budget 100001", [](tg_scp_settings& s) { s.qp_iteration_budget = 100001; }, false},
      {"qp_iteration_budget -1", [](tg_scp_settings& s) { s.qp_iteration_budget = -1; }, false},
  };
  Scenario s = base();
  rt_test::CScenario c = rt_test::to_c(s);
  for (const Setting& setting : settings) {
    tg_scp_settings set;
    tg_default_settings(&set);
    setting.change(set);
    INFO(setting.what);
    CHECK((tg_check_input(&c.sc, &set) == 0) == setting.valid);
  }
}

TEST_CASE("the spec's scp limits are the runtime's settings limits", "[runtime]") {
  // scp.trust_radius and scp.penalty become the runtime's defaults.
  struct Limit {
    double trust_radius, penalty;
    bool valid;
  };
  for (const Limit& l : {Limit{1e6, 1000, true}, Limit{1.5e6, 1000, false}, Limit{10, 1e12, true},
                         Limit{10, 1.5e12, false}}) {
    Spec spec = paper_spec();
    spec.scp.trust_radius = l.trust_radius;
    spec.scp.penalty = l.penalty;
    bool host = true;
    try {
      validate_spec(spec);
    } catch (const InputError&) {
      host = false;
    }
    tg_scp_settings set;
    tg_default_settings(&set);
    set.trust_radius = l.trust_radius;
    set.trust_radius_max = 4 * l.trust_radius;  // what tg_default_settings derives
    set.penalty = l.penalty;
    Scenario s = base();
    rt_test::CScenario c = rt_test::to_c(s);
    INFO("trust_radius " << l.trust_radius << " penalty " << l.penalty);
    CHECK(host == l.valid);
    CHECK((tg_check_input(&c.sc, &set) == 0) == l.valid);
  }
}
