#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Summarises break maps (p2pvs scan with a break_map: section, docs/breakmap.md): per breakmap.csv, the cells that
hold, the trials within the bounds, the mean of the cells' NEES, and each broken cell with its range, view angle,
trials within and the 95th percentile of the centre's error.

    python3 scripts/break_map_summary.py out/fig5/breakmap.csv [more.csv ...]
"""
import csv
import sys


def summarise(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no cells (expected the rows p2pvs scan writes for a break_map: config)")
    held = sum(1 for r in rows if r["broken"] == "0")
    within = sum(int(r["within"]) for r in rows)
    trials = sum(int(r["trials"]) for r in rows)
    nees = [float(r["nees_mean"]) for r in rows if r["nees_mean"]]
    line = f"{path}: {held} of {len(rows)} cells hold, {within} of {trials} trials within"
    if nees:
        line += f", cells' NEES mean {sum(nees) / len(nees):.2f} (max {max(nees):.2f})"
    print(line)
    for r in rows:
        if r["broken"] != "0":
            p95 = float(r["pos_err_p95_mm"]) if r["pos_err_p95_mm"] else float("nan")
            print(f"  broken: {r['range']} m, {r['view_angle']} deg: {r['within']} of {r['trials']} within, "
                  f"centre p95 {p95:.2f} mm ({r['cause']})")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    for p in sys.argv[1:]:
        summarise(p)
