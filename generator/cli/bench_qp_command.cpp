// trajgen bench-qp SPEC... [--scenarios K] [--repeats R]
// The generator's benchmark (not a test): per spec, generation time, compile
// time and object size of the emitted solver at the C flags (qp/c_compiler.hpp,
// default -O2), workspace bytes, nnz(L),
// flops per factorisation, and interior-point iterations and time per QP on
// SCP subproblems recorded from K seeded Monte Carlo solves.
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "host/qp_dump.hpp"
#include "host/runtime_library.hpp"
#include "host/solve_scenario.hpp"
#include "model/generate_problem.hpp"
#include "qp/c_compiler.hpp"
#include "qp/qp_harness.hpp"
#include "spec/scenario.hpp"

namespace trajgen {

namespace fs = std::filesystem;

namespace {

const char* kBenchQpHelp =
    "usage: trajgen bench-qp SPEC... [--scenarios K] [--repeats R]\n"
    "\n"
    "Per spec: generation time, compile time of tg_qp.c at the C flags ($TRAJGEN_CFLAGS,\n"
    "default -O2; column cc_O2_s), .text size, workspace\n"
    "bytes, nnz(L), flops per factorisation, and IPM iterations and solve time per QP\n"
    "on the SCP subproblems of K (default 10) seeded Monte Carlo solves, each solved R\n"
    "(default 5) times. Times are medians.\n";

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// .text size of an object file, from binutils' size(1) (Berkeley format).
long long text_bytes(const fs::path& object) {
  FILE* p = popen(("size " + object.string() + " 2>/dev/null").c_str(), "r");
  if (!p) return -1;
  char line[512];
  long long text = -1;
  if (fgets(line, sizeof line, p) && fgets(line, sizeof line, p)) text = std::atoll(line);
  pclose(p);
  return text;
}

}  // namespace

int run_bench_qp_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {"--scenarios", "--repeats"}, {"--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    out << kBenchQpHelp;
    return 0;
  }
  if (a.positional.empty()) {
    err << "trajgen bench-qp: expected at least one SPEC (try trajgen bench-qp --help)\n";
    return 2;
  }
  const int scenarios = static_cast<int>(whole_number(a, "--scenarios", 10, 1, 10000));
  const int repeats = static_cast<int>(whole_number(a, "--repeats", 5, 1, 1000));
  const fs::path work = fs::temp_directory_path() / fmt::format("trajgen_bench_qp_{}", ::getpid());

  out << fmt::format("{:<12} {:>8} {:>9} {:>9} {:>10} {:>7} {:>10} {:>8} {:>9} {:>6} {:>7} {:>9} {:>9}\n",
                     "spec", "gen_ms", "cc_O2_s", "text_KiB", "work_KiB", "kkt", "factored", "nnz_L",
                     "flops_f", "QPs", "it_med", "t_med_us", "t_p90_us");
  for (const auto& spec_path : a.positional) {
    const Spec spec = load_spec(spec_path);
    const fs::path dir = work / spec.name;
    std::vector<double> gen_times;
    GenerateReport report;
    for (int r = 0; r < 5; ++r) {
      fs::remove_all(dir);
      fs::create_directories(dir);
      const auto t0 = std::chrono::steady_clock::now();
      report = generate_problem(spec, dir);
      gen_times.push_back(seconds_since(t0));
    }
    std::vector<double> cc_times;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      std::string first_error;
      if (run_logged(fmt::format("{} -std=c99 {} -c {} -o {}", c_compiler(), c_flags(), (dir / "tg_qp.c").string(),
                                 (dir / "tg_qp.o").string()),
                     dir / "cc.log", &first_error) != 0)
        throw std::runtime_error("compiling tg_qp.c failed: " + first_error);
      cc_times.push_back(seconds_since(t0));
    }

    // Record the real subproblems, then time the emitted solver on them alone.
    const RuntimeLibrary runtime(spec);
    QpDumper recorder(spec);
    for (int i = 0; i < scenarios; ++i)
      solve_scenario(runtime, random_scenario_valid(static_cast<unsigned long long>(1 + i), spec), &recorder);
    const CompiledQpSolver solver(recorder.instances().empty() ? QpPattern{} : recorder.instances()[0].pattern,
                                  dir / "harness");
    const auto results = solver.run(recorder.instances(), repeats);
    std::vector<double> its, times;
    for (const auto& r : results) {
      its.push_back(r.iterations);
      times.push_back(r.solve_time_s);
    }
    std::sort(times.begin(), times.end());
    const double p90 = times.empty() ? 0.0 : times[std::min(times.size() - 1, times.size() * 9 / 10)];
    out << fmt::format("{:<12} {:>8.2f} {:>9.2f} {:>9.1f} {:>10.1f} {:>7} {:>10} {:>8} {:>9} {:>6} {:>7} {:>9.1f} {:>9.1f}\n",
                       spec.name, 1e3 * median(gen_times), median(cc_times),
                       text_bytes(dir / "tg_qp.o") / 1024.0, report.factor.workspace_bytes / 1024.0,
                       report.factor.kkt_dim,
                       fmt::format("{}:{}", report.factor.kkt_form.substr(0, 4), report.factor.factor_dim),
                       report.factor.l_nnz, report.factor.factor_flops,
                       results.size(), median(its), 1e6 * median(times), 1e6 * p90);
  }
  fs::remove_all(work);
  return 0;
}

}  // namespace trajgen
