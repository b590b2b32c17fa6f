#!/usr/bin/env python3
"""Checks a divercontrolsink JSON-lines file against the DESIGN.md record.

check_jsonl.py FILE [--lines N] [--full]
check_jsonl.py --launch GST_LAUNCH FILE   (runs a videotestsrc pipeline into FILE first)

Every line must parse on its own and carry every field with the right type; --full also
requires a line with a diver, a gait candidate and a blob. Exit 0 when all is well.
"""
import json
import subprocess
import sys

NUMBER = (int, float)


def fail(msg):
    print("check_jsonl: " + msg, file=sys.stderr)
    sys.exit(1)


def check_box(obj, where):
    for k in ("x", "y", "w", "h"):
        if not isinstance(obj.get(k), int) or isinstance(obj.get(k), bool):
            fail(f"{where}: '{k}' is not an integer: {obj.get(k)!r}")


def check_fields(obj, fields, where):
    for name, types in fields.items():
        if name not in obj:
            fail(f"{where}: missing '{name}'")
        v = obj[name]
        if isinstance(v, bool) and bool not in types:
            fail(f"{where}: '{name}' is a boolean")
        if not isinstance(v, types):
            fail(f"{where}: '{name}' has type {type(v).__name__}")


def check_line(n, text):
    where = f"line {n}"
    try:
        r = json.loads(text)
    except json.JSONDecodeError as e:
        fail(f"{where}: not JSON ({e}): {text!r}")
    if not isinstance(r, dict):
        fail(f"{where}: not an object")
    check_fields(r, {"frame": (int,), "pts": (int, type(None)), "width": (int,),
                     "height": (int,), "diver": (dict, type(None)), "gait": (list,),
                     "blobs": (list,), "command": (dict,)}, where)
    if r["frame"] < 0 or r["width"] <= 0 or r["height"] <= 0:
        fail(f"{where}: bad frame/size")
    d = r["diver"]
    if d is not None:
        check_fields(d, {"state": (str,), "cx": NUMBER, "cy": NUMBER, "confidence": NUMBER,
                         "source": (str,), "id": (int,)}, where + " diver")
        check_box(d, where + " diver")
        if d["state"] not in ("tracking", "coasting"):
            fail(f"{where}: diver present in state {d['state']}")
        if d["source"] not in ("fused", "gait", "color"):
            fail(f"{where}: diver source {d['source']}")
    for i, g in enumerate(r["gait"]):
        check_fields(g, {"score": NUMBER, "frequency": NUMBER}, f"{where} gait[{i}]")
        check_box(g, f"{where} gait[{i}]")
    for i, b in enumerate(r["blobs"]):
        check_fields(b, {"area": (int,)}, f"{where} blobs[{i}]")
        check_box(b, f"{where} blobs[{i}]")
    c = r["command"]
    check_fields(c, {"yaw": NUMBER, "pitch": NUMBER, "surge": NUMBER, "valid": (bool,)},
                 where + " command")
    for k in ("yaw", "pitch", "surge"):
        if not -1.0 <= c[k] <= 1.0:
            fail(f"{where}: command {k} {c[k]} outside -1..1")
        if not c["valid"] and c[k] != 0:
            fail(f"{where}: invalid command is not neutral")
    if c["valid"] and d is None:
        fail(f"{where}: valid command without a diver")
    return r


def main(argv):
    args = list(argv)
    lines_expected = None
    full = False
    launch = None
    if "--full" in args:
        args.remove("--full")
        full = True
    if "--lines" in args:
        i = args.index("--lines")
        lines_expected = int(args[i + 1])
        del args[i:i + 2]
    if "--launch" in args:
        i = args.index("--launch")
        launch = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1:
        fail(__doc__)
    path = args[0]
    if launch:
        lines_expected = 30
        cmd = [launch, "-q", "videotestsrc", "num-buffers=30", "!",
               "video/x-raw,width=320,height=240,framerate=30/1", "!", "divercontrolsink",
               "location=" + path]
        # No timeout of its own: meson's (scaled under the sanitizers and valgrind) applies.
        subprocess.run(cmd, check=True)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if text and not text.endswith("\n"):
        fail("last line not terminated")
    records = [check_line(n + 1, t) for n, t in enumerate(text.splitlines())]
    if lines_expected is not None and len(records) != lines_expected:
        fail(f"{len(records)} lines, expected {lines_expected}")
    if full:
        if not any(r["diver"] for r in records):
            fail("no line with a diver")
        if not any(r["gait"] for r in records) or not any(r["blobs"] for r in records):
            fail("no line with gait candidates and blobs")
    print(f"check_jsonl: {len(records)} records OK")


if __name__ == "__main__":
    main(sys.argv[1:])
