#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Success map of a p2pvs insertion campaign: outcome against the servo's residual lateral error and tilt, one
panel per clearance ratio (rows) and strategy (columns).

Usage: plot_insertion_campaign.py OUT_DIR   (reads OUT_DIR/insertion_cases.csv, writes OUT_DIR/success_map.png)
When the campaign also varies the chamfer or the speed, each of their values gets its own map
(success_map_chamfer<W>_speed<V>.png).
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

COLOURS = {"inserted": "#2ca02c", "missed": "#d62728", "jammed": "#ff7f0e", "wedged": "#9467bd",
           "timeout": "#7f7f7f", "not_started": "#000000"}


def draw(rows, path, subtitle):
    clearances = sorted({float(r["clearance"]) for r in rows})
    strategies = list(dict.fromkeys(r["strategy"] for r in rows))
    fig, axes = plt.subplots(len(clearances), len(strategies), figsize=(3.6 * len(strategies),
                                                                        3.0 * len(clearances)),
                             squeeze=False, sharex=True, sharey=True)
    for i, c in enumerate(clearances):
        for j, s in enumerate(strategies):
            ax = axes[i][j]
            sel = [r for r in rows if float(r["clearance"]) == c and r["strategy"] == s]
            for r in sel:
                ax.scatter(float(r["lateral_mm"]), float(r["tilt_deg"]), s=140, marker="s",
                           color=COLOURS.get(r["outcome"], "#17becf"))
            ok = sum(r["outcome"] == "inserted" for r in sel)
            ax.set_title("c = {:g}, {}: {}/{}".format(c, s, ok, len(sel)), fontsize=9)
            ax.grid(True, alpha=0.3)
            if i == len(clearances) - 1:
                ax.set_xlabel("residual lateral error [mm]")
            if j == 0:
                ax.set_ylabel("residual tilt [deg]")
    handles = [Patch(color=v, label=k) for k, v in COLOURS.items() if any(r["outcome"] == k for r in rows)]
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=9)
    fig.suptitle(subtitle, y=0.02, fontsize=9)
    fig.tight_layout(rect=(0, 0.04, 1, 0.93))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(out):
    with open(out / "insertion_cases.csv") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("plot_insertion_campaign: no cases")
        return 0
    groups = sorted({(r["chamfer_mm"], r["insert_speed"]) for r in rows})
    for chamfer, speed in groups:
        sel = [r for r in rows if (r["chamfer_mm"], r["insert_speed"]) == (chamfer, speed)]
        name = "success_map.png" if len(groups) == 1 else "success_map_chamfer{}_speed{}.png".format(chamfer, speed)
        draw(sel, out / name, "chamfer {} mm, insert speed {} m/s".format(chamfer, speed))
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1])))
