#include "cli/solve_settings.hpp"

namespace trajgen {

tg_scp_settings settings_from_args(const RuntimeLibrary& runtime, const ParsedArgs& args) {
  tg_scp_settings settings = runtime.default_settings();
  settings.cost_passes = static_cast<int>(whole_number(args, "--cost-passes", settings.cost_passes, 0, 8));
  settings.max_iterations =
      static_cast<int>(whole_number(args, "--max-iterations", settings.max_iterations, 1, 1000));
  // 0 ... TG_QP_BUDGET_MAX of runtime/tg_scp.c (1000 QPs of at most 100 iterations)
  settings.qp_iteration_budget =
      static_cast<int>(whole_number(args, "--qp-budget", settings.qp_iteration_budget, 0, 100000));
  return settings;
}

}  // namespace trajgen
