#!/usr/bin/env python3
"""Runs an example program (examples/c/diver_track, examples/python/diver_track.py) on a
divertestsrc scene and checks the lines it prints: one per frame, a diver tracked after the
warm-up, every box inside the frame, as many gait and blob lines as announced. With
--same-as, a second program given the same input must print exactly the same lines (the
Python binding reads what the C API reads).

Usage: check_track_lines.py --frames N --width W --height H [--same-as PROG...] -- PROG...
"""
import argparse
import re
import subprocess
import sys

FIELD = re.compile(r"(\w+)=(\S+)")
WARMUP_S = 2.0  # the gait window (15 frames) and track confirmation, with margin
MIN_TRACKED = 0.8  # of the frames after warm-up; divertestsrc's default scene measures ~0.97


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd, source):
    proc = subprocess.run(cmd + [source], capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        fail("%s exited %d:\n%s" % (" ".join(cmd), proc.returncode, proc.stderr))
    return proc.stdout.splitlines()


def check_box(where, f, width, height):
    x, y, w, h = (int(f[k]) for k in ("x", "y", "w", "h"))
    if x < 0 or y < 0 or w < 0 or h < 0 or x + w > width or y + h > height:
        fail("%s: box %d,%d %dx%d outside the %dx%d frame" % (where, x, y, w, h, width, height))
    return w * h


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, required=True)
    ap.add_argument("--width", type=int, required=True)
    ap.add_argument("--height", type=int, required=True)
    ap.add_argument("--rate", type=int, default=30)
    ap.add_argument("--same-as", nargs="+", default=None)
    ap.add_argument("cmd", nargs="+")
    args = ap.parse_args()

    source = "divertestsrc num-buffers=%d ! video/x-raw,width=%d,height=%d,framerate=%d/1" % (
        args.frames, args.width, args.height, args.rate)
    lines = run(args.cmd, source)

    frames, tracked_late, late, gait_lines, blob_lines = 0, 0, 0, 0, 0
    expect_gait = expect_blobs = 0
    last_pts = -1
    for line in lines:
        f = dict(FIELD.findall(line))
        if line.startswith("frame="):
            if expect_gait or expect_blobs:
                fail("frame %d: %d gait and %d blob lines missing" % (frames - 1, expect_gait,
                                                                      expect_blobs))
            if int(f["frame"]) != frames:
                fail("frame numbers skip: %s after %d" % (f["frame"], frames - 1))
            if (int(f["width"]), int(f["height"])) != (args.width, args.height):
                fail("frame %d: size %sx%s" % (frames, f["width"], f["height"]))
            pts = int(f["pts"])
            if pts <= last_pts:
                fail("frame %d: pts %d not after %d" % (frames, pts, last_pts))
            last_pts = pts
            expect_gait, expect_blobs = int(f["gait"]), int(f["blobs"])
            if f["track"] not in ("none", "searching", "tracking", "coasting", "lost"):
                fail("frame %d: unknown track state %s" % (frames, f["track"]))
            if f["track"] in ("tracking", "coasting"):
                if check_box("frame %d track" % frames, f, args.width, args.height) == 0:
                    fail("frame %d: %s with an empty box" % (frames, f["track"]))
                cx, cy = float(f["cx"]), float(f["cy"])
                if not (0 <= cx <= args.width and 0 <= cy <= args.height):
                    fail("frame %d: centre %.1f,%.1f outside the frame" % (frames, cx, cy))
                if not 0.0 <= float(f["confidence"]) <= 1.0:
                    fail("frame %d: confidence %s" % (frames, f["confidence"]))
                if int(f["id"]) < 1:
                    fail("frame %d: track id %s" % (frames, f["id"]))
            if pts >= WARMUP_S * 1e9:
                late += 1
                tracked_late += f["track"] == "tracking"
            frames += 1
        elif line.startswith("  gait "):
            check_box("frame %d gait" % (frames - 1), f, args.width, args.height)
            expect_gait -= 1
            gait_lines += 1
        elif line.startswith("  blob "):
            check_box("frame %d blob" % (frames - 1), f, args.width, args.height)
            if int(f["area"]) <= 0:
                fail("frame %d: blob of area %s" % (frames - 1, f["area"]))
            expect_blobs -= 1
            blob_lines += 1
        else:
            fail("unexpected line: %r" % line)
        if expect_gait < 0 or expect_blobs < 0:
            fail("frame %d: more gait or blob lines than announced" % (frames - 1))

    if frames != args.frames:
        fail("%d frames printed, expected %d" % (frames, args.frames))
    if gait_lines == 0 or blob_lines == 0:
        fail("%d gait and %d blob lines: a section never arrived" % (gait_lines, blob_lines))
    share = tracked_late / late if late else 0.0
    print("%d frames, tracking in %d of %d after %.0f s (%.2f), %d gait and %d blob lines" % (
        frames, tracked_late, late, WARMUP_S, share, gait_lines, blob_lines))
    if share < MIN_TRACKED:
        fail("the diver is tracked in %.2f of the frames after warm-up, expected >= %.2f" % (
            share, MIN_TRACKED))

    if args.same_as:
        other = run(args.same_as, source)
        if other != lines:
            diff = next(i for i, (a, b) in enumerate(zip(lines + [""], other + [""])) if a != b)
            fail("%s and %s differ at line %d:\n  %s\n  %s" % (
                args.cmd[-1], args.same_as[-1], diff + 1, (lines + [""])[diff],
                (other + [""])[diff]))
        print("%s prints the same %d lines" % (args.same_as[-1], len(other)))


if __name__ == "__main__":
    main()
