// Writes tg_layout.h / tg_layout.c: sizes, offsets, the position tables of an
// ScpStructure and the spec's constants, for the C runtime.
#pragma once
#include <filesystem>
#include <string>
#include "model/scp_structure.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// C literal of a double that reads back to the same bits (shortest round
// trip), always with a '.' or exponent so C never sees an int.
std::string layout_c_double(double value);

// Same structure and spec: same bytes.
// runtime_workspace_bytes becomes TG_RUNTIME_WORKSPACE_BYTES.
void emit_layout(const Spec& spec, const ScpStructure& structure, long long runtime_workspace_bytes,
                 const std::filesystem::path& dir);

}  // namespace trajgen
