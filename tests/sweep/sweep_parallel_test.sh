#!/bin/bash
# SPDX-License-Identifier: MIT
# The tiny grid through GNU parallel in 2 shards (scripts/sweep_parallel.sh): its merge must be the
# unsharded sweep's merge byte for byte; a rerun skips every cell; a deleted cell is recomputed to
# the same bytes. Exit 77 (skip) without GNU parallel.
#   sweep_parallel_test.sh SOURCE_DIR LANDLOC_BIN WORK_DIR
set -u
src=${1:?source dir}
bin=${2:?landloc binary}
work=${3:?work dir}
if ! command -v parallel >/dev/null; then
  echo "NOTICE: GNU parallel not found (Debian parallel, scripts/setup.sh); skipping"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" || exit 1
grid=$src/tests/sweep/tiny_grid.yaml
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$bin" sweep "$grid" --out "$work/whole" --jobs 2 || fail "unsharded sweep exit $?"
"$bin" merge "$work/whole" --out "$work/whole/table" --no-figures || fail "unsharded merge exit $?"
cd "$src" || exit 1
LANDLOC_BIN=$bin LANDLOC_MERGE_ARGS=--no-figures bash scripts/sweep_parallel.sh "$grid" "$work/sharded" 2 ||
  fail "sweep_parallel.sh exit $?"
for ext in csv json; do
  cmp "$work/whole/table.$ext" "$work/sharded/table.$ext" || fail "table.$ext: 2 shards differ from the unsharded sweep"
done
rows=$(($(wc -l <"$work/sharded/table.csv") - 1))
[ "$rows" -eq 8 ] || fail "table.csv has $rows rows, expected 8 (2 x 2 values x 2 seeds)"
n0=$(ls "$work/sharded/shard-0/cells" | wc -l)
n1=$(ls "$work/sharded/shard-1/cells" | wc -l)
[ "$n0" -eq 4 ] && [ "$n1" -eq 4 ] || fail "shards hold $n0 and $n1 cells, expected 4 and 4"
# Every row carries run's l-RMSE (a number in the l_rmse_m column).
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "l_rmse_m") c = i; next }
         !(c && $c + 0 > 0) { bad = 1 } END { exit bad || !c }' "$work/sharded/table.csv" || fail "a row has no l_rmse_m"

# Resumable: a rerun writes nothing; a lost cell is recomputed to the same bytes.
"$bin" sweep "$grid" --out "$work/sharded/shard-1" --shard 1/2 >"$work/rerun.txt" 2>&1 || fail "rerun exit $?"
grep -q "0 cells written, 4 were there" "$work/rerun.txt" || { fail "rerun did not skip the written cells"; cat "$work/rerun.txt"; }
victim=$(ls "$work/sharded/shard-1/cells" | head -1)
cp "$work/sharded/shard-1/cells/$victim" "$work/victim.json"
rm "$work/sharded/shard-1/cells/$victim"
"$bin" sweep "$grid" --out "$work/sharded/shard-1" --shard 1/2 >"$work/resume.txt" 2>&1 || fail "resume exit $?"
grep -q "1 cells written, 3 were there" "$work/resume.txt" || { fail "resume did not run exactly the lost cell"; cat "$work/resume.txt"; }
cmp "$work/victim.json" "$work/sharded/shard-1/cells/$victim" || fail "the recomputed cell differs"

# A directory of another study is refused, and merge refuses an incomplete sweep.
sed 's/seeds: \[1, 2\]/seeds: [1, 3]/' "$grid" >"$work/other.yaml"
"$bin" sweep "$work/other.yaml" --out "$work/whole" >"$work/other.txt" 2>&1
[ $? -eq 2 ] && grep -q "holds another sweep" "$work/other.txt" || fail "another grid's sweep into the same directory was not refused"
"$bin" merge "$work/sharded/shard-0" --out "$work/half" --no-figures >"$work/half.txt" 2>&1
[ $? -eq 2 ] && grep -q "4 of 8 cells are not written" "$work/half.txt" || { fail "merge of half a sweep was not refused"; cat "$work/half.txt"; }
[ -e "$work/half.csv" ] && fail "a refused merge wrote a table"

[ $failures -eq 0 ] && echo "sweep through GNU parallel: 2 shards merge to the unsharded table byte for byte"
exit $((failures > 0))
