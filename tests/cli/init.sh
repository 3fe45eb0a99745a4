#!/usr/bin/env bash
# `amrtwin init`: a scenario for the default URDF and for the Husky-like package (its package
# path resolved into the scenario) and for a motor that needs a shorter time step, that `amrtwin
# run` accepts without further flags (analytic backend: seconds); a URDF given to `run` refused with a pointer to `init`.
# Issue 31: the bullet3 Husky's square scaled to it, its drive from <transmission> tags, its
# limits from the model's feasibility search; per_side from chained tags; a CoM behind the rear
# axle and a motor too weak for either square refused. About 4 s of CPU (init runs the model's
# search and one physics run).
set -eu
amrtwin=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mkdir robot && cp "$src/urdf/amr_skid4.urdf" robot/
"$amrtwin" init --urdf robot/amr_skid4.urdf --out mine/skid4.yaml >out 2>err ||
  { echo "init (default URDF) failed: $(cat err)"; exit 1; }
grep -q "^  urdf: ../robot/amr_skid4.urdf$" mine/skid4.yaml ||
  { echo "urdf path not relative to the scenario:"; cat mine/skid4.yaml; exit 1; }
grep -q "^  motor: <embedded>/urdf/motors/" mine/skid4.yaml
"$amrtwin" run mine/skid4.yaml --backend analytic --no-pictures --no-feasibility --out run1 >out 2>err ||
  { echo "run of the init scenario failed: $(cat err)"; cat mine/skid4.yaml; exit 1; }
husky=$src/tests/urdf/husky_like/husky_description
"$amrtwin" init --urdf "$husky/urdf/husky.urdf" --package-path "husky_description=$husky" \
  --out husky.yaml >out 2>err || { echo "init (husky) failed: $(cat err)"; exit 1; }
grep -q "^    husky_description: " husky.yaml || { echo "no package path:"; cat husky.yaml; exit 1; }
"$amrtwin" run husky.yaml --backend analytic --no-pictures --no-feasibility --out run2 >out 2>err ||
  { echo "run of the husky scenario failed: $(cat err)"; cat husky.yaml; exit 1; }
# A motor whose speed loop is faster than the default step (the 48 V maxon on the default robot:
# dt <= 0.00028 s): init writes the step its own check accepts, and run takes it.
"$amrtwin" init --urdf robot/amr_skid4.urdf --motor "$src/urdf/motors/maxon_re40_48v_gp52c_53to1.yaml" \
  --out fast.yaml >out 2>err || { echo "init (48 V motor) failed: $(cat err)"; exit 1; }
grep -q "^  dt_s: 0.00028 " fast.yaml || { echo "no shorter time step:"; cat fast.yaml; exit 1; }
"$amrtwin" run fast.yaml --backend analytic --no-pictures --no-feasibility --out run4 >out 2>err ||
  { echo "run of the 48 V scenario failed: $(cat err)"; exit 1; }
# Without the step, run says the default is meant.
sed -i '/^sim:/d; /^  dt_s:/d' fast.yaml
rc=0
"$amrtwin" run fast.yaml --backend analytic --no-pictures --out run5 >/dev/null 2>err || rc=$?
[[ $rc == 2 ]] && grep -q "the default: the file does not set sim.dt_s" err ||
  { echo "default step: exit $rc, $(cat err)"; exit 1; }
# Its own file again: replaced. A file the user wrote: refused, untouched.
"$amrtwin" init --urdf robot/amr_skid4.urdf --out mine/skid4.yaml >/dev/null 2>&1 ||
  { echo "init did not replace its own scenario"; exit 1; }
# Its own file edited since: refused (exit 2), the edit kept; --overwrite replaces it.
sed -i 's/^  v_max_m_s: .*/  v_max_m_s: 0.123/' mine/skid4.yaml
grep -q "v_max_m_s: 0.123" mine/skid4.yaml || { echo "the test's edit did not apply"; exit 1; }
rc=0
"$amrtwin" init --urdf robot/amr_skid4.urdf --out mine/skid4.yaml >/dev/null 2>err || rc=$?
[[ $rc == 2 ]] && grep -q "edited since" err && grep -q "v_max_m_s: 0.123" mine/skid4.yaml ||
  { echo "edited scenario: exit $rc, $(cat err)"; exit 1; }
"$amrtwin" init --urdf robot/amr_skid4.urdf --out mine/skid4.yaml --overwrite >/dev/null 2>&1 &&
  ! grep -q "v_max_m_s: 0.123" mine/skid4.yaml || { echo "--overwrite kept the edit"; exit 1; }
echo "name: mine" >theirs.yaml
rc=0
"$amrtwin" init --urdf "$src/urdf/amr_skid4.urdf" --out theirs.yaml >/dev/null 2>err || rc=$?
[[ $rc == 2 ]] && test "$(cat theirs.yaml)" = "name: mine" || { echo "foreign file: exit $rc"; exit 1; }
# A URDF where a scenario belongs: refused, and the message says what to do.
rc=0
"$amrtwin" run "$src/urdf/amr_skid4.urdf" --out run3 >/dev/null 2>err || rc=$?
[[ $rc == 2 ]] && grep -q "amrtwin init --urdf" err || { echo "URDF to run: exit $rc, $(cat err)"; exit 1; }
# Issue 31 item 1: the scenario fits the robot. The Husky as bullet3 ships it: a square of three
# body lengths (2a + 2R = 0.8675 m: 2.7 m) a side, the drive from its <transmission> tags (an
# actuator a wheel), the limits from the model's feasibility search said in a comment, and `run`
# accepts it as written.
h=$src/tests/data/robots/husky
"$amrtwin" init --urdf "$h/husky.urdf" --out bullet_husky.yaml >out 2>err ||
  { echo "init (bullet3 husky) failed: $(cat err)"; exit 1; }
grep -q "^  waypoints_m: \[\[0, 0\], \[2.7, 0\], \[2.7, 2.7\], \[0, 2.7\], \[0, 0\]\]" bullet_husky.yaml ||
  { echo "the square is not scaled to the Husky:"; cat bullet_husky.yaml; exit 1; }
grep -q "^  drive: per_wheel   # an actuator of its own on each wheel: the URDF's <transmission> tags (lines " \
  bullet_husky.yaml || { echo "drive not from <transmission>:"; cat bullet_husky.yaml; exit 1; }
grep -q "^# limits: 0.8 x the fastest the model's feasibility search passes (.*rounded down to two digits" \
  bullet_husky.yaml || { echo "no limits comment:"; cat bullet_husky.yaml; exit 1; }
grep -q "^# contact physics at these limits (one run at init): " bullet_husky.yaml ||
  { echo "no physics note:"; cat bullet_husky.yaml; exit 1; }
"$amrtwin" run bullet_husky.yaml --backend analytic --no-pictures --no-feasibility --out run6 >out 2>err ||
  { echo "run of the bullet3 husky scenario failed: $(cat err)"; cat bullet_husky.yaml; exit 1; }
# One actuator a side on both of its wheels: per_side. No <transmission>: a stated choice.
sed 's#</robot>#<transmission name="left"><joint name="wheel_fl_joint"/><joint name="wheel_rl_joint"/><actuator name="left_motor"/></transmission><transmission name="right"><joint name="wheel_fr_joint"/><joint name="wheel_rr_joint"/><actuator name="right_motor"/></transmission></robot>#' \
  robot/amr_skid4.urdf >robot/chained.urdf
"$amrtwin" init --urdf robot/chained.urdf --out chained.yaml >out 2>err ||
  { echo "init (chained) failed: $(cat err)"; exit 1; }
grep -q "^  drive: per_side   # one actuator a side on both its wheels: the URDF's <transmission>" chained.yaml ||
  { echo "not per_side:"; cat chained.yaml; exit 1; }
grep -q "^  drive: per_wheel   # the URDF has no <transmission> for the wheel joints; chosen: " mine/skid4.yaml ||
  { echo "no stated drive choice:"; cat mine/skid4.yaml; exit 1; }
# Bad input: the centre of mass behind the rear axle (the wheels moved 0.3 m forward of the base
# frame, the chassis left where it was): refused naming the CoM, nothing written.
sed -e 's#origin xyz="0.10 \(-\?0.14\) 0"#origin xyz="0.40 \1 0"#' \
    -e 's#origin xyz="-0.10 \(-\?0.14\) 0"#origin xyz="0.20 \1 0"#' robot/amr_skid4.urdf >robot/tail_heavy.urdf
grep -q 'origin xyz="0.20 -0.14 0"' robot/tail_heavy.urdf || { echo "the test's edit did not apply"; exit 1; }
rc=0
"$amrtwin" init --urdf robot/tail_heavy.urdf --out tail.yaml >out 2>err || rc=$?
[[ $rc == 2 ]] && grep -q "centre of mass inside the wheel footprint" err && [[ ! -e tail.yaml ]] ||
  { echo "CoM outside the wheels: exit $rc, $(cat err)"; exit 1; }
# A motor that cannot move the Husky around either square (sharp or smooth) at 0.05 x: refused
# with what stops it, nothing written.
rc=0
"$amrtwin" init --urdf "$h/husky.urdf" --motor "$src/urdf/motors/pololu_37d_12v_50to1.yaml" \
  --out weak.yaml >out 2>err || rc=$?
[[ $rc == 2 ]] && grep -q "around a square (sharp or smooth) at 0.05 x" err && [[ ! -e weak.yaml ]] ||
  { echo "too weak a motor: exit $rc, $(cat err)"; exit 1; }
