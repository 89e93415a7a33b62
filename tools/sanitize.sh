#!/usr/bin/env bash
# The test suite built with clang's AddressSanitizer + UndefinedBehavior-
# Sanitizer (-fsanitize=address,undefined, no recovery, -O1, line tables) in
# its own build folder, build-sanitize/, then run. The same build holds the
# libFuzzer targets of fuzz/ (tools/fuzz.sh runs them).
#   tools/sanitize.sh               the tests, less those listed in
#                                   tools/sanitize_slow_tests.txt
#   tools/sanitize.sh --all         every test
#   tools/sanitize.sh --configure   only install and configure build-sanitize/
#   tools/sanitize.sh TARGET...     only these test executables (ifd_io_tests)
# The listed tests are six whole solves that take 35-100 s each under the
# sanitizers (their code runs, instrumented, in the other tests too); every
# test, those included, runs in the Release build (tools/test.sh). Any
# sanitizer report fails the run (halt_on_error, no recovery).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh  # the libraries (and the normal build's configuration)
tools/install_packages.sh clang libclang-rt-dev
if [ ! -f build-sanitize/build.ninja ]; then
  launcher=()
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
  flags+=" -fno-omit-frame-pointer -gline-tables-only"
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" \
    -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DIFD_BUILD_FUZZERS=ON -DIFD_BUILD_TOOLS=OFF -DIFD_BUILD_BENCHMARKS=OFF \
    "${launcher[@]}" >/dev/null
fi
if [ "${1:-}" = "--configure" ]; then exit 0; fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
jobs="$(nproc)"
if (($#)) && [ "$1" != "--all" ]; then
  cmake --build build-sanitize --parallel "$jobs" --target ifd "$@"
  for target in "$@"; do
    echo "sanitize: $target"
    "build-sanitize/bin/$target" --gtest_brief=1
  done
  echo "sanitize: no sanitizer report, all tests passed"
  exit 0
fi
cmake --build build-sanitize --parallel "$jobs"
# The install test (label "install") builds examples/ against the
# installed libraries with the plain compiler flags, which cannot link the
# instrumented libraries; it is a packaging test and runs in tools/test.sh.
exclude=()
if [ "${1:-}" != "--all" ]; then
  # Each listed name is a prefix (ctest names of parameterized tests go on
  # with "  # GetParam() = ..."); each must pick exactly one test.
  names=$(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' tools/sanitize_slow_tests.txt)
  listed=$(echo "$names" | wc -l)
  exclude=(-E "$(echo "$names" | awk '{printf "%s^%s", (NR > 1 ? "|" : ""), $1}')")
  count() { ctest --test-dir build-sanitize -N -LE install "$@" | sed -n 's/^Total Tests: //p'; }
  all=$(count)
  kept=$(count "${exclude[@]}")
  if ((all - kept != listed)); then
    echo "sanitize: tools/sanitize_slow_tests.txt lists $listed tests but picks" \
      "$((all - kept)) of the $all; a name is stale or a prefix of another" >&2
    exit 1
  fi
  echo "sanitize: $kept tests; the $listed of tools/sanitize_slow_tests.txt run in Release only"
fi
ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" -LE install \
  "${exclude[@]}"
echo "sanitize: no sanitizer report, all tests passed"
