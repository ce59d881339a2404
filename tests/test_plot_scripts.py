#!/usr/bin/env python3
"""The scenes' plot scripts run on small run folders (tests/data, written by clumped_mill, and
folders made by hand: runs without a break, an event or a fragment) and produce non-empty PNGs
and a table matching the CSV they read.
Usage: test_plot_scripts.py SOURCE_DIR WORK_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def fake_run(path, summary, csv_name, header, rows):
    """A run folder made by hand: one CSV (its header line and row lines) and summary.json."""
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    with open(os.path.join(path, csv_name), "w") as f:
        f.write(header + "\n")
        f.writelines(row + "\n" for row in rows)
    with open(os.path.join(path, "summary.json"), "w") as f:
        json.dump(summary, f)


def count_zones(run):
    top = bottom = 0
    with open(os.path.join(run, "impacts.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if row["hit"] == "1":
                top += row["zone"] == "top"
                bottom += row["zone"] == "bottom"
    return top, bottom


def main(src, work):
    script = os.path.join(src, "scenes", "clumped_mill", "plot_clumped_mill.py")
    runs = [os.path.join(src, "tests", "data", d) for d in ("clumped_mill_A50", "clumped_mill_B100_65")]
    out = os.path.join(work, "plots")
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.run([sys.executable, script, *runs, "--out-dir", out], capture_output=True,
                       text=True)
    check(p.returncode == 0, f"plot script failed: {p.stderr}")
    for name in ("fig09_impact_split.png", "fig10_impact_speeds.png"):
        path = os.path.join(out, name)
        check(os.path.isfile(path) and os.path.getsize(path) > 5000, f"{name}: missing or tiny")
        if os.path.isfile(path):
            img = mpimg.imread(path)
            check(img.shape[0] > 200 and img.shape[1] > 300, f"{name}: shape {img.shape}")
            check(float(img[..., :3].std()) > 0.05, f"{name}: blank image")
    table = os.path.join(out, "fig09_10_cases.csv")
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f))
    check([r["case"] for r in rows] == ["A 50 mm 50 rpm", "B 100 mm 65 rpm"],
          f"cases {[r['case'] for r in rows]}")
    for r, run in zip(rows, runs):
        top, bottom = count_zones(run)
        check((int(r["top"]), int(r["bottom"])) == (top, bottom), f"{r['case']}: counts")
        check(abs(float(r["top_fraction"]) - top / (top + bottom)) < 1e-5, f"{r['case']}: split")

    # Runs of one case are pooled.
    p = subprocess.run([sys.executable, script, runs[0], runs[0], "--out-dir", out],
                       capture_output=True, text=True)
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f))
    top, bottom = count_zones(runs[0])
    check(len(rows) == 1 and int(rows[0]["hit"]) == 2 * (top + bottom), "pooling of one case")

    # A folder that is not a run: a clear error and exit code 2.
    p = subprocess.run([sys.executable, script, work, "--out-dir", out], capture_output=True,
                       text=True)
    check(p.returncode == 2 and "config.yaml" in p.stderr, f"bad folder: {p.returncode} {p.stderr}")

    # Fig. 11 from a bend test in which no bond broke: its summary's peak is null (no
    # breakage force), and the plot draws the curve without a peak marker.
    bend = os.path.join(work, "bend_no_break")
    fake_run(bend, {"formula": "A", "peak_force_N": None, "displacement_at_peak_m": None,
                    "largest_force_N": 0.95},
             "force_displacement.csv", "time_s,displacement_m,force_N",
             (f"{i * 1e-3},{i * 1e-5},{0.05 * i}" for i in range(20)))
    png = os.path.join(work, "bend_no_break.png")
    p = subprocess.run([sys.executable, os.path.join(src, "scenes", "bend", "plot_bend.py"), bend,
                        "--out", png], capture_output=True, text=True)
    check(p.returncode == 0 and os.path.isfile(png),
          f"plot_bend.py on a run without a break: {p.returncode} {p.stderr}")

    # A bonded-mill run with no complete shearing event: its summary's max stress is null, and
    # the stress figure is still drawn (without the simulated line).
    mill = os.path.join(work, "mill_no_event")
    bar_series = "time_s,bar,max_force_N,contacts_at_max,stress_at_max_Pa,mean_force_N"
    fake_run(mill, {"condition": "A_50rpm_50mm", "max_stress_kPa": None,
                    "paper": {"max_stress_kPa": 26.8}},
             "bar_series.csv", bar_series, (f"{(i + 1) * 1e-3:.6f},0,0,0,0,0" for i in range(20)))
    p = subprocess.run([sys.executable, os.path.join(src, "scenes", "bonded_mill",
                                                     "plot_bonded_mill.py"), mill],
                       capture_output=True, text=True)
    check(p.returncode == 0 and os.path.isfile(os.path.join(mill, "plots", "fig14_bar_stress.png")),
          f"plot_bonded_mill.py on a run without an event: {p.returncode} {p.stderr}")

    # Table 8 over an ensemble from a campaign table: every reading's mean and interval as the
    # campaign wrote them, the paper's row, and a figure.
    camp = os.path.join(work, "table8_campaign")
    shutil.rmtree(camp, ignore_errors=True)
    os.makedirs(camp)
    fields = ["sampled.every_step.all.events", "sampled.every_step.all.max_stress_kPa",
              "sampled.every_10ms.all.t_shear_s", "paper.max_stress_kPa", "paper.t_shear_s"]
    with open(os.path.join(camp, "campaign_table.csv"), "w") as f:
        f.write("variant,case,runs_finished,runs_planned," +
                ",".join(x + "," + x + ".ci95" for x in fields) + "\n")
        f.write('"",bonded_A_50mm_50rpm,6,6,40,30,1110,2240,0.145,0.22,26.8,,0.19,\n')
    png = os.path.join(work, "table8.png")
    p = subprocess.run([sys.executable, os.path.join(src, "scenes", "bonded_mill",
                                                     "table8_ensemble.py"), camp, "--png", png],
                       capture_output=True, text=True)
    check(p.returncode == 0 and os.path.isfile(png) and os.path.getsize(png) > 5000,
          f"table8_ensemble.py: {p.returncode} {p.stderr}")
    check("| every step | all | 40 ± 30 | 1110 ± 2.2e+03 |" in p.stdout,
          f"table8_ensemble.py: every-step row: {p.stdout}")
    check("| paper Table 8 | | | 26.8 |" in p.stdout, f"table8_ensemble.py: paper row: {p.stdout}")
    # Figs 12-14 as the band over two runs' bar series (and an unfinished run left out).
    for seed, status in ((1, "finished"), (2, "finished"), (3, "interrupted")):
        run = os.path.join(camp, "runs", "bonded_A_50mm_50rpm__seed%d" % seed)
        forces = [(i, bar, seed * (i % 7) if bar == i % 4 else 0)
                  for i in range(50) for bar in range(4)]
        fake_run(run, {"status": status, "sphere_radius_m": 0.9e-3}, "bar_series.csv", bar_series,
                 (f"{(i + 1) * 1e-3:.6f},{bar},{force},{1 if force else 0},{force / 3.24e-6},0"
                  for i, bar, force in forces))
    bars = os.path.join(work, "table8_bars.png")
    p = subprocess.run([sys.executable, os.path.join(src, "scenes", "bonded_mill",
                                                     "table8_ensemble.py"), camp, "--bars", bars],
                       capture_output=True, text=True)
    check(p.returncode == 0 and os.path.isfile(bars) and os.path.getsize(bars) > 5000,
          f"table8_ensemble.py --bars: {p.returncode} {p.stderr}")

    # The drop test's fragment sizes: two ribbons broken into a few fragments, and a run in which
    # no ribbon finished (no fragment, no ribbon, the summary's statistics null).
    drop_script = os.path.join(src, "scenes", "drop", "plot_drop.py")
    fragments_header = "ribbon,fragment,spheres,mass_kg,sieve_size_m,longest_m,x_m,y_m,z_m"
    ribbons_header = ("ribbon,seed,impact_time_s,end_time_s,settled,ke_before_J,ke_after_J,"
                      "gravity_work_J,energy_ratio,bonds_total,bonds_broken,fragments,"
                      "largest_mass_fraction,steps,wall_s,cpu_s,angle_deg,"
                      "shearable_mass_fraction")
    drop_cases = {
        "drop_two_ribbons": (
            {"status": "finished", "formula": "A", "impact_speed_m_s": 4.0,
             "impact_angle_deg": 60.0,
             "stats": {"shearable_per_ribbon": {"n": 2, "mean": 0.3, "sd": 0.1,
                                                "ci95_half_width": 0.9}}},
            ["0,0,200,0.0024,0.016,0.047,0,0,0", "0,1,80,0.00098,0.011,0.018,0,0,0",
             "0,2,28,0.00034,0.0035,0.012,0,0,0", "1,0,250,0.0031,0.016,0.049,0,0,0",
             "1,1,57,0.0007,0.0058,0.015,0,0,0", "1,2,1,1.2e-05,0.0018,0.0018,0,0,0"],
            ["0,1,1e-05,0.015,1,0.03,0.001,0.0005,0.03,577,40,3,0.65,6000,2,1,60,0.35",
             "1,2,1e-05,0.016,1,0.03,0.001,0.0005,0.03,577,30,3,0.81,6200,2,1,60,0.19"]),
        "drop_no_fragments": (
            {"status": "interrupted", "formula": "B", "impact_speed_m_s": None,
             "stats": {"shearable_per_ribbon": {"n": 0, "mean": None, "sd": None,
                                                "ci95_half_width": None}}},
            [], []),
    }
    for name, (summary, fragments, ribbons) in drop_cases.items():
        run = os.path.join(work, name)
        fake_run(run, summary, "fragments.csv", fragments_header, fragments)
        with open(os.path.join(run, "ribbons.csv"), "w") as f:
            f.write(ribbons_header + "\n")
            f.writelines(row + "\n" for row in ribbons)
        p = subprocess.run([sys.executable, drop_script, run], capture_output=True, text=True)
        png = os.path.join(run, "fragment_sizes.png")
        check(p.returncode == 0 and os.path.isfile(png) and os.path.getsize(png) > 5000,
              f"plot_drop.py on {name}: {p.returncode} {p.stderr}")
    p = subprocess.run([sys.executable, drop_script, work], capture_output=True, text=True)
    check(p.returncode == 2 and "fragments.csv" in p.stderr,
          f"plot_drop.py on a folder that is not a run: {p.returncode} {p.stderr}")

    # The shear cell's passing per event beside Table 9: three events, one with the lid off its
    # target; events in which nothing passed; and a run stopped before its first event.
    cell_script = os.path.join(src, "scenes", "shear_cell", "plot_shear_cell.py")
    events_header = ("event,rotation_deg,contents_mass_kg,passing_mass_kg,passing_pct,"
                     "cumulative_pct,normal_stress_Pa,target_stress_Pa,lid_on_base_fraction,"
                     "lid_rise_m,work_J,kinetic_mean_J,kinetic_max_J,bonds_broken,"
                     "fragments_after,wall_s,cpu_s,sphere_steps,stress_off_target")

    def event_row(k, cumulative, stress, off):
        return (f"{k},123.8,2.6e-03,1e-04,{cumulative / k:.4f},{cumulative:.4f},{stress:.6e},"
                f"2.68e+04,0,4.9e-05,3.2,1.3e-04,2.8e-04,5,6,180,120,27000000,{off}")

    summary = {"status": "finished", "formula": "A", "condition": "A_50rpm_50mm",
               "strain_per_event": 168.0, "stress_tolerance": 0.1,
               "target_normal_stress_Pa": 26800.0}
    cell_cases = {
        "cell_three_events": (summary, [event_row(1, 30, 26790, 0), event_row(2, 55, 26810, 0),
                                        event_row(3, 70, 21000, 1)]),
        "cell_nothing_passed": (dict(summary, condition="B_65rpm_100mm"),
                                [event_row(1, 0, 26800, 0), event_row(2, 0, 26700, 0)]),
        "cell_no_event": ({"status": "interrupted", "formula": "A", "condition": "not_a_row",
                           "strain_per_event": None, "stress_tolerance": None,
                           "target_normal_stress_Pa": None}, []),
    }
    for name, (summary, events) in cell_cases.items():
        run = os.path.join(work, name)
        fake_run(run, summary, "events.csv", events_header, events)
        p = subprocess.run([sys.executable, cell_script, run], capture_output=True, text=True)
        png = os.path.join(run, "table9_passing.png")
        check(p.returncode == 0 and os.path.isfile(png) and os.path.getsize(png) > 5000,
              f"plot_shear_cell.py on {name}: {p.returncode} {p.stderr}")
    p = subprocess.run([sys.executable, cell_script, work], capture_output=True, text=True)
    check(p.returncode == 2 and "events.csv" in p.stderr,
          f"plot_shear_cell.py on a folder that is not a run: {p.returncode} {p.stderr}")

    if failures:
        print("\n".join(failures), file=sys.stderr)
        return 1
    print("test_plot_scripts: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
