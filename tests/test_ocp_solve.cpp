// The OCP's SCP loop (runtime/ocp/tg_ocp_solve.c) with generated/ocp_n30:
// straight level flight, the known optimum without obstacles, found from a
// bent warm start; cold and warm solves of Monte Carlo scenarios whose
// "feasible" is re-verified here from the returned nodes alone (the host's
// LGL grid and clearance, the dynamics written out again); a solve that
// cannot be feasible says so; same bits on a repeated solve. The hidden
// case [.measure] is the measurement of docs/ocp.md (seeds 1..20).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <tuple>
#include <vector>

extern "C" {
#include "tg_ocp_solve.h"
#include "tg_runtime.h"
}
#include "host/runtime_abi.hpp"
#include "ocp/lgl.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "verify/path_clearance.hpp"

// The geometric ascent_n30 runtime (tg_runtime_test) for the warm starts;
// its tg_names.h cannot share this translation unit with ocp_n30's.
extern "C" {
size_t ascent_n30_workspace_size(void);
int ascent_n30_solve_with(void* ws, size_t bytes, const tg_scp_settings* settings, const tg_scenario* sc,
                          tg_point* points, tg_solve_info* info, tg_qp_observer observer, void* ctx);
}

namespace {

using trajgen::Scenario;

struct Result {
  std::vector<tg_point> nodes = std::vector<tg_point>(TG_OCP_NODES);
  tg_ocp_info info{};
};

int solve(const tg_scenario& sc, const tg_point* warm, int n_warm, Result& out, const tg_ocp_settings* s = nullptr) {
  static std::vector<double> ws(tg_ocp_workspace_size() / sizeof(double) + 1);
  return tg_ocp_solve_with(ws.data(), ws.size() * sizeof(double), s, &sc, warm, n_warm, out.nodes.data(), &out.info);
}

std::vector<tg_point> geometric(const tg_scenario& sc, tg_solve_info& info) {
  static std::vector<double> ws(ascent_n30_workspace_size() / sizeof(double) + 1);
  std::vector<tg_point> pts(32);
  ascent_n30_solve_with(ws.data(), ws.size() * sizeof(double), nullptr, &sc, pts.data(), &info, nullptr, nullptr);
  return pts;
}

// The geometric answer a warm start begins from; the scenarios used have one.
std::vector<tg_point> feasible_geometric(const tg_scenario& sc) {
  tg_solve_info info{};
  std::vector<tg_point> pts = geometric(sc, info);
  REQUIRE(info.status == TG_STATUS_FEASIBLE);
  return pts;
}

const trajgen::Spec& geometric_spec() {
  static const trajgen::Spec s = trajgen::load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  return s;
}
const trajgen::OcpSpec& ocp_spec() {
  static const trajgen::OcpSpec s = trajgen::load_ocp_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json");
  return s;
}

// Eq. 8, written out again.
std::array<double, 6> dynamics(const tg_point& p) {
  return {p.v * std::cos(p.psi) * std::cos(p.gamma), p.v * std::sin(p.psi) * std::cos(p.gamma), p.v * std::sin(p.gamma),
          p.a, p.omega_gamma, p.omega_psi};
}
std::array<double, 6> state(const tg_point& p) { return {p.x, p.y, p.z, p.v, p.gamma, p.psi}; }

// formats.md's claim for OCP files, judged from the nodes alone with the
// host's numbers: the LGL grid of generator/ocp/lgl.hpp, the host's
// obstacle clearance, the spec's bounds. Returns the largest defect; every
// other check is a CHECK.
double verify_feasible(const Scenario& s, const Result& r) {
  const trajgen::OcpSpec& spec = ocp_spec();
  const trajgen::ocp::LglGrid g = trajgen::ocp::lgl_grid(spec.nodes);
  const int n = spec.nodes + 1;
  const double tf = r.info.final_time, tol = 1e-6;
  REQUIRE(static_cast<int>(r.nodes.size()) == n);
  CHECK(tf >= spec.final_time.lo - tol);
  CHECK(tf <= spec.final_time.hi + tol);
  const tg_point& p0 = r.nodes[0];
  const double start[6] = {s.x0, s.y0, s.z0, s.v0, s.gamma0, s.psi0};
  for (int k = 0; k < 6; ++k) CHECK(std::abs(state(p0)[k] - start[k]) <= tol);
  CHECK(std::abs(r.nodes[n - 1].x - s.xg) <= tol);
  CHECK(std::abs(r.nodes[n - 1].y - s.yg) <= tol);
  CHECK(std::abs(r.nodes[n - 1].z - s.zg) <= tol);
  const auto& b = spec.state_bounds;
  double defect_max = 0.0;
  for (int i = 0; i < n; ++i) {
    const tg_point& p = r.nodes[i];
    CHECK(std::abs(p.t - tf * (g.nodes[i] + 1.0) / 2.0) <= 1e-9 * (1.0 + tf));
    CHECK(p.x >= b.x.lo - tol);
    CHECK(p.x <= b.x.hi + tol);
    CHECK(p.y >= b.y.lo - tol);
    CHECK(p.y <= b.y.hi + tol);
    CHECK(p.z >= b.z.lo - tol);
    CHECK(p.z <= b.z.hi + tol);
    CHECK(p.v >= b.v.lo - tol);
    CHECK(p.v <= b.v.hi + tol);
    CHECK(std::abs(p.gamma) <= b.gamma.hi + tol);
    for (const trajgen::Obstacle& o : s.obstacles) {
      const double h = trajgen::obstacle_clearance(o, {p.x, p.y, p.z}, p.t);
      CHECK(h - trajgen::clearance_level(o, spec.clearance, spec.standoff) >= -tol);
    }
    // the recovered original controls within their bounds
    CHECK(p.thrust >= -tol);
    CHECK(p.thrust <= spec.control_bounds.thrust.hi + tol);
    CHECK(std::abs(p.bank) <= spec.control_bounds.bank.hi + tol);
    CHECK(p.alpha >= -tol);
    CHECK(p.alpha <= spec.control_bounds.alpha.hi + tol);
    // the collocation defects, D from the host's grid
    const auto f = dynamics(p);
    for (int k = 0; k < 6; ++k) {
      long double dx = 0.0L;
      for (int j = 0; j < n; ++j) dx += static_cast<long double>(g.d[i * n + j]) * state(r.nodes[j])[k];
      defect_max = std::max(defect_max, static_cast<double>(std::fabs(dx - 0.5L * tf * f[k])));
    }
  }
  CHECK(defect_max <= spec.scp.defect_tolerance);
  CHECK(std::abs(defect_max - r.info.defect_max) <= 1e-9);
  return defect_max;
}

}  // namespace

TEST_CASE("no obstacles, start aligned with the goal: straight level flight, cost 0", "[ocp]") {
  Scenario s;  // (0, 0, 10) at 8 m/s level along +x; the goal (100, 0, 10); reference y = 0, z = 10
  s.xg = 100;
  s.zg = 10;
  s.z_ref = 10;
  s.v0 = 10;
  const trajgen::CScenario c = trajgen::to_c_scenario(s);
  Result cold;
  REQUIRE(solve(c.sc, nullptr, 0, cold) == TG_OCP_STATUS_FEASIBLE);
  verify_feasible(s, cold);
  CHECK(cold.info.cost <= 1e-12);
  CHECK(cold.info.final_time == Approx(10.0).margin(1e-9));
  for (const tg_point& p : cold.nodes) {
    CHECK(std::abs(p.y) <= 1e-9);
    CHECK(std::abs(p.z - 10) <= 1e-9);
    CHECK(std::abs(p.gamma) <= 1e-9);
    CHECK(std::abs(p.psi) <= 1e-9);
    CHECK(p.x == Approx(10.0 * p.t).margin(1e-6));
  }
  // From a warm start bent off the line (a lateral and vertical bulge of
  // 8 m and 4 m; Eq. 3 about 800 there), the loop must find the same
  // optimum: the cost falls to ~0 and the path comes back onto the line.
  std::vector<tg_point> bent(32);
  for (int k = 0; k < 32; ++k) {
    const double f = k / 31.0, bulge = std::sin(3.141592653589793 * f);
    tg_point& p = bent[k];
    p.t = 10.0 * f;
    p.x = 100.0 * f;
    p.y = 8.0 * bulge;
    p.z = 10.0 + 4.0 * bulge;
    p.v = 10.0;
  }
  for (int k = 1; k < 32; ++k) {  // angles of the segments arriving at each point
    const double dx = bent[k].x - bent[k - 1].x, dy = bent[k].y - bent[k - 1].y, dz = bent[k].z - bent[k - 1].z;
    bent[k].psi = std::atan2(dy, dx);
    bent[k].gamma = std::atan2(dz, std::hypot(dx, dy));
  }
  Result warm;
  REQUIRE(solve(c.sc, bent.data(), 32, warm) == TG_OCP_STATUS_FEASIBLE);
  verify_feasible(s, warm);
  CHECK(warm.info.cost < 1e-4);
  for (const tg_point& p : warm.nodes) {
    CHECK(std::abs(p.y) < 0.01);
    CHECK(std::abs(p.z - 10) < 0.01);
  }
}

// A Monte Carlo seed warm-started from its feasible geometric answer: the
// scenario, its C form, the start and the warm solve, which must be feasible
// (the claim re-verified from the nodes alone).
struct WarmCase {
  Scenario s;
  trajgen::CScenario c;
  std::vector<tg_point> start;
  Result warm;
};
WarmCase feasible_warm(int seed) {
  WarmCase w{trajgen::random_scenario_valid(seed, geometric_spec()), {}, {}, {}};
  w.c = trajgen::to_c_scenario(w.s);
  w.start = feasible_geometric(w.c.sc);
  REQUIRE(solve(w.c.sc, w.start.data(), 32, w.warm) == TG_OCP_STATUS_FEASIBLE);
  verify_feasible(w.s, w.warm);
  return w;
}

TEST_CASE("cold and warm solves of Monte Carlo scenarios: every feasible re-verified", "[ocp]") {
  // seeds whose cold and warm solves are feasible (docs/ocp.md's measurement)
  for (const auto& [seed, cold_feasible] : {std::pair{4, true}, std::pair{6, true}, std::pair{2, false}}) {
    INFO("seed " << seed);
    const Scenario s = trajgen::random_scenario_valid(seed, geometric_spec());
    const trajgen::CScenario c = trajgen::to_c_scenario(s);
    Result cold;
    const int cs = solve(c.sc, nullptr, 0, cold);
    if (cold_feasible) REQUIRE(cs == TG_OCP_STATUS_FEASIBLE);
    if (cs == TG_OCP_STATUS_FEASIBLE) verify_feasible(s, cold);
    const std::vector<tg_point> pts = feasible_geometric(c.sc);
    Result warm;
    REQUIRE(solve(c.sc, pts.data(), 32, warm) == TG_OCP_STATUS_FEASIBLE);
    verify_feasible(s, warm);
    CHECK(warm.info.iterations <= TG_OCP_SCP_MAX_ITERATIONS);
    CHECK(warm.info.qp_iterations > warm.info.iterations);
  }
}

TEST_CASE("cost passes end when they stop paying, their restoration at the cost step's radius", "[ocp]") {
  // Seeds 30 and 82: nearly straight flights where the geometric answer is
  // the straight line. The twelve cost passes had gained ~0.3 % each and
  // seed 30 ran to the iteration limit (60; 36 for seed 82); a pass's
  // restoration started from a radius earlier rejections had shrunk to 1e-3.
  // Now the passes end after one that gains < 3e-4 (1 + |J|) and each
  // restoration starts at its cost step's radius (tg_ocp_solve.c, "Cost
  // passes"): 39 and 8 iterations, at no higher cost than before.
  for (const auto& [seed, max_iterations, cost_before] :
       {std::tuple{30, 45, 1.67317}, std::tuple{82, 15, 1.01194}}) {
    INFO("seed " << seed);
    const WarmCase w = feasible_warm(seed);
    CHECK(w.warm.info.iterations <= max_iterations);
    CHECK(w.warm.info.cost <= cost_before * 1.001);
  }
}

TEST_CASE("a warm start stalled under the spec's penalty is steered to a feasible point", "[ocp]") {
  // Seeds 13 and 90: with the spec's penalty (1000) the loop ends infeasible
  // (13: the radius collapses after 32 iterations) or at the iteration limit
  // (90), at a minimiser of the merit with nodes inside obstacles; with the
  // penalty raised and the warm start taken again (tg_ocp_solve.c,
  // "Penalty steering") both are feasible, as Ipopt finds them from the
  // same start. Every claim re-verified here from the nodes alone.
  for (int seed : {13, 90}) {
    INFO("seed " << seed);
    const WarmCase w = feasible_warm(seed);
    // the spec's penalty ten times over from the start: the same kind of answer
    tg_ocp_settings set;
    tg_ocp_default_settings(&set);
    set.penalty *= 10.0;
    Result direct;
    REQUIRE(solve(w.c.sc, w.start.data(), 32, direct, &set) == TG_OCP_STATUS_FEASIBLE);
    verify_feasible(w.s, direct);
  }
}

// The smallest h of any obstacle along the answer's collocation polynomial
// between its nodes, from the nodes alone on the host: the generator's LGL
// interpolant (long double cardinals) and the verifier's interval minimiser
// (64 samples per interval, then golden sections around the 4 smallest
// local minima).
double host_min_between_nodes(const Scenario& s, const Result& r) {
  const trajgen::ocp::LglGrid g = trajgen::ocp::lgl_grid(ocp_spec().nodes);
  const double tf = r.info.final_time;
  auto position = [&](double tau) {
    const std::vector<long double> l = trajgen::ocp::lagrange_cardinals(g, tau);
    std::array<double, 3> p{0, 0, 0};
    for (int j = 0; j <= g.n; ++j) {
      p[0] += static_cast<double>(l[j]) * r.nodes[j].x;
      p[1] += static_cast<double>(l[j]) * r.nodes[j].y;
      p[2] += static_cast<double>(l[j]) * r.nodes[j].z;
    }
    return p;
  };
  double min_h = 1e300;
  for (int i = 1; i <= g.n; ++i)
    for (const trajgen::Obstacle& o : s.obstacles) {
      const auto h = [&](double tau) { return trajgen::obstacle_clearance(o, position(tau), tf * (tau + 1.0) / 2.0); };
      min_h = std::min(min_h, trajgen::minimise_on_interval(h, g.nodes[i - 1], g.nodes[i], 64).value);
    }
  return min_h;
}

TEST_CASE("between the nodes: a warm answer that cut a body is repaired, checked on the host", "[ocp]") {
  // Seed 36: the verified warm answer's collocation polynomial went 0.27
  // inside a body between two clear nodes (flown by `trajgen check`: h =
  // -0.271). The runtime samples the polynomial, raises that obstacle's
  // level at the nodes and goes on (tg_ocp_solve.c, "Between the nodes").
  // Checked here from the nodes alone on the host.
  const WarmCase w = feasible_warm(36);
  CHECK(w.warm.info.between_repairs >= 1);
  CHECK(w.warm.info.between_min_h >= 0.1);
  const double min_h = host_min_between_nodes(w.s, w.warm);
  INFO("host min h between the nodes " << min_h << ", runtime's " << w.warm.info.between_min_h);
  CHECK(min_h > 0.05);
  CHECK(std::abs(min_h - w.warm.info.between_min_h) < 1e-3);
}

TEST_CASE("between the nodes: a small body the samples straddle is found, not reported clear", "[ocp]") {
  // Adversarial seed 78 (a small high-exponent body next to the path): the
  // warm answer is feasible at the nodes, and its collocation polynomial
  // passes through the body between two nodes (flown by `trajgen check`:
  // h = -7). The 8 samples per interval alone had reported the polynomial
  // clear (h = 132); with the golden-section search around the smallest
  // sample the runtime finds the dip (tg_ocp_solve.c, between_nodes).
  // Checked on the host (host_min_between_nodes).
  const Scenario s = trajgen::adversarial_scenario_valid(78, geometric_spec());
  const trajgen::CScenario c = trajgen::to_c_scenario(s);
  tg_solve_info geo_info{};
  const std::vector<tg_point> pts = geometric(c.sc, geo_info);  // the least violating: a warm start all the same
  Result warm;
  REQUIRE(solve(c.sc, pts.data(), 32, warm) == TG_OCP_STATUS_FEASIBLE);
  verify_feasible(s, warm);
  const double min_h = host_min_between_nodes(s, warm);
  INFO("host min h between the nodes " << min_h << ", runtime's " << warm.info.between_min_h);
  CHECK(min_h < 0.0);
  CHECK(warm.info.between_min_h < 0.0);
  CHECK(std::abs(warm.info.between_min_h - min_h) < 1e-3 * (1.0 + std::abs(min_h)));
  // clear_between: the same verified nodes, bit for bit, without the claim
  tg_ocp_settings set;
  tg_ocp_default_settings(&set);
  set.clear_between = 1;
  Result strict;
  CHECK(solve(c.sc, pts.data(), 32, strict, &set) == TG_OCP_STATUS_ENTERS_BETWEEN);
  CHECK(std::string(tg_ocp_status_name(strict.info.status)) == "enters_between_nodes");
  REQUIRE(strict.nodes.size() == warm.nodes.size());
  CHECK(std::memcmp(strict.nodes.data(), warm.nodes.data(), sizeof(tg_point) * warm.nodes.size()) == 0);
  set.clear_between = 2;
  CHECK(solve(c.sc, pts.data(), 32, strict, &set) == TG_OCP_STATUS_BAD_INPUT);
}

TEST_CASE("a cold start through an obstacle with one iteration is not feasible", "[ocp]") {
  const Scenario s = trajgen::random_scenario_valid(1, geometric_spec());
  const trajgen::CScenario c = trajgen::to_c_scenario(s);
  tg_ocp_settings set;
  tg_ocp_default_settings(&set);
  set.max_iterations = 1;
  Result r;
  CHECK(solve(c.sc, nullptr, 0, r, &set) == TG_OCP_STATUS_ITERATION_LIMIT);
  CHECK(r.info.iterations == 1);
  CHECK(r.info.max_violation > 1e-3);
  CHECK(std::string(tg_ocp_status_name(r.info.status)) == "iteration_limit");
  // a QP budget spent before the loop could finish
  tg_ocp_default_settings(&set);
  set.qp_budget = 30;
  CHECK(solve(c.sc, nullptr, 0, r, &set) == TG_OCP_STATUS_BUDGET_SPENT);
  CHECK(r.info.qp_iterations >= 30);
  CHECK(r.info.qp_iterations <= 30 + TG_QP_MAX_ITERATIONS_BOUND);
  // bad input: a workspace too small, too many obstacles
  std::vector<double> small(16);
  CHECK(tg_ocp_solve_with(small.data(), small.size() * sizeof(double), nullptr, &c.sc, nullptr, 0, r.nodes.data(),
                          &r.info) == TG_OCP_STATUS_BAD_INPUT);
  tg_scenario many = c.sc;
  many.n_obstacles = TG_OCP_CAPACITY + 1;
  CHECK(solve(many, nullptr, 0, r) == TG_OCP_STATUS_BAD_INPUT);
}

TEST_CASE("the same scenario solved twice gives the same bits", "[ocp]") {
  const Scenario s = trajgen::random_scenario_valid(3, geometric_spec());
  const trajgen::CScenario c = trajgen::to_c_scenario(s);
  Result a, b;
  solve(c.sc, nullptr, 0, a);
  solve(c.sc, nullptr, 0, b);
  CHECK(std::memcmp(a.nodes.data(), b.nodes.data(), sizeof(tg_point) * a.nodes.size()) == 0);
  CHECK(std::memcmp(&a.info, &b.info, sizeof a.info) == 0);
}

// The measurement of docs/ocp.md: build/tests/test_ocp_solve "[.measure]"
// (TG_MEASURE_MAX_ITERATIONS=K: another iteration limit than the spec's).
TEST_CASE("measure: cold and warm on seeds 1..20", "[.measure]") {
  struct Run {
    int feasible = 0;
    std::vector<double> iterations, seconds, cost;
  } runs[2];
  for (int seed = 1; seed <= 20; ++seed) {
    const Scenario s = trajgen::random_scenario_valid(seed, geometric_spec());
    const trajgen::CScenario c = trajgen::to_c_scenario(s);
    tg_solve_info gi{};
    const std::vector<tg_point> pts = geometric(c.sc, gi);
    for (int warm = 0; warm < 2; ++warm) {
      Result r;
      tg_ocp_settings set;
      tg_ocp_default_settings(&set);
      if (const char* it = std::getenv("TG_MEASURE_MAX_ITERATIONS")) set.max_iterations = std::atoi(it);
      const auto t0 = std::chrono::steady_clock::now();
      solve(c.sc, warm ? pts.data() : nullptr, warm ? 32 : 0, r, &set);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      Run& R = runs[warm];
      if (r.info.status == TG_OCP_STATUS_FEASIBLE) {
        ++R.feasible;
        R.cost.push_back(r.info.cost);
      }
      R.iterations.push_back(r.info.iterations);
      R.seconds.push_back(sec);
      std::printf("seed %2d %s %-16s it %3d qp %4d cost %10.3f defect %.2e viol %.2e tf %6.3f %.3f s%s\n", seed,
                  warm ? "warm" : "cold", tg_ocp_status_name(r.info.status), r.info.iterations, r.info.qp_iterations,
                  r.info.cost, r.info.defect_max, r.info.max_violation, r.info.final_time, sec,
                  warm ? (gi.status == TG_STATUS_FEASIBLE ? " (geometric feasible)" : " (geometric not feasible)") : "");
    }
  }
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  };
  for (int warm = 0; warm < 2; ++warm)
    std::printf("%s: feasible %d/20, median SCP iterations %.1f, median solve time %.3f s, median Eq. 3 cost "
                "(feasible) %.3f\n",
                warm ? "warm (3)" : "cold (1)", runs[warm].feasible, median(runs[warm].iterations),
                median(runs[warm].seconds), median(runs[warm].cost));
}
