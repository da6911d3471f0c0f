#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The servo's hole estimate against the simulator's truth, from a run's log.csv (p2pvs servo --out RUN).

    python3 scripts/chain_truth.py RUN [RUN ...] [--from T0] [--to T1]

For each RUN/log.csv, the mean over the cycles with T0 <= t <= T1 and a measurement (a row repeating the row
before's mx..mc exactly counted once) of the rotation taking the true axis z_h (from x..c, the true cMh) to
the estimated one (from mx..mc), as its components about the camera's x, y, z (deg, z_true x z_est, small
angles), its size, and the mean of the estimated mouth minus the true one (mm, camera frame). With
`measurement.filter: none` the estimate is each frame's own detection; with `fused`, the filter's. Plain python3.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from part_chain import rot  # noqa: E402  (one Rz Ry Rx for both scripts)


def axis_of(R):
    return [R[0][2], R[1][2], R[2][2]]


def cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def summarise(path, t0, t1):
    sums, n, previous = [0.0] * 6, 0, None
    with open(path) as f:
        for r in csv.DictReader(f):
            t = float(r["t"])
            if r["mx"] == "" or t < t0 or t > t1:
                continue
            est = tuple(float(r["m" + k]) for k in "xyzabc")
            if est == previous:
                continue
            previous = est
            true = [float(r[k]) for k in "xyzabc"]
            w = cross(axis_of(rot(*true[3:])), axis_of(rot(*est[3:])))
            for i in range(3):
                sums[i] += math.degrees(w[i])
                sums[3 + i] += 1e3 * (est[i] - true[i])
            n += 1
    return n, [s / n for s in sums] if n else None


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--from", dest="t0", type=float, default=0.0, help="s (default 0)")
    ap.add_argument("--to", dest="t1", type=float, default=math.inf, help="s (default: the end)")
    args = ap.parse_args(argv[1:])
    print("%-30s %6s %9s %9s %9s %8s %9s %9s %9s" % ("run", "samples", "rx_deg", "ry_deg", "rz_deg", "|r|_deg",
                                                     "dx_mm", "dy_mm", "dz_mm"))
    for run in args.runs:
        path = os.path.join(run, "log.csv")
        try:
            n, m = summarise(path, args.t0, args.t1)
        except (OSError, KeyError, ValueError) as e:
            print("%s: expected a servo log.csv with the true pose x..c and the estimate mx..mc: %s" % (path, e),
                  file=sys.stderr)
            return 2
        if not m:
            print("%-30s %6d  (no measurement in the interval)" % (run, n))
            continue
        print("%-30s %6d %+9.4f %+9.4f %+9.4f %8.4f %+9.3f %+9.3f %+9.3f" %
              (run, n, m[0], m[1], m[2], math.hypot(m[0], m[1]), m[3], m[4], m[5]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
