#!/bin/sh
# Worst-case instruction counts of the emitted QP solver on the host, with
# callgrind (docs/benchmarks.md, "Worst-case instruction counts"). A
# benchmark, not a test: run by hand, prints a table.
#
#   bench/callgrind_qp.sh [WORK_DIR]
#
# Environment: BUILD (default build/, must hold trajgen), SPEC (default
# problems/ascent_n30.json), GEN (default generated/ascent_n30: the emitted
# tg_qp.c measured; it must be the solver of SPEC), CC (default cc).
# Steps: record the SCP subproblems of 19 scenarios (trajgen solve --dump-qp),
# compile the emitted tg_qp.c as is (plain) and a copy with marker calls
# (bench/qp_wcet/instrument.sh) at -O2, run both under callgrind with a dump
# before every marker, and a stress run (10 instances, static_reg 1e-2,
# refine_steps = TG_QP_REFINE_BOUND) in which iterative refinement runs to its
# bound, to price a factorisation, a solve and a refinement residual.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
q=$root/bench/qp_wcet
build=${BUILD:-$root/build}
spec=${SPEC:-$root/problems/ascent_n30.json}
gen=${GEN:-$root/generated/ascent_n30}
cc=${CC:-cc}
work=${1:-$(mktemp -d /tmp/callgrind_qp.XXXXXX)}
mkdir -p "$work"
command -v valgrind > /dev/null || { echo "callgrind_qp.sh: valgrind is needed (apt-get install valgrind)" >&2; exit 1; }
[ -x "$build/trajgen" ] || { echo "callgrind_qp.sh: build trajgen first ($build/trajgen)" >&2; exit 1; }
[ -s "$work/instances.txt" ] || "$q/record_instances.sh" "$build/trajgen" "$spec" "$work"
python3 "$q/qp_instances.py" bin "$work/all.bin" $(cat "$work/instances.txt")
python3 "$q/qp_instances.py" bin "$work/stress.bin" $(head -10 "$work/instances.txt")
"$q/instrument.sh" "$gen/tg_qp.c" "$work/tg_qp_instr.c"
for v in plain instr; do
  src=$gen/tg_qp.c
  [ $v = instr ] && src=$work/tg_qp_instr.c
  $cc -std=c99 -O2 -g -I"$gen" -I"$q" -o "$work/driver_$v" "$q/host_driver.c" "$q/bench_marks.c" "$src"
done
run() { # NAME DRIVER INSTANCES [STATIC_REG]
  name=$1; shift
  valgrind --tool=callgrind --callgrind-out-file="$work/$name.callgrind" --dump-before='bench_mark_*' \
    --combine-dumps=yes --dump-line=no "$@" > "$work/$name.results" 2> "$work/$name.valgrind"
  python3 "$q/analyse.py" callgrind "$work/$name.callgrind" "$work/$name.results" --json "$work/$name.json" \
    --title "$name" > "$work/$name.summary"
}
run plain "$work/driver_plain" "$work/all.bin"
run default "$work/driver_instr" "$work/all.bin"
run stress "$work/driver_instr" "$work/stress.bin" 1e-2
cmp -s "$work/plain.results" "$work/default.results" ||
  { echo "callgrind_qp.sh: the instrumented copy gave different results" >&2; exit 1; }
. "$q/solver_bounds.sh"
echo "host: $($cc --version | head -1), -O2; $(valgrind --version); $(basename "$gen") ($work)"
cat "$work/default.summary" "$work/stress.summary"
python3 "$q/analyse.py" table "$work/default.json" "$work/stress.json" "$work/plain.json" --bound "$bound" \
  --refine "$refine" --refine-bound "$refine_bound" --ruiz "$ruiz" --slack "$slack" --json "$work/table.json" --title "host x86-64, callgrind"
