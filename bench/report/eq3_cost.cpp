#include "report/eq3_cost.hpp"

#include <cmath>

namespace trajgen::bench {

namespace {
// 5-point Gauss-Legendre on [-1, 1].
constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                0.4786286704993665, 0.2369268850561891};
constexpr int kSubintervals = 16;
}  // namespace

double eq3_cost(const Scenario& scenario, const Trajectory& trajectory, const Eq3Weights& wt) {
  const auto& p = trajectory.points;
  const size_t last = p.size() - 1;
  double total = 0, t_start = 0;
  for (size_t i = 1; i <= last; ++i) {
    const double v_from = p[i - 1].v, v_to = (i == last) ? p[last - 1].v : p[i].v;
    const double d[3] = {p[i].x - p[i - 1].x, p[i].y - p[i - 1].y, p[i].z - p[i - 1].z};
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(length > 0)) continue;
    const double duration = 2 * length / (v_from + v_to);
    const double accel = (v_to * v_to - v_from * v_from) / (2 * length);
    const double h = duration / kSubintervals;
    for (int s = 0; s < kSubintervals; ++s)
      for (int q = 0; q < 5; ++q) {
        const double tau = h * (s + 0.5 * (kNodes[q] + 1.0));
        const double frac = (v_from * tau + 0.5 * accel * tau * tau) / length;
        const std::array<double, 3> at = {p[i - 1].x + frac * d[0], p[i - 1].y + frac * d[1],
                                          p[i - 1].z + frac * d[2]};
        double f = wt.beta * (at[1] - scenario.y_ref) * (at[1] - scenario.y_ref) +
                   wt.eta * (at[2] - scenario.z_ref) * (at[2] - scenario.z_ref);
        for (const Obstacle& o : scenario.obstacles)
          f += wt.robustness * (std::exp(1.0 / superellipsoid_level(o, at, t_start + tau)) - 1.0);
        total += 0.5 * h * kWeights[q] * f;
      }
    t_start += duration;
  }
  return total;
}

}  // namespace trajgen::bench
