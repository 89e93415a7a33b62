#!/usr/bin/env bash
# The installed package end to end, run by ctest (test
# install_example, tests/CMakeLists.txt):
#  1. cmake --install the build into a fresh temporary prefix;
#  2. configure examples/ out of tree against it (find_package(ifd) through
#     CMAKE_PREFIX_PATH, the build's generator, compiler and launcher), build
#     it warning-free and run it: its own maneuver and residual type, solved
#     for the installed A-4D (exit 0 only if converged and checked), and the
#     residual's tests on the installed contract check (ifd::testing);
#  3. run the installed ifd --problem=trim, which must find its default
#     aircraft in <prefix>/share/ifd from its own location, also after the
#     prefix is moved, and must honour IFD_DATA_DIR.
# Everything happens in its own temporary directory (removed at exit), so it
# runs beside the other tests under ctest --parallel.
#   install_test.sh BUILD_DIR SOURCE_DIR GENERATOR CONFIG [CMAKE_ARG...]
set -euo pipefail
build_dir=$1 source_dir=$2 generator=$3 config=$4
shift 4

work=$(mktemp -d "${TMPDIR:-/tmp}/ifd_install_test.XXXXXX")
trap 'rm -rf "$work"' EXIT
unset IFD_DATA_DIR
start=$SECONDS
step() { printf 'install_test: [%3d s] %s\n' $((SECONDS - start)) "$*"; }
fail() {
  printf 'install_test: FAILED: %s\n' "$1" >&2
  if [ $# -gt 1 ] && [ -f "$2" ]; then cat "$2" >&2; fi
  exit 1
}

prefix=$work/prefix
step "cmake --install $build_dir --prefix <tmp>/prefix"
cmake --install "$build_dir" --prefix "$prefix" --config "$config" \
  >"$work/install.log" 2>&1 || fail "cmake --install" "$work/install.log"
config_file=$(find "$prefix" -path '*/cmake/ifd/ifdConfig.cmake' | head -1)
[ -n "$config_file" ] || fail "no ifdConfig.cmake under the prefix"
for file in bin/ifd share/ifd/aircraft/a4d.yaml include/ifd/inverse/inverse.h \
  include/ifd/residuals/constraints/roll_angle_residual.h include/ifd/maneuvers/maneuver.h; do
  [ -e "$prefix/$file" ] || fail "not installed: $file"
done
for file in ifdConfigVersion.cmake ifdTargets.cmake ifdSuiteSparse.cmake; do
  [ -e "$(dirname "$config_file")/$file" ] || fail "not installed: $file"
done

step "configure examples/ against the prefix"
cmake -S "$source_dir/examples" -B "$work/examples" -G "$generator" \
  -DCMAKE_PREFIX_PATH="$prefix" "$@" >"$work/configure.log" 2>&1 ||
  fail "configuring examples/" "$work/configure.log"
grep -q "^ifd_DIR:PATH=$prefix/" "$work/examples/CMakeCache.txt" ||
  fail "find_package(ifd) did not take the temporary prefix" \
    "$work/examples/CMakeCache.txt"

step "build examples/"
# A compiler cache (if the launcher is one) sees the temporary directory's
# paths as relative ones, the same on every run.
export CCACHE_BASEDIR=$work
cmake --build "$work/examples" --config "$config" >"$work/build.log" 2>&1 ||
  fail "building examples/" "$work/build.log"
if grep -q "warning:" "$work/build.log"; then
  fail "warnings building examples/" "$work/build.log"
fi

step "run the example"
example=$(find "$work/examples" -type f -name level_turn -perm -u+x | head -1)
[ -n "$example" ] || fail "no level_turn executable"
(cd "$work" && "$example") || fail "level_turn failed (exit $?)"

step "run the example's residual tests (the installed contract check)"
residual_test=$(find "$work/examples" -type f -name flight_path_bank_residual_test \
  -perm -u+x | head -1)
[ -n "$residual_test" ] || fail "no flight_path_bank_residual_test executable"
"$residual_test" --gtest_brief=1 >"$work/residual_test.log" 2>&1 ||
  fail "flight_path_bank_residual_test" "$work/residual_test.log"
tail -n 1 "$work/residual_test.log"

step "the installed ifd --problem=trim"
(cd "$work" && "$prefix/bin/ifd" --problem=trim) >"$work/trim.log" 2>&1 ||
  fail "ifd --problem=trim" "$work/trim.log"
cat "$work/trim.log"
grep -q "converged  *yes" "$work/trim.log" || fail "trim not converged"

step "the same with the prefix moved"
mv "$prefix" "$work/moved"
(cd / && "$work/moved/bin/ifd" --problem=trim) >"$work/moved.log" 2>&1 ||
  fail "ifd --problem=trim from the moved prefix" "$work/moved.log"
grep -q "converged  *yes" "$work/moved.log" ||
  fail "trim not converged from the moved prefix" "$work/moved.log"

step "IFD_DATA_DIR overrides"
status=0
IFD_DATA_DIR="$work/nowhere" "$work/moved/bin/ifd" --problem=trim \
  >"$work/override.log" 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "expected exit 2, got $status" "$work/override.log"
grep -q "$work/nowhere/aircraft/a4d.yaml" "$work/override.log" ||
  fail "the message does not name IFD_DATA_DIR's file" "$work/override.log"

step "ok"
