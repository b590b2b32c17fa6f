"""divertrack-batch on the files a field archive also holds: a clip with an audio track, the
same clip cut short (a camera that lost power: it plays, and is flagged truncated), raw
Y4M, names with spaces and quotes; and settings that are wrong (an unknown property, a bad
preset line), which stop the batch before any file is analysed.

  test_batch_edge_cases.py WORK_DIR
"""

import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_test_lib as lib  # noqa: E402


def launch(*args):
    subprocess.run(["gst-launch-1.0", "-q", "-e", *args], check=True)


def main():
    if shutil.which("parallel") is None:
        print("GNU parallel is not installed (scripts/install-deps.sh installs Debian's parallel)")
        return lib.SKIP
    work = os.path.abspath(sys.argv[1])
    shutil.rmtree(work, ignore_errors=True)
    folder = os.path.join(work, "day 3 (Ras Mohammed)")
    os.makedirs(folder)
    with_audio = os.path.join(folder, "diver's clip.webm")
    launch("divertestsrc", "num-buffers=120", "!", "video/x-raw,width=320,height=240,framerate=30/1", "!",
           "vp8enc", "deadline=1", "!", "queue", "!", "webmmux", "name=m", "!", "filesink", f"location={with_audio}",
           "audiotestsrc", "num-buffers=130", "!", "audioconvert", "!", "vorbisenc", "!", "queue", "!", "m.")
    data = open(with_audio, "rb").read()
    cut = os.path.join(folder, "cut short.webm")
    with open(cut, "wb") as f:
        f.write(data[: len(data) * 55 // 100])
    y4m = os.path.join(folder, "raw.y4m")
    launch("divertestsrc", "num-buffers=60", "!", "video/x-raw,width=320,height=240,framerate=30/1", "!",
           "y4menc", "!", "filesink", f"location={y4m}")

    # Wrong settings stop the batch at once, naming what is wrong, and analyse nothing.
    out = os.path.join(work, "out")
    for options, words in ((["--set", "colorblob.saturation-minimum=60"], "no property 'saturation-minimum'"),
                           (["--set", "fouriergate.window=3"], "the element must be one of"),
                           (["--set", "colorblob"], "expected element.property = value")):
        p = lib.run_batch(out, [folder], *options, check_status=(2,))
        lib.check(words in p.stdout, f"{options[1]!r} is refused: {words}")
        lib.check(not lib.analyses(out), "and nothing was analysed")

    p = lib.run_batch(out, [folder], "-j", "2", "--set", "colorblob.saturation-min=100", check_status=(0,))
    rows = {os.path.basename(r["path"]): r for r in lib.csv_rows(out)}
    lib.check(sorted(rows) == sorted(["diver's clip.webm", "cut short.webm", "raw.y4m"]) and
              all(r["status"] == "ok" for r in rows.values()), "all three analysed, names with spaces and quotes too")
    summaries = {}
    for entry in json.load(open(os.path.join(out, "batch", "plan.json")))["files"]:
        summaries[os.path.basename(entry["path"])] = json.load(open(os.path.join(out, entry["dir"], "summary.json")))
    full, short = summaries["diver's clip.webm"], summaries["cut short.webm"]
    lib.check(full["frames"] == 120 and not full["warnings"], "the clip with audio: every frame, no warning")
    lib.check(short["frames"] < 100 and any("truncated" in w for w in short["warnings"]),
              f"the cut clip plays to where it was cut ({short['frames']} frames) and is flagged: {short['warnings']}")
    lib.check(summaries["raw.y4m"]["frames"] == 60, "raw Y4M: every frame")
    lib.check(all(s["settings"] == {"colorblob.saturation-min": "100"} for s in summaries.values()),
              "the batch-wide --set reached every file")
    return 0


if __name__ == "__main__":
    sys.exit(main())
