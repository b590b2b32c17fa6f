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


def archive(work):
    """The 20 + 2 file archive under work/archive (made once per build tree)."""
    root = os.path.join(work, "archive")
    make_archive.make(root)
    return root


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


def analyses(out):
    """The completed analyses, one per line of batch/analyses.log."""
    path = os.path.join(out, "batch", "analyses.log")
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def check(condition, message):
    if not condition:
        raise AssertionError(message)
    print(f"ok: {message}")
