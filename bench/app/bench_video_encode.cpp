// SPDX-License-Identifier: GPL-2.0-or-later
// The video encoder alone, on the frames of a video the recorder made: CPU time per frame of the BGR to YUV 4:2:0
// conversion and of libx264 for each speed preset, the file size, and the PSNR of the result against its input.
// Usage: bench_video_encode VIDEO.mp4 [FRAMES] (FRAMES: how many of its first frames, 300 unless told).
// Everything runs in this thread (x264 with one thread of its own), timed in the thread's CPU time, so the figures
// hold on a loaded machine; run it under taskset -c 0 to compare with bench_full_loop.
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "video/LibavSink.h"
#include "video/ThreadCpuClock.h"

int main(int argc, char **argv)
{
  if (argc < 2) {
    std::cerr << "usage: bench_video_encode VIDEO.mp4 [FRAMES]\n";
    return 2;
  }
  const int wanted = argc > 2 ? std::atoi(argv[2]) : 300;
  cv::VideoCapture cap(argv[1], cv::CAP_FFMPEG);
  if (!cap.isOpened()) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 1;
  }
  std::vector<cv::Mat> frames;
  cv::Mat f;
  while (static_cast<int>(frames.size()) < wanted && cap.read(f))
    frames.push_back(f.clone());
  if (frames.empty()) {
    std::cerr << "no frame in " << argv[1] << "\n";
    return 1;
  }
  const cv::Size size = frames.front().size();
  std::cout << frames.size() << " frames of " << size.width << "x" << size.height << " from " << argv[1] << "\n";
  const std::string out = (std::filesystem::temp_directory_path() / "p2pvs_bench_video_encode.mp4").string();
  // The presets with the recorder's tune, then ultrafast with others (animation alone has two B-frames).
  const p2pvs::H264Settings recorder;
  std::vector<std::pair<std::string, std::string>> variants;
  for (const char *preset : {"medium", "veryfast", "superfast", "ultrafast"})
    variants.emplace_back(preset, recorder.tune);
  for (const char *tune : {"animation", "zerolatency", ""})
    variants.emplace_back("ultrafast", tune);
  for (const auto &[preset, tune] : variants) {
    p2pvs::H264Settings h;
    h.preset = preset;
    h.tune = tune;
    double total = 0, convert = 0;
    {
      p2pvs::LibavSink sink(out, size, 30.0, h);
      const double t0 = p2pvs::threadCpuMs();
      for (const cv::Mat &frame : frames)
        sink.write(frame);
      sink.close();
      total = p2pvs::threadCpuMs() - t0;
      convert = sink.convertMs();
    }
    cv::VideoCapture back(out, cv::CAP_FFMPEG);
    double psnr = 0;
    size_t n = 0;
    while (n < frames.size() && back.read(f))
      psnr += cv::PSNR(f, frames[n++]);
    const double k = 1.0 / static_cast<double>(frames.size());
    std::cout << std::fixed << std::setprecision(2) << std::setw(9) << preset << " tune "
              << (h.tune.empty() ? "none" : h.tune) << " crf " << h.crf << ": per frame " << total * k
              << " ms CPU (BGR to YUV " << convert * k << ", x264 and muxing " << (total - convert) * k << "), "
              << std::filesystem::file_size(out) / 1024 << " KiB, PSNR " << (n ? psnr / static_cast<double>(n) : 0.0)
              << " dB over " << n << " frames\n";
  }
  std::filesystem::remove(out);
  return 0;
}
