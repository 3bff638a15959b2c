#!/bin/sh
# One trajectory solve on Cortex-M7 against the host (issue 10, item 3):
# tests/m7/solve_driver.c with the runtime and the emitted solver of each spec
# in SPECS, built for the host (cc -O2) and for bare metal (arm-none-eabi-gcc
# -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard, newlib-nano, at -Os and -O2,
# bench/cortex_m7/startup.c and m7.ld), run under qemu-system-arm -M mps2-an500
# with semihosting; tests/m7/compare.c: the same text, so the same status,
# iteration counts and bits of every number (the runtime's elementary
# functions are its own, runtime/tg_math.h; glibc's and newlib's differ).
# Exit 77 (skip) without the tools.
#
#   tests/m7/m7_solve.sh [WORK_DIR]
# Environment: SPECS (default "ascent_n10 ascent_n30"), CC (host, default cc),
# M7_OPTS (default "-Os -O2"), M7_EXTRA (more M7 flags),
# M7_CORRUPT=1 changes one number of the M7 text by ~2 % (the test must then
# fail; for checking the test itself), M7_FLASH_BUDGET (default
# "ascent_n30:131072": SPEC:BYTES pairs) the flash the whole image of SPEC
# (vectors, code, constants and the .data initialisers, newlib and start-up
# included) may take at every OPT: issue 10's 128 KiB for ascent_n30.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$(mktemp -d /tmp/m7_solve.XXXXXX)}
specs=${SPECS:-ascent_n10 ascent_n30}
cc=${CC:-cc}
mkdir -p "$work"

missing=""
command -v arm-none-eabi-gcc > /dev/null 2>&1 || missing="$missing arm-none-eabi-gcc (gcc-arm-none-eabi)"
[ -e /usr/lib/arm-none-eabi/newlib/libc.a ] || missing="$missing newlib (libnewlib-arm-none-eabi)"
command -v qemu-system-arm > /dev/null 2>&1 || missing="$missing qemu-system-arm"
command -v "$cc" > /dev/null 2>&1 || missing="$missing $cc"
if [ -n "$missing" ]; then
  echo "m7_solve: skipped, missing:$missing" >&2
  exit 77
fi

# -ffp-contract=off: what -std=c99 implies for GCC, stated (runtime/tg_math.h)
warn="-std=c99 -ffp-contract=off -Wall -Wextra -Wpedantic -Werror"
runtime="tg_scp tg_common tg_math tg_model tg_recover tg_segment_clearance tg_flown_path tg_corridor"
arch="-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard"
m=$root/bench/cortex_m7
$cc -O2 $warn -o "$work/compare" "$root/tests/m7/compare.c" -lm

# build TOOLCHAIN_CC FLAGS OUT_DIR SPEC: compiles driver, runtime and solver objects
build() {
  tcc=$1 flags=$2 out=$3 spec=$4
  gen=$root/generated/$spec
  upper=$(echo "$spec" | tr a-z A-Z)
  mkdir -p "$out"
  inc="-I$gen -I$root/runtime -I$root/generated"
  for f in $runtime; do $tcc $flags $warn $inc -c -o "$out/$f.o" "$root/runtime/$f.c"; done
  for f in tg_qp tg_layout; do $tcc $flags $warn $inc -c -o "$out/$f.o" "$gen/$f.c"; done
  $tcc $flags $warn $inc "-DTG_SPEC_HEADER=\"$spec/trajgen_solver.h\"" -DTG_SPEC="$spec" \
    -DTG_SPEC_UPPER="$upper" -c -o "$out/solve_driver.o" "$root/tests/m7/solve_driver.c"
}

status=0
for spec in $specs; do
  [ -e "$root/generated/$spec/trajgen_solver.h" ] || { echo "m7_solve: no generated/$spec" >&2; exit 1; }
  h=$work/$spec/host
  build "$cc" -O2 "$h" "$spec"
  $cc -o "$h/solve" "$h"/*.o -lm
  set +e; "$h/solve" > "$h/out.txt"; rc=$?; set -e
  [ "$rc" -le 1 ] || { echo "m7_solve: $spec host run failed ($rc)" >&2; exit 1; }
  for opt in ${M7_OPTS:--Os -O2}; do
    d=$work/$spec/m7$opt
    build arm-none-eabi-gcc "$arch $opt ${M7_EXTRA:-} -ffunction-sections -fdata-sections" "$d" "$spec"
    # the vector table stores function addresses as data: not ISO C, so no -Wpedantic
    arm-none-eabi-gcc $arch -Os -std=gnu99 -Wall -Wextra -Werror -c -o "$d/startup.o" "$m/startup.c"
    arm-none-eabi-gcc $arch -nostartfiles --specs=nano.specs --specs=nosys.specs -T "$m/m7.ld" \
      -Wl,--gc-sections -Wl,-Map="$d/solve.map" -o "$d/solve.elf" "$d"/*.o -lm
    budget=$(echo "${M7_FLASH_BUDGET-ascent_n30:131072}" | tr ' ' '\n' | awk -F: -v s="$spec" '$1 == s { print $2 }')
    if [ -n "$budget" ]; then
      flash=$(arm-none-eabi-size -A "$d/solve.elf" | awk '$1 == ".vectors" || $1 == ".text" || $1 == ".rodata" || $1 == ".data" { f += $2 } END { print f }')
      if [ "$flash" -gt "$budget" ]; then
        echo "m7_solve: $spec $opt: the image needs $flash B of flash, over the budget of $budget B" >&2
        status=1
      else
        echo "m7_solve: $spec $opt: flash $flash B (budget $budget B)"
      fi
    fi
    # -serial none -monitor none: semihosting output (QEMU writes it to stderr) is the only text
    set +e
    timeout 120 qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial none \
      -semihosting-config enable=on,target=native -kernel "$d/solve.elf" > "$d/qemu.out" 2> "$d/out.txt"
    rc=$?
    set -e
    [ "$rc" -eq 0 ] || { echo "m7_solve: $spec $opt: QEMU exit $rc (timeout 124; see $d/out.txt)" >&2; exit 1; }
    if [ "${M7_CORRUPT:-0}" = 1 ]; then # P_1's x off by ~2^-8 relative: a mantissa digit changed
      awk '$1 == "point" && $2 == "1" && !done { d = substr($4, 5, 1); $4 = substr($4, 1, 4) (d == "0" ? "8" : "0") substr($4, 6); done = 1 } 1' \
        "$d/out.txt" > "$d/out.tmp" && mv "$d/out.tmp" "$d/out.txt"
    fi
    if "$work/compare" "$h/out.txt" "$d/out.txt" > "$d/compare.txt"; then
      echo "m7_solve: $spec $opt: $(head -1 "$h/out.txt"), $(cat "$d/compare.txt")"
    else
      echo "m7_solve: $spec $opt: the M7 answer differs from the host's ($h/out.txt, $d/out.txt)" >&2
      status=1
    fi
  done
done
exit $status
