#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The whole chain on each hole of a part in turn: `p2pvs servo` once per declared hole, that hole the target.

    python3 scripts/part_chain.py CONFIG --out DIR [--holes a,b,...] [--p2pvs BIN] [--seed N]

CONFIG is a servo config with a `scene.part` section (config/parts/flange_chain.yaml: the KR120, the D435, the fused
filter, the acceleration policy). For each hole (default: every declared one, in the config's order) DIR/<hole>/
gets the config with `target: <hole>` (its relative paths made absolute) and the run's output. Each run is judged
by the simulator's truth (summary.json): aligned with the target within 0.1 mm laterally and 0.05 deg, and under
0.1 mm within 1.5x its time-optimal bound (docs/policies.md; the same bound as test/app_full/test_full_loop_starts):

    bound = max((travel - tol) / v_max + v_max / a_max,  turn / w_max + w_max / alpha_max)

with the tool's straight-line travel and turn from its start to its goal. DIR/chain.csv has one row per hole; the
exit code is 0 when every hole passes, 1 when one does not, 2 on bad input.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import yaml

LATERAL_MM = 0.1
AXIS_DEG = 0.05
TOLERANCE = 1e-4
BOUND_FACTOR = 1.5


def rot(a, b, c):
    """R = Rz(a) Ry(b) Rx(c), degrees (KUKA's convention)."""
    a, b, c = (math.radians(v) for v in (a, b, c))
    ca, sa, cb, sb, cc, sc = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(c), math.sin(c)
    return [[ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc],
            [sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc],
            [-sb, cb * sc, cb * cc]]


def pose(p):
    return rot(p[3], p[4], p[5]), list(p[:3])


def mul(A, B):
    (Ra, ta), (Rb, tb) = A, B
    R = [[sum(Ra[i][k] * Rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    t = [sum(Ra[i][k] * tb[k] for k in range(3)) + ta[i] for i in range(3)]
    return R, t


def inv(A):
    R, t = A
    Rt = [[R[j][i] for j in range(3)] for i in range(3)]
    return Rt, [-sum(Rt[i][k] * t[k] for k in range(3)) for i in range(3)]


def angle(R):
    return math.acos(max(-1.0, min(1.0, (R[0][0] + R[1][1] + R[2][2] - 1) / 2)))


def time_optimal_bound(cfg, tolerance):
    """The tool from wMh cMh0^-1 cMt to wMh cMh*^-1 cMt: the same in any hole frame, so wMh drops out."""
    poses = cfg["poses"]
    cMt = pose(poses["cMt"])
    t0 = mul(inv(pose(poses["initial_cMh"])), cMt)
    t1 = mul(inv(pose(poses["desired_cMh"])), cMt)
    travel = math.dist(t0[1], t1[1])
    turn = angle(mul(inv(t0), t1)[0])
    servo = cfg["servo"]
    sat = servo["saturation"]
    if not isinstance(sat, dict) or sat.get("type") != "acceleration":
        raise ValueError("servo.saturation: expected the acceleration policy (its a_max sets the bound)")
    v, w = servo.get("v_max", 0.05), math.radians(servo.get("w_max", 40.0))
    a, alpha = sat.get("a_max", 1.0), math.radians(sat.get("alpha_max", 100.0))
    return max(max(0.0, travel - tolerance) / v + v / a, turn / w + w / alpha), travel, math.degrees(turn)


def absolute(cfg, base):
    """The config's relative paths (the mesh, the robot file) made absolute, for a copy written elsewhere."""
    part = cfg["scene"]["part"]
    part["mesh"] = os.path.normpath(os.path.join(base, part["mesh"]))
    robot = cfg.get("robot")
    if isinstance(robot, dict) and "config" in robot:
        robot["config"] = os.path.normpath(os.path.join(base, robot["config"]))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("config")
    ap.add_argument("--out", required=True)
    ap.add_argument("--holes", help="comma-separated hole names (default: every declared hole)")
    ap.add_argument("--p2pvs", default=os.path.join(os.path.dirname(__file__), "..", "build", "src", "app", "p2pvs"))
    ap.add_argument("--seed", type=int, help="the runs' seed (default: the config's)")
    args = ap.parse_args(argv[1:])
    try:
        with open(args.config) as f:
            cfg = yaml.safe_load(f)
        holes = list(cfg["scene"]["part"]["holes"])
    except (OSError, yaml.YAMLError, KeyError, TypeError) as e:
        print("%s: expected a servo config with scene.part.holes: %s" % (args.config, e), file=sys.stderr)
        return 2
    if not isinstance(cfg["scene"]["part"]["holes"], dict):
        print("%s: key 'scene.part.holes': expected a declared list (not from_mesh)" % args.config, file=sys.stderr)
        return 2
    chosen = args.holes.split(",") if args.holes else holes
    for h in chosen:
        if h not in holes:
            print("%s: --holes: '%s' is not a declared hole (%s)" % (args.config, h, ", ".join(holes)),
                  file=sys.stderr)
            return 2
    try:
        bound, travel, turn = time_optimal_bound(cfg, TOLERANCE)
    except (KeyError, TypeError, ValueError) as e:
        print("%s: %s" % (args.config, e), file=sys.stderr)
        return 2
    absolute(cfg, os.path.dirname(os.path.abspath(args.config)))
    if args.seed is not None:
        cfg["seed"] = args.seed
    os.makedirs(args.out, exist_ok=True)
    rows = []
    print("time-optimal bound to %.1f mm: %.3f s (travel %.4f m, turn %.2f deg); asked: within %.3f s" %
          (1e3 * TOLERANCE, bound, travel, turn, BOUND_FACTOR * bound))
    print("%-8s %-8s %12s %10s %10s %8s %s" % ("hole", "status", "lateral_mm", "axis_deg", "t_0.1mm", "ratio",
                                               "pass"))
    for h in chosen:
        cfg["scene"]["part"]["target"] = h
        out = os.path.join(args.out, h)
        os.makedirs(out, exist_ok=True)
        path = os.path.join(out, "config.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(cfg, f, sort_keys=False)
        run = subprocess.run([args.p2pvs, "servo", path, "--out", out, "--no-plots"], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        with open(os.path.join(out, "servo.txt"), "w") as f:
            f.write(run.stdout)
        try:
            with open(os.path.join(out, "summary.json")) as f:
                s = json.load(f)
        except (OSError, ValueError):
            print("%s: p2pvs servo failed (exit %d):\n%s" % (h, run.returncode, run.stdout), file=sys.stderr)
            rows.append({"hole": h, "status": "no summary", "pass": 0})
            continue
        t01 = next((t for tol, t in s["t_converged_at"].items() if abs(float(tol) - TOLERANCE) < 1e-12), None)
        ok = (s["status"] == "ok" and s["final_lateral_mm"] <= LATERAL_MM and s["final_axis_deg"] <= AXIS_DEG and
              t01 is not None and t01 <= BOUND_FACTOR * bound)
        row = {"hole": h, "status": s["status"], "final_lateral_mm": s["final_lateral_mm"],
               "final_axis_deg": s["final_axis_deg"], "t_0.1mm": t01, "bound": bound,
               "ratio": None if t01 is None else t01 / bound, "pass": int(ok)}
        rows.append(row)
        print("%-8s %-8s %12.4f %10.4f %10s %8s %s" %
              (h, s["status"], s["final_lateral_mm"], s["final_axis_deg"], "-" if t01 is None else "%.3f" % t01,
               "-" if t01 is None else "%.3f" % (t01 / bound), "yes" if ok else "NO"), flush=True)
    with open(os.path.join(args.out, "chain.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["hole", "status", "final_lateral_mm", "final_axis_deg", "t_0.1mm", "bound",
                                          "ratio", "pass"])
        w.writeheader()
        w.writerows(rows)
    passed = sum(r["pass"] for r in rows)
    print("%d of %d holes pass" % (passed, len(rows)))
    return 0 if passed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
