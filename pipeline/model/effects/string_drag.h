#pragma once
// Drag on the string: the string between the pivot and the ball is a thin
// cylinder in the flow. Its element at fraction s of the way down moves at s·ṗ
// and feels the wind of its own height; only the flow across the string drags
// it. Taken to the ball as the force with the same moment about the pivot,
// L ∫₀¹ s f(s) ds (f per unit length), by Gauss–Legendre quadrature. For a
// sewing thread (0.5 mm) in a uniform wind the moment is about a quarter of the
// ball's drag: not small.

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

struct StringDrag {
  static constexpr double kStringCd = 1.2;  // a cylinder across the flow, Re ≈ 10–300
  using Quadrature = boost::math::quadrature::gauss<double, 8>;

  static constexpr EffectInfo info{
      .text = {"string_drag", "string_diameter_m", "diameter_m", "m",
               "drag on the string above the ball (deflection in wind, decay of a swing)",
               "drag on a string of this diameter (C_d 1.2), by its moment"},
      .synth_default = 0.5e-3,
      .domain = non_negative("a string's diameter is not negative"),
      .fit = {.start = 1e-5},
  };

  // Σ over the quadrature's nodes on [0, 1] of weight · s · f(s).
  template <typename V, typename F>
  static V integrate(const F& f, V zero) {
    const auto& x = Quadrature::abscissa();
    const auto& w = Quadrature::weights();
    for (size_t i = 0; i < x.size(); ++i)
      for (double sign : {1.0, -1.0}) {
        if (sign < 0 && x[i] == 0) continue;
        const double s = 0.5 * (1 + sign * x[i]);
        zero += (0.5 * w[i] * s) * f(s);
      }
    return zero;
  }

  template <typename P, typename T>
  static Vec3<T> force(const P& par, const T& c, const Vec3<T>& p, const Vec3<T>& v,
                       const Vec2<T>& wind) {
    using std::sqrt;
    if (value_of(c) == 0.0) return Vec3<T>::Zero();
    const T L = p.norm();
    const Vec3<T> n = p / L;
    const T k = T(0.5 * kStringCd) * par.air_density_kg_m3 * c;
    const auto per_length = [&](double s) -> Vec3<T> {
      const T factor = effects_wind_factor(par, T(s * p.z() + par.length_m));
      const Vec3<T> u = T(s) * v - Vec3<T>(wind.x() * factor, wind.y() * factor, T(0));
      const Vec3<T> across = u - n * n.dot(u);
      const T speed = sqrt(across.squaredNorm() + T(kSpeedGuard_m_s * kSpeedGuard_m_s));
      return -k * speed * across;
    };
    return L * integrate(per_length, Vec3<T>(Vec3<T>::Zero()));
  }

  template <typename P, typename T>
  static T planar_force(const P& par, const T& c, const T& theta, const T& theta_dot, const T& W) {
    using std::cos;
    using std::sqrt;
    if (value_of(c) == 0.0) return T(0);
    const T L = par.length_m, ct = cos(theta);
    const T k = T(0.5 * kStringCd) * par.air_density_kg_m3 * c;
    const auto per_length = [&](double s) -> T {
      const T factor = effects_wind_factor(par, T(par.length_m - T(s) * L * ct));
      const T across = T(s) * L * theta_dot - W * factor * ct;  // u·e_θ; no flow across the plane
      return -k * sqrt(across * across + T(kSpeedGuard_m_s * kSpeedGuard_m_s)) * across;
    };
    return L * integrate(per_length, T(0));
  }
};

}  // namespace windbob::model
