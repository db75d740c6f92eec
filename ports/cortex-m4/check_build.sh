#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest entry: cross-compile core/ for the Cortex-M4 and link the MCU test/bench images (the
# fixture of the mcu_* tests); exit 77 (ctest: skipped) with a notice when the cross compiler is
# missing (scripts/setup.sh installs it). LANDLOC_SHARED_DATA (environment) locates the recordings.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/build/cortex-m4}
if ! command -v arm-none-eabi-g++ >/dev/null; then
  echo "NOTICE: arm-none-eabi-g++ not found: the Cortex-M4 build of core/ is SKIPPED (run scripts/setup.sh)"
  exit 77
fi
cmake -S "$root/ports/cortex-m4" -B "$out" -DCMAKE_TOOLCHAIN_FILE="$root/ports/cortex-m4/toolchain-cortex-m4.cmake" \
  -DLANDLOC_SHARED_DATA="${LANDLOC_SHARED_DATA:-$root/../shared/data}" >/dev/null
cmake --build "$out" -j2
