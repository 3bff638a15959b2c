// `trajgen generate OCP_SPEC -o DIR` for a spec of kind "ocp_lgl"
// (docs/ocp.md, "The generated folder"): the emitted QP solver of the SCP
// subproblem's pattern (ocp_structure.hpp), the layout the runtime writes
// the QP's values through, the LGL tables, the public header and the report.
#pragma once
#include <filesystem>
#include <string>
#include <vector>
#include "emit/spec_folder.hpp"
#include "spec/ocp_spec.hpp"

namespace trajgen::ocp {

struct OcpGenerateReport : QpReport {
  std::string name;
  int nodes = 0;  // N, the LGL degree (N + 1 nodes)
  int obstacle_capacity = 0, obstacle_slots = 0;
};

// The files generate_ocp writes, in the order written.
const std::vector<std::string>& ocp_generated_files();

// Writes <dir>/tg_qp.{h,c}, <dir>/tg_ocp_layout.{h,c}, <dir>/tg_names.h,
// <dir>/trajgen_ocp_solver.h and <dir>/report.json. Deterministic: same
// spec, same bytes. Throws InputError (the field named) for a spec
// validate_ocp_spec refuses.
OcpGenerateReport generate_ocp(const OcpSpec& spec, const std::filesystem::path& dir);

}  // namespace trajgen::ocp
