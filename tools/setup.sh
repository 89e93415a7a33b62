#!/usr/bin/env bash
# Installs the Debian packages ifd needs, if any is missing, and configures
# the Release build in build/. Idempotent and quiet when all is in place.
# Used by demo.sh and test.sh; run as root (or with sudo available).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
  libceres-dev libeigen3-dev libgoogle-glog-dev libgflags-dev
  libgtest-dev libgmock-dev libyaml-cpp-dev libboost-dev
  libbenchmark-dev nlohmann-json3-dev libmuparser-dev gnuplot-nox python3)

tools/install_packages.sh "${packages[@]}"

if [ ! -f build/build.ninja ]; then
  launcher=()
  # A compiler cache, where the machine has one, makes rebuilds cheap.
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
fi
