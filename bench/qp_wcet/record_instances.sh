#!/bin/sh
# record_instances.sh TRAJGEN SPEC OUT_DIR [RANDOM_COUNT]: the SCP subproblems
# (QP instances) of `trajgen solve SPEC SCENARIO --dump-qp` for the three
# scenarios of problems/scenarios/ and RANDOM_COUNT (default 16) seeded random
# ones (make_scenarios.py), into OUT_DIR/qp/SCENARIO/qp_NNN.json; their paths,
# sorted, into OUT_DIR/instances.txt. A scenario the solver does not answer
# feasible still contributes the QPs it solved.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
trajgen=$1 spec=$2 out=$3 count=${4:-16}
mkdir -p "$out/scenarios" "$out/qp"
python3 "$here/make_scenarios.py" "$out/scenarios" "$count"
cp "$root"/problems/scenarios/*.json "$out/scenarios/"
for f in "$out"/scenarios/*.json; do
  name=$(basename "$f" .json)
  rm -rf "$out/qp/$name"
  "$trajgen" solve "$spec" "$f" --dump-qp "$out/qp/$name" > /dev/null || true
done
ls "$out"/qp/*/qp_*.json | sort > "$out/instances.txt"
echo "recorded $(wc -l < "$out/instances.txt") QP instances from $(ls "$out/scenarios" | wc -l) scenarios" >&2
