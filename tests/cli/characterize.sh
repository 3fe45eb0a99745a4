#!/usr/bin/env bash
# `amrtwin characterize`: exit 0, its files written and the diff_drive block printed; a foreign
# --out folder (a file amrtwin did not write) refused with exit 2 and left as it was.
set -eu
amrtwin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$amrtwin" characterize --radii 0.2,2 --out "$work/skid" >"$work/stdout" 2>"$work/stderr" ||
  { echo "characterize failed: $(cat "$work/stderr")"; exit 1; }
for f in characterize.json characterize.csv diff_drive_controller.yaml resistance_moment.png power.png track_ratio.png; do
  test -s "$work/skid/$f" || { echo "missing $f"; exit 1; }
done
for key in "wheel_separation: 0.28" "wheels_per_side: 2" "wheel_radius: 0.06" "wheel_separation_multiplier: 1.5" \
           "left_wheel_radius_multiplier: 1.0" "right_wheel_radius_multiplier: 1.0"; do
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
