#!/usr/bin/env python3
"""Figs 12-14 from a bonded_mill run: force, contact area and stress on each bar against time,
and the shearing events' statistics; with the trough sieve on, the residence-time distribution
measured in the mill.

Usage: plot_bonded_mill.py RUN_DIR [--out-dir DIR] [--predict PREDICT_DIR]

RUN_DIR holds bar_series.csv, events.csv and summary.json written by bonded_mill (and
trough_exits.csv with mill.trough_sieve on). bar_series.csv has one row per bar per
run.series_interval: the step of largest force in it, with its sphere count c and stress
sigma = F / (c d_p^2) (Eq. 1). Contact area is c d_p^2, as the paper's Eq. 1 takes it.
With --predict, the residence-time plot also draws that predict run's Eqs 5-7 curve for the
run's condition (e.g. the `predict --simulate` chain whose bonded mill this run is).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--out-dir", default=None, help="folder for the PNGs (default: RUN_DIR/plots)")
    ap.add_argument("--predict", default=None,
                    help="a predict output folder: its Eqs 5-7 residence curve for this "
                         "condition goes beside the trough's")
    a = ap.parse_args()
    if a.predict and not os.path.isfile(os.path.join(a.predict, "residence_time.csv")):
        sys.exit(f"plot_bonded_mill.py: --predict {a.predict}: no residence_time.csv there")
    series_path = os.path.join(a.run, "bar_series.csv")
    summary_path = os.path.join(a.run, "summary.json")
    if not (os.path.isfile(series_path) and os.path.isfile(summary_path)):
        sys.exit(f"plot_bonded_mill.py: {a.run}: not a bonded_mill run folder "
                 "(needs bar_series.csv and summary.json)")
    rows = read_csv(series_path)
    with open(summary_path) as f:
        s = json.load(f)
    out = a.out_dir or os.path.join(a.run, "plots")
    os.makedirs(out, exist_ok=True)
    d = None
    cfg = os.path.join(a.run, "config.yaml")
    # Sphere diameter for the contact area: twice ribbon.sphere_radius in the resolved config.
    if os.path.isfile(cfg):
        in_ribbon = False
        with open(cfg) as f:
            for line in f:
                if not line.startswith(" "):
                    in_ribbon = line.startswith("ribbon:")
                elif in_ribbon and line.strip().startswith("sphere_radius:"):
                    d = 2 * float(line.split(":")[1].split("#")[0])
    bars = sorted({int(r["bar"]) for r in rows})
    title = f"{s.get('condition', '')}: "
    specs = [
        ("fig12_bar_force.png", "max_force_N", 1.0, "force on the bar (N)", "Fig. 12: force on the bars"),
        ("fig13_bar_contact_area.png", "contacts_at_max", (1e6 * d * d) if d else 1.0,
         "contact area c d_p² (mm²)" if d else "spheres in contact c",
         "Fig. 13: contact area on the bars"),
        ("fig14_bar_stress.png", "stress_at_max_Pa", 1e-3, "stress σ = F / (c d_p²) (kPa)",
         "Fig. 14: stress on the bars"),
    ]
    written = []
    for name, col, scale, ylabel, fig_title in specs:
        fig, ax = plt.subplots(figsize=(9, 4.5))
        for b in bars:
            t = [float(r["time_s"]) for r in rows if int(r["bar"]) == b]
            y = [scale * float(r[col]) for r in rows if int(r["bar"]) == b]
            ax.plot(t, y, lw=0.7, label=f"bar {b}")
        if col == "stress_at_max_Pa" and "paper" in s:
            ax.axhline(s["paper"]["max_stress_kPa"], ls="--", color="k", lw=1,
                       label=f"paper Table 8 max stress {s['paper']['max_stress_kPa']} kPa")
            # null when the run had no complete shearing event: nothing to draw.
            if s.get("max_stress_kPa") is not None:
                ax.axhline(s["max_stress_kPa"], ls=":", color="r", lw=1,
                           label=f"simulated mean event max {s['max_stress_kPa']:.1f} kPa")
        ax.set_xlabel("time (s)")
        ax.set_ylabel(ylabel)
        ax.set_title(title + fig_title + " (peak per " +
                     f"{1e3 * (float(rows[len(bars)]['time_s']) - float(rows[0]['time_s'])):.1f} ms)"
                     if len(rows) > len(bars) else title + fig_title)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, ncol=3)
        fig.tight_layout()
        path = os.path.join(out, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    events_path = os.path.join(a.run, "events.csv")
    if os.path.isfile(events_path):
        ev = [e for e in read_csv(events_path) if e["truncated"] == "0"]
        if ev:
            fig, axs = plt.subplots(1, 2, figsize=(10, 4))
            axs[0].hist([1e-3 * float(e["max_stress_Pa"]) for e in ev], bins=40)
            axs[0].set_xlabel("event maximum stress (kPa)")
            axs[0].set_ylabel("events")
            axs[1].hist([float(e["duration_s"]) for e in ev], bins=40)
            axs[1].set_xlabel("event duration t (s)")
            fig.suptitle(title + f"{len(ev)} shearing events")
            fig.tight_layout()
            path = os.path.join(out, "shearing_events.png")
            fig.savefig(path, dpi=110)
            plt.close(fig)
            written.append(path)

    exits_path = os.path.join(a.run, "trough_exits.csv")
    if os.path.isfile(exits_path):
        ex = read_csv(exits_path)
        total = s.get("mass_kg", 0.0)
        if total > 0 and (ex or a.predict):
            ex.sort(key=lambda e: float(e["residence_s"]))
            t, cum, acc = [0.0], [0.0], 0.0
            for e in ex:
                acc += float(e["mass_kg"])
                t.append(float(e["residence_s"]))
                cum.append(100 * acc / total)
            # The run lasted this long after its last release: the curve is known up to there.
            t.append(float(s.get("simulated_time_s", t[-1])) - float(s.get("last_release_s", 0)))
            cum.append(cum[-1])
            fig, ax = plt.subplots(figsize=(7, 4.5))
            sieve = s.get("trough_sieve")
            aperture = sieve.get("aperture_m", 3e-3) if isinstance(sieve, dict) else 3e-3
            ax.step(t, cum, where="post",
                    label=f"bonded mill: mass through the {1e3 * aperture:.0f} mm trough mesh "
                          f"({len(ex)} fragments)")
            if a.predict:
                cond = s.get("condition", "")
                pts = [r for r in read_csv(os.path.join(a.predict, "residence_time.csv"))
                       if r["condition"] == cond]
                if pts:
                    tp = [0.0] + [float(r["t_res_s"]) for r in pts]
                    xp = [0.0] + [100 * float(r["fraction_exited"]) for r in pts]
                    computed = len(tp)
                    if tp[-1] < t[-1]:  # levelled: nothing more leaves by Eqs 5-7
                        tp.append(t[-1])
                        xp.append(xp[-1])
                    ax.plot(tp, xp, markevery=list(range(computed)),
                            marker="o", ls="--",
                            label=f"Eqs 5-7 ({os.path.basename(os.path.normpath(a.predict))}): "
                                  "shear-cell passing per bar pass")
            ax.set_xlabel("residence time since release (s)")
            ax.set_ylabel("cumulative mass out (% of feed)")
            ax.set_title(title + "residence time measured in the mill (trough sieve)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
            fig.tight_layout()
            path = os.path.join(out, "residence_time_trough.png")
            fig.savefig(path, dpi=110)
            plt.close(fig)
            written.append(path)
    for p in written:
        print(f"plot_bonded_mill.py: wrote {p}")


if __name__ == "__main__":
    main()
