// `trajgen check SPEC SCENARIO TRAJECTORY [--plot FILE.svg] [--json]`.
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace trajgen {

// args: the arguments after the word "check". Prints the report to out
// (text, or one JSON object with --json), errors to err. Returns 0 when the
// trajectory is verified feasible, 1 when it is not, 2 on bad input or usage.
int run_check_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace trajgen
