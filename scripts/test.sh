#!/usr/bin/env bash
# The test command: set-up, build, then every test under ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
build_dir=${TRAJGEN_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
