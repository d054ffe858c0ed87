// The manifest reader against hand-written documents: values, resolved paths,
// a write/read round trip, and errors that name the file, the JSON path and what
// was expected.

#include "pipeline/config/manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "pipeline/core/error.h"
#include "pipeline/core/json_reader.h"

namespace windbob::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class ManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("windbob_manifest_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "videos");
    for (const char* f : {"videos/free.mp4", "videos/t40.mp4", "t40_anemometer.csv"})
      std::ofstream(dir_ / f) << "x";
  }
  void TearDown() override { fs::remove_all(dir_); }

  static json good() {
    return json::parse(R"({
      "campaign": "lab", 
      "apparatus": {"ball_mass_kg": 0.0027, "ball_diameter_m": 0.04,
                    "string_length_m": 0.58, "air_density_kg_m3": 1.2},
      "camera": {"pivot_px": [960.5, 92.0]},
      "tracking": {"hsv_low": [160, 80, 80], "hsv_high": [179, 255, 255]},
      "runs": [
        {"id": "free", "kind": "free_swing", "video": "videos/free.mp4"},
        {"id": "t40", "kind": "wind", "throttle_pct": 40, "video": "videos/t40.mp4",
         "anemometer_log": "t40_anemometer.csv", "video_start_clock": "2026-03-14T10:02:00"},
        {"id": "t50", "kind": "wind", "throttle_pct": 50, "video": "videos/t40.mp4",
         "anemometer_m_s": 4.4}]})");
  }

  std::string write(const json& doc) const {
    const std::string path = (dir_ / "manifest.json").string();
    std::ofstream(path) << doc.dump(2);
    return path;
  }

  // Reads `doc` and returns the error; fails the test when there is none.
  InputError error_of(const json& doc) const {
    const std::string path = write(doc);
    try {
      read_manifest(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e;
    }
    ADD_FAILURE() << "no error for " << doc.dump();
    return InputError("", "", "");
  }

  fs::path dir_;
};

TEST_F(ManifestTest, ReadsValuesAndResolvesPathsAgainstTheManifest) {
  const Manifest m = read_manifest(write(good()));
  EXPECT_EQ(m.campaign, "lab");
  EXPECT_DOUBLE_EQ(m.apparatus.string_length_m, 0.58);
  EXPECT_DOUBLE_EQ(m.apparatus.length_m(), 0.60);  // string + D/2
  EXPECT_DOUBLE_EQ(m.apparatus.air_density_kg_m3, 1.2);
  EXPECT_DOUBLE_EQ(m.apparatus.gravity_m_s2, 9.81);  // default
  EXPECT_DOUBLE_EQ(m.apparatus.params().length_m, 0.60);
  ASSERT_TRUE(m.camera.pivot_px.has_value());
  EXPECT_DOUBLE_EQ((*m.camera.pivot_px)[0], 960.5);
  ASSERT_EQ(m.runs.size(), 3u);
  EXPECT_EQ(m.runs[0].kind, RunKind::kFreeSwing);
  EXPECT_FALSE(m.runs[0].throttle_pct.has_value());
  EXPECT_EQ(fs::path(m.runs[1].video), (dir_ / "videos/t40.mp4").lexically_normal());
  EXPECT_EQ(fs::path(m.runs[1].anemometer_log), (dir_ / "t40_anemometer.csv").lexically_normal());
  EXPECT_EQ(m.runs[1].video_start_clock, "2026-03-14T10:02:00");
  EXPECT_DOUBLE_EQ(*m.runs[2].anemometer_m_s, 4.4);
  EXPECT_EQ(m.find_run("t50"), &m.runs[2]);
  EXPECT_EQ(m.find_run("t99"), nullptr);
}

TEST_F(ManifestTest, WriteThenReadGivesTheSameManifestWithRelativePaths) {
  const Manifest a = read_manifest(write(good()));
  const std::string out = (dir_ / "copy.json").string();
  write_manifest(a, out);
  const json written = JsonReader::parse_file(out);
  EXPECT_EQ(written["runs"][1]["video"], "videos/t40.mp4");
  EXPECT_EQ(written["runs"][1]["anemometer_log"], "t40_anemometer.csv");
  const Manifest b = read_manifest(out);
  EXPECT_EQ(manifest_to_json(a, dir_.string()), manifest_to_json(b, dir_.string()));
  EXPECT_EQ(b.runs[1].video, a.runs[1].video);
  EXPECT_FALSE(fs::exists(out + ".tmp"));
}

TEST_F(ManifestTest, ErrorsNameTheJsonPathAndWhatWasExpected) {
  struct Case {
    std::string pointer;  // where to change the good document
    json value;           // new value; null removes the key
    std::string where, says;
  };
  const std::vector<Case> cases = {
      {"/apparatus/ball_mass_kg", "heavy", "/apparatus/ball_mass_kg", "expected a number"},
      {"/apparatus/ball_diameter_m", -0.04, "/apparatus/ball_diameter_m", "> 0"},
      {"/apparatus/string_length_m", nullptr, "/apparatus/string_length_m", "missing"},
      {"/apparatus/string_lenght_m", 0.5, "/apparatus/string_lenght_m", "unknown key"},
      {"/camera/pivot_px", json::array({1.0}), "/camera/pivot_px", "[x, y]"},
      {"/camera/focal_px", 0, "/camera/focal_px", "> 0"},
      {"/camera/principal_px", json::array({960.0, 540.0}), "/camera/principal_px",
       "without focal_px"},
      {"/runs/1/kind", "breeze", "/runs/1/kind", "\"free_swing\" or \"wind\""},
      {"/runs/1/throttle_pct", 140, "/runs/1/throttle_pct", "[0, 100]"},
      {"/runs/1/video", "missing.mp4", "/runs/1/video", "file not found"},
      {"/runs/2/id", "t40", "/runs/2/id", "duplicate run id"},
      {"/runs/2/anemometer_log", "t40_anemometer.csv", "/runs/2/anemometer_m_s", "not both"},
      {"/runs/0/anemometer_m_s", 3.0, "/runs/0/anemometer_m_s", "free_swing"},
      {"/runs/1/video_start_clock", "10:02", "/runs/1/video_start_clock", "YYYY-MM-DD"},
      {"/tracking/hsv_high", nullptr, "/tracking/hsv_high", "come together"},
      {"/runs", json::array(), "/runs", "at least one run"},
      {"/campaign", nullptr, "/campaign", "missing"},
      {"/apparatus/string_length_uncertainty_m", 0, "/apparatus/string_length_uncertainty_m",
       "> 0"},
      {"/apparatus/string_length_uncertainty_m", 0.7, "/apparatus/string_length_uncertainty_m",
       "smaller than string_length_m (0.58), got 0.7"},
      {"/apparatus/ball_mass_uncertainty_kg", "0.1 g", "/apparatus/ball_mass_uncertainty_kg",
       "expected a number"},
      {"/apparatus/ball_mass_uncertainty_kg", 0.003, "/apparatus/ball_mass_uncertainty_kg",
       "smaller than ball_mass_kg"},
      {"/apparatus/ball_diameter_uncertainty_m", -1e-4, "/apparatus/ball_diameter_uncertainty_m",
       "> 0"},
      {"/apparatus/ball_diameter_uncertainty_m", 0.05, "/apparatus/ball_diameter_uncertainty_m",
       "smaller than ball_diameter_m"},
      {"/camera/fps_uncertainty", 2, "/camera/fps_uncertainty",
       "fraction in (0, 0.5] (0.01 for ±1 %), got 2"},
      {"/camera/fps_uncertainty", 0, "/camera/fps_uncertainty", "> 0"},
      {"/camera/fps_uncertainty_pct", 1, "/camera/fps_uncertainty_pct", "unknown key"},
  };
  for (const Case& c : cases) {
    json doc = good();
    const json::json_pointer ptr(c.pointer);
    if (c.value.is_null()) {
      doc[ptr.parent_pointer()].erase(ptr.back());
    } else {
      doc[ptr] = c.value;
    }
    const InputError e = error_of(doc);
    EXPECT_EQ(e.where(), c.where) << c.pointer << ": " << e.what();
    EXPECT_NE(e.problem().find(c.says), std::string::npos) << c.pointer << ": " << e.what();
  }
}

// Camera intrinsics are optional; the principal point defaults (in kinematics)
// to the image centre, so it stays absent when not given, and both survive a
// write/read round trip.
TEST_F(ManifestTest, CameraIntrinsicsAreOptionalAndRoundTrip) {
  EXPECT_FALSE(read_manifest(write(good())).camera.focal_px.has_value());
  json doc = good();
  doc["camera"]["focal_px"] = 1664.0;
  const Manifest a = read_manifest(write(doc));
  ASSERT_TRUE(a.camera.focal_px.has_value());
  EXPECT_DOUBLE_EQ(*a.camera.focal_px, 1664.0);
  EXPECT_FALSE(a.camera.principal_px.has_value());
  doc["camera"]["principal_px"] = {955.5, 541.25};
  const Manifest b = read_manifest(write(doc));
  ASSERT_TRUE(b.camera.principal_px.has_value());
  EXPECT_DOUBLE_EQ((*b.camera.principal_px)[1], 541.25);
  const std::string out = (dir_ / "copy.json").string();
  write_manifest(b, out);
  const Manifest c = read_manifest(out);
  EXPECT_DOUBLE_EQ(*c.camera.focal_px, 1664.0);
  EXPECT_DOUBLE_EQ((*c.camera.principal_px)[0], 955.5);
}

// How well the user knows the measured quantities: documented defaults when
// absent (and then not written back), the given values otherwise, round trip.
TEST_F(ManifestTest, MeasurementUncertaintiesDefaultAndRoundTrip) {
  const Manifest a = read_manifest(write(good()));
  EXPECT_FALSE(a.apparatus.string_length_uncertainty_m.has_value());
  EXPECT_DOUBLE_EQ(a.apparatus.string_length_sigma_m(), 0.002);
  EXPECT_DOUBLE_EQ(a.apparatus.ball_mass_sigma_kg(), 5e-5);
  EXPECT_DOUBLE_EQ(a.apparatus.ball_diameter_sigma_m(), 5e-4);
  EXPECT_DOUBLE_EQ(a.camera.fps_sigma(), 0.01);
  const json plain = manifest_to_json(a, dir_.string());
  EXPECT_FALSE(plain["apparatus"].contains("string_length_uncertainty_m"));
  EXPECT_FALSE(plain["camera"].contains("fps_uncertainty"));

  json doc = good();
  doc["apparatus"]["string_length_uncertainty_m"] = 0.01;
  doc["apparatus"]["ball_mass_uncertainty_kg"] = 1e-4;
  doc["apparatus"]["ball_diameter_uncertainty_m"] = 2e-4;
  doc["camera"]["fps_uncertainty"] = 0.02;
  const Manifest b = read_manifest(write(doc));
  EXPECT_DOUBLE_EQ(b.apparatus.string_length_sigma_m(), 0.01);
  EXPECT_DOUBLE_EQ(b.apparatus.ball_mass_sigma_kg(), 1e-4);
  EXPECT_DOUBLE_EQ(b.apparatus.ball_diameter_sigma_m(), 2e-4);
  EXPECT_DOUBLE_EQ(b.camera.fps_sigma(), 0.02);
  const std::string out = (dir_ / "copy.json").string();
  write_manifest(b, out);
  const Manifest c = read_manifest(out);
  EXPECT_DOUBLE_EQ(*c.apparatus.string_length_uncertainty_m, 0.01);
  EXPECT_DOUBLE_EQ(*c.apparatus.ball_mass_uncertainty_kg, 1e-4);
  EXPECT_DOUBLE_EQ(*c.apparatus.ball_diameter_uncertainty_m, 2e-4);
  EXPECT_DOUBLE_EQ(*c.camera.fps_uncertainty, 0.02);
}

TEST_F(ManifestTest, BadSyntaxAndMissingFileNameTheFile) {
  const std::string path = (dir_ / "broken.json").string();
  std::ofstream(path) << "{\"campaign\": ";
  EXPECT_THROW(
      {
        try {
          read_manifest(path);
        } catch (const InputError& e) {
          EXPECT_EQ(e.file(), path);
          EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
          throw;
        }
      },
      InputError);
  EXPECT_THROW(read_manifest((dir_ / "absent.json").string()), InputError);
}

// A folder stands for its manifest.json; a folder without one is an error that
// names the folder and says how to make one.
TEST_F(ManifestTest, AFolderNamesTheManifestInIt) {
  write(good());
  const Manifest m = read_manifest(dir_.string());
  EXPECT_EQ(m.campaign, "lab");
  EXPECT_EQ(fs::path(m.runs[1].video), (dir_ / "videos/t40.mp4").lexically_normal());
  EXPECT_EQ(manifest_file(dir_.string()), (dir_ / "manifest.json").string());
  const std::string file = (dir_ / "manifest.json").string();
  EXPECT_EQ(manifest_file(file), file);
  try {
    read_manifest((dir_ / "videos").string());
    ADD_FAILURE() << "no error for a folder without manifest.json";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "videos").string());
    EXPECT_NE(std::string(e.what()).find("no manifest.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("windbob init"), std::string::npos) << e.what();
  }
}

// "_comment" is a note in any object; other unknown keys stay errors.
TEST_F(ManifestTest, NotesAreAllowedEverywhere) {
  json doc = good();
  doc["_comment"] = json::array({"TODO: measure the string"});
  doc["apparatus"]["_comment"] = "placeholders";
  doc["runs"][0]["_comment"] = json::object({{"any", 1}});
  const Manifest m = read_manifest(write(doc));
  EXPECT_EQ(m.runs.size(), doc["runs"].size());
  doc["runs"][0]["comment"] = "x";
  try {
    read_manifest(write(doc));
    FAIL() << "an unknown key other than _comment must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/runs/0/comment"), std::string::npos) << e.what();
  }
}

TEST_F(ManifestTest, FilesNeedNotExistWhenTheCallerSaysSo) {
  json doc = good();
  doc["runs"][1]["video"] = "later.mp4";
  EXPECT_THROW(read_manifest(write(doc)), InputError);
  const Manifest m = read_manifest(write(doc), {.require_files = false});
  EXPECT_EQ(fs::path(m.runs[1].video), (dir_ / "later.mp4").lexically_normal());
}

}  // namespace
}  // namespace windbob::campaign

namespace windbob::campaign {
namespace {

// The JSON Schema documents exactly the keys the reader and writer use: every
// key the schema lists is accepted, and a fully populated manifest writes only
// keys the schema lists.
TEST_F(ManifestTest, SchemaListsEveryKey) {
  const nlohmann::json schema =
      JsonReader::parse_file(std::string(WINDBOB_SOURCE_DIR) + "/schema/manifest.schema.json");
  const auto& top = schema["properties"];
  // "_comment" is allowed everywhere and written nowhere (NotesAreAllowedEverywhere).
  auto keys = [](const nlohmann::json& props) {
    std::set<std::string> k;
    for (const auto& [key, v] : props.items())
      if (key != "_comment") k.insert(key);
    return k;
  };
  CameraCalibration cal;
  cal.image_width_px = 1920;
  cal.image_height_px = 1080;
  cal.fx_px = cal.fy_px = 1664.0;
  cal.cx_px = 960.0;
  cal.cy_px = 540.0;
  cal.distortion = {-0.1, 0.02, 0, 0};
  write_calibration_file((dir_ / "cal.yml").string(), cal);
  json doc = good();
  doc["$schema"] = "manifest.schema.json";
  doc["camera"]["calibration_file"] = "cal.yml";
  // Repeating the file's values is allowed (ManifestTest.CalibrationFile*).
  doc["camera"]["focal_px"] = 1664.0;
  doc["camera"]["principal_px"] = {960.0, 540.0};
  doc["camera"]["distortion"] = {{"k1", -0.1}, {"k2", 0.02}, {"p1", 0}, {"p2", 0}, {"k3", 0}};
  doc["apparatus"]["air_viscosity_pa_s"] = 1.8e-5;
  doc["apparatus"]["gravity_m_s2"] = 9.8;
  doc["apparatus"]["string_length_uncertainty_m"] = 0.003;
  doc["apparatus"]["ball_mass_uncertainty_kg"] = 1e-4;
  doc["apparatus"]["ball_diameter_uncertainty_m"] = 3e-4;
  doc["camera"]["fps_uncertainty"] = 0.015;
  const Manifest m = read_manifest(write(doc));
  const json written = manifest_to_json(m, dir_.string());
  auto expect_subset = [](const json& obj, const std::set<std::string>& allowed,
                          const std::string& where) {
    for (const auto& [key, v] : obj.items())
      EXPECT_TRUE(allowed.count(key)) << where << "/" << key << " is written but not in the schema";
  };
  expect_subset(written, keys(top), "");
  expect_subset(written["apparatus"], keys(top["apparatus"]["properties"]), "/apparatus");
  expect_subset(written["camera"], keys(top["camera"]["properties"]), "/camera");
  expect_subset(written["tracking"], keys(top["tracking"]["properties"]), "/tracking");
  for (const auto& r : written["runs"])
    expect_subset(r, keys(top["runs"]["items"]["properties"]), "/runs/i");
  // And every schema key is used by this fully populated document.
  for (const auto& k : keys(top["apparatus"]["properties"]))
    EXPECT_TRUE(written["apparatus"].contains(k)) << k;
  for (const auto& k : keys(top["camera"]["properties"]))
    EXPECT_TRUE(written["camera"].contains(k)) << k;
  std::set<std::string> run_keys;
  for (const auto& r : written["runs"])
    for (const auto& [key, v] : r.items()) run_keys.insert(key);
  EXPECT_EQ(run_keys, keys(top["runs"]["items"]["properties"]));
}

}  // namespace
}  // namespace windbob::campaign
