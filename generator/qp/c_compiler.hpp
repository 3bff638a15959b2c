// The C compiler the host tool runs, and its flags: one place for every
// command that compiles emitted C (`solve` and `bench` build the runtime's
// shared object, `qp` its driver, `bench-qp` times tg_qp.c).
#pragma once
#include <string>

namespace trajgen {

// $CC, else "cc". May hold several words ("ccache gcc").
std::string c_compiler();

// Optimisation flags: $TRAJGEN_CFLAGS, else the build's default,
// TRAJGEN_DEFAULT_CFLAGS of CMakeLists.txt ("-O2", what the benchmarks quote).
std::string c_flags();

}  // namespace trajgen
