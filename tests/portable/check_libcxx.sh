#!/usr/bin/env bash
# Builds tests/portable/seeded_checksum.cpp and the core library (src/{core,model,control,sim,
# analysis}: Eigen only, no yaml-cpp) with Clang and libc++, then runs it: the checksums must be
# the ones committed in the program, which the GCC/libstdc++ build checks too (CTest
# portable.checksum). Usage: check_libcxx.sh [BUILD_DIR] (default: a temporary directory).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:-$(mktemp -d)}
mkdir -p "$work"
rm -f "$work"/*.o
compiler=${SEAFORCE_LIBCXX_COMPILER:-clang++}
command -v "$compiler" >/dev/null || { echo "check_libcxx: $compiler not found" >&2; exit 1; }
source "$root/scripts/ccache-env.sh"
launcher=()
command -v ccache >/dev/null && launcher=(ccache)
# -O1: the numbers do not depend on the optimisation level (IEEE arithmetic, no fast-math, no
# FMA contraction), and it compiles in half the time of -O2.
flags=(-std=c++20 -stdlib=libc++ -O1 -DNDEBUG -ffp-contract=off -I "$root/include"
       $(pkg-config --cflags eigen3))
compile_one() {
  local source=$1
  local area
  area=$(basename "$(dirname "$source")")
  $launcher_text $compiler $flags_text -c "$source" -o "$work/${area}_$(basename "${source%.cpp}").o"
}
export -f compile_one
export compiler work flags_text="${flags[*]}" launcher_text="${launcher[*]}"
sources=("$root"/src/{core,model,control,sim,analysis}/*.cpp "$root/tests/portable/seeded_checksum.cpp")
printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 1 bash -c 'compile_one "$0"'
"$compiler" -stdlib=libc++ "$work"/*.o -o "$work/seeded_checksum_libcxx"
"$work/seeded_checksum_libcxx" | tee "$work/output.txt"
grep -q '^standard library: libc++$' "$work/output.txt"
