// The worst-case instruction counts that tg_qp.h states (TG_QP_WCET_*) bound
// what was measured: bench/results/wcet_model.json holds, for each spec of
// problems/, the measured worst case per IPM iteration and per call (built
// from measured parts: bench/cortex_m7/run.sh on QEMU, bench/callgrind_qp.sh
// on the host) and the measured solves, as bench/qp_wcet/fit_model.py wrote
// them; the committed headers must carry exactly the values it computed and
// bound every one of them. (The live host measurement is the ctest
// qp_wcet_callgrind, which needs valgrind.)
#include <catch2/catch.hpp>

#include <fstream>
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::map<std::string, long long> wcet_macros(const std::string& header_path) {
  std::ifstream in(header_path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::map<std::string, long long> out;
  const std::regex def(R"(#define TG_QP_WCET_([A-Z_]+)_INSTR_(M7|HOST) ([0-9]+))");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), def); it != std::sregex_iterator(); ++it)
    out[(*it)[1].str() + "_" + (*it)[2].str()] = std::stoll((*it)[3].str());
  return out;
}

}  // namespace

TEST_CASE("the emitted worst-case instruction counts bound the measured ones", "[qp][wcet]") {
  std::ifstream in(std::string(TRAJGEN_SOURCE_DIR) + "/bench/results/wcet_model.json");
  REQUIRE(in);
  const nlohmann::json model = nlohmann::json::parse(in);
  REQUIRE(model.at("specs").size() == 5);
  for (const auto& spec : model.at("specs")) {
    const std::string name = spec.at("name").get<std::string>();
    const auto macros = wcet_macros(std::string(TRAJGEN_SOURCE_DIR) + "/generated/" + name + "/tg_qp.h");
    REQUIRE(macros.size() == 8);
    for (const char* target : {"m7", "host"}) {
      INFO(name << " " << target);
      const std::string t = std::string(target) == "m7" ? "M7" : "HOST";
      const auto& e = spec.at(target).at("emitted");
      const auto& m = spec.at(target).at("measured");
      // the header says what the fit computed
      CHECK(macros.at("ITERATION_" + t) == e.at("iteration").get<long long>());
      CHECK(macros.at("OVERHEAD_" + t) == e.at("overhead").get<long long>());
      CHECK(macros.at("REFINE_STEP_" + t) == e.at("refine_step").get<long long>());
      CHECK(macros.at("RUIZ_PASS_" + t) == e.at("ruiz_pass").get<long long>());
      // and bounds the measurement: the worst cases built from measured
      // parts, the measured maxima, and every measured solve
      const double iteration = static_cast<double>(macros.at("ITERATION_" + t));
      const double overhead = static_cast<double>(macros.at("OVERHEAD_" + t));
      const double step = static_cast<double>(macros.at("REFINE_STEP_" + t));
      CHECK(iteration >= m.at("iteration_worst").get<double>());
      CHECK(overhead >= m.at("overhead_worst").get<double>());
      CHECK(iteration >= m.at("iteration_max").get<double>());
      CHECK(overhead >= m.at("overhead_max").get<double>());
      CHECK(iteration + 2 * step >= m.at("iteration_worst_refine_bound").get<double>());
      CHECK(overhead + 2 * step >= m.at("overhead_worst_refine_bound").get<double>());
      CHECK(step >= m.at("refine_step").get<double>());
      CHECK(spec.at(target).at("worst_solve_over_bound").get<double>() <= 1.0);
      CHECK(spec.at(target).at("solves").get<int>() > 50);
    }
  }
}

// The largest unit costs of bench/results/wcet_flown.txt (a markdown table:
// ... | instructions | per step | per pair |).
struct FlownUnitCosts {
  double step = 0, pair = 0;
};

// The rows of a Markdown table in bench/results/ whose first cell is a
// number, split at '|' (cell 0 is the text before the first '|').
std::vector<std::vector<std::string>> numeric_rows(const std::string& file, size_t min_cells) {
  std::ifstream in(std::string(TRAJGEN_SOURCE_DIR) + "/bench/results/" + file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(cell);
    if (cells.size() >= min_cells && cells[1].find_first_of("0123456789") != std::string::npos)
      rows.push_back(cells);
  }
  return rows;
}

FlownUnitCosts flown_unit_costs() {
  FlownUnitCosts c;
  for (const auto& cells : numeric_rows("wcet_flown.txt", 10)) {
    if (cells[8].find('-') == std::string::npos) c.step = std::max(c.step, std::stod(cells[8]));
    if (cells[9].find('-') == std::string::npos) c.pair = std::max(c.pair, std::stod(cells[9]));
  }
  REQUIRE(c.step > 0);
  REQUIRE(c.pair > 0);
  return c;
}

// Unit costs of the corridor search and its grid's edge count
// (bench/results/wcet_corridor.txt, bench/corridor_wcet/run.sh): the largest
// measured per edge and per evaluated (point, obstacle) pair.
struct CorridorUnitCosts {
  double edge = 0, pair = 0, edges = 0;
};

CorridorUnitCosts corridor_unit_costs() {
  CorridorUnitCosts c;
  for (const auto& cells : numeric_rows("wcet_corridor.txt", 9)) {
    c.edges = std::max(c.edges, std::stod(cells[4]));
    if (cells[7].find('-') == std::string::npos) c.edge = std::max(c.edge, std::stod(cells[7]));
    if (cells[8].find('-') == std::string::npos) c.pair = std::max(c.pair, std::stod(cells[8]));
  }
  REQUIRE(c.edge > 0);
  REQUIRE(c.pair > 0);
  REQUIRE(c.edges > 0);
  return c;
}

double flown_max_steps() {
  std::ifstream in(std::string(TRAJGEN_SOURCE_DIR) + "/runtime/tg_flown_path.h");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::smatch m;
  REQUIRE(std::regex_search(s, m, std::regex(R"(#define TG_FLOWN_MAX_STEPS ([0-9]+))")));
  return std::stod(m[1].str());
}

TEST_CASE("the runtime's worst-case instruction counts bound the measured ones", "[qp][wcet]") {
  std::ifstream in(std::string(TRAJGEN_SOURCE_DIR) + "/bench/results/wcet_runtime.json");
  REQUIRE(in);
  const nlohmann::json model = nlohmann::json::parse(in);
  REQUIRE(model.at("specs").size() == 5);
  for (const auto& spec : model.at("specs")) {
    const std::string name = spec.at("name").get<std::string>();
    INFO(name);
    std::ifstream h(std::string(TRAJGEN_SOURCE_DIR) + "/generated/" + name + "/tg_layout.h");
    std::stringstream text;
    text << h.rdbuf();
    const std::string s = text.str();
    std::map<std::string, long long> macros;
    const std::regex def(R"(#define TG_RUNTIME_WCET_([A-Z_]+)_INSTR_HOST ([0-9]+))");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), def); it != std::sregex_iterator(); ++it)
      macros[(*it)[1].str()] = std::stoll((*it)[2].str());
    REQUIRE(macros.size() == 5);
    const auto& e = spec.at("emitted");
    const auto& m = spec.at("measured");
    CHECK(macros.at("START") == e.at("start").get<long long>());
    CHECK(macros.at("PER_QP") == e.at("per_qp").get<long long>());
    CHECK(macros.at("FINISH") == e.at("finish").get<long long>());
    CHECK(macros.at("START") >= m.at("start_max").get<long long>());
    CHECK(macros.at("PER_QP") >= m.at("between_max").get<long long>());
    CHECK(macros.at("FINISH") >= m.at("finish_max").get<long long>());
    CHECK(spec.at("worst_solve_over_bound").get<double>() <= 1.0);
    // The flown check: its loop-bound worst case at the unit costs measured
    // by bench/flown_wcet/run.sh (bench/results/wcet_flown.txt), plus the
    // finish term for its recovery.
    std::ifstream spec_file(std::string(TRAJGEN_SOURCE_DIR) + "/problems/" + name + ".json");
    REQUIRE(spec_file);
    const nlohmann::json sj = nlohmann::json::parse(spec_file);
    const double steps = flown_max_steps() * (sj.at("points").get<int>() + 1);
    const double worst = flown_unit_costs().step * steps +
                         flown_unit_costs().pair * steps * sj.at("obstacle_capacity").get<int>();
    CHECK(macros.at("FLOWN_CHECK") >= static_cast<long long>(worst) + macros.at("FINISH"));
    // The corridor search: every edge of its grid (as many as measured with
    // every cell usable), every obstacle at two points of each.
    const CorridorUnitCosts cc = corridor_unit_costs();
    const double corridor_worst =
        cc.edge * cc.edges + cc.pair * 2 * cc.edges * sj.at("obstacle_capacity").get<int>();
    CHECK(macros.at("CORRIDOR") >= static_cast<long long>(corridor_worst));
  }
}
