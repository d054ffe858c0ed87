#include "datasets/lens_distortion.h"

#include <Eigen/LU>

namespace windbob::synth {

Eigen::Vector2d LensDistortion::distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

Eigen::Matrix2d LensDistortion::jacobian(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double dradial_dr2 = k1 + r2 * (2 * k2 + 3 * r2 * k3);
  Eigen::Matrix2d j;
  j(0, 0) = radial + 2 * x * x * dradial_dr2 + 2 * p1 * y + 6 * p2 * x;
  j(0, 1) = 2 * x * y * dradial_dr2 + 2 * p1 * x + 2 * p2 * y;
  j(1, 0) = 2 * x * y * dradial_dr2 + 2 * p1 * x + 2 * p2 * y;
  j(1, 1) = radial + 2 * y * y * dradial_dr2 + 6 * p1 * y + 2 * p2 * x;
  return j;
}

Eigen::Vector2d LensDistortion::undistort(const Eigen::Vector2d& xy_d) const {
  Eigen::Vector2d xy = xy_d;
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d step = jacobian(xy).inverse() * (distort(xy) - xy_d);
    xy -= step;
    if (step.squaredNorm() < 1e-32) break;
  }
  return xy;
}

LensDistortion lens_distortion_from_json(const JsonReader& in) {
  in.require_object();
  for (const auto& [key, value] : in.node().items())
    if (key != "k1" && key != "k2" && key != "p1" && key != "p2" && key != "k3")
      in.fail(key, "unknown key (expected k1, k2, p1, p2 or k3)");
  LensDistortion d;
  d.k1 = in.number_or("k1", 0);
  d.k2 = in.number_or("k2", 0);
  d.p1 = in.number_or("p1", 0);
  d.p2 = in.number_or("p2", 0);
  d.k3 = in.number_or("k3", 0);
  return d;
}

nlohmann::json lens_distortion_to_json(const LensDistortion& d) {
  return {{"k1", d.k1}, {"k2", d.k2}, {"p1", d.p1}, {"p2", d.p2}, {"k3", d.k3}};
}

}  // namespace windbob::synth
