#!/bin/bash
# Motor sizing and failed runs as a user meets them: the 44 kg test robot with the bundled motor
# is refused before the run (exit 2, its figures, nothing written) unless --allow-undersized; run
# anyway it misses its goal, which prints warnings under the table (exit 0) and, with --strict,
# exits 3; with an adequate motor it runs clean. A shift on a 0.1 Ah pack (empty in its third
# mission, under a second to run): until empty it did what was asked (a note, --strict exits 0);
# asked for 5 missions it failed (a battery_empty warning, exit 3), without time_out or goal_missed.
# inverse on a profile beyond the supply: a warning, --strict exits 3.
amrtwin=$1
src=$2
source "$src/tests/cli/refusal_lib.sh"

cp "$src/tests/sizing/heavy_skid4.urdf" "$src/tests/sizing/big_motor_24v.yaml" "$work/"
sed -e "s#../../urdf/motors/pololu_37d_12v_50to1.yaml#$work/motor.yaml#" \
  "$src/tests/sizing/heavy_square.yaml" >"$work/heavy.yaml"
sed -e "s#../../urdf/motors/pololu_37d_12v_50to1.yaml#big_motor_24v.yaml#" \
  "$src/tests/sizing/heavy_square.yaml" >"$work/heavy_big.yaml"
fast=(--backend analytic --variant extended --no-pictures --no-feasibility)

expect_refusal undersized "motor undersized for the in-place turn" "$work/o1" \
  "$amrtwin" run "$work/heavy.yaml" --out "$work/o1" "${fast[@]}"
for want in "needs 7.085 N*m at 3.11 rad/s (30 rpm)" "stall torque 2.059 N*m" "amrtwin motor" \
  "--allow-undersized"; do
  grep -qF -- "$want" "$work/stderr" || { echo "FAIL undersized: stderr lacks '$want'"; fail=1; }
done

# Run anyway: the robot cannot turn; it drives its four 2 m legs in one straight line and ends
# 8 m from the goal (where it started).
check_run() {  # name, expected exit, command...
  local name=$1 want=$2
  shift 2
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if ((rc != want)); then echo "FAIL $name: exit $rc, expected $want"; cat "$work/stderr"; fail=1; return; fi
  echo "ok   $name (exit $rc)"
}
check_run allowed 0 "$amrtwin" run "$work/heavy.yaml" --out "$work/o2" --allow-undersized "${fast[@]}"
grep -q "^warning: heavy_square analytic:extended: goal_missed: ended 8.000 m" "$work/stdout" ||
  { echo "FAIL allowed: no goal_missed warning under the table"; cat "$work/stdout"; fail=1; }
grep -q "^warning: heavy_square: motor undersized" "$work/stderr" ||
  { echo "FAIL allowed: the sizing figures are not repeated as a warning"; fail=1; }
python3 - "$work/o2/summary.json" <<'PY' || fail=1
import json, sys
# The commanded path length is the profile's closed form: rounding only. The robot that cannot
# turn drives its four 2 m legs as one straight line: 8 m to within 1 cm (the speed loop's lag at
# the ramps).
CLOSED_FORM_M = 1e-9
DRIVEN_M = 0.01
j = json.load(open(sys.argv[1]))
kinds = {w["kind"] for w in j["verdict"]["warnings"]}
v = j["backends"]["analytic:extended"]["verdict"]
ok = (not j["verdict"]["ok"] and {"undersized_motor", "goal_missed", "motor_saturation"} <= kinds
      and j["sizing"]["undersized"] and v["achieved"]["time_s"] is None
      and abs(v["commanded"]["distance_m"] - 8.0) < CLOSED_FORM_M
      and abs(v["achieved"]["distance_m"] - 8.0) < DRIVEN_M)
if not ok:
    print("FAIL allowed: summary verdict", json.dumps(j["verdict"]), json.dumps(v))
    sys.exit(1)
print("ok   summary verdict: " + ", ".join(sorted(kinds)))
PY
check_run strict 3 "$amrtwin" run "$work/heavy.yaml" --out "$work/o3" --allow-undersized --strict "${fast[@]}"
grep -q "(--strict: exit status 3)" "$work/stdout" || { echo "FAIL strict: no notice"; fail=1; }

check_run adequate 0 "$amrtwin" run "$work/heavy_big.yaml" --out "$work/o4" --strict "${fast[@]}"
grep -q "^warning" "$work/stdout" "$work/stderr" && { echo "FAIL adequate: warnings"; fail=1; }

sed -e "s#\.\./urdf/#$src/urdf/#" -e 's/^  initial_soc: 1.0$/&\n  capacity_Ah: 0.1/' \
  "$src/worlds/shift_route_sharp.yaml" >"$work/tiny.yaml"
sed -e 's/repeat: until_empty/repeat: 5/' "$work/tiny.yaml" >"$work/tiny5.yaml"
grep -q "capacity_Ah: 0.1" "$work/tiny.yaml" && grep -q "repeat: 5" "$work/tiny5.yaml" ||
  { echo "FAIL tiny pack: the scenarios were not derived"; fail=1; }
check_run until-empty 0 "$amrtwin" run "$work/tiny.yaml" --out "$work/o5" --strict "${fast[@]}"
grep -q "^note: shift_route_sharp analytic:extended: battery_empty: the battery's charge ran out" \
  "$work/stdout" || { echo "FAIL until-empty: no battery_empty note"; cat "$work/stdout"; fail=1; }
grep -q "^warning" "$work/stdout" && { echo "FAIL until-empty: warnings"; fail=1; }
check_run five-missions 3 "$amrtwin" run "$work/tiny5.yaml" --out "$work/o6" --strict "${fast[@]}"
grep -q "^warning: shift_route_sharp analytic:extended: battery_empty: .* of the 5 asked" \
  "$work/stdout" || { echo "FAIL five-missions: no battery_empty warning"; cat "$work/stdout"; fail=1; }
grep -qE "time_out|goal_missed" "$work/stdout" && { echo "FAIL five-missions: end judged"; fail=1; }

# inverse: a profile the 12 V supply cannot drive (5 m/s) warns on the terminal, exit 0, and with
# --strict exits 3 as run does; a profile within the supply is silent.
printf 't,v,w\n0,0,0\n1,5,0\n2,5,0\n' >"$work/v5.csv"
check_run inverse-beyond 0 "$amrtwin" inverse "$work/v5.csv" --out "$work/v5o.csv"
grep -q "^warning: inverse: a motor needs .* V at its peak, beyond the 12 V supply" "$work/stderr" ||
  { echo "FAIL inverse-beyond: no supply warning"; cat "$work/stderr"; fail=1; }
check_run inverse-beyond-strict 3 "$amrtwin" inverse "$work/v5.csv" --out "$work/v5o.csv" --strict
printf 't,v,w\n0,0,0\n1,0.1,0\n2,0.1,0\n' >"$work/slow.csv"
check_run inverse-within 0 "$amrtwin" inverse "$work/slow.csv" --out "$work/slowo.csv" --strict
grep -q "warning" "$work/stderr" && { echo "FAIL inverse-within: warned"; cat "$work/stderr"; fail=1; }
exit $fail
