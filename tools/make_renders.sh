#!/usr/bin/env bash
# Regenerates the reference images in renders/ (shown in the README) with amrtwin itself:
# the default run (the paper's four experiments) and an example sweep.
# Usage: tools/make_renders.sh [build dir]   (after tools/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/amrtwin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" run --out "$work/run" >/dev/null 2>&1
"$bin" sweep worlds/route_sharp_turns.yaml --param cruise_speed --values 0.2:1.2:11 --out "$work/sweep" >/dev/null 2>&1
"$bin" sweep worlds/square_rounded_corners.yaml --param corner_radius --values 0.05:0.45:9 --out "$work/radius" >/dev/null 2>&1
mkdir -p renders
cp "$work/run/charts/current_strategies.png" renders/current_strategies.png
cp "$work/run/charts/charge_strategies.png" renders/charge_strategies.png
cp "$work/run/square_rounded_corners/snapshots/overview_top.png" renders/square_rounded_top.png
cp "$work/run/square_rounded_corners/snapshots/event_02_corner_2.png" renders/square_rounded_corner.png
cp "$work/run/route_smooth_turns/snapshots/overview_top.png" renders/route_smooth_top.png
cp "$work/run/route_sharp_turns/snapshots/overview_perspective.png" renders/route_sharp_perspective.png
cp "$work/run/route_smooth_turns/charts/xy_paths.png" renders/route_smooth_xy_paths.png
cp "$work/run/square_sharp_corners/charts/energy_ledger.png" renders/square_sharp_energy_ledger.png
cp "$work/run/square_rounded_corners/charts/wheel_torques.png" renders/square_rounded_wheel_torques.png
cp "$work/run/square_sharp_corners/video/poster.png" renders/square_sharp_video_frame.png
cp "$work/sweep/sweep.png" renders/sweep_route_sharp_cruise_speed.png
cp "$work/radius/sweep.png" renders/sweep_square_corner_radius.png
echo "renders/ updated"
