#pragma once
// How a synthetic run looks, beyond the default pink ball in a cluttered lab:
// a bob of another colour, a bob only half coloured (the half away from the
// pivot; the other half nearly white, like a ball partly clear or painted),
// and a bare wall behind it. The spec file's "look" object:
//   {"ball_colour": "red" | "R,G,B", "two_tone_ball": false, "plain_wall": false}

#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "pipeline/core/json_reader.h"

namespace windbob::synth {

struct Look {
  std::string ball_colour =
      "pink";  // pink, red, orange, yellow, green, blue, purple, or "R,G,B" (0..255)
  bool two_tone_ball = false;
  bool plain_wall = false;
  bool operator==(const Look&) const = default;
};

// The colour's BGR (0..255); throws std::invalid_argument naming it when it is
// neither a known name nor three numbers in 0..255.
cv::Vec3f ball_bgr(const std::string& colour);

Look look_from_json(const JsonReader& in);  // every key optional; errors name the JSON path
nlohmann::json look_to_json(const Look& look);

}  // namespace windbob::synth
