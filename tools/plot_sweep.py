#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Per-metric figures of a merged sweep (`landloc merge`'s TABLE.json).

usage: plot_sweep.py TABLE_JSON OUT_DIR

One PNG per metric (OUT_DIR/<metric>.png): the metric against the first varied key, mean over the
seeds with a bar of one standard deviation, one line per combination of the other varied keys (at
most 8 lines; beyond that the other keys are pooled too). Non-numeric values of the first key are
placed at 0, 1, 2, … in grid order. A metric no cell has (all null) gets no figure.
"""
import argparse
import json
import math
import os
import statistics

import figure_output
from figure_output import InputError

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

MAX_LINES = 8


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            table = json.load(f)
    except (OSError, ValueError) as error:
        raise InputError(f"{path}: {error}") from None
    for key in ("keys", "values", "metrics", "rows"):
        if key not in table:
            raise InputError(f"{path}: not a landloc merge table (no {key!r})")
    return table


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    table = load(args.table)
    keys, rows = table["keys"], table["rows"]
    x_key = keys[0] if keys else "seed"
    others = keys[1:]
    # The first key's values in grid order (from the manifest, canonical text) and how each row's maps to x.
    x_values = [json.dumps(r["values"][x_key] if keys else r["seed"]) for r in rows]
    x_order = list(dict.fromkeys(x_values))
    numeric_x = all(is_number(json.loads(v)) for v in x_order)
    x_pos = {v: (json.loads(v) if numeric_x else i) for i, v in enumerate(x_order)}
    groups = list(dict.fromkeys(tuple(json.dumps(r["values"][k]) for k in others) for r in rows))
    pooled = len(groups) > MAX_LINES
    written = 0
    for metric in table["metrics"]:
        fig, ax = plt.subplots(figsize=(6, 4))
        drawn = False
        for group in ([None] if pooled else groups):
            xs, means, stds = [], [], []
            for xv in x_order:
                ys = [r["metrics"].get(metric) for r, rx in zip(rows, x_values) if rx == xv and
                      (group is None or tuple(json.dumps(r["values"][k]) for k in others) == group)]
                ys = [y for y in ys if is_number(y)]
                if ys:
                    xs.append(x_pos[xv])
                    means.append(statistics.fmean(ys))
                    stds.append(statistics.pstdev(ys) if len(ys) > 1 else 0.0)
            if not xs:
                continue
            label = "all" if group is None or not others else ", ".join(
                f"{k}={json.loads(v)}" for k, v in zip(others, group))
            ax.errorbar(xs, means, yerr=stds, marker="o", capsize=3, label=label)
            drawn = True
        if not drawn:
            plt.close(fig)
            continue
        if not numeric_x:
            ax.set_xticks(range(len(x_order)), [str(json.loads(v)) for v in x_order])
        ax.set_xlabel(x_key)
        ax.set_ylabel(metric)
        ax.set_title(f"{metric} vs {x_key} (mean ± std over seeds)", fontsize=9)
        if others:
            ax.legend(fontsize=7, title=("pooled over " + ", ".join(others)) if pooled else None)
        ax.grid(alpha=0.3)
        figure_output.save_png_atomically(fig, os.path.join(args.out_dir, f"{metric}.png"))
        plt.close(fig)
        written += 1
    print(f"{written} figures -> {args.out_dir}")


if __name__ == "__main__":
    figure_output.run(main)
