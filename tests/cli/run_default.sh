#!/usr/bin/env bash
# The README's main job: `amrtwin run` with no scenario runs the paper's square experiments and
# writes the summary with every field the README promises.
set -eu
amrtwin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$amrtwin" run --out "$work/out" >"$work/stdout"
for s in square_sharp_corners square_rounded_corners; do
  test -s "$work/out/$s/timeseries.csv"
  for field in duration_s distance_m peak_motor_current_A charge_Ah energy_Wh \
               paper_integrated_torque_Nms paper_current_figure_As energy_ledger residual_fraction \
               copper_loss_J gear_friction_loss_J kinetic_energy_change_J rolling_resistance_J; do
    grep -q "\"$field\"" "$work/out/$s/summary.json" || { echo "missing $field in $s"; exit 1; }
  done
done
grep -q "analytic:paper" "$work/stdout"
# Pictures: the report and every image it shows exist; snapshots, charts and the videos' posters
# are PNG; each experiment's video is there (MP4: 'ftyp' at byte 4; WebM: EBML's 1a 45 df a3).
for page in "$work/out/report.html" "$work/out"/*/report.html; do
  test -s "$page"
  dir=$(dirname "$page")
  grep -oE '<img src="[^"]*"|poster="[^"]*"' "$page" | sed 's/.*="//; s/"$//' | while read -r img; do
    test -s "$dir/$img" || { echo "missing $img in $page"; exit 1; }
    head -c 8 "$dir/$img" | grep -q PNG || { echo "$img is not a PNG"; exit 1; }
  done
  grep -o '<source src="[^"]*"' "$page" | sed 's/.*src="//; s/"$//' | while read -r video; do
    magic=$(head -c 8 "$dir/$video" | od -An -tx1 | tr -d ' \n')
    [[ ${magic:8:8} == 66747970 || $magic == 1a45dfa3* ]] || { echo "$video is not a video"; exit 1; }
  done
done
test "$(grep -c '<video controls' "$work/out/report.html")" -eq 4
test "$(ls "$work/out/square_sharp_corners/snapshots" | wc -l)" -ge 6
# Same inputs, same bytes (the marker records the command line, which names the other folder).
# One experiment run again alone writes the folder the default run wrote for it: its data, charts,
# snapshots and page, byte for byte. Running all four again would only repeat the same code on
# three more inputs (the numbers of a standard run are pinned by tests/run/test_golden_run.cpp).
grep -q '"kind": "result"' "$work/out/.amrtwin-result"
"$amrtwin" run "<embedded>/worlds/square_sharp_corners.yaml" --out "$work/again" >/dev/null
diff -r -x .amrtwin-result "$work/out/square_sharp_corners" "$work/again"
echo "ok"
