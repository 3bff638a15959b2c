#!/usr/bin/env bash
# Installs what the build needs (Debian packages), configures and builds.
# Shared by run.sh and test.sh; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
pkgs="build-essential cmake pkg-config clang libclang-rt-14-dev cppcheck libeigen3-dev libfmt-dev nlohmann-json3-dev catch2 coinor-libipopt-dev libbenchmark-dev librsvg2-bin"
# The Cortex-M7 test (tests/m7/m7_solve.sh): cross compiler, newlib, QEMU.
# Without their Recommends (QEMU's pull in a GUI stack: 613 MB instead of
# 119 MB to download on a fresh Debian 12; 46 packages, ~12 s to unpack).
m7_pkgs="gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm"
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
m7_missing=""
for p in $m7_pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || m7_missing="$m7_missing $p"
done
if [ -n "$missing$m7_missing" ]; then
  echo "setup: installing$missing$m7_missing"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  [ -z "$missing" ] || DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing >/dev/null
  # Optional: where they cannot be installed the M7 test skips (exit 77).
  [ -z "$m7_missing" ] ||
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $m7_missing >/dev/null ||
    echo "setup: the Cortex-M7 tools could not be installed; tests/m7 will be skipped"
fi
build_dir=${TRAJGEN_BUILD_DIR:-build}
# Benchmarks (Ipopt peer, Google Benchmark) are built too, so that their
# tests run with the others.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DTRAJGEN_BUILD_BENCH=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
