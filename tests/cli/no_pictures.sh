#!/usr/bin/env bash
# The build without pictures (-DAMRTWIN_PICTURES=OFF): a run writes its data and says that pictures
# are not built; a picture flag is refused before any work; a URDF with a mesh collision (which
# needs Assimp) is refused at its line.
set -u
amrtwin=$1 src=$2
source "$(dirname "$0")/refusal_lib.sh"

"$amrtwin" run "$work/good.yaml" --backend analytic --variant paper --no-feasibility \
  --out "$work/data" >"$work/stdout" 2>"$work/stderr"
rc=$?
if ((rc != 0)); then echo "FAIL data-only run: exit $rc"; cat "$work/stderr"; fail=1; fi
if ! grep -qF "note: pictures are not built in this amrtwin (configured with -DAMRTWIN_PICTURES=OFF" \
  "$work/stderr"; then echo "FAIL data-only run: no note that pictures are not built"; fail=1; fi
if [[ ! -s $work/data/summary.json || -e $work/data/report.html ]]; then
  echo "FAIL data-only run: expected summary.json and no report.html:"; ls "$work/data"; fail=1
fi
((fail)) || echo "ok   data-only run"

expect_refusal picture-flag "'--image-width': expected no picture flags: pictures are not built" \
  "$work/out1" "$amrtwin" run "$work/good.yaml" --image-width 320 --out "$work/out1"

printf 'solid c\nendsolid c\n' >"$work/body.stl"
sed 's#<geometry><box size="0.36 0.20 0.10"/></geometry>#<geometry><mesh filename="body.stl"/></geometry>#' \
  "$work/robot.urdf" >"$work/mesh.urdf"
sed 's#robot.urdf#mesh.urdf#' "$work/good.yaml" >"$work/mesh.yaml"
expect_refusal mesh-collision "mesh.urdf:$(line_of "$work/mesh.urdf" '<collision>'): 'link 'base_link'.collision': expected a readable mesh, got cannot read mesh" \
  "$work/out2" "$amrtwin" run "$work/mesh.yaml" --out "$work/out2"
grep -qF "mesh files need Assimp, which this amrtwin leaves out" "$work/stderr" ||
  { echo "FAIL mesh-collision: the reason is not given"; cat "$work/stderr"; fail=1; }
exit $fail
