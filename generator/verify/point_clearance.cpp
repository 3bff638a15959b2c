#include "verify/point_clearance.hpp"

#include <limits>
#include <fmt/format.h>

#include "verify/kinematics.hpp"

namespace trajgen {

ClosestApproach check_point_clearance(const Scenario& sc, const std::vector<std::array<double, 3>>& positions,
                                      const std::vector<double>& times, int first, int last, double clearance,
                                      double standoff, double tolerance, const char* point_prefix,
                                      const char* level_name, Ledger& ledger) {
  ClosestApproach closest;
  closest.margin = std::numeric_limits<double>::infinity();
  for (int i = first; i <= last; ++i) {
    for (size_t j = 0; j < sc.obstacles.size(); ++j) {
      const Obstacle& o = sc.obstacles[j];
      const double h = obstacle_log_distance(o, obstacle_center(o, times[i]), positions[i]);
      const double margin = h - clearance_level(o, clearance, standoff);
      if (margin < closest.margin) {
        closest.margin = margin;
        closest.point = i;
        closest.obstacle = static_cast<int>(j);
      }
      ledger.record("clearance", -margin, tolerance, i, static_cast<int>(j),
                    fmt::format("{}{} is {} obstacle {} at t = {:.6g} s: h - {} = {:.6g}", point_prefix, i,
                                h <= 0 ? "inside" : "too close to", j, times[i], level_name, margin));
    }
  }
  if (sc.obstacles.empty()) closest.margin = 0;
  return closest;
}

}  // namespace trajgen
