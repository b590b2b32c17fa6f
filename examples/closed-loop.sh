#!/usr/bin/env bash
# The closed loop (docs/closed-loop.md) in one gst-launch line: divertestsrc renders the view
# from a simulated vehicle while the diver swims a route; the trackers find the diver and
# divercontrolsink's commands go back upstream (through the tee and the queues) to steer the
# vehicle. Writes the annotated view and the JSON lines (with the truth and the poses) to DIR.
# 9000 frames: a 5-minute dive. SEED picks the route.
set -euo pipefail
dir="${1:-closed-loop}"
mkdir -p "$dir"
exec gst-launch-1.0 -e divertestsrc vehicle=true route=true seed="${SEED:-1}" num-buffers="${FRAMES:-9000}" ! video/x-raw,width=320,height=240,framerate=30/1 ! queue ! fouriergait ! colorblob ! diverfuse ! tee name=t \
  t. ! queue ! diveroverlay ! videoconvert ! vp8enc deadline=1 cpu-used=4 target-bitrate=1000000 keyframe-max-dist=60 ! webmmux ! filesink location="$dir/closed-loop.webm" \
  t. ! queue ! divercontrolsink location="$dir/closed-loop.jsonl"
