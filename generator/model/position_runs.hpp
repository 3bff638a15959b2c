// Position tables stored by runs (docs/scp_subproblem.md, "Layout"): the
// per-point and per-segment blocks of a layout table differ, between
// neighbouring interior points, by one constant step per entry, so a run of
// such blocks is stored as its first block and that step. The runtime gets
// entry j of block b back as base[r][j] + (b - first[r]) step[r][j] with
// r = run[b] (runtime/tg_scp.c, layout_row): the same positions, a quarter
// of the flash for ascent_n30.
#pragma once
#include <string>
#include <vector>

namespace trajgen {

struct PositionRuns {
  int width = 0;                 // entries per block
  std::vector<int> run_of_block; // [blocks]
  std::vector<int> first_block;  // [runs]
  std::vector<int> base, step;   // [runs][width]
};

// Splits table (blocks of `width` entries, its size a multiple of it) into
// maximal runs of blocks whose consecutive differences are all equal,
// greedily from the first block.
PositionRuns compress_position_table(const std::vector<int>& table, int width);

// The table back (for tests): the inverse of compress_position_table.
std::vector<int> expand_position_runs(const PositionRuns& runs);

// C definitions of the run-stored table `name` (a tg_layout_runs struct and
// its static arrays) with positions of C type pos_type.
std::string position_runs_definition(const std::string& pos_type, const std::string& name, const PositionRuns& runs);

}  // namespace trajgen
