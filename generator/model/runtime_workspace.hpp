// The size of the runtime's whole caller-owned workspace (tg_scp_workspace
// in runtime/tg_scp.c), computed at generation time so that flight code can
// size a static buffer by a macro (TG_RUNTIME_WORKSPACE_BYTES, tg_layout.h)
// and report.json can state it.
#pragma once
#include "model/scp_structure.hpp"

namespace trajgen {

// sizeof(tg_scp_workspace) with natural alignment (double 8, int 4), the
// struct's fields in their order; qp_workspace_bytes = sizeof(tg_qp_workspace).
// runtime/tg_scp.c checks at compile time that the real struct is no larger,
// and tests/test_runtime_workspace.cpp that the two are equal on the host.
long long runtime_workspace_bytes(const ScpStructure& structure, long long qp_workspace_bytes);

}  // namespace trajgen
