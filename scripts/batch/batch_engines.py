"""The engines that run a batch's tasks: GNU parallel (this machine, or several over ssh)
and a Slurm job array. We schedule nothing ourselves."""

import os
import shlex
import shutil
import subprocess
import sys
import time

import batch_files
import batch_report

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BATCH_SH = os.path.join(ROOT, "scripts", "batch.sh")
SLURM_SCRIPT = os.path.join(ROOT, "examples", "batch-slurm.sbatch")


class EngineError(Exception):
    pass


def _out_of(run_file):
    """OUT, from OUT/batch/runs/RUN.json."""
    return os.path.dirname(os.path.dirname(os.path.dirname(run_file)))


def task_command(run_file):
    """How an engine starts one task: this tree's scripts/batch.sh (it finds a Python with
    PyGObject and the build's plugins), absolute paths: the same on every machine."""
    return [BATCH_SH, "task", os.path.abspath(run_file)]


def run_parallel(run_file, count, jobs, sshlogins, progress):
    parallel = shutil.which("parallel")
    if not parallel:
        raise EngineError("GNU parallel is not installed (Debian: apt install parallel; scripts/install-deps.sh)")
    out = _out_of(run_file)
    cmd = [parallel, "--will-cite", "--joblog", os.path.join(out, "batch", "joblog.tsv"),
           "--jobs", str(jobs), "--line-buffer"]
    if progress:
        cmd.append("--eta")
    for login in sshlogins:
        cmd += ["--sshlogin", login]
    if sshlogins:
        # Remote shells get the plugin path; the archive, OUT and this tree must be at the
        # same paths there (an NFS mount, the same checkout).
        cmd += ["--env", "GST_PLUGIN_PATH", "--env", "PATH"]
    cmd += [shlex.join(task_command(run_file)) + " {}", ":::", *map(str, range(count))]
    return subprocess.run(cmd).returncode


# --- Slurm ------------------------------------------------------------------------------------


def _jobs_file(out):
    return os.path.join(out, "batch", "slurm-jobs.txt")


def queued_tasks(job):
    """(pending, running) tasks of a job array, or None once it has left the queue."""
    proc = subprocess.run(["squeue", "-h", "-r", "-j", job, "-o", "%t"], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        if "Invalid job id" in proc.stderr:
            return None
        raise EngineError(f"squeue failed: {proc.stderr.strip()}")
    states = proc.stdout.split()
    if not states:
        return None
    return sum(1 for t in states if t in ("PD", "CF")), sum(1 for t in states if t in ("R", "CG", "S"))


def refuse_if_array_queued(out):
    """A batch's earlier array still queued would analyse beside this run: refuse."""
    try:
        with open(_jobs_file(out)) as f:
            jobs = [line.split()[0] for line in f if line.strip()]
    except FileNotFoundError:
        return
    if not shutil.which("squeue"):
        return
    for job in jobs[-5:]:
        try:
            queued = queued_tasks(job)
        except EngineError:
            continue
        if queued:
            raise EngineError(f"Slurm job {job} of this batch is still queued or running "
                              f"({queued[0]} pending, {queued[1]} running): wait for it, or scancel {job}")


def max_array_size():
    """The cluster's MaxArraySize (an array's indices run 0..MaxArraySize-1); Slurm's default
    1001 when scontrol cannot say."""
    try:
        proc = subprocess.run(["scontrol", "show", "config"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True, timeout=30)
        for line in proc.stdout.splitlines():
            key, _, value = line.partition("=")
            if key.strip() == "MaxArraySize":
                return max(1, int(value.strip()))
    except (OSError, ValueError, subprocess.TimeoutExpired):
        pass
    return 1001


def _chunks(count):
    """(offset, size) of each array: a batch larger than MaxArraySize is several arrays."""
    size = max_array_size()
    return [(offset, min(size, count - offset)) for offset in range(0, count, size)]


def _logs(run_file):
    out = _out_of(run_file)
    return out, os.path.join(out, "batch", "slurm")


def sbatch_lines(run_file, count):
    """The sbatch commands that run a run file by hand (what --plan-only prints)."""
    _, logs = _logs(run_file)
    return [f"sbatch --array=0-{n - 1} --output={logs}/task-%A_%a.out "
            f"--export=ALL,DIVERTRACK_BATCH={BATCH_SH} {SLURM_SCRIPT} {run_file} {offset}"
            for offset, n in _chunks(count)]


def submit_arrays(run_file, count, jobs, sbatch_args):
    sbatch = shutil.which("sbatch")
    if not sbatch:
        raise EngineError("sbatch is not on PATH (a Slurm client is needed for --engine slurm)")
    out, logs = _logs(run_file)
    os.makedirs(logs, exist_ok=True)
    env = dict(os.environ, DIVERTRACK_BATCH=BATCH_SH)
    arrays = []
    for offset, n in _chunks(count):
        array = f"0-{n - 1}" + (f"%{jobs}" if jobs else "")
        cmd = [sbatch, "--parsable", f"--array={array}", f"--output={logs}/task-%A_%a.out",
               "--job-name=divertrack-batch", "--export=ALL"] + sbatch_args + [SLURM_SCRIPT, run_file, str(offset)]
        proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True)
        job = proc.stdout.strip().split(";")[0]
        if proc.returncode != 0 or not job:
            raise EngineError(f"sbatch failed (exit {proc.returncode}); its message is above"
                              + (f" (arrays already submitted: {' '.join(arrays)})" if arrays else ""))
        with open(_jobs_file(out), "a") as f:
            f.write(f"{job} {run_file} {offset}\n")
        arrays.append(job)
        print(f"divertrack-batch: Slurm job array {job}: files {offset}-{offset + n - 1} of {count}; "
              f"logs in {logs}", flush=True)
    return arrays


def wait_for_arrays(arrays, out, entries, submitted):
    """Polls the queue until every array has left it. A failing squeue (slurmctld restarting)
    is retried for as long as it takes, with a warning; on a terminal, shows files done and
    left and an estimated end (counted each minute: the summaries live on a shared disk)."""
    tty = sys.stderr.isatty()
    waiting, warned, counted_at = list(arrays), False, 0.0
    interval = 5
    while waiting:
        still = []
        for job in waiting:
            try:
                queued = queued_tasks(job)
            except EngineError as e:
                if not warned:
                    print(f"divertrack-batch: warning: {e}; retrying", file=sys.stderr, flush=True)
                warned = True
                still.append(job)
                continue
            warned = False
            if queued is not None:
                still.append(job)
        waiting = still
        if tty and waiting and time.monotonic() - counted_at > 60:
            counted_at = time.monotonic()
            finished = sum(1 for e in entries if batch_files.is_done(out, e) or _failed_since(out, e, submitted))
            elapsed = time.time() - submitted
            eta = f", about {batch_report.clock(elapsed / finished * (len(entries) - finished))} left" if finished else ""
            sys.stderr.write(f"\rSlurm {' '.join(waiting)}: {finished}/{len(entries)} files{eta}   ")
            sys.stderr.flush()
        if waiting:
            time.sleep(interval)
            interval = min(30, interval + 5)
    if tty:
        sys.stderr.write("\n")


def _failed_since(out, entry, since):
    try:
        return os.path.getmtime(os.path.join(out, entry["dir"], "failed.json")) >= since
    except OSError:
        return False
