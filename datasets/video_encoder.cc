#include "datasets/video_encoder.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}

namespace windbob::synth {

namespace {
std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}
}  // namespace

struct H264Writer::Impl {
  std::string path, tmp_path;
  int width = 0, height = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool finished = false;

  void check(int code, const char* what) const {
    if (code < 0) throw std::runtime_error(path + ": " + what + ": " + av_error(code));
  }

  void drain(bool flushing) {
    for (;;) {
      const int r = avcodec_receive_packet(enc, packet);
      if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return;
      check(r, "encoding failed");
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(fmt, packet), "writing a packet failed");
    }
  }

  ~Impl() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
    if (!finished && !tmp_path.empty()) std::remove(tmp_path.c_str());
  }
};

H264Writer::H264Writer(std::string path, int width, int height, int fps_num, int fps_den,
                       const EncoderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = std::move(path);
  m.tmp_path = m.path + ".partial";
  m.width = width;
  m.height = height;
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw std::invalid_argument(m.path + ": H.264 4:2:0 needs even, positive frame sizes");
  av_log_set_level(AV_LOG_ERROR);  // x264's per-file statistics are noise here
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) throw std::runtime_error("libavcodec was built without libx264");
  m.check(avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.tmp_path.c_str()),
          "cannot create an MP4 container");
  m.stream = avformat_new_stream(m.fmt, nullptr);
  if (!m.stream) throw std::runtime_error(m.path + ": cannot add a video stream");
  m.enc = avcodec_alloc_context3(codec);
  m.enc->width = width;
  m.enc->height = height;
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  m.enc->time_base = AVRational{fps_den, fps_num};
  m.enc->framerate = AVRational{fps_num, fps_den};
  m.enc->gop_size = 2 * fps_num / std::max(1, fps_den);  // a keyframe every 2 s, like webcams
  m.enc->thread_count = options.threads;
  // OpenCV's BGR→I420 is BT.601 limited range; say so, so decoders convert back alike.
  m.enc->colorspace = AVCOL_SPC_SMPTE170M;
  m.enc->color_primaries = AVCOL_PRI_SMPTE170M;
  m.enc->color_trc = AVCOL_TRC_SMPTE170M;
  m.enc->color_range = AVCOL_RANGE_MPEG;
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(m.enc->priv_data, "preset", options.preset.c_str(), 0);
  av_opt_set(m.enc->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
  m.check(avcodec_open2(m.enc, codec, nullptr), "cannot open the H.264 encoder");
  m.check(avcodec_parameters_from_context(m.stream->codecpar, m.enc), "codec parameters");
  m.stream->time_base = m.enc->time_base;
  m.stream->avg_frame_rate = m.enc->framerate;
  m.check(avio_open(&m.fmt->pb, m.tmp_path.c_str(), AVIO_FLAG_WRITE), "cannot open for writing");
  m.check(avformat_write_header(m.fmt, nullptr), "cannot write the MP4 header");
  m.frame = av_frame_alloc();
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  m.check(av_frame_get_buffer(m.frame, 0), "cannot allocate a frame");
  m.packet = av_packet_alloc();
}

H264Writer::~H264Writer() = default;

void H264Writer::write(const cv::Mat& i420) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error(m.path + ": write after finish");
  if (i420.type() != CV_8UC1 || i420.cols != m.width || i420.rows != m.height * 3 / 2 ||
      !i420.isContinuous())
    throw std::invalid_argument(m.path + ": expected a continuous I420 frame of the video's size");
  m.check(av_frame_make_writable(m.frame), "frame not writable");
  const uint8_t* src = i420.data;
  const int cw = m.width / 2, ch = m.height / 2;
  for (int y = 0; y < m.height; ++y)
    std::memcpy(m.frame->data[0] + y * m.frame->linesize[0], src + y * m.width, m.width);
  src += m.width * m.height;
  for (int p = 1; p <= 2; ++p) {
    for (int y = 0; y < ch; ++y)
      std::memcpy(m.frame->data[p] + y * m.frame->linesize[p], src + y * cw, cw);
    src += cw * ch;
  }
  m.frame->pts = frames_++;
  m.check(avcodec_send_frame(m.enc, m.frame), "encoding failed");
  m.drain(false);
}

void H264Writer::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.check(avcodec_send_frame(m.enc, nullptr), "flushing the encoder failed");
  m.drain(true);
  m.check(av_write_trailer(m.fmt), "cannot write the MP4 trailer");
  m.check(avio_closep(&m.fmt->pb), "cannot close the file");
  std::error_code ec;
  std::filesystem::rename(m.tmp_path, m.path, ec);
  if (ec) throw std::runtime_error(m.path + ": cannot move the finished video into place: " +
                                   ec.message());
  m.finished = true;
}

}  // namespace windbob::synth
