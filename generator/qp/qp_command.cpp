#include "qp/qp_command.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include "qp/qp_harness.hpp"
#include "qp/qp_json.hpp"
#include "qp/qps_reader.hpp"
#include "spec/spec.hpp"

namespace trajgen {
namespace {

const char* kUsage =
    "usage: trajgen qp INSTANCE [--emit DIR]\n"
    "  Solves a QP (QP JSON, or QPS/SIF) with a solver emitted for its sparsity,\n"
    "  compiled by $CC (default cc) -O2, and prints one JSON line:\n"
    "  {\"status\":...,\"objective\":...,\"iterations\":...,\"solve_time_s\":...}\n"
    "  --emit DIR       keep the emitted solver, driver and data in DIR\n"
    "  --tolerance T    relative and absolute tolerance (default 1e-12: tight, for\n"
    "                   comparing with reference optima; generated code defaults to 1e-9)\n";

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

QpInstance read_qp_instance(const std::string& path) {
  std::string ext = lower_extension(path);
  bool json = ext == ".json";
  if (ext != ".json" && ext != ".sif" && ext != ".qps" && ext != ".mps") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open file", path));
    char c = 0;
    while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {}
    json = c == '{';
  }
  return json ? read_qp_json_file(path) : read_qps_file(path);
}

int run_qp_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string instance, emit_dir;
  double tolerance = 1e-12;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
    if (a == "--emit") {
      if (i + 1 >= args.size()) {
        err << "trajgen qp: --emit needs a directory\n";
        return 1;
      }
      emit_dir = args[++i];
    } else if (a == "--tolerance") {
      char* end = nullptr;
      if (i + 1 < args.size()) tolerance = std::strtod(args[i + 1].c_str(), &end);
      if (i + 1 >= args.size() || *end != '\0' || !(tolerance > 0 && tolerance < 1)) {
        err << "trajgen qp: --tolerance needs a number in (0, 1)\n";
        return 1;
      }
      ++i;
    } else if (!a.empty() && a[0] == '-') {
      err << "trajgen qp: unknown option " << a << "\n";
      return 1;
    } else if (instance.empty()) {
      instance = a;
    } else {
      err << "trajgen qp: more than one instance given (" << a << ")\n";
      return 1;
    }
  }
  if (instance.empty()) {
    err << "trajgen qp: no instance given (see --help)\n";
    return 1;
  }
  std::filesystem::path dir;
  bool temporary = emit_dir.empty();
  try {
    QpInstance qp = read_qp_instance(instance);
    dir = temporary ? make_temp_dir("trajgen-qp") : std::filesystem::path(emit_dir);
    EmitOptions options;
    options.tolerance = tolerance;
    options.origin = "emitted by trajgen qp for " + std::filesystem::path(instance).filename().string();
    CompiledQpSolver solver(qp.pattern, dir, options);
    QpRunResult r = solver.run({qp}, 5).at(0);
    nlohmann::json line{{"status", qp_status_name(r.status)},
                        {"objective", r.objective + qp.objective_constant},
                        {"iterations", r.iterations},
                        {"solve_time_s", r.solve_time_s}};
    out << line.dump() << "\n";
  } catch (const std::exception& e) {
    err << "trajgen qp: " << e.what() << "\n";
    if (temporary && !dir.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
    return 2;
  }
  if (temporary) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return 0;
}

}  // namespace trajgen
