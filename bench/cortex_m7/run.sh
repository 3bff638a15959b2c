#!/bin/sh
# Worst-case instruction counts of the emitted QP solver on an emulated
# Cortex-M7 (QEMU mps2-an500), exact, with a TCG plugin; prints a table
# (docs/benchmarks.md, "Worst-case instruction counts"). A benchmark, not a
# test: run by hand. See bench/cortex_m7/README.md.
#
#   bench/cortex_m7/run.sh [WORK_DIR]
#
# Environment: BUILD (default build/, must hold trajgen), SPEC (default
# problems/ascent_n30.json), GEN (default generated/ascent_n30: the emitted
# tg_qp.c measured; it must be the solver of SPEC), BATCH (instances per
# firmware image, default 24: ~54 KB of const data each, the board's 4 MiB
# code memory holds ~70), CC (host compiler for the plugin, default cc).
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
q=$root/bench/qp_wcet
m=$root/bench/cortex_m7
build=${BUILD:-$root/build}
spec=${SPEC:-$root/problems/ascent_n30.json}
gen=${GEN:-$root/generated/ascent_n30}
batch=${BATCH:-24}
cc=${CC:-cc}
work=${1:-$(mktemp -d /tmp/cortex_m7.XXXXXX)}
mkdir -p "$work"

# Tools (Debian packages; installed here only, never by scripts/setup.sh).
need=""
command -v qemu-system-arm > /dev/null || need="$need qemu-system-arm"
command -v arm-none-eabi-gcc > /dev/null || need="$need gcc-arm-none-eabi"
[ -e /usr/lib/arm-none-eabi/newlib/libc.a ] || need="$need libnewlib-arm-none-eabi"
if [ -n "$need" ]; then
  echo "run.sh: installing$need" >&2
  if [ "$(id -u)" = 0 ]; then apt-get install -y $need > "$work/apt.log" 2>&1 || { apt-get update > /dev/null && apt-get install -y $need > "$work/apt.log"; }
  else sudo apt-get install -y $need > "$work/apt.log"; fi
fi
[ -x "$build/trajgen" ] || { echo "run.sh: build trajgen first ($build/trajgen)" >&2; exit 1; }

[ -s "$work/instances.txt" ] || "$q/record_instances.sh" "$build/trajgen" "$spec" "$work"
"$q/instrument.sh" "$gen/tg_qp.c" "$work/tg_qp_instr.c"
$cc -shared -fPIC -O2 -o "$work/insn_count_plugin.so" "$m/insn_count_plugin.c"

arch="-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard"
cflags="$arch -O2 -std=c99 -g -ffunction-sections -fdata-sections"
inc="-I$gen -I$q"
ccm() { arm-none-eabi-gcc $cflags $inc "$@"; }
ccm -c -fstack-usage -o "$work/tg_qp_plain.o" "$gen/tg_qp.c"
ccm -c -o "$work/tg_qp_instr.o" "$work/tg_qp_instr.c"
ccm -c -o "$work/startup.o" "$m/startup.c"
ccm -c -o "$work/marks.o" "$q/bench_marks.c"
ccm -c -o "$work/driver.o" "$m/m7_driver.c"
ccm -c -DBENCH_STATIC_REG=1e-2 -o "$work/driver_stress.o" "$m/m7_driver.c"
link() { # ELF DRIVER SOLVER INSTANCES
  arm-none-eabi-gcc $arch -nostartfiles --specs=nano.specs --specs=nosys.specs -T "$m/m7.ld" \
    -Wl,--gc-sections -Wl,-Map="${1%.elf}.map" -o "$1" "$work/startup.o" "$2" "$work/marks.o" "$4" "$3"
}
addr() { # ELF SYMBOL...: the symbols' addresses, colon separated
  elf=$1; shift
  out=""
  for s in "$@"; do
    a=$(arm-none-eabi-nm "$elf" | awk -v s="$s" '$3 == s { print $1 }')
    [ -n "$a" ] || { echo "run.sh: no symbol $s in $elf (inlined?)" >&2; exit 1; }
    out="$out${out:+:}$a"
  done
  echo "$out"
}
instr_marks="bench_mark_begin bench_mark_scaled bench_mark_iter bench_mark_unscale bench_mark_end bench_call_ruiz_pass bench_call_factor_end factor ldl_solve kkt_multiply"
qemu() { # ELF MARK_NAMES TRACE RESULTS
  timeout 1200 qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$1" \
    -plugin "$work/insn_count_plugin.so,marks=$(addr "$1" $2),out=$3" > /dev/null 2> "$4"
  grep -q '^stack_used_bytes' "$4" || { echo "run.sh: $1 did not finish (see $4)" >&2; exit 1; }
}

total=$(wc -l < "$work/instances.txt")
: > "$work/m7_default.trace"; : > "$work/m7_default.results"; : > "$work/m7_plain.trace"; : > "$work/m7_plain.results"
first=0
while [ "$first" -lt "$total" ]; do
  python3 "$q/qp_instances.py" c "$work/inst_$first.c" "$first" "$batch" $(cat "$work/instances.txt")
  ccm -c -o "$work/inst_$first.o" "$work/inst_$first.c"
  link "$work/fw_instr_$first.elf" "$work/driver.o" "$work/tg_qp_instr.o" "$work/inst_$first.o"
  link "$work/fw_plain_$first.elf" "$work/driver.o" "$work/tg_qp_plain.o" "$work/inst_$first.o"
  qemu "$work/fw_instr_$first.elf" "$instr_marks" "$work/t_instr_$first" "$work/r_instr_$first"
  qemu "$work/fw_plain_$first.elf" "bench_mark_begin bench_mark_end" "$work/t_plain_$first" "$work/r_plain_$first"
  cat "$work/t_instr_$first" >> "$work/m7_default.trace"; cat "$work/r_instr_$first" >> "$work/m7_default.results"
  cat "$work/t_plain_$first" >> "$work/m7_plain.trace"; cat "$work/r_plain_$first" >> "$work/m7_plain.results"
  first=$((first + batch))
done
python3 "$q/qp_instances.py" c "$work/inst_stress.c" 0 10 $(cat "$work/instances.txt")
ccm -c -o "$work/inst_stress.o" "$work/inst_stress.c"
link "$work/fw_stress.elf" "$work/driver_stress.o" "$work/tg_qp_instr.o" "$work/inst_stress.o"
qemu "$work/fw_stress.elf" "$instr_marks" "$work/m7_stress.trace" "$work/m7_stress.results"

[ "$(grep '^result' "$work/m7_plain.results")" = "$(grep '^result' "$work/m7_default.results")" ] ||
  { echo "run.sh: the instrumented copy gave different results" >&2; exit 1; }
names=$(echo $instr_marks | tr ' ' ,)
for n in default stress; do
  python3 "$q/analyse.py" qemu "$work/m7_$n.trace" "$names" "$work/m7_$n.results" --json "$work/m7_$n.json" \
    --title "$n" > "$work/m7_$n.summary"
done
python3 "$q/analyse.py" qemu "$work/m7_plain.trace" bench_mark_begin,bench_mark_end "$work/m7_plain.results" \
  --json "$work/m7_plain.json" > /dev/null

. "$q/solver_bounds.sh"
echo "Cortex-M7: $(arm-none-eabi-gcc --version | head -1), $arch -O2; $(qemu-system-arm --version | head -1), mps2-an500; $(basename "$gen") ($work)"
cat "$work/m7_default.summary" "$work/m7_stress.summary"
python3 "$q/analyse.py" table "$work/m7_default.json" "$work/m7_stress.json" "$work/m7_plain.json" --bound "$bound" \
  --refine "$refine" --refine-bound "$refine_bound" --ruiz "$ruiz" --slack "$slack" --mhz 480 --json "$work/m7_table.json" \
  --title "Cortex-M7 (QEMU mps2-an500), exact instruction counts"

# Memory: the solver object alone (flash: .text + .rodata; RAM: its .data/.bss,
# none: the caller owns the workspace), the workspace and the data struct, and
# the stack measured by painting (the whole driver, so an upper bound).
echo
echo "### Memory (Cortex-M7 build of tg_qp.c)"
echo "| item | bytes |"
echo "|---|---|"
arm-none-eabi-size -A "$work/tg_qp_plain.o" | awk '
  $1 ~ /^\.text/ { t += $2 } $1 ~ /^\.rodata/ { r += $2 } $1 ~ /^\.data/ { d += $2 } $1 ~ /^\.bss/ { b += $2 }
  END { printf "| flash: .text of tg_qp.o | %d |\n| flash: .rodata of tg_qp.o (pattern and index tables) | %d |\n| RAM: .data + .bss of tg_qp.o | %d |\n", t, r, d + b }'
ws=$(sed -n 's/^workspace_bytes //p' "$work/r_plain_0"); ds=$(sed -n 's/^data_bytes //p' "$work/r_plain_0")
st=$(cat "$work"/r_plain_* "$work"/r_instr_* "$work/m7_stress.results" | sed -n 's/^stack_used_bytes //p' | sort -n | tail -1)
echo "| RAM: tg_qp_workspace (caller-owned, static here) | $ws |"
echo "| RAM: tg_qp_data (if the caller builds it in RAM; here read from flash) | $ds |"
echo "| RAM: stack, measured high-water mark of the whole firmware (painted) | $st |"
echo "| RAM total for one solve: workspace + data + stack | $((ws + ds + st)) |"
echo "firmware image with 24 instances (fw_plain_0.elf; .rodata holds the instances, .bss the workspace):"
arm-none-eabi-size -A "$work/fw_plain_0.elf" | awk '$1 ~ /^\.(vectors|text|rodata|data|bss|stack)$/ { printf "  %-9s %8d\n", $1, $2 }'
echo "tg_qp.o in the map file (fw_plain_0.map):"
python3 "$m/map_sizes.py" "$work/fw_plain_0.map" tg_qp_plain.o
echo "stack usage per function (gcc -fstack-usage, tg_qp.c):"
sed 's/^.*://' "$work/tg_qp_plain.su" | sort -k2 -n -r | head -8 | sed 's/^/  /'

echo
echo "### Executed instruction mix (the plain firmware runs: $total solves and the driver; top 15, and the divisions)"
awk '$1 == "mix" { c[$2] += $3; t += $3 } END { for (k in c) printf "%s %d %.2f\n", k, c[k], 100 * c[k] / t }' \
  "$work"/t_plain_* | sort -k2 -n -r > "$work/mix.txt"
head -15 "$work/mix.txt" | awk '{ printf "  %-12s %12d  %5.2f %%\n", $1, $2, $3 }'
grep -E '^(vdiv|vsqrt)' "$work/mix.txt" | awk -v n="$total" '{ printf "  %-12s %12d  %5.2f %%  (%.0f per solve)\n", $1, $2, $3, $2 / n }'
