#!/usr/bin/env bash
# tools/check_layers.sh on small trees of its own: a tree as drawn passes; an include against the
# drawing (up a layer, sideways to a sibling, a library outside its adapter) and a folder the
# drawing lacks each fail, naming the file and line.
# Usage: tests/tools/check_layers.sh
set -euo pipefail
check=$(cd "$(dirname "$0")/../.." && pwd)/tools/check_layers.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/docs" "$tmp/src/top" "$tmp/src/left" "$tmp/src/right" "$tmp/src/base"
cat >"$tmp/docs/ARCHITECTURE.md" <<'DOC'
<!-- check_layers: folders -->
```text
# folder  builds on
top       left right
left      base
right     base
base
```
<!-- check_layers: libraries -->
```text
right/    fancy/
```
DOC
echo '#include "left/l.h"' >"$tmp/src/top/t.h"
echo '#include "base/b.h"' >>"$tmp/src/top/t.h"  # through left: allowed
echo '#include "base/b.h"' >"$tmp/src/left/l.h"
printf '#include <fancy/f.h>\n#include "r2.h"\n' >"$tmp/src/right/r.h"
echo '#include <vector>' >"$tmp/src/base/b.h"
fail() { echo "FAIL: $*"; exit 1; }
"$check" "$tmp" >"$tmp/out" || fail "the drawn tree is refused: $(cat "$tmp/out")"
# $1: file, $2: line to add, $3: what the refusal must say.
refused() {
  cp "$tmp/src/$1" "$tmp/saved"
  echo "$2" >>"$tmp/src/$1"
  if "$check" "$tmp" >"$tmp/out"; then fail "$2 in $1 passed"; fi
  grep -qF "$3" "$tmp/out" || fail "$2 in $1: expected '$3', got: $(cat "$tmp/out")"
  mv "$tmp/saved" "$tmp/src/$1"
}
refused base/b.h '#include "left/l.h"' "src/base/b.h:2: base/ includes left/"
refused left/l.h '#include "right/r.h"' "src/left/l.h:2: left/ includes right/"
refused left/l.h '#include <fancy/g.h>' "src/left/l.h:2: includes <fancy/...>, which only src/right/"
"$check" "$tmp" >/dev/null || fail "the tree restored is refused"
mkdir "$tmp/src/stray"
if "$check" "$tmp" >"$tmp/out"; then fail "a folder not drawn passed"; fi
grep -qF "src/stray: not in" "$tmp/out" || fail "stray folder: $(cat "$tmp/out")"
echo "check_layers: 5 trees, each as expected"
