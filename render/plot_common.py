"""What the scenes' plot scripts share: reading a run's CSVs, reading a number that may be
null, a note in place of an empty panel, and the folder of the paper's data.

A plot script imports it after putting this folder on its path:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                    "render"))
"""
import argparse
import csv
import json
import math
import os
import sys

# The paper's tables (data/paper/), which the plots draw beside a run: never typed in.
PAPER_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "paper")


def read_csv(path):
    """Rows of a CSV whose comment lines start with '#'; [] if the file is missing."""
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def number(value):
    """A finite float, or None (a null, an empty cell, NaN or text)."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def note(ax, text):
    """`text` in the middle of an axes that has nothing to draw (no fragments, no events)."""
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=10,
            color="0.3", wrap=True)


SUMMARY_FILE = "summary.json"


def open_run(doc, script, scene, default_plot, data_file):
    """The command line of a plot script (RUN [--out PNG]) and the run's summary.

    Returns (args, summary). A folder without `data_file` and summary.json is not such a run:
    the script says so on stderr and exits with 2."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--out", default=None, help=f"PNG (default: RUN_DIR/{default_plot})")
    a = ap.parse_args()
    summary_path = os.path.join(a.run, SUMMARY_FILE)
    if not (os.path.isfile(summary_path) and os.path.isfile(os.path.join(a.run, data_file))):
        print(f"{script}: {a.run}: not a {scene} run folder "
              f"(needs {data_file} and {SUMMARY_FILE})", file=sys.stderr)
        sys.exit(2)
    with open(summary_path) as f:
        return a, json.load(f)


def save(fig, args, default_plot, script):
    """Writes the figure to --out, or to RUN/default_plot, and says where."""
    out = args.out or os.path.join(args.run, default_plot)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"{script}: wrote {out}")
