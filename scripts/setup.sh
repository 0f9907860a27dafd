#!/usr/bin/env bash
# Shared set-up for run.sh and test.sh: install the Debian packages Fleet needs if any is
# missing (one apt-get update, then one install), configure once, build incrementally.
# Source it, then call fleet_setup. BUILD_DIR (default build), BUILD_TYPE (default Release)
# and FLEET_CMAKE_ARGS (extra options for the first configure) may be set in the environment.

FLEET_PACKAGES=(cmake ninja-build g++ libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libgtest-dev
                libbenchmark-dev libeigen3-dev libbox2d-dev libosmesa6-dev libpng-dev
                libfreetype-dev fonts-dejavu-core pkg-config help2man
                pybind11-dev python3-dev python3-numpy python3-optuna)

source "$(dirname "${BASH_SOURCE[0]}")/options.sh"  # missing_packages

fleet_install_packages() {
  local missing=()
  mapfile -t missing < <(missing_packages "${FLEET_PACKAGES[@]}")
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "fleet: installing Debian packages: ${missing[*]}" >&2
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo="sudo"
    else
      echo "fleet: need root (or sudo) to install: ${missing[*]}" >&2
      return 1
    fi
  fi
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

fleet_setup() {
  local root
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  BUILD_DIR="${BUILD_DIR:-$root/build}"
  fleet_install_packages
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    # shellcheck disable=SC2086  # FLEET_CMAKE_ARGS is a list of options
    # Ninja: a library's sources compile while the ones it links are still compiling (make
    # builds a target only after all it depends on, leaving a core idle along the chain)
    cmake -S "$root" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
      ${FLEET_CMAKE_ARGS:-} >/dev/null
  fi
  # one job more than cores: a job waiting on the disk or the linker leaves no core idle
  cmake --build "$BUILD_DIR" -j "$(($(nproc) + 1))"
}
