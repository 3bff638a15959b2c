// trajgen solve SPEC SCENARIO [-o TRAJECTORY] [--dump-qp DIR] [--plot FILE.svg]
#include <filesystem>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "host/qp_dump.hpp"
#include "host/runtime_library.hpp"
#include "cli/solve_settings.hpp"
#include "host/solve_scenario.hpp"
#include "spec/output_file.hpp"
#include "spec/scenario.hpp"
#include "spec/scenario_warnings.hpp"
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
    "  --dump-qp DIR    write every SCP subproblem solved as a QP instance DIR/qp_NNN.json;\n"
    "                   DIR is replaced as a whole, and must be new, empty or hold only qp_NNN.json\n"
    "  --plot FILE.svg  draw top and side views of the result\n"
    "Files are replaced only if they are regular files (never a link, device or FIFO), keeping\n"
    "their mode; all outputs are written beside their targets and renamed into place together,\n"
    "so when one cannot be written none is.\n"
    "Exit status: 0 when the status is \"feasible\", 1 for any other status, 2 on bad input.\n"
    "With an ocp_lgl spec: the optimal-control problem instead (trajgen solve OCP_SPEC --help).\n"
    "Settings:\n";

// An ocp_lgl spec goes to the OCP's solve; a file that cannot be read says
// so on the geometric path (load_spec names the reason).
bool spec_is_ocp(const std::string& path) {
  try {
    return load_spec_kind(path) == SpecKind::ocp_lgl;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

int run_solve_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {"-o", "--dump-qp", "--plot", "--cost-passes", "--max-iterations", "--qp-budget"},
                                    {"--help", "-h"});
  if ((a.has("--help") || a.has("-h")) && a.positional.size() == 1 && spec_is_ocp(a.positional[0]))
    return run_ocp_solve_command(args, out, err);
  if (a.has("--help") || a.has("-h")) {
    out << kSolveHelp << kSettingsHelp;
    return 0;
  }
  if (a.positional.size() != 2) {
    err << "trajgen solve: expected SPEC and SCENARIO (try trajgen solve --help)\n";
    return 2;
  }
  if (spec_is_ocp(a.positional[0])) return run_ocp_solve_command(args, out, err);
  Spec spec;
  Scenario scenario;
  try {
    spec = load_spec(a.positional[0]);
    scenario = load_scenario(a.positional[1], &spec);
  } catch (const InputError& e) {
    err << "trajgen solve: " << e.what() << "\n";
    return 2;
  }

  // Targets are checked before the solve, staged after it and committed
  // together: a refused or failing output leaves none of them behind.
  OutputSet outputs;
  if (a.has("-o")) check_output_file(a.value("-o"));
  if (a.has("--plot")) check_output_file(a.value("--plot"));
  std::unique_ptr<QpDumper> dumper;
  if (a.has("--dump-qp"))
    dumper = std::make_unique<QpDumper>(spec, outputs.stage_directory(a.value("--dump-qp"), is_qp_dump_file));

  for (const std::string& w : scenario_warnings(scenario, spec)) err << "trajgen solve: warning: " << w << "\n";
  const RuntimeLibrary runtime(spec);
  const Trajectory traj = solve_scenario(runtime, scenario, settings_from_args(runtime, a), dumper.get());

  const nlohmann::json j = trajectory_to_json(traj);
  if (a.has("-o")) outputs.stage_json(a.value("-o"), j);
  if (a.has("--plot")) outputs.stage_file(a.value("--plot"), render_svg_plot(spec, scenario, traj));
  outputs.commit();
  if (!a.has("-o")) out << j.dump(2) << "\n";
  if (traj.status != "feasible") {
    err << fmt::format("trajgen solve: status {} after {} SCP iterations (max violation {:.3g})\n",
                       traj.status, traj.iterations, traj.extra["max_violation"].get<double>());
    return 1;
  }
  return 0;
}

}  // namespace trajgen
