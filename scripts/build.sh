#!/usr/bin/env bash
# Configures and builds seaforce in ./build (or $SEAFORCE_BUILD_DIR). Installs missing Debian
# packages first. Extra arguments go to cmake's configure step.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SEAFORCE_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
source "$root/scripts/ccache-env.sh"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
cmake --build "$build" --parallel "$(nproc)"
