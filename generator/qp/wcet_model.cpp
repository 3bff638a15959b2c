#include "qp/wcet_model.hpp"

#include <cmath>

namespace trajgen {
namespace {

// Instructions per unit of size of each part of an iteration's worst case
// (bench/qp_wcet/analyse.py "table"): the largest ratio measured over the
// five specs of problems/ (ascent_n5 ... ascent_n30, condensed form),
// rounded up to 4 decimals, as printed by bench/qp_wcet/fit_model.py
// (bench/results/wcet_model.txt). Refit after a change of the templates.
struct Coefficients {
  double factor;        // one factorisation F, per factor_flops
  double solve;         // one solve L, per solve_flops
  double residual;      // one refinement residual K, per sparse size
  double base;          // an iteration without F, L, K, per sparse size
  double initial_base;  // the initial point without F, L, K, per sparse size
  double final_pass;    // the final pass and unscaling, per sparse size
  double ruiz_pass;     // one Ruiz pass (and the data check), per sparse size
};

constexpr double kSafety = 1.05;  // on top of the largest measured ratios
// Fitted 2026-12-16 on the templates of this commit: 247 / 189 / 149 / 138 /
// 85 recorded SCP subproblems of ascent_n5 / n10 / n15 / n20 / n30 and their
// stress runs.
constexpr Coefficients kM7 = {7.2289, 7.5639, 22.7269, 49.0384, 18.1581, 32.7829, 31.7542};
constexpr Coefficients kHost = {8.3270, 7.1555, 21.3719, 47.7963, 16.6784, 31.1141, 26.4473};

// Composed as analyse.py builds the measured worst case: an iteration takes
// two factorisations (the redo at full x regularisation), 2 (1 + R) solves
// and residuals, the ray test's product and 16 m instructions of branch
// slack; the overhead all Ruiz passes in full (+1: the data check and cost
// scale, priced like one), the initial point with full refinement, the final
// pass and one more product. In the order of fit_model.py (same doubles).
WcetBound compose(const Coefficients& c, const WcetSizes& x) {
  const double factor = c.factor * static_cast<double>(x.factor_flops);
  const double solve = c.solve * static_cast<double>(x.solve_flops);
  const double sparse = static_cast<double>(x.sparse);
  const double residual = c.residual * sparse, base = c.base * sparse, initial = c.initial_base * sparse;
  const double final_pass = c.final_pass * sparse, ruiz = c.ruiz_pass * sparse;
  const int n = 2 * (1 + kWcetRefineSteps);
  const double iteration = base + 2 * factor + n * solve + (n + 1) * residual + 16 * static_cast<double>(x.m);
  const double overhead =
      (kWcetRuizPasses + 1) * ruiz + initial + factor + n * (solve + residual) + final_pass + residual;
  const double step = 2 * (solve + residual);
  WcetBound b;
  b.iteration = static_cast<long long>(std::ceil(kSafety * iteration));
  b.overhead = static_cast<long long>(std::ceil(kSafety * overhead));
  b.refine_step = static_cast<long long>(std::ceil(kSafety * step));
  b.ruiz_pass = static_cast<long long>(std::ceil(kSafety * ruiz));
  return b;
}

}  // namespace

WcetSizes wcet_sizes(const QpPattern& pattern, long long factor_flops, long long solve_flops) {
  WcetSizes s;
  s.factor_flops = factor_flops;
  s.solve_flops = solve_flops;
  s.sparse = static_cast<long long>(pattern.P.nnz()) + pattern.A.nnz() + pattern.G.nnz() + pattern.n + pattern.p +
             pattern.m;
  s.m = pattern.m;
  return s;
}

WcetBound wcet_bound_m7(const WcetSizes& sizes) { return compose(kM7, sizes); }
WcetBound wcet_bound_host(const WcetSizes& sizes) { return compose(kHost, sizes); }

}  // namespace trajgen
