#!/usr/bin/env bash
# A dive video in; the annotated video (VP8/WebM) and the JSON-lines track out.
set -euo pipefail
in="${1:?usage: file-to-webm.sh IN [OUT.webm] [TRACK.jsonl]}"
out="${2:-annotated.webm}"
track="${3:-track.jsonl}"
exec gst-launch-1.0 -e filesrc location="$in" ! decodebin ! videoconvert \
  ! fouriergait ! colorblob ! diverfuse ! tee name=t \
  t. ! queue ! diveroverlay ! videoconvert ! vp8enc deadline=1 cpu-used=4 target-bitrate=4000000 keyframe-max-dist=60 ! webmmux ! filesink location="$out" \
  t. ! queue ! divercontrolsink location="$track"
