// Independent verification of a trajectory (formats.md, "Trajectory"):
// recomputes times, angles and controls from the points' x, y, z, v alone,
// checks every constraint of the geometric problem, checks that what the file
// says agrees, and measures flyability by integrating the full dynamics.
// Uses no runtime code. Details and tolerances: docs/verification.md.
#pragma once
#include <array>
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
  // segment_clearance: where and when along the segment the minimum is.
  bool located = false;
  std::array<double, 3> position{};
  double time = 0;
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

// The flown path: Eq. 1 integrated from the start state with each segment's
// recovered original controls held constant (the Ad integration), sampled
// densely through the RK45's continuous extension. Reported and judged on its
// own ("flown: clear" / "flown: enters obstacle j at t = ..."); it does not
// decide the verdict.
struct FlownPath {
  bool computed = false;          // integrated to t_{N+1} and analysed
  double min_h = 0;               // min over the flown path and obstacles of h_j (+inf: none)
  int min_segment = -1, min_obstacle = -1;
  double min_time = 0;
  std::array<double, 3> min_position{};
  bool enters = false;            // min_h < 0: inside an obstacle's body
  int entry_segment = -1, entry_obstacle = -1;
  double entry_time = 0;          // first time h_j = 0 on the way in
  // When the integration breaks down (computed false): where. enters and
  // min_h then describe the path flown until then (min_h +inf if it did not enter).
  int breakdown_segment = -1;
  double breakdown_time = 0;
  int pairs = 0, pairs_screened = 0;  // (segment, obstacle) pairs; skipped as far
  double screen_level = 0;        // screened pairs have h > this everywhere
  bool min_exact = true;          // false: min_h is only known to exceed screen_level
  std::vector<std::array<double, 4>> track;  // (t, x, y, z), 16 samples per segment, for plots
  // "flown: clear (...)", "flown: enters obstacle j at t = ... (...)" or
  // "flown: not computed".
  std::string judgement() const;
};

struct VerifyReport {
  bool feasible = false;         // every check holds (the verdict): points AND segments
  // Every check except segment_clearance: the verdict at the points alone
  // (what the runtime's "feasible" claimed before the segments were judged).
  bool points_feasible = false;
  // formats.md's claim alone: every check except those on the original
  // controls (alpha/bank/thrust bounds of the recovered controls) and segment_clearance.
  // Table 4 does not guarantee the thrust bound (docs/verification.md), so
  // this and points_feasible can differ.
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
  // segment_clearance: min over segments 1 ... N+1 and obstacles of h - eps_s
  // along the segment, at each sample's time. Exact (to the refinement) when
  // min_segment_exact; else every pair was screened and the minimum is only
  // known to exceed it (kSegmentScreenMargin).
  double min_segment_margin = 0;
  bool min_segment_exact = true;
  int min_segment_segment = -1, min_segment_obstacle = -1;
  double min_segment_time = 0;
  int segment_pairs = 0, segment_pairs_screened = 0;
  double recomputed_cost = 0;          // J_G (Eq. 19)
  std::vector<double> t;               // recomputed times t_i
  Flyability flyability;
  FlownPath flown;

  static const std::vector<std::string>& check_names();
  static bool is_original_control_check(const std::string& check);
  // Checks along the segments (not part of formats.md's claim at the points).
  static bool is_segment_check(const std::string& check) { return check == "segment_clearance"; }
  const CheckSummary& summary_of(const std::string& check) const;
  // "feasible", or "infeasible" ("claim refuted" is in the text report).
  std::string verdict() const { return feasible ? "feasible" : "infeasible"; }
};

// A (segment, obstacle) pair is skipped when the screen proves h - eps_s >
// this everywhere along it (docs/verification.md).
constexpr double kSegmentScreenMargin = 1.0;

VerifyReport verify_trajectory(const Spec& spec, const Scenario& scenario,
                               const Trajectory& trajectory);

}  // namespace trajgen
