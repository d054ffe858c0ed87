#include "pipeline/estimate/ekf_3d.h"

#include <ceres/jet.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pipeline/model/pendulum.h"

namespace windbob::estimate {
namespace {

using Jet8 = ceres::Jet<double, 8>;

template <typename T>
Eigen::Matrix<T, 8, 1> dynamics(const model::Params<T>& P, const Eigen::Matrix<T, 8, 1>& x) {
  const model::Vec3<T> p = x.template head<3>(), v = x.template segment<3>(3);
  const model::Vec2<T> w = x.template tail<2>();
  Eigen::Matrix<T, 8, 1> d;
  d.template head<3>() = v;
  d.template segment<3>(3) = model::cartesian_acceleration(P, p, v, w);
  d.template tail<2>().setZero();
  return d;
}

// ẋ and F = ∂ẋ/∂x through the model with dual numbers.
void dynamics_and_jacobian(const model::Params<Jet8>& PJ, const Vector8& x, Vector8* f,
                           Matrix8* F) {
  Eigen::Matrix<Jet8, 8, 1> xj;
  for (int i = 0; i < 8; ++i) xj[i] = Jet8(x[i], i);
  const Eigen::Matrix<Jet8, 8, 1> d = dynamics(PJ, xj);
  for (int i = 0; i < 8; ++i) {
    (*f)[i] = d[i].a;
    F->row(i) = d[i].v.transpose();
  }
}

// The camera looking from C at the pivot: its axis a and two image axes.
struct View {
  Eigen::Vector3d centre, axis, e1, e2;
  explicit View(const Eigen::Vector3d& c) : centre(c) {
    axis = (-c).normalized();
    Eigen::Vector3d up(0, 0, 1);
    e1 = up.cross(axis).normalized();
    e2 = axis.cross(e1);
  }
  Eigen::Vector2d image(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - centre;
    return {e1.dot(d) / axis.dot(d), e2.dot(d) / axis.dot(d)};
  }
  // ∂image/∂p (2×3).
  Eigen::Matrix<double, 2, 3> jacobian(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - centre;
    const double z = axis.dot(d);
    Eigen::Matrix<double, 2, 3> J;
    J.row(0) = (e1.transpose() * z - e1.dot(d) * axis.transpose()) / (z * z);
    J.row(1) = (e2.transpose() * z - e2.dot(d) * axis.transpose()) / (z * z);
    return J;
  }
};

}  // namespace

Ekf3dPass run_ekf_3d(const model::ParamsD& P, const PositionHistory& h, const Ekf3dOptions& o) {
  h.validate();
  std::size_t first = h.size();
  for (std::size_t k = 0; k < h.size(); ++k)
    if (h.has_position(k)) {
      first = k;
      break;
    }
  if (first == h.size()) throw std::invalid_argument("ekf_3d: no frame has a ball position");
  const View view(h.camera_centre_m);
  const double L = P.length_m;
  const model::Params<Jet8> PJ = P.cast<Jet8>();

  Ekf3dPass pass;
  pass.options = o;
  // Image noise: the still start's scatter of the reprojected positions.
  if (o.image_noise > 0) {
    pass.image_noise = o.image_noise;
    pass.image_noise_source = "given";
  } else {
    std::vector<Eigen::Vector2d> z;
    for (std::size_t k = 0; k < h.size() && h.t_s[k] - h.t_s.front() <= o.still_duration_s; ++k)
      if (h.has_position(k)) z.push_back(view.image(h.p_m[k]));
    double sigma = std::nan("");
    if (z.size() >= 5) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const auto& q : z) mean += q / static_cast<double>(z.size());
      double sq = 0;
      for (const auto& q : z) sq += (q - mean).squaredNorm();
      sigma = std::sqrt(sq / (2.0 * static_cast<double>(z.size() - 1)));
    }
    if (std::isfinite(sigma) && sigma >= o.min_image_noise) {
      pass.image_noise = sigma;
      pass.image_noise_source = "still start";
    } else {
      pass.image_noise = o.min_image_noise;
      pass.image_noise_source = "floor";
    }
  }
  const double r_img = pass.image_noise * pass.image_noise;
  const double r_c = o.constraint_sigma_m * o.constraint_sigma_m;

  Vector8 x = Vector8::Zero();
  x.head<3>() = L * h.p_m[first].normalized();
  Matrix8 Pc = Matrix8::Zero();
  Pc.diagonal() << Eigen::Vector3d::Constant(o.initial_position_sigma_m *
                                             o.initial_position_sigma_m),
      Eigen::Vector3d::Constant(o.initial_velocity_sigma_m_s * o.initial_velocity_sigma_m_s),
      Eigen::Vector2d::Constant(o.initial_wind_sigma_m_s * o.initial_wind_sigma_m_s);
  Matrix8 Qc = Matrix8::Zero();  // continuous-time spectral densities
  Qc.diagonal().segment<3>(3).setConstant(o.accel_noise_m2_s3);
  Qc.diagonal().tail<2>().setConstant(o.wind_walk_m2_s3);

  pass.steps.resize(h.size());
  double nis_sum = 0;
  int nis_n = 0;
  const std::size_t half = h.size() / 2;
  for (std::size_t k = 0; k < h.size(); ++k) {
    Ekf3dStep& st = pass.steps[k];
    Matrix8 phi = Matrix8::Identity();
    if (k > first) {
      const double dt = h.t_s[k] - h.t_s[k - 1];
      const int n = std::max(1, static_cast<int>(std::ceil(dt / o.max_step_s - 1e-9)));
      const double step = dt / n;
      for (int i = 0; i < n; ++i) {
        Vector8 f;
        Matrix8 F;
        dynamics_and_jacobian(PJ, x, &f, &F);
        const Matrix8 A = F * step;
        const Matrix8 phi_h = Matrix8::Identity() + A + A * A / 2 + A * A * A / 6;
        // RK4 on the mean.
        const Vector8 k1 = f;
        const Vector8 k2 = dynamics(P, Vector8(x + 0.5 * step * k1));
        const Vector8 k3 = dynamics(P, Vector8(x + 0.5 * step * k2));
        const Vector8 k4 = dynamics(P, Vector8(x + step * k3));
        x += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        // Van Loan's first order for the noise over the substep.
        Pc = phi_h * Pc * phi_h.transpose() + 0.5 * (phi_h * Qc * phi_h.transpose() + Qc) * step;
        phi = phi_h * phi;
      }
    }
    st.phi = phi;
    st.x_pred = x;
    st.P_pred = Pc;
    if (k >= first && h.has_position(k)) {
      // Image (2) and the sphere's two constraints.
      const Eigen::Vector3d p = x.head<3>(), v = x.segment<3>(3);
      Eigen::Vector4d innov;
      innov.head<2>() = view.image(h.p_m[k]) - view.image(p);
      innov[2] = -(p.norm() - L);
      innov[3] = -p.dot(v) / L;
      Eigen::Matrix<double, 4, 8> H = Eigen::Matrix<double, 4, 8>::Zero();
      H.block<2, 3>(0, 0) = view.jacobian(p);
      H.block<1, 3>(2, 0) = p.normalized().transpose();
      H.block<1, 3>(3, 0) = v.transpose() / L;
      H.block<1, 3>(3, 3) = p.transpose() / L;
      Eigen::Vector4d rdiag(r_img, r_img, r_c, r_c);
      const Eigen::Matrix4d S = H * Pc * H.transpose() + Eigen::Matrix4d(rdiag.asDiagonal());
      const Eigen::Matrix<double, 8, 4> K = Pc * H.transpose() * S.inverse();
      x += K * innov;
      const Matrix8 IKH = Matrix8::Identity() - K * H;
      Pc = IKH * Pc * IKH.transpose() + K * rdiag.asDiagonal() * K.transpose();  // Joseph form
      st.measured = true;
      st.innovation_m = innov.head<2>().norm() * view.axis.dot(p - view.centre);
      if (k >= half) {
        const Eigen::Matrix2d S2 = S.topLeftCorner<2, 2>();
        nis_sum += innov.head<2>().dot(S2.inverse() * innov.head<2>()) / 2;
        ++nis_n;
      }
    }
    st.x_filt = x;
    st.P_filt = Pc;
  }
  if (nis_n > 0) pass.mean_nis = nis_sum / nis_n;
  return pass;
}

WindVectorSeries wind_vector_of(const PositionHistory& h, const std::vector<Vector8>& x,
                                const std::vector<Matrix8>& P, const std::string& method) {
  WindVectorSeries s = WindVectorSeries::empty_like(h, method);
  for (std::size_t k = 0; k < h.size() && k < x.size(); ++k) {
    const Eigen::Vector2d w = x[k].tail<2>();
    const Eigen::Matrix2d C = P[k].bottomRightCorner<2, 2>();
    if (!w.allFinite() || C.isZero(0)) continue;
    const double speed = w.norm();
    s.speed_m_s[k] = speed;
    if (speed > 0) {
      const Eigen::Vector2d along = w / speed, across(-along.y(), along.x());
      s.speed_sigma_m_s[k] = std::sqrt(std::max(0.0, along.dot(C * along)));
      s.dir_deg[k] = wind_direction_deg(w.x(), w.y());
      s.dir_sigma_deg[k] = std::min(180.0, std::sqrt(std::max(0.0, across.dot(C * across))) /
                                               speed * 180 / std::numbers::pi);
    }
  }
  return s;
}

WindVectorSeries ekf_3d_wind(const PositionHistory& h, const Ekf3dPass& pass) {
  std::vector<Vector8> x;
  std::vector<Matrix8> P;
  std::size_t first = 0;
  while (first < pass.steps.size() && !pass.steps[first].measured) ++first;
  for (std::size_t k = 0; k < pass.steps.size(); ++k) {
    // Before the first measured frame the filter has not started.
    x.push_back(k < first ? Vector8::Constant(std::nan("")) : pass.steps[k].x_filt);
    P.push_back(pass.steps[k].P_filt);
  }
  WindVectorSeries s = wind_vector_of(h, x, P, "ekf_3d");
  for (std::size_t k = 0; k < pass.steps.size(); ++k) s.residual_m[k] = pass.steps[k].innovation_m;
  return s;
}

}  // namespace windbob::estimate
