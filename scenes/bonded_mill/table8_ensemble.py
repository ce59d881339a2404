#!/usr/bin/env python3
"""Table 8 over an ensemble: a bonded_mill campaign's table beside the paper's.

Usage: table8_ensemble.py CAMPAIGN_DIR [--png FILE] [--kind all|impacts|sweeps] [--bars FILE]

Reads CAMPAIGN_DIR/campaign_table.csv (campaign --scene bonded_mill --seeds 1-N ...), where
every summary field is the mean over the finished runs of a case with the half width of its
95 % interval between runs (FIELD.ci95). Prints, per case, Table 8's columns (mean max
stress, mean average stress, t_shear, strain) for every save interval the scene reports
(every step, 1, 5 and 10 ms) and kind, as mean +- half width, with the paper's row; with
--png, a figure of the same (one panel per column, log scale, the paper as a black bar).
With --bars, Figs 12-14 as the ensemble's band: per case, from every finished run's
bar_series.csv (one row per bar and 1 ms), the largest force, contact area (c d_p^2) and
stress over the bars in each interval, as the median over runs and the band between their
10th and 90th percentiles, against the time since the first release.
"""
import argparse
import csv
import glob
import json
import math
import os
import sys

INTERVALS = [("every_step", "every step"), ("every_1ms", "1 ms"), ("every_5ms", "5 ms"),
             ("every_10ms", "10 ms")]
COLUMNS = [("max_stress_kPa", "max stress (kPa)"), ("average_stress_kPa", "average stress (kPa)"),
           ("t_shear_s", "t_shear (s)"), ("strain", "strain (-)")]


def number(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else math.nan


def cell(row, key):
    m, h = number(row, key), number(row, key + ".ci95")
    if math.isnan(m):
        return "–"
    return "%.4g ± %.2g" % (m, h) if not math.isnan(h) else "%.4g" % m


def bar_series(run):
    """{time: (largest force N, its contact area m^2, largest stress Pa)} over the bars."""
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    if summary.get("status") != "finished":
        return None
    d = 2 * summary["sphere_radius_m"]
    out = {}
    with open(os.path.join(run, "bar_series.csv"), newline="") as f:
        for row in csv.DictReader(f):
            t = round(float(row["time_s"]), 6)
            force, area, stress = out.get(t, (0.0, 0.0, 0.0))
            if float(row["max_force_N"]) > force:
                force, area = float(row["max_force_N"]), int(row["contacts_at_max"]) * d * d
            out[t] = (force, area, max(stress, float(row["stress_at_max_Pa"])))
    return out


def percentile(xs, q):
    xs = sorted(xs)
    k = (len(xs) - 1) * q
    lo, hi = math.floor(k), math.ceil(k)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def plot_bars(campaign, rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cases = [r["case"] for r in rows]
    panels = [("largest bar force (N)", 0, 1.0), ("its contact area (mm^2)", 1, 1e6),
              ("largest bar stress (kPa)", 2, 1e-3)]
    fig, axes = plt.subplots(len(panels), len(cases), figsize=(4.5 * len(cases), 9),
                             squeeze=False, sharex="col")
    for c, case in enumerate(cases):
        series = [s for s in (bar_series(r) for r in
                              sorted(glob.glob(os.path.join(campaign, "runs", case + "__*"))))
                  if s]
        times = sorted(set().union(*[s.keys() for s in series])) if series else []
        for p, (label, k, scale) in enumerate(panels):
            ax = axes[p][c]
            med, low, high, ts = [], [], [], []
            for t in times:
                xs = [s[t][k] * scale for s in series if t in s]
                if len(xs) < 2:
                    continue
                ts.append(t)
                med.append(percentile(xs, 0.5))
                low.append(percentile(xs, 0.1))
                high.append(percentile(xs, 0.9))
            if ts:
                ax.fill_between(ts, low, high, alpha=0.35, step="mid",
                                label="10-90 %% of %d runs" % len(series))
                ax.plot(ts, med, lw=0.8, label="median")
            if k == 2:
                row = rows[c]
                paper = number(row, "paper.max_stress_kPa")
                if not math.isnan(paper):
                    ax.axhline(paper, color="k", lw=1.5, label="paper Table 8 max")
                ax.set_xlabel("time since the first release (s)")
            # Linear near zero, logarithmic above: a nip event (80 N, 25.8 MPa) and the
            # sweeps' few newtons on one axis.
            if k != 1:
                ax.set_yscale("symlog", linthresh=1 if k == 0 else 10)
                ax.set_ylim(bottom=0)
            ax.set_ylabel(label)
            if p == 0:
                ax.set_title(case.replace("bonded_", ""))
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7, loc="upper right")
    fig.suptitle("Figs 12-14 over the ensemble: per 1 ms, the largest over the bars")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print("table8_ensemble: wrote %s" % png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaign")
    ap.add_argument("--png")
    ap.add_argument("--kind", default="all", choices=["all", "impacts", "sweeps"])
    ap.add_argument("--bars", help="Figs 12-14 as the ensemble's band, from the runs' bar_series.csv")
    a = ap.parse_args()
    with open(a.campaign + "/campaign_table.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("table8_ensemble: no case in %s/campaign_table.csv" % a.campaign)
    for row in rows:
        title = row["case"] + (" (%s)" % row["variant"] if row["variant"] else "")
        print("\n**%s**: %s of %s runs finished; mean ± 95 %% interval between runs\n"
              % (title, row["runs_finished"], row["runs_planned"]))
        print("| events read | kind | events | " + " | ".join(c[1] for c in COLUMNS) + " |")
        print("|---|---|---|" + "---|" * len(COLUMNS))
        for key, name in INTERVALS:
            for kind in ("all", "impacts", "sweeps"):
                base = "sampled.%s.%s." % (key, kind)
                if base + "events" not in row:
                    continue
                print("| %s | %s | %s | " % (name, kind, cell(row, base + "events")) +
                      " | ".join(cell(row, base + c[0]) for c in COLUMNS) + " |")
        if "paper.max_stress_kPa" in row:
            print("| paper Table 8 | | | " + " | ".join(
                "%.4g" % number(row, "paper." + c[0]) for c in COLUMNS) + " |")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, len(COLUMNS), figsize=(4.2 * len(COLUMNS), 4.2))
        for ax, (col, label) in zip(axes, COLUMNS):
            for j, (key, name) in enumerate(INTERVALS):
                xs, ys, es = [], [], []
                for i, row in enumerate(rows):
                    m = number(row, "sampled.%s.%s.%s" % (key, a.kind, col))
                    h = number(row, "sampled.%s.%s.%s.ci95" % (key, a.kind, col))
                    if math.isnan(m):
                        continue
                    xs.append(i + 0.15 * (j - 1.5))
                    ys.append(m)
                    # A log axis cannot show m - h <= 0: the lower bar stops at m / 10.
                    es.append((min(h, 0.9 * m) if not math.isnan(h) else 0,
                               h if not math.isnan(h) else 0))
                if xs:
                    ax.errorbar(xs, ys, yerr=list(zip(*es)), fmt="o", capsize=3, label=name)
            for i, row in enumerate(rows):
                p = number(row, "paper." + col)
                if not math.isnan(p):
                    ax.hlines(p, i - 0.35, i + 0.35, colors="k", lw=2,
                              label="paper Table 8" if i == 0 else None)
            ax.set_yscale("log")
            ax.set_xticks(range(len(rows)))
            ax.set_xticklabels([r["case"].replace("bonded_", "") for r in rows], rotation=30,
                               fontsize=8)
            ax.set_title(label)
            ax.grid(True, which="both", alpha=0.3)
        handles, labels = axes[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9)
        fig.suptitle("Table 8 over the ensemble (%s events, mean ± 95 %% interval between runs)"
                     % a.kind)
        fig.tight_layout(rect=(0, 0.07, 1, 1))
        fig.savefig(a.png, dpi=110)
        print("\ntable8_ensemble: wrote %s" % a.png)


    if a.bars:
        plot_bars(a.campaign, rows, a.bars)


if __name__ == "__main__":
    main()
