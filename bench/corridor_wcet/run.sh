#!/bin/sh
# Unit costs of the corridor search for its worst-case bound
# (TG_RUNTIME_WCET_CORRIDOR_INSTR_HOST, generator/model/runtime_wcet.cpp):
# bench/corridor_wcet/measure.c runs tg_corridor_path with obstacles that
# pass the box screen at every point, every cell inside the bounds, so every
# edge of the grid evaluates every obstacle twice (midpoint, end); callgrind
# counts the search's instructions. The cost per edge comes from the run
# without obstacles, the cost per evaluated (point, obstacle) pair from the
# others. Host cc -O2 -ffp-contract=off, as `trajgen solve` builds the
# runtime. Prints a table; a benchmark, run by hand.
#
#   bench/corridor_wcet/run.sh [WORK_DIR]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$(mktemp -d /tmp/corridor_wcet.XXXXXX)}
command -v valgrind > /dev/null || { echo "corridor_wcet: valgrind is needed" >&2; exit 1; }
mkdir -p "$work"
r=$root/runtime
${CC:-cc} -O2 -std=c99 -ffp-contract=off -I"$r" -o "$work/measure" "$root/bench/corridor_wcet/measure.c" \
  "$r/tg_corridor.c" "$r/tg_math.c" "$r/tg_model.c" "$r/tg_common.c" "$r/tg_segment_clearance.c" -lm
echo "host: $(${CC:-cc} --version | head -1), -O2; $(valgrind --version)"
echo "| obstacles | exponent | moving | edges | pairs evaluated | instructions | per edge | per pair |"
echo "|---|---|---|---|---|---|---|---|"
per_edge=""
for args in "0 2 0" "20 2 0" "20 10 0" "20 10 1" "20 3.7 1" "40 10 1"; do
  # shellcheck disable=SC2086 # the arguments
  valgrind --tool=callgrind --callgrind-out-file="$work/cg" --toggle-collect=tg_corridor_path \
    "$work/measure" $args > "$work/out" 2> "$work/err"
  ir=$(awk '/^summary:/ { print $2 }' "$work/cg")
  set -- $args
  pairs=$(awk '{ print $3 }' "$work/out")
  if [ "$1" = 0 ]; then
    # measure.c counts edges through the obstacles' evaluations: one obstacle, run natively
    edges0=$("$work/measure" 1 2 0 | awk '{ print $2 }')
    per_edge=$(awk -v i="$ir" -v e="$edges0" 'BEGIN { printf "%.1f", i / e }')
    echo "| $1 | $2 | $3 | $edges0 | 0 | $ir | $per_edge | - |"
  else
    edges=$(awk '{ print $2 }' "$work/out")
    per_pair=$(awk -v i="$ir" -v e="$edges" -v p="$pairs" -v c="$per_edge" 'BEGIN { printf "%.1f", (i - c * e) / p }')
    echo "| $1 | $2 | $3 | $edges | $pairs | $ir | - | $per_pair |"
  fi
done
