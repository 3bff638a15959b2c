#!/usr/bin/env bash
# Fuzz smoke test (ctest "fuzz_smoke"): configures and builds tests/fuzz with
# clang + libFuzzer in a build folder of its own, then
#   1. replays every reproducer in tests/fuzz/findings/ (each must now pass),
#   2. runs each target briefly with a fixed seed from its seed corpus.
# Exit 0: no crash, no sanitizer report, no refuted "feasible" claim.
# Exit 77 (ctest SKIP): clang's libFuzzer is not installed.
#
# usage: tests/fuzz/run_smoke.sh [BUILD_DIR]     (default: build/fuzz)
# env:   TG_FUZZ_SMOKE_SCALE=K multiplies the run counts (default 1)
set -euo pipefail
src=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$src/../.." && pwd)
build=${1:-$root/build/fuzz}
scale=${TG_FUZZ_SMOKE_SCALE:-1}
jobs=$(nproc 2>/dev/null || echo 2)

cxx=${TG_FUZZ_CXX:-clang++}
cc=${TG_FUZZ_CC:-clang}
probe_dir=$(mktemp -d)
trap 'rm -rf "$probe_dir"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' >"$probe_dir/p.cpp"
if ! command -v "$cxx" >/dev/null 2>&1 ||
   ! "$cxx" -fsanitize=fuzzer,address,undefined "$probe_dir/p.cpp" -o "$probe_dir/p" >"$probe_dir/log" 2>&1; then
  echo "SKIP: $cxx cannot link -fsanitize=fuzzer,address,undefined (install clang and libclang-rt-14-dev;"
  echo "      scripts/setup.sh does). Compiler said:"
  sed 's/^/      /' "$probe_dir/log" 2>/dev/null | head -5 || true
  exit 77
fi

t0=$(date +%s)
cmake -S "$src" -B "$build" -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$jobs" >"$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
t1=$(date +%s)
echo "fuzz smoke: built in $((t1 - t0)) s"

work="$build/smoke"
rm -rf "$work"
mkdir -p "$work"
status=0

# 1. Known findings: each file must run clean now.
for f in "$src"/findings/*; do
  [ -f "$f" ] || continue
  case "$f" in *.md) continue ;; esac
  name=$(basename "$f")
  target=fuzz_${name%%-*}
  if [ ! -x "$build/$target" ]; then echo "findings/$name: no target $target"; status=1; continue; fi
  per=10; [ "$target" = fuzz_runtime ] && per=60  # readers: linear time expected
  if "$build/$target" -timeout="$per" -rss_limit_mb=4096 "$f" >"$work/replay-$name.log" 2>&1; then
    echo "findings/$name: passes"
  else
    echo "findings/$name: FAILS (still a bug); log:"
    grep -E "FUZZ FINDING|ERROR|runtime error|SUMMARY|ALARM" "$work/replay-$name.log" | head -5 | sed 's/^/    /'
    status=1
  fi
done

# 2. Short fixed-seed runs. -runs makes them deterministic; -max_total_time
# is only a cap for a slow machine.
run() {  # target runs cap_seconds timeout_per_input
  local t=$1 runs=$(( $2 * scale )) cap=$(( $3 * scale )) per=$4
  mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
  local s0=$(date +%s)
  if "$build/fuzz_$t" -seed=1 -runs="$runs" -max_total_time="$cap" -timeout="$per" -max_len=4096 \
       -print_final_stats=0 -artifact_prefix="$work/$t/artifacts/" \
       "$work/$t/corpus" "$src/corpus/$t" >"$work/$t.log" 2>&1; then
    echo "fuzz_$t: ok ($(grep -Eo 'Done [0-9]+ runs' "$work/$t.log" | tail -1), $(( $(date +%s) - s0 )) s)"
  else
    echo "fuzz_$t: FAILED ($(( $(date +%s) - s0 )) s); reproducer in $work/$t/artifacts/:"
    ls "$work/$t/artifacts/" | sed 's/^/    /'
    grep -E -A6 "FUZZ FINDING|ERROR: |runtime error" "$work/$t.log" | head -20 | cut -c1-400 | sed 's/^/    /'
    status=1
  fi
}
run spec 10000 7 10
run scenario 10000 7 10
run trajectory 10000 7 10
run qp_json 10000 7 10
run qps 10000 7 10
run runtime 600 20 30
echo "fuzz smoke: $( [ $status -eq 0 ] && echo passed || echo FAILED ) in $(( $(date +%s) - t0 )) s (logs in $work)"
exit $status
