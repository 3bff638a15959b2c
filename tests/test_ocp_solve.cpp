// The OCP's SCP loop (runtime/ocp/tg_ocp_solve.c) with generated/ocp_n30.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <vector>

extern "C" {
#include "tg_ocp_solve.h"
#include "tg_runtime.h"
}
#include "host/runtime_abi.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

extern "C" {
size_t ascent_n30_workspace_size(void);
int ascent_n30_solve_with(void* ws, size_t bytes, const tg_scp_settings* settings, const tg_scenario* sc,
                          tg_point* points, tg_solve_info* info, tg_qp_observer observer, void* ctx);
}

namespace {

std::vector<double>& ocp_workspace() {
  static std::vector<double> ws(tg_ocp_workspace_size() / sizeof(double) + 1);
  return ws;
}

struct Result {
  std::vector<tg_point> nodes = std::vector<tg_point>(TG_OCP_NODES);
  tg_ocp_info info{};
};

int solve(const tg_scenario& sc, const tg_point* warm, int n_warm, Result& out, const tg_ocp_settings* s = nullptr) {
  auto& ws = ocp_workspace();
  return tg_ocp_solve_with(ws.data(), ws.size() * sizeof(double), s, &sc, warm, n_warm, out.nodes.data(), &out.info);
}

std::vector<tg_point> geometric(const tg_scenario& sc, tg_solve_info& info) {
  static std::vector<double> ws(ascent_n30_workspace_size() / sizeof(double) + 1);
  std::vector<tg_point> pts(32);
  ascent_n30_solve_with(ws.data(), ws.size() * sizeof(double), nullptr, &sc, pts.data(), &info, nullptr, nullptr);
  return pts;
}

}  // namespace

TEST_CASE("scratch: measure", "[.measure]") {
  const trajgen::Spec geo = trajgen::load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  for (int seed = 1; seed <= 20; ++seed) {
    const trajgen::Scenario s = trajgen::random_scenario_valid(seed, geo);
    const trajgen::CScenario c = trajgen::to_c_scenario(s);
    Result res;
    const tg_ocp_info& r = res.info;
    auto t0 = std::chrono::steady_clock::now();
    solve(c.sc, nullptr, 0, res);
    double cold_t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("seed %2d cold %-16s it %3d qp %4d cost %10.3f defect %.2e viol %.2e tf %.3f  %.3fs\n", seed,
                tg_ocp_status_name(r.status), r.iterations, r.qp_iterations, r.cost, r.defect_max, r.max_violation,
                r.final_time, cold_t);
    tg_solve_info gi{};
    auto pts = geometric(c.sc, gi);
    t0 = std::chrono::steady_clock::now();
    solve(c.sc, pts.data(), 32, res);
    double warm_t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("seed %2d warm %-16s it %3d qp %4d cost %10.3f defect %.2e viol %.2e tf %.3f  %.3fs (geo %s)\n",
                seed, tg_ocp_status_name(r.status), r.iterations, r.qp_iterations, r.cost, r.defect_max,
                r.max_violation, r.final_time, warm_t, tg_status_name(gi.status));
    std::fflush(stdout);
  }
}
