#pragma once
// What the kinematics stage reads of a run: the ball's image position per frame
// of the timeline, or nothing where the tracker saw no credible ball. Image
// coordinates: x to the right, y down, in pixels.

#include <cstdint>
#include <string>
#include <vector>

namespace windbob::kinematics {

struct BallSample {
  std::int64_t frame = 0;
  double t_s = 0;
  bool seen = false;  // false: occluded / lost / rejected; x, y, radius unset
  double x_px = 0, y_px = 0, radius_px = 0;
  double sigma_px = 0;  // the centre's 1σ from the tracker; 0: it gave none
};

struct RunTrack {
  std::string run_id;
  std::string kind;  // free_swing | wind
  std::vector<BallSample> samples;
};

}  // namespace windbob::kinematics
