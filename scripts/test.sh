#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# All tests: installs what is missing, builds Release and runs ctest, then builds with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the whole suite again, then the
# libFuzzer targets for 60 s each (scripts/fuzz.sh).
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
bash scripts/fuzz.sh
