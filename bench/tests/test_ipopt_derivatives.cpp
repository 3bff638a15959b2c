// Exact derivatives of the geometric NLP: against central finite differences
// (gradient, Jacobian, Hessian of the Lagrangian, with moving obstacles so the
// chain rule through t_i is exercised) and against Ipopt's own second-order
// derivative checker.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "dense_check.hpp"
#include "ipopt/geometric_nlp.hpp"
#include "ipopt/solve_with_ipopt.hpp"
#include "ipopt/start_points.hpp"
#include "verify/flight_model.hpp"
#include "verify/kinematics.hpp"
#include "verify/path_clearance.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;
using namespace trajgen::ipopt;
using namespace trajgen::ipopt::test;

namespace {

Spec small_spec() { return load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n5.json"); }

// A scenario with at least one moving obstacle, and a point near the
// paper's start (perturbed off the straight line so no derivative is
// accidentally zero) where every function is finite and moderate.
struct Fixture {
  Spec spec = small_spec();
  Scenario scenario;
  std::vector<double> w;
};

Fixture make_fixture(unsigned long long seed) {
  Fixture f;
  f.scenario = random_scenario_valid(seed, f.spec);
  GeometricNlp nlp(f.spec, f.scenario);
  unsigned long long state = seed * 2654435761ULL + 12345ULL;
  auto uniform = [&]() {  // small LCG: a deterministic perturbation
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  };
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::vector<double> w = nlp.starting_point();
    w.resize(static_cast<size_t>(nlp.geometric_variables()));
    for (size_t k = 0; k < w.size(); ++k) w[k] += (k % 4 == 3 ? 0.5 + 0.5 * uniform() : 2.0 * uniform());
    f.w = nlp.with_times(w);  // consistent times, then off them a little (the rows must see it)
    for (int i = 1; i <= nlp.points(); ++i) f.w[static_cast<size_t>(nlp.time_variable(i))] += 0.01 * uniform();
    if (nlp.set_point(f.w.data()) && nlp.objective() < 1e6) return f;
  }
  FAIL("no finite test point");
  return f;
}

bool has_moving(const Scenario& s) {
  return std::any_of(s.obstacles.begin(), s.obstacles.end(), [](const Obstacle& o) { return o.moving; });
}

}  // namespace

TEST_CASE("gradient, Jacobian and Hessian match central differences", "[ipopt][derivatives]") {
  for (unsigned long long seed : {3ULL, 11ULL, 29ULL}) {
    Fixture f = make_fixture(seed);
    REQUIRE(has_moving(f.scenario));
    INFO("seed " << seed);
    GeometricNlp nlp(f.spec, f.scenario);
    const int n = nlp.variables();
    const Dense J = require_derivatives_match([&] { return GeometricNlp(f.spec, f.scenario); }, f.w,
                                              [](int) { return 1e-5; });

    // The time coupling is really there: some clearance row of a moving
    // obstacle depends on t_N, and t_N's equality row on v_N.
    bool coupled = false;
    for (int j = 0; j < nlp.obstacles(); ++j)
      if (f.scenario.obstacles[static_cast<size_t>(j)].moving)
        coupled = coupled || std::fabs(J.a[static_cast<size_t>(nlp.clearance_row(nlp.points(), j) * n +
                                                              nlp.time_variable(nlp.points()))]) > 0;
    REQUIRE(coupled);
    REQUIRE(std::fabs(J.a[static_cast<size_t>(nlp.time_row(nlp.points()) * n + 4 * nlp.points() - 1)]) > 0);
  }
}

TEST_CASE("times and constraint values agree with the independent verifier", "[ipopt]") {
  Fixture f = make_fixture(7);
  GeometricNlp nlp(f.spec, f.scenario);
  f.w = nlp.with_times(std::vector<double>(f.w.begin(), f.w.begin() + nlp.geometric_variables()));  // the verifier's times
  REQUIRE(nlp.set_point(f.w.data()));
  Trajectory traj = trajectory_from_unknowns(f.spec, f.scenario, f.w);
  traj.status = "test";
  const VerifyReport report = verify_trajectory(f.spec, f.scenario, traj);
  REQUIRE(report.t.size() == static_cast<size_t>(f.spec.points + 2));
  for (int i = 1; i <= f.spec.points; ++i) REQUIRE(nlp.times()[static_cast<size_t>(i)] == Approx(report.t[static_cast<size_t>(i)]).epsilon(1e-12));
  std::vector<double> rows(static_cast<size_t>(nlp.constraints()));
  nlp.constraint_values(rows.data());
  for (int i = 1; i <= f.spec.points; ++i) REQUIRE(std::fabs(rows[static_cast<size_t>(nlp.time_row(i))]) < 1e-12);
  REQUIRE(nlp.objective() == Approx(report.recomputed_cost).epsilon(1e-10));
  // Clearance row values are h_j(P_i, t_i) as the verifier sees them.
  std::vector<double> g(static_cast<size_t>(nlp.constraints()));
  nlp.constraint_values(g.data());
  double min_h = 1e300;
  for (int i = 1; i <= f.spec.points; ++i)
    for (int j = 0; j < nlp.obstacles(); ++j) min_h = std::min(min_h, g[static_cast<size_t>(nlp.clearance_row(i, j))]);
  REQUIRE(min_h - f.spec.clearance == Approx(report.min_clearance_margin).margin(1e-9));
}

TEST_CASE("Ipopt's second-order derivative checker finds no error", "[ipopt][derivatives]") {
  const Spec spec = small_spec();
  int checked = 0;
  for (unsigned long long seed = 1; seed <= 40 && checked < 3; ++seed) {
    const Scenario scenario = random_scenario_valid(seed, spec);
    GeometricNlp nlp(spec, scenario);
    const std::vector<double> w0 = nlp.starting_point();
    // The checker needs finite, moderate functions at the start (the paper's
    // start is often deep inside an obstacle, where exp(1/S) overflows).
    if (!nlp.set_point(w0.data()) || nlp.objective() > 1e4 || !has_moving(scenario)) continue;
    const std::string path = std::string("/tmp/trajgen_ipopt_derivative_test_") + std::to_string(seed) + ".txt";
    const DerivativeTestResult r = ipopt_derivative_test(spec, scenario, path);
    INFO("seed " << seed << ": " << r.summary << " (report " << path << ")");
    REQUIRE(r.ran);
    REQUIRE(r.errors == 0);
    std::remove(path.c_str());
    ++checked;
  }
  REQUIRE(checked == 3);
}

TEST_CASE("sample and midpoint rows are the verifier's segment clearance and thrust bounds", "[ipopt]") {
  Fixture f = make_fixture(11);
  REQUIRE(has_moving(f.scenario));
  GeometricNlp nlp(f.spec, f.scenario);
  f.w = nlp.with_times(std::vector<double>(f.w.begin(), f.w.begin() + nlp.geometric_variables()));  // the verifier's times
  REQUIRE(nlp.set_point(f.w.data()));
  Trajectory traj = trajectory_from_unknowns(f.spec, f.scenario, f.w);
  const Kinematics k = recompute_kinematics(traj, f.scenario);
  std::vector<double> g(static_cast<size_t>(nlp.constraints()));
  nlp.constraint_values(g.data());
  // Every sample row is h_j at the verifier's point and time of that arc fraction.
  int goal_rows = 0;
  REQUIRE(!nlp.samples().empty());
  for (const auto& r : nlp.samples()) {
    const int i = r.segment;
    const auto& a = traj.points[static_cast<size_t>(i - 1)];
    const auto& b = traj.points[static_cast<size_t>(i)];
    const StraightSegment s{{a.x, a.y, a.z}, {b.x, b.y, b.z}, k.t[static_cast<size_t>(i - 1)],
                            k.segment[static_cast<size_t>(i)].dt, k.v[static_cast<size_t>(i - 1)],
                            k.v[static_cast<size_t>(i)]};
    const Obstacle& o = f.scenario.obstacles[static_cast<size_t>(r.obstacle)];
    const double h = obstacle_log_distance(o, obstacle_center(o, s.time_at(r.tau)), s.point_at(r.tau));
    INFO("segment " << i << " tau " << r.tau << " obstacle " << r.obstacle);
    REQUIRE(g[static_cast<size_t>(r.row)] == Approx(h).epsilon(1e-10).margin(1e-10));
    goal_rows += r.tau == 1.0;
  }
  int moving = 0;
  for (const auto& o : f.scenario.obstacles) moving += o.moving;
  REQUIRE(goal_rows == moving);  // the goal at t_{N+1} against each moving obstacle
  // Midpoint acceleration rows: a - a_lo* and a - a_hi* of the verifier's thrust_limited_a.
  const FlightModel model(f.spec);
  for (int i = 1; i <= f.spec.points + 1; ++i) {
    const SegmentKinematics& s = k.segment[static_cast<size_t>(i)];
    const Interval lim = model.thrust_limited_a(s.v_mid, s.gamma_mid, s.omega_gamma, s.omega_psi);
    INFO("segment " << i);
    REQUIRE(g[static_cast<size_t>(nlp.segment_row(i, 5))] == Approx(s.a - lim.lo).margin(1e-9));
    REQUIRE(g[static_cast<size_t>(nlp.segment_row(i, 6))] == Approx(s.a - lim.hi).margin(1e-9));
  }
}

TEST_CASE("Ipopt's starts are the runtime's 21 shapes, the straight line first", "[ipopt]") {
  const Spec spec = small_spec();
  const Scenario sc = random_scenario_valid(2, spec);
  const std::vector<StartPoint> starts = start_points(spec, sc);
  REQUIRE(starts.size() == lateral_bulges().size() * vertical_bulges().size());
  REQUIRE(starts.size() == 21);
  GeometricNlp nlp(spec, sc);
  const std::vector<double> line = nlp.starting_point();
  REQUIRE(starts[0].name == "line");
  for (int k = 0; k < nlp.geometric_variables(); ++k) REQUIRE(starts[0].unknowns[static_cast<size_t>(k)] == line[static_cast<size_t>(k)]);
  // Shape 8 = lateral index 1 (+10 m), vertical index 1 (+10 m): the middle point bulges by both.
  const int mid = (spec.points + 1) / 2;
  const double s = static_cast<double>(mid) / (spec.points + 1), b = std::sin(3.14159265358979323846 * s);
  REQUIRE(starts[8].unknowns[static_cast<size_t>(4 * (mid - 1) + 1)] == Approx(sc.y0 + s * (sc.yg - sc.y0) + 10 * b * b));
  REQUIRE(starts[8].unknowns[static_cast<size_t>(4 * (mid - 1) + 2)] == Approx(sc.z0 + s * (sc.zg - sc.z0) + 10 * b * b));
  const std::vector<int> order = rank_starts(spec, sc, NlpOptions{}, starts);
  REQUIRE(order.size() == starts.size());
  REQUIRE(std::set<int>(order.begin(), order.end()).size() == starts.size());
}
