#!/usr/bin/env python3
"""Prints the diver track, gait candidates and colour blobs that gst-divertrack's elements
attach to each video buffer (GstDiverMeta), read in Python through GObject introspection.

Usage: diver_track.py [INPUT]
  INPUT: a video file or URI (decoded with uridecodebin), or a source pipeline fragment such
         as "divertestsrc num-buffers=300"; the default is a 10 s divertestsrc dive scene.

One line per buffer (key=value, so scripts can parse it), then one indented line per gait
candidate and per blob, best first:
  frame=12 pts=400000000 width=720 height=480 track=tracking id=1 x=300 y=180 w=90 h=70 \
      cx=345.0 cy=215.0 confidence=0.93 source=fused gait=2 blobs=3
    gait x=270 y=180 w=180 h=120 score=0.81 frequency=1.40
    blob x=310 y=230 w=40 h=25 area=610
"track=none" when diverfuse has not set a track.

Run from a build tree with `meson devenv -C build python3 examples/python/diver_track.py`,
or after `meson install`.
"""
import os
import sys

import gi

gi.require_version("Gst", "1.0")
gi.require_version("GstApp", "1.0")
gi.require_version("GstDivertrack", "1.0")
# GstApp gives the appsink its methods (try_pull_sample).
from gi.repository import Gst, GstApp, GstDivertrack  # noqa: E402,F401

DEFAULT_SOURCE = "divertestsrc num-buffers=300"
CHAIN = "videoconvert ! fouriergait ! colorblob ! diverfuse"


def source_description(arg):
    if arg is None:
        return DEFAULT_SOURCE
    if Gst.uri_is_valid(arg):
        return "uridecodebin uri=%s" % arg
    if os.path.exists(arg):
        return "uridecodebin uri=%s" % Gst.filename_to_uri(os.path.abspath(arg))
    return arg


def box_fields(box):
    return "x=%d y=%d w=%d h=%d" % (box.x, box.y, box.w, box.h)


def track_fields(meta):
    track = meta.get_track() if meta else None
    if track is None:
        return "track=none"
    return "track=%s id=%u %s cx=%.1f cy=%.1f confidence=%.2f source=%s" % (
        GstDivertrack.diver_track_state_get_nick(track.state), track.id,
        box_fields(track.box), track.cx, track.cy, track.confidence,
        GstDivertrack.diver_track_source_get_nick(track.source))


def print_sample(frame, sample):
    buf = sample.get_buffer()
    caps = sample.get_caps().get_structure(0)
    meta = GstDivertrack.buffer_get_diver_meta(buf)
    n_gait = meta.get_n_gait_candidates() if meta else 0
    n_blobs = meta.get_n_blobs() if meta else 0
    pts = "null" if buf.pts == Gst.CLOCK_TIME_NONE else str(buf.pts)
    print("frame=%d pts=%s width=%d height=%d %s gait=%d blobs=%d" % (
        frame, pts, caps.get_value("width"), caps.get_value("height"), track_fields(meta),
        n_gait, n_blobs))
    for i in range(n_gait):
        c = meta.get_gait_candidate(i)
        print("  gait %s score=%.2f frequency=%.2f" % (box_fields(c.box), c.score, c.frequency))
    for i in range(n_blobs):
        b = meta.get_blob(i)
        print("  blob %s area=%u" % (box_fields(b.box), b.area))


def main(argv):
    Gst.init(None)
    pipeline = Gst.parse_launch("%s ! %s ! appsink name=sink sync=false" % (
        source_description(argv[1] if len(argv) > 1 else None), CHAIN))
    sink = pipeline.get_by_name("sink")
    pipeline.set_state(Gst.State.PLAYING)
    frame = 0
    while True:
        sample = sink.try_pull_sample(Gst.CLOCK_TIME_NONE)
        if sample is None:  # EOS or error: the bus says which
            break
        print_sample(frame, sample)
        frame += 1
    msg = pipeline.get_bus().timed_pop_filtered(0, Gst.MessageType.ERROR)
    pipeline.set_state(Gst.State.NULL)
    if msg is not None:
        err, debug = msg.parse_error()
        print("error: %s (%s)" % (err.message, debug), file=sys.stderr)
        return 1
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
