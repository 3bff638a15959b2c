// Clearance along the segments (segment_clearance, judged) and along the
// flown path (reported): cases with known answers, and the screen against
// brute force.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "test_verify_helpers.hpp"
#include "verify/kinematics.hpp"
#include "verify/path_clearance.hpp"
#include "verify/report_format.hpp"
#include "verify/svg_plot.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

namespace {

constexpr double kPi = 3.14159265358979323846;

Obstacle ball(double x, double y, double z, double radius) {
  Obstacle o;
  o.center = {x, y, z};
  o.semi_axes = {radius, radius, radius};
  o.exponents = {2, 2, 2};
  return o;
}

int violations_of(const VerifyReport& r, const std::string& check) {
  int n = 0;
  for (const auto& v : r.violations) n += v.check == check ? 1 : 0;
  REQUIRE(r.summary_of(check).violated == n);
  return n;
}

// Only segment_clearance fails: the point checks (and the original controls)
// all hold, so it is the new check that refuses the trajectory.
void require_only_segments_fail(const VerifyReport& r) {
  for (const auto& v : r.violations) {
    INFO(v.check << ": " << v.detail);
    CHECK(v.check == "segment_clearance");
  }
  REQUIRE(r.points_feasible);
  REQUIRE(r.geometric_feasible);
  REQUIRE(r.summary_of("clearance").violated == 0);
  REQUIRE_FALSE(r.feasible);
}

// Brute force: min of h over `n` + 1 equally spaced arc fractions.
double brute_min(const StraightSegment& s, const Obstacle& o, int n) {
  double best = INFINITY;
  for (int k = 0; k <= n; ++k) {
    const double tau = static_cast<double>(k) / n;
    best = std::min(best, obstacle_log_distance(o, obstacle_center(o, s.time_at(tau)), s.point_at(tau)));
  }
  return best;
}

}  // namespace

TEST_CASE("the segment time law is constant acceleration from v_{i-1} to v_i", "[verify][segments]") {
  StraightSegment s{{0, 0, 10}, {3, 4, 10}, 2.0, 0, 8.0, 11.0};
  const double ds = 5.0;
  s.dt = 2 * ds / (s.v0 + s.v1);
  const double accel = (s.v1 - s.v0) / s.dt;
  CHECK(s.time_at(0.0) == 2.0);
  CHECK(std::fabs(s.time_at(1.0) - (2.0 + s.dt)) < 1e-15);
  for (double tau : {0.1, 0.25, 0.5, 0.9}) {
    const double t = s.time_at(tau) - s.t0;
    // Distance flown at constant acceleration equals the arc fraction.
    CHECK(std::fabs(s.v0 * t + 0.5 * accel * t * t - tau * ds) < 1e-12);
  }
  // Equal speeds: uniform in time.
  const StraightSegment u{{0, 0, 0}, {1, 0, 0}, 0.0, 0.125, 8.0, 8.0};
  CHECK(std::fabs(u.time_at(0.3) - 0.3 * 0.125) < 1e-16);
}

TEST_CASE("a segment that cuts an obstacle's clearance between two clear points is refused", "[verify][segments]") {
  const Spec spec;
  Scenario sc;
  // The straight line at 8 m/s: every check holds without obstacles.
  const Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  REQUIRE(verify_trajectory(spec, sc, tr).feasible);
  // P_15 and P_16 sit at x = 48.39 and 51.61 m. A ball of radius 1 whose
  // centre is 1.2 m off the line at x = 50.0041 (not at a sample: the
  // refinement must find it): the points are 1.9 m away (outside the
  // clearance radius e^{0.35} = 1.42 m), the segment passes at 1.2 m.
  const double xc = 50.0041;
  sc.obstacles.push_back(ball(xc, 1.2, 10, 1.0));
  REQUIRE(tr.points[15].x < xc);
  REQUIRE(tr.points[16].x > xc);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  require_only_segments_fail(r);
  REQUIRE(violations_of(r, "segment_clearance") == 1);
  const Violation& v = r.violations.front();
  CHECK(v.point == 16);  // segment 16: P_15 to P_16
  CHECK(v.obstacle == 0);
  // Known minimum: h = ln(1.2^2) at x = xc.
  const double expected = spec.clearance - 2.0 * std::log(1.2);
  CHECK(std::fabs(v.amount - expected) < 1e-9);
  CHECK(std::fabs(r.min_segment_margin + expected) < 1e-9);
  REQUIRE(v.located);
  CHECK(std::fabs(v.position[0] - xc) < 1e-4);
  CHECK(std::fabs(v.time - xc / 8.0) < 1e-5);
  // Plain sampling at 256 per segment would be off by ~1e-5 here.
  CHECK(r.min_segment_exact);
  CHECK(r.min_segment_segment == 16);
  // The points themselves are clear by a margin.
  CHECK(r.min_clearance_margin > 0.5);
  // The text report says why.
  const std::string text = format_report_text(r);
  CHECK(text.find("all along the segments; every check at the points holds") != std::string::npos);
  CHECK(text.find("segment 16 (P_15 to P_16)") != std::string::npos);

  // Moved 0.3 m further out (1.5 m: outside 1.42 m), it passes.
  Scenario far = sc;
  far.obstacles[0].center[1] = 1.5;
  const VerifyReport ok = verify_trajectory(spec, far, tr);
  CHECK(ok.feasible);
  CHECK(std::fabs(ok.min_segment_margin - (2.0 * std::log(1.5) - spec.clearance)) < 1e-9);
}

TEST_CASE("a moving obstacle crossing a segment between two point times is refused", "[verify][segments]") {
  const Spec spec;
  Scenario sc;
  const Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  // The vehicle is at x = 50 at t* = 6.25 s, between t_15 = 6.05 s and
  // t_16 = 6.45 s. A ball of radius 1, 1 m above the line, flies along +y at
  // 30 m/s and crosses x = 50, y = 0 at t*: at t_15 and t_16 it is 6 m to
  // either side (clear), at t* it touches the vehicle (h = ln 1 = 0).
  const double t_star = 50.0 / 8.0, speed = 30.0;
  Obstacle o = ball(50, -speed * t_star, 11, 1.0);
  o.moving = true;
  o.speed = speed;
  o.heading = kPi / 2;
  o.path_angle = 0;
  sc.obstacles.push_back(o);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  REQUIRE(r.t[15] < t_star);
  REQUIRE(r.t[16] > t_star);
  require_only_segments_fail(r);
  REQUIRE(violations_of(r, "segment_clearance") == 1);
  const Violation& v = r.violations.front();
  CHECK(v.point == 16);
  CHECK(std::fabs(v.amount - spec.clearance) < 1e-9);  // h = 0 exactly at t*
  CHECK(std::fabs(v.time - t_star) < 1e-6);
  // Taken at a fixed time instead of the sample's own (the segment's start),
  // the obstacle would be 6 m away: the same segment is clear then.
  Scenario frozen = sc;
  frozen.obstacles[0].moving = false;
  frozen.obstacles[0].center = obstacle_center(o, r.t[15]);
  CHECK(verify_trajectory(spec, frozen, tr).summary_of("segment_clearance").violated == 0);

  // The flown path (trim: the plan itself) goes through the body's
  // surface: min h = 0 at t*, from the flown path at the obstacle's true times.
  REQUIRE(r.flown.computed);
  CHECK(std::fabs(r.flown.min_h) < 1e-7);
  CHECK(std::fabs(r.flown.min_time - t_star) < 1e-5);
  CHECK(r.flown.min_segment == 16);
}

TEST_CASE("the flown path's minimum and entry on a straight level flight past a sphere", "[verify][segments]") {
  const Spec spec;
  Scenario sc;
  sc.v0 = 9.0;
  // Straight at trim (9 m/s): the flown path is the line itself (Ad ~ 1e-13),
  // at x = 9 t. A sphere of radius 1 at (50.0041, 1.5, 10): min h = ln 1.5^2
  // at t = 50.0041 / 9, never inside.
  const Trajectory tr = verify_test::straight_line(spec, sc, 9.0);
  const double xc = 50.0041;
  sc.obstacles.push_back(ball(xc, 1.5, 10, 1.0));
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  REQUIRE(r.flown.computed);
  REQUIRE(r.flyability.max_deviation < 1e-7);
  CHECK(std::fabs(r.flown.min_h - 2.0 * std::log(1.5)) < 1e-8);
  CHECK(std::fabs(r.flown.min_time - xc / 9.0) < 1e-5);
  CHECK(std::fabs(r.flown.min_position[0] - xc) < 1e-4);
  CHECK(r.flown.min_obstacle == 0);
  CHECK_FALSE(r.flown.enters);
  CHECK(r.flown.judgement().rfind("flown: clear", 0) == 0);
  CHECK(format_report_text(r).find("flown: clear (min h = 0.81093") != std::string::npos);

  // Radius 2: the flown path enters the body where its distance is 2,
  // 9 |t - t*| = sqrt(4 - 1.5^2), and is deepest at h = ln (1.5/2)^2.
  Scenario big = sc;
  big.obstacles[0].semi_axes = {2, 2, 2};
  const VerifyReport b = verify_trajectory(spec, big, tr);
  REQUIRE(b.flown.computed);
  CHECK(b.flown.enters);
  CHECK(std::fabs(b.flown.min_h - 2.0 * std::log(0.75)) < 1e-8);
  const double entry = (xc - std::sqrt(4.0 - 2.25)) / 9.0;
  CHECK(std::fabs(b.flown.entry_time - entry) < 1e-8);
  CHECK(b.flown.entry_obstacle == 0);
  CHECK(b.flown.entry_segment == 16);  // x = 48.68: on segment 16 (48.39 ... 51.61)
  const std::string text = format_report_text(b);
  CHECK(text.find("flown: enters obstacle 0 at t = 5.409") != std::string::npos);
  // Not the verdict's business: the verdict is made of the checks.
  CHECK_FALSE(b.feasible);
  CHECK(b.summary_of("clearance").violated > 0);
}

TEST_CASE("a far obstacle is screened, and the report says the minimum is a bound", "[verify][segments]") {
  const Spec spec;
  Scenario sc;
  sc.obstacles.push_back(ball(50, 40, 10, 3));
  const Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  CHECK(r.feasible);
  CHECK(r.segment_pairs == spec.points + 1);
  CHECK(r.segment_pairs_screened == spec.points + 1);
  CHECK(r.summary_of("segment_clearance").evaluated == spec.points + 1);
  CHECK_FALSE(r.min_segment_exact);
  CHECK(r.min_segment_margin == kSegmentScreenMargin);
  // The flown path's pairs are screened too.
  CHECK(r.flown.pairs_screened == spec.points + 1);
  CHECK_FALSE(r.flown.min_exact);
  CHECK(format_report_text(r).find("h - eps_s > 1 everywhere") != std::string::npos);
}

TEST_CASE("the screen never skips a pair whose true minimum is below its level", "[verify][segments]") {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  int screened = 0, tight_screened = 0, kept_far = 0, refined_worse = 0, bold_caught = 0;
  const int cases = 3000;
  for (int c = 0; c < cases; ++c) {
    StraightSegment s;
    s.from = {uni(-10, 10), uni(-10, 10), uni(-10, 10)};
    // Half of them nearly along x, as the paper's segments are.
    const double side = unit(rng) < 0.5 ? 0.3 : 8.0;
    s.to = {s.from[0] + uni(-8, 8), s.from[1] + uni(-side, side), s.from[2] + uni(-side, side)};
    const double ds = std::sqrt((s.to[0] - s.from[0]) * (s.to[0] - s.from[0]) +
                                (s.to[1] - s.from[1]) * (s.to[1] - s.from[1]) +
                                (s.to[2] - s.from[2]) * (s.to[2] - s.from[2]));
    s.v0 = uni(1, 15);
    s.v1 = uni(1, 15);
    s.t0 = uni(0, 10);
    s.dt = 2 * ds / (s.v0 + s.v1);
    Obstacle o;
    for (int k = 0; k < 3; ++k) {
      o.semi_axes[k] = uni(0.3, 6);
      o.exponents[k] = unit(rng) < 0.3 ? 2.0 : uni(2, 30);
    }
    o.moving = unit(rng) < 0.6;
    if (o.moving) {
      o.speed = uni(0, 60);
      o.heading = uni(-kPi, kPi);
      o.path_angle = uni(-kPi / 2, kPi / 2);
    }
    // Centre near the segment, where it is at the segment's mid time.
    const Vec3 mid = s.point_at(uni(0, 1));
    const double reach = uni(0, 3 * std::max({o.semi_axes[0], o.semi_axes[1], o.semi_axes[2]}) + 4);
    const Vec3 where = {mid[0] + uni(-reach, reach), mid[1] + uni(-reach, reach), mid[2] + uni(-reach, reach)};
    o.center = where;
    const Vec3 drift = obstacle_center(o, s.t0 + 0.5 * s.dt);
    for (int k = 0; k < 3; ++k) o.center[k] = 2 * where[k] - drift[k];
    const double level = uni(0.0, 3.0);
    const double truth = brute_min(s, o, 5000);
    const bool far = screen_far(o, segment_box(s), s.t0, s.t0 + s.dt, level);
    INFO("case " << c << ": level " << level << ", brute-force min h " << truth);
    if (far) {
      ++screened;
      REQUIRE(truth > level);  // the property
      if (truth < level + 1.0) ++tight_screened;
    } else if (truth > level + 2.0) {
      ++kept_far;
    }
    // The refined minimum is at least as low as dense brute force.
    const SegmentMinimum m = segment_minimum(s, o);
    if (m.h > truth + 1e-9) ++refined_worse;
    // ... and is a value h takes there.
    CHECK(m.h == obstacle_log_distance(o, obstacle_center(o, m.t), m.position));
    // Teeth: a screen half a unit too bold would be caught by this test.
    if (screen_far(o, segment_box(s), s.t0, s.t0 + s.dt, level - 0.5) && truth <= level) ++bold_caught;
  }
  INFO("screened " << screened << " (" << tight_screened << " within 1 of the level), kept although far "
                   << kept_far << ", a bolder screen caught " << bold_caught << " times");
  // The test must be able to fail: many pairs are screened, some of them
  // close to the level, and the screen is not trivially permissive.
  CHECK(screened > cases / 5);
  CHECK(tight_screened > 20);
  CHECK(kept_far > 0);
  CHECK(bold_caught > 10);
  CHECK(refined_worse == 0);
}

TEST_CASE("check's JSON and the SVG carry the segments and the flown path", "[verify][segments]") {
  const Spec spec;
  Scenario sc;
  const Trajectory tr = verify_test::straight_line(spec, sc, 8.0);
  sc.obstacles.push_back(ball(50.0041, 1.2, 10, 1.0));
  const VerifyReport r = verify_trajectory(spec, sc, tr);
  const nlohmann::json j = report_to_json(r);
  CHECK(j.at("feasible") == false);
  CHECK(j.at("points_feasible") == true);
  CHECK(j.at("checks").at("segment_clearance").at("violated") == 1);
  CHECK(j.at("segment_clearance").at("segment") == 16);
  CHECK(j.at("segment_clearance").at("exact") == true);
  CHECK(j.at("flown").at("computed") == true);
  CHECK(j.at("flown").at("clear") == true);
  CHECK(j.at("flown").at("min_obstacle") == 0);
  CHECK(j.at("flown").at("judgement").get<std::string>().rfind("flown: clear", 0) == 0);
  CHECK_FALSE(j.contains("min_margin_between_points"));
  const std::string svg = render_svg_plot(spec, sc, tr);
  CHECK(svg.find("class=\"flown\"") != std::string::npos);
  CHECK(svg.find("class=\"segment-violation\"") != std::string::npos);
  CHECK(svg.find("flown path (Eq. 1)") != std::string::npos);
}
