// `trajgen qp INSTANCE ...` (usage below): emit a solver for the instance's
// sparsity, compile it, solve, print one JSON line.
#include "cli/commands.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include "cli/arguments.hpp"
#include "qp/convexity_check.hpp"
#include "qp/qp_harness.hpp"
#include "qp/qp_instance_file.hpp"
#include "common/input_error.hpp"

namespace trajgen {
namespace {

const char* kUsage =
    "usage: trajgen qp INSTANCE [--emit DIR] [--tolerance T] [--max-iterations K]\n"
    "  Solves a QP (QP JSON, or QPS/SIF) with a solver emitted for its sparsity,\n"
    "  compiled by $CC (default cc) with $TRAJGEN_CFLAGS (default -O2), and prints one JSON line:\n"
    "  {\"status\":...,\"objective\":...,\"iterations\":...,\"solve_time_s\":...}\n"
    "  status: solved, max_iterations, primal_infeasible, dual_infeasible (unbounded),\n"
    "  numerical_error, or non_convex (P is not positive semidefinite: checked before\n"
    "  emitting, nothing is solved, objective null).\n"
    "  --emit DIR       keep the emitted solver, driver and data in DIR\n"
    "  --tolerance T    relative and absolute tolerance (default 1e-12: tight, for\n"
    "                   comparing with reference optima; generated code defaults to 1e-9)\n"
    "  --max-iterations K  interior-point iterations, 1 to 100 (default 40, the emitted default)\n"
    "  exit status: 0 solved; 1 any other status; 2 bad input or usage error.\n";

}  // namespace

int run_qp_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ParsedArgs a;
  double tolerance = 1e-12;
  int max_iterations = 0;  // 0: the emitted default
  try {
    a = parse_args(args, {"--emit", "--tolerance", "--max-iterations"}, {"--help", "-h"});
    if (a.has("--help") || a.has("-h")) {
      out << kUsage;
      return 0;
    }
    if (a.positional.size() != 1)
      throw UsageError(a.positional.empty() ? "no instance given" : "expected one INSTANCE, got " +
                                                                         std::to_string(a.positional.size()));
    tolerance = number_between(a, "--tolerance", tolerance, 0.0, 1.0);
    // 100: the emitted solver's TG_QP_MAX_ITERATIONS_BOUND (it clips to it).
    max_iterations = static_cast<int>(whole_number(a, "--max-iterations", 0, 1, 100));
  } catch (const UsageError& e) {
    err << "trajgen qp: " << e.what() << " (see trajgen qp --help)\n";
    return 2;
  }
  const std::string instance = a.positional[0];
  const std::string emit_dir = a.value("--emit");
  std::filesystem::path dir;
  bool temporary = emit_dir.empty();
  int status = 0;
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(instance, ec))
      throw InputError(fmt::format("{}: is a directory, not a QP instance (QP JSON or QPS file)", instance));
    QpInstance qp = read_qp_instance(instance);
    // The emitted solver assumes a convex QP; on an indefinite P it can stop
    // at a saddle point and call it solved, so that is decided here first.
    const ConvexityResult convexity = check_convexity(qp.pattern.P, qp.P);
    if (!convexity.convex) {
      out << nlohmann::json{{"status", "non_convex"}, {"objective", nullptr}, {"iterations", 0},
                            {"solve_time_s", 0.0}}
                 .dump()
          << "\n";
      err << fmt::format("trajgen qp: {}: P is not positive semidefinite (the LDL' factor of its Jacobi "
                         "scaling, shifted by {:g} per entry of a row, has the pivot {:.3g}); not solved\n",
                         instance, kConvexityTolerance, convexity.pivot_value);
      return 1;
    }
    dir = temporary ? make_temp_dir("trajgen-qp") : std::filesystem::path(emit_dir);
    EmitOptions options;
    options.tolerance = tolerance;
    options.origin = "emitted by trajgen qp for " + std::filesystem::path(instance).filename().string();
    CompiledQpSolver solver(qp.pattern, dir, options);
    QpRunResult r = solver.run({qp}, 5, max_iterations).at(0);
    nlohmann::json line{{"status", qp_status_name(r.status)},
                        {"objective", r.objective + qp.objective_constant},
                        {"iterations", r.iterations},
                        {"solve_time_s", r.solve_time_s}};
    out << line.dump() << "\n";
    status = r.status == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    err << "trajgen qp: " << e.what() << "\n";
    if (temporary && !dir.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
    return 2;
  }
  if (temporary) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return status;
}

}  // namespace trajgen
