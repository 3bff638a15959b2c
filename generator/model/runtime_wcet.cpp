#include "model/runtime_wcet.hpp"

#include <cmath>
#include "tg_flown_path.h" /* TG_FLOWN_MAX_STEPS */

namespace trajgen {
namespace {

// Instructions a + b (N + 1)(C + 1) (N points, C obstacles: the assembly and
// every evaluation visit each point or segment with each obstacle): b the
// least-squares slope over the five specs of problems/ measured (scenarios
// with C = 20 obstacles, their capacity, among others), a the smallest
// intercept above every measured maximum, as printed by
// bench/qp_wcet/fit_runtime.py (bench/results/wcet_runtime.txt).
struct Affine {
  double a, b;
};
// Fitted 2026-12-21 on 11 scenarios per spec (problems/scenarios, 4 random
// with 1-6 obstacles, 4 with 20), with the runtime's own elementary functions
// (runtime/tg_math.h) and the trust-region row screen.
constexpr Affine kStart = {6439671, 27435.9}, kPerQp = {4700439, 24841.5}, kFinish = {2250933, 10795.6};
// Measured maxima are not a proof (segment minimisation, recovery and the
// exit search run data-dependent, bounded loops): a margin on top.
constexpr double kSafety = 1.25;

// The flown-path check's unit costs, host instructions
// (bench/results/wcet_flown.txt, bench/flown_wcet/run.sh): an RK4 step
// 1,524.5, a searched (step, obstacle) pair at most 19,880.5 (its grid and
// golden-section clearance evaluations); rounded up. Steps per segment at
// most TG_FLOWN_MAX_STEPS.
constexpr double kFlownStep = 1600, kFlownPair = 20000;

long long bound(const Affine& c, double size) {
  return static_cast<long long>(std::ceil(kSafety * (c.a + c.b * size)));
}

}  // namespace

RuntimeWcet runtime_wcet_host(int points, int capacity) {
  const double size = (points + 1.0) * (capacity + 1.0);
  RuntimeWcet w;
  w.start = bound(kStart, size);
  w.per_qp = bound(kPerQp, size);
  w.finish = bound(kFinish, size);
  const double steps = TG_FLOWN_MAX_STEPS * (points + 1.0);
  w.flown_check =
      static_cast<long long>(std::ceil(kSafety * (kFlownStep * steps + kFlownPair * steps * capacity))) + w.finish;
  return w;
}

}  // namespace trajgen
