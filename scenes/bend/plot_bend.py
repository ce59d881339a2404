#!/usr/bin/env python3
"""Fig. 11 from bend_test runs: force against blade displacement, with the paper's values.

Usage: plot_bend.py RUN_DIR [RUN_DIR ...] [--out FILE.png]

Each RUN_DIR holds force_displacement.csv and summary.json written by bend_test. The plot marks
each run's peak (the breakage force), the paper's simulated breakage force for its calibrated
bonds (Tables 6/7) and the measured mean +- sd of Table 5, for each formula plotted. A ribbon
narrower than the paper's (a strip of a few bond rows, as calibrate uses) is labelled with its
width and its reference lines are not drawn, since they are for the full width.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TABLE5 = {"A": (2.85, 0.69), "B": (1.13, 0.25)}  # N, mean and sd (paper Table 5)
FULL_WIDTH = {"A": 20e-3, "B": 26e-3}  # m (paper 2.2)


def load(run):
    fd = os.path.join(run, "force_displacement.csv")
    sm = os.path.join(run, "summary.json")
    if not (os.path.isfile(fd) and os.path.isfile(sm)):
        sys.exit(f"plot_bend.py: {run}: not a bend_test run folder "
                 "(needs force_displacement.csv and summary.json)")
    with open(fd) as f:
        rows = list(csv.DictReader(f))
    d = [1e3 * float(r["displacement_m"]) for r in rows]
    force = [float(r["force_N"]) for r in rows]
    with open(sm) as f:
        summary = json.load(f)
    width = None
    cfg = os.path.join(run, "config.yaml")
    if os.path.isfile(cfg):
        with open(cfg) as f:
            in_ribbon = False
            for line in f:
                if not line.startswith(" "):
                    in_ribbon = line.startswith("ribbon:")
                elif in_ribbon and line.strip().startswith("width:"):
                    width = float(line.split(":")[1].split("#")[0])
    return d, force, summary, width


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", default=None, help="PNG (default: RUN_DIR/fig11_force_displacement.png)")
    a = ap.parse_args()
    fig, ax = plt.subplots(figsize=(8, 5))
    drawn = set()
    for run in a.runs:
        d, force, s, width = load(run)
        formula = s.get("formula", "?")
        full = width is None or abs(width - FULL_WIDTH.get(formula, width)) < 1e-9
        label = f"{formula}: {os.path.basename(os.path.normpath(run))}"
        if not full:
            label += f" ({1e3 * width:.1f} mm strip)"
        line, = ax.plot([x for x in d], force, lw=1.2, label=label)
        # A run in which no bond broke has no breakage force: its peak is null, nothing to mark.
        if s.get("peak_force_N") is not None:
            ax.plot([1e3 * s["displacement_at_peak_m"]], [s["peak_force_N"]], "o", color=line.get_color())
            ax.annotate(f"{s['peak_force_N']:.2f} N", (1e3 * s["displacement_at_peak_m"], s["peak_force_N"]),
                        textcoords="offset points", xytext=(6, 4), fontsize=8, color=line.get_color())
        if full and formula in TABLE5 and formula not in drawn:
            drawn.add(formula)
            mean, sd = TABLE5[formula]
            ax.axhspan(mean - sd, mean + sd, color=line.get_color(), alpha=0.08)
            ax.axhline(mean, ls=":", color=line.get_color(), lw=1,
                       label=f"{formula}: Table 5 measured mean {mean} ± {sd} N")
            ref = s.get("reference", {}).get("paper_simulated_peak_N")
            if ref:
                ax.axhline(ref, ls="--", color=line.get_color(), lw=1,
                           label=f"{formula}: paper's simulated peak {ref} N")
    ax.set_xlabel("blade displacement since touching (mm)")
    ax.set_ylabel("blade force (N)")
    ax.set_title("Fig. 11: three-point bend test, force against displacement")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    out = a.out or os.path.join(a.runs[0], "fig11_force_displacement.png")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot_bend.py: wrote {out}")


if __name__ == "__main__":
    main()
