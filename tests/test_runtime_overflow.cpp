// The paper's start can put points so deep inside a high-exponent obstacle
// that exp(1/S) overflows a double. Nothing non-finite may reach the QP:
// every value of every subproblem is checked through the observer, on the
// Monte Carlo scenarios whose start overflows.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "test_runtime_support.hpp"
extern "C" {
#include "tg_qp.h"
}

using namespace trajgen;

namespace {

// min over the start's points and the obstacles of S_j(P_i, t_i), with the
// paper's start (x equally spaced, y and z on the line, v = v_min) and its
// times at constant v_min.
double smallest_start_level(const Spec& spec, const Scenario& s) {
  const int n = spec.points;
  double smallest = INFINITY;
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / (n + 1);
    const double p[3] = {s.x0 + f * (s.xg - s.x0), s.y0 + f * (s.yg - s.y0), s.z0 + f * (s.zg - s.z0)};
    const double dist = std::sqrt((p[0] - s.x0) * (p[0] - s.x0) + (p[1] - s.y0) * (p[1] - s.y0) +
                                  (p[2] - s.z0) * (p[2] - s.z0));
    const double t = dist / spec.state_bounds.v.lo;
    for (const auto& o : s.obstacles) {
      const auto c = o.center_at(t);
      double level = 0.0;
      for (int k = 0; k < 3; ++k) level += std::pow(std::fabs((p[k] - c[k]) / o.semi_axes[k]), o.exponents[k]);
      smallest = std::min(smallest, level);
    }
  }
  return smallest;
}

struct Watch {
  int qps = 0;
  int non_finite = 0;
};

void check_all_finite(void* ctx, const double* P, const double* q, const double* A, const double* b,
                      const double* G, const double* h, const double*, int) {
  auto* w = static_cast<Watch*>(ctx);
  ++w->qps;
  auto count = [&](const double* v, int size) {
    for (int k = 0; k < size; ++k) w->non_finite += !std::isfinite(v[k]);
  };
  count(P, TG_QP_P_NNZ);
  count(q, TG_QP_N);
  count(A, TG_QP_A_NNZ);
  count(b, TG_QP_P);
  count(G, TG_QP_G_NNZ);
  count(h, TG_QP_M);
}

}  // namespace

TEST_CASE("no inf or NaN reaches the QP from starts where exp(1/S) overflows", "[runtime]") {
  const Spec spec = rt_test::default_spec();
  int overflowing = 0, feasible = 0;
  for (unsigned long long seed = 1; seed <= 100 && overflowing < 6; ++seed) {
    const Scenario s = random_scenario_valid(seed, spec);
    if (!(1.0 / smallest_start_level(spec, s) > 709.8)) continue;  // exp would overflow
    ++overflowing;
    rt_test::CScenario c = rt_test::to_c(s);
    std::vector<tg_point> pts(static_cast<size_t>(tg_points() + 2));
    tg_solve_info info{};
    Watch watch;
    const int status = tg_solve(&c.sc, pts.data(), &info, &check_all_finite, &watch);
    INFO("seed " << seed << ": " << tg_status_name(status));
    CHECK(watch.qps == info.iterations);
    CHECK(watch.non_finite == 0);
    for (const auto& p : pts) CHECK((std::isfinite(p.x) && std::isfinite(p.v) && std::isfinite(p.thrust)));
    feasible += status == TG_STATUS_FEASIBLE;
  }
  // problem.md: such starts are common in the Monte Carlo draw. Of the six
  // (seeds 1, 14, 20, 33, 60, 71), 1 and 71 end at iteration_limit since the
  // control bounds hold at the midpoint state too (issue 8; 71 failed before).
  REQUIRE(overflowing >= 3);
  CHECK(feasible >= overflowing - 2);
}
