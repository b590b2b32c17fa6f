"""The batch as a Slurm job array on a single-node cluster started here: munged, slurmctld
and slurmd on this host as root, with proctrack/linuxproc and task/none, private ports,
key, state and logs under WORK_DIR; the same archive as the parallel test; the daemons are
stopped by their pids. Skips (exit 77), saying why, where the daemons cannot start.

  test_batch_slurm.py WORK_DIR ARCHIVE_DIR
"""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_test_lib as lib  # noqa: E402

# Small, so the test archive's 22 files take three arrays, as a season's thousands would.
MAX_ARRAY_SIZE = 10
DAEMONS = {"munged": "/usr/sbin/munged", "slurmctld": "/usr/sbin/slurmctld", "slurmd": "/usr/sbin/slurmd"}


class Skip(Exception):
    pass


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def tail(path, lines=15):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return f"({path} not written)\n"


class Cluster:
    def __init__(self, work):
        self.dir = os.path.join(work, "slurm-cluster")
        self.pids = {}

    def conf_path(self):
        return os.path.join(self.dir, "slurm.conf")

    def start(self):
        shutil.rmtree(self.dir, ignore_errors=True)
        for sub in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(self.dir, sub))
        os.chmod(os.path.join(self.dir, "munge"), 0o700)
        key = os.path.join(self.dir, "munge", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        socket_path = os.path.join(self.dir, "munge", "munge.socket")
        munge_log = os.path.join(self.dir, "munge", "munged.log")
        self._spawn("munged", [DAEMONS["munged"], "--force", f"--key-file={key}",
                               f"--socket={socket_path}", f"--log-file={munge_log}",
                               f"--pid-file={self.dir}/munge/munged.pid",
                               f"--seed-file={self.dir}/munge/munged.seed"],
                    f"{self.dir}/munge/munged.pid", munge_log)
        host = socket.gethostname().split(".")[0]
        memory_mb = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE") // 2**20 // 2
        with open(self.conf_path(), "w") as f:
            f.write(f"""ClusterName=divertrack-test
SlurmctldHost={host}
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={socket_path}
StateSaveLocation={self.dir}/state
SlurmdSpoolDir={self.dir}/spool
SlurmctldPidFile={self.dir}/slurmctld.pid
SlurmdPidFile={self.dir}/slurmd.pid
SlurmctldLogFile={self.dir}/log/slurmctld.log
SlurmdLogFile={self.dir}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MinJobAge=10
MaxArraySize={MAX_ARRAY_SIZE}
NodeName={host} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} RealMemory={memory_mb} State=UNKNOWN
PartitionName=batch Nodes=ALL Default=YES MaxTime=INFINITE State=UP
""")
        os.environ["SLURM_CONF"] = self.conf_path()
        self._spawn("slurmctld", [DAEMONS["slurmctld"], "-i", "-f", self.conf_path()],
                    f"{self.dir}/slurmctld.pid", f"{self.dir}/log/slurmctld.log")
        self._spawn("slurmd", [DAEMONS["slurmd"], "-f", self.conf_path()],
                    f"{self.dir}/slurmd.pid", f"{self.dir}/log/slurmd.log")
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            state = subprocess.run(["sinfo", "-h", "-o", "%T"], stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True).stdout.strip()
            if state in ("idle", "mixed", "allocated"):
                print(f"cluster up: node {host} {state}")
                return
            time.sleep(0.5)
        raise Skip("slurmd did not register with slurmctld within 60 s (sinfo: "
                   f"{state!r})\nslurmctld log:\n{tail(self.dir + '/log/slurmctld.log')}"
                   f"slurmd log:\n{tail(self.dir + '/log/slurmd.log')}")

    def _spawn(self, name, cmd, pid_file, log):
        """Daemons fork into the background; their pid comes from their pid file."""
        run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        deadline = time.monotonic() + 20
        while run.returncode == 0 and time.monotonic() < deadline:
            try:
                pid = int(open(pid_file).read().split()[0])
                os.kill(pid, 0)
                self.pids[name] = pid
                return
            except (OSError, ValueError, IndexError):
                time.sleep(0.1)
        raise Skip(f"{name} did not start (exit {run.returncode}): {run.stdout.strip()}\n{tail(log)}")

    def stop(self):
        for name in ("slurmd", "slurmctld", "munged"):
            pid = self.pids.pop(name, None)
            if pid is None:
                continue
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            deadline = time.monotonic() + 15
            while time.monotonic() < deadline:
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.1)
            else:
                os.kill(pid, signal.SIGKILL)
            print(f"stopped {name} (pid {pid})")


def main():
    missing = [path for path in DAEMONS.values() if not os.access(path, os.X_OK)]
    missing += [tool for tool in ("sbatch", "sinfo") if shutil.which(tool) is None]
    if missing:
        print(f"Slurm or munge is not installed ({', '.join(missing)} missing; scripts/install-deps.sh "
              "installs Debian's slurm-wlm and munge)")
        return lib.SKIP
    if os.geteuid() != 0:
        print("needs root: the single-node cluster runs munged, slurmctld and slurmd as root "
              "(SlurmUser=root); run the suite as root, as CI does")
        return lib.SKIP
    work = os.path.abspath(sys.argv[1])
    root = lib.archive(os.path.abspath(sys.argv[2]))
    good = [os.path.abspath(p) for p in lib.make_archive.good_files(root)]
    cluster = Cluster(work)
    try:
        try:
            cluster.start()
        except Skip as e:
            print(f"skipped: {e}")
            return lib.SKIP
        out = os.path.join(work, "slurm-out")
        shutil.rmtree(out, ignore_errors=True)
        start = time.monotonic()
        lib.run_batch(out, [root], "--engine", "slurm", "-j", "2", check_status=(3,))
        print(f"job array done in {time.monotonic() - start:.1f} s")
        rows = {r["path"]: r for r in lib.csv_rows(out)}
        lib.check(len(rows) == 22, "summary.csv lists the 22 files")
        lib.check(all(rows[p]["status"] == "ok" for p in good), "every good file was analysed by the array")
        lib.check(sum(1 for r in rows.values() if r["status"] == "failed") == 2, "the 2 broken files are reported failed")
        per_file = {}
        for record in lib.analyses(out):
            per_file[record["path"]] = per_file.get(record["path"], 0) + 1
        lib.check(sorted(per_file) == sorted(good) and set(per_file.values()) == {1},
                  "each good file analysed exactly once")
        logs = os.listdir(os.path.join(out, "batch", "slurm"))
        lib.check(len(logs) == 22, f"one Slurm task log per array task ({len(logs)})")
        with open(os.path.join(out, "batch", "slurm-jobs.txt")) as f:
            arrays = [line.split() for line in f if line.strip()]
        lib.check([int(a[2]) for a in arrays] == [0, 10, 20],
                  f"22 files in arrays of at most MaxArraySize {MAX_ARRAY_SIZE}: offsets 0, 10, 20")
        plan = json.load(open(os.path.join(out, "batch", "plan.json")))
        for entry in plan["files"]:
            if entry["path"] in good:
                summary = json.load(open(os.path.join(out, entry["dir"], "summary.json")))
                if summary["frames"] != sum(1 for _ in open(os.path.join(out, entry["dir"], "track.jsonl"))):
                    raise AssertionError(f"{entry['path']}: the track and the summary disagree")
        lib.check(True, "every task's track is as long as its summary says")
        # A re-run submits only what is left: the 2 broken files.
        p = lib.run_batch(out, [root], "--engine", "slurm", "-j", "2", check_status=(3,))
        lib.check(" 20 already done, 2 to analyse" in p.stdout and len(lib.analyses(out)) == 20,
                  "a second array runs only the files not done")
        return 0
    finally:
        cluster.stop()


if __name__ == "__main__":
    sys.exit(main())
