// Reading a QP instance file, whatever its format: what `trajgen qp` and
// the tests read.
#pragma once
#include <string>
#include "qp/qp_problem.hpp"

namespace trajgen {

// Reads a QP instance: QP JSON (".json", or content starting with '{') or
// QPS/SIF otherwise. Throws InputError.
QpInstance read_qp_instance(const std::string& path);

}  // namespace trajgen
