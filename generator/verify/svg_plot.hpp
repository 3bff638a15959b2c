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
// Writes it with write_file_atomically (spec/output_file.hpp): InputError
// "<path>: cannot write (...)" for a target that is not a regular file or
// a new name, or when writing fails.
void write_svg_plot(const std::string& path, const Spec& spec, const Scenario& scenario,
                    const Trajectory& trajectory);

}  // namespace trajgen
