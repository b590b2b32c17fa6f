"""One file of a batch, as an engine runs it: under the file's lock, the analysis in a child
process (analyse_clip.py), killed when it stops responding, tried twice, then recorded as
failed. What GNU parallel and a Slurm array task both call."""

import ctypes
import fcntl
import json
import os
import signal
import subprocess
import sys
import time

import batch_files

HERE = os.path.dirname(os.path.abspath(__file__))
ATTEMPTS = 2  # a failed file is retried once
# The child touches its heartbeat every 2 s while it works; this long without one and it is
# killed (its own stall check gives up after 60 s without a frame, so this is the backstop
# for a child stuck where that check cannot run, such as a state change).
HEARTBEAT_SECONDS = int(os.environ.get("DIVERTRACK_BATCH_HEARTBEAT_SECONDS", "120"))


class TaskError(Exception):
    pass


def load_run(run_file):
    run = batch_files.read_json(run_file)
    if not run or "files" not in run:
        raise TaskError(f"{run_file}: not a batch run file")
    return run


def _die_with_parent():
    """In the child: SIGKILL when the task dies (a killed task leaves no analysis behind)."""
    parent = os.getppid()
    os.setsid()
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:  # the task died before the request took
        os._exit(1)


def _last_json_line(text):
    for line in reversed(text.strip().splitlines()):
        try:
            value = json.loads(line)
        except ValueError:
            continue
        if isinstance(value, dict):
            return value
    return None


def _remove_parts(folder):
    for name in os.listdir(folder):
        if name.endswith(".part") or ".part." in name:
            batch_files.remove_if_present(os.path.join(folder, name))


def _attempt(entry, out, run, file_dir, lock_fd, log_path):
    """One run of the child: (ok, error)."""
    heartbeat = os.path.join(file_dir, "heartbeat.part")
    cmd = [sys.executable, os.path.join(HERE, "analyse_clip.py"), entry["path"], file_dir,
           "--settings", json.dumps(entry["settings"]), "--settings-key", entry["settings_key"],
           "--heartbeat", heartbeat, "--analyses-log", os.path.join(out, "batch", "analyses.log")]
    if run.get("annotate"):
        cmd.append("--annotate")
    with open(log_path, "w", encoding="utf-8") as log, open(heartbeat, "w"):
        # The child holds the file's lock too (an inherited descriptor shares it): were the
        # task killed, no other task could start on the file while the child still wrote it.
        child = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=log, text=True,
                                 pass_fds=(lock_fd,), preexec_fn=_die_with_parent)
        # When the heartbeat last changed, on this machine's monotonic clock: its mtime is the
        # file server's time on a shared disk, and clocks differ or step.
        last_mtime, last_change = os.path.getmtime(heartbeat), time.monotonic()
        try:
            while True:
                try:
                    stdout, _ = child.communicate(timeout=2)
                    break
                except subprocess.TimeoutExpired:
                    mtime = os.path.getmtime(heartbeat)
                    if mtime != last_mtime:
                        last_mtime, last_change = mtime, time.monotonic()
                    if time.monotonic() - last_change > HEARTBEAT_SECONDS:
                        os.killpg(child.pid, signal.SIGKILL)
                        child.communicate()
                        return False, f"the analysis stopped responding for {HEARTBEAT_SECONDS} s and was killed"
        except BaseException:
            os.killpg(child.pid, signal.SIGKILL)
            raise
        log.write(stdout)
    result = _last_json_line(stdout) or {}
    if child.returncode == 0 and result.get("ok"):
        return True, None
    if result.get("error"):
        return False, result["error"]
    if child.returncode < 0:
        return False, f"the analysis was killed by signal {-child.returncode}"
    return False, f"the analysis exited with status {child.returncode} (see {log_path})"


def run_task(run_file, position):
    run = load_run(run_file)
    files = run["files"]
    if not 0 <= position < len(files):
        raise TaskError(f"{run_file}: no file {position} (it has {len(files)})")
    entry, out = files[position], run["out"]
    file_dir = os.path.join(out, entry["dir"])
    os.makedirs(file_dir, exist_ok=True)
    # One analysis per file at a time, even when a killed batch left a task running (an
    # orphan of a crashed parallel, a Slurm task of an earlier array): wait for it, then see.
    with open(os.path.join(file_dir, ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return _analyse_locked(entry, out, run, file_dir, lock.fileno())


def tidy_done(out, entry):
    """Removes what a task killed just after its analysis finished left beside a done file's
    outputs (its heartbeat), unless a task holds the file."""
    file_dir = os.path.join(out, entry["dir"])
    try:
        lock = open(os.path.join(file_dir, ".lock"), "w")
    except OSError:
        return
    with lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return
        _remove_parts(file_dir)


def _record_failure(entry, file_dir, errors, attempts):
    _remove_parts(file_dir)
    batch_files.write_json_atomic(os.path.join(file_dir, "failed.json"), {
        "schema": "divertrack-batch-failure/1", "status": "failed", "path": entry["path"],
        "size": entry["size"], "mtime_ns": entry["mtime_ns"], "settings_key": entry["settings_key"],
        "attempts": attempts, "error": errors[-1], "errors": errors,
        "failed_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "host": os.uname().nodename})
    print(f"failed {batch_files.display(entry['path'])}: {errors[-1]}", flush=True)
    return 0  # recorded: the batch goes on, and the report lists it


def _analyse_locked(entry, out, run, file_dir, lock_fd):
    if batch_files.is_done(out, entry):
        _remove_parts(file_dir)  # a task killed just after its analysis finished leaves some
        print(f"skip {batch_files.display(entry['path'])} (done)", flush=True)
        return 0
    try:
        st = os.stat(entry["path"])
    except OSError as e:
        return _record_failure(entry, file_dir, [f"cannot read the file: {e.strerror}"], 0)
    if (st.st_size, st.st_mtime_ns) != (entry["size"], entry["mtime_ns"]):
        return _record_failure(entry, file_dir, [
            "the file changed after the batch was planned (still being copied?): run the batch again"], 0)
    errors = []
    for attempt in range(1, ATTEMPTS + 1):
        _remove_parts(file_dir)  # an interrupted attempt's, or the last failed one's
        log_path = os.path.join(file_dir, f"attempt-{attempt}.log")
        ok, error = _attempt(entry, out, run, file_dir, lock_fd, log_path)
        if ok and batch_files.is_done(out, entry):
            for a in range(1, attempt + 1):
                batch_files.remove_if_present(os.path.join(file_dir, f"attempt-{a}.log"))
            batch_files.remove_if_present(os.path.join(file_dir, "failed.json"))
            _remove_parts(file_dir)
            print(f"done {batch_files.display(entry['path'])}", flush=True)
            return 0
        errors.append(error or "the analysis reported success but left no summary")
    return _record_failure(entry, file_dir, errors, ATTEMPTS)
