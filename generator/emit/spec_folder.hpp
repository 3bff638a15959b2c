// What every generated folder shares, whatever the problem family
// (model/generate_problem.cpp: the geometric problem; ocp/generate_ocp.cpp:
// the LGL-collocated OCP): the emitted QP solver's options from a spec's
// name and QP settings, the per-spec C names (tg_names.h), the position
// tables' narrowest type, and report.json's QP fields. One code path, so
// that the families' folders follow the same rules.
#pragma once
#include <filesystem>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "qp/qp_emitter.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// The options emit_qp_solver gets for a spec: its QP settings as the
// solver's defaults, tg_names.h included first (the spec's C names), and
// the origin line.
EmitOptions spec_qp_options(const QpSettings& qp, const std::string& origin);

// "ascent_n30" -> "ASCENT_N30".
std::string upper_name(std::string name);
// "tg_solve_with" -> "<spec>_solve_with".
std::string spec_renamed(const std::string& spec, const std::string& tg_name);

// Every symbol with linkage of the emitted QP solver (templates/tg_qp.h.in,
// prefix tg_qp): functions, pattern tables and, so that two specs' types
// never share a name, its types.
std::vector<std::string> qp_solver_symbol_names();

// One group of renamed symbols of tg_names.h.
struct NameBlock {
  std::string title;               // the comment above it
  std::vector<std::string> names;  // tg_... names, in order
};

// The text of <dir>/tg_names.h: comment (the lines between the first and
// the include guard, each starting " * "), the guard refusing two specs'
// internal headers in one translation unit, TG_SPEC_NAME, the blocks.
// public_header: what the guard's message tells a program to include.
std::string names_header_text(const std::string& spec, const std::string& comment,
                              const std::vector<NameBlock>& blocks,
                              const std::string& public_header = "trajgen_solver.h");

// The narrowest signed type that holds every position of the tables (-1:
// absent): "int16_t" up to 32767, else "int32_t".
std::string narrowest_position_type(const std::vector<const std::vector<int>*>& tables);
// "const <type> name[n] = {...};\n\n", 16 a row, each followed by ','.
std::string position_table(const std::string& type, const std::string& name, const std::vector<int>& values);

// "#define NAME value\n", a negative value in parentheses; doubles as
// c_double spells them.
std::string define_int(const std::string& name, long long value);
std::string define_double(const std::string& name, double value);
// The vehicle's constants (problem.md Sec. 1) and the state bounds as
// <prefix>MASS ... <prefix>PSI_HI, each block under its comment.
std::string vehicle_and_bounds_macros(const std::string& prefix, const Vehicle& vehicle,
                                      const ControlBounds& controls, const StateBounds& bounds);

// The QP a folder's solver was emitted for, and what its analysis found.
struct QpReport {
  int n = 0, p = 0, m = 0;
  int p_nnz = 0, a_nnz = 0, g_nnz = 0;
  FactorReport factor;
};
QpReport make_qp_report(const QpPattern& pattern, const FactorReport& factor);
// report.json's fields of the QP: sizes and nnz, KKT form, factor, flops,
// the QP solver's workspace ...
void report_qp_sizes(nlohmann::ordered_json& j, const QpReport& r);
// ... and its worst-case instruction counts and ordering (after any
// family-specific fields).
void report_qp_wcet(nlohmann::ordered_json& j, const FactorReport& f);
// Writes j (2-space indent, final newline) to <dir>/report.json.
void write_report(const std::filesystem::path& dir, const nlohmann::ordered_json& j);
// The lines `trajgen generate` prints after "<name>: wrote <dir>".
std::string qp_summary(const QpReport& r);

}  // namespace trajgen
