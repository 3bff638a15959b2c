#!/usr/bin/env bash
# The main job: set-up and build, then solve the default problem
# (problems/ascent_n30.json) on the example scenario, verify the answer
# independently, and draw it.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
build_dir=${TRAJGEN_BUILD_DIR:-build}
spec=${1:-problems/ascent_n30.json}
scenario=${2:-problems/scenarios/example.json}
mkdir -p out
"$build_dir/trajgen" solve "$spec" "$scenario" -o out/trajectory.json --plot out/trajectory.svg
"$build_dir/trajgen" check "$spec" "$scenario" out/trajectory.json
if command -v rsvg-convert >/dev/null 2>&1; then
  rsvg-convert out/trajectory.svg -o out/trajectory.png && echo "picture: out/trajectory.png"
fi
echo "trajectory: out/trajectory.json   picture: out/trajectory.svg"
