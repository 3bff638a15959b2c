// The error every reader of the host tool throws for bad input (a spec, a
// scenario, a trajectory, a QP instance, a command-line value): what() is
// one line "<field>: <reason>", the field written as a JSON path such as
// "vehicle.mass" or "obstacles[2].semi_axes[1]". The command line turns it
// into exit status 2. In common/ so that qp/ and spec/ share it without
// qp/ depending on spec/.
#pragma once
#include <stdexcept>

namespace trajgen {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace trajgen
