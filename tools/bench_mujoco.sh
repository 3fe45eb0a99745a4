#!/usr/bin/env bash
# amrtwin's physics against MuJoCo on the same robot (issue 32): builds amrtwin_bench_mujoco in
# build-mujoco/ (installs Debian's libmujoco-dev, 2.2.2 on Debian 12), prints the paired real-time
# ratios and the two engines' charge and end pose, then counts each whole run's instructions with
# callgrind (load-free: the figure to compare).
# Usage: tools/bench_mujoco.sh [laps, default 4] [rounds, default 3]
set -euo pipefail
cd "$(dirname "$0")/.."
laps=${1:-4}
rounds=${2:-3}
tools/install_packages.sh libmujoco-dev valgrind
cmake -S . -B build-mujoco -DCMAKE_BUILD_TYPE=Release -DAMRTWIN_BENCH_MUJOCO=ON -DBUILD_TESTING=OFF \
  >/dev/null
cmake --build build-mujoco -j "$(nproc)" --target amrtwin_bench_mujoco
taskset -c 0 build-mujoco/amrtwin_bench_mujoco "$laps" "$rounds"
for engine in amrtwin mujoco; do
  out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" \
    build-mujoco/amrtwin_bench_mujoco --only "$engine" "$laps" 2>&1 | grep -v "^==" || true
  total=$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  echo "callgrind, the whole program, $engine: $total instructions"
  rm -f "$out"
done
