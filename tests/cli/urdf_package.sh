#!/usr/bin/env bash
# A URDF exported from a robot description package (tests/urdf/husky_like, written for amrtwin)
# runs unedited: its package:// meshes found through --package-path or the scenario's
# robot.package_paths; without them it still runs, each visual left out with a warning.
set -eu
amrtwin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pkg="$src/tests/urdf/husky_like/husky_description"
mkdir "$work/robot"
cp "$pkg/urdf/husky.urdf" "$work/robot/husky.urdf"  # outside its package: no ancestor named so
scenario() {  # $1: file, $2: extra robot keys
  cat >"$1" <<YAML
name: husky_straight
robot:
  urdf: robot/husky.urdf
  motor: $src/urdf/motors/pololu_37d_12v_50to1.yaml
$2
floor: {}
route:
  waypoints_m: [[0, 0], [1, 0]]
limits: {v_max_m_s: 0.2, a_max_m_s2: 0.2}
YAML
}
field() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
scenario "$work/s.yaml" ""

# Given the package folder: no warning; the lumped mass 46.034 + 4 x 2.637; it drives 1 m.
"$amrtwin" run "$work/s.yaml" --package-path "husky_description=$pkg" --no-pictures \
  --out "$work/given" >/dev/null 2>"$work/given.err"
if grep -q "warning" "$work/given.err"; then exit 1; fi  # (! under set -e checks nothing)
grep -q "note: merged into the body 'base_footprint'" "$work/given.err"
sum="$work/given/summary.json"
test "$(field "$sum" "j['robot_file']['warnings']")" = "[]"
test "$(field "$sum" "round(j['parameters']['robot']['m']['value'], 6)")" = "56.582"
# [m] At the end of its 1 m straight, open loop on contact physics: only the ramps' slip and the
# speed loop's lag separate it from the goal, millimetres.
pose_m=0.01
test "$(field "$sum" "j['backends']['physics']['final_pose_error_m'] < $pose_m")" = "True"

# The scenario's robot.package_paths, relative to it, does the same.
scenario "$work/p.yaml" "  package_paths: {husky_description: $(realpath --relative-to="$work" "$pkg")}"
"$amrtwin" run "$work/p.yaml" --backend analytic --no-pictures --out "$work/scenario" \
  >/dev/null 2>"$work/scenario.err"
if grep -q "warning" "$work/scenario.err"; then exit 1; fi

# Without it: every visual a warning naming its line, and the run still done; the chassis and the
# four wheels drawn as their collision geometry's bounding box, the four massless frames not drawn.
"$amrtwin" run "$work/s.yaml" --backend analytic --no-pictures --out "$work/bare" \
  >/dev/null 2>"$work/bare.err"
test "$(grep -c "warning: visual mesh missing, line [0-9]*: 'package://husky_description/" \
  "$work/bare.err")" = 9
test "$(grep -c "drawn as the bounding box of its collision geometry" "$work/bare.err")" = 5
test "$(grep -c "has no collision geometry and no mass: not drawn" "$work/bare.err")" = 4
test "$(field "$work/bare/summary.json" "len(j['robot_file']['warnings'])")" = 9

# A --package-path that is not NAME=DIR, or names no folder: bad input.
set +e
"$amrtwin" run "$work/s.yaml" --package-path husky_description --out "$work/x" 2>"$work/err"
test $? -eq 2 && grep -q "NAME=DIR" "$work/err" || exit 1
"$amrtwin" run "$work/s.yaml" --package-path "husky_description=$work/none" --out "$work/x" 2>/dev/null
test $? -eq 2 || exit 1
test ! -e "$work/x"
