// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/VideoEncoder.h"

#include <chrono>
#include <filesystem>
#include <iostream>

#include <pthread.h>
#include <stdexcept>

#include "video/LibavSink.h"
#include "video/ThreadCpuClock.h"

namespace p2pvs
{

namespace
{
double msSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

VideoEncoder::VideoEncoder(const std::string &path, const cv::Size &size, double fps, std::size_t queueDepth)
    : VideoEncoder(std::make_unique<LibavSink>(path, size, fps), path, size, queueDepth)
{
}

VideoEncoder::VideoEncoder(std::unique_ptr<FrameSink> sink, const std::string &name, const cv::Size &size,
                           std::size_t queueDepth)
    : m_sink(std::move(sink)), m_name(name), m_size(size), m_depth(std::max<std::size_t>(queueDepth, 1))
{
  if (!m_sink)
    throw std::invalid_argument("video: " + name + ": no sink");
  m_codec = m_sink->codec();
  m_thread = std::thread(&VideoEncoder::work, this);
}

VideoEncoder::~VideoEncoder()
{
  try {
    close();
  } catch (const std::exception &e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  if (m_thread.joinable()) // close() threw before joining: never leave the thread running
    m_thread.join();
}

void VideoEncoder::check(const cv::Mat &bgr) const
{
  if (bgr.size() != m_size || bgr.type() != CV_8UC3)
    throw std::runtime_error("video: " + m_name + ": frame is not " + std::to_string(m_size.width) + "x" +
                             std::to_string(m_size.height) + " BGR"); // VideoWriter would drop it silently
}

void VideoEncoder::rethrow()
{
  m_reported = true;
  std::rethrow_exception(m_error);
}

void VideoEncoder::write(const cv::Mat &bgr)
{
  check(bgr);
  cv::Mat b = buffer();
  bgr.copyTo(b);
  submit(std::move(b));
}

cv::Mat VideoEncoder::buffer()
{
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_free.empty()) {
      cv::Mat b = std::move(m_free.back());
      m_free.pop_back();
      return b;
    }
  }
  return cv::Mat(m_size, CV_8UC3);
}

void VideoEncoder::submit(cv::Mat &&bgr)
{
  check(bgr);
  std::unique_lock<std::mutex> lock(m_mutex);
  if (m_error)
    rethrow();
  if (m_stop)
    throw std::runtime_error("video: " + m_name + ": write after close");
  if (m_queue.size() >= m_depth) {
    const auto t0 = std::chrono::steady_clock::now();
    m_changed.wait(lock, [&] { return m_queue.size() < m_depth || m_error; });
    m_waitMs += msSince(t0);
    if (m_error)
      rethrow();
  }
  m_queue.push_back(std::move(bgr));
  m_changed.notify_all();
}

void VideoEncoder::work()
{
  pthread_setname_np(pthread_self(), "p2pvs-encoder"); // a name profilers and top show
  std::unique_lock<std::mutex> lock(m_mutex);
  for (;;) {
    m_changed.wait(lock, [&] { return m_stop || !m_queue.empty(); });
    if (m_queue.empty())
      break; // stopped, and every frame is written
    cv::Mat frame = std::move(m_queue.front());
    m_queue.pop_front();
    m_changed.notify_all(); // room in the queue
    lock.unlock();
    std::exception_ptr error;
    const double t0 = threadCpuMs();
    try {
      m_sink->write(frame);
    } catch (...) {
      error = std::current_exception();
    }
    const double ms = threadCpuMs() - t0;
    lock.lock();
    m_encodeMs += ms;
    if (error) {
      m_error = error;
      m_queue.clear();
      m_changed.notify_all();
      return;
    }
    ++m_frames;
    m_free.push_back(std::move(frame));
  }
  lock.unlock();
  // The flush of the encoder's delayed frames is encoding too: here, not on the caller's thread.
  std::exception_ptr error;
  const double t0 = threadCpuMs();
  try {
    m_sink->close();
  } catch (...) {
    error = std::current_exception();
  }
  const double ms = threadCpuMs() - t0;
  lock.lock();
  m_encodeMs += ms;
  m_error = error;
}

void VideoEncoder::close()
{
  if (m_closed)
    return;
  m_closed = true;
  const auto t0 = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_stop = true;
  }
  m_changed.notify_all();
  m_thread.join();
  m_waitMs += msSince(t0);
  if (m_error) {
    if (m_reported) // write() threw it already
      return;
    rethrow();
  }
  if (m_frames == 0)
    throw std::runtime_error("video: " + m_name + ": the run gave no frame (shorter than one frame period?)");
}

unsigned int VideoEncoder::frames() const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_frames;
}

double VideoEncoder::encodeMs() const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_encodeMs;
}

} // namespace p2pvs
