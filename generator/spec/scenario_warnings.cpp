#include "spec/scenario_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace trajgen {

std::vector<std::string> scenario_warnings(const Scenario& s, const Spec& spec) {
  std::vector<std::string> out;
  const double dx = s.xg - s.x0, dy = s.yg - s.y0, dz = s.zg - s.z0;
  const double segment = std::sqrt(dx * dx + dy * dy + dz * dz) / (spec.points + 1);
  int narrowest = -1;
  double a_min = 0;
  for (size_t j = 0; j < s.obstacles.size(); ++j) {
    const auto& a = s.obstacles[j].semi_axes;
    const double m = std::min({a[0], a[1], a[2]});
    if (narrowest < 0 || m < a_min) {
      narrowest = static_cast<int>(j);
      a_min = m;
    }
  }
  if (narrowest >= 0 && segment > 2.0 * a_min)
    out.push_back(fmt::format(
        "segments of the straight path are {:.3g} m, more than twice obstacle {}'s smallest semi-axis "
        "({:.3g} m): the path passes it only with a detour of whole straight segments; about {} points "
        "keep the segments at that size",
        segment, narrowest, a_min,
        static_cast<int>(std::ceil(std::sqrt(dx * dx + dy * dy + dz * dz) / (2.0 * a_min))) - 1));
  return out;
}

}  // namespace trajgen
