// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <p2pvs/sim/Kr120Params.h>

#include "ConfigNode.h"

namespace p2pvs
{

//! Reads and checks a robot file like config/kr120r2500pro.yaml; throws ConfigError naming the key.
Kr120Params loadKr120Params(const ConfigNode &root);
Kr120Params loadKr120ParamsFile(const std::string &path);

} // namespace p2pvs
