#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Top view of one drone's flight in the style of the paper's Fig. 6A: onboard estimate (green),
real position (red), commanded setpoint (blue), equal axes.

usage: plot_trajectory.py TRAJECTORY_CSV OUT_PNG [--title TEXT]

The CSV has the header t,truth_x,truth_y,truth_z,est_x,est_y,est_z,sp_x,sp_y,sp_z (s, m) and one
row per sample. Empty or NaN cells (e.g. an estimate before the filter starts) are left out of
the lines; any other non-number is an error.
"""
import argparse
import csv
import math

import figure_output
from figure_output import InputError

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np

COLUMNS = ["t", "truth_x", "truth_y", "truth_z", "est_x", "est_y", "est_z", "sp_x", "sp_y", "sp_z"]


def parse_cell(text, line, column):
    if text.strip() == "":
        return math.nan
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"line {line}, column {column}: {text!r} is not a number") from None
    if math.isinf(value):
        raise InputError(f"line {line}, column {column}: infinite value")
    return value


def load(path):
    """{column: numpy array} from the CSV, checked."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise InputError(f"{path} is empty")
            header = [name.strip() for name in header]
            if header != COLUMNS:
                raise InputError(f"{path}: header must be {','.join(COLUMNS)}")
            rows = []
            for line, cells in enumerate(reader, start=2):
                if not cells:
                    continue
                if len(cells) != len(COLUMNS):
                    raise InputError(f"line {line} has {len(cells)} cells, expected {len(COLUMNS)}")
                rows.append([parse_cell(c, line, COLUMNS[i]) for i, c in enumerate(cells)])
    except OSError as error:
        raise InputError(f"cannot read {path}: {error.strerror}") from None
    if not rows:
        raise InputError(f"{path} has no samples")
    data = np.array(rows, dtype=float)
    return {name: data[:, i] for i, name in enumerate(COLUMNS)}


def plot(data, out_path, title):
    fig, ax = plt.subplots(figsize=(5.0, 5.0))
    ax.plot(data["sp_x"], data["sp_y"], color="blue", linewidth=1.2, label="commanded")
    ax.plot(data["truth_x"], data["truth_y"], color="red", linewidth=1.0, label="real")
    ax.plot(data["est_x"], data["est_y"], color="green", linewidth=1.0, label="estimated")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, linewidth=0.3)
    ax.set_title(title)
    ax.legend(fontsize="small", loc="upper right")
    figure_output.save_png_atomically(fig, out_path)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trajectory_csv")
    parser.add_argument("out_png")
    parser.add_argument("--title", default="Mission-drone trajectory (top view)")
    args = parser.parse_args()
    plot(load(args.trajectory_csv), args.out_png, args.title)


if __name__ == "__main__":
    figure_output.run(main)
