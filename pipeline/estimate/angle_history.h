#pragma once
// What every estimator reads (one run's angle history, a row per frame) and what
// each returns (a wind series, a row per input frame).

#include <cstdint>
#include <string>
#include <vector>

namespace windbob::estimate {

// θ and its rates per frame. A NaN θ marks a frame without a ball: the EKF
// predicts through it, the per-sample methods leave it undefined; none invents
// it. Times must increase strictly (variable frame rates are fine).
struct AngleHistory {
  std::vector<std::int64_t> frame;
  std::vector<double> t_s;
  std::vector<double> theta_rad;
  std::vector<double> theta_dot_rad_s;    // needed by `dynamic` only
  std::vector<double> theta_ddot_rad_s2;  // needed by `dynamic` only
  // θ's 1σ from tracking, per frame (kinematics' sigma_theta_rad); empty, or
  // NaN at a frame, where there is none. The EKF's R never goes below the
  // run's measured noise, whatever this says.
  std::vector<double> sigma_theta_rad;
  double sigma_theta(std::size_t k) const;  // NaN where there is none

  std::size_t size() const { return t_s.size(); }
  bool has_theta(std::size_t k) const;
  // Throws std::invalid_argument naming the problem (sizes, time order).
  void validate(bool need_rates) const;
};

// One estimator's wind at every input frame. NaN where the method has no
// estimate (a frame without a ball for the per-sample methods).
struct WindSeries {
  std::string method;  // equilibrium | dynamic | ekf | ekf_smoothed
  std::vector<std::int64_t> frame;
  std::vector<double> t_s;
  std::vector<double> wind_m_s;
  std::vector<double> sigma_m_s;  // 1σ uncertainty of wind_m_s
  // Method-specific diagnostics: `dynamic` the RMS equation residual over its
  // window (rad/s²), `ekf` the innovation (rad); NaN where there is none.
  std::vector<double> residual;
  std::vector<std::uint8_t> outlier;  // 1: flagged (dynamic residual, EKF gate)

  std::size_t size() const { return t_s.size(); }
  // A series of n rows copying frame and t_s from `h`, every value NaN.
  static WindSeries empty_like(const AngleHistory& h, std::string method);
};

}  // namespace windbob::estimate
