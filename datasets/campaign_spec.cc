#include "datasets/campaign_spec.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace windbob::synth {

namespace {

void only_keys(const JsonReader& in, std::initializer_list<const char*> known) {
  in.require_object();
  for (const auto& [key, value] : in.node().items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) in.fail(key, "unknown key");
  }
}

// An int setting; a number an int cannot hold is an error here rather than
// undefined behaviour in the cast (validate() checks the setting's own range).
int int_or(const JsonReader& in, const std::string& key, int fallback) {
  const double v = in.number_or(key, fallback);
  if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()))
    in.fail(key, "expected an integer, got " + in.node()[key].dump());
  return static_cast<int>(v);
}

bool anemometer_unit_known(const std::string& u) {
  return u == "m/s" || u == "km/h" || u == "mph" || u == "ft/min" || u == "knots";
}

}  // namespace

std::vector<RunSpec> CampaignSpec::default_runs() {
  std::vector<RunSpec> runs;
  RunSpec free;
  free.id = "free";
  free.kind = campaign::RunKind::kFreeSwing;
  free.theta0_deg = 84;
  runs.push_back(free);
  // A blower's throttle curve is not linear; these span the paper's 1.35–6.7 m/s
  // and put 4.35 m/s (the paper's EKF demo) at 50 %.
  const double throttle[] = {20, 30, 40, 50, 60, 70};
  const double wind[] = {1.35, 2.30, 3.30, 4.35, 5.50, 6.70};
  for (int i = 0; i < 6; ++i) {
    RunSpec r;
    std::string id = std::to_string(static_cast<int>(throttle[i]));
    id.insert(id.begin(), 't');  // (not "t" + …: GCC 12 warns falsely, PR 105651)
    r.id = std::move(id);
    r.kind = campaign::RunKind::kWind;
    r.throttle_pct = throttle[i];
    r.wind_m_s = wind[i];
    runs.push_back(r);
  }
  return runs;
}

int CampaignSpec::width_px() const { return 2 * static_cast<int>(std::lround(960.0 * scale)); }
int CampaignSpec::height_px() const { return 2 * static_cast<int>(std::lround(540.0 * scale)); }

void validate(const CampaignSpec& s) {
  auto bad = [](const std::string& m) { throw std::invalid_argument("campaign spec: " + m); };
  if (!(s.scale > 0.05 && s.scale <= 4)) bad("scale must be in (0.05, 4]");
  if (!(s.duration_s > 0)) bad("duration_s must be > 0");
  if (!(s.fps > 0 && s.fps <= 240)) bad("fps must be in (0, 240]");
  if (!(s.exposure_frames >= 0 && s.exposure_frames <= 1)) bad("exposure_frames must be in [0, 1]");
  ball_bgr(s.look.ball_colour);  // throws naming a colour it does not know
  if (!(s.still_s >= 0 && s.ramp_s >= 0 && s.release_s >= 0))
    bad("still_s, ramp_s, release_s must be >= 0");
  if (!(s.drag_coefficient >= 0)) bad("drag_coefficient must be >= 0");
  if (!(s.sensor_noise >= 0 && s.sensor_noise <= 20)) bad("sensor_noise must be in [0, 20]");
  if (!(s.flicker >= 0 && s.flicker < 0.5)) bad("flicker must be in [0, 0.5)");
  if (!(std::abs(s.camera_pan_deg) <= 30 && std::abs(s.camera_tilt_deg) <= 30))
    bad("camera_pan_deg and camera_tilt_deg must be within ±30 (the ball must stay in view)");
  if (!(s.encoder.crf >= 0 && s.encoder.crf <= 51)) bad("encoder crf must be in [0, 51]");
  if (!have_encoder(s.encoder.codec))
    bad("encoder codec " + s.encoder.codec + " is not in this libavcodec");
  const int rot = s.encoder.display_rotation_cw_deg;
  if (rot != 0 && rot != 90 && rot != 180 && rot != 270)
    bad("encoder rotation_cw_deg must be 0, 90, 180 or 270");
  if (s.container != "mp4" && s.container != "mov" && s.container != "mkv" &&
      s.container != "webm" && s.container != "avi")
    bad("encoder container must be mp4, mov, mkv, webm or avi");
  if (!(s.trim_lead_s >= 0 && s.trim_tail_s >= 0))
    bad("encoder trim_lead_s and trim_tail_s must be >= 0");
  if ((s.trim_lead_s > 0 || s.trim_tail_s > 0) && s.container != "mp4" && s.container != "mov")
    bad("a trim needs an edit list: container mp4 or mov");
  if (s.runs.empty()) bad("no runs");
  for (const auto& [id, v] : s.effects) {
    require_known_effect(id);
    if (!std::isfinite(v)) bad("effect " + id + " is not finite");
  }
  if (effect_or(s.effects, "turbulence") < 0) bad("turbulence must be >= 0");
  if (effect_or(s.effects, "frame_rate") <= -0.5) bad("frame_rate must be > -0.5");
  std::set<std::string> ids;
  for (const RunSpec& r : s.runs) {
    if (r.id.empty()) bad("a run has no id");
    for (char c : r.id)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
        bad("run id '" + r.id + "' may hold only letters, digits, _ and -");
    if (!ids.insert(r.id).second) bad("duplicate run id '" + r.id + "'");
    if (r.kind == campaign::RunKind::kWind && !(r.wind_m_s >= 0))
      bad(r.id + ": wind_m_s must be >= 0");
    if (std::abs(r.theta0_deg) >= 90) bad(r.id + ": |theta0_deg| must be < 90");
    if (!(std::abs(r.wind_yaw_deg) <= 90)) bad(r.id + ": wind_yaw_deg must be within ±90");
    if (!anemometer_unit_known(r.anemometer_unit))
      bad(r.id + ": anemometer_unit must be m/s, km/h, mph, ft/min or knots");
    if (!(r.anemometer_noise >= 0 && r.anemometer_noise < 0.5))
      bad(r.id + ": anemometer_noise in [0, 0.5)");
  }
}

CampaignSpec spec_from_json(const JsonReader& in) {
  only_keys(in, {"name",
                 "seed",
                 "scale",
                 "duration_s",
                 "fps",
                 "exposure_frames",
                 "still_s",
                 "ramp_s",
                 "release_s",
                 "camera_roll_deg",
                 "camera_pan_deg",
                 "camera_tilt_deg",
                 "framing",
                 "lens_distortion",
                 "write_pivot_px",
                 "sensor_noise",
                 "flicker",
                 "video_start_clock",
                 "apparatus",
                 "effects",
                 "encoder",
                 "runs",
                 "look"});
  CampaignSpec s;
  s.name = in.string_or("name", s.name);
  if (in.has("seed")) {
    const auto& v = in.node()["seed"];
    if (!v.is_number_integer() || v.get<long long>() < 0)
      in.fail("seed", "expected an integer >= 0");
    s.seed = v.get<uint64_t>();
  }
  s.scale = in.positive_or("scale", s.scale);
  s.duration_s = in.positive_or("duration_s", s.duration_s);
  s.fps = in.positive_or("fps", s.fps);
  s.exposure_frames = in.number_or("exposure_frames", s.exposure_frames);
  s.still_s = in.number_or("still_s", s.still_s);
  s.ramp_s = in.number_or("ramp_s", s.ramp_s);
  s.release_s = in.number_or("release_s", s.release_s);
  s.camera_roll_deg = in.number_or("camera_roll_deg", s.camera_roll_deg);
  s.camera_pan_deg = in.number_or("camera_pan_deg", s.camera_pan_deg);
  s.camera_tilt_deg = in.number_or("camera_tilt_deg", s.camera_tilt_deg);
  if (in.has("framing")) s.framing = framing_from_json(in.child("framing"));
  if (in.has("lens_distortion"))
    s.lens_distortion = lens_distortion_from_json(in.child("lens_distortion"));
  s.write_pivot_px = in.boolean_or("write_pivot_px", s.write_pivot_px);
  s.sensor_noise = in.number_or("sensor_noise", s.sensor_noise);
  s.flicker = in.number_or("flicker", s.flicker);
  s.video_start_clock = in.string_or("video_start_clock", s.video_start_clock);
  if (in.has("look")) s.look = look_from_json(in.child("look"));
  if (in.has("apparatus")) {
    const JsonReader a = in.child("apparatus");
    only_keys(a, {"ball_mass_kg", "ball_diameter_m", "string_length_m", "drag_coefficient",
                  "air_density_kg_m3", "air_viscosity_pa_s", "gravity_m_s2"});
    auto& ap = s.apparatus;
    ap.ball_mass_kg = a.positive_or("ball_mass_kg", ap.ball_mass_kg);
    ap.ball_diameter_m = a.positive_or("ball_diameter_m", ap.ball_diameter_m);
    ap.string_length_m = a.positive_or("string_length_m", ap.string_length_m);
    ap.air_density_kg_m3 = a.positive_or("air_density_kg_m3", ap.air_density_kg_m3);
    ap.air_viscosity_pa_s = a.positive_or("air_viscosity_pa_s", ap.air_viscosity_pa_s);
    ap.gravity_m_s2 = a.positive_or("gravity_m_s2", ap.gravity_m_s2);
    s.drag_coefficient = a.number_or("drag_coefficient", s.drag_coefficient);
  }
  if (in.has("effects")) {
    const JsonReader e = in.child("effects");
    e.require_object();
    s.effects.clear();
    for (const auto& [id, value] : e.node().items()) {
      if (!find_effect(id)) {
        try {
          require_known_effect(id);
        } catch (const std::invalid_argument& err) {
          e.fail(id, err.what());
        }
      }
      s.effects[id] = e.number(id);
    }
  }
  if (in.has("encoder")) {
    const JsonReader e = in.child("encoder");
    only_keys(e, {"crf", "preset", "codec", "rotation_cw_deg", "container", "trim_lead_s",
                  "trim_tail_s"});
    s.encoder.crf = int_or(e, "crf", s.encoder.crf);
    s.encoder.preset = e.string_or("preset", s.encoder.preset);
    s.encoder.codec = e.string_or("codec", s.encoder.codec);
    s.encoder.display_rotation_cw_deg =
        int_or(e, "rotation_cw_deg", s.encoder.display_rotation_cw_deg);
    s.container = e.string_or("container", s.container);
    s.trim_lead_s = e.number_or("trim_lead_s", s.trim_lead_s);
    s.trim_tail_s = e.number_or("trim_tail_s", s.trim_tail_s);
  }
  if (in.has("runs")) {
    const JsonReader runs = in.child("runs");
    s.runs.clear();
    for (size_t i = 0; i < runs.array_size(); ++i) {
      const JsonReader r = runs.element(i);
      only_keys(r, {"id", "kind", "throttle_pct", "wind_m_s", "wind_yaw_deg", "theta0_deg",
                    "duration_s", "occlusion", "distractor", "anemometer_unit", "anemometer_clock",
                    "anemometer_noise"});
      RunSpec run;
      run.id = r.string("id");
      const std::string kind = r.string_or("kind", "wind");
      if (kind == "free_swing") {
        run.kind = campaign::RunKind::kFreeSwing;
        run.theta0_deg = 84;
      } else if (kind != "wind") {
        r.fail("kind", "expected \"free_swing\" or \"wind\"");
      }
      run.throttle_pct = r.number_or("throttle_pct", run.throttle_pct);
      run.wind_m_s = r.number_or("wind_m_s", run.wind_m_s);
      run.wind_yaw_deg = r.number_or("wind_yaw_deg", run.wind_yaw_deg);
      run.theta0_deg = r.number_or("theta0_deg", run.theta0_deg);
      run.duration_s = r.number_or("duration_s", run.duration_s);
      run.occlusion = r.boolean_or("occlusion", run.occlusion);
      run.distractor = r.boolean_or("distractor", run.distractor);
      run.anemometer_unit = r.string_or("anemometer_unit", run.anemometer_unit);
      if (!anemometer_unit_known(run.anemometer_unit))
        r.fail("anemometer_unit", "expected m/s, km/h, mph, ft/min or knots");
      run.anemometer_clock = r.boolean_or("anemometer_clock", run.anemometer_clock);
      run.anemometer_noise = r.number_or("anemometer_noise", run.anemometer_noise);
      s.runs.push_back(run);
    }
  }
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    throw InputError(in.file(), "", e.what());
  }
  return s;
}

nlohmann::json spec_to_json(const CampaignSpec& s) {
  using nlohmann::json;
  json runs = json::array();
  for (const RunSpec& r : s.runs) {
    json run = {{"id", r.id},
                {"kind", campaign::run_kind_name(r.kind)},
                {"throttle_pct", r.throttle_pct},
                {"wind_m_s", r.wind_m_s},
                {"theta0_deg", r.theta0_deg},
                {"duration_s", s.run_duration_s(r)},
                {"occlusion", r.occlusion},
                {"distractor", r.distractor},
                {"anemometer_unit", r.anemometer_unit},
                {"anemometer_clock", r.anemometer_clock},
                {"anemometer_noise", r.anemometer_noise}};
    if (r.wind_yaw_deg != 0) run["wind_yaw_deg"] = r.wind_yaw_deg;  // absent: in the plane
    runs.push_back(std::move(run));
  }
  const auto& a = s.apparatus;
  json out = {{"name", s.name},
              {"seed", s.seed},
              {"scale", s.scale},
              {"duration_s", s.duration_s},
              {"fps", s.fps},
              {"exposure_frames", s.exposure_frames},
              {"still_s", s.still_s},
              {"ramp_s", s.ramp_s},
              {"release_s", s.release_s},
              {"camera_roll_deg", s.camera_roll_deg},
              {"framing", framing_to_json(s.framing)},
              {"lens_distortion", lens_distortion_to_json(s.lens_distortion)},
              {"write_pivot_px", s.write_pivot_px},
              {"sensor_noise", s.sensor_noise},
              {"flicker", s.flicker},
              {"video_start_clock", s.video_start_clock},
              {"apparatus",
               {{"ball_mass_kg", a.ball_mass_kg},
                {"ball_diameter_m", a.ball_diameter_m},
                {"string_length_m", a.string_length_m},
                {"drag_coefficient", s.drag_coefficient},
                {"air_density_kg_m3", a.air_density_kg_m3},
                {"air_viscosity_pa_s", a.air_viscosity_pa_s},
                {"gravity_m_s2", a.gravity_m_s2}}},
              {"effects", s.effects},
              {"encoder",
               {{"crf", s.encoder.crf},
                {"preset", s.encoder.preset},
                {"codec", s.encoder.codec},
                {"rotation_cw_deg", s.encoder.display_rotation_cw_deg},
                {"container", s.container},
                {"trim_lead_s", s.trim_lead_s},
                {"trim_tail_s", s.trim_tail_s}}},
              {"look", look_to_json(s.look)},
              {"runs", runs}};
  // Only an oblique camera names its orbit, so a square campaign's truth is as before.
  if (s.camera_pan_deg != 0) out["camera_pan_deg"] = s.camera_pan_deg;
  if (s.camera_tilt_deg != 0) out["camera_tilt_deg"] = s.camera_tilt_deg;
  return out;
}

}  // namespace windbob::synth
