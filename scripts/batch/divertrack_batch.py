"""divertrack-batch: analyses a dive archive, one pipeline per video, on GNU parallel (one
machine or several over ssh) or as a Slurm job array, and writes a per-file track and
summary, a batch summary.csv and a report.html. Resumable: a re-run skips the files already
done (same path, size, mtime and settings). See docs/batch.md.

Commands (the first is what users run; the others are what the engines and scripts run):
  divertrack_batch.py [options] -o OUT INPUT...   plan, run every file not done, report
  divertrack_batch.py task RUN_FILE N             analyse file N of a run (OUT/batch/runs/)
  divertrack_batch.py report OUT                  rewrite summary.csv and report.html
"""

import argparse
import fcntl
import os
import shlex
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import batch_engines  # noqa: E402
import batch_files  # noqa: E402
import batch_inputs  # noqa: E402
import batch_report  # noqa: E402
import batch_task  # noqa: E402

ERRORS = (batch_inputs.InputError, batch_engines.EngineError, batch_task.TaskError)


def _stamp():
    return time.strftime("%Y%m%dT%H%M%SZ", time.gmtime())


def make_plan(out, args, batch_settings, origins):
    entries = batch_inputs.plan_entries(args.inputs, args.list, batch_settings, args.annotate)
    pairs = {pair: origins[pair[0]] for pair in batch_settings.items()}
    presets = {preset for e in entries for preset in e["presets"]}
    for preset in sorted(presets):
        for pair in batch_inputs.read_preset(preset).items():
            pairs.setdefault(pair, preset)
    batch_inputs.check_elements(pairs, args.annotate)
    previous = batch_files.read_json(os.path.join(out, "batch", "plan.json"))
    if previous:
        now = {e["path"] for e in entries}
        gone = [e["path"] for e in previous.get("files", []) if e["path"] not in now]
        if gone:
            print(f"divertrack-batch: warning: {len(gone)} files of the last plan are not among the "
                  f"inputs now (an unmounted disk? e.g. {batch_files.display(gone[0])}); their outputs "
                  "stay in files/ but leave the report", file=sys.stderr, flush=True)
    plan = {"schema": "divertrack-batch-plan/2", "created": _stamp(), "out": out,
            "annotate": args.annotate, "settings": batch_settings, "files": entries}
    batch_files.write_json_atomic(os.path.join(out, "batch", "plan.json"), plan)
    return plan


def write_run(out, plan, todo):
    """This run's files, frozen: tasks read their file from here, so a later re-run that
    rewrites the plan cannot change what an array still queued analyses."""
    run_file = os.path.join(out, "batch", "runs", f"{_stamp()}-{os.getpid()}.json")
    batch_files.write_json_atomic(run_file, {
        "schema": "divertrack-batch-run/1", "out": out, "annotate": plan["annotate"],
        "files": todo})
    return run_file


def load_plan(out):
    plan = batch_files.read_json(os.path.join(out, "batch", "plan.json"))
    if not plan:
        raise batch_inputs.InputError(f"{out}: no batch plan here (run the batch command first)")
    return plan


def _lock(out):
    os.makedirs(os.path.join(out, "batch"), exist_ok=True)
    handle = open(os.path.join(out, "batch", "lock"), "w")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise batch_inputs.InputError(f"{out}: another batch is writing here (batch/lock is held)")
    return handle


def run_batch(args):
    out = os.path.abspath(args.output)
    # The tasks (parallel's, Slurm's) run under this interpreter: it has PyGObject.
    os.environ["DIVERTRACK_BATCH_PYTHON"] = sys.executable
    lock = _lock(out)
    settings, origins = {}, {}  # origins: where each batch-wide setting came from, for errors
    for source, values in ((args.preset, batch_inputs.read_preset(args.preset) if args.preset else {}),
                           ("--set", batch_inputs.parse_settings_lines(args.set, "--set"))):
        settings.update(values)
        origins.update(dict.fromkeys(values, source))
    batch_engines.refuse_if_array_queued(out)
    plan = make_plan(out, args, settings, origins)
    todo = []
    for e in plan["files"]:
        if batch_files.is_done(out, e):
            batch_task.tidy_done(out, e)
        else:
            todo.append(e)
    jobs = args.jobs if args.jobs is not None else len(os.sched_getaffinity(0)) if args.engine == "parallel" else 0
    done = len(plan["files"]) - len(todo)
    print(f"divertrack-batch: {len(plan['files'])} files, {done} already done, {len(todo)} to analyse "
          f"({'plan only' if args.plan_only else args.engine + ', ' + str(jobs or 'no limit on tasks') + ' at a time'})"
          f" -> {out}", flush=True)
    if args.plan_only:
        if todo:
            run_file = write_run(out, plan, todo)
            print("divertrack-batch: planned; to run it as Slurm arrays:", flush=True)
            for line in batch_engines.sbatch_lines(run_file, len(todo)):
                print("  " + line, flush=True)
        else:
            print("divertrack-batch: nothing to do", flush=True)
        return 0
    status = 0
    if todo:
        run_file = write_run(out, plan, todo)
        if args.engine == "parallel":
            status = batch_engines.run_parallel(run_file, len(todo), jobs, args.sshlogin, sys.stderr.isatty())
        else:
            submitted = time.time()
            arrays = batch_engines.submit_arrays(run_file, len(todo), jobs, shlex.split(args.sbatch_args))
            if args.no_wait:
                print(f"divertrack-batch: not waiting; when job {' '.join(arrays)} is done: "
                      f"scripts/batch.sh report {out}")
                return 0
            batch_engines.wait_for_arrays(arrays, out, todo, submitted)
    totals = batch_report.write_report(out, plan)
    lock.close()
    print(f"divertrack-batch: {totals['done']} analysed, {totals['failed']} failed, "
          f"{totals['missing']} not analysed; {os.path.join(out, 'report.html')}", flush=True)
    if status != 0:
        return 1
    return 3 if totals["failed"] or totals["missing"] else 0


def _join_option_values(argv, options=("--sbatch-args",)):
    """'--sbatch-args --partition=gpu' as '--sbatch-args=--partition=gpu': argparse takes a
    value that starts with '-' for an option of its own."""
    joined, i = [], 0
    while i < len(argv):
        if argv[i] in options and i + 1 < len(argv):
            joined.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
        else:
            joined.append(argv[i])
            i += 1
    return joined


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        if argv and argv[0] == "task":
            p = argparse.ArgumentParser(prog="divertrack-batch task")
            p.add_argument("run_file")
            p.add_argument("position", type=int)
            a = p.parse_args(argv[1:])
            return batch_task.run_task(os.path.abspath(a.run_file), a.position)
        if argv and argv[0] == "report":
            p = argparse.ArgumentParser(prog="divertrack-batch report")
            p.add_argument("out")
            a = p.parse_args(argv[1:])
            out = os.path.abspath(a.out)
            totals = batch_report.write_report(out, load_plan(out))
            print(f"divertrack-batch: {totals['done']} analysed, {totals['failed']} failed, "
                  f"{totals['missing']} not analysed; {os.path.join(out, 'report.html')}")
            return 0
        return run_batch(_parser().parse_args(_join_option_values(argv)))
    except ERRORS as e:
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
        epilog=f"""inputs: folders (searched recursively for video files, symlinks followed,
  hidden files skipped), files, or globs (quote them: 'archive/**/*.mp4');
  --list FILE adds one path per line.

settings: element.property = value, for {', '.join(batch_inputs.ANALYSED_ELEMENTS)},
  as gst-launch-1.0 takes them; each is checked (set and read back) before anything
  runs. Batch-wide from --preset FILE and --set; a file named
  {batch_inputs.PRESET_NAME} in a folder overrides them for the videos under it
  (the nearer folder wins), up to the folder or glob folder named here.

outputs under OUT: files/NAME-HASH/{{track.jsonl, summary.json, thumb.png,
  annotated.webm}} (or failed.json), summary.csv, report.html, batch/ (the plan,
  the runs, the logs). Each is written under a temporary name and renamed when
  whole. A re-run skips the files already done (same path, size, mtime and
  settings) and retries the failed ones; a failing file is tried twice, then
  listed with its error.

other commands: 'report OUT' rewrites summary.csv and report.html from what is
  on disk; 'task RUN_FILE N' analyses file N of a run (what the engines run).

exit status: 0 all analysed; 3 some files failed or are not analysed yet; 2 bad
  arguments or settings, or no engine; 1 the engine ran and failed; 130
  interrupted. docs/batch.md has the details.""")
    p.add_argument("inputs", nargs="*", metavar="INPUT", help="video files, folders or globs")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="the output folder")
    p.add_argument("--list", action="append", default=[], metavar="FILE",
                   help="a file listing videos, one path per line (relative to the list's folder)")
    p.add_argument("-j", "--jobs", type=int, default=None,
                   help="files analysed at a time: parallel's jobs (default: the CPUs here, "
                        f"{len(os.sched_getaffinity(0))}); with Slurm, the array's limit of running tasks "
                        "(default: none, the cluster decides)")
    p.add_argument("--engine", choices=("parallel", "slurm"), default="parallel",
                   help="GNU parallel (default) or a Slurm job array")
    p.add_argument("-S", "--sshlogin", action="append", default=[], metavar="LOGIN",
                   help="GNU parallel: also run on these machines (as parallel --sshlogin; ':' is "
                        "this one); they need the same paths for the archive, OUT and this tree")
    p.add_argument("--sbatch-args", default="", metavar="ARGS",
                   help="Slurm: more sbatch arguments, e.g. '--partition=video --time=2:00:00'")
    p.add_argument("--no-wait", action="store_true",
                   help="Slurm: submit and return; run 'report OUT' when the array is done")
    p.add_argument("--plan-only", action="store_true",
                   help="write the plan and this run's file list, print the sbatch line, run nothing")
    p.add_argument("--annotate", action="store_true", help="also write an annotated VP8/WebM video per file")
    p.add_argument("--preset", metavar="FILE", help="batch-wide settings file")
    p.add_argument("--set", action="append", default=[], metavar="ELEMENT.PROP=VALUE",
                   help="a batch-wide setting (repeatable)")
    return p


if __name__ == "__main__":
    sys.exit(main())
