#include "pipeline/vision/track_stage.h"

#include <chrono>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/store/detections.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/video/decode_stage.h"
#include "pipeline/video/timeline.h"
#include "pipeline/vision/blobs.h"
#include "pipeline/vision/calibration.h"
#include "pipeline/vision/motion_search.h"
#include "pipeline/vision/run_sample.h"
#include "pipeline/vision/tracker.h"

namespace windbob::vision {

namespace {

video::YuvFrame clone(const video::YuvFrame& f) {
  video::YuvFrame c = f;
  c.y = f.y.clone();
  c.u = f.u.clone();
  c.v = f.v.clone();
  return c;
}

nlohmann::json range_json(const HsvRange& r) {
  return {{"low", {r.low[0], r.low[1], r.low[2]}}, {"high", {r.high[0], r.high[1], r.high[2]}}};
}

// The manifest as the store keeps it (pipeline/campaign writes every key it
// read); nullopt when the store has none or it does not parse. (Read leniently,
// key by key: a store may hold a partial one.)
std::optional<nlohmann::json> stored_manifest(const store::Database& db) {
  const auto campaign = store::get_campaign(db);
  if (!campaign) return std::nullopt;
  auto j = nlohmann::json::parse(campaign->manifest_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

// Whether the ball stays put over the first frames: the centroid of the
// range's mask around where it starts moves less than still_max_motion_px.
bool first_frames_still(const std::vector<video::YuvFrame>& first, const HsvRange& range,
                        cv::Point2d start_px, double radius_px, const TrackerParams& p) {
  if (first.size() < 2 || radius_px <= 0) return false;
  const double half = 2 * radius_px + 4;
  const cv::Rect roi =
      cv::Rect(static_cast<int>(start_px.x - half), static_cast<int>(start_px.y - half),
               static_cast<int>(2 * half) + 1, static_cast<int>(2 * half) + 1) &
      cv::Rect(0, 0, first.front().width(), first.front().height());
  if (roi.empty()) return false;
  std::optional<cv::Point2d> c0;
  cv::Mat bgr, hsv, mask;
  for (const auto& f : first) {
    yuv_roi_to_bgr(f, roi, bgr, p.siting);
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    hsv_mask(hsv, range, mask);
    const cv::Moments m = cv::moments(mask, true);
    if (m.m00 < 0.3 * CV_PI * radius_px * radius_px) return false;  // left the region: moving
    const cv::Point2d c(m.m10 / m.m00, m.m01 / m.m00);
    if (!c0) c0 = c;
    if (std::hypot(c.x - c0->x, c.y - c0->y) > p.still_max_motion_px) return false;
  }
  return true;
}

// sqrt(area / π) of the chroma mask's blob nearest to centre_px, in a box of
// a few radii around it.
std::optional<double> mask_radius_px(const video::YuvFrame& frame, cv::Point2d centre_px,
                                     double radius_px, const ChromaModel& chroma,
                                     ChromaSiting siting) {
  const double half = 2 * radius_px + 6;
  const cv::Rect roi =
      cv::Rect(static_cast<int>(centre_px.x - half), static_cast<int>(centre_px.y - half),
               static_cast<int>(2 * half) + 1, static_cast<int>(2 * half) + 1) &
      cv::Rect(0, 0, frame.width(), frame.height());
  cv::Mat alpha, mask;
  chroma_alpha(frame, roi, chroma, alpha, mask, siting);
  std::optional<double> r;
  double nearest = 1e9;
  for (const Blob& b : find_blobs(mask, 0.25 * CV_PI * radius_px * radius_px,
                                  {static_cast<double>(roi.x), static_cast<double>(roi.y)}, 1)) {
    const double d = std::hypot(b.centre_px.x - centre_px.x, b.centre_px.y - centre_px.y);
    if (d < nearest && !b.touches_edge) {
      nearest = d;
      r = std::sqrt(b.mask_area_px / CV_PI);
    }
  }
  return r;
}

}  // namespace

std::optional<cv::Point2d> manifest_pivot_px(const store::Database& db) {
  const auto j = stored_manifest(db);
  if (!j || !j->contains("camera") || !(*j)["camera"].contains("pivot_px")) return std::nullopt;
  const auto& p = (*j)["camera"]["pivot_px"];
  if (!p.is_array() || p.size() != 2) return std::nullopt;
  return cv::Point2d(p[0].get<double>(), p[1].get<double>());
}

std::optional<double> manifest_length_in_ball_radii(const store::Database& db) {
  const auto j = stored_manifest(db);
  if (!j || !j->contains("apparatus")) return std::nullopt;
  const auto& a = (*j)["apparatus"];
  if (!a.contains("string_length_m") || !a["string_length_m"].is_number()) return std::nullopt;
  if (!a.contains("ball_diameter_m") || !a["ball_diameter_m"].is_number()) return std::nullopt;
  campaign::Apparatus app;
  app.string_length_m = a["string_length_m"].get<double>();
  app.ball_diameter_m = a["ball_diameter_m"].get<double>();
  if (!(app.ball_diameter_m > 0)) return std::nullopt;
  return app.length_m() / (0.5 * app.ball_diameter_m);
}

std::optional<HsvRange> manifest_hsv_range(const store::Database& db) {
  const auto j = stored_manifest(db);
  if (!j || !j->contains("tracking")) return std::nullopt;
  const auto& t = (*j)["tracking"];
  if (!t.contains("hsv_low") || !t.contains("hsv_high")) return std::nullopt;
  HsvRange r;
  for (int i = 0; i < 3; ++i) {
    r.low[i] = t["hsv_low"].at(i).get<double>();
    r.high[i] = t["hsv_high"].at(i).get<double>();
  }
  return r;
}

TrackResult track_video(const std::string& video_path,
                        const std::vector<store::FrameTime>& timeline,
                        const std::optional<HsvRange>& given, const TrackOptions& opt) {
  const auto n = static_cast<std::int64_t>(timeline.size());
  std::vector<store::Detection> dets(timeline.size());
  std::vector<bool> decoded(timeline.size(), false);  // the decoder returned the frame
  for (std::int64_t i = 0; i < n; ++i) {
    dets[i].frame = i;
    dets[i].t_s = timeline[i].t_s;
  }
  auto source = video::open_frame_source(video_path, opt.source);

  // The first frames are kept for colour calibration, then tracked like the rest.
  std::vector<video::YuvFrame> first;
  video::YuvFrame f;
  while (static_cast<int>(first.size()) < std::max(1, opt.params.calibration_frames) &&
         source->next(f))
    first.push_back(clone(f));
  if (first.empty()) throw InputError(video_path, "", "no frame could be decoded");

  store::TrackingSettings settings;
  settings.decoder = source->name();
  TrackerParams params = opt.params;
  HsvRange range;
  ChromaModel chroma;
  std::optional<BallTracker> tracker;
  // Frames spread over the run, decoded only when needed: no pink ball in the
  // first frames, or first frames that are not still.
  std::vector<video::YuvFrame> samples;
  const auto run_samples = [&]() -> const std::vector<video::YuvFrame>& {
    if (samples.empty())
      samples = sample_run_frames(video_path, n, params.run_sample_frames, opt.source);
    return samples;
  };
  std::optional<SwingingObject> swinging;
  std::string colour_method = given ? "manifest" : "pink";  // how the range was found
  std::optional<cv::Point2d> seed_px;
  if (given) {
    range = *given;
    settings.colour_source = "manifest";
    const auto acq = acquire_ball(first.front(), range, params);
    chroma =
        acq ? fit_chroma_model(first, acq->ball.centre_px, acq->ball.r_area_px(), params.siting)
            : chroma_model_from_hsv(range);
    chroma.alpha_threshold = params.alpha_threshold;
    tracker.emplace(range, chroma, params);
    if (acq) {
      tracker->seed(first.front().index, acq->ball.centre_px, acq->ball.r_area_px(),
                    acq->others_px);
      seed_px = acq->ball.centre_px;
    }
  } else if (const auto cal = calibrate_colour(first, params)) {
    // The fast path: a round pink ball in the first frames.
    range = cal->range;
    settings.colour_source = "auto";
    chroma = fit_chroma_model(first, cal->centre_px, cal->radius_px, params.siting);
    chroma.alpha_threshold = params.alpha_threshold;
    tracker.emplace(range, chroma, params);
    tracker->seed(first.front().index, cal->centre_px, cal->radius_px, cal->distractors_px);
    seed_px = cal->centre_px;
  } else {
    swinging = find_swinging_object(run_samples(), params);
    if (!swinging)
      throw InputError(
          video_path, "tracking",
          "no round pink ball in the first frames and no object swinging over the run (is the "
          "ball still, or out of the picture?); give tracking.hsv_low and tracking.hsv_high in "
          "the manifest");
    range = swinging->range;
    const video::YuvFrame& sharp = samples[static_cast<size_t>(swinging->sharpest)];
    chroma =
        fit_chroma_model({sharp}, *swinging->centres_px[static_cast<size_t>(swinging->sharpest)],
                         swinging->radius_px, params.siting);
    chroma.alpha_threshold = params.alpha_threshold;
    if (!swinging->round) {
      // Only part of the bob is coloured: its outline is not the coloured
      // part's, so the tracked point is that part's centroid (the mask's).
      params.calibrated_centre = false;
    }
    settings.colour_source = "auto";
    colour_method = swinging->round ? "motion" : "motion, coloured part's centroid";
    spdlog::info(
        "{}: no pink ball in the first frames; the swinging object, seen in {} of {} frames over "
        "the "
        "run, is {} (radius {:.1f} px, H {:.0f}-{:.0f}){}",
        video_path, swinging->n_seen, samples.size(), swinging->round ? "round" : "partly coloured",
        swinging->radius_px, range.low[0], range.high[0],
        swinging->round ? "" : ": tracking its coloured part's centroid");
    tracker.emplace(range, chroma, params);
    const auto acq = acquire_ball(first.front(), range, params);
    if (acq)
      seed_px = acq->ball.centre_px;
    else if (swinging->centres_px.front())
      seed_px = *swinging->centres_px.front();  // samples start at frame 0
    // The radius where the track starts, as the tracker measures it (its
    // chroma mask at full resolution), not as the search's coarser
    // difference mask does (perspective changes it along the swing).
    std::optional<double> radius_px;
    if (seed_px)
      radius_px =
          mask_radius_px(first.front(), *seed_px, swinging->radius_px, chroma, params.siting);
    if (!radius_px)
      radius_px =
          mask_radius_px(sharp, *swinging->centres_px[static_cast<size_t>(swinging->sharpest)],
                         swinging->radius_px, chroma, params.siting);
    if (seed_px)
      tracker->seed(first.front().index, *seed_px, radius_px.value_or(swinging->radius_px),
                    acq ? acq->others_px : std::vector<cv::Point2d>{});
  }
  // Still first frames show the scene behind the ball and calibrate the
  // centre; a run that starts in motion learns the scene from frames spread
  // over it, and the centre at the swing's turning points.
  const bool still =
      seed_px && first_frames_still(first, range, *seed_px, tracker->radius_px(), params);
  if (still) {
    tracker->calibrate_centre(first);
    tracker->learn_background(first);
  } else {
    const auto& frames = run_samples();
    std::vector<std::optional<cv::Point2d>> ball_px;
    if (swinging) {
      ball_px = swinging->centres_px;
    } else {
      for (const auto& s : frames) {
        const auto acq = acquire_ball(s, range, params);
        ball_px.push_back(acq ? std::optional<cv::Point2d>(acq->ball.centre_px) : std::nullopt);
      }
    }
    const bool learnt = tracker->learn_background_moving(frames, ball_px);
    spdlog::info(
        "{}: the first frames are not still; the scene {} learnt from {} frames over the run",
        video_path, learnt ? "is" : "could not be", frames.size());
  }
  samples.clear();
  BallTracker* tracker_ptr = &*tracker;

  // Decode and timeline must agree frame for frame: a decoded frame is placed by
  // its pts, and one whose pts the timeline lacks means the two read the file
  // differently (or it changed since windbob-decode).
  std::int64_t done = 0, sequential = 0, unmatched = 0;
  std::optional<std::int64_t> first_unmatched_pts;
  // A damaged frame passes its damage on to every frame predicted from it, up
  // to the next keyframe; a frame the decoder never returned is damaged too.
  bool tainted = false;
  CorruptCounts corrupt;
  const auto handle = [&](video::YuvFrame& frame) {
    std::int64_t idx = sequential;  // sources without timestamps: in order
    if (frame.pts) {
      idx = video::frame_index_of_pts(timeline, *frame.pts);
      if (idx < 0) {
        if (!unmatched++) first_unmatched_pts = frame.pts;
        return;
      }
    }
    if (idx > sequential) tainted = true;  // frames missing before this one
    sequential = idx + 1;
    if (idx >= n) return;
    frame.index = idx;
    if (frame.keyframe) tainted = false;
    if (frame.damaged || tainted) {
      // Never tracked as if whole: no centre, hence no angle downstream.
      ++(frame.damaged ? corrupt.flagged : corrupt.predicted);
      tainted = true;
      dets[static_cast<size_t>(idx)].status = "corrupt";
      decoded[static_cast<size_t>(idx)] = true;
      ++done;
      return;
    }
    store::Detection d = tracker_ptr->process(frame);
    d.frame = idx;
    d.t_s = timeline[static_cast<size_t>(idx)].t_s;
    dets[static_cast<size_t>(idx)] = d;
    decoded[static_cast<size_t>(idx)] = true;
    ++done;
    if (opt.progress && done % 30 == 0) opt.progress(done, n);
  };
  for (auto& ff : first) handle(ff);
  first.clear();
  while (source->next(f)) handle(f);
  if (unmatched)
    throw InputError(
        video_path, "",
        fmt::format("{} decoded frames (the first at pts {}) are not in its timeline of {} "
                    "frames (changed since windbob-decode? run it again)",
                    unmatched, *first_unmatched_pts, n));
  if (done < n * 9 / 10)
    throw InputError(video_path, "",
                     fmt::format("decoded only {} of the {} frames of its timeline "
                                 "(changed since windbob-decode? run it again)",
                                 done, n));
  if (opt.progress) opt.progress(done, n);
  for (std::int64_t i = 0; i < n; ++i)
    if (!decoded[static_cast<size_t>(i)]) {
      dets[static_cast<size_t>(i)].status = "corrupt";
      ++corrupt.missing;
    }

  TrackResult res;
  res.corrupt = corrupt;
  res.detections = std::move(dets);
  res.settings = settings;
  res.range = range;
  res.colour_method = colour_method;
  res.still_start = still;
  res.chroma = chroma;
  res.frames_decoded = done;
  res.full_searches = tracker->full_searches();
  res.centre_bias_px = tracker->centre_bias_px();
  res.alpha_bias_px = tracker->alpha_bias_px();
  res.weighted_frames = tracker->weighted_frames();
  res.static_background_frames = tracker->static_background_frames();
  return res;
}

video::StageSummary run_track(const store::Database& db, const std::string& run_id,
                              const TrackOptions& opt) {
  const auto run = store::get_run(db, run_id);
  if (!run) throw InputError(db.path(), "run " + run_id, "no such run in the store");
  const auto decoded = store::latest_ok_stage_run(db, video::kDecodeStage, run_id);
  if (!run->video || !decoded)
    throw InputError(db.path(), "run " + run_id, "not decoded yet (run windbob-decode first)");
  const std::optional<HsvRange> given = opt.hsv_range ? opt.hsv_range : manifest_hsv_range(db);
  TrackOptions options = opt;
  if (!options.params.pivot_px) options.params.pivot_px = manifest_pivot_px(db);
  if (!options.params.length_in_ball_radii)
    options.params.length_in_ball_radii = manifest_length_in_ball_radii(db);
  const nlohmann::json params = {{"tracker", to_json(options.params)},
                                 {"hsv", given ? range_json(*given) : nlohmann::json("auto")},
                                 {"decode_stage_run", decoded->stage_run_id},
                                 {"checksum", run->video->checksum}};
  const store::StageKey key{kTrackStage, run_id, params_hash(params)};
  return video::run_frame_stage(
      db, key, !opt.force, run->video->n_frames,
      [&](const store::StageRecord& record, video::StageSummary& sum) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto timeline = store::get_frames(db, run_id);
        const auto n = static_cast<std::int64_t>(timeline.size());
        TrackResult res = track_video(run->video_path, timeline, given, options);
        const auto& dets = res.detections;
        const std::int64_t done = res.frames_decoded;
        const HsvRange& range = res.range;
        store::TrackingSettings& settings = res.settings;
        std::int64_t n_ok = 0, n_occluded = 0, n_lost = 0, n_rejected = 0, n_corrupt = 0;
        for (const auto& d : dets) {
          n_ok += d.status == "ok";
          n_occluded += d.status == "occluded";
          n_lost += d.status == "lost";
          n_rejected += d.status == "rejected";
          n_corrupt += d.status == "corrupt";
        }
        sum.frames = done;
        sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        sum.frames_per_s = sum.seconds > 0 ? done / sum.seconds : 0;
        sum.message = fmt::format(
            "{} frames: {} ok ({:.2f}%), {} occluded, {} lost, {} rejected, {} corrupt; "
            "{} full-frame searches; {:.0f} frames/s; colour {} H {:.0f}-{:.0f}; {}",
            n, n_ok, n ? 100.0 * n_ok / n : 0.0, n_occluded, n_lost, n_rejected, n_corrupt,
            res.full_searches, sum.frames_per_s, res.colour_method, range.low[0], range.high[0],
            res.still_start ? "still start" : "in motion from the start (scene from the run)");
        if (n_corrupt) {
          const std::string what = fmt::format(
              "{} of {} frames damaged in the file ({} flagged by the decoder, {} not decodable, "
              "{} "
              "predicted "
              "from a damaged frame before the next keyframe): not tracked, no angle",
              n_corrupt, n, res.corrupt.flagged, res.corrupt.missing, res.corrupt.predicted);
          spdlog::warn("{}: {}", run->video_path, what);
          sum.message += "; " + what;
        }
        settings.hsv_low = {range.low[0], range.low[1], range.low[2]};
        settings.hsv_high = {range.high[0], range.high[1], range.high[2]};
        nlohmann::json pj = to_json(options.params);
        pj["chroma_model"] = {{"du", res.chroma.du},
                              {"dv", res.chroma.dv},
                              {"alpha_threshold", res.chroma.alpha_threshold},
                              {"perp_tolerance", res.chroma.perp_tolerance},
                              {"luma_per_alpha", res.chroma.luma_per_alpha}};
        pj["colour_method"] = res.colour_method;
        pj["still_start"] = res.still_start;
        pj["centre_bias_px"] = res.centre_bias_px
                                   ? nlohmann::json{res.centre_bias_px->x, res.centre_bias_px->y}
                                   : nlohmann::json();
        pj["alpha_bias_px"] = res.alpha_bias_px
                                  ? nlohmann::json{res.alpha_bias_px->x, res.alpha_bias_px->y}
                                  : nlohmann::json();
        settings.params_json = pj.dump();

        record.commit([&] {
          store::replace_detections(db, run_id, dets);
          store::put_tracking_settings(db, run_id, settings);
          return store::StageDone{sum.message, sum.frames_per_s};
        });
      });
}

}  // namespace windbob::vision
