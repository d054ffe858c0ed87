#include "pipeline/diagnose/outside_plane.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <string>

#include "pipeline/core/units.h"
#include "pipeline/diagnose/turbulence.h"

namespace windbob::diagnose {

bool out_of_plane_evidence(const Disagreement& before, const DiagnoseOptions& o,
                           CandidateOutcome& row) {
  bool significant = false;
  // φ from video is biased run by run (a small deflection leaves the
  // azimuth ill-conditioned), not just noisy sample by sample: each run
  // counts with its per-sample scatter as its error (not divided by √n), and
  // σ is the larger of that and the runs' weighted scatter.
  double sw = 0, sw2 = 0, swx = 0;
  long runs_with_phi = 0;
  for (const RunMetrics& m : before.runs) {
    if (!m.wind_run || !m.phi_mean_rad || m.n_phi < 20) continue;
    const double se = std::max(*m.phi_noise_rad, 1e-6);
    sw += 1 / (se * se);
    sw2 += 1 / std::pow(se, 4);
    swx += *m.phi_mean_rad / (se * se);
    ++runs_with_phi;
  }
  if (runs_with_phi == 0) {
    row.message = "no out-of-plane angle measured in any wind run";
  } else {
    const double mean = swx / sw;
    double scatter = 0;
    for (const RunMetrics& m : before.runs)
      if (m.wind_run && m.phi_mean_rad && m.n_phi >= 20)
        scatter +=
            std::pow(*m.phi_mean_rad - mean, 2) / std::pow(std::max(*m.phi_noise_rad, 1e-6), 2);
    const double n_runs = sw * sw / sw2;  // effective number of runs
    const double se_runs = n_runs > 1.05 ? std::sqrt(scatter / sw / (n_runs - 1)) : 0;
    const double sigma = std::max(1 / std::sqrt(sw), se_runs);
    row.value = mean * kDegPerRad;
    row.sigma = sigma * kDegPerRad;
    row.score = -std::abs(mean) / sigma;
    significant = std::abs(mean) >= o.phi_sigmas * sigma && std::abs(mean) >= o.min_azimuth_rad;
    row.message = "the ball hangs out of the camera's plane in steady wind: azimuth φ = " +
                  fmt::format("{:.2f}", row.value) + " ± " + fmt::format("{:.2f}", row.sigma) +
                  "° over " + std::to_string(runs_with_phi) + " wind run(s)";
  }
  return significant;
}

bool turbulence_evidence(const Disagreement& before, const fit::FitResult& current,
                         const std::vector<fit::RunSamples>& samples, const DiagnoseOptions& o,
                         CandidateOutcome& row) {
  bool significant = false;
  double var = 0, noise = 0, corr = 0;
  std::vector<GustEstimate> gusts;
  std::vector<double> stat_rel;  // relative sampling error of each run's intensity
  std::string per_run;
  for (size_t k = 0; k < before.runs.size(); ++k) {
    const RunMetrics& m = before.runs[k];
    if (!m.wind_run) continue;
    const auto& res = current.runs[k].residual_rad;
    const size_t h = res.size() / 2;
    std::vector<double> t(samples[k].t_s.begin() + static_cast<long>(h), samples[k].t_s.end());
    std::vector<double> r(res.begin() + static_cast<long>(h), res.end());
    double v = 0;
    for (double x : r) v += x * x;
    var += v;
    noise += m.noise_rad * m.noise_rad * static_cast<double>(r.size());
    corr += correlation_length(r);
    gusts.push_back(estimate_gusts(current.params, m.wind_m_s, t, r, m.noise_rad));
    // Sampling error of a variance from n / correlation independent samples.
    stat_rel.push_back(std::sqrt(0.5 * correlation_length(r) /
                                 static_cast<double>(std::max<size_t>(r.size(), 1))));
    per_run += (per_run.empty() ? "" : ", ") + m.run_id + " " +
               fmt::format("{:.3f}", gusts.back().intensity);
  }
  if (gusts.empty()) {
    row.message = "no wind run to look for gusts in";
  } else {
    const double ratio = noise > 0 ? var / noise : 0;
    corr /= static_cast<double>(gusts.size());
    // The campaign's intensity: the runs weighted by how strongly they feel
    // gusts (residual power ∝ (gain·I)², so weight gain⁴). A tracking error
    // of fixed size reads as a large intensity in gentle wind, where the ball
    // hardly answers a gust, and as a small one in strong wind.
    double sw = 0, sw2 = 0, swi2 = 0;
    for (const GustEstimate& g : gusts) {
      const double w = std::pow(g.gain_rad, 4);
      sw += w, sw2 += w * w, swi2 += w * g.intensity * g.intensity;
    }
    row.value = sw > 0 ? std::sqrt(swi2 / sw) : 0;
    double sd = 0;
    for (const GustEstimate& g : gusts)
      sd += std::pow(g.gain_rad, 4) * std::pow(g.intensity - row.value, 2);
    const double n_runs = sw > 0 ? sw * sw / sw2 : 0;  // effective number of runs
    double stat = 0;
    for (size_t k = 0; k < gusts.size(); ++k)
      stat += std::pow(std::pow(gusts[k].gain_rad, 4) * stat_rel[k] * gusts[k].intensity, 2);
    stat = sw > 0 ? std::sqrt(stat) / sw : NAN;
    // The larger of the runs' scatter and their sampling error (runs of one
    // campaign may share a gust history and agree better than chance).
    row.sigma = std::max(n_runs > 1.05 ? std::sqrt(sd / sw / (n_runs - 1)) : 0.0, stat);
    row.score = -ratio;
    significant =
        ratio >= o.turbulence_variance_ratio && corr > 3 && row.value >= o.min_gust_intensity;
    row.message =
        "settled wind runs keep moving: residual variance " + fmt::format("{:.1f}", ratio) +
        "× the measurement noise, correlated over " + fmt::format("{:.0f}", corr) +
        " samples; gust intensity from the residual spectrum over the pendulum's "
        "response (per run " +
        per_run +
        "; weighted by the runs' response to gusts): " + fmt::format("{:.3f}", row.value) + " ± " +
        fmt::format("{:.3f}", row.sigma) +
        " (a stochastic forcing: it does not shrink a deterministic residual)";
  }
  return significant;
}

}  // namespace windbob::diagnose
