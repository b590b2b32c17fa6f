#!/usr/bin/env bash
# Behaviour check for refactors (issue 15, item 8): runs the same inputs through two builds of
# the plugin and compares divercontrolsink's JSON lines, field by field.
#
#   scripts/compare-tracks.sh [OPTIONS] A B              record A and B, then compare them
#   scripts/compare-tracks.sh [OPTIONS] --record A DIR   record one build into DIR
#   scripts/compare-tracks.sh [OPTIONS] --compare DIR1 DIR2   compare two recordings
#
# A and B are build directories (holding plugins/libgstdivertrack.so) or plugin directories
# (holding libgstdivertrack.so). Run with --help for the inputs, the pipeline and the options.
set -uo pipefail

repo_root="$(cd "$(dirname "$0")/.." && pwd)"
mode=oneshot
frames=1800
footage_dir="$repo_root/../shared/footage"
jobs=2
only=""
keep=""
force=0
ignore_default=1
ignores=()

usage() {
  cat <<EOF
usage: scripts/compare-tracks.sh [OPTIONS] A B
       scripts/compare-tracks.sh [OPTIONS] --record A DIR
       scripts/compare-tracks.sh [OPTIONS] --compare DIR1 DIR2

Runs every input through
  SOURCE ! queue max-size-buffers=8 ! fouriergait post-messages=false
    ! colorblob [preset=P] post-messages=false ! tee name=t
    t. ! queue max-size-buffers=8 ! diverfuse mode=M post-messages=false
       ! divercontrolsink location=DIR/INPUT.M.jsonl post-messages=false timeout=0
for M in gait-only, color-only and fused (the eval's pipeline, tests/eval/diver_eval.cpp,
with divercontrolsink in place of fakesink; timeout=0 because a stall line depends on the
wall clock, not on the tracks), once with each build, and compares the JSON lines.

Inputs:
  SCENARIO-seedK   divertestsrc scenario=SCENARIO seed=K num-buffers=FRAMES ! videoconvert,
                   for the scenarios of tests/eval/meson.build and K = 1, 2
  clip-NAME        filesrc location=FOOTAGE/NAME.avi ! decodebin ! videoconvert, with
                   colorblob preset=FIN from NAME.meta.json (yellow when fin is null)

A and B: build directories (with plugins/libgstdivertrack.so) or plugin directories. Each
runs with a private registry and only that plugin plus the system's, and the script checks
that GStreamer loaded the plugin from there.

Modes:
  (default) A B          record A and B into a temporary folder (or --keep), compare
  --record A DIR         record A's lines into DIR (one INPUT.MODE.jsonl each, a .log of
                         each run, manifest.json naming the build, its commit and the inputs)
  --compare DIR1 DIR2    compare two recordings

Options:
  --frames N        divertestsrc frames per scenario (default 1800; the clips play whole)
  --footage DIR     the clips (default ../shared/footage from the repo root); skipped with a
                    message when absent
  --no-footage      skip the clips
  --only REGEX      only the inputs whose name matches (extended regex), e.g. 'seed1|clip-'
  --jobs N          inputs run at a time (default 2)
  --ignore PATH     a field left out of the comparison; repeatable. A dotted path, [] for
                    every element of a list: gait[].kind (the default), diver.confidence,
                    command. The first --ignore replaces the default; --ignore none
                    compares every field
  --keep DIR        one-shot mode: keep the recordings in DIR/a and DIR/b
  --force           record into a folder that is not empty (its .jsonl files are removed)
  -h, --help        this text

Prints per input and mode: identical, or N lines differ with the first difference. Exit 0
when every input is identical, 1 when one differs or is missing (--record: when a run
failed), 2 on a usage error.
EOF
}

die() {
  echo "compare-tracks: $*" >&2
  exit 2
}

positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --record) mode=record ;;
    --compare) mode=compare ;;
    --frames) frames="${2:?--frames needs a value}"; shift ;;
    --footage) footage_dir="${2:?--footage needs a folder}"; shift ;;
    --no-footage) footage_dir="" ;;
    --only) only="${2:?--only needs a regex}"; shift ;;
    --jobs) jobs="${2:?--jobs needs a value}"; shift ;;
    --ignore)
      [ "$ignore_default" = 1 ] && ignores=() && ignore_default=0
      [ "${2:?--ignore needs a path}" != none ] && ignores+=("$2")
      shift ;;
    --keep) keep="${2:?--keep needs a folder}"; shift ;;
    --force) force=1 ;;
    -*) usage >&2; exit 2 ;;
    *) positional+=("$1") ;;
  esac
  shift
done
[ "$ignore_default" = 1 ] && ignores=("gait[].kind")
[ ${#positional[@]} -eq 2 ] || { usage >&2; exit 2; }
[[ "$frames" =~ ^[1-9][0-9]*$ ]] || die "--frames must be a positive integer"
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || die "--jobs must be a positive integer"

eval_meson="$repo_root/tests/eval/meson.build"
modes=(gait-only color-only fused)
seeds=(1 2)

# The plugin directory of a build or plugin directory.
plugin_dir_of() {
  if [ -f "$1/plugins/libgstdivertrack.so" ]; then
    (cd "$1/plugins" && pwd)
  elif [ -f "$1/libgstdivertrack.so" ]; then
    (cd "$1" && pwd)
  else
    die "$1: neither a build directory nor a plugin directory (no libgstdivertrack.so)"
  fi
}

# Name, source description and colorblob preset of every input, tab-separated.
list_inputs() {
  local scenarios s seed clip fin
  scenarios=$(sed -n "s/^eval_scenarios *= *\[\(.*\)\]/\1/p" "$eval_meson" | tr -d "'" | tr ',' ' ')
  [ -n "$scenarios" ] || die "no eval_scenarios in $eval_meson"
  for s in $scenarios; do
    for seed in "${seeds[@]}"; do
      printf '%s\t%s\t%s\n' "$s-seed$seed" \
        "divertestsrc scenario=$s seed=$seed num-buffers=$frames ! videoconvert" ""
    done
  done
  [ -n "$footage_dir" ] || return 0
  if ! compgen -G "$footage_dir/*.avi" >/dev/null; then
    echo "compare-tracks: no clips in $footage_dir: skipping the footage" >&2
    return 0
  fi
  for clip in "$footage_dir"/*.avi; do
    local name meta
    name=$(basename "$clip" .avi)
    meta="$footage_dir/$name.meta.json"
    # The meta.json fin names are colorblob's preset names; a clip without fins (null) runs
    # with the default a user expecting yellow fins would keep (footage/README.md).
    fin=$(python3 -c 'import json, sys
fin = json.load(open(sys.argv[1])).get("fin")
presets = ["yellow", "orange", "red", "blue", "black", "white"]
if fin is not None and fin not in presets:
    sys.exit("compare-tracks: %s: fin %r is no colorblob preset" % (sys.argv[1], fin))
print(fin or "yellow")' "$meta") || exit 2
    printf '%s\t%s\t%s\n' "clip-$name" \
      "filesrc location=$(cd "$(dirname "$clip")" && pwd)/$name.avi ! decodebin ! videoconvert" \
      "$fin"
  done
}

pipeline_of() { # SOURCE PRESET OUT_PREFIX
  local d="$1 ! queue max-size-buffers=8 ! fouriergait post-messages=false ! colorblob"
  [ -n "$2" ] && d+=" preset=$2"
  d+=" post-messages=false ! tee name=t"
  for m in "${modes[@]}"; do
    d+=" t. ! queue max-size-buffers=8 ! diverfuse mode=$m post-messages=false"
    d+=" ! divercontrolsink location=$3.$m.jsonl post-messages=false timeout=0"
  done
  printf '%s' "$d"
}

# Runs gst-launch-1.0 with only PLUGIN_DIR's plugin (and the system's) and a private registry.
gst_env() { # PLUGIN_DIR REGISTRY COMMAND...
  local plugin_dir="$1" registry="$2"
  shift 2
  env GST_PLUGIN_SYSTEM_PATH_1_0="" \
    GST_PLUGIN_PATH_1_0="$plugin_dir:$(pkg-config --variable=pluginsdir gstreamer-1.0)" \
    GST_REGISTRY_1_0="$registry" \
    GST_DEBUG="*:1,divertestsrc:2,fouriergait:2,colorblob:2,diverfuse:2,divercontrolsink:2" \
    "$@"
}

record() { # BUILD_OR_PLUGIN_DIR OUT_DIR
  local plugin_dir out registry loaded source_dir commit modified inputs
  plugin_dir=$(plugin_dir_of "$1") || exit 2
  out="$2"
  mkdir -p "$out" || die "cannot create $out"
  out=$(cd "$out" && pwd)
  if compgen -G "$out/*.jsonl" >/dev/null; then
    [ "$force" = 1 ] || die "$out already holds a recording (--force to replace it)"
    rm -f "$out"/*.jsonl "$out"/*.log "$out/manifest.json"
  fi
  registry=$(mktemp -d)/registry.bin
  # Scan once before the parallel runs, and make sure the plugin is this build's.
  loaded=$(gst_env "$plugin_dir" "$registry" gst-inspect-1.0 divertrack 2>/dev/null |
    sed -n 's/^ *Filename *//p')
  [ "$loaded" = "$plugin_dir/libgstdivertrack.so" ] ||
    die "GStreamer loaded divertrack from '${loaded:-nowhere}', not $plugin_dir"
  source_dir=$(python3 -c 'import json, sys
print(json.load(open(sys.argv[1]))["directories"]["source"])' \
    "$plugin_dir/../meson-info/meson-info.json" 2>/dev/null)
  commit=$(git -C "${source_dir:-/nonexistent}" rev-parse HEAD 2>/dev/null || echo unknown)
  modified=$(GIT_OPTIONAL_LOCKS=0 git -C "${source_dir:-/nonexistent}" status --porcelain \
    --untracked-files=no 2>/dev/null | wc -l)
  inputs=$(list_inputs) || exit 2
  [ -n "$only" ] && inputs=$(awk -F'\t' -v re="$only" '$1 ~ re' <<<"$inputs")
  [ -n "$inputs" ] || die "no inputs (--only '$only')"
  echo "compare-tracks: recording $plugin_dir (commit ${commit:0:12}) into $out" >&2

  local start=$SECONDS failed=0 running=0 name source preset
  local names=()
  while IFS=$'\t' read -r name source preset; do
    names+=("$name")
    (
      t0=$SECONDS
      # gst-launch-1.0 escapes the spaces of each argument: the description goes in as words
      # (so no spaces in the paths), without glob expansion.
      set -f
      desc=$(pipeline_of "$source" "$preset" "$out/$name")
      echo "gst-launch-1.0 -q $desc" >"$out/$name.log"
      # shellcheck disable=SC2086
      gst_env "$plugin_dir" "$registry" gst-launch-1.0 -q $desc >>"$out/$name.log" 2>&1
      rc=$?
      set +f
      lines=$(cat "$out/$name".*.jsonl 2>/dev/null | wc -l)
      echo "  $name: rc $rc, $lines lines, $((SECONDS - t0)) s" >&2
      exit $rc
    ) &
    running=$((running + 1))
    if [ $running -ge "$jobs" ]; then
      wait -n || failed=$((failed + 1))
      running=$((running - 1))
    fi
  done <<<"$inputs"
  while [ $running -gt 0 ]; do
    wait -n || failed=$((failed + 1))
    running=$((running - 1))
  done

  python3 - "$out/manifest.json" "$(cd "$1" && pwd)" "$plugin_dir" "$commit" "$modified" \
    "$frames" "$failed" "${names[@]}" <<'PY'
import datetime, hashlib, json, sys
path, build, plugin_dir, commit, modified, frames, failed, *names = sys.argv[1:]
so = open(plugin_dir + "/libgstdivertrack.so", "rb").read()
json.dump({"build": build, "plugin_dir": plugin_dir, "commit": commit,
           "modified_files": int(modified),
           "plugin_sha256": hashlib.sha256(so).hexdigest(), "frames": int(frames),
           "failed_runs": int(failed), "inputs": names,
           "recorded": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")},
          open(path, "w"), indent=2)
PY
  rm -rf "$(dirname "$registry")"
  echo "compare-tracks: recorded ${#names[@]} inputs in $((SECONDS - start)) s, $failed failed" >&2
  [ "$failed" = 0 ]
}

compare() { # DIR1 DIR2
  python3 - "$1" "$2" "$only" "${ignores[@]}" <<'PY'
import json, os, re, sys

dir_a, dir_b, only, *ignores = sys.argv[1:]
ABSENT = object()
modes = ["gait-only", "color-only", "fused"]


def drop(value, path):
    """Removes the field at a dotted path ([] = every element of a list) from value."""
    head, _, rest = path.partition(".")
    every = head.endswith("[]")
    key = head[:-2] if every else head
    if not isinstance(value, dict) or key not in value:
        return
    if not rest and not every:
        del value[key]
        return
    children = value[key] if every and isinstance(value[key], list) else [value[key]]
    for child in children:
        if every and not rest:
            continue
        drop(child, rest)


def leaves(value, prefix=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from leaves(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from leaves(v, f"{prefix}[{i}]")
        if not value:
            yield prefix, []
    else:
        yield prefix, value


def load(path):
    records = []
    with open(path) as f:
        for line in f:
            record = json.loads(line)
            for p in ignores:
                drop(record, p)
            records.append(record)
    return records


def first_difference(a, b):
    if a is None or b is None:
        return "a line only in " + (dir_b if a is None else dir_a)
    la, lb = dict(leaves(a)), dict(leaves(b))
    fields = [k for k in list(la) + [k for k in lb if k not in la]
              if la.get(k, ABSENT) != lb.get(k, ABSENT)]

    def shown_value(leaf):
        return "(absent)" if leaf is ABSENT else json.dumps(leaf)

    shown = ", ".join(f"{k} {shown_value(la.get(k, ABSENT))} vs {shown_value(lb.get(k, ABSENT))}"
                      for k in fields[:3])
    return shown + (f" (+{len(fields) - 3} fields)" if len(fields) > 3 else "")


def inputs_of(d):
    try:
        return json.load(open(os.path.join(d, "manifest.json")))
    except (OSError, ValueError):
        sys.exit(f"compare-tracks: {d} has no manifest.json (not a recording)")


man_a, man_b = inputs_of(dir_a), inputs_of(dir_b)
for label, man in (("A", man_a), ("B", man_b)):
    modified = man.get("modified_files", 0)
    print(f"{label}: {man['build']} (commit {man['commit'][:12]}"
          + (f" with {modified} modified files" if modified else "") + f", {man['frames']} frames)")
print("ignoring: " + (", ".join(ignores) if ignores else "nothing"))
if man_a["frames"] != man_b["frames"]:
    print("note: the recordings use different --frames")
names = man_a["inputs"] + [n for n in man_b["inputs"] if n not in man_a["inputs"]]
names = [n for n in names if re.search(only, n)]
all_same = True
for name in names:
    for mode in modes:
        label = f"{name:<22} {mode:<10}"
        files = [os.path.join(d, f"{name}.{mode}.jsonl") for d in (dir_a, dir_b)]
        missing = [f for f in files if not os.path.exists(f)]
        if missing:
            print(f"{label} missing: {', '.join(missing)}")
            all_same = False
            continue
        a, b = load(files[0]), load(files[1])
        n = max(len(a), len(b))
        a += [None] * (n - len(a))
        b += [None] * (n - len(b))
        differ = [i for i in range(n) if a[i] != b[i]]
        if not differ:
            print(f"{label} identical ({n} lines)")
            continue
        all_same = False
        i = differ[0]
        print(f"{label} {len(differ)} of {n} lines differ; first line {i + 1}: "
              + first_difference(a[i], b[i]))
sys.exit(0 if all_same else 1)
PY
}

case "$mode" in
  record) record "${positional[0]}" "${positional[1]}" || exit 1 ;;
  compare) compare "${positional[0]}" "${positional[1]}" ;;
  oneshot)
    if [ -n "$keep" ]; then
      work="$keep"
    else
      work=$(mktemp -d) && trap 'rm -rf "$work"' EXIT
    fi
    # A failed run is reported by the comparison as missing or differing lines.
    record "${positional[0]}" "$work/a"
    record "${positional[1]}" "$work/b"
    compare "$work/a" "$work/b"
    ;;
esac
