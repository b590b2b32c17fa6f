#!/usr/bin/env bash
# The robot's camera, live: the overlay on screen and servo commands to the vehicle as JSON
# datagrams (add protocol=mavlink for an ArduSub autopilot; see docs/robot.md).
# Without a camera: replace the v4l2src ... caps with `videotestsrc is-live=true`.
set -euo pipefail
device="${1:-/dev/video0}"
host="${2:-127.0.0.1}"
port="${3:-14660}"
exec gst-launch-1.0 v4l2src device="$device" ! video/x-raw,framerate=30/1 ! videoconvert \
  ! fouriergait ! colorblob ! diverfuse ! tee name=t \
  t. ! queue leaky=downstream max-size-buffers=2 ! diveroverlay ! videoconvert ! autovideosink sync=false \
  t. ! queue leaky=downstream max-size-buffers=2 ! divercontrolsink udp-host="$host" udp-port="$port" timeout=300
