#!/usr/bin/env bash
# Builds the libFuzzer targets fuzz/*_fuzz.cpp with Debian's clang (clang++ -fsanitize=fuzzer,
# address,undefined) and runs each for a bounded number of inputs and seconds.
#
#   bash fuzz/run.sh [--build-dir DIR] [--targets a,b] [--runs N] [--max-time SECONDS]
#                    [--build-only]
#
# Exits non-zero when a target crashes, hangs, leaks, runs out of memory or violates one of its
# invariants (the input is left in DIR as crash-*, timeout-*, leak-* or oom-*), 77 when clang++
# with libFuzzer is not available (CTest: skipped). Each target's corpus grows in DIR/corpus/NAME;
# its seeds are read from the folders listed below and never written.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/fuzz"
runs=200000
max_time=10
build_only=0
only=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --targets) only="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --max-time) max_time="$2"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    *) echo "fuzz/run.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

# What each target links and reads. rt: the protocol, session and supervisor pieces alone (no
# Eigen, no yaml), with libsodium for the protocol's authentication; config: the scenario loader
# with everything a Scenario validates against (sim/ includes the streamed run, which needs the
# metrics of analysis/), and yaml-cpp.
cd "$root"
rt_sources=(src/rt/drive_protocol.cpp src/rt/safety_supervisor.cpp src/rt/settings.cpp src/rt/safety_fault.cpp
            src/rt/oscillation_detector.cpp src/rt/limit_cycle_detector.cpp src/core/validation.cpp
            src/core/field_checks.cpp
            src/rt/packet_authenticator.cpp src/rt/session_key.cpp src/rt/protocol_key.cpp
            src/rt/drive_session.cpp src/rt/controller_session.cpp src/rt/udp_socket.cpp)
config_sources=(src/core/*.cpp src/model/*.cpp src/control/*.cpp src/sim/*.cpp src/analysis/*.cpp
                src/config/*.cpp)
declare -A group=([drive_protocol_fuzz]=rt [drive_session_fuzz]=rt [supervisor_input_fuzz]=rt
                  [scenario_yaml_fuzz]=config [scenario_override_fuzz]=config)
# The longest input: a shipped scenario is about 3 KB; a few --set lines need far less (and an
# unknown key costs an edit-distance search over every field, so long lines only slow it down).
declare -A max_len=([drive_protocol_fuzz]=1024 [drive_session_fuzz]=1024 [supervisor_input_fuzz]=1024
                    [scenario_yaml_fuzz]=4096 [scenario_override_fuzz]=1024)
declare -A libraries=([rt]="$(pkg-config --libs libsodium)" [config]="-lyaml-cpp")
declare -A seeds=([scenario_yaml_fuzz]="configs" [scenario_override_fuzz]="fuzz/seeds/scenario_override_fuzz")

cxx=""
for candidate in clang++-14 clang++; do
  if command -v "$candidate" >/dev/null; then cxx=$candidate; break; fi
done
if [[ -z "$cxx" ]]; then
  echo "fuzz/run.sh: clang++ not found (apt-get install clang libclang-rt-14-dev): skipped"
  exit 77
fi
mkdir -p "$build/obj"
build=$(cd "$build" && pwd)
probe="$build/probe.cpp"
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$probe"
if [[ ! -x "$build/probe" ]] && ! "$cxx" -fsanitize=fuzzer,address "$probe" -o "$build/probe" 2>/dev/null; then
  echo "fuzz/run.sh: $cxx cannot link libFuzzer (apt-get install libclang-rt-14-dev): skipped"
  exit 77
fi
compiler=("$cxx")
command -v ccache >/dev/null && compiler=(ccache "$cxx")

sanitizers=(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer "${sanitizers[@]}" -I"$root/include"
       -isystem /usr/include/eigen3)

targets=()
for source in fuzz/*_fuzz.cpp; do
  name=$(basename "$source" .cpp)
  [[ -n "$only" && ",$only," != *",$name,"* ]] && continue
  if [[ -z "${group[$name]:-}" ]]; then
    echo "fuzz/run.sh: $name has no entry in the tables at the top of fuzz/run.sh" >&2
    exit 2
  fi
  targets+=("$name")
done

# Rebuilt when older than its source or than the newest header of the project.
headers_stamp=$(find include src fuzz -name '*.hpp' -printf '%T@\n' | sort -n | tail -1)
stale() {  # stale OUTPUT INPUT...
  [[ -e "$1" ]] || return 0
  local out_time
  out_time=$(stat -c %Y "$1")
  awk -v a="$out_time" -v b="$headers_stamp" 'BEGIN{exit !(a<b)}' && return 0
  local input
  for input in "${@:2}"; do [[ "$input" -nt "$1" ]] && return 0; done
  return 1
}

# Library objects: instrumented for coverage (fuzzer-no-link), shared by the targets of a group,
# compiled in parallel.
declare -A needed=()
for name in "${targets[@]}"; do
  if [[ ${group[$name]} == rt ]]; then
    for s in "${rt_sources[@]}"; do needed[$s]=1; done
  else
    for s in "${config_sources[@]}"; do needed[$s]=1; done
  fi
done
object_of() { echo "$build/obj/${1//\//_}.o"; }
to_compile=()
for s in "${!needed[@]}"; do
  stale "$(object_of "$s")" "$s" && to_compile+=("$s")
done
if [[ ${#to_compile[@]} -gt 0 ]]; then
  echo "fuzz/run.sh: compiling ${#to_compile[@]} library sources with $cxx"
  export -f object_of
  export build
  printf '%s\n' "${to_compile[@]}" | xargs -P "$(nproc)" -I{} bash -c \
    "${compiler[*]} ${flags[*]} -fsanitize=fuzzer-no-link -c {} -o \$(object_of {})"
fi

for name in "${targets[@]}"; do
  g=${group[$name]}
  objects=()
  if [[ $g == rt ]]; then
    for s in "${rt_sources[@]}"; do objects+=("$(object_of "$s")"); done
  else
    for s in "${config_sources[@]}"; do objects+=("$(object_of "$s")"); done
  fi
  if stale "$build/$name" "fuzz/$name.cpp" "${objects[@]}"; then
    echo "fuzz/run.sh: building $name"
    # shellcheck disable=SC2086  # the library list is words
    "${compiler[@]}" "${flags[@]}" -fsanitize=fuzzer "fuzz/$name.cpp" "${objects[@]}" \
      ${libraries[$g]} -o "$build/$name"
  fi
done
[[ $build_only -eq 1 ]] && exit 0

passed=0
for name in "${targets[@]}"; do
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  seed_dirs=()
  for d in ${seeds[$name]:-}; do seed_dirs+=("$root/$d"); done
  echo "fuzz/run.sh: $name: up to $runs runs or $max_time s"
  # -timeout: one input running for more than 10 s is a hang, reported as a failure.
  (cd "$build" && "./$name" -runs="$runs" -max_total_time="$max_time" \
     -max_len="${max_len[$name]}" -timeout=10 -print_final_stats=1 \
     "$corpus" "${seed_dirs[@]}") > "$build/$name.log" 2>&1 || {
    tail -40 "$build/$name.log"
    echo "fuzz/run.sh: $name FAILED (log: $build/$name.log)"
    exit 1
  }
  grep -E "stat::number_of_executed_units|Done" "$build/$name.log" | tail -2
  passed=$((passed + 1))
done
echo "fuzz: $passed passed, 0 failed"
