#!/usr/bin/env bash
# Lists every #include in src/ that runs from a lower layer to a higher one; exit 1 if any.
# Layers, lowest first (docs/ARCHITECTURE.md): core (common, model, motor, analytic, battery,
# control, trajectory, urdf, sim: the closed loop and the Plant seam), adapters (physics, render,
# video),
# inputs (scenario, io: the files read and the output folders), run (and replay: measured logs
# replayed on the plants), sweep (and calibrate: Ceres fits to a log; vehicle: VDA 5050 over
# MQTT, the only libmosquitto user), report (with the run
# folder's data: summary.json, timeseries.csv), cli. A folder may include its own layer and those
# below. Ceres Solver is included only in src/calibrate/, FFmpeg's libraries only in src/video/.
# Usage: tools/check_layers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A layer=([common]=0 [model]=0 [motor]=0 [analytic]=0 [battery]=0 [control]=0
  [trajectory]=0 [urdf]=0 [sim]=0 [physics]=1 [render]=1 [video]=1 [scenario]=2 [io]=2 [run]=3 [replay]=3 [sweep]=4 [calibrate]=4 [vehicle]=4
  [report]=5 [cli]=6)
bad=0
while IFS=: read -r file line text; do
  from=${file#src/}
  from=${from%%/*}
  to=${text#*\"}
  to=${to%%/*}
  [[ -v layer[$from] && -v layer[$to] ]] || { echo "$file:$line: folder not in a layer"; bad=1; continue; }
  if ((layer[$to] > layer[$from])); then
    echo "$file:$line: $from (layer ${layer[$from]}) includes $to (layer ${layer[$to]})"
    bad=1
  fi
done < <(grep -rn '#include "' src)
while IFS=: read -r file line _; do
  echo "$file:$line: includes Ceres outside src/calibrate/"
  bad=1
done < <(grep -rn '#include <ceres' src | grep -v '^src/calibrate/' || true)
while IFS=: read -r file line _; do
  echo "$file:$line: includes FFmpeg's libraries outside src/video/"
  bad=1
done < <(grep -rn '#include <libav\|#include <libsw' src | grep -v '^src/video/' || true)
exit $bad
