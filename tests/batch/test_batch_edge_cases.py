"""divertrack-batch on what a field archive also holds, and on what users get wrong:

- a clip with an audio track; the same clip cut short (a camera that lost power: it plays,
  and is flagged truncated); raw Y4M; names with spaces, quotes and bytes that are not
  UTF-8; a symlinked folder (followed); macOS's ._ files (skipped); a broken link (listed
  as failed, the batch goes on);
- wrong settings (an unknown property, a value the property does not take, a bad preset
  line, diveroverlay without --annotate) stop the batch before any file is analysed;
- --list, --preset, a glob whose folder holds a preset, --annotate, --sshlogin ':'; a re-run
  with other settings analyses again;
- a task killed on its own (not its analysis): the analysis dies with it, and the next run
  writes a whole result.

  test_batch_edge_cases.py WORK_DIR ARCHIVE_DIR
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_test_lib as lib  # noqa: E402


def launch(*args):
    subprocess.run(["gst-launch-1.0", "-q", "-e", *args], check=True)


def clip(path, frames, size="320x240"):
    w, h = size.split("x")
    launch("divertestsrc", f"num-buffers={frames}", "!", f"video/x-raw,width={w},height={h},framerate=30/1",
           "!", "vp8enc", "deadline=1", "cpu-used=8", "!", "webmmux", "!", "filesink", f"location={path}")


def plan_entries(out):
    return {e["path"]: e for e in json.load(open(os.path.join(out, "batch", "plan.json")))["files"]}


def processes_running(needle):
    found = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                cmdline = open(f"/proc/{pid}/cmdline", "rb").read()
            except OSError:
                continue
            if needle.encode() in cmdline and b"analyse_clip.py" in cmdline:
                found.append(int(pid))
    return found


def main():
    work = lib.parallel_work_dir(sys.argv[1])
    if work is None:
        return lib.SKIP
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
    latin1 = os.fsdecode(os.path.join(os.fsencode(folder), b"caf\xe9.webm"))  # not UTF-8
    shutil.copy(with_audio, latin1)
    with open(os.path.join(folder, "._diver's clip.webm"), "wb") as f:
        f.write(b"\x00\x05\x16\x07 AppleDouble")
    os.symlink(os.path.join(work, "nowhere.mp4"), os.path.join(folder, "broken link.mp4"))
    elsewhere = os.path.join(work, "elsewhere")
    os.makedirs(elsewhere)
    linked_clip = os.path.join(elsewhere, "linked.webm")
    clip(linked_clip, 60)
    os.symlink(elsewhere, os.path.join(folder, "linked folder"))

    # Wrong settings stop the batch at once, naming what is wrong, and analyse nothing.
    out = os.path.join(work, "out")
    for options, words in (
            (["--set", "colorblob.saturation-minimum=60"], "no property 'saturation-minimum'"),
            (["--set", "colorblob.saturation-min=abc"], "takes a number from 0 to 255"),
            (["--set", "colorblob.saturation-min=100000"], "takes a number from 0 to 255"),
            (["--set", "colorblob.preset=purple"], "takes one of"),
            (["--set", "fouriergate.window=3"], "the element must be one of"),
            (["--set", "colorblob"], "expected element.property = value"),
            (["--set", "diveroverlay.show-blobs=false"], "(--annotate)"),
            (["--set", "fouriergait.decay=inf"], "takes a number from"),
            (["--set", "colorblob.name=fins"], "the batch sets it itself"),
            (["--set", "divercontrolsink.location=/tmp/x.jsonl"], "the batch sets it itself")):
        p = lib.run_batch(out, [folder], *options, check_status=(2,))
        lib.check(words in p.stdout, f"{options[1]!r} is refused: {words}")
        lib.check(not lib.summaries(out), "and nothing was analysed")

    # Values GStreamer takes are taken: t for true, a quoted string, octal.
    p = lib.run_batch(out, [folder], "--plan-only", "--set", "colorblob.post-messages=t", "--set",
                      'diverfuse.roi-type="diver two"', "--set", "colorblob.saturation-min=0140", check_status=(0,))
    lib.check(True, "t, a quoted string and an octal number are taken")
    # A folder preset's bad value is refused even where another folder's value of the key wins.
    bad = os.path.join(work, "presets")
    for sub, value in (("a", "abc"), ("b", "60")):
        os.makedirs(os.path.join(bad, sub))
        shutil.copy(y4m, os.path.join(bad, sub, "x.y4m"))
        with open(os.path.join(bad, sub, "divertrack-batch.preset"), "w") as f:
            f.write(f"colorblob.saturation-min = {value}\n")
    p = lib.run_batch(os.path.join(work, "out-presets"), [bad], check_status=(2,))
    lib.check("a/divertrack-batch.preset: colorblob.saturation-min = abc" in p.stdout,
              "a bad value in one folder's preset is refused, naming the preset")
    # colorblob.preset goes first whatever the order: it loads a whole box the others adjust.
    sys.path.insert(0, os.path.join(lib.ROOT, "scripts", "batch"))
    import analyse_clip
    from gi.repository import Gst
    Gst.init(None)
    pipeline = Gst.parse_launch("videotestsrc ! colorblob name=colorblob ! fakesink")
    analyse_clip._apply_settings(pipeline, {"colorblob.saturation-min": "60", "colorblob.preset": "orange"})
    lib.check(pipeline.get_by_name("colorblob").get_property("saturation-min") == 60,
              "a preset set after saturation-min does not undo it")

    p = lib.run_batch(out, [folder], "-j", "2", "--set", "colorblob.saturation-min=100", check_status=(3,))
    rows = {os.path.basename(r["path"]): r for r in lib.csv_rows(out)}
    expected = {"diver's clip.webm", "cut short.webm", "raw.y4m", "caf\ufffd.webm", "linked.webm", "broken link.mp4"}
    lib.check(set(rows) == expected, f"the six files, no ._ file ({sorted(rows)})")
    lib.check(all(r["status"] == "ok" for n, r in rows.items() if n != "broken link.mp4"),
              "all analysed: spaces, quotes, a non-UTF-8 name, a symlinked folder")
    lib.check(rows["broken link.mp4"]["status"] == "failed" and "cannot read" in rows["broken link.mp4"]["error"],
              f"the broken link is listed failed: {rows['broken link.mp4']['error']}")
    s = lib.summaries(out)
    full, short = s[with_audio], s[cut]
    lib.check(full["frames"] == 120 and not full["warnings"], "the clip with audio: every frame, no warning")
    lib.check(short["frames"] < 100 and any("truncated" in w for w in short["warnings"]),
              f"the cut clip plays to where it was cut ({short['frames']} frames) and is flagged: {short['warnings']}")
    lib.check(s[y4m]["frames"] == 60, "raw Y4M: every frame")
    lib.check(s[latin1]["frames"] == 120, "the non-UTF-8 name: every frame")
    lib.check(all(x["settings"] == {"colorblob.saturation-min": "100"} for x in s.values()),
              "the batch-wide --set reached every file")
    html = open(os.path.join(out, "report.html"), encoding="utf-8").read()
    lib.check("caf\ufffd.webm" in html, "the report shows the non-UTF-8 name, readable")

    # Other settings: every file again. The same: none.
    before = {k: v["run_id"] for k, v in s.items()}
    lib.run_batch(out, [folder], "-j", "2", "--set", "colorblob.saturation-min=100", check_status=(3,))
    lib.check({k: v["run_id"] for k, v in lib.summaries(out).items()} == before, "the same settings: nothing again")
    lib.run_batch(out, [folder], "-j", "2", "--set", "colorblob.saturation-min=90", check_status=(3,))
    after = lib.summaries(out)
    lib.check(all(after[k]["run_id"] != before[k] for k in before) and
              all(v["settings"] == {"colorblob.saturation-min": "90"} for v in after.values()),
              "other settings: every file again, with them")

    # --list, --preset, a glob's folder preset, --annotate.
    survey = os.path.join(work, "survey")
    os.makedirs(os.path.join(survey, "north", "deep"))
    a, b = os.path.join(survey, "north", "a.webm"), os.path.join(survey, "north", "deep", "b.webm")
    clip(a, 45)
    clip(b, 45)
    with open(os.path.join(survey, "north", "divertrack-batch.preset"), "w") as f:
        f.write("colorblob.min-area = 0.0003   # small fins far off\n")
    with open(os.path.join(work, "batch.preset"), "w") as f:
        f.write("# the season's defaults\ndiverfuse.confirm-hits = 4\n")
    listing = os.path.join(work, "list.txt")
    with open(listing, "w") as f:
        f.write(f"# one more\n{os.path.relpath(y4m, work)}\n")
    out2 = os.path.join(work, "out2")
    # Through parallel's --sshlogin as well, with ':' (this machine: no ssh server here), so
    # the remote plumbing (--env GST_PLUGIN_PATH, PATH) is what runs the tasks.
    lib.run_batch(out2, [os.path.join(survey, "**", "*.webm")], "--list", listing, "--preset",
                  os.path.join(work, "batch.preset"), "--annotate", "-j", "2", "-S", ":", check_status=(0,))
    s2 = lib.summaries(out2)
    lib.check(sorted(s2) == sorted([a, b, y4m]), "a glob and a --list together, run through --sshlogin :")
    for path in (a, b):
        lib.check(s2[path]["settings"] == {"diverfuse.confirm-hits": "4", "colorblob.min-area": "0.0003"},
                  f"{os.path.relpath(path, survey)}: --preset, then the preset of the glob's folder")
    lib.check(s2[y4m]["settings"] == {"diverfuse.confirm-hits": "4"}, "the listed file: --preset only")
    for path, summary in s2.items():
        video = os.path.join(out2, plan_entries(out2)[path]["dir"], "annotated.webm")
        with open(video, "rb") as f:
            lib.check(f.read(4) == b"\x1a\x45\xdf\xa3" and os.path.getsize(video) > 10000,
                      f"--annotate: {os.path.basename(path)} has its WebM")

    # A task killed on its own: its analysis dies with it, and nothing is left marked done.
    long_clip = os.path.join(work, "long", "long dive.webm")
    os.makedirs(os.path.dirname(long_clip))
    clip(long_clip, 1200, "640x480")
    out3 = os.path.join(work, "out3")
    lib.run_batch(out3, [long_clip], "--plan-only", check_status=(0,))
    run_file = [os.path.join(out3, "batch", "runs", f) for f in os.listdir(os.path.join(out3, "batch", "runs"))][0]
    task = subprocess.Popen([os.path.join(lib.ROOT, "scripts", "batch.sh"), "task", run_file, "0"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    track_part = os.path.join(out3, plan_entries(out3)[long_clip]["dir"], "track.jsonl.part")
    while time.monotonic() < deadline and not (os.path.exists(track_part) and os.path.getsize(track_part) > 20000):
        time.sleep(0.02)
    children = processes_running("long dive.webm")
    lib.check(children, "the analysis was running")
    os.kill(task.pid, signal.SIGKILL)
    task.wait()
    deadline = time.monotonic() + 10
    while processes_running("long dive.webm") and time.monotonic() < deadline:
        time.sleep(0.05)
    lib.check(not processes_running("long dive.webm"), "killing the task killed its analysis")
    lib.check(not lib.summaries(out3), "and left nothing marked done")
    lib.run_batch(out3, [long_clip], check_status=(0,))
    s3 = lib.summaries(out3)[long_clip]
    lines = sum(1 for _ in open(os.path.join(out3, plan_entries(out3)[long_clip]["dir"], "track.jsonl")))
    lib.check(s3["frames"] == 1200 == lines, "the next run wrote the whole track")

    # A file that never delivers a frame (a FIFO no one writes: the source blocks opening it,
    # where the analysis's own stall check cannot run): the task kills it, the batch goes on.
    stuck_folder = os.path.join(work, "stuck")
    os.makedirs(stuck_folder)
    os.mkfifo(os.path.join(stuck_folder, "stuck.mp4"))
    shutil.copy(y4m, os.path.join(stuck_folder, "fine.y4m"))
    out4 = os.path.join(work, "out4")
    env = dict(os.environ, DIVERTRACK_BATCH_HEARTBEAT_SECONDS="4", DIVERTRACK_BATCH_STALL_SECONDS="3")
    start = time.monotonic()
    proc = subprocess.run(lib.batch_command(out4, [stuck_folder], "-j", "2"), env=env, timeout=120,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rows = {os.path.basename(r["path"]): r for r in lib.csv_rows(out4)}
    lib.check(proc.returncode == 3 and rows["fine.y4m"]["status"] == "ok" and
              rows["stuck.mp4"]["status"] == "failed" and "stopped responding" in rows["stuck.mp4"]["error"],
              f"a hung file is killed and listed ({rows['stuck.mp4']['error']}), the other analysed, "
              f"in {time.monotonic() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
