#!/usr/bin/python3
"""Plots the radial power and anisotropy written by `stipple lut report --spectrum-csv`.

Usage: /usr/bin/python3 docs/plot_spectra.py SPECTRA.csv OUTPUT.png
Each table's curve is the mean over the point counts in the file, on a common
ν grid (docs/quality-metrics.md: ν = |k| / (√N / 2)). Needs python3-matplotlib.
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    rows = defaultdict(lambda: defaultdict(list))
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            curve = rows[r["table"]][int(r["count"])]
            curve.append((float(r["nu"]), float(r["power"]), float(r["anisotropy_db"])))
    return rows


def mean_curve(curves, grid):
    power = [np.interp(grid, [c[0] for c in cs], [c[1] for c in cs]) for cs in curves.values()]
    aniso = [np.interp(grid, [c[0] for c in cs], [c[2] for c in cs]) for cs in curves.values()]
    return np.mean(power, axis=0), np.mean(aniso, axis=0)


def main(csv_path, png_path):
    rows = read(csv_path)
    grid = np.linspace(0.05, 2.9, 300)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
    for table, curves in rows.items():
        power, aniso = mean_curve(curves, grid)
        counts = ", ".join(str(c) for c in sorted(curves))
        top.plot(grid, power, label=f"{table} (N = {counts})")
        bottom.plot(grid, aniso, label=table)
    top.axhline(1, color="grey", lw=0.5)
    top.set_ylabel("radial power")
    top.set_ylim(0, 4)
    top.legend(fontsize=7)
    top.set_title("Constant importance, 800 x 800: mean over 9 crops and the point counts")
    bottom.axhline(0, color="grey", lw=0.5)
    bottom.set_ylabel("anisotropy (dB)")
    bottom.set_xlabel("frequency ν = |k| / (√N / 2)")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
