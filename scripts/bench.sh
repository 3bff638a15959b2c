#!/usr/bin/env bash
# Every benchmark of docs/benchmarks.md, as run for it: set-up and build, then
# the generator benchmark, the runtime's Monte Carlo, the comparison with
# Ipopt (Monte Carlo and the paper's Table 7) and the micro benchmarks.
# Results go to bench/results/, pictures to docs/img/. Takes ~40 min on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh >/dev/null
b=${TRAJGEN_BUILD_DIR:-build}
r=bench/results
mkdir -p "$r" docs/img
specs="problems/ascent_n5.json problems/ascent_n10.json problems/ascent_n15.json problems/ascent_n20.json problems/ascent_n30.json"

echo "== generator (bench-qp)"
"$b/trajgen" bench-qp $specs --scenarios 10 --repeats 5 | tee "$r/generator.txt"

echo "== runtime Monte Carlo (feasibility first, then with 2 cost passes)"
"$b/trajgen" bench problems/ascent_n30.json --count 100 --json "$r/runtime_montecarlo.json" | tee "$r/runtime_montecarlo.txt"
"$b/trajgen" bench problems/ascent_n30.json --count 100 --cost-passes 2 --json "$r/runtime_montecarlo_cost2.json" \
  | tee "$r/runtime_montecarlo_cost2.txt"

echo "== false feasible claims: 10,000 Monte Carlo scenarios and 2,000 adversarial ones (~25 min)"
"$b/trajgen" bench problems/ascent_n30.json --count 10000 --json "$r/montecarlo_10000.json" | tee "$r/montecarlo_10000.txt"
"$b/trajgen" bench problems/ascent_n30.json --adversarial --count 2000 --json "$r/adversarial_2000.json" \
  | tee "$r/adversarial_2000.txt"

if [ -x "$b/bench/trajgen_compare" ]; then
  echo "== trajgen vs Ipopt, Monte Carlo"
  "$b/bench/trajgen_compare" problems/ascent_n30.json --count 100 --seed 1 \
    --json "$r/montecarlo_ascent_n30.json" --svg-dir docs/img | tee "$r/montecarlo_ascent_n30.txt"
  "$b/bench/trajgen_compare" problems/ascent_n30.json --count 100 --seed 1 --cost-passes 2 \
    --json "$r/montecarlo_ascent_n30_cost2.json" | tee "$r/montecarlo_ascent_n30_cost2.txt"
  echo "== Table 7 sweep"
  "$b/bench/trajgen_compare" --table7 problems --count 20 --seed 1 --json "$r/table7.json" | tee "$r/table7.txt"
fi

if command -v arm-none-eabi-gcc >/dev/null 2>&1 && command -v qemu-system-arm >/dev/null 2>&1; then
  echo "== per spec on Cortex-M7: flash, RAM, stack, instructions per solve, bits against the host (~10 min)"
  BUILD="$b" bench/cortex_m7/specs.sh | tee "$r/m7_specs.md"
fi
if command -v valgrind >/dev/null 2>&1; then
  echo "== unit costs of the flown-path check (its WCET term)"
  bench/flown_wcet/run.sh | tee "$r/wcet_flown.txt"
fi
if [ -x "$b/bench/trajgen_ocp_structure" ]; then
  echo "== KKT forms of the OCP's SCP subproblem (docs/ocp.md)"
  "$b/bench/trajgen_ocp_structure" problems/ocp_n30.json | tee "$r/ocp_structure.txt"
fi
for s in ascent_n5 ascent_n10 ascent_n15 ascent_n20 ascent_n30; do
  if [ -x "$b/bench/trajgen_micro_bench_$s" ]; then
    echo "== micro $s"
    "$b/bench/trajgen_micro_bench_$s" --benchmark_min_time=0.5 | tee "$r/micro_$s.txt"
  fi
done
