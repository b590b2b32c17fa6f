#!/usr/bin/env bash
# Frames of awkward sizes (1x1, odd widths, one row of cells, 8K) in every main format through
# the whole chain: no crash, no hang, one JSON line per buffer. Usage: run_sizes.sh OUT_DIR
set -euo pipefail
. "$(dirname "$0")/buffer_lines.sh"
out="$1/sizes"
mkdir -p "$out"
failed=0
for size in 1x1 7x5 3x2 33x17 2x720 1921x1081 7680x4320; do
  w=${size%x*}
  h=${size#*x}
  n=30
  [ "$w" -gt 4000 ] && n=3
  for format in I420 NV12 BGRx RGB; do
    track="$out/$size-$format.jsonl"
    # videotestsrc's ball pattern itself crashes below 3 px wide (GStreamer 1.22): use snow.
    if ! timeout 300 gst-launch-1.0 -q videotestsrc num-buffers=$n pattern=snow \
        ! "video/x-raw,format=$format,width=$w,height=$h,framerate=30/1" \
        ! fouriergait ! colorblob ! diverfuse ! diveroverlay \
        ! divercontrolsink location="$track" >"$out/$size-$format.log" 2>&1; then
      echo "FAIL $size $format: the pipeline failed (see $out/$size-$format.log)"
      failed=1
      continue
    fi
    lines=$(buffer_lines "$track")
    if [ "$lines" -ne "$n" ]; then
      echo "FAIL $size $format: $lines buffer records for $n buffers"
      failed=1
    fi
  done
done
[ $failed -eq 0 ] && echo "all sizes ok"
exit $failed
