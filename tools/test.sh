#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the whole test suite
# with ctest. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake --build build --parallel "$(nproc)"
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
