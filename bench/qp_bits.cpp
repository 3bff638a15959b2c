// qp_bits OUT.txt [--mm DIR] [--dump DIR]... : solves fixed QP sets with the
// emitted solver in every KKT form and writes every result bit (status,
// iterations, info fields, x y z s as hex floats; not the time) to OUT.txt,
// and the workspace sizes to OUT.txt.workspace. Two OUT.txt files from two
// versions of the emitter are compared with diff: same bits out
// (docs/qp_solver.md, "Memory"). Sets: the random known-optimum SCP-like QPs
// of tests/test_qp_random.cpp, the Maros-Meszaros instances of DIR (*.SIF),
// the QP dumps (qp_*.json, one pattern per DIR) of `trajgen solve --dump-qp`.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <cstdlib>
#include <fmt/format.h>
#include "qp/qp_harness.hpp"
#include "qp/qp_json.hpp"
#include "qp/qps_reader.hpp"
#include "qp/scp_like_qp.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

struct Form {
  std::string name;
  EmitOptions options;
};

// $QP_BITS_LIMITS (e.g. "6 13"): more forms, condensed with those row limits
// (not with $QP_BITS_AUTOMATIC_ONLY).
std::vector<Form> forms() {
  std::vector<Form> f(4);
  if (const char* e = std::getenv("QP_BITS_LIMITS")) {
    std::istringstream in(e);
    int limit;
    while (in >> limit) {
      Form x;
      x.name = fmt::format("condensed<={}", limit);
      x.options.kkt_form = KktForm::condensed;
      x.options.condense_max_row_nnz = limit;
      f.push_back(x);
    }
  }
  f[0].name = "automatic";
  f[1].name = "full";
  f[1].options.kkt_form = KktForm::full;
  f[2].name = "condensed";
  f[2].options.kkt_form = KktForm::condensed;
  f[3].name = "condensed<=4";
  f[3].options.kkt_form = KktForm::condensed;
  f[3].options.condense_max_row_nnz = 4;
  // $QP_BITS_AUTOMATIC_ONLY=1: only the automatic form (large sets).
  if (const char* e = std::getenv("QP_BITS_AUTOMATIC_ONLY"); e && std::string(e) == "1") f.resize(1);
  return f;
}

void run_set(const std::string& name, const std::vector<QpInstance>& qps, std::ostream& out, std::ostream& ws,
             int max_iterations) {
  for (const Form& form : forms()) {
    const fs::path dir = make_temp_dir("qp-bits");
    EmitOptions o = form.options;
    o.tolerance = 1e-9;
    CompiledQpSolver solver(qps.front().pattern, dir, o);
    const std::vector<QpRunResult> r = solver.run(qps, 1, max_iterations);
    ws << fmt::format("{} {} {} rows<={} {}\n", name, form.name, solver.report().kkt_form,
                      solver.report().eliminated_max_row_nnz, solver.workspace_bytes());
    for (size_t k = 0; k < r.size(); ++k) {
      const QpRunResult& x = r[k];
      out << fmt::format("{} {} {} {} it {} {:a} {:a} {:a} {:a} {:a} {}\n", name, form.name, k, x.status,
                         x.iterations, x.objective, x.primal_residual, x.dual_residual, x.gap,
                         x.infeasibility_residual, x.dynamic_regularisations);
      for (const auto* v : {&x.x, &x.y, &x.z, &x.s}) {
        for (double d : *v) out << fmt::format("{:a} ", d);
        out << "\n";
      }
    }
    std::cerr << name << " " << form.name << " done\n";
    fs::remove_all(dir);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: qp_bits OUT.txt [--mm DIR] [--dump DIR]...\n";
    return 2;
  }
  std::ofstream out(argv[1]), ws(std::string(argv[1]) + ".workspace");
  {
    ScpLikeSize big;
    ScpLikeSize small;
    small.points = 12; small.obstacles = 8; small.coupling_rows = 60; small.slacks = 36;
    small.bound_rows = 40; small.equalities = 10;
    for (int family = 0; family < 2; ++family) {
      const QpPattern pattern = scp_like_pattern(family ? small : big);
      std::vector<QpInstance> qps;
      for (int k = 0; k < (family ? 20 : 30); ++k)
        qps.push_back(make_known_optimum_qp(pattern, (family ? 2000 : 1000) + k, k % 2 == 1).qp);
      run_set(family ? "random_eq" : "random", qps, out, ws, 0);
    }
  }
  for (int a = 2; a + 1 < argc; a += 2) {
    const std::string opt = argv[a];
    const fs::path dir = argv[a + 1];
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (opt == "--mm") {
      for (const fs::path& f : files)
        if (f.extension() == ".SIF") run_set(f.stem().string(), {read_qps_file(f.string())}, out, ws, 100);
    } else if (opt == "--dump") {
      std::vector<QpInstance> qps;
      for (const fs::path& f : files)
        if (f.extension() == ".json" && f.filename().string().rfind("qp_", 0) == 0)
          qps.push_back(read_qp_json_file(f.string()));
      if (!qps.empty()) run_set("dump_" + dir.filename().string(), qps, out, ws, 0);
    }
  }
  return 0;
}
