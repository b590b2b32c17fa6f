#!/usr/bin/env bash
# An RTSP camera (an IP camera in a housing, or the vehicle's stream): same chain as the
# live camera; latency kept low, late frames dropped rather than queued.
set -euo pipefail
url="${1:?usage: rtsp.sh rtsp://host/stream [HOST] [PORT]}"
host="${2:-127.0.0.1}"
port="${3:-14660}"
exec gst-launch-1.0 rtspsrc location="$url" latency=100 drop-on-latency=true ! decodebin ! videoconvert \
  ! fouriergait ! colorblob ! diverfuse ! tee name=t \
  t. ! queue leaky=downstream max-size-buffers=2 ! diveroverlay ! videoconvert ! autovideosink sync=false \
  t. ! queue leaky=downstream max-size-buffers=2 ! divercontrolsink udp-host="$host" udp-port="$port"
