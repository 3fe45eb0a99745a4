#!/usr/bin/env bash
# Checks that every C++ file of the project is formatted as .clang-format says (clang-format 14).
# Usage: tools/check_format.sh          (tools/check_format.sh --fix rewrites the files)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_packages.sh clang-format
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [[ ${1:-} == --fix ]]; then
  clang-format -i "${files[@]}"
else
  clang-format --dry-run -Werror "${files[@]}"
fi
