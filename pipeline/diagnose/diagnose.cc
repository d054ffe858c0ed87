#include "pipeline/diagnose/diagnose.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "pipeline/diagnose/turbulence.h"

namespace windbob::diagnose {

namespace {

using fit::GlobalParam;
constexpr double kDeg = 180 / std::numbers::pi;

struct ModelSpec {
  std::set<GlobalParam> free = {GlobalParam::cd};
  // The terms already added: held inside their domain and prior in refits.
  std::set<GlobalParam> bounded;
  std::vector<std::string> effects;
  bool buoyancy() const { return free.count(GlobalParam::of<model::AddedMass>()) > 0; }
};

class Workflow {
 public:
  Workflow(const std::vector<DiagnoseRun>& runs, const DiagnoseOptions& o) : runs_(runs), o_(o) {
    for (const DiagnoseRun& r : runs) {
      samples_.push_back(r.samples);
      phi_.push_back(r.phi_rad);
      // Training part: the first (1 − heldout_fraction) of the window.
      fit::RunSamples t = r.samples;
      const double cut = t.t_s.front() + (1 - o.heldout_fraction) * (t.t_s.back() - t.t_s.front());
      size_t n = 0;
      while (n < t.t_s.size() && t.t_s[n] <= cut) ++n;
      t.t_s.resize(n);
      t.theta_rad.resize(n);
      train_.push_back(std::move(t));
    }
  }

  fit::FitResult fit_model(const ModelSpec& m, const fit::FitResult* warm,
                           const std::vector<fit::RunSamples>& data) const {
    fit::FitOptions fo;
    fo.base = warm ? warm->params : o_.manifest;
    fo.base.terms.buoyancy = m.buoyancy();
    fo.time_scale = warm ? warm->time_scale : 1.0;
    fo.free_global = m.free;
    for (GlobalParam p : m.bounded)
      for (const Candidate& c : candidate_library())
        if (c.kind == CandidateKind::refit && c.global == p)
          fo.bounds[p] = fit_bounds(c, o_.manifest, o_.priors, o_.max_prior_sigmas);
    fo.max_step_s = o_.max_step_s;
    fo.num_threads = o_.num_threads;
    if (warm) {
      for (const auto& r : warm->runs) fo.initial_runs.push_back(r.values);
      fo.first_horizon_s = 1e9;  // warm start: no continuation needed
      fo.max_iterations_per_horizon = 100;
    }
    return fit::fit_trajectories(data, fo);
  }

  fit::FitResult fit_full(const ModelSpec& m, const fit::FitResult* warm) const {
    return fit_model(m, warm, samples_);
  }

  // RMS over the held-out ends of every run, predicted by a fit to the rest.
  double heldout_rms(const ModelSpec& m, const fit::FitResult& warm) const {
    const fit::FitResult f = fit_model(m, &warm, train_);
    double s = 0;
    long n = 0;
    for (size_t k = 0; k < samples_.size(); ++k) {
      const auto sim = fit::simulate_run(f.params, f.time_scale, f.runs[k].values, samples_[k].t_s,
                                         o_.max_step_s);
      for (size_t i = train_[k].t_s.size(); i < sim.size(); ++i) {
        const double d = samples_[k].theta_rad[i] - sim[i];
        s += d * d;
        ++n;
      }
    }
    return n > 0 ? std::sqrt(s / static_cast<double>(n)) : NAN;
  }

  const std::vector<fit::RunSamples>& samples() const { return samples_; }
  const std::vector<std::vector<double>>& phi() const { return phi_; }

 private:
  const std::vector<DiagnoseRun>& runs_;
  const DiagnoseOptions& o_;
  std::vector<fit::RunSamples> samples_, train_;
  std::vector<std::vector<double>> phi_;
};

double rss(const fit::FitResult& f) {
  double s = 0;
  for (const auto& r : f.runs)
    for (double x : r.residual_rad) s += x * x;
  return s;
}

double n_eff(const fit::FitResult& f) {
  double n = 0;
  for (const auto& r : f.runs)
    n += static_cast<double>(r.residual_rad.size()) / correlation_length(r.residual_rad);
  return n;
}

std::vector<RunGap> gaps(const fit::FitResult& before, const fit::FitResult* after) {
  std::vector<RunGap> g;
  for (size_t k = 0; k < before.runs.size(); ++k)
    g.push_back({before.runs[k].run_id, before.runs[k].rms_rad,
                 after ? after->runs[k].rms_rad : before.runs[k].rms_rad});
  return g;
}

// The disagreement numbers that bear on a candidate, as one clause.
std::string evidence(const Candidate& c, const Disagreement& d) {
  std::string s;
  for (const RunMetrics& m : d.runs) {
    if (m.wind_run) continue;
    const auto& p = m.period_shift;
    const auto& a = m.amplitude_shift;
    s += "free swing " + m.run_id + ": period " + fmt::format("{:+.2f}", 100 * p[0]) + "/" +
         fmt::format("{:+.2f}", 100 * p[1]) + "/" + fmt::format("{:+.2f}", 100 * p[2]) +
         " % vs model (early/middle/late), amplitude " + fmt::format("{:+.1f}", 100 * a[0]) + "/" +
         fmt::format("{:+.1f}", 100 * a[1]) + "/" + fmt::format("{:+.1f}", 100 * a[2]) + " %";
    break;
  }
  double worst = 0;
  const RunMetrics* w = nullptr;
  for (const RunMetrics& m : d.runs)
    if (m.wind_run && m.rms_rad > worst) worst = m.rms_rad, w = &m;
  if (w) {
    if (!s.empty()) s += "; ";
    s += "worst wind run " + w->run_id + " (W " + fmt::format("{:.2f}", w->wind_m_s) +
         " m/s): RMS " + fmt::format("{:.4f}", w->rms_rad * kDeg) + "°, period " +
         fmt::format("{:+.2f}", 100 * w->period_shift[0]) + " %, with/against-wind asymmetry " +
         fmt::format("{:+.4f}", w->asymmetry_rad * kDeg) + "°";
  }
  (void)c;
  return s;
}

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
         fmt::format(", {:.4f}° = {:.1f}× its floor", m.rms_rad * kDeg, m.rms_rad / m.noise_rad);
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
      s += fmt::format(", with/against-wind asymmetry {:+.4f}°", m.asymmetry_rad * kDeg);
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

Diagnosis diagnose(const std::vector<DiagnoseRun>& runs, const DiagnoseOptions& o) {
  if (runs.empty()) throw std::invalid_argument("diagnose: no runs");
  Workflow wf(runs, o);
  Diagnosis out;

  std::vector<const Candidate*> library;
  for (const Candidate& c : candidate_library())
    if (o.effects.empty() || std::count(o.effects.begin(), o.effects.end(), c.effect))
      library.push_back(&c);

  ModelSpec model;
  fit::FitResult current = wf.fit_full(model, nullptr);
  out.base_fit = current;
  double heldout_current = wf.heldout_rms(model, current);
  std::set<std::string> added;
  bool model_changed = true;
  struct Refit {
    CandidateOutcome row;
    fit::FitResult fit;
    Admissibility admissibility;
    double delta_bic = 0;
    bool significant = false;
    std::string not_significant;  // which test failed
  };
  std::vector<Refit> cached_refits;

  for (int step = 1; step <= o.max_steps; ++step) {
    DiagnoseStep st;
    st.step = step;
    st.before = measure_disagreement(current, wf.samples(), wf.phi());
    const double rss0 = rss(current);
    const double n_total = static_cast<double>(current.n_samples);
    const double noise2 = st.before.noise_rad * st.before.noise_rad;
    const double excess0 = rss0 - n_total * noise2;

    // Deterministic candidates: refit with one more free parameter.
    // The refits only change when the planar model did (not after naming an
    // effect seen outside it): then the previous step's are reused.
    if (model_changed) cached_refits.clear();
    std::vector<Refit>& refits = cached_refits;
    for (const Candidate* c : library) {
      if (!model_changed) break;
      if (c->kind != CandidateKind::refit || added.count(c->effect)) continue;
      ModelSpec m = model;
      m.free.insert(c->global);
      Refit r;
      // The candidate's own parameter is fitted without bounds, so the verdict
      // can say which value the data ask for; one outside its domain would sit
      // at the bound, explain nothing, and be rejected either way.
      r.fit = wf.fit_full(m, &current);
      CandidateOutcome& row = r.row;
      row.step = step;
      row.effect = c->effect;
      row.parameter = c->parameter;
      const fit::Estimate* e = r.fit.find(fit::name(c->global));
      row.value = effect_magnitude(*c, e->value, o.manifest);
      const double ne = n_eff(r.fit);
      // The solver's σ treats every sample as independent; the residual of
      // video angles is correlated over many frames (tracking error, unmodelled
      // motion): scale by √(N / N_eff). What the fit holds fixed adds its own.
      row.sigma = std::hypot(std::abs(effect_magnitude_slope(*c, e->value)) * e->sigma *
                                 std::sqrt(n_total / std::max(ne, 1.0)),
                             systematic_sigma(*c, row.value, o.manifest, o.priors));
      row.rms_before_rad = current.residual_rms_rad;
      row.rms_after_rad = r.fit.residual_rms_rad;
      const double rss1 = rss(r.fit);
      r.admissibility = c->domain_on_fitted
                            ? judge(*c, e->value, e->sigma * std::sqrt(n_total / std::max(ne, 1.0)),
                                    o.priors, o.max_prior_sigmas)
                            : judge(*c, row.value, row.sigma, o.priors, o.max_prior_sigmas);
      r.delta_bic = ne * std::log(rss1 / rss0) + std::log(ne);
      row.prior_penalty = r.admissibility.prior_penalty;
      row.score = r.delta_bic + row.prior_penalty;
      row.explained = excess0 > 0 ? (rss0 - rss1) / excess0 : 0.0;
      row.heldout_rms_before_rad = heldout_current;
      std::string& why = r.not_significant;
      if (!(row.score < -o.bic_threshold))
        why = fmt::format("score {:.1f} not below -{:g}", row.score, o.bic_threshold);
      else if (row.explained < o.min_explained)
        why = fmt::format("explains less than {:.0f} % of the excess", 100 * o.min_explained);
      // Held-out prediction only for admissible candidates that pass the in-sample tests.
      if (r.admissibility.admissible() && why.empty()) {
        row.heldout_rms_after_rad = wf.heldout_rms(m, r.fit);
        if (!(std::isfinite(row.heldout_rms_after_rad) &&
              row.heldout_rms_after_rad < (1 - o.min_heldout_gain) * heldout_current))
          why = fmt::format("held-out RMS not down by {:.0f} %", 100 * o.min_heldout_gain);
      }
      r.significant = r.admissibility.admissible() && why.empty();
      row.runs = gaps(current, &r.fit);
      refits.push_back(std::move(r));
    }
    model_changed = false;

    // The best admissible significant candidate, and those within the margin of
    // its score: the data cannot tell them apart.
    const Refit* best = nullptr;
    for (const Refit& r : refits)
      if (r.significant && (!best || r.row.score < best->row.score)) best = &r;
    std::vector<const Refit*> group;
    if (best)
      for (const Refit& r : refits)
        if (r.significant && r.row.score <= best->row.score + o.ambiguity_margin)
          group.push_back(&r);
    const std::string ev =
        evidence(*find_candidate(best ? best->row.effect : "turbulence"), st.before);
    for (Refit& r : refits) {
      CandidateOutcome row = r.row;
      row.step = step;
      const bool in_group = std::find(group.begin(), group.end(), &r) != group.end();
      const std::string prior =
          row.prior_penalty > 0
              ? fmt::format(" + prior {:.1f} = score {:.1f}", row.prior_penalty, row.score)
              : "";
      const std::string head = fmt::format(
          "{} = {:.4g} ± {:.2g}; RMS {:.4f}° → {:.4f}°, explains {:.0f} % of the excess over the "
          "noise floor, "
          "ΔBIC {:.1f}{}, held-out RMS {:.4f}° → {}",
          row.parameter, row.value, row.sigma, row.rms_before_rad * kDeg, row.rms_after_rad * kDeg,
          100 * row.explained, r.delta_bic, prior, row.heldout_rms_before_rad * kDeg,
          std::isfinite(row.heldout_rms_after_rad)
              ? fmt::format("{:.4f}°", row.heldout_rms_after_rad * kDeg)
              : std::string("not predicted"));
      if (!r.admissibility.admissible()) {
        row.verdict = "rejected";
        row.message = r.admissibility.why + " — " + head;
      } else if (!in_group) {
        row.verdict = "rejected";
        row.message =
            head +
            (r.significant
                 ? fmt::format(" (significant, but its score is {:.1f} above {}'s: "
                               "clearly worse, beyond the margin of {:g})",
                               row.score - best->row.score, best->row.effect, o.ambiguity_margin)
                 : " (not significant: " + r.not_significant + ")");
      } else if (group.size() == 1) {
        row.verdict = "added";
        row.message = ev + " → " + row.effect + " (acts on " + find_candidate(row.effect)->acts_on +
                      "): " + head;
      } else {
        row.verdict = "ambiguous";
        std::string others;
        for (const Refit* g : group)
          if (g != &r) {
            others += (others.empty() ? "" : "; ") + g->row.effect + ": " +
                      separating_experiment(row.effect, g->row.effect);
          }
        row.message =
            ev + " → " + row.effect +
            fmt::format(
                " explains the data as well as its look-alike(s) (scores within {:g} of the "
                "best, {}): ",
                o.ambiguity_margin, best->row.effect) +
            head + ". To separate: " + others;
      }
      st.candidates.push_back(row);
    }

    if (best) {
      // Add the winner (the best of an ambiguous group) and go on.
      const Candidate* c = find_candidate(best->row.effect);
      model.free.insert(c->global);
      model.bounded.insert(c->global);
      model.effects.push_back(c->effect);
      added.insert(c->effect);
      st.added.push_back(c->effect);
      out.named.push_back(c->effect);
      for (const Refit* g : group)
        if (g != best) added.insert(g->row.effect);  // look-alikes are not tried again
      if (group.size() > 1)
        for (const Refit* g : group)
          for (const fit::RunFitResult& rr : g->fit.runs)
            st.look_alike_winds_m_s[g->row.effect][rr.run_id] =
                rr.values[static_cast<int>(fit::RunParam::wind)];
      current = best->fit;
      heldout_current = best->row.heldout_rms_after_rad;
      model_changed = true;
      out.steps.push_back(std::move(st));
      continue;
    }

    // No deterministic term left: effects seen outside the planar residual.
    CandidateOutcome extra;
    bool named_extra = false;
    for (const Candidate* c : library) {
      if (c->kind == CandidateKind::refit || added.count(c->effect)) continue;
      CandidateOutcome row;
      row.step = step;
      row.effect = c->effect;
      row.parameter = c->parameter;
      row.rms_before_rad = row.rms_after_rad = current.residual_rms_rad;
      row.runs = gaps(current, nullptr);
      bool significant = false;
      if (c->kind == CandidateKind::out_of_plane) {
        // φ from video is biased run by run (a small deflection leaves the
        // azimuth ill-conditioned), not just noisy sample by sample: each run
        // counts with its per-sample scatter as its error (not divided by √n), and
        // σ is the larger of that and the runs' weighted scatter.
        double sw = 0, sw2 = 0, swx = 0;
        long runs_with_phi = 0;
        for (const RunMetrics& m : st.before.runs) {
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
          for (const RunMetrics& m : st.before.runs)
            if (m.wind_run && m.phi_mean_rad && m.n_phi >= 20)
              scatter += std::pow(*m.phi_mean_rad - mean, 2) /
                         std::pow(std::max(*m.phi_noise_rad, 1e-6), 2);
          const double n_runs = sw * sw / sw2;  // effective number of runs
          const double se_runs = n_runs > 1.05 ? std::sqrt(scatter / sw / (n_runs - 1)) : 0;
          const double sigma = std::max(1 / std::sqrt(sw), se_runs);
          row.value = mean * kDeg;
          row.sigma = sigma * kDeg;
          row.score = -std::abs(mean) / sigma;
          significant =
              std::abs(mean) >= o.phi_sigmas * sigma && std::abs(mean) >= o.min_azimuth_rad;
          row.message = "the ball hangs out of the camera's plane in steady wind: azimuth φ = " +
                        fmt::format("{:.2f}", row.value) + " ± " +
                        fmt::format("{:.2f}", row.sigma) + "° over " +
                        std::to_string(runs_with_phi) + " wind run(s)";
        }
      } else {  // turbulence
        double var = 0, noise = 0, corr = 0;
        std::vector<GustEstimate> gusts;
        std::vector<double> stat_rel;  // relative sampling error of each run's intensity
        std::string per_run;
        for (size_t k = 0; k < st.before.runs.size(); ++k) {
          const RunMetrics& m = st.before.runs[k];
          if (!m.wind_run) continue;
          const auto& res = current.runs[k].residual_rad;
          const size_t h = res.size() / 2;
          std::vector<double> t(wf.samples()[k].t_s.begin() + static_cast<long>(h),
                                wf.samples()[k].t_s.end());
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
              "; weighted by the runs' response to gusts): " + fmt::format("{:.3f}", row.value) +
              " ± " + fmt::format("{:.3f}", row.sigma) +
              " (a stochastic forcing: it does not shrink a deterministic residual)";
        }
      }
      row.verdict = "rejected";
      if (significant && !named_extra) {
        row.verdict = "added";
        named_extra = true;
        added.insert(row.effect);
        st.added.push_back(row.effect);
        out.named.push_back(row.effect);
        model.effects.push_back(row.effect);
      } else if (!significant) {
        row.message += " (not significant)";
      }
      st.candidates.push_back(row);
    }
    if (named_extra) {
      out.steps.push_back(std::move(st));
      continue;
    }
    // The ending: at the noise floor, or the named stochastic forcing left, or
    // a residual nothing in the library explains.
    CandidateOutcome none;
    none.step = step;
    none.effect = "none";
    none.rms_before_rad = none.rms_after_rad = current.residual_rms_rad;
    const double floor_rad = st.before.noise_rad;
    const double ratio = floor_rad > 0 ? current.residual_rms_rad / floor_rad : INFINITY;
    const std::string numbers =
        fmt::format("residual {:.4f}° = {:.1f}× the noise floor {:.4f}°",
                    current.residual_rms_rad * kDeg, ratio, floor_rad * kDeg);
    if (added.count("turbulence")) {
      none.verdict = "none";
      none.message = "no candidate is significant: what is left is the named stochastic forcing (" +
                     numbers + ")";
    } else if (ratio > o.unexplained_ratio) {
      none.verdict = "unexplained";
      none.message = "unexplained: " + numbers + "; " +
                     unexplained_signature(st.before, current.params, o.unexplained_ratio);
    } else {
      none.verdict = "none";
      none.message =
          "no candidate is significant: the model explains the data to its noise floor (" +
          numbers + ")";
    }
    none.runs = gaps(current, nullptr);
    st.candidates.push_back(none);
    out.steps.push_back(std::move(st));
    break;
  }

  out.final_fit = current;
  out.model = {"base"};
  for (const auto& e : model.effects) out.model.push_back(e);
  // The report.
  std::string& s = out.summary;
  s += "base model: C_d = " + fmt::format("{:.4f}", out.base_fit.params.drag_coefficient) +
       ", residual RMS " + fmt::format("{:.4f}", out.base_fit.residual_rms_rad * kDeg) + "°\n";
  for (const DiagnoseStep& st : out.steps) {
    s += "step " + std::to_string(st.step) + ": " + st.before.summary();
    for (const CandidateOutcome& c : st.candidates)
      if (c.verdict != "rejected")
        s += "  [" + c.verdict + "] " + c.effect + ": " + c.message + "\n";
  }
  s += "final model: ";
  for (size_t i = 0; i < out.model.size(); ++i) s += (i ? " + " : "") + out.model[i];
  s += ", residual RMS " + fmt::format("{:.4f}", out.final_fit.residual_rms_rad * kDeg) + "°\n";
  return out;
}

}  // namespace windbob::diagnose
