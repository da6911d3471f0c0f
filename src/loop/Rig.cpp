// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/Rig.h>

#include <p2pvs/sim/KinematicRobot.h>

#include <p2pvs/loop/AsyncHoleSensor.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/KukaRsiRobot.h>
#include <p2pvs/loop/RigError.h>

namespace p2pvs
{

namespace
{

void addRobot(Rig &rig, const RunSpec &c, const KinematicSpec &)
{
  rig.robot = std::make_unique<KinematicRobot>(initialWMt(c));
}

void addRobot(Rig &rig, const RunSpec &c, const Kr120Spec &k)
{
  std::unique_ptr<Kr120Robot> kr = makeKr120Robot(c, k);
  const Kr120Robot *r = kr.get();
  rig.logColumns = kr120LogColumns();
  rig.logValues = [r](std::vector<double> &out) { appendKr120LogValues(*r, out); };
  rig.joints = std::make_unique<JointMonitor>(*r);
  rig.arm = [r]() { return armDrawingOf(*r); };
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
  auto sensor = std::make_unique<D435HoleSensor>(c.scene, d.d435, d.fps, servoDetectorParams(c, d), d.boreCheckEvery);
  // The filter weighs each detection by its covariance: it wants the window's detection, even of the first frame.
  sensor->setRefineWholeFrame(c.measurement.filter == MeasurementFilter::Fused);
  if (kukaRsiOf(c)) {
    // On a controller's clock a reply never waits on a render or a detection: the vision thread does them. The
    // sensor's frames are then the thread's alone, so no hook reads them.
    rig.sensor = std::make_unique<AsyncHoleSensor>(std::move(sensor));
    return;
  }
  D435HoleSensor *s = sensor.get();
  rig.depth = [s]() { return DepthView{&s->lastCapture().depth, &s->camera()}; };
  rig.sensorCounters = [s]() { return SensorCounters{s->frames(), s->boreChecks()}; };
  rig.setMovingPrimitives = [s](std::function<std::vector<Primitive>(double)> at) {
    s->setMovingPrimitives(std::move(at));
  };
  rig.setCoverage = [s](D435Coverage coverage) { s->setCoverage(coverage); };
  rig.sensor = std::move(sensor);
}

} // namespace

Rig makeRig(const RunSpec &c)
{
  Rig rig;
  std::visit([&](const auto &robot) { addRobot(rig, c, robot); }, c.robot);
  std::visit([&](const auto &camera) { addSensor(rig, c, camera); }, c.camera);
  return rig;
}

HoleDetectorParams servoDetectorParams(const RunSpec &c, const D435CameraSpec &camera)
{
  HoleDetectorParams p = detectorParamsFor(c.scene, camera.d435);
  p.searchWindowDiameters = camera.searchWindow;
  return p;
}

} // namespace p2pvs
