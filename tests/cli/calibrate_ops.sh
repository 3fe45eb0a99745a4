#!/usr/bin/env bash
# `amrtwin calibrate` and `replay` say what a user must hear (issue 30, items 5 and 6, Bad input):
# a fitted value on its bound is named so and given no value (terminal, calibration.json, no
# calibrated.yaml); wheel speeds in rpm are warned of by name and `--strict` exits 3; a log of
# fewer samples than parameters is refused with why; SIGTERM ends a calibration within 1 s; rows
# repeating a slower sensor (the shipped Husky log's 10 Hz pose written at 20 Hz) are found and
# dropped, the rows kept counted here by another path. About 10 s.
set -eu
amrtwin=$(realpath "$1")
src=$2
world=$src/worlds/husky_square.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }

# 1. At its bound: straight driving whose pose moves 3x the wheels' rim speed; the radius scale's
#    range ends at 2.
python3 - "$work/far.csv" <<'PY'
import sys
R = 0.165 * 3
with open(sys.argv[1], "w") as f:
    f.write("t_s,wheel_left_rad_s,wheel_right_rad_s,x_m,y_m,yaw_rad\n")
    for i in range(41):
        t = i * 0.05
        f.write("%.2f,2,2,%.5f,%.5f,0\n" % (t, R * 2 * t, 0.001 * (i % 3)))
PY
rc=0
"$amrtwin" calibrate "$world" "$work/far.csv" --fit robot.wheel_radius_scale --out "$work/b" \
  >"$work/b.out" 2>"$work/b.err" || rc=$?
if [[ $rc == 0 ]] && grep -q "robot.wheel_radius_scale .*at its upper bound 2" "$work/b.out" &&
  [[ ! -e $work/b/calibrated.yaml ]] &&
  python3 - "$work/b/calibration.json" <<'PY'; then
import json, sys
j = json.load(open(sys.argv[1]))
p = [p for p in j["parameters"] if p["name"] == "robot.wheel_radius_scale"][0]
assert j["verdict"] == "at_bound", j["verdict"]
assert "value" not in p and p["at_bound"] == "upper" and p["bound"] == 2, p
assert "at its upper bound 2" in p["reason"], p
PY
  ok at-bound
else
  bad "at-bound: exit $rc, $(cat "$work/b.out" "$work/b.err")"
fi
rc=0
"$amrtwin" calibrate "$world" "$work/far.csv" --fit robot.wheel_radius_scale --out "$work/b3" \
  --strict >/dev/null 2>&1 || rc=$?
[[ $rc == 3 ]] && ok at-bound-strict || bad "at-bound --strict: exit $rc, expected 3"

# 2. Wheel speeds in rpm (40 rpm = 4.2 rad/s, within the 24 V motor's 7 rad/s; 40 "rad/s" is not).
python3 - "$work/rpm.csv" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("t_s,wheel_left_rad_s,wheel_right_rad_s\n")
    for i in range(21):
        f.write("%.2f,%.3f,%.3f\n" % (i * 0.05, 40 + 0.01 * i, 45 - 0.01 * i))
PY
rc=0
"$amrtwin" replay "$world" "$work/rpm.csv" --backend analytic --out "$work/u" >/dev/null \
  2>"$work/u.err" || rc=$?
if [[ $rc == 0 ]] && grep -q "warning: .*beyond the motor's no-load speed.*likely in rpm" "$work/u.err" &&
  grep -q "column-scale wheel_left_rad_s=0.10471975512" "$work/u.err" &&
  grep -q "likely in rpm" "$work/u/replay.json"; then
  ok unit-warning
else
  bad "unit warning: exit $rc, $(cat "$work/u.err")"
fi
rc=0
"$amrtwin" replay "$world" "$work/rpm.csv" --backend analytic --out "$work/u3" --strict \
  >/dev/null 2>&1 || rc=$?
[[ $rc == 3 ]] && ok unit-strict || bad "unit --strict: exit $rc, expected 3"

# 3. Fewer samples than parameters: refused (exit 2), why, nothing written.
printf 't_s,wheel_left_rad_s,wheel_right_rad_s,x_m,y_m,yaw_rad\n0,1,1,0,0,0\n0.05,1,1,0.01,0,0\n' \
  >"$work/two.csv"
rc=0
"$amrtwin" calibrate "$world" "$work/two.csv" --out "$work/f" \
  --fit robot.wheel_radius_scale,robot.com_offset_x_m,robot.com_offset_y_m >/dev/null \
  2>"$work/f.err" || rc=$?
if [[ $rc == 2 ]] && grep -q "two.csv.*more samples in the fitted segments than the 3 parameter" \
  "$work/f.err" && [[ ! -e $work/f ]]; then
  ok too-few-samples
else
  bad "too few samples: exit $rc, $(cat "$work/f.err")"
fi

# 4. SIGTERM mid-fit ends the command within 1 s (the issue's bound), exit 143, nothing written.
#    The Husky log, four parameters: some 20 s of fit.
"$amrtwin" calibrate "$world" "$src/data/husky_drive/husky_steps_a.csv" --out "$work/s" \
  >/dev/null 2>"$work/s.err" &
pid=$!
for _ in $(seq 60); do  # until the fit is under way (the first replays done), at most 30 s
  grep -q "parameter(s) on" "$work/s.err" && break
  sleep 0.5
done
sleep 1
start=$(date +%s.%N)
kill -TERM $pid
rc=0
wait $pid || rc=$?
took=$(python3 -c "print(f'{$(date +%s.%N) - $start:.2f}')")
if [[ $rc == 143 ]] && python3 -c "import sys; sys.exit(0 if $took <= 1.0 else 1)" &&
  [[ ! -e $work/s ]]; then
  ok "sigterm ($took s)"
else
  bad "sigterm: exit $rc after $took s, $(tail -c 300 "$work/s.err")"
fi

# 5. Repeated rows: segments 0 and 1 of the Husky log; the rows kept are those whose pose differs
#    from the row before (and each segment's first), counted here from the file.
head -81 "$src/data/husky_drive/husky_steps_a.csv" >"$work/h2.csv"
"$amrtwin" replay "$world" "$work/h2.csv" --backend analytic --out "$work/r" >/dev/null \
  2>"$work/r.err" || { bad "repeated rows: replay failed: $(cat "$work/r.err")"; }
if grep -q "pose: .* of the rows repeat the previous row exactly" "$work/r.err" &&
  python3 - "$work/h2.csv" "$work/r/replay.json" "$work/r/replay.csv" <<'PY'; then
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
kept = 0
for i, r in enumerate(rows):
    first = i == 0 or rows[i - 1]["segment"] != r["segment"]
    same = not first and all(rows[i - 1][k] == r[k] for k in ("x_m", "y_m", "yaw_rad"))
    kept += not same
j = json.load(open(sys.argv[2]))
pose = [s for s in j["sensors"] if s["sensor"] == "pose"][0]
assert pose["segments_slower_than_rows"] == 2, pose
assert j["rows_repeated_dropped"] == len(rows) - kept, (j["rows_repeated_dropped"], len(rows), kept)
measured = sum(1 for l in open(sys.argv[3]) if ",measured," in l)
assert measured == kept, (measured, kept)
PY
  ok repeated-rows
else
  bad "repeated rows: $(cat "$work/r.err")"
fi
exit $fail
