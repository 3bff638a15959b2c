// trajgen solve SPEC SCENARIO [-o TRAJECTORY] [--dump-qp DIR] [--plot FILE.svg]
#include <filesystem>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/qp_dump.hpp"
#include "cli/runtime_library.hpp"
#include "cli/solve_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"
#include "verify/svg_plot.hpp"

namespace trajgen {

namespace {

const char* kSolveHelp =
    "usage: trajgen solve SPEC SCENARIO [-o TRAJECTORY] [--dump-qp DIR] [--plot FILE.svg]\n"
    "\n"
    "Computes a feasible trajectory for SCENARIO with the solver generated for SPEC\n"
    "(generated and compiled with $CC or cc on first use, then cached; see README).\n"
    "Writes the Trajectory JSON (formats.md) to TRAJECTORY, or to stdout.\n"
    "  -o FILE          write the trajectory to FILE (atomically)\n"
    "  --dump-qp DIR    write every SCP subproblem solved as a QP instance DIR/qp_NNN.json\n"
    "  --plot FILE.svg  draw top and side views of the result\n"
    "Exit status: 0 when the status is \"feasible\", 1 for any other status, 2 on bad input.\n"
    "Settings:\n";

}  // namespace

int run_solve_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {"-o", "--dump-qp", "--plot", "--cost-passes", "--max-iterations"},
                                    {"--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    out << kSolveHelp << kSettingsHelp;
    return 0;
  }
  if (a.positional.size() != 2) {
    err << "trajgen solve: expected SPEC and SCENARIO (try trajgen solve --help)\n";
    return 2;
  }
  Spec spec;
  Scenario scenario;
  try {
    spec = load_spec(a.positional[0]);
    scenario = load_scenario(a.positional[1], &spec);
  } catch (const InputError& e) {
    err << "trajgen solve: " << e.what() << "\n";
    return 2;
  }

  const RuntimeLibrary runtime(spec);
  std::unique_ptr<QpDumper> dumper;
  if (a.has("--dump-qp")) dumper = std::make_unique<QpDumper>(spec, a.value("--dump-qp"));
  const Trajectory traj = solve_scenario(runtime, scenario, settings_from_args(runtime, a), dumper.get());

  const nlohmann::json j = trajectory_to_json(traj);
  if (a.has("-o"))
    write_json_atomically(a.value("-o"), j);
  else
    out << j.dump(2) << "\n";
  if (a.has("--plot")) write_svg_plot(a.value("--plot"), spec, scenario, traj);
  if (traj.status != "feasible") {
    err << fmt::format("trajgen solve: status {} after {} SCP iterations (max violation {:.3g})\n",
                       traj.status, traj.iterations, traj.extra["max_violation"].get<double>());
    return 1;
  }
  return 0;
}

}  // namespace trajgen
