#!/usr/bin/env bash
# Issue 31 item 7: three third-party robots as their projects ship them (tests/data/robots/: the
# Husky with its CoM behind the wheel centres, the Jackal, the Pioneer 3-AT), each through
# `amrtwin init` and `amrtwin run` unedited: the run ends without a warning, the extended model
# and contact physics agree within kChargeTolerance in charge, and init's limits are at least half
# of the fastest the model's feasibility search passes for the motor and floor it chose (init
# writes kLimitMargin = 0.8 of it, rounded down: not made gentle to pass). Registered in CTest as
# cli.third_party_robots, disabled until issue 31's items 2-5 (pivot planning, the slide in the
# model's pose, the speed loops, the saturation verdicts) are merged: see tests/CMakeLists.txt.
set -eu
amrtwin=$(realpath "$1")
src=$(realpath "$2")
py=/usr/bin/python3
[ -x "$py" ] || py=python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
robots=$src/tests/data/robots
fail=0
check() {  # name, urdf, [--package-path NAME=DIR]
  local name=$1
  shift
  "$amrtwin" init "$@" --out "$name.yaml" >"$name.init" 2>"$name.init.err" ||
    { echo "$name: init failed: $(cat "$name.init.err")"; fail=1; return; }
  "$amrtwin" run "$name.yaml" --no-pictures --out "$name.run" >"$name.out" 2>"$name.err" ||
    { echo "$name: run failed (exit $?): $(tail -5 "$name.err")"; fail=1; return; }
  "$py" - "$name" "$name.yaml" "$name.run/summary.json" <<'PY' || fail=1
import json, re, sys
name, scenario, summary = sys.argv[1:4]
# The model and physics on the same route drive the same motors against the same floor; what
# they leave out of each other (the speed loops' transients, the tyre's stick-slip) costs a few
# per cent of the charge on the default robot (README), so 5 % (the issue's figure) says they agree.
kChargeTolerance = 0.05
text = open(scenario).read()
s = json.load(open(summary))
problems = []
for w in s["verdict"]["warnings"]:
    problems.append(f"warning {w['backend']}: {w['kind']}: {w['message'][:160]}")
b = s["backends"]
model, physics = b["analytic:extended"]["charge_Ah"], b["physics"]["charge_Ah"]
rel = (model - physics) / physics
if abs(rel) > kChargeTolerance:
    problems.append(f"charge: model {1e3 * model:.3f} mAh, physics {1e3 * physics:.3f} mAh ({100 * rel:+.1f} %)")
m = re.search(r"search passes \(([0-9.e+-]+) x .*rounded down to two digits: ([0-9.e+-]+) x", text)
if not m:
    problems.append("init's limits comment not found")
elif float(m.group(2)) < 0.5 * float(m.group(1)):
    problems.append(f"limits {m.group(2)} x, under half of the model's bound {m.group(1)} x")
print(f"{name}: model {1e3 * model:.3f} mAh, physics {1e3 * physics:.3f} mAh ({100 * rel:+.1f} %), "
      f"limits {m.group(2) if m else '?'} x of the bound {m.group(1) if m else '?'} x; "
      f"{len(s['verdict']['warnings'])} warning(s)")
for p in problems:
    print(f"{name}: {p}")
sys.exit(1 if problems else 0)
PY
}
check husky --urdf "$robots/husky/husky.urdf"
check jackal --urdf "$robots/jackal/jackal.urdf" \
  --package-path "jackal_description=$robots/jackal/jackal_description"
check pioneer3at --urdf "$robots/pioneer3at/pioneer3at.urdf" \
  --package-path "amr_robots_description=$robots/pioneer3at/amr_robots_description"
exit $fail
