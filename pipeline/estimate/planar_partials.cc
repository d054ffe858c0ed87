#include "pipeline/estimate/planar_partials.h"

#include <Eigen/Core>
#include <cmath>

namespace windbob::estimate {

PlanarPartials planar_partials(const model::ParamsD& P, double theta, double omega, double W) {
  using D = Eigen::RowVector3d;  // a gradient over (θ, θ̇, W)
  const D e_th(1, 0, 0), e_om(0, 1, 0), e_w(0, 0, 1);
  const model::ExtraTerms<double>& X = P.terms;
  const double eps2 = model::kSpeedGuard_m_s * model::kSpeedGuard_m_s;
  const double L = P.length_m;
  const double st = std::sin(theta), ct = std::cos(theta);
  const D dst = ct * e_th, dct = -st * e_th;

  // Profile k(h) = (1 + s h) exp(−κ h²) at h = L (1 − cos θ).
  const double h = L * (1 - ct);
  const D dh = -L * dct;
  const double jet = std::exp(-X.jet_curvature_per_m2 * h * h);
  const double k = (1 + X.wind_shear_per_m * h) * jet;
  const D dk = (X.wind_shear_per_m * jet - 2 * X.jet_curvature_per_m2 * h * k) * dh;
  const double Wb = W * k;
  const D dWb = W * dk + k * e_w;

  const double s = L * omega - Wb * ct;
  const D ds = L * e_om - ct * dWb - Wb * dct;
  const double q = s * s + Wb * Wb * st * st + eps2;
  const D dq = 2 * s * ds + 2 * Wb * st * st * dWb + 2 * Wb * Wb * st * dst;
  const double speed = std::sqrt(q);
  const D dspeed = dq / (2 * speed);

  double cd = P.drag_coefficient;
  D dcd = D::Zero();
  if (X.reynolds_cd_exponent != 0.0) {
    const double re = P.air_density_kg_m3 * speed * P.ball_diameter_m / P.air_viscosity_pa_s;
    const double f = std::pow(re / model::kReynoldsRef, X.reynolds_cd_exponent);
    dcd = cd * X.reynolds_cd_exponent * f / speed * dspeed;
    cd *= f;
  }
  if (X.wake_asymmetry != 0.0) {
    const double nw = std::sqrt(Wb * Wb + eps2);
    const double g = Wb / nw;
    const D dg = eps2 / (nw * nw * nw) * dWb;
    const double along = L * omega * ct * g;
    const D dalong = L * (ct * g * e_om + omega * g * dct + omega * ct * dg);
    const double th = std::tanh(along / model::kWakeSpeed_m_s);
    const double A = 1 - X.wake_asymmetry * th;
    const D dA = -X.wake_asymmetry * (1 - th * th) / model::kWakeSpeed_m_s * dalong;
    dcd = dcd * A + cd * dA;
    cd *= A;
  }
  const double area_half_rho = 0.5 * P.air_density_kg_m3 * P.area_m2();
  const double c = area_half_rho * cd;
  const D dc = area_half_rho * dcd;

  const double mg = P.gravitational_mass_kg() * P.gravity_m_s2;
  double force = -mg * st - c * speed * s;
  D dforce = -mg * dst - (speed * s * dc + c * s * dspeed + c * speed * ds);
  force -= X.linear_damping_kg_s * L * omega;
  dforce -= X.linear_damping_kg_s * L * e_om;
  if (X.coulomb_torque_n_m != 0.0) {
    const double v = L * omega;
    const double vc2 = model::kCoulombSpeed_m_s * model::kCoulombSpeed_m_s;
    const double r = std::sqrt(v * v + vc2);
    force -= (X.coulomb_torque_n_m / L) * v / r;
    dforce -= X.coulomb_torque_n_m * vc2 / (r * r * r) * e_om;  // (τ/L)·L·d(v/r)/dv
  }
  force -= X.pivot_stiffness_n_m_rad * theta / L;
  dforce -= X.pivot_stiffness_n_m_rad / L * e_th;

  const double inv_mL = 1 / (P.inertial_mass_kg() * L);
  return {force * inv_mL, dforce(0) * inv_mL, dforce(1) * inv_mL, dforce(2) * inv_mL};
}

}  // namespace windbob::estimate
