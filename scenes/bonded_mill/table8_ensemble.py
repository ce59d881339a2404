#!/usr/bin/env python3
"""Table 8 over an ensemble: a bonded_mill campaign's table beside the paper's.

Usage: table8_ensemble.py CAMPAIGN_DIR [--png FILE] [--kind all|impacts|sweeps]

Reads CAMPAIGN_DIR/campaign_table.csv (campaign --scene bonded_mill --seeds 1-N ...), where
every summary field is the mean over the finished runs of a case with the half width of its
95 % interval between runs (FIELD.ci95). Prints, per case, Table 8's columns (mean max
stress, mean average stress, t_shear, strain) for every save interval the scene reports
(every step, 1, 5 and 10 ms) and kind, as mean +- half width, with the paper's row; with
--png, a figure of the same (one panel per column, log scale, the paper as a black bar).
"""
import argparse
import csv
import math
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaign")
    ap.add_argument("--png")
    ap.add_argument("--kind", default="all", choices=["all", "impacts", "sweeps"])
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


if __name__ == "__main__":
    main()
