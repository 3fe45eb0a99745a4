#!/usr/bin/env bash
# Benchmark (not a test): a physics sweep of 11 cases that differ in length (the sharp square at
# 0.6 down to 0.1 m/s: routes of 15 s to 44 s, the longest last) on 1 and on 2 threads, in
# alternating pairs; the median and range of each, of the speed-up per pair, and of how near the
# 2-thread time comes to the ideal makespan (the 1-thread time / 2). Checks both give the same bytes.
# Usage: tools/bench_sweep.sh [build dir] [pairs, default 5]   (after tools/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/amrtwin pairs=${2:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(worlds/square_sharp_corners.yaml --param cruise_speed --values 0.6:0.1:11 --backend physics)
elapsed() { local t0=$(date +%s.%N); "$@" >/dev/null 2>&1; awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }'; }
t1=() t2=()
for ((i = 0; i < pairs; ++i)); do
  t1+=("$(elapsed "$bin" sweep "${args[@]}" --jobs 1 --out "$work/j1")")
  t2+=("$(elapsed "$bin" sweep "${args[@]}" --jobs 2 --out "$work/j2")")
  cmp -s "$work/j1/sweep.csv" "$work/j2/sweep.csv" || { echo "1 and 2 threads give different results"; exit 1; }
done
stats() {  # median (min-max) of the arguments
  printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 }
    END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.2f (%.2f-%.2f)", m, v[1], v[NR] }'
}
ratios() { for ((i = 0; i < pairs; ++i)); do awk -v a="${t1[i]}" -v b="${t2[i]}" "BEGIN { print $1 }"; done; }
echo "same results on 1 and 2 threads; $pairs pairs on $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "1 thread:  $(stats "${t1[@]}") s"
echo "2 threads: $(stats "${t2[@]}") s"
echo "speed-up:  $(stats $(ratios 'a / b'))x; ideal makespan (1 thread / 2) / 2 threads: $(stats $(ratios 'a / 2 / b'))"
