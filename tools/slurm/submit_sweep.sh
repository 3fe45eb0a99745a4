#!/usr/bin/env bash
# Runs an amrtwin sweep on a Slurm cluster: a job array of N shards, then a merge job that starts
# once every shard has succeeded (and is cancelled if one fails). Prints "ARRAY_JOB_ID MERGE_JOB_ID".
# Usage: tools/slurm/submit_sweep.sh N OUT SCENARIO --param P --values V [other amrtwin sweep flags]
# Result in OUT/merged/ (sweep.csv, sweep.json, sweep.png); shards in OUT/shards/K/, logs in OUT/logs/.
# Environment: AMRTWIN (default: build/amrtwin of this checkout), CPUS per shard (default 1), and
# sbatch's own SBATCH_PARTITION, SBATCH_ACCOUNT, SBATCH_TIMELIMIT, ...
set -euo pipefail
if (($# < 3)) || [[ ! $1 =~ ^[1-9][0-9]*$ ]]; then
  sed -n '2,7s/^# \{0,1\}//p' "$0" >&2
  exit 2
fi
n=$1 out=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
amrtwin=$(realpath "${AMRTWIN:-$here/../../build/amrtwin}")
[[ -x $amrtwin ]] || { echo "no amrtwin at $amrtwin: build it or set AMRTWIN" >&2; exit 2; }
mkdir -p "$out/logs"
array=$(sbatch --parsable --array="0-$((n - 1))" --cpus-per-task="${CPUS:-1}" --output="$out/logs/shard-%a.out" \
  "$here/sweep_array.sbatch" "$amrtwin" "$out" "$n" "$@")
array=${array%%;*}  # --parsable prints JOBID[;CLUSTER]
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes --output="$out/logs/merge.out" \
  "$here/merge.sbatch" "$amrtwin" "$out" "$n")
merge=${merge%%;*}
echo "shards: job array $array, merge: job $merge (after all shards); result in $out/merged/" >&2
echo "$array $merge"
