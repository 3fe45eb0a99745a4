# Sourced by the bad-input tests: a scratch folder with a copy of the default robot and a good
# scenario beside it, and expect_refusal, which checks that a command refuses its input cleanly.
# The sourcing script sets amrtwin and src; this sets work and fail.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0

# name, expected message part, output path that must not appear, command...: exit status 2, the
# message, refused before any work ("running ..." never printed), no output and no staging.
expect_refusal() {
  local name=$1 want=$2 out=$3 bad=0
  shift 3
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if ((rc != 2)); then echo "FAIL $name: exit $rc, expected 2"; bad=1; fi
  if ! grep -qF -- "$want" "$work/stderr"; then echo "FAIL $name: stderr lacks '$want':"; cat "$work/stderr"; bad=1; fi
  if grep -q "^running " "$work/stderr"; then echo "FAIL $name: refused only after work started"; bad=1; fi
  if [[ -e $out ]] || compgen -G "$(dirname "$out")/.$(basename "$out").amrtwin-*" >/dev/null; then
    echo "FAIL $name: '$out' (or its staging) exists"; bad=1
  fi
  ((bad)) && fail=1 || echo "ok   $name"
}

cp "$src/urdf/amr_skid4.urdf" "$work/robot.urdf"
cp "$src/urdf/motors/pololu_37d_12v_50to1.yaml" "$work/motor.yaml"
sed -e 's#../urdf/amr_skid4.urdf#robot.urdf#' -e 's#../urdf/motors/pololu_37d_12v_50to1.yaml#motor.yaml#' \
  "$src/worlds/square_sharp_corners.yaml" >"$work/good.yaml"

# The line of FILE that holds TEXT (the first, or with `last` the last): a message's expected line
# is the line of what the test edited in the fixture it wrote, never a line number of a shipped
# file (which an edit of that file would move).
line_of() {
  local lines
  lines=$(grep -anF -- "$2" "$1" | cut -d: -f1)
  if [[ -z $lines ]]; then echo "line_of: '$2' is not in $1" >&2; echo "?"; return; fi
  if [[ ${3:-} == last ]]; then tail -n1 <<<"$lines"; else head -n1 <<<"$lines"; fi
}
# WANT with each {line:TEXT} replaced by the line of FILE holding TEXT, each {last:TEXT} by the
# last such line.
expand_lines() {
  local file=$1 want=$2 token which text
  while [[ $want =~ \{(line|last):([^}]*)\} ]]; do
    token=${BASH_REMATCH[0]} which=${BASH_REMATCH[1]} text=${BASH_REMATCH[2]}
    want=${want/"$token"/$(line_of "$file" "$text" "${which/line/}")}
  done
  echo "$want"
}
