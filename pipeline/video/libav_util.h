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

}  // namespace windbob::video
