#include "pipeline/video/timeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <tuple>
#include <utility>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/core/error.h"
#include "pipeline/video/image_sequence.h"
#include "pipeline/video/libav_util.h"

namespace windbob::video {

namespace fs = std::filesystem;

namespace {

// FNV-1a over 64-bit words (then the tail bytes): fast enough to hash every
// packet of a one-minute 1080p video in well under its demuxing time.
class Checksum {
 public:
  void add(const std::uint8_t* data, size_t n) {
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, data + i, 8);
      h_ = (h_ ^ w) * 1099511628211ull;
    }
    for (; i < n; ++i) h_ = (h_ ^ data[i]) * 1099511628211ull;
    h_ = (h_ ^ n) * 1099511628211ull;  // packet boundaries count
  }
  std::string hex() const {
    return fmt::format("fnv1a64:{:016x}", static_cast<unsigned long long>(h_));
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

void check_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  if (fs::is_regular_file(path) && fs::file_size(path, ec) == 0)
    throw InputError(path, "", "empty file (0 bytes)");
}

Timeline image_sequence_timeline(const std::string& path, const TimelineOptions& opt) {
  if (!(opt.image_sequence_fps > 0))
    throw InputError(path, "", "image sequence needs a frame rate > 0");
  const auto files = list_image_sequence(path);
  Timeline tl;
  Checksum sum;
  std::vector<std::uint8_t> buf;
  for (size_t i = 0; i < files.size(); ++i) {
    std::ifstream f(files[i], std::ios::binary);
    buf.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    if (buf.empty())
      throw InputError(files[i], "", "empty image file (frame " + std::to_string(i) + ")");
    if (!cv::haveImageReader(files[i]))
      throw InputError(files[i], "",
                       "not an image OpenCV can read (frame " + std::to_string(i) + ")");
    sum.add(buf.data(), buf.size());
    tl.frames.push_back({static_cast<std::int64_t>(i), static_cast<std::int64_t>(i),
                         static_cast<double>(i) / opt.image_sequence_fps});
  }
  const cv::Mat first = cv::imread(files.front(), cv::IMREAD_COLOR);
  if (first.empty()) throw InputError(files.front(), "", "unreadable image (frame 0)");
  tl.info.fps = opt.image_sequence_fps;
  tl.n_packets = static_cast<std::int64_t>(files.size());
  tl.fps_min = tl.fps_max = opt.image_sequence_fps;
  tl.info.width = first.cols;
  tl.info.height = first.rows;
  tl.info.n_frames = static_cast<std::int64_t>(files.size());
  tl.info.duration_s = static_cast<double>(files.size()) / opt.image_sequence_fps;
  tl.info.codec = "image_sequence";
  tl.info.checksum = sum.hex();
  return tl;
}

// Frame intervals per rate window: about one second, at most half the clip.
std::int64_t rate_window_frames(std::int64_t n, double fps) {
  const std::int64_t one_second = std::max<std::int64_t>(1, std::llround(fps));
  return std::max<std::int64_t>(1, std::min(one_second, (n - 1) / 2));
}

std::pair<double, double> windowed_rate_range(const std::vector<store::FrameTime>& f, double fps) {
  const auto n = static_cast<std::int64_t>(f.size());
  if (n < 3) return {fps, fps};
  const std::int64_t w = rate_window_frames(n, fps);
  double lo = INFINITY, hi = 0;
  for (std::int64_t i = 0; i + w < n; ++i) {
    const double dt_s = f[static_cast<size_t>(i + w)].t_s - f[static_cast<size_t>(i)].t_s;
    if (!(dt_s > 0)) continue;
    lo = std::min(lo, w / dt_s);
    hi = std::max(hi, w / dt_s);
  }
  return hi > 0 ? std::make_pair(lo, hi) : std::make_pair(fps, fps);
}

}  // namespace

bool Timeline::frame_rate_varies() const {
  return info.fps > 0 && (fps_max > info.fps * (1 + kFrameRateTolerance) ||
                          fps_min < info.fps * (1 - kFrameRateTolerance));
}

std::int64_t frame_index_of_pts(const std::vector<store::FrameTime>& frames, std::int64_t pts) {
  const auto it = std::lower_bound(frames.begin(), frames.end(), pts,
                                   [](const store::FrameTime& f, std::int64_t p) {
                                     return f.pts.value_or(INT64_MIN) < p;
                                   });
  if (it == frames.end() || !it->pts || *it->pts != pts) return -1;
  return it - frames.begin();
}

Timeline read_timeline(const std::string& path, const TimelineOptions& opt) {
  if (is_image_sequence(path)) return image_sequence_timeline(path, opt);
  check_file(path);
  init_libav_logging();

  AVFormatContext* raw = nullptr;
  int rc = avformat_open_input(&raw, path.c_str(), nullptr, nullptr);
  if (rc < 0)
    throw InputError(path, "",
                     "not a video FFmpeg can read (" + av_error_string(rc) +
                         "; a truncated MP4 loses its index and reads like this)");
  std::unique_ptr<AVFormatContext, FormatContextCloser> fmt(raw);
  rc = avformat_find_stream_info(fmt.get(), nullptr);
  if (rc < 0)
    throw InputError(path, "", "cannot read stream information (" + av_error_string(rc) + ")");
  const int vs = av_find_best_stream(fmt.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (vs < 0) throw InputError(path, "", "contains no video stream");
  const AVStream* st = fmt->streams[vs];
  const AVCodecParameters* par = st->codecpar;
  if (par->width <= 0 || par->height <= 0)
    throw InputError(path, "", "video stream has no frame size (unreadable or truncated header)");

  Timeline tl;
  Checksum sum;
  std::vector<std::int64_t> pts;
  std::int64_t last_duration = 0, max_end = INT64_MIN;
  AVPacket* pkt = av_packet_alloc();
  std::int64_t n_packets = 0;
  for (;;) {
    rc = av_read_frame(fmt.get(), pkt);
    if (rc == AVERROR_EOF) break;
    if (rc < 0) {
      av_packet_free(&pkt);
      throw InputError(path, "packet " + std::to_string(n_packets),
                       "read error (" + av_error_string(rc) + "): truncated or damaged file");
    }
    if (pkt->stream_index == vs) {
      if (pkt->flags & AV_PKT_FLAG_CORRUPT) {
        av_packet_free(&pkt);
        throw InputError(path, "packet " + std::to_string(n_packets),
                         "corrupt or incomplete packet: truncated or damaged file");
      }
      sum.add(pkt->data, static_cast<size_t>(pkt->size));
      ++n_packets;
      // Outside the edit list: decoded for its references, never shown (libavcodec
      // drops its frame by the same flag).
      if (pkt->flags & AV_PKT_FLAG_DISCARD) {
        ++tl.n_hidden;
      } else {
        const std::int64_t t = pkt->pts != AV_NOPTS_VALUE ? pkt->pts : pkt->dts;
        if (t == AV_NOPTS_VALUE) {
          av_packet_free(&pkt);
          throw InputError(path, "packet " + std::to_string(n_packets - 1),
                           "video packet without a timestamp");
        }
        pts.push_back(t);
        last_duration = pkt->duration;
        max_end = std::max(max_end, t + pkt->duration);
      }
    }
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  if (pts.empty())
    throw InputError(path, "",
                     n_packets ? "its edit list presents none of its " + std::to_string(n_packets) +
                                     " frames"
                               : std::string("video stream holds no frames"));

  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  const double tb = av_q2d(st->time_base);
  const std::int64_t n = static_cast<std::int64_t>(pts.size());
  // A container that declares more frames, or a longer stream, than its packets
  // hold was cut short (e.g. a recording that stopped when the disk filled).
  // The declared count includes frames an edit list hides, so compare packets;
  // and libavformat leaves the samples past an edit list's end (after the next
  // keyframe) out of its index, so the index, when shorter, is what it will read.
  std::int64_t declared = st->nb_frames;
  const int indexed = avformat_index_get_entries_count(st);
  if (indexed > 0 && indexed < declared) declared = indexed;
  if (declared > 0 && n_packets < declared)
    throw InputError(path, "",
                     "truncated: the container declares " + std::to_string(declared) +
                         " frames but only " + std::to_string(n_packets) + " are in the file");
  tl.n_packets = n_packets;
  tl.frames.reserve(pts.size());
  for (std::int64_t i = 0; i < n; ++i)
    tl.frames.push_back(
        {i, pts[static_cast<size_t>(i)], (pts[static_cast<size_t>(i)] - pts[0]) * tb});
  const double span_s = tl.frames.back().t_s;
  double fps = n > 1 ? (n - 1) / span_s : av_q2d(st->avg_frame_rate);
  if (!(fps > 0) || !std::isfinite(fps)) fps = av_q2d(st->r_frame_rate);
  const double frame_s = last_duration > 0 ? last_duration * tb : (fps > 0 ? 1 / fps : 0);
  tl.info.fps = fps;
  tl.rotation_cw_deg = display_rotation_cw_deg(st, path);
  const bool quarter_turn = tl.rotation_cw_deg == 90 || tl.rotation_cw_deg == 270;
  tl.info.width = quarter_turn ? par->height : par->width;
  tl.info.height = quarter_turn ? par->width : par->height;
  tl.info.n_frames = n;
  tl.info.duration_s =
      (max_end - pts[0]) * tb > span_s ? (max_end - pts[0]) * tb : span_s + frame_s;
  // With an edit list the stream's duration is the edit's: the presented span.
  if (st->duration != AV_NOPTS_VALUE && st->duration > 0) {
    const double declared_s = st->duration * tb;
    if (tl.info.duration_s < 0.95 * declared_s - 2 * frame_s)
      throw InputError(path, "",
                       "truncated: the stream declares " + std::to_string(declared_s) +
                           " s but its frames end at " + std::to_string(tl.info.duration_s) + " s");
  }
  std::tie(tl.fps_min, tl.fps_max) = windowed_rate_range(tl.frames, fps);
  if (tl.frame_rate_varies())
    spdlog::warn(
        "{}: variable frame rate: {:.2f} to {:.2f} fps over {:.2f} s windows (mean {:.3f} fps); "
        "frame times come from the timestamps",
        path, tl.fps_min, tl.fps_max, rate_window_frames(n, fps) / fps, fps);
  const AVCodecDescriptor* cd = avcodec_descriptor_get(par->codec_id);
  tl.info.codec = cd ? cd->name : "unknown";
  tl.info.checksum = sum.hex();
  return tl;
}

}  // namespace windbob::video
