// trajgen bench SPEC [--count N] [--seed S] [--json FILE]
// The paper's Monte Carlo experiment (problem.md Sec. 5) with the generated
// solver, for any spec (the scenarios are placed in its state bounds,
// spec/scenario_frame.hpp): every answer is re-verified by the independent checker.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "host/runtime_library.hpp"
#include "cli/solve_settings.hpp"
#include "host/solve_scenario.hpp"
#include "spec/hard_scenario.hpp"
#include "spec/output_file.hpp"
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"
#include "verify/verifier.hpp"

namespace trajgen {

namespace {

const char* kBenchHelp =
    "usage: trajgen bench SPEC [--count N] [--seed S] [--json FILE] [--adversarial | --hard]\n"
    "\n"
    "Solves N (default 100) seeded Monte Carlo scenarios (problem.md Sec. 5; seeds\n"
    "S, S+1, ...; default S = 1), the paper's geometry placed in SPEC's state bounds\n"
    "(docs/spec.md, \"Any spec's bounds\"), verifies every answer with the independent checker,\n"
    "and reports verified-feasible count, SCP iterations, solve-time percentiles,\n"
    "J_G and the flyability deviation Ad. \"verified\" is the checker's verdict at the\n"
    "points (formats.md's claim); over those answers it then counts segments that\n"
    "come below eps_s between the points (segment_clearance), flown paths (Eq. 1\n"
    "with the recovered controls) that enter an obstacle's body, and Ad max > 3 m.\n"
    "--json FILE also writes per-scenario rows.\n"
    "--adversarial draws valid scenarios at the edges of the input rules instead\n"
    "(extreme magnitudes, covered corridors, walls, fast crossings, extreme ends,\n"
    "grazing obstacles; family = seed % 6): the count that matters is \"refuted\".\n"
    "--hard draws hard scenarios (generator/spec/hard_scenario.hpp: 10-20 obstacles, semi-axes\n"
    "up to 25 m, exponents up to 10, moving obstacles crossing the line, obstacles near the\n"
    "ends); bench/results/hard_reference.json says per seed whether Ipopt multistart found\n"
    "a feasible point.\n"
    "Settings:\n";

// Nearest-rank percentile of an unsorted sample.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::ceil(p / 100.0 * v.size()));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

}  // namespace

int run_bench_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {"--count", "--seed", "--json", "--cost-passes", "--max-iterations", "--qp-budget"},
                                    {"--help", "-h", "--adversarial", "--hard"});
  if (a.has("--help") || a.has("-h")) {
    out << kBenchHelp << kSettingsHelp;
    return 0;
  }
  if (a.positional.size() != 1) {
    err << "trajgen bench: expected SPEC (try trajgen bench --help)\n";
    return 2;
  }
  const int count = static_cast<int>(whole_number(a, "--count", 100, 1, 1000000));
  const auto seed0 = static_cast<unsigned long long>(whole_number(a, "--seed", 1, 0, 1LL << 62));
  // Refused before the Monte Carlo run, not after it.
  if (a.has("--json")) check_output_file(a.value("--json"));
  const Spec spec = load_spec(a.positional[0]);
  const bool adversarial = a.has("--adversarial"), hard = a.has("--hard");
  if (adversarial && hard) {
    err << "trajgen bench: --adversarial and --hard are two different scenario sets; give one\n";
    return 2;
  }
  const RuntimeLibrary runtime(spec);
  const tg_scp_settings settings = settings_from_args(runtime, a);

  std::vector<double> times, iterations, costs, ad_mean, ad_max;
  int verified = 0, claimed = 0, refuted = 0;
  // Over the verified answers: the segments and the flown path.
  int segment_below = 0, flown_checked = 0, flown_enters = 0, flown_broke = 0, ad_max_over_3 = 0;
  double worst_segment = INFINITY, worst_flown = INFINITY;
  unsigned long long worst_segment_seed = 0, worst_flown_seed = 0;
  std::map<std::string, int> statuses;  // how the runtime answered, by status word
  // The runtime's own flown-path check of its feasible answers (tg_solve_info):
  // its word, and how many of them a repair round made clear.
  std::map<std::string, int> runtime_flown;
  int repaired = 0;
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < count; ++i) {
    const unsigned long long seed = seed0 + static_cast<unsigned long long>(i);
    const Scenario scenario = adversarial ? adversarial_scenario_valid(seed, spec)
                              : hard      ? hard_scenario_valid(seed, spec)
                                          : random_scenario_valid(seed, spec);
    const Trajectory traj = solve_scenario(runtime, scenario, settings, nullptr);
    const VerifyReport report = verify_trajectory(spec, scenario, traj);
    const bool claims = traj.status == "feasible";
    ++statuses[traj.status];
    const std::string flown_word = traj.extra.value("flown", std::string("unchecked"));
    const int repairs = traj.extra.value("flown_repairs", 0);
    if (claims) {
      ++runtime_flown[flown_word];
      repaired += repairs > 0 && flown_word == "clear";
    }
    claimed += claims;
    // The runtime's claim covers the points (formats.md) and the segments
    // between them: the checker's whole verdict must hold.
    const bool holds = claims && report.feasible;
    verified += holds;
    refuted += claims && !report.feasible;
    times.push_back(traj.solve_time_s);
    iterations.push_back(traj.iterations);
    if (holds) {
      costs.push_back(report.recomputed_cost);
      if (report.flyability.computed) {
        ad_mean.push_back(report.flyability.mean_deviation);
        ad_max.push_back(report.flyability.max_deviation);
        ad_max_over_3 += report.flyability.max_deviation > 3.0;
      }
      segment_below += report.summary_of("segment_clearance").violated > 0;
      if (!scenario.obstacles.empty() && report.min_segment_margin < worst_segment) {
        worst_segment = report.min_segment_margin;
        worst_segment_seed = seed;
      }
      // A path that breaks down (Eq. 1 turns vertical) counts as entering if
      // it entered before that.
      flown_broke += !report.flown.computed && report.flown.breakdown_segment >= 0;
      if (report.flown.computed || report.flown.breakdown_segment >= 0) {
        ++flown_checked;
        flown_enters += report.flown.enters;
        if (report.flown.min_h < worst_flown) {
          worst_flown = report.flown.min_h;
          worst_flown_seed = seed;
        }
      }
    }
    rows.push_back({{"seed", seed},
                    {"family", adversarial ? adversarial_family(seed) : hard ? "hard" : "monte_carlo"},
                    {"obstacles", scenario.obstacles.size()},
                    {"status", traj.status},
                    {"verified", holds},
                    {"verified_with_segments", claims && report.feasible},
                    {"segment_violations", report.summary_of("segment_clearance").violated},
                    {"segment_margin", std::isfinite(report.min_segment_margin) ? nlohmann::json(report.min_segment_margin) : nlohmann::json()},
                    {"flown_computed", report.flown.computed},
                    {"flown_enters", report.flown.enters},
                    {"flown_breakdown_segment", report.flown.breakdown_segment},
                    {"flown_min_h", std::isfinite(report.flown.min_h) ? nlohmann::json(report.flown.min_h) : nlohmann::json()},
                    {"runtime_flown", flown_word},
                    {"flown_repairs", repairs},
                    {"iterations", traj.iterations},
                    {"qp_iterations", traj.extra.value("qp_iterations", 0)},
                    {"solve_time_s", traj.solve_time_s},
                    {"cost", report.recomputed_cost},
                    {"max_violation", traj.extra.value("max_violation", 0.0)},
                    {"ad_mean", report.flyability.mean_deviation},
                    {"ad_max", report.flyability.max_deviation}});
  }

  out << fmt::format("spec {}  {} scenarios {} (seeds {}..{})\n", spec.name,
                     adversarial ? "adversarial" : hard ? "hard" : "Monte Carlo", count, seed0, seed0 + count - 1);
  out << fmt::format("verified feasible   {} / {}   (claimed {}, claims refuted by the checker {})\n",
                     verified, count, claimed, refuted);
  std::string status_line;
  for (const auto& [name, n] : statuses) status_line += fmt::format("  {} {}", name, n);
  out << "statuses          " << status_line << "\n";  // the line starts with two spaces
  out << fmt::format("SCP iterations      median {}  p90 {}  max {}\n", percentile(iterations, 50),
                     percentile(iterations, 90), percentile(iterations, 100));
  out << fmt::format("solve time [ms]     median {:.3f}  p90 {:.3f}  p99 {:.3f}  max {:.3f}\n",
                     1e3 * percentile(times, 50), 1e3 * percentile(times, 90),
                     1e3 * percentile(times, 99), 1e3 * percentile(times, 100));
  out << fmt::format("J_G (verified)      median {:.1f}  min {:.1f}  max {:.1f}\n", percentile(costs, 50),
                     percentile(costs, 0), percentile(costs, 100));
  out << fmt::format("Ad mean [m]         median {:.3f}  max {:.3f}   (Ad max median {:.3f})\n",
                     percentile(ad_mean, 50), percentile(ad_mean, 100), percentile(ad_max, 50));
  out << fmt::format("segment below eps_s {} / {} verified   (worst h - eps_s along a segment {:.4g}, seed {})\n",
                     segment_below, verified, worst_segment, worst_segment_seed);
  out << fmt::format("flown enters body   {} / {} verified   (worst flown min h {:.4g}, seed {}; Eq. 1 broke down "
                     "in {})\n", flown_enters, flown_checked, worst_flown, worst_flown_seed, flown_broke);
  std::string flown_line;
  for (const auto& [name, n] : runtime_flown) flown_line += fmt::format("  {} {}", name, n);
  out << fmt::format("runtime flown check{}   (of the claims; made clear by a repair {})\n", flown_line, repaired);
  out << fmt::format("Ad max > 3 m        {} / {} verified   (Ad mean median {:.3f} m)\n", ad_max_over_3,
                     static_cast<int>(ad_max.size()), percentile(ad_mean, 50));
  if (a.has("--json")) {
    nlohmann::json j = {{"spec", spec.name}, {"count", count}, {"seed", seed0}, {"adversarial", adversarial}, {"hard", hard},
                        {"verified_feasible", verified}, {"claimed_feasible", claimed},
                        {"refuted", refuted}, {"statuses", statuses},
                        {"segment_below_eps_s", segment_below}, {"flown_enters_body", flown_enters},
                        {"runtime_flown", runtime_flown}, {"flown_repaired", repaired},
                        {"ad_max_over_3m", ad_max_over_3}, {"scenarios", rows}};
    write_json_atomically(a.value("--json"), j);
  }
  return refuted == 0 ? 0 : 1;
}

}  // namespace trajgen
