#!/usr/bin/env bash
# The test suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (gcc, -fsanitize=address,undefined -fno-omit-frame-pointer, -O1 -g) in its
# own build folder, build-sanitize/, then run.
#   tools/sanitize.sh                 every test, through ctest
#   tools/sanitize.sh TARGET...       only these test executables (and ifd)
# Any sanitizer report fails the run (halt_on_error, no recovery).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh  # the libraries (and the normal build's configuration)
if [ ! -f build-sanitize/build.ninja ]; then
  launcher=()
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DIFD_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
jobs="$(nproc)"
if (($#)); then
  cmake --build build-sanitize --parallel "$jobs" --target ifd "$@"
  for target in "$@"; do
    echo "sanitize: $target"
    "build-sanitize/bin/$target" --gtest_brief=1
  done
else
  cmake --build build-sanitize --parallel "$jobs"
  # The install test (label "install") builds examples/ against the
  # installed libraries with the plain compiler flags, which cannot link the
  # instrumented libraries; it is a packaging test and runs in tools/test.sh.
  ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" -LE install
fi
echo "sanitize: no sanitizer report, all tests passed"
