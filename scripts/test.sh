#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# All tests: installs what is missing, builds Release and runs ctest, then builds with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the whole suite again, then the
# libFuzzer targets for 20 s each (scripts/fuzz.sh; its own default, for campaigns by hand, is 60 s).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)
cmake --preset default
cmake --build --preset default -j"$jobs"
ctest --preset default -j"$jobs"
cmake --preset asan
cmake --build --preset asan -j"$jobs"
ctest --preset asan -j"$jobs"
LANDLOC_FUZZ_SECONDS=${LANDLOC_FUZZ_SECONDS:-20} bash scripts/fuzz.sh
