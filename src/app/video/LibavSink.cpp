// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/LibavSink.h"

#include "video/ThreadCpuClock.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}

namespace p2pvs
{

namespace
{
std::string avError(int code)
{
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}
} // namespace

struct LibavSink::Impl {
  std::string path;
  AVFormatContext *format = nullptr;
  AVCodecContext *codec = nullptr;
  AVStream *stream = nullptr;
  AVFrame *frame = nullptr;
  AVPacket *packet = nullptr;
  cv::Mat i420; //!< the frame in YUV 4:2:0, planes one after the other
  std::int64_t next = 0;
  bool headerWritten = false, trailerWritten = false;

  ~Impl()
  {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb)
        avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  [[noreturn]] void fail(const std::string &what, int code) const
  {
    throw std::runtime_error("video: " + path + ": " + what + (code < 0 ? ": " + avError(code) : std::string()));
  }

  //! Hands every packet the encoder has ready to the muxer.
  void drain()
  {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
        return;
      if (r < 0)
        fail("encoding", r);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(format, packet); // takes the packet's reference
      if (w < 0)
        fail("writing", w);
    }
  }

  void send(const AVFrame *f)
  {
    const int r = avcodec_send_frame(codec, f);
    if (r < 0)
      fail("encoding", r);
    drain();
  }
};

LibavSink::LibavSink(const std::string &path, const cv::Size &size, double fps, const H264Settings &h264)
    : m(std::make_unique<Impl>()), m_path(path)
{
  m->path = path;
  // x264's report of its settings and statistics (info level) would fill every run's output: warnings and errors only.
  if (av_log_get_level() > AV_LOG_WARNING)
    av_log_set_level(AV_LOG_WARNING);
  if (size.width % 2 || size.height % 2)
    throw std::runtime_error("video: " + path + ": H.264 needs an even frame size");
  if (!(fps > 0))
    throw std::runtime_error("video: " + path + ": the frame rate must be positive");
  if (!std::filesystem::path(path).parent_path().empty())
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());

  int r = avformat_alloc_output_context2(&m->format, nullptr, "mp4", path.c_str());
  if (r < 0 || !m->format)
    m->fail("no mp4 muxer", r);
  const AVCodec *encoder = avcodec_find_encoder_by_name("libx264");
  m_codec = "h264";
  if (!encoder) {
    encoder = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    m_codec = "mpeg4";
  }
  if (!encoder)
    m->fail("this FFmpeg has neither libx264 nor an MPEG-4 encoder", 0);
  m->stream = avformat_new_stream(m->format, nullptr);
  m->codec = avcodec_alloc_context3(encoder);
  m->frame = av_frame_alloc();
  m->packet = av_packet_alloc();
  if (!m->stream || !m->codec || !m->frame || !m->packet)
    m->fail("out of memory", AVERROR(ENOMEM));

  AVCodecContext *c = m->codec;
  c->width = size.width;
  c->height = size.height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  // Frame n at n / fps: the time base is one frame (a rational near fps when it is not an integer).
  const AVRational rate = av_d2q(fps, 1 << 16);
  c->framerate = rate;
  c->time_base = av_inv_q(rate);
  c->thread_count = 1;
  // BT.601 in limited range, as OpenCV's BGR to I420 converts; said in the stream, so players agree.
  c->colorspace = AVCOL_SPC_SMPTE170M;
  c->color_range = AVCOL_RANGE_MPEG;
  if (m->format->oformat->flags & AVFMT_GLOBALHEADER)
    c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary *options = nullptr;
  if (m_codec == "h264") {
    av_dict_set(&options, "preset", h264.preset.c_str(), 0);
    if (!h264.tune.empty())
      av_dict_set(&options, "tune", h264.tune.c_str(), 0);
    av_dict_set_int(&options, "crf", h264.crf, 0);
  } else {
    c->bit_rate = static_cast<std::int64_t>(4.0 * size.width * size.height * fps / 30.0); // MPEG-4 needs a rate
  }
  r = avcodec_open2(c, encoder, &options);
  AVDictionaryEntry *unused = av_dict_get(options, "", nullptr, AV_DICT_IGNORE_SUFFIX);
  const std::string unusedKey = unused ? unused->key : "";
  av_dict_free(&options);
  if (r < 0)
    m->fail("opening " + std::string(encoder->name), r);
  if (!unusedKey.empty())
    m->fail(std::string(encoder->name) + " does not take the option " + unusedKey, 0);
  if (m_codec != "h264")
    std::cerr << "warning: video: H.264 (libx264) is not available here; " << path << " is MPEG-4 Part 2\n";

  r = avcodec_parameters_from_context(m->stream->codecpar, c);
  if (r < 0)
    m->fail("stream parameters", r);
  m->stream->time_base = c->time_base;
  m->stream->avg_frame_rate = rate;

  m->frame->format = c->pix_fmt;
  m->frame->width = c->width;
  m->frame->height = c->height;
  // The frame's planes one after the other, as cv::cvtColor writes I420: converted into them, not copied.
  const int W = size.width, H = size.height;
  m->frame->buf[0] = av_buffer_alloc(static_cast<size_t>(W) * H * 3 / 2 + AV_INPUT_BUFFER_PADDING_SIZE);
  if (!m->frame->buf[0])
    m->fail("frame buffer", AVERROR(ENOMEM));
  m->frame->data[0] = m->frame->buf[0]->data;
  m->frame->data[1] = m->frame->data[0] + W * H;
  m->frame->data[2] = m->frame->data[1] + W * H / 4;
  m->frame->linesize[0] = W;
  m->frame->linesize[1] = m->frame->linesize[2] = W / 2;
  m->frame->extended_data = m->frame->data;

  r = avio_open(&m->format->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (r < 0)
    m->fail("cannot open for writing", r);
  r = avformat_write_header(m->format, nullptr);
  if (r < 0)
    m->fail("writing the header", r);
  m->headerWritten = true;
}

LibavSink::~LibavSink() = default;

void LibavSink::write(const cv::Mat &bgr)
{
  if (m->trailerWritten)
    throw std::runtime_error("video: " + m_path + ": write after close");
  if (bgr.cols != m->codec->width || bgr.rows != m->codec->height || bgr.type() != CV_8UC3)
    throw std::runtime_error("video: " + m_path + ": frame of the wrong size or type");
  // The encoder may still hold the buffer of an earlier frame (libx264 copies its input, so this rarely copies).
  const int r = av_frame_make_writable(m->frame);
  if (r < 0)
    m->fail("frame buffer", r);
  const double t0 = threadCpuMs();
  // OpenCV's BT.601 limited-range conversion (vector code), straight into the frame's planes while they are the
  // ones allocated above; if the encoder had kept that buffer, into one I420 buffer and then the frame's planes
  // (whose rows may be padded).
  const int W = bgr.cols, H = bgr.rows;
  AVFrame *f = m->frame;
  if (f->linesize[0] == W && f->linesize[1] == W / 2 && f->linesize[2] == W / 2 && f->data[1] == f->data[0] + W * H &&
      f->data[2] == f->data[1] + W * H / 4) {
    cv::Mat planes(H * 3 / 2, W, CV_8UC1, f->data[0]);
    cv::cvtColor(bgr, planes, cv::COLOR_BGR2YUV_I420);
  } else {
    cv::cvtColor(bgr, m->i420, cv::COLOR_BGR2YUV_I420);
    const std::uint8_t *planes[4] = {m->i420.data, m->i420.data + W * H, m->i420.data + W * H + W * H / 4, nullptr};
    const int lines[4] = {W, W / 2, W / 2, 0};
    av_image_copy(f->data, f->linesize, planes, lines, AV_PIX_FMT_YUV420P, W, H);
  }
  m_convertMs += threadCpuMs() - t0;
  m->frame->pts = m->next++;
  m->send(m->frame);
}

void LibavSink::close()
{
  if (m->trailerWritten)
    return;
  m->trailerWritten = true;
  m->send(nullptr);                          // flushes the frames x264 holds back for its lookahead and B-frames
  const int r = av_write_trailer(m->format); // the MP4 index
  if (r < 0)
    m->fail("writing the index", r);
  avio_closep(&m->format->pb);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(m_path, ec);
  if (ec || bytes == 0 || m->next == 0)
    throw std::runtime_error("video: " + m_path + ": nothing was written");
}

} // namespace p2pvs
