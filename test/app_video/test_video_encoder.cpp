// SPDX-License-Identifier: GPL-2.0-or-later
// The threaded encoder: every frame reaches the sink once and in order, the caller is held back only by a full
// queue, and an error on the encoder's thread comes back to the caller.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fstream>
#include <iterator>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "video/LibavSink.h"
#include "video/VideoEncoder.h"

using namespace p2pvs;

namespace
{

const cv::Size kSize(64, 36);

// Frame n: every pixel holds n in its first two channels (low and high byte), so the sink can read it back.
cv::Mat numbered(int n)
{
  return cv::Mat(kSize, CV_8UC3, cv::Scalar(n & 255, (n >> 8) & 255, 77));
}
int number(const cv::Mat &m)
{
  const cv::Vec3b p = m.at<cv::Vec3b>(kSize.height - 1, kSize.width - 1);
  return p[0] | (p[1] << 8);
}

//! Records the numbers of the frames it is given; optionally held shut, or failing at one frame or at close.
struct RecordingSink : FrameSink {
  struct Log {
    std::mutex mutex;
    std::vector<int> frames;
    std::vector<std::thread::id> threads;
    bool closed = false;
  };
  explicit RecordingSink(std::shared_ptr<Log> into, int failAtFrame = -1, bool failAtClose = false)
      : log(std::move(into)), failAt(failAtFrame), failClose(failAtClose)
  {
  }
  void write(const cv::Mat &bgr) override
  {
    if (gate.valid())
      gate.wait();
    const int n = number(bgr);
    if (n == failAt)
      throw std::runtime_error("sink refused frame " + std::to_string(n));
    std::lock_guard<std::mutex> lock(log->mutex);
    log->frames.push_back(n);
    log->threads.push_back(std::this_thread::get_id());
  }
  void close() override
  {
    if (failClose)
      throw std::runtime_error("sink could not finish the file");
    std::lock_guard<std::mutex> lock(log->mutex);
    log->closed = true;
  }
  std::string codec() const override { return "test"; }
  std::shared_ptr<Log> log;
  int failAt;
  bool failClose;
  std::shared_future<void> gate; //!< when set, every write waits for it
};

} // namespace

TEST(VideoEncoder, EveryFrameReachesTheSinkOnceInOrderOnAnotherThread)
{
  auto log = std::make_shared<RecordingSink::Log>();
  const int n = 300; // far more than the queue holds, so buffers are recycled many times
  {
    VideoEncoder enc(std::make_unique<RecordingSink>(log), "test", kSize, 3);
    for (int i = 0; i < n; ++i) {
      if (i % 2) {
        enc.write(numbered(i));
      } else { // the caller's own buffer, filled in place
        cv::Mat b = enc.buffer();
        numbered(i).copyTo(b);
        enc.submit(std::move(b));
      }
    }
    enc.close();
    EXPECT_EQ(enc.frames(), unsigned(n));
    EXPECT_EQ(enc.codec(), "test");
  }
  ASSERT_EQ(log->frames.size(), size_t(n));
  for (int i = 0; i < n; ++i)
    ASSERT_EQ(log->frames[size_t(i)], i) << "frame " << i;
  EXPECT_TRUE(log->closed);
  for (const auto &id : log->threads)
    EXPECT_NE(id, std::this_thread::get_id());
}

TEST(VideoEncoder, TheCallerRunsAheadBoundedByTheQueue)
{
  // A sink held shut: the thread takes frame 0 and stays in the sink, the queue of 2 takes frames 1 and 2, and the
  // caller is held at frame 3 until the sink lets go.
  auto log = std::make_shared<RecordingSink::Log>();
  std::promise<void> open;
  auto sink = std::make_unique<RecordingSink>(log);
  sink->gate = open.get_future().share();
  VideoEncoder enc(std::move(sink), "held", kSize, 2);
  for (int i = 0; i < 3; ++i)
    enc.write(numbered(i));
  auto fourth = std::async(std::launch::async, [&] { enc.write(numbered(3)); });
  EXPECT_EQ(fourth.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout)
      << "a fourth frame does not fit while the sink holds the first";
  open.set_value();
  fourth.get();
  EXPECT_GT(enc.waitMs(), 0.0);
  enc.close();
  EXPECT_EQ(enc.frames(), 4u);
  EXPECT_EQ(log->frames, (std::vector<int>{0, 1, 2, 3}));
}

TEST(VideoEncoder, AnErrorOnTheEncodersThreadIsThrownToTheCaller)
{
  auto log = std::make_shared<RecordingSink::Log>();
  VideoEncoder enc(std::make_unique<RecordingSink>(log, 5), "failing", kSize, 2);
  std::string message;
  try {
    for (int i = 0; i < 1000; ++i)
      enc.write(numbered(i));
    enc.close();
  } catch (const std::runtime_error &e) {
    message = e.what();
  }
  EXPECT_NE(message.find("sink refused frame 5"), std::string::npos) << message;
  EXPECT_NO_THROW(enc.close()) << "reported once";
  std::lock_guard<std::mutex> lock(log->mutex);
  EXPECT_EQ(log->frames, (std::vector<int>{0, 1, 2, 3, 4})) << "nothing after the failed frame";
  EXPECT_FALSE(log->closed);
}

TEST(VideoEncoder, AnErrorFinishingTheFileIsThrownByClose)
{
  auto log = std::make_shared<RecordingSink::Log>();
  VideoEncoder enc(std::make_unique<RecordingSink>(log, -1, true), "unfinished", kSize);
  enc.write(numbered(0));
  EXPECT_THROW(
      {
        try {
          enc.close();
        } catch (const std::runtime_error &e) {
          EXPECT_NE(std::string(e.what()).find("could not finish"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

TEST(VideoEncoder, AWrongFrameOrNoFrameIsRefused)
{
  auto log = std::make_shared<RecordingSink::Log>();
  VideoEncoder enc(std::make_unique<RecordingSink>(log), "sizes", kSize);
  EXPECT_THROW(enc.write(cv::Mat(kSize.height, kSize.width + 2, CV_8UC3)), std::runtime_error);
  EXPECT_THROW(enc.write(cv::Mat(kSize, CV_8UC1)), std::runtime_error);
  EXPECT_THROW(enc.close(), std::runtime_error) << "no frame was written";
  EXPECT_THROW(enc.write(numbered(1)), std::runtime_error) << "write after close";
}

TEST(VideoEncoder, TheMp4HoldsEveryFrame)
{
  // A folder of its own: ctest runs the tests of this file side by side, and each removes its folder.
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "p2pvs_test_encoder_ramp" / "ramp.mp4";
  std::filesystem::remove_all(p.parent_path());
  {
    VideoEncoder enc(p.string(), cv::Size(320, 180), 30);
    for (int i = 0; i < 45; ++i)
      enc.write(cv::Mat(180, 320, CV_8UC3, cv::Scalar(4 * i, 128, 255 - 4 * i)));
    enc.close();
    EXPECT_EQ(enc.frames(), 45u);
  }
  cv::VideoCapture cap(p.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  int read = 0;
  cv::Mat f;
  while (cap.read(f)) {
    // The frames come back in order: the blue channel steps by 4 a frame (lossy, so within a few levels).
    EXPECT_NEAR(f.at<cv::Vec3b>(90, 160)[0], 4 * read, 6) << "frame " << read;
    ++read;
  }
  EXPECT_EQ(read, 45);
  std::filesystem::remove_all(p.parent_path());
}

TEST(VideoEncoder, TheH264KeepsThinLinesAndSmallTextAndUsesTheChosenPreset)
{
  // What the video is made of: one-pixel lines, small anti-aliased text, flat colours, moving a little each frame.
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "p2pvs_test_encoder_plots" / "plots.mp4";
  std::filesystem::remove_all(p.parent_path());
  const cv::Size size(640, 360);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 20; ++i) {
    cv::Mat f(size, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::rectangle(f, cv::Rect(0, 0, 320, 200), cv::Scalar(190, 165, 140), cv::FILLED);
    for (int x = 0; x < 600; x += 3)
      cv::line(f, {20 + x, 300 - (x * x / 3000 + i) % 80}, {23 + x, 300 - ((x + 3) * (x + 3) / 3000 + i) % 80},
               cv::Scalar(200, 90, 30), 1, cv::LINE_AA);
    cv::putText(f, "t = " + std::to_string(0.1 * i) + " s (simulated)", {340, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    cv::circle(f, {100 + 4 * i, 100}, 30, cv::Scalar(0, 120, 255), cv::FILLED, cv::LINE_AA);
    frames.push_back(f);
  }
  {
    VideoEncoder enc(std::make_unique<LibavSink>(p.string(), size, 30.0), p.string(), size);
    ASSERT_EQ(enc.codec(), "h264");
    for (const cv::Mat &f : frames)
      enc.write(f);
    enc.close();
  }
  // x264 writes its settings into the stream: the preset's choices (no CABAC, no trellis, one reference, no
  // deblocking) and our rate factor.
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("cabac=0"), std::string::npos);
  EXPECT_NE(bytes.find("trellis=0"), std::string::npos);
  EXPECT_NE(bytes.find("ref=1"), std::string::npos);
  EXPECT_NE(bytes.find("deblock=0"), std::string::npos);
  EXPECT_NE(bytes.find("crf=20.0"), std::string::npos);
  EXPECT_NE(bytes.find("bframes=0"), std::string::npos) << "zerolatency: no B-frames";
  // 35 dB of PSNR and more is where a coding error stops being visible; the 4:2:0 chroma of the colour lines costs
  // the most.
  cv::VideoCapture cap(p.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  cv::Mat got;
  size_t n = 0;
  while (cap.read(got)) {
    ASSERT_LT(n, frames.size());
    EXPECT_GT(cv::PSNR(got, frames[n]), 35.0) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, frames.size());
  std::filesystem::remove_all(p.parent_path());
}

TEST(VideoEncoder, TheLibavSinkRefusesAnOddSizeOrABadRate)
{
  const std::string p = (std::filesystem::temp_directory_path() / "p2pvs_test_encoder_bad.mp4").string();
  EXPECT_THROW(LibavSink(p, cv::Size(321, 180), 30.0), std::runtime_error);
  EXPECT_THROW(LibavSink(p, cv::Size(320, 180), 0.0), std::runtime_error);
  H264Settings wrong;
  wrong.preset = "no-such-preset";
  EXPECT_THROW(LibavSink(p, cv::Size(320, 180), 30.0, wrong), std::runtime_error);
  std::filesystem::remove(p);
}

