// Shared by the tests of generator/verify: build trajectories directly,
// with their times, angles and controls filled in by runtime/tg_recover.c.
#pragma once
#include <cmath>
#include <vector>

#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"
#include "tg_recover.h"

namespace verify_test {

inline tg_vehicle vehicle_of(const trajgen::Spec& spec) {
  const auto& v = spec.vehicle;
  tg_vehicle out;
  out.mass = v.mass;
  out.air_density = v.air_density;
  out.wing_area = v.wing_area;
  out.gravity = v.gravity;
  out.cd0 = v.cd0;
  out.k_induced = 1.0 / (3.14159265358979323846 * v.wingspan * v.wingspan / v.wing_area * v.oswald_efficiency);
  out.cl_alpha = v.cl_alpha;
  out.alpha_max = spec.control_bounds.alpha.hi;
  out.bank_max = spec.control_bounds.bank.hi;
  out.thrust_max = spec.control_bounds.thrust.hi;
  return out;
}

// Fills everything but x, y, z, v by tg_recover; returns its code.
inline int recover(const trajgen::Spec& spec, const trajgen::Scenario& sc, trajgen::Trajectory& tr) {
  std::vector<tg_point> pts(tr.points.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    pts[i] = tg_point{};
    pts[i].x = tr.points[i].x;
    pts[i].y = tr.points[i].y;
    pts[i].z = tr.points[i].z;
    pts[i].v = tr.points[i].v;
  }
  const tg_vehicle veh = vehicle_of(spec);
  const int rc = tg_recover(pts.data(), static_cast<int>(pts.size()), &veh, sc.gamma0, sc.psi0);
  for (size_t i = 0; i < pts.size(); ++i) {
    const tg_point& p = pts[i];
    tr.points[i] = {p.t, p.x, p.y, p.z, p.v, p.gamma, p.psi, p.a, p.omega_gamma, p.omega_psi,
                    p.thrust, p.bank, p.alpha};
  }
  return rc;
}

// The equal-spacing straight line from start to goal at constant speed v.
inline trajgen::Trajectory straight_line(const trajgen::Spec& spec, const trajgen::Scenario& sc, double v) {
  trajgen::Trajectory tr;
  tr.status = "feasible";
  const int n = spec.points + 2;
  tr.points.resize(n);
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    tr.points[i].x = sc.x0 + f * (sc.xg - sc.x0);
    tr.points[i].y = sc.y0 + f * (sc.yg - sc.y0);
    tr.points[i].z = sc.z0 + f * (sc.zg - sc.z0);
    tr.points[i].v = i == 0 ? sc.v0 : v;
  }
  recover(spec, sc, tr);
  return tr;
}

// A gentle bump in y and z with a speed ramp, to exercise turns and climbs
// (its chords are NOT equal: it fails the spacing check on purpose).
inline trajgen::Trajectory gentle_curve(const trajgen::Spec& spec, const trajgen::Scenario& sc) {
  trajgen::Trajectory tr;
  tr.status = "feasible";
  const int n = spec.points + 2;
  tr.points.resize(n);
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    tr.points[i].x = sc.x0 + f * (sc.xg - sc.x0);
    tr.points[i].y = 4.0 * std::sin(3.14159265358979 * f) * std::sin(3.14159265358979 * f);
    tr.points[i].z = sc.z0 + 2.0 * std::sin(3.14159265358979 * f) * std::sin(3.14159265358979 * f);
    tr.points[i].v = i == 0 ? sc.v0 : 8.0 + 1.5 * f;
  }
  recover(spec, sc, tr);
  return tr;
}

}  // namespace verify_test
