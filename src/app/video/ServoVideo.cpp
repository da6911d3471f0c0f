// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/ServoVideo.h"

#include <filesystem>
#include <stdexcept>

#include <p2pvs/sim/D435.h>

namespace p2pvs
{

void addVideoOptions(CLI::App &servo, VideoCliOptions &o)
{
  servo.add_option("--video", o.file,
                   "Also write an H.264 MP4 of the run (outside view, camera depth with the feature, live errors and "
                   "speeds) at 30 fps of simulated time; a relative FILE goes into the --out folder");
  servo.add_option("--video-size", o.size, "Video frame size WIDTHxHEIGHT, even numbers")->capture_default_str();
}

cv::Size parseVideoSize(const std::string &text)
{
  const auto x = text.find('x');
  try {
    if (x != std::string::npos) {
      size_t a = 0, b = 0;
      const int w = std::stoi(text.substr(0, x), &a), h = std::stoi(text.substr(x + 1), &b);
      if (a == x && b == text.size() - x - 1 && w >= 320 && h >= 180 && w % 2 == 0 && h % 2 == 0)
        return {w, h};
    }
  } catch (const std::logic_error &) {
  }
  throw std::invalid_argument("--video-size '" + text + "': expected WIDTHxHEIGHT, even, at least 320x180");
}

std::unique_ptr<VideoRecorder> makeServoVideo(const VideoCliOptions &o, const std::string &outDir,
                                              const RunSpec &config, const Rig &rig)
{
  if (o.file.empty())
    return nullptr;
  VideoSettings s;
  const std::filesystem::path f(o.file);
  s.path = (f.is_absolute() ? f : std::filesystem::path(outDir) / f).string();
  s.size = parseVideoSize(o.size);
  // With a D435 in the loop the video shows its frames (completed where the loop rendered only its search window),
  // and the scene it renders; else its own view of the default.
  if (const D435CameraSpec *d435 = d435Of(config))
    return std::make_unique<VideoRecorder>(s, config, rig, config.scene, d435->d435.camera, &d435->d435.settings);
  return std::make_unique<VideoRecorder>(s, config, rig, videoScene(config, rig), d435Camera());
}

} // namespace p2pvs
