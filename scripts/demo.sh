#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Installs the Debian packages, builds p2pvs and runs the paper's experiment into ${OUT:-out/paper}.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${P2PVS_SKIP_INSTALL:-0}" != 1 ]; then bash scripts/install-deps.sh; fi
bash scripts/build.sh
OUT=${OUT:-out/paper}
"${BUILD_DIR:-build}/src/app/p2pvs" servo config/paper_experiment.yaml --out "$OUT"
echo "results in $OUT: log.csv, summary.json, errors.png, translations.png, rotations.png, speeds.png"
