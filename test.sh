#!/usr/bin/env bash
# Set up as run.sh does, then run every test through ctest; non-zero exit on any failure.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
# build/ (what ./run.sh uses) runs the end-to-end tests of the optimised binary, the Python
# module, the scripts and the package; the unit tests run once, in the sanitizer pass below
# (a build/ configured with -DFLEET_BUILD_UNIT_TESTS=ON runs them here too). Without the
# sanitizer pass they run here.
unit_tests=OFF
[ "${FLEET_SKIP_SANITIZERS:-0}" = 1 ] && unit_tests=ON
FLEET_CMAKE_ARGS="-DFLEET_BUILD_UNIT_TESTS=$unit_tests -DFLEET_BUILD_BENCHMARKS=OFF" fleet_setup
if [ "$unit_tests" = ON ] && grep -q '^FLEET_BUILD_UNIT_TESTS:BOOL=OFF' build/CMakeCache.txt; then
  cmake build -DFLEET_BUILD_UNIT_TESTS=ON >/dev/null
  fleet_setup
fi
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
# The same suite again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan,
# FLEET_SANITIZE=ON): any report fails the test. FLEET_SKIP_SANITIZERS=1 skips this pass.
# Each test executable runs as 4 GoogleTest shards there (FLEET_TEST_SHARDS); the two tests
# of scripts and packaging (Slurm, the installed CMake package) run only in the first pass.
if [ "${FLEET_SKIP_SANITIZERS:-0}" != 1 ]; then
  echo "fleet: the test suite under AddressSanitizer + UndefinedBehaviorSanitizer" >&2
  BUILD_DIR="$PWD/build-asan" BUILD_TYPE=RelWithDebInfo \
    FLEET_CMAKE_ARGS="-DFLEET_SANITIZE=ON -DFLEET_BUILD_BENCHMARKS=OFF -DFLEET_TEST_SHARDS=4" fleet_setup
  ASAN_OPTIONS="detect_leaks=1" \
    LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-asan --output-on-failure -j "$(nproc)" \
      -E '^(slurm_local|package_consumer)$' "$@"
fi
