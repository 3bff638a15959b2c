// Position tables stored by runs (generator/model/position_runs.hpp): the
// runs give back every entry of the real layout tables of every spec in
// problems/ and of random tables, and the emitted ascent_n30 tables are a
// quarter of the plain ones.
#include <catch2/catch.hpp>

#include <random>
#include "model/position_runs.hpp"
#include "model/scp_structure.hpp"
#include "spec/spec.hpp"

using namespace trajgen;

TEST_CASE("position runs: round trip on random tables", "[layout]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int width = 1 + static_cast<int>(rng() % 12), blocks = 1 + static_cast<int>(rng() % 40);
    std::vector<int> t(width * blocks);
    // Affine stretches with random breaks, and some -1 entries: the real tables' shape.
    std::vector<int> base(width), step(width);
    for (int b = 0; b < blocks; ++b) {
      if (b == 0 || rng() % 6 == 0)
        for (int j = 0; j < width; ++j) {
          base[j] = rng() % 5 == 0 ? -1 : static_cast<int>(rng() % 3000);
          step[j] = base[j] < 0 ? 0 : static_cast<int>(rng() % 40);
        }
      for (int j = 0; j < width; ++j) t[b * width + j] = base[j] < 0 ? -1 : base[j] + b * step[j];
    }
    const PositionRuns r = compress_position_table(t, width);
    CHECK(expand_position_runs(r) == t);
    CHECK(r.run_of_block.size() == static_cast<size_t>(blocks));
  }
}

TEST_CASE("position runs: the layout tables of the problems/ specs", "[layout]") {
  for (const char* name : {"ascent_n5", "ascent_n10", "ascent_n20", "ascent_n30"}) {
    const Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/" + name + ".json");
    const ScpStructure st = build_scp_structure(spec);
    size_t plain = 0, stored = 0;
    for (auto [table, blocks] : {std::pair{&st.clearance_pos, st.points}, {&st.segment_clearance_pos, st.points + 1},
                                 {&st.segment_pos, st.points + 1}, {&st.spacing_pos, st.points},
                                 {&st.time_pos, st.points}}) {
      const int width = static_cast<int>(table->size()) / blocks;
      const PositionRuns r = compress_position_table(*table, width);
      CHECK(expand_position_runs(r) == *table);
      plain += table->size();
      stored += r.base.size() + r.step.size();
    }
    INFO(name << ": " << plain << " entries stored as " << stored);
    if (std::string(name) == "ascent_n30") CHECK(4 * stored < plain + plain / 5);
  }
}
