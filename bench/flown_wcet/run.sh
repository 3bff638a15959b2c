#!/bin/sh
# Unit costs of the flown-path check for its worst-case bound
# (TG_RUNTIME_WCET_FLOWN_CHECK_INSTR_HOST, generator/model/runtime_wcet.cpp):
# bench/flown_wcet/measure.c flies a level path whose every segment takes
# TG_FLOWN_MAX_STEPS steps, with the screen off, so every (step, obstacle)
# pair is searched; callgrind counts tg_flown_path's instructions. The cost
# per step is taken from the run without obstacles, the cost per searched
# pair from the others. Host cc -O2 -ffp-contract=off, as the runtime is
# built for `trajgen solve`. Prints a table; a benchmark, run by hand.
#
#   bench/flown_wcet/run.sh [WORK_DIR]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$(mktemp -d /tmp/flown_wcet.XXXXXX)}
command -v valgrind > /dev/null || { echo "flown_wcet: valgrind is needed" >&2; exit 1; }
mkdir -p "$work"
r=$root/runtime
${CC:-cc} -O2 -std=c99 -ffp-contract=off -I"$r" -o "$work/measure" "$root/bench/flown_wcet/measure.c" \
  "$r/tg_flown_path.c" "$r/tg_recover.c" "$r/tg_math.c" "$r/tg_model.c" "$r/tg_common.c" "$r/tg_segment_clearance.c" -lm
echo "host: $(${CC:-cc} --version | head -1), -O2; $(valgrind --version)"
echo "| N | obstacles | exponent | moving | steps | pairs searched | instructions | per step | per pair |"
echo "|---|---|---|---|---|---|---|---|---|"
per_step=""
for args in "30 0 2 0" "30 20 2 0" "30 20 10 0" "30 20 10 1" "30 20 3.7 1" "5 20 10 1" "60 40 10 1"; do
  # shellcheck disable=SC2086 # the arguments
  valgrind --tool=callgrind --callgrind-out-file="$work/cg" --toggle-collect=tg_flown_path \
    "$work/measure" $args > "$work/out" 2> "$work/err"
  ir=$(awk '/^summary:/ { print $2 }' "$work/cg")
  set -- $args
  steps=$(awk '{ print $4 }' "$work/out")
  pairs=$(awk '{ print $6 }' "$work/out")
  if [ "$2" = 0 ]; then
    per_step=$(awk -v i="$ir" -v s="$steps" 'BEGIN { printf "%.1f", i / s }')
    echo "| $1 | $2 | $3 | $4 | $steps | $pairs | $ir | $per_step | - |"
  else
    per_pair=$(awk -v i="$ir" -v s="$steps" -v p="$pairs" -v c="$per_step" 'BEGIN { printf "%.1f", (i - c * s) / p }')
    echo "| $1 | $2 | $3 | $4 | $steps | $pairs | $ir | - | $per_pair |"
  fi
done
