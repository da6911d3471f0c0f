// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace p2pvs
{

/*!
  An MP4 file written through OpenCV's VideoWriter with its FFmpeg backend: H.264 ('avc1', libx264) when this
  OpenCV's FFmpeg has it, else MPEG-4 Part 2 ('mp4v') with a warning on stderr. Throws std::runtime_error when
  neither opens, when a frame does not fit, or when close() finds no video on disk: a run never ends silently
  without its video.
*/
class VideoEncoder
{
public:
  VideoEncoder(const std::string &path, const cv::Size &size, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder &) = delete;
  VideoEncoder &operator=(const VideoEncoder &) = delete;

  void write(const cv::Mat &bgr);
  //! Finishes the file and checks it is there; idempotent.
  void close();

  const std::string &codec() const { return m_codec; } //!< "h264" or "mpeg4"
  unsigned int frames() const { return m_frames; }
  double encodeMs() const { return m_encodeMs; } //!< wall-clock time inside VideoWriter::write, summed

private:
  std::string m_path;
  cv::Size m_size;
  cv::VideoWriter m_writer;
  std::string m_codec;
  unsigned int m_frames = 0;
  double m_encodeMs = 0;
  bool m_closed = false;
};

} // namespace p2pvs
