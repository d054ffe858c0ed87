#include "pipeline/estimate/planar_partials.h"

#include <ceres/jet.h>

#include "pipeline/model/pendulum.h"

namespace windbob::estimate {

PlanarPartials planar_partials(const model::ParamsD& P, double theta, double omega, double W) {
  using Jet = ceres::Jet<double, 3>;  // a gradient over (θ, θ̇, W)
  const model::Params<Jet> PJ = P.cast<Jet>();
  const Jet a = model::planar_theta_ddot<Jet>(PJ, Jet(theta, 0), Jet(omega, 1), Jet(W, 2));
  return {a.a, a.v[0], a.v[1], a.v[2]};
}

}  // namespace windbob::estimate
