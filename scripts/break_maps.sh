#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The break maps of docs/breakmap.md: config/break_map.yaml for each finish (matte, bead_blasted, machined), without
# and with a 1 x 45 deg chamfer, then the six side by side in OUT/breakmaps.png. Each map is resumable on its own:
# run the script again after a stop and it continues (p2pvs scan --resume) where a map's breakmap.csv is unfinished.
#   scripts/break_maps.sh [OUT (default out/breakmaps)] [THREADS (default 1)]
#   TRIALS=N      trials per cell (default: the config's 20)
#   ANGLES="[0, 40, 10]"   the view_angle axis (default: the config's [0, 45, 5])
#   MATERIALS="matte"      the finishes to map (default: matte bead_blasted machined)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-out/breakmaps}
THREADS=${2:-1}
P2PVS=${P2PVS:-build/src/app/p2pvs}
mkdir -p "$OUT"
maps=()
for material in ${MATERIALS:-matte bead_blasted machined}; do
  for chamfer in 0 0.001; do
    name=${material}_chamfer${chamfer}
    cfg="$OUT/$name.yaml"
    sed -e "s/material: matte /material: $material /" -e "s/chamfer: {width: 0,/chamfer: {width: $chamfer,/" \
      -e "s/trials: 20 /trials: ${TRIALS:-20} /" -e "s/view_angle: \[0, 45, 5\]/view_angle: ${ANGLES:-[0, 45, 5]}/" \
      config/break_map.yaml > "$cfg"
    grep -q "material: $material " "$cfg" && grep -q "width: $chamfer," "$cfg"
    resume=()
    if [ -f "$OUT/$name/provenance.json" ] && ! grep -q . "$OUT/$name/breakmap.png" 2>/dev/null; then resume=(--resume); fi
    if [ ! -f "$OUT/$name/breakmap.png" ]; then
      "$P2PVS" scan "$cfg" --out "$OUT/$name" --threads "$THREADS" --no-plots "${resume[@]}"
      /usr/bin/python3 scripts/plot_break_map.py "$OUT/$name" "$material, chamfer ${chamfer} m"
    fi
    maps+=("$OUT/$name:$material, chamfer $chamfer m")
  done
done
/usr/bin/python3 scripts/plot_break_map.py --grid "$OUT/breakmaps.png" "${maps[@]}"
