#include "web/bindings/free_swing_cd_fit.h"

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <stdexcept>

#include "pipeline/model/simulator.h"

namespace windbob::web {

CdFit fit_free_swing_cd(const model::ParamsD& params, const std::vector<double>& t_s,
                        const std::vector<double>& theta_rad, double cd_min, double cd_max) {
  if (t_s.size() != theta_rad.size())
    throw std::invalid_argument("free swing: t_s and theta_rad differ in length");
  std::size_t first = 0;
  while (first < t_s.size() && !std::isfinite(theta_rad[first])) ++first;
  if (t_s.size() - first < 10)
    throw std::invalid_argument("free swing: fewer than 10 samples with an angle");
  const double t0 = t_s[first];
  CdFit fit;
  auto rms = [&](double cd) {
    ++fit.evaluations;
    model::ParamsD p = params;
    p.drag_coefficient = cd;
    model::Simulator sim(p, model::constant_wind(Eigen::Vector2d::Zero()),
                         model::state_from_spherical(p.length_m, theta_rad[first], 0, 0, 0));
    double sum = 0;
    int n = 0;
    for (std::size_t k = first; k < t_s.size(); ++k) {
      sim.advance_to(t_s[k] - t0);
      if (!std::isfinite(theta_rad[k])) continue;
      // The in-plane angle, signed, as a side-on camera measures it.
      const Eigen::Vector3d& pos = sim.state().p_m;
      const double r = theta_rad[k] - std::atan2(pos.x(), -pos.z());
      sum += r * r;
      ++n;
    }
    return std::sqrt(sum / n);
  };
  const auto best = boost::math::tools::brent_find_minima(rms, cd_min, cd_max, 30);
  fit.drag_coefficient = best.first;
  fit.rms_rad = best.second;
  return fit;
}

}  // namespace windbob::web
