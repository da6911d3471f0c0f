#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plots of a p2pvs insertion phase: the wrist's force against the tip's true depth, and the phase over time.

Usage: plot_insertion.py OUT_DIR   (reads OUT_DIR/log.csv and OUT_DIR/summary.json, writes
OUT_DIR/insertion_force_depth.png and OUT_DIR/insertion_time.png)
Stages in log.csv's `stage` column: 0 servo, 1 approach, 2 insert, 3 search, 4 retract.
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(out):
    data = np.genfromtxt(out / "log.csv", delimiter=",", names=True)
    ins = json.loads((out / "summary.json").read_text()).get("insertion", {})
    phase = data[data["stage"] >= 1]
    if phase.size == 0:
        print("plot_insertion: no insertion cycles in log.csv")
        return 0
    going = phase[phase["stage"] < 4]
    back = phase[phase["stage"] == 4]
    lateral = np.hypot(phase["fx"], phase["fy"])
    title = "{} ({}): {}, peak |F| {:.1f} N".format(ins.get("strategy", "?"), ins.get("approach", "?"),
                                                     ins.get("outcome", "?"), ins.get("peak_force", 0))

    fig, ax = plt.subplots(figsize=(8, 5))
    near = going[going["depth_mm"] > -15]
    ax.plot(near["depth_mm"], np.sqrt(near["fx"] ** 2 + near["fy"] ** 2 + near["fz"] ** 2), label="|F| going in")
    ax.plot(near["depth_mm"], near["fz"], label="F_z (axial) going in", lw=1)
    ax.plot(near["depth_mm"], np.hypot(near["fx"], near["fy"]), label="|F_xy| (lateral) going in", lw=1)
    if back.size:
        ax.plot(back["depth_mm"], np.sqrt(back["fx"] ** 2 + back["fy"] ** 2 + back["fz"] ** 2), ls="--",
                label="|F| retract")
    if "target_depth_mm" in ins:
        ax.axvline(ins["target_depth_mm"], color="grey", ls=":", label="target depth")
    ax.axvline(0, color="k", lw=0.8, label="mouth (wall face)")
    ax.set_xlabel("true tip depth below the mouth [mm]")
    ax.set_ylabel("wrist force [N]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out / "insertion_force_depth.png", dpi=110)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    t = phase["t"]
    a1.plot(t, phase["depth_mm"], label="true depth")
    a1.plot(t, phase["depth_est_mm"], ls="--", label="estimated depth")
    a1.plot(t, phase["lateral_mm"] * 10, label="lateral offset x10")
    a1.set_ylabel("mm")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="best")
    a1.set_title(title)
    a2.plot(t, phase["fz"], label="F_z")
    a2.plot(t, lateral, label="|F_xy|")
    a2.plot(t, phase["contact_force"], lw=0.8, label="contact normal force (sum)")
    a2.set_ylabel("N")
    a2.set_xlabel("t [s]")
    a2.grid(True, alpha=0.3)
    a2.legend(loc="best")
    fig.tight_layout()
    fig.savefig(out / "insertion_time.png", dpi=110)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1])))
