#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan) in their
# own build folder, build-fuzz/, and runs each for a bounded time.
#   tools/fuzz.sh [SECONDS [TARGET...]]   (default 60 s per target; targets
#                                          aircraft_yaml csv flight_record
#                                          maneuver_file, the CI set)
# Each target starts from its seed corpus fuzz/corpus/<target>/ (read only;
# new inputs go to build-fuzz/corpus/<target>/) with its dictionary. Prints
# the executions and the result per target; exits non-zero if any target
# found a crash (the reproducer is in build-fuzz/artifacts/<target>/).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
targets=(aircraft_yaml csv flight_record maneuver_file)
if (($# > 1)); then targets=("${@:2}"); fi
cxx="${IFD_FUZZ_CXX:-$(command -v clang++-14 || command -v clang++)}"

tools/setup.sh  # the libraries (and the normal build's configuration)
if [ ! -f build-fuzz/build.ninja ]; then
  launcher=()
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" \
    -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DIFD_BUILD_FUZZERS=ON -DIFD_BUILD_TESTS=OFF -DIFD_BUILD_BENCHMARKS=OFF \
    >/dev/null
fi
cmake --build build-fuzz --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=0
for target in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$target"
  artifacts="build-fuzz/artifacts/$target"
  log="build-fuzz/fuzz_$target.log"
  mkdir -p "$corpus" "$artifacts"
  status=0
  "build-fuzz/bin/fuzz_$target" -max_total_time="$seconds" \
    -print_final_stats=1 -dict="fuzz/$target.dict" -max_len=65536 \
    -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artifacts/" \
    "$corpus" "fuzz/corpus/$target" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if [ "$status" -eq 0 ]; then
    echo "fuzz: $target: ${runs:-?} executions in ${seconds} s, no crash"
  else
    echo "fuzz: $target: FAILED after ${runs:-?} executions (exit $status);" \
      "see $log and $artifacts/"
    tail -n 40 "$log"
    failed=1
  fi
done
exit "$failed"
