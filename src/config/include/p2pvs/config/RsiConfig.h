// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <p2pvs/loop/RsiControllerRig.h>
#include <p2pvs/loop/RunSpec.h>

#include "ConfigNode.h"

namespace p2pvs
{

/*!
  The options of `robot: {type: kuka_rsi, ...}` (docs/config.md#robot-kuka_rsi): the endpoint's addresses, SENTYPE,
  timeouts, the cumulative caps. `tau` is the servo's control period (the expected telegram period). Finishes `o`.
*/
KukaRsiSpec readKukaRsi(const ConfigNode &o, double tau);

/*!
  A `p2pvs rsi-controller` config (config/rsi/controller.yaml): its scenario (a servo config, read completely and
  relative to this file), the controller's ETHERNET, POSCORR and POSCORRMON settings, its clock and its faults.
  Throws ConfigError naming the file and the key.
*/
RsiControllerSpec loadRsiControllerConfig(const ConfigNode &root);
RsiControllerSpec loadRsiControllerConfigFile(const std::string &path);

} // namespace p2pvs
