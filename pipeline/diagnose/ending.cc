#include "pipeline/diagnose/ending.h"

#include <fmt/format.h>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "pipeline/core/units.h"

namespace windbob::diagnose {

namespace {

// Where a residual no candidate explains lives (which runs, what shape), and
// what kind of term would make it: the ending's message.
std::string unexplained_signature(const Disagreement& d, const model::ParamsD& params,
                                  double ratio_limit) {
  const double f0_hz = std::sqrt(params.gravity_m_s2 / params.length_m) / (2 * std::numbers::pi);
  std::vector<const RunMetrics*> carriers;
  for (const RunMetrics& m : d.runs)
    if (m.noise_rad > 0 && m.rms_rad > ratio_limit * m.noise_rad) carriers.push_back(&m);
  if (carriers.empty())
    return "spread thinly over every run (none alone is above " + fmt::format("{:g}", ratio_limit) +
           "× its floor): look for a slow error common to all runs (tracking, camera)";
  std::string s = "carried by ";
  bool free_swing = false, wind = false, line_off_pendulum = false, slow = false, decay = false;
  double line_hz = NAN;
  for (size_t i = 0; i < carriers.size(); ++i) {
    const RunMetrics& m = *carriers[i];
    s += (i ? "; " : "") + m.run_id +
         (m.wind_run ? fmt::format(" (wind {:.2f} m/s", m.wind_m_s) : std::string(" (free swing")) +
         fmt::format(", {:.4f}° = {:.1f}× its floor", m.rms_rad * kDegPerRad,
                     m.rms_rad / m.noise_rad);
    (m.wind_run ? wind : free_swing) = true;
    if (std::isfinite(m.spectrum_peak_fraction) && m.spectrum_peak_fraction >= 0.3) {
      // Swings at large amplitude run slower than f0: a band, not a point.
      const double rel = m.spectrum_peak_hz / f0_hz;
      const bool pendulum =
          (rel > 0.75 && rel < 1.15) || (rel > 1.8 && rel < 2.2) || (rel > 2.7 && rel < 3.3);
      s += fmt::format(", a line at {:.1f} Hz with {:.0f} % of its residual power{}",
                       m.spectrum_peak_hz, 100 * m.spectrum_peak_fraction,
                       pendulum ? " (the swing's own frequency or a harmonic)"
                                : fmt::format(" (not the pendulum's {:.2f} Hz)", f0_hz));
      if (!pendulum) line_off_pendulum = true, line_hz = m.spectrum_peak_hz;
    }
    if (std::isfinite(m.low_frequency_fraction) && m.low_frequency_fraction >= 0.5) {
      s += fmt::format(", {:.0f} % of it below half the pendulum frequency",
                       100 * m.low_frequency_fraction);
      slow = true;
    }
    if (!m.wind_run && std::isfinite(m.amplitude_shift[0]) && std::isfinite(m.amplitude_shift[2])) {
      s += fmt::format(", amplitude {:+.1f}/{:+.1f}/{:+.1f} % vs model (early/middle/late)",
                       100 * m.amplitude_shift[0], 100 * m.amplitude_shift[1],
                       100 * m.amplitude_shift[2]);
      // The decay is wrong in a way that changes over the swing.
      decay = decay || std::abs(m.amplitude_shift[2] - m.amplitude_shift[0]) > 0.01;
    }
    if (m.wind_run && std::isfinite(m.asymmetry_rad))
      s += fmt::format(", with/against-wind asymmetry {:+.4f}°", m.asymmetry_rad * kDegPerRad);
    s += ")";
  }
  // Does it grow with the wind?
  bool grows_with_wind = false;
  {
    const RunMetrics *lo = nullptr, *hi = nullptr;
    for (const RunMetrics& m : d.runs)
      if (m.wind_run && m.noise_rad > 0) {
        if (!lo || m.wind_m_s < lo->wind_m_s) lo = &m;
        if (!hi || m.wind_m_s > hi->wind_m_s) hi = &m;
      }
    grows_with_wind =
        lo && hi && lo != hi && hi->rms_rad / hi->noise_rad > 1.5 * (lo->rms_rad / lo->noise_rad);
    if (grows_with_wind) s += "; it grows with the wind speed";
  }
  std::string kind;
  if (line_off_pendulum)
    kind = fmt::format(
        "a periodic disturbance at {:.1f} Hz that the pendulum's equations do not make: look for a "
        "vibrating stand or camera, or a periodic tracking error, before adding physics",
        line_hz);
  else if (grows_with_wind || (free_swing && decay))
    kind =
        "a drag that depends on speed differently from the library's terms: try a "
        "Reynolds-dependent C_d "
        "curve (the standard sphere drag curve, not a single power law)";
  else if (wind && slow)
    kind = "slow motion in steady wind: an unsteady blower or gusts (a stochastic forcing)";
  else if (free_swing && !wind)
    kind = "a term acting on the free swing alone: a loss or restoring force outside the library";
  else
    kind = "a term outside the library";
  return s + ". What would fit it: " + kind;
}

}  // namespace

CandidateOutcome ending_row(const fit::FitResult& current, const Disagreement& before,
                            bool turbulence_named, const DiagnoseOptions& o) {
  CandidateOutcome none;
  none.effect = "none";
  none.rms_before_rad = none.rms_after_rad = current.residual_rms_rad;
  const double floor_rad = before.noise_rad;
  const double ratio = floor_rad > 0 ? current.residual_rms_rad / floor_rad : INFINITY;
  const std::string numbers =
      fmt::format("residual {:.4f}° = {:.1f}× the noise floor {:.4f}°",
                  current.residual_rms_rad * kDegPerRad, ratio, floor_rad * kDegPerRad);
  if (turbulence_named) {
    none.verdict = "none";
    none.message = "no candidate is significant: what is left is the named stochastic forcing (" +
                   numbers + ")";
  } else if (ratio > o.unexplained_ratio) {
    none.verdict = "unexplained";
    none.message = "unexplained: " + numbers + "; " +
                   unexplained_signature(before, current.params, o.unexplained_ratio);
  } else {
    none.verdict = "none";
    none.message = "no candidate is significant: the model explains the data to its noise floor (" +
                   numbers + ")";
  }
  return none;
}

}  // namespace windbob::diagnose
