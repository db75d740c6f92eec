#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# What sharding buys: bench/sweep_1000.yaml (1 000 tiny cells) unsharded (one process, one
# mission at a time) and in 2 shards through GNU parallel (scripts/sweep_parallel.sh), wall time
# and CPU time of each, the machine's load average beside them, and that both merges are equal.
# Writes the "sweep_sharding" key of RESULTS (kept otherwise).
#   bash bench/sweep_speedup.sh [RESULTS_JSON]   (default out/bench/results.json; from the checkout)
set -euo pipefail
results=${1:-out/bench/results.json}
bin=${LANDLOC_BIN:-build/default/apps/landloc/landloc}
work=out/bench/sweep_speedup
rm -rf "$work" && mkdir -p "$work"
load() { cut -d' ' -f1 /proc/loadavg; }
timed() {  # label, command...: wall and CPU (user+sys of the children) seconds
  local label=$1; shift
  local l0 t0 t1 c
  l0=$(load); t0=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$work/$label.cpu" "$@" >"$work/$label.log" 2>&1
  t1=$(date +%s.%N)
  c=$(awk '{ print $1 + $2 }' "$work/$label.cpu")
  echo "$label $(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }') $c $l0 $(load)"
}
read -r _ w1 c1 la1 lb1 < <(timed unsharded bash -c "$bin sweep bench/sweep_1000.yaml --out $work/whole --jobs 1 && $bin merge $work/whole --out $work/whole/table --no-figures")
read -r _ w2 c2 la2 lb2 < <(timed sharded env LANDLOC_BIN="$bin" LANDLOC_MERGE_ARGS=--no-figures bash scripts/sweep_parallel.sh bench/sweep_1000.yaml "$work/sharded" 2)
cmp "$work/whole/table.csv" "$work/sharded/table.csv"
cmp "$work/whole/table.json" "$work/sharded/table.json"
ratio=$(awk -v a="$w1" -v b="$w2" 'BEGIN { printf "%.3f", b / a }')
printf 'sweep of 1000 cells: unsharded %.1f s wall (%.1f s CPU, load %s→%s); 2 shards %.1f s wall (%.1f s CPU, load %s→%s); ratio %s; merges equal\n' \
  "$w1" "$c1" "$la1" "$lb1" "$w2" "$c2" "$la2" "$lb2" "$ratio"
mkdir -p "$(dirname "$results")"
/usr/bin/python3 - "$results" "$w1" "$c1" "$w2" "$c2" "$la1 $lb1" "$la2 $lb2" "$(nproc)" <<'PY'
import json, os, sys
path, w1, c1, w2, c2, l1, l2, cores = sys.argv[1:]
try:
    with open(path) as f:
        all_ = json.load(f)
except FileNotFoundError:
    all_ = {}
all_["sweep_sharding"] = {
    "cells": 1000, "grid": "bench/sweep_1000.yaml", "cores": int(cores),
    "unsharded": {"wall_s": float(w1), "cpu_s": float(c1), "load_avg_1min_before_after": [float(x) for x in l1.split()]},
    "two_shards": {"wall_s": float(w2), "cpu_s": float(c2), "load_avg_1min_before_after": [float(x) for x in l2.split()]},
    "wall_ratio": float(w2) / float(w1),
    "info": "one process, one mission at a time vs 2 shards via GNU parallel; merges compared byte for byte"}
tmp = path + ".tmp"
with open(tmp, "w") as f:
    f.write(json.dumps(all_, indent=2) + "\n")
os.replace(tmp, path)
PY
echo "wrote $results"
