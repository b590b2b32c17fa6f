#!/usr/bin/env bash
# Runs the accuracy evaluation (issue 5) and publishes its report into docs/:
#   meson test -C BUILD_DIR --suite eval   (one test per scenario and seed and per random
#                                          dive, then random-p90 and `report`)
#   -> BUILD_DIR/tests/eval/results/{report.md,report.json,accuracy.png,<scenario>-seed<K>.json,
#      random-NN.json}
#   -> docs/accuracy.md, docs/figures/accuracy.png
# The scenario tests (and random-p90, on the randomised dives) fail when the trackers miss
# their targets; the report is written and published either way, and this script's exit
# status is the suite's.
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
  grep -v -e ' docs/accuracy.md$' -e ' docs/figures/accuracy.png$' | wc -l)

start=$(date +%s)
meson test -C "$build_dir" --suite eval --print-errorlogs --num-processes "${JOBS:-$(nproc)}" "$@"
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
  echo "---"
  echo
  echo "Measured at commit \`$rev\`$([ "$dirty" -gt 0 ] && echo " with $dirty modified files") on" \
    "$(nproc) cores, $(date -u +%Y-%m-%d); the eval suite took ${elapsed} s."
} >>docs/accuracy.md
echo "eval: wrote docs/accuracy.md, docs/figures/accuracy.png (suite ${elapsed} s)"
[ "$status" -eq 0 ] || status=1
exit $status
