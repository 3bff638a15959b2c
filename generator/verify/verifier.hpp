// Independent verification of a trajectory (formats.md, "Trajectory"):
// recomputes times, angles and controls from the points' x, y, z, v alone,
// checks every constraint of the geometric problem, checks that what the file
// says agrees, and measures flyability by integrating the full dynamics.
// Uses no runtime code. Details and tolerances: docs/verification.md.
#pragma once
#include <string>
#include <vector>
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

// One failed check. `amount` is by how much it failed, in the units of the
// checked quantity (beyond the bound, or |file - recomputed|).
struct Violation {
  std::string check;     // a name of VerifyReport::check_names()
  int point = -1;        // point index (P_i), or segment index i for segment checks
  int obstacle = -1;     // obstacle index for clearance, else -1
  double amount = 0;
  std::string detail;    // one readable line
};

struct CheckSummary {
  std::string check;
  int evaluated = 0;     // how many values were checked
  int violated = 0;
  double max_violation = 0;  // largest excess over the bound (0 when all hold)
};

struct Flyability {
  bool computed = false;         // Ad is available: controls recovered and integrated
  bool integration_ok = false;   // the RK45 run reached t_{N+1}
  double mean_deviation = 0;     // Ad, metres, mean over P_1 ... P_{N+1}
  double max_deviation = 0;
  int max_deviation_point = -1;
  double final_time = 0;
  std::vector<double> deviation; // per point, [0] = 0
};

struct VerifyReport {
  bool feasible = false;         // every check holds (the verdict)
  // formats.md's claim alone: every check except those on the original
  // controls (alpha/bank/thrust bounds, control_map). Table 4 does not
  // guarantee the thrust bound (docs/verification.md), so the two can differ.
  bool geometric_feasible = false;
  std::string claimed_status;    // the file's status word
  int points = 0;                // N of the file
  int obstacles = 0;
  double tolerance = 1e-6;
  std::vector<CheckSummary> summary;   // one per check, in check_names() order
  std::vector<Violation> violations;   // every one
  std::vector<std::string> notes;      // facts that do not decide the verdict
  double min_clearance_margin = 0;     // min over points and obstacles of h - eps_s
  int min_clearance_point = -1, min_clearance_obstacle = -1;
  double min_margin_between_points = 0;  // same, sampled along the segments (information)
  double recomputed_cost = 0;          // J_G (Eq. 19)
  std::vector<double> t;               // recomputed times t_i
  Flyability flyability;

  static const std::vector<std::string>& check_names();
  static bool is_original_control_check(const std::string& check);
  const CheckSummary& summary_of(const std::string& check) const;
  // "feasible", or "infeasible" ("claim refuted" is in the text report).
  std::string verdict() const { return feasible ? "feasible" : "infeasible"; }
};

VerifyReport verify_trajectory(const Spec& spec, const Scenario& scenario,
                               const Trajectory& trajectory);

}  // namespace trajgen
