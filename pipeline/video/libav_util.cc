#include "pipeline/video/libav_util.h"

#include <cmath>
#include <cstdlib>
#include <mutex>

extern "C" {
#include <libavutil/display.h>
}

#include "pipeline/core/error.h"

namespace windbob::video {

std::string av_error_string(int errnum) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(errnum, buf, sizeof buf);
  return buf;
}

void init_libav_logging() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_level(AV_LOG_FATAL); });
}

namespace {

const std::int32_t* display_matrix(const AVStream* st) {
#if LIBAVFORMAT_VERSION_INT >= AV_VERSION_INT(60, 15, 100)
  // FFmpeg 6.1 moved stream side data into the codec parameters.
  const AVPacketSideData* sd =
      av_packet_side_data_get(st->codecpar->coded_side_data, st->codecpar->nb_coded_side_data,
                              AV_PKT_DATA_DISPLAYMATRIX);
  if (!sd || sd->size < 9 * sizeof(std::int32_t)) return nullptr;
  return reinterpret_cast<const std::int32_t*>(sd->data);
#else
  size_t size = 0;
  const std::uint8_t* data = av_stream_get_side_data(st, AV_PKT_DATA_DISPLAYMATRIX, &size);
  if (!data || size < 9 * sizeof(std::int32_t)) return nullptr;
  return reinterpret_cast<const std::int32_t*>(data);
#endif
}

}  // namespace

int display_rotation_cw_deg(const AVStream* st, const std::string& path) {
  double cw_deg = 0;
  if (const std::int32_t* m = display_matrix(st)) {
    // The matrix's 2x2 part in 16.16 fixed point: a negative determinant mirrors.
    const double det = static_cast<double>(m[0]) * m[4] - static_cast<double>(m[1]) * m[3];
    if (det < 0)
      throw InputError(path, "", "mirrored display matrix (flipped video) is not supported");
    const double ccw_deg = av_display_rotation_get(m);
    if (std::isnan(ccw_deg)) return 0;
    cw_deg = -ccw_deg;
  } else if (const AVDictionaryEntry* tag = av_dict_get(st->metadata, "rotate", nullptr, 0)) {
    cw_deg = std::strtod(tag->value, nullptr);  // the tag is clockwise already
  }
  const long quarter_turns = std::lround(cw_deg / 90);
  return static_cast<int>(((quarter_turns % 4) + 4) % 4) * 90;
}

}  // namespace windbob::video
