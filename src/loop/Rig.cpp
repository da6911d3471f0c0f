// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/Rig.h>

#include <p2pvs/sim/KinematicRobot.h>

#include <p2pvs/loop/AsyncHoleSensor.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/KukaRsiRobot.h>
#include <p2pvs/loop/PoseStreamHoleSensor.h>
#include <p2pvs/loop/RigError.h>
#include <p2pvs/loop/WallClockRobot.h>

namespace p2pvs
{

namespace
{

void addRobot(Rig &rig, const RunSpec &c, const KinematicSpec &)
{
  rig.robot = std::make_unique<KinematicRobot>(initialWMt(c));
  const Robot *r = rig.robot.get();
  rig.believedWMt = [r]() { return r->wMt(); };
}

void addRobot(Rig &rig, const RunSpec &c, const Kr120Spec &k)
{
  std::unique_ptr<Kr120Robot> kr = makeKr120Robot(c, k);
  const Kr120Robot *r = kr.get();
  rig.logColumns = kr120LogColumns();
  rig.logValues = [r](std::vector<double> &out) { appendKr120LogValues(*r, out); };
  rig.joints = std::make_unique<JointMonitor>(*r);
  rig.arm = [r]() { return armDrawingOf(*r); };
  rig.believedWMt = [r]() { return r->model().wMt(r->referenceAngles()); };
  rig.robot = std::move(kr);
}

void addRobot(Rig &rig, const RunSpec &c, const KukaRsiSpec &k)
{
  auto robot = std::make_unique<KukaRsiRobot>(k, c.tau, c.vMax, c.wMax);
  KukaRsiRobot *r = robot.get();
  rig.logColumns = {"ipoc", "rk_x", "rk_y", "rk_z", "rk_a", "rk_b", "rk_c"};
  rig.logValues = [r](std::vector<double> &out) {
    const rsi::XyzAbc &rk = r->lastCorrection();
    out.insert(out.end(), {static_cast<double>(r->lastIpoc()), rk.x, rk.y, rk.z, rk.a, rk.b, rk.c});
  };
  rig.connect = [r]() { return r->connect(); };
  rig.setStopRequest = [r](const std::atomic<bool> *stop) { r->setStopRequest(stop); };
  rig.rsiReport = [r]() { return r->report(); };
  rig.robot = std::move(robot);
}

void addSensor(Rig &rig, const RunSpec &c, const IdealCameraSpec &)
{
  // Its measurements carry no covariance: the filter would reject every one and the run would never start.
  if (c.measurement.filter == MeasurementFilter::Fused)
    throw RigError(c.source + ": measurement.filter fused needs the d435 camera (the ideal camera's measurements have "
                              "no covariance); use none");
  rig.sensor = std::make_unique<IdealHoleSensor>(c.wMh);
}

void addSensor(Rig &rig, const RunSpec &c, const D435CameraSpec &d)
{
  // The run's seed draws the camera's noise, so that each run of a campaign (each with its own seed) sees its own.
  D435Config d435 = d.d435;
  d435.settings.seed = c.seed;
  auto sensor = std::make_unique<D435HoleSensor>(c.scene, d435, d.fps, servoDetectorParams(c, d), d.boreCheckEvery);
  // The filter weighs each detection by its covariance: it wants the window's detection, even of the first frame.
  sensor->setRefineWholeFrame(c.measurement.filter == MeasurementFilter::Fused);
  if (c.fixture.priors) {
    // The camera's pose as the robot believes it; on a controller's clock (below) the vision thread has only the pose
    // each frame is given, the one the controller reported.
    std::function<vpHomogeneousMatrix()> believedWMc;
    if (rig.believedWMt && !kukaRsiOf(c))
      believedWMc = [believed = rig.believedWMt, tMc = c.cMt.inverse()]() { return believed() * tMc; };
    sensor->setPriors(partPriorSource(c), std::move(believedWMc));
  }
  if (kukaRsiOf(c)) {
    // On a controller's clock a reply never waits on a render or a detection: the vision thread does them. The
    // sensor's frames are then the thread's alone, so no hook reads them.
    rig.sensor = std::make_unique<AsyncHoleSensor>(std::move(sensor));
    return;
  }
  D435HoleSensor *s = sensor.get();
  rig.depth = [s]() {
    DepthView v{&s->lastCapture().depth, &s->camera()};
    if (s->lastPriors()) { // the holes the detector was told, for the video's depth panel
      v.detection = &s->lastDetection();
      v.priors = &*s->lastPriors();
    }
    return v;
  };
  rig.sensorCounters = [s]() { return SensorCounters{s->frames(), s->boreChecks()}; };
  rig.setMovingPrimitives = [s](std::function<std::vector<Primitive>(double)> at) {
    s->setMovingPrimitives(std::move(at));
  };
  rig.setCoverage = [s](D435Coverage coverage) { s->setCoverage(coverage); };
  rig.sensor = std::move(sensor);
}

void addSensor(Rig &rig, const RunSpec &, const PoseStreamCameraSpec &p)
{
  posestream::PoseStreamReceiverOptions o;
  o.bind = {p.bind, p.port};
  o.sender = {p.sender, p.senderPort};
  posestream::PoseStreamReceiver::OpenResult opened = posestream::PoseStreamReceiver::open(o);
  if (!opened.receiver)
    throw RigError(opened.error);
  auto sensor = std::make_unique<PoseStreamHoleSensor>(std::move(opened.receiver), p.latency);
  const PoseStreamHoleSensor *s = sensor.get();
  rig.cameraCounters = [s]() {
    const posestream::PoseStreamCounters n = s->counters();
    return std::vector<std::pair<std::string, double>>{
        {"datagrams", double(n.datagrams)},       {"accepted", double(n.accepted)},
        {"not_found", double(n.notFound)},        {"used", double(s->framesUsed())},
        {"wrong_sender", double(n.wrongSender)},  {"oversized", double(n.oversized)},
        {"malformed", double(n.malformed)},       {"out_of_order", double(n.outOfOrder)},
        {"seq_gaps", double(n.seqGaps)},          {"restarts", double(n.restarts)},
        {"socket_errors", double(n.socketErrors)}};
  };
  // After the robot's columns, if any: the seq of the message in use and the stream's counts so far.
  rig.logColumns.insert(rig.logColumns.end(), {"stream_seq", "stream_accepted", "stream_refused"});
  rig.logValues = [s, robot = std::move(rig.logValues)](std::vector<double> &out) {
    if (robot)
      robot(out);
    const posestream::PoseStreamCounters n = s->counters();
    out.push_back(s->lastSeq());
    out.push_back(double(n.accepted));
    out.push_back(double(n.wrongSender + n.oversized + n.malformed + n.outOfOrder));
  };
  rig.sensor = std::move(sensor);
}

} // namespace

Rig makeRig(const RunSpec &c)
{
  Rig rig;
  std::visit([&](const auto &robot) { addRobot(rig, c, robot); }, c.robot);
  std::visit([&](const auto &camera) { addSensor(rig, c, camera); }, c.camera);
  // A sensor outside the simulation sees the wall clock: a simulated robot must keep to it.
  const bool simulatedRobot =
      std::holds_alternative<KinematicSpec>(c.robot) || std::holds_alternative<Kr120Spec>(c.robot);
  if (std::holds_alternative<PoseStreamCameraSpec>(c.camera) && simulatedRobot)
    rig.robot = std::make_unique<WallClockRobot>(std::move(rig.robot));
  return rig;
}

HoleDetectorParams servoDetectorParams(const RunSpec &c, const D435CameraSpec &camera)
{
  HoleDetectorParams p = detectorParamsFor(c.scene, camera.d435);
  p.searchWindowDiameters = camera.searchWindow;
  return p;
}

} // namespace p2pvs
