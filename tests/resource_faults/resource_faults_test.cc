// Resource faults under `windbob run` (windbob-synth's quarter-scale campaign:
// a free swing and one 8 s wind run), with the store on a 16 MB tmpfs of its
// own: decode, track and kinematics first, then
// - the disk filled to its last 160 kB, and the rest of the stages: they fail
//   with an error naming the store and the full disk;
// - the file system remounted read-only: the driver and a stage run alone
//   refuse with an error naming the store's folder as read-only.
// Either way the store afterwards passes SQLite's integrity check, holds the
// earlier stages' rows unchanged (the oracle: the rows read before the fault),
// and a rerun with the fault gone completes it.

#include <gtest/gtest.h>

#include <sys/mount.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "datasets/generate.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/database.h"
#include "pipeline/store/detections.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/stage_runs.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

int run(const std::string& cmd, const fs::path& log) {
  const int status = std::system((cmd + " >/dev/null 2>" + log.string()).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A tmpfs mounted for the test's lifetime.
class Tmpfs {
 public:
  explicit Tmpfs(const fs::path& at) : at_(at) {
    fs::create_directories(at);
    ok_ = ::mount("tmpfs", at.c_str(), "tmpfs", 0, "size=16m") == 0;
  }
  ~Tmpfs() {
    if (ok_) ::umount2(at_.c_str(), MNT_DETACH);
  }
  bool ok() const { return ok_; }
  bool remount(bool read_only) const {
    return ::mount("tmpfs", at_.c_str(), "tmpfs", MS_REMOUNT | (read_only ? MS_RDONLY : 0),
                   "size=16m") == 0;
  }

 private:
  fs::path at_;
  bool ok_ = false;
};

// Fills the file system holding `dir` but for about keep_bytes.
void fill_disk(const fs::path& dir, std::size_t keep_bytes) {
  {
    std::ofstream gap(dir / "gap", std::ios::binary);
    gap << std::string(keep_bytes, '\0');
  }
  std::ofstream filler(dir / "filler", std::ios::binary);
  const std::string block(4096, '\0');
  while (filler.write(block.data(), static_cast<std::streamsize>(block.size())) && filler.flush()) {
  }
  filler.close();
  fs::remove(dir / "gap");
}

// What the first stages (decode, track, kinematics) stored, to compare after
// the fault; the later stages may have committed before the disk ran out.
struct Snapshot {
  std::vector<std::string> rows;
  bool operator==(const Snapshot& o) const { return rows == o.rows; }
};
Snapshot snapshot(const store::Database& db) {
  Snapshot s;
  for (const char* run : {"free", "t50"}) {
    for (const auto& b : store::tracked_balls(db, run))
      s.rows.push_back(std::string(run) + " " + std::to_string(b.frame) + " " + b.status + " " +
                       std::to_string(b.cx_px.value_or(-1)) + " " +
                       std::to_string(b.cy_px.value_or(-1)));
    for (const auto& k : store::get_kinematics(db, run))
      s.rows.push_back(std::string(run) + " θ " + std::to_string(k.frame) + " " +
                       std::to_string(k.theta_rad.value_or(-9)));
  }
  for (const auto& r : store::list_stage_runs(db))
    if (r.status == "ok" && (r.stage == "decode" || r.stage == "track" || r.stage == "kinematics"))
      s.rows.push_back(r.stage + " " + r.run_id.value_or("") + " " +
                       std::to_string(r.stage_run_id));
  return s;
}

class ResourceFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("windbob_faults_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a tmpfs";
    mount_ = std::make_unique<Tmpfs>(dir_ / "disk");
    if (!mount_->ok()) GTEST_SKIP() << "cannot mount a tmpfs here";
    synth::CampaignSpec spec;
    spec.scale = 0.25;
    spec.duration_s = 8;
    spec.seed = 4;
    std::vector<synth::RunSpec> runs;
    for (const synth::RunSpec& r : spec.runs)
      if (r.kind != campaign::RunKind::kWind || r.throttle_pct == 50) runs.push_back(r);
    spec.runs = runs;
    manifest_ = synth::generate_campaign(spec, (dir_ / "campaign").string()).manifest;
    store_ = (dir_ / "disk" / "s.sqlite").string();
    ASSERT_EQ(run(driver() + " --until kinematics", dir_ / "log0"), 0)
        << read_text_file(dir_ / "log0");
    before_ = snapshot(store::Database::open_existing(store_));
    ASSERT_GT(before_.rows.size(), 400u);
  }
  void TearDown() override {
    mount_.reset();
    fs::remove_all(dir_);
  }
  std::string driver() const {
    return std::string(WINDBOB_BIN) + " run " + manifest_ + " --store " + store_ +
           " --jobs 2 --plain";
  }
  // Intact, unchanged, and a rerun completes it.
  void expect_intact_and_usable() {
    {
      const auto db = store::Database::open_existing(store_);
      EXPECT_EQ(db.integrity_check(), "ok");
      EXPECT_TRUE(snapshot(db) == before_) << "the earlier stages' rows changed";
    }
    EXPECT_EQ(run(driver(), dir_ / "log_rerun"), 0) << read_text_file(dir_ / "log_rerun");
    const auto db = store::Database::open_existing(store_);
    // t50: four planar methods and three 3-D ones (the synthetic manifest gives intrinsics).
    EXPECT_EQ(store::list_summaries(db).size(), 7u);
  }

  fs::path dir_;
  std::unique_ptr<Tmpfs> mount_;
  std::string manifest_, store_;
  Snapshot before_;
};

TEST_F(ResourceFaults, AFullDiskFailsTheStageNamingTheStoreAndKeepsWhatWasThere) {
  fill_disk(dir_ / "disk", 160 * 1024);
  const int status = run(driver(), dir_ / "log_full");
  const std::string log = read_text_file(dir_ / "log_full");
  std::printf("%s",
              log.substr(log.find("windbob run:") == std::string::npos ? 0
                                                                       : log.find("windbob run:"))
                  .c_str());
  EXPECT_EQ(status, 1) << log;  // stages failed
  EXPECT_NE(log.find(store_ + ": database or disk is full"), std::string::npos) << log;
  EXPECT_NE(log.find("the disk holding it is full"), std::string::npos) << log;
  fs::remove(dir_ / "disk" / "filler");
  expect_intact_and_usable();
}

TEST_F(ResourceFaults, AReadOnlyStoreIsRefusedNamingItAndStaysIntact) {
  ASSERT_TRUE(mount_->remount(true));
  const int status = run(driver(), dir_ / "log_ro");
  const std::string log = read_text_file(dir_ / "log_ro");
  std::printf("%s", log.c_str());
  EXPECT_EQ(status, 2) << log;  // refused before any stage started
  EXPECT_NE(log.find(store_), std::string::npos) << log;
  EXPECT_NE(log.find("Read-only file system"), std::string::npos) << log;
  // A stage run on its own says the same.
  const int stage = run(std::string(WINDBOB_BIN_DIR) + "/windbob-summarize --store " + store_,
                        dir_ / "log_stage");
  const std::string stage_log = read_text_file(dir_ / "log_stage");
  std::printf("%s", stage_log.c_str());
  EXPECT_EQ(stage, 2) << stage_log;  // the same: nothing done
  EXPECT_NE(stage_log.find(store_), std::string::npos) << stage_log;
  EXPECT_NE(stage_log.find("Read-only file system"), std::string::npos) << stage_log;
  ASSERT_TRUE(mount_->remount(false));
  expect_intact_and_usable();
}

}  // namespace
}  // namespace windbob
