#!/usr/bin/env bash
# Runs the accuracy evaluation (issue 5, and its randomised dives, issue 16) and the footage
# suite (issue 16) and publishes their reports into docs/:
#   meson test -C BUILD_DIR --suite eval --suite footage  (one test per scenario and seed and
#                                          per random dive, then random-p90 and `report`; one
#                                          per footage clip, then `footage-report`)
#   -> BUILD_DIR/tests/eval/results/{report.md,report.json,accuracy.png,<scenario>-seed<K>.json,
#      random-NN.json}
#   -> BUILD_DIR/tests/footage/results/{report.md,report.json,<clip>.json,<clip>.<mode>.jsonl}
#   -> docs/accuracy.md (the eval's report, then the footage's, then docs/accuracy-notes.md),
#      docs/figures/accuracy.png, docs/figures/closed-loop-* (the closed loop's tables and plots)
# The scenario tests (and random-p90, on the randomised dives, and the footage clips) fail when
# the trackers miss their targets; the report is written and published either way, and this
# script's exit status is the suites'.
# BUILD_DIR defaults to build/ (configured and built first, as scripts/test.sh does).
set -uo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"

if ! BUILD_DIR="$build_dir" scripts/build.sh; then
  echo "build failed" >&2
  exit 1
fi

# Modified tracked files other than the report's own outputs, counted before they are written.
rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(GIT_OPTIONAL_LOCKS=0 git status --porcelain --untracked-files=no 2>/dev/null |
  grep -v -e ' docs/accuracy.md$' -e ' docs/figures/accuracy.png$' -e ' docs/figures/closed-loop-' | wc -l)
footage_report="$build_dir/tests/footage/results/report.md"
rm -f "$footage_report"

start=$(date +%s)
meson test -C "$build_dir" --suite eval --suite footage --print-errorlogs --num-processes "${JOBS:-$(nproc)}" "$@"
status=$?
elapsed=$(($(date +%s) - start))

results="$build_dir/tests/eval/results"
if [ ! -f "$results/report.md" ]; then
  echo "eval: no report in $results (did the 'report' test run?)" >&2
  exit 1
fi
# Regenerate the report with the docs' image path, then copy it.
mkdir -p docs/figures
GST_REGISTRY="$build_dir/tests/eval/eval-report.registry" \
  "$build_dir/tests/eval/diver_eval" --report "$results" \
  --markdown docs/accuracy.md --png docs/figures/accuracy.png ||
  status=1
{
  echo
  echo "## Independent footage"
  echo
  if [ -f "$footage_report" ]; then
    cat "$footage_report"
  else
    echo "Not measured: the footage suite skipped (no clips; see tests/footage/meson.build)."
  fi
  if [ -f docs/accuracy-notes.md ]; then
    echo
    cat docs/accuracy-notes.md
  fi
  echo
  echo "---"
  echo
  echo "Measured at commit \`$rev\`$([ "$dirty" -gt 0 ] && echo " with $dirty modified files") on" \
    "$(nproc) cores, $(date -u +%Y-%m-%d); the eval suite took ${elapsed} s."
} >>docs/accuracy.md
# The closed loop's reports and plots (tests/eval/closed_loop, issue 17): docs/closed-loop.md
# shows them.
for f in "$results"/closed-loop-*.png "$results"/closed-loop-*.md; do
  [ -f "$f" ] && cp "$f" docs/figures/
done
echo "eval: wrote docs/accuracy.md, docs/figures/accuracy.png, the closed loop's figures (suite ${elapsed} s)"
[ "$status" -eq 0 ] || status=1
exit $status
