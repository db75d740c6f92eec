#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Ranging-mode scaling figure from scale.json (`landloc scale`).

usage: plot_scale.py SCALE_JSON OUT_PNG

Left: measurements fused per second per MD (ranges or TDoAs) vs the number of mission-drones,
one line per ranging mode (log-log). Middle: l-RMSE vs MDs. Right: MD and AD UWB power vs MDs.
"""
import argparse
import json
import math

import figure_output
from figure_output import InputError

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

KEYS = ("l_rmse_m", "measurements_per_s_per_md", "position_update_hz", "md_uwb_power_w", "ad_uwb_power_w")


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, json.JSONDecodeError) as error:
        raise InputError(f"{path}: {error}") from None
    rows = data.get("rows") if isinstance(data, dict) else None
    if not isinstance(rows, list) or not rows:
        raise InputError(f"{path}: \"rows\" must be a non-empty list (run landloc scale --out DIR)")
    modes = {}
    for index, row in enumerate(rows):
        where = f"{path}: rows[{index}]"
        if not isinstance(row, dict):
            raise InputError(f"{where} is not an object")
        mode, mds = row.get("mode"), row.get("mission_drones")
        if not isinstance(mode, str) or not mode:
            raise InputError(f"{where}: mode must be a name, not {mode!r}")
        if not isinstance(mds, int) or isinstance(mds, bool) or mds < 1:
            raise InputError(f"{where}: mission_drones must be a positive integer, not {mds!r}")
        values = {"mds": mds}
        for key in KEYS:
            v = row.get(key)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v) or v < 0:
                raise InputError(f"{where}: {key} must be a finite non-negative number, not {v!r}")
            values[key] = float(v)
        modes.setdefault(mode, []).append(values)
    for rows_of_mode in modes.values():
        rows_of_mode.sort(key=lambda r: r["mds"])
    return modes


def plot(modes, out_path):
    fig, (ax_rate, ax_loc, ax_power) = plt.subplots(1, 3, figsize=(14.0, 4.0))
    ticks = sorted({r["mds"] for rows in modes.values() for r in rows})
    for mode, rows in sorted(modes.items()):
        n = [r["mds"] for r in rows]
        line, = ax_rate.loglog(n, [r["measurements_per_s_per_md"] for r in rows], "o-", label=mode)
        ax_loc.plot(n, [100 * r["l_rmse_m"] for r in rows], "o-", color=line.get_color(), label=mode)
        ax_power.plot(n, [1000 * r["md_uwb_power_w"] for r in rows], "o-", color=line.get_color(), label=f"{mode}: MD")
        ax_power.plot(n, [1000 * r["ad_uwb_power_w"] for r in rows], "s:", color=line.get_color(), label=f"{mode}: AD")
    for ax in (ax_rate, ax_loc, ax_power):
        ax.set_xscale("log", base=2)
        ax.set_xticks(ticks, [str(m) for m in ticks])
        ax.minorticks_off()
        ax.set_xlabel("mission-drones (4 ADs, automatic landing)")
        ax.legend(fontsize="small")
    ax_rate.set_ylabel("measurements fused per s per MD")
    ax_rate.set_title("Update rate")
    ax_loc.set_ylabel("l-RMSE (cm)")
    ax_loc.set_ylim(bottom=0)
    ax_loc.set_title("Localization")
    ax_power.set_ylabel("UWB power (mW)")
    ax_power.set_ylim(bottom=0)
    ax_power.axhline(342, color="gray", linestyle="--", linewidth=0.8)
    ax_power.set_title("UWB power (paper MD: 342 mW)")
    fig.tight_layout()
    figure_output.save_png_atomically(fig, out_path)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scale_json")
    parser.add_argument("out_png")
    args = parser.parse_args()
    plot(load(args.scale_json), args.out_png)


if __name__ == "__main__":
    figure_output.run(main)
