// A picture of a trajectory: top view (x-y) and side view (x-z) with the
// obstacles' silhouettes, their clearance margins, moving obstacles where
// they are when the vehicle passes, the reference line and a legend.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"
#include "verify/flown_path.hpp"

namespace trajgen {

// What a picture shows, whichever problem the plan comes from: its points
// (drawn joined), where the vehicle is at a time (to mark where it meets a
// moving obstacle), the flown path, and what failed.
struct PlotPlan {
  std::vector<std::array<double, 3>> points;
  // The planned line drawn through them; empty: the points joined in order.
  std::vector<std::array<double, 3>> path;
  double t_end = 0;  // the arrival time (moving obstacles' tracks end there)
  std::function<double(const Obstacle&)> closest_approach_time;
  std::function<std::array<double, 3>(double)> position_at;
  StateBounds state_bounds;    // the axes cover them
  double clearance = 0.7;      // the dashed ring at S = e^clearance
  const FlownPath* flown = nullptr;
  std::vector<int> clearance_violations;              // points ringed in red
  std::vector<std::array<double, 3>> crossings;       // crossed in red
  std::string points_label = "planned path, points P_i";
  std::string clearance_violation_label = "point violating clearance";
  std::string title, verdict, subline;  // "<title>, n stationary + m moving obstacles: <verdict>"; then subline
};
std::string render_plan_svg(const PlotPlan& plan, const Scenario& scenario);

// The SVG document as a string (each obstacle silhouette is one
// <path class="obstacle">, one per obstacle and panel).
std::string render_svg_plot(const Spec& spec, const Scenario& scenario, const Trajectory& trajectory);
// Writes it with write_file_atomically (spec/output_file.hpp): InputError
// "<path>: cannot write (...)" for a target that is not a regular file or
// a new name, or when writing fails.
void write_svg_plot(const std::string& path, const Spec& spec, const Scenario& scenario,
                    const Trajectory& trajectory);

}  // namespace trajgen
