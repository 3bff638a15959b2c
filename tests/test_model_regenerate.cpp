// The committed generated/<name>/ folders are what generate_problem writes
// for the default spec (ascent_n30) and for every geometric problems/*.json,
// and what generate_ocp writes for every optimal-control one (ocp_lgl).
// TRAJGEN_REGENERATE=1 rewrites them instead of comparing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "model/generate_problem.hpp"
#include "ocp/generate_ocp.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/spec.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> problem_files(SpecKind kind) {
  const fs::path problems = fs::path(TRAJGEN_SOURCE_DIR) / "problems";
  std::vector<fs::path> files;
  if (fs::exists(problems))
    for (const auto& e : fs::directory_iterator(problems))
      if (e.path().extension() == ".json" && load_spec_kind(e.path().string()) == kind) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Spec> committed_specs() {
  std::vector<Spec> specs;
  Spec def;
  def.name = "ascent_n30";
  specs.push_back(def);
  const std::vector<fs::path> files = problem_files(SpecKind::geometric);
  for (const auto& f : files) {
    Spec s = load_spec(f.string());
    if (s.name != def.name) specs.push_back(s);
  }
  return specs;
}

}  // namespace

TEST_CASE("generated folders are what generate_problem writes", "[model]") {
  const bool rewrite = std::getenv("TRAJGEN_REGENERATE") != nullptr;
  const fs::path tmp = fs::temp_directory_path() / ("trajgen_regen_" + std::to_string(::getpid()));
  for (const Spec& spec : committed_specs()) {
    const fs::path committed = fs::path(TRAJGEN_SOURCE_DIR) / "generated" / spec.name;
    const fs::path out = rewrite ? committed : tmp / spec.name;
    fs::remove_all(out);
    const GenerateReport r = generate_problem(spec, out);
    CHECK(r.n == 8 * spec.points + 1);
    CHECK(r.p == spec.points);
    if (rewrite) continue;
    INFO(spec.name);
    for (const char* f : {"tg_layout.h", "tg_layout.c", "tg_qp.h", "tg_qp.c", "tg_names.h", "trajgen_solver.h", "report.json"}) {
      INFO(f);
      REQUIRE(fs::exists(committed / f));
      CHECK(slurp(committed / f) == slurp(out / f));
    }
  }
  fs::remove_all(tmp);
}

TEST_CASE("generated OCP folders are what generate_ocp writes", "[model][ocp]") {
  const bool rewrite = std::getenv("TRAJGEN_REGENERATE") != nullptr;
  const fs::path tmp = fs::temp_directory_path() / ("trajgen_regen_ocp_" + std::to_string(::getpid()));
  const std::vector<fs::path> files = problem_files(SpecKind::ocp_lgl);
  CHECK_FALSE(files.empty());  // problems/ocp_n30.json at least
  for (const fs::path& f : files) {
    const OcpSpec spec = load_ocp_spec(f.string());
    const fs::path committed = fs::path(TRAJGEN_SOURCE_DIR) / "generated" / spec.name;
    const fs::path out = rewrite ? committed : tmp / spec.name;
    fs::remove_all(out);
    const ocp::OcpGenerateReport r = ocp::generate_ocp(spec, out);
    CHECK(r.n == 22 * (spec.nodes + 1) + 1 + spec.nodes);
    CHECK(r.p == 6 * (spec.nodes + 1) + 9);
    if (rewrite) continue;
    INFO(spec.name);
    std::vector<std::string> written;
    for (const auto& e : fs::directory_iterator(out)) written.push_back(e.path().filename().string());
    CHECK(written.size() == ocp::ocp_generated_files().size());
    for (const std::string& name : ocp::ocp_generated_files()) {
      INFO(name);
      REQUIRE(fs::exists(committed / name));
      CHECK(slurp(committed / name) == slurp(out / name));
    }
  }
  fs::remove_all(tmp);
}

TEST_CASE("generate_problem is deterministic", "[model]") {
  Spec spec;
  spec.name = "tiny";
  spec.points = 3;
  spec.obstacle_capacity = 2;
  const fs::path tmp = fs::temp_directory_path() / ("trajgen_det_" + std::to_string(::getpid()));
  generate_problem(spec, tmp / "a");
  generate_problem(spec, tmp / "b");
  for (const char* f : {"tg_layout.h", "tg_layout.c", "tg_qp.h", "tg_qp.c", "tg_names.h", "trajgen_solver.h", "report.json"})
    CHECK(slurp(tmp / "a" / f) == slurp(tmp / "b" / f));
  fs::remove_all(tmp);
}
