// trajgen_compare: trajgen's generated SCP solver against Ipopt on the same
// geometric NLP, from the same start, every answer checked by the
// independent verifier (problem.md Sec. 5; docs/benchmarks.md).
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/runtime_library.hpp"
#include "cli/solve_scenario.hpp"
#include "ipopt/solve_with_ipopt.hpp"
#include "report/eq3_cost.hpp"
#include "report/statistics.hpp"
#include "report/svg_chart.hpp"
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;
using trajgen::bench::median;
using trajgen::bench::percentile;

namespace {

const char* kHelp =
    "usage: trajgen_compare SPEC [--count N] [--seed S] [--json FILE] [--svg-dir DIR] [--ipopt-only]\n"
    "       trajgen_compare --table7 [PROBLEMS_DIR] [--count N] [--seed S] [--json FILE] [--ipopt-only]\n"
    "\n"
    "Monte Carlo (default): N (100) seeded scenarios (random_scenario_valid, seeds S, S+1, ...),\n"
    "each solved by trajgen (the generated runtime, as `trajgen solve`) and by Ipopt (exact\n"
    "Hessian, MUMPS) from the paper's start; both answers verified. Reports verified counts,\n"
    "solve-time percentiles, the per-scenario time ratio Ipopt/trajgen, iterations, J_G,\n"
    "the Eq. 3 cost (Table 5 weights) and the flyability deviation Ad.\n"
    "--table7: N = 5, 10, 15, 20, 30 (PROBLEMS_DIR/ascent_n*.json, default problems/) on N (20)\n"
    "scenarios with two stationary and two moving obstacles, beside the paper's Table 7.\n"
    "--ipopt-only skips trajgen (when its runtime is not available).\n"
    "Each Ipopt solve runs in a fresh process (this program, --ipopt-worker) so that its\n"
    "answer does not depend on earlier solves (bench/ipopt/zeroed_stack.hpp); --in-process\n"
    "solves in this process instead.\n"
    "trajgen's settings (the spec's defaults unless given):\n";

// Set by main: how Ipopt solves are run, and this program's path, resolved
// once at start (a rebuild during a long run must not break the workers).
bool g_in_process = false;
std::string g_self;

// One Ipopt solve in a fresh process: this program with --ipopt-worker, the
// scenario and the answer passed as JSON files (doubles round-trip exactly).
Trajectory solve_ipopt(const std::string& spec_path, const Spec& spec, const Scenario& scenario) {
  if (g_in_process) return ipopt::solve_with_ipopt(spec, scenario);
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("trajgen_compare_{}", getpid());
  std::filesystem::create_directories(dir);
  const std::string in = (dir / "scenario.json").string(), out = (dir / "run.json").string();
  write_json_atomically(in, scenario_to_json(scenario));
  std::filesystem::remove(out);
  const std::string cmd = fmt::format("'{}' --ipopt-worker '{}' '{}' '{}'", g_self, spec_path, in, out);
  ipopt::IpoptRun run;
  run.status_word = "worker_failed";
  if (std::system(cmd.c_str()) == 0 && std::filesystem::exists(out)) {
    std::ifstream f(out);
    run = ipopt::ipopt_run_from_json(nlohmann::json::parse(f));
  } else {
    std::cerr << "trajgen_compare: the Ipopt worker failed: " << cmd << "\n";
  }
  return ipopt::trajectory_from_run(spec, scenario, run);
}

int ipopt_worker(const ParsedArgs& a) {
  if (a.positional.size() != 3) throw UsageError("--ipopt-worker SPEC SCENARIO OUT");
  const Spec spec = load_spec(a.positional[0]);
  std::ifstream f(a.positional[1]);
  const Scenario scenario = parse_scenario(nlohmann::json::parse(f));
  write_json_atomically(a.positional[2], ipopt::ipopt_run_to_json(ipopt::run_ipopt(spec, scenario)));
  return 0;
}

struct Outcome {
  std::string status;
  bool claimed = false, verified = false, geometric = false;
  double time_s = NAN, iterations = NAN, cost = NAN, eq3 = NAN, ad = NAN;
  std::vector<std::string> failed_checks;  // the verifier's, with their worst excess
};

Outcome assess(const Spec& spec, const Scenario& scenario, const Trajectory& traj) {
  Outcome o;
  o.status = traj.status;
  o.claimed = traj.status == "feasible";
  o.time_s = traj.solve_time_s;
  o.iterations = traj.iterations;
  if (traj.points.size() != static_cast<size_t>(spec.points + 2)) return o;
  const VerifyReport report = verify_trajectory(spec, scenario, traj);
  o.verified = o.claimed && report.points_feasible;  // both solvers claim the points only
  o.geometric = report.geometric_feasible;
  o.cost = report.recomputed_cost;
  for (const CheckSummary& c : report.summary)
    if (c.violated > 0) o.failed_checks.push_back(fmt::format("{} ({} x, max {:.3g})", c.check, c.violated, c.max_violation));
  o.eq3 = bench::eq3_cost(scenario, traj);
  if (report.flyability.computed) o.ad = report.flyability.mean_deviation;
  return o;
}

nlohmann::json to_json(const Outcome& o) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"status", o.status}, {"verified", o.verified}, {"geometric_feasible", o.geometric},
          {"solve_time_s", num(o.time_s)}, {"iterations", num(o.iterations)},
          {"cost", num(o.cost)}, {"eq3_cost", num(o.eq3)}, {"ad_mean", num(o.ad)},
          {"failed_checks", o.failed_checks}};
}

// Summary of one solver over a set of scenarios (costs and Ad over verified answers).
struct Column {
  std::vector<Outcome> runs;
  int verified() const {
    int k = 0;
    for (const auto& r : runs) k += r.verified;
    return k;
  }
  std::vector<double> pick(double Outcome::*field, bool only_verified) const {
    std::vector<double> v;
    for (const auto& r : runs)
      if (!only_verified || r.verified) v.push_back(r.*field);
    return v;
  }
};

void print_column(std::ostream& out, const std::string& name, const Column& c, int count) {
  int claimed = 0, geometric = 0;
  for (const auto& r : c.runs) {
    claimed += r.claimed;
    geometric += r.geometric;
  }
  const auto t = c.pick(&Outcome::time_s, false);
  out << fmt::format("{}\n", name);
  out << fmt::format("  verified feasible  {} / {}   (claimed {}, geometric_feasible {})\n", c.verified(),
                     count, claimed, geometric);
  out << fmt::format("  solve time [ms]    median {:.3f}  p90 {:.3f}  p99 {:.3f}  max {:.3f}\n",
                     1e3 * median(t), 1e3 * percentile(t, 90), 1e3 * percentile(t, 99), 1e3 * percentile(t, 100));
  const auto it = c.pick(&Outcome::iterations, false);
  out << fmt::format("  iterations         median {}  p90 {}  max {}\n", median(it), percentile(it, 90),
                     percentile(it, 100));
  const auto jg = c.pick(&Outcome::cost, true), e3 = c.pick(&Outcome::eq3, true), ad = c.pick(&Outcome::ad, true);
  out << fmt::format("  J_G (verified)     median {:.1f}  min {:.1f}  max {:.1f}\n", median(jg),
                     percentile(jg, 0), percentile(jg, 100));
  out << fmt::format("  Eq.3 cost (verif.) median {:.1f}  min {:.1f}  max {:.1f}\n", median(e3),
                     percentile(e3, 0), percentile(e3, 100));
  out << fmt::format("  Ad mean [m]        median {:.3f}  max {:.3f}\n", median(ad), percentile(ad, 100));
  std::map<std::string, int> statuses;
  for (const auto& r : c.runs) ++statuses[r.status];
  out << "  status words      ";
  for (const auto& [word, k] : statuses) out << fmt::format(" {} x{}", word, k);
  out << "\n";
}

// Per-scenario ratios b/a over the scenarios where both are verified (or,
// with geometric, both geometric_feasible: every constraint of the NLP holds).
std::vector<double> ratios(const Column& a, const Column& b, double Outcome::*field, bool geometric = false) {
  std::vector<double> r;
  for (size_t k = 0; k < a.runs.size() && k < b.runs.size(); ++k) {
    const bool both = geometric ? a.runs[k].geometric && b.runs[k].geometric
                                : a.runs[k].verified && b.runs[k].verified;
    if (both) r.push_back(b.runs[k].*field / a.runs[k].*field);
  }
  return r;
}

void write_pictures(const std::string& dir, const std::string& tag, const std::vector<unsigned long long>& seeds,
                    const Column& tg, const Column& ip, bool have_trajgen) {
  std::filesystem::create_directories(dir);
  const std::string tg_color = "#1f77b4", ip_color = "#d62728";
  std::vector<double> x;
  for (auto s : seeds) x.push_back(static_cast<double>(s));
  // Verified answers filled, the others open (failures are fast or slow too).
  auto times_ms = [&](const Column& c, bool verified) {
    std::vector<double> v;
    for (const auto& r : c.runs) v.push_back(r.verified == verified ? 1e3 * r.time_s : NAN);
    return v;
  };
  bench::Chart time_chart{fmt::format("Solve time per scenario ({})", tag), "scenario seed", "solve time [ms]",
                          true, false, {}};
  if (have_trajgen) {
    time_chart.series.push_back({"trajgen verified", tg_color, x, times_ms(tg, true), false, false});
    time_chart.series.push_back({"trajgen not", tg_color, x, times_ms(tg, false), false, true});
  }
  time_chart.series.push_back({"Ipopt verified", ip_color, x, times_ms(ip, true), false, false});
  time_chart.series.push_back({"Ipopt not", ip_color, x, times_ms(ip, false), false, true});
  bench::write_chart_svg(dir + "/" + tag + "_time.svg", time_chart);
  if (have_trajgen) {
    bench::Chart cost_chart{fmt::format("J_G where both are verified ({})", tag), "trajgen J_G", "Ipopt J_G",
                            false, true, {}};
    bench::ChartSeries pts{"scenario", "#444", {}, {}, false};
    for (size_t k = 0; k < tg.runs.size(); ++k)
      if (tg.runs[k].verified && ip.runs[k].verified) {
        pts.x.push_back(tg.runs[k].cost);
        pts.y.push_back(ip.runs[k].cost);
      }
    cost_chart.series.push_back(pts);
    bench::write_chart_svg(dir + "/" + tag + "_cost.svg", cost_chart);
  }
  std::vector<bench::ChartSeries> ad;
  if (have_trajgen) ad.push_back({"trajgen", tg_color, tg.pick(&Outcome::ad, true), {}, false});
  ad.push_back({"Ipopt", ip_color, ip.pick(&Outcome::ad, true), {}, false});
  bench::write_histogram_svg(dir + "/" + tag + "_ad.svg",
                             fmt::format("Flyability Ad of verified answers ({})", tag), "Ad mean [m]", ad);
}

// trajgen's side of a comparison: the spec's runtime, loaded once, and the
// settings the command line gave (--cost-passes, --max-iterations).
class TrajgenSide {
 public:
  TrajgenSide(const Spec& spec, const ParsedArgs& a, bool wanted) {
    if (!wanted) return;
    runtime_ = std::make_unique<RuntimeLibrary>(spec);
    settings_ = settings_from_args(*runtime_, a);
  }
  Trajectory solve(const Scenario& scenario) const {
    return solve_scenario(*runtime_, scenario, settings_, nullptr);
  }

 private:
  std::unique_ptr<RuntimeLibrary> runtime_;
  tg_scp_settings settings_{};
};

int monte_carlo(const ParsedArgs& a, std::ostream& out) {
  if (a.positional.size() != 1) throw UsageError("expected SPEC (try --help)");
  const int count = static_cast<int>(whole_number(a, "--count", 100, 1, 1000000));
  const auto seed0 = static_cast<unsigned long long>(whole_number(a, "--seed", 1, 0, 1LL << 62));
  const bool have_trajgen = !a.has("--ipopt-only");
  const Spec spec = load_spec(a.positional[0]);
  const TrajgenSide trajgen_side(spec, a, have_trajgen);

  Column tg, ip;
  std::vector<unsigned long long> seeds;
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < count; ++k) {
    const unsigned long long seed = seed0 + static_cast<unsigned long long>(k);
    const Scenario scenario = random_scenario_valid(seed, spec);
    seeds.push_back(seed);
    nlohmann::json row = {{"seed", seed}, {"obstacles", scenario.obstacles.size()}};
    if (have_trajgen) {
      tg.runs.push_back(assess(spec, scenario, trajgen_side.solve(scenario)));
      row["trajgen"] = to_json(tg.runs.back());
    }
    ip.runs.push_back(assess(spec, scenario, solve_ipopt(a.positional[0], spec, scenario)));
    row["ipopt"] = to_json(ip.runs.back());
    rows.push_back(row);
    if (isatty(2)) std::cerr << fmt::format("\r{} / {}", k + 1, count) << std::flush;
  }
  if (isatty(2)) std::cerr << "\n";

  out << fmt::format("spec {}  scenarios {} (seeds {}..{}), Ipopt 3.11 (MUMPS, exact Hessian, tol 1e-8)\n",
                     spec.name, count, seed0, seed0 + count - 1);
  if (have_trajgen) print_column(out, "trajgen (generated SCP + QP)", tg, count);
  print_column(out, "Ipopt (same NLP, same start)", ip, count);
  nlohmann::json summary = {{"spec", spec.name}, {"count", count}, {"seed", seed0},
                            {"ipopt_verified", ip.verified()}};
  if (have_trajgen) {
    const auto tr = ratios(tg, ip, &Outcome::time_s), cr = ratios(tg, ip, &Outcome::cost),
               er = ratios(tg, ip, &Outcome::eq3);
    out << fmt::format("both verified on {} scenarios:\n", tr.size());
    out << fmt::format("  time ratio Ipopt/trajgen  median {:.1f}  min {:.1f}  max {:.1f}\n", median(tr),
                       percentile(tr, 0), percentile(tr, 100));
    out << fmt::format("  J_G ratio Ipopt/trajgen   median {:.3f}  min {:.3f}  max {:.3f}\n", median(cr),
                       percentile(cr, 0), percentile(cr, 100));
    out << fmt::format("  Eq.3 ratio Ipopt/trajgen  median {:.3f}  min {:.3f}  max {:.3f}\n", median(er),
                       percentile(er, 0), percentile(er, 100));
    const auto tg_geo = ratios(tg, ip, &Outcome::time_s, true), cg_geo = ratios(tg, ip, &Outcome::cost, true);
    out << fmt::format("both geometric_feasible on {} scenarios (thrust bound not required):\n", tg_geo.size());
    out << fmt::format("  time ratio Ipopt/trajgen  median {:.1f}  min {:.1f}  max {:.1f}\n", median(tg_geo),
                       percentile(tg_geo, 0), percentile(tg_geo, 100));
    out << fmt::format("  J_G ratio Ipopt/trajgen   median {:.3f}  min {:.3f}  max {:.3f}\n", median(cg_geo),
                       percentile(cg_geo, 0), percentile(cg_geo, 100));
    summary["both_geometric"] = tg_geo.size();
    summary["median_time_ratio_geometric"] = tg_geo.empty() ? nlohmann::json(nullptr) : nlohmann::json(median(tg_geo));
    summary["trajgen_verified"] = tg.verified();
    summary["both_verified"] = tr.size();
    summary["median_time_ratio"] = tr.empty() ? nlohmann::json(nullptr) : nlohmann::json(median(tr));
    summary["median_cost_ratio"] = cr.empty() ? nlohmann::json(nullptr) : nlohmann::json(median(cr));
  }
  if (a.has("--svg-dir")) write_pictures(a.value("--svg-dir"), spec.name, seeds, tg, ip, have_trajgen);
  if (a.has("--json")) {
    summary["scenarios"] = rows;
    write_json_atomically(a.value("--json"), summary);
  }
  return 0;
}

// Does the paper's start (straight line, v = v_min, times by Eq. 13) violate
// some clearance? Then the scenario asks for collision avoidance.
bool start_collides(const Spec& spec, const Scenario& sc) {
  const int n = spec.points;
  double t = 0, v_prev = sc.v0;
  std::array<double, 3> prev = {sc.x0, sc.y0, sc.z0};
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / (n + 1);
    const std::array<double, 3> p = {sc.x0 + f * (sc.xg - sc.x0), sc.y0 + f * (sc.yg - sc.y0),
                                     sc.z0 + f * (sc.zg - sc.z0)};
    const double ds = std::hypot(p[0] - prev[0], p[1] - prev[1], p[2] - prev[2]);
    t += 2 * ds / (v_prev + spec.state_bounds.v.lo);
    for (const Obstacle& o : sc.obstacles)
      if (obstacle_clearance(o, p, t) < spec.clearance) return true;
    prev = p;
    v_prev = spec.state_bounds.v.lo;
  }
  return false;
}

// The fixed Table-7 set: seed s's Monte Carlo draw keeps its first two
// stationary and first two moving obstacles; draws whose start or goal is
// then blocked, or whose straight-line start collides with none of the four
// (nothing to avoid), are skipped. The set depends on S, the count and N.
std::vector<Scenario> table7_scenarios(const Spec& spec, unsigned long long seed0, int count,
                                       std::vector<unsigned long long>& seeds) {
  std::vector<Scenario> set;
  for (unsigned long long s = seed0; static_cast<int>(set.size()) < count && s < seed0 + 100000; ++s) {
    Scenario sc = random_scenario(s);
    std::vector<Obstacle> fixed, moving;
    for (const auto& o : sc.obstacles) (o.moving ? moving : fixed).push_back(o);
    if (fixed.size() < 2 || moving.size() < 2) continue;
    sc.obstacles = {fixed[0], fixed[1], moving[0], moving[1]};
    try {
      validate_scenario(sc, &spec);
    } catch (const InputError&) {
      continue;
    }
    if (!start_collides(spec, sc)) continue;
    set.push_back(sc);
    seeds.push_back(s);
  }
  return set;
}

int table7(const ParsedArgs& a, std::ostream& out) {
  const std::string dir = a.positional.empty() ? std::string("problems") : a.positional[0];
  const int count = static_cast<int>(whole_number(a, "--count", 20, 1, 1000000));
  const auto seed0 = static_cast<unsigned long long>(whole_number(a, "--seed", 1, 0, 1LL << 62));
  const bool have_trajgen = !a.has("--ipopt-only");
  struct PaperRow { int n, iterations; double ms, cost; };
  const PaperRow paper[] = {{5, 6, 4.5, 5185.9}, {10, 8, 18.1, 3314.6}, {15, 8, 35.2, 1344.4},
                            {20, 8, 75.4, 1009.3}, {30, 10, 261.1, 767.0}};
  out << fmt::format("Table 7: {} scenarios, 2 stationary + 2 moving obstacles, the straight-line start\n"
                     "colliding (seeds from {}); medians over all runs (J_G: over verified ones);\n"
                     "J_G here uses (z - z_d)^2 (problem.md Sec. 3), the paper's cost column does not.\n",
                     count, seed0);
  out << fmt::format("{:>3} | {:>5} {:>7} {:>7} | {:>6} {:>5} {:>8} {:>7} | {:>6} {:>5} {:>8} {:>7} | {:>7}\n",
                     "N", "paper", "ms", "cost", "tg ok", "iter", "ms", "J_G", "ip ok", "iter", "ms", "J_G",
                     "ip/tg t");
  nlohmann::json table = nlohmann::json::array();
  std::vector<unsigned long long> seeds;
  for (const PaperRow& p : paper) {
    const std::string spec_path = fmt::format("{}/ascent_n{}.json", dir, p.n);
    const Spec spec = load_spec(spec_path);
    seeds.clear();
    const std::vector<Scenario> set = table7_scenarios(spec, seed0, count, seeds);
    const TrajgenSide trajgen_side(spec, a, have_trajgen);
    Column tg, ip;
    for (const Scenario& sc : set) {
      if (have_trajgen) tg.runs.push_back(assess(spec, sc, trajgen_side.solve(sc)));
      ip.runs.push_back(assess(spec, sc, solve_ipopt(spec_path, spec, sc)));
    }
    const auto tr = ratios(tg, ip, &Outcome::time_s);
    auto med = [](const Column& c, double Outcome::*f, bool verified) { return median(c.pick(f, verified)); };
    out << fmt::format("{:>3} | {:>5} {:>7.1f} {:>7.1f} | {:>6} {:>5} {:>8.3f} {:>7.1f} | {:>6} {:>5} {:>8.3f} {:>7.1f} | {:>7.1f}\n",
                       p.n, p.iterations, p.ms, p.cost,
                       have_trajgen ? fmt::format("{}/{}", tg.verified(), set.size()) : "-",
                       have_trajgen ? med(tg, &Outcome::iterations, false) : NAN,
                       have_trajgen ? 1e3 * med(tg, &Outcome::time_s, false) : NAN,
                       have_trajgen ? med(tg, &Outcome::cost, true) : NAN,
                       fmt::format("{}/{}", ip.verified(), set.size()), med(ip, &Outcome::iterations, false),
                       1e3 * med(ip, &Outcome::time_s, false), med(ip, &Outcome::cost, true),
                       tr.empty() ? NAN : median(tr));
    nlohmann::json row = {{"n", p.n}, {"paper", {{"iterations", p.iterations}, {"ms", p.ms}, {"cost", p.cost}}},
                          {"seeds", seeds}};
    auto col = [&](const Column& c) {
      nlohmann::json j = {{"verified", c.verified()}, {"scenarios", set.size()}};
      auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
      j["median_iterations"] = num(med(c, &Outcome::iterations, false));
      j["median_time_s"] = num(med(c, &Outcome::time_s, false));
      j["median_cost"] = num(med(c, &Outcome::cost, true));
      j["median_eq3_cost"] = num(med(c, &Outcome::eq3, true));
      nlohmann::json runs = nlohmann::json::array();
      for (const auto& r : c.runs) runs.push_back(to_json(r));
      j["runs"] = runs;
      return j;
    };
    if (have_trajgen) row["trajgen"] = col(tg);
    row["ipopt"] = col(ip);
    row["median_time_ratio"] = tr.empty() ? nlohmann::json(nullptr) : nlohmann::json(median(tr));
    table.push_back(row);
  }
  if (a.has("--json")) write_json_atomically(a.value("--json"), {{"table7", table}, {"count", count}, {"seed", seed0}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    const ParsedArgs a = parse_args(args, {"--count", "--seed", "--json", "--svg-dir", "--cost-passes", "--max-iterations"},
                                    {"--table7", "--ipopt-only", "--in-process", "--ipopt-worker", "--help", "-h"});
    if (a.has("--help") || a.has("-h")) {
      std::cout << kHelp << kSettingsHelp;
      return 0;
    }
    g_in_process = a.has("--in-process");
    g_self = std::filesystem::read_symlink("/proc/self/exe").string();
    if (a.has("--ipopt-worker")) return ipopt_worker(a);
    return a.has("--table7") ? table7(a, std::cout) : monte_carlo(a, std::cout);
  } catch (const UsageError& e) {
    std::cerr << "trajgen_compare: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "trajgen_compare: " << e.what() << "\n";
    return 1;
  }
}
