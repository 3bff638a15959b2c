// runtime/tg_recover.c: Eqs. 12-18 and the Newton inversion of Eq. 9.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_verify_helpers.hpp"
#include "verify/flight_model.hpp"
#include "verify/kinematics.hpp"

using namespace trajgen;

TEST_CASE("tg_recover's controls reproduce a, omega_gamma, omega_psi through Eq. 9", "[verify][recover]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::gentle_curve(spec, sc);
  REQUIRE(verify_test::recover(spec, sc, tr) == TG_RECOVER_OK);
  const tg_vehicle veh = verify_test::vehicle_of(spec);
  const int n = static_cast<int>(tr.points.size());
  bool turns = false;
  for (int i = 0; i + 1 < n; ++i) {
    const auto& p = tr.points[i];
    const auto& end = tr.points[i + 1];
    // Eq. 9 at the segment's midpoint state (p carries gamma_i, end gamma_{i+1})
    const double v_mid = 0.5 * (p.v + end.v), gamma_mid = 0.5 * (p.gamma + end.gamma);
    double out[3];
    tg_recover_simplified_controls(&veh, v_mid, gamma_mid, p.thrust, p.bank, p.alpha, out);
    CHECK(std::fabs(out[0] - p.a) <= 1e-10);
    CHECK(std::fabs(out[1] - p.omega_gamma) <= 1e-10);
    CHECK(std::fabs(out[2] - p.omega_psi) <= 1e-10);
    turns = turns || std::fabs(p.omega_psi) > 1e-3;
  }
  CHECK(turns);  // the case really exercises the bank angle
  // The last point repeats the controls of the segment reaching it.
  CHECK(tr.points[n - 1].thrust == tr.points[n - 2].thrust);
  CHECK(tr.points[n - 1].omega_psi == tr.points[n - 2].omega_psi);
  CHECK(tr.points[n - 1].v == tr.points[n - 2].v);
}

TEST_CASE("tg_recover's times and angles follow Eqs. 12-18", "[verify][recover]") {
  const Spec spec;
  const Scenario sc;
  Trajectory tr = verify_test::gentle_curve(spec, sc);
  const Kinematics k = recompute_kinematics(tr, sc);
  for (size_t i = 0; i < tr.points.size(); ++i) {
    CHECK(tr.points[i].t == Approx(k.t[i]).margin(1e-12));
    CHECK(tr.points[i].gamma == Approx(k.gamma[i]).margin(1e-12));
    CHECK(tr.points[i].psi == Approx(k.psi[i]).margin(1e-12));
  }
  CHECK(tr.points[0].gamma == sc.gamma0);
  // Point 3 carries segment 4's controls.
  CHECK(tr.points[3].a == Approx(k.segment[4].a).margin(1e-12));
  CHECK(tr.points[3].omega_gamma == Approx(k.segment[4].omega_gamma).margin(1e-12));
}

TEST_CASE("tg_recover at trim gives the level-flight thrust and alpha", "[verify][recover]") {
  const Spec spec;
  const tg_vehicle veh = verify_test::vehicle_of(spec);
  tg_point pts[3] = {};
  for (int i = 0; i < 3; ++i) { pts[i].x = 10.0 * i; pts[i].z = 10; pts[i].v = 10; }
  REQUIRE(tg_recover(pts, 3, &veh, 0.0, 0.0) == TG_RECOVER_OK);
  const double q = 0.5 * veh.air_density * 100 * veh.wing_area;
  const double a = pts[0].alpha;
  // Lift plus thrust's normal part carries the weight; thrust balances drag.
  CHECK(q * veh.cl_alpha * a + pts[0].thrust * std::sin(a) == Approx(veh.mass * veh.gravity).epsilon(1e-12));
  CHECK(pts[0].thrust * std::cos(a) ==
        Approx(q * (veh.cd0 + veh.k_induced * veh.cl_alpha * veh.cl_alpha * a * a)).epsilon(1e-12));
  CHECK(pts[0].bank == 0.0);
  CHECK(pts[1].t == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("tg_recover names the first segment it cannot recover", "[verify][recover]") {
  const Spec spec;
  const tg_vehicle veh = verify_test::vehicle_of(spec);
  tg_point pts[5] = {};
  for (int i = 0; i < 5; ++i) { pts[i].x = 10.0 * i; pts[i].z = 10; pts[i].v = 9; }
  pts[3].x = pts[2].x;  // segment 3 has zero length
  const int rc = tg_recover(pts, 5, &veh, 0.0, 0.0);
  REQUIRE(rc <= -2);
  CHECK(TG_RECOVER_FAILED_SEGMENT(rc) == 3);
  CHECK(std::isfinite(pts[4].t));
  CHECK(tg_recover(pts, 1, &veh, 0.0, 0.0) == TG_RECOVER_BAD_INPUT);
  CHECK(tg_recover(nullptr, 5, &veh, 0.0, 0.0) == TG_RECOVER_BAD_INPUT);
}

TEST_CASE("tg_recover wraps heading differences through +-pi", "[verify][recover]") {
  const Spec spec;
  const tg_vehicle veh = verify_test::vehicle_of(spec);
  tg_point pts[3] = {};
  // Flying in -x, heading pi, with a small turn that crosses +-pi.
  pts[0].x = 0;   pts[0].y = 0;    pts[0].z = 10; pts[0].v = 10;
  pts[1].x = -10; pts[1].y = 0.1;  pts[1].z = 10; pts[1].v = 10;
  pts[2].x = -20; pts[2].y = -0.1; pts[2].z = 10; pts[2].v = 10;
  tg_recover(pts, 3, &veh, 0.0, 3.14159265358979323846);
  CHECK(std::fabs(pts[0].omega_psi) < 0.02);
  CHECK(std::fabs(pts[1].omega_psi) < 0.05);
}

TEST_CASE("tg_recover's Newton and the verifier's inversion agree over Table 4", "[verify][recover]") {
  // Two independent inversions of Eq. 9: 3x3 Newton in C, closed-form bank
  // plus a scalar Newton in C++. Random first segments whose controls lie
  // inside Table 4.
  const Spec spec;
  const FlightModel model(spec);
  const tg_vehicle veh = verify_test::vehicle_of(spec);
  unsigned long long state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int compared = 0;
  double worst = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double v0 = uniform(8, 12), g0 = uniform(-0.7, 0.7), p0 = uniform(-3.1, 3.1);
    const double v1 = uniform(8, 12), g1 = g0 + uniform(-0.3, 0.1), p1 = p0 + uniform(-0.15, 0.15);
    const double ds = uniform(2, 5);
    tg_point pts[3] = {};
    pts[0].x = 1; pts[0].y = 2; pts[0].z = 20; pts[0].v = v0;
    pts[1].x = pts[0].x + ds * std::cos(g1) * std::cos(p1);
    pts[1].y = pts[0].y + ds * std::cos(g1) * std::sin(p1);
    pts[1].z = pts[0].z + ds * std::sin(g1);
    pts[1].v = v1;
    pts[2] = pts[1];
    pts[2].x += ds;
    const int rc = tg_recover(pts, 3, &veh, g0, p0);
    const SimplifiedControls target{pts[0].a, pts[0].omega_gamma, pts[0].omega_psi};
    // both solve Eq. 9 at the midpoint state
    const double v_mid = 0.5 * (v0 + v1), gamma_mid = 0.5 * (g0 + pts[1].gamma);
    const Table4Bounds b = model.table4(v_mid, gamma_mid);
    const auto inside = [](double x, Interval i) { return x >= i.lo && x <= i.hi; };
    if (!inside(target.a, b.a) || !inside(target.omega_gamma, b.omega_gamma) ||
        !inside(target.omega_psi, b.omega_psi))
      continue;
    REQUIRE(rc == TG_RECOVER_OK);
    OriginalControls u;
    REQUIRE(model.invert(v_mid, gamma_mid, target, u));
    worst = std::max({worst, std::fabs(u.thrust - pts[0].thrust), std::fabs(u.bank - pts[0].bank),
                      std::fabs(u.alpha - pts[0].alpha)});
    ++compared;
  }
  CHECK(compared > 300);
  CHECK(worst < 1e-9);
}
