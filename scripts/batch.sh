#!/usr/bin/env bash
# divertrack-batch: analyse a dive archive on GNU parallel or Slurm (docs/batch.md).
#   scripts/batch.sh [options] -o OUT INPUT...      scripts/batch.sh --help
# Uses this tree's build (build/plugins) unless the plugin is installed system-wide, and a
# Python with PyGObject (Debian's /usr/bin/python3 when the first python3 lacks it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
if [ -d "$build_dir/plugins" ] && [ -z "${DIVERTRACK_BATCH_SYSTEM_PLUGINS:-}" ]; then
  export GST_PLUGIN_PATH="$build_dir/plugins${GST_PLUGIN_PATH:+:$GST_PLUGIN_PATH}"
fi
# The batch command passes its own interpreter to the tasks it starts: checking again per file
# would cost a pyenv shim and an import (about 0.3 s a file).
python="${DIVERTRACK_BATCH_PYTHON:-}"
if [ -z "$python" ]; then
  python=python3
  if ! "$python" -c 'import gi' 2>/dev/null; then
    python=/usr/bin/python3
  fi
fi
if [ -z "${DIVERTRACK_BATCH_PYTHON:-}" ] && ! "$python" -c 'import gi' 2>/dev/null; then
  echo "batch.sh: no Python with PyGObject (Debian: python3-gi; scripts/install-deps.sh)" >&2
  exit 2
fi
exec "$python" "$root/scripts/batch/divertrack_batch.py" "$@"
