// trajgen: the command line. Each subcommand lives in its own file; this one
// only dispatches and turns any escaped exception into a one-line error.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace {

const char* kUsage =
    "usage: trajgen <command> [options]\n"
    "\n"
    "commands:\n"
    "  generate SPEC -o DIR            emit the C QP solver and layout for a problem spec\n"
    "  qp INSTANCE [--emit DIR]        emit, compile and run a solver for one QP (JSON or QPS);\n"
    "                                  statuses solved ... non_convex (see trajgen qp --help)\n"
    "  solve SPEC SCENARIO [-o TRAJ]   compute a feasible trajectory (Trajectory JSON); with an\n"
    "                                  ocp_lgl spec, the OCP from the straight line (approach 1)\n"
    "  refine OCP_SPEC SCENARIO GEO_TRAJ | --geometric GEO_SPEC\n"
    "                                  the OCP warm-started from a geometric answer (approach 3)\n"
    "  check SPEC SCENARIO TRAJ        verify a trajectory from its points alone\n"
    "  library SPEC [-o FILE]          build the spec's runtime as a shared library, print its path\n"
    "                                  (what python/trajgen.py loads)\n"
    "  bench SPEC [--count N]          Monte Carlo experiment of the paper, every answer verified\n"
    "  bench-qp SPEC...                generator benchmark: code size, compile and QP solve times\n"
    "\n"
    "`trajgen <command> --help` describes each command.\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    (args.empty() ? std::cerr : std::cout) << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "generate") return trajgen::run_generate_command(args, std::cout, std::cerr);
    if (command == "qp") return trajgen::run_qp_command(args, std::cout, std::cerr);
    if (command == "solve") return trajgen::run_solve_command(args, std::cout, std::cerr);
    if (command == "refine") return trajgen::run_refine_command(args, std::cout, std::cerr);
    if (command == "bench-qp") return trajgen::run_bench_qp_command(args, std::cout, std::cerr);
    if (command == "bench") return trajgen::run_bench_command(args, std::cout, std::cerr);
    if (command == "check") return trajgen::run_check_command(args, std::cout, std::cerr);
    if (command == "library") return trajgen::run_library_command(args, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "trajgen " << command << ": " << e.what() << "\n";
    return 2;
  }
  std::cerr << "trajgen: unknown command '" << command << "' (try trajgen --help)\n";
  return 2;
}
