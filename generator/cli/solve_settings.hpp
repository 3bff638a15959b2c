// The SCP settings options of `trajgen solve` and `trajgen bench` (and bench/compare_ipopt).
#pragma once
#include "cli/arguments.hpp"
#include "host/runtime_library.hpp"

namespace trajgen {

// The spec's default settings with the options --cost-passes K and
// --max-iterations K applied (shared by solve and bench).
tg_scp_settings settings_from_args(const RuntimeLibrary& runtime, const ParsedArgs& args);
inline const char* kSettingsHelp =
    "  --cost-passes K     after the first verified point, at most K passes that lower the\n"
    "                      cost, ending when a pass's QP predicts < 0.1 % gain (default 8;\n"
    "                      0: return the first verified point, fastest)\n"
    "  --max-iterations K  QP solves allowed in all (default: the spec's scp.max_iterations)\n"
    "  --qp-budget K       interior-point iterations allowed in all (default 0: no budget);\n"
    "                      when spent, the best verified point so far, else a non-feasible status\n";

}  // namespace trajgen
