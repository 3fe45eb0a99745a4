#!/usr/bin/env bash
# The simulator without pictures: configures -DAMRTWIN_PICTURES=OFF in build-nopictures/ (no OSMesa,
# FFmpeg, PLplot or Assimp looked for), builds only the command line and the two test binaries (the
# core's, amrtwin_core_tests, and the rest, amrtwin_tests), with warnings as errors, checks that none
# links a picture library, and runs the tests that build registers (the picture tests are left out
# there, and cli.no_pictures checks what the command line says and refuses instead).
# Usage: tools/check_no_pictures.sh      (after tools/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
# Without link-time optimisation: this build checks what compiles, links and passes, and LTO's
# link of the test binary is most of its time.
cmake -S . -B build-nopictures -DCMAKE_BUILD_TYPE=Release -DAMRTWIN_PICTURES=OFF -DAMRTWIN_WERROR=ON \
  -DCMAKE_INTERPROCEDURAL_OPTIMIZATION=OFF >/dev/null
cmake --build build-nopictures -j "$(nproc)" --target amrtwin amrtwin_tests amrtwin_core_tests
# Linked without them, not merely not called (a binary not where it is looked for fails too).
for bin in amrtwin tests/amrtwin_tests tests/amrtwin_core_tests; do
  [[ -x build-nopictures/$bin ]] || { echo "check_no_pictures: build-nopictures/$bin not built" >&2; exit 1; }
  if ldd "build-nopictures/$bin" | grep -iE 'osmesa|plplot|assimp|avcodec|avformat|swscale'; then
    echo "check_no_pictures: $bin links a picture library (above)" >&2
    exit 1
  fi
done
ctest --test-dir build-nopictures -j "$(nproc)" --output-on-failure -E '^cli\.slurm'
