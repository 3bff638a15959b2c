// Worst-case instructions of the runtime's own work (outside tg_qp_solve),
// as tg_layout.h states them (TG_RUNTIME_WCET_*): measured on the host with
// callgrind (bench/callgrind_runtime.sh) at the spec's whole obstacle
// capacity, a line in (N+1)(C+1) above the measured maxima (bench/qp_wcet/fit_runtime.py;
// bench/results/wcet_runtime.txt).
#pragma once

namespace trajgen {

struct RuntimeWcet {
  long long start = 0;   // tg_solve_with up to its first QP: input checks, start shapes, first QP assembled
  long long per_qp = 0;  // between two QP solves: one pass's evaluations, checks, restart, next QP assembled
  long long finish = 0;  // after the last QP: best point, recovery, final evaluation
  // One flown-path check (runtime/tg_flown_path.h) with the recovery before
  // it: from its loop bounds, every segment at TG_FLOWN_MAX_STEPS steps and
  // every (step, obstacle) pair searched, at unit costs measured by
  // bench/flown_wcet/run.sh, plus `finish` for the recovery (finish holds one).
  long long flown_check = 0;
  // The corridor search (runtime/tg_corridor.h; at most once per solve, when
  // the first start stalls): from its loop bounds, every edge of the grid
  // costed and every obstacle evaluated at its midpoint and end, at unit
  // costs measured by bench/corridor_wcet/run.sh.
  long long corridor = 0;
};

// Edges of the corridor search's grid (an upper bound for any bounds).
long long corridor_edges();

RuntimeWcet runtime_wcet_host(int points, int capacity);

}  // namespace trajgen
