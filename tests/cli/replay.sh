#!/usr/bin/env bash
# `amrtwin replay` on two windows of the shipped Husky log (both backends: about 2 s): exit 0,
# replay.csv, replay.json and the report written, every backend scored; a bad log (an unknown
# column, a NaN, time running back) refused with exit 2, file:line and the column, nothing written.
set -eu
amrtwin=$(realpath "$1")
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
head -81 "$src/data/husky_drive/husky_steps_a.csv" >"$work/two.csv"  # segments 0 and 1
"$amrtwin" replay "$src/worlds/husky_square.yaml" "$work/two.csv" --out "$work/r" \
  >"$work/stdout" 2>"$work/stderr" || { echo "replay failed: $(cat "$work/stderr")"; exit 1; }
for f in replay.csv replay.json; do
  test -s "$work/r/$f" || { echo "missing $f"; exit 1; }
done
if ! grep -q "no charts" "$work/stderr"; then  # a build with pictures
  for f in report.html mean_yaw_rate.png yaw_rate.png path.png; do
    test -s "$work/r/$f" || { echo "missing $f"; exit 1; }
  done
fi
python3 - "$work/r/replay.json" <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1]))
assert j["segments"] == 2, j["segments"]
for b in ["analytic:extended", "analytic:paper", "physics"]:
    e = j["backends"][b]["rms_error"]["yaw_rate_rad_s"]["rms"]
    assert e is not None and math.isfinite(e), (b, e)
assert "yaw_rate_rad_s" in j["quantities_compared"]
assert "current_left_A" in j["quantities_not_compared"]
assert j["ideal_diff_drive"]["rms_error"]["end_position_m"]["samples"] == 2
PY
# rows: header + the 2 segments' 80 samples, less the rows that only repeat the 10 Hz pose
# (docs/calibration.md: Sensors slower than the log), x (measured, ideal, 3 backends)
dropped=$(python3 -c "import json; print(json.load(open('$work/r/replay.json'))['rows_repeated_dropped'])")
test "$dropped" -gt 0 || { echo "no repeated rows dropped"; exit 1; }
test "$(wc -l <"$work/r/replay.csv")" = $((1 + (2 * 40 - dropped) * 5)) || { echo "replay.csv rows"; exit 1; }

fail=0
refuse() {  # name, expected message part, log text, flags...
  local name=$1 want=$2
  printf '%b' "$3" >"$work/bad.csv"
  shift 3
  rc=0
  "$amrtwin" replay "$src/worlds/husky_square.yaml" "$work/bad.csv" --out "$work/bad" "$@" \
    >/dev/null 2>"$work/err" || rc=$?
  if [[ $rc != 2 ]] || ! grep -qF -- "$want" "$work/err" || [[ -e $work/bad ]]; then
    echo "FAIL $name: exit $rc, $(cat "$work/err")"; fail=1
  else
    echo "ok   $name"
  fi
}
refuse unknown-column "bad.csv:1: 'wheel_lft_rad_s'" 't_s,wheel_lft_rad_s\n0,1\n'
refuse nan "bad.csv:3: 'wheel_right_rad_s'" 't_s,wheel_left_rad_s,wheel_right_rad_s\n0,1,1\n0.05,1,nan\n'
refuse time-back "bad.csv:4: 't_s'" 't_s,wheel_left_rad_s,wheel_right_rad_s\n0,1,1\n0.1,1,1\n0.05,1,1\n'
refuse overcurrent "'current_left_A'" 't_s,wheel_left_rad_s,wheel_right_rad_s,current_left_A,current_right_A\n0,1,1,900,0\n'
refuse no-commands "'cmd_left_rad_s'" 't_s,wheel_left_rad_s,wheel_right_rad_s\n0,1,1\n0.05,1,1\n' --input commands
exit $fail
