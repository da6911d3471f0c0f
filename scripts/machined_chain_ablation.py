#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The whole chain on machined metal, one artefact at a time (docs/breakmap.md#the-whole-chain-on-machined-metal).

    python3 scripts/machined_chain_ablation.py --out DIR [--exe build/src/app/p2pvs] [--configs-only] [NAME ...]

Writes DIR/NAME.yaml, config/insertion_chain_machined.yaml with artefacts taken out: `all` (as shipped), `no_X`
(X out), `only_X` (X alone), `pair_X_Y` (X and Y alone), `none` (none), X among smear (edge_smearing), flying
(flying_fraction), step (disparity_step), angle (angle_noise), material (machined -> matte), chamfer (the 1 mm
chamfer). Unless --configs-only, runs `p2pvs servo DIR/NAME.yaml --out DIR/NAME --no-plots` for each NAME given (all
of the singles when none is) and prints final_lateral_mm, final_axis_deg and insertion.start_lateral_mm. Run from the
repository's root. Plain python3.
"""
import argparse
import itertools
import json
import os
import re
import subprocess

ARTEFACTS = ['smear', 'flying', 'step', 'angle', 'material', 'chamfer']


def variant(base, drop):
    t = base.replace('config: kr120r2500pro.yaml', 'config: ' + os.path.abspath('config/kr120r2500pro.yaml'))
    if 'smear' in drop:
        t = t.replace('edge_smearing: true', 'edge_smearing: false')
    if 'flying' in drop:
        t = t.replace('flying_fraction: 0.1 ', 'flying_fraction: 0.0 ')
    if 'step' in drop:
        t = re.sub(r'\n  disparity_step: 0.03125[^\n]*', '', t)
    if 'angle' in drop:
        t = re.sub(r'\n  angle_noise: nguyen[^\n]*', '', t)
    if 'material' in drop:
        t = t.replace('material: machined ', 'material: matte ')
    if 'chamfer' in drop:
        t = re.sub(r'\n  hole:\n    chamfer: \{width: 0.001, angle: 45\}[^\n]*', '', t)
    return t


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', required=True)
    ap.add_argument('--exe', default='build/src/app/p2pvs')
    ap.add_argument('--configs-only', action='store_true')
    ap.add_argument('names', nargs='*')
    a = ap.parse_args()
    base = open('config/insertion_chain_machined.yaml').read()
    variants = {'all': variant(base, set())}
    for x in ARTEFACTS:
        variants['no_' + x] = variant(base, {x})
    for x in ARTEFACTS:
        variants['only_' + x] = variant(base, set(ARTEFACTS) - {x})
    for x, y in itertools.combinations(ARTEFACTS, 2):
        variants['pair_%s_%s' % (x, y)] = variant(base, set(ARTEFACTS) - {x, y})
    variants['none'] = variant(base, set(ARTEFACTS))
    os.makedirs(a.out, exist_ok=True)
    for name, text in variants.items():
        with open(os.path.join(a.out, name + '.yaml'), 'w') as f:
            f.write(text)
    if a.configs_only:
        return
    names = a.names or [n for n in variants if not n.startswith('pair_')]
    for name in names:
        d = os.path.join(a.out, name)
        subprocess.run(['nice', '-n', '10', a.exe, 'servo', d + '.yaml', '--out', d, '--no-plots'],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        try:
            with open(os.path.join(d, 'summary.json')) as f:
                s = json.load(f)
            print('%s\t%.3f\t%.4f\t%.3f' % (name, s['final_lateral_mm'], s['final_axis_deg'],
                                            s['insertion']['start_lateral_mm']), flush=True)
        except (OSError, KeyError, ValueError) as e:
            print('%s\tfailed: %s' % (name, e), flush=True)


if __name__ == '__main__':
    main()
