#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job: the paper's experiments in simulation (`landloc reproduce`: 3 systems + the LPS
# baseline × 4 and 8 mission-drones × 5 repetitions), its table beside the paper's numbers,
# out/reproduce/results.json and the figures; the fault scenarios against their fault-free twins
# (out/faults/faults.json; out/faults-modes/ once per ranging mode); the 20-seed matrix (out/reproduce-20) and the update-rate table
# (out/rates/rates.json); the ranging modes against the swarm size (out/scale/scale.json and
# scale.png); then the benches, which write out/bench/results.json.
#   bash scripts/run.sh [--refresh-tracked]   (the flag also updates the tracked bench/results.json
#                                               and docs/figures/scaling.png from this run)
set -euo pipefail
refresh_tracked=0
case "${1:-}" in
  "") ;;
  --refresh-tracked) refresh_tracked=1 ;;
  *) echo "usage: bash scripts/run.sh [--refresh-tracked]" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset default
cmake --build --preset default -j"$(nproc)"
build/default/apps/landloc/landloc reproduce --out out/reproduce
# The same matrix on 20 seeds: the paper's 5 leave the means uncertain by about ±2 cm.
build/default/apps/landloc/landloc reproduce --out out/reproduce-20 --repetitions 20 --no-figures
# What the MDs' update rate costs (why 8 MDs are no worse than 4 here).
build/default/apps/landloc/landloc rates --out out/rates
build/default/apps/landloc/landloc faults scenarios/faults --out out/faults --repetitions 5
# The same fault scenarios in each ranging mode (issue 14, item 8): one row per scenario and mode.
build/default/apps/landloc/landloc faults scenarios/faults --out out/faults-modes --ranging-mode all --repetitions 5
# Ranging that scales (issue 14): TDMA DS-TWR vs broadcast DS-TWR vs beacons + TDoA, 4 … 128 MDs.
build/default/apps/landloc/landloc scale --out out/scale
/usr/bin/python3 tools/plot_scale.py out/scale/scale.json out/scale/scale.png
# The benches write out/bench/results.json (started from the tracked copy, so keys no bench here
# writes are kept) and out/bench/scaling.png. The tracked bench/results.json and
# docs/figures/scaling.png are the reference a checkout ships; only `run.sh --refresh-tracked`
# copies the new figures over them, so the main job leaves a clean checkout clean.
mkdir -p out/bench
cp bench/results.json out/bench/results.json
build/default/bench/landloc_bench_uwb --out out/bench/results.json
build/default/bench/landloc_bench_ekf --out out/bench/results.json
build/default/bench/landloc_bench_vehicle --out out/bench/results.json
build/default/bench/landloc_bench_replay --data ../shared/data --out out/bench/results.json
build/default/bench/landloc_bench_swarm --out out/bench/results.json
/usr/bin/python3 tools/plot_scaling.py out/bench/results.json out/bench/scaling.png
bash ports/cortex-m4/mcu_bench.sh build/default out/bench/results.json
# What sharding a study buys: 1 000 tiny cells unsharded vs 2 shards through GNU parallel.
bash bench/sweep_speedup.sh out/bench/results.json
if [ "$refresh_tracked" = 1 ]; then
  cp out/bench/results.json bench/results.json
  cp out/bench/scaling.png docs/figures/scaling.png
  echo "run.sh: refreshed the tracked bench/results.json and docs/figures/scaling.png"
fi
