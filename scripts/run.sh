#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job: the paper's experiments in simulation (`landloc reproduce`: 3 systems + the LPS
# baseline × 4 and 8 mission-drones × 5 repetitions), its table beside the paper's numbers,
# out/reproduce/results.json and the figures; the fault scenarios against their fault-free twins
# (out/faults/faults.json); the 20-seed matrix (out/reproduce-20) and the update-rate table
# (out/rates/rates.json); the ranging modes against the swarm size (out/scale/scale.json and
# scale.png); then the benches, which write bench/results.json.
set -euo pipefail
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
# Ranging that scales (issue 14): TDMA DS-TWR vs beacons + TDoA, 4 … 128 MDs.
build/default/apps/landloc/landloc scale --out out/scale
/usr/bin/python3 tools/plot_scale.py out/scale/scale.json out/scale/scale.png
build/default/bench/landloc_bench_uwb --out bench/results.json
build/default/bench/landloc_bench_ekf --out bench/results.json
build/default/bench/landloc_bench_vehicle --out bench/results.json
build/default/bench/landloc_bench_replay --data ../shared/data --out bench/results.json
build/default/bench/landloc_bench_swarm --out bench/results.json
/usr/bin/python3 tools/plot_scaling.py bench/results.json docs/figures/scaling.png
bash ports/cortex-m4/mcu_bench.sh build/default bench/results.json
