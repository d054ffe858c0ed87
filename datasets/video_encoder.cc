#include "datasets/video_encoder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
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

// Stream side data written into the container's header (the MP4 muxer turns a
// display matrix into the track header's matrix).
void add_stream_side_data(AVStream* st, AVPacketSideDataType type, const std::uint8_t* data,
                          size_t size, const std::string& path) {
#if LIBAVFORMAT_VERSION_INT >= AV_VERSION_INT(60, 15, 100)
  AVPacketSideData* sd = av_packet_side_data_new(&st->codecpar->coded_side_data,
                                                 &st->codecpar->nb_coded_side_data, type, size, 0);
  if (!sd) throw std::runtime_error(path + ": cannot add stream side data");
  std::memcpy(sd->data, data, size);
#else
  std::uint8_t* dst = av_stream_new_side_data(st, type, size);
  if (!dst) throw std::runtime_error(path + ": cannot add stream side data");
  std::memcpy(dst, data, size);
#endif
}

// MJPEG is full-range Y'CbCr (JFIF): stretch the limited-range input so its
// colours survive.
void limited_to_full_range(cv::Mat& plane, bool chroma) {
  if (chroma)
    plane.convertTo(plane, CV_8U, 255.0 / 224.0, 128.0 - 128.0 * 255.0 / 224.0);
  else
    plane.convertTo(plane, CV_8U, 255.0 / 219.0, -16.0 * 255.0 / 219.0);
}

}  // namespace

bool have_encoder(const std::string& codec) {
  return avcodec_find_encoder_by_name(codec.c_str()) != nullptr;
}

struct VideoWriter::Impl {
  std::string path, tmp_path;
  int width = 0, height = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool finished = false, full_range = false;
  AVRational frame_period{1, 30};  // nominal, for write()
  std::int64_t last_pts = INT64_MIN;
  cv::Mat plane;  // scratch for range conversion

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

VideoWriter::VideoWriter(std::string path, int width, int height, int fps_num, int fps_den,
                         const EncoderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = std::move(path);
  m.tmp_path = m.path + ".partial";
  m.width = width;
  m.height = height;
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw std::invalid_argument(m.path + ": 4:2:0 video needs even, positive frame sizes");
  const int rot = options.display_rotation_cw_deg;
  if (rot != 0 && rot != 90 && rot != 180 && rot != 270)
    throw std::invalid_argument(m.path + ": display rotation must be 0, 90, 180 or 270 degrees");
  av_log_set_level(AV_LOG_ERROR);  // the encoders' per-file statistics are noise here
  const AVCodec* codec = avcodec_find_encoder_by_name(options.codec.c_str());
  if (!codec)
    throw std::runtime_error("libavcodec was built without the " + options.codec + " encoder");
  // The container from the final name (the partial file's suffix says nothing).
  const AVOutputFormat* container = av_guess_format(nullptr, m.path.c_str(), nullptr);
  if (!container) throw std::runtime_error(m.path + ": no container for this file name");
  m.check(avformat_alloc_output_context2(&m.fmt, container, nullptr, m.tmp_path.c_str()),
          "cannot create the container");
  m.stream = avformat_new_stream(m.fmt, nullptr);
  if (!m.stream) throw std::runtime_error(m.path + ": cannot add a video stream");
  m.enc = avcodec_alloc_context3(codec);
  m.enc->width = width;
  m.enc->height = height;
  m.full_range = options.codec == "mjpeg";
  m.enc->pix_fmt = m.full_range ? AV_PIX_FMT_YUVJ420P : AV_PIX_FMT_YUV420P;
  m.frame_period = AVRational{fps_den, fps_num};
  m.enc->time_base = options.ticks_per_s > 0 ? AVRational{1, options.ticks_per_s} : m.frame_period;
  m.enc->framerate = AVRational{fps_num, fps_den};
  m.enc->gop_size = options.keyframe_interval_frames > 0 ? options.keyframe_interval_frames
                                                         : 2 * fps_num / std::max(1, fps_den);
  m.enc->thread_count = options.threads;
  // OpenCV's BGR→I420 is BT.601 limited range; say so, so decoders convert back alike.
  m.enc->colorspace = AVCOL_SPC_SMPTE170M;
  m.enc->color_primaries = AVCOL_PRI_SMPTE170M;
  m.enc->color_trc = AVCOL_TRC_SMPTE170M;
  m.enc->color_range = m.full_range ? AVCOL_RANGE_JPEG : AVCOL_RANGE_MPEG;
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  const std::string crf = std::to_string(options.crf);
  if (options.codec == "libx264" || options.codec == "libx265") {
    av_opt_set(m.enc->priv_data, "preset", options.preset.c_str(), 0);
    av_opt_set(m.enc->priv_data, "crf", crf.c_str(), 0);
    if (options.codec == "libx265")
      av_opt_set(m.enc->priv_data, "x265-params", "log-level=error", 0);
  } else if (options.codec == "libvpx-vp9") {
    m.enc->bit_rate = 0;  // constant quality
    av_opt_set(m.enc->priv_data, "crf", crf.c_str(), 0);
    av_opt_set(m.enc->priv_data, "deadline", "realtime", 0);
    av_opt_set(m.enc->priv_data, "cpu-used", "8", 0);
  } else if (options.codec == "mjpeg") {
    // Quantiser 2..31 like ffmpeg -q:v; CRF 0..51 mapped onto it.
    const int q = std::clamp(2 + options.crf * 29 / 51, 2, 31);
    m.enc->flags |= AV_CODEC_FLAG_QSCALE;
    m.enc->global_quality = FF_QP2LAMBDA * q;
  }
  m.check(avcodec_open2(m.enc, codec, nullptr),
          ("cannot open the " + options.codec + " encoder").c_str());
  m.check(avcodec_parameters_from_context(m.stream->codecpar, m.enc), "codec parameters");
  m.stream->time_base = m.enc->time_base;
  m.stream->avg_frame_rate = m.enc->framerate;
  if (rot) {
    std::int32_t matrix[9];
    // Players (ffmpeg's autorotate) turn clockwise by minus av_display_rotation_get,
    // which reads back minus the angle given here.
    av_display_rotation_set(matrix, rot);
    add_stream_side_data(m.stream, AV_PKT_DATA_DISPLAYMATRIX,
                         reinterpret_cast<std::uint8_t*>(matrix), sizeof matrix, m.path);
  }
  m.check(avio_open(&m.fmt->pb, m.tmp_path.c_str(), AVIO_FLAG_WRITE), "cannot open for writing");
  m.check(avformat_write_header(m.fmt, nullptr), "cannot write the container header");
  m.frame = av_frame_alloc();
  m.frame->format = m.enc->pix_fmt;
  m.frame->width = width;
  m.frame->height = height;
  m.check(av_frame_get_buffer(m.frame, 0), "cannot allocate a frame");
  m.packet = av_packet_alloc();
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const cv::Mat& i420) {
  Impl& m = *impl_;
  write_at(i420, static_cast<double>(frames_) * av_q2d(m.frame_period));
}

void VideoWriter::write_at(const cv::Mat& i420, double t_s) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error(m.path + ": write after finish");
  if (i420.type() != CV_8UC1 || i420.cols != m.width || i420.rows != m.height * 3 / 2 ||
      !i420.isContinuous())
    throw std::invalid_argument(m.path + ": expected a continuous I420 frame of the video's size");
  const std::int64_t pts = std::llround(t_s / av_q2d(m.enc->time_base));
  if (pts <= m.last_pts)
    throw std::invalid_argument(m.path + ": frame " + std::to_string(frames_) + " at " +
                                std::to_string(t_s) +
                                " s is not after the previous one at this timestamp resolution");
  m.last_pts = pts;
  m.check(av_frame_make_writable(m.frame), "frame not writable");
  const int cw = m.width / 2, ch = m.height / 2;
  const uint8_t* src = i420.data;
  for (int p = 0; p < 3; ++p) {
    const int w = p ? cw : m.width, h = p ? ch : m.height;
    cv::Mat in(h, w, CV_8UC1, const_cast<uint8_t*>(src));
    src += static_cast<size_t>(w) * h;
    if (m.full_range) {
      in.copyTo(m.plane);
      limited_to_full_range(m.plane, p > 0);
      in = m.plane;
    }
    cv::Mat out(h, w, CV_8UC1, m.frame->data[p], static_cast<size_t>(m.frame->linesize[p]));
    in.copyTo(out);
  }
  m.frame->pts = pts;
  ++frames_;
  m.check(avcodec_send_frame(m.enc, m.frame), "encoding failed");
  m.drain(false);
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.check(avcodec_send_frame(m.enc, nullptr), "flushing the encoder failed");
  m.drain(true);
  m.check(av_write_trailer(m.fmt), "cannot write the container trailer");
  m.check(avio_closep(&m.fmt->pb), "cannot close the file");
  std::error_code ec;
  std::filesystem::rename(m.tmp_path, m.path, ec);
  if (ec)
    throw std::runtime_error(m.path +
                             ": cannot move the finished video into place: " + ec.message());
  m.finished = true;
}

namespace {

std::uint64_t read_be(const std::vector<std::uint8_t>& b, size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | b.at(at + i);
  return v;
}

void write_be(std::vector<std::uint8_t>& b, size_t at, int n, std::uint64_t v) {
  for (int i = n - 1; i >= 0; --i, v >>= 8) b.at(at + i) = static_cast<std::uint8_t>(v & 0xff);
}

struct Box {
  size_t start = 0, body = 0, end = 0;
  std::string type;
};

std::vector<Box> child_boxes(const std::vector<std::uint8_t>& b, size_t from, size_t to) {
  std::vector<Box> out;
  for (size_t at = from; at + 8 <= to;) {
    Box x;
    x.start = at;
    std::uint64_t size = read_be(b, at, 4);
    x.type.assign(reinterpret_cast<const char*>(&b[at + 4]), 4);
    x.body = at + 8;
    if (size == 1) {
      size = read_be(b, at + 8, 8);
      x.body = at + 16;
    } else if (size == 0) {
      size = to - at;
    }
    if (size < x.body - at || at + size > to) break;
    x.end = at + size;
    out.push_back(x);
    at = x.end;
  }
  return out;
}

const Box* find_box(const std::vector<Box>& boxes, const char* type) {
  for (const Box& x : boxes)
    if (x.type == type) return &x;
  return nullptr;
}

// Ends the presentation of the file's (single) track's edit list at
// duration_s after its start: libavformat's MP4 muxer always shows to the last
// packet, an editor's trim need not. Edits the 'elst' box in place.
void set_edit_duration(const std::string& path, double duration_s) {
  std::vector<std::uint8_t> b;
  {
    std::ifstream in(path, std::ios::binary);
    b.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto top = child_boxes(b, 0, b.size());
  const Box* moov = find_box(top, "moov");
  if (!moov) throw std::runtime_error(path + ": no 'moov' box");
  const auto in_moov = child_boxes(b, moov->body, moov->end);
  const Box* mvhd = find_box(in_moov, "mvhd");
  const Box* trak = find_box(in_moov, "trak");
  if (!mvhd || !trak) throw std::runtime_error(path + ": no 'mvhd' or 'trak' box");
  const int mvhd_version = b.at(mvhd->body);
  const std::uint64_t timescale = read_be(b, mvhd->body + (mvhd_version == 1 ? 20 : 12), 4);
  const auto in_trak = child_boxes(b, trak->body, trak->end);
  const Box* edts = find_box(in_trak, "edts");
  if (!edts) throw std::runtime_error(path + ": the muxer wrote no edit list");
  const auto in_edts = child_boxes(b, edts->body, edts->end);
  const Box* elst = find_box(in_edts, "elst");
  if (!elst) throw std::runtime_error(path + ": no 'elst' box");
  const int version = b.at(elst->body);
  const std::uint64_t n = read_be(b, elst->body + 4, 4);
  const size_t entry = version == 1 ? 20 : 12, field = version == 1 ? 8 : 4;
  // The last entry that shows media (media_time -1 is an empty edit: a delay).
  for (std::uint64_t i = n; i-- > 0;) {
    const size_t at = elst->body + 8 + i * entry;
    const std::int64_t media_time =
        static_cast<std::int64_t>(read_be(b, at + field, static_cast<int>(field)));
    const bool empty =
        version == 1 ? media_time == -1 : static_cast<std::int32_t>(media_time) == -1;
    if (empty) continue;
    write_be(b, at, static_cast<int>(field),
             static_cast<std::uint64_t>(std::llround(duration_s * timescale)));
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    if (!out) throw std::runtime_error(path + ": cannot rewrite the edit list");
    return;
  }
  throw std::runtime_error(path + ": the edit list shows no media");
}

struct InputCloser {
  void operator()(AVFormatContext* c) const { avformat_close_input(&c); }
};

}  // namespace

void write_trimmed_mp4(const std::string& from, const std::string& to, double start_s,
                       double end_s) {
  const auto fail = [&](const std::string& what, int code = 0) {
    throw std::runtime_error(from + " -> " + to + ": " + what +
                             (code < 0 ? ": " + av_error(code) : ""));
  };
  if (!(start_s >= 0) || (end_s > 0 && end_s <= start_s)) fail("the trim needs 0 <= start < end");
  av_log_set_level(AV_LOG_ERROR);
  AVFormatContext* raw = nullptr;
  int rc = avformat_open_input(&raw, from.c_str(), nullptr, nullptr);
  if (rc < 0) fail("cannot open", rc);
  std::unique_ptr<AVFormatContext, InputCloser> in(raw);
  if ((rc = avformat_find_stream_info(in.get(), nullptr)) < 0) fail("no stream information", rc);
  const int vs = av_find_best_stream(in.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (vs < 0) fail("no video stream");
  const AVStream* ist = in->streams[vs];  // of the first opening only
  const AVRational in_tb = ist->time_base;

  // Pass 1: the presentation's start and the keyframe to copy from (the last
  // one, in decode order, shown at or before the trim).
  AVPacket* pkt = av_packet_alloc();
  std::vector<std::pair<std::int64_t, bool>> packets;  // pts, keyframe (decode order)
  while (av_read_frame(in.get(), pkt) >= 0) {
    if (pkt->stream_index == vs)
      packets.emplace_back(pkt->pts, (pkt->flags & AV_PKT_FLAG_KEY) != 0);
    av_packet_unref(pkt);
  }
  if (packets.empty()) fail("no video packets");
  std::int64_t first_pts = INT64_MAX;
  for (const auto& [p, key] : packets) first_pts = std::min(first_pts, p);
  const std::int64_t cut = first_pts + std::llround(start_s / av_q2d(ist->time_base));
  size_t from_packet = 0;
  for (size_t i = 0; i < packets.size(); ++i)
    if (packets[i].second && packets[i].first <= cut) from_packet = i;

  AVFormatContext* out = nullptr;
  const std::string tmp = to + ".partial";
  rc = avformat_alloc_output_context2(&out, av_guess_format("mp4", nullptr, nullptr), nullptr,
                                      tmp.c_str());
  if (rc < 0) fail("cannot create the MP4", rc);
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> outp(out, [](AVFormatContext* c) {
    if (c->pb) avio_closep(&c->pb);
    avformat_free_context(c);
  });
  AVStream* ost = avformat_new_stream(out, nullptr);
  if (!ost || avcodec_parameters_copy(ost->codecpar, ist->codecpar) < 0)
    fail("cannot copy the stream");
  ost->codecpar->codec_tag = 0;
  ost->time_base = ist->time_base;
#if LIBAVFORMAT_VERSION_INT < AV_VERSION_INT(60, 15, 100)
  for (int i = 0; i < ist->nb_side_data; ++i)  // e.g. the display matrix
    add_stream_side_data(ost, ist->side_data[i].type, ist->side_data[i].data,
                         ist->side_data[i].size, to);
#endif
  if ((rc = avio_open(&out->pb, tmp.c_str(), AVIO_FLAG_WRITE)) < 0)
    fail("cannot open for writing", rc);
  if ((rc = avformat_write_header(out, nullptr)) < 0) fail("cannot write the header", rc);

  // Pass 2: copy with the trim point at t = 0. The leading packets get negative
  // timestamps, which the MP4 muxer turns into an edit list starting at the cut.
  raw = nullptr;  // read again from the start (seeking an MP4 to its first packet is not exact)
  if ((rc = avformat_open_input(&raw, from.c_str(), nullptr, nullptr)) < 0)
    fail("cannot reopen", rc);
  in.reset(raw);
  size_t k = 0;
  while (av_read_frame(in.get(), pkt) >= 0) {
    if (pkt->stream_index == vs && k++ >= from_packet) {
      pkt->stream_index = ost->index;
      if (pkt->pts != AV_NOPTS_VALUE) pkt->pts -= cut;
      if (pkt->dts != AV_NOPTS_VALUE) pkt->dts -= cut;
      av_packet_rescale_ts(pkt, in_tb, ost->time_base);
      pkt->pos = -1;
      if ((rc = av_interleaved_write_frame(out, pkt)) < 0) fail("writing a packet failed", rc);
    }
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  if (k != packets.size())
    fail("the second pass read " + std::to_string(k) + " packets, the first " +
         std::to_string(packets.size()));
  if ((rc = av_write_trailer(out)) < 0) fail("cannot write the trailer", rc);
  avio_closep(&out->pb);
  if (end_s > 0) set_edit_duration(tmp, end_s - start_s);
  std::error_code ec;
  std::filesystem::rename(tmp, to, ec);
  if (ec) fail("cannot move the finished video into place: " + ec.message());
}

}  // namespace windbob::synth
