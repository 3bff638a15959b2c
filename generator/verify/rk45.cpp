#include "verify/rk45.hpp"

#include <algorithm>
#include <cmath>

namespace trajgen {

namespace {
// Dormand & Prince (1980), RK5(4)7M.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                 a64 = 49.0 / 176, a65 = -5103.0 / 18656;
// 5th-order weights (also row 7 of the tableau: first same as last).
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
// Difference between the 5th- and 4th-order weights.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                 e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;

// Continuous extension (dopri5's d-coefficients).
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

Rk45State combine(const Rk45State& y, double h, std::initializer_list<std::pair<double, const Rk45State*>> terms) {
  Rk45State out = y;
  for (const auto& [coef, k] : terms)
    for (size_t i = 0; i < out.size(); ++i) out[i] += h * coef * (*k)[i];
  return out;
}
}  // namespace

Rk45State Rk45Step::state_at(double t) const {
  const double theta = h > 0 ? std::clamp((t - t0) / h, 0.0, 1.0) : 0.0;
  const double theta1 = 1.0 - theta;
  Rk45State out;
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = coef[0][i] + theta * (coef[1][i] + theta1 * (coef[2][i] + theta * (coef[3][i] + theta1 * coef[4][i])));
  return out;
}

Rk45Result integrate_rk45(const Rk45Rhs& f, double t0, double t_end, Rk45State& y,
                          const Rk45Options& options, const Rk45StepObserver& observer) {
  Rk45Result result;
  double t = t0;
  if (!(t_end > t0)) { result.ok = t_end == t0; return result; }
  double h = std::min(t_end - t0, 1e-3);
  Rk45State k1 = f(t, y);
  while (result.steps + result.rejected < options.max_steps) {
    const bool last = t + h >= t_end;
    if (last) h = t_end - t;
    const Rk45State k2 = f(t + c2 * h, combine(y, h, {{a21, &k1}}));
    const Rk45State k3 = f(t + c3 * h, combine(y, h, {{a31, &k1}, {a32, &k2}}));
    const Rk45State k4 = f(t + c4 * h, combine(y, h, {{a41, &k1}, {a42, &k2}, {a43, &k3}}));
    const Rk45State k5 = f(t + c5 * h, combine(y, h, {{a51, &k1}, {a52, &k2}, {a53, &k3}, {a54, &k4}}));
    const Rk45State k6 = f(t + h, combine(y, h, {{a61, &k1}, {a62, &k2}, {a63, &k3}, {a64, &k4}, {a65, &k5}}));
    const Rk45State y_new = combine(y, h, {{b1, &k1}, {b3, &k3}, {b4, &k4}, {b5, &k5}, {b6, &k6}});
    const Rk45State k7 = f(t + h, y_new);
    double err = 0.0;
    for (size_t i = 0; i < y.size(); ++i) {
      const double e = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
      const double scale = options.abs_tol + options.rel_tol * std::max(std::fabs(y[i]), std::fabs(y_new[i]));
      err = std::max(err, std::fabs(e) / scale);
    }
    if (!std::isfinite(err)) {
      // A NaN/inf inside the step: shrink, the state itself may be fine.
      ++result.rejected;
      h *= 0.1;
      if (!(h > 1e-14 * std::max(1.0, std::fabs(t)))) return result;
      continue;
    }
    if (err <= 1.0) {
      if (observer) {
        Rk45Step step;
        step.t0 = t;
        step.h = last ? t_end - t : h;
        for (size_t i = 0; i < y.size(); ++i) {
          const double ydiff = y_new[i] - y[i];
          const double bspl = h * k1[i] - ydiff;
          step.coef[0][i] = y[i];
          step.coef[1][i] = ydiff;
          step.coef[2][i] = bspl;
          step.coef[3][i] = ydiff - h * k7[i] - bspl;
          step.coef[4][i] = h * (d1 * k1[i] + d3 * k3[i] + d4 * k4[i] + d5 * k5[i] + d6 * k6[i] + d7 * k7[i]);
        }
        observer(step);
      }
      t = last ? t_end : t + h;
      y = y_new;
      k1 = k7;
      ++result.steps;
      if (last) { result.ok = true; return result; }
    } else {
      ++result.rejected;
    }
    // Standard controller: safety 0.9, growth limited to [0.2, 5].
    const double factor = err == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0);
    h *= factor;
    if (!(h > 1e-14 * std::max(1.0, std::fabs(t)))) return result;
  }
  return result;
}

}  // namespace trajgen
