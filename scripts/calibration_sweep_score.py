#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Scores the runs of scripts/calibration_sweep.sh: the recovered eMc (calib/eMc.yaml) against the simulator's true
mount (data/eMc_true.yaml), per target and robot: median and 95th percentile of the translation (mm) and rotation
(deg) errors, and in how many runs the truth lies inside the calibration's 95% region (calib/calibration.json's
covariance, delta^T S^+ delta < chi2(6, 0.95) = 12.59; with --robot-accuracy also the bootstrap's alone), the
reported flange poses' error (data/truth.yaml: the robot's accuracy, RMS over the stations) and the views flagged
outlier_pose."""
import glob
import json
import math
import os
import sys

import yaml


def pose_vector(path):
    d = yaml.safe_load(open(path))['data']
    return [float(r[0]) if isinstance(r, list) else float(r) for r in d]


def rotation(tu):
    th = math.sqrt(sum(x * x for x in tu))
    if th < 1e-12:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    u = [x / th for x in tu]
    c, s, v = math.cos(th), math.sin(th), 1 - math.cos(th)
    x, y, z = u
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v]]


def thetau(R):
    c = max(-1.0, min(1.0, (R[0][0] + R[1][1] + R[2][2] - 1) / 2))
    th = math.acos(c)
    if th < 1e-12:
        return [0.0, 0.0, 0.0]
    k = th / (2 * math.sin(th))
    return [k * (R[2][1] - R[1][2]), k * (R[0][2] - R[2][0]), k * (R[1][0] - R[0][1])]


def mat_t_mul(A, B):  # A^T B
    return [[sum(A[k][i] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def pinv_quadratic(S, d):
    """d^T S^+ d by Gauss-Jordan on S (symmetric positive definite from a bootstrap)."""
    n = len(d)
    M = [list(S[i]) + [d[i]] for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        if abs(M[p][c]) < 1e-30:
            return float('inf')
        M[c], M[p] = M[p], M[c]
        for r in range(n):
            if r != c:
                f = M[r][c] / M[c][c]
                M[r] = [a - f * b for a, b in zip(M[r], M[c])]
    x = [M[i][n] / M[i][i] for i in range(n)]
    return sum(a * b for a, b in zip(d, x))


def percentile(v, q):
    v = sorted(v)
    if not v:
        return float('nan')
    k = (len(v) - 1) * q
    f = math.floor(k)
    return v[f] + (v[min(f + 1, len(v) - 1)] - v[f]) * (k - f)


def main(out, accuracy_scale=None):
    groups = {}
    for run in sorted(glob.glob(os.path.join(out, '*_*_*'))):
        est, true = os.path.join(run, 'calib', 'eMc.yaml'), os.path.join(run, 'data', 'eMc_true.yaml')
        name = os.path.basename(run)
        key = name.rsplit('_', 1)[0]
        g = groups.setdefault(key, {'t': [], 'r': [], 'inside': 0, 'with_region': 0, 'failed': 0, 'fmm': [], 'fdeg': [],
                                    'boot_inside': 0, 'with_boot': 0, 'flagged': [], 'views': 0})
        tr = os.path.join(run, 'data', 'truth.yaml')
        if os.path.exists(tr):
            for p in yaml.safe_load(open(tr))['poses']:
                g['fmm'].append(p['flange_error_mm'])
                g['fdeg'].append(p['flange_error_deg'])
        if not (os.path.exists(est) and os.path.exists(true)):
            g['failed'] += 1
            continue
        pe, pt = pose_vector(est), pose_vector(true)
        Re, Rt = rotation(pe[3:]), rotation(pt[3:])
        dt = [pt[i] - pe[i] for i in range(3)]
        dr = thetau(mat_t_mul(Re, Rt))
        g['t'].append(1e3 * math.sqrt(sum(x * x for x in dt)))
        g['r'].append(math.degrees(math.sqrt(sum(x * x for x in dr))))
        js = os.path.join(run, 'calib', 'calibration.json')
        if os.path.exists(js):
            j = json.load(open(js))
            S = j.get('uncertainty', {}).get('covariance')
            ra = j.get('uncertainty', {}).get('robot_accuracy')
            if S and ra and accuracy_scale is not None:
                # The region had the robot's accuracy been stated K times what it was: the systematic term scales
                # with its square.
                B, Y = ra['bootstrap_covariance'], ra['systematic_covariance']
                S = [[B[a][b] + accuracy_scale ** 2 * Y[a][b] for b in range(6)] for a in range(6)]
            if S:
                g['with_region'] += 1
                g['inside'] += pinv_quadratic(S, dt + dr) < 12.59
            # With --robot-accuracy the bootstrap's own covariance is kept beside the total.
            B = j.get('uncertainty', {}).get('robot_accuracy', {}).get('bootstrap_covariance') or S
            if B:
                g['with_boot'] += 1
                g['boot_inside'] += pinv_quadratic(B, dt + dr) < 12.59
            per = j.get('residuals', {}).get('per_pose', [])
            g['views'] += len(per)
            g['flagged'] += ['%s:%d' % (name.rsplit('_', 1)[1], p['index']) for p in per if p.get('outlier')]
    print('| target, robot | runs | eMc translation error median / p95 (mm) | rotation median / p95 (deg) | '
          'truth in the 95% region | in the bootstrap\'s alone | reported flange off the true, median / max / RMS '
          '(mm; deg) | views flagged outlier_pose (seed:index) |')
    print('|---|---|---|---|---|---|---|---|')
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v)) if v else 0.0
    for key, g in sorted(groups.items()):
        print('| %s | %d (%d failed) | %.3f / %.3f | %.4f / %.4f | %d of %d | %d of %d | '
              '%.3f / %.3f / %.3f; %.4f / %.4f / %.4f | %d of %d %s |' %
              (key, len(g['t']), g['failed'], percentile(g['t'], 0.5), percentile(g['t'], 0.95),
               percentile(g['r'], 0.5), percentile(g['r'], 0.95), g['inside'], g['with_region'], g['boot_inside'],
               g['with_boot'], percentile(g['fmm'], 0.5), max(g['fmm'] or [0]), rms(g['fmm']),
               percentile(g['fdeg'], 0.5), max(g['fdeg'] or [0]), rms(g['fdeg']), len(g['flagged']), g['views'],
               ' '.join(g['flagged'])))


def seeds_csv(out, path):
    """One row per run: the error, the reported 95% semi-axes, delta^T S^+ delta of the truth against the reported
    covariance and the bootstrap's alone, the largest plain leave-one-out ratio of a view and the largest ratio the
    outlier rule decides by (the smaller of the plain and the noise-normalised one), and the views flagged."""
    rows = []
    for run in glob.glob(os.path.join(out, '*_*_*')):
        key, seed = os.path.basename(run).rsplit('_', 1)
        est, true = os.path.join(run, 'calib', 'eMc.yaml'), os.path.join(run, 'data', 'eMc_true.yaml')
        if not (os.path.exists(est) and os.path.exists(true)):
            continue
        pe, pt = pose_vector(est), pose_vector(true)
        dt = [pt[i] - pe[i] for i in range(3)]
        dr = thetau(mat_t_mul(rotation(pe[3:]), rotation(pt[3:])))
        j = json.load(open(os.path.join(run, 'calib', 'calibration.json')))
        u = j['uncertainty']
        B = u.get('robot_accuracy', {}).get('bootstrap_covariance') or u['covariance']
        per = j['residuals']['per_pose']
        nz = lambda x: x if x is not None else 0.0
        rule = max(max(min(nz(p['loo_rotation_ratio']), nz(p['noise_rotation_ratio'])),
                       min(nz(p['loo_translation_ratio']), nz(p['noise_translation_ratio']))) for p in per)
        plain = max(max(nz(p['loo_rotation_ratio']), nz(p['loo_translation_ratio'])) for p in per)
        rows.append((key, int(seed), 1e3 * math.sqrt(sum(x * x for x in dt)),
                     math.degrees(math.sqrt(sum(x * x for x in dr))), u['translation_95_mm'], u['rotation_95_deg'],
                     pinv_quadratic(u['covariance'], dt + dr), pinv_quadratic(B, dt + dr), plain, rule,
                     sum(1 for p in per if p['outlier'])))
    rows.sort()
    with open(path, 'w') as f:
        f.write('target_robot,seed,error_mm,error_deg,region95_mm,region95_deg,m2_reported,m2_bootstrap_alone,'
                'max_loo_ratio,max_rule_ratio,flagged\n')
        for r in rows:
            f.write('%s,%d,%.4f,%.5f,%.4f,%.5f,%.3f,%.3f,%.3f,%.3f,%d\n' % r)


def kuka(v):
    """[x, y, z, a, b, c] (m, deg; R = Rz(a) Ry(b) Rx(c)) as (R, t)."""
    a, b, c = (math.radians(x) for x in v[3:])
    ca, sa, cb, sb, cc, sc = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(c), math.sin(c)
    R = [[ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc],
         [sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc],
         [-sb, cb * sc, cb * cc]]
    return R, list(v[:3])


def compose(A, B):
    (Ra, ta), (Rb, tb) = A, B
    R = [[sum(Ra[i][k] * Rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return R, [sum(Ra[i][k] * tb[k] for k in range(3)) + ta[i] for i in range(3)]


def inverse(A):
    R, t = A
    Rt = [[R[j][i] for j in range(3)] for i in range(3)]
    return Rt, [-sum(Rt[i][k] * t[k] for k in range(3)) for i in range(3)]


def cholesky(S):
    n = len(S)
    L = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for j in range(i + 1):
            v = S[i][j] - sum(L[i][k] * L[j][k] for k in range(j))
            L[i][j] = math.sqrt(max(v, 0.0)) if i == j else (v / L[j][j] if L[j][j] > 0 else 0.0)
    return L


def alignment(calib, data, stand_off, samples=20000):
    """The tool's final true alignment that the calibration's reported uncertainty admits: the truth drawn as
    eMc (+) delta, delta ~ N(0, covariance); the servo then leaves the tool at tMh = true_cMt^-1 cMt tMh* with
    tMh* = (0, 0, stand_off); lateral |(dx, dy)| and axis tilt. Prints the 95th percentiles and the largest over the
    6-D 95% ellipsoid's surface, beside the true mount's own cost (data/truth.yaml's eMc_true)."""
    import random
    j = json.load(open(os.path.join(calib, 'calibration.json')))
    eMc = kuka(j['eMc']['kuka'])
    eMt = kuka(j['tool_eMt'])
    S = j['uncertainty']['covariance']
    goal = ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0.0, 0.0, stand_off])

    def cost(true_eMc):
        # tMh = true_cMt^-1 cMt tMh* = eMt^-1 true_eMc eMc^-1 eMt tMh*
        T = compose(compose(compose(compose(inverse(eMt), true_eMc), inverse(eMc)), eMt), goal)
        R, t = T
        lateral = 1e3 * math.hypot(t[0], t[1])
        axis = math.degrees(math.acos(max(-1.0, min(1.0, R[2][2]))))
        return lateral, axis

    def perturbed(d):
        R, t = eMc
        Rd = rotation(d[3:])
        return [[sum(R[i][k] * Rd[k][j] for k in range(3)) for j in range(3)] for i in range(3)], \
            [t[i] + d[i] for i in range(3)]

    L = cholesky(S)
    rng = random.Random(1)
    lat, ax, lat_max, ax_max = [], [], 0.0, 0.0
    for _ in range(samples):
        z = [rng.gauss(0, 1) for _ in range(6)]
        d = [sum(L[i][k] * z[k] for k in range(6)) for i in range(6)]
        a, b = cost(perturbed(d))
        lat.append(a)
        ax.append(b)
        n = math.sqrt(sum(x * x for x in z))
        a, b = cost(perturbed([math.sqrt(12.59) * x / n for x in d]))
        lat_max, ax_max = max(lat_max, a), max(ax_max, b)
    truth = yaml.safe_load(open(os.path.join(data, 'truth.yaml')))['eMc_true']
    tl, ta = cost(kuka(truth))
    pe, pt = j['eMc']['kuka'], truth
    Re, Rt = kuka(pe)[0], kuka(pt)[0]
    dt = [pt[i] - pe[i] for i in range(3)]
    dr = thetau(mat_t_mul(Re, Rt))
    print('reported uncertainty (%s): the final true lateral error, 95th percentile %.3f mm (largest on the 95%% '
          'region %.3f mm); axis %.4f deg (%.4f deg)' % (j['uncertainty']['method'], percentile(lat, 0.95), lat_max,
                                                         percentile(ax, 0.95), ax_max))
    print('the true mount: lateral %.3f mm, axis %.4f deg; delta^T S^-1 delta = %.2f (inside the 95%% region below '
          '12.59)' % (tl, ta, pinv_quadratic(S, dt + dr)))


if __name__ == '__main__':
    if len(sys.argv) > 1 and sys.argv[1] == '--alignment':
        # --alignment CALIB_DIR DATA_DIR [STAND_OFF_M]: a calibration with --tool, its dataset (truth.yaml).
        alignment(sys.argv[2], sys.argv[3], float(sys.argv[4]) if len(sys.argv) > 4 else 0.6)
    else:
        # SWEEP [--accuracy-scale K]: K scales the stated robot accuracy of the runs that have one.
        args = sys.argv[1:]
        scale = None
        if '--accuracy-scale' in args:
            k = args.index('--accuracy-scale')
            scale = float(args[k + 1])
            del args[k:k + 2]
        if '--csv' in args:  # SWEEP --csv FILE: the runs one by one (docs/calibration/sweep_seeds.csv)
            k = args.index('--csv')
            seeds_csv(args[0], args[k + 1])
        else:
            main(args[0] if args else 'sweep', scale)
