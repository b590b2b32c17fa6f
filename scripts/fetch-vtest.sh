#!/usr/bin/env bash
# Fetches OpenCV's sample video vtest.avi (768x576, 10 fps, 795 frames; pedestrians seen from
# above) into DEST_DIR, for the realdata tests (docs/realdata.md):
#   scripts/fetch-vtest.sh DEST_DIR
# It comes from Debian's opencv-doc package (usr/share/doc/opencv-doc/examples/data/): the
# .deb is downloaded with `apt-get download` into a temporary directory (no install, no root
# needed) and only that one file is extracted. Idempotent: nothing is done when
# DEST_DIR/vtest.avi exists. Exits 77 (meson's "skipped") with a message when the video cannot
# be had (no apt, no network, package missing). The video is never committed.
set -uo pipefail

if [ $# -ne 1 ]; then
  echo "usage: $0 DEST_DIR" >&2
  exit 2
fi
dest="$1"
member=./usr/share/doc/opencv-doc/examples/data/vtest.avi

if [ -s "$dest/vtest.avi" ]; then
  exit 0
fi
skip() {
  echo "fetch-vtest: $* -- vtest.avi cannot be had, skipping" >&2
  exit 77
}
# An installed opencv-doc has it already.
if [ -s "/usr/share/doc/opencv-doc/examples/data/vtest.avi" ]; then
  mkdir -p "$dest" || skip "cannot create $dest"
  cp "/usr/share/doc/opencv-doc/examples/data/vtest.avi" "$dest/vtest.avi.part" &&
    mv "$dest/vtest.avi.part" "$dest/vtest.avi" && exit 0
fi
command -v apt-get >/dev/null 2>&1 || skip "no apt-get"
command -v dpkg-deb >/dev/null 2>&1 || skip "no dpkg-deb"

tmp=$(mktemp -d) || skip "no temporary directory"
trap 'rm -rf "$tmp"' EXIT
# apt-get download writes into the current directory; as root it downloads as the _apt user,
# which must be able to write there (it falls back to root with a notice otherwise).
chmod 0777 "$tmp" 2>/dev/null || true
if ! (cd "$tmp" && apt-get download -q opencv-doc >"$tmp/apt.log" 2>&1); then
  sed 's/^/  apt: /' "$tmp/apt.log" >&2
  skip "'apt-get download opencv-doc' failed (no network or no package list? try apt-get update)"
fi
debs=("$tmp"/opencv-doc_*.deb)
deb="${debs[0]}"
[ -f "$deb" ] || skip "apt-get download left no opencv-doc .deb"
if ! dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$tmp" "$member" 2>"$tmp/tar.log"; then
  sed 's/^/  tar: /' "$tmp/tar.log" >&2
  skip "$member is not in $(basename "$deb")"
fi
[ -s "$tmp/$member" ] || skip "$member extracted empty"
mkdir -p "$dest" || skip "cannot create $dest"
# Move via a temporary name in DEST so that concurrent callers never see a partial file.
if ! mv "$tmp/$member" "$dest/vtest.avi.part.$$" ||
  ! mv "$dest/vtest.avi.part.$$" "$dest/vtest.avi"; then
  rm -f "$dest/vtest.avi.part.$$"
  skip "cannot write $dest/vtest.avi"
fi
echo "fetch-vtest: $dest/vtest.avi ($(stat -c %s "$dest/vtest.avi") bytes, from $(basename "$deb"))"
exit 0
