// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/RsiControllerRig.h>

#include <stdexcept>

#include <p2pvs/loop/Kr120Rig.h>
#include <p2pvs/loop/Kr120RsiPlant.h>
#include <p2pvs/loop/RsiPose.h>

namespace p2pvs
{

ControllerPlant makeControllerPlant(const RsiControllerSpec &spec)
{
  const RunSpec &c = spec.scenario;
  ControllerPlant out;
  if (std::holds_alternative<KinematicSpec>(c.robot)) {
    out.plant = std::make_shared<rsi::KinematicPlant>(toRsi(initialWMt(c)));
  } else if (const Kr120Spec *k = std::get_if<Kr120Spec>(&c.robot)) {
    auto plant = std::make_shared<Kr120RsiPlant>(makeKr120Robot(c, *k));
    out.kr120 = &plant->robot();
    out.plant = std::move(plant);
  } else {
    throw std::invalid_argument(c.source + ": the robot behind a simulated controller is kinematic or kr120, not " +
                                robotName(c.robot));
  }
  return out;
}

} // namespace p2pvs
