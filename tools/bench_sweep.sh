#!/usr/bin/env bash
# Benchmark (not a test): the same sweep on 1 thread and on 2, and the speed-up.
# Usage: tools/bench_sweep.sh [build dir]   (after tools/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/amrtwin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(worlds/route_sharp_turns.yaml --param cruise_speed --values 0.3:0.8:6 --backend physics)
elapsed() { local t0=$(date +%s.%N); "$@" >/dev/null 2>&1; awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }'; }
t1=$(elapsed "$bin" sweep "${args[@]}" --jobs 1 --out "$work/j1")
t2=$(elapsed "$bin" sweep "${args[@]}" --jobs 2 --out "$work/j2")
cmp "$work/j1/sweep.csv" "$work/j2/sweep.csv" && echo "same results on 1 and 2 threads"
awk -v a="$t1" -v b="$t2" -v n="$(nproc)" 'BEGIN { printf "1 thread: %.2f s, 2 threads: %.2f s, speed-up %.2fx (%d cores)\n", a, b, a / b, n }' 
