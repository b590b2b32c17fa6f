"""What one clip's JSON-lines track says: frames, duration, when and where a diver was
tracked, how many tracks, how confidently, and the frame to show in the report.

Pure Python on the records divercontrolsink writes (docs/json-schema.md); no GStreamer, so
it is tested on hand-made records (tests/batch/test_track_summary.py).
"""

import json

# A frame has a diver when the followed track, or any track, is "tracking": a measurement
# held it this frame. "coasting" is a track kept from memory and does not count.
PRESENT_STATES = ("tracking",)
TIMELINE_BINS = 120  # the report's presence strip
TRAIL_SECONDS = 2.0  # the track drawn on the thumbnail: this long before the best frame
SEGMENT_GAP_SECONDS = 1.0  # presence interrupted for less than this is one stretch


def read_records(path):
    """The records of a JSON-lines track, and how many lines were not records (a line cut
    by a crash, or not JSON)."""
    records, bad = [], 0
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                record = json.loads(line)
            except ValueError:
                bad += 1
                continue
            if isinstance(record, dict):
                records.append(record)
            else:
                bad += 1
    return records, bad


def _tracks(record):
    divers = record.get("divers")
    if isinstance(divers, list):
        return [d for d in divers if isinstance(d, dict)]
    diver = record.get("diver")
    return [diver] if isinstance(diver, dict) else []


def _present(record):
    return [d for d in _tracks(record) if d.get("state") in PRESENT_STATES]


def _frame_interval(pts, fps):
    """Seconds per frame: the stream's declared frame rate, or else the median spacing of
    the timestamps (containers such as WebM round them to milliseconds)."""
    if fps and fps > 0:
        return 1.0 / fps
    steps = sorted(b - a for a, b in zip(pts, pts[1:]) if b is not None and a is not None and b > a)
    if steps:
        return steps[len(steps) // 2] / 1e9
    return 0.0


def summarise(records, fps=None):
    """The summary of a clip's records (see docs/batch.md for every field)."""
    pts = [r.get("pts") for r in records]
    interval = _frame_interval(pts, fps)
    # Time of each record: its pts from the first, or its index times the interval.
    have_pts = all(isinstance(p, int) for p in pts) and pts
    t0 = pts[0] if have_pts else 0
    times = [(p - t0) / 1e9 for p in pts] if have_pts else [i * interval for i in range(len(records))]
    duration = (times[-1] + interval) if records else 0.0

    present = [_present(r) for r in records]
    diver_frames = sum(1 for p in present if p)
    confidences = [max(float(d.get("confidence") or 0.0) for d in p) for p in present if p]
    track_ids = sorted({d.get("id") for p in present for d in p if d.get("id") is not None})

    timeline = [0.0] * TIMELINE_BINS
    counts = [0] * TIMELINE_BINS
    for t, p in zip(times, present):
        b = min(TIMELINE_BINS - 1, int(t / duration * TIMELINE_BINS)) if duration > 0 else 0
        counts[b] += 1
        timeline[b] += 1.0 if p else 0.0
    timeline = [round(v / c, 3) if c else 0.0 for v, c in zip(timeline, counts)]

    first = records[0] if records else {}
    width, height = first.get("width"), first.get("height")
    return {
        "frames": len(records),
        "width": width,
        "height": height,
        "frame_rate": round(1.0 / interval, 3) if interval > 0 else None,
        "duration_s": round(duration, 3),
        "diver_frames": diver_frames,
        "diver_seconds": round(diver_frames * interval, 3),
        "diver_fraction": round(diver_frames / len(records), 4) if records else 0.0,
        "tracks": len(track_ids),
        "track_ids": track_ids,
        "mean_confidence": round(sum(confidences) / len(confidences), 4) if confidences else None,
        "segments": _segments(times, present, interval, width, height),
        "timeline": timeline,
        "best": _best_frame(records, times, present),
    }


def _segments(times, present, interval, width, height):
    """Stretches of diver presence: start, end, and where in the frame (the mean centre as a
    fraction of the frame) the diver was."""
    segments = []
    current = None
    for t, p in zip(times, present):
        if not p:
            continue
        d = max(p, key=lambda d: float(d.get("confidence") or 0.0))
        if current and t - current["end_s"] <= SEGMENT_GAP_SECONDS:
            current["end_s"] = t + interval
        else:
            current = {"start_s": t, "end_s": t + interval, "_cx": [], "_cy": []}
            segments.append(current)
        if isinstance(d.get("cx"), (int, float)) and isinstance(d.get("cy"), (int, float)):
            current["_cx"].append(d["cx"])
            current["_cy"].append(d["cy"])
    for s in segments:
        cx, cy = s.pop("_cx"), s.pop("_cy")
        s["start_s"] = round(s["start_s"], 3)
        s["end_s"] = round(s["end_s"], 3)
        s["seconds"] = round(s["end_s"] - s["start_s"], 3)
        if cx and width and height:
            s["x"] = round(sum(cx) / len(cx) / width, 3)
            s["y"] = round(sum(cy) / len(cy) / height, 3)
    return segments


def _best_frame(records, times, present):
    """The frame where the diver was tracked most confidently, its box and the track's
    centres over the TRAIL_SECONDS before it; with no diver, the middle frame."""
    best_i, best_d = None, None
    for i, p in enumerate(present):
        for d in p:
            c = float(d.get("confidence") or 0.0)
            if best_d is None or c > float(best_d.get("confidence") or 0.0):
                best_i, best_d = i, d
    if best_i is None:
        if not records:
            return None
        i = len(records) // 2
        return {"frame": records[i].get("frame", i), "pts": records[i].get("pts"),
                "time_s": round(times[i], 3), "confidence": None, "box": None, "trail": []}
    trail = []
    for j in range(best_i, -1, -1):
        if times[best_i] - times[j] > TRAIL_SECONDS:
            break
        for d in present[j]:
            if d.get("id") == best_d.get("id") and isinstance(d.get("cx"), (int, float)):
                trail.append([round(d["cx"], 1), round(d["cy"], 1)])
    trail.reverse()
    box = [best_d.get(k) for k in ("x", "y", "w", "h")]
    return {"frame": records[best_i].get("frame", best_i), "pts": records[best_i].get("pts"),
            "time_s": round(times[best_i], 3), "confidence": round(float(best_d["confidence"]), 4),
            "track_id": best_d.get("id"), "box": box if all(isinstance(v, (int, float)) for v in box) else None,
            "trail": trail}

