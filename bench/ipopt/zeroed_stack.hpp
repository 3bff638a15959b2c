// Runs a function on a thread whose stack is zeroed first.
//
// WHY: Ipopt 3.11.9 reads uninitialised memory in its restoration phase
// (valgrind: "Conditional jump depends on uninitialised value" in
// Filter::Acceptable called from RestoFilterConvergenceCheck::TestOrigProgress),
// so its iterates can depend on what earlier solves in the same process left
// behind: seed 2 of the N = 30 Monte Carlo took 43 Ipopt iterations alone and
// 217 after seed 1's solve. A zeroed stack removes the stack part of that
// (seed 2 after seed 4: 43 again); the heap part remains, so trajgen_compare
// runs every Ipopt solve in a fresh process (docs/benchmarks.md). Filling the
// heap with glibc's M_PERTURB also works but made Ipopt 2.3x slower.
#pragma once
#include <functional>

namespace trajgen::ipopt {

void run_on_zeroed_stack(const std::function<void()>& job);

}  // namespace trajgen::ipopt
