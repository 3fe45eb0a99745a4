#!/usr/bin/env bash
# The core's test binary links none of the adapters' libraries: Bullet, OSMesa/GL, PLplot, Assimp,
# FFmpeg (libav*, libsw*), urdfdom, Ceres, libmosquitto, shared or static; exit 1 naming what.
# Usage: tests/core_links.sh BUILD/tests/amrtwin_core_tests
set -euo pipefail
bin=$1
if linked=$(ldd "$bin" | grep -E 'Bullet|OSMesa|libGL(X)?\.|libOpenGL|plplot|assimp|avcodec|avformat|avutil|swscale|urdfdom|ceres|mosquitto'); then
  echo "core_links: $bin links an adapter's library:" >&2
  echo "$linked" >&2
  exit 1
fi
# ... nor holds their code statically: a symbol of each library's API.
if held=$(nm -C "$bin" | grep -E 'btMultiBody|OSMesa|c_plinit|Assimp::|avcodec_|urdf::|ceres::|mosquitto_' | head -5) &&
  [[ -n $held ]]; then
  echo "core_links: $bin holds an adapter library's code:" >&2
  echo "$held" >&2
  exit 1
fi
echo "core_links: $bin links only: $(ldd "$bin" | awk '{print $1}' | tr '\n' ' ')"
