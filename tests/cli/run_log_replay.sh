#!/usr/bin/env bash
# A run's timeseries.csv is a drive log `amrtwin replay` reads as it is (one name per concept):
# the sharp square run on open-loop physics alone (about 3 s), its timeseries.csv replayed on the
# analytic backends with every column a log has read and the run's own (torques, charge drawn)
# ignored; the replayed extended model follows physics closer than ideal differential drive does.
# A run of two backends is refused (which backend is the robot is the user's choice), exit 2.
set -eu
amrtwin=$(realpath "$1")
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenario=$src/worlds/square_sharp_corners.yaml
"$amrtwin" run "$scenario" --backend physics --tracking off --no-pictures --no-feasibility \
  --out "$work/run" >/dev/null 2>"$work/stderr" || { echo "run failed: $(cat "$work/stderr")"; exit 1; }
"$amrtwin" replay "$scenario" "$work/run/timeseries.csv" --backend analytic --out "$work/replay" \
  >/dev/null 2>"$work/stderr" || { echo "replay failed: $(cat "$work/stderr")"; exit 1; }
python3 - "$work/replay/replay.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
used = set(j["columns_used"])
for c in ["t_s", "x_m", "y_m", "yaw_rad", "vx_m_s", "yaw_rate_rad_s", "wheel_fl_rad_s",
          "wheel_rr_rad_s", "current_fl_A", "voltage_rr_V", "battery_A"]:
    assert c in used, (c, sorted(used))
assert j["columns_ignored"] == ["charge_drawn_Ah", "energy_drawn_Wh", "torque_fl_Nm",
                                "torque_fr_Nm", "torque_rl_Nm", "torque_rr_Nm"], j["columns_ignored"]
assert "current_left_A" in j["quantities_compared"], j["quantities_compared"]
ideal = j["ideal_diff_drive"]["rms_error"]["end_position_m"]["rms"]
model = j["backends"]["analytic:extended"]["rms_error"]["end_position_m"]["rms"]
# A skid-steer robot turns in place with its wheels at 1.5x the unicycle's speeds: ideal
# differential drive over-turns, the extended model's Coulomb law does not.
assert model < 0.5 * ideal, (model, ideal)
PY
"$amrtwin" run "$scenario" --backend both --tracking off --no-pictures --no-feasibility \
  --out "$work/both" >/dev/null 2>&1
rc=0
"$amrtwin" replay "$scenario" "$work/both/timeseries.csv" --out "$work/refused" \
  >/dev/null 2>"$work/stderr" || rc=$?
test "$rc" = 2 || { echo "two backends' timeseries: exit $rc, expected 2"; exit 1; }
grep -q "timeseries.csv:1: .*one backend's columns" "$work/stderr" ||
  { echo "two backends' timeseries: $(cat "$work/stderr")"; exit 1; }
test ! -e "$work/refused" || { echo "a refused replay wrote its folder"; exit 1; }
echo "a run's timeseries.csv replays as a drive log"
