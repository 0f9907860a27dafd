#!/usr/bin/env bash
# Set up as run.sh does, then run every test through ctest; non-zero exit on any failure.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
fleet_setup
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
# The same suite again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan,
# FLEET_SANITIZE=ON): any report fails the test. FLEET_SKIP_SANITIZERS=1 skips this pass.
if [ "${FLEET_SKIP_SANITIZERS:-0}" != 1 ]; then
  echo "fleet: the test suite under AddressSanitizer + UndefinedBehaviorSanitizer" >&2
  BUILD_DIR="$PWD/build-asan" BUILD_TYPE=RelWithDebInfo \
    FLEET_CMAKE_ARGS="-DFLEET_SANITIZE=ON -DFLEET_BUILD_BENCHMARKS=OFF -DFLEET_TEST_SHARDS=4" fleet_setup
  ASAN_OPTIONS="detect_leaks=1" \
    LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-asan --output-on-failure -j "$(nproc)" "$@"
fi
