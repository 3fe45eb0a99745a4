#!/usr/bin/env bash
# The command line refuses bad input: a message naming the file, line and field; a non-zero exit;
# and no output folder or file, not even a half-written one.
set -u
amrtwin=$1 src=$2
source "$(dirname "$0")/refusal_lib.sh"

expect_refusal missing-file "no/such.yaml: expected an existing, readable file" "$work/out1" \
  "$amrtwin" run "$work/no/such.yaml" --out "$work/out1"

sed 's/  v_max_m_s: 0.3/  v_mx_m_s: 0.3/' "$work/good.yaml" >"$work/unknown.yaml"
expect_refusal unknown-key "unknown.yaml:$(line_of "$work/unknown.yaml" v_mx_m_s): 'limits.v_mx_m_s'" "$work/out2" \
  "$amrtwin" run "$work/unknown.yaml" --out "$work/out2"

sed 's/  a_max_m_s2: 0.5/  a_max_m_s2: nan/' "$work/good.yaml" >"$work/nan.yaml"
expect_refusal nan "nan.yaml:$(line_of "$work/nan.yaml" 'a_max_m_s2: nan'): 'limits.a_max_m_s2': expected a number, got 'nan'" "$work/out3" \
  "$amrtwin" run "$work/nan.yaml" --out "$work/out3"

sed 's/<mass value="0.4"\/>/<mass value="-0.4"\/>/' "$work/robot.urdf" >"$work/neg.urdf"
sed 's#robot.urdf#neg.urdf#' "$work/good.yaml" >"$work/neg.yaml"
expect_refusal negative-mass "neg.urdf:$(line_of "$work/neg.urdf" '<mass value="-0.4"/>'): '<mass value=...>': expected a value in (0, 10000] kg" "$work/out4" \
  "$amrtwin" run "$work/neg.yaml" --out "$work/out4"

sed 's#</robot>#</robt>#' "$work/robot.urdf" >"$work/bad.urdf"
sed 's#robot.urdf#bad.urdf#' "$work/good.yaml" >"$work/bad.yaml"
expect_refusal malformed-urdf "bad.urdf:" "$work/out5" "$amrtwin" run "$work/bad.yaml" --out "$work/out5"

# robot.drive (after robot.motor): per_wheel or per_side, nothing else.
sed 's#  motor: motor.yaml#  motor: motor.yaml\n  drive: per_axle#' "$work/good.yaml" >"$work/drive.yaml"
expect_refusal bad-drive "drive.yaml:$(line_of "$work/drive.yaml" 'drive: per_axle'): 'robot.drive': expected one of per_wheel | per_side, got 'per_axle'" \
  "$work/out7" "$amrtwin" run "$work/drive.yaml" --out "$work/out7"

# One good scenario and one bad: the good one must not be written either.
expect_refusal good-and-bad "unknown.yaml:$(line_of "$work/unknown.yaml" v_mx_m_s)" "$work/out6" \
  "$amrtwin" run "$work/good.yaml" "$work/unknown.yaml" --out "$work/out6"

printf 't,v,w\n0,0,0\n0.2,0.1,0\n0.1,0.2,0\n' >"$work/back.csv"
expect_refusal non-increasing-time "back.csv:4: 't': expected time strictly increasing" "$work/inv.csv" \
  "$amrtwin" inverse "$work/back.csv" --out "$work/inv.csv"

# A failed run leaves an earlier good result in place.
"$amrtwin" run "$work/good.yaml" --out "$work/keep" >/dev/null || { echo "FAIL good run"; fail=1; }
"$amrtwin" run "$work/unknown.yaml" --out "$work/keep" >/dev/null 2>&1
[[ -f $work/keep/summary.json ]] && echo "ok   earlier-result-kept" || { echo "FAIL earlier result lost"; fail=1; }
exit $fail
