#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A study through GNU parallel: SHARDS shards of `landloc sweep GRID`, each into OUT/shard-<i>
# (so hosts without a shared disk can send theirs back), then `landloc merge` → OUT/table.csv,
# OUT/table.json, OUT/table_figures/. Arguments after `--` go to parallel as they are.
#   bash scripts/sweep_parallel.sh GRID OUT SHARDS [-- PARALLEL_ARGS...]
# Locally, all shards at once on this machine's cores (parallel -j SHARDS). Over ssh (each host has
# this checkout, built, at the same path; `:` is this machine):
#   bash scripts/sweep_parallel.sh grid.yaml out/study 8 -- -j 4 --sshlogin :,user@hostB \
#        --workdir "$PWD" --return out/study/shard-{} --cleanup
# (-j: shards at once per host, the last -j given wins; OUT relative to the checkout).
# Environment: LANDLOC_BIN (default build/default/apps/landloc/landloc), LANDLOC_SWEEP_JOBS
# (missions per shard, default 1), LANDLOC_MERGE_ARGS (e.g. --no-figures).
set -euo pipefail
grid=${1:?usage: sweep_parallel.sh GRID OUT SHARDS [-- PARALLEL_ARGS...]}
out=${2:?usage: sweep_parallel.sh GRID OUT SHARDS [-- PARALLEL_ARGS...]}
shards=${3:?usage: sweep_parallel.sh GRID OUT SHARDS [-- PARALLEL_ARGS...]}
shift 3
[ "${1:-}" = "--" ] && shift
landloc=${LANDLOC_BIN:-build/default/apps/landloc/landloc}
command -v parallel >/dev/null || { echo "sweep_parallel: GNU parallel not found (Debian: parallel; scripts/setup.sh)" >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "sweep_parallel: SHARDS must be a positive integer, got '$shards'" >&2; exit 2; }
mkdir -p "$out"
# --halt soon,fail=1: a failing shard stops new ones; the others finish their cell, and a rerun
# of this script resumes every shard where it stopped (written cells are skipped).
parallel --will-cite --halt soon,fail=1 -j "$shards" --line-buffer --tagstring 'shard {}' "$@" \
  "$landloc" sweep "$grid" --out "$out/shard-{}" --shard "{}/$shards" --jobs "${LANDLOC_SWEEP_JOBS:-1}" \
  ::: $(seq 0 $((shards - 1)))
# shellcheck disable=SC2086  # LANDLOC_MERGE_ARGS is a list of options
"$landloc" merge "$out"/shard-* --out "$out/table" ${LANDLOC_MERGE_ARGS:-}
