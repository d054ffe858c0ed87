#pragma once
// The static part of a synthetic webcam frame, painted once per run: a lab wall
// with posters (one with a salmon disc, one with a magenta bar — off-pink
// objects a tracker must reject), a bookshelf, a plant, the blower on the left,
// a desk, the wooden plank the string hangs from (its taped pivot at the world
// origin) and its stand, mild wall texture and vignetting; optionally a
// distractor (a second pink ball on the desk and a pink note on a poster).
// Painted in the unrolled image, then rotated by the camera's roll.

#include <cstdint>

#include <opencv2/core.hpp>

#include "datasets/camera.h"

namespace windbob::synth {

// Colours shared by the scene and the moving objects (BGR, 0..255).
inline const cv::Vec3f kBallPinkBgr{160, 80, 245};  // hue ≈ 331°
inline const cv::Vec3f kStringBgr{228, 228, 226};
inline const cv::Vec3f kSkinBgr{140, 170, 225};

struct SceneOptions {
  bool distractor = false;
  bool plain_wall = false;  // only the wall (its gradient, texture and vignetting)
  uint64_t seed = 1;
};

cv::Mat3b paint_background(const PinholeCamera& camera, const SceneOptions& options);

}  // namespace windbob::synth
