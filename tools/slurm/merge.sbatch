#!/usr/bin/env bash
#SBATCH --job-name=amrtwin-merge
# Merges the N shards that sweep_array.sbatch wrote under OUT/shards/ into OUT/merged/; merge-sweeps
# refuses shards of different sweeps and missing or repeated cases (their shard.json tells).
# Usage: sbatch --dependency=afterok:ARRAY_JOB_ID merge.sbatch AMRTWIN OUT N
set -euo pipefail
amrtwin=$1 out=$2 n=$3
shards=()
for ((k = 1; k <= n; ++k)); do shards+=("$out/shards/$k/sweep.csv"); done
exec "$amrtwin" merge-sweeps "${shards[@]}" --out "$out/merged"
