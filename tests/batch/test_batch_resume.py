"""The batch on GNU parallel with -j 2, killed part way and run again: every good file is
analysed exactly once, none is lost or listed twice, the broken ones are reported with their
error; a third run analyses nothing; a changed file (new mtime) is analysed again; the
reef folder's preset reaches the files under it and no others.

  test_batch_resume.py WORK_DIR ARCHIVE_DIR
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_test_lib as lib  # noqa: E402


def descendants(pid):
    """Every process below pid (read from /proc), deepest last."""
    children = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(entry))
    found, queue = [], [pid]
    while queue:
        for child in children.get(queue.pop(0), []):
            found.append(child)
            queue.append(child)
    return found


def kill_tree(proc):
    """SIGKILL for the batch and everything it started, as a power cut or the OOM killer
    would: nothing gets to clean up."""
    pids = [proc.pid] + descendants(proc.pid)
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    proc.wait()
    return len(pids)


def main():
    work = lib.parallel_work_dir(sys.argv[1])
    if work is None:
        return lib.SKIP
    # Its own copy (mtimes kept): this test touches a file.
    root = os.path.join(work, "archive")
    shutil.copytree(lib.archive(os.path.abspath(sys.argv[2])), root)
    good = [os.path.abspath(p) for p in lib.make_archive.good_files(root)]
    broken = [os.path.abspath(p) for p in lib.make_archive.broken_files(root)]
    out = os.path.join(work, "resume-out")

    # Run 1, killed once 5 files are done.
    proc = subprocess.Popen(lib.batch_command(out, [root], "-j", "2"), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300
    while len(lib.summaries(out)) < 5 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    lib.check(proc.poll() is None, "the first run was still going after 5 files")
    killed = kill_tree(proc)
    # What the kill left: the files whose summary is in place are done; any other output is
    # an interrupted analysis's.
    done_first = {path: s["run_id"] for path, s in lib.summaries(out).items()}
    parts = [f for _, _, fs in os.walk(os.path.join(out, "files")) for f in fs if ".part" in f]
    print(f"killed {killed} processes with {len(done_first)} files done, {len(parts)} partial outputs left")
    lib.check(5 <= len(done_first) < len(good), f"the first run was cut short ({len(done_first)} of {len(good)})")
    lib.check(not os.path.exists(os.path.join(out, "summary.csv")), "no summary.csv from the killed run")
    log_first = len(lib.analyses(out))

    # Run 2: the rest.
    p = lib.run_batch(out, [root], "-j", "2", check_status=(3,))
    m = re.search(r" (\d+) already done, (\d+) to analyse", p.stdout)
    lib.check(m and int(m.group(1)) == len(done_first) and int(m.group(2)) == len(good) + len(broken) - len(done_first),
              f"the second run skipped exactly the {len(done_first)} files done")
    done = lib.summaries(out)
    lib.check(sorted(done) == sorted(good), "every good file has its summary, and no broken one")
    lib.check(all(done[p]["run_id"] == run_id for p, run_id in done_first.items()),
              "the files done before the kill were not analysed again")
    second = [r for r in lib.analyses(out)[log_first:]]
    per_file = {}
    for r in second:
        per_file[r["path"]] = per_file.get(r["path"], 0) + 1
    rest = sorted(set(good) - set(done_first))
    lib.check(sorted(per_file) == rest and set(per_file.values()) == {1} and
              all(done[p]["run_id"] == r["run_id"] for r in second for p in [r["path"]]),
              f"the second run analysed each of the other {len(rest)} files exactly once")

    rows = lib.csv_rows(out)
    paths = [r["path"] for r in rows]
    lib.check(len(paths) == len(set(paths)) == len(good) + len(broken), "summary.csv lists each file once")
    status = {r["path"]: r for r in rows}
    lib.check(all(status[p]["status"] == "ok" for p in good), "every good file is ok in summary.csv")
    plan = _plan(out)
    for p in broken:
        lib.check(status[p]["status"] == "failed" and status[p]["error"],
                  f"{os.path.basename(p)} is reported failed: {status[p]['error'][:80]}")
        entry = [f for f in plan["files"] if f["path"] == p][0]
        failure = json.load(open(os.path.join(out, entry["dir"], "failed.json")))
        lib.check(failure["attempts"] == 2 and len(failure["errors"]) == 2, f"{os.path.basename(p)} was tried twice")

    # Every output whole: no temporary left, tracks as long as their summaries say.
    leftovers = [os.path.join(d, f) for d, _, fs in os.walk(os.path.join(out, "files")) for f in fs if ".part" in f]
    lib.check(not leftovers, f"no temporary file left ({leftovers[:3]})")
    for entry in plan["files"]:
        if entry["path"] not in good:
            continue
        d = os.path.join(out, entry["dir"])
        summary = json.load(open(os.path.join(d, "summary.json")))
        lines = sum(1 for _ in open(os.path.join(d, "track.jsonl")))
        if lines != summary["frames"] or summary["frames"] < 40:
            raise AssertionError(f"{entry['path']}: {lines} track lines, summary says {summary['frames']}")
        with open(os.path.join(d, "thumb.png"), "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                raise AssertionError(f"{d}/thumb.png is not a PNG")
        in_reef = "/season/reef/" in entry["path"]
        expected = {"divercontrolsink.target-size": "0.3"} if in_reef else {}
        if summary["settings"] != expected:
            raise AssertionError(f"{entry['path']}: settings {summary['settings']}, expected {expected}")
    lib.check(True, "every track is as long as its summary, every thumbnail a PNG, the reef preset only under the reef")

    # Run 3: nothing new to analyse (the broken files are retried, and fail again).
    before = {path: s["run_id"] for path, s in lib.summaries(out).items()}
    p = lib.run_batch(out, [root], "-j", "2", check_status=(3,))
    lib.check(f" {len(good)} already done, {len(broken)} to analyse" in p.stdout, "a third run skips every good file")
    lib.check({path: s["run_id"] for path, s in lib.summaries(out).items()} == before, "and analyses none again")

    # A file that changed (its mtime) is analysed again; the others are not.
    changed = good[3]
    os.utime(changed, None)
    lib.run_batch(out, [root], "-j", "2", check_status=(3,))
    after = {path: s["run_id"] for path, s in lib.summaries(out).items()}
    lib.check(after[changed] != before[changed] and
              all(after[p] == before[p] for p in good if p != changed),
              "a touched file is analysed again, and only it")
    return 0


def _plan(out):
    return json.load(open(os.path.join(out, "batch", "plan.json")))


if __name__ == "__main__":
    sys.exit(main())
