#include "ipopt/start_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

namespace trajgen::ipopt {

const std::vector<double>& lateral_bulges() {
  static const std::vector<double> v = {0.0, 10.0, -10.0, 20.0, -20.0, 30.0, -30.0};  // tg_lateral_bulge
  return v;
}
const std::vector<double>& vertical_bulges() {
  static const std::vector<double> v = {0.0, 10.0, -5.0};  // tg_vertical_bulge
  return v;
}

namespace {

// tg_scp.c's initial_point for one (ay, az), written for the NLP's unknowns.
std::vector<double> bulged_line(const Spec& spec, const Scenario& sc, double ay, double az) {
  const int n = spec.points;
  const StateBounds& b = spec.state_bounds;
  const double start[3] = {sc.x0, sc.y0, sc.z0}, goal[3] = {sc.xg, sc.yg, sc.zg};
  const double lo[3] = {b.x.lo, b.y.lo, b.z.lo}, hi[3] = {b.x.hi, b.y.hi, b.z.hi};
  std::vector<double> w(static_cast<size_t>(4 * n));
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / (n + 1), bump = std::sin(3.14159265358979323846 * s);
    for (int c = 0; c < 3; ++c) {
      double x = start[c] + s * (goal[c] - start[c]);
      if (c == 1) x += ay * bump * bump;
      if (c == 2) x += az * bump * bump;
      w[static_cast<size_t>(4 * (i - 1) + c)] = std::min(std::max(x, lo[c]), hi[c]);
    }
    w[static_cast<size_t>(4 * (i - 1) + 3)] = b.v.lo;
  }
  return w;
}

}  // namespace

std::vector<StartPoint> start_points(const Spec& spec, const Scenario& scenario) {
  std::vector<StartPoint> starts;
  for (double az : vertical_bulges())
    for (double ay : lateral_bulges()) {
      const std::string name = ay == 0.0 && az == 0.0 ? "line" : fmt::format("bulge y{:+g} z{:+g}", ay, az);
      starts.push_back({name, bulged_line(spec, scenario, ay, az)});
    }
  return starts;
}

std::vector<int> rank_starts(const Spec& spec, const Scenario& scenario, const NlpOptions& options,
                             const std::vector<StartPoint>& starts) {
  GeometricNlp nlp(spec, scenario, options);
  std::vector<double> merit(starts.size()), g(static_cast<size_t>(nlp.constraints()));
  for (size_t k = 0; k < starts.size(); ++k) {
    const std::vector<double> w = nlp.with_times(starts[k].unknowns);
    merit[k] = std::numeric_limits<double>::infinity();
    if (!nlp.set_point(w.data())) continue;
    nlp.constraint_values(g.data());
    double l1 = 0;
    for (size_t r = 0; r < g.size(); ++r)
      l1 += std::max(0.0, nlp.constraint_lower()[r] - g[r]) + std::max(0.0, g[r] - nlp.constraint_upper()[r]);
    const double m = nlp.objective() + spec.scp.penalty * l1;
    if (std::isfinite(m)) merit[k] = m;
  }
  std::vector<int> order(starts.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return merit[static_cast<size_t>(a)] < merit[static_cast<size_t>(b)]; });
  return order;
}

}  // namespace trajgen::ipopt
