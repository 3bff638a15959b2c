// A picture of a trajectory: top view (x-y) and side view (x-z) with the
// obstacles' silhouettes, their clearance margins, moving obstacles where
// they are when the vehicle passes, the reference line and a legend.
#pragma once
#include <string>
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

// The SVG document as a string (each obstacle silhouette is one
// <path class="obstacle">, one per obstacle and panel).
std::string render_svg_plot(const Spec& spec, const Scenario& scenario, const Trajectory& trajectory);
// Writes it atomically (temporary file beside path, then rename); throws
// std::runtime_error naming the path when it cannot.
void write_svg_plot(const std::string& path, const Spec& spec, const Scenario& scenario,
                    const Trajectory& trajectory);

}  // namespace trajgen
