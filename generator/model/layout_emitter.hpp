// Writes tg_layout.h / tg_layout.c: sizes, offsets, the position tables of an
// ScpStructure and the spec's constants, for the C runtime.
#pragma once
#include <filesystem>
#include <string>
#include "model/scp_structure.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// Same structure and spec: same bytes.
// runtime_workspace_bytes becomes TG_RUNTIME_WORKSPACE_BYTES.
void emit_layout(const Spec& spec, const ScpStructure& structure, long long runtime_workspace_bytes,
                 const std::filesystem::path& dir);

}  // namespace trajgen
