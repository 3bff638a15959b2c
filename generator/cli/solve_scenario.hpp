// One solve through the loaded runtime: Scenario in, Trajectory out.
#pragma once
#include "cli/qp_dump.hpp"
#include "cli/runtime_library.hpp"
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

// dumper may be null. solve_time_s is the wall time of tg_solve alone.
Trajectory solve_scenario(const RuntimeLibrary& runtime, const Scenario& scenario,
                          QpDumper* dumper);

}  // namespace trajgen
