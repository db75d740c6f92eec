#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets (preset `fuzz`: clang, ASan + UBSan), replays every seed once
# (ctest label fuzz), then fuzzes each target for LANDLOC_FUZZ_SECONDS (default 60) on a temporary
# copy of its seed corpus; fuzz/corpus stays untouched. Exits non-zero, naming the crashing
# input, when a target crashes, hangs (> 10 s on one input) or runs out of memory.
#   LANDLOC_FUZZ_SECONDS=600 bash scripts/fuzz.sh      # a longer campaign
#   LANDLOC_FUZZ_TARGETS="usd_log_reader" bash scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${LANDLOC_FUZZ_SECONDS:-60}
targets=${LANDLOC_FUZZ_TARGETS:-"frame_decoder frame_auth scenario_parser usd_log_reader"}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset fuzz "${launcher[@]}" >/dev/null
cmake --build --preset fuzz -j"$(nproc)"
ctest --preset fuzz -L fuzz

bin=build/fuzz/fuzz
artifacts=$PWD/build/fuzz/artifacts
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
log00=${LANDLOC_SHARED_DATA:-../shared/data}/util/twr-static-0607-log00/log00
traj13=${LANDLOC_SHARED_DATA:-../shared/data}/util/tdoa3-flight-0425-traj13/0425-traj13

failed=0
for t in $targets; do
  corpus=$work/$t
  mkdir -p "$corpus" "$artifacts/$t"
  cp fuzz/corpus/"$t"/* "$corpus"/
  args=()
  case $t in
    frame_decoder) args=(-max_len=128) ;;  # 127-byte frames, one more to reach TooLong
    frame_auth) args=(-max_len=131) ;;     # mode + flip position + mask, then a frame
    scenario_parser)
      args=(-max_len=4096 -dict=fuzz/scenario_parser.dict)
      cp scenarios/*.yaml scenarios/faults/*.yaml "$corpus"/ ;;
    usd_log_reader)
      args=(-max_len=8192)  # a header (614 bytes in the real logs) and a few hundred records
      # Seeds cut from the real logs, made here: the data may not be copied into the repository.
      [ -f "$log00" ] && "$bin"/make_seed_corpus real "$log00" "$corpus" log00
      [ -f "$traj13" ] && "$bin"/make_seed_corpus real "$traj13" "$corpus" traj13
      ;;
    *) echo "fuzz: unknown target $t" >&2; exit 2 ;;
  esac
  seeds=$(ls "$corpus" | wc -l)
  echo "fuzz: $t for ${seconds} s from $seeds seeds"
  rc=0
  "$bin/${t}_fuzz" "${args[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$t/" "$corpus" >"$work/$t.log" 2>&1 || rc=$?
  # The last status line: runs, edge coverage (cov), features (ft), corpus entries/bytes.
  status=$(grep -E '^#[0-9]+.*cov: ' "$work/$t.log" | tail -1 | sed -E 's/ +(lim|exec\/s|rss|L|MS):.*//' || true)
  execs=$(grep -E 'stat::average_exec_per_sec' "$work/$t.log" | awk '{print $2}' || true)
  echo "fuzz: $t: ${status:-no status line} | ${execs:-?} exec/s | corpus $seeds -> $(ls "$corpus" | wc -l) files"
  if [ "$rc" -ne 0 ]; then
    failed=1
    tail -n 60 "$work/$t.log" >&2
    inputs=$(grep -oE "Test unit written to [^ ]+" "$work/$t.log" | awk '{print $5}' || true)
    for f in $inputs; do
      echo "fuzz: $t FAILED, input: $f  (replay: $bin/${t}_fuzz $f)" >&2
    done
    [ -n "$inputs" ] || echo "fuzz: $t FAILED (exit $rc) without writing an input: see the log above" >&2
  fi
done
exit "$failed"
