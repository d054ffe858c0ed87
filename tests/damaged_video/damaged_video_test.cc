// A wind run whose video is damaged inside its summary window, through
// `windbob run` (windbob-synth's quarter-scale campaign: a free swing and two
// 12 s wind runs). The oracle is the file itself: the packets the test
// overwrote, read with libavformat, give the frames that can be damaged — from
// the first overwritten one up to the next keyframe, whose frames are
// predicted from it. The test first runs the undamaged campaign (no mark, exit
// 0), then overwrites 200 bytes of t40 with a seeded RNG, trying seeds until
// libavcodec notices (random bytes in a CAVLC slice often decode silently),
// and runs again: every frame libavcodec flags, or cannot decode, must be
// stored 'corrupt' with no centre and no angle, every corrupt frame must lie
// in the damaged span, the track log and the summary must count them, and the
// t40 row must be marked and the run exit 3, while t50 stays unmarked.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

extern "C" {
#include <libavformat/avformat.h>
}

#include "datasets/generate.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/database.h"
#include "pipeline/store/detections.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/video/frame_source.h"
#include "tests/support/run_command.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

struct Packet {
  std::int64_t pos = 0, size = 0, pts = 0;
  double t_s = 0;
  bool key = false;
  std::int64_t frame = 0;  // index in presentation order
};

// The video packets of a file as libavformat reads them, with their frame index.
std::vector<Packet> read_packets(const std::string& path) {
  AVFormatContext* fmt = nullptr;
  EXPECT_GE(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr), 0) << path;
  avformat_find_stream_info(fmt, nullptr);
  const int vs = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const double tb = av_q2d(fmt->streams[vs]->time_base);
  std::vector<Packet> out;
  AVPacket* pkt = av_packet_alloc();
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == vs)
      out.push_back({pkt->pos, pkt->size, pkt->pts, 0, (pkt->flags & AV_PKT_FLAG_KEY) != 0, 0});
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  avformat_close_input(&fmt);
  std::vector<std::int64_t> pts;
  for (const Packet& p : out) pts.push_back(p.pts);
  std::sort(pts.begin(), pts.end());
  for (Packet& p : out) {
    p.frame = std::lower_bound(pts.begin(), pts.end(), p.pts) - pts.begin();
    p.t_s = (p.pts - pts.front()) * tb;
  }
  return out;
}

// Frames libavcodec flags as damaged, or never returns, by frame index.
std::set<std::int64_t> frames_libav_flags(const std::string& path,
                                          const std::vector<Packet>& packets) {
  std::map<std::int64_t, std::int64_t> frame_of_pts;
  for (const Packet& p : packets) frame_of_pts[p.pts] = p.frame;
  std::set<std::int64_t> flagged, returned;
  auto source = video::open_libav_source(path, {});
  video::YuvFrame f;
  while (source->next(f)) {
    const std::int64_t k = frame_of_pts.at(*f.pts);
    returned.insert(k);
    if (f.damaged) flagged.insert(k);
  }
  for (const Packet& p : packets)
    if (!returned.count(p.frame)) flagged.insert(p.frame);
  return flagged;
}

TEST(DamagedVideo, CorruptFramesAreNeverTrackedAndTheirRowIsMarked) {
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_damaged_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 12;
  spec.seed = 11;
  std::vector<synth::RunSpec> runs;
  for (const synth::RunSpec& r : spec.runs)
    if (r.kind != campaign::RunKind::kWind || r.throttle_pct == 40 || r.throttle_pct == 50)
      runs.push_back(r);
  spec.runs = runs;
  const auto generated = synth::generate_campaign(spec, dir.string());
  const fs::path store_path = dir / "d.sqlite";
  const std::string cmd = std::string(WINDBOB_BIN) + " run " + generated.manifest + " --store " +
                          store_path.string() + " --jobs 2 --plain";

  // Undamaged: nothing corrupt, nothing marked, exit 0.
  {
    const auto [status, table] =
        testing::run_capturing_stdout(cmd + " 2>" + (dir / "log1").string());
    ASSERT_EQ(status, 0) << read_text_file(dir / "log1") << table;
    EXPECT_EQ(table.find('!'), std::string::npos) << table;
    const auto db = store::Database::open_existing(store_path.string());
    for (const auto& s : store::list_summaries(db)) {
      EXPECT_EQ(s.corrupt_frames, 0) << s.run_id << " " << s.method;
      EXPECT_TRUE(s.suspect.empty()) << s.run_id << " " << s.method << ": " << s.suspect.front();
    }
    for (const auto& b : store::tracked_balls(db, "t40")) EXPECT_NE(b.status, "corrupt") << b.frame;
  }

  // Damage t40 late in its run, inside the summary window.
  const std::string video = (dir / "t40.mp4").string();
  const std::string original = read_text_file(video);
  const std::vector<Packet> packets = read_packets(video);
  std::int64_t lo = INT64_MAX, hi = 0;  // bytes of the packets between 7.5 s and 10 s
  for (const Packet& p : packets)
    if (p.t_s >= 7.5 && p.t_s <= 10) {
      lo = std::min(lo, p.pos);
      hi = std::max(hi, p.pos + p.size);
    }
  ASSERT_LT(lo, hi);
  const int kBytes = 200;
  std::int64_t offset = -1;
  std::set<std::int64_t> flagged;
  for (std::uint32_t seed = 1; seed <= 40 && flagged.empty(); ++seed) {
    std::mt19937 rng(seed);
    offset = std::uniform_int_distribution<std::int64_t>(lo, hi - kBytes)(rng);
    std::string damaged = original;
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < kBytes; ++i)
      damaged[static_cast<size_t>(offset + i)] = static_cast<char>(byte(rng));
    std::ofstream(video, std::ios::binary | std::ios::trunc) << damaged;
    flagged = frames_libav_flags(video, packets);
  }
  ASSERT_FALSE(flagged.empty()) << "libavcodec noticed none of 40 damaged copies";

  // The oracle: the overwritten packets' frames, and the frames predicted
  // from them up to the next keyframe.
  std::int64_t first_hit = INT64_MAX;
  for (const Packet& p : packets)
    if (p.pos < offset + kBytes && p.pos + p.size > offset)
      first_hit = std::min(first_hit, p.frame);
  std::int64_t next_key = static_cast<std::int64_t>(packets.size());
  for (const Packet& p : packets)
    if (p.key && p.frame > first_hit) next_key = std::min(next_key, p.frame);
  std::printf(
      "overwrote %d bytes at %lld: frames %lld-%lld can be damaged, libavcodec flags %zu (first "
      "%lld)\n",
      kBytes, static_cast<long long>(offset), static_cast<long long>(first_hit),
      static_cast<long long>(next_key - 1), flagged.size(),
      static_cast<long long>(*flagged.begin()));

  const auto [status, table] = testing::run_capturing_stdout(cmd + " 2>" + (dir / "log2").string());
  const std::string log = read_text_file(dir / "log2");
  std::printf("%s", table.c_str());
  EXPECT_EQ(status, 3) << log;  // a number rests on damaged frames

  const auto db = store::Database::open_existing(store_path.string());
  const auto balls = store::tracked_balls(db, "t40");
  const auto angles = store::get_kinematics(db, "t40");
  ASSERT_EQ(balls.size(), packets.size());
  ASSERT_EQ(angles.size(), packets.size());
  std::int64_t n_corrupt = 0;
  for (const auto& b : balls) {
    const bool corrupt = b.status == "corrupt";
    n_corrupt += corrupt;
    if (flagged.count(b.frame)) EXPECT_TRUE(corrupt) << "frame " << b.frame << " is " << b.status;
    if (!corrupt) continue;
    EXPECT_GE(b.frame, first_hit) << "corrupt before the damage";
    EXPECT_LT(b.frame, next_key) << "corrupt after the next keyframe";
    EXPECT_FALSE(b.cx_px) << b.frame;
    EXPECT_FALSE(angles[static_cast<size_t>(b.frame)].theta_rad)
        << "angle from corrupt frame " << b.frame;
  }
  EXPECT_GE(n_corrupt, static_cast<std::int64_t>(flagged.size()));

  // The track log counts them.
  std::optional<store::StageRun> track =
      store::latest_ok_stage_run(db, "track", std::string("t40"));
  ASSERT_TRUE(track && track->message);
  EXPECT_NE(track->message->find(std::to_string(n_corrupt) + " corrupt"), std::string::npos)
      << *track->message;

  // The summary counts those in its window and marks every t40 number; t50 is clean.
  for (const auto& s : store::list_summaries(db)) {
    std::int64_t in_window = 0;
    if (s.run_id == "t40")
      for (const auto& b : balls)
        in_window += b.status == "corrupt" && b.t_s >= s.t_begin_s && b.t_s <= s.t_end_s;
    EXPECT_EQ(s.corrupt_frames, in_window) << s.run_id << " " << s.method;
    if (s.run_id == "t40") {
      ASSERT_GT(in_window, 0) << "the damage missed the window " << s.t_begin_s << "-" << s.t_end_s;
      ASSERT_FALSE(s.suspect.empty()) << s.method;
      const bool damaged =
          std::any_of(s.suspect.begin(), s.suspect.end(), [](const std::string& why) {
            return why.find("damaged frame") != std::string::npos;
          });
      EXPECT_TRUE(damaged) << s.method << ": " << s.suspect.front();
    } else {
      EXPECT_TRUE(s.suspect.empty()) << s.run_id << " " << s.method << ": " << s.suspect.front();
    }
  }
  const auto row = [&](const std::string& id) {
    const size_t at = table.find("\n" + id + " ");
    return at == std::string::npos ? std::string()
                                   : table.substr(at + 1, table.find('\n', at + 1) - at - 1);
  };
  EXPECT_NE(row("t40").find('!'), std::string::npos) << table;
  EXPECT_EQ(row("t50").find('!'), std::string::npos) << table;
  const size_t note = table.find("! t40 suspect: ");
  ASSERT_NE(note, std::string::npos) << table;
  EXPECT_NE(table.find("damaged frame", note), std::string::npos) << table;
  EXPECT_NE(log.find("t40 ekf: "), std::string::npos) << log;  // named on stderr too
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob
