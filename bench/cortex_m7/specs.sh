#!/bin/sh
# Per spec on Cortex-M7 (issue 10's benchmark): flash (.text + .rodata) of the
# solver's objects and RAM (.data + .bss: the static workspace and points), worst-case stack,
# time from spec to library (trajgen generate, then arm-none-eabi-gcc -O2 of
# the spec's runtime and generated sources, one after the other, one core),
# and instructions per solve (median and maximum over COUNT scenarios of
# bench/qp_wcet/make_scenarios.py, 1-6 obstacles, seed 12), each answer
# checked against the host build's bit for bit (scripts/m7_footprint.sh with
# SCENARIOS). A benchmark, run by hand; prints a Markdown table.
#
#   bench/cortex_m7/specs.sh [WORK_DIR]
#
# Environment: BUILD (default build/, must hold trajgen), SPECS (spec files,
# default problems/ascent_n{5,10,15,20,30}.json bench/specs/ascent_n60_c40.json),
# COUNT (default 30).
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$root/build}
work=${1:-$(mktemp -d /tmp/m7_specs.XXXXXX)}
count=${COUNT:-30}
specs=${SPECS:-"$root/problems/ascent_n5.json $root/problems/ascent_n10.json $root/problems/ascent_n15.json
  $root/problems/ascent_n20.json $root/problems/ascent_n30.json $root/bench/specs/ascent_n60_c40.json"}
[ -x "$build/trajgen" ] || { echo "specs.sh: build trajgen first ($build/trajgen)" >&2; exit 1; }
mkdir -p "$work/scenarios" "$work/gen"
python3 "$root/bench/qp_wcet/make_scenarios.py" "$work/scenarios" "$count" 12
scenarios=$(ls "$work/scenarios"/*.json | tr '\n' ' ')
now() { date +%s.%N; }

echo "| spec | N | flash (B) | RAM (B) | stack bound / painted (B) | spec → library (s): generate + compile | M7 instructions per solve, median / max ($count scenarios) | feasible | host bits |"
echo "|---|---|---|---|---|---|---|---|---|"
for spec in $specs; do
  name=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['name'])" "$spec")
  points=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['points'])" "$spec")
  t0=$(now)
  "$build/trajgen" generate "$spec" -o "$work/gen/$name" > /dev/null
  t1=$(now)
  mkdir -p "$work/compile/$name"
  for f in "$root/runtime"/*.c "$work/gen/$name"/*.c; do
    arm-none-eabi-gcc -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard -O2 -std=c99 -ffp-contract=off \
      -I"$work/gen/$name" -I"$root/runtime" -c -o "$work/compile/$name/$(basename "${f%.c}").o" "$f"
  done
  t2=$(now)
  GENERATED=$work/gen SCENARIOS=$scenarios M7_TIMEOUT=3600 \
    sh "$root/scripts/m7_footprint.sh" "$name" -O2 "$work/m7/$name" > "$work/$name.txt"
  # flash of the solver's objects (the driver, which holds the scenarios as
  # code, left out); RAM: the driver's static workspace and points
  flash=$(awk -F'|' '$2 ~ /\.o / && $2 !~ /solve_driver/ { gsub(/ /, "", $3); s += $3 } END { print s }' "$work/$name.txt")
  ram=$(awk -F'|' '$2 ~ /solve_driver\.o/ { gsub(/ /, "", $4); print $4 }' "$work/$name.txt")
  bound=$(sed -n "s/^worst-case stack of ${name}_solve_with: \([0-9]*\) bytes.*/\1/p" "$work/$name.txt")
  painted=$(sed -n 's/^stack measured by painting.*: \([0-9]*\) bytes/\1/p' "$work/$name.txt")
  med=$(sed -n 's/^median \([0-9]*\), max \([0-9]*\)$/\1/p' "$work/$name.txt")
  max=$(sed -n 's/^median \([0-9]*\), max \([0-9]*\)$/\2/p' "$work/$name.txt")
  feasible=$(sed -n 's/^[0-9]* solves (SCENARIOS), \([0-9]*\) feasible.*/\1/p' "$work/$name.txt")
  bits=$(sed -n 's/^host text: \([A-Za-z]*\).*/\1/p' "$work/$name.txt")
  awk -v n="$name" -v p="$points" -v f="$flash" -v r="$ram" -v b="$bound" -v pa="$painted" -v t0="$t0" -v t1="$t1" \
    -v t2="$t2" -v me="$med" -v mx="$max" -v fe="$feasible" -v c="$count" -v bi="$bits" 'BEGIN {
      printf "| %s | %s | %s | %s | %s / %s | %.2f + %.2f | %.1f M / %.1f M | %s/%s | %s |\n",
        n, p, f, r, b, pa, t1 - t0, t2 - t1, me / 1e6, mx / 1e6, fe, c, bi }'
done
