#pragma once
// windbob-track for one run: decodes the run's video once (libav YUV planes, or
// OpenCV for image sequences), takes the colour range from the options, else the
// manifest (tracking.hsv_low / hsv_high), else calibrates it from a round pink
// ball in the first frames, else from the object that swings over the run
// (motion_search.h), tracks the ball in every frame of the decode timeline and stores
// one detection per frame plus the settings used — in one transaction with its
// stage_run 'ok', so a failure leaves the previous complete detections.
//
// The driver calls run_track(db, run_id, options) per run after run_decode; it
// is skipped (fresh) when decode's newest result, the options, the colour range
// and the code version are unchanged, unless options.force.

#include <optional>
#include <string>

#include "pipeline/store/database.h"
#include "pipeline/store/detections.h"
#include "pipeline/store/runs.h"
#include "pipeline/video/frame_source.h"
#include "pipeline/video/stage_summary.h"
#include "pipeline/vision/tracker_params.h"

namespace windbob::vision {

// progress: every few frames, (frames done, timeline frames).
struct TrackOptions : StageOptions {
  TrackerParams params;
  std::optional<HsvRange> hsv_range;  // overrides the manifest's
  video::SourceOptions source;
};

constexpr const char* kTrackStage = "track";

// Frames the track stage did not track because the file is damaged there
// (status 'corrupt').
struct CorruptCounts {
  std::int64_t flagged = 0;    // the decoder reported an error or concealment in the frame
  std::int64_t missing = 0;    // in the timeline, but the decoder returned no picture
  std::int64_t predicted = 0;  // after a damaged or missing frame, before the next keyframe
};

struct TrackResult {
  std::vector<store::Detection> detections;  // one per timeline frame
  store::TrackingSettings settings;          // colour_source, range, decoder (params_json empty)
  HsvRange range;
  // How the range was found: "manifest", "pink" (a round pink ball in the
  // first frames), "motion" (the swinging object, motion_search.h) or
  // "motion, coloured part's centroid" (a bob only partly coloured).
  std::string colour_method;
  bool still_start = false;  // the first frames were still (else the scene came from the whole run)
  ChromaModel chroma;
  std::int64_t frames_decoded = 0, full_searches = 0;
  // The weighted centres' calibrated offsets (coverage, chroma alone)
  // (TrackerParams::calibrated_centre), if any.
  std::optional<cv::Point2d> centre_bias_px, alpha_bias_px;
  std::int64_t weighted_frames = 0;           // frames centred by them
  std::int64_t static_background_frames = 0;  // of which against the learnt scene
  CorruptCounts corrupt;
};

// The work of run_track without the store: track the ball in a video whose
// decode timeline is given. range: nullopt = calibrate automatically.
TrackResult track_video(const std::string& video_path,
                        const std::vector<store::FrameTime>& timeline,
                        const std::optional<HsvRange>& range, const TrackOptions& options);

video::StageSummary run_track(const store::Database& db, const std::string& run_id,
                              const TrackOptions& options = {});

// The range the stored manifest gives under /tracking, if any.
std::optional<HsvRange> manifest_hsv_range(const store::Database& db);
// The pivot pixel the stored manifest gives under /camera/pivot_px, if any
// (run_track uses it to pick the hanging ball among several pink balls).
std::optional<cv::Point2d> manifest_pivot_px(const store::Database& db);
// (L = string + D/2) / (D/2) from the manifest apparatus, when it gives both.
std::optional<double> manifest_length_in_ball_radii(const store::Database& db);

}  // namespace windbob::vision
