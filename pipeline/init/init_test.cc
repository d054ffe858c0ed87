// windbob init on folders of small generated videos (windbob-synth at a tenth
// of 1080p, a few seconds): the manifest it writes is one the reader accepts,
// with each video's true frame rate and duration, the free swing found, the log
// given to its run, and an existing manifest left alone.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "datasets/generate.h"
#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"
#include "pipeline/init/init_campaign.h"

namespace windbob::init {
namespace {

namespace fs = std::filesystem;

synth::GeneratedCampaign small_campaign(const fs::path& dir) {
  synth::CampaignSpec spec;
  spec.name = "init";
  spec.seed = 5;
  spec.scale = 0.25;
  spec.fps = 25;
  spec.still_s = 1.5;
  spec.runs.resize(2);  // free (released at 0.5 s) and t20
  spec.runs[0].theta0_deg = 30;
  spec.runs[0].duration_s = 4;
  spec.runs[1].duration_s = 4;
  spec.runs[1].wind_m_s = 4.0;
  fs::remove_all(dir);
  auto out = synth::generate_campaign(spec, dir.string());
  fs::remove(out.manifest);  // the generator's own: init writes a new one
  return out;
}

TEST(Init, ManifestFromAFolderOfVideosAndALog) {
  const fs::path dir = fs::temp_directory_path() / ("windbob_init_" + std::to_string(::getpid()));
  const auto gen = small_campaign(dir);
  const InitResult r = init_campaign(dir.string());
  EXPECT_EQ(r.manifest_path, (dir / "manifest.json").string());

  const campaign::Manifest m = campaign::read_manifest(r.manifest_path);
  ASSERT_EQ(m.runs.size(), 2u);
  const campaign::Run* free = m.find_run("free");
  const campaign::Run* wind = m.find_run("t20");
  ASSERT_TRUE(free && wind);
  EXPECT_EQ(free->kind, campaign::RunKind::kFreeSwing);
  EXPECT_EQ(wind->kind, campaign::RunKind::kWind);
  EXPECT_EQ(fs::path(wind->anemometer_log).filename(), "t20_anemometer.csv");
  EXPECT_FALSE(wind->throttle_pct);  // only the user knows it: a TODO instead
  bool throttle_todo = false;
  for (const auto& t : r.todo) throttle_todo = throttle_todo || t.rfind("t20.throttle_pct", 0) == 0;
  EXPECT_TRUE(throttle_todo);

  for (size_t i = 0; i < 2; ++i) {
    const VideoSurvey& v = r.videos[i];
    const auto& truth = gen.runs[i];
    EXPECT_EQ(v.info.width, 480);
    EXPECT_EQ(v.info.height, 270);
    EXPECT_NEAR(v.info.fps, truth.nominal_fps, 1e-6);
    EXPECT_EQ(v.info.n_frames, static_cast<std::int64_t>(truth.frames.size()));
    // Duration as the timeline has it: from the first frame to the last.
    EXPECT_NEAR(v.info.duration_s, (truth.frames.size() - 1) / truth.nominal_fps,
                1.5 / truth.nominal_fps);
  }
  // The free swing moves from its release; the wind run once the blower is up.
  ASSERT_TRUE(r.videos[0].first_motion_s && r.videos[1].first_motion_s);
  EXPECT_NEAR(*r.videos[0].first_motion_s, gen.runs[0].release_s, 0.2);
  EXPECT_GE(*r.videos[1].first_motion_s, gen.runs[1].wind_start_s);
  EXPECT_LE(*r.videos[1].first_motion_s, gen.runs[1].wind_start_s + gen.runs[1].wind_ramp_s + 0.5);

  // A second init refuses to overwrite, naming the file; --force overwrites.
  try {
    init_campaign(dir.string());
    FAIL() << "an existing manifest must not be overwritten";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(r.manifest_path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(init_campaign(dir.string(), {.force = true}));

  // Without telling names, the video that moves most is the free swing.
  fs::rename(dir / "free.mp4", dir / "a.mp4");
  fs::rename(dir / "t20.mp4", dir / "b.mp4");
  const InitResult guessed = init_campaign(dir.string(), {.out = (dir / "guess.json").string()});
  const campaign::Manifest g = campaign::read_manifest(guessed.manifest_path);
  EXPECT_EQ(g.find_run("a")->kind, campaign::RunKind::kFreeSwing);
  EXPECT_EQ(g.find_run("b")->kind, campaign::RunKind::kWind);
  fs::remove_all(dir);
}

TEST(Init, ClearErrors) {
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_init_empty_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  EXPECT_THROW(init_campaign(dir.string()), InputError);  // no such folder
  fs::create_directories(dir);
  try {
    init_campaign(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no video"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob::init
