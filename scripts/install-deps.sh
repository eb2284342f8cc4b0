#!/usr/bin/env bash
# Installs the Debian packages seaforce needs to build, test, plot and benchmark.
# Idempotent: packages already present are skipped; uses sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  # {fmt}: typed formatting of the CLI's reports (std::format is not in GCC 12).
  libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest python3-yaml
  # Python the way Python users have it: pip into a venv (pyproject.toml, setuptools backend),
  # DataFrames, the notebook run headless by the tests, and SciPy to cross-check the analyses.
  python3-venv python3-setuptools python3-wheel python3-pandas
  python3-nbclient python3-nbformat python3-ipykernel python3-scipy
  libmujoco-dev
  # Traces in HDF5 (src/io; zlib for its compression probe), and h5py to read them from Python
  # (seaforce.load_trace).
  libhdf5-dev zlib1g-dev python3-h5py
  # dask.distributed: seaforce.sweep(..., client=) sends the runs to a cluster in chunks.
  python3-distributed
  # The real-time part: clang with libFuzzer for the fuzz tests (fuzz/run.sh, CTest rt.fuzz) and
  # cyclictest for the latency benchmark beside the runner (bench/rt_latency.sh).
  clang libclang-rt-14-dev rt-tests
  # libsodium: keyed BLAKE2b authentication and random nonces/keys of the UDP drive protocol.
  libsodium-dev
  # libc++ for the portability check: seeded runs give the same numbers with libstdc++ and libc++
  # (tests/portable/check_libcxx.sh, run by .ci/run).
  libc++-14-dev libc++abi-14-dev
  # pagmo's CMA-ES for `seaforce tune` (src/tune; it brings Boost.Serialization and TBB).
  libpagmo-dev
  # NLopt: BOBYQA / Sbplx of `seaforce calibrate` (src/calibration), and the optimiser comparison
  # beside the tuner (bench/tune_optimizer_comparison.cpp).
  libnlopt-cxx-dev
  clang-format
  # Ceres: the bounded least-squares fit and its covariance of `seaforce identify`
  # (src/identification).
  libceres-dev
  # The live monitor of `seaforce run --monitor` (src/monitor, docs/monitor.md): cpp-httplib
  # serves the page; chromium (headless) is the browser of its test, driven by puppeteer-core.
  libcpp-httplib-dev chromium
  # The controllers on a microcontroller (docs/embedded.md): the Cortex-M cross compiler with
  # picolibc and its libstdc++, and QEMU's MPS2 boards for the processor-in-the-loop runs.
  gcc-arm-none-eabi libstdc++-arm-none-eabi-picolibc picolibc-arm-none-eabi qemu-system-arm
)
# Node.js and npm for the page's pinned packages (web/package-lock.json): Debian's, unless a node
# with its npm is there already (a NodeSource nodejs carries npm and conflicts with Debian's npm).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  echo "seaforce: installing Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The page's npm packages, exactly as web/package-lock.json pins them: uPlot (served by the
# binary, so the page needs no network) and puppeteer-core for the browser test. No install
# scripts run, and no browser is downloaded: the test uses Debian's /usr/bin/chromium. Skipped
# when web/node_modules already holds this lockfile's packages.
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/web"
if ! cmp -s "$web/package-lock.json" "$web/node_modules/.seaforce-lock.json"; then
  echo "seaforce: npm ci in $web"
  (cd "$web" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --ignore-scripts --no-audit --no-fund)
  cp "$web/package-lock.json" "$web/node_modules/.seaforce-lock.json"
fi
