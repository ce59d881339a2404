#!/usr/bin/env python3
"""Figs 9 and 10 of the paper from clumped-mill runs: where ribbons first hit (top bar or
bottom) and how fast, one group of bars per case, with the paper's reference values.

Each argument is a run folder written by `clumped_mill --out DIR` (config.yaml, summary.json,
impacts.csv). Runs of the same case (formula, ribbon length, rotor speed) are pooled, e.g.
several seeds. Run with Debian's python3 (it has matplotlib):

    /usr/bin/python3 scenes/clumped_mill/plot_clumped_mill.py out/A50_50 out/B100_65 --out-dir plots

Writes fig09_impact_split.png, fig10_impact_speeds.png and fig09_10_cases.csv (the numbers
plotted) into --out-dir (default: <first run>/plots).
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

# The paper's values (section 3.1): averages over its eight cases; it gives no per-case numbers
# in the text.
PAPER_TOP_FRACTION = 0.30
PAPER_TOP_SPEED = 2.54  # m/s
PAPER_BOTTOM_SPEED = 4.0  # m/s, "approximately 4 m/s" in all cases

TOP_COLOUR = "tab:orange"
BOTTOM_COLOUR = "tab:blue"


def fail(msg):
    print(f"plot_clumped_mill.py: error: {msg}", file=sys.stderr)
    sys.exit(2)


def read_run(folder):
    paths = {k: os.path.join(folder, k) for k in ("config.yaml", "summary.json", "impacts.csv")}
    for k, p in paths.items():
        if not os.path.isfile(p):
            fail(f"{folder}: no {k} (is this a clumped_mill output folder?)")
    with open(paths["config.yaml"]) as f:
        cfg = yaml.safe_load(f)
    with open(paths["summary.json"]) as f:
        summary = json.load(f)
    if summary.get("scene") != "clumped_mill":
        fail(f"{paths['summary.json']}: scene is {summary.get('scene')!r}, not 'clumped_mill'")
    try:
        ribbon, mill = cfg["ribbon"], cfg["mill"]
        formula = str(ribbon["formula"])
        if "length" in ribbon:  # the grid's length: whole spheres of 2 sphere_radius
            d = 2 * float(ribbon["sphere_radius"])
            length_mm = round(float(ribbon["length"]) / d) * d * 1e3
        else:  # outputs written before the ribbon took length and sphere_radius
            length_mm = ribbon["spheres_long"] * ribbon["sphere_diameter"] * 1e3
        rpm = float(mill["speed_rpm"])
    except (KeyError, TypeError) as e:
        fail(f"{paths['config.yaml']}: missing key {e}")
    top, bottom = [], []
    with open(paths["impacts.csv"], newline="") as f:
        for row in csv.DictReader(f):
            if row["hit"] != "1":
                continue
            (top if row["zone"] == "top" else bottom).append(float(row["speed_m_s"]))
    return {
        "key": (formula, int(length_mm), rpm),  # 50.4 -> 50 mm, 100.8 -> 100 mm as in the paper
        "top": top,
        "bottom": bottom,
        "released": int(summary.get("n_released", 0)),
        "status": summary.get("status", "?"),
    }


def mean_sd(x):
    if not x:
        return math.nan, math.nan
    m = sum(x) / len(x)
    sd = math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1)) if len(x) > 1 else 0.0
    return m, sd


def pool(runs):
    cases = {}
    for r in runs:
        c = cases.setdefault(r["key"], {"top": [], "bottom": [], "released": 0, "runs": 0,
                                        "unfinished": 0})
        c["top"] += r["top"]
        c["bottom"] += r["bottom"]
        c["released"] += r["released"]
        c["runs"] += 1
        c["unfinished"] += r["status"] != "finished"
    rows = []
    for key in sorted(cases):
        c = cases[key]
        n = len(c["top"]) + len(c["bottom"])
        p = len(c["top"]) / n if n else math.nan
        se = math.sqrt(p * (1 - p) / n) if n else math.nan  # binomial standard error
        mt, st = mean_sd(c["top"])
        mb, sb = mean_sd(c["bottom"])
        formula, length, rpm = key
        rows.append({
            "case": f"{formula} {length} mm {rpm:g} rpm", "formula": formula,
            "length_mm": length, "speed_rpm": rpm, "runs": c["runs"],
            "unfinished_runs": c["unfinished"], "released": c["released"], "hit": n,
            "top": len(c["top"]), "bottom": len(c["bottom"]), "top_fraction": p,
            "top_fraction_se": se, "mean_top_speed_m_s": mt, "sd_top_speed_m_s": st,
            "mean_bottom_speed_m_s": mb, "sd_bottom_speed_m_s": sb,
        })
    return rows


def tick_labels(rows):
    out = []
    for r in rows:
        s = f"{r['formula']}, {r['length_mm']} mm\n{r['speed_rpm']:g} rpm\nn = {r['hit']}"
        if r["unfinished_runs"]:
            s += "\n(unfinished)"
        out.append(s)
    return out


def finish_axes(ax, rows):
    ax.set_xticks(range(len(rows)), tick_labels(rows))
    half = 1.0 if len(rows) == 1 else 0.6  # a lone case should not fill the whole width
    ax.set_xlim(-half, len(rows) - 1 + half)
    ax.grid(axis="y", color="0.9")
    ax.set_axisbelow(True)


def legend_below(fig, ax):
    # Below the axes, so it never hides a bar whatever the values.
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=2, fontsize=7.5,
               frameon=False)
    fig.tight_layout(rect=(0, 0.1, 1, 1))


def plot_split(rows, path):
    fig, ax = plt.subplots(figsize=(max(6.0, 1.0 * len(rows) + 2.0), 4.6), dpi=100)
    x = range(len(rows))
    w = 0.38
    top = [100 * r["top_fraction"] for r in rows]
    bottom = [100 * (1 - r["top_fraction"]) for r in rows]
    err = [100 * r["top_fraction_se"] for r in rows]
    ax.bar([i - w / 2 for i in x], top, w, yerr=err, capsize=3, color=TOP_COLOUR,
           label="top (first hit on a bar above the axis)")
    ax.bar([i + w / 2 for i in x], bottom, w, yerr=err, capsize=3, color=BOTTOM_COLOUR,
           label="bottom (bypassed the top bar)")
    ax.axhline(100 * PAPER_TOP_FRACTION, color=TOP_COLOUR, ls="--", lw=1.2,
               label="paper, top: 30 % (average of 8 cases)")
    ax.axhline(100 * (1 - PAPER_TOP_FRACTION), color=BOTTOM_COLOUR, ls="--", lw=1.2,
               label="paper, bottom: 70 %")
    finish_axes(ax, rows)
    ax.set_ylim(0, 105)
    ax.set_yticks(range(0, 101, 20))
    ax.set_ylabel("ribbons first hitting there (%)")
    ax.set_title("Fig. 9: first impacts at the top and bottom of the mill\n"
                 "(error bars: binomial standard error)", fontsize=10)
    legend_below(fig, ax)
    fig.savefig(path)
    plt.close(fig)


def plot_speeds(rows, path):
    fig, ax = plt.subplots(figsize=(max(6.0, 1.0 * len(rows) + 2.0), 4.6), dpi=100)
    x = range(len(rows))
    w = 0.38
    ax.bar([i - w / 2 for i in x], [r["mean_top_speed_m_s"] for r in rows], w,
           yerr=[r["sd_top_speed_m_s"] for r in rows], capsize=3, color=TOP_COLOUR, label="top")
    ax.bar([i + w / 2 for i in x], [r["mean_bottom_speed_m_s"] for r in rows], w,
           yerr=[r["sd_bottom_speed_m_s"] for r in rows], capsize=3, color=BOTTOM_COLOUR,
           label="bottom")
    ax.axhline(PAPER_TOP_SPEED, color=TOP_COLOUR, ls="--", lw=1.2,
               label="paper, top: 2.54 m/s (average)")
    ax.axhline(PAPER_BOTTOM_SPEED, color=BOTTOM_COLOUR, ls="--", lw=1.2,
               label="paper, bottom: about 4 m/s")
    for i, r in enumerate(rows):
        for dx, key in ((-w / 2, "top"), (w / 2, "bottom")):
            if r[key] == 0:
                ax.text(i + dx, 0.1, "none", ha="center", va="bottom", fontsize=7, rotation=90)
    finish_axes(ax, rows)
    ax.set_ylim(0, 5.5)
    ax.set_yticks(range(0, 6))
    ax.set_ylabel("mean impact speed (m/s)")
    ax.set_title("Fig. 10: ribbon speed at the first impact\n"
                 "(centre-of-mass speed just before contact; error bars: 1 sd)", fontsize=10)
    legend_below(fig, ax)
    fig.savefig(path)
    plt.close(fig)


def write_table(rows, path):
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="clumped_mill output folders")
    ap.add_argument("--out-dir", help="where to write the PNGs (default: <first run>/plots)")
    args = ap.parse_args()
    rows = pool([read_run(r) for r in args.runs])
    if all(r["hit"] == 0 for r in rows):
        fail("no ribbon hit anything in the given runs: nothing to plot")
    out = args.out_dir or os.path.join(args.runs[0], "plots")
    os.makedirs(out, exist_ok=True)
    plot_split(rows, os.path.join(out, "fig09_impact_split.png"))
    plot_speeds(rows, os.path.join(out, "fig10_impact_speeds.png"))
    write_table(rows, os.path.join(out, "fig09_10_cases.csv"))
    print(f"wrote {out}/fig09_impact_split.png, fig10_impact_speeds.png, fig09_10_cases.csv")


if __name__ == "__main__":
    main()
