#!/bin/sh
# ctest qp_wcet_callgrind: measures the emitted QP solver of ascent_n5 under
# callgrind (bench/callgrind_qp.sh: the SCP subproblems of 19 scenarios, a
# stress run with refinement to its bound) and checks that the host numbers
# tg_qp.h states (TG_QP_WCET_*_INSTR_HOST) bound the measured worst case per
# IPM iteration and per call, and every measured solve. Skipped (77) without
# valgrind (CI installs only scripts/setup.sh's packages) or a C compiler.
#   qp_wcet_callgrind.sh BUILD_DIR
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$1
command -v valgrind > /dev/null || { echo "qp_wcet_callgrind: no valgrind: skipped"; exit 77; }
command -v "${CC:-cc}" > /dev/null || { echo "qp_wcet_callgrind: no C compiler: skipped"; exit 77; }
work=$build/qp_wcet_callgrind
rm -rf "$work"
mkdir -p "$work"
gen=$root/generated/ascent_n5
BUILD=$build SPEC=$root/problems/ascent_n5.json GEN=$gen "$root/bench/callgrind_qp.sh" "$work" > "$work/out.txt"
python3 - "$gen/tg_qp.h" "$work/table.json" <<'PY'
import json, re, sys
macros = dict((m.group(1), int(m.group(2))) for m in
              re.finditer(r"#define TG_QP_WCET_([A-Z_]+)_INSTR_HOST ([0-9]+)", open(sys.argv[1]).read()))
t = json.load(open(sys.argv[2]))
it, ov, step = macros["ITERATION"], macros["OVERHEAD"], macros["REFINE_STEP"]
rb = t["refine_bound"] - t["refine_default"]
checks = [
    ("iteration >= measured worst case", it, t["pass_worst_default"]),
    ("overhead >= measured worst case", ov, t["overhead_worst_default"]),
    ("iteration >= measured max", it, t["pass_max_measured"]),
    ("overhead >= measured max", ov, t["overhead_max_measured"]),
    ("refine bound: iteration", it + rb * step, t["pass_worst_bound"]),
    ("refine bound: overhead", ov + rb * step, t["overhead_worst_bound"]),
    ("every solve <= overhead + k iteration (worst solve)", 1.0,
     max(tot / (ov + k * it) for tot, k in t["solves_measured"])),
]
bad = 0
for name, bound, measured in checks:
    ok = bound >= measured
    bad |= not ok
    print(f"{'ok ' if ok else 'FAIL'} {name}: {bound:,.3f} vs measured {measured:,.3f}")
sys.exit(1 if bad else 0)
PY
