#!/usr/bin/env python3
"""Splits a bonded_mill run's shearing events into impacts and sweeps.

An impact is an event shorter than --split (default 10 ms: a ribbon meeting a passing bar,
a millisecond or less of Hertz contact); a sweep is a longer one (a bar pushing the bed of
ribbons along the trough for tenths of a second). Events still open at the end
(truncated = 1) are left out, as in the run's statistics.

Usage: split_events.py RUN_DIR... [--split S] [--until T]
  --until T: only events that started before T seconds (to compare runs over the same time)
"""
import argparse
import csv
import json
import os
import statistics


def load(run_dir, until):
    rows = []
    with open(os.path.join(run_dir, "events.csv")) as f:
        for r in csv.DictReader(f):
            if int(r["truncated"]):
                continue
            if until is not None and float(r["start_s"]) >= until:
                continue
            rows.append({k: float(v) for k, v in r.items()})
    return rows


def describe(name, events, total_time):
    if not events:
        return f"  {name}: none"
    d = [e["duration_s"] for e in events]
    smax = [e["max_stress_Pa"] / 1e3 for e in events]
    savg = [e["mean_stress_Pa"] / 1e3 for e in events]
    share = 100 * sum(d) / total_time if total_time > 0 else 0
    return (f"  {name}: {len(events)}, duration median {1e3 * statistics.median(d):.2f} ms "
            f"(min {1e3 * min(d):.2f}, max {1e3 * max(d):.1f} ms, mean {1e3 * statistics.mean(d):.2f} ms), "
            f"{share:.0f} % of the contact time; mean max stress {statistics.mean(smax):.1f} kPa, "
            f"mean average stress {statistics.mean(savg):.1f} kPa")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--split", type=float, default=0.01, help="s, impacts are shorter")
    ap.add_argument("--until", type=float, default=None, help="s, events starting before")
    a = ap.parse_args()
    for run in a.runs:
        events = load(run, a.until)
        summary = {}
        path = os.path.join(run, "summary.json")
        if os.path.exists(path):
            with open(path) as f:
                summary = json.load(f)
        total = sum(e["duration_s"] for e in events)
        impacts = [e for e in events if e["duration_s"] < a.split]
        sweeps = [e for e in events if e["duration_s"] >= a.split]
        head = f"{run}: {summary.get('condition', '?')}, {summary.get('status', '?')}"
        if a.until is not None:
            head += f", events starting before {a.until} s"
        print(head)
        d = [e["duration_s"] for e in events]
        if d:
            print(f"  all: {len(events)} events, mean duration {1e3 * statistics.mean(d):.2f} ms")
        print(describe(f"impacts (< {1e3 * a.split:g} ms)", impacts, total))
        print(describe("sweeps", sweeps, total))
        if sweeps:
            print("  sweep durations (s): " +
                  ", ".join(f"{e['duration_s']:.3f}" for e in sorted(sweeps, key=lambda e: e['start_s'])))
            rpm = summary.get("speed_rpm")
            if rpm:
                # The rotor's turn during a sweep: duration x 6 rpm deg/s.
                arcs = [6.0 * rpm * e["duration_s"] for e in sweeps]
                print(f"  sweep arcs (rotor turn, deg): median {statistics.median(arcs):.0f}, "
                      f"min {min(arcs):.0f}, max {max(arcs):.0f}")


if __name__ == "__main__":
    main()
