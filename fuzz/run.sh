#!/usr/bin/env bash
# Builds the libFuzzer targets fuzz/*_fuzz.cpp with Debian's clang (clang++ -fsanitize=fuzzer,
# address,undefined) and runs each for a bounded number of inputs and seconds.
#
#   bash fuzz/run.sh [--build-dir DIR] [--runs N] [--max-time SECONDS] [--build-only]
#
# Exits non-zero when a target crashes or violates one of its invariants (the crashing input is
# left in DIR as crash-*), 77 when clang++ with libFuzzer is not available (CTest: skipped).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/fuzz"
runs=200000
max_time=10
build_only=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --max-time) max_time="$2"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    *) echo "fuzz/run.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

cxx=""
for candidate in clang++-14 clang++; do
  if command -v "$candidate" >/dev/null; then cxx=$candidate; break; fi
done
if [[ -z "$cxx" ]]; then
  echo "fuzz/run.sh: clang++ not found (apt-get install clang libclang-rt-14-dev): skipped"
  exit 77
fi
mkdir -p "$build"
build=$(cd "$build" && pwd)
probe="$build/probe.cpp"
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$probe"
if [[ ! -x "$build/probe" ]] && ! "$cxx" -fsanitize=fuzzer,address "$probe" -o "$build/probe" 2>/dev/null; then
  echo "fuzz/run.sh: $cxx cannot link libFuzzer (apt-get install libclang-rt-14-dev): skipped"
  exit 77
fi

# The library sources each target needs (no Eigen, no yaml: only the rt pieces under test), and
# libsodium for the protocol's authentication.
sources=("$root/src/rt/drive_protocol.cpp" "$root/src/rt/safety_supervisor.cpp"
         "$root/src/rt/safety_fault.cpp" "$root/src/rt/oscillation_detector.cpp"
         "$root/src/core/validation.cpp"
         "$root/src/rt/packet_authenticator.cpp" "$root/src/rt/session_key.cpp"
         "$root/src/rt/protocol_key.cpp" "$root/src/rt/drive_session.cpp"
         "$root/src/rt/controller_session.cpp" "$root/src/rt/udp_socket.cpp")
libraries=($(pkg-config --libs libsodium))
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=undefined -I"$root/include" -isystem /usr/include/eigen3)

newest_input() {  # prints the newest modification time among the target's inputs
  find "$root/fuzz" "$root/src/rt" "$root/src/core" "$root/include/seaforce" -type f \
    \( -name '*.cpp' -o -name '*.hpp' \) -printf '%T@\n' | sort -n | tail -1
}
stamp=$(newest_input)
targets=()
for source in "$root"/fuzz/*_fuzz.cpp; do
  name=$(basename "$source" .cpp)
  binary="$build/$name"
  targets+=("$binary")
  if [[ -x "$binary" ]] && awk -v a="$(stat -c %Y "$binary")" -v b="$stamp" 'BEGIN{exit !(a>=b)}'; then
    continue  # up to date
  fi
  echo "fuzz/run.sh: building $name"
  "$cxx" "${flags[@]}" "$source" "${sources[@]}" "${libraries[@]}" -o "$binary"
done
[[ $build_only -eq 1 ]] && exit 0

passed=0
for binary in "${targets[@]}"; do
  name=$(basename "$binary")
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  echo "fuzz/run.sh: $name: up to $runs runs or $max_time s"
  (cd "$build" && "$binary" -runs="$runs" -max_total_time="$max_time" -max_len=1024 \
     -print_final_stats=1 "$corpus") > "$build/$name.log" 2>&1 || {
    tail -40 "$build/$name.log"
    echo "fuzz/run.sh: $name FAILED (log: $build/$name.log)"
    exit 1
  }
  grep -E "stat::number_of_executed_units|Done" "$build/$name.log" | tail -2
  passed=$((passed + 1))
done
echo "fuzz: $passed passed, 0 failed"
