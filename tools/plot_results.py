#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Figures of the paper's §V from a landloc results.json, with the paper's values beside ours.

usage: plot_results.py RESULTS_JSON OUT_DIR

Writes into OUT_DIR:
  l_rmse.png         l-RMSE per system, 4 and 8 MDs, mean ± std over repetitions (paper Fig. 5A)
  landing_error.png  AD landing error, automatic-landing vs self-localizing (paper Fig. 5B)
  c_rmse.png         c-RMSE per system, 4 and 8 MDs (paper Fig. 7)
Values are read in metres and drawn in centimetres. A (system, MD count) missing from the file
leaves a gap; a null field is not drawn.
"""
import argparse
import json
import math
import os

import figure_output
from figure_output import InputError

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np

# The paper's four, then the systems beyond it that `reproduce` runs after them.
SYSTEMS = ["ideal-landing", "automatic-landing", "self-localizing", "lps", "self-surveying"]
SYSTEM_LABELS = {
    "ideal-landing": "ideal-landing",
    "automatic-landing": "automatic-landing",
    "self-localizing": "self-localizing",
    "lps": "LPS (6 fixed)",
    "self-surveying": "self-surveying",
}
SYSTEM_COLORS = {
    "ideal-landing": "tab:blue",
    "automatic-landing": "tab:orange",
    "self-localizing": "tab:green",
    "lps": "tab:gray",
    "self-surveying": "tab:purple",
}
MD_COUNTS = [4, 8]

# Paper §V-A / REFERENCE.md §1, centimetres; None where the paper has no value.
PAPER_L_RMSE_CM = {
    ("ideal-landing", 4): 15.3, ("ideal-landing", 8): 19.7,
    ("automatic-landing", 4): 20.0, ("automatic-landing", 8): 24.2,
    ("self-localizing", 4): 27.8, ("self-localizing", 8): 36.4,
    ("lps", 4): None, ("lps", 8): 10.3,
    ("self-surveying", 4): None, ("self-surveying", 8): None,
}
PAPER_LANDING_ERROR_CM = {"automatic-landing": 24.2, "self-localizing": 38.2}
# Paper §V-B: the range over the systems, per MD count.
PAPER_C_RMSE_RANGE_CM = {4: (9.4, 9.7), 8: (11.0, 12.1)}


def mean_std(row, field):
    """(mean, std) in metres of a {"mean", "std"} field, or None when null or absent."""
    value = row.get(field)
    if value is None:
        return None
    if not isinstance(value, dict) or "mean" not in value or "std" not in value:
        raise InputError(f"{field} of {row['system']} / {row['mission_drones']} MDs is not "
                         "{\"mean\", \"std\"}")
    mean, std = value["mean"], value["std"]
    for name, number in (("mean", mean), ("std", std)):
        if isinstance(number, bool) or not isinstance(number, (int, float)) or not math.isfinite(number):
            raise InputError(f"{field}.{name} of {row['system']} / {row['mission_drones']} MDs "
                             "is not a finite number")
    if std < 0:
        raise InputError(f"{field}.std of {row['system']} / {row['mission_drones']} MDs is negative")
    return float(mean), float(std)


def load_rows(path):
    """{(system, md_count): row} from results.json, checked."""
    try:
        with open(path, encoding="utf-8") as f:
            document = json.load(f)
    except OSError as error:
        raise InputError(f"cannot read {path}: {error.strerror}") from None
    except json.JSONDecodeError as error:
        raise InputError(f"{path} is not JSON: {error}") from None
    if not isinstance(document, dict) or not isinstance(document.get("rows"), list):
        raise InputError(f"{path} has no \"rows\" list")
    rows = {}
    for index, row in enumerate(document["rows"]):
        if not isinstance(row, dict):
            raise InputError(f"row {index} is not an object")
        system, mds = row.get("system"), row.get("mission_drones")
        if system not in SYSTEMS:
            raise InputError(f"row {index}: unknown system {system!r}")
        if mds not in MD_COUNTS:
            raise InputError(f"row {index}: mission_drones must be 4 or 8, not {mds!r}")
        if (system, mds) in rows:
            raise InputError(f"row {index}: {system} / {mds} MDs appears twice")
        mean_std(row, "l_rmse_m")  # validate the fields the figures draw
        mean_std(row, "c_rmse_m")
        mean_std(row, "landing_error_m")
        rows[(system, mds)] = row
    if not rows:
        raise InputError(f"{path} has no rows")
    return rows


def grouped_bars(ax, rows, field, groups, members, key, member_style):
    """Bars of `field` (cm, ± std): `groups` along x, `members` side by side within a group.
    key(group, member) -> (system, mds) names the row; a bar takes its system's colour and
    member_style(index, member) -> bar keywords (label, hatch). Returns (group centres, bar width,
    {(system, mds): bar x})."""
    width = 0.8 / len(members)
    centres = np.arange(len(groups))
    positions = {}
    for m_index, member in enumerate(members):
        xs, means, stds, colors = [], [], [], []
        for g_index, group in enumerate(groups):
            row_key = key(group, member)
            x = centres[g_index] + (m_index - (len(members) - 1) / 2) * width
            positions[row_key] = x
            value = mean_std(rows[row_key], field) if row_key in rows else None
            if value is not None:
                xs.append(x)
                means.append(100 * value[0])
                stds.append(100 * value[1])
                colors.append(SYSTEM_COLORS[row_key[0]])
        if xs:
            ax.bar(xs, means, width * 0.9, yerr=stds, capsize=3, color=colors,
                   **member_style(m_index, member))
    return centres, width, positions


def bars_per_system(ax, rows, field):
    """Groups = MD counts, one bar per system."""
    result = grouped_bars(ax, rows, field, MD_COUNTS, SYSTEMS, lambda mds, system: (system, mds),
                          lambda _i, system: {"label": SYSTEM_LABELS[system]})
    ax.set_xticks(result[0], [f"{mds} MDs" for mds in MD_COUNTS])
    return result


def paper_markers(ax, positions, values, label):
    xs = [positions[key] for key, value in values.items() if value is not None and key in positions]
    ys = [value for key, value in values.items() if value is not None and key in positions]
    ax.scatter(xs, ys, marker="D", color="black", zorder=3, label=label)


def outside_legend(ax):
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))


def per_system_figure(rows, field, ylabel, title, out_path, add_paper):
    """Grouped bars of `field` per system and MD count, the paper's values drawn by add_paper(ax,
    group centres, bar width, bar positions)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    centres, width, positions = bars_per_system(ax, rows, field)
    add_paper(ax, centres, width, positions)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    outside_legend(ax)
    figure_output.save_png_atomically(fig, out_path)
    plt.close(fig)


def plot_l_rmse(rows, out_path):
    per_system_figure(rows, "l_rmse_m", "l-RMSE (cm)", "Localization RMSE (mean ± std over repetitions)",
                      out_path, lambda ax, _c, _w, positions: paper_markers(ax, positions, PAPER_L_RMSE_CM, "paper"))


def plot_landing_error(rows, out_path):
    systems = list(PAPER_LANDING_ERROR_CM)
    fig, ax = plt.subplots(figsize=(5.0, 4.0))
    centres, _, _ = grouped_bars(
        ax, rows, "landing_error_m", systems, MD_COUNTS, lambda system, mds: (system, mds),
        lambda i, mds: {"label": f"runs with {mds} MDs", "edgecolor": "black", "hatch": "//" if i else None})
    ax.scatter(centres, [PAPER_LANDING_ERROR_CM[s] for s in systems], marker="D", color="black",
               zorder=3, label="paper")
    ax.set_xticks(centres, [SYSTEM_LABELS[s] for s in systems])
    ax.set_ylabel("AD landing error (cm)")
    ax.set_title("Anchor-drone landing error")
    outside_legend(ax)
    figure_output.save_png_atomically(fig, out_path)
    plt.close(fig)


def paper_c_rmse_bands(ax, centres, width, _positions):
    half = width * len(SYSTEMS) / 2
    for g_index, mds in enumerate(MD_COUNTS):
        low, high = PAPER_C_RMSE_RANGE_CM[mds]
        ax.fill_between([centres[g_index] - half, centres[g_index] + half], low, high,
                        color="black", alpha=0.25, zorder=3,
                        label="paper range" if g_index == 0 else None)


def plot_c_rmse(rows, out_path):
    per_system_figure(rows, "c_rmse_m", "c-RMSE (cm)", "Control RMSE after removing the shift vector",
                      out_path, paper_c_rmse_bands)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results_json")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    rows = load_rows(args.results_json)
    plot_l_rmse(rows, os.path.join(args.out_dir, "l_rmse.png"))
    plot_landing_error(rows, os.path.join(args.out_dir, "landing_error.png"))
    plot_c_rmse(rows, os.path.join(args.out_dir, "c_rmse.png"))


if __name__ == "__main__":
    figure_output.run(main)
