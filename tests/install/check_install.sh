#!/usr/bin/env bash
# `meson install --destdir` into a temporary directory: the plugin, library, header,
# pkg-config file, typelib and GIR land where their users look (GStreamer's plugin directory,
# the typelib directory of PyGObject, pkg-config's path), and work from there: gst-inspect-1.0
# finds the elements through the system plugin path alone, a C program builds with
# `pkg-config gstreamer-divertrack-1.0` and runs, Python imports GstDivertrack.
#
# Usage: check_install.sh MESON BUILD_DIR SOURCE_DIR PREFIX LIBDIR INCLUDEDIR DATADIR
#        GST_PLUGINS_DIR GI_TYPELIB_DIR (empty without introspection) [PYTHON_WITH_GI]
set -euo pipefail
meson="$1" build="$2" source="$3" prefix="$4" libdir="$5" includedir="$6" datadir="$7"
gst_plugins_dir="$8" gi_typelib_dir="$9" python_gi="${10:-}"

fail() { echo "FAIL: $*"; exit 1; }
dest="$(mktemp -d)"
trap 'rm -rf "$dest"' EXIT

"$meson" install -C "$build" --destdir "$dest" --no-rebuild --quiet
plugin_dir="$prefix/$libdir/gstreamer-1.0"
expected=(
  "$plugin_dir/libgstdivertrack.so"
  "$prefix/$libdir/libgstdivertrack-1.0.so.0"
  "$prefix/$libdir/libgstdivertrack-1.0.so"
  "$prefix/$includedir/gstreamer-1.0/gst/divertrack/gstdivermeta.h"
  "$prefix/$includedir/gstreamer-1.0/gst/divertrack/gstdivercontrol.h"
  "$prefix/$includedir/gstreamer-1.0/gst/divertrack/gstdivertrack-prelude.h"
  "$prefix/$libdir/pkgconfig/gstreamer-divertrack-1.0.pc"
)
[ -n "$gi_typelib_dir" ] && expected+=(
  "$prefix/$libdir/girepository-1.0/GstDivertrack-1.0.typelib"
  "$prefix/$datadir/gir-1.0/GstDivertrack-1.0.gir"
)
for f in "${expected[@]}"; do
  [ -e "$dest$f" ] || fail "meson install did not install $f"
done
echo "installed: ${#expected[@]} files"

# Where users look, when installing to GStreamer's own prefix (the default).
if [ "$prefix" = "$(pkg-config --variable=prefix gstreamer-1.0)" ]; then
  [ "$plugin_dir" = "$gst_plugins_dir" ] ||
    fail "plugin in $plugin_dir, GStreamer scans $gst_plugins_dir"
  [ -z "$gi_typelib_dir" ] || [ "$prefix/$libdir/girepository-1.0" = "$gi_typelib_dir" ] ||
    fail "typelib in $prefix/$libdir/girepository-1.0, PyGObject reads $gi_typelib_dir"
  pc_path="$(pkg-config --variable=pc_path pkg-config)"
  [[ ":$pc_path:" == *":$prefix/$libdir/pkgconfig:"* ]] ||
    fail "pkg-config file in $prefix/$libdir/pkgconfig, not on pkg-config's path $pc_path"
  echo "plugin, typelib and pkg-config file are in GStreamer's, PyGObject's and pkg-config's directories"
else
  echo "prefix $prefix is not GStreamer's: not checking the system directories"
fi

# The installed copies work, found the way a system installation finds them: the plugin
# through the system plugin path only (no GST_PLUGIN_PATH), the library through the linker.
# (With another prefix than GStreamer's, the system path is pointed at where it installed.)
installed_plugins_dir="$prefix/$libdir/gstreamer-1.0"
run_installed() {
  env -u GST_PLUGIN_PATH -u GST_PLUGIN_PATH_1_0 \
    GST_PLUGIN_SYSTEM_PATH_1_0="$dest$installed_plugins_dir:$gst_plugins_dir" \
    GST_REGISTRY_1_0="$dest/registry.bin" \
    LD_LIBRARY_PATH="$dest$prefix/$libdir" \
    GI_TYPELIB_PATH="$dest$prefix/$libdir/girepository-1.0" "$@"
}
inspect="$(run_installed gst-inspect-1.0 divertrack)" || fail "gst-inspect-1.0 divertrack failed"
grep -q "$dest$installed_plugins_dir/libgstdivertrack.so" <<<"$inspect" ||
  fail "gst-inspect-1.0 loaded another copy of the plugin: $(grep Filename <<<"$inspect")"
for e in fouriergait colorblob diverfuse diveroverlay divercontrolsink divertestsrc; do
  grep -q "^  $e:" <<<"$inspect" || fail "the installed plugin lacks $e"
done
echo "gst-inspect-1.0 divertrack: the installed plugin, 6 elements"

# examples/c/diver_track.c against the installed header and library, through the .pc file.
if command -v cc >/dev/null; then
  # The .pc file relocated into the destdir (--define-variable would move GStreamer's too).
  mkdir "$dest/pkgconfig"
  sed "s|^prefix=.*|prefix=$dest$prefix|" "$dest$prefix/$libdir/pkgconfig/gstreamer-divertrack-1.0.pc" \
    >"$dest/pkgconfig/gstreamer-divertrack-1.0.pc"
  flags="$(PKG_CONFIG_PATH="$dest/pkgconfig" pkg-config --cflags --libs gstreamer-divertrack-1.0)"
  # shellcheck disable=SC2086 # the flags are words
  cc "$source/examples/c/diver_track.c" -o "$dest/diver_track" $flags
  lines="$(run_installed "$dest/diver_track" "divertestsrc num-buffers=30" | grep -c '^frame=')"
  [ "$lines" -eq 30 ] || fail "the C example built against the installation printed $lines frames"
  echo "examples/c/diver_track.c builds with pkg-config and runs on the installation"
fi

if [ -n "$gi_typelib_dir" ] && [ -n "$python_gi" ]; then
  run_installed "$python_gi" -c '
import gi
gi.require_version("Gst", "1.0")
gi.require_version("GstDivertrack", "1.0")
from gi.repository import Gst, GstDivertrack
Gst.init(None)
buf = Gst.Buffer.new_allocate(None, 16)
assert GstDivertrack.buffer_get_diver_meta(buf) is None
print("Python: GstDivertrack", GstDivertrack._version, "from", GstDivertrack.__path__)
' | tee "$dest/python.log"
  grep -q "$dest" "$dest/python.log" || fail "Python did not load the installed typelib"
fi
echo "install ok"
