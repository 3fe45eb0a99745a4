#!/usr/bin/env bash
# The calibration's speed (issue 21): one hour of a 100 Hz drive log (3.6e5 rows: 1800 steady
# windows of 2 s like the Husky's, each a constant wheel-speed pair within +-5 rad/s (the 24 V
# motor's no-load speed is 7 rad/s), encoder-quantised; poses from
# a skid-steer of effective track 2.5x the Husky's baseline and 0.9 of its wheel radius, 1 cm and
# 0.01 rad of noise, seeded) calibrated on worlds/husky_square.yaml on 2 threads. Prints the fit's
# wall seconds (Ceres, every replay on the extended model), the whole command's wall and CPU
# seconds (CPU/2 is the wall time of a quiet 2-core machine), and the recovered values.
# Usage: tools/bench_calibrate.sh [build dir] [minutes of log, default 60]
#        (the issue's bound: an hour under 60 s; a shorter log for profiling, e.g. under callgrind)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
minutes=${2:-60}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$work/hour.csv" "$minutes" <<'PY'
import math, random, sys
random.seed(21)
R, L = 0.165 * 0.9, 0.55 * 2.5  # the truth: radius scale 0.9, effective track 2.5 x 0.55 m
dt = 0.01
with open(sys.argv[1], "w") as f:
    f.write("segment,t_s,wheel_left_rad_s,wheel_right_rad_s,x_m,y_m,yaw_rad\n")
    for seg in range(int(30 * float(sys.argv[2]))):  # 30 windows of 2 s a minute
        x = y = th = 0.0
        wl, wr = random.uniform(-5, 5), random.uniform(-5, 5)  # within the 24 V motor's 7 rad/s
        for i in range(200):
            t = i * dt
            q = 2 * math.pi / (4096 * dt)  # encoder quantum
            f.write("%d,%.2f,%.5f,%.5f,%.5f,%.5f,%.5f\n" % (
                seg, t, q * round(wl / q), q * round(wr / q), x + random.gauss(0, 0.01),
                y + random.gauss(0, 0.01), th + random.gauss(0, 0.01)))
            v, w = 0.5 * R * (wl + wr), R * (wr - wl) / L
            x += v * math.cos(th + 0.5 * w * dt) * dt
            y += v * math.sin(th + 0.5 * w * dt) * dt
            th += w * dt
PY
echo "log: $(($(wc -l <"$work/hour.csv") - 1)) rows, $(nproc) cores"
/usr/bin/time -f "%e %U %S" -o "$work/time" "$build/amrtwin" calibrate worlds/husky_square.yaml \
  "$work/hour.csv" --holdout 0.01 --seed 1 --out "$work/out" |
  grep -E "ratio|radius_scale|calibrated|misfit|not_converged"
python3 - "$work/out/calibration.json" "$work/time" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
wall, user, sys_s = map(float, open(sys.argv[2]).read().split()[-3:])
print("fit: %.1f s wall, %d iterations; whole command (log read, fit, held-out model and physics "
      "check): %.1f s wall, %.1f s CPU" % (j["fit_seconds"], j["iterations"], wall, user + sys_s))
PY
