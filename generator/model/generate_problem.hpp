// `trajgen generate SPEC -o DIR`: the whole generated folder of one spec.
#pragma once
#include <filesystem>
#include <string>
#include "emit/spec_folder.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// The QP's sizes and factor (emit/spec_folder.hpp) and the spec's.
struct GenerateReport : QpReport {
  std::string name;
  int points = 0, obstacle_capacity = 0, obstacle_slots = 0, segment_slots = 0;
  long long runtime_workspace_bytes = 0;  // sizeof(tg_scp_workspace), modelled
};

// Writes <dir>/tg_layout.{h,c}, <dir>/tg_qp.{h,c}, <dir>/tg_names.h,
// <dir>/trajgen_solver.h and <dir>/report.json.
// Deterministic: same spec, same bytes.
GenerateReport generate_problem(const Spec& spec, const std::filesystem::path& dir);

}  // namespace trajgen
