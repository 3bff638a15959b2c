// `trajgen qp INSTANCE [--emit DIR] [--tolerance T] [--help]`: emit a solver for the
// instance's sparsity, compile it with the system C compiler, solve, and
// print one JSON line {"status", "objective" (incl. c0), "iterations",
// "solve_time_s"}. Returns 0 when a status line was printed (whatever the
// status), 1 on a usage error, 2 when the instance or the build fails.
#pragma once
#include <ostream>
#include <string>
#include <vector>
#include "qp/qp_problem.hpp"

namespace trajgen {

int run_qp_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// Reads a QP instance: QP JSON (".json", or content starting with '{') or
// QPS/SIF otherwise. Throws InputError.
QpInstance read_qp_instance(const std::string& path);

}  // namespace trajgen
