"""Throughput of divertrack-batch on this machine: files per hour and video-hours per hour,
with -j 1 and -j N (default 2), with and without the annotated video, on an archive of
one-minute divertestsrc clips (VP8/WebM, as a camera's transcoded footage; made once).

  bench_batch_throughput.py WORK [--clips 8] [--seconds 60] [--size 720x480] [--jobs 2]
  meson test -C build --benchmark --suite batch -v
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_test_lib as lib  # noqa: E402

SCENARIOS = ["open-water", "reef", "surge", "lateral", "glide", "exit", "pool", "empty"]


def make_clips(root, clips, seconds, width, height):
    stamp = os.path.join(root, ".complete")
    want = f"{clips} {seconds} {width}x{height}"
    if os.path.exists(stamp) and open(stamp).read() == want:
        return
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(root)
    for i in range(clips):
        scenario = SCENARIOS[i % len(SCENARIOS)]
        path = os.path.join(root, f"{i:02d}-{scenario}.webm")
        subprocess.run(["gst-launch-1.0", "-q", "divertestsrc", f"scenario={scenario}", f"seed={i + 1}",
                        f"num-buffers={30 * seconds}", "!",
                        f"video/x-raw,width={width},height={height},framerate=30/1", "!",
                        "vp8enc", "deadline=1", "cpu-used=8", "threads=2", "target-bitrate=3000000",
                        "keyframe-max-dist=60", "!", "webmmux", "!", "filesink", f"location={path}"],
                       check=True)
    with open(stamp, "w") as f:
        f.write(want)


def run(root, out, jobs, annotate):
    shutil.rmtree(out, ignore_errors=True)
    options = ["-j", str(jobs)] + (["--annotate"] if annotate else [])
    start = time.monotonic()
    lib.run_batch(out, [root], *options, check_status=(0,))
    wall = time.monotonic() - start
    rows = lib.csv_rows(out)
    video = sum(float(r["duration_s"]) for r in rows)
    return {"jobs": jobs, "annotate": annotate, "files": len(rows), "video_s": round(video, 1),
            "wall_s": round(wall, 1), "files_per_hour": round(len(rows) * 3600 / wall),
            "video_hours_per_hour": round(video / wall, 1),
            "mean_analysis_fps": round(sum(float(r["analysis_fps"]) for r in rows) / len(rows))}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("work")
    p.add_argument("--clips", type=int, default=8)
    p.add_argument("--seconds", type=int, default=60)
    p.add_argument("--size", default="720x480")
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    width, height = (int(v) for v in a.size.split("x"))
    root = os.path.join(os.path.abspath(a.work), f"clips-{a.size}")
    make_clips(root, a.clips, a.seconds, width, height)
    results = []
    for jobs, annotate in ((1, False), (a.jobs, False), (a.jobs, True)):
        results.append(run(root, os.path.join(os.path.abspath(a.work), f"out-{jobs}-{annotate}"), jobs, annotate))
        print(json.dumps(results[-1]), flush=True)
    print(f"\n{a.clips} clips of {a.seconds} s at {a.size}, 30 frames/s, VP8/WebM; {os.cpu_count()} CPUs")
    print("| jobs | annotated video | files/hour | video-hours/hour | wall s | mean analysis frames/s per file |")
    print("|--:|---|--:|--:|--:|--:|")
    for r in results:
        print(f"| {r['jobs']} | {'yes' if r['annotate'] else 'no'} | {r['files_per_hour']} | "
              f"{r['video_hours_per_hour']} | {r['wall_s']} | {r['mean_analysis_fps']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
