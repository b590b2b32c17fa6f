#!/usr/bin/env bash
# Runs the examples/ that need no camera or network, with divertestsrc standing in for the
# camera, and checks what they write. Usage: run_examples.sh EXAMPLES_DIR OUT_DIR
set -euo pipefail
examples="$1"
out="$2/examples"
rm -rf "$out"
mkdir -p "$out"
. "$(dirname "$0")/buffer_lines.sh"

SRC="divertestsrc num-buffers=120" "$examples/record.sh" "$out/rec" >"$out/record.log" 2>&1
for f in raw.webm annotated.webm; do
  [ -s "$out/rec/$f" ] || { echo "record.sh wrote no $f"; exit 1; }
done
lines=$(buffer_lines "$out/rec/track.jsonl")
[ "$lines" -eq 120 ] || { echo "record.sh: $lines track lines, expected 120"; exit 1; }

"$examples/file-to-webm.sh" "$out/rec/raw.webm" "$out/again.webm" "$out/again.jsonl" \
  >"$out/file.log" 2>&1
[ -s "$out/again.webm" ] || { echo "file-to-webm.sh wrote no video"; exit 1; }
lines=$(buffer_lines "$out/again.jsonl")
[ "$lines" -eq 120 ] || { echo "file-to-webm.sh: $lines track lines, expected 120"; exit 1; }
grep -q '"diver": {' "$out/again.jsonl" || { echo "file-to-webm.sh: never a diver"; exit 1; }
echo "examples ok"
