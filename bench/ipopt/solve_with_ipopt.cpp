#include "ipopt/solve_with_ipopt.hpp"

#include <cmath>
#include <fstream>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "ipopt/geometric_nlp.hpp"
#include "ipopt/ipopt_problem.hpp"
#include "ipopt/runtime_vehicle.hpp"
#include "verify/kinematics.hpp"
#include "verify/path_clearance.hpp"
#include "verify/verifier.hpp"

extern "C" {
#include "tg_recover.h"
}

namespace trajgen::ipopt {

IpoptRun run_ipopt(const Spec& spec, const Scenario& scenario,
                   const std::vector<IpoptOption>& overrides) {
  IpoptSetup setup;
  setup.overrides = overrides;
  return run_ipopt(spec, scenario, setup);
}

namespace {

IpoptRun run_ipopt_once(const Spec& spec, const Scenario& scenario, const IpoptSetup& setup) {
  const std::vector<IpoptOption>& overrides = setup.overrides;
  GeometricNlp nlp(spec, scenario, setup.nlp);
  if (!setup.start.empty()) {
    if (setup.start.size() != static_cast<size_t>(nlp.geometric_variables()) &&
        setup.start.size() != static_cast<size_t>(nlp.variables()))
      throw std::invalid_argument(fmt::format("IpoptSetup::start: {} unknowns, the NLP has {} (or {} with times)",
                                              setup.start.size(), nlp.geometric_variables(), nlp.variables()));
    nlp.set_start(setup.start);
  }
  Ipopt::SmartPtr<IpoptProblem> problem = new IpoptProblem(nlp);
  const TnlpRun solved = optimize_tnlp(problem, overrides);
  IpoptRun run;
  run.return_code = solved.return_code;
  run.status_word = solved.status_word;
  run.iterations = solved.iterations;
  run.solve_time_s = solved.solve_time_s;
  run.unknowns = problem->solution();
  run.objective = problem->final_objective();
  run.evaluation_failures = problem->evaluation_failures();
  return run;
}

// The (segment, obstacle) pairs whose exact minimum along the segment (the
// verifier's segment_minimum) is below the level at w, with the argmin.
std::vector<ExtraSample> segment_dips(const Spec& spec, const Scenario& scenario, const std::vector<double>& w) {
  std::vector<ExtraSample> dips;
  const Trajectory traj = trajectory_from_unknowns(spec, scenario, w);
  const VerifyReport report = verify_trajectory(spec, scenario, traj);
  const Kinematics k = recompute_kinematics(traj, scenario);
  for (const Violation& v : report.violations) {
    if (v.check != "segment_clearance" || v.obstacle < 0 || v.point < 1) continue;
    const int i = v.point;
    const auto& a = traj.points[static_cast<size_t>(i - 1)];
    const auto& b = traj.points[static_cast<size_t>(i)];
    const StraightSegment s{{a.x, a.y, a.z}, {b.x, b.y, b.z}, k.t[static_cast<size_t>(i - 1)],
                            k.segment[static_cast<size_t>(i)].dt, k.v[static_cast<size_t>(i - 1)],
                            k.v[static_cast<size_t>(i)]};
    const SegmentMinimum m = segment_minimum(s, scenario.obstacles[static_cast<size_t>(v.obstacle)]);
    // The ends are the points' own rows (and the goal's for moving obstacles).
    const double tau = std::min(std::max(m.tau, 1e-3), 1.0 - 1e-3);
    if (std::isfinite(tau)) dips.push_back({i, tau, v.obstacle});
  }
  return dips;
}

}  // namespace

IpoptRun run_ipopt(const Spec& spec, const Scenario& scenario, const IpoptSetup& setup) {
  IpoptSetup round = setup;
  IpoptRun total;
  for (int r = 1; r <= std::max(1, setup.rounds); ++r) {
    IpoptRun run = run_ipopt_once(spec, scenario, round);
    run.rounds = r;
    run.iterations += total.iterations;
    run.solve_time_s += total.solve_time_s;
    run.evaluation_failures += total.evaluation_failures;
    run.extra_samples = static_cast<int>(round.nlp.extra_samples.size() - setup.nlp.extra_samples.size());
    if (run.unknowns.size() != static_cast<size_t>(5 * spec.points)) {
      if (total.unknowns.empty()) return run;
      total.iterations = run.iterations;  // the last point Ipopt gave, with every round's effort
      total.solve_time_s = run.solve_time_s;
      return total;
    }
    total = run;
    if (r == setup.rounds) break;
    const std::vector<ExtraSample> dips = segment_dips(spec, scenario, run.unknowns);
    if (dips.empty()) break;  // clear along every segment (or failing elsewhere only)
    round.nlp.extra_samples.insert(round.nlp.extra_samples.end(), dips.begin(), dips.end());
    round.start = run.unknowns;
  }
  return total;
}

Trajectory trajectory_from_unknowns(const Spec& spec, const Scenario& scenario,
                                    const std::vector<double>& w) {
  const int n = spec.points;
  std::vector<tg_point> pts(static_cast<size_t>(n + 2));
  pts[0].x = scenario.x0;
  pts[0].y = scenario.y0;
  pts[0].z = scenario.z0;
  pts[0].v = scenario.v0;
  for (int i = 1; i <= n; ++i) {
    pts[static_cast<size_t>(i)].x = w[static_cast<size_t>(4 * (i - 1))];
    pts[static_cast<size_t>(i)].y = w[static_cast<size_t>(4 * (i - 1) + 1)];
    pts[static_cast<size_t>(i)].z = w[static_cast<size_t>(4 * (i - 1) + 2)];
    pts[static_cast<size_t>(i)].v = w[static_cast<size_t>(4 * (i - 1) + 3)];
  }
  pts[static_cast<size_t>(n + 1)].x = scenario.xg;
  pts[static_cast<size_t>(n + 1)].y = scenario.yg;
  pts[static_cast<size_t>(n + 1)].z = scenario.zg;
  const tg_vehicle veh = runtime_vehicle(spec.vehicle, spec.control_bounds);
  const int recovered = tg_recover(pts.data(), n + 2, &veh, scenario.gamma0, scenario.psi0);

  Trajectory traj;
  for (const tg_point& p : pts) {
    TrajectoryPoint t;
    t.t = p.t; t.x = p.x; t.y = p.y; t.z = p.z; t.v = p.v; t.gamma = p.gamma; t.psi = p.psi;
    t.a = p.a; t.omega_gamma = p.omega_gamma; t.omega_psi = p.omega_psi;
    t.thrust = p.thrust; t.bank = p.bank; t.alpha = p.alpha;
    traj.points.push_back(t);
  }
  traj.extra["recover_status"] = recovered;
  // J_G at the points, with their own times (Ipopt's time unknowns agree to its tolerance).
  NlpOptions points_only;  // J_G needs no sample or midpoint rows
  points_only.midpoint_rows = false;
  points_only.sample_fractions.clear();
  GeometricNlp nlp(spec, scenario, points_only);
  const std::vector<double> full = nlp.with_times(std::vector<double>(w.begin(), w.begin() + 4 * n));
  traj.cost = nlp.set_point(full.data()) ? nlp.objective() : std::numeric_limits<double>::infinity();
  return traj;
}

Trajectory trajectory_from_run(const Spec& spec, const Scenario& scenario, const IpoptRun& run) {
  Trajectory traj;
  bool geometric = false, points = false, verified = false;
  if (run.unknowns.size() >= static_cast<size_t>(4 * spec.points)) {
    traj = trajectory_from_unknowns(spec, scenario, run.unknowns);
    traj.status = run.status_word;  // what verify_trajectory sees as the claim
    const VerifyReport report = verify_trajectory(spec, scenario, traj);
    geometric = report.geometric_feasible;
    points = report.points_feasible;
    verified = report.feasible;  // the same whole verdict trajgen's claims must pass
  }
  traj.status = verified ? "feasible" : run.status_word;
  traj.iterations = run.iterations;
  traj.solve_time_s = run.solve_time_s;
  traj.extra["ipopt_status"] = run.status_word;
  traj.extra["geometric_feasible"] = geometric;
  traj.extra["points_feasible"] = points;
  traj.extra["rounds"] = run.rounds;
  traj.extra["extra_samples"] = run.extra_samples;
  traj.extra["evaluation_failures"] = run.evaluation_failures;
  return traj;
}

Trajectory solve_with_ipopt(const Spec& spec, const Scenario& scenario) {
  return trajectory_from_run(spec, scenario, run_ipopt(spec, scenario));
}

nlohmann::json ipopt_run_to_json(const IpoptRun& r) {
  return {{"return_code", r.return_code}, {"status_word", r.status_word}, {"iterations", r.iterations},
          {"rounds", r.rounds}, {"extra_samples", r.extra_samples},
          {"solve_time_s", r.solve_time_s}, {"objective", std::isfinite(r.objective) ? r.objective : 0.0},
          {"evaluation_failures", r.evaluation_failures}, {"unknowns", r.unknowns}};
}

IpoptRun ipopt_run_from_json(const nlohmann::json& j) {
  IpoptRun r;
  r.return_code = j.at("return_code").get<int>();
  r.status_word = j.at("status_word").get<std::string>();
  r.iterations = j.at("iterations").get<int>();
  r.solve_time_s = j.at("solve_time_s").get<double>();
  r.objective = j.at("objective").get<double>();
  r.evaluation_failures = j.at("evaluation_failures").get<int>();
  r.rounds = j.at("rounds").get<int>();
  r.extra_samples = j.at("extra_samples").get<int>();
  r.unknowns = j.at("unknowns").get<std::vector<double>>();
  return r;
}

nlohmann::json ipopt_setup_to_json(const IpoptSetup& s) {
  nlohmann::json options = nlohmann::json::array();
  for (const IpoptOption& o : s.overrides) options.push_back({o.name, o.value});
  nlohmann::json extra = nlohmann::json::array();
  for (const ExtraSample& e : s.nlp.extra_samples) extra.push_back({e.segment, e.tau, e.obstacle});
  return {{"midpoint_rows", s.nlp.midpoint_rows}, {"sample_fractions", s.nlp.sample_fractions},
          {"sample_margin", s.nlp.sample_margin},
          {"extra_samples", extra}, {"rounds", s.rounds}, {"start", s.start}, {"options", options}};
}

IpoptSetup ipopt_setup_from_json(const nlohmann::json& j) {
  IpoptSetup s;
  s.nlp.midpoint_rows = j.at("midpoint_rows").get<bool>();
  s.nlp.sample_fractions = j.at("sample_fractions").get<std::vector<double>>();
  s.nlp.sample_margin = j.at("sample_margin").get<double>();
  for (const auto& e : j.at("extra_samples"))
    s.nlp.extra_samples.push_back({e.at(0).get<int>(), e.at(1).get<double>(), e.at(2).get<int>()});
  s.rounds = j.at("rounds").get<int>();
  s.start = j.at("start").get<std::vector<double>>();
  for (const auto& o : j.at("options")) s.overrides.push_back({o.at(0).get<std::string>(), o.at(1).get<std::string>()});
  return s;
}

DerivativeTestResult ipopt_derivative_test(const Spec& spec, const Scenario& scenario,
                                           const std::string& report_path) {
  IpoptSetup setup;
  setup.rounds = 1;  // the test at the start only
  setup.overrides =
            // Test points within 1 of the start (its default 10 puts points of
            // seed 5 where exp(1/S) overflows); forward steps of 1e-6 (at its
            // default 1e-8, rounding flags 1e-4 relative differences on the
            // steep robustness term; central differences in the test above agree to 1e-6).
            {{"derivative_test", "second-order"}, {"max_iter", "0"}, {"point_perturbation_radius", "1.0"},
             {"derivative_test_perturbation", "1e-6"},
             {"output_file", report_path}, {"file_print_level", "5"},
             {"derivative_test_print_all", "no"}};
  run_ipopt(spec, scenario, setup);
  DerivativeTestResult result;
  std::ifstream in(report_path);
  std::string line;
  const std::regex flagged("^\\*.*"), errors("Derivative checker detected ([0-9]+) error");
  while (std::getline(in, line)) {
    std::smatch m;
    if (line.find("No errors detected by derivative checker") != std::string::npos) {
      result.ran = true;
      result.summary = line;
    } else if (std::regex_search(line, m, errors)) {
      result.ran = true;
      result.errors = std::stoi(m[1]);
      result.summary = line;
    }
  }
  return result;
}

}  // namespace trajgen::ipopt
