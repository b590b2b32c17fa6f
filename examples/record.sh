#!/usr/bin/env bash
# Recording setup: the analysers only add metadata, so the raw branch archives the camera's
# pixels untouched (no copy is made behind the tee) while the other branch is annotated;
# the track goes to JSON lines. The GstVideoRegionOfInterestMeta "diver" travels with the
# raw buffers too, for an ROI-aware encoder in place of vp8enc.
# Without a camera: SRC="divertestsrc num-buffers=900" record.sh out/
set -euo pipefail
dir="${1:-recording}"
mkdir -p "$dir"
src="${SRC:-v4l2src ! video/x-raw,framerate=30/1}"
exec gst-launch-1.0 -e $src ! videoconvert ! fouriergait ! colorblob ! diverfuse ! tee name=t \
  t. ! queue ! videoconvert ! vp8enc deadline=1 cpu-used=4 target-bitrate=4000000 keyframe-max-dist=60 ! webmmux ! filesink location="$dir/raw.webm" \
  t. ! queue ! diveroverlay ! videoconvert ! vp8enc deadline=1 cpu-used=4 target-bitrate=4000000 keyframe-max-dist=60 ! webmmux ! filesink location="$dir/annotated.webm" \
  t. ! queue ! divercontrolsink location="$dir/track.jsonl"
