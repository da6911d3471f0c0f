# A real cell, both halves outside p2pvs: a KUKA KR C4/C5 over RSI (robot: kuka_rsi, docs/rsi.md) and the hole's
# pose from an external localiser over UDP (camera: pose_stream, docs/pose_stream.md). The servo runs on the
# controller's 4 ms clock and takes the latest pose message each cycle. Change the three addresses marked below.
#   p2pvs servo config/rsi/servo_rsi_pose_stream.yaml --out out/cell   # listen first, then RSI_ON on the controller
# Against the simulated controller and a test localiser on loopback, test_posestream_rsi runs this file (its
# addresses and ports replaced, the poses taken from the controller's scenario).

duration: 40.0       # s of the run (10,000 telegrams); then the pending telegram is answered with zero
start_delay: 4.0     # s, zero corrections before the servo starts (the link and the stream settle)
tolerance: 0.0001    # m, "converged" once max|e| stays under this (summary.json: t_converged)
axis_length: 0.1     # m, L: p2 = p1 + L z_h on the hole axis
seed: 1              # seeds every random effect of the run (none with this robot and camera)

servo:
  form: pseudo_inverse_tool  # vpServo with cVe = cVt, -(L cVt)^+ e (the other forms: config/paper_experiment.yaml)
  tau: 0.004                 # s, must be the controller's cycle: #IPO_FAST (checked on the telegrams' period)
  v_max: 0.05                # m/s, tool translational speed cap (0.2 mm per cycle in RKorr)
  w_max: 40.0                # deg/s, tool rotational speed cap (0.16 deg per cycle)
  saturation:
    type: beta               # the paper's policy (docs/policies.md#the-beta-policy)
    beta_p: 0.001            # beta'_p; beta'/tau = 0.25 1/s is the proportional gain below the caps
    beta_r: 0.001            # beta'_r

measurement:           # each pose message is a camera frame: held, corrected by the robot's motion, aged
  max_age: 0.1         # s, a held message older than this is no measurement (30 Hz: two lost in a row tolerated)
  stop_time: 0.2       # s, without a measurement the corrections ramp down to zero within this
  timeout: 5.0         # s without a measurement ends the run (status "lost", exit 4)
  jump_translation: 0.02  # m, a hole position this far from the held one is an outlier...
  jump_axis: 5.0       # deg, ... or a hole axis turned this much
  accept_after: 5      # that many outliers in a row are taken as the hole having really moved
  filter: none         # the messages carry no covariance: "fused" is refused with this camera

poses:
  desired_cMh: [0, 0.15, 0.6, 0, 0, 0]       # the hole seen from the camera at the goal: the task
  cMt: [0, 0.15, 0, 0, 0, 0]                 # the tool (the KRL program's TOOL_DATA, what RIst reports) in the
                                             # camera frame: measure it (hand-eye calibration)
  # Not used to move the robot: the start is where the KRL program puts it, and every measurement comes from the
  # localiser. They give the log's *_true columns and summary.json's converged, t_converged and final_* (RIst
  # against wMh): those mean something only when wMh is the hole's surveyed pose in the robot's base frame.
  initial_cMh: [0.11, 0.005, 0.9, 0, 8, 27]
  wMh: [0, 0, 0, 0, 0, 0]

robot:                 # the controller (docs/rsi.md#the-servo-over-rsi-robot-kuka_rsi)
  type: kuka_rsi
  listen:              # where the ETHERNET object sends (p2pvs_rsi_ethernet.xml: IP_NUMBER 192.168.1.10, PORT)
    host: 0.0.0.0
    port: 49152
  controller:          # CHANGE: the controller's address on the RSI network; datagrams from others are ignored
    host: 192.168.1.1
    port: 0            # 0: any port of that host
  sentype: ImFree      # the SENTYPE of p2pvs_rsi_ethernet.xml
  late_reply_after: 0.002      # s, a reply later than this after its telegram counts as late
  link_lost_after: 0.1         # s, no telegram for this long: status link_lost (exit 4)
  first_telegram_timeout: 0    # s to wait for the first telegram; 0: until Ctrl-C
  period_tolerance: 0.25       # the telegrams' median period may differ from servo.tau by this fraction
  max_cumulative_translation: 0.5  # m, cap on the summed corrections (keep it under POSCORR's 500 mm)
  max_cumulative_rotation: 90      # deg (POSCORR's max_rotation)
  decimals: 6                  # digits after the point in RKorr
  fifo_priority: 20            # SCHED_FIFO for the answering thread (needs root, rtprio or cap_sys_nice; refused:
                               # the run says so and keeps the normal scheduler)
  cpu: -1                      # pin that thread to this CPU (-1: do not; an isolcpus= core is best)

camera:                # the localiser (docs/pose_stream.md)
  type: pose_stream
  bind: 0.0.0.0        # the local address listened on
  port: 49160          # CHANGE if taken: the local UDP port the localiser sends to
  sender: 192.168.1.20 # CHANGE: the localiser's address (or HOST:PORT); datagrams from others are counted, dropped
  latency: 0.0         # s from the image to the datagram's arrival (exposure, detection, network): measure it
