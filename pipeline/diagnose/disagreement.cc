#include "pipeline/diagnose/disagreement.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "pipeline/signal/noise_floor.h"

namespace windbob::diagnose {

double residual_noise_rad(const std::vector<double>& r) {
  return signal::fourth_difference_sigma(r);
}

double correlation_length(const std::vector<double>& r) {
  const size_t n = r.size();
  if (n < 10) return 1;
  double mean = 0;
  for (double x : r) mean += x;
  mean /= static_cast<double>(n);
  double c0 = 0;
  for (double x : r) c0 += (x - mean) * (x - mean);
  if (c0 <= 0) return 1;
  double tau = 1;
  for (size_t k = 1; k < std::min<size_t>(n / 4, 300); ++k) {
    double ck = 0;
    for (size_t i = k; i < n; ++i) ck += (r[i] - mean) * (r[i - k] - mean);
    const double rho = ck / c0;
    if (rho < 0.05) break;
    tau += 2 * rho;
  }
  return tau;
}

namespace {

// Regression of the residual on −θ̇·(1, t) and (θ − θ̄), (1) over [i0, i1).
void shifts(const std::vector<double>& t, const std::vector<double>& model,
            const std::vector<double>& resid, size_t i0, size_t i1, double mean, double* period,
            double* amplitude) {
  if (i1 < i0 + 20) return;
  const int m = static_cast<int>(i1 - i0);
  Eigen::MatrixXd A(m, 4);
  Eigen::VectorXd b(m);
  const double tm = 0.5 * (t[i0] + t[i1 - 1]);
  double motion = 0;
  for (int j = 0; j < m; ++j) {
    const size_t i = i0 + static_cast<size_t>(j);
    const size_t a = i == 0 ? 0 : i - 1, c = std::min(i + 1, t.size() - 1);
    const double rate = (model[c] - model[a]) / (t[c] - t[a]);
    A(j, 0) = -rate;
    A(j, 1) = -rate * (t[i] - tm);
    A(j, 2) = model[i] - mean;
    A(j, 3) = 1;
    b(j) = resid[i];
    motion += (model[i] - mean) * (model[i] - mean);
  }
  if (std::sqrt(motion / m) < 1e-3) return;  // < 0.06°: no swing to measure
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
  // δt(t) = x0 + x1 (t − tm): the data lag grows at x1 seconds per second.
  *period = x(1);
  *amplitude = x(2);
}

}  // namespace

Disagreement measure_disagreement(const fit::FitResult& f, const std::vector<fit::RunSamples>& runs,
                                  const std::vector<std::vector<double>>& phi) {
  Disagreement d;
  double sum_sq = 0, sum_noise = 0;
  long total = 0;
  const double f0_hz =
      std::sqrt(f.params.gravity_m_s2 / f.params.length_m) / (2 * std::numbers::pi);
  for (size_t k = 0; k < runs.size(); ++k) {
    const fit::RunSamples& run = runs[k];
    const fit::RunFitResult& rf = f.runs[k];
    RunMetrics m;
    m.run_id = run.run_id;
    m.wind_run = run.wind_run;
    m.wind_m_s = rf.values[static_cast<int>(fit::RunParam::wind)];
    const std::vector<double>& r = rf.residual_rad;
    const size_t n = r.size();
    m.n = static_cast<long>(n);
    m.rms_rad = rf.rms_rad;
    m.noise_rad = residual_noise_rad(r);
    m.correlation_len = correlation_length(r);
    std::vector<double> model(n);
    for (size_t i = 0; i < n; ++i) model[i] = run.theta_rad[i] - r[i];
    double mean = 0;
    if (run.wind_run) {
      for (size_t i = n / 2; i < n; ++i) mean += model[i];
      mean /= static_cast<double>(n - n / 2);
    }
    for (int third = 0; third < 3; ++third)
      shifts(run.t_s, model, r, n * third / 3, n * (third + 1) / 3, mean, &m.period_shift[third],
             &m.amplitude_shift[third]);
    if (run.wind_run) {
      double up = 0, down = 0;
      long nu = 0, nd = 0;
      for (size_t i = 1; i + 1 < n; ++i) {
        const double rate = model[i + 1] - model[i - 1];
        if (std::abs(rate) < 1e-5) continue;
        (rate > 0 ? down : up) += r[i];
        ++(rate > 0 ? nd : nu);
      }
      if (nu > 10 && nd > 10) m.asymmetry_rad = down / nd - up / nu;
      double late = 0;
      for (size_t i = n / 2; i < n; ++i) late += r[i] * r[i];
      late /= static_cast<double>(n - n / 2);
      if (m.noise_rad > 0)
        m.late_excess = (late - m.noise_rad * m.noise_rad) / (m.noise_rad * m.noise_rad);
    }
    // Residual periodogram on the sample times (missing frames allowed).
    {
      double total_power = 0, best = 0, best_f = NAN, low = 0;
      const double span = run.t_s.back() - run.t_s.front();
      const double df = 1.0 / std::max(span, 1.0);
      std::vector<double> power;
      for (double fr = df; fr <= 5.0; fr += df) {
        std::complex<double> s = 0;
        for (size_t i = 0; i < n; ++i)
          s += r[i] * std::polar(1.0, -2 * std::numbers::pi * fr * run.t_s[i]);
        const double p = std::norm(s);
        power.push_back(p);
        total_power += p;
        if (fr < 0.5 * f0_hz) low += p;
        if (p > best) best = p, best_f = fr;
      }
      if (total_power > 0) {
        m.spectrum_peak_hz = best_f;
        const long ib = std::lround(best_f / df) - 1;
        double around = 0;
        for (long i = std::max(0L, ib - 2);
             i <= std::min<long>(static_cast<long>(power.size()) - 1, ib + 2); ++i)
          around += power[static_cast<size_t>(i)];
        m.spectrum_peak_fraction = around / total_power;
        m.low_frequency_fraction = low / total_power;
      }
    }
    if (k < phi.size() && !phi[k].empty()) {
      // Settled part of the window, where the azimuth is defined (θ away from 0).
      std::vector<double> ph;
      for (size_t i = n / 2; i < std::min(n, phi[k].size()); ++i)
        if (std::abs(run.theta_rad[i]) > 3 * std::numbers::pi / 180 && std::isfinite(phi[k][i]))
          ph.push_back(phi[k][i]);
      if (ph.size() > 20) {
        double s = 0;
        for (double x : ph) s += x;
        m.phi_mean_rad = s / static_cast<double>(ph.size());
        m.phi_noise_rad = residual_noise_rad(ph);
        m.n_phi = static_cast<long>(ph.size());
      }
    }
    sum_sq += m.rms_rad * m.rms_rad * static_cast<double>(n);
    sum_noise += m.noise_rad * m.noise_rad * static_cast<double>(n);
    d.n_eff += static_cast<double>(n) / m.correlation_len;
    total += static_cast<long>(n);
    d.runs.push_back(m);
  }
  d.rms_rad = std::sqrt(sum_sq / static_cast<double>(total));
  d.noise_rad = std::sqrt(sum_noise / static_cast<double>(total));
  return d;
}

std::string Disagreement::summary() const {
  std::string s;
  const double deg = 180 / std::numbers::pi;
  s += fmt::format("pooled residual RMS {:.4f}° (noise floor {:.4f}°, N_eff {:.0f})\n",
                   rms_rad * deg, noise_rad * deg, n_eff);
  for (const RunMetrics& m : runs) {
    s += fmt::format(
        "{}{}: RMS {:.4f}° (noise {:.4f}°), period shift {:+.2f}/{:+.2f}/{:+.2f} %, amplitude "
        "shift {:+.1f}/{:+.1f}/{:+.1f} %, residual peak {:.2f} Hz ({:.0f} %)",
        m.run_id, m.wind_run ? " (wind)" : "", m.rms_rad * deg, m.noise_rad * deg,
        100 * m.period_shift[0], 100 * m.period_shift[1], 100 * m.period_shift[2],
        100 * m.amplitude_shift[0], 100 * m.amplitude_shift[1], 100 * m.amplitude_shift[2],
        m.spectrum_peak_hz, 100 * m.spectrum_peak_fraction);
    if (m.wind_run) {
      s += fmt::format(", W {:.2f} m/s, with/against-wind asymmetry {:+.4f}°, late excess {:.1f}",
                       m.wind_m_s, m.asymmetry_rad * deg, m.late_excess);
    }
    if (m.phi_mean_rad) {
      s += fmt::format(", φ {:.2f}°", *m.phi_mean_rad * deg);
    }
    s += '\n';
  }
  return s;
}

}  // namespace windbob::diagnose
