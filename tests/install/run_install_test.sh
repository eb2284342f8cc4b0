#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then
#   1. configures, builds and runs tests/install/consumer, which finds seaforce with
#      find_package(seaforce) (COMPONENTS mujoco when the build has MuJoCo) and runs a YAML
#      scenario through the simulator and the real-time loop, and its program `optimisers`,
#      which runs the tune, identification and calibration components on that scenario;
#   2. compiles and links a small program with the flags of `pkg-config seaforce`;
#   3. runs the consumer's C program on libseaforce_control.so (seaforce::control), and builds
#      the same C file with `pkg-config seaforce_control` alone and runs it.
# Usage: run_install_test.sh BUILD_DIR WITH_MUJOCO(ON|OFF) CXX
set -euo pipefail
build_dir=$1
with_mujoco=$2
cxx=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null
cmake -S "$here/consumer" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" \
      -DCONSUMER_WITH_MUJOCO="$with_mujoco" >/dev/null
cmake --build "$scratch/build" >/dev/null
"$scratch/build/consumer" "$here/consumer/scenario.yaml"
"$scratch/build/optimisers" "$here/consumer/scenario.yaml"
"$scratch/build/c_consumer"

pc_dir=$(dirname "$(find "$scratch/prefix" -name seaforce.pc -print -quit)")
export PKG_CONFIG_PATH="$pc_dir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
# shellcheck disable=SC2046  # the flags are words
"$cxx" -std=c++20 -o "$scratch/pkg_consumer" "$here/pkg_consumer.cpp" \
       $(pkg-config --cflags --libs seaforce)
"$scratch/pkg_consumer" "$here/consumer/scenario.yaml"

# shellcheck disable=SC2046  # the flags are words
cc -std=c99 -Wall -Werror -pedantic -o "$scratch/pkg_c_consumer" "$here/c_consumer.c" \
   $(pkg-config --cflags --libs seaforce_control) -lm \
   -Wl,-rpath,"$(pkg-config --variable=libdir seaforce_control)"
"$scratch/pkg_c_consumer"
