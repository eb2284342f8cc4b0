#!/usr/bin/env bash
# Builds seaforce with the compiler's sanitizers in ./build-sanitize (or $SEAFORCE_BUILD_DIR)
# and runs the C++ test suite under them; a finding fails its test.
#
#   bash scripts/sanitize.sh [SANITIZERS]     # default address,undefined; e.g. thread
#
# The library, the CLI, the Python module, the tests and the examples are instrumented
# (SEAFORCE_SANITIZE, cmake/SeaforceSanitize.cmake); the benchmarks are not built. The libFuzzer
# targets are left to the normal build, which already runs them under ASan and UBSan.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitizers=${1:-address,undefined}
build=${SEAFORCE_BUILD_DIR:-$root/build-sanitize}
bash "$root/scripts/install-deps.sh"
source "$root/scripts/ccache-env.sh"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSEAFORCE_SANITIZE="$sanitizers" -DSEAFORCE_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" --parallel "$(nproc)"

# Every report is fatal and names its stack; ASan also checks the order of static
# initialisation and use of a returned function's stack.
export ASAN_OPTIONS=${ASAN_OPTIONS:-check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1}
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 900
