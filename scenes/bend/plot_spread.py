#!/usr/bin/env python3
"""The spread fit of calibrate: each distribution's ribbon peaks beside Table 5.

Usage: plot_spread.py CALIBRATE_DIR [CALIBRATE_DIR ...] [--out FILE.png]

Each CALIBRATE_DIR holds summary.json and spread_peaks.csv written by
`calibrate --set calibration.spread_distributions=...`. For every fitted distribution the plot
shows the chosen trial's peak forces (one dot per seeded ribbon, sorted), their mean and range,
and beside them Table 5's measured mean, mean +- sd and minimum and maximum (ten ribbons).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(run):
    sm = os.path.join(run, "summary.json")
    pk = os.path.join(run, "spread_peaks.csv")
    if not (os.path.isfile(sm) and os.path.isfile(pk)):
        sys.exit(f"plot_spread.py: {run}: not a calibrate run with a spread fit "
                 "(needs summary.json and spread_peaks.csv)")
    with open(sm) as f:
        s = json.load(f)
    if "spread" not in s:
        sys.exit(f"plot_spread.py: {run}: summary.json has no spread fit")
    with open(pk) as f:
        rows = list(csv.DictReader(f))
    return s, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", default=None, help="PNG (default: CALIBRATE_DIR/spread.png)")
    a = ap.parse_args()
    columns = []  # (label, peaks, fit, summary)
    t5 = None
    for run in a.runs:
        s, rows = load(run)
        t5 = s["paper_table5"]
        for fit in s["spread"]["fits"]:
            ch = fit.get("chosen")
            if not ch:
                continue
            peaks = sorted(float(r["peak_force_N"]) for r in rows
                           if r["distribution"] == fit["distribution"] and int(r["trial"]) == ch["trial"])
            label = (f"{s['formula']} {fit['distribution']}\nbond CoV {ch['bond_strength_cov']:.3g}"
                     f"\npeak CoV {ch['peak_cov']:.3f}")
            columns.append((label, peaks, ch, s))
    if not columns:
        sys.exit("plot_spread.py: no fitted distribution to plot")
    fig, ax = plt.subplots(figsize=(2.2 * (len(columns) + 1) + 2, 5))
    for i, (label, peaks, ch, s) in enumerate(columns):
        n = len(peaks)
        xs = [i + 0.3 * ((k + 0.5) / n - 0.5) for k in range(n)]
        ax.plot(xs, peaks, "o", ms=5, color=f"C{i}")
        ax.hlines([ch["peak_mean_N"]], i - 0.25, i + 0.25, color=f"C{i}", lw=2)
        ax.vlines([i + 0.22], ch["peak_min_N"], ch["peak_max_N"], color=f"C{i}", lw=1)
        ax.annotate(f"{ch['peak_mean_N']:.2f} N\n{ch['peak_min_N']:.2f}-{ch['peak_max_N']:.2f}",
                    (i + 0.25, ch["peak_mean_N"]), textcoords="offset points", xytext=(4, 0),
                    fontsize=8, color=f"C{i}")
    j = len(columns)
    m, sd = t5["mean_N"], t5["sd_N"]
    ax.bar([j], [2 * sd], bottom=[m - sd], width=0.4, color="0.85", edgecolor="0.5")
    ax.hlines([m], j - 0.25, j + 0.25, color="k", lw=2)
    ax.vlines([j], t5["min_N"], t5["max_N"], color="k", lw=1)
    ax.plot([j, j], [t5["min_N"], t5["max_N"]], "k_", ms=14)
    ax.annotate(f"{m:.2f} ± {sd:.2f} N\n{t5['min_N']:.2f}-{t5['max_N']:.2f}", (j + 0.25, m),
                textcoords="offset points", xytext=(4, 0), fontsize=8)
    band = columns[0][3]["spread"]
    ax.set_xticks(range(j + 1))
    ax.set_xticklabels([c[0] for c in columns] + [f"Table 5\n(10 ribbons, CoV {sd / m:.3f})"],
                       fontsize=8)
    ax.set_xlim(-0.6, j + 0.9)
    ax.set_ylim(bottom=0)
    ax.set_ylabel("breakage (peak) force (N)")
    ax.set_title(f"Ribbon-to-ribbon scatter: {band['ribbons']} seeded ribbons per distribution; "
                 f"CoV band {band['band_low']:.3f}-{band['band_high']:.3f}", fontsize=10)
    ax.grid(alpha=0.3, axis="y")
    out = a.out or os.path.join(a.runs[0], "spread.png")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot_spread.py: wrote {out}")


if __name__ == "__main__":
    main()
