# SPDX-License-Identifier: GPL-2.0-or-later
# flange: blind flange DN100 PN16 (EN 1092-1): D220 x 20, 8 x D18 through on PCD 180, central D50 blind bore 12 deep, 1 x 45 deg chamfer.
# Written by scripts/make_parts.py (edit the script, not this file); the mesh flange.stl is written by the build.
# Part frame p: front face at z_p = 0, material at z_p > 0, y_p down; hole lists in millimetres (docs/parts.md).
# The whole chain on one hole:   p2pvs servo config/parts/flange_chain.yaml --out out/flange_chain
# on each hole of the part:      python3 scripts/part_chain.py config/parts/flange_chain.yaml --out out/flange_chain

duration: 10.0
start_delay: 1.0
tolerance: 0.0001
axis_length: 0.1
seed: 1
servo:
  form: pseudo_inverse_tool
  tau: 0.004
  v_max: 0.05
  w_max: 40.0
  saturation: {type: acceleration, a_max: 1.0, alpha_max: 100.0, gain_t: 10.0, gain_r: 10.0}
poses:
  initial_cMh: [0.03, 0.12, 0.5, 0, 6, 4]   # the target seen from the camera at the start (0.5 m away)
  desired_cMh: [0, 0.15, 0.4, 0, 0, 0]      # the stand-off: 0.4 m in front of the target's mouth
  cMt: [0, 0.15, 0, 0, 0, 0]                # the tool on the camera's side, its axis 0.15 m beside the optical axis
robot:
  type: kr120
  config: ../kr120r2500pro.yaml
camera:
  type: d435
  search_window: 5          # hole diameters (3 by default): the part's edge in a bolt's window tilts its wall (docs/parts.md)
measurement:
  filter: fused
fixture:                    # the part is believed a little off where it is; the detector is told its holes
  error_mm: [2, -3, 1]
  error_deg: [0.3, -0.2, 0.5]
  tolerance_mm: 5
  tolerance_deg: 1
scene:
  part:
    mesh: flange.stl          # beside this file
    unit: mm
    pose: [2.2, 0, 0.6, -90, 0, -90]  # wMp: the part in the world (m, deg; R = Rz(a) Ry(b) Rx(c))
    target: bolt1
    holes:                    # the part frame, mm; chamfer [width, depth]
      centre:
        at: [0.0, 0.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 50.0
        depth: 12.0
        through: false
        chamfer: [1.0, 1.0]
      bolt1:
        at: [90.0, 0.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
      bolt2:
        at: [63.639610306789, 63.639610306789, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
      bolt3:
        at: [0.0, 90.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
      bolt4:
        at: [-63.639610306789, 63.639610306789, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
      bolt5:
        at: [-90.0, 0.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
      bolt6:
        at: [-63.639610306789, -63.639610306789, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
      bolt7:
        at: [0.0, -90.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
      bolt8:
        at: [63.639610306789, -63.639610306789, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 18.0
        depth: 20.0
        through: true
        chamfer: [0.0, 0.0]
  floor: {enabled: false}  # seen through the through bolt holes the floor defeats the detector (docs/parts.md)
