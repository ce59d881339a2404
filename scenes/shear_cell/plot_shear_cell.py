#!/usr/bin/env python3
"""Table 9 from a shear_cell run: cumulative mass fraction passing the sieve after each shearing
event, beside the paper's for the condition, and the lid's stress per event against the shear
strain.

Usage: plot_shear_cell.py RUN_DIR [--out FILE.png]

RUN_DIR holds events.csv and summary.json written by shear_cell (and config.yaml, for the sieve
aperture). The left panel is the cumulative % of the sheared mass passed after each event (0
before the first), with Table 9's values for the run's load.condition
(data/paper/table9_passing.csv). The right panel is the lid's history as events.csv holds it,
one value per event: the mean measured normal stress over the event's rotation against the
cumulative shear strain at its end, with the target stress and the tolerance within which an
event counts as sheared at the mill's load (an event outside it is drawn hollow), and the lid's
rise over each rotation. A run with no finished event still gets its figure, saying so.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "render"))
from plot_common import PAPER_DIR, note, number, open_run, read_csv, save  # noqa: E402

# The files shear_cell writes (scenes/shear_cell/shear_cell_spec.hpp: kCellEventsFile).
EVENTS_FILE = "events.csv"
CONFIG_FILE = "config.yaml"
DEFAULT_PLOT = "table9_passing.png"  # kCellPlotFile, what shear_cell asks for


def config_value(run, section, key):
    """`section.key` of the run's config.yaml as a number, or None (no file, no key)."""
    path = os.path.join(run, CONFIG_FILE)
    if not os.path.isfile(path):
        return None
    inside = False
    with open(path) as f:
        for line in f:
            if not line.startswith(" "):
                inside = line.startswith(section + ":")
            elif inside and line.strip().startswith(key + ":"):
                return number(line.split(":", 1)[1].split("#")[0])
    return None


def table9(condition):
    """[(event, cumulative %)] of Table 9 for `condition`; [] if the paper has no such row."""
    rows = read_csv(os.path.join(PAPER_DIR, "table9_passing.csv"))
    out = [(int(r["event"]), number(r["cumulative_passing_pct"]))
           for r in rows if r.get("condition") == condition]
    return sorted((e, p) for e, p in out if p is not None)


def main():
    a, s = open_run(__doc__, "plot_shear_cell.py", "shear_cell", DEFAULT_PLOT, EVENTS_FILE)
    events = []
    for row in read_csv(os.path.join(a.run, EVENTS_FILE)):
        e = number(row.get("event"))
        if e is None:
            continue
        events.append({
            "event": int(e),
            "cumulative": number(row.get("cumulative_pct")),
            "stress": number(row.get("normal_stress_Pa")),
            "target": number(row.get("target_stress_Pa")),
            "rise": number(row.get("lid_rise_m")),
            "off": row.get("stress_off_target") == "1",
        })
    events.sort(key=lambda e: e["event"])
    condition = s.get("condition") or "?"
    aperture = config_value(a.run, "sieve", "aperture")
    sieve = f"{1e3 * aperture:.2f} mm" if aperture is not None else "the sieve"

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    # Cumulative passing against the event, from 0 before the first.
    paper = table9(condition)
    if paper:
        ax.plot([0] + [e for e, _ in paper], [0] + [p for _, p in paper], "s--", color="C2",
                lw=1, mfc="none", label=f"paper Table 9 ({condition})")
    passing = [(e["event"], e["cumulative"]) for e in events if e["cumulative"] is not None]
    if passing:
        ax.plot([0] + [e for e, _ in passing], [0] + [p for _, p in passing], "o-", color="C0",
                lw=1.5, label="simulated")
        for e in events:
            if e["off"] and e["cumulative"] is not None:
                ax.plot([e["event"]], [e["cumulative"]], "o", color="C3", mfc="none", ms=11)
        if any(e["off"] for e in events):
            ax.plot([], [], "o", color="C3", mfc="none", ms=11, label="lid stress off target")
    else:
        note(ax, f"no shearing event finished ({EVENTS_FILE} has no rows)")
    if not paper:
        ax.text(0.02, 0.97, f"Table 9 has no condition '{condition}'", transform=ax.transAxes,
                va="top", fontsize=8, color="0.3")
    ax.set_xlabel("shearing event")
    ax.set_ylabel(f"cumulative mass passing {sieve} (%)")
    ax.set_ylim(-2, 105)  # a run in which nothing passed shows its points on 0
    ax.set_xlim(left=0)
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.grid(alpha=0.3)
    if passing or paper:
        ax.legend(fontsize=8, loc="lower right")
    ax.set_title("fraction passing after each event")

    # The lid's stress per event against the cumulative strain.
    strain = number(s.get("strain_per_event"))
    tolerance = number(s.get("stress_tolerance"))
    stressed = [e for e in events if e["stress"] is not None]
    if stressed:
        def x(e):
            return e["event"] * strain if strain is not None else e["event"]
        xs = [x(e) for e in stressed]
        bx.plot(xs, [1e-3 * e["stress"] for e in stressed], "-", color="C0", lw=1)
        for e in stressed:
            bx.plot([x(e)], [1e-3 * e["stress"]], "o", color="C0",
                    mfc="none" if e["off"] else "C0")
        bx.plot([], [], "o-", color="C0", label="measured on the lid (mean over the rotation)")
        target = next((e["target"] for e in stressed if e["target"] is not None),
                      number(s.get("target_normal_stress_Pa")))
        if target is not None:
            bx.axhline(1e-3 * target, color="C2", ls="--", lw=1,
                       label=f"target {1e-3 * target:.1f} kPa")
            if tolerance is not None:
                bx.axhspan(1e-3 * target * (1 - tolerance), 1e-3 * target * (1 + tolerance),
                           color="C2", alpha=0.1, label=f"± {100 * tolerance:.0f} %")
        bx.set_ylim(bottom=0)
        bx.set_xlim(left=0, right=1.05 * max(xs))
        rises = [(x(e), 1e6 * e["rise"]) for e in stressed if e["rise"] is not None]
        if rises:
            cx = bx.twinx()
            cx.plot([r[0] for r in rises], [r[1] for r in rises], "^:", color="C4", lw=1)
            cx.set_ylabel("lid rise over the rotation (µm)", color="C4")
            bx.plot([], [], "^:", color="C4", label="lid rise (right axis)")
        bx.legend(fontsize=8, loc="lower left")
    else:
        note(bx, "no lid stress recorded (no finished event)")
    bx.set_xlabel("cumulative shear strain at the event's end" if strain is not None
                  else "shearing event")
    bx.set_ylabel("lid normal stress (kPa)")
    bx.grid(alpha=0.3)
    bx.set_title("lid, per event")

    formula = s.get("formula") or "?"
    status = s.get("status")
    fig.suptitle(f"shear cell: formula {formula} under {condition}"
                 + (f" ({status})" if status not in (None, "finished") else ""))
    save(fig, a, DEFAULT_PLOT, "plot_shear_cell.py")


if __name__ == "__main__":
    main()
