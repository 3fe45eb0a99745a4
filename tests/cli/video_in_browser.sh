#!/usr/bin/env bash
# The report's video plays in a browser: headless Chromium loads the file the report's <video>
# names (by the same relative path, from the report's folder) and reads its metadata; the
# duration is the run's, a frame every 1/25 s. The report has no scripts, so a probe page beside
# it holds the one that reads video.duration after loadedmetadata.
set -eu
amrtwin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A 0.3 m drive of the default robot, analytic backends only: a second and a half of video.
sed "s|\.\./urdf|$src/urdf|; s|waypoints_m: .*|waypoints_m: [[0, 0], [0.3, 0]]|" \
  "$src/worlds/square_sharp_corners.yaml" >"$work/short.yaml"
"$amrtwin" run "$work/short.yaml" --backend analytic --no-feasibility --out "$work/out" >/dev/null 2>&1
page="$work/out/report.html"
grep -q '<video controls' "$page" || { echo "no <video> in the report"; exit 1; }
video=$(grep -o '<source src="[^"]*"' "$page" | sed 's/.*src="//; s/"$//')
poster=$(grep -o 'poster="[^"]*"' "$page" | sed 's/poster="//; s/"$//')
test -s "$work/out/$video" || { echo "the report's video $video is missing"; exit 1; }
head -c 8 "$work/out/$poster" | grep -q PNG || { echo "the poster $poster is not a PNG"; exit 1; }
cat >"$work/out/probe.html" <<HTML
<!DOCTYPE html><html><body><video id="v" preload="metadata" src="$video"></video><p id="r">waiting</p>
<script>
const v = document.getElementById('v'), r = document.getElementById('r');
v.onloadedmetadata = () => { r.textContent = 'duration ' + v.duration.toFixed(2) + ' size ' + v.videoWidth + 'x' + v.videoHeight; };
v.onerror = () => { r.textContent = 'error ' + (v.error ? v.error.code : '?'); };
</script></body></html>
HTML
dom=$(timeout 60 chromium --headless --no-sandbox --disable-gpu --user-data-dir="$work/chrome" \
  --virtual-time-budget=10000 --dump-dom "file://$work/out/probe.html" 2>/dev/null)
got=$(printf '%s' "$dom" | grep -o '<p id="r">[^<]*' | sed 's/<p id="r">//')
# The run's duration in the summary (of analytic:paper, the robot shown solid when physics does not
# run), as frames of 1/25 s from t = 0 to it.
want=$(python3 -c "
import json, math, sys
d = json.load(open(sys.argv[1]))['backends']['analytic:paper']['duration_s']
print('duration %.2f size 640x260' % ((math.floor(d * 25 + 1e-6) + 1) / 25))" "$work/out/summary.json")
[ "$got" = "$want" ] || { echo "Chromium read '$got', expected '$want'"; exit 1; }
echo "ok: $got"
