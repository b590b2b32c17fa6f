#!/usr/bin/env bash
# `meson devenv -C BUILD_DIR`: with nothing else set, the build's plugin, library, pkg-config
# file and typelib are found. Usage: check_devenv.sh MESON BUILD_DIR SOURCE_DIR [PYTHON_WITH_GI]
set -euo pipefail
meson="$1" build="$2" source="$3" python_gi="${4:-}"
fail() { echo "FAIL: $*"; exit 1; }
registry="$(mktemp -d)"
trap 'rm -rf "$registry"' EXIT

# None of the test environment's paths: only what devenv sets, as in a user's shell (an
# installed copy in the system directory would show as the wrong Filename).
devenv() {
  env -u GST_PLUGIN_PATH -u GST_PLUGIN_PATH_1_0 -u GI_TYPELIB_PATH -u LD_LIBRARY_PATH \
    -u PKG_CONFIG_PATH -u GST_PLUGIN_SYSTEM_PATH_1_0 GST_REGISTRY_1_0="$registry/registry.bin" \
    "$meson" devenv -C "$build" "$@"
}

inspect="$(devenv gst-inspect-1.0 divertrack)" || fail "meson devenv gst-inspect-1.0 divertrack failed"
grep -q "Filename.*$(realpath "$build")/plugins/libgstdivertrack.so" <<<"$inspect" ||
  fail "not the build's plugin: $(grep Filename <<<"$inspect")"
echo "meson devenv: gst-inspect-1.0 divertrack finds $(realpath "$build")/plugins/libgstdivertrack.so"

cflags="$(devenv pkg-config --cflags gstreamer-divertrack-1.0)" ||
  fail "meson devenv: pkg-config does not know gstreamer-divertrack-1.0"
grep -q -- "-I$(realpath "$source")/gst" <<<"$cflags" ||
  fail "meson devenv: pkg-config gives $cflags, not the source tree's headers"
echo "meson devenv: pkg-config gstreamer-divertrack-1.0 is the uninstalled one"

if [ -n "$python_gi" ]; then
  devenv "$python_gi" "$source/examples/python/diver_track.py" "divertestsrc num-buffers=20" \
    >"$registry/python.log" || fail "meson devenv: the Python example failed"
  [ "$(grep -c '^frame=' "$registry/python.log")" -eq 20 ] ||
    fail "meson devenv: the Python example printed $(grep -c '^frame=' "$registry/python.log") frames"
  echo "meson devenv: examples/python/diver_track.py runs"
fi
echo "devenv ok"
