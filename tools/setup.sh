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

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ ! -f build/build.ninja ]; then
  launcher=()
  # A compiler cache, where the machine has one, makes rebuilds cheap.
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
fi
