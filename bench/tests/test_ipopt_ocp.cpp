// The Ipopt peer on the collocated OCP (bench/ipopt/ocp_nlp.hpp): its
// derivatives against central differences of its own values (gradient,
// Jacobian, and the Hessian of the Lagrangian against differences of
// sigma grad f + J' lambda, assembled independently of the node blocks the
// Hessian is built from); its rows against the runtime's
// tg_ocp_node_control_rows; and Ipopt on scenarios without obstacles, whose
// answer its own check accepts and which is straight level flight when the
// start points at the goal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dense_check.hpp"
#include "ipopt/ocp_nlp.hpp"
#include "ipopt/solve_ocp_with_ipopt.hpp"
#include "spec/ocp_geometric_view.hpp"

using namespace trajgen;
using namespace trajgen::ipopt;
using namespace trajgen::ipopt::test;

namespace {

OcpSpec ocp_spec(int nodes) {
  OcpSpec s = load_ocp_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json");
  s.nodes = nodes;
  return s;
}

bool has_moving(const Scenario& s) {
  return std::any_of(s.obstacles.begin(), s.obstacles.end(), [](const Obstacle& o) { return o.moving; });
}

// The cold start moved off the line (states, controls and t_f), so that no
// derivative is zero by accident; every function finite and moderate.
std::vector<double> test_point(const OcpNlp& nlp, unsigned long long seed) {
  unsigned long long state = seed * 2654435761ULL + 977ULL;
  auto uniform = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  };
  std::vector<double> z = nlp.cold_start();
  for (int i = 0; i < nlp.nodes(); ++i) {
    for (int k = 0; k < 3; ++k) z[static_cast<size_t>(nlp.state_index(i, k))] += 2.0 * uniform();
    z[static_cast<size_t>(nlp.state_index(i, TG_OCP_V))] = 10.0 + 1.5 * uniform();
    z[static_cast<size_t>(nlp.state_index(i, TG_OCP_GAMMA))] += 0.2 * uniform();
    z[static_cast<size_t>(nlp.state_index(i, TG_OCP_PSI))] += 0.3 * uniform();
    z[static_cast<size_t>(nlp.control_index(i, TG_OCP_A))] = 0.5 * uniform();
    z[static_cast<size_t>(nlp.control_index(i, TG_OCP_WG))] = 0.2 * uniform();
    z[static_cast<size_t>(nlp.control_index(i, TG_OCP_WP))] = 0.3 * uniform();
  }
  z[static_cast<size_t>(nlp.tf_index())] += 0.7;
  return z;
}

}  // namespace

TEST_CASE("OCP NLP: gradient, Jacobian and Hessian against central differences", "[ipopt][ocp][derivatives]") {
  const OcpSpec spec = ocp_spec(8);  // small N: dense differences stay quick; the formulas do not depend on N
  const Spec rules = geometric_view(spec);
  for (unsigned long long seed : {3ULL, 11ULL}) {
    const Scenario scenario = random_scenario_valid(seed, rules);
    REQUIRE(has_moving(scenario));  // t_f reaches the clearance and the cost through the node times
    OcpNlp nlp(spec, scenario);
    const std::vector<double> z = test_point(nlp, seed);
    require_derivatives_match([&] { return OcpNlp(spec, scenario); }, z,
                              [&](int c) { return 1e-5 * std::max(1.0, std::fabs(z[static_cast<size_t>(c)])); });
    // Each Hessian entry once (Ipopt would add duplicates; the node blocks share only t_f's diagonal).
    std::vector<std::pair<int, int>> entries;
    for (int e = 0; e < nlp.hessian_nonzeros(); ++e)
      entries.emplace_back(nlp.hessian_rows()[static_cast<size_t>(e)], nlp.hessian_cols()[static_cast<size_t>(e)]);
    std::sort(entries.begin(), entries.end());
    REQUIRE(std::adjacent_find(entries.begin(), entries.end()) == entries.end());
  }
}

TEST_CASE("OCP NLP: the node blocks of the Lagrangian add up to sigma grad f + J' lambda", "[ipopt][ocp][derivatives]") {
  const OcpSpec spec = ocp_spec(30);
  const Spec rules = geometric_view(spec);
  const Scenario scenario = random_scenario_valid(5, rules);
  OcpNlp nlp(spec, scenario);
  const std::vector<double> z = test_point(nlp, 5);
  std::vector<double> lambda(static_cast<size_t>(nlp.constraints()));
  for (size_t r = 0; r < lambda.size(); ++r) lambda[r] = std::cos(0.9 * static_cast<double>(r));
  REQUIRE(nlp.set_point(z.data()));
  const std::vector<double> whole = lagrangian_gradient(nlp, 1.3, lambda);
  // The D part of the defects is linear and not in the node blocks: add D' lambda.
  std::vector<double> sum(whole.size(), 0.0);
  for (int i = 0; i < nlp.nodes(); ++i)
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < nlp.nodes(); ++j)
        sum[static_cast<size_t>(nlp.state_index(j, k))] +=
            lambda[static_cast<size_t>(nlp.defect_row(i, k))] * nlp.grid().d[static_cast<size_t>(i * nlp.nodes() + j)];
  for (int i = 0; i < nlp.nodes(); ++i) {
    double local[10], g[10];
    for (int l = 0; l < 6; ++l) local[l] = z[static_cast<size_t>(nlp.state_index(i, l))];
    for (int l = 0; l < 3; ++l) local[6 + l] = z[static_cast<size_t>(nlp.control_index(i, l))];
    local[9] = z[static_cast<size_t>(nlp.tf_index())];
    nlp.node_lagrangian_gradient(i, local, 1.3, lambda.data(), g);
    for (int l = 0; l < 6; ++l) sum[static_cast<size_t>(nlp.state_index(i, l))] += g[l];
    for (int l = 0; l < 3; ++l) sum[static_cast<size_t>(nlp.control_index(i, l))] += g[6 + l];
    sum[static_cast<size_t>(nlp.tf_index())] += g[9];
  }
  for (size_t c = 0; c < whole.size(); ++c) {
    INFO("variable " << c);
    REQUIRE(sum[c] == Approx(whole[c]).epsilon(1e-10).margin(1e-9));
  }
}

TEST_CASE("OCP NLP: the control rows are tg_ocp_node_control_rows's set, as smooth rows", "[ipopt][ocp]") {
  const OcpSpec spec = ocp_spec(30);
  OcpNlp nlp(spec, paper_endpoints());
  const std::vector<double> z = test_point(nlp, 7);
  REQUIRE(nlp.set_point(z.data()));
  std::vector<double> g(static_cast<size_t>(nlp.constraints()));
  nlp.constraint_values(g.data());
  int exact_rows_bind = 0;
  for (int i = 0; i < nlp.nodes(); ++i) {
    double rows[6];
    tg_ocp_node_control_rows(&nlp.params(), z.data() + nlp.state_index(i, 0), z.data() + nlp.control_index(i, 0), rows,
                             nullptr, nullptr);
    for (int r = 0; r < 6; ++r) {
      double mine = g[static_cast<size_t>(nlp.control_row(i, r))];
      if (r < 2) {
        const double exact = g[static_cast<size_t>(nlp.control_row(i, 6 + r))];
        exact_rows_bind += exact > mine;
        mine = std::max(mine, exact);
      }
      REQUIRE(mine == rows[r]);
    }
  }
  REQUIRE(exact_rows_bind > 0);  // the point exercises the exact-thrust rows
}

TEST_CASE("Ipopt on the OCP without obstacles: its own check accepts the answer; aligned: straight level flight",
          "[ipopt][ocp][solve]") {
  const OcpSpec spec = ocp_spec(30);
  Scenario aligned = paper_endpoints();  // (0, 0, 10) at 8 m/s along +x to (100, 0, 10)
  {
    OcpNlp nlp(spec, aligned);
    const OcpIpoptAnswer a = solve_ocp_with_ipopt(nlp, {{"max_cpu_time", "60.0"}});
    INFO(a.run.status_word << " after " << a.run.iterations << " iterations");
    REQUIRE(a.check.feasible);
    REQUIRE(a.check.cost < 1e-6);  // on the reference line: y = y_d, z = z_d, no obstacles
    // Ipopt leaves the start (the optimum itself) for the interior of the
    // control rows and comes back to within its tolerance: the cost is flat
    // there (z off by 1e-5 costs 1e-9), so "straight" is to 1e-4, where a turn
    // or climb would be 1e-1.
    for (int i = 0; i < nlp.nodes(); ++i) {
      REQUIRE(std::fabs(a.z[static_cast<size_t>(nlp.state_index(i, TG_OCP_Y))]) < 1e-4);
      REQUIRE(std::fabs(a.z[static_cast<size_t>(nlp.state_index(i, TG_OCP_Z))] - 10.0) < 1e-4);
      REQUIRE(std::fabs(a.z[static_cast<size_t>(nlp.state_index(i, TG_OCP_GAMMA))]) < 1e-4);
      REQUIRE(std::fabs(a.z[static_cast<size_t>(nlp.state_index(i, TG_OCP_PSI))]) < 1e-4);
    }
    const nlohmann::json file = ocp_trajectory_json(nlp, a, "ipopt_cold");
    REQUIRE(file.at("status") == "feasible");
    REQUIRE(file.at("points").size() == 31u);
    REQUIRE(file.at("points").at(0).at("t") == 0.0);
    REQUIRE(file.at("points").at(30).at("t").get<double>() == Approx(file.at("final_time").get<double>()).epsilon(1e-15));
  }
  Scenario offset = paper_endpoints();  // the goal 20 m to the side and 5 m up: a turn and a climb
  offset.yg = 20;
  offset.zg = 15;
  {
    OcpNlp nlp(spec, offset);
    const OcpIpoptAnswer a = solve_ocp_with_ipopt(nlp, {{"max_cpu_time", "60.0"}});
    INFO(a.run.status_word << " after " << a.run.iterations << " iterations");
    REQUIRE(a.check.feasible);
    REQUIRE(a.check.defect_max <= spec.scp.defect_tolerance);
    REQUIRE(a.z[static_cast<size_t>(nlp.state_index(30, TG_OCP_Y))] == 20.0);  // the goal, a fixed variable
  }
}

TEST_CASE("OCP check: a violated row is found and named", "[ipopt][ocp]") {
  const OcpSpec spec = ocp_spec(30);
  OcpNlp nlp(spec, paper_endpoints());
  std::vector<double> z = nlp.cold_start();
  REQUIRE(nlp.check(z).feasible);  // the straight line at the start speed: no defect, controls 0
  std::vector<double> bent = z;
  bent[static_cast<size_t>(nlp.state_index(15, TG_OCP_Y))] += 1e-3;  // a defect, no bound
  OcpCheck c = nlp.check(bent);
  REQUIRE(!c.feasible);
  REQUIRE(c.defect_max > 1e-4);
  std::vector<double> fast = z;
  fast[static_cast<size_t>(nlp.control_index(3, TG_OCP_A))] = 50;  // beyond Table 4 and the thrust
  c = nlp.check(fast);
  REQUIRE(!c.feasible);
  REQUIRE(c.control > 1);
}
