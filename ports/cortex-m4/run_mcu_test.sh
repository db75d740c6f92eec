#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest entry of one test program: runs its host build and its MCU image (qemu netduinoplus2,
# semihosting), then compares the two outputs within float tolerance. Passes when both exit 0
# (every self-check passed) and the outputs agree. Exit 77 (ctest: skipped) with a notice when
# qemu or the cross compiler is missing (scripts/setup.sh installs both).
#   run_mcu_test.sh <host program> <image.elf> <compare_outputs> [skip reason]
set -uo pipefail
host_exe=$1 image=$2 compare=$3 skip_reason=${4:-}
if [ -n "$skip_reason" ]; then
  echo "NOTICE: $(basename "$image" .elf) is SKIPPED: $skip_reason"
  exit 77
fi
for tool in qemu-system-arm arm-none-eabi-g++; do
  if ! command -v $tool >/dev/null; then
    echo "NOTICE: $tool not found: the MCU test $(basename "$image" .elf) is SKIPPED (run scripts/setup.sh)"
    exit 77
  fi
done
if [ ! -f "$image" ]; then
  echo "ERROR: $image was not built (see the test core_cross_compiles_for_cortex_m4)"
  exit 1
fi
. "$(dirname "$0")/qemu_netduinoplus2.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$host_exe" >"$work/host.txt"
host_rc=$?
landloc_qemu_run "$image" "$work/mcu.txt"
mcu_rc=$?
echo "host build: exit $host_rc, $(wc -l <"$work/host.txt") lines; MCU (qemu netduinoplus2): exit $mcu_rc, $(wc -l <"$work/mcu.txt") lines"
grep -h '^FAIL\|^summary' "$work/host.txt" | sed 's/^/  host: /'
grep -h '^FAIL\|^FAULT\|^summary' "$work/mcu.txt" | sed 's/^/  mcu:  /'
"$compare" "$work/host.txt" "$work/mcu.txt"
compare_rc=$?
[ $host_rc -eq 0 ] && [ $mcu_rc -eq 0 ] && [ $compare_rc -eq 0 ]
