#pragma once
// Small helpers shared by the libav users in this folder.

#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace windbob::video {

std::string av_error_string(int errnum);
// Quiets libav's own logging to errors once per process (our errors name the file).
void init_libav_logging();

struct FormatContextCloser {
  void operator()(AVFormatContext* c) const { avformat_close_input(&c); }
};
// Owners of libavcodec's objects, so a constructor that throws halfway frees
// what it had allocated.
struct CodecContextFree {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameFree {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketFree {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};

// How far a player turns the stored frames clockwise to show them upright: 0,
// 90, 180 or 270 degrees, from the stream's display matrix (phones film
// portrait on a landscape sensor and say so there) or, without one, its
// "rotate" tag. Angles off a multiple of 90 degrees are rounded to the nearest
// one; throws windbob::InputError naming the file for a mirrored matrix (no
// phone or webcam writes one, and turning alone cannot show it).
int display_rotation_cw_deg(const AVStream* stream, const std::string& path);

}  // namespace windbob::video
