// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/VideoEncoder.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace p2pvs
{

VideoEncoder::VideoEncoder(const std::string &path, const cv::Size &size, double fps) : m_path(path), m_size(size)
{
  if (size.width % 2 || size.height % 2)
    throw std::runtime_error("video: " + path + ": H.264 needs an even frame size");
  if (!std::filesystem::path(path).parent_path().empty())
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  // 'avc1' is the MP4 tag of H.264; OpenCV's FFmpeg backend maps it to libx264 (or another H.264 encoder).
  const struct {
    const char *fourcc, *codec;
  } tries[] = {{"avc1", "h264"}, {"mp4v", "mpeg4"}};
  for (const auto &t : tries) {
    const int fourcc = cv::VideoWriter::fourcc(t.fourcc[0], t.fourcc[1], t.fourcc[2], t.fourcc[3]);
    if (m_writer.open(path, cv::CAP_FFMPEG, fourcc, fps, size, true)) {
      m_codec = t.codec;
      break;
    }
  }
  if (m_codec.empty())
    throw std::runtime_error("video: " + path +
                             ": OpenCV's FFmpeg backend opens neither H.264 ('avc1') nor MPEG-4 ('mp4v') for writing "
                             "(is OpenCV built with FFmpeg, and FFmpeg with libx264?)");
  if (m_codec != "h264")
    std::cerr << "warning: video: H.264 is not available here; " << path << " is MPEG-4 Part 2 (mp4v)\n";
}

VideoEncoder::~VideoEncoder()
{
  try {
    close();
  } catch (const std::exception &e) {
    std::cerr << "error: " << e.what() << "\n";
  }
}

void VideoEncoder::write(const cv::Mat &bgr)
{
  if (m_closed)
    throw std::runtime_error("video: " + m_path + ": write after close");
  if (bgr.size() != m_size || bgr.type() != CV_8UC3)
    throw std::runtime_error("video: " + m_path + ": frame is not " + std::to_string(m_size.width) + "x" +
                             std::to_string(m_size.height) + " BGR"); // VideoWriter would drop it silently
  const auto t0 = std::chrono::steady_clock::now();
  m_writer.write(bgr);
  m_encodeMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++m_frames;
}

void VideoEncoder::close()
{
  if (m_closed)
    return;
  m_closed = true;
  const auto t0 = std::chrono::steady_clock::now();
  m_writer.release(); // flushes the encoder's delayed frames and writes the MP4 index
  m_encodeMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(m_path, ec);
  if (ec || bytes == 0)
    throw std::runtime_error("video: " + m_path + ": nothing was written");
  if (m_frames == 0)
    throw std::runtime_error("video: " + m_path + ": the run gave no frame (shorter than one frame period?)");
}

} // namespace p2pvs
