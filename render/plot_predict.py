#!/usr/bin/python3
"""Plots of a `predict` run: residence time like the paper's Fig. 19 and product size
distributions like Figs 16-18.

Usage: /usr/bin/python3 render/plot_predict.py OUT_DIR [--paper PAPER_DIR]
Reads OUT_DIR/residence_time.csv and OUT_DIR/psd.csv (whichever exist) and writes
OUT_DIR/residence_time.png and OUT_DIR/psd.png. With --paper, the residence-time curves of
PAPER_DIR (a `predict --from-paper` run) for the same conditions are drawn beside them,
dashed: a simulated prediction (`predict --simulate`) against the paper's. Uses Debian's
python3 (matplotlib, numpy).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def by_condition(rows):
    out = {}
    for r in rows:
        out.setdefault(r["condition"], []).append(r)
    return out


def formula_of(condition):
    return condition.split("_", 1)[0]


def plot_residence(out_dir, paper_dir=None):
    path = os.path.join(out_dir, "residence_time.csv")
    if not os.path.exists(path):
        return None
    curves = by_condition(read_rows(path))
    paper = {}
    if paper_dir:
        paper = by_condition(read_rows(os.path.join(paper_dir, "residence_time.csv")))
    formulas = sorted({formula_of(c) for c in curves})
    fig, axes = plt.subplots(1, len(formulas), figsize=(5.5 * len(formulas), 4.2), squeeze=False)
    for ax, formula in zip(axes[0], formulas):
        for cond, rows in curves.items():
            if formula_of(cond) != formula:
                continue
            # Start each curve at t = 0 with nothing exited, as a cumulative curve does.
            t = [0.0] + [float(r["t_res_s"]) for r in rows]
            x = [0.0] + [100 * float(r["fraction_exited"]) for r in rows]
            line, = ax.plot(t, x, marker="o", label=cond + (" simulated" if paper_dir else ""))
            if cond in paper:
                pt = [0.0] + [float(r["t_res_s"]) for r in paper[cond]]
                px = [0.0] + [100 * float(r["fraction_exited"]) for r in paper[cond]]
                ax.plot(pt, px, marker="s", ls="--", color=line.get_color(), alpha=0.6,
                        label=cond + " paper (Tables 8, 9)")
        title = f"formula {formula}: mill residence time"
        if formula == "A":
            title += " (paper Fig. 19)"
        elif formula == "B":
            title += " (not in the paper; A's t_shear)"
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("residence time t_res (s)")
        ax.set_ylabel("impact product exited, x_mill (%)")
        ax.set_ylim(0, 100)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    fig.text(0.01, 0.01, "Eqs 5-7; the curves level at m_shear/m_impact: fragments longer than "
             "the 20 mm cell annulus were set aside", fontsize=7)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    png = os.path.join(out_dir, "residence_time.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png


def plot_psd(out_dir):
    path = os.path.join(out_dir, "psd.csv")
    if not os.path.exists(path):
        return None
    curves = by_condition(read_rows(path))
    fig, ax = plt.subplots(figsize=(6.5, 4.4))
    for cond, rows in curves.items():
        pts = [(1e6 * float(r["midpoint_m"]), 100 * float(r["mass_fraction"]))
               for r in rows if r["midpoint_m"]]
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="s", label=cond)
        above = [100 * float(r["mass_fraction"]) for r in rows if not r["midpoint_m"]]
        if above and above[0] > 0:
            ax.annotate(f"{cond}: {above[0]:.1f} % > 3.35 mm", xy=(0.02, 0.95 - 0.05 * len(ax.texts)),
                        xycoords="axes fraction", fontsize=7)
    if all(r.get("origin") == "fragments" for rows in curves.values() for r in rows):
        ax.annotate("counted fragments only, no fines model: a class finer than the smallest\n"
                    "fragment (one DEM sphere) holds no mass by construction",
                    xy=(0.02, 0.80), xycoords="axes fraction", fontsize=7)
    ax.set_xscale("log")
    ax.set_xlabel("sieve mid-point (um)")
    ax.set_ylabel("mass fraction (%)")
    ax.set_ylim(bottom=0)
    ax.set_title("product size distribution (as paper Figs 16-18)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(out_dir, "psd.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png


def main():
    args = sys.argv[1:]
    paper_dir = None
    if len(args) == 3 and args[1] == "--paper":
        paper_dir = args[2]
        if not os.path.exists(os.path.join(paper_dir, "residence_time.csv")):
            sys.exit(f"plot_predict.py: --paper {paper_dir}: no residence_time.csv there")
    elif len(args) != 1:
        sys.exit("usage: plot_predict.py OUT_DIR [--paper PAPER_DIR]")
    out_dir = args[0]
    made = [p for p in (plot_residence(out_dir, paper_dir), plot_psd(out_dir)) if p]
    if not made:
        sys.exit(f"plot_predict.py: no residence_time.csv or psd.csv in {out_dir}")
    for p in made:
        print(p)


if __name__ == "__main__":
    main()
