#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The scan of Sec. III-B as pictures: success rate per viewpoint (cf. the paper's Fig. 5) and error against distance.

Usage: plot_scan.py OUT_DIR   (reads OUT_DIR/scan.csv, writes OUT_DIR/scan.png and OUT_DIR/scan_errors.png, and with
the part's holes as priors (the right_hole, wrong_hole, ambiguous columns) OUT_DIR/scan_holes.png)
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def viewpoint_grid(thetas, phis):
    """One panel per viewpoint direction (theta rows, the largest on top; phi columns), room above for a two-line
    title."""
    height = 2.9 * len(thetas) + 0.7  # the last 0.7 inch for the two-line title
    fig, axes = plt.subplots(len(thetas), len(phis), figsize=(3.2 * len(phis) + 1.5, height),
                             squeeze=False, sharex=True, sharey=True)
    fig.subplots_adjust(top=1 - 0.85 / height, bottom=0.45 / height + 0.05)
    return fig, axes


def viewpoint_cells(axes, s, thetas, phis):
    """Each panel of viewpoint_grid with the mask of its rows of s; after the caller has drawn on it, the panel is
    titled and labelled."""
    for i, th in enumerate(thetas[::-1]):
        for j, ph in enumerate(phis):
            ax = axes[i][j]
            m = (s["theta"] == th) & (s["phi"] == ph)
            yield ax, m
            ax.set_title(f"θ = {th:g}°, φ = {ph:g}°", fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.margins(0.15)
            if i == len(thetas) - 1:
                ax.set_xlabel("l [cm]")
            if j == 0:
                ax.set_ylabel("d [cm]")


def cross_out_of_view(ax, s, m):
    """A cross on the viewpoints of mask m whose hole was not wholly in view."""
    out_of_view = m & (s["in_view"] == 0)
    ax.scatter(s["l"][out_of_view] * 100, s["d"][out_of_view] * 100, marker="x", c="k", s=40)


def error_against_distance(ax, s, ok, column, unit, ylabel):
    """The mean and 95th percentile of an error (columns COLUMN_mean UNIT and COLUMN_p95 UNIT) against distance."""
    ax.scatter(s["d"][ok] * 100, s[f"{column}_mean{unit}"][ok], s=14, label="mean")
    ax.scatter(s["d"][ok] * 100, s[f"{column}_p95{unit}"][ok], s=14, marker="^", label="95th percentile")
    ax.set_xlabel("d [cm]")
    ax.set_ylabel(ylabel)
    ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    ax.legend()


def main():
    out = Path(sys.argv[1])
    s = np.atleast_1d(np.genfromtxt(out / "scan.csv", delimiter=",", names=True))
    thetas, phis = np.unique(s["theta"]), np.unique(s["phi"])
    fig, axes = viewpoint_grid(thetas, phis)
    for ax, m in viewpoint_cells(axes, s, thetas, phis):
        sc = ax.scatter(s["l"][m] * 100, s["d"][m] * 100, c=s["success_rate"][m], cmap="RdYlGn", vmin=0, vmax=1,
                        s=180, edgecolors="k")
        cross_out_of_view(ax, s, m)
        if "reachable" in s.dtype.names:  # empty (nan) unless the config has a reach: section
            unreachable = m & (s["reachable"] == 0)
            ax.scatter(s["l"][unreachable] * 100, s["d"][unreachable] * 100, marker="s", facecolors="none",
                       edgecolors="k", linewidths=1.5, s=420)
    fig.colorbar(sc, ax=axes, label="success rate (right pose found)", shrink=0.8)
    total = s["found"].sum() / s["trials"].sum()
    reach = ""
    if "reachable" in s.dtype.names and np.isfinite(s["reachable"]).any():
        reach = f"; square: KR120 cannot reach ({int((s['reachable'] == 0).sum())} of {len(s)})"
    fig.suptitle(f"Hole found per viewpoint (cf. paper Fig. 5): {total:.1%} of all frames\n"
                 f"x: hole not wholly in view{reach}", fontsize=10)
    fig.savefig(out / "scan.png", dpi=100)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    ok = s["returned"] > 0
    error_against_distance(a1, s, ok, "pos_err", "_mm", "centre error [mm]")
    error_against_distance(a2, s, ok, "axis_err", "_deg", "axis error [deg]")
    fig.suptitle("Detection error against distance (frames where a pose was returned)")
    fig.tight_layout()
    fig.savefig(out / "scan_errors.png", dpi=100)
    plt.close(fig)
    wrote = "scan.png, scan_errors.png"
    if "right_hole" in s.dtype.names:
        plot_holes(out, s, thetas, phis)
        wrote += ", scan_holes.png"
    print(f"wrote {out}/{wrote}")


# The four verdicts of a trial with priors, and their colours (the majority verdict colours a viewpoint).
VERDICTS = [("right hole", "right_hole", "tab:green"), ("wrong hole", "wrong_hole", "tab:red"),
            ("ambiguous", "ambiguous", "tab:orange"), ("not found", None, "0.6")]


def plot_holes(out, s, thetas, phis):
    """Per viewpoint, the verdict most trials got (right hole, wrong hole, ambiguous, not found), a wrong hole always
    shown: one trial of another hole is the failure that matters."""
    counts = np.stack([s[col] if col else s["trials"] - s["right_hole"] - s["wrong_hole"] - s["ambiguous"]
                       for _, col, _ in VERDICTS], axis=1)
    majority = np.argmax(counts, axis=1)
    majority[s["wrong_hole"] > 0] = 1
    fig, axes = viewpoint_grid(thetas, phis)
    for ax, m in viewpoint_cells(axes, s, thetas, phis):
        for k, (label, _, colour) in enumerate(VERDICTS):
            sel = m & (majority == k)
            ax.scatter(s["l"][sel] * 100, s["d"][sel] * 100, c=colour, s=180, edgecolors="k",
                       label=label if ax is axes[0][0] else None)
        cross_out_of_view(ax, s, m)
    fig.legend(loc="lower center", ncol=4, fontsize=9)
    totals = counts.sum(axis=0)
    summary = ", ".join(f"{label} {int(n)}" for (label, _, _), n in zip(VERDICTS, totals))
    fig.suptitle(f"The target among the part's holes, per viewpoint (most trials' verdict; red: any wrong hole)\n"
                 f"{summary} of {int(s['trials'].sum())} frames; x: target not wholly in view", fontsize=10)
    fig.savefig(out / "scan_holes.png", dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main()
