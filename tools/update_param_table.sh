#!/usr/bin/env bash
# Regenerates the scenario table of docs/scenarios.md from the parameter registry (amrtwin params --markdown),
# between its markers. The test cli.param_registry fails while the committed table differs.
# Usage: tools/update_param_table.sh [AMRTWIN]   (default: build/amrtwin)
set -euo pipefail
cd "$(dirname "$0")/.."
amrtwin=${1:-build/amrtwin}
table=$("$amrtwin" params --markdown)
python3 - "$table" <<'PY'
import sys
begin, end = "<!-- params:begin (amrtwin params --markdown) -->", "<!-- params:end -->"
text = open("docs/scenarios.md", encoding="utf-8").read()
head, rest = text.split(begin, 1)
tail = rest.split(end, 1)[1]
open("docs/scenarios.md", "w", encoding="utf-8").write(head + begin + "\n" + sys.argv[1] + "\n" + end + tail)
PY
