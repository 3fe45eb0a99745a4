#!/usr/bin/env bash
# Checks every #include in src/ against what docs/ARCHITECTURE.md draws; exit 1 at any other.
# Two tables there, each a ```text block under its marker line, are the rules:
# - "<!-- check_layers: folders -->": one line a folder of src/, `folder  other…`: the folders it
#   builds on. A folder may include itself, those, and whatever those may include (the closure),
#   nothing else; a folder of src/ not in the table, or one the table names but src/ lacks, fails.
# - "<!-- check_layers: libraries -->": `owner  header…`: the third-party headers (the start of
#   `#include <...>`) that only the owner (a folder of src/ with a trailing /, or one file) includes.
# Usage: tools/check_layers.sh [ROOT]   (ROOT: the tree to check, the repository's by default; the
# ctest tools.check_layers runs it on small trees of its own)
set -euo pipefail
root=${1:-"$(dirname "$0")/.."}
cd "$root"
doc=docs/ARCHITECTURE.md
# The lines of the ```text block after the marker $1, comments and blank lines dropped.
table() {
  awk -v mark="<!-- check_layers: $1 -->" '
    $0 == mark { found = 1; next }
    found && /^```/ { if (inside) exit; inside = 1; next }
    inside && !/^#/ && NF' "$doc"
}
declare -A below=() allowed=()
while read -r folder rest; do
  below[$folder]=$rest
done < <(table folders)
((${#below[@]})) || { echo "$doc: no table under <!-- check_layers: folders -->"; exit 1; }
bad=0
for folder in "${!below[@]}"; do
  [[ -d src/$folder ]] || { echo "$doc: folder $folder is drawn but src/$folder does not exist"; bad=1; }
done
for dir in src/*/; do
  dir=${dir#src/}
  dir=${dir%/}
  [[ -v below[$dir] ]] || { echo "src/$dir: not in $doc's folder table"; bad=1; }
done
# allowed[f]: " f a b … " — f and the closure of what it is drawn above.
closure() {
  local f=$1 seen=" $1 " todo=(${below[$1]}) next
  while ((${#todo[@]})); do
    next=${todo[0]}
    todo=("${todo[@]:1}")
    [[ $seen == *" $next "* ]] && continue
    seen+="$next "
    [[ -v below[$next] ]] || { echo "$doc: $f is drawn above $next, which is not in the table"; bad=1; continue; }
    todo+=(${below[$next]})
  done
  allowed[$f]=$seen
}
for folder in "${!below[@]}"; do closure "$folder"; done
while IFS=: read -r file line text; do
  from=${file#src/}
  from=${from%%/*}
  to=${text#*\"}
  [[ $to == */* ]] || continue  # a file beside it, by its bare name
  to=${to%%/*}
  [[ -v allowed[$from] ]] || continue  # reported above
  if [[ ${allowed[$from]} != *" $to "* ]]; then
    echo "$file:$line: $from/ includes $to/, which $doc does not draw below it"
    bad=1
  fi
done < <(grep -rn '#include "' src)
while read -r owner headers; do
  for h in $headers; do
    while IFS=: read -r file line _; do
      [[ $file == src/$owner* ]] && continue
      echo "$file:$line: includes <$h...>, which only src/$owner includes ($doc)"
      bad=1
    done < <(grep -rn "#include <$h" src || true)
  done
done < <(table libraries)
exit $bad
