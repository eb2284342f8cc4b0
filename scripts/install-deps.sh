#!/usr/bin/env bash
# Installs the Debian packages seaforce needs to build, test, plot and benchmark.
# Idempotent: packages already present are skipped; uses sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest python3-yaml
  libmujoco-dev
  # Traces in HDF5 (src/io; zlib for its compression probe), and h5py to read them from Python
  # (seaforce.load_trace).
  libhdf5-dev zlib1g-dev python3-h5py
  # The real-time part: clang with libFuzzer for the fuzz tests (fuzz/run.sh, CTest rt.fuzz) and
  # cyclictest for the latency benchmark beside the runner (bench/rt_latency.sh).
  clang libclang-rt-14-dev rt-tests
  clang-format
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
echo "seaforce: installing Debian packages: ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
