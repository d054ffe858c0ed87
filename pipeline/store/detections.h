#pragma once
// Typed access to what windbob-track measures (schema 002): the settings the
// tracker used for a run, and one detection per frame of the run's timeline.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

struct TrackingSettings {
  std::string colour_source;  // manifest | auto
  std::array<double, 3> hsv_low{}, hsv_high{};
  std::string decoder;
  std::string params_json;
};

void put_tracking_settings(const Database& db, const std::string& run_id,
                           const TrackingSettings& settings);
std::optional<TrackingSettings> get_tracking_settings(const Database& db,
                                                      const std::string& run_id);

// One frame's ball. status: 'ok' (centre and radius set), 'occluded' (the track
// expected the ball inside the image but no complete ball was seen), 'lost' (no
// track and nothing credible anywhere in the frame), 'rejected' (a ball-coloured
// blob near the track that is not a credible ball, e.g. merged with a distractor),
// 'corrupt' (schema 013: the video file is damaged at this frame, so it was not
// tracked; vision/track_stage.h says which frames count).
// Only 'ok' rows carry a centre; the others are never invented.
struct Detection {
  std::int64_t frame = 0;
  double t_s = 0;
  std::optional<double> cx_px, cy_px, radius_px;
  std::optional<double> score;  // detector confidence in [0, 1]
  std::string status = "lost";
  // The centre's 1σ (px) from the tracker's own fit; none where its centre
  // model gives none (the mask's centroid).
  std::optional<double> sigma_px;
};

// Replaces a run's detections (call inside the track transaction).
void replace_detections(const Database& db, const std::string& run_id,
                        const std::vector<Detection>& detections);
std::vector<Detection> get_detections(const Database& db, const std::string& run_id);

}  // namespace windbob::store
