#!/usr/bin/env bash
# One task of a divertrack-batch job array: analyses file OFFSET + SLURM_ARRAY_TASK_ID of a
# run file that the batch command wrote under OUT/batch/runs/ (a batch larger than the
# cluster's MaxArraySize is several arrays, each with its offset).
#   scripts/batch.sh --engine slurm -o OUT ARCHIVE...    submits this for you; or by hand:
#   scripts/batch.sh --plan-only -o OUT ARCHIVE...       prints the sbatch lines to run, e.g.
#   sbatch --array=0-41 --output=OUT/batch/slurm/task-%A_%a.out \
#     --export=ALL,DIVERTRACK_BATCH=$PWD/scripts/batch.sh examples/batch-slurm.sbatch OUT/batch/runs/RUN.json 0
#   scripts/batch.sh report OUT                          when the array is done
# Every node needs the same paths for the archive, OUT and this tree, built (scripts/build.sh):
# the task runs this tree's scripts/batch.sh, which finds a Python with PyGObject and the
# build's plugins. A failing file is retried once inside the task and recorded in its
# failed.json; the task still exits 0.
#SBATCH --job-name=divertrack-batch
#SBATCH --cpus-per-task=1
set -euo pipefail
run_file="${1:?usage: sbatch --array=0-N batch-slurm.sbatch OUT/batch/runs/RUN.json [OFFSET]}"
offset="${2:-0}"
: "${SLURM_ARRAY_TASK_ID:?not a Slurm array task (sbatch --array=...)}"
batch="${DIVERTRACK_BATCH:-${SLURM_SUBMIT_DIR:-.}/scripts/batch.sh}"
exec "$batch" task "$run_file" "$((offset + SLURM_ARRAY_TASK_ID))"
