"""scripts/test-summary.py: the counts the test scripts print and exit with."""
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "test-summary.py")


def summarise(*logs):
    paths = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, text in enumerate(logs):
            path = os.path.join(tmp, f"testlog{i}.json")
            with open(path, "w") as f:
                f.write(text)
            paths.append(path)
        if not logs:
            paths.append(os.path.join(tmp, "missing.json"))
        run = subprocess.run([sys.executable, SCRIPT] + paths, capture_output=True, text=True)
    return run.returncode, run.stdout.strip(), run.stderr


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


rc, out, _ = summarise('{"result": "OK"}\n{"result": "EXPECTEDFAIL"}\n\n{"result": "SKIP"}\n')
check(rc == 0 and out == "2 passed, 0 failed, 1 skipped", f"clean log: {rc} {out!r}")

rc, out, _ = summarise('{"result": "OK"}\n{"result": "FAIL"}\n', '{"result": "TIMEOUT"}\n')
check(rc == 1 and out == "1 passed, 2 failed", f"failures over two logs: {rc} {out!r}")

# Two meson runs sharing a build directory interleave their records: counted, no traceback.
rc, out, err = summarise('{"result": "OK"}\n{"resu{"result": "OK"}\n[1]\n')
check(rc == 1 and out == "1 passed, 2 failed", f"interleaved log: {rc} {out!r}")
check("Traceback" not in err and "unreadable record" in err, f"interleaved log stderr: {err!r}")

rc, out, err = summarise()
check(rc == 1 and out == "0 passed, 1 failed" and "no test log" in err, f"missing log: {rc} {out!r}")
print("ok")
