#include "pipeline/config/manifest.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>

#include <fmt/format.h>

#include "pipeline/core/error.h"
#include "pipeline/core/json_reader.h"

namespace windbob::campaign {

namespace fs = std::filesystem;

namespace {

// Unknown keys are errors: a misspelt optional key would otherwise be ignored.
// "_comment" (any value) is a note for people, allowed in every object.
void only_keys(const JsonReader& in, std::initializer_list<const char*> known) {
  in.require_object();
  for (const auto& [key, value] : in.node().items()) {
    bool ok = key == "_comment";
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      in.fail(key, "unknown key (expected one of: " + list + ")");
    }
  }
}

std::string short_number(double v) { return fmt::format("{:g}", v); }

double number_in(const JsonReader& in, const std::string& key, double lo, double hi) {
  const double v = in.number(key);
  if (!(v >= lo && v <= hi))
    in.fail(key, "expected a number in [" + short_number(lo) + ", " + short_number(hi) + "], got " +
                     in.node()[key].dump());
  return v;
}

double positive(const JsonReader& in, const std::string& key, double fallback) {
  if (!in.has(key)) return fallback;
  const double v = in.number(key);
  if (!(v > 0) || !std::isfinite(v))
    in.fail(key, "expected a number > 0, got " + in.node()[key].dump());
  return v;
}

std::string nonempty_string(const JsonReader& in, const std::string& key) {
  const std::string s = in.string(key);
  if (s.empty()) in.fail(key, "expected a non-empty string");
  return s;
}

template <size_t N>
std::array<double, N> number_array(const JsonReader& in, const std::string& key, const char* what) {
  const auto& v = in.node()[key];
  if (!v.is_array() || v.size() != N)
    in.fail(key, std::string("expected ") + what + ", got " + v.dump());
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      in.fail(key + "/" + std::to_string(i), "expected a number, got " + v[i].dump());
    out[i] = v[i].get<double>();
  }
  return out;
}

// Relative paths resolve against the manifest's folder; absolute ones stay.
std::string resolve(const fs::path& base_dir, const std::string& p) {
  const fs::path path(p);
  return (path.is_absolute() ? path : base_dir / path).lexically_normal().string();
}

std::string file_path(const JsonReader& in, const std::string& key, const fs::path& base_dir,
                      bool require) {
  const std::string given = nonempty_string(in, key);
  const std::string resolved = resolve(base_dir, given);
  if (require && !fs::is_regular_file(resolved))
    in.fail(key, "file not found: " + resolved + " (paths are relative to the manifest)");
  return resolved;
}

// "YYYY-MM-DDTHH:MM:SS" with an optional fraction of a second.
bool is_iso_clock(const std::string& s) {
  static const std::string shape = "dddd-dd-ddTdd:dd:dd";
  if (s.size() < shape.size()) return false;
  for (size_t i = 0; i < shape.size(); ++i) {
    if (shape[i] == 'd' ? !std::isdigit(static_cast<unsigned char>(s[i])) : s[i] != shape[i])
      return false;
  }
  if (s.size() == shape.size()) return true;
  if (s[shape.size()] != '.' || s.size() == shape.size() + 1) return false;
  for (size_t i = shape.size() + 1; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

// A 1σ uncertainty: > 0 and smaller than what it qualifies (`of`, named).
std::optional<double> uncertainty(const JsonReader& in, const std::string& key, double of,
                                  const std::string& of_name) {
  if (!in.has(key)) return std::nullopt;
  const double v = positive(in, key, 0);
  if (!(v < of))
    in.fail(key, "expected an uncertainty smaller than " + of_name + " (" + short_number(of) +
                     "), got " + in.node()[key].dump());
  return v;
}

Apparatus read_apparatus(const JsonReader& in) {
  only_keys(in, {"ball_mass_kg", "ball_diameter_m", "string_length_m", "air_density_kg_m3",
                 "air_viscosity_pa_s", "gravity_m_s2", "string_length_uncertainty_m",
                 "ball_mass_uncertainty_kg", "ball_diameter_uncertainty_m"});
  Apparatus a;
  a.ball_mass_kg = positive(in, "ball_mass_kg", a.ball_mass_kg);
  a.ball_diameter_m = positive(in, "ball_diameter_m", a.ball_diameter_m);
  if (!in.has("string_length_m"))
    in.fail("string_length_m",
            "missing (expected the free string length in metres, pivot "
            "to the ball's surface)");
  a.string_length_m = positive(in, "string_length_m", a.string_length_m);
  a.air_density_kg_m3 = positive(in, "air_density_kg_m3", a.air_density_kg_m3);
  a.air_viscosity_pa_s = positive(in, "air_viscosity_pa_s", a.air_viscosity_pa_s);
  a.gravity_m_s2 = positive(in, "gravity_m_s2", a.gravity_m_s2);
  a.string_length_uncertainty_m =
      uncertainty(in, "string_length_uncertainty_m", a.string_length_m, "string_length_m");
  a.ball_mass_uncertainty_kg =
      uncertainty(in, "ball_mass_uncertainty_kg", a.ball_mass_kg, "ball_mass_kg");
  a.ball_diameter_uncertainty_m =
      uncertainty(in, "ball_diameter_uncertainty_m", a.ball_diameter_m, "ball_diameter_m");
  return a;
}

// Typed-in intrinsics beside a calibration file must repeat its values, never
// contradict them: which one a stage used would otherwise be a guess.
void check_against_calibration(const JsonReader& in, const Camera& c) {
  const CameraCalibration& cal = *c.calibration;
  const auto same = [](double a, double b) {
    return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b));
  };
  const std::string from = " (" + c.calibration_file + ")";
  if (c.focal_px && !same(*c.focal_px, cal.square_focal_px()))
    in.fail("focal_px", "contradicts calibration_file's focal length " +
                            std::to_string(cal.square_focal_px()) + " px" + from +
                            ": give one of them");
  if (c.principal_px &&
      !(same((*c.principal_px)[0], cal.cx_px) && same((*c.principal_px)[1], cal.cy_px)))
    in.fail("principal_px",
            "contradicts calibration_file's principal point" + from + ": give one of them");
  if (c.distortion) {
    if (cal.fisheye) in.fail("distortion", "given beside a fisheye calibration_file" + from);
    for (size_t i = 0; i < 5; ++i)
      if (!same((*c.distortion)[i], i < cal.distortion.size() ? cal.distortion[i] : 0.0))
        in.fail("distortion", "contradicts calibration_file's distortion_coefficients" + from +
                                  ": give one of them");
  }
}

Camera read_camera(const JsonReader& in, const fs::path& dir, const ManifestReadOptions& opt) {
  only_keys(in, {"pivot_px", "calibration_file", "focal_px", "principal_px", "distortion",
                 "fps_uncertainty"});
  Camera c;
  if (in.has("fps_uncertainty")) {
    c.fps_uncertainty = positive(in, "fps_uncertainty", 0);
    if (!(*c.fps_uncertainty <= 0.5))
      in.fail("fps_uncertainty", "expected a fraction in (0, 0.5] (0.01 for ±1 %), got " +
                                     in.node()["fps_uncertainty"].dump());
  }
  if (in.has("pivot_px")) c.pivot_px = number_array<2>(in, "pivot_px", "[x, y] in pixels");
  if (in.has("focal_px")) c.focal_px = positive(in, "focal_px", 0);
  if (in.has("principal_px")) {
    if (!c.focal_px)
      in.fail("principal_px",
              "given without focal_px (the principal point is used only with a "
              "focal length in pixels)");
    c.principal_px = number_array<2>(in, "principal_px", "[x, y] in pixels");
  }
  if (in.has("distortion")) {
    if (!c.focal_px)
      in.fail("distortion",
              "given without focal_px (undistorting needs the focal length in pixels)");
    const JsonReader d = in.child("distortion");
    only_keys(d, {"k1", "k2", "p1", "p2", "k3"});
    c.distortion =
        std::array<double, 5>{d.number_or("k1", 0), d.number_or("k2", 0), d.number_or("p1", 0),
                              d.number_or("p2", 0), d.number_or("k3", 0)};
  }
  if (in.has("calibration_file")) {
    c.calibration_file = file_path(in, "calibration_file", dir, opt.require_files);
    if (fs::is_regular_file(c.calibration_file)) {
      c.calibration = read_calibration_file(c.calibration_file);
      check_against_calibration(in, c);
    }
  }
  return c;
}

Tracking read_tracking(const JsonReader& in) {
  only_keys(in, {"hsv_low", "hsv_high"});
  Tracking t;
  if (in.has("hsv_low") != in.has("hsv_high"))
    in.fail(in.has("hsv_low") ? "hsv_high" : "hsv_low",
            "missing (hsv_low and hsv_high come together)");
  if (!in.has("hsv_low")) return t;
  t.hsv_low = number_array<3>(in, "hsv_low", "[H, S, V] with H in 0..179, S and V in 0..255");
  t.hsv_high = number_array<3>(in, "hsv_high", "[H, S, V] with H in 0..179, S and V in 0..255");
  for (const auto* hsv : {&*t.hsv_low, &*t.hsv_high}) {
    const char* key = hsv == &*t.hsv_low ? "hsv_low" : "hsv_high";
    if ((*hsv)[0] < 0 || (*hsv)[0] > 179 || (*hsv)[1] < 0 || (*hsv)[1] > 255 || (*hsv)[2] < 0 ||
        (*hsv)[2] > 255)
      in.fail(key, "expected H in 0..179, S and V in 0..255");
  }
  for (int i = 1; i < 3; ++i)
    if ((*t.hsv_low)[i] > (*t.hsv_high)[i])
      in.fail("hsv_low", "expected S and V of hsv_low <= those of hsv_high (H may wrap)");
  return t;
}

Run read_run(const JsonReader& in, const fs::path& dir, const ManifestReadOptions& opt) {
  only_keys(in, {"id", "kind", "throttle_pct", "video", "anemometer_log", "anemometer_m_s",
                 "video_start_clock"});
  Run r;
  r.id = nonempty_string(in, "id");
  const std::string kind = in.string("kind");
  if (kind == "free_swing") {
    r.kind = RunKind::kFreeSwing;
  } else if (kind == "wind") {
    r.kind = RunKind::kWind;
  } else {
    in.fail("kind", "expected \"free_swing\" or \"wind\", got \"" + kind + "\"");
  }
  if (in.has("throttle_pct")) r.throttle_pct = number_in(in, "throttle_pct", 0, 100);
  r.video = file_path(in, "video", dir, opt.require_files);
  if (in.has("anemometer_log") && in.has("anemometer_m_s"))
    in.fail("anemometer_m_s", "give either anemometer_log or anemometer_m_s, not both");
  if (r.kind == RunKind::kFreeSwing) {
    for (const char* k : {"anemometer_log", "anemometer_m_s"})
      if (in.has(k)) in.fail(k, "a free_swing run has no wind (remove it or use kind \"wind\")");
  }
  if (in.has("anemometer_log"))
    r.anemometer_log = file_path(in, "anemometer_log", dir, opt.require_files);
  if (in.has("anemometer_m_s")) r.anemometer_m_s = number_in(in, "anemometer_m_s", 0, 100);
  if (in.has("video_start_clock")) {
    r.video_start_clock = in.string("video_start_clock");
    if (!is_iso_clock(r.video_start_clock))
      in.fail("video_start_clock", "expected a local time \"YYYY-MM-DDTHH:MM:SS[.fff]\", got \"" +
                                       r.video_start_clock + "\"");
  }
  return r;
}

std::string relative_to(const std::string& path, const fs::path& base_dir) {
  if (path.empty()) return path;
  const fs::path p(path);
  const fs::path base = base_dir.empty() ? fs::path(".") : base_dir;
  const fs::path rel =
      fs::absolute(p).lexically_normal().lexically_relative(fs::absolute(base).lexically_normal());
  return rel.empty() ? p.string() : rel.string();
}

}  // namespace

const char* run_kind_name(RunKind kind) {
  return kind == RunKind::kFreeSwing ? "free_swing" : "wind";
}

model::ParamsD Apparatus::params() const {
  model::ParamsD p;
  p.ball_mass_kg = ball_mass_kg;
  p.ball_diameter_m = ball_diameter_m;
  p.length_m = length_m();
  p.air_density_kg_m3 = air_density_kg_m3;
  p.air_viscosity_pa_s = air_viscosity_pa_s;
  p.gravity_m_s2 = gravity_m_s2;
  return p;
}

const Run* Manifest::find_run(const std::string& id) const {
  for (const Run& r : runs)
    if (r.id == id) return &r;
  return nullptr;
}

Manifest manifest_from_json(const nlohmann::json& doc, const std::string& file,
                            const ManifestReadOptions& options) {
  const JsonReader in(doc, file);
  only_keys(in, {"$schema", "campaign", "apparatus", "camera", "tracking", "runs"});
  const fs::path dir = fs::path(file).parent_path();
  Manifest m;
  m.file = file;
  m.campaign = nonempty_string(in, "campaign");
  if (!in.has("apparatus"))
    in.fail("apparatus",
            "missing (expected an object with at least "
            "string_length_m)");
  m.apparatus = read_apparatus(in.child("apparatus"));
  if (in.has("camera")) m.camera = read_camera(in.child("camera"), dir, options);
  if (in.has("tracking")) m.tracking = read_tracking(in.child("tracking"));
  if (!in.has("runs")) in.fail("runs", "missing (expected an array of runs)");
  const JsonReader runs = in.child("runs");
  const size_t n = runs.array_size();
  if (n == 0) in.fail("runs", "expected at least one run");
  std::set<std::string> ids;
  for (size_t i = 0; i < n; ++i) {
    const JsonReader r = runs.element(i);
    m.runs.push_back(read_run(r, dir, options));
    if (!ids.insert(m.runs.back().id).second)
      r.fail("id", "duplicate run id \"" + m.runs.back().id + "\"");
  }
  return m;
}

ApparatusAndCamera apparatus_and_camera_from_text(const std::string& text,
                                                  const std::string& file) {
  const nlohmann::json doc = JsonReader::parse_text(text, file);
  const JsonReader in(doc, file);
  in.require_object();
  ApparatusAndCamera out;
  if (in.has("apparatus")) out.apparatus = read_apparatus(in.child("apparatus"));
  if (in.has("camera"))
    out.camera =
        read_camera(in.child("camera"), fs::path(file).parent_path(), {.require_files = false});
  return out;
}

std::string manifest_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  const fs::path file = fs::path(path) / "manifest.json";
  if (!fs::exists(file, ec))
    throw InputError(path, "",
                     "is a folder with no manifest.json (windbob init " + path + " writes one)");
  return file.string();
}

Manifest read_manifest(const std::string& path, const ManifestReadOptions& options) {
  const std::string file = manifest_file(path);
  return manifest_from_json(JsonReader::parse_file(file), file, options);
}

nlohmann::json manifest_to_json(const Manifest& m, const std::string& base_dir) {
  using nlohmann::json;
  const fs::path base(base_dir);
  json apparatus = {{"ball_mass_kg", m.apparatus.ball_mass_kg},
                    {"ball_diameter_m", m.apparatus.ball_diameter_m},
                    {"string_length_m", m.apparatus.string_length_m},
                    {"air_density_kg_m3", m.apparatus.air_density_kg_m3},
                    {"air_viscosity_pa_s", m.apparatus.air_viscosity_pa_s},
                    {"gravity_m_s2", m.apparatus.gravity_m_s2}};
  if (m.apparatus.string_length_uncertainty_m)
    apparatus["string_length_uncertainty_m"] = *m.apparatus.string_length_uncertainty_m;
  if (m.apparatus.ball_mass_uncertainty_kg)
    apparatus["ball_mass_uncertainty_kg"] = *m.apparatus.ball_mass_uncertainty_kg;
  if (m.apparatus.ball_diameter_uncertainty_m)
    apparatus["ball_diameter_uncertainty_m"] = *m.apparatus.ball_diameter_uncertainty_m;
  json camera = json::object();
  if (m.camera.pivot_px) camera["pivot_px"] = *m.camera.pivot_px;
  if (!m.camera.calibration_file.empty())
    camera["calibration_file"] = relative_to(m.camera.calibration_file, base);
  if (m.camera.focal_px) camera["focal_px"] = *m.camera.focal_px;
  if (m.camera.principal_px) camera["principal_px"] = *m.camera.principal_px;
  if (m.camera.distortion) {
    const auto& d = *m.camera.distortion;
    camera["distortion"] = {{"k1", d[0]}, {"k2", d[1]}, {"p1", d[2]}, {"p2", d[3]}, {"k3", d[4]}};
  }
  if (m.camera.fps_uncertainty) camera["fps_uncertainty"] = *m.camera.fps_uncertainty;
  json doc = {{"campaign", m.campaign}, {"apparatus", apparatus}, {"camera", camera}};
  if (m.tracking.hsv_low && m.tracking.hsv_high)
    doc["tracking"] = {{"hsv_low", *m.tracking.hsv_low}, {"hsv_high", *m.tracking.hsv_high}};
  json runs = json::array();
  for (const Run& r : m.runs) {
    json j = {{"id", r.id}, {"kind", run_kind_name(r.kind)}};
    if (r.throttle_pct) j["throttle_pct"] = *r.throttle_pct;
    j["video"] = relative_to(r.video, base);
    if (!r.anemometer_log.empty()) j["anemometer_log"] = relative_to(r.anemometer_log, base);
    if (r.anemometer_m_s) j["anemometer_m_s"] = *r.anemometer_m_s;
    if (!r.video_start_clock.empty()) j["video_start_clock"] = r.video_start_clock;
    runs.push_back(std::move(j));
  }
  doc["runs"] = std::move(runs);
  return doc;
}

void write_manifest(const Manifest& m, const std::string& path) {
  const std::string dir = fs::path(path).parent_path().string();
  const std::string text = manifest_to_json(m, dir).dump(2) + "\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(path, "", "cannot open for writing");
    f << text;
    if (!f.flush()) throw InputError(path, "", "write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw InputError(path, "", "cannot move the finished file into place: " + ec.message());
}

}  // namespace windbob::campaign
