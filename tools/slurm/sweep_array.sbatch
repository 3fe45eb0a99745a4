#!/usr/bin/env bash
#SBATCH --job-name=amrtwin-sweep
# One shard of an amrtwin sweep per array task: task i runs shard i+1 of N into OUT/shards/i+1/
# (sweep.csv, shard.json, ...), on the task's CPUs. tools/slurm/submit_sweep.sh submits it.
# Usage: sbatch --array=0-(N-1) sweep_array.sbatch AMRTWIN OUT N SCENARIO --param P --values V [...]
#   Re-running one failed shard (task i): the same command with --array=i.
set -euo pipefail
amrtwin=$1 out=$2 n=$3
shift 3
k=$((SLURM_ARRAY_TASK_ID + 1))
exec "$amrtwin" sweep "$@" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shards/$k"
