#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Swarm scaling figure from bench/results.json (landloc_bench_swarm's "swarm" key).

usage: plot_scaling.py RESULTS_JSON OUT_PNG

Left: simulated seconds per wall second of the whole mission on one core vs the number of
mission-drones (log-log; the 100x target and real time drawn). Right: l-RMSE (automatic landing,
and ideal landing when present) and the ranges per second reaching each MD's EKF vs the number of
MDs, under the paper's TDMA schedule (3 ms slots, 4 ADs: the round grows as 12 ms x MDs).
"""
import argparse
import json
import math

import figure_output
from figure_output import InputError

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import matplotlib.ticker


def number(row, key, where, allow_null=False):
    value = row.get(key)
    if value is None and allow_null:
        return None
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value) or value < 0:
        raise InputError(f"{where}: {key} must be a finite non-negative number, not {value!r}")
    return float(value)


def per_mds(factors, where, path):
    """{"paper_swarm": x, "md_<n>": x} -> {MDs: x} (the paper's swarm has 8 MDs)."""
    out = {}
    for key in factors:
        mds = 8 if key == "paper_swarm" else (int(key[3:]) if key.startswith("md_") and key[3:].isdigit() else None)
        if mds is None:
            raise InputError(f"{path}: {where}.{key}: expected paper_swarm or md_<n>")
        out[mds] = number(factors, key, where)
    return out


def load_swarm(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, json.JSONDecodeError) as error:
        raise InputError(f"{path}: {error}") from None
    swarm = data.get("swarm") if isinstance(data, dict) else None
    if not isinstance(swarm, dict):
        raise InputError(f"{path}: no \"swarm\" object (run landloc_bench_swarm --out {path})")
    realtime = swarm.get("realtime_factor")
    scaling = swarm.get("md_scaling")
    if not isinstance(realtime, dict) or not realtime:
        raise InputError(f"{path}: swarm.realtime_factor must be a non-empty object")
    if not isinstance(scaling, list) or not scaling:
        raise InputError(f"{path}: swarm.md_scaling must be a non-empty list")
    speed = per_mds(realtime, "swarm.realtime_factor", path)
    cpu = swarm.get("realtime_factor_cpu")
    cpu = per_mds(cpu, "swarm.realtime_factor_cpu", path) if isinstance(cpu, dict) and cpu else {}
    rows = []
    for index, row in enumerate(scaling):
        where = f"swarm.md_scaling[{index}]"
        if not isinstance(row, dict):
            raise InputError(f"{where} is not an object")
        mds = row.get("mission_drones")
        if not isinstance(mds, int) or isinstance(mds, bool) or mds < 1:
            raise InputError(f"{where}: mission_drones must be a positive integer, not {mds!r}")
        rows.append({"mds": mds,
                     "l_rmse_m": number(row, "l_rmse_m", where, allow_null=True),
                     "l_rmse_ideal_m": number(row, "l_rmse_ideal_landing_m", where, allow_null=True),
                     "update_rate_hz": number(row, "update_rate_hz", where),
                     "realtime_factor": number(row, "realtime_factor", where)})
        speed.setdefault(mds, rows[-1]["realtime_factor"])
        if cpu and row.get("realtime_factor_cpu") is not None:
            cpu.setdefault(mds, number(row, "realtime_factor_cpu", where))
    rows.sort(key=lambda r: r["mds"])
    return sorted(speed.items()), sorted(cpu.items()), rows


def plot(speed, cpu, rows, out_path):
    fig, (ax_speed, ax_loc) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    mds = [m for m, _ in speed]
    ax_speed.loglog(mds, [x for _, x in speed], "o-", color="tab:blue", label="whole mission, one core (wall time)")
    if cpu:
        ax_speed.loglog([m for m, _ in cpu], [x for _, x in cpu], "^:", color="tab:cyan",
                        label="the same per CPU second of the thread")
    ax_speed.axhline(100.0, color="tab:green", linestyle="--", label="100x target")
    ax_speed.axhline(1.0, color="black", linestyle=":", label="real time")
    ax_speed.set_xticks(mds, [str(m) for m in mds])
    ax_speed.minorticks_off()
    ax_speed.set_xlabel("mission-drones (4 ADs, automatic landing)")
    ax_speed.set_ylabel("simulated s per wall s")
    paper = dict(speed).get(8)
    ax_speed.set_title("Simulation speed" + (f" (paper swarm, 4 ADs + 8 MDs: {paper:.0f}x)" if paper else ""))
    ax_speed.legend(fontsize="small", loc="lower left")

    n = [r["mds"] for r in rows]
    with_rmse = [r for r in rows if r["l_rmse_m"] is not None]
    ax_loc.plot([r["mds"] for r in with_rmse], [r["l_rmse_m"] * 100 for r in with_rmse], "o-",
                color="tab:orange", label="l-RMSE, automatic landing")
    with_ideal = [r for r in rows if r["l_rmse_ideal_m"] is not None]
    if with_ideal:
        ax_loc.plot([r["mds"] for r in with_ideal], [r["l_rmse_ideal_m"] * 100 for r in with_ideal], "D-",
                    color="tab:red", label="l-RMSE, ideal landing")
    ax_loc.set_xscale("log", base=2)
    ax_loc.set_xticks(n, [str(m) for m in n])
    ax_loc.minorticks_off()
    ax_loc.set_ylim(bottom=0)
    ax_loc.set_xlabel("mission-drones (3 ms slots: round = 12 ms x MDs)")
    ax_loc.set_ylabel("l-RMSE (cm)", color="tab:orange")
    ax_rate = ax_loc.twinx()
    ax_rate.semilogy(n, [r["update_rate_hz"] for r in rows], "s--", color="tab:purple", label="ranges/s per MD")
    ax_rate.set_ylabel("ranges per second per MD (to the EKF)", color="tab:purple")
    ax_loc.set_title("Localization vs swarm size")
    lines = ax_loc.get_lines() + ax_rate.get_lines()
    ax_rate.yaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax_rate.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax_rate.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax_loc.legend(lines, [line.get_label() for line in lines], fontsize="small", loc="lower left")
    fig.tight_layout()
    figure_output.save_png_atomically(fig, out_path)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results_json")
    parser.add_argument("out_png")
    args = parser.parse_args()
    speed, cpu, rows = load_swarm(args.results_json)
    plot(speed, cpu, rows, args.out_png)


if __name__ == "__main__":
    figure_output.run(main)
