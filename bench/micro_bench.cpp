// Google Benchmark micro benchmarks of one spec's compiled runtime (one
// executable per spec: trajgen_micro_bench_<spec>, linked with the static
// tg_runtime_<spec>): one QP solve (the first SCP subproblem of a fixed
// scenario, captured by the QP observer), one full tg_solve, and, for
// scale, one Ipopt solve of the same scenario. The runtime does not expose a
// single SCP step (Contract 3), so there is no per-step benchmark.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "host/runtime_abi.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#ifdef TRAJGEN_HAVE_IPOPT
#include "ipopt/solve_with_ipopt.hpp"
#endif

extern "C" {
#include "tg_names.h"  // the spec's C names: tg_solve_with is <spec>_solve_with
#include "tg_qp.h"
#include "tg_runtime.h"
}

namespace {

using namespace trajgen;

// Default settings, one static workspace (what tg_solve() of the flight
// library was before issue 10).
int tg_solve(const tg_scenario* scenario, tg_point* points, tg_solve_info* info, tg_qp_observer observer,
             void* ctx) {
  static std::vector<double> workspace(tg_workspace_size() / sizeof(double) + 1);
  return tg_solve_with(workspace.data(), workspace.size() * sizeof(double), nullptr, scenario, points, info,
                       observer, ctx);
}

const unsigned long long kSeed = 2;  // the scenario every benchmark uses (Ipopt fails at seed 1's start)

struct Fixture {
  Spec spec = load_spec(TRAJGEN_MICRO_SPEC);
  Scenario scenario = random_scenario_valid(kSeed, spec);
  CScenario converted = to_c_scenario(scenario);
  const tg_scenario& c = converted.sc;
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// The first QP the SCP hands to the solver.
struct Capture {
  bool have = false;
  tg_qp_data data;
};

void capture_first(void* ctx, const double* P, const double* q, const double* A, const double* b,
                   const double* G, const double* h, const double*, int) {
  Capture* c = static_cast<Capture*>(ctx);
  if (c->have) return;
  std::memcpy(c->data.P, P, sizeof(double) * TG_QP_P_NNZ);
  std::memcpy(c->data.q, q, sizeof(double) * TG_QP_N);
  std::memcpy(c->data.A, A, sizeof(double) * TG_QP_A_NNZ);
  std::memcpy(c->data.b, b, sizeof(double) * TG_QP_P);
  std::memcpy(c->data.G, G, sizeof(double) * TG_QP_G_NNZ);
  std::memcpy(c->data.h, h, sizeof(double) * TG_QP_M);
  c->have = true;
}

void BM_qp_solve(benchmark::State& state) {
  static Capture capture;
  static std::vector<tg_point> points(static_cast<size_t>(tg_points() + 2));
  if (!capture.have) tg_solve(&fixture().c, points.data(), nullptr, capture_first, &capture);
  if (!capture.have) {
    state.SkipWithError("the runtime solved no QP");
    return;
  }
  static tg_qp_workspace work;
  tg_qp_settings settings;
  tg_qp_default_settings(&settings);
  tg_qp_info info{};
  for (auto _ : state) {
    tg_qp_solve(&work, &capture.data, &settings, &info);
    benchmark::DoNotOptimize(work.x[0]);
  }
  state.counters["qp_iterations"] = info.iterations;
  state.counters["n"] = TG_QP_N;
  state.counters["m"] = TG_QP_M;
}

void BM_full_solve(benchmark::State& state) {
  std::vector<tg_point> points(static_cast<size_t>(tg_points() + 2));
  tg_solve_info info{};
  for (auto _ : state) {
    tg_solve(&fixture().c, points.data(), &info, nullptr, nullptr);
    benchmark::DoNotOptimize(points[1].x);
  }
  state.counters["scp_iterations"] = info.iterations;
  state.counters["qp_iterations"] = info.qp_iterations;
  state.counters["feasible"] = info.status == TG_STATUS_FEASIBLE;
}

BENCHMARK(BM_qp_solve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_full_solve)->Unit(benchmark::kMillisecond);

#ifdef TRAJGEN_HAVE_IPOPT
void BM_ipopt_solve(benchmark::State& state) {
  int iterations = 0;
  for (auto _ : state) {
    const ipopt::IpoptRun run = ipopt::run_ipopt(fixture().spec, fixture().scenario);
    iterations = run.iterations;
    benchmark::DoNotOptimize(run.objective);
  }
  state.counters["ipopt_iterations"] = iterations;
}
BENCHMARK(BM_ipopt_solve)->Unit(benchmark::kMillisecond)->Iterations(3);
#endif

}  // namespace

BENCHMARK_MAIN();
