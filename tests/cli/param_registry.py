#!/usr/bin/env python3
"""The parameter registry against what ships: the scenario table of docs/scenarios.md is the one
`amrtwin params --markdown` generates (between its markers), and every scenario key the shipped
worlds/, the README and docs/ use is a registered name. Takes well under a second.

Usage: param_registry.py AMRTWIN SOURCE_DIR"""
import glob, json, os, re, subprocess, sys

import yaml

amrtwin, src = sys.argv[1], sys.argv[2]
BEGIN, END = "<!-- params:begin (amrtwin params --markdown) -->", "<!-- params:end -->"
failures = []


def run(*args):
    return subprocess.run([amrtwin, *args], check=True, capture_output=True, text=True).stdout


registry = json.loads(run("params", "--list", "--json"))
names = {e["name"] for e in registry}
if not all(e.get("unit") is not None and "default" in e for e in registry):
    failures.append("an entry without a unit or default")

# 1. The manual's table is generated.
TABLE = "docs/scenarios.md"
table_page = open(os.path.join(src, TABLE), encoding="utf-8").read()
if BEGIN not in table_page or END not in table_page:
    failures.append(f"{TABLE}: the markers {BEGIN} ... {END} are missing")
else:
    committed = table_page.split(BEGIN, 1)[1].split(END, 1)[0].strip("\n") + "\n"
    if committed != run("params", "--markdown"):
        failures.append(f"{TABLE}: the scenario table differs from `amrtwin params --markdown`"
                        " (regenerate it: tools/update_param_table.sh)")


# 2. Every key a shipped scenario, the README or a page of docs/ uses is registered.
def keys(node, prefix):
    """The dotted keys of a mapping, down to the registered ones (their values are theirs)."""
    for k, v in node.items():
        path = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, dict) and path not in names:
            yield from keys(v, path)
        else:
            yield path


used = {}
for f in sorted(glob.glob(os.path.join(src, "worlds", "*.yaml"))):
    for k in keys(yaml.safe_load(open(f, encoding="utf-8")) or {}, ""):
        used.setdefault(k, os.path.relpath(f, src))
# Snippets in the README and docs/: `section: {key: value, key, ...}`; the keys at the top level
# of the braces.
pages = ["README.md"] + sorted(os.path.relpath(f, src) for f in glob.glob(os.path.join(src, "docs", "*.md")))
snippet_lines = [(f"{page}:{n}", line) for page in pages
                 for n, line in enumerate(open(os.path.join(src, page), encoding="utf-8").read().splitlines(), 1)]
for where_line, line in snippet_lines:
    for section, body in re.findall(r"`([a-z_]+): \{([^`]*)\}`", line):
        depth, in_value, token, tops = 0, False, "", []
        for ch in body + ",":
            if ch in "{[":
                depth += 1
            elif ch in "}]":
                depth -= 1
            elif depth == 0 and ch in ":,":
                if not in_value:
                    tops.append(token.strip())
                in_value, token = ch == ":", ""
                continue
            if depth == 0 and not in_value:
                token += ch
        tops = [t for t in tops if re.fullmatch(r"[A-Za-z_0-9]+", t)]
        for k in tops:
            used.setdefault(f"{section}.{k}", where_line)
for k, where in sorted(used.items()):
    if k not in names:
        failures.append(f"{where}: '{k}' is not a scenario key of the registry")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"{len(registry)} registry entries; {len(used)} keys used in worlds/, the README and docs/, all registered")
