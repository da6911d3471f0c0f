// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/config/ServoConfig.h>

#include <visp3/core/vpMath.h>

#include <p2pvs/config/FixtureConfig.h>
#include <p2pvs/config/InsertionConfig.h>
#include <p2pvs/config/IntervalReader.h>
#include <p2pvs/config/Kr120Config.h>
#include <p2pvs/config/RsiConfig.h>
#include <p2pvs/config/SceneConfig.h>
#include <p2pvs/loop/Kr120Rig.h>
#include <p2pvs/loop/KukaPose.h>
#include <p2pvs/posestream/PoseStreamReceiver.h>

namespace p2pvs
{

namespace
{

const char *kPoseWhat = "[x, y, z, a, b, c] (m, deg; R = Rz(a) Ry(b) Rx(c))";

vpHomogeneousMatrix readPose(const ConfigNode &node, const std::string &key, std::optional<std::vector<double>> def)
{
  return poseFromKuka(node.getVector(key, 6, def, kPoseWhat));
}

PolicySpec readPolicy(const ConfigNode &servo, double tau)
{
  const ConfigNode::Mode m = servo.mode("saturation", "beta", {"beta", "acceleration"});
  const ConfigNode &o = *m.options;
  PolicySpec policy;
  if (m.type == "beta") {
    BetaPolicySpec b;
    b.betaP = o.getDouble("beta_p", b.betaP, Bounds::positive(), "beta'_p, per cycle");
    b.betaR = o.getDouble("beta_r", b.betaR, Bounds::positive(), "beta'_r, per cycle");
    policy = b;
  } else {
    AccelerationPolicySpec a;
    a.aMax = o.getDouble("a_max", a.aMax, Bounds::positive(), "m/s^2");
    a.alphaMax = vpMath::rad(o.getDouble("alpha_max", vpMath::deg(a.alphaMax), Bounds::positive(), "deg/s^2"));
    const Bounds gain{0.0, 1.0 / tau, true};
    const std::string what = "1/s, K of the linear zone, K tau <= 1 (K <= " + std::to_string(1 / tau) + ")";
    a.gainT = o.getDouble("gain_t", a.gainT, gain, what);
    a.gainR = o.getDouble("gain_r", a.gainR, gain, what);
    policy = a;
  }
  o.finish();
  return policy;
}

//! The `measurement` section. The fused filter needs a detector's frames: only they carry a covariance.
MeasurementSettings readMeasurement(const ConfigNode &meas, const CameraSpec &camera)
{
  MeasurementSettings m;
  m.stopTime = meas.getDouble("stop_time", m.stopTime, Bounds::positive(), "s");
  m.timeout = meas.getDouble("timeout", m.timeout, Bounds::positive(), "s");
  m.maxAge = meas.getDouble("max_age", m.maxAge, Bounds::positive(), "s");
  m.jumpTranslation = meas.getDouble("jump_translation", m.jumpTranslation, Bounds::positive(), "m");
  m.jumpAxis = vpMath::rad(meas.getDouble("jump_axis", vpMath::deg(m.jumpAxis), Bounds{0, 180, true}, "deg"));
  m.acceptAfter = meas.getInt("accept_after", m.acceptAfter, Bounds::positive());
  if (m.timeout < m.stopTime)
    meas.fail("timeout", "a timeout no shorter than stop_time (" + std::to_string(m.stopTime) + " s)");
  const bool withCovariance = std::holds_alternative<D435CameraSpec>(camera);
  // Fused by default where detections carry a covariance (docs/filter.md).
  const std::string filter = meas.getString("filter", withCovariance ? "fused" : "none", {"none", "fused"});
  m.filter = filter == "fused" ? MeasurementFilter::Fused : MeasurementFilter::None;
  if (m.filter == MeasurementFilter::Fused && !withCovariance)
    meas.fail("filter", std::string("none with the ") + cameraName(camera) +
                            " camera: the fused filter needs measurements with a covariance (camera d435)");
  HolePoseFilterSettings &f = m.fusion;
  f.gateProbability = meas.getDouble("gate_probability", f.gateProbability, Bounds{0.0, 1.0, true});
  if (!(f.gateProbability < 1))
    meas.fail("gate_probability", "a probability below 1");
  f.consistencyWindow = meas.getInt("consistency_window", f.consistencyWindow, Bounds{2, 1000});
  f.positionNoise = meas.getDouble("position_noise", f.positionNoise, Bounds::nonNegative(), "m/sqrt(s)");
  f.axisNoise =
      vpMath::rad(meas.getDouble("axis_noise", vpMath::deg(f.axisNoise), Bounds::nonNegative(), "deg/sqrt(s)"));
  meas.finish();
  return m;
}

RobotSpec readRobot(const ConfigNode &root, const RunSpec &c, std::vector<std::string> &files)
{
  const ConfigNode::Mode robot = root.mode("robot", "kinematic", {"kinematic", "kr120", "kuka_rsi"});
  const ConfigNode &o = *robot.options;
  if (robot.type == "kinematic") {
    o.finish(); // a mode without options must not silently accept any
    return KinematicSpec{};
  }
  if (robot.type == "kuka_rsi") {
    // The arm behind the controller, for the safety envelope's joint-space measures from AIPos.
    std::optional<Kr120Params> arm;
    if (o.has("arm"))
      arm = loadKr120ParamsNamedIn(root.file(), o.getString("arm"));
    KukaRsiSpec k = readKukaRsi(o, c.tau);
    k.arm = std::move(arm);
    return k;
  }
  const std::string file = o.getString("config", std::string("kr120r2500pro.yaml"));
  const Kr120ModelError modelError = readModelError(o.childOrEmpty("model_error"));
  o.finish();
  files.push_back(kr120FileNamedIn(root.file(), file));
  Kr120Spec k{loadKr120ParamsFile(files.back()), modelError};
  // The goal must be reachable, or every run is doomed from the start: say so before simulating anything.
  const std::string why = kr120GoalUnreachable(c, k.params);
  if (!why.empty())
    root.fail("poses", "a goal (desired_cMh or desired_tMh) and wMh that the KR120 can reach (it cannot reach them: " +
                           why + ")");
  return k;
}

//! A measure's `slow` and `stop` keys of mapping n, in the unit the config writes (degrees for an angle).
SafetyBand readBand(const ConfigNode &n, const SafetyBand &def, bool degrees)
{
  const double k = degrees ? vpMath::deg(1.0) : 1.0;
  const std::string unit = degrees ? "deg" : "m";
  SafetyBand b;
  b.stop = n.getDouble("stop", def.stop * k, Bounds::nonNegative(), unit) / k;
  b.slow = n.getDouble("slow", def.slow * k, Bounds::nonNegative(), unit) / k;
  if (b.slow < b.stop)
    n.fail("slow", "a slow-down margin no smaller than stop (" + std::to_string(b.stop * k) + " " + unit + ")");
  return b;
}

//! The mapping `key` of parent, holding only a measure's `slow` and `stop`.
SafetyBand readBand(const ConfigNode &parent, const std::string &key, const SafetyBand &def, bool degrees)
{
  const ConfigNode n = parent.childOrEmpty(key);
  const SafetyBand b = readBand(n, def, degrees);
  n.finish();
  return b;
}

//! The `safety` section (docs/safety.md).
SafetySettings readSafety(const ConfigNode &n)
{
  SafetySettings s;
  s.enabled = n.getBool("enabled", s.enabled);
  s.lag = n.getDouble("lag", s.lag, Bounds::range(0, 1), "s");
  s.wrist = readBand(n, "wrist", s.wrist, true);
  s.elbow = readBand(n, "elbow", s.elbow, true);
  s.shoulder = readBand(n, "shoulder", s.shoulder, false);
  s.jointLimits = readBand(n, "joint_limits", s.jointLimits, true);
  s.clearance = readBand(n, "clearance", s.clearance, false);
  const ConfigNode box = n.childOrEmpty("workspace");
  const std::vector<double> lo =
      box.getVector("min", 3, std::vector<double>(s.boxMin.begin(), s.boxMin.end()), "[x, y, z] (m, world frame)");
  const std::vector<double> hi =
      box.getVector("max", 3, std::vector<double>(s.boxMax.begin(), s.boxMax.end()), "[x, y, z] (m, world frame)");
  for (int i = 0; i < 3; ++i) {
    s.boxMin[i] = lo[i];
    s.boxMax[i] = hi[i];
    if (!(hi[i] > lo[i]))
      box.fail("max", "each coordinate above min's");
  }
  s.workspace = readBand(box, s.workspace, false);
  box.finish();
  const ConfigNode tool = n.childOrEmpty("tool");
  s.tool.diameter = tool.getDouble("diameter", s.tool.diameter, Bounds::nonNegative(), "m");
  s.tool.back = tool.getDouble("back", s.tool.back, Bounds::nonNegative(), "m");
  s.tool.front = tool.getDouble("front", s.tool.front, Bounds::nonNegative(), "m");
  tool.finish();
  n.finish();
  return s;
}

//! `camera: {type: pose_stream, ...}`: where to listen, whom to hear (docs/pose_stream.md).
PoseStreamCameraSpec readPoseStream(const ConfigNode &o)
{
  PoseStreamCameraSpec p;
  rsi::UdpAddress address;
  std::string error;
  const std::string bind = o.getString("bind", p.bind);
  if (!posestream::parseHostPort(bind, false, address, error) || address.port != 0)
    o.fail("bind", "a numeric IPv4 address without a port (the port is `port`)");
  p.bind = address.host;
  p.port = static_cast<std::uint16_t>(o.getInt("port", std::nullopt, Bounds::range(1, 65535)));
  const std::string sender = o.getString("sender");
  if (!posestream::parseHostPort(sender, false, address, error))
    o.fail("sender", "the localiser's numeric IPv4 address, HOST or HOST:PORT (" + error + ")");
  p.sender = address.host;
  p.senderPort = address.port;
  p.latency = o.getDouble("latency", p.latency, Bounds::range(0, 1), "s");
  o.finish();
  return p;
}

CameraSpec readCamera(const ConfigNode &root, unsigned int seed)
{
  const ConfigNode::Mode camera = root.mode("camera", "ideal", {"ideal", "d435", "pose_stream"});
  const ConfigNode &o = *camera.options;
  if (camera.type == "ideal") {
    o.finish();
    return IdealCameraSpec{};
  }
  if (camera.type == "pose_stream")
    return readPoseStream(o);
  D435CameraSpec d;
  d.fps = o.getInt("fps", d.fps, Bounds::positive());
  if (d.fps != 30 && d.fps != 60 && d.fps != 90)
    o.fail("fps", "30, 60 or 90 (the D435's depth rates)");
  d.searchWindow = o.getDouble("search_window", d.searchWindow, Bounds::nonNegative());
  if (d.searchWindow > 0 && d.searchWindow < 1)
    o.fail("search_window", "0 (off) or at least 1 hole diameter (3 is the default)");
  d.boreCheckEvery = o.getInt("bore_check_every", d.boreCheckEvery, Bounds::positive());
  d.d435 = loadD435(o, seed); // finishes the options
  return d;
}

//! The `campaign` section; its region's visibility is that of the run's camera and hole.
CampaignSpec readCampaign(const ConfigNode &root, const RunSpec &run)
{
  const ConfigNode n = root.childOrEmpty("campaign");
  CampaignSpec c;
  c.runs = n.getInt("runs", c.runs, Bounds::positive());
  c.seed = static_cast<unsigned int>(n.getInt("seed", static_cast<int>(c.seed), Bounds::nonNegative()));
  c.d = readInterval(n, "d", c.d, IntervalUnit::metres);
  if (c.d[0] <= 0)
    n.fail("d", "a distance range in front of the hole (min > 0)");
  c.l = readInterval(n, "l", c.l, IntervalUnit::metres);
  c.theta = readInterval(n, "theta", c.theta, IntervalUnit::degrees);
  c.phi = readInterval(n, "phi", c.phi, IntervalUnit::degrees);
  c.threads = n.getInt("threads", c.threads, Bounds::nonNegative());
  // The full chain cannot servo on a hole it does not see: its campaigns draw visible starts unless told otherwise.
  const bool d435 = d435Of(run) != nullptr;
  const std::string region = n.getString("region", d435 ? "visible" : "grid", {"grid", "visible"});
  c.region = region == "visible" ? CampaignRegion::Visible : CampaignRegion::Grid;
  c.visibility = startVisibilityFor(run);
  // docs/calibration.md, "What a calibration error costs": each run's true camera off the believed cMt.
  const ConfigNode mount = n.childOrEmpty("mount_error");
  c.mountError.translation = mount.getDouble("translation", c.mountError.translation, Bounds::nonNegative(),
                                             "m, standard deviation of each component of the camera's offset");
  c.mountError.rotation =
      vpMath::rad(mount.getDouble("rotation", vpMath::deg(c.mountError.rotation), Bounds::nonNegative(),
                                  "deg, standard deviation of each component of its rotation vector"));
  mount.finish();
  if (c.mountError.any() && run.trueCMt)
    n.fail("mount_error", "no poses.true_cMt beside it (the drawn error is off the believed poses.cMt)");
  if (c.mountError.any() && (std::holds_alternative<PoseStreamCameraSpec>(run.camera) || kukaRsiOf(run)))
    n.fail("mount_error", "a simulated camera and robot (it places the simulated camera)");
  readCampaignFixtureError(n, c.fixtureErrorTranslation, c.fixtureErrorRotation);
  n.finish();
  return c;
}

} // namespace

ServoConfigFile loadServoConfig(const ConfigNode &root)
{
  ServoConfigFile f;
  RunSpec &c = f.run;
  c.source = root.file();
  c.duration = root.getDouble("duration", c.duration, Bounds::positive(), "s");
  c.startDelay = root.getDouble("start_delay", c.startDelay, Bounds::nonNegative(), "s");
  c.tolerance = root.getDouble("tolerance", c.tolerance, Bounds::positive(), "m");
  c.axisLength = root.getDouble("axis_length", c.axisLength, Bounds::positive(), "m");
  c.seed = static_cast<unsigned int>(root.getInt("seed", static_cast<int>(c.seed), Bounds::nonNegative()));
  if (c.startDelay >= c.duration)
    root.fail("start_delay", "a delay shorter than duration (" + std::to_string(c.duration) + " s)");

  const ConfigNode servo = root.child("servo");
  std::vector<std::string> forms;
  for (ControlForm form :
       {ControlForm::PseudoInverseTool, ControlForm::PseudoInverseCamera, ControlForm::LockedRoll5x5})
    forms.push_back(toString(form));
  c.form = *controlFormFromString(servo.getString("form", toString(c.form), forms));
  c.tau = servo.getDouble("tau", c.tau, Bounds{0.0, 1.0, true}, "s");
  c.vMax = servo.getDouble("v_max", c.vMax, Bounds::positive(), "m/s");
  c.wMax = vpMath::rad(servo.getDouble("w_max", vpMath::deg(c.wMax), Bounds::positive(), "deg/s"));
  c.policy = readPolicy(servo, c.tau);
  servo.finish();

  const ConfigNode poses = root.child("poses");
  c.initialCMh = readPose(poses, "initial_cMh", std::nullopt);
  // The goal is the tool's (docs/calibration.md, "Camera mount: truth, belief and the goal"): given as desired_tMh,
  // it stays where it is when a calibration changes cMt; desired_cMh is the same goal seen from the believed camera.
  const bool toolGoal = poses.has("desired_tMh");
  if (toolGoal && poses.has("desired_cMh"))
    poses.fail("desired_tMh", "either desired_tMh (the goal of the tool) or desired_cMh (of the camera), not both");
  if (!toolGoal)
    c.desiredCMh = readPose(poses, "desired_cMh", std::nullopt);
  c.cMt = readPose(poses, "cMt", std::vector<double>{0, 0, 0, 0, 0, 0});
  if (toolGoal)
    c.desiredCMh = c.cMt * readPose(poses, "desired_tMh", std::nullopt);
  c.wMh = readPose(poses, "wMh", std::vector<double>{0, 0, 0, 0, 0, 0});
  if (poses.has("true_cMt"))
    c.trueCMt = readPose(poses, "true_cMt", std::nullopt);
  poses.finish();
  if (c.initialCMh[2][3] <= 0)
    poses.fail("initial_cMh", "a hole in front of the camera (z > 0)");
  if (c.desiredCMh[2][3] <= 0)
    poses.fail(toolGoal ? "desired_tMh" : "desired_cMh",
               toolGoal
                   ? "a goal that puts the hole in front of the camera (z > 0 in the camera frame, cMt desired_tMh)"
                   : "a hole in front of the camera (z > 0)");

  f.files = {root.file()};
  // The scene first: a part sets the run's hole pose (its target's), which the KR120's reach check needs.
  c.scene = loadScene(root.childOrEmpty("scene"), c.wMh);
  c.wMh = runHolePose(c.scene, poses, c.wMh);
  c.robot = readRobot(root, c, f.files);
  c.camera = readCamera(root, c.seed);
  c.measurement = readMeasurement(root.childOrEmpty("measurement"), c.camera);
  c.safety = readSafety(root.childOrEmpty("safety"));
  BoreGeometry declaredBore;
  if (c.scene.part) {
    const PartHole &h = c.scene.part->targetHole();
    declaredBore.diameter = h.diameter;
    declaredBore.depth = h.depth;
    declaredBore.chamferWidth = h.chamferWidth;
    declaredBore.chamferDepth = h.chamferDepth;
  }
  c.insertion = readInsertion(root, c.vMax, c.scene.part ? &declaredBore : nullptr);
  // The insertion phase simulates the contact with the wall: on a real robot the wall is real.
  if (c.insertion && kukaRsiOf(c))
    root.fail("insertion", "no insertion section with robot kuka_rsi (the phase simulates the contact; on a real "
                           "cell the KRL program inserts)");
  // A true mount apart from the believed one is the simulator's: a real camera or robot has its own.
  if (c.trueCMt && (std::holds_alternative<PoseStreamCameraSpec>(c.camera) || kukaRsiOf(c)))
    root.child("poses").fail("true_cMt", "no true_cMt with camera pose_stream or robot kuka_rsi (it places the "
                                         "simulated camera; a real cell's camera is where it is)");
  c.fixture = readFixture(root);
  f.campaign = readCampaign(root, c);
  root.finish();
  return f;
}

ServoConfigFile loadServoConfigFile(const std::string &path)
{
  return loadServoConfig(ConfigNode::loadFile(path));
}

RunSpec loadRunSpecFile(const std::string &path)
{
  return loadServoConfigFile(path).run;
}

} // namespace p2pvs
