#!/usr/bin/env bash
# Configures (once) and builds gst-divertrack in BUILD_DIR (default: build/).
# Warnings are errors, as in CI. Arguments are extra `meson setup` options
# (scripts/test-sanitize.sh passes its -Db_sanitize=...).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"
if [ -f "$build_dir/build.ninja" ]; then
  meson setup --reconfigure "$build_dir" -Dwerror=true "$@" >/dev/null
else
  meson setup "$build_dir" -Dwerror=true "$@"
fi
meson compile -C "$build_dir" -j "${JOBS:-$(nproc)}"
