#include "pipeline/estimate/position_history.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace windbob::estimate {

void PositionHistory::validate() const {
  if (frame.size() != t_s.size() || p_m.size() != t_s.size())
    throw std::invalid_argument("position history: frame, t_s and p_m differ in length");
  for (std::size_t k = 1; k < t_s.size(); ++k)
    if (!(t_s[k] > t_s[k - 1]))
      throw std::invalid_argument("position history: times do not increase at frame " +
                                  std::to_string(frame[k]));
  if (!(camera_centre_m.norm() > 0))
    throw std::invalid_argument("position history: the camera centre is at the pivot");
}

WindVectorSeries WindVectorSeries::empty_like(const PositionHistory& h, std::string method) {
  const double nan = std::nan("");
  WindVectorSeries s;
  s.method = std::move(method);
  s.frame = h.frame;
  s.t_s = h.t_s;
  for (auto* v : {&s.speed_m_s, &s.speed_sigma_m_s, &s.dir_deg, &s.dir_sigma_deg, &s.residual_m})
    v->assign(h.size(), nan);
  return s;
}

double wind_direction_deg(double wx_m_s, double wy_m_s) {
  return std::atan2(wy_m_s, wx_m_s) * 180 / std::numbers::pi;
}

}  // namespace windbob::estimate
