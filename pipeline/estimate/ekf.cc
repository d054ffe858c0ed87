#include "pipeline/estimate/ekf.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pipeline/estimate/planar_partials.h"
#include "pipeline/estimate/still_noise.h"
#include "pipeline/model/pendulum.h"

namespace windbob::estimate {

Vector3 ekf_dynamics(const model::ParamsD& P, const Vector3& x) {
  return {x(1), model::planar_theta_ddot<double>(P, x(0), x(1), x(2)), 0.0};
}

Matrix3 ekf_jacobian(const model::ParamsD& P, const Vector3& x) {
  const PlanarPartials d = planar_partials(P, x(0), x(1), x(2));
  Matrix3 F = Matrix3::Zero();
  F(0, 1) = 1;
  F(1, 0) = d.d_theta;
  F(1, 1) = d.d_theta_dot;
  F(1, 2) = d.d_wind;
  return F;
}

namespace {

struct Derivative {
  Vector3 dx;
  Matrix3 dP, dphi;
};

Derivative derivative(const model::ParamsD& P, const Vector3& x, const Matrix3& Pm,
                      const Matrix3& phi, const Matrix3& Q) {
  const Matrix3 F = ekf_jacobian(P, x);
  return {ekf_dynamics(P, x), F * Pm + Pm * F.transpose() + Q, F * phi};
}

}  // namespace

Propagated ekf_propagate(const model::ParamsD& P, const Vector3& x0, const Matrix3& P0,
                         const Matrix3& Q, double dt_s, double max_step_s) {
  Propagated s{x0, P0, Matrix3::Identity()};
  if (!(dt_s > 0)) return s;
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / max_step_s - 1e-9)));
  const double h = dt_s / n;
  for (int i = 0; i < n; ++i) {
    const Derivative k1 = derivative(P, s.x, s.P, s.phi, Q);
    const Derivative k2 =
        derivative(P, s.x + 0.5 * h * k1.dx, s.P + 0.5 * h * k1.dP, s.phi + 0.5 * h * k1.dphi, Q);
    const Derivative k3 =
        derivative(P, s.x + 0.5 * h * k2.dx, s.P + 0.5 * h * k2.dP, s.phi + 0.5 * h * k2.dphi, Q);
    const Derivative k4 = derivative(P, s.x + h * k3.dx, s.P + h * k3.dP, s.phi + h * k3.dphi, Q);
    s.x += h / 6 * (k1.dx + 2 * k2.dx + 2 * k3.dx + k4.dx);
    s.P += h / 6 * (k1.dP + 2 * k2.dP + 2 * k3.dP + k4.dP);
    s.phi += h / 6 * (k1.dphi + 2 * k2.dphi + 2 * k3.dphi + k4.dphi);
    s.P = 0.5 * (s.P + s.P.transpose()).eval();
  }
  return s;
}

EkfPass run_ekf(const model::ParamsD& params, const AngleHistory& h, const EkfOptions& o) {
  h.validate(false);
  std::size_t first = 0;
  while (first < h.size() && !h.has_theta(first)) ++first;
  if (first == h.size()) throw std::invalid_argument("EKF: no frame has a measured angle");

  EkfPass pass;
  pass.options = o;
  const NoiseEstimate noise =
      theta_noise(h, o.measurement_noise_rad, o.still_duration_s, o.min_measurement_noise_rad);
  const double r = noise.sigma_rad;
  pass.measurement_noise_rad = r;
  pass.measurement_noise_source = noise.source;
  pass.measurement_noise_still_rad = noise.still_rad;
  pass.measurement_noise_moving_rad = noise.moving_rad;
  const double R = r * r;

  Matrix3 Q = Matrix3::Zero();
  Q(1, 1) = o.accel_noise_rad2_s3;
  Q(2, 2) = o.wind_walk_m2_s3;

  Vector3 x(h.theta_rad[first], 0.0, o.initial_wind_m_s);
  Matrix3 P = Matrix3::Zero();
  // θ is known to the first measurement's noise once it is applied; before
  // that, loosely (the ball hangs near that angle).
  P(0, 0) = std::pow(std::max(10 * r, 0.01), 2);
  P(1, 1) = std::pow(o.initial_theta_dot_sigma_rad_s, 2);
  P(2, 2) = std::pow(o.initial_wind_sigma_m_s, 2);

  pass.steps.resize(h.size());
  int rejected_in_a_row = 0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    EkfStep& step = pass.steps[k];
    if (k == 0) {
      step.phi = Matrix3::Identity();
    } else {
      const Propagated p = ekf_propagate(params, x, P, Q, h.t_s[k] - h.t_s[k - 1], o.max_step_s);
      x = p.x;
      P = p.P;
      step.phi = p.phi;
    }
    step.x_pred = x;
    step.P_pred = P;
    if (h.has_theta(k)) {
      // The frame's own σ where the tracker says it is worse than the run's.
      const double sk = h.sigma_theta(k);
      const double Rk = std::isfinite(sk) && sk * sk > R ? sk * sk : R;
      pass.frames_above_floor += Rk > R;
      const double innovation = h.theta_rad[k] - x(0);
      const double S = P(0, 0) + Rk;
      step.innovation_rad = innovation;
      step.innovation_sigma_rad = std::sqrt(S);
      if (o.gate_sigma > 0 && std::abs(innovation) > o.gate_sigma * std::sqrt(S) &&
          rejected_in_a_row < o.gate_max_rejections) {
        step.rejected = true;
        ++rejected_in_a_row;
      } else {
        rejected_in_a_row = 0;
        // H = [1 0 0]; Joseph form keeps P symmetric positive definite.
        const Vector3 K = P.col(0) / S;
        x += K * innovation;
        Matrix3 IKH = Matrix3::Identity();
        IKH.col(0) -= K;
        P = IKH * P * IKH.transpose() + Rk * K * K.transpose();
        step.measured = true;
      }
    } else {
      step.innovation_rad = std::nan("");
      step.innovation_sigma_rad = std::nan("");
    }
    step.x_filt = x;
    step.P_filt = P;
  }
  return pass;
}

double mean_nis(const EkfPass& pass) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = pass.steps.size() / 2; k < pass.steps.size(); ++k)
    if (const EkfStep& s = pass.steps[k]; s.measured) {
      sum += std::pow(s.innovation_rad / s.innovation_sigma_rad, 2);
      ++n;
    }
  return n > 0 ? sum / n : std::nan("");
}

WindSeries ekf_wind(const AngleHistory& h, const EkfPass& pass) {
  WindSeries out = WindSeries::empty_like(h, "ekf");
  for (std::size_t k = 0; k < pass.steps.size(); ++k) {
    const EkfStep& s = pass.steps[k];
    out.wind_m_s[k] = s.x_filt(2);
    out.sigma_m_s[k] = std::sqrt(std::max(s.P_filt(2, 2), 0.0));
    out.residual[k] = s.innovation_rad;
    out.outlier[k] = s.rejected;
  }
  return out;
}

}  // namespace windbob::estimate
