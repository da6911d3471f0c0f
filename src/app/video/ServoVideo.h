// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include <p2pvs/sim/Robot.h>

#include "video/VideoRecorder.h"
#include <p2pvs/loop/RunSpec.h>

namespace p2pvs
{

//! `p2pvs servo`'s video options, as typed.
struct VideoCliOptions {
  std::string file; //!< empty: no video
  std::string size = "1280x720";
};

void addVideoOptions(CLI::App &servo, VideoCliOptions &o);

//! Parses "WIDTHxHEIGHT"; throws std::invalid_argument naming what is wrong.
cv::Size parseVideoSize(const std::string &text);

/*!
  The run's recorder, or nullptr without --video. A relative file goes into the output folder. With camera: d435
  the depth panel shows the loop's frames in the scene the loop renders: the detector's search window as the loop
  rendered it, the rest of the picture from the recorder's own D435 frame at the panel's size (the loop's sensor
  renders its window only, with or without video). With camera: ideal the scene is videoScene()'s and the panel
  shows the D435's 848x480 view, rendered without sensor effects.
*/
std::unique_ptr<VideoRecorder> makeServoVideo(const VideoCliOptions &o, const std::string &outDir,
                                              const RunSpec &config, const Rig &rig);

} // namespace p2pvs
