// Shared by tests/test_runtime_*.cpp: host scenario -> C scenario, C points
// -> Trajectory, and one solve + independent verification.
#pragma once
// First: the C names of the spec these tests link (tg_runtime_test,
// generated/ascent_n30/tg_names.h), so that tg_solve_with below is
// ascent_n30_solve_with.
#include "tg_names.h"

#include <vector>
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"
#include "verify/verifier.hpp"
#include "host/runtime_abi.hpp"
extern "C" {
#include "tg_math.h"
#include "tg_model.h"
#include "tg_runtime.h"
}

// The defaults and one static workspace, NOT reentrant: the convenience form
// that was tg_solve() of the flight library (issue 10: a test helper now).
inline int tg_solve(const tg_scenario* scenario, tg_point* points, tg_solve_info* info, tg_qp_observer observer,
                    void* ctx) {
  static std::vector<double> workspace(tg_workspace_size() / sizeof(double) + 1);
  return tg_solve_with(workspace.data(), workspace.size() * sizeof(double), nullptr, scenario, points, info,
                       observer, ctx);
}

namespace rt_test {

using trajgen::CScenario;
inline CScenario to_c(const trajgen::Scenario& s) { return trajgen::to_c_scenario(s); }

inline trajgen::Trajectory to_trajectory(const std::vector<tg_point>& pts, const tg_solve_info& info) {
  trajgen::Trajectory t;
  t.status = tg_status_name(info.status);
  t.iterations = info.iterations;
  t.cost = info.cost;
  for (const auto& p : pts) t.points.push_back(trajgen::from_c_point(p));
  return t;
}

inline trajgen::Spec default_spec() {
  trajgen::Spec s;
  s.name = "ascent_n30";
  return s;
}

}  // namespace rt_test
