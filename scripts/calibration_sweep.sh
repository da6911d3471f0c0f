#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The simulated hand-eye acceptance sweep (docs/calibration.md, "Capture and calibrate: measured"): for each target
# (AprilTag board, chessboard), each robot (exact, the cell's model error) and each seed, capture a dataset with
# `p2pvs calibrate-capture`, calibrate it with `p2pvs calibrate`, then score the recovered eMc against the
# simulator's true mount (scripts/calibration_sweep_score.py).
#   SEEDS=20           seeds 1 .. SEEDS
#   OUT=sweep          the work folder (one sub-folder per run; existing runs are kept and not redone)
#   POSES=15           stations per dataset
#   CONFIG=config/calibrate_capture.yaml
#   P2PVS=build/src/app/p2pvs       the program that captures
#   P2PVS_CALIBRATE=$P2PVS          the program that calibrates (its `calibrate` command)
#   TARGETS="apriltag_board chessboard"  ERRORS="none cell"
#   REUSE=DIR          take each run's dataset from DIR/<run>/data (an earlier sweep's) instead of capturing it
#   CALIBRATE_ARGS=""  extra arguments of `p2pvs calibrate` for the model-error runs (ERRORS=cell), e.g.
#                      "--robot-accuracy 0.74,0.095" (the cell's robot, docs/calibration.md)
set -euo pipefail
cd "$(dirname "$0")/.."
SEEDS=${SEEDS:-20}
OUT=${OUT:-sweep}
POSES=${POSES:-15}
CONFIG=${CONFIG:-config/calibrate_capture.yaml}
P2PVS=${P2PVS:-build/src/app/p2pvs}
P2PVS_CALIBRATE=${P2PVS_CALIBRATE:-$P2PVS}
TARGETS=${TARGETS:-apriltag_board chessboard}
ERRORS=${ERRORS:-none cell}
mkdir -p "$OUT"
cell_dir=$(cd "$(dirname "$CONFIG")" && pwd)
# Seed by seed, so that a sweep cut short has every target and robot at the same number of seeds.
for seed in $(seq 1 "$SEEDS"); do
  for target in $TARGETS; do
    for error in $ERRORS; do
      run="$OUT/${target}_${error}_${seed}"
      if [ -f "$run/calib/eMc.yaml" ]; then continue; fi
      rm -rf "$run"
      mkdir -p "$run"
      # The shipped config with this run's seed, target, robot and pose count; the cell path made absolute.
      python3 - "$CONFIG" "$run/capture.yaml" "$target" "$error" "$seed" "$POSES" "$cell_dir" <<'PY'
import sys, yaml
src, dst, target, error, seed, poses, cell_dir = sys.argv[1:]
c = yaml.safe_load(open(src))
c['cell'] = cell_dir + '/' + c['cell']
c['model_error'] = error
c['seed'] = int(seed)
c.setdefault('plan', {})['poses'] = int(poses)
if target == 'chessboard':
    c['target'] = {'type': 'chessboard', 'cols': 9, 'rows': 6, 'square': 0.03, 'margin': 1}
else:
    c['target'] = {'type': 'apriltag_board', 'cols': 4, 'rows': 3, 'tag_size': 0.06, 'gap': 2, 'margin': 2,
                   'first_id': 0}
yaml.safe_dump(c, open(dst, 'w'), sort_keys=False)
PY
      echo "== $run" >&2
      if [ -n "${REUSE:-}" ]; then
        ln -s "$(cd "$REUSE/${target}_${error}_${seed}/data" && pwd)" "$run/data"
      else
        "$P2PVS" calibrate-capture "$run/capture.yaml" --out "$run/data" > "$run/capture.log" 2>&1
      fi
      extra=()
      if [ "$error" = cell ]; then read -r -a extra <<< "${CALIBRATE_ARGS:-}"; fi
      "$P2PVS_CALIBRATE" calibrate "$run/data" --out "$run/calib" --seed "$seed" --no-plots "${extra[@]}" \
        > "$run/calibrate.log" 2>&1 || echo "   calibrate failed: $run/calibrate.log" >&2
    done
  done
done
python3 scripts/calibration_sweep_score.py "$OUT"
