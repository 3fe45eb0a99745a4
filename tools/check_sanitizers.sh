#!/usr/bin/env bash
# The test suite (both test binaries, the core's and the rest, and the command-line tests) under
# AddressSanitizer + UndefinedBehaviorSanitizer (every UB report fatal), in build-asan/, built with warnings as errors. Leak checking stays off: Mesa's llvmpipe keeps its JIT state until exit.
# cli.run_default (the four experiments and one again, minutes under ASan) is left to the plain build: its
# code paths are the other tests' paths.
# Usage: tools/check_sanitizers.sh      (after tools/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 -g1, as AddressSanitizer's documentation advises: line tables for the reports' stack traces
# and less to compile and link than -O2 -g (CI time).
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DAMRTWIN_SANITIZE=ON -DAMRTWIN_WERROR=ON >/dev/null
cmake --build build-asan -j "$(nproc)" --target amrtwin amrtwin_tests amrtwin_core_tests
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan -j "$(nproc)" --output-on-failure -E '^cli\.run_default$|^cli\.slurm'
