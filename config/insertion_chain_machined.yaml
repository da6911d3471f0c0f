# SPDX-License-Identifier: GPL-2.0-or-later
# The whole chain on machined metal (issue 24, acceptance 4; docs/breakmap.md#the-whole-chain-on-machined-metal):
# config/insertion_chain.yaml with the break map's D435 artefacts (config/break_map.yaml: fattening 1 px, flying
# pixels on 10% of the edge pixels, the 1/32 px disparity step, Nguyen's incidence term), a machined wall and bore
# (docs/d435.md#materials) and a 1 x 45 deg chamfer on the mouth, declared to the detector.
#   p2pvs servo config/insertion_chain_machined.yaml --out out/machined_servo
#   p2pvs insertion-campaign config/insertion_chain_machined.yaml --chain 100 --out out/machined_chain
# Units: metres, seconds, degrees, newtons. Poses are [x, y, z, a, b, c] with R = Rz(a) Ry(b) Rx(c).

duration: 20.0       # s of servo, then the insertion phase
start_delay: 4.0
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
  initial_cMh: [0.11, 0.005, 0.9, 0, 8, 27]
  desired_cMh: [0, 0.15, 0.6, 0, 0, 0]   # the stand-off: 0.6 m in front of the mouth
  cMt: [0, 0.15, 0, 0, 0, 0]             # the tool frame t: the peg's tip, on its axis
  wMh: [2.4, 0, 0.6, -90, 0, -90]

robot:
  type: kr120
  config: kr120r2500pro.yaml
  model_error:                 # an uncalibrated arm: 1-3 mm off in a blind move (docs/insertion.md)
    joint_offsets_deg: [0.02, -0.02, 0.02, -0.03, 0.03, -0.03]
    origin_errors_mm: {A2: [0.3, 0, 0], A3: [0.5, 0, 0.2], A4: [-0.4, 0, 0.2]}
    joint_compliance: [1.0e-7, 2.0e-7, 2.0e-7, 1.0e-6, 1.0e-6, 1.0e-6]   # rad/(N m): sag under gravity
camera:                      # the rendered D435 and the hole detector: the whole chain
  type: d435
  edge_smearing: true          # foreground fattening, 1 px (assumed, as in config/break_map.yaml)
  smear_radius: 1
  flying_fraction: 0.1         # a tenth of the edge pixels fly (assumed)
  disparity_step: 0.03125      # the D4's 1/32 px subpixel step
  angle_noise: nguyen          # the axial noise's incidence term

scene:
  wall:
    material: machined         # the wall's face, and the bore's and the chamfer's (docs/d435.md#materials)
  hole:
    chamfer: {width: 0.001, angle: 45}   # a 1 x 45 deg chamfer on the mouth, declared to the detector

insertion:
  strategy: compliant          # feed | servo_then_feed | compliant | spiral (each with its options)
  approach: servo              # servo | feed_forward (blind, by the nominal kinematics and the world model's wMh)
  depth: 0.03                  # m, target depth of the tip below the mouth
  approach_speed: 0.05         # m/s to slowdown_gap before the estimated mouth
  insert_speed: 0.01           # m/s from there on
  slowdown_gap: 0.01
  contact_zone: 0.005          # m: the contact simulation starts 5 mm before the wall, once the arm has slowed
  warn_force: 40               # N
  stop_force: 120              # N
  stop_torque: 10              # N m
  timeout: 25                  # s of the phase
  retract_distance: 0.02       # m out of the mouth
  tool: {diameter: 0.0495, length: 0.15, tip_radius: 0.002, mass: 1.0}
  bore: {diameter: 0.05, depth: 0.15, chamfer_width: 0.001, chamfer_depth: 0.001, edge_radius: 0.0005}
  contact: {modulus: 2.0e10, dissipation: 1.0, mu_static: 0.3, mu_dynamic: 0.3, transition_velocity: 0.001}
  wrist:                       # an RCC: soft in tilt and across, its centre at the tip
    stiffness: [1000, 1000, 1000, 20000, 20000, 20000]   # N m/rad, N/m
    damping: [5, 5, 0.3, 200, 200, 200]     # about the axis: c/I must stay under ~2.5/step for RK3
    centre_from_tip: 0.0
  integrator: {method: rk3, step: 0.0001}

campaign:                      # the seeded starts: the hole seen from the camera, around the paper's start
  runs: 100
  seed: 1000
  d: [0.8, 1.0]                # m, camera-to-hole distance along z_h
  l: [0.0, 0.15]               # m, along x_h
  theta: [-8, 8]               # deg
  phi: [-8, 8]                 # deg
