// Where Ipopt starts: the same start shapes as trajgen's runtime
// (runtime/tg_scp.c, initial_point), so that a multistart Ipopt and the SCP
// try the same initial guesses. Shape 0 is the straight line with v = v_min,
// which is also the paper's start. To add a kind of start (say, obstacle-
// aware routes once the runtime has them), append to the list built in
// start_points(): every caller takes the list as it is.
#pragma once
#include <string>
#include <vector>

#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "ipopt/geometric_nlp.hpp"

namespace trajgen::ipopt {

struct StartPoint {
  std::string name;               // e.g. "line", "bulge y+10 z-5"
  std::vector<double> unknowns;   // (x, y, z, v)_i, i = 1..N
};

// The runtime's lateral and vertical bulges (metres): P(s) = line(s) +
// (ay, az) sin^2(pi s), s = i / (N + 1), clamped to the state bounds, v = v_min.
// The order is the runtime's shape index (lateral fastest).
const std::vector<double>& lateral_bulges();   // {0, 10, -10, 20, -20, 30, -30}
const std::vector<double>& vertical_bulges();  // {0, 10, -5}

// Every start, shape 0 (the straight line, the paper's start) first.
std::vector<StartPoint> start_points(const Spec& spec, const Scenario& scenario);

// The order in which the runtime would try them (tg_scp.c, rank_start_shapes:
// by merit J + rho * l1 violation, rho = spec.scp.penalty, stable so ties keep
// the list order), here with the NLP's own rows (nlp options as given).
// Non-finite starts (a point deep in an obstacle: exp(1/S) overflows) last.
std::vector<int> rank_starts(const Spec& spec, const Scenario& scenario, const NlpOptions& options,
                             const std::vector<StartPoint>& starts);

}  // namespace trajgen::ipopt
