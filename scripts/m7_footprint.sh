#!/bin/sh
# Flash, RAM and worst-case stack per object, and instructions per solve, of
# one spec's trajectory solver on Cortex-M7 (issue 10, item 3): builds
# tests/m7/solve_driver.c with the runtime and generated/SPEC
# (arm-none-eabi-gcc -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard,
# OPT, -fstack-usage, newlib-nano, bench/cortex_m7/m7.ld), prints the table of
# scripts/m7_callgraph.py (sizes kept after --gc-sections, from the map file;
# stack by a static call-graph walk over the .su files) and runs one solve of
# the example scenario under qemu-system-arm -M mps2-an500 with the TCG
# plugin bench/cortex_m7/insn_count_plugin.c (exact guest instruction count
# between m7_mark_begin and m7_mark_end, i.e. the <spec>_solve_with call).
#
#   scripts/m7_footprint.sh [SPEC] [OPT] [WORK_DIR]     (default ascent_n10 -O2)
#
# Environment: GENERATED (folder holding SPEC/, default generated/: e.g. a
# `trajgen generate` output of a spec that is not committed); SCENARIOS
# (scenario files, formats.md) solves those one after the other instead of
# the example (bench/cortex_m7/scenarios_to_c.py), prints the instructions
# of every solve with their median and maximum, and checks that the host
# build of the same driver prints the same text (status, iterations, bits);
# M7_TIMEOUT (seconds of QEMU, default 300).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
spec=${1:-ascent_n10}
opt=${2:--O2}
work=${3:-$(mktemp -d /tmp/m7_footprint.XXXXXX)}
generated=${GENERATED:-$root/generated}
gen=$generated/$spec
m=$root/bench/cortex_m7
for t in arm-none-eabi-gcc qemu-system-arm python3 cc; do
  command -v $t > /dev/null 2>&1 || { echo "m7_footprint: needs $t" >&2; exit 1; }
done
[ -e "$gen/trajgen_solver.h" ] || { echo "m7_footprint: no $gen" >&2; exit 1; }
mkdir -p "$work"
arch="-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard"
inc="-I$gen -I$root/runtime -I$generated"
flags="$arch $opt -std=c99 -ffp-contract=off -ffunction-sections -fdata-sections -fstack-usage $inc"
scenarios_def=""
if [ -n "${SCENARIOS:-}" ]; then
  # shellcheck disable=SC2086 # a list of files
  python3 "$m/scenarios_to_c.py" "$work/scenarios.h" $SCENARIOS
  scenarios_def="-DTG_SCENARIOS_HEADER=\"$work/scenarios.h\""
fi
upper=$(echo "$spec" | tr a-z A-Z)
objs=""
sources="$root/runtime/tg_scp.c $gen/tg_qp.c $gen/tg_layout.c $root/runtime/tg_model.c $root/runtime/tg_recover.c
  $root/runtime/tg_segment_clearance.c $root/runtime/tg_flown_path.c $root/runtime/tg_corridor.c $root/runtime/tg_common.c
  $root/runtime/tg_math.c"
for f in $sources; do
  o=$work/$(basename "${f%.c}").o
  arm-none-eabi-gcc $flags -c -o "$o" "$f"
  objs="$objs $o"
done
driver_defs="-DTG_SPEC_HEADER=\"$spec/trajgen_solver.h\" -DTG_SPEC=$spec -DTG_SPEC_UPPER=$upper $scenarios_def"
# shellcheck disable=SC2086 # flags
arm-none-eabi-gcc $flags -DM7_MEASURE_STACK $driver_defs -c -o "$work/solve_driver.o" "$root/tests/m7/solve_driver.c"
arm-none-eabi-gcc $arch -Os -std=gnu99 -fstack-usage -c -o "$work/startup.o" "$m/startup.c"
arm-none-eabi-gcc $arch -nostartfiles --specs=nano.specs --specs=nosys.specs -T "$m/m7.ld" -Wl,--gc-sections \
  -Wl,-Map="$work/solve.map" -o "$work/solve.elf" $objs "$work/solve_driver.o" "$work/startup.o" -lm

echo "Cortex-M7, $spec: $(arm-none-eabi-gcc --version | head -1), $arch $opt, newlib-nano; $(qemu-system-arm --version | head -1)"
echo
python3 "$root/scripts/m7_callgraph.py" "$work/solve.elf" "$work/solve.map" "${spec}_solve_with" $objs "$work/solve_driver.o"
arm-none-eabi-size -A "$work/solve.elf" | awk '$1 ~ /^\.(vectors|text|rodata|data|bss|stack)$/ { s = s sprintf(" %s %d,", $1, $2) }
  END { sub(/,$/, "", s); print "whole image (newlib and start-up included; .stack is m7.ld'"'"'s 64 KiB):" s }'

cc -shared -fPIC -O2 -o "$work/insn_count_plugin.so" "$m/insn_count_plugin.c"
marks=""
for s in m7_mark_begin m7_mark_end; do
  a=$(arm-none-eabi-nm "$work/solve.elf" | awk -v s="$s" '$3 == s { print $1 }')
  marks="$marks${marks:+:}$a"
done
timeout "${M7_TIMEOUT:-300}" qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native -kernel "$work/solve.elf" \
  -plugin "$work/insn_count_plugin.so,marks=$marks,out=$work/insn.txt" > /dev/null 2> "$work/out.txt"
if [ -z "${SCENARIOS:-}" ]; then
  begin=$(awk '$1 == "mark" && $2 == 0 { print $3; exit }' "$work/insn.txt")
  end=$(awk '$1 == "mark" && $2 == 1 { print $3; exit }' "$work/insn.txt")
  echo "one solve of problems/scenarios/example.json: $(head -1 "$work/out.txt"), $(sed -n 2p "$work/out.txt"), $(sed -n 3p "$work/out.txt")"
  echo "stack measured by painting (the solve call, driver frame excluded): $(sed -n 's/^stack_used //p' "$work/out.txt") bytes"
  echo "instructions per solve (QEMU TCG plugin, exact): $((end - begin)); whole run $(awk '$1 == "total" { print $2 }' "$work/insn.txt")"
  exit 0
fi
# Every solve's count (mark 0 then mark 1 per scenario), with its status.
awk '$1 == "mark" && $2 == 0 { b = $3 } $1 == "mark" && $2 == 1 { print $3 - b }' "$work/insn.txt" > "$work/per_solve.txt"
grep '^status ' "$work/out.txt" | awk '{ print $2 }' > "$work/statuses.txt"
n=$(wc -l < "$work/per_solve.txt")
feasible=$(grep -c '^feasible$' "$work/statuses.txt" || true)
echo "$n solves (SCENARIOS), $feasible feasible; instructions per solve (QEMU TCG plugin, exact):"
paste "$work/statuses.txt" "$work/per_solve.txt" | awk '{ printf "  %s %s\n", $1, $2 }'
sort -n "$work/per_solve.txt" | awk '{ v[NR] = $1 } END {
  m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
  printf "median %d, max %d\n", m, v[NR] }'
echo "stack measured by painting (all solves, driver frame excluded): $(sed -n 's/^stack_used //p' "$work/out.txt") bytes"
# The same driver on the host: the same text, bit for bit.
host=$work/host
mkdir -p "$host"
hobjs=""
for f in $sources; do
  o=$host/$(basename "${f%.c}").o
  cc -O2 -std=c99 -ffp-contract=off $inc -c -o "$o" "$f"
  hobjs="$hobjs $o"
done
# shellcheck disable=SC2086 # flags
cc -O2 -std=c99 -ffp-contract=off $inc $driver_defs -o "$host/solve" "$root/tests/m7/solve_driver.c" $hobjs -lm
"$host/solve" > "$host/out.txt" || true
grep -v '^stack_used ' "$work/out.txt" > "$work/out_text.txt"
if cmp -s "$host/out.txt" "$work/out_text.txt"; then
  echo "host text: same, bit for bit ($(grep -c '^point ' "$host/out.txt") points)"
else
  echo "host text: DIFFERENT ($host/out.txt vs $work/out_text.txt)"
  exit 1
fi
