#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ in the sanitizer build (clang, ASan +
# UBSan, build-sanitize/, tools/sanitize.sh) and runs each for a bounded
# time, as many at once as there are cores.
#   tools/fuzz.sh [SECONDS [TARGET...]]   (default 60 s per target; targets
#                                          aircraft_yaml csv flight_record
#                                          maneuver_file, the CI set)
# Each target starts from its seed corpus fuzz/corpus/<target>/ (read only;
# new inputs go to build-sanitize/corpus/<target>/) with its dictionary. Prints
# the executions and the result per target; exits non-zero if any target
# found a crash (the reproducer is in build-sanitize/artifacts/<target>/).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
targets=(aircraft_yaml csv flight_record maneuver_file)
if (($# > 1)); then targets=("${@:2}"); fi
tools/sanitize.sh --configure  # the sanitizer build serves the fuzzers
cmake --build build-sanitize --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# One target's run; its result line, and its log's tail on a crash.
fuzz_one() {
  local target=$1 status=0
  local corpus="build-sanitize/corpus/$target"
  local artifacts="build-sanitize/artifacts/$target"
  local log="build-sanitize/fuzz_$target.log"
  mkdir -p "$corpus" "$artifacts"
  "build-sanitize/bin/fuzz_$target" -max_total_time="$seconds" \
    -print_final_stats=1 -dict="fuzz/$target.dict" -max_len=65536 \
    -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artifacts/" \
    "$corpus" "fuzz/corpus/$target" >"$log" 2>&1 || status=$?
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if [ "$status" -eq 0 ]; then
    echo "fuzz: $target: ${runs:-?} executions in ${seconds} s, no crash"
  else
    echo "fuzz: $target: FAILED after ${runs:-?} executions (exit $status);" \
      "see $log and $artifacts/"
    tail -n 40 "$log"
  fi
  return "$status"
}

failed=0
jobs=$(nproc)
pids=()
for target in "${targets[@]}"; do
  fuzz_one "$target" &
  pids+=($!)
  if ((${#pids[@]} >= jobs)); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
exit "$failed"
