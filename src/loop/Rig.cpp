// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/Rig.h>

#include <p2pvs/sim/KinematicRobot.h>

#include <p2pvs/loop/D435HoleSensor.h>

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

void addSensor(Rig &rig, const RunSpec &c, const IdealCameraSpec &)
{
  rig.sensor = std::make_unique<IdealHoleSensor>(c.wMh);
}

void addSensor(Rig &rig, const RunSpec &c, const D435CameraSpec &d)
{
  auto sensor = std::make_unique<D435HoleSensor>(c.scene, d.d435, d.fps, servoDetectorParams(c, d), d.boreCheckEvery);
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
