// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <p2pvs/sim/Kr120Params.h>

namespace p2pvs::test
{

//! config/kr120r2500pro.yaml, read with bare yaml-cpp until the app's checked loader takes over.
Kr120Params loadKr120TestParams(const std::string &path = "config/kr120r2500pro.yaml");

//! The servo config's camera-to-tool transform (REFERENCE.md section 1): translation (0, 0.15, 0).
vpHomogeneousMatrix paperCMt();

} // namespace p2pvs::test
