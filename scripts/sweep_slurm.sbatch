#!/bin/bash
# SPDX-License-Identifier: MIT
# A study as a Slurm job array: array task I of N runs `landloc sweep GRID --shard I/N` into OUT
# (a directory every node sees; the shards write disjoint cells, each atomically). Array ids
# must be 0…N-1. Then merge, on any node, once every task is done:
#   jid=$(sbatch --parsable --array=0-15 scripts/sweep_slurm.sbatch study.yaml out/study)
#   sbatch --dependency=afterok:$jid --wrap "build/default/apps/landloc/landloc merge out/study --out out/study/table"
# A task that died (time limit, node lost) is resubmitted as it was (`sbatch --array=<I> …`): its
# written cells are skipped. Missions per task: --cpus-per-task (default 1). Submit from the checkout
# (the binary is LANDLOC_BIN, default $SLURM_SUBMIT_DIR/build/default/apps/landloc/landloc).
#SBATCH --job-name=landloc-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-landloc-sweep-%A_%a.out
set -euo pipefail
grid=${1:?usage: sbatch --array=0-<N-1> sweep_slurm.sbatch GRID OUT}
out=${2:?usage: sbatch --array=0-<N-1> sweep_slurm.sbatch GRID OUT}
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-<N-1>}"
landloc=${LANDLOC_BIN:-${SLURM_SUBMIT_DIR:-.}/build/default/apps/landloc/landloc}
exec "$landloc" sweep "$grid" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
