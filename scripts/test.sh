#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs every test suite with
# `meson test`, and ends with one line "N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."
. scripts/test-common.sh
build_dir="${BUILD_DIR:-build}"

build_for_tests "$build_dir"
meson test -C "$build_dir" --print-errorlogs --num-processes "${JOBS:-$(nproc)}" "$@"
finish_tests $? "$build_dir/meson-logs/testlog.json"
