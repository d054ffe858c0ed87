// The model's string drag against the reference simulator's own implementation
// of it (datasets/reference: a 12-point rule on its Lagrangian form; the model:
// an 8-point rule on its Cartesian constrained form), on a free swing and in a
// wind ramp. Leaving the term out of the model must disagree by far more.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "datasets/reference/reference_pendulum.h"
#include "pipeline/model/effect_registry.h"
#include "pipeline/model/simulator.h"

namespace windbob {
namespace {

constexpr double kDiameter_m = 0.5e-3;

// Largest |θ_model − θ_reference| over 20 s from θ0 in a wind ramped to `wind_m_s`.
double largest_difference_rad(const model::ParamsD& P, double theta0_rad, double wind_m_s) {
  reference::Physics R;
  R.mass_kg = P.ball_mass_kg;
  R.diameter_m = P.ball_diameter_m;
  R.length_m = P.length_m;
  R.air_density_kg_m3 = P.air_density_kg_m3;
  R.air_viscosity_pa_s = P.air_viscosity_pa_s;
  R.gravity_m_s2 = P.gravity_m_s2;
  R.drag_coefficient = P.drag_coefficient;
  R.string_diameter_m = kDiameter_m;
  R.string_drag_coefficient = model::StringDrag::kStringCd;
  const Eigen::Vector2d w(wind_m_s, 0);
  const auto a =
      model::simulate(P, model::ramped_wind(w, 1.0, 1.0),
                      model::state_from_spherical(P.length_m, theta0_rad, 0, 0, 0), 20, 0.01);
  const auto b =
      reference::simulate(R, reference::ramped_wind(w, 1.0, 1.0),
                          reference::state_from_angles(R.length_m, theta0_rad, 0, 0, 0), 20, 0.01);
  double largest = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const Eigen::Vector3d nb = b[k].p_m.normalized();
    largest =
        std::max(largest, std::abs(a[k].theta_rad - std::atan2(nb.head<2>().norm(), -nb.z())));
  }
  return largest;
}

TEST(StringDrag, AgreesWithTheReferenceSimulator) {
  model::ParamsD with, without;
  with.terms.of<model::StringDrag>() = kDiameter_m;
  for (const auto& [theta0_rad, wind_m_s] : {std::pair{0.6, 0.0}, std::pair{0.0, 5.0}}) {
    const double d_with = largest_difference_rad(with, theta0_rad, wind_m_s);
    const double d_without = largest_difference_rad(without, theta0_rad, wind_m_s);
    std::printf("θ0 %.1f rad, wind %.0f m/s: with the term %.2e rad, without %.2e rad\n",
                theta0_rad, wind_m_s, d_with, d_without);
    EXPECT_LT(d_with, 1e-4);
    EXPECT_GT(d_without, 100 * d_with);
  }
}

}  // namespace
}  // namespace windbob
