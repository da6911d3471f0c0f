// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "video/VideoEncoder.h"

namespace p2pvs
{

//! How LibavSink asks libx264 to encode: its speed preset, its tune and the constant rate factor.
struct H264Settings {
  /*!
    x264's "ultrafast": a fifth of the CPU time of the default "medium" (no CABAC, no B-frames, no deblocking, the
    cheapest motion search), some three times the bits at the same rate factor, and on these pictures (flat colours,
    sharp edges, little motion) the same to the eye: bench_video_encode measures both on a recorded run.
  */
  std::string preset = "ultrafast";
  /*!
    "animation": deblocks less and spends bits on flat areas, as cartoons (and plots and renders) want; it also adds
    two B-frames, which "zerolatency" takes away again (with the lookahead): on a recorded run x264 then takes 15%
    less CPU time for 7% more bytes and the same PSNR (bench_video_encode).
  */
  std::string tune = "animation,zerolatency";
  /*!
    Constant rate factor: 0 lossless, 51 worst, x264's default 23. 20 keeps the plots' one-pixel lines and the
    small text as sharp as the "medium" preset at 23 did (OpenCV's writer, before).
  */
  int crf = 20;
};

/*!
  An MP4 written with FFmpeg's libraries directly (libavformat's mp4 muxer, libavcodec's libx264; BGR to YUV
  4:2:0 by OpenCV's cvtColor: 0.8 against libswscale's 1.0 ms a 720p frame, and nearer the input, 44.7 against 40.2
  dB PSNR on a recorded run): unlike OpenCV's VideoWriter, the preset, tune and rate
  factor are ours to choose. Without libx264 in this FFmpeg, MPEG-4 Part 2 with a warning on stderr; throws
  std::runtime_error when neither opens or when close() finds no video on disk. x264 runs in one thread: the encoder's
  own thread already runs beside the loop.
*/
class LibavSink : public FrameSink
{
public:
  LibavSink(const std::string &path, const cv::Size &size, double fps, const H264Settings &h264 = {});
  ~LibavSink() override;
  void write(const cv::Mat &bgr) override;
  void close() override;
  std::string codec() const override { return m_codec; } //!< "h264" or "mpeg4"
  //! CPU time (ms) of the writing thread in the BGR to YUV conversion, summed over the frames.
  double convertMs() const { return m_convertMs; }

private:
  struct Impl;
  std::unique_ptr<Impl> m;
  std::string m_path, m_codec;
  double m_convertMs = 0;
};

} // namespace p2pvs
