#!/usr/bin/env bash
# `amrtwin characterize`: exit 0, its files written and the diff_drive block printed; a foreign
# --out folder (a file amrtwin did not write) refused with exit 2 and left as it was. A robot whose
# motor cannot turn it: refused by motor sizing before the circles (exit 2), and with
# --allow-undersized its saturated circles flagged, never used, no multiplier written (exit 3); a
# floor that holds nothing: no circle used (the robot does not turn), exit 3.
set -eu
amrtwin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$amrtwin" characterize --radii 0.2,2 --out "$work/skid" >"$work/stdout" 2>"$work/stderr" ||
  { echo "characterize failed: $(cat "$work/stderr")"; exit 1; }
for f in characterize.json characterize.csv diff_drive_controller.yaml resistance_moment.png power.png track_ratio.png; do
  test -s "$work/skid/$f" || { echo "missing $f"; exit 1; }
done
for key in "wheel_separation: 0.28" "wheel_radius: 0.06" "wheel_separation_multiplier: 1.5" \
           "left_wheel_radius_multiplier: 1.0" "right_wheel_radius_multiplier: 1.0" \
           'left_wheel_names: ["wheel_fl_joint", "wheel_rl_joint"]' 'base_frame_id: "base_link"' \
           "type: diff_drive_controller/DiffDriveController" "max_velocity: "; do
  grep -qF "$key" "$work/stdout" || { echo "stdout lacks '$key'"; cat "$work/stdout"; exit 1; }
done
test "$(wc -l <"$work/skid/characterize.csv")" = 4  # header, in place, two radii
# Again into its own result: replaced.
"$amrtwin" characterize --radii 0.5 --out "$work/skid" >/dev/null 2>&1
test "$(wc -l <"$work/skid/characterize.csv")" = 3
# A folder holding a user's file: refused before any work, the file untouched.
mkdir "$work/mine"
echo "my notes" >"$work/mine/notes.txt"
rc=0
"$amrtwin" characterize --radii 0.5 --out "$work/mine" >/dev/null 2>"$work/err" || rc=$?
[[ $rc == 2 ]] || { echo "foreign folder: exit $rc, $(cat "$work/err")"; exit 1; }
test "$(cat "$work/mine/notes.txt")" = "my notes"
test "$(ls -A "$work/mine")" = notes.txt
# A radius out of range: exit 2, nothing written.
rc=0
"$amrtwin" characterize --radii 0 --out "$work/bad" >/dev/null 2>&1 || rc=$?
[[ $rc == 2 ]] && test ! -e "$work/bad"
# The Husky-like robot (56.6 kg) with one 12 V Pololu a side: sizing refuses the in-place turn.
src=$(realpath "$2")
cat >"$work/husky.yaml" <<EOF
name: husky_small_motor
robot:
  urdf: $src/tests/urdf/husky_like/husky_description/urdf/husky.urdf
  motor: $src/urdf/motors/pololu_37d_12v_50to1.yaml
  drive: per_side
route:
  waypoints_m: [[0, 0], [1, 0]]
limits:
  v_max_m_s: 0.2
  a_max_m_s2: 0.2
EOF
pkg=(--package-path "husky_description=$src/tests/urdf/husky_like/husky_description")
rc=0
"$amrtwin" characterize "$work/husky.yaml" --radii 1 --out "$work/husky" "${pkg[@]}" >"$work/stdout" 2>"$work/err" || rc=$?
[[ $rc == 2 ]] || { echo "undersized: exit $rc, $(cat "$work/err")"; exit 1; }
grep -q "husky_small_motor, in place" "$work/err" || { echo "no sizing figures: $(cat "$work/err")"; exit 1; }
test ! -e "$work/husky"
rc=0
"$amrtwin" characterize "$work/husky.yaml" --radii 1 --out "$work/husky" "${pkg[@]}" --allow-undersized \
  >"$work/stdout" 2>"$work/err" || rc=$?
[[ $rc == 3 ]] || { echo "saturated in place: exit $rc, $(cat "$work/err")"; exit 1; }
grep -q "^in place .*saturated.*: not used)" "$work/stdout" || { echo "table: $(cat "$work/stdout")"; exit 1; }
! grep -q "^ *wheel_separation_multiplier:" "$work/husky/diff_drive_controller.yaml" ||
  { echo "a multiplier from a saturated circle"; cat "$work/husky/diff_drive_controller.yaml"; exit 1; }
python3 - "$work/husky/characterize.json" <<'EOF'
import json, sys
c = json.load(open(sys.argv[1]))["circles"][0]
assert c["radius_m"] == 0 and c["saturated"] is True and c["usable"] is False, c
EOF
# A floor that holds nothing (friction 1e-9): the robot does not turn, so no circle is used, no
# multiplier or limits are written, the charts are drawn without physics points (they hung with
# none), and characterize exits 3.
sed -e "s|../urdf/|$src/urdf/|" -e 's/lateral_friction: 1.0/lateral_friction: 1e-9/' \
  "$src/worlds/square_sharp_corners.yaml" >"$work/slick.yaml"
rc=0
timeout 60 "$amrtwin" characterize "$work/slick.yaml" --radii 0.5 --out "$work/slick" >"$work/stdout" 2>"$work/err" || rc=$?
[[ $rc == 3 ]] || { echo "slick floor: exit $rc, $(cat "$work/err")"; exit 1; }
grep -q "not turning" "$work/err" || { echo "slick floor, no reason: $(cat "$work/err")"; exit 1; }
! grep -q "^ *wheel_separation_multiplier:" "$work/slick/diff_drive_controller.yaml" ||
  { echo "a multiplier from a robot that did not turn"; cat "$work/slick/diff_drive_controller.yaml"; exit 1; }
test -s "$work/slick/track_ratio.png"
