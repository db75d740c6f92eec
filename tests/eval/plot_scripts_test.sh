#!/bin/bash
# SPDX-License-Identifier: MIT
# tools/plot_results.py, plot_trajectory.py, plot_scaling.py and plot_sweep.py on small synthetic inputs: the PNGs must exist,
# be PNGs and be non-empty; bad inputs must fail with status 2. Exit 77 (skip) without matplotlib.
# usage: plot_scripts_test.sh SOURCE_DIR WORK_DIR
set -u
src=${1:?source dir}
work=${2:?work dir}
py=${LANDLOC_PLOT_PYTHON:-/usr/bin/python3}  # override only to test the skip path

if ! [ -x "$py" ] || ! "$py" -c 'import matplotlib, numpy' 2>/dev/null; then
  echo "NOTICE: $py with matplotlib and numpy not found (Debian python3-matplotlib, python3-numpy); skipping"
  exit 77
fi

rm -rf "$work" && mkdir -p "$work/figures" || exit 1
export PYTHONDONTWRITEBYTECODE=1  # keep the source tree clean
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect_png() {
  local f=$1
  if ! [ -s "$f" ]; then fail "$f missing or empty"; return; fi
  if [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then fail "$f is not a PNG"; fi
  if [ "$(stat -c %s "$f")" -lt 2000 ]; then fail "$f is suspiciously small"; fi
}

expect_input_error() {  # description, then the command
  local what=$1; shift
  "$@" >"$work/out.txt" 2>&1
  local rc=$?
  if [ $rc -ne 2 ]; then fail "$what: exit $rc, expected 2"; cat "$work/out.txt"; fi
  if ! grep -q '^error: ' "$work/out.txt"; then fail "$what: no error message"; fi
}

# The paper's matrix near the paper's values, then the self-surveying rows `reproduce` adds; LPS
# only with 8 MDs, landing error only for the landing systems, ASL latency only for the two that
# localize themselves.
"$py" - "$work/results.json" <<'PY' || fail "could not write results.json"
import json, sys
def ms(mean, std):
    return {"mean": mean, "std": std}
l_rmse = {("ideal-landing", 4): 0.16, ("ideal-landing", 8): 0.20, ("automatic-landing", 4): 0.21,
          ("automatic-landing", 8): 0.25, ("self-localizing", 4): 0.29, ("self-localizing", 8): 0.37,
          ("lps", 8): 0.10, ("self-surveying", 4): 0.11, ("self-surveying", 8): 0.11}
landing = {"automatic-landing": 0.25, "self-localizing": 0.39, "self-surveying": 0.07}
rows = []
for (system, mds), l in l_rmse.items():
    rows.append({"system": system, "mission_drones": mds, "repetitions": 5,
                 "l_rmse_m": ms(l, 0.1 * l), "c_rmse_m": ms(0.095 if mds == 4 else 0.115, 0.005),
                 "landing_error_m": ms(landing[system], 0.05) if system in landing else None,
                 "shift_m": ms(0.8 * l, 0.02), "relative_distance_error": ms(0.137, 0.03),
                 "round_period_s": 0.012 * mds,
                 "asl_latency_s": {"self-localizing": 5.7, "self-surveying": 0.115}.get(system),
                 "md_uwb_power_w": ms(0.342, 0.01),
                 "ad_uwb_power_w": None if system == "lps" else ms(0.15, 0.005)})
with open(sys.argv[1], "w") as f:
    json.dump({"rows": rows}, f, indent=1)
PY

# 10 s of the paper's circle at 100 Hz; the estimate offset by (0.2, -0.1), the truth 5 cm wide,
# the first estimate not yet available (empty cells).
"$py" - "$work/trajectory.csv" <<'PY' || fail "could not write the CSV"
import math, sys
with open(sys.argv[1], "w") as f:
    f.write("t,truth_x,truth_y,truth_z,est_x,est_y,est_z,sp_x,sp_y,sp_z\n")
    for k in range(1001):
        t = k / 100
        a = 0.95 / 1.5 * t
        sp = (1.5 * math.cos(a), 1.5 * math.sin(a), 0.8)
        tr = (1.55 * math.cos(a), 1.55 * math.sin(a), 0.8)
        est = ("", "", "") if k == 0 else (tr[0] + 0.2, tr[1] - 0.1, tr[2])
        f.write(",".join(str(v) for v in (t, *tr, *est, *sp)) + "\n")
PY

"$py" "$src/tools/plot_results.py" "$work/results.json" "$work/figures" || fail "plot_results.py exit $?"
for name in l_rmse landing_error c_rmse; do expect_png "$work/figures/$name.png"; done
"$py" "$src/tools/plot_trajectory.py" "$work/trajectory.csv" "$work/figures/trajectory.png" --title "MD0" \
  || fail "plot_trajectory.py exit $?"
expect_png "$work/figures/trajectory.png"
if ls "$work/figures"/.tmp-* >/dev/null 2>&1; then fail "temporary files left behind"; fi

# Bad inputs: a clear message and status 2, never a traceback.
echo '{"rows": [' >"$work/broken.json"
expect_input_error "truncated JSON" "$py" "$src/tools/plot_results.py" "$work/broken.json" "$work/bad"
echo '{"rows": [{"system": "ideal-landing", "mission_drones": 5}]}' >"$work/bad_md.json"
expect_input_error "5 MDs" "$py" "$src/tools/plot_results.py" "$work/bad_md.json" "$work/bad"
echo '{"rows": [{"system": "lps", "mission_drones": 8, "l_rmse_m": {"mean": NaN, "std": 0}}]}' >"$work/nan.json"
expect_input_error "NaN mean" "$py" "$src/tools/plot_results.py" "$work/nan.json" "$work/bad"
expect_input_error "missing results file" "$py" "$src/tools/plot_results.py" "$work/none.json" "$work/bad"
printf 't,x,y\n0,1,2\n' >"$work/bad_header.csv"
expect_input_error "wrong CSV header" "$py" "$src/tools/plot_trajectory.py" "$work/bad_header.csv" "$work/bad/t.png"
{ head -n 1 "$work/trajectory.csv"; echo "0,1,2,3,4,5,six,7,8,9"; } >"$work/bad_cell.csv"
expect_input_error "non-number cell" "$py" "$src/tools/plot_trajectory.py" "$work/bad_cell.csv" "$work/bad/t.png"
head -n 1 "$work/trajectory.csv" >"$work/no_rows.csv"
expect_input_error "no samples" "$py" "$src/tools/plot_trajectory.py" "$work/no_rows.csv" "$work/bad/t.png"
# tools/plot_scaling.py on a synthetic "swarm" bench section (one l-RMSE null, as when a run fails).
"$py" - "$work/bench.json" <<'PY' || fail "could not write bench.json"
import json, sys
rows = [{"mission_drones": n, "round_period_s": 0.012 * n, "update_rate_hz": 330.0 / n,
         "l_rmse_m": None if n == 64 else 0.15 + 0.001 * n, "realtime_factor": 400.0 / n} for n in (4, 8, 16, 32, 64)]
speed = {"paper_swarm": 50.0, "md_16": 25.0, "md_32": 12.0, "md_64": 6.0, "md_128": 3.0}
with open(sys.argv[1], "w") as f:
    json.dump({"uwb": {}, "swarm": {"realtime_factor": speed, "realtime_factor_cpu": speed, "md_scaling": rows}}, f)
PY
"$py" "$src/tools/plot_scaling.py" "$work/bench.json" "$work/figures/scaling.png" || fail "plot_scaling.py exit $?"
expect_png "$work/figures/scaling.png"
echo '{"uwb": {}}' >"$work/no_swarm.json"
expect_input_error "no swarm section" "$py" "$src/tools/plot_scaling.py" "$work/no_swarm.json" "$work/bad/s.png"
echo '{"swarm": {"realtime_factor": {"paper_swarm": -1}, "md_scaling": [{}]}}' >"$work/bad_swarm.json"
expect_input_error "negative factor" "$py" "$src/tools/plot_scaling.py" "$work/bad_swarm.json" "$work/bad/s.png"
# tools/plot_sweep.py on a synthetic merge table: 3 packet-loss values × 2 MD counts × 2 seeds, one
# metric null in every row (no figure for it), one null in a single row.
"$py" - "$work/table.json" <<'PY' || fail "could not write table.json"
import json, sys
rows = []
for loss in (0.0, 0.1, 0.3):
    for n in (4, 8):
        for seed in (1, 2):
            rows.append({"id": f"{loss}-{n}-{seed}", "values": {"channel.packet_loss": loss, "mission_drones": n},
                         "seed": seed, "metrics": {"l_rmse_m": None if (loss, n, seed) == (0.3, 8, 2) else 0.1 + loss / 3 + seed / 100,
                                                   "landing_error_m": None}, "error": None})
with open(sys.argv[1], "w") as f:
    json.dump({"keys": ["channel.packet_loss", "mission_drones"], "values": [["0", "0.1", "0.3"], ["4", "8"]],
               "metrics": ["l_rmse_m", "landing_error_m"], "rows": rows}, f)
PY
"$py" "$src/tools/plot_sweep.py" "$work/table.json" "$work/figures/sweep" || fail "plot_sweep.py exit $?"
expect_png "$work/figures/sweep/l_rmse_m.png"
[ -e "$work/figures/sweep/landing_error_m.png" ] && fail "plot_sweep.py drew a metric no cell has"
echo '{"rows": []}' >"$work/not_table.json"
expect_input_error "not a merge table" "$py" "$src/tools/plot_sweep.py" "$work/not_table.json" "$work/bad/sweep"
# tools/plot_scale.py on a synthetic scale.json (two modes, 4 … 32 MDs).
"$py" - "$work/scale.json" <<'PY' || fail "could not write scale.json"
import json, sys
rows = []
for mode, rate in (("tdma-twr", lambda n: 330.0 / n), ("tdoa", lambda n: 390.0)):
    for n in (4, 8, 16, 32):
        rows.append({"mode": mode, "mission_drones": n, "l_rmse_m": 0.15 + 0.001 * n, "measurements_per_s_per_md": rate(n),
                     "position_update_hz": rate(n) / 4, "md_uwb_power_w": 0.3, "ad_uwb_power_w": 0.2, "repetitions": 5})
with open(sys.argv[1], "w") as f:
    json.dump({"rows": rows}, f)
PY
"$py" "$src/tools/plot_scale.py" "$work/scale.json" "$work/figures/scale.png" || fail "plot_scale.py exit $?"
expect_png "$work/figures/scale.png"
echo '{"rows": [{"mode": "tdoa", "mission_drones": 4, "l_rmse_m": -1}]}' >"$work/bad_scale.json"
expect_input_error "negative l-RMSE" "$py" "$src/tools/plot_scale.py" "$work/bad_scale.json" "$work/bad/s.png"
expect_input_error "no rows" "$py" "$src/tools/plot_scale.py" "$work/bad_swarm.json" "$work/bad/s.png"
if [ -e "$work/bad" ]; then fail "a failed run wrote output"; fi

if [ $failures -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "plot scripts OK"
