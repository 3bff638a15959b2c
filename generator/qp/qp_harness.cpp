#include "qp/qp_harness.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <fmt/format.h>
#include "qp/c_compiler.hpp"
#include "qp/template_fill.hpp"

namespace trajgen {
namespace {

std::string quoted(const std::filesystem::path& p) {
  std::string s = "'";
  for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

void check_values(const QpPattern& pat, const QpInstance& qp) {
  auto same = [](const CscPattern& a, const CscPattern& b) { return a.colptr == b.colptr && a.rowind == b.rowind; };
  if (!same(pat.P, qp.pattern.P) || !same(pat.A, qp.pattern.A) || !same(pat.G, qp.pattern.G) ||
      qp.P.size() != static_cast<size_t>(pat.P.nnz()) || qp.A.size() != static_cast<size_t>(pat.A.nnz()) ||
      qp.G.size() != static_cast<size_t>(pat.G.nnz()) || qp.q.size() != static_cast<size_t>(pat.n) ||
      qp.b.size() != static_cast<size_t>(pat.p) || qp.h.size() != static_cast<size_t>(pat.m))
    throw std::invalid_argument("QP values do not match the compiled solver's pattern");
}

std::vector<double> parse_vector(const std::string& line, const char* name, size_t count) {
  std::istringstream ss(line);
  std::string tag;
  ss >> tag;
  if (tag != name) throw std::runtime_error(fmt::format("driver output: expected {} line", name));
  std::vector<double> v;
  std::string t;
  while (ss >> t) v.push_back(std::strtod(t.c_str(), nullptr));
  if (v.size() != count) throw std::runtime_error(fmt::format("driver output: {} has wrong size", name));
  return v;
}

}  // namespace

std::string qp_status_name(int status) {
  switch (status) {
    case 0: return "solved";
    case 1: return "max_iterations";
    case 2: return "primal_infeasible";
    case 3: return "dual_infeasible";
    case 4: return "numerical_error";
    default: return "unknown";
  }
}

int run_logged(const std::string& command, const std::filesystem::path& log, std::string* first_error) {
  int rc = std::system((command + " > " + quoted(log) + " 2>&1").c_str());
  if (rc != 0 && first_error) {
    std::ifstream in(log);
    std::string line;
    first_error->clear();
    while (std::getline(in, line))
      if (line.find("error") != std::string::npos || first_error->empty()) {
        *first_error = line;
        if (line.find("error") != std::string::npos) break;
      }
  }
  return rc;
}

std::filesystem::path make_temp_dir(const std::string& stem) {
  std::string tmpl = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("cannot create a temporary directory");
  return std::filesystem::path(buf.data());
}

CompiledQpSolver::CompiledQpSolver(const QpPattern& pattern, const std::filesystem::path& dir,
                                   const EmitOptions& options, const std::string& extra_flags)
    : pattern_(pattern), dir_(dir) {
  report_ = emit_qp_solver(pattern, options, dir);
  TemplateValues v{{"PL", options.prefix}, {"PU", [&] {
                     std::string u = options.prefix;
                     for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                     return u;
                   }()}};
  {
    std::ofstream out(dir / "driver.c", std::ios::binary);
    out << fill_template(read_template("qp_driver.c.in"), v, "qp_driver.c.in");
  }
  std::string cmd = fmt::format("{} {} {} -o {} {} {}", c_compiler(), c_flags(), extra_flags, quoted(dir / "driver"),
                                quoted(dir / "driver.c"), quoted(dir / (options.prefix + ".c")));
  std::string err;
  auto t0 = std::chrono::steady_clock::now();
  if (run_logged(cmd, dir / "compile.log", &err) != 0)
    throw std::runtime_error(fmt::format("compiling the emitted solver failed: {}", err));
  compile_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<QpRunResult> CompiledQpSolver::run(const std::vector<QpInstance>& instances, int repeats,
                                               int max_iterations) const {
  const std::filesystem::path data = dir_ / "data.txt", output = dir_ / "output.txt";
  {
    std::ofstream out(data, std::ios::binary);
    out << instances.size() << " " << repeats << " " << max_iterations << "\n";
    auto put = [&](const std::vector<double>& v) {
      for (double d : v) out << fmt::format("{:a} ", d);
      out << "\n";
    };
    for (const QpInstance& qp : instances) {
      check_values(pattern_, qp);
      put(qp.P); put(qp.q); put(qp.A); put(qp.b); put(qp.G); put(qp.h);
    }
  }
  std::string err;
  if (run_logged(quoted(dir_ / "driver") + " " + quoted(data), output, &err) != 0)
    throw std::runtime_error(fmt::format("running the emitted solver failed: {}", err));
  std::ifstream in(output);
  std::string line;
  std::getline(in, line);
  if (std::sscanf(line.c_str(), "workspace_bytes %lld", &workspace_bytes_) != 1)
    throw std::runtime_error("driver output: no workspace_bytes line");
  std::vector<QpRunResult> results;
  for (size_t k = 0; k < instances.size(); ++k) {
    QpRunResult r;
    std::getline(in, line);
    std::istringstream ss(line);
    std::string tag, obj, pres, dres, gap, time, infeas;
    ss >> tag >> r.status >> r.iterations >> obj >> pres >> dres >> gap >> time >> infeas >> r.dynamic_regularisations;
    if (tag != "result" || !ss) throw std::runtime_error("driver output: bad result line");
    auto d = [](const std::string& s) { return std::strtod(s.c_str(), nullptr); };
    r.objective = d(obj);
    r.primal_residual = d(pres);
    r.dual_residual = d(dres);
    r.gap = d(gap);
    r.solve_time_s = d(time);
    r.infeasibility_residual = d(infeas);
    std::getline(in, line);
    r.x_text = line;
    r.x = parse_vector(line, "x", pattern_.n);
    std::getline(in, line);
    r.y = parse_vector(line, "y", pattern_.p);
    std::getline(in, line);
    r.z = parse_vector(line, "z", pattern_.m);
    std::getline(in, line);
    r.s = parse_vector(line, "s", pattern_.m);
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace trajgen
