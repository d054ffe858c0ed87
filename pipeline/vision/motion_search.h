#pragma once
// A bob of any colour, for a run whose first frames show no pink ball: over
// frames spread across the run, the object that swings is what differs in
// chroma from the scene (their temporal median: the ball is elsewhere in most
// of them, and a shadow changes the scene's brightness, not its colour), is
// compact (solid, not too elongated), and keeps one size and one hue from
// frame to frame — and, when the pivot and the pendulum's length in ball
// radii are known, sits at that many of its radii from the pivot. Its colour
// range is then fitted to its own pixels, for the colour tracker.
//
// A bob only partly coloured (the rest white or clear) is found by its
// coloured part, which is then not round: `round` is false and the tracked
// point is the coloured part's centroid (a fixed point of the bob, as long as
// the bob does not turn on its string).

#include <optional>
#include <vector>

#include "pipeline/video/yuv_frame.h"
#include "pipeline/vision/colour.h"
#include "pipeline/vision/tracker_params.h"

namespace windbob::vision {

struct SwingingObject {
  HsvRange range;
  int n_pixels = 0;       // pixels the range was fitted to
  double radius_px = 0;   // sqrt(area / π) of the coloured part, when sharpest
  double elongation = 1;  // of the coloured part when sharpest (1 = a disc)
  bool round = true;      // the coloured part is a disc (not a part of one)
  // Per frame given, where the object's coloured part was (nullopt: not seen).
  std::vector<std::optional<cv::Point2d>> centres_px;
  int n_seen = 0;
  int sharpest = -1;  // the frame where it was least blurred
};

// frames: spread over the run (run_sample.h). nullopt when no object moves
// consistently in enough of them (a still video, or a ball hanging still).
std::optional<SwingingObject> find_swinging_object(const std::vector<video::YuvFrame>& frames,
                                                   const TrackerParams& params);

}  // namespace windbob::vision
