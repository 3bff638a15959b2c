// The flown path: Eq. 1 integrated open loop (adaptive RK45) from the start
// state under a plan's recovered original controls, compared with the plan
// at its knot times (Ad, problem.md Sec. 5) and judged for clearance all
// along (h >= 0: outside every body). The geometric verifier flies its
// segments with constant controls; the OCP verifier flies the intervals
// between LGL nodes with interpolated ones (docs/verification.md).
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>
#include "spec/scenario.hpp"
#include "verify/flight_model.hpp"
#include "verify/path_clearance.hpp"

namespace trajgen {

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

// What is flown: knot times t_0 < ... < t_M, the planned positions there
// (what the flown position is compared with), and the original controls on
// interval i (t_{i-1} to t_i, i = 1 ... M) at time t in it.
using IntervalControls = std::function<OriginalControls(int interval, double t)>;
struct FlightPlan {
  std::vector<double> t;
  std::vector<std::array<double, 3>> position;
  IntervalControls controls;
};

// Flies the plan from the scenario's start state; fills Ad (deviation at
// t_1 ... t_M, mean over those M) and the flown path's clearance, with
// (interval, obstacle) pairs screened as far when h > screen_clearance + 1
// is proven along them.
void fly_plan(const FlightModel& model, const Scenario& sc, double screen_clearance, const FlightPlan& plan,
              Flyability& fly, FlownPath& flown);

}  // namespace trajgen
