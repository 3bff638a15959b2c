// Writes the per-spec C names of one generated folder (issue 10):
//   tg_names.h       #define renames of every symbol with linkage that the
//                    spec's generated files and the spec-dependent runtime
//                    sources (runtime/tg_scp.c) define, tg_x -> <name>_x;
//                    included first by tg_qp.h, tg_layout.h and tg_scp.c, so
//                    the sources keep their tg_ spelling while the objects
//                    export <name>_... and two specs link into one program.
//   trajgen_solver.h the public header of the spec: N, the obstacle
//                    capacity, the workspace size as macros named after the
//                    spec, and the prefixed entry points. Needs only the
//                    spec-independent runtime headers (tg_runtime.h).
#pragma once
#include <filesystem>
#include <string>
#include <vector>
#include "spec/spec.hpp"

namespace trajgen {

// The unprefixed names tg_names.h renames (functions, tables, types), in
// the order written. Exposed for tests.
std::vector<std::string> spec_symbol_names();

// Same spec and size: same bytes.
void emit_names(const Spec& spec, long long runtime_workspace_bytes, const std::filesystem::path& dir);

}  // namespace trajgen
