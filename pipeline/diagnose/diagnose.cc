#include "pipeline/diagnose/diagnose.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "pipeline/core/units.h"
#include "pipeline/diagnose/ending.h"
#include "pipeline/diagnose/outside_plane.h"

namespace windbob::diagnose {

namespace {

using fit::GlobalParam;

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
         " m/s): RMS " + fmt::format("{:.4f}", w->rms_rad * kDegPerRad) + "°, period " +
         fmt::format("{:+.2f}", 100 * w->period_shift[0]) + " %, with/against-wind asymmetry " +
         fmt::format("{:+.4f}", w->asymmetry_rad * kDegPerRad) + "°";
  }
  (void)c;
  return s;
}

// What a refit candidate came to: its row (verdict and message not yet
// given), the fit, and why it is or is not admissible and significant.
struct Refit {
  CandidateOutcome row;
  fit::FitResult fit;
  Admissibility admissibility;
  double delta_bic = 0;
  bool significant = false;
  std::string not_significant;  // which test failed
};

// What a step's refits are measured against: the current fit's residual sum of
// squares, sample count, excess over the noise floor and held-out RMS.
struct StepBase {
  int step = 0;
  double rss0 = 0, n_total = 0, excess0 = 0, heldout_rms_rad = NAN;
};

// Refits the current model with the candidate's parameter free (without
// bounds, so the verdict can say which value the data ask for; one outside its
// domain would sit at the bound, explain nothing, and be rejected either way),
// then judges the value and the fit's gain.
Refit refit_candidate(const Workflow& wf, const Candidate& c, const ModelSpec& model,
                      const fit::FitResult& current, const StepBase& base,
                      const DiagnoseOptions& o) {
  ModelSpec m = model;
  m.free.insert(c.global);
  Refit r;
  r.fit = wf.fit_full(m, &current);
  CandidateOutcome& row = r.row;
  row.step = base.step;
  row.effect = c.effect;
  row.parameter = c.parameter;
  const fit::Estimate* e = r.fit.find(fit::name(c.global));
  row.value = effect_magnitude(c, e->value, o.manifest);
  const double ne = n_eff(r.fit);
  // The solver's σ treats every sample as independent; the residual of
  // video angles is correlated over many frames (tracking error, unmodelled
  // motion): scale by √(N / N_eff). What the fit holds fixed adds its own.
  const double correlated = std::sqrt(base.n_total / std::max(ne, 1.0));
  row.sigma = std::hypot(std::abs(effect_magnitude_slope(c, e->value)) * e->sigma * correlated,
                         systematic_sigma(c, row.value, o.manifest, o.priors));
  row.rms_before_rad = current.residual_rms_rad;
  row.rms_after_rad = r.fit.residual_rms_rad;
  const double rss1 = rss(r.fit);
  r.admissibility = c.domain_on_fitted
                        ? judge(c, e->value, e->sigma * correlated, o.priors, o.max_prior_sigmas)
                        : judge(c, row.value, row.sigma, o.priors, o.max_prior_sigmas);
  r.delta_bic = ne * std::log(rss1 / base.rss0) + std::log(ne);
  row.prior_penalty = r.admissibility.prior_penalty;
  row.score = r.delta_bic + row.prior_penalty;
  row.explained = base.excess0 > 0 ? (base.rss0 - rss1) / base.excess0 : 0.0;
  row.heldout_rms_before_rad = base.heldout_rms_rad;
  std::string& why = r.not_significant;
  if (!(row.score < -o.bic_threshold))
    why = fmt::format("score {:.1f} not below -{:g}", row.score, o.bic_threshold);
  else if (row.explained < o.min_explained)
    why = fmt::format("explains less than {:.0f} % of the excess", 100 * o.min_explained);
  // Held-out prediction only for admissible candidates that pass the in-sample tests.
  if (r.admissibility.admissible() && why.empty()) {
    row.heldout_rms_after_rad = wf.heldout_rms(m, r.fit);
    if (!(std::isfinite(row.heldout_rms_after_rad) &&
          row.heldout_rms_after_rad < (1 - o.min_heldout_gain) * base.heldout_rms_rad))
      why = fmt::format("held-out RMS not down by {:.0f} %", 100 * o.min_heldout_gain);
  }
  r.significant = r.admissibility.admissible() && why.empty();
  row.runs = gaps(current, &r.fit);
  return r;
}

// The best admissible significant refit, and those within the margin of its
// score: the data cannot tell them apart.
struct Choice {
  const Refit* best = nullptr;
  std::vector<const Refit*> group;
};

Choice choose(const std::vector<Refit>& refits, double ambiguity_margin) {
  Choice ch;
  for (const Refit& r : refits)
    if (r.significant && (!ch.best || r.row.score < ch.best->row.score)) ch.best = &r;
  if (ch.best)
    for (const Refit& r : refits)
      if (r.significant && r.row.score <= ch.best->row.score + ambiguity_margin)
        ch.group.push_back(&r);
  return ch;
}

// A refit's row with its verdict: rejected (inadmissible, or beaten), added
// (the one best), or ambiguous (one of look-alikes, with the experiments that
// would separate them); ev is the step's evidence.
CandidateOutcome verdict_row(const Refit& r, const Choice& ch, const std::string& ev, int step,
                             const DiagnoseOptions& o) {
  CandidateOutcome row = r.row;
  row.step = step;
  const bool in_group = std::find(ch.group.begin(), ch.group.end(), &r) != ch.group.end();
  const std::string prior = row.prior_penalty > 0 ? fmt::format(" + prior {:.1f} = score {:.1f}",
                                                                row.prior_penalty, row.score)
                                                  : "";
  const std::string head = fmt::format(
      "{} = {:.4g} ± {:.2g}; RMS {:.4f}° → {:.4f}°, explains {:.0f} % of the excess over the "
      "noise floor, "
      "ΔBIC {:.1f}{}, held-out RMS {:.4f}° → {}",
      row.parameter, row.value, row.sigma, row.rms_before_rad * kDegPerRad,
      row.rms_after_rad * kDegPerRad, 100 * row.explained, r.delta_bic, prior,
      row.heldout_rms_before_rad * kDegPerRad,
      std::isfinite(row.heldout_rms_after_rad)
          ? fmt::format("{:.4f}°", row.heldout_rms_after_rad * kDegPerRad)
          : std::string("not predicted"));
  if (!r.admissibility.admissible()) {
    row.verdict = "rejected";
    row.message = r.admissibility.why + " — " + head;
  } else if (!in_group) {
    row.verdict = "rejected";
    row.message =
        head + (r.significant ? fmt::format(" (significant, but its score is {:.1f} above {}'s: "
                                            "clearly worse, beyond the margin of {:g})",
                                            row.score - ch.best->row.score, ch.best->row.effect,
                                            o.ambiguity_margin)
                              : " (not significant: " + r.not_significant + ")");
  } else if (ch.group.size() == 1) {
    row.verdict = "added";
    row.message =
        ev + " → " + row.effect + " (acts on " + find_candidate(row.effect)->acts_on + "): " + head;
  } else {
    row.verdict = "ambiguous";
    std::string others;
    for (const Refit* g : ch.group)
      if (g != &r) {
        others += (others.empty() ? "" : "; ") + g->row.effect + ": " +
                  separating_experiment(row.effect, g->row.effect);
      }
    row.message = ev + " → " + row.effect +
                  fmt::format(
                      " explains the data as well as its look-alike(s) (scores within {:g} of the "
                      "best, {}): ",
                      o.ambiguity_margin, ch.best->row.effect) +
                  head + ". To separate: " + others;
  }
  return row;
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
  std::vector<Refit> refits;

  for (int step = 1; step <= o.max_steps; ++step) {
    DiagnoseStep st;
    st.step = step;
    st.before = measure_disagreement(current, wf.samples(), wf.phi());
    StepBase base;
    base.step = step;
    base.rss0 = rss(current);
    base.n_total = static_cast<double>(current.n_samples);
    const double noise2 = st.before.noise_rad * st.before.noise_rad;
    base.excess0 = base.rss0 - base.n_total * noise2;
    base.heldout_rms_rad = heldout_current;

    // Deterministic candidates: refit with one more free parameter. The refits
    // only change when the planar model did (not after naming an effect seen
    // outside it): then the previous step's are reused.
    if (model_changed) {
      refits.clear();
      for (const Candidate* c : library)
        if (c->kind == CandidateKind::refit && !added.count(c->effect))
          refits.push_back(refit_candidate(wf, *c, model, current, base, o));
    }
    model_changed = false;

    const Choice ch = choose(refits, o.ambiguity_margin);
    const std::string ev =
        evidence(*find_candidate(ch.best ? ch.best->row.effect : "turbulence"), st.before);
    for (const Refit& r : refits) st.candidates.push_back(verdict_row(r, ch, ev, step, o));

    if (ch.best) {
      // Add the winner (the best of an ambiguous group) and go on.
      const Candidate* c = find_candidate(ch.best->row.effect);
      model.free.insert(c->global);
      model.bounded.insert(c->global);
      model.effects.push_back(c->effect);
      added.insert(c->effect);
      st.added.push_back(c->effect);
      out.named.push_back(c->effect);
      for (const Refit* g : ch.group)
        if (g != ch.best) added.insert(g->row.effect);  // look-alikes are not tried again
      if (ch.group.size() > 1)
        for (const Refit* g : ch.group)
          for (const fit::RunFitResult& rr : g->fit.runs)
            st.look_alike_winds_m_s[g->row.effect][rr.run_id] =
                rr.values[static_cast<int>(fit::RunParam::wind)];
      current = ch.best->fit;
      heldout_current = ch.best->row.heldout_rms_after_rad;
      model_changed = true;
      out.steps.push_back(std::move(st));
      continue;
    }

    // No deterministic term left: effects seen outside the planar residual.
    bool named_extra = false;
    for (const Candidate* c : library) {
      if (c->kind == CandidateKind::refit || added.count(c->effect)) continue;
      CandidateOutcome row;
      row.step = step;
      row.effect = c->effect;
      row.parameter = c->parameter;
      row.rms_before_rad = row.rms_after_rad = current.residual_rms_rad;
      row.runs = gaps(current, nullptr);
      const bool significant = c->kind == CandidateKind::out_of_plane
                                   ? out_of_plane_evidence(st.before, o, row)
                                   : turbulence_evidence(st.before, current, wf.samples(), o, row);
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
    CandidateOutcome none = ending_row(current, st.before, added.count("turbulence") > 0, o);
    none.step = step;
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
       ", residual RMS " + fmt::format("{:.4f}", out.base_fit.residual_rms_rad * kDegPerRad) +
       "°\n";
  for (const DiagnoseStep& st : out.steps) {
    s += "step " + std::to_string(st.step) + ": " + st.before.summary();
    for (const CandidateOutcome& c : st.candidates)
      if (c.verdict != "rejected")
        s += "  [" + c.verdict + "] " + c.effect + ": " + c.message + "\n";
  }
  s += "final model: ";
  for (size_t i = 0; i < out.model.size(); ++i) s += (i ? " + " : "") + out.model[i];
  s += ", residual RMS " + fmt::format("{:.4f}", out.final_fit.residual_rms_rad * kDegPerRad) +
       "°\n";
  return out;
}

}  // namespace windbob::diagnose
