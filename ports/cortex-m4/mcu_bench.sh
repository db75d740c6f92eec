#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Instruction counts of core/ operations on the STM32F405, exact and deterministic: the bench
# image (bench/instruction_bench.cpp) runs on qemu netduinoplus2 with one instruction per
# translation block and an exec trace (-singlestep -d exec,nochain), and every trace line between
# landloc_bench_begin and landloc_bench_end is one executed instruction. The counts, less the
# empty operation's, go to <results.json> under "mcu_instructions" (other keys are kept).
#   mcu_bench.sh <host build dir> [results.json]      (default: bench/results.json)
# Needs the host build's bench/landloc_mcu_bench_results; cross-builds into <host build>/cortex-m4.
# Without qemu or the cross compiler it writes nothing and says so (exit 0: a bench, not a test).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:?usage: mcu_bench.sh <host build dir> [results.json]}" && pwd)
results=${2:-$root/bench/results.json}
writer=$build/bench/landloc_mcu_bench_results
for tool in qemu-system-arm arm-none-eabi-g++; do
  if ! command -v $tool >/dev/null; then
    echo "NOTICE: $tool not found: MCU instruction counts SKIPPED, mcu_instructions not written (run scripts/setup.sh)"
    exit 0
  fi
done
[ -x "$writer" ] || { echo "mcu_bench: $writer missing (build the host tree with LANDLOC_BUILD_BENCH=ON)" >&2; exit 1; }
"$here/check_build.sh" "$build/cortex-m4" >/dev/null
image=$build/cortex-m4/mcu_bench.elf

. "$here/qemu_netduinoplus2.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkfifo "$work/trace"
# The trace streams through a pipe: a long operation (MDS for 16 anchors) never fills the disk.
awk '/^Trace/ {
       if ($NF == "landloc_bench_begin") { inside = 1; n = 0; next }
       if ($NF == "landloc_bench_end") { if (inside) print n; inside = 0; next }
       if (inside) n++
     }' <"$work/trace" >"$work/raw_counts" &
counter=$!
landloc_qemu_run "$image" "$work/console.txt" -singlestep -d exec,nochain -D "$work/trace"
wait $counter
grep -q '^summary: .* failures 0$' "$work/console.txt" || { cat "$work/console.txt"; echo "mcu_bench: the bench's checks failed" >&2; exit 1; }

mapfile -t names < <(sed -n 's/^region //p' "$work/console.txt")
mapfile -t raw < "$work/raw_counts"
[ ${#names[@]} -eq ${#raw[@]} ] || { echo "mcu_bench: ${#names[@]} regions named, ${#raw[@]} counted" >&2; exit 1; }
empty=${raw[0]}
[ "${names[0]}" = calibration_empty ] && [ "${names[1]}" = calibration_nop10 ] && [ $((raw[1] - empty)) -eq 10 ] || {
  echo "mcu_bench: counting is not exact (ten nops counted as $((raw[1] - empty)))" >&2
  exit 1
}
: >"$work/counts"
for k in "${!names[@]}"; do
  case ${names[$k]} in calibration_*) continue ;; esac
  echo "${names[$k]} $((raw[k] - empty))" >>"$work/counts"
done
method="qemu $(qemu-system-arm --version | head -1 | awk '{print $4}') netduinoplus2 -singlestep -d exec,nochain: guest instructions executed by the operation, less an empty operation's call and return; arm-none-eabi-g++ -Os -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard"
"$writer" "$results" "$work/counts" "$method"
