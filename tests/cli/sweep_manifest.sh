#!/usr/bin/env bash
# Each shard writes shard.json; merge-sweeps refuses (exit 2, naming the file and the problem)
# shards of different sweeps, missing or repeated cases, a CSV cut short or not matching its
# manifest; a re-run shard replaces only itself. Its input files are named relative to its folder.
set -eu
amrtwin=$(realpath "$1") src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src/worlds" "$src/urdf" "$work/"
args=("$work/worlds/square_rounded_corners.yaml" --param cruise_speed --values 0.2:0.4:3 --param2 payload
      --values2 0,5 --backend analytic)
shard() {  # K/N OUT [the sweep's arguments]
  local k=$1 out=$2
  shift 2
  (($#)) || set -- "${args[@]}"
  "$amrtwin" sweep "$@" --shard "$k" --jobs 1 --out "$work/$out" >/dev/null 2>&1
}
refused() {  # MESSAGE SHARD_DIR...: merge-sweeps of these shards exits 2 with MESSAGE
  local msg=$1 rc=0
  shift
  "$amrtwin" merge-sweeps "${@/%//sweep.csv}" --out "$work/bad" >/dev/null 2>"$work/err" || rc=$?
  if [[ $rc != 2 ]] || ! grep -qF -- "$msg" "$work/err"; then
    echo "merging $* gave exit $rc and: $(cat "$work/err"); expected exit 2 and: $msg"
    exit 1
  fi
  test ! -e "$work/bad"
}

"$amrtwin" sweep "${args[@]}" --out "$work/whole" >/dev/null 2>&1
# Shard 7 of 7 of 6 cases holds none (a job array larger than the sweep): its table is the header
# of the others (cli.sweep_shards merges such a shard).
shard 7/7 empty || { echo "refused shard 7/7 of 6 cases"; exit 1; }
test "$(wc -l <"$work/empty/sweep.csv")" -eq 1
grep -q '"cases": \[\]' "$work/empty/shard.json" || { echo "shard 7/7: $(cat "$work/empty/shard.json")"; exit 1; }
for k in 1 2 3; do shard "$k/3" "s$k"; done
test ! -e "$work/whole/shard.json"
grep -q '"shard": 2' "$work/s2/shard.json"
grep -q '"cases": 6' "$work/s2/shard.json"
# Its input files relative to the shard's folder, as summary.json names them: no machine's path.
grep -q '"scenario": "../worlds/square_rounded_corners.yaml"' "$work/s2/shard.json" &&
  ! grep -qF "$work" "$work/s2/shard.json" || { echo "shard.json paths: $(cat "$work/s2/shard.json")"; exit 1; }
cd "$work"

refused "s1/shard.json: 'cases': expected all 6 cases of the sweep, got no shard with case 1, 4 (shards given: 1 (s1/sweep.csv), 3 (s3/sweep.csv) of 3)" s1 s3
cp -r s2 s2again
refused "s2again/sweep.csv: 'case': expected each case in one shard only, got case 1 in 's2/sweep.csv' too" s1 s2 s2again s3
shard 2/3 other "${args[@]/#0,5/0,6}"
refused "other/shard.json: 'sweep.parameters': expected the sweep of 's1/shard.json'" s1 other s3
shard 2/4 four
refused "four/shard.json: 'sweep.shards': expected the sweep of 's1/shard.json' (3), got 4" s1 four s3
echo "# edited" >>urdf/motors/pololu_37d_12v_50to1.yaml
shard 2/3 motor
refused "motor/shard.json: 'sweep.motor_fnv1a64': expected the sweep of 's1/shard.json'" s1 motor s3

cp -r s2 cut && head -c 40 s2/sweep.csv >cut/sweep.csv
refused "cut/sweep.csv:1: expected a complete file, every line ending in a newline, got a last line cut short" s1 cut s3
cp -r s2 short && head -n 2 s2/sweep.csv >short/sweep.csv
refused "short/sweep.csv: 'case': expected the cases that 'short/shard.json' lists (1, 4), got 1" s1 short s3
cp -r s2 relabelled && awk -F, -v OFS=, 'NR == 2 { $2 = 0.9 } 1' s2/sweep.csv >relabelled/sweep.csv
refused "relabelled/sweep.csv:2: 'limits.v_max_m_s': expected case 1's value in 'relabelled/shard.json' (0.2), got 0.9" s1 relabelled s3
cp -r s2 bare && rm bare/shard.json
refused "bare/shard.json: expected an existing, readable file" s1 bare s3
echo '{"format": "amrtwin sweep shard 1"}' >bare/shard.json
refused "bare/shard.json: expected a shard.json written by amrtwin sweep --shard" s1 bare s3

# A re-run shard replaces its own folder only; the merge is still the whole sweep.
cp -r s1 s1.before && cp -r s3 s3.before
cp "$src/urdf/motors/pololu_37d_12v_50to1.yaml" urdf/motors/
shard 2/3 s2
diff -r s1 s1.before && diff -r s3 s3.before
"$amrtwin" merge-sweeps s{1,2,3}/sweep.csv --out merged >/dev/null
cmp whole/sweep.csv merged/sweep.csv

# Battery presets by name: the CSV and sweep.json show the names; shards of such a sweep merge
# back to the whole one, and a shard whose preset was relabelled is refused with both names.
presets=("$work/worlds/square_rounded_corners.yaml" --param battery_preset
         --values nmc_3s2p_samsung25r,agm_12v5ah_np --backend analytic)
"$amrtwin" sweep "${presets[@]}" --jobs 1 --out presets >/dev/null 2>&1
awk -F, 'NR > 1 { print $2 }' presets/sweep.csv | paste -sd, | grep -qx nmc_3s2p_samsung25r,agm_12v5ah_np
grep -q '"battery.preset": "' presets/sweep.json
for k in 1 2; do shard "$k/2" "p$k" "${presets[@]}"; done
"$amrtwin" merge-sweeps p{1,2}/sweep.csv --out pmerged >/dev/null
cmp presets/sweep.csv pmerged/sweep.csv
cp -r p2 prelabelled && sed -i 's/agm_12v5ah_np/lifepo4_4s2p_a123/' prelabelled/sweep.csv
refused "prelabelled/sweep.csv:2: 'battery.preset': expected case 1's value in 'prelabelled/shard.json' (agm_12v5ah_np), got lifepo4_4s2p_a123" p1 prelabelled
echo ok
