#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The map of a part's campaign with a fixture error: each run's drawn error of the part's believed pose against its
outcome, by the simulator's truth.

    python3 scripts/plot_part_campaign.py RUNS_CSV OUT_PNG [--title TEXT]

RUNS_CSV is the runs.csv of `p2pvs campaign` with campaign.fixture_error_mm/_deg (it then ends in the drawn error,
fixture_tx_mm ... fixture_rz_deg, and the hole the tool ended on, aligned_hole and wrong_hole). Left: the drawn
translation in the part's face (x_p, y_p); right: its norm against the drawn rotation's angle. Each run is coloured by
its outcome: converged on the target (green), on the target but not converged in time (orange), ended on another
hole (red: the failure the priors must never cause), or no run (grey: an error, lost).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

OUTCOMES = [("converged on the target", "tab:green"), ("target, not converged", "tab:orange"),
            ("another hole", "tab:red"), ("lost / error", "tab:gray")]


def outcome(r):
    if r["status"].startswith("error") or r["aligned_hole"] == "":
        return 3
    if r["wrong_hole"] == "1":
        return 2
    return 0 if r["converged"] == "1" else 1


def main(argv):
    args = [a for a in argv[1:]]
    title = None
    if "--title" in args:
        k = args.index("--title")
        title = args[k + 1]
        del args[k:k + 2]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(args[0]) as f:
        rows = list(csv.DictReader(f))
    if not rows or "fixture_tx_mm" not in rows[0]:
        print("%s: expected a runs.csv with the fixture error columns (campaign.fixture_error_mm/_deg)" % args[0],
              file=sys.stderr)
        return 2
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4.4))
    counts = [0] * len(OUTCOMES)
    for k, (label, colour) in enumerate(OUTCOMES):
        sel = [r for r in rows if outcome(r) == k]
        counts[k] = len(sel)
        if not sel:
            continue
        tx = [float(r["fixture_tx_mm"]) for r in sel]
        ty = [float(r["fixture_ty_mm"]) for r in sel]
        t = [math.sqrt(float(r["fixture_tx_mm"]) ** 2 + float(r["fixture_ty_mm"]) ** 2 +
                       float(r["fixture_tz_mm"]) ** 2) for r in sel]
        rot = [math.sqrt(sum(float(r["fixture_r%s_deg" % c]) ** 2 for c in "xyz")) for r in sel]
        lab = "%s (%d)" % (label, len(sel))
        a.scatter(tx, ty, s=22, c=colour, label=lab, edgecolors="k", linewidths=0.3)
        b.scatter(t, rot, s=22, c=colour, label=lab, edgecolors="k", linewidths=0.3)
    a.set_xlabel("believed part off along x_p (mm)")
    a.set_ylabel("along y_p (mm)")
    a.set_aspect("equal")
    a.grid(alpha=0.3)
    b.set_xlabel("|translation error| (mm)")
    b.set_ylabel("rotation error angle (deg)")
    b.grid(alpha=0.3)
    b.legend(fontsize=8, loc="best")
    n = len(rows)
    fig.suptitle((title + ": " if title else "") + "%d runs, %d converged on the target, %d on another hole" %
                 (n, counts[0], counts[2]))
    fig.tight_layout()
    fig.savefig(args[1], dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
