#!/usr/bin/env python3
"""Digest of a run folder's outputs for the golden determinism test (tests/test_golden.sh).

Prints one line per output file, `<relative path> <sha256>`, of the content that a fixed seed
determines: every CSV and JSON file, and each config.yaml's keys and values, with what a run cannot repeat taken
out first (run ids, CPU and wall times, rates, the thread count, the output folder's own path).
Images, videos, VTK and logs are not digested: they are drawn from the same numbers, and the
logs carry timings.

Usage: golden_digest.py FOLDER SOURCE_DIR
(paths into the source tree, such as the paper's data folder, are written as <src>)
"""
import csv
import hashlib
import io
import json
import os
import re
import sys

# Fields whose value changes from run to run of the same case: timings, identities, the team size
# (results are the same for any thread count; the count itself is the machine's).
VOLATILE = {"run_id", "cpu_s", "wall_s", "sphere_steps_per_cpu_s", "sphere_steps_per_s",
            "threads", "cost_per_ribbon"}


SOURCE = ""  # the source tree's root, set in main()


def unpath(text, root):
    """The run's own folder and the source tree, which differ from machine to machine."""
    return text.replace(root, "<out>").replace(SOURCE, "<src>")


def scrub(value, root):
    if isinstance(value, dict):
        return {k: scrub(v, root) for k, v in value.items() if k not in VOLATILE}
    if isinstance(value, list):
        return [scrub(v, root) for v in value]
    if isinstance(value, str):
        return unpath(value, root)
    return value


def digest_csv(text, root):
    rows = list(csv.reader(io.StringIO(text)))
    header = next((r for r in rows if r and not r[0].startswith("#")), None)
    keep = [i for i, name in enumerate(header or []) if name not in VOLATILE]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for row in rows:
        if row and row[0].startswith("#"):
            writer.writerow([unpath(c, root) for c in row])
        else:
            writer.writerow([unpath(row[i], root) for i in keep if i < len(row)])
    return out.getvalue()


def digest_yaml(text, root):
    # The keys and their values; the comments (units, ranges, help) are documentation.
    lines = [re.sub(r"\s+#.*$", "", l) for l in text.splitlines() if not l.lstrip().startswith("#")]
    return unpath("\n".join(lines), root)


def main():
    global SOURCE
    root = os.path.abspath(sys.argv[1])
    SOURCE = os.path.realpath(sys.argv[2])
    for folder, dirs, files in sorted(os.walk(root)):
        dirs.sort()
        for name in sorted(files):
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, root)
            text = open(path, encoding="utf-8").read() if name.endswith(
                (".csv", ".json", ".yaml")) else None
            if text is None or name == "chain_record.json":
                continue  # chain_record.json: the stage's run id and the chain's own bookkeeping
            if name.endswith(".json"):
                canon = json.dumps(scrub(json.loads(text), root), sort_keys=True)
            elif name.endswith(".csv"):
                canon = digest_csv(text, root)
            else:
                canon = digest_yaml(text, root)
            # File names that carry a content hash (the shear cell's feed) are named by it.
            rel = re.sub(r"_[0-9a-f]{12}\.csv$", "_<hash>.csv", rel)
            print(rel, hashlib.sha256(canon.encode()).hexdigest())


if __name__ == "__main__":
    main()
