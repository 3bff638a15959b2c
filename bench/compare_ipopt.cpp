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
#include "host/runtime_library.hpp"
#include "cli/solve_settings.hpp"
#include "host/solve_scenario.hpp"
#include "ipopt/solve_with_ipopt.hpp"
#include "ipopt/start_points.hpp"
#include "report/eq3_cost.hpp"
#include "report/statistics.hpp"
#include "report/svg_chart.hpp"
#include "spec/hard_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;
using trajgen::bench::median;
using trajgen::bench::percentile;

namespace {

const char* kHelp =
    "usage: trajgen_compare SPEC [--count N] [--seed S] [--hard] [--multistart] [--json FILE]\n"
    "                       [--reference FILE] [--svg-dir DIR] [--ipopt-only]\n"
    "                       [--ipopt-max-iter K] [--ipopt-max-time S] [--samples K]\n"
    "       trajgen_compare --table7 [PROBLEMS_DIR] [--count N] [--seed S] [--json FILE] [--ipopt-only]\n"
    "\n"
    "Monte Carlo (default): N (100) seeded scenarios (random_scenario_valid, seeds S, S+1, ...;\n"
    "--hard: hard_scenario_valid), each solved by trajgen (the generated runtime, as `trajgen\n"
    "solve`) and by Ipopt (exact Hessian, MUMPS) on the same constraint set (Table 4 at the end\n"
    "state, the runtime's midpoint control rows, clearance at the points and at K samples per\n"
    "segment, --samples, default 3) from the paper's start; --multistart also from every start\n"
    "shape of the runtime (bench/ipopt/start_points.hpp). Every answer is judged by the same\n"
    "checker (verify_trajectory, whole verdict). Reports success counts, solve times, the\n"
    "per-scenario time ratio Ipopt/trajgen and J_G ratio trajgen/best Ipopt where both solve,\n"
    "iterations, the Eq. 3 cost (Table 5 weights) and the flyability deviation Ad.\n"
    "--ipopt-max-iter K (default 3000) and --ipopt-max-time S (Ipopt's max_cpu_time, default\n"
    "none) cap each Ipopt solve; --max-starts K tries at most K starts (the line, then the\n"
    "others in the runtime's merit order), --stop-after V stops after V verified answers.\n"
    "--reference FILE writes per seed whether Ipopt found a\n"
    "verified feasible point and its best J_G (bench/results/hard_reference.json).\n"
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

// How every Ipopt solve of this run is set up (rows, caps); the start is per solve.
ipopt::IpoptSetup g_setup;

// One Ipopt solve in a fresh process: this program with --ipopt-worker, the
// scenario, the setup and the answer passed as JSON files (doubles
// round-trip exactly).
Trajectory solve_ipopt(const std::string& spec_path, const Spec& spec, const Scenario& scenario,
                       const std::vector<double>& start = {}) {
  ipopt::IpoptSetup setup = g_setup;
  setup.start = start;
  if (g_in_process) return ipopt::trajectory_from_run(spec, scenario, ipopt::run_ipopt(spec, scenario, setup));
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("trajgen_compare_{}", getpid());
  std::filesystem::create_directories(dir);
  const std::string in = (dir / "job.json").string(), out = (dir / "run.json").string();
  write_json_atomically(in, {{"scenario", scenario_to_json(scenario)}, {"setup", ipopt::ipopt_setup_to_json(setup)}});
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
  if (a.positional.size() != 3) throw UsageError("--ipopt-worker SPEC JOB OUT");
  const Spec spec = load_spec(a.positional[0]);
  std::ifstream f(a.positional[1]);
  const nlohmann::json job = nlohmann::json::parse(f);
  const Scenario scenario = parse_scenario(job.at("scenario"));
  const ipopt::IpoptSetup setup = ipopt::ipopt_setup_from_json(job.at("setup"));
  write_json_atomically(a.positional[2], ipopt::ipopt_run_to_json(ipopt::run_ipopt(spec, scenario, setup)));
  return 0;
}

struct Outcome {
  std::string status;
  // verified: the checker's whole verdict (points, segments, recovered
  // controls) holds; only_segments: all but segment_clearance holds.
  bool claimed = false, verified = false, geometric = false, only_segments = false;
  double time_s = NAN, iterations = NAN, cost = NAN, eq3 = NAN, ad = NAN;
  double segment_margin = NAN;  // the checker's min along the segments of h - level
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
  // Success is the checker's verdict on the returned points, for either
  // solver (trajgen's claims are never refuted; Ipopt's status is no claim).
  o.verified = report.feasible;
  o.only_segments = report.points_feasible && !report.feasible;
  o.segment_margin = report.min_segment_margin;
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
          {"fails_only_segments", o.only_segments},
          {"segment_margin", std::isfinite(o.segment_margin) ? nlohmann::json(o.segment_margin) : nlohmann::json(nullptr)},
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
  int only_segments = 0, near = 0;
  for (const auto& r : c.runs) {
    only_segments += r.only_segments;
    near += r.only_segments && r.segment_margin >= -1e-3;
  }
  out << fmt::format("  verified feasible  {} / {}   (claimed {}, geometric_feasible {}, failing only "
                     "segment_clearance {}, {} of them by less than 1e-3 in h)\n", c.verified(), count, claimed,
                     geometric, only_segments, near);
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

// Ipopt from every start of start_points(): each solve in its own worker.
// The multistart's answer is the cheapest verified one; its time is the sum
// over all starts (what a user waits for the best), its iterations too.
struct Multistart {
  std::vector<Outcome> starts;  // in the order tried; [0] = the line, the paper's start
  std::vector<std::string> names;
  int best = -1;
  Outcome combined() const {
    Outcome o;
    o.time_s = 0;
    o.iterations = 0;
    for (const Outcome& r : starts) {
      o.time_s += r.time_s;
      o.iterations += r.iterations;
      o.only_segments = o.only_segments || r.only_segments;
      o.geometric = o.geometric || r.geometric;
    }
    if (best < 0) {
      o.status = "no_start_verified";
      return o;
    }
    const Outcome& b = starts[static_cast<size_t>(best)];
    o.status = "feasible";
    o.claimed = o.verified = true;
    o.cost = b.cost;
    o.eq3 = b.eq3;
    o.ad = b.ad;
    return o;
  }
};

// How many starts a multistart may try (the line included) and after how
// many verified answers it stops (0: never); set by main.
int g_max_starts = 0, g_stop_after = 0;

// The paper's start (shape 0, already solved: from_line), then the other
// shapes in the runtime's merit order (rank_starts), at most g_max_starts in
// all, stopping after g_stop_after verified answers.
Multistart solve_multistart(const std::string& spec_path, const Spec& spec, const Scenario& scenario,
                            const Outcome& from_line) {
  Multistart m;
  const std::vector<ipopt::StartPoint> starts = ipopt::start_points(spec, scenario);
  std::vector<int> order = {0};
  for (int k : ipopt::rank_starts(spec, scenario, g_setup.nlp, starts))
    if (k != 0) order.push_back(k);
  if (g_max_starts > 0 && order.size() > static_cast<size_t>(g_max_starts)) order.resize(static_cast<size_t>(g_max_starts));
  int verified = 0;
  for (int k : order) {
    m.names.push_back(starts[static_cast<size_t>(k)].name);
    m.starts.push_back(k == 0 ? from_line
                              : assess(spec, scenario, solve_ipopt(spec_path, spec, scenario, starts[static_cast<size_t>(k)].unknowns)));
    const Outcome& r = m.starts.back();
    const int at = static_cast<int>(m.starts.size()) - 1;
    if (r.verified && (m.best < 0 || r.cost < m.starts[static_cast<size_t>(m.best)].cost)) m.best = at;
    verified += r.verified;
    if (g_stop_after > 0 && verified >= g_stop_after) break;
  }
  return m;
}

void print_pair(std::ostream& out, const std::string& what, const Column& tg, const Column& ip,
                nlohmann::json& summary, const std::string& key) {
  const auto tr = ratios(tg, ip, &Outcome::time_s), cr = ratios(ip, tg, &Outcome::cost);
  out << fmt::format("trajgen and {} both solve {} scenarios:\n", what, tr.size());
  out << fmt::format("  time ratio Ipopt/trajgen   median {:.1f}  min {:.1f}  max {:.1f}\n", median(tr),
                     percentile(tr, 0), percentile(tr, 100));
  out << fmt::format("  J_G ratio trajgen/Ipopt    median {:.3f}  p90 {:.3f}  min {:.3f}  max {:.3f}\n", median(cr),
                     percentile(cr, 90), percentile(cr, 0), percentile(cr, 100));
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  summary[key] = {{"both_solve", tr.size()}, {"median_time_ratio_ipopt_over_trajgen", num(median(tr))},
                  {"median_cost_ratio_trajgen_over_ipopt", num(median(cr))},
                  {"p90_cost_ratio_trajgen_over_ipopt", num(percentile(cr, 90))}};
  int only_a = 0, only_b = 0;
  for (size_t k = 0; k < tg.runs.size() && k < ip.runs.size(); ++k) {
    only_a += tg.runs[k].verified && !ip.runs[k].verified;
    only_b += !tg.runs[k].verified && ip.runs[k].verified;
  }
  out << fmt::format("  solved by trajgen only {}, by {} only {}\n", only_a, what, only_b);
  summary[key]["trajgen_only"] = only_a;
  summary[key]["ipopt_only"] = only_b;
}

int monte_carlo(const ParsedArgs& a, std::ostream& out) {
  if (a.positional.size() != 1) throw UsageError("expected SPEC (try --help)");
  const int count = static_cast<int>(whole_number(a, "--count", 100, 1, 1000000));
  const auto seed0 = static_cast<unsigned long long>(whole_number(a, "--seed", 1, 0, 1LL << 62));
  const bool have_trajgen = !a.has("--ipopt-only");
  const bool hard = a.has("--hard"), multistart = a.has("--multistart");
  if (a.has("--reference") && !multistart) throw UsageError("--reference needs --multistart");
  const Spec spec = load_spec(a.positional[0]);
  const TrajgenSide trajgen_side(spec, a, have_trajgen);

  Column tg, ip, ms;
  std::vector<unsigned long long> seeds;
  nlohmann::json rows = nlohmann::json::array(), reference = nlohmann::json::array();
  for (int k = 0; k < count; ++k) {
    const unsigned long long seed = seed0 + static_cast<unsigned long long>(k);
    const Scenario scenario = hard ? hard_scenario_valid(seed, spec) : random_scenario_valid(seed, spec);
    int moving = 0;
    for (const Obstacle& o : scenario.obstacles) moving += o.moving;
    seeds.push_back(seed);
    nlohmann::json row = {{"seed", seed}, {"obstacles", scenario.obstacles.size()}, {"moving", moving}};
    if (have_trajgen) {
      tg.runs.push_back(assess(spec, scenario, trajgen_side.solve(scenario)));
      row["trajgen"] = to_json(tg.runs.back());
    }
    ip.runs.push_back(assess(spec, scenario, solve_ipopt(a.positional[0], spec, scenario)));
    row["ipopt"] = to_json(ip.runs.back());
    std::string line = fmt::format("seed {}: trajgen {}, Ipopt line {}", seed,
                                   have_trajgen ? (tg.runs.back().verified ? "ok" : tg.runs.back().status) : "-",
                                   ip.runs.back().verified ? "ok" : ip.runs.back().status);
    if (multistart) {
      const Multistart m = solve_multistart(a.positional[0], spec, scenario, ip.runs.back());
      ms.runs.push_back(m.combined());
      nlohmann::json starts = nlohmann::json::array();
      int verified_starts = 0;
      for (size_t s = 0; s < m.starts.size(); ++s) {
        const Outcome& r = m.starts[s];
        verified_starts += r.verified;
        auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
        starts.push_back({{"start", m.names[s]}, {"status", r.status}, {"verified", r.verified},
                          {"fails_only_segments", r.only_segments}, {"segment_margin", num(r.segment_margin)},
                          {"cost", num(r.cost)},
                          {"iterations", num(r.iterations)}, {"solve_time_s", num(r.time_s)}});
      }
      row["ipopt_multistart"] = to_json(ms.runs.back());
      row["ipopt_multistart"]["best_start"] = m.best < 0 ? nlohmann::json(nullptr) : nlohmann::json(m.names[static_cast<size_t>(m.best)]);
      row["ipopt_multistart"]["starts"] = starts;
      const Outcome c = ms.runs.back();
      reference.push_back({{"seed", seed}, {"obstacles", scenario.obstacles.size()}, {"moving", moving},
                           {"feasible_known", m.best >= 0},
                           {"best_cost", m.best < 0 ? nlohmann::json(nullptr) : nlohmann::json(c.cost)},
                           {"best_start", row["ipopt_multistart"]["best_start"]},
                           {"starts_verified", verified_starts}, {"starts_tried", m.starts.size()},
                           {"trajgen_verified", have_trajgen ? nlohmann::json(tg.runs.back().verified) : nlohmann::json(nullptr)},
                           {"trajgen_cost", have_trajgen && tg.runs.back().verified ? nlohmann::json(tg.runs.back().cost) : nlohmann::json(nullptr)}});
      line += fmt::format(", multistart {} ({} of {} starts)", m.best >= 0 ? "ok" : "none", verified_starts,
                          m.starts.size());
    }
    rows.push_back(row);
    std::cerr << line << std::endl;
  }

  out << fmt::format("spec {}  {} scenarios {} (seeds {}..{}), Ipopt 3.11 (MUMPS, exact Hessian, tol 1e-8, "
                     "max_iter {}, max_cpu_time {} per solve), {} segment samples per segment at level + {:g}, at most {} "
                     "exchange rounds\n",
                     spec.name, hard ? "hard" : "Monte Carlo", count, seed0, seed0 + count - 1,
                     a.value("--ipopt-max-iter", "3000"), a.value("--ipopt-max-time", "none"),
                     g_setup.nlp.sample_fractions.size(), g_setup.nlp.sample_margin, g_setup.rounds);
  if (multistart)
    out << fmt::format("multistart: the line, then the runtime's start shapes by merit, at most {} starts{}\n",
                       g_max_starts > 0 ? std::to_string(g_max_starts) : std::string("21"),
                       g_stop_after > 0 ? fmt::format(", stopping after {} verified", g_stop_after) : "");
  out << "success = the checker's whole verdict (points, segments, recovered controls) on the returned points\n";
  if (have_trajgen) print_column(out, "trajgen (generated SCP + QP)", tg, count);
  print_column(out, "Ipopt (same constraint set, the paper's start)", ip, count);
  if (multistart) print_column(out, "Ipopt multistart (best verified of every start; time and iterations summed)", ms, count);
  nlohmann::json summary = {{"spec", spec.name}, {"count", count}, {"seed", seed0}, {"hard", hard},
                            {"ipopt_max_iter", a.value("--ipopt-max-iter", "3000")},
                            {"ipopt_max_cpu_time", a.value("--ipopt-max-time", "none")},
                            {"segment_samples", g_setup.nlp.sample_fractions},
                            {"max_starts", g_max_starts}, {"stop_after", g_stop_after}, {"rounds", g_setup.rounds},
                            {"sample_margin", g_setup.nlp.sample_margin}, {"ipopt_verified", ip.verified()}};
  if (multistart) summary["ipopt_multistart_verified"] = ms.verified();
  if (have_trajgen) {
    summary["trajgen_verified"] = tg.verified();
    print_pair(out, "Ipopt (paper's start)", tg, ip, summary, "trajgen_vs_ipopt_line");
    if (multistart) print_pair(out, "Ipopt multistart", tg, ms, summary, "trajgen_vs_ipopt_multistart");
  }
  if (a.has("--svg-dir")) write_pictures(a.value("--svg-dir"), spec.name, seeds, tg, ip, have_trajgen);
  if (a.has("--json")) {
    summary["scenarios"] = rows;
    write_json_atomically(a.value("--json"), summary);
  }
  if (a.has("--reference")) {
    int known = 0;
    for (const auto& r : reference) known += r.at("feasible_known").get<bool>();
    write_json_atomically(
        a.value("--reference"),
        {{"what", "Per seed: whether Ipopt multistart (every start of bench/ipopt/start_points.hpp) found a point "
                  "the checker (verify_trajectory, whole verdict) accepts, and the best J_G among those. "
                  "feasible_known false means none found with these caps, not that none exists."},
         {"spec", spec.name}, {"generator", hard ? "hard_scenario_valid" : "random_scenario_valid"},
         {"seeds", {seed0, seed0 + count - 1}}, {"feasible_known_count", known},
         {"ipopt_max_iter", a.value("--ipopt-max-iter", "3000")},
         {"ipopt_max_cpu_time", a.value("--ipopt-max-time", "none")},
         {"segment_samples", g_setup.nlp.sample_fractions},
         {"max_starts", g_max_starts}, {"stop_after", g_stop_after}, {"rounds", g_setup.rounds},
         {"command", fmt::format("trajgen_compare {} --count {} --seed {}{} --multistart --ipopt-max-iter {} "
                                 "--ipopt-max-time {} --max-starts {} --stop-after {} --samples {} --rounds {} --sample-margin {} "
                                 "--reference FILE",
                                 a.positional[0], count, seed0, hard ? " --hard" : "",
                                 a.value("--ipopt-max-iter", "3000"), a.value("--ipopt-max-time", "none"),
                                 g_max_starts, g_stop_after, g_setup.nlp.sample_fractions.size(), g_setup.rounds,
                                 g_setup.nlp.sample_margin)},
         {"scenarios", reference}});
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
    const ParsedArgs a = parse_args(args, {"--count", "--seed", "--json", "--svg-dir", "--cost-passes", "--max-iterations",
                                           "--reference", "--ipopt-max-iter", "--ipopt-max-time", "--samples",
                                           "--max-starts", "--stop-after", "--rounds", "--sample-margin"},
                                    {"--table7", "--ipopt-only", "--in-process", "--ipopt-worker", "--help", "-h",
                                     "--hard", "--multistart"});
    if (a.has("--help") || a.has("-h")) {
      std::cout << kHelp << kSettingsHelp;
      return 0;
    }
    g_in_process = a.has("--in-process");
    // Samples at k / (K + 1), k = 1..K: K = 3 gives 1/4, 1/2, 3/4.
    const int samples = static_cast<int>(whole_number(a, "--samples", 3, 0, 64));
    g_setup.nlp.sample_fractions.clear();
    for (int k = 1; k <= samples; ++k) g_setup.nlp.sample_fractions.push_back(static_cast<double>(k) / (samples + 1));
    g_setup.nlp.sample_margin = number_between(a, "--sample-margin", 1e-4, -1e-300, 1.0);
    g_setup.rounds = static_cast<int>(whole_number(a, "--rounds", 3, 1, 100));
    g_max_starts = static_cast<int>(whole_number(a, "--max-starts", 0, 0, 1000));
    g_stop_after = static_cast<int>(whole_number(a, "--stop-after", 0, 0, 1000));
    if (a.has("--ipopt-max-iter"))
      g_setup.overrides.push_back({"max_iter", std::to_string(whole_number(a, "--ipopt-max-iter", 3000, 0, 1000000))});
    if (a.has("--ipopt-max-time"))
      g_setup.overrides.push_back({"max_cpu_time", fmt::format("{:.9e}", number_between(a, "--ipopt-max-time", 0, 0, 1e9))});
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
