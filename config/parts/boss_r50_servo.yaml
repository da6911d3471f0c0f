# SPDX-License-Identifier: GPL-2.0-or-later
# boss_r50: cylindrical boss R50, D20 bore 30 deep tilted 15 deg off the normal (about y_p), 1 x 45 deg chamfer.
# Written by scripts/make_parts.py (edit the script, not this file); the mesh boss_r50.stl is written by the build.
# Part frame p: front face at z_p = 0, material at z_p > 0, y_p down; hole lists in millimetres (docs/parts.md).
# p2pvs servo config/parts/boss_r50_servo.yaml --out out/boss_r50_servo
# p2pvs campaign config/parts/boss_r50_servo.yaml --out out/boss_r50_campaign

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
camera: {type: d435, search_window: 1.5}  # the face curves: docs/parts.md#the-bosss-bore-axis
scene:
  part:
    mesh: boss_r50.stl          # beside this file
    unit: mm
    pose: [0, 0, 0, 0, 0, 0]  # wMp: the part in the world (m, deg; R = Rz(a) Ry(b) Rx(c))
    target: bore
    holes:                    # the part frame, mm; chamfer [width, depth]
      bore:
        at: [0.0, 0.0, 0.0]
        axis: [0.258819045103, 0.0, 0.965925826289]
        diameter: 20.0
        depth: 30.0
        through: false
        chamfer: [1.0, 1.0]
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
