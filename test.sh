#!/usr/bin/env bash
# Set up as run.sh does, then run every test through ctest; non-zero exit on any failure.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
fleet_setup
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
