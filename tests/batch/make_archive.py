"""A small dive archive for the batch tests: 20 short divertestsrc clips in mixed scenes,
containers and sizes, in nested folders (one with a per-folder preset), and 2 broken files
(a truncated MOV whose index is cut off, and a text file named .mp4).

  make_archive.py DIR      (re)writes DIR unless DIR/.complete says it is this version
The tests share one archive (tests/batch/meson.build); a test that changes files copies it.
"""

import fcntl
import os
import shutil
import subprocess
import sys

VERSION = "3"

# (folder, name, scenario, width, height, fps, seconds, encoder and muxer)
VP8_WEBM = "vp8enc deadline=1 cpu-used=8 threads=1 keyframe-max-dist=30 ! webmmux"
VP8_MKV = "vp8enc deadline=1 cpu-used=8 threads=1 keyframe-max-dist=30 ! matroskamux"
THEORA_OGG = "theoraenc ! oggmux"
JPEG_AVI = "jpegenc quality=90 ! avimux"
JPEG_MOV = "jpegenc quality=90 ! qtmux"
CLIPS = [
    ("season/day1", "open-water-1.webm", "open-water", 720, 480, 30, 5, VP8_WEBM),
    ("season/day1", "open-water-2.mkv", "open-water", 640, 360, 25, 4, VP8_MKV),
    ("season/day1", "pool.ogv", "pool", 320, 240, 30, 4, THEORA_OGG),
    ("season/day1", "surge.webm", "surge", 480, 320, 30, 4, VP8_WEBM),
    ("season/day1", "glide.mkv", "glide", 720, 480, 30, 5, VP8_MKV),
    ("season/day2", "lateral.webm", "lateral", 640, 480, 30, 5, VP8_WEBM),
    ("season/day2", "exit.ogv", "exit", 480, 360, 30, 6, THEORA_OGG),
    ("season/day2", "empty-1.webm", "empty", 720, 480, 30, 4, VP8_WEBM),
    ("season/day2", "open-water-3.avi", "open-water", 320, 240, 15, 4, JPEG_AVI),
    ("season/day2", "pool-2.mov", "pool", 640, 360, 30, 3, JPEG_MOV),
    ("season/reef", "reef-1.webm", "reef", 720, 480, 30, 5, VP8_WEBM),
    ("season/reef", "reef-2.mkv", "reef", 320, 240, 30, 4, VP8_MKV),
    ("season/reef", "reef-3.ogv", "reef", 640, 360, 25, 4, THEORA_OGG),
    ("season/reef", "empty-reef.webm", "empty", 480, 320, 30, 4, VP8_WEBM),
    ("season/reef/deep", "reef-deep.webm", "reef", 480, 270, 30, 4, VP8_WEBM),
    ("other", "open-water-4.ogv", "open-water", 480, 360, 30, 4, THEORA_OGG),
    ("other", "surge-2.mkv", "surge", 320, 240, 30, 3, VP8_MKV),
    ("other", "lateral-2.avi", "lateral", 480, 320, 20, 4, JPEG_AVI),
    ("other", "glide-2.webm", "glide", 320, 240, 30, 4, VP8_WEBM),
    ("other", "empty-2.mov", "empty", 320, 240, 30, 3, JPEG_MOV),
]
BROKEN = [("broken", "truncated.mov"), ("broken", "notes.mp4")]
# The reef folder's preset: a setting every file under it records in its summary.
PRESET = ("season/reef", "divertrack-batch.preset",
          "# divers on the reef are followed from further off: a smaller range setpoint\ndivercontrolsink.target-size = 0.3\n")


def good_files(root):
    return [os.path.join(root, folder, name) for folder, name, *_ in CLIPS]


def broken_files(root):
    return [os.path.join(root, folder, name) for folder, name in BROKEN]


def make(root):
    """Makes the archive once: tests running side by side wait on its lock."""
    os.makedirs(os.path.dirname(os.path.abspath(root)), exist_ok=True)
    with open(os.path.abspath(root) + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        stamp = os.path.join(root, ".complete")
        if not (os.path.exists(stamp) and open(stamp).read() == VERSION):
            _make(root)


def _make(root):
    shutil.rmtree(root, ignore_errors=True)
    for seed, (folder, name, scenario, w, h, fps, seconds, encode) in enumerate(CLIPS, 1):
        os.makedirs(os.path.join(root, folder), exist_ok=True)
        path = os.path.join(root, folder, name)
        pipeline = (f"divertestsrc scenario={scenario} seed={seed} num-buffers={fps * seconds} ! "
                    f"video/x-raw,width={w},height={h},framerate={fps}/1 ! videoconvert ! {encode} ! "
                    f"filesink location={path}")
        subprocess.run(["gst-launch-1.0", "-q"] + pipeline.split(), check=True)
    folder, name, text = PRESET
    with open(os.path.join(root, folder, name), "w") as f:
        f.write(text)
    os.makedirs(os.path.join(root, "broken"), exist_ok=True)
    # A MOV written with its index (moov) at the end, cut in half: unplayable.
    source = os.path.join(root, "season/day2/pool-2.mov")
    data = open(source, "rb").read()
    with open(os.path.join(root, "broken", "truncated.mov"), "wb") as f:
        f.write(data[: len(data) // 2])
    with open(os.path.join(root, "broken", "notes.mp4"), "w") as f:
        f.write("dive log, day 2: vis 8 m, 24 C; not a video\n" * 20)
    with open(os.path.join(root, ".complete"), "w") as f:
        f.write(VERSION)


if __name__ == "__main__":
    make(sys.argv[1])
