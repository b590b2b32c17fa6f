#!/usr/bin/env bash
# The element tests (but those run by an interpreter) under valgrind's memcheck (`meson test --setup valgrind`, flags and
# suppressions in tests/meson.build), in the plain build (BUILD_DIR, default build). Ends with
# one line "N passed, N failed". Arguments go to `meson test`.
set -uo pipefail
cd "$(dirname "$0")/.."
. scripts/test-common.sh
build_dir="${BUILD_DIR:-build}"

build_for_tests "$build_dir"

meson test -C "$build_dir" --setup valgrind --suite elements --no-suite interpreted \
  --print-errorlogs \
  --num-processes "${JOBS:-$(nproc)}" "$@"
finish_tests $? "$build_dir/meson-logs/testlog-valgrind.json"
