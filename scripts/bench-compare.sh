#!/usr/bin/env bash
# Runs the side-by-side speed comparison (issue 7) and publishes its report into docs/:
#   meson test -C BUILD_DIR --benchmark --suite compare
#   -> BUILD_DIR/tests/bench/compare/{performance.md,compare.json,figures/performance.png}
#   -> docs/performance.md (the part between the "measured" markers; the prose around it is
#      kept), docs/figures/performance.png, docs/performance.json
# BUILD_DIR defaults to build/ (configured and built first, as scripts/test.sh does). Takes
# about 2 minutes on the AMD EPYC VM (10 on the older Xeon); run it on a machine as quiet as you
# can get.
set -uo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"

if ! BUILD_DIR="$build_dir" scripts/build.sh; then
  echo "build failed" >&2
  exit 1
fi
meson test -C "$build_dir" --benchmark --suite compare --print-errorlogs "$@" || exit 1

results="$build_dir/tests/bench/compare"
rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(GIT_OPTIONAL_LOCKS=0 git status --porcelain --untracked-files=no 2>/dev/null | wc -l)
mkdir -p docs/figures
cp "$results/figures/performance.png" docs/figures/performance.png
cp "$results/compare.json" docs/performance.json
python3 - "$results/performance.md" docs/performance.md "$rev" "$dirty" <<'PY'
import sys
measured_path, page_path, rev, dirty = sys.argv[1:5]
begin, end = "<!-- measured: begin -->", "<!-- measured: end -->"
measured = open(measured_path).read().strip()
stamp = f"Commit `{rev}`" + (f" with {dirty} modified files" if dirty != "0" else "") + ". "
page = open(page_path).read()
head, rest = page.split(begin, 1)
_, tail = rest.split(end, 1)
open(page_path, "w").write(f"{head}{begin}\n{stamp}{measured}\n{end}{tail}")
PY
echo "bench-compare: docs/performance.md, docs/figures/performance.png, docs/performance.json"
