#include "model/position_runs.hpp"

#include <stdexcept>
#include <fmt/format.h>

#include "emit/spec_folder.hpp"
#include "qp/c_literals.hpp"

namespace trajgen {

namespace {

std::vector<int> block_step(const std::vector<int>& table, int width, int from) {
  std::vector<int> d(width);
  for (int j = 0; j < width; ++j) d[j] = table[(from + 1) * width + j] - table[from * width + j];
  return d;
}

}  // namespace

PositionRuns compress_position_table(const std::vector<int>& table, int width) {
  PositionRuns r;
  r.width = width;
  if (width <= 0) return r;
  if (table.size() % width != 0) throw std::logic_error("compress_position_table: size not a multiple of width");
  const int blocks = static_cast<int>(table.size()) / width;
  for (int b = 0; b < blocks;) {
    std::vector<int> step(width, 0);
    int end = b + 1;  // one past the run's last block
    if (end < blocks) {
      step = block_step(table, width, b);
      while (end + 1 < blocks && block_step(table, width, end) == step) ++end;
      ++end;
    }
    const int run = static_cast<int>(r.first_block.size());
    r.first_block.push_back(b);
    r.base.insert(r.base.end(), table.begin() + b * width, table.begin() + (b + 1) * width);
    r.step.insert(r.step.end(), step.begin(), step.end());
    for (; b < end; ++b) r.run_of_block.push_back(run);
  }
  return r;
}

std::vector<int> expand_position_runs(const PositionRuns& r) {
  std::vector<int> out;
  for (std::size_t b = 0; b < r.run_of_block.size(); ++b) {
    const int run = r.run_of_block[b], k = static_cast<int>(b) - r.first_block[run];
    for (int j = 0; j < r.width; ++j) out.push_back(r.base[run * r.width + j] + k * r.step[run * r.width + j]);
  }
  return out;
}

std::string position_runs_definition(const std::string& pos_type, const std::string& name, const PositionRuns& r) {
  if (r.run_of_block.size() > 255 || r.first_block.size() > 255)
    throw std::logic_error("position_runs_definition: more than 255 blocks");
  std::string c = fmt::format("static const unsigned char {}_run[{}] = {};\n", name,
                              r.run_of_block.empty() ? 1 : r.run_of_block.size(),
                              c_int_array(r.run_of_block, 16, true));
  c += fmt::format("static const unsigned char {}_first[{}] = {};\n", name,
                   r.first_block.empty() ? 1 : r.first_block.size(), c_int_array(r.first_block, 16, true));
  c += "static " + position_table(pos_type, name + "_base", r.base);
  c += "static " + position_table(pos_type, name + "_step", r.step);
  c += fmt::format("const tg_layout_runs {} = {{{}, {}_run, {}_first, {}_base, {}_step}};\n\n", name, r.width, name,
                   name, name, name);
  return c;
}

}  // namespace trajgen
