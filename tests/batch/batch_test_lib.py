"""What the batch tests share: the archive, running the batch command, reading its outputs."""

import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PROGRAM = os.path.join(ROOT, "scripts", "batch", "divertrack_batch.py")
sys.path.insert(0, HERE)
import make_archive  # noqa: E402

SKIP = 77  # meson's exit status for a skipped test


def archive(shared):
    """The 20 + 2 file archive, made once per build tree (the tests share it: read-only)."""
    make_archive.make(shared)
    return shared


def batch_command(out, inputs, *options):
    """The batch command as a user runs it, under this interpreter (it has PyGObject)."""
    return [sys.executable, PROGRAM, "-o", out, *options, *inputs]


def run_batch(out, inputs, *options, check_status=(0, 3)):
    proc = subprocess.run(batch_command(out, inputs, *options), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    print(proc.stdout)
    if proc.returncode not in check_status:
        raise AssertionError(f"batch exited {proc.returncode}")
    return proc


def csv_rows(out):
    with open(os.path.join(out, "summary.csv"), newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def summaries(out):
    """{path: summary} of every file whose summary.json is in place."""
    found = {}
    files = os.path.join(out, "files")
    if os.path.isdir(files):
        for d in os.listdir(files):
            path = os.path.join(files, d, "summary.json")
            if os.path.exists(path):
                with open(path, encoding="utf-8") as f:
                    s = json.load(f)
                found[s["source"]["path"]] = s
    return found


def analyses(out):
    """The completed analyses, one per line of batch/analyses.log (written by each analysis
    just after its summary is in place)."""
    path = os.path.join(out, "batch", "analyses.log")
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def parallel_work_dir(path):
    """A fresh work folder for a test that needs GNU parallel, or None (the test skips, and
    this says why)."""
    import shutil
    if shutil.which("parallel") is None:
        print("GNU parallel is not installed (scripts/install-deps.sh installs Debian's parallel)")
        return None
    work = os.path.abspath(path)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    return work


def check(condition, message):
    if not condition:
        raise AssertionError(message)
    print(f"ok: {message}")
