#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Flash and RAM of core/ on the Cortex-M4, per module, as a markdown table (for the README):
# text (code + constants) is flash; data (initialised, also copied from flash) + bss is RAM.
#   size_table.sh [cross build dir]     (default: build/cortex-m4, as check_build.sh makes it)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/build/cortex-m4}
lib=$out/liblandloc_core_m4.a
[ -f "$lib" ] || { echo "size_table: $lib missing; run ports/cortex-m4/check_build.sh $out first" >&2; exit 1; }
echo "| module | flash (text) B | data B | bss B | RAM (data+bss) B |"
echo "|---|---:|---:|---:|---:|"
arm-none-eabi-size "$lib" | awk -v root="$root" '
  NR == 1 { next }
  {
    object = $6
    source = object
    sub(/\.obj$/, "", source)
    cmd = "cd \"" root "\" && find core -name \"" source "\" | head -1"
    cmd | getline path
    close(cmd)
    if (path == "") path = source
    printf "| %s | %d | %d | %d | %d |\n", path, $1, $2, $3, $2 + $3
    text += $1; data += $2; bss += $3
    path = ""
  }
  END { printf "| **core/ total** | **%d** | **%d** | **%d** | **%d** |\n", text, data, bss, data + bss }'
