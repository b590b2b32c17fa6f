#!/usr/bin/env bash
# One task of a divertrack-batch job array: analyses the Nth file still to do in OUT's plan.
#   scripts/batch.sh --engine slurm -o OUT ARCHIVE...       submits this for you, or by hand:
#   scripts/batch.sh --plan-only -o OUT ARCHIVE...          writes OUT/batch/todo.txt, then
#   sbatch --array=0-$(($(wc -l < OUT/batch/todo.txt) - 1)) examples/batch-slurm.sbatch OUT
#   scripts/batch.sh report OUT                             when the array is done
# Every node needs the same paths for the archive, OUT and this tree, and the plugins built
# (GST_PLUGIN_PATH is exported from the submitting shell). A failing file is retried once
# inside the task and recorded in its failed.json; the task still exits 0.
#SBATCH --job-name=divertrack-batch
#SBATCH --cpus-per-task=1
set -euo pipefail
out="${1:?usage: sbatch --array=0-N batch-slurm.sbatch OUT}"
: "${SLURM_ARRAY_TASK_ID:?not a Slurm array task (sbatch --array=...)}"
program="${DIVERTRACK_BATCH_PROGRAM:-${SLURM_SUBMIT_DIR:-.}/scripts/batch/divertrack_batch.py}"
python="${DIVERTRACK_BATCH_PYTHON:-python3}"
exec "$python" "$program" task "$out" --array-index "$SLURM_ARRAY_TASK_ID"
