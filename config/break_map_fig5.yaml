# The paper's Fig. 5 region of the break map (docs/breakmap.md#issue-24s-acceptance-on-the-map): p2pvs scan
# config/break_map_fig5.yaml --out out/fig5; python3 scripts/break_map_summary.py out/fig5/breakmap.csv
# config/break_map.yaml's camera and matte wall, the grid cut to the region the paper found the hole in (Sec. III-B:
# 30 < d < 120 cm, |theta|, |phi| <= 10 deg): range 0.4 to 1.2 m, view angle 0 to 10 deg.

seed: 1                        # seeds the D435's noise (each cell and trial draws its own stream from it)

break_map:
  range: [0.4, 1.2, 0.1]       # [min, max, step] m, camera to mouth along the line of sight
  view_angle: [0, 10, 5]       # [min, max, step] deg, between the line of sight and the hole's axis
  trials: 20                   # noise seeds per cell
  max_position_error: 0.001    # m: the mouth's centre against the simulator's truth
  max_axis_error: 0.5          # deg: the axis, when it is the wall's normal
  max_bore_axis_error: 2.0     # deg: the axis, when it is fitted on the bore
  threads: 0                   # 0: every core

poses:
  wMh: [0, 0, 0, 0, 0, 0]

scene:                         # the wall, the 50 mm hole, the floor and a post: see config/scene.yaml
  wall:
    material: matte            # matte, bead_blasted or machined (docs/d435.md#materials); the bore's and chamfer's too
  hole:
    chamfer: {width: 0, angle: 45}  # e.g. width 0.001: a 1 x 45 deg chamfer, declared to the detector
camera:
  type: d435
  edge_smearing: true          # foreground fattening, 1 px: inside the 0-3 px a 7x7 matching window allows (assumed)
  smear_radius: 1
  flying_fraction: 0.1         # a tenth of the edge pixels fly (assumed: no published D435 rate)
  disparity_step: 0.03125      # the D4's 1/32 px subpixel step
  angle_noise: nguyen          # the axial noise's incidence term (docs/d435.md#noise-and-incidence-angle)
