// The OCP check (verify/ocp_verifier.hpp) on trajectories built by hand whose
// verdict is known: a feasible straight level flight, then each check broken
// on purpose, each caught and named.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "test_verify_ocp_helpers.hpp"
#include "verify/ocp_verifier.hpp"

using namespace trajgen;

namespace {

Obstacle ball(double x, double y, double z, double r) {
  Obstacle o;
  o.center = {x, y, z};
  o.semi_axes = {r, r, r};
  o.exponents = {2, 2, 2};
  return o;
}

// The checks that failed, each once.
std::vector<std::string> failed(const OcpVerifyReport& r) {
  std::vector<std::string> names;
  for (const auto& v : r.violations)
    if (std::find(names.begin(), names.end(), v.check) == names.end()) names.push_back(v.check);
  return names;
}

bool violated_at(const OcpVerifyReport& r, const std::string& check, int node) {
  for (const auto& v : r.violations)
    if (v.check == check && v.point == node) return true;
  return false;
}

bool has_note(const OcpVerifyReport& r, const std::string& words) {
  for (const auto& n : r.notes)
    if (n.find(words) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("ocp check: straight level flight from start to goal is feasible, defects 0, on its nodes when flown",
          "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  const Scenario sc;  // (0, 0, 10) at 8 m/s to (100, 0, 10)
  const OcpTrajectory tr = ocp_test::straight_level(spec, sc);
  const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  INFO(r.violations.size() << " violations; first: " << (r.violations.empty() ? "" : r.violations[0].detail));
  CHECK(r.feasible);
  CHECK(r.verdict() == "feasible");
  CHECK(r.violations.empty());
  // Degree <= 1 in t: the collocation is exact; only rounding is left.
  CHECK(r.defect_max < 1e-11);
  CHECK(r.summary_of("defects").evaluated == 6 * 31);
  CHECK(r.summary_of("clearance").evaluated == 0);
  for (const char* c : {"final_time", "node_times", "start", "goal", "x_bound", "psi_bound", "a_bound",
                        "omega_gamma_bound", "omega_psi_bound", "thrust_bound", "alpha_bound", "bank_bound"})
    CHECK(r.summary_of(c).evaluated > 0);
  CHECK(r.recomputed_cost_eq3 == 0.0);  // on the reference line, no obstacle
  CHECK(std::fabs(r.t.back() - 12.5) <= 1e-12);
  // Trim controls at every node: the flown path is the line itself.
  REQUIRE(r.flyability.computed);
  CHECK(r.flyability.mean_deviation < 1e-6);
  CHECK(r.flyability.max_deviation < 1e-6);
  CHECK(r.flown.computed);
  CHECK_FALSE(r.flown.enters);
  CHECK(r.notes.empty());
  // The recovered trim: lift carries the weight, thrust the drag.
  CHECK(r.recovered[10].alpha > 0.1);
  CHECK(r.recovered[10].thrust > 0.2);
  CHECK(r.recovered[10].thrust < 1.0);
}

TEST_CASE("ocp check: a node inside an obstacle is named, node and obstacle; far obstacles pass", "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  Scenario sc;
  sc.obstacles.push_back(ball(50, 40, 30, 5));  // far from the line
  const OcpTrajectory tr = ocp_test::straight_level(spec, sc);
  CHECK(verify_ocp_trajectory(spec, sc, tr).feasible);
  sc.obstacles.push_back(ball(50, 1, 10, 5));  // node 15 (tau = 0, x = 50) inside
  const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  CHECK(r.verdict() == "refuted");
  CHECK(failed(r) == std::vector<std::string>{"clearance"});
  CHECK(violated_at(r, "clearance", 15));
  for (const auto& v : r.violations) CHECK(v.obstacle == 1);
  CHECK(r.min_clearance_node == 15);
  CHECK(r.min_clearance_obstacle == 1);
  CHECK(r.min_clearance_margin < -0.7);
  // Flown: the same line, through the ball.
  CHECK(r.flown.enters);
  CHECK(r.flown.entry_obstacle == 1);
  CHECK(has_note(r, "refuted"));
}

TEST_CASE("ocp check: a moving obstacle is judged where it is at the node's time t_i", "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  Scenario sc;
  // At t = 0 at (50, 40, 10); at t_15 = 6.25 s exactly on node 15 (50, 0, 10).
  Obstacle o = ball(50, 40, 10, 5);
  o.moving = true;
  o.speed = 40.0 / 6.25;
  o.heading = -3.14159265358979323846 / 2;
  sc.obstacles.push_back(o);
  const OcpTrajectory tr = ocp_test::straight_level(spec, sc);
  const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  CHECK(failed(r) == std::vector<std::string>{"clearance"});
  CHECK(violated_at(r, "clearance", 15));
  CHECK(r.min_clearance_node == 15);
  CHECK(r.min_clearance_margin < -0.7);  // h = -inf at the centre... or nearly
  // The same obstacle frozen where it starts: every node clear.
  Scenario frozen = sc;
  frozen.obstacles[0].moving = false;
  CHECK(verify_ocp_trajectory(spec, frozen, tr).feasible);
}

TEST_CASE("ocp check: a state bound, t_f outside final_time, t_i inconsistent", "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  const Scenario sc;
  const OcpTrajectory good = ocp_test::straight_level(spec, sc);
  {
    OcpSpec narrow = spec;
    narrow.state_bounds.z = {0, 9.5};
    const OcpVerifyReport r = verify_ocp_trajectory(narrow, sc, good);
    CHECK(failed(r) == std::vector<std::string>{"z_bound"});
    CHECK(r.summary_of("z_bound").violated == 31);
    CHECK(std::fabs(r.summary_of("z_bound").max_violation - 0.5) <= 1e-12);
  }
  {
    OcpTrajectory tr = good;
    tr.nodes[10].v = 12.5;  // above v.hi = 12 (and it breaks defects: v is no longer a line)
    const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
    CHECK(violated_at(r, "v_bound", 10));
    CHECK(r.summary_of("v_bound").violated == 1);
    CHECK(r.summary_of("defects").violated > 0);
  }
  {
    OcpSpec short_time = spec;
    short_time.final_time = {1, 12};
    const OcpVerifyReport r = verify_ocp_trajectory(short_time, sc, good);
    CHECK(failed(r) == std::vector<std::string>{"final_time"});
    CHECK(std::fabs(r.summary_of("final_time").max_violation - 0.5) <= 1e-12);
  }
  {
    OcpTrajectory tr = good;
    tr.nodes[7].t += 0.01;
    const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
    CHECK(failed(r) == std::vector<std::string>{"node_times"});
    CHECK(violated_at(r, "node_times", 7));
    CHECK(r.summary_of("node_times").violated == 1);
    tr.nodes[7].t = good.nodes[7].t + 5e-7;  // within formats.md's 1e-6
    CHECK(verify_ocp_trajectory(spec, sc, tr).feasible);
  }
}

TEST_CASE("ocp check: one state perturbed makes defects of D_ij times the perturbation, caught above 1e-6",
          "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  const Scenario sc;
  const ocp::LglGrid grid = ocp::lgl_grid(30);
  const int j = 12;
  double largest = 0;  // max_i |D_i,12|: the worst defect a change of y_12 makes
  for (int i = 0; i <= 30; ++i) largest = std::max(largest, std::fabs(grid.D(i, j)));
  OcpTrajectory tr = ocp_test::straight_level(spec, sc);
  const double delta = 1e-4 / largest;  // a defect of exactly 1e-4 at its worst
  tr.nodes[j].y += delta;
  const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  CHECK(failed(r) == std::vector<std::string>{"defects"});
  CHECK(std::fabs(r.defect_max - 1e-4) <= 1e-10);
  CHECK(r.defect_max_state == 1);  // y
  CHECK(r.verdict() == "refuted");
  // Every y-defect is D_i,12 delta (the others are 0): count those above the tolerance.
  int expected = 0;
  for (int i = 0; i <= 30; ++i) expected += std::fabs(grid.D(i, j) * delta) > 1e-6 ? 1 : 0;
  CHECK(r.summary_of("defects").violated == expected);
  // 1e-6 / max|D| moves no defect above the tolerance of 1e-6 (to rounding).
  tr.nodes[j].y = 0.9e-6 / largest;
  CHECK(verify_ocp_trajectory(spec, sc, tr).feasible);
}

TEST_CASE("ocp check: the exact thrust above T_max is caught where Table 4 holds", "[verify][ocp]") {
  // Constant acceleration a = 5.8 m/s^2 from 8 m/s, level: v reaches 11.94 m/s.
  // Table 4's a_hi there (5.85) omits the induced drag, so it holds; the
  // thrust Eq. 9 needs at the last nodes is above T_max (problem.md Sec. 2).
  OcpSpec spec = ocp_test::spec_with(30);
  spec.final_time.lo = 0.5;
  const double a = 5.8, tf = 0.68;
  Scenario sc;
  sc.xg = 8 * tf + 0.5 * a * tf * tf;
  const OcpTrajectory tr = ocp_test::sample_flight(spec, tf, [&](double t) {
    return ocp_test::Sample{8 * t + 0.5 * a * t * t, 0, 10, 8 + a * t, 0, 0, a, 0, 0};
  });
  const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  CHECK(failed(r) == std::vector<std::string>{"thrust_bound"});
  CHECK(violated_at(r, "thrust_bound", 30));
  CHECK_FALSE(violated_at(r, "thrust_bound", 0));
  CHECK(r.summary_of("a_bound").violated == 0);
  CHECK(r.defect_max < 1e-10);  // degree 2 in t: exact
  CHECK(r.recovered[30].thrust > spec.control_bounds.thrust.hi);
}

TEST_CASE("ocp check: a start off the scenario's, a goal missed", "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  Scenario sc;
  const OcpTrajectory tr = ocp_test::straight_level(spec, sc);
  Scenario faster = sc;
  faster.v0 = 8.5;
  const OcpVerifyReport r = verify_ocp_trajectory(spec, faster, tr);
  CHECK(failed(r) == std::vector<std::string>{"start"});
  CHECK(violated_at(r, "start", 0));
  CHECK(std::fabs(r.summary_of("start").max_violation - 0.5) <= 1e-12);
  CHECK(r.flyability.max_deviation > 0.3);  // flown from the scenario's start at 8.5 m/s
  Scenario farther = sc;
  farther.xg = 101;
  const OcpVerifyReport g = verify_ocp_trajectory(spec, farther, tr);
  CHECK(failed(g) == std::vector<std::string>{"goal"});
  CHECK(violated_at(g, "goal", 30));
  // A heading of -pi at the start is the scenario's +pi.
  OcpTrajectory back = tr;
  Scenario pi = sc;
  pi.psi0 = 3.14159265358979323846;
  back.nodes[0].psi = -3.14159265358979323846;
  CHECK(verify_ocp_trajectory(spec, pi, back).summary_of("start").violated == 0);
}

TEST_CASE("ocp check: the verdict against the claim; the file's controls and cost are notes", "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  Scenario sc;
  OcpTrajectory tr = ocp_test::straight_level(spec, sc);
  tr.status = "iteration_limit";
  OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  CHECK(r.verdict() == "feasible");
  CHECK(has_note(r, "yet every check holds"));
  tr.nodes[3].y = 0.5;  // defects
  r = verify_ocp_trajectory(spec, sc, tr);
  CHECK(r.verdict() == "infeasible");  // not claimed: not refuted
  tr = ocp_test::straight_level(spec, sc);
  tr.nodes[4].thrust += 0.1;
  tr.cost_eq3 = 5;
  tr.defect_max = 1e-3;
  r = verify_ocp_trajectory(spec, sc, tr);
  CHECK(r.feasible);  // the checker judges what it recovers, not the file's words
  CHECK(has_note(r, "thrust, bank, alpha differ"));
  CHECK(has_note(r, "cost_eq3 5 differs"));
  CHECK(has_note(r, "cost 0 and cost_eq3 5 differ"));
  CHECK(has_note(r, "defect_max"));
}

TEST_CASE("ocp check: Eq. 3 by LGL quadrature has the integral's value for polynomial integrands", "[verify][ocp]") {
  // y = c t, z = z_d + e t^2 at the nodes: J = beta c^2 tf^3/3 + eta e^2 tf^5/5
  // (degree 4 <= 2N - 1). The defects fail (U says nothing of it): only the cost is judged here.
  const OcpSpec spec = ocp_test::spec_with(8);
  Scenario sc;
  const double c = 0.3, e = 0.02, tf = 10;
  const OcpTrajectory tr = ocp_test::sample_flight(spec, tf, [&](double t) {
    return ocp_test::Sample{8 * t, c * t, sc.z_ref + e * t * t, 8, 0, 0, 0, 0, 0};
  });
  const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  const double exact = spec.weights.beta * c * c * std::pow(tf, 3) / 3 + spec.weights.eta * e * e * std::pow(tf, 5) / 5;
  CHECK(std::fabs(r.recomputed_cost_eq3 - exact) <= 1e-12 * exact);
  // With an obstacle the robustness term adds w (exp(1/S) - 1) at each node: positive.
  sc.obstacles.push_back(ball(40, 20, 10, 4));
  const OcpVerifyReport with = verify_ocp_trajectory(spec, sc, tr);
  CHECK(with.recomputed_cost_eq3 > exact);
}

TEST_CASE("ocp check: a steady turn's recomputed defects fall spectrally with N (docs/ocp.md's figures)",
          "[verify][ocp]") {
  const double v = 9, w = 0.3, tf = 10;
  const Scenario sc = ocp_test::turn_scenario(v, w, tf);
  double previous = 0;
  for (int n : {6, 12, 24, 30}) {
    OcpSpec spec = ocp_test::spec_with(n);
    spec.state_bounds.y = {-100, 100};  // the turn reaches y = 59.7
    const OcpTrajectory tr = ocp_test::steady_turn(spec, v, w, tf);
    const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
    INFO("N = " << n << ": max defect " << r.defect_max);
    if (n == 6) CHECK((r.defect_max > 0.03 && r.defect_max < 0.06));   // docs/ocp.md: 0.045
    if (n == 12) CHECK((r.defect_max > 1e-8 && r.defect_max < 4e-8));  // 2e-8
    if (previous > 0 && n <= 24) CHECK(r.defect_max < previous * 1e-3);  // then rounding (~1e-12)
    previous = r.defect_max;
    // Only the defects can fail, and they do below N = 12 (tolerance 1e-6).
    for (const auto& name : failed(r)) CHECK(name == "defects");
    CHECK(r.feasible == (n >= 12));
    // Constant controls at every node: the flown path is the circle itself.
    REQUIRE(r.flyability.computed);
    CHECK(r.flyability.max_deviation < 1e-5);
  }
}

TEST_CASE("ocp check: the flown path is judged beside the verdict: clear nodes, a body between two of them",
          "[verify][ocp]") {
  const OcpSpec spec = ocp_test::spec_with(30);
  Scenario sc;
  const OcpTrajectory tr = ocp_test::straight_level(spec, sc);
  const double gap = 0.5 * (tr.nodes[15].x + tr.nodes[16].x);  // halfway between nodes 15 and 16
  sc.obstacles.push_back(ball(gap, 0, 10, 1));                   // 2.6 m from each: h = 1.9 > 0.7
  const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
  CHECK(r.feasible);  // the nodes are what the OCP constrains
  CHECK(r.min_clearance_margin > 1.0);
  REQUIRE(r.flown.computed);
  CHECK(r.flown.enters);
  CHECK(r.flown.entry_obstacle == 0);
  CHECK(r.flown.entry_segment == 16);  // the interval from node 15 to node 16
  CHECK(r.flown.min_h < -10);          // through the centre
  CHECK(r.flown.entry_time > r.t[15]);
  CHECK(r.flown.entry_time < r.t[16]);
}

TEST_CASE("ocp check: controls varying along the flight are flown from the collocation polynomial, Ad tiny",
          "[verify][ocp]") {
  // Straight level flights whose recovered thrust and alpha change from node
  // to node: a level acceleration 8 -> 11 m/s (a = 0.3 m/s^2, 10 s; the
  // states are of degree <= 2, so the polynomial is exact) and a speed
  // 9 + sin(t) / 2 over 12 s (not a polynomial; the degree-30 interpolant is
  // within rounding). The controls at each instant come from Eq. 9 on the
  // interpolated (v, gamma, a, omega_gamma, omega_psi), so the flight follows
  // the plan to the integrator's accuracy. Linear controls between the nodes
  // (before) gave Ad max 4.4e-3 m on the first.
  const OcpSpec spec = ocp_test::spec_with(30);
  {
    const double a = 0.3, tf = 10;
    Scenario sc;
    sc.xg = 8 * tf + 0.5 * a * tf * tf;
    const OcpTrajectory tr = ocp_test::sample_flight(spec, tf, [&](double t) {
      return ocp_test::Sample{8 * t + 0.5 * a * t * t, 0, 10, 8 + a * t, 0, 0, a, 0, 0};
    });
    const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
    CHECK(r.feasible);
    CHECK(r.recovered[0].alpha > r.recovered[30].alpha + 0.05);  // less lift needed per unit alpha when slow
    REQUIRE(r.flyability.computed);
    INFO("Ad " << r.flyability.mean_deviation << " max " << r.flyability.max_deviation);
    CHECK(r.flyability.max_deviation < 1e-5);
  }
  {
    const double tf = 12;
    Scenario sc;
    sc.v0 = 9;
    sc.xg = 9 * tf + 0.5 * (1 - std::cos(tf));
    const OcpTrajectory tr = ocp_test::sample_flight(spec, tf, [&](double t) {
      return ocp_test::Sample{9 * t + 0.5 * (1 - std::cos(t)), 0, 10, 9 + 0.5 * std::sin(t), 0, 0, 0.5 * std::cos(t), 0, 0};
    });
    const OcpVerifyReport r = verify_ocp_trajectory(spec, sc, tr);
    CHECK(r.feasible);
    REQUIRE(r.flyability.computed);
    INFO("Ad " << r.flyability.mean_deviation << " max " << r.flyability.max_deviation);
    CHECK(r.flyability.max_deviation < 1e-5);
    for (const auto& note : r.notes) UNSCOPED_INFO(note);
    CHECK(r.notes.empty());
  }
}
