// The subcommands of the trajgen CLI. Each returns the process exit code:
// 0 success, 1 a solve or check that did not succeed, 2 bad input or usage.
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace trajgen {

using Args = std::vector<std::string>;

int run_generate_command(const Args& args, std::ostream& out, std::ostream& err);
int run_solve_command(const Args& args, std::ostream& out, std::ostream& err);
// `solve` with an ocp_lgl spec (run_solve_command dispatches on the kind), and
// `refine`: the OCP cold and warm (cli/ocp_solve_command.cpp).
int run_ocp_solve_command(const Args& args, std::ostream& out, std::ostream& err);
int run_refine_command(const Args& args, std::ostream& out, std::ostream& err);
int run_bench_command(const Args& args, std::ostream& out, std::ostream& err);
int run_bench_qp_command(const Args& args, std::ostream& out, std::ostream& err);
// The spec's runtime as a shared library (for python/trajgen.py).
int run_library_command(const Args& args, std::ostream& out, std::ostream& err);
int run_qp_command(const Args& args, std::ostream& out, std::ostream& err);
int run_check_command(const Args& args, std::ostream& out, std::ostream& err);

}  // namespace trajgen
