#include "model/runtime_wcet.hpp"

#include <cmath>
#include "tg_corridor.h"   /* the corridor grid */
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

// The corridor search's unit costs, host instructions
// (bench/results/wcet_corridor.txt, bench/corridor_wcet/run.sh): an edge
// costed 273.2 (its length, the moves, the DP), an evaluated (point,
// obstacle) pair at most 677.4; rounded up.
constexpr double kCorridorEdge = 300, kCorridorPair = 700;

long long bound(const Affine& c, double size) {
  return static_cast<long long>(std::ceil(kSafety * (c.a + c.b * size)));
}

}  // namespace

// Edges the corridor search costs at most: the DP of tg_corridor.c over its
// grid, every cell inside the bounds (the bounds only remove edges).
long long corridor_edges() {
  constexpr int kCells = TG_CORRIDOR_CELLS, kCentre = TG_CORRIDOR_HALF_VERTICAL * TG_CORRIDOR_COLUMNS +
                                                        TG_CORRIDOR_HALF_LATERAL;
  bool reached[kCells] = {}, next[kCells] = {};
  reached[kCentre] = true;
  long long edges = 0;
  for (int layer = 1; layer <= TG_CORRIDOR_LAYERS + 1; ++layer) {
    for (bool& r : next) r = false;
    for (int c = 0; c < kCells; ++c) {
      if (!reached[c]) continue;
      for (int dv = -TG_CORRIDOR_VERTICAL_MOVE; dv <= TG_CORRIDOR_VERTICAL_MOVE; ++dv)
        for (int dl = -TG_CORRIDOR_LATERAL_MOVE; dl <= TG_CORRIDOR_LATERAL_MOVE; ++dl) {
          const int col = c % TG_CORRIDOR_COLUMNS + dl, row = c / TG_CORRIDOR_COLUMNS + dv;
          if (col < 0 || col >= TG_CORRIDOR_COLUMNS || row < 0 || row >= TG_CORRIDOR_ROWS) continue;
          const int to = row * TG_CORRIDOR_COLUMNS + col;
          if (layer == TG_CORRIDOR_LAYERS + 1 && to != kCentre) continue;
          ++edges;
          next[to] = true;
        }
    }
    for (int c = 0; c < kCells; ++c) reached[c] = next[c];
  }
  return edges;
}

RuntimeWcet runtime_wcet_host(int points, int capacity) {
  const double size = (points + 1.0) * (capacity + 1.0);
  RuntimeWcet w;
  w.start = bound(kStart, size);
  w.per_qp = bound(kPerQp, size);
  w.finish = bound(kFinish, size);
  const double steps = TG_FLOWN_MAX_STEPS * (points + 1.0);
  w.flown_check =
      static_cast<long long>(std::ceil(kSafety * (kFlownStep * steps + kFlownPair * steps * capacity))) + w.finish;
  const double edges = static_cast<double>(corridor_edges());
  w.corridor = static_cast<long long>(std::ceil(kSafety * (kCorridorEdge * edges + kCorridorPair * 2 * edges * capacity)));
  return w;
}

}  // namespace trajgen
