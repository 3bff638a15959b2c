// Worst-case instruction counts of the emitted QP solver, as the generator
// states them in tg_qp.h (TG_QP_WCET_*): a model calibrated on measurements
// (bench/cortex_m7/run.sh, bench/callgrind_qp.sh; fitted by
// bench/qp_wcet/fit_model.py, results in bench/results/wcet_model.{json,txt}).
#pragma once
#include <string>

#include "qp/qp_problem.hpp"

namespace trajgen {

struct WcetSizes {
  long long factor_flops = 0;  // FactorReport::factor_flops
  long long solve_flops = 0;   // FactorReport::solve_flops
  long long sparse = 0;        // nnz(P) + nnz(A) + nnz(G) + n + p + m
  long long m = 0;
};

// Instructions of one target (M7: arm-none-eabi-gcc 12.2 -O2 Cortex-M7 hard
// float, exact under QEMU; host: gcc 12.2 -O2 x86-64, callgrind), for the
// default settings (refine_steps 3, scaling_iterations 10).
struct WcetBound {
  long long iteration = 0;    // one IPM iteration, worst case
  long long overhead = 0;     // scaling, initial point, final pass of one call
  long long refine_step = 0;  // per refinement step above 3: add to both
  long long ruiz_pass = 0;    // per scaling pass above 10: add to the overhead
};

WcetSizes wcet_sizes(const QpPattern& pattern, long long factor_flops, long long solve_flops);
WcetBound wcet_bound_m7(const WcetSizes& sizes);
WcetBound wcet_bound_host(const WcetSizes& sizes);

// The refinement steps and Ruiz passes the bounds are stated for (the
// emitted settings' defaults).
constexpr int kWcetRefineSteps = 3;
constexpr int kWcetRuizPasses = 10;

}  // namespace trajgen
