// The generator against independent oracles: the ball's rendered mask against
// the truth's projected centre, the truth's θ (made by the reference simulator)
// against the pipeline's model simulated directly, the frame-rate effect against its exact period
// ratio, every hidden effect against the direction physics says, anemometer logs parsed back
// against the true wind, and a small campaign decoded back.

#include "datasets/generate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "datasets/reference_physics.h"
#include "datasets/scene.h"
#include "pipeline/config/manifest.h"
#include "pipeline/core/json_reader.h"

namespace windbob::synth {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

CampaignSpec small_spec(double duration_s) {
  CampaignSpec s;
  s.scale = 0.25;
  s.duration_s = duration_s;
  return s;
}

RunSpec wind_run(const std::string& id, double wind_m_s) {
  RunSpec r;
  r.id = id;
  r.throttle_pct = 50;
  r.wind_m_s = wind_m_s;
  return r;
}

RunSpec free_run() { return CampaignSpec::default_runs().front(); }

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("windbob_synth_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Upward zero crossings of θ_xz − level against a time axis, interpolated.
std::vector<double> crossings(const RunTruth& t, double level, bool frame_axis,
                              double after_s = 0) {
  std::vector<double> out;
  for (size_t k = 1; k < t.frames.size(); ++k) {
    if (t.frames[k - 1].t_s < after_s) continue;
    const double a = t.frames[k - 1].theta_xz_rad - level, b = t.frames[k].theta_xz_rad - level;
    if (a < 0 && b >= 0) {
      const double x0 = frame_axis ? k - 1.0 : t.frames[k - 1].t_s;
      const double x1 = frame_axis ? static_cast<double>(k) : t.frames[k].t_s;
      out.push_back(x0 + (x1 - x0) * (-a) / (b - a));
    }
  }
  return out;
}

double mean_period(const std::vector<double>& c) {
  return c.size() < 2 ? NAN : (c.back() - c.front()) / static_cast<double>(c.size() - 1);
}

// Largest |θ_xz| in [t0, t1].
double amplitude(const RunTruth& t, double t0, double t1) {
  double m = 0;
  for (const auto& f : t.frames)
    if (f.t_s >= t0 && f.t_s <= t1) m = std::max(m, std::abs(f.theta_xz_rad));
  return m;
}

double mean_theta(const RunTruth& t, double t0, double t1) {
  double s = 0;
  int n = 0;
  for (const auto& f : t.frames)
    if (f.t_s >= t0 && f.t_s <= t1) s += f.theta_xz_rad, ++n;
  return s / n;
}

TEST(SynthRender, BallMaskCentroidMatchesTruthCentre) {
  CampaignSpec spec = small_spec(6);  // the wind run's ball moves from 3 s on
  spec.runs = {free_run(), wind_run("t70", 6.7)};
  const PinholeCamera camera = campaign_camera(spec);
  for (size_t r = 0; r < spec.runs.size(); ++r) {
    const RunTruth truth = simulate_run(spec, r);
    FrameRenderer renderer(paint_background(camera, {}), {});
    double worst = 0;
    for (size_t k = 0; k < truth.frames.size(); ++k) {
      renderer.render(frame_content(spec, camera, truth, k));
      const Eigen::Vector2d c = alpha_centroid_px(renderer.ball());
      const double err = (c - truth.frames[k].centre_px).norm();
      worst = std::max(worst, err);
      // The mask's area is the disc's: π r² (motion blur keeps the integral).
      double area = 0;
      for (int y = 0; y < renderer.ball().alpha.rows; ++y)
        for (int x = 0; x < renderer.ball().alpha.cols; ++x) area += renderer.ball().alpha(y, x);
      ASSERT_NEAR(area, std::numbers::pi * std::pow(truth.frames[k].radius_px, 2), 0.03 * area)
          << spec.runs[r].id << " frame " << k;
    }
    EXPECT_LE(worst, 0.2) << spec.runs[r].id;
  }
}

TEST(SynthRender, DecodedVideoShowsThePinkBallAtTheTruth) {
  const fs::path dir = temp_dir("decode");
  CampaignSpec spec = small_spec(4);
  spec.scale = 0.5;
  spec.runs = {wind_run("t40", 3.3)};
  const auto out = generate_campaign(spec, dir.string());
  cv::VideoCapture cap(out.videos[0]);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 960);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 540);
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 30.0, 1e-6);
  const RunTruth& truth = out.runs[0];
  cv::Mat bgr, hsv, mask;
  double worst = 0;
  int frames = 0;
  for (size_t k = 0; cap.read(bgr); ++k, ++frames) {
    if (k % 10) continue;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    // Pink: hue around 165 (of 180), saturated; the glare spot is filled by
    // taking the blob's moments over a filled contour.
    cv::inRange(hsv, cv::Scalar(155, 90, 60), cv::Scalar(178, 255, 255), mask);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    ASSERT_FALSE(contours.empty()) << "frame " << k;
    const auto biggest = std::max_element(contours.begin(), contours.end(), [](auto& a, auto& b) {
      return cv::contourArea(a) < cv::contourArea(b);
    });
    cv::Mat1b filled = cv::Mat1b::zeros(mask.size());
    cv::drawContours(filled, contours, static_cast<int>(biggest - contours.begin()), 255,
                     cv::FILLED);
    const cv::Moments m = cv::moments(filled, true);
    const Eigen::Vector2d c(m.m10 / m.m00, m.m01 / m.m00);
    worst = std::max(worst, (c - truth.frames[k].centre_px).norm());
  }
  EXPECT_EQ(frames, static_cast<int>(truth.frames.size()));
  // A plain threshold on a noisy, compressed frame: a fraction of a pixel.
  EXPECT_LE(worst, 0.5);
  fs::remove_all(dir);
}

// Truth comes from the reference simulator; the pipeline's model, a separate
// implementation, must reproduce it where both describe the same physics.
TEST(SynthTruth, ThetaAgreesWithThePipelineModelSimulatedDirectly) {
  CampaignSpec spec = small_spec(12);
  spec.runs = {free_run(), wind_run("t50", 4.35)};
  for (size_t r = 0; r < 2; ++r) {
    const RunTruth truth = simulate_run(spec, r);
    const model::ParamsD P = true_params(spec);
    EXPECT_DOUBLE_EQ(P.length_m, 0.60);
    EXPECT_DOUBLE_EQ(P.drag_coefficient, 0.50);
    const bool free = r == 0;
    const auto initial = model::state_from_spherical(P.length_m, free ? 84 * kDeg : 0, 0, 0, 0);
    const double t0 = free ? spec.release_s : -truth.exposure_s / 2;
    model::Simulator sim(P, run_wind(spec, r).function(), initial, t0, 0.5e-3);
    double worst = 0;
    for (const FrameTruth& f : truth.frames) {
      if (f.t_s < t0) {
        EXPECT_NEAR(f.theta_rad, 84 * kDeg, 1e-12);
        continue;
      }
      sim.advance_to(f.t_s);
      const auto s = sim.sample();
      worst = std::max(worst, std::abs(s.theta_rad - f.theta_rad));
      ASSERT_NEAR((s.p_m - f.p_m).norm(), 0, 1e-6);
    }
    EXPECT_LT(worst, 1e-6) << spec.runs[r].id;
    EXPECT_NEAR(truth.frames[1].t_s - truth.frames[0].t_s, 1 / 30.0, 1e-12);
  }
}

TEST(SynthTruth, CameraProjectsThePivotAndScalesWithDepth) {
  const CampaignSpec spec;  // full size
  const PinholeCamera cam = campaign_camera(spec);
  const Eigen::Vector2d pivot = cam.project(Eigen::Vector3d::Zero());
  EXPECT_NEAR(pivot.x(), 960, 1e-9);
  EXPECT_NEAR(pivot.y(), 92, 1e-9);
  EXPECT_NEAR(cam.pixels_per_m_at_swing_plane(), 1664 / 1.28, 1e-9);
  // Rest position: L below the pivot, L·ppm pixels lower in the image.
  const Eigen::Vector2d rest = cam.project(Eigen::Vector3d(0, 0, -0.6));
  EXPECT_NEAR(rest.y() - pivot.y(), 0.6 * 1300, 1e-6);
  // Nearer the camera the ball looks bigger, in proportion to 1/distance.
  const double r0 = cam.sphere_radius_px({0, 0, -0.6}, 0.02);
  const double r1 = cam.sphere_radius_px({0, -0.1, -0.6}, 0.02);
  const double dist = std::hypot(1.28, cam.centre_m.z() + 0.6);
  EXPECT_NEAR(r0, 1664 * 0.02 / std::sqrt(dist * dist - 0.02 * 0.02), 1e-9);
  EXPECT_NEAR(r1 / r0,
              std::hypot(1.28, cam.centre_m.z() + 0.6) / std::hypot(1.18, cam.centre_m.z() + 0.6),
              1e-3);
}

TEST(SynthTruth, ObliqueCameraOrbitsThePivotAsItsRotationSays) {
  CampaignSpec spec;  // full size
  spec.camera_pan_deg = 10;
  spec.camera_tilt_deg = -7;
  const PinholeCamera square =
      make_campaign_camera(spec.width_px(), spec.height_px(), 0, spec.framing);
  const PinholeCamera cam = campaign_camera(spec);
  // The pivot keeps its pixel; every other point is seen as the square camera
  // sees it turned by R_x(tilt) R_z(pan), written out here by hand.
  EXPECT_NEAR(
      (cam.project(Eigen::Vector3d::Zero()) - square.project(Eigen::Vector3d::Zero())).norm(), 0,
      1e-9);
  const double p = 10 * kDeg, t = -7 * kDeg;
  for (const Eigen::Vector3d& q :
       {Eigen::Vector3d(0.3, 0.05, -0.5), Eigen::Vector3d(-0.4, 0, -0.2)}) {
    const Eigen::Vector3d panned(std::cos(p) * q.x() - std::sin(p) * q.y(),
                                 std::sin(p) * q.x() + std::cos(p) * q.y(), q.z());
    const Eigen::Vector3d turned(panned.x(), std::cos(t) * panned.y() - std::sin(t) * panned.z(),
                                 std::sin(t) * panned.y() + std::cos(t) * panned.z());
    EXPECT_NEAR((cam.project(q) - square.project(turned)).norm(), 0, 1e-9);
  }
  // Panned towards +y, the downwind side is farther away: a point at +x looks
  // nearer the pivot than its mirror at −x.
  spec.camera_tilt_deg = 0;
  const PinholeCamera panned = campaign_camera(spec);
  const Eigen::Vector2d pv = panned.project(Eigen::Vector3d::Zero());
  EXPECT_LT((panned.project({0.5, 0, -0.3}) - pv).norm(),
            (panned.project({-0.5, 0, -0.3}) - pv).norm());
  // The truth names the orbit, and a square camera's truth does not.
  EXPECT_EQ(cam.to_json().at("pan_deg"), 10);
  EXPECT_FALSE(square.to_json().contains("pan_deg"));
}

TEST(SynthTruth, YawedWindSettlesTheBallDownwindInItsOwnDirection) {
  CampaignSpec spec = small_spec(12);
  spec.effects = {};  // steady wind: the rest is exact
  spec.runs = {wind_run("t50", 4.5)};
  spec.runs[0].wind_yaw_deg = 30;
  const RunTruth t = simulate_run(spec, 0);
  EXPECT_NEAR(t.wind_m_s.norm(), 4.5, 1e-12);
  EXPECT_NEAR(std::atan2(t.wind_m_s.y(), t.wind_m_s.x()), 30 * kDeg, 1e-12);
  // Settled, drag along the wind balances gravity: the ball hangs in the
  // vertical plane of the wind (φ = yaw) at the equilibrium angle of |w|.
  const FrameTruth& last = t.frames.back();
  EXPECT_NEAR(last.phi_rad, 30 * kDeg, 1e-3);
  EXPECT_NEAR(last.theta_rad, t.equilibrium_theta_rad, 2e-3);
  // The in-plane angle a planar estimator sees is smaller: tan θ_xz = tan θ cos φ.
  EXPECT_NEAR(std::tan(last.theta_xz_rad), std::tan(last.theta_rad) * std::cos(30 * kDeg), 2e-3);
  const nlohmann::json j = truth_to_json(spec, {t});
  EXPECT_NEAR(j["runs"][0]["wind_dir_deg"].get<double>(), 30, 1e-9);
  // Unyawed, the truth keeps its earlier keys only.
  spec.runs[0].wind_yaw_deg = 0;
  EXPECT_FALSE(truth_to_json(spec, {simulate_run(spec, 0)})["runs"][0].contains("wind_dir_deg"));
}

TEST(SynthEffects, FrameRateErrorShiftsTheApparentPeriodByItsRatio) {
  CampaignSpec spec = small_spec(20);
  spec.runs = {free_run()};
  const RunTruth base = simulate_run(spec, 0);
  spec.effects["frame_rate"] = -0.04;
  const RunTruth slow = simulate_run(spec, 0);
  EXPECT_NEAR(slow.true_fps, 28.8, 1e-12);
  EXPECT_EQ(slow.nominal_fps, 30);
  // Apparent period: frames per swing over the container's 30 fps; the camera
  // really runs at 28.8 fps, so a swing spans 4 % fewer frames.
  const double apparent_base = mean_period(crossings(base, 0, true, 1)) / 30;
  const double apparent_slow = mean_period(crossings(slow, 0, true, 1)) / 30;
  EXPECT_NEAR(apparent_slow / apparent_base, 0.96, 2e-3);  // fewer frames per swing
  // In true time the swing is the same.
  EXPECT_NEAR(mean_period(crossings(slow, 0, false, 1)) / mean_period(crossings(base, 0, false, 1)),
              1, 2e-3);
}

TEST(SynthEffects, EachPhysicsEffectChangesTheTruthAsPhysicsSays) {
  CampaignSpec spec = small_spec(30);
  spec.effects = {};  // steady wind: effects stand out cleanly
  spec.runs = {free_run(), wind_run("t70", 6.7)};
  auto with = [&](const std::string& id, double value, size_t run) {
    CampaignSpec s = spec;
    s.effects[id] = value;
    return simulate_run(s, run);
  };
  const RunTruth free0 = simulate_run(spec, 0), wind0 = simulate_run(spec, 1);
  const double T0 = mean_period(crossings(free0, 0, false, 1));
  const double A0 = amplitude(free0, 20, 30);
  const double mean0 = mean_theta(wind0, 20, 30);

  // Inertia: added mass (and buoyancy) lengthen the period.
  EXPECT_GT(mean_period(crossings(with("added_mass", 0.5, 0), 0, false, 1)), T0 * 1.003);
  // A torsional spring at the pivot stiffens the swing: shorter period.
  EXPECT_LT(mean_period(crossings(with("pivot_stiffness", 3e-4, 0), 0, false, 1)), T0 * 0.995);
  // A longer true string: longer period, by about sqrt(L'/L).
  EXPECT_NEAR(mean_period(crossings(with("length_offset", 0.012, 0), 0, false, 1)) / T0,
              std::sqrt(0.612 / 0.600), 2e-3);
  // Extra damping, viscous or dry: smaller amplitude later on.
  EXPECT_LT(amplitude(with("linear_damping", 5e-5, 0), 20, 30), A0 * 0.97);
  EXPECT_LT(amplitude(with("coulomb_friction", 3e-5, 0), 20, 30), A0 * 0.97);
  // Drag rising with Re (β > 0, Re above the reference at 6.7 m/s) and wind
  // growing with height both push the ball further out.
  EXPECT_GT(mean_theta(with("reynolds_cd", 0.1, 1), 20, 30), mean0 + 0.2 * kDeg);
  EXPECT_GT(mean_theta(with("wind_shear", 0.5, 1), 20, 30), mean0 + 0.2 * kDeg);
  // Wake asymmetry leaves the equilibrium alone (no motion, no asymmetry) but
  // weakens the push while the ball swings downwind: a smaller first overshoot.
  const RunTruth wake = with("wake_asymmetry", 0.2, 1);
  EXPECT_NEAR(mean_theta(wake, 25, 30), mean_theta(wind0, 25, 30), 0.05 * kDeg);
  EXPECT_LT(amplitude(wake, 3, 6), amplitude(wind0, 3, 6) - 0.1 * kDeg);
  // Out-of-plane wind: the ball leaves the swing plane away from the camera
  // (+y) and looks smaller.
  const RunTruth oop = with("out_of_plane", 10, 1);
  EXPECT_GT(oop.frames.back().p_m.y(), 0.03);
  EXPECT_NEAR(oop.frames.back().phi_rad, 10 * kDeg, 0.5 * kDeg);
  EXPECT_LT(oop.frames.back().radius_px, wind0.frames.back().radius_px);
  // Camera roll: θ unchanged, the image of the hanging ball leans by the roll.
  const RunTruth roll = with("angle_offset", 2.0, 1);
  EXPECT_NEAR(roll.frames[10].theta_rad, 0, 1e-12);
  const PinholeCamera rolled = make_campaign_camera(480, 270, 2.0);
  const Eigen::Vector2d d = roll.frames[10].centre_px - rolled.project(Eigen::Vector3d::Zero());
  EXPECT_NEAR(std::atan2(-d.x(), d.y()), 2.0 * kDeg, 1e-6);
  // Turbulence: the ball never settles; the gust RMS is as asked.
  const RunTruth gusty = with("turbulence", 0.05, 1);
  auto theta_std = [](const RunTruth& t, double t0) {
    double s = 0, s2 = 0;
    int n = 0;
    for (const auto& f : t.frames)
      if (f.t_s >= t0) s += f.theta_xz_rad, s2 += f.theta_xz_rad * f.theta_xz_rad, ++n;
    return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
  };
  EXPECT_LT(theta_std(wind0, 20), 0.02 * kDeg);
  EXPECT_GT(theta_std(gusty, 20), 0.3 * kDeg);
  EXPECT_NEAR(gusty.turbulence_rms_m_s, 0.05 * 6.7, 0.4 * 0.05 * 6.7);
  EXPECT_EQ(wind0.turbulence_rms_m_s, 0);

  // Shapes the pipeline has no candidate for. The sphere drag curve, scaled to
  // the true C_d at 5 m/s, is steeper above it: the ball settles where
  // tan θ = ½ ρ C_d(Re at 6.7 m/s) A W² / (m g).
  const auto curve = [](double re) {
    return 24 / re * (1 + 0.15 * std::pow(re, 0.687)) + 0.42 / (1 + 42500 * std::pow(re, -1.16));
  };
  const campaign::Apparatus& a = spec.apparatus;
  const auto re = [&](double w) {
    return a.air_density_kg_m3 * w * a.ball_diameter_m / a.air_viscosity_pa_s;
  };
  const double area = std::numbers::pi * a.ball_diameter_m * a.ball_diameter_m / 4;
  const double cd_67 = spec.drag_coefficient * curve(re(6.7)) / curve(re(5.0));
  const double theta_curve = std::atan(0.5 * a.air_density_kg_m3 * cd_67 * area * 6.7 * 6.7 /
                                       (a.ball_mass_kg * a.gravity_m_s2));
  const RunTruth drag_curve = with("drag_curve", 1, 1);
  EXPECT_NEAR(drag_curve.equilibrium_theta_rad, theta_curve, 1e-9);
  EXPECT_NEAR(mean_theta(drag_curve, 25, 30), theta_curve, 0.01 * kDeg);
  EXPECT_GT(theta_curve, mean0 + 0.2 * kDeg);
  // A Gaussian jet: the ball rises out of the core and feels less wind.
  const RunTruth jet = with("jet_profile", 0.15, 1);
  EXPECT_LT(mean_theta(jet, 25, 30), mean0 - 1.0 * kDeg);
  EXPECT_NEAR(mean_theta(jet, 25, 30), jet.equilibrium_theta_rad, 0.01 * kDeg);
  // Drag on the string adds to the ball's: further out.
  const RunTruth string = with("string_drag", 0.5e-3, 1);
  EXPECT_GT(mean_theta(string, 25, 30), mean0 + 1.0 * kDeg);
  EXPECT_NEAR(mean_theta(string, 25, 30), string.equilibrium_theta_rad, 0.01 * kDeg);
}

TEST(SynthEffects, PhysicsForMapsEachEffectToTheReferenceTerm) {
  CampaignSpec spec;
  spec.effects = {{"added_mass", 0.5},       {"reynolds_cd", 0.1},    {"jet_profile", 0.2},
                  {"string_drag", 1e-3},     {"wake_asymmetry", 0.1}, {"length_offset", 0.01},
                  {"coulomb_friction", 3e-5}};
  const reference::Physics P = physics_for(spec);
  EXPECT_DOUBLE_EQ(P.length_m, 0.58 + 0.02 + 0.01);
  EXPECT_DOUBLE_EQ(P.drag_coefficient, 0.50);
  EXPECT_DOUBLE_EQ(P.added_mass_coeff, 0.5);
  EXPECT_TRUE(P.buoyancy);
  EXPECT_EQ(P.drag_law.kind, reference::DragLaw::Kind::kPowerLaw);
  // Re of the default ball at 5 m/s: the meaning of β is the model's 1.35e4's.
  EXPECT_NEAR(P.drag_law.reference_re, 1.35e4, 0.003 * 1.35e4);
  EXPECT_EQ(P.wind_profile.kind, reference::WindProfile::Kind::kGaussian);
  EXPECT_DOUBLE_EQ(P.wind_profile.half_width_m, 0.2);
  EXPECT_DOUBLE_EQ(P.string_diameter_m, 1e-3);
  EXPECT_DOUBLE_EQ(P.wake_deficit, 0.1);
  EXPECT_DOUBLE_EQ(P.pivot_friction_torque_n_m, 3e-5);
  EXPECT_EQ(P.linear_damping_kg_s, 0);
  spec.effects["wind_shear"] = 0.5;
  EXPECT_THROW(physics_for(spec), std::invalid_argument);
  spec.effects = {{"drag_curve", 1}, {"reynolds_cd", 0.1}};
  EXPECT_THROW(physics_for(spec), std::invalid_argument);
}

// A simple, separate reader of the log format the README documents.
struct ParsedLog {
  std::string time_column, speed_column;
  std::vector<double> t_s, value;
};
ParsedLog parse_log(const std::string& path, double clock_start_s) {
  std::ifstream in(path);
  ParsedLog log;
  std::string line;
  std::getline(in, line);
  log.time_column = line.substr(0, line.find(','));
  log.speed_column = line.substr(line.find(',') + 1);
  while (std::getline(in, line)) {
    const std::string t = line.substr(0, line.find(','));
    log.value.push_back(std::stod(line.substr(line.find(',') + 1)));
    log.t_s.push_back(log.time_column == "clock" ? iso_clock_to_s(t) - clock_start_s
                                                 : std::stod(t));
  }
  return log;
}

TEST(SynthAnemometer, LogsParseBackToTheTrueMeanWithinTheNoise) {
  CampaignSpec spec = small_spec(40);
  struct Unit {
    const char* name;
    const char* column;
    double per_m_s;
  };
  const Unit units[] = {{"m/s", "speed_m_s", 1},
                        {"km/h", "speed_km_h", 3.6},
                        {"mph", "speed_mph", 2.2369363},
                        {"ft/min", "speed_ft_min", 196.850394},
                        {"knots", "speed_knots", 1.9438445}};
  const fs::path dir = temp_dir("anemometer");
  int i = 0;
  for (const Unit& u : units) {
    for (bool clock : {false, true}) {
      RunSpec run = wind_run("w", 2.0 + i);
      run.anemometer_unit = u.name;
      run.anemometer_clock = clock;
      spec.runs = {run};
      spec.seed = 10 + i++;
      const RunTruth t = simulate_run(spec, 0);
      const std::string path = (dir / "log.csv").string();
      write_anemometer_log(path, {u.name, clock, t.video_start_clock}, t.anemometer);
      const ParsedLog log = parse_log(path, iso_clock_to_s(t.video_start_clock));
      EXPECT_EQ(log.time_column, clock ? "clock" : "time_s");
      EXPECT_EQ(log.speed_column, u.column);
      ASSERT_GE(log.t_s.size(), 38u);
      // One reading per second, within the video.
      for (size_t k = 1; k < log.t_s.size(); ++k)
        EXPECT_NEAR(log.t_s[k] - log.t_s[k - 1], 1, 0.011);
      EXPECT_GT(log.t_s.front(), 0);
      EXPECT_LE(log.t_s.back(), t.frames.back().t_s + 0.011);
      // Mean of the readings inside the last 10 s against the true mean speed.
      double sum = 0;
      int n = 0;
      for (size_t k = 0; k < log.t_s.size(); ++k)
        if (log.t_s[k] >= t.frames.back().t_s - 10 + 1) sum += log.value[k] / u.per_m_s, ++n;
      const double W = t.last_10s.speed_mean_m_s;
      const double noise = std::hypot(0.02 * W, t.last_10s.speed_std_m_s) / std::sqrt(n);
      EXPECT_NEAR(sum / n, W, 4 * noise + 0.6 / u.per_m_s) << u.name << (clock ? " clock" : "");
      // Still air before the blower: zero readings.
      EXPECT_NEAR(log.value.front(), 0, 1e-9);
    }
  }
  fs::remove_all(dir);
}

TEST(SynthCampaign, SmallCampaignHasAReadableManifestTruthAndVideos) {
  const fs::path dir = temp_dir("campaign");
  CampaignSpec spec = small_spec(3);
  spec.runs = {free_run(), wind_run("t40", 3.3)};
  spec.runs[1].occlusion = true;
  spec.runs[1].distractor = true;
  spec.effects["added_mass"] = 0.5;
  GenerateOptions options;
  options.jobs = 2;
  const auto out = generate_campaign(spec, dir.string(), options);
  const campaign::Manifest m = campaign::read_manifest(out.manifest);
  ASSERT_EQ(m.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(m.apparatus.string_length_m, 0.58);
  EXPECT_EQ(m.runs[1].kind, campaign::RunKind::kWind);
  EXPECT_DOUBLE_EQ(*m.runs[1].throttle_pct, 50);
  EXPECT_TRUE(fs::exists(m.runs[1].anemometer_log));
  EXPECT_TRUE(m.runs[0].anemometer_log.empty());
  ASSERT_TRUE(m.camera.pivot_px.has_value());
  const nlohmann::json truth = JsonReader::parse_file(out.truth);
  EXPECT_EQ(truth["seed"], 1);
  EXPECT_DOUBLE_EQ(truth["params"]["drag_coefficient"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(truth["params"]["terms"]["added_mass_coeff"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(truth["effects"]["added_mass"].get<double>(), 0.5);
  // What the truth's motion was made with.
  const auto& physics = truth["reference"]["physics"];
  EXPECT_DOUBLE_EQ(physics["added_mass_coeff"].get<double>(), 0.5);
  EXPECT_TRUE(physics["buoyancy"].get<bool>());
  EXPECT_TRUE(physics["froude_krylov"].get<bool>());
  EXPECT_EQ(physics["drag_law"]["kind"], "constant");
  EXPECT_EQ(physics["wind_profile"]["kind"], "uniform");
  EXPECT_DOUBLE_EQ(physics["length_m"].get<double>(), 0.60);
  EXPECT_DOUBLE_EQ(truth["camera"]["pivot_px"][0].get<double>(), (*m.camera.pivot_px)[0]);
  const auto& frames = truth["runs"][1]["frames"];
  EXPECT_EQ(frames["t_s"].size(), 90u);
  EXPECT_EQ(frames["cx_px"].size(), 90u);
  // Occlusion events lie in the middle of the run; with 3 s the hand is in the
  // frame over ~1.6 s of each and covers the ball in some frames.
  int occluded = 0;
  for (const auto& o : frames["occluded"]) occluded += o.get<bool>();
  EXPECT_GT(occluded, 0);
  EXPECT_LT(occluded, 45);
  for (const std::string& v : out.videos) {
    cv::VideoCapture cap(v);
    ASSERT_TRUE(cap.isOpened()) << v;
    EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 480);
    int n = 0;
    for (cv::Mat f; cap.read(f);) ++n;
    EXPECT_EQ(n, 90);
  }
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SynthCampaign, SameSeedSameCampaignOtherSeedOtherGusts) {
  CampaignSpec spec = small_spec(6);
  spec.runs = {wind_run("t40", 3.3)};
  const fs::path a = temp_dir("seed_a"), b = temp_dir("seed_b"), c = temp_dir("seed_c");
  const auto ga = generate_campaign(spec, a.string());
  const auto gb = generate_campaign(spec, b.string());
  spec.seed = 2;
  const auto gc = generate_campaign(spec, c.string());
  EXPECT_EQ(file_bytes(ga.truth), file_bytes(gb.truth));
  EXPECT_EQ(file_bytes(ga.videos[0]), file_bytes(gb.videos[0]));
  EXPECT_EQ(file_bytes(ga.anemometer_logs[0]), file_bytes(gb.anemometer_logs[0]));
  EXPECT_NE(file_bytes(ga.truth), file_bytes(gc.truth));
  EXPECT_NE(ga.runs[0].frames.back().theta_rad, gc.runs[0].frames.back().theta_rad);
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(SynthSpec, ReadsAFileAndNamesTheBadKey) {
  const nlohmann::json good = nlohmann::json::parse(
      R"({"seed": 7, "scale": 0.5, "effects": {"linear_damping": 1e-4},
          "runs": [{"id": "f", "kind": "free_swing", "theta0_deg": 60},
                   {"id": "w", "wind_m_s": 3, "anemometer_unit": "knots"}]})");
  const CampaignSpec s = spec_from_json(JsonReader(good, "spec.json"));
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.width_px(), 960);
  EXPECT_EQ(s.effects.size(), 1u);
  EXPECT_DOUBLE_EQ(s.runs[0].theta0_deg, 60);
  EXPECT_EQ(s.runs[1].anemometer_unit, "knots");
  EXPECT_EQ(true_params(s).terms.of<model::LinearDamping>(), 1e-4);
  nlohmann::json bad = good;
  bad["effects"]["added_mas"] = 0.5;
  try {
    spec_from_json(JsonReader(bad, "spec.json"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "spec.json");
    EXPECT_EQ(e.where(), "/effects/added_mas");
  }
  bad = good;
  bad["runs"][1]["anemometer_unit"] = "furlongs";
  EXPECT_THROW(spec_from_json(JsonReader(bad, "spec.json")), InputError);
}

}  // namespace
}  // namespace windbob::synth
