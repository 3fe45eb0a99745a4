#!/usr/bin/env bash
# The simulator without pictures: configures -DAMRTWIN_PICTURES=OFF in build-nopictures/ (no OSMesa,
# FFmpeg, PLplot or Assimp looked for), builds only the command line and the unit tests, with warnings as
# errors, and runs the tests that build registers (the picture tests are left out there, and
# cli.no_pictures checks what the command line says and refuses instead).
# Usage: tools/check_no_pictures.sh      (after tools/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-nopictures -DCMAKE_BUILD_TYPE=Release -DAMRTWIN_PICTURES=OFF -DAMRTWIN_WERROR=ON \
  >/dev/null
cmake --build build-nopictures -j "$(nproc)" --target amrtwin amrtwin_tests
for bin in amrtwin amrtwin_tests; do  # linked without them, not merely not called
  if ldd "build-nopictures/$bin" | grep -iE 'osmesa|plplot|assimp|avcodec|avformat|swscale'; then
    echo "check_no_pictures: $bin links a picture library (above)" >&2
    exit 1
  fi
done
ctest --test-dir build-nopictures -j "$(nproc)" --output-on-failure -E '^cli\.slurm'
