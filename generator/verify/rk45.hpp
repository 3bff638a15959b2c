// Adaptive Runge-Kutta 4(5), Dormand-Prince coefficients, for the
// flyability check. Local error control on the 5th-order solution.
#pragma once
#include <array>
#include <functional>

namespace trajgen {

using Rk45State = std::array<double, 6>;
using Rk45Rhs = std::function<Rk45State(double t, const Rk45State& y)>;

struct Rk45Options {
  double rel_tol = 1e-10;
  double abs_tol = 1e-10;
  int max_steps = 200000;  // per call: a runaway state stops here
};

struct Rk45Result {
  bool ok = false;      // reached t_end with a finite state
  int steps = 0;        // accepted steps
  int rejected = 0;
};

// Integrates y' = f(t, y) from t0 to t_end in place (t_end >= t0).
Rk45Result integrate_rk45(const Rk45Rhs& f, double t0, double t_end, Rk45State& y,
                          const Rk45Options& options = {});

}  // namespace trajgen
