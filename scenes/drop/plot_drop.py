#!/usr/bin/env python3
"""Fragment sizes from a drop_test run: cumulative mass fraction against size, and each
ribbon's shearable fraction, beside the paper's shearable fraction for the formula.

Usage: plot_drop.py RUN_DIR [--out FILE.png]

RUN_DIR holds fragments.csv, ribbons.csv and summary.json written by drop_test. The left panel
is the mass fraction of all fragments of the run at or below a size, by longest dimension (what
decides whether a fragment fits the shear cell's 20 mm annulus, src/pipeline/shearable.hpp)
and by sieve size (smallest square aperture it passes), with the 20 mm limit and the 3.35 mm
outlet sieve marked. The right panel is each ribbon's shearable mass fraction, with the mean
over the ribbons and its 95 % interval when the summary has one (two ribbons or more). Both
draw the paper's shearable fraction for the run's formula (data/paper/shearable_fraction.csv).
A run with no fragment or no ribbon finished still gets its figure, saying so.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "render"))
from plot_common import PAPER_DIR, note, number, open_run, read_csv, save  # noqa: E402

# The files drop_test writes (scenes/drop/drop_spec.hpp: kDropFragmentsFile, kDropRibbonsFile).
FRAGMENTS_FILE = "fragments.csv"
RIBBONS_FILE = "ribbons.csv"
DEFAULT_PLOT = "fragment_sizes.png"  # kDropPlotFile, what drop_test asks for
# m: a fragment is shearable if its longest dimension is at most the shear cell's annulus
# width (kShearCellAnnulusWidth, src/pipeline/shearable.hpp); the outlet sieve
# (kOutletSieve, src/pipeline/shear_sequence.hpp).
SHEARABLE_LIMIT_M = 0.020
OUTLET_SIEVE_M = 3.35e-3


def paper_shearable(formula):
    """The paper's shearable mass fraction (-) for `formula`, or None if it gives none."""
    for row in read_csv(os.path.join(PAPER_DIR, "shearable_fraction.csv")):
        if row.get("formula") == formula:
            pct = number(row.get("shearable_pct"))
            return None if pct is None else pct / 100
    return None


def cumulative(fragments, key):
    """(sizes mm, cumulative mass %) of the fragments sorted by `key`, as a step curve."""
    pairs = sorted((f[key], f["mass"]) for f in fragments)
    total = sum(m for _, m in pairs)
    xs, ys, acc = [], [], 0.0
    for size, mass in pairs:
        xs.append(1e3 * size)
        ys.append(100 * acc / total)
        acc += mass
        xs.append(1e3 * size)
        ys.append(100 * acc / total)
    return xs, ys


def main():
    a, s = open_run(__doc__, "plot_drop.py", "drop_test", DEFAULT_PLOT, FRAGMENTS_FILE)
    fragments = []
    for row in read_csv(os.path.join(a.run, FRAGMENTS_FILE)):
        mass, sieve, longest = (number(row.get(k))
                                for k in ("mass_kg", "sieve_size_m", "longest_m"))
        if mass is not None and mass > 0 and sieve is not None and longest is not None:
            fragments.append({"mass": mass, "sieve": sieve, "longest": longest})
    ribbons = []
    for row in read_csv(os.path.join(a.run, RIBBONS_FILE)):
        ribbon, fraction = number(row.get("ribbon")), number(row.get("shearable_mass_fraction"))
        if ribbon is not None and fraction is not None:
            ribbons.append((int(ribbon), fraction))
    formula = s.get("formula") or "?"
    paper = paper_shearable(formula)
    paper_label = (f"paper: {100 * paper:.0f} % shearable (formula {formula})"
                   if paper is not None else None)

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [3, 2]})
    # Fragment size distribution.
    if fragments:
        for key, label, style in (("longest", "by longest dimension", "-"),
                                  ("sieve", "by sieve size", "--")):
            xs, ys = cumulative(fragments, key)
            ax.plot(xs, ys, style, lw=1.5, label=label)
        ax.set_xscale("log")
        ax.set_xticks([1, 2, 3.35, 5, 10, 20, 50, 100])
        ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        lo = min(min(f["sieve"], f["longest"]) for f in fragments)
        hi = max(f["longest"] for f in fragments)
        ax.set_xlim(1e3 * min(lo, OUTLET_SIEVE_M) / 1.3, 1e3 * max(hi, SHEARABLE_LIMIT_M) * 1.3)
        ax.axvline(1e3 * SHEARABLE_LIMIT_M, color="C3", lw=1,
                   label=f"shearable limit: longest {1e3 * SHEARABLE_LIMIT_M:.0f} mm")
        ax.axvline(1e3 * OUTLET_SIEVE_M, color="0.5", lw=1, ls=":",
                   label=f"{1e3 * OUTLET_SIEVE_M:.2f} mm sieve")
        if paper is not None:
            ax.axhline(100 * paper, color="C2", lw=1, ls="-.", label=paper_label)
        ax.legend(fontsize=8, loc="upper left")
    else:
        note(ax, f"no fragments in {FRAGMENTS_FILE}\n(no ribbon finished its drop)")
    ax.set_xlabel("fragment size (mm)")
    ax.set_ylabel("cumulative mass fraction (%)")
    ax.set_ylim(0, 102)
    ax.grid(alpha=0.3, which="both")
    ax.set_title(f"{len(fragments)} fragments of {len(ribbons)} ribbons")

    # Per-ribbon shearable fraction.
    if ribbons:
        bx.bar([k for k, _ in ribbons], [100 * x for _, x in ribbons], color="C0", alpha=0.7,
               label="ribbon")
        per = (s.get("stats") or {}).get("shearable_per_ribbon") or {}
        mean, half = number(per.get("mean")), number(per.get("ci95_half_width"))
        if mean is not None:
            label = f"mean {100 * mean:.1f} %"
            if half is not None:
                bx.axhspan(100 * (mean - half), 100 * (mean + half), color="C1", alpha=0.15)
                label += f" ± {100 * half:.1f} (95 %, n {per.get('n')})"
            bx.axhline(100 * mean, color="C1", lw=1.5, label=label)
        if paper is not None:
            bx.axhline(100 * paper, color="C2", lw=1, ls="-.", label=paper_label)
        bx.set_xticks([k for k, _ in ribbons] if len(ribbons) <= 20 else [])
        bx.legend(fontsize=8, loc="upper right")
    else:
        note(bx, f"no ribbon in {RIBBONS_FILE}")
    bx.set_xlabel("ribbon")
    bx.set_ylabel("shearable mass fraction (%)")
    bx.set_ylim(0, 105)
    bx.grid(alpha=0.3, axis="y")
    bx.set_title(f"shearable (longest ≤ {1e3 * SHEARABLE_LIMIT_M:.0f} mm) per ribbon")

    speed = number(s.get("impact_speed_m_s"))
    angle = number(s.get("impact_angle_deg"))
    fig.suptitle(f"drop test: formula {formula}"
                 + (f" at {speed:.2f} m/s" if speed is not None else "")
                 + (f", {angle:.0f}°" if angle is not None else "")
                 + (f" ({s['status']})" if s.get("status") not in (None, "finished") else ""))
    save(fig, a, DEFAULT_PLOT, "plot_drop.py")


if __name__ == "__main__":
    main()
