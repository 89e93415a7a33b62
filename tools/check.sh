#!/usr/bin/env bash
# The source checks, no build needed: the tree is formatted (.clang-format),
# includes go only downward through the layers and no folder holds more than
# 16 files (tools/check_layers.py), no function is over 100 lines and no
# source file over 600 (tools/check_lengths.py). Prints every violation as
# FILE:LINE: message; exits non-zero if there is any.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_packages.sh clang-format pmccabe python3 git
status=0
echo "check: clang-format"
git ls-files '*.cc' '*.h' | xargs clang-format --dry-run -Werror || status=1
echo "check: layers"
python3 tools/check_layers.py || status=1
echo "check: lengths"
python3 tools/check_lengths.py || status=1
if [ "$status" -eq 0 ]; then echo "check: all checks pass"; fi
exit "$status"
