// Compiling and running an emitted solver on the host: used by the `qp`
// command and by the tests. One compiled binary serves many value sets of
// the same pattern (the driver reads them from a data file).
#pragma once
#include <filesystem>
#include <string>
#include <vector>
#include "qp/qp_emitter.hpp"
#include "qp/qp_problem.hpp"

namespace trajgen {

struct QpRunResult {
  int status = -1;
  int iterations = 0;
  double objective = 0, primal_residual = 0, dual_residual = 0, gap = 0;
  double solve_time_s = 0;  // median over the repeats
  double infeasibility_residual = 0;
  int dynamic_regularisations = 0;
  std::vector<double> x, y, z, s;
  std::string x_text;  // x exactly as printed (hex), for bit-identity checks
};

// "solved", "max_iterations", "primal_infeasible", "dual_infeasible", "numerical_error".
std::string qp_status_name(int status);

// Runs `command` through the shell with output to `log`; returns the exit
// code and, on failure, the log's first line in `first_error`.
int run_logged(const std::string& command, const std::filesystem::path& log, std::string* first_error);

class CompiledQpSolver {
 public:
  // Emits the solver for `pattern` into dir, writes the driver and compiles
  // it with c_compiler() c_flags() (qp/c_compiler.hpp; plus extra_flags). Throws std::runtime_error
  // with the compiler's first error line on failure.
  CompiledQpSolver(const QpPattern& pattern, const std::filesystem::path& dir,
                   const EmitOptions& options = {}, const std::string& extra_flags = "");
  const FactorReport& report() const { return report_; }
  long long workspace_bytes() const { return workspace_bytes_; }
  double compile_seconds() const { return compile_seconds_; }
  // Solves each instance (values in this pattern) `repeats` times.
  std::vector<QpRunResult> run(const std::vector<QpInstance>& instances, int repeats = 1,
                               int max_iterations = 0) const;

 private:
  QpPattern pattern_;
  std::filesystem::path dir_;
  FactorReport report_;
  mutable long long workspace_bytes_ = -1;
  double compile_seconds_ = 0;
};

// A fresh directory under the system temp dir (mkdtemp).
std::filesystem::path make_temp_dir(const std::string& stem);

}  // namespace trajgen
