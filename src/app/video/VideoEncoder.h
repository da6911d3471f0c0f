// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

namespace p2pvs
{

//! Where the encoder's thread sends the frames, one at a time and in order.
class FrameSink
{
public:
  virtual ~FrameSink() = default;
  virtual void write(const cv::Mat &bgr) = 0;
  //! After the last frame: finishes the output and checks it; throws std::runtime_error when it is not there.
  virtual void close() = 0;
  virtual std::string codec() const = 0;
};

/*!
  Encodes frames on a thread of its own, so that the caller only waits when `queueDepth` frames are already waiting
  (then it blocks until one is taken: memory stays bounded, no frame is dropped). Frames go to the sink in the order
  given. An error of the sink on the thread is kept and thrown (std::runtime_error naming the file) by the next
  write() or by close(); the frames after it are not encoded. The frame buffers are recycled, so a steady stream
  allocates nothing. A run never ends silently without its video: close() throws when no frame was written.
*/
class VideoEncoder
{
public:
  //! The MP4 at `path` (LibavSink: H.264 by libx264, ultrafast).
  VideoEncoder(const std::string &path, const cv::Size &size, double fps, std::size_t queueDepth = kQueueDepth);
  //! Any sink; `name` stands for it in messages.
  VideoEncoder(std::unique_ptr<FrameSink> sink, const std::string &name, const cv::Size &size,
               std::size_t queueDepth = kQueueDepth);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder &) = delete;
  VideoEncoder &operator=(const VideoEncoder &) = delete;

  //! Queues a copy of the frame (BGR, the encoder's size); throws when it does not fit or the thread has failed.
  void write(const cv::Mat &bgr);
  //! A frame-sized buffer to fill and hand back with submit(): saves write()'s copy when the caller keeps frames.
  cv::Mat buffer();
  //! Queues a frame from buffer() (or any frame of the right size and type) without copying it.
  void submit(cv::Mat &&bgr);
  //! Waits for the queue to drain, stops the thread, finishes the file and checks it; idempotent.
  void close();

  std::string codec() const { return m_codec; }
  unsigned int frames() const;               //!< frames the sink has taken
  double encodeMs() const;                   //!< CPU time of the thread inside the sink (writes and the final flush)
  double waitMs() const { return m_waitMs; } //!< wall-clock time the caller was blocked: full queue, drain

  static constexpr std::size_t kQueueDepth = 4;

private:
  void check(const cv::Mat &bgr) const;
  void work();
  [[noreturn]] void rethrow();

  std::unique_ptr<FrameSink> m_sink;
  std::string m_name, m_codec;
  cv::Size m_size;
  std::size_t m_depth;
  mutable std::mutex m_mutex;
  std::condition_variable m_changed; //!< a frame was queued or taken, or the thread stopped
  std::deque<cv::Mat> m_queue;
  std::vector<cv::Mat> m_free; //!< buffers the thread is done with
  bool m_stop = false;
  std::exception_ptr m_error;
  unsigned int m_frames = 0;
  double m_encodeMs = 0, m_waitMs = 0;
  bool m_closed = false, m_reported = false;
  std::thread m_thread; //!< last: starts once everything it reads is there
};

} // namespace p2pvs
