#!/usr/bin/env bash
# Installs the Debian 12 packages gst-divertrack needs to build, test and run its demo.
# Idempotent: installs only what is missing; uses sudo when not root.
set -euo pipefail

packages=(
  # build
  meson ninja-build pkg-config g++ python3
  libglib2.0-dev libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
  libopencv-dev libfftw3-dev
  # GObject introspection: the GstDivertrack-1.0 GIR/typelib and the Python example
  gobject-introspection libgirepository1.0-dev gir1.2-gstreamer-1.0 gir1.2-gst-plugins-base-1.0
  python3-gi
  # tests and benchmarks
  gstreamer1.0-tools gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  gstreamer1.0-plugins-bad gstreamer1.0-libav
  libgtest-dev libbenchmark-dev
  # memory checking (scripts/test-valgrind.sh) and the libFuzzer build (docs/fuzzing.md)
  valgrind clang libclang-rt-14-dev
  # the compare benchmark (docs/performance.md): OpenCV's MOSSE/KCF/CSRT, and motioncells
  libopencv-contrib-dev gstreamer1.0-opencv
  # divertrack-batch (docs/batch.md): its engines, and the report's headless-browser test
  parallel slurm-wlm munge chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Node.js for the MAVLink cross-check (tests/node): Debian's nodejs and npm, unless a node is
# already there (a NodeSource nodejs bundles npm and conflicts with Debian's npm package).
if ! command -v node >/dev/null 2>&1; then
  missing+=(nodejs npm)
elif ! command -v npm >/dev/null 2>&1; then
  missing+=(npm)
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The npm packages the node test decodes with (node-mavlink), pinned by package-lock.json.
# Skipped when installed and current; a failure only makes that one test skip.
node_dir="$(cd "$(dirname "$0")/.." && pwd)/tests/node"
if [ -f "$node_dir/package-lock.json" ] && command -v npm >/dev/null 2>&1; then
  stamp="$node_dir/node_modules/.package-lock.json"
  if [ ! -f "$stamp" ] || [ "$node_dir/package-lock.json" -nt "$stamp" ]; then
    echo "install-deps: npm ci in tests/node"
    (cd "$node_dir" && npm ci --no-audit --no-fund --loglevel=error) ||
      echo "install-deps: npm ci failed; the MAVLink node test will be skipped" >&2
  fi
fi
