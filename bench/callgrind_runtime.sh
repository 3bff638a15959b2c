#!/bin/sh
# Instructions of the runtime outside the QP solver (docs/benchmarks.md,
# "Worst-case instruction counts", runtime part), on the host with callgrind:
# a benchmark, run by hand, prints a table.
#
#   bench/callgrind_runtime.sh [WORK_DIR]
#
# Environment: BUILD (default build/, must hold trajgen), SPEC (default
# problems/ascent_n30.json), FULL (scenarios with the spec's whole obstacle
# capacity, default 4), RANDOM (1-6 obstacles, default 4).
# Each scenario (problems/scenarios/*.json, RANDOM of make_scenarios.py, FULL
# with obstacle_capacity obstacles) is solved once by `trajgen solve` under
# callgrind, collecting inside <name>_solve_with only, with a dump after
# every <name>_qp_solve (callgrind honours one --dump-* option); each part
# minus its QP call's inclusive cost is the runtime's own work
# before that QP: the start of a solve (input checks, start shapes ranked,
# first QP assembled), then between two QP solves (a pass: trial point
# evaluated, ratio test, final check, restart, next QP assembled; or the
# second-order correction's re-assembly between its two QPs); the last part
# is the finish (best point, recovery, evaluation).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
spec=${SPEC:-$root/problems/ascent_n30.json}
full=${FULL:-4}
random=${RANDOM:-4}
work=${1:-$(mktemp -d /tmp/callgrind_runtime.XXXXXX)}
command -v valgrind > /dev/null || { echo "callgrind_runtime.sh: valgrind is needed" >&2; exit 1; }
[ -x "$build/trajgen" ] || { echo "callgrind_runtime.sh: build trajgen first ($build/trajgen)" >&2; exit 1; }
mkdir -p "$work/scenarios" "$work/out"
# the spec's C names (tg_names.h): <name>_solve_with, <name>_qp_solve
name_prefix=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['name'])" "$spec")
capacity=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['obstacle_capacity'])" "$spec")
cp "$root"/problems/scenarios/*.json "$work/scenarios/"
[ "$random" -gt 0 ] && python3 "$root/bench/qp_wcet/make_scenarios.py" "$work/scenarios" "$random" 12
[ "$full" -gt 0 ] && python3 "$root/bench/qp_wcet/make_scenarios.py" "$work/scenarios" "$full" 7 "$capacity"
"$build/trajgen" solve "$spec" "$work/scenarios/example.json" > /dev/null 2>&1 || true  # runtime compiled, cached
for f in "$work"/scenarios/*.json; do
  name=$(basename "$f" .json)
  [ -s "$work/out/$name.callgrind" ] && continue  # measured already (same WORK_DIR)
  valgrind --tool=callgrind --callgrind-out-file="$work/out/$name.callgrind" --toggle-collect="${name_prefix}_solve_with" \
    --dump-after="${name_prefix}_qp_solve" --combine-dumps=yes --dump-line=no \
    "$build/trajgen" solve "$spec" "$f" -o "$work/out/$name.traj.json" > /dev/null 2> "$work/out/$name.valgrind" || true
done
echo "host: $(${CC:-cc} --version | head -1), runtime at ${TRAJGEN_CFLAGS:--O2}; $(valgrind --version); $(basename "$spec" .json) ($work)"
python3 - "$work" "$spec" <<'PY'
import glob, json, os, re, sys
work, spec = sys.argv[1], sys.argv[2]
rows = []
for path in sorted(glob.glob(f"{work}/out/*.callgrind")):
    name = os.path.basename(path)[:-len(".callgrind")]
    # one part per dump (after every tg_qp_solve, and at the exit): its
    # instructions and the inclusive cost of the tg_qp_solve call in it
    names, parts, callee, pending = {}, [], None, False
    for line in open(path):
        if line.startswith("desc: Trigger:"):
            parts.append({"ir": 0, "qp": 0})
        elif line.startswith("summary:"):
            parts[-1]["ir"] = int(line.split()[1])
        elif line.startswith("fn=") or line.startswith("cfn="):
            m = re.match(r"c?fn=\((\d+)\)(?: (.*))?", line.strip())
            if m.group(2):
                names[m.group(1)] = m.group(2)
            if line.startswith("cfn="):
                callee = names.get(m.group(1), "?")
        elif line.startswith("calls="):
            pending = callee.endswith("_qp_solve")  # <spec>_qp_solve (tg_names.h)
        elif pending:
            parts[-1]["qp"] += int(line.split()[-1])
            pending = False
    qp = [p["qp"] for p in parts[:-1]]
    runtime = [p["ir"] - p["qp"] for p in parts[:-1]]  # before each QP: the start, then a pass each
    start, between, finish = runtime[0], runtime[1:], parts[-1]["ir"]
    traj = json.load(open(f"{work}/out/{name}.traj.json"))
    scen = json.load(open(f"{work}/scenarios/{name}.json"))
    rows.append({"scenario": name, "obstacles": len(scen.get("obstacles", [])), "status": traj["status"],
                 "qp_solves": len(qp), "start": start, "between_max": max(between, default=0),
                 "between_median": sorted(between)[len(between) // 2] if between else 0,
                 "finish": finish, "runtime_total": start + sum(between) + finish, "qp_total": sum(qp)})
print("| scenario | obstacles | status | QP solves | start | between two QPs, median / max | finish | runtime outside the QPs | QP solver |")
print("|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['scenario']} | {r['obstacles']} | {r['status']} | {r['qp_solves']} | {r['start']:,} | "
          f"{r['between_median']:,} / {r['between_max']:,} | {r['finish']:,} | {r['runtime_total']:,} | {r['qp_total']:,} |")
summary = {"spec": os.path.basename(spec)[:-5], "start_max": max(r["start"] for r in rows),
           "between_max": max(r["between_max"] for r in rows), "finish_max": max(r["finish"] for r in rows),
           "scenarios": rows}
ok = all(r["runtime_total"] <= summary["start_max"] + summary["finish_max"] + max(r["qp_solves"] - 1, 0) * summary["between_max"]
         for r in rows)
print(f"max: start {summary['start_max']:,}, between two QPs {summary['between_max']:,}, finish {summary['finish_max']:,}; "
      f"start + finish + (QPs - 1) x between >= every solve's runtime part: {'yes' if ok else 'NO'}")
json.dump(summary, open(f"{work}/runtime.json", "w"), indent=1)
PY
