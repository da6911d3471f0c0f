#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Plots of a p2pvs servo run, like the paper's Figs. 7, 8 and 9, plus the speeds against their limits
(and, for robot: kr120, the joint angles against their limits and the servo's tracking errors).

Usage: plot_servo.py OUT_DIR   (reads OUT_DIR/log.csv and OUT_DIR/summary.json, writes OUT_DIR/*.png)
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(out):
    data = np.genfromtxt(out / "log.csv", delimiter=",", names=True)
    summary = json.loads((out / "summary.json").read_text())
    return data, summary


def finish(fig, ax, path, title):
    ax.set_xlabel("t [s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def mark_start(ax, data):
    active = data["servo_active"] > 0
    if active.any():
        ax.axvline(data["t"][active][0], color="grey", ls=":", lw=1, label="servo starts")


def main():
    out = Path(sys.argv[1])
    d, s = load(out)
    t = d["t"]
    setup = f"{s['form']}, {s['saturation']}, robot {s['robot']}, camera {s['camera']}"

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name in ["e11", "e12", "e21", "e22", "e13"]:
        ax.plot(t, d[name] * 1000, label=name)
    mark_start(ax, d)
    ax.set_ylabel("distance error [mm]")
    finish(fig, ax, out / "errors.png", f"Point-to-plane distance errors (cf. paper Fig. 7)\n{setup}")

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name in ["x", "y", "z"]:
        ax.plot(t, d[name], label=name)
    mark_start(ax, d)
    ax.set_ylabel("camera-to-hole translation cMh [m]")
    finish(fig, ax, out / "translations.png", f"Translations x, y, z of cMh (cf. paper Fig. 8)\n{setup}")

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name in ["a", "b", "c"]:
        ax.plot(t, d[name], label=name + (" (free, not controlled)" if name == "a" else ""))
    mark_start(ax, d)
    ax.set_ylabel("cMh angles [deg] (R = Rz(a) Ry(b) Rx(c))")
    finish(fig, ax, out / "rotations.png", f"Rotation angles a, b, c of cMh (cf. paper Fig. 9)\n{setup}")

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    a1.plot(t, d["v_norm"] * 1000, label="commanded |v|")
    if "v_meas" in d.dtype.names:
        a1.plot(t, d["v_meas"] * 1000, ls="--", label="measured |v|")
    a1.axhline(s["v_max"] * 1000, color="r", ls="--", lw=1, label="v_max")
    a1.set_ylabel("tool speed [mm/s]")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="best")
    a1.set_title(f"Tool speeds against their limits\n{setup}")
    a2.plot(t, d["w_norm"], label="commanded |w|")
    if "w_meas" in d.dtype.names:
        a2.plot(t, d["w_meas"], ls="--", label="measured |w|")
    a2.axhline(s["w_max"], color="r", ls="--", lw=1, label="w_max")
    a2.set_ylabel("tool angular speed [deg/s]")
    finish(fig, a2, out / "speeds.png", "")

    if "acc_norm" in d.dtype.names:
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        a1.plot(t, d["acc_norm"], label="commanded |dv/dt|")
        if "a_max" in s:
            a1.axhline(s["a_max"], color="r", ls="--", lw=1, label="a_max")
        a1.set_ylabel("tool acceleration [m/s²]")
        a1.set_yscale("symlog", linthresh=0.1)
        a1.grid(True, alpha=0.3)
        a1.legend(loc="best")
        a1.set_title(f"Tool accelerations (change of the commanded twist per cycle)\n{setup}")
        a2.plot(t, d["angacc_norm"], label="commanded |dw/dt|")
        if "alpha_max" in s:
            a2.axhline(s["alpha_max"], color="r", ls="--", lw=1, label="alpha_max")
        a2.set_ylabel("angular acceleration [deg/s²]")
        a2.set_yscale("symlog", linthresh=1.0)
        finish(fig, a2, out / "accelerations.png", "")

    written = ["errors.png", "translations.png", "rotations.png", "speeds.png"]
    if "acc_norm" in d.dtype.names:
        written.append("accelerations.png")
    if "kr120" in s and "A1" in d.dtype.names:
        plot_kr120(out, d, s, setup)
        written += ["joints.png", "tracking.png"]
    print(f"wrote {out}/" + ", ".join(written))


def plot_kr120(out, d, s, setup):
    """The KR120's joint angles against their limits, and the joint servo's tracking errors."""
    t = d["t"]
    joints = s["kr120"]["joints"]
    fig, axes = plt.subplots(2, 3, figsize=(11, 6), sharex=True)
    for ax, j in zip(axes.flat, joints):
        ax.plot(t, d[j["name"]], label=j["name"])
        ax.axhline(j["min"], color="r", ls="--", lw=1, label="limits")
        ax.axhline(j["max"], color="r", ls="--", lw=1)
        ax.set_ylabel(f"{j['name']} [deg]")
        ax.grid(True, alpha=0.3)
        ax.set_title(f"{j['name']}: closest {j['min_margin']:.1f} deg to a limit", fontsize=9)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes.flat[0].legend(loc="best", fontsize=8)
    crossed = "a limit was CROSSED" if s["kr120"]["limit_crossed"] else "no limit crossed"
    fig.suptitle(f"KR120 joint angles against their limits ({crossed})\n{setup}")
    fig.tight_layout()
    fig.savefig(out / "joints.png", dpi=110)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for j in joints:
        a1.plot(t, d[j["name"] + "_err"], label=j["name"])
    a1.set_ylabel("joint tracking error [deg]")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="best", ncol=3, fontsize=8)
    a1.set_title(f"KR120 joint servo: reference minus simulated\n{setup}")
    a2.plot(t, d["track_pos"], label="tool position [mm]")
    a2.plot(t, d["track_ang"], label="tool angle [deg]")
    a2.set_ylabel("tool tracking error")
    finish(fig, a2, out / "tracking.png", "")


if __name__ == "__main__":
    main()
