#!/usr/bin/env bash
# Builds seaforce and reproduces the paper's experiments in simulation: figures, tables and a
# report in out/reproduce (or the directory given as first argument).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SEAFORCE_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh"
"$build/apps/seaforce/seaforce" reproduce --out "${1:-$root/out/reproduce}"
