#include "tests/angle_accuracy/pixel_accuracy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace windbob::testing {

PixelAccuracy pixel_accuracy(const std::vector<store::Detection>& dets, const nlohmann::json& run,
                             const nlohmann::json& camera) {
  PixelAccuracy a;
  a.run_id = run.at("id").get<std::string>();
  a.kind = run.at("kind").get<std::string>();
  const double px = camera.at("pivot_px").at(0).get<double>(),
               py = camera.at("pivot_px").at(1).get<double>();
  const double W = camera.at("width_px").get<double>(), H = camera.at("height_px").get<double>();
  const auto& f = run.at("frames");
  const auto& cx = f.at("cx_px");
  const auto& cy = f.at("cy_px");
  const auto& rad = f.at("radius_px");
  const auto& occ = f.at("occluded");
  std::vector<const store::Detection*> by_frame(cx.size(), nullptr);
  for (const auto& d : dets)
    if (d.frame >= 0 && d.frame < static_cast<std::int64_t>(by_frame.size()))
      by_frame[d.frame] = &d;
  double sq = 0, sq_angle = 0, sum_t = 0, sum_r = 0, sum_rad = 0;
  int n_rad = 0;
  for (size_t i = 0; i < cx.size(); ++i) {
    const double tx = cx[i].get<double>(), ty = cy[i].get<double>(), tr = rad[i].get<double>();
    const store::Detection* d = by_frame[i];
    const bool ok = d && d->status == "ok" && d->cx_px && d->cy_px;
    if (occ[i].get<bool>()) {
      ++a.occluded;
      a.found_on_occluded += ok;
      continue;
    }
    // Partly outside the image: not a visible ball.
    if (tx - tr < 0 || ty - tr < 0 || tx + tr > W - 1 || ty + tr > H - 1) continue;
    ++a.visible;
    if (!ok) {
      if (a.missed.size() < 8)
        a.missed.emplace_back(static_cast<std::int64_t>(i), d ? d->status : "none");
      continue;
    }
    ++a.found;
    const double ex = *d->cx_px - tx, ey = *d->cy_px - ty;
    const double e = std::hypot(ex, ey);
    sq += e * e;
    a.centre_max_px = std::max(a.centre_max_px, e);
    const double rx = tx - px, ry = ty - py, n = std::hypot(rx, ry);
    sum_r += (ex * rx + ey * ry) / n;
    sum_t += (ex * ry - ey * rx) / n;
    const double da =
        std::remainder(std::atan2(*d->cx_px - px, *d->cy_px - py) - std::atan2(rx, ry),
                       2 * std::numbers::pi) *
        180 / std::numbers::pi;
    sq_angle += da * da;
    a.angle_max_deg = std::max(a.angle_max_deg, std::abs(da));
    if (d->radius_px) {
      sum_rad += *d->radius_px - tr;
      ++n_rad;
    }
  }
  if (a.found) {
    a.centre_rms_px = std::sqrt(sq / a.found);
    a.angle_rms_deg = std::sqrt(sq_angle / a.found);
    a.tangential_mean_px = sum_t / a.found;
    a.radial_mean_px = sum_r / a.found;
  }
  if (n_rad) a.radius_mean_err_px = sum_rad / n_rad;
  return a;
}

}  // namespace windbob::testing
