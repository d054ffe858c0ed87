#include "datasets/generate.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>
#include <thread>

#include <opencv2/core.hpp>

#include "datasets/frame_renderer.h"
#include "datasets/reference/reference_pendulum.h"
#include "datasets/reference_physics.h"
#include "datasets/scene.h"
#include "datasets/video_encoder.h"
#include "pipeline/model/params_json.h"

namespace windbob::synth {

namespace fs = std::filesystem;

namespace {

constexpr int kExposureSamples = 9;  // odd: the middle one is the frame's timestamp
constexpr double kOccludedFraction = 0.3;
constexpr double kHandCrossing_s = 2.0;  // a hand sweeps in, pauses over the ball, leaves
constexpr double kRunSpacing_s = 120;    // clock time between run starts

uint64_t splitmix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    f << text;
    if (!f.flush()) throw std::runtime_error(path + ": write failed");
  }
  fs::rename(tmp, path);
}

std::pair<int, int> fps_rational(double fps) {
  const int den = 1000;
  const int num = static_cast<int>(std::lround(fps * den));
  const int g = std::gcd(num, den);
  return {num / g, den / g};
}

}  // namespace

model::ParamsD nominal_params(const CampaignSpec& spec) {
  model::ParamsD p = spec.apparatus.params();
  p.drag_coefficient = spec.drag_coefficient;
  return p;
}

model::ParamsD true_params(const CampaignSpec& spec) {
  return apply_physics_effects(nominal_params(spec), spec.effects);
}

PinholeCamera campaign_camera(const CampaignSpec& spec) {
  PinholeCamera cam =
      make_campaign_camera(spec.width_px(), spec.height_px(),
                           spec.camera_roll_deg + effect_or(spec.effects, "angle_offset"),
                           spec.framing, spec.camera_pan_deg, spec.camera_tilt_deg);
  cam.distortion = spec.lens_distortion;
  return cam;
}

uint64_t run_seed(const CampaignSpec& spec, size_t run_index) {
  return splitmix(splitmix(spec.seed) + 0x51ed270b27c1ULL * (run_index + 1));
}

BlowerWind run_wind(const CampaignSpec& spec, size_t run_index) {
  const RunSpec& run = spec.runs.at(run_index);
  BlowerWindSpec w;
  if (run.kind == campaign::RunKind::kWind) {
    // The run's yaw and the hidden out_of_plane effect add (+ 0 leaves the angle exact).
    const double az =
        (effect_or(spec.effects, "out_of_plane") + run.wind_yaw_deg) * std::numbers::pi / 180.0;
    w.mean_m_s = run.wind_m_s * Eigen::Vector2d(std::cos(az), std::sin(az));
  }
  w.start_s = spec.still_s;
  w.ramp_s = spec.ramp_s;
  w.turbulence_intensity = effect_or(spec.effects, "turbulence");
  w.end_s = spec.run_duration_s(run) * 1.6 + 2;  // covers any frame_rate error
  w.seed = run_seed(spec, run_index) ^ 0x77;
  return BlowerWind(w);
}

RunTruth simulate_run(const CampaignSpec& spec, size_t run_index) {
  validate(spec);
  const RunSpec& run = spec.runs.at(run_index);
  RunTruth truth;
  truth.spec = run;
  truth.duration_s = spec.run_duration_s(run);
  truth.nominal_fps = spec.fps;
  truth.true_fps = spec.fps * (1.0 + effect_or(spec.effects, "frame_rate"));
  truth.exposure_s = spec.exposure_frames / truth.true_fps;
  truth.video = run.id + "." + spec.container;
  const bool wind_run = run.kind == campaign::RunKind::kWind;
  if (wind_run) truth.anemometer_log = run.id + "_anemometer.csv";

  const reference::Physics physics = physics_for(spec);
  const PinholeCamera camera = campaign_camera(spec);
  const BlowerWind wind = run_wind(spec, run_index);
  truth.wind_m_s = wind.spec().mean_m_s;
  truth.wind_start_s = wind.spec().start_s;
  truth.wind_ramp_s = wind.spec().ramp_s;

  const double theta0 = run.theta0_deg * std::numbers::pi / 180.0;
  const reference::State initial = reference::state_from_angles(physics.length_m, theta0, 0, 0, 0);
  const bool held = run.kind == campaign::RunKind::kFreeSwing && spec.release_s > 0;
  truth.release_s = held ? spec.release_s : 0;
  const double t0 = held ? spec.release_s : -truth.exposure_s / 2;
  reference::Simulator sim(physics, wind.function(), initial, t0);
  const double radius_m = physics.diameter_m / 2;

  const long n_frames = std::max<long>(1, std::lround(truth.duration_s * spec.fps));
  const int K = spec.exposure_frames > 0 ? kExposureSamples : 1;
  truth.frames.reserve(static_cast<size_t>(n_frames));
  for (long k = 0; k < n_frames; ++k) {
    FrameTruth f;
    f.t_s = static_cast<double>(k) / truth.true_fps;
    Eigen::Vector3d mid = initial.p_m;
    for (int j = 0; j < K; ++j) {
      const double t =
          K == 1 ? f.t_s : f.t_s + truth.exposure_s * (static_cast<double>(j) / (K - 1) - 0.5);
      Eigen::Vector3d p = initial.p_m;  // held still until released
      if (!(held && t < spec.release_s)) {
        sim.advance_to(t);
        p = sim.sample().p_m;
      }
      f.exposure_p_m.push_back(p);
      if (j == K / 2) mid = p;
    }
    const double horiz = std::hypot(mid.x(), mid.y());
    f.theta_rad = std::atan2(horiz, -mid.z());
    f.phi_rad =
        horiz > 1e-12 * physics.length_m ? std::atan2(mid.y(), mid.x()) : 0;  // undefined at rest
    f.theta_xz_rad = std::atan2(mid.x(), -mid.z());
    f.p_m = mid;
    f.centre_px = camera.project(mid);
    f.ideal_centre_px = camera.project_ideal(mid);
    f.radius_px = camera.drawn_radius_px(mid, radius_m);
    truth.frames.push_back(std::move(f));
  }
  truth.slack.slack_steps = sim.slack_samples();
  truth.slack.first_slack_t_s = sim.first_slack_t_s();
  truth.slack.min_tension_n = sim.min_tension_n();

  const double t_end = truth.frames.back().t_s;
  truth.last_10s = wind_stats(wind, std::max(0.0, t_end - 10), t_end);
  if (wind_run && truth.wind_m_s.norm() > 0) {
    const double t_up = truth.wind_start_s + truth.wind_ramp_s;
    const Eigen::Vector2d dir = truth.wind_m_s.normalized();
    double sum = 0, sq = 0;
    long n = 0;
    for (double t = t_up; t <= t_end; t += 1e-3, ++n) {
      const double a = wind.at(t).dot(dir);
      sum += a;
      sq += a * a;
    }
    if (n > 1) truth.turbulence_rms_m_s = std::sqrt(std::max(0.0, sq / n - (sum / n) * (sum / n)));
    truth.equilibrium_theta_rad = reference::equilibrium_theta_rad(physics, truth.wind_m_s.norm());
  }

  // The run's clock: runs start kRunSpacing_s apart, at a random fraction of a
  // second, so the meter's whole-second readings are not aligned to frame 0.
  std::mt19937_64 rng(run_seed(spec, run_index));
  std::uniform_real_distribution<double> uniform(0, 1);
  const double frac = std::round(uniform(rng) * 1000) / 1000;
  const double start_clock = iso_clock_to_s(spec.video_start_clock) +
                             kRunSpacing_s * static_cast<double>(run_index) + frac;
  truth.video_start_clock = s_to_iso_clock(start_clock, 3);
  if (wind_run) {
    std::normal_distribution<double> noise(0, run.anemometer_noise);
    // A reading at clock second c is the mean speed over the second before it.
    for (double c = std::ceil(start_clock + 1); c - start_clock <= t_end + 1e-9; c += 1) {
      const double t = c - start_clock;
      double mean = 0;
      for (int i = 0; i < 100; ++i) mean += wind.at(t - 1 + (i + 0.5) / 100).norm() / 100;
      truth.anemometer.push_back({t, std::max(0.0, mean * (1 + noise(rng)))});
    }
  }

  if (run.occlusion) {
    const double windows[2][2] = {{0.25, 0.40}, {0.60, 0.75}};
    for (const auto& w : windows) {
      OcclusionEvent e;
      e.start_s = t_end * (w[0] + (w[1] - w[0]) * uniform(rng));
      e.end_s = e.start_s + kHandCrossing_s;
      const size_t mid = std::min(truth.frames.size() - 1,
                                  static_cast<size_t>((e.start_s + e.end_s) / 2 * truth.true_fps));
      e.x_px = truth.frames[mid].centre_px.x();
      e.y_px = truth.frames[mid].centre_px.y() + 20.0 * spec.scale;
      truth.occlusions.push_back(e);
    }
  }
  return truth;
}

FrameContent frame_content(const CampaignSpec& spec, const PinholeCamera& camera,
                           const RunTruth& truth, size_t frame_index) {
  const FrameTruth& f = truth.frames.at(frame_index);
  FrameContent c;
  c.pivot_px = camera.project(Eigen::Vector3d::Zero());
  for (const auto& p : f.exposure_p_m) c.ball_centres_px.push_back(camera.project(p));
  c.ball_radius_px = f.radius_px;
  c.time_s = f.t_s;
  c.hand_scale = spec.scale;
  const double W = camera.width_px;
  for (const OcclusionEvent& e : truth.occlusions) {
    if (f.t_s < e.start_s || f.t_s > e.end_s) continue;
    // In from the right over the first 40 %, a pause over the ball's position
    // (20 %), out to the left; smoothstep easing, as a hand moves.
    const double u = (f.t_s - e.start_s) / (e.end_s - e.start_s);
    const auto ease = [](double a) { return a * a * (3 - 2 * a); };
    const double right = W + 150 * spec.scale, left = -150 * spec.scale;
    double x = e.x_px;
    if (u < 0.4) x = right + (e.x_px - right) * ease(u / 0.4);
    if (u > 0.6) x = e.x_px + (left - e.x_px) * ease((u - 0.6) / 0.4);
    c.hand = true;
    c.hand_px = {x, e.y_px};
  }
  return c;
}

namespace {

// The I420 frame a sensor turned against the display rotation records: a
// player turning it by rot_cw_deg shows the rendered (upright) picture.
cv::Mat turned_for_sensor(const cv::Mat& i420, int width, int height, int rot_cw_deg) {
  const int code = rot_cw_deg == 90    ? cv::ROTATE_90_COUNTERCLOCKWISE
                   : rot_cw_deg == 180 ? cv::ROTATE_180
                                       : cv::ROTATE_90_CLOCKWISE;
  const int cw = width / 2, ch = height / 2;
  const cv::Mat y = i420.rowRange(0, height);
  const cv::Mat u(ch, cw, CV_8UC1, const_cast<uchar*>(i420.ptr(height)));
  const cv::Mat v(ch, cw, CV_8UC1,
                  const_cast<uchar*>(i420.ptr(height)) + static_cast<size_t>(cw) * ch);
  const bool quarter = rot_cw_deg != 180;
  const int out_w = quarter ? height : width, out_h = quarter ? width : height;
  cv::Mat out(out_h * 3 / 2, out_w, CV_8UC1);
  cv::Mat oy = out.rowRange(0, out_h);
  cv::Mat ou(quarter ? cw : ch, quarter ? ch : cw, CV_8UC1, out.ptr(out_h));
  cv::Mat ov(ou.rows, ou.cols, CV_8UC1, out.ptr(out_h) + static_cast<size_t>(cw) * ch);
  cv::rotate(y, oy, code);
  cv::rotate(u, ou, code);
  cv::rotate(v, ov, code);
  return out;
}

}  // namespace

RunTruth render_run(const CampaignSpec& spec, size_t run_index, const std::string& out_dir) {
  RunTruth truth = simulate_run(spec, run_index);
  const RunSpec& run = truth.spec;
  const PinholeCamera camera = campaign_camera(spec);
  SceneOptions scene;
  scene.distractor = run.distractor;
  scene.plain_wall = spec.look.plain_wall;
  scene.seed = spec.seed;  // one room for the whole campaign
  SensorOptions sensor;
  sensor.seed = run_seed(spec, run_index) ^ 0x5e;
  sensor.noise_y = spec.sensor_noise;
  sensor.noise_uv = 0.6 * spec.sensor_noise;
  sensor.flicker = spec.flicker;
  FrameRenderer renderer(paint_background(camera, scene), sensor);
  renderer.set_ball_colour(ball_bgr(spec.look.ball_colour), spec.look.two_tone_ball);
  const auto [num, den] = fps_rational(spec.fps);
  const int rot = spec.encoder.display_rotation_cw_deg;
  const bool quarter = rot == 90 || rot == 270;
  const int lead_frames = static_cast<int>(std::lround(spec.trim_lead_s * spec.fps));
  const int tail_frames = static_cast<int>(std::lround(spec.trim_tail_s * spec.fps));
  const bool trimmed = lead_frames > 0 || tail_frames > 0;
  const std::string video_path = (fs::path(out_dir) / truth.video).string();
  // A trimmed run is recorded whole first, then copied with its edit list.
  const std::string recorded_path =
      trimmed ? video_path + ".untrimmed." + spec.container : video_path;
  VideoWriter video(recorded_path, quarter ? camera.height_px : camera.width_px,
                    quarter ? camera.width_px : camera.height_px, num, den, spec.encoder);
  const auto write = [&](const cv::Mat& i420) {
    video.write(rot ? turned_for_sensor(i420, camera.width_px, camera.height_px, rot) : i420);
  };
  // Before and after the take the scene is as at its first and last frame.
  for (int k = 0; k < lead_frames; ++k)
    write(renderer.render(frame_content(spec, camera, truth, 0)));
  for (size_t k = 0; k < truth.frames.size(); ++k) {
    FrameTruth& f = truth.frames[k];
    const FrameContent c = frame_content(spec, camera, truth, k);
    write(renderer.render(c));
    f.occluded_fraction = renderer.occluded_fraction();
    f.occluded = f.occluded_fraction >= kOccludedFraction;
  }
  for (int k = 0; k < tail_frames; ++k)
    write(renderer.render(frame_content(spec, camera, truth, truth.frames.size() - 1)));
  video.finish();
  if (trimmed) {
    write_trimmed_mp4(recorded_path, video_path, lead_frames / spec.fps,
                      (lead_frames + static_cast<double>(truth.frames.size())) / spec.fps);
    fs::remove(recorded_path);
  }
  if (!truth.anemometer_log.empty()) {
    AnemometerLogSpec log;
    log.unit = run.anemometer_unit;
    log.clock = run.anemometer_clock;
    log.video_start_clock = truth.video_start_clock;
    write_anemometer_log((fs::path(out_dir) / truth.anemometer_log).string(), log,
                         truth.anemometer);
  }
  return truth;
}

campaign::Manifest campaign_manifest(const CampaignSpec& spec, const std::vector<RunTruth>& runs,
                                     const std::string& out_dir) {
  campaign::Manifest m;
  m.campaign = spec.name;
  m.apparatus = spec.apparatus;
  const PinholeCamera cam = campaign_camera(spec);
  if (spec.write_pivot_px) {
    const Eigen::Vector2d p = cam.project(Eigen::Vector3d::Zero());
    m.camera.pivot_px = std::array<double, 2>{p.x(), p.y()};
  }
  // The true intrinsics, as a lab would give them from a calibration: what
  // kinematics needs to undo the lens and perspective (a ball nearer the camera
  // is magnified about the principal point, not the pivot).
  m.camera.focal_px = cam.focal_px;
  m.camera.principal_px = std::array<double, 2>{cam.principal_px.x(), cam.principal_px.y()};
  if (!cam.distortion.is_zero()) {
    const LensDistortion& d = cam.distortion;
    m.camera.distortion = std::array<double, 5>{d.k1, d.k2, d.p1, d.p2, d.k3};
  }
  for (const RunTruth& t : runs) {
    campaign::Run r;
    r.id = t.spec.id;
    r.kind = t.spec.kind;
    if (t.spec.kind == campaign::RunKind::kWind) r.throttle_pct = t.spec.throttle_pct;
    r.video = (fs::path(out_dir) / t.video).string();
    if (!t.anemometer_log.empty())
      r.anemometer_log = (fs::path(out_dir) / t.anemometer_log).string();
    r.video_start_clock = t.video_start_clock;
    m.runs.push_back(r);
  }
  return m;
}

nlohmann::json truth_to_json(const CampaignSpec& spec, const std::vector<RunTruth>& runs) {
  using nlohmann::json;
  const PinholeCamera cam = campaign_camera(spec);
  const Eigen::Vector2d pivot = cam.project(Eigen::Vector3d::Zero());
  json camera = cam.to_json();
  camera["pivot_px"] = {pivot.x(), pivot.y()};
  json effects = json::object();
  for (const auto& [id, v] : spec.effects) effects[id] = v;
  // Through a lens cx/cy_px are what the detector sees; ideal_cx/cy_px are the
  // pinhole pixels an undistortion should recover.
  const bool distorted = !cam.distortion.is_zero();
  json jruns = json::array();
  for (const RunTruth& t : runs) {
    json fr = {{"frame", json::array()},
               {"t_s", json::array()},
               {"theta_rad", json::array()},
               {"phi_rad", json::array()},
               {"theta_xz_rad", json::array()},
               {"x_m", json::array()},
               {"y_m", json::array()},
               {"z_m", json::array()},
               {"cx_px", json::array()},
               {"cy_px", json::array()},
               {"radius_px", json::array()},
               {"occluded", json::array()},
               {"occluded_fraction", json::array()}};
    for (size_t k = 0; k < t.frames.size(); ++k) {
      const FrameTruth& f = t.frames[k];
      fr["frame"].push_back(k);
      fr["t_s"].push_back(f.t_s);
      fr["theta_rad"].push_back(f.theta_rad);
      fr["phi_rad"].push_back(f.phi_rad);
      fr["theta_xz_rad"].push_back(f.theta_xz_rad);
      fr["x_m"].push_back(f.p_m.x());
      fr["y_m"].push_back(f.p_m.y());
      fr["z_m"].push_back(f.p_m.z());
      fr["cx_px"].push_back(f.centre_px.x());
      fr["cy_px"].push_back(f.centre_px.y());
      fr["radius_px"].push_back(f.radius_px);
      if (distorted) {
        fr["ideal_cx_px"].push_back(f.ideal_centre_px.x());
        fr["ideal_cy_px"].push_back(f.ideal_centre_px.y());
      }
      fr["occluded"].push_back(f.occluded);
      fr["occluded_fraction"].push_back(f.occluded_fraction);
    }
    json occ = json::array();
    for (const auto& e : t.occlusions) occ.push_back({{"start_s", e.start_s}, {"end_s", e.end_s}});
    json anem = {{"unit", t.spec.anemometer_unit},
                 {"clock", t.spec.anemometer_clock},
                 {"noise", t.spec.anemometer_noise},
                 {"t_s", json::array()},
                 {"speed_m_s", json::array()}};
    for (const auto& r : t.anemometer) {
      anem["t_s"].push_back(r.t_s);
      anem["speed_m_s"].push_back(r.speed_m_s);
    }
    json run = {{"id", t.spec.id},
                {"kind", campaign::run_kind_name(t.spec.kind)},
                {"video", t.video},
                {"video_start_clock", t.video_start_clock},
                {"duration_s", t.duration_s},
                {"frame_count", t.frames.size()},
                {"nominal_fps", t.nominal_fps},
                {"true_fps", t.true_fps},
                {"exposure_s", t.exposure_s},
                {"occlusion", t.spec.occlusion},
                {"distractor", t.spec.distractor},
                {"occlusion_events", occ},
                {"slack_steps", t.slack.slack_steps},
                {"min_tension_n", t.slack.min_tension_n},
                {"frames", fr}};
    if (t.spec.kind == campaign::RunKind::kFreeSwing) {
      run["theta0_rad"] = t.spec.theta0_deg * std::numbers::pi / 180.0;
      run["release_s"] = t.release_s;
    } else {
      run["throttle_pct"] = t.spec.throttle_pct;
      run["anemometer_log"] = t.anemometer_log;
      run["anemometer"] = anem;
      run["wind_start_s"] = t.wind_start_s;
      run["wind_ramp_s"] = t.wind_ramp_s;
      run["wind_m_s"] = {t.wind_m_s.x(), t.wind_m_s.y()};
      run["wind_speed_m_s"] = t.wind_m_s.norm();
      // The wind's direction from x towards y (docs/physics.md), only on a yawed run.
      if (t.spec.wind_yaw_deg != 0) {
        run["wind_yaw_deg"] = t.spec.wind_yaw_deg;
        run["wind_dir_deg"] = std::atan2(t.wind_m_s.y(), t.wind_m_s.x()) * 180 / std::numbers::pi;
        run["wind_last10s_dir_deg"] =
            std::atan2(t.last_10s.mean_m_s.y(), t.last_10s.mean_m_s.x()) * 180 / std::numbers::pi;
      }
      run["wind_last10s_mean_m_s"] = {t.last_10s.mean_m_s.x(), t.last_10s.mean_m_s.y()};
      run["wind_last10s_std_m_s"] = {t.last_10s.std_m_s.x(), t.last_10s.std_m_s.y()};
      run["wind_speed_last10s_mean_m_s"] = t.last_10s.speed_mean_m_s;
      run["wind_speed_last10s_std_m_s"] = t.last_10s.speed_std_m_s;
      run["turbulence_rms_m_s"] = t.turbulence_rms_m_s;
      run["equilibrium_theta_rad"] = t.equilibrium_theta_rad;
    }
    jruns.push_back(std::move(run));
  }
  const model::ParamsD truep = true_params(spec);
  return {
      {"format", "windbob-synth truth"},
      {"format_version", 1},
      {"seed", spec.seed},
      {"spec", spec_to_json(spec)},
      {"params", model::params_to_json(truep)},
      {"nominal_params", model::params_to_json(nominal_params(spec))},
      {"drag_coefficient", spec.drag_coefficient},
      {"length_m", physics_for(spec).length_m},
      {"effects", effects},
      {"reference",
       {{"simulator",
         "reference::Simulator: Lagrange's equations in (x, y), Dormand-Prince 5(4), dense output"},
        {"tolerances",
         {{"absolute", reference::Tolerances{}.absolute},
          {"relative", reference::Tolerances{}.relative},
          {"max_step_s", reference::Tolerances{}.max_step_s}}},
        {"physics", physics_to_json(physics_for(spec))}}},
      {"camera", camera},
      {"image_convention", "pixel (0, 0) is the centre of the top-left pixel; x right, y down"},
      {"runs", jruns}};
}

GeneratedCampaign generate_campaign(const CampaignSpec& spec, const std::string& out_dir,
                                    const GenerateOptions& options) {
  validate(spec);
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(out_dir);
  const size_t n = spec.runs.size();
  std::vector<RunTruth> truths(n);
  int jobs = options.jobs;
  if (jobs <= 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<int>(jobs, static_cast<int>(n));
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&]() {
    for (;;) {
      const size_t i = next++;
      if (i >= n) return;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (failure) return;
      }
      try {
        const auto t0 = std::chrono::steady_clock::now();
        truths[i] = render_run(spec, i, out_dir);
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(mutex);
        if (options.on_run_done) options.on_run_done(truths[i], secs);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  GeneratedCampaign out;
  out.out_dir = out_dir;
  out.truth = (fs::path(out_dir) / "truth.json").string();
  out.manifest = (fs::path(out_dir) / "manifest.json").string();
  write_text_atomically(out.truth, truth_to_json(spec, truths).dump() + "\n");
  campaign::write_manifest(campaign_manifest(spec, truths, out_dir), out.manifest);
  for (const RunTruth& t : truths) {
    out.videos.push_back((fs::path(out_dir) / t.video).string());
    out.anemometer_logs.push_back(
        t.anemometer_log.empty() ? "" : (fs::path(out_dir) / t.anemometer_log).string());
  }
  out.runs = std::move(truths);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace windbob::synth
