"""Analyses one clip: decode ! fouriergait ! colorblob ! diverfuse ! divercontrolsink (and an
annotated WebM when asked), then a thumbnail of the frame where the diver was tracked most
confidently, then the clip's summary. Runs in a child process of the batch task
(batch_task.py), so a crash in a decoder costs one attempt, not the batch.

Every output is written under NAME.part and renamed once whole; summary.json is renamed
last and is what marks the clip done. The last line on stdout is a JSON object: {"ok": true}
or {"ok": false, "error": "..."}.
"""

import argparse
import json
import os
import sys
import time
import uuid

import gi

gi.require_version("Gst", "1.0")
from gi.repository import GLib, Gst  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_files  # noqa: E402
import track_summary  # noqa: E402

SCHEMA = "divertrack-batch-summary/1"
THUMB_WIDTH = 320
# No frame analysed for this long: the clip is given up (a hung decoder, a stalled share).
STALL_SECONDS = int(os.environ.get("DIVERTRACK_BATCH_STALL_SECONDS", "60"))
MAX_MESSAGES = 20  # warnings or errors kept per clip


class AnalysisError(Exception):
    pass


HEARTBEAT = {"path": None}


def beat():
    """Tells the task this process is still working (batch_task.py kills it otherwise)."""
    if HEARTBEAT["path"]:
        try:
            os.utime(HEARTBEAT["path"])
        except OSError:
            pass


def give_up(error):
    """A pipeline that stopped: say why and leave at once. Setting a pipeline whose streaming
    thread is stuck to NULL would block for ever."""
    print(json.dumps({"ok": False, "error": error}), flush=True)
    os._exit(1)


def _message_text(message):
    if message.type == Gst.MessageType.ERROR:
        err, debug = message.parse_error()
    else:
        err, debug = message.parse_warning()
    source = message.src.get_name() if message.src else "pipeline"
    if debug:  # for the attempt's log; the summary keeps the readable part
        print(f"{source}: {err.message}\n  {debug}", file=sys.stderr, flush=True)
    return f"{source}: {err.message}"


def _apply_settings(pipeline, settings):
    """settings: {"element.property": "value"}, values as gst-launch parses them. A property
    named preset (colorblob's) goes first: setting it loads a whole set of the others, which
    the other settings then adjust, whatever order they were written in."""
    for key, value in sorted(settings.items(), key=lambda kv: kv[0].split(".", 1)[1] != "preset"):
        element_name, prop = key.split(".", 1)
        element = pipeline.get_by_name(element_name)
        if element is None:
            raise AnalysisError(f"setting {key}: no element '{element_name}' in the pipeline")
        if element.find_property(prop) is None:
            raise AnalysisError(f"setting {key}: {element_name} has no property '{prop}'")
        Gst.util_set_object_arg(element, prop, str(value))


def _run(pipeline, on_frame_count=None, stream=None):
    """Plays a pipeline to EOS. Returns (warnings, errors, seconds); stops at the first error
    or when no frame has passed for STALL_SECONDS. stream["declared_s"]: the duration the
    container declares, asked at EOS."""
    warnings, errors = [], []
    loop = GLib.MainLoop()
    bus = pipeline.get_bus()
    frames = {"last": 0, "since": time.monotonic()}

    def on_message(_bus, message):
        t = message.type
        if t == Gst.MessageType.EOS:
            if stream is not None:
                ok, duration = pipeline.query_duration(Gst.Format.TIME)
                stream["declared_s"] = duration / Gst.SECOND if ok and duration > 0 else None
            loop.quit()
        elif t == Gst.MessageType.ERROR:
            if len(errors) < MAX_MESSAGES:
                errors.append(_message_text(message))
            loop.quit()
        elif t == Gst.MessageType.WARNING:
            text = _message_text(message)
            if text not in warnings and len(warnings) < MAX_MESSAGES:
                warnings.append(text)
        return True

    def watchdog():
        beat()
        n = on_frame_count() if on_frame_count else 0
        if n != frames["last"]:
            frames["last"], frames["since"] = n, time.monotonic()
        elif time.monotonic() - frames["since"] > STALL_SECONDS:
            give_up(f"stalled: no frame for {STALL_SECONDS} s after frame {n}")
        return True

    bus.add_signal_watch()
    handler = bus.connect("message", on_message)
    timer = GLib.timeout_add_seconds(2, watchdog)
    start = time.monotonic()
    try:
        if pipeline.set_state(Gst.State.PLAYING) == Gst.StateChangeReturn.FAILURE:
            # The error message that says why is still on the bus.
            GLib.timeout_add(200, loop.quit)
        loop.run()
    finally:
        seconds = time.monotonic() - start
        GLib.source_remove(timer)
        bus.disconnect(handler)
        bus.remove_signal_watch()
        pipeline.set_state(Gst.State.NULL)
    # Errors posted before the watch started (a failed state change) are still queued.
    while True:
        message = bus.pop_filtered(Gst.MessageType.ERROR | Gst.MessageType.WARNING)
        if message is None:
            break
        target = errors if message.type == Gst.MessageType.ERROR else warnings
        text = _message_text(message)
        if text not in target and len(target) < MAX_MESSAGES:
            target.append(text)
    return warnings, errors, seconds


def _analysis_pipeline(uri, track_part, annotated_part):
    launch = (
        "uridecodebin name=decode caps=\"video/x-raw;audio/x-raw\" ! "
        "videoconvert ! video/x-raw,format=I420 ! "
        "fouriergait name=fouriergait ! colorblob name=colorblob ! diverfuse name=diverfuse ! "
        "identity name=counter silent=true ! tee name=t "
        "t. ! queue ! divercontrolsink name=divercontrolsink sync=false "
    )
    if annotated_part:
        launch += (
            "t. ! queue max-size-buffers=30 ! diveroverlay name=diveroverlay ! videoconvert ! "
            "vp8enc deadline=1 cpu-used=8 target-bitrate=2000000 keyframe-max-dist=60 threads=1 ! "
            "webmmux ! filesink name=annotated "
        )
    # Paths set as properties, not in the launch line: no quoting to get wrong.
    pipeline = Gst.parse_launch(launch)
    pipeline.get_by_name("decode").set_property("uri", uri)
    pipeline.get_by_name("divercontrolsink").set_property("location", track_part)
    if annotated_part:
        pipeline.get_by_name("annotated").set_property("location", annotated_part)
    return pipeline


def _thumbnail(uri, pts, frame, width, height, part_path):
    """The decoded frame at pts (nanoseconds), scaled to THUMB_WIDTH, as a PNG. Seeks when
    the file allows it, and otherwise decodes from the start up to that frame (counting
    frames when the stream has no timestamps)."""
    thumb_height = max(2, round(THUMB_WIDTH * height / width / 2) * 2) if width and height else 240
    pipeline = Gst.parse_launch(
        "uridecodebin name=decode caps=\"video/x-raw;audio/x-raw\" ! videoconvert ! videoscale ! "
        f"video/x-raw,format=RGB,width={THUMB_WIDTH},height={thumb_height},pixel-aspect-ratio=1/1 ! "
        "appsink name=sink sync=false max-buffers=2"
    )
    pipeline.get_by_name("decode").set_property("uri", uri)
    sink = pipeline.get_by_name("sink")
    pipeline.set_state(Gst.State.PAUSED)
    try:
        result, _state, _pending = pipeline.get_state(60 * Gst.SECOND)
        if result != Gst.StateChangeReturn.SUCCESS:
            raise AnalysisError("thumbnail: the file does not decode a second time")
        target = pts if isinstance(pts, int) else 0
        seeked = target > 0 and pipeline.seek_simple(
            Gst.Format.TIME, Gst.SeekFlags.FLUSH | Gst.SeekFlags.ACCURATE, target)
        if seeked:
            pipeline.get_state(60 * Gst.SECOND)
        pipeline.set_state(Gst.State.PLAYING)
        sample, chosen, index = None, None, 0
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            beat()
            s = sink.emit("try-pull-sample", 30 * Gst.SECOND)
            if s is None:
                break  # EOS: keep the last frame seen
            sample = s
            buffer_pts = s.get_buffer().pts
            if buffer_pts == Gst.CLOCK_TIME_NONE or not isinstance(pts, int):
                if index >= (frame or 0):
                    chosen = s
                    break
            elif buffer_pts >= target:
                chosen = s
                break
            index += 1
        if sample is None:
            raise AnalysisError("thumbnail: no frame decoded")
        reached = chosen is not None  # else the last frame decoded before EOS or the deadline
        sample = chosen or sample
    finally:
        pipeline.set_state(Gst.State.NULL)
    encoder = Gst.parse_launch(
        "appsrc name=src ! videoconvert ! pngenc snapshot=true ! filesink name=file")
    encoder.get_by_name("file").set_property("location", part_path)
    src = encoder.get_by_name("src")
    src.set_property("caps", sample.get_caps())
    src.set_property("format", Gst.Format.TIME)
    buffer = sample.get_buffer().copy()
    buffer.pts = 0
    src.emit("push-buffer", buffer)
    src.emit("end-of-stream")
    _warnings, errors, _ = _run(encoder)
    if errors:
        raise AnalysisError("thumbnail: " + errors[0])
    return thumb_height, reached


def _append_line(path, record):
    """One line, appended whole (O_APPEND: concurrent tasks' lines do not interleave)."""
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        os.write(fd, (json.dumps(record) + "\n").encode())
    finally:
        os.close(fd)


def analyse(path, out_dir, settings, annotate, settings_key="", analyses_log=None):
    os.makedirs(out_dir, exist_ok=True)
    uri = Gst.filename_to_uri(os.path.abspath(path))
    names = {"track": "track.jsonl", "thumbnail": "thumb.png"}
    if annotate:
        names["annotated"] = "annotated.webm"
    parts = {k: os.path.join(out_dir, v + ".part") for k, v in names.items()}
    stat = os.stat(path)

    pipeline = _analysis_pipeline(uri, parts["track"], parts.get("annotated"))
    _apply_settings(pipeline, settings)
    counter_pad = pipeline.get_by_name("counter").get_static_pad("src")
    count = {"n": 0}

    def on_buffer(_pad, _info):
        count["n"] += 1
        return Gst.PadProbeReturn.OK

    counter_pad.add_probe(Gst.PadProbeType.BUFFER, on_buffer)
    fps = {"value": None}

    def on_caps(pad, _param):
        caps = pad.get_current_caps()
        if caps:
            ok, num, den = caps.get_structure(0).get_fraction("framerate")
            fps["value"] = num / den if ok and num > 0 and den > 0 else None

    counter_pad.connect("notify::caps", on_caps)
    stream = {}
    warnings, errors, seconds = _run(pipeline, lambda: count["n"], stream)
    if errors:
        raise AnalysisError(errors[0] + (f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""))
    if not os.path.exists(parts["track"]):
        raise AnalysisError("no video stream was analysed")
    records, bad_lines = track_summary.read_records(parts["track"])
    if not records:
        raise AnalysisError("the file decoded to no video frame")
    if bad_lines:
        warnings.append(f"{bad_lines} lines of the track were not JSON records")

    beat()
    summary = track_summary.summarise(records, fps["value"])
    declared = stream.get("declared_s")
    summary["declared_duration_s"] = round(declared, 3) if declared else None
    if declared and summary["duration_s"] < 0.9 * declared - 0.5:
        # A camera that lost power, a copy cut short: the container promised more.
        warnings.append(f"the video ends at {summary['duration_s']:.1f} s of the "
                        f"{declared:.1f} s its container declares: truncated?")
    best = summary["best"]
    try:
        thumb_height, reached = _thumbnail(uri, best["pts"] if best else None, best["frame"] if best else 0,
                                           summary["width"], summary["height"], parts["thumbnail"])
        if best and not reached:
            # Not the best frame: the box and the trail would be drawn on another picture.
            best["box"], best["trail"] = None, []
            warnings.append("thumbnail: the most confident frame was not reached a second time; "
                            "it shows a later frame, without the track")
    except (AnalysisError, GLib.Error) as e:
        # The track is whole: a missing picture is worth a warning, not the file.
        warnings.append(str(e))
        thumb_height = None
        names.pop("thumbnail")
        parts.pop("thumbnail")

    # Every output on the disk before the summary that says they are whole.
    for key, part in parts.items():
        batch_files.fsync_path(part)
        os.replace(part, os.path.join(out_dir, names[key]))
    run_id = uuid.uuid4().hex
    summary.update({
        "schema": SCHEMA,
        "status": "ok",
        "source": {"path": os.path.abspath(path), "size": stat.st_size, "mtime_ns": stat.st_mtime_ns},
        "analysis_seconds": round(seconds, 3),
        "analysis_fps": round(len(records) / seconds, 1) if seconds > 0 else None,
        "settings": settings,
        "warnings": warnings,
        "errors": [],
        "outputs": dict(names),
        "thumbnail_size": [THUMB_WIDTH, thumb_height] if thumb_height else None,
        "settings_key": settings_key,
        "run_id": run_id,
        "analysed_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "host": os.uname().nodename,
    })
    batch_files.write_json_atomic(os.path.join(out_dir, "summary.json"), summary)
    batch_files.fsync_path(out_dir)
    if analyses_log:
        _append_line(analyses_log, {"path": summary["source"]["path"], "run_id": run_id,
                                    "seconds": summary["analysis_seconds"], "host": summary["host"],
                                    "pid": os.getpid(), "at": summary["analysed_at"]})
    return summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input")
    parser.add_argument("out_dir")
    parser.add_argument("--settings", default="{}", help="JSON object: element.property -> value")
    parser.add_argument("--annotate", action="store_true")
    parser.add_argument("--settings-key", default="", help="recorded in the summary (batch_files.settings_key)")
    parser.add_argument("--heartbeat", help="a file to touch while working")
    parser.add_argument("--analyses-log", help="append a line here once the summary is in place")
    args = parser.parse_args()
    HEARTBEAT["path"] = args.heartbeat
    Gst.init(None)
    try:
        summary = analyse(args.input, args.out_dir, json.loads(args.settings), args.annotate,
                          args.settings_key, args.analyses_log)
    except (AnalysisError, GLib.Error, OSError) as e:
        print(json.dumps({"ok": False, "error": str(e)}), flush=True)
        return 1
    except Exception as e:  # a bug of ours: still one result line, the traceback in the log
        import traceback
        traceback.print_exc()
        print(json.dumps({"ok": False, "error": f"internal error: {type(e).__name__}: {e}"}), flush=True)
        return 1
    print(json.dumps({"ok": True, "frames": summary["frames"]}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
