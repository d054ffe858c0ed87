#include "datasets/look.h"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "datasets/scene.h"

namespace windbob::synth {

cv::Vec3f ball_bgr(const std::string& colour) {
  struct Named {
    const char* name;
    cv::Vec3f bgr;
  };
  // Saturated but not pure (a painted ball, a fruit): hue well away from pink's
  // except for pink itself and purple.
  static const Named named[] = {{"pink", kBallPinkBgr},     {"red", {40, 40, 200}},
                                {"orange", {30, 120, 235}}, {"yellow", {40, 200, 225}},
                                {"green", {60, 170, 50}},   {"blue", {200, 110, 40}},
                                {"purple", {170, 50, 120}}};
  for (const auto& n : named)
    if (colour == n.name) return n.bgr;
  std::vector<double> rgb;
  std::stringstream in(colour);
  std::string part;
  while (std::getline(in, part, ',')) {
    try {
      size_t used = 0;
      const double v = std::stod(part, &used);
      if (used != part.size() || !(v >= 0 && v <= 255)) throw std::invalid_argument(part);
      rgb.push_back(v);
    } catch (const std::exception&) {
      rgb.clear();
      break;
    }
  }
  if (rgb.size() != 3)
    throw std::invalid_argument(
        "ball colour \"" + colour +
        "\": expected pink, red, orange, yellow, green, blue, purple or R,G,B in 0..255");
  return {static_cast<float>(rgb[2]), static_cast<float>(rgb[1]), static_cast<float>(rgb[0])};
}

Look look_from_json(const JsonReader& in) {
  in.require_object();
  for (const auto& [key, value] : in.node().items())
    if (key != "ball_colour" && key != "two_tone_ball" && key != "plain_wall")
      in.fail(key, "unknown key");
  Look l;
  l.ball_colour = in.string_or("ball_colour", l.ball_colour);
  try {
    ball_bgr(l.ball_colour);
  } catch (const std::invalid_argument& e) {
    in.fail("ball_colour", e.what());
  }
  l.two_tone_ball = in.boolean_or("two_tone_ball", l.two_tone_ball);
  l.plain_wall = in.boolean_or("plain_wall", l.plain_wall);
  return l;
}

nlohmann::json look_to_json(const Look& l) {
  return {{"ball_colour", l.ball_colour},
          {"two_tone_ball", l.two_tone_ball},
          {"plain_wall", l.plain_wall}};
}

}  // namespace windbob::synth
