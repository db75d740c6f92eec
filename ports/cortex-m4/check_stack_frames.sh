#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest entry (label mcu): fails when a function compiled from core/estimation/ekf (the filter,
# with the Eigen code instantiated in it) has a stack frame over the limit on the Cortex-M4 build,
# or an unbounded (dynamic) one. The Crazyflie runs its estimator in a FreeRTOS task with a small
# stack (2.4 kB for the estimator task: ekf_core.hpp), so one frame must not
# take a fifth of it. Reads the -fstack-usage files (*.su, "file:line:col:function<TAB>bytes<TAB>
# static|dynamic[,bounded]") that ports/cortex-m4/CMakeLists.txt makes the cross build write.
# The rest of core/estimation (the anchor survey: MDS, shape refinement) is listed for
# information, not checked: it runs once before a flight, not in the estimator's loop.
#   check_stack_frames.sh <cortex-m4 build dir> [limit bytes, default 512]
# Exit 77 (ctest: skipped) with a notice when the cross compiler is missing.
set -euo pipefail
build=${1:?usage: check_stack_frames.sh <cortex-m4 build dir> [limit]}
limit=${2:-512}
if ! command -v arm-none-eabi-g++ >/dev/null; then
  echo "NOTICE: arm-none-eabi-g++ not found: the filter's stack frames are not checked (SKIPPED; run scripts/setup.sh)"
  exit 77
fi
objdir=$build/CMakeFiles/landloc_core_m4.dir
mapfile -t filter_files < <(find "$objdir" -path '*core/estimation/ekf/*' -name '*.su' 2>/dev/null | sort)
mapfile -t other_files < <(find "$objdir" -path '*core/estimation/*' -not -path '*core/estimation/ekf/*' -name '*.su' 2>/dev/null | sort)
mapfile -t filter_sources < <(cd "$(dirname "$0")/../.." && ls core/estimation/ekf/*.cpp)
if [ ${#filter_files[@]} -ne ${#filter_sources[@]} ]; then
  echo "ERROR: ${#filter_files[@]} stack-usage files under $objdir for ${#filter_sources[@]} sources in core/estimation/ekf" \
       "(is the cross build of core/ -fstack-usage? see the test core_cross_compiles_for_cortex_m4)" >&2
  exit 1
fi
# One line per function: bytes, qualifier, demangled name (the name may contain tabs? no: ':'s only).
report() {
  awk -F'\t' '{ n = split($1, a, ":"); name = a[4]; for (k = 5; k <= n; ++k) name = name ":" a[k]; print $2 "\t" $3 "\t" name }' "$@" |
    sort -t$'\t' -k1,1nr
}
filter=$(report "${filter_files[@]}")
functions=$(printf '%s\n' "$filter" | wc -l)
largest=$(printf '%s\n' "$filter" | head -1)
echo "core/estimation/ekf on the Cortex-M4: $functions functions, largest frame $(cut -f1 <<<"$largest") B ($(cut -f3 <<<"$largest" | cut -c1-120)); limit $limit B"
bad=$(printf '%s\n' "$filter" | awk -F'\t' -v lim="$limit" '$1 > lim || $2 ~ /^dynamic$/')
if [ ${#other_files[@]} -gt 0 ]; then
  report "${other_files[@]}" | awk -F'\t' -v lim="$limit" '$1 > lim { printf "  (not checked: the anchor survey) %6d B  %s\n", $1, substr($3, 1, 110) }'
fi
if [ -n "$bad" ]; then
  echo "FAIL: functions of the filter with a stack frame over $limit B (or unbounded):"
  printf '%s\n' "$bad" | awk -F'\t' '{ printf "  %6d B  %-16s %s\n", $1, $2, $3 }'
  exit 1
fi
echo "PASS: every frame of the filter is at most $limit B"
