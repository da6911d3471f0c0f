# The viewpoint scan of Sec. III-B (Fig. 4, Fig. 5): p2pvs scan config/scan.yaml --out out/scan
# At each viewpoint the camera is d metres from the hole along z_h and l metres along x_h, turned theta about its
# own y axis and phi about its own x axis; `trials` renders with different noise seeds go through the detector.
# Units: metres and degrees. Unknown keys are rejected.

seed: 1              # seeds the D435's noise (each viewpoint and trial draws its own stream from it)

scan:
  d: [0.3, 1.2, 0.3]       # [min, max, step] m, camera-to-hole distance along z_h (the paper: 30 to 120 cm)
  l: [0.0, 0.45, 0.15]     # [min, max, step] m, along x_h (the paper: 0 to 45 cm)
  theta: [-10, 10, 10]     # [min, max, step] deg, about the camera's y
  phi: [-10, 10, 10]       # [min, max, step] deg, about the camera's x: 4 x 4 x 3 x 3 = 144 viewpoints
  trials: 20               # noise seeds per viewpoint
  max_position_error: 0.005  # m: a pose further off than this does not count as found
  max_axis_error: 2.0      # deg: nor one whose axis is off by more
  threads: 0               # 0: every core

poses:
  wMh: [0, 0, 0, 0, 0, 0]  # the hole in the world frame; the scene is built around it

# reach:                  # optional: mark the viewpoints the KR120 cannot put the camera at (IK inside the joint
#   robot: kr120r2500pro.yaml  #   limits; scan.csv column `reachable`, a square on scan.png). The robot file is
#   cMt: [0, 0.15, 0, 0, 0, 0] #   relative to this file; cMt: the tool in the camera frame. Place the hole where
#                              #   the robot can work, e.g. poses.wMh: [2.4, 0, 0.6, -90, 0, -90] (its experiment).

scene: {}                  # the wall, the hole (50 mm x 150 mm), the floor and a post: see config/scene.yaml
camera:
  type: d435               # options as in config/scene.yaml (resolution, range, noise, ...)
