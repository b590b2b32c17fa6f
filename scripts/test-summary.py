#!/usr/bin/env python3
"""Counts the results in meson test logs (meson-logs/testlog*.json) and prints one line
"N passed, N failed" (", N skipped" when some were). Exit status 1 when any failed or a log
is missing.

test-summary.py LOG.json...
"""
import json
import sys

passed = failed = skipped = 0
for path in sys.argv[1:]:
    try:
        with open(path) as f:
            for line in f:
                line = line.strip()
                if not line:
                    continue
                try:
                    r = json.loads(line).get("result", "")
                except (ValueError, AttributeError):
                    # Two meson test runs writing one build directory's log interleave
                    # their lines; an unreadable record is counted, not a crash.
                    print(f"test-summary: unreadable record in {path}: {line[:80]}",
                          file=sys.stderr)
                    r = ""
                if r in ("OK", "EXPECTEDFAIL"):
                    passed += 1
                elif r == "SKIP":
                    skipped += 1
                else:
                    failed += 1
    except FileNotFoundError:
        print(f"test-summary: no test log {path}", file=sys.stderr)
        failed += 1
print(f"{passed} passed, {failed} failed" + (f", {skipped} skipped" if skipped else ""))
sys.exit(1 if failed else 0)
