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

// One accepted step [t0, t0 + h] with Dormand and Prince's continuous
// extension (Hairer, Norsett and Wanner, "Solving ODEs I", dopri5's contd5):
// a 4th-order interpolant that equals the step's ends exactly.
struct Rk45Step {
  double t0 = 0, h = 0;
  std::array<Rk45State, 5> coef{};  // rcont1 ... rcont5
  // The interpolated state at t (clamped to the step).
  Rk45State state_at(double t) const;
};
using Rk45StepObserver = std::function<void(const Rk45Step& step)>;

// Integrates y' = f(t, y) from t0 to t_end in place (t_end >= t0).
// `observer`, when given, sees every accepted step in order (the steps, and
// so y, are the same with or without it).
Rk45Result integrate_rk45(const Rk45Rhs& f, double t0, double t_end, Rk45State& y,
                          const Rk45Options& options = {},
                          const Rk45StepObserver& observer = nullptr);

}  // namespace trajgen
