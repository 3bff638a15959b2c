// A picture of an OCP trajectory: the LGL nodes joined in order, the flown
// path of its check, the obstacles (svg_plot.hpp's drawing, the same panels).
#pragma once
#include <string>
#include "spec/ocp_spec.hpp"
#include "spec/ocp_trajectory.hpp"
#include "spec/scenario.hpp"
#include "verify/ocp_verifier.hpp"

namespace trajgen {

std::string render_ocp_svg_plot(const OcpSpec& spec, const Scenario& scenario, const OcpTrajectory& trajectory,
                                const OcpVerifyReport& report);
// Written with write_file_atomically (spec/output_file.hpp).
void write_ocp_svg_plot(const std::string& path, const OcpSpec& spec, const Scenario& scenario,
                        const OcpTrajectory& trajectory, const OcpVerifyReport& report);

}  // namespace trajgen
