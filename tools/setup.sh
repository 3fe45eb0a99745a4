#!/usr/bin/env bash
# Installs every Debian 12 package amrtwin needs, then configures and builds it in build/.
# Usage: tools/setup.sh            (as root, or with sudo available)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config python3
  python3-yaml           # tests/cli/param_registry.py reads worlds/*.yaml
  libeigen3-dev          # linear algebra
  libbullet-dev          # contact physics (Featherstone multibody)
  liburdfdom-dev         # URDF parsing
  libosmesa6-dev         # offscreen rendering, no display, no GPU
  libcli11-dev           # command line
  libtinyxml-dev         # URDF line numbers in errors (urdfdom parses with it too)
  catch2                 # tests
  nlohmann-json3-dev     # summary.json, params
  libyaml-cpp-dev        # worlds/*.yaml, with line numbers in errors
  libpng-dev             # PNG encoding
  libassimp-dev          # mesh visuals in URDFs (STL, OBJ, DAE)
  libplplot-dev          # charts
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev  # the runs' videos (src/video/ only; libx264 H.264)
  chromium               # tests/cli/video_in_browser.sh: the report's video loads in a browser
  libceres-dev           # calibrate: nonlinear least squares (src/calibrate/ only)
  plplot-driver-cairo    # PLplot's anti-aliased PNG output
  fonts-dejavu-core      # the charts' font
  slurm-wlm munge        # tools/slurm/ and its test on a single-node Slurm
  libmosquitto-dev       # amrtwin vehicle: the MQTT client library (src/vehicle/mqtt_client.cpp)
  mosquitto              # the MQTT broker tests/cli/vehicle_mqtt.sh starts on 127.0.0.1
  mosquitto-clients      # mosquitto_pub/_sub: that test's scripted master control
  python3-jsonschema     # that test validates every message against the VDA 5050 schemas
)

tools/install_packages.sh "${packages[@]}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
