#!/usr/bin/env bash
# Instructions per frame of each stage of the fused chain's core, counted by callgrind on
# divertestsrc's default dive scene (tests/bench/profile_stages.cpp), as a Markdown table for
# docs/performance.md ("Where the time goes"):
#   scripts/profile-stages.sh [WIDTH HEIGHT [FRAMES]]     (default 720 480 100)
# PROFILE_STAGES=PATH runs another build's program (the "before" column: the same source
# built against an older commit's libraries). BUILD_DIR defaults to build/. Counts do not
# depend on the machine's load; they take about a minute per 100 frames at 720x480.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"
width="${1:-720}" height="${2:-480}" frames="${3:-100}"
if [ -z "${PROFILE_STAGES:-}" ]; then
  BUILD_DIR="$build_dir" scripts/build.sh >/dev/null
  PROFILE_STAGES="$build_dir/tests/bench/profile_stages"
fi
command -v valgrind >/dev/null || { echo "profile-stages: valgrind is not installed (scripts/install-deps.sh)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
GST_PLUGIN_PATH="$(realpath "$build_dir")/plugins" GST_REGISTRY="$out/registry.bin" \
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out/callgrind.out" \
  "$PROFILE_STAGES" "$width" "$height" "$frames" >"$out/log" 2>&1 || { cat "$out/log" >&2; exit 1; }
callgrind_annotate --inclusive=yes --threshold=100 "$out/callgrind.out" >"$out/inclusive.txt"
python3 - "$out/inclusive.txt" "$frames" "$width" "$height" <<'PY'
import re, sys
path, frames, width, height = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
inclusive = {}
for line in open(path):
    m = re.match(r'\s*([\d,]+)\s+\([^)]*\)\s+([^:]*):(.*)$', line)
    if m:  # "count (share) file:function(arguments) [object]"
        name = re.sub(r'\(.*$', '', m.group(3)).split(' ')[-1]
        # A function is listed once per source file its code came from (inlined headers):
        # the largest entry is the one that holds its callees.
        inclusive[name] = max(inclusive.get(name, 0), int(m.group(1).replace(',', '')))
def k(*names):
    return sum(inclusive.get(n, 0) for n in names) / frames / 1e3
rows = [
    ("fused chain core", k("compare::CoreChain::Frame")),
    ("fouriergait core", k("compare::CoreChain::Gait")),
    ("- cell sampler (every pixel)", k("divertrack::CellSampler::Sample")),
    ("- kick tiles (every pixel) and localisation", k("divertrack::KickLocalizer::Push", "divertrack::FourierTracker::Localize")),
    ("- cells' spectra, fits and scores", k("divertrack::GaitDetector::Push")),
    ("- crossing stage", k("divertrack::CrossingDetector::Push", "divertrack::CrossingDetector::Update", "divertrack::FourierTracker::AddCrossings")),
    ("-- silhouettes (every pixel)", k("divertrack::SilhouetteExtractor::Extract")),
    ("colorblob core", k("compare::CoreChain::Color")),
    ("- white balance", k("divertrack::ColorSegmenter::UpdateWhiteBalance")),
    ("- classification (every pixel)", k("divertrack::ColorSegmenter::Classify")),
    ("- clean-up, labelling, blobs", k("divertrack::BlobExtractor::Extract")),
    ("diverfuse core", k("divertrack::DiverTracker::Update")),
]
print(f"| stage ({width}x{height}, divertestsrc) | thousand instructions per frame |")
print("|---|--:|")
for name, v in rows:
    print(f"| {name} | {v:,.0f} |")
PY
