// `trajgen check SPEC SCENARIO TRAJECTORY [--plot FILE.svg] [--json]`: prints the
// report (text, or one JSON object with --json); 0 when the trajectory is verified
// feasible, 1 when it is not, 2 on bad input or usage. Dispatches on the spec's
// kind: a geometric trajectory (verifier.hpp) or an OCP one (ocp_verifier.hpp).
#include "cli/commands.hpp"

#include <exception>

#include "spec/ocp_geometric_view.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/ocp_trajectory.hpp"
#include "spec/output_file.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"
#include "verify/ocp_report_format.hpp"
#include "verify/ocp_svg_plot.hpp"
#include "verify/ocp_verifier.hpp"
#include "verify/report_format.hpp"
#include "verify/svg_plot.hpp"
#include "verify/verifier.hpp"

namespace trajgen {

namespace {
const char* const kUsage =
    "usage: trajgen check SPEC SCENARIO TRAJECTORY [--plot FILE.svg] [--json]\n"
    "  verifies a trajectory from its points alone; exit 0 feasible, 1 not, 2 bad input\n"
    "  SPEC of kind \"ocp_lgl\": TRAJECTORY is an OCP trajectory (one row per LGL node;\n"
    "  docs/verification.md, \"OCP trajectories\"): node constraints, collocation defects,\n"
    "  Eq. 3 and the flown path recomputed from its numbers\n";

// An OCP spec's trajectory: the same output, exit codes and plot rule.
int check_ocp(const std::vector<std::string>& files, const std::string& plot_path, bool json, std::ostream& out) {
  const OcpSpec spec = load_ocp_spec(files[0]);
  const Spec view = geometric_view(spec);
  const Scenario scenario = load_scenario(files[1], &view);
  const OcpTrajectory trajectory = load_ocp_trajectory(files[2], spec.nodes);
  const OcpVerifyReport report = verify_ocp_trajectory(spec, scenario, trajectory);
  if (!plot_path.empty()) write_ocp_svg_plot(plot_path, spec, scenario, trajectory, report);
  if (json)
    out << ocp_report_to_json(report).dump(2) << "\n";
  else
    out << format_ocp_report_text(report);
  return report.feasible ? 0 : 1;
}
}

int run_check_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> files;
  std::string plot_path;
  bool json = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--plot") {
      if (i + 1 >= args.size()) { err << "trajgen check: --plot needs a file name\n" << kUsage; return 2; }
      plot_path = args[++i];
    } else if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    } else if (a.size() > 1 && a[0] == '-') {
      err << "trajgen check: unknown option " << a << "\n" << kUsage;
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 3) {
    err << "trajgen check: expected SPEC SCENARIO TRAJECTORY, got " << files.size() << " file(s)\n" << kUsage;
    return 2;
  }
  try {
    // Before any work: a plot target that would be refused.
    if (!plot_path.empty()) check_output_file(plot_path);
    if (load_spec_kind(files[0]) == SpecKind::ocp_lgl) return check_ocp(files, plot_path, json, out);
    const Spec spec = load_spec(files[0]);
    const Scenario scenario = load_scenario(files[1], &spec);
    const Trajectory trajectory = load_trajectory(files[2]);
    const VerifyReport report = verify_trajectory(spec, scenario, trajectory);
    if (!plot_path.empty()) write_svg_plot(plot_path, spec, scenario, trajectory);
    if (json)
      out << report_to_json(report).dump(2) << "\n";
    else
      out << format_report_text(report);
    return report.feasible ? 0 : 1;
  } catch (const InputError& e) {
    err << "trajgen check: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "trajgen check: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace trajgen
