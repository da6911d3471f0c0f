#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Histograms of a p2pvs campaign: convergence times and final errors, and success against the start distance.

Usage: plot_campaign.py OUT_DIR   (reads OUT_DIR/runs.csv and OUT_DIR/summary.json, writes OUT_DIR/*.png)
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    out = Path(sys.argv[1])
    runs = np.genfromtxt(out / "runs.csv", delimiter=",", names=True, dtype=None, encoding="utf-8")
    runs = np.atleast_1d(runs)
    s = json.loads((out / "summary.json").read_text())
    setup = f"{s['form']}, {s['saturation']}, robot {s['robot']}, camera {s['camera']}"
    ci = s["success_rate_ci95"]
    title = (f"{s['converged']}/{s['runs']} runs converged to {s['tolerance'] * 1000:g} mm "
             f"(95% CI {ci[0]:.3f} to {ci[1]:.3f})\n{setup}")

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5))
    t = runs["t_converged"][runs["converged"] == 1]
    if len(t):
        a1.hist(t, bins=min(30, max(5, len(t) // 5)), color="tab:blue")
    a1.set_xlabel("t_converged [s after the servo starts]")
    a1.set_ylabel("runs")
    a1.grid(True, alpha=0.3)
    err = np.maximum(runs["final_error_max"], 1e-12) * 1000
    a2.hist(err, bins=np.logspace(np.log10(err.min()), np.log10(max(err.max(), err.min() * 10)), 30),
            color="tab:green")
    a2.set_xscale("log")
    a2.axvline(s["tolerance"] * 1000, color="r", ls="--", lw=1, label="tolerance")
    a2.set_xlabel("final max|e| [mm]")
    a2.grid(True, alpha=0.3)
    a2.legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out / "histograms.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ok = runs["converged"] == 1
    tc = np.where(ok, runs["t_converged"], np.nan)
    ax.scatter(runs["d"][ok], tc[ok], s=12, c="tab:blue", label="converged")
    if (~ok).any():
        ymax = np.nanmax(tc) if ok.any() else 1.0
        ax.scatter(runs["d"][~ok], np.full((~ok).sum(), ymax), marker="x", c="r", label="not converged")
    ax.set_xlabel("start distance d [m]")
    ax.set_ylabel("t_converged [s]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out / "convergence_vs_distance.png", dpi=110)
    plt.close(fig)
    print(f"wrote {out}/histograms.png, convergence_vs_distance.png")


if __name__ == "__main__":
    main()
