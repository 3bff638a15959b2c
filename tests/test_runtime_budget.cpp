// The interior-point budget (tg_scp_settings.qp_iteration_budget): a solve
// stopped by it spends no more than the budget, returns a verified point or
// a non-feasible status, never a false claim; a budget it does not reach
// changes nothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "test_runtime_support.hpp"

using namespace trajgen;

namespace {

struct Run {
  int status;
  tg_solve_info info;
  std::vector<tg_point> points;
};

Run solve(const Scenario& s, int budget) {
  tg_scp_settings set;
  tg_default_settings(&set);
  set.qp_iteration_budget = budget;
  rt_test::CScenario c = rt_test::to_c(s);
  std::vector<double> ws(tg_workspace_size() / sizeof(double) + 1);
  Run r{0, {}, std::vector<tg_point>(static_cast<std::size_t>(tg_points() + 2))};
  r.status = tg_solve_with(ws.data(), ws.size() * sizeof(double), &set, &c.sc, r.points.data(), &r.info, nullptr,
                           nullptr);
  return r;
}

}  // namespace

TEST_CASE("a solve stopped by its interior-point budget never claims falsely", "[runtime][budget]") {
  const Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  // The hardest of the first 30 Monte Carlo scenarios (most IPM iterations).
  Scenario hardest;
  int most = -1;
  for (unsigned long long seed = 1; seed <= 30; ++seed) {
    const Scenario s = random_scenario_valid(seed, spec);
    const Run r = solve(s, 0);
    if (r.info.qp_iterations > most) most = r.info.qp_iterations, hardest = s;
  }
  REQUIRE(most > 100);
  int stopped_short = 0;
  for (const int budget : {1, 15, 40, most / 4, most / 2, most - 1}) {
    const Run r = solve(hardest, budget);
    INFO("budget " << budget << ": " << tg_status_name(r.status) << ", " << r.info.qp_iterations
                   << " IPM iterations in " << r.info.iterations << " QPs");
    CHECK(r.info.qp_iterations <= budget);
    CHECK((r.status == TG_STATUS_FEASIBLE || r.status == TG_STATUS_ITERATION_LIMIT));
    if (r.status == TG_STATUS_FEASIBLE) {
      const VerifyReport report = verify_trajectory(spec, hardest, rt_test::to_trajectory(r.points, r.info));
      CHECK(report.feasible);  // points and segments
    }
    stopped_short += r.status != TG_STATUS_FEASIBLE;
  }
  CHECK(stopped_short >= 1);  // the small budgets really stop it
}

TEST_CASE("a budget the solve does not reach changes nothing", "[runtime][budget]") {
  const Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  for (unsigned long long seed = 1; seed <= 5; ++seed) {
    const Scenario s = random_scenario_valid(seed, spec);
    const Run free = solve(s, 0);
    // room for one more QP at its own limit, so no QP is ever cut short
    const Run roomy = solve(s, free.info.qp_iterations + 100);
    INFO("seed " << seed);
    CHECK(roomy.status == free.status);
    CHECK(roomy.info.cost == free.info.cost);
    CHECK(roomy.info.qp_iterations == free.info.qp_iterations);
  }
}
