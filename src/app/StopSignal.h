// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <atomic>

namespace p2pvs
{

//! Installs handlers for SIGINT and SIGTERM that set the flag returned (once set, it stays set).
const std::atomic<bool> &installStopSignals();

} // namespace p2pvs
