#!/usr/bin/env bash
# The paper's three-approach comparison (problem.md Sec. V, issue 11) on the
# Monte Carlo scenarios of `trajgen bench problems/ascent_n30.json`, seeds
# SEED0 .. SEED0+K-1, every output judged by `trajgen check`:
#   approach 2  trajgen solve problems/ascent_n30.json   (the geometric problem)
#   approach 1  trajgen solve problems/ocp_n30.json      (the OCP from the straight line)
#   approach 3  trajgen refine problems/ocp_n30.json SCEN GEO  (the OCP warm-started from 2)
#   ipopt_cold / ipopt_warm  trajgen_ocp_ipopt (Ipopt on the same collocated OCP, same starts)
# and the Eq. 3 cost of approach 2's points on the LGL nodes (trajgen_ocp_ipopt --eq3-of).
# A missing or failed approach in a scenario counts as not feasible.
#
#   bench/ocp_compare/run.sh [K]          K scenarios (default 100)
#   SET=adversarial SKIP_IPOPT=1 bench/ocp_compare/run.sh 300   the draws of `trajgen bench
#                                         --adversarial` instead (or SET=hard); results then in
#                                         RESULTS/ocp_compare_<SET>.{txt,json}, no pictures
# Environment: SEED0 (1), SET (monte_carlo | adversarial | hard), BUILD (build), WORK (build/ocp_compare: every file of the run),
# IPOPT_MAX_TIME (30: Ipopt's max_cpu_time per solve, s), IPOPT_MAX_ITER (3000),
# RESULTS (bench/results), IMG (docs/img), SKIP_IPOPT=1 (no Ipopt solves),
# TRAJGEN (BUILD/trajgen: solve and refine), TRAJGEN_CHECK (TRAJGEN: check).
# Output: RESULTS/ocp_compare.{txt,json}, IMG/ocp_compare_*.svg.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root"
K=${1:-100}
SEED0=${SEED0:-1}
SET=${SET:-monte_carlo}
case "$SET" in
  monte_carlo) set_flag=(); suffix="" ;;
  adversarial|hard) set_flag=("--$SET"); suffix="_$SET" ;;
  *) echo "run.sh: SET=$SET: expected monte_carlo, adversarial or hard" >&2; exit 2 ;;
esac
BUILD=${BUILD:-build}
WORK=${WORK:-$BUILD/ocp_compare}
IPOPT_MAX_TIME=${IPOPT_MAX_TIME:-30}
IPOPT_MAX_ITER=${IPOPT_MAX_ITER:-3000}
RESULTS=${RESULTS:-bench/results}
IMG=${IMG:-docs/img}
GEO_SPEC=problems/ascent_n30.json
OCP_SPEC=problems/ocp_n30.json
trajgen=${TRAJGEN:-$BUILD/trajgen}
checker=${TRAJGEN_CHECK:-$trajgen}
peer=$BUILD/bench/trajgen_ocp_ipopt
scenarios_tool=$BUILD/bench/trajgen_scenarios

for tool in "$trajgen" "$checker" "$scenarios_tool"; do
  [ -x "$tool" ] || { echo "run.sh: $tool is missing: build with -DTRAJGEN_BUILD_BENCH=ON" >&2; exit 2; }
done
if [ ! -x "$peer" ]; then
  echo "run.sh: $peer is missing (Ipopt not found at configure time?): the Ipopt columns stay empty" >&2
  SKIP_IPOPT=1
fi
SKIP_IPOPT=${SKIP_IPOPT:-0}

mkdir -p "$WORK"
rm -rf "$WORK/scenarios" "$WORK/out" "$WORK/check" "$WORK/log"
mkdir -p "$WORK/out" "$WORK/check" "$WORK/log"
"$scenarios_tool" "$GEO_SPEC" --seed "$SEED0" --count "$K" "${set_flag[@]}" -o "$WORK/scenarios" || exit 2

# run NAME SEED COMMAND...: the command's stdout and stderr to the log, never fatal.
run() {
  local name=$1 seed=$2
  shift 2
  "$@" > "$WORK/log/${name}_$seed.txt" 2>&1
  echo "$?" > "$WORK/log/${name}_$seed.rc"
}
# check NAME SEED SPEC: trajgen check --json of out/NAME_SEED.json, if it exists.
check() {
  local name=$1 seed=$2 spec=$3 out="$WORK/out/$1_$2.json"
  [ -f "$out" ] || return 0
  "$checker" check "$spec" "$WORK/scenarios/seed_$seed.json" "$out" --json > "$WORK/check/${name}_$seed.json" \
    2> "$WORK/log/check_${name}_$seed.txt"
}

last=$((SEED0 + K - 1))
for seed in $(seq "$SEED0" "$last"); do
  scen="$WORK/scenarios/seed_$seed.json"
  geo="$WORK/out/a2_$seed.json"
  run a2 "$seed" "$trajgen" solve "$GEO_SPEC" "$scen" -o "$geo"
  check a2 "$seed" "$GEO_SPEC"
  if [ -f "$geo" ] && [ -x "$peer" ]; then
    run eq3 "$seed" "$peer" "$OCP_SPEC" "$scen" --eq3-of "$geo" -o "$WORK/out/eq3_$seed.json"
  fi
  run a1 "$seed" "$trajgen" solve "$OCP_SPEC" "$scen" -o "$WORK/out/a1_$seed.json"
  check a1 "$seed" "$OCP_SPEC"
  if [ -f "$geo" ]; then
    run a3 "$seed" "$trajgen" refine "$OCP_SPEC" "$scen" "$geo" -o "$WORK/out/a3_$seed.json"
    check a3 "$seed" "$OCP_SPEC"
  fi
  if [ "$SKIP_IPOPT" != 1 ]; then
    run ipopt_cold "$seed" "$peer" "$OCP_SPEC" "$scen" -o "$WORK/out/ipopt_cold_$seed.json" \
      --max-time "$IPOPT_MAX_TIME" --max-iter "$IPOPT_MAX_ITER"
    check ipopt_cold "$seed" "$OCP_SPEC"
    if [ -f "$geo" ]; then
      run ipopt_warm "$seed" "$peer" "$OCP_SPEC" "$scen" --warm "$geo" -o "$WORK/out/ipopt_warm_$seed.json" \
        --max-time "$IPOPT_MAX_TIME" --max-iter "$IPOPT_MAX_ITER"
      check ipopt_warm "$seed" "$OCP_SPEC"
    fi
  fi
  echo "seed $seed done" >&2
done

mkdir -p "$RESULTS" "$IMG"
settings="ipopt max_cpu_time ${IPOPT_MAX_TIME} s, max_iter ${IPOPT_MAX_ITER}"
[ "$SKIP_IPOPT" = 1 ] && settings="no Ipopt solves (SKIP_IPOPT=1)"
if [ -z "$suffix" ]; then
  python3 "$here/summarise.py" "$WORK" --seed "$SEED0" --count "$K" --settings "$settings" \
    --txt "$RESULTS/ocp_compare.txt" --json "$RESULTS/ocp_compare.json" --svg-dir "$IMG"
else
  python3 "$here/summarise.py" "$WORK" --seed "$SEED0" --count "$K" --settings "$settings" --set "$SET" \
    --txt "$RESULTS/ocp_compare$suffix.txt" --json "$RESULTS/ocp_compare$suffix.json"
fi
