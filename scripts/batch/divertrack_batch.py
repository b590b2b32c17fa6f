"""divertrack-batch: analyses a dive archive, one pipeline per video, on GNU parallel (one
machine or several over ssh) or as a Slurm job array, and writes a per-file track and
summary, a batch summary.csv and a report.html. Resumable: a re-run skips the files already
done (same path, size and mtime). See docs/batch.md.

Commands (the first is what users run; the others are what the engines run):
  divertrack_batch.py [options] -o OUT INPUT...   plan, run every file not done, report
  divertrack_batch.py task OUT INDEX              analyse file INDEX of OUT's plan
  divertrack_batch.py task OUT --array-index N    the Nth file still to do (a Slurm task)
  divertrack_batch.py report OUT                  rewrite summary.csv and report.html
"""

import argparse
import fcntl
import glob
import hashlib
import json
import os
import shlex
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import batch_report  # noqa: E402

VIDEO_EXTENSIONS = {
    ".mp4", ".m4v", ".mov", ".mkv", ".webm", ".avi", ".ogv", ".ogg", ".mts", ".m2ts", ".ts",
    ".mpg", ".mpeg", ".wmv", ".flv", ".3gp", ".mxf", ".dv", ".y4m",
}
PRESET_NAME = "divertrack-batch.preset"
ANALYSED_ELEMENTS = ("fouriergait", "colorblob", "diverfuse", "divercontrolsink", "diveroverlay")
ATTEMPTS = 2  # a failed file is retried once
SLURM_SCRIPT = os.path.join(os.path.dirname(os.path.dirname(HERE)), "examples", "batch-slurm.sbatch")


class BatchError(Exception):
    pass


# --- what to analyse -------------------------------------------------------------------------


def parse_settings_lines(lines, origin):
    """'element.property = value' lines (# comments, blank lines) into a dict."""
    settings = {}
    for number, raw in enumerate(lines, 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if "=" not in line:
            raise BatchError(f"{origin}:{number}: expected element.property = value, got {raw.strip()!r}")
        key, value = (part.strip() for part in line.split("=", 1))
        element, _, prop = key.partition(".")
        if element not in ANALYSED_ELEMENTS or not prop:
            raise BatchError(f"{origin}:{number}: {key!r}: the element must be one of "
                             f"{', '.join(ANALYSED_ELEMENTS)}, as element.property")
        settings[key] = value
    return settings


def read_preset(path):
    with open(path, encoding="utf-8") as f:
        return parse_settings_lines(f.readlines(), path)


def _expand(inputs, list_files):
    """(file, root) pairs: root is the folder given on the command line that holds the file
    (presets are looked up from the file's folder up to it), or the file's own folder."""
    found = []
    for item in inputs:
        if os.path.isdir(item):
            root = os.path.abspath(item)
            for folder, dirs, files in os.walk(root):
                dirs.sort()
                for name in sorted(files):
                    if os.path.splitext(name)[1].lower() in VIDEO_EXTENSIONS:
                        found.append((os.path.join(folder, name), root))
        elif os.path.exists(item):
            found.append((os.path.abspath(item), os.path.dirname(os.path.abspath(item))))
        else:
            matches = sorted(glob.glob(item, recursive=True))
            if not matches:
                raise BatchError(f"{item}: no such file, folder or matching path")
            for m in matches:
                if os.path.isfile(m):
                    found.append((os.path.abspath(m), os.path.dirname(os.path.abspath(m))))
    for list_file in list_files:
        with open(list_file, encoding="utf-8") as f:
            base = os.path.dirname(os.path.abspath(list_file))
            for line in f:
                line = line.strip()
                if line and not line.startswith("#"):
                    path = os.path.abspath(os.path.join(base, line))
                    found.append((path, os.path.dirname(path)))
    seen, unique = set(), []
    for path, root in found:
        real = os.path.realpath(path)
        if real not in seen:
            seen.add(real)
            unique.append((path, root))
    return unique


def _folder_presets(path, root):
    """The preset files from root down to the file's folder, outermost first."""
    chain, folder = [], os.path.dirname(path)
    while True:
        candidate = os.path.join(folder, PRESET_NAME)
        if os.path.isfile(candidate):
            chain.append(candidate)
        if folder == root or os.path.dirname(folder) == folder or not folder.startswith(root):
            break
        folder = os.path.dirname(folder)
    return list(reversed(chain))


def file_key(path, size, mtime_ns):
    return hashlib.sha1(f"{path}\0{size}\0{mtime_ns}".encode()).hexdigest()


def _output_dir(path):
    """files/NAME-HASH: readable, and unique per path (two clips may share a name)."""
    name = os.path.basename(path)
    safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in name)[:80]
    return os.path.join("files", f"{safe}-{hashlib.sha1(path.encode()).hexdigest()[:10]}")


def check_elements(settings, annotate):
    """The elements are installed, and every element.property names a writable property
    (checked once here, so a missing plugin or a typo fails the batch, not every file)."""
    import gi
    gi.require_version("Gst", "1.0")
    from gi.repository import Gst
    Gst.init(None)
    needed = ["fouriergait", "colorblob", "diverfuse", "divercontrolsink", "uridecodebin",
              "videoconvert", "videoscale", "pngenc"]
    if annotate:
        needed += ["diveroverlay", "vp8enc", "webmmux"]
    missing = [name for name in needed if Gst.ElementFactory.find(name) is None]
    if missing:
        raise BatchError(f"GStreamer elements not found: {', '.join(missing)} (build the tree with "
                         "scripts/build.sh, or set GST_PLUGIN_PATH to its build/plugins)")
    for key in settings:
        element_name, prop = key.split(".", 1)
        element = Gst.ElementFactory.make(element_name, None)
        if element is None:
            raise BatchError(f"{key}: element {element_name} is not installed (GST_PLUGIN_PATH?)")
        spec = element.find_property(prop)
        if spec is None:
            raise BatchError(f"{key}: {element_name} has no property {prop!r} (gst-inspect-1.0 {element_name})")
        if not spec.flags & 2:  # G_PARAM_WRITABLE
            raise BatchError(f"{key}: {element_name}'s {prop} is read-only")


def make_plan(out, inputs, list_files, batch_settings, annotate):
    files = []
    for index, (path, root) in enumerate(_expand(inputs, list_files)):
        try:
            st = os.stat(path)
        except OSError as e:
            raise BatchError(f"{path}: {e.strerror}")
        settings = dict(batch_settings)
        presets = _folder_presets(path, root)
        for preset in presets:
            settings.update(read_preset(preset))
        files.append({
            "index": index, "path": path, "size": st.st_size, "mtime_ns": st.st_mtime_ns,
            "key": file_key(path, st.st_size, st.st_mtime_ns), "dir": _output_dir(path),
            "settings": settings, "presets": presets,
        })
    if not files:
        raise BatchError("no video files among the inputs (extensions: "
                         + " ".join(sorted(VIDEO_EXTENSIONS)) + ")")
    all_settings = {}
    for f in files:
        all_settings.update(f["settings"])
    check_elements(all_settings, annotate)
    plan = {"schema": "divertrack-batch-plan/1", "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "annotate": annotate, "settings": batch_settings, "files": files}
    write_json_atomic(os.path.join(out, "batch", "plan.json"), plan)
    return plan


def load_plan(out):
    path = os.path.join(out, "batch", "plan.json")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise BatchError(f"{out}: no batch plan here (run the batch command first)")


def write_json_atomic(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    part = f"{path}.part.{os.getpid()}"
    with open(part, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1)
        f.flush()
        os.fsync(f.fileno())
    os.replace(part, path)


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def is_done(out, entry):
    """Done: its summary is whole (renamed last) and names this very file, size and mtime."""
    summary = read_json(os.path.join(out, entry["dir"], "summary.json"))
    if not summary or summary.get("status") != "ok":
        return False
    src = summary.get("source", {})
    return (src.get("path"), src.get("size"), src.get("mtime_ns")) == (
        entry["path"], entry["size"], entry["mtime_ns"])


# --- one file: what the engines run ----------------------------------------------------------


def _child_command(entry, out, annotate):
    return [sys.executable, os.path.join(HERE, "analyse_clip.py"), entry["path"],
            os.path.join(out, entry["dir"]), "--settings", json.dumps(entry["settings"])] + (
                ["--annotate"] if annotate else [])


def _last_json_line(text):
    for line in reversed(text.strip().splitlines()):
        try:
            value = json.loads(line)
        except ValueError:
            continue
        if isinstance(value, dict):
            return value
    return None


def run_task(out, index):
    plan = load_plan(out)
    if not 0 <= index < len(plan["files"]):
        raise BatchError(f"file index {index} is not in the plan (0..{len(plan['files']) - 1})")
    entry = plan["files"][index]
    file_dir = os.path.join(out, entry["dir"])
    os.makedirs(file_dir, exist_ok=True)
    # One task per file at a time, even when a killed batch left a task running (an orphan
    # of a crashed parallel, or a Slurm task of an earlier array): wait for it, then see.
    with open(os.path.join(file_dir, ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return _analyse_locked(out, plan, entry, file_dir)


def _analyse_locked(out, plan, entry, file_dir):
    if is_done(out, entry):
        print(f"skip {entry['path']} (done)", flush=True)
        return 0
    failed_path = os.path.join(file_dir, "failed.json")
    errors = []
    for attempt in range(1, ATTEMPTS + 1):
        _remove_parts(file_dir)  # an interrupted attempt's, or the last failed one's
        log_path = os.path.join(file_dir, f"attempt-{attempt}.log")
        start = time.monotonic()
        with open(log_path, "w", encoding="utf-8") as log:
            proc = subprocess.run(_child_command(entry, out, plan.get("annotate", False)),
                                  stdout=subprocess.PIPE, stderr=log, text=True)
            log.write(proc.stdout)
        result = _last_json_line(proc.stdout) or {}
        if proc.returncode == 0 and result.get("ok") and is_done(out, entry):
            if os.path.exists(failed_path):
                os.remove(failed_path)
            for a in range(1, attempt + 1):
                _remove_quietly(os.path.join(file_dir, f"attempt-{a}.log"))
            # One line per completed analysis; O_APPEND keeps concurrent writers whole.
            line = json.dumps({"key": entry["key"], "path": entry["path"], "attempt": attempt,
                               "seconds": round(time.monotonic() - start, 3),
                               "host": os.uname().nodename, "pid": os.getpid()}) + "\n"
            fd = os.open(os.path.join(out, "batch", "analyses.log"), os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
            try:
                os.write(fd, line.encode())
            finally:
                os.close(fd)
            print(f"done {entry['path']}", flush=True)
            return 0
        if result.get("error"):
            errors.append(result["error"])
        elif proc.returncode < 0:
            errors.append(f"the analysis was killed by signal {-proc.returncode}")
        else:
            errors.append(f"the analysis exited with status {proc.returncode} (see {log_path})")
    _remove_parts(file_dir)
    write_json_atomic(failed_path, {
        "schema": "divertrack-batch-failure/1", "status": "failed", "path": entry["path"],
        "size": entry["size"], "mtime_ns": entry["mtime_ns"], "attempts": ATTEMPTS,
        "error": errors[-1], "errors": errors,
        "failed_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "host": os.uname().nodename})
    print(f"failed {entry['path']}: {errors[-1]}", flush=True)
    return 0  # recorded: the batch goes on, the report lists it


def _remove_parts(folder):
    for name in os.listdir(folder):
        if name.endswith(".part") or ".part." in name:
            _remove_quietly(os.path.join(folder, name))


def _remove_quietly(path):
    try:
        os.remove(path)
    except FileNotFoundError:
        pass


def todo_indices(out, plan):
    return [e["index"] for e in plan["files"] if not is_done(out, e)]


def run_array_task(out, array_index):
    todo_path = os.path.join(out, "batch", "todo.txt")
    with open(todo_path, encoding="utf-8") as f:
        todo = [int(line) for line in f if line.strip()]
    if not 0 <= array_index < len(todo):
        raise BatchError(f"array index {array_index} is past the {len(todo)} files of {todo_path}")
    return run_task(out, todo[array_index])


# --- the engines -----------------------------------------------------------------------------


def _task_command(out):
    """How an engine starts one task: this script under this interpreter, absolute paths (the
    same paths must hold on every machine that runs tasks)."""
    return [sys.executable, os.path.abspath(__file__), "task", os.path.abspath(out)]


def run_parallel(out, todo, jobs, sshlogins, progress):
    parallel = shutil.which("parallel")
    if not parallel:
        raise BatchError("GNU parallel is not installed (Debian: apt install parallel; scripts/install-deps.sh)")
    todo_path = os.path.join(out, "batch", "todo.txt")
    cmd = [parallel, "--will-cite", "--joblog", os.path.join(out, "batch", "joblog.tsv"),
           "--jobs", str(jobs), "--line-buffer"]
    if progress:
        cmd.append("--eta")
    for login in sshlogins:
        cmd += ["--sshlogin", login]
    if sshlogins:
        # Remote shells need the same plugin path; the archive and OUT must be at the same path there.
        cmd += ["--env", "GST_PLUGIN_PATH", "--env", "PATH"]
    cmd += [shlex.join(_task_command(out)) + " {}", "::::", todo_path]
    return subprocess.run(cmd).returncode


def run_slurm(out, todo, jobs, sbatch_args, wait):
    sbatch = shutil.which("sbatch")
    if not sbatch:
        raise BatchError("sbatch is not on PATH (a Slurm client is needed for --engine slurm)")
    out = os.path.abspath(out)
    logs = os.path.join(out, "batch", "slurm")
    os.makedirs(logs, exist_ok=True)
    env = dict(os.environ, DIVERTRACK_BATCH_PYTHON=sys.executable,
               DIVERTRACK_BATCH_PROGRAM=os.path.abspath(__file__))
    array = f"0-{len(todo) - 1}" + (f"%{jobs}" if jobs else "")
    cmd = [sbatch, "--parsable", f"--array={array}", f"--output={logs}/task-%A_%a.out",
           "--job-name=divertrack-batch", "--export=ALL"] + sbatch_args + [SLURM_SCRIPT, out]
    submitted = time.time()
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True)
    job = proc.stdout.strip().split(";")[0]
    if proc.returncode != 0 or not job:
        raise BatchError(f"sbatch failed (exit {proc.returncode}); its message is above")
    print(f"divertrack-batch: Slurm job array {job}, {len(todo)} tasks; logs in {logs}", flush=True)
    if wait:
        _wait_for_array(out, job, todo, submitted)
    return 0, job


def _queued_tasks(job):
    """(pending, running) tasks of the array, or None once it has left the queue."""
    proc = subprocess.run(["squeue", "-h", "-r", "-j", job, "-o", "%t"], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        if "Invalid job id" in proc.stderr:
            return None
        raise BatchError(f"squeue failed: {proc.stderr.strip()}")
    states = proc.stdout.split()
    if not states:
        return None
    return sum(1 for t in states if t in ("PD", "CF")), sum(1 for t in states if t in ("R", "CG"))


def _wait_for_array(out, job, todo, submitted):
    """Polls the queue until the array has left it; on a terminal, shows files done and
    left and an estimated end, as parallel's --eta does for the other engine."""
    plan = load_plan(out)
    entries = [plan["files"][i] for i in todo]
    tty = sys.stderr.isatty()
    failures = 0
    while True:
        try:
            queued = _queued_tasks(job)
            failures = 0
        except BatchError:
            failures += 1
            if failures > 10:
                raise
            queued = ()
        if queued is None:
            break
        if tty and queued:
            finished = sum(1 for e in entries if is_done(out, e) or _failed_since(out, e, submitted))
            elapsed = time.time() - submitted
            eta = f", about {_duration(elapsed / finished * (len(entries) - finished))} left" if finished else ""
            sys.stderr.write(f"\rSlurm {job}: {finished}/{len(entries)} files, {queued[1]} running, "
                             f"{queued[0]} pending{eta}   ")
            sys.stderr.flush()
        time.sleep(2)
    if tty:
        sys.stderr.write("\n")


def _failed_since(out, entry, since):
    try:
        return os.path.getmtime(os.path.join(out, entry["dir"], "failed.json")) >= since
    except OSError:
        return False


def _duration(seconds):
    m, s = divmod(int(seconds), 60)
    h, m = divmod(m, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


# --- the user's command ----------------------------------------------------------------------


def _lock(out):
    os.makedirs(os.path.join(out, "batch"), exist_ok=True)
    handle = open(os.path.join(out, "batch", "lock"), "w")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise BatchError(f"{out}: another batch is writing here (batch/lock is held)")
    return handle


def run_batch(args):
    out = os.path.abspath(args.output)
    lock = _lock(out)
    settings = {}
    if args.preset:
        settings.update(read_preset(args.preset))
    settings.update(parse_settings_lines(args.set, "--set"))
    plan = make_plan(out, args.inputs, args.list, settings, args.annotate)
    todo = todo_indices(out, plan)
    with open(os.path.join(out, "batch", "todo.txt.part"), "w", encoding="utf-8") as f:
        f.writelines(f"{i}\n" for i in todo)
    os.replace(os.path.join(out, "batch", "todo.txt.part"), os.path.join(out, "batch", "todo.txt"))
    done = len(plan["files"]) - len(todo)
    print(f"divertrack-batch: {len(plan['files'])} files, {done} already done, {len(todo)} to analyse "
          f"({args.engine}, {args.jobs} at a time) -> {out}", flush=True)
    if args.plan_only:
        print(f"divertrack-batch: planned; for Slurm: sbatch --array=0-{max(0, len(todo) - 1)} "
              f"{SLURM_SCRIPT} {out}", flush=True)
        lock.close()
        return 0
    status = 0
    if todo:
        if args.engine == "parallel":
            status = run_parallel(out, todo, args.jobs, args.sshlogin, sys.stderr.isatty())
        else:
            status, job = run_slurm(out, todo, args.jobs, shlex.split(args.sbatch_args), not args.no_wait)
            if args.no_wait:
                print(f"divertrack-batch: not waiting; when the array is done run: {sys.argv[0]} report {out}")
                lock.close()
                return status
    totals = batch_report.write_report(out, plan)
    lock.close()
    print(f"divertrack-batch: {totals['done']} analysed, {totals['failed']} failed, "
          f"{totals['missing']} not analysed; {os.path.join(out, 'report.html')}", flush=True)
    if status != 0:
        return 1
    return 3 if totals["failed"] or totals["missing"] else 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        if argv and argv[0] == "task":
            p = argparse.ArgumentParser(prog="divertrack-batch task")
            p.add_argument("out")
            p.add_argument("index", type=int, nargs="?")
            p.add_argument("--array-index", type=int)
            a = p.parse_args(argv[1:])
            if (a.index is None) == (a.array_index is None):
                p.error("give INDEX or --array-index N")
            return run_task(a.out, a.index) if a.index is not None else run_array_task(a.out, a.array_index)
        if argv and argv[0] == "report":
            p = argparse.ArgumentParser(prog="divertrack-batch report")
            p.add_argument("out")
            a = p.parse_args(argv[1:])
            totals = batch_report.write_report(os.path.abspath(a.out), load_plan(a.out))
            print(json.dumps(totals))
            return 0
        return run_batch(_parser().parse_args(argv))
    except BatchError as e:
        print(f"divertrack-batch: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("divertrack-batch: interrupted; the files done are kept: run the same command "
              "again to resume", file=sys.stderr)
        return 130


def _parser():
    p = argparse.ArgumentParser(
        prog="divertrack-batch",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Analyse a dive archive: one pipeline per video (decode ! fouriergait ! "
                    "colorblob ! diverfuse ! divercontrolsink), on GNU parallel or a Slurm job "
                    "array; a per-file track and summary, then summary.csv and report.html.",
        epilog=f"""inputs: folders (searched recursively for video files), files, or globs
  (quote them: 'archive/**/*.mp4'); --list FILE adds one path per line.

settings: element.property = value, for {', '.join(ANALYSED_ELEMENTS)}, as
  gst-launch-1.0 takes them. Batch-wide from --preset FILE and --set; a file named
  {PRESET_NAME} in a folder overrides them for the videos under it (the nearer
  folder wins).

outputs under OUT: files/NAME-HASH/{{track.jsonl, summary.json, thumb.png,
  annotated.webm}} (or failed.json), summary.csv, report.html, batch/ (the plan,
  the logs). Each is written under a temporary name and renamed when whole.
  A re-run skips the files already done (same path, size and mtime) and retries
  the failed ones; a failing file is tried twice, then listed with its error.

exit status: 0 all analysed; 3 some files failed; 2 bad arguments; 1 the engine
  failed. docs/batch.md has the details.""")
    p.add_argument("inputs", nargs="*", metavar="INPUT", help="video files, folders or globs")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="the output folder")
    p.add_argument("--list", action="append", default=[], metavar="FILE",
                   help="a file listing videos, one path per line (relative to the list's folder)")
    p.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1,
                   help="files analysed at a time (default: the CPUs, %(default)s here); with "
                        "Slurm, the array's limit of running tasks")
    p.add_argument("--engine", choices=("parallel", "slurm"), default="parallel",
                   help="GNU parallel (default) or a Slurm job array")
    p.add_argument("-S", "--sshlogin", action="append", default=[], metavar="LOGIN",
                   help="GNU parallel: also run on these machines (as parallel --sshlogin; ':' is "
                        "this one); they need the same paths for the archive, OUT and this tree")
    p.add_argument("--sbatch-args", default="", metavar="ARGS",
                   help="Slurm: more sbatch arguments, e.g. '--partition=gpu --time=2:00:00'")
    p.add_argument("--no-wait", action="store_true",
                   help="Slurm: submit and return; run 'report OUT' when the array is done")
    p.add_argument("--plan-only", action="store_true",
                   help="write the plan and the list of files to do (OUT/batch/todo.txt), run nothing")
    p.add_argument("--annotate", action="store_true", help="also write an annotated VP8/WebM video per file")
    p.add_argument("--preset", metavar="FILE", help="batch-wide settings file")
    p.add_argument("--set", action="append", default=[], metavar="ELEMENT.PROP=VALUE",
                   help="a batch-wide setting (repeatable)")
    return p


if __name__ == "__main__":
    sys.exit(main())
