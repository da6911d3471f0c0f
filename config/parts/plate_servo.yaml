# SPDX-License-Identifier: GPL-2.0-or-later
# plate: plate 150 x 100 x 12: D16 and D20 through 30 apart, D16 and D17 through 26 apart.
# Written by scripts/make_parts.py (edit the script, not this file); the mesh plate.stl is written by the build.
# Part frame p: front face at z_p = 0, material at z_p > 0, y_p down; hole lists in millimetres (docs/parts.md).
# p2pvs servo config/parts/plate_servo.yaml --out out/plate_servo
# p2pvs campaign config/parts/plate_servo.yaml --out out/plate_campaign

duration: 6.0               # the time-optimal bound from the campaign's starts is 2 to 3 s (docs/parts.md)
start_delay: 0.5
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
robot: kinematic
camera: d435
scene:
  part:
    mesh: plate.stl          # beside this file
    unit: mm
    pose: [0, 0, 0, 0, 0, 0]  # wMp: the part in the world (m, deg; R = Rz(a) Ry(b) Rx(c))
    target: d17
    holes:                    # the part frame, mm; chamfer [width, depth]
      a16:
        at: [-45.0, -20.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 16.0
        depth: 12.0
        through: true
        chamfer: [0.0, 0.0]
      b20:
        at: [-15.0, -20.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 20.0
        depth: 12.0
        through: true
        chamfer: [0.0, 0.0]
      c16:
        at: [10.0, 20.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 16.0
        depth: 12.0
        through: true
        chamfer: [0.0, 0.0]
      d17:
        at: [36.0, 20.0, 0.0]
        axis: [0.0, 0.0, 1.0]
        diameter: 17.0
        depth: 12.0
        through: true
        chamfer: [0.0, 0.0]
  floor: {enabled: false}  # seen beside the part or through its holes the floor defeats the detector (docs/parts.md)
campaign:
  runs: 100
  seed: 1000
  d: [0.45, 0.55]
  l: [0.0, 0.05]
  theta: [-8, 8]
  phi: [-8, 8]
  fixture_error_mm: 10      # each run's part believed off its true pose by up to +-10 mm along each axis of p
  fixture_error_deg: 3      # and +-3 deg about each; runs.csv gets the drawn error and the hole the tool ended on
