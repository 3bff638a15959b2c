// trajgen solve OCP_SPEC SCENARIO -o OUT (approach 1: the OCP from the cold
// straight line) and trajgen refine OCP_SPEC SCENARIO GEOMETRIC_TRAJECTORY
// -o OUT, or --geometric GEOMETRIC_SPEC (approach 3: the OCP warm-started
// from the geometric answer by PCHIP); docs/ocp.md, "Commands". Writes the
// OCP trajectory file (docs/ocp.md, "The OCP trajectory file").
#include <chrono>
#include <iostream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "common/input_error.hpp"
#include "host/ocp_runtime_library.hpp"
#include "host/runtime_abi.hpp"
#include "host/runtime_library.hpp"
#include "host/solve_scenario.hpp"
#include "spec/ocp_geometric_view.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/output_file.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

namespace {

const char* kOcpSettingsHelp =
    "  --max-iterations K  SCP iterations (QP solves) allowed (default: the spec's scp.max_iterations;\n"
    "                      at most 200, the runtime's bound)\n"
    "  --qp-budget K       interior-point iterations allowed in all (default 0: no budget);\n"
    "                      when spent, the best verified point so far, else \"budget_spent\"\n"
    "  --clear-between     \"feasible\" also needs the collocation polynomial between the nodes\n"
    "                      outside every body; else the verified nodes with the status\n"
    "                      \"enters_between_nodes\" (default: the nodes' claim, the paper's problem,\n"
    "                      with a line on stderr when the polynomial enters a body)\n"
    "Exit status: 0 when the status is \"feasible\", 1 for any other status, 2 on bad input.\n";

const char* kOcpSolveHelp =
    "usage: trajgen solve OCP_SPEC SCENARIO [-o OUT] [--max-iterations K] [--qp-budget K] [--clear-between]\n"
    "\n"
    "With an ocp_lgl spec (\"kind\": \"ocp_lgl\"): approach (1), the LGL-collocated\n"
    "optimal-control problem solved by the OCP's SCP loop from the straight line\n"
    "(docs/ocp.md). The runtime is generated and compiled with $CC on first use, then\n"
    "cached like the geometric one. Writes the OCP trajectory file (\"approach\":\n"
    "\"ocp_cold\", one point per LGL node) to OUT atomically, or to stdout.\n";

const char* kRefineHelp =
    "usage: trajgen refine OCP_SPEC SCENARIO GEOMETRIC_TRAJECTORY [-o OUT] [options]\n"
    "       trajgen refine OCP_SPEC SCENARIO --geometric GEOMETRIC_SPEC [-o OUT] [options]\n"
    "\n"
    "Approach (3): the optimal-control problem of OCP_SPEC warm-started from a geometric\n"
    "answer, interpolated onto the LGL nodes by PCHIP (docs/ocp.md). The geometric answer\n"
    "is GEOMETRIC_TRAJECTORY (a Trajectory file as `trajgen solve GEOMETRIC_SPEC` writes\n"
    "it), or, with --geometric, solved first from SCENARIO with GEOMETRIC_SPEC's runtime\n"
    "(the (2) -> (3) pipeline in one command; its status, printed on stderr, does not stop\n"
    "the refinement). Writes the OCP trajectory file (\"approach\":\n"
    "\"ocp_warm\") to OUT atomically, or to stdout.\n"
    "  -o FILE            write the trajectory to FILE (atomically)\n"
    "  --geometric SPEC   solve the geometric problem first (instead of GEOMETRIC_TRAJECTORY)\n";

tg_ocp_settings ocp_settings(const OcpRuntimeLibrary& rt, const ParsedArgs& a) {
  tg_ocp_settings s = rt.default_settings();
  s.max_iterations = static_cast<int>(whole_number(a, "--max-iterations", s.max_iterations, 1, 200));
  s.qp_budget = static_cast<int>(whole_number(a, "--qp-budget", s.qp_budget, 0, 20000));
  s.clear_between = a.has("--clear-between") ? 1 : 0;
  return s;
}

nlohmann::json node_json(const tg_point& p) {
  return {{"t", p.t},         {"x", p.x},         {"y", p.y},
          {"z", p.z},         {"v", p.v},         {"gamma", p.gamma},
          {"psi", p.psi},     {"a", p.a},         {"omega_gamma", p.omega_gamma},
          {"omega_psi", p.omega_psi}, {"thrust", p.thrust}, {"bank", p.bank},
          {"alpha", p.alpha}};
}

// The OCP trajectory file (docs/ocp.md).
nlohmann::json ocp_trajectory_json(const char* approach, const std::string& status, const tg_ocp_info& info,
                                   double seconds, const std::vector<tg_point>& nodes) {
  nlohmann::json j = nlohmann::json::object();
  j["kind"] = "ocp_lgl";
  j["approach"] = approach;
  j["status"] = status;
  j["iterations"] = info.iterations;
  j["qp_iterations"] = info.qp_iterations;
  j["solve_time_s"] = seconds;
  j["final_time"] = info.final_time;
  j["cost"] = info.cost;
  j["cost_eq3"] = info.cost;
  j["defect_max"] = info.defect_max;
  // Beside the claim (formats.md's is at the nodes): the collocation
  // polynomial between the nodes, searched by the runtime (docs/ocp.md,
  // "Between the nodes"); `trajgen check` flies it independently. Verified
  // nodes: "feasible", or "enters_between_nodes" under --clear-between.
  if (status == "feasible" || status == "enters_between_nodes") {
    j["between_min_h"] = info.between_min_h;
    j["between_repairs"] = info.between_repairs;
  }
  nlohmann::json pts = nlohmann::json::array();
  for (const tg_point& p : nodes) pts.push_back(node_json(p));
  j["points"] = pts;
  return j;
}

struct OcpInputs {
  OcpSpec spec;
  Scenario scenario;
};

// Solves and writes; the shared tail of both commands.
int solve_and_write(const char* command, const char* approach, const OcpInputs& in, const ParsedArgs& a,
                    const std::vector<tg_point>& warm, std::ostream& out, std::ostream& err) {
  OutputSet outputs;
  if (a.has("-o")) check_output_file(a.value("-o"));
  const OcpRuntimeLibrary runtime(in.spec);
  const tg_ocp_settings settings = ocp_settings(runtime, a);
  const CScenario c = to_c_scenario(in.scenario);
  std::vector<tg_point> nodes;
  tg_ocp_info info{};
  const auto t0 = std::chrono::steady_clock::now();
  runtime.solve(c.sc, settings, warm, nodes, info);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (info.status == TG_OCP_STATUS_BAD_INPUT)
    throw InputError("the OCP runtime refused the scenario or the start point (status bad_input)");
  const std::string status = runtime.status_name(info.status);
  const nlohmann::json j = ocp_trajectory_json(approach, status, info, seconds, nodes);
  if (a.has("-o")) outputs.stage_json(a.value("-o"), j);
  outputs.commit();
  if (!a.has("-o")) out << j.dump(2) << "\n";
  if (status == "enters_between_nodes") {
    err << fmt::format("trajgen {}: status {} after {} SCP iterations: the nodes hold, but the collocation "
                       "polynomial between them enters a body (smallest h {:.3g} after {} repair round(s))\n",
                       command, status, info.iterations, info.between_min_h, info.between_repairs);
    return 1;
  }
  if (status != "feasible") {
    err << fmt::format("trajgen {}: status {} after {} SCP iterations (max defect {:.3g}, max violation {:.3g})\n",
                       command, status, info.iterations, info.defect_max, info.max_violation);
    return 1;
  }
  // The claim is the nodes' (docs/ocp.md); the path between them is reported
  // beside it, loudly when it enters a body.
  if (info.between_min_h < 0.0)
    err << fmt::format("trajgen {}: feasible at the nodes, but the collocation polynomial between them enters a "
                       "body (smallest h {:.3g} after {} repair round(s)): check it with `trajgen check` before "
                       "flying it (docs/ocp.md, \"Between the nodes\")\n",
                       command, info.between_min_h, info.between_repairs);
  return 0;
}

}  // namespace

int run_ocp_solve_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {"-o", "--max-iterations", "--qp-budget"}, {"--help", "-h", "--clear-between"});
  if (a.has("--help") || a.has("-h")) {
    out << kOcpSolveHelp << "  -o FILE            write the trajectory to FILE (atomically)\n" << kOcpSettingsHelp;
    return 0;
  }
  if (a.positional.size() != 2) {
    err << "trajgen solve: expected OCP_SPEC and SCENARIO (try trajgen solve --help)\n";
    return 2;
  }
  OcpInputs in;
  try {
    in.spec = load_ocp_spec(a.positional[0]);
    const Spec rules = geometric_view(in.spec); /* the scenario rules of load_scenario */
    in.scenario = load_scenario(a.positional[1], &rules);
  } catch (const InputError& e) {
    err << "trajgen solve: " << e.what() << "\n";
    return 2;
  }
  return solve_and_write("solve", "ocp_cold", in, a, {}, out, err);
}

int run_refine_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a =
      parse_args(args, {"-o", "--geometric", "--max-iterations", "--qp-budget"}, {"--help", "-h", "--clear-between"});
  if (a.has("--help") || a.has("-h")) {
    out << kRefineHelp << kOcpSettingsHelp;
    return 0;
  }
  const size_t expected = a.has("--geometric") ? 2 : 3;
  if (a.positional.size() != expected) {
    err << (a.has("--geometric")
                ? "trajgen refine: expected OCP_SPEC and SCENARIO with --geometric (try trajgen refine --help)\n"
                : "trajgen refine: expected OCP_SPEC, SCENARIO and GEOMETRIC_TRAJECTORY (try trajgen refine --help)\n");
    return 2;
  }
  OcpInputs in;
  std::vector<tg_point> warm;
  try {
    in.spec = load_ocp_spec(a.positional[0]);
    const Spec rules = geometric_view(in.spec); /* the scenario rules of load_scenario */
    in.scenario = load_scenario(a.positional[1], &rules);
    Trajectory geometric;
    if (a.has("--geometric")) {
      const Spec geo = load_spec(a.value("--geometric"));
      const Scenario geo_scenario = load_scenario(a.positional[1], &geo);
      const RuntimeLibrary runtime(geo);
      geometric = solve_scenario(runtime, geo_scenario, runtime.default_settings(), nullptr);
      // said on stderr: the OCP file's fields are fixed (docs/ocp.md)
      err << "trajgen refine: the geometric solve (" << geo.name << ") ended " << geometric.status << "\n";
    } else {
      geometric = load_trajectory(a.positional[2]);
    }
    for (const TrajectoryPoint& p : geometric.points) warm.push_back(to_c_point(p));
    if (warm.size() < 2 || warm.size() > 256)
      throw InputError(fmt::format("{}: points: {} points; a warm start needs 2 ... 256",
                                   a.has("--geometric") ? a.value("--geometric") : a.positional[2], warm.size()));
  } catch (const InputError& e) {
    err << "trajgen refine: " << e.what() << "\n";
    return 2;
  }
  try {
    return solve_and_write("refine", "ocp_warm", in, a, warm, out, err);
  } catch (const InputError& e) {
    err << "trajgen refine: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace trajgen
