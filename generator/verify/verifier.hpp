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
#include "verify/check_ledger.hpp"
#include "verify/flown_path.hpp"

namespace trajgen {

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


VerifyReport verify_trajectory(const Spec& spec, const Scenario& scenario,
                               const Trajectory& trajectory);

}  // namespace trajgen
