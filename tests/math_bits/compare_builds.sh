#!/bin/sh
# Same input, same bits (runtime/tg_math.h): tests/math_bits/print_bits.c
# with runtime/tg_math.c built by gcc at -O0 and -O2, by gcc for a CPU with
# fused multiply-add (-march=haswell, with the -ffp-contract=off that
# trajgen_add_solver sets) and by clang -O2 -march=haswell (the file's
# FP_CONTRACT pragma) must print the same text. Builds whose compiler or CPU
# is missing are left out (exit 77 when fewer than two remain).
#   tests/math_bits/compare_builds.sh WORK_DIR
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$(mktemp -d /tmp/math_bits.XXXXXX)}
mkdir -p "$work"
warn="-std=c99 -Wall -Wextra -Wpedantic -Werror -I$root/runtime"
fma=0
grep -qw fma /proc/cpuinfo 2>/dev/null && fma=1
n=0
# The driver (its arguments) always without contraction; tg_math.c with the
# flags under test.
build() { # NAME COMPILER FLAGS...
  name=$1 cc=$2
  shift 2
  command -v "$cc" > /dev/null 2>&1 || { echo "math_bits: no $cc, $name left out"; return 0; }
  # shellcheck disable=SC2086 # flag lists
  $cc $warn "$@" -c -o "$work/$name.o" "$root/runtime/tg_math.c"
  # shellcheck disable=SC2086
  $cc $warn -O2 -ffp-contract=off -o "$work/$name" "$root/tests/math_bits/print_bits.c" "$work/$name.o"
  "$work/$name" > "$work/$name.txt"
  n=$((n + 1))
}
build gcc_O0 gcc -O0 -ffp-contract=off
build gcc_O2 gcc -O2 -ffp-contract=off
if [ $fma = 1 ]; then
  build gcc_O2_fma gcc -O2 -march=haswell -ffp-contract=off
  build clang_O2_fma clang -O2 -march=haswell
else
  echo "math_bits: this CPU has no FMA, the -march=haswell builds left out"
fi
[ $n -ge 2 ] || { echo "math_bits: fewer than two builds, skipped"; exit 77; }
status=0
for f in "$work"/*.txt; do
  if ! cmp -s "$work/gcc_O2.txt" "$f"; then
    echo "math_bits: $(basename "$f" .txt) differs from gcc_O2:"
    cmp "$work/gcc_O2.txt" "$f" | head -1
    status=1
  fi
done
[ $status = 0 ] && echo "math_bits: $n builds, $(wc -l < "$work/gcc_O2.txt") lines of 6 results, the same bits"
# the check can fail: with contraction allowed the FMA build must differ
if [ $fma = 1 ]; then
  # shellcheck disable=SC2086
  gcc $warn -O2 -march=haswell -ffp-contract=fast -c -o "$work/gcc_fused.o" "$root/runtime/tg_math.c"
  # shellcheck disable=SC2086
  gcc $warn -O2 -ffp-contract=off -o "$work/gcc_fused" "$root/tests/math_bits/print_bits.c" "$work/gcc_fused.o"
  "$work/gcc_fused" > "$work/gcc_fused.out"
  if cmp -s "$work/gcc_O2.txt" "$work/gcc_fused.out"; then
    echo "math_bits: note: contraction changed no bit here (the comparison could not have failed on FMA)"
  else
    echo "math_bits: with -ffp-contract=fast the FMA build differs, as it should"
  fi
fi
exit $status
