#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job, as far as it exists today: build, then run the benches, which write their figures
# to bench/results.json and print them. The paper's flight experiments (`landloc reproduce`)
# come with the swarm issue; this script will run them then.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset default
cmake --build --preset default -j"$(nproc)"
build/default/bench/landloc_bench_uwb --out bench/results.json
