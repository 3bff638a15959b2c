// verify_trajectory accepts a feasible trajectory and rejects each kind of
// violation, naming it.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_verify_helpers.hpp"
#include "verify/kinematics.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

namespace {

int violations_of(const VerifyReport& r, const std::string& check) {
  int n = 0;
  for (const auto& v : r.violations) n += v.check == check ? 1 : 0;
  REQUIRE(r.summary_of(check).violated == n);
  return n;
}

Obstacle ball(double x, double y, double z, double radius) {
  Obstacle o;
  o.center = {x, y, z};
  o.semi_axes = {radius, radius, radius};
  o.exponents = {2, 2, 2};
  return o;
}

}  // namespace

TEST_CASE("a straight equal-spaced line with recovered controls is feasible", "[verify][checks]") {
  const Spec spec;
  Scenario sc;
  sc.obstacles.push_back(ball(50, 30, 10, 8));  // well away from the line
  Trajectory tr = verify_test::straight_line(spec, sc, 8.5);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  for (const auto& v : r.violations) UNSCOPED_INFO(v.check << ": " << v.detail);
  CHECK(r.feasible);
  CHECK(r.violations.empty());
  CHECK(r.points == spec.points);
  CHECK(r.summary_of("clearance").evaluated == spec.points);
  CHECK(r.summary_of("spacing").evaluated == spec.points);
  CHECK(r.min_clearance_margin > 1.0);
  // 225.8 is problem.md's lower bound: the straight line attains its kappa part.
  // problem.md's lower bound kappa |goal - start|^2 / (N+1), plus a little
  // robustness from the far obstacle.
  CHECK(r.recomputed_cost > 0.7 * 100.0 * 100.0 / 31);
  CHECK(r.recomputed_cost < 0.7 * 100.0 * 100.0 / 31 + 1.0);
}

TEST_CASE("a point inside a stationary obstacle is a clearance violation", "[verify][checks]") {
  const Spec spec;
  Scenario sc;
  sc.obstacles.push_back(ball(50, 30, 10, 8));
  sc.obstacles.push_back(ball(50, 1, 10, 6));
  const Trajectory tr = verify_test::straight_line(spec, sc, 8.5);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  REQUIRE(violations_of(r, "clearance") > 0);
  for (const auto& v : r.violations)
    if (v.check == "clearance") {
      CHECK(v.obstacle == 1);
      // Within the clearance radius 6 e^(eps_s / 2) of the ball.
      CHECK(std::fabs(tr.points[v.point].x - 50) < 6 * std::exp(spec.clearance / 2));
      CHECK(v.amount > 0);
    }
  CHECK(r.min_clearance_obstacle == 1);
  CHECK_FALSE(r.geometric_feasible);
  CHECK(r.summary_of("clearance").max_violation > spec.clearance);  // a point sits inside (h < 0)
}

TEST_CASE("a moving obstacle is checked where it is at the true t_i", "[verify][checks]") {
  const Spec spec;
  Scenario sc;
  const Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  // At t = 0 it is 40 m off the line; it arrives on the line when the
  // vehicle (8 m/s) reaches x = 50, at t = 6.25 s.
  Obstacle o = ball(50, 40, 10, 5);
  o.moving = true;
  o.speed = 40.0 / 6.25;
  o.heading = -3.14159265358979323846 / 2;
  o.path_angle = 0;
  sc.obstacles.push_back(o);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  CHECK(violations_of(r, "clearance") > 0);
  // The same obstacle frozen where it starts is harmless.
  Scenario frozen = sc;
  frozen.obstacles[0].moving = false;
  CHECK(verify_trajectory(spec, frozen, tr).feasible);
}

TEST_CASE("unequal spacing is reported", "[verify][checks]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  tr.points[10].x += 0.2;  // still on the line, only the spacing changes
  verify_test::recover(spec, sc, tr);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  // Segments 10 and 11 change: the pairs (9,10), (10,11), (11,12) differ.
  CHECK(violations_of(r, "spacing") == 3);
  CHECK(violations_of(r, "clearance") == 0);
}

TEST_CASE("a speed outside its bounds is reported", "[verify][checks]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  tr.points[5].v = 7.9;
  verify_test::recover(spec, sc, tr);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  REQUIRE(violations_of(r, "v_bound") == 1);
  CHECK(r.summary_of("v_bound").max_violation == Approx(0.1).epsilon(1e-9));
}

TEST_CASE("a path angle outside its bounds is reported", "[verify][checks]") {
  const Spec spec;
  Scenario sc;
  sc.xg = 30;
  sc.zg = 50;  // climbing at atan(40/30) = 53 deg > 45 deg
  const Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  CHECK(violations_of(r, "gamma_bound") == spec.points + 1);
  CHECK(violations_of(r, "omega_gamma_bound") >= 1);  // the pull-up from gamma0 = 0
}

TEST_CASE("the file's own original controls do not decide the verdict", "[verify][checks]") {
  // The checker judges the controls it recovers itself (Eq. 9 at the
  // midpoint state, K from the spec): a file whose thrust, bank, alpha were
  // written with another K, or are plain wrong, gets a note, not a refutation.
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  REQUIRE(verify_trajectory(spec, sc, tr).feasible);
  tr.points[4].thrust = 4.0;   // above T_max
  tr.points[7].alpha = -0.01;  // below 0
  tr.points[9].bank = 0.9;     // beyond 45 deg
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK(r.feasible);
  CHECK(violations_of(r, "thrust_bound") == 0);
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("do not fly its segments exactly") != std::string::npos;
  CHECK(noted);
}

TEST_CASE("recovered controls beyond their bounds are reported though Table 4 holds", "[verify][checks]") {
  // A steady straight climb at 12 m/s, just below Table 4's a_hi = 0: Table 4
  // leaves out the induced drag and cos(alpha), so the thrust Eq. 9 needs
  // exceeds T_max (docs/control_bounds.md, "Not guaranteed: T <= T_max").
  const Spec spec;
  Scenario sc;
  const double gamma = 36.3 * 3.14159265358979323846 / 180.0;
  sc.v0 = 12.0;
  sc.gamma0 = gamma;
  sc.xg = 50.0;
  sc.zg = sc.z0 + 50.0 * std::tan(gamma);
  const Trajectory tr = verify_test::straight_line(spec, sc, 12.0);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK(r.geometric_feasible);  // formats.md's constraints (Table 4) hold
  CHECK_FALSE(r.feasible);
  CHECK(violations_of(r, "thrust_bound") == spec.points + 2);
  CHECK(violations_of(r, "alpha_bound") == 0);
  CHECK(violations_of(r, "bank_bound") == 0);
}

TEST_CASE("a simplified control beyond Table 4 is reported", "[verify][checks]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  tr.points[12].y += 1.0;  // a kink: heading rate ~ 0.3 / 0.4 s beyond eps_c
  verify_test::recover(spec, sc, tr);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  CHECK(violations_of(r, "omega_psi_bound") >= 1);
}

TEST_CASE("a wrong time or angle in the file is reported", "[verify][checks]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  tr.points[5].t += 0.01;
  VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  REQUIRE(violations_of(r, "file_t") == 1);
  CHECK(r.violations.size() == 1);
  CHECK(r.violations[0].point == 5);
  tr.points[5].t -= 0.01;
  tr.points[8].omega_psi = 0.01;
  r = verify_trajectory(spec, sc, tr);
  CHECK(violations_of(r, "file_omega_psi") == 1);
  // A heading of +pi written as -pi is the same heading.
  Scenario west = sc;
  west.psi0 = 3.14159265358979323846;
  west.xg = -1;
  CHECK(violations_of(verify_trajectory(spec, west, verify_test::straight_line(spec, west, 8.0)), "file_psi") == 0);
}

TEST_CASE("start and goal must be the scenario's", "[verify][checks]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  Scenario moved = sc;
  moved.y0 = 0.5;
  VerifyReport r = verify_trajectory(spec, moved, tr);
  CHECK_FALSE(r.feasible);
  CHECK(violations_of(r, "start") == 1);
  moved = sc;
  moved.zg = 11;
  r = verify_trajectory(spec, moved, tr);
  CHECK(violations_of(r, "goal") == 1);
}

TEST_CASE("a wrong number of points or a NaN is a structure violation", "[verify][checks]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  Spec other = spec;
  other.points = 20;
  CHECK(violations_of(verify_trajectory(other, sc, tr), "structure") == 1);
  tr.points[3].z = std::nan("");
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  CHECK(violations_of(r, "structure") == 1);
  tr.points.resize(1);
  CHECK_FALSE(verify_trajectory(spec, sc, tr).feasible);
}

TEST_CASE("absurd coordinates are refuted quickly, without a crash", "[verify][checks]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  tr.points[5].x = 1e300;
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK_FALSE(r.feasible);
  CHECK(violations_of(r, "x_bound") == 1);
  CHECK_FALSE(r.flyability.computed);
}

TEST_CASE("an overflowing |d/a| is far outside, never NaN", "[verify][checks]") {
  // Found by fuzz_runtime (tests/fuzz/findings/runtime-denormal-semi-axis-
  // verifier-nan): a denormal semi-axis made exp(inf - inf) = NaN.
  Obstacle o = ball(50, 0, 10, 5);
  o.semi_axes[0] = 1.6e-311;
  const double h = obstacle_log_distance(o, o.center, {0.0, 0.0, 10.0});
  CHECK(std::isinf(h));
  CHECK(h > 0.0);
  // and a point at the centre is still inside
  CHECK(obstacle_log_distance(ball(50, 0, 10, 5), {50, 0, 10}, {50, 0, 10}) < 0.0);
}
