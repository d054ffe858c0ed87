#pragma once
// The generator's true wind against the summaries windbob stored: which runs
// can be judged, and how far each summary mean lies from the truth in units of
// its own standard uncertainty u. Shared by the campaign tests.

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/store/estimates.h"

namespace windbob::testing {

// Run id → the true wind over the run's last 10 s at the ball's rest position
// (truth.json of windbob-synth), wind runs only.
inline std::map<std::string, double> true_wind_last10s(const nlohmann::json& truth) {
  std::map<std::string, double> out;
  for (const auto& r : truth.at("runs"))
    if (r.at("kind") == "wind")
      out[r.at("id").get<std::string>()] = r.at("wind_speed_last10s_mean_m_s").get<double>();
  return out;
}

inline const store::SummaryRecord* find_summary(const std::vector<store::SummaryRecord>& v,
                                                const std::string& run, const std::string& method) {
  for (const auto& s : v)
    if (s.run_id == run && s.method == method) return &s;
  return nullptr;
}

struct WindVerdict {
  std::string run_id, method;
  double true_m_s = 0, mean_m_s = 0, u_m_s = 0;
  double z() const { return std::abs(mean_m_s - true_m_s) / u_m_s; }
};

struct WindJudgement {
  std::vector<WindVerdict> judged;
  std::vector<std::string> skipped;  // "run: why"
};

// Every summary of `methods` whose run the tracker covered: a run whose window
// it mostly lost says nothing about the model. The coverage is the one the
// summary stores (share of the window's frames with an angle).
inline WindJudgement judge_winds(const std::vector<store::SummaryRecord>& summaries,
                                 const std::map<std::string, double>& true_wind,
                                 const std::vector<std::string>& methods,
                                 double min_coverage = 0.8) {
  WindJudgement out;
  for (const auto& [run_id, w_true] : true_wind) {
    const store::SummaryRecord* ekf = find_summary(summaries, run_id, "ekf");
    const double coverage = ekf && ekf->coverage ? *ekf->coverage : 0;
    if (coverage < min_coverage) {
      out.skipped.push_back(run_id + ": angles on " +
                            std::to_string(int(std::lround(100 * coverage))) + " % of the window");
      continue;
    }
    for (const auto& method : methods) {
      const store::SummaryRecord* s = find_summary(summaries, run_id, method);
      if (!s || !s->mean_m_s || !s->u_m_s || !(*s->u_m_s > 0)) {
        out.skipped.push_back(run_id + " " + method + ": no mean or no uncertainty");
        continue;
      }
      out.judged.push_back({run_id, method, w_true, *s->mean_m_s, *s->u_m_s});
    }
  }
  return out;
}

// Coverage per run, each run judged by its worst method (the methods share
// the run's angles, so they are not independent draws).
struct WindCoverage {
  int runs = 0, within_1u = 0, within_2u = 0, beyond_3u = 0;
};
inline WindCoverage coverage_of(const std::vector<WindVerdict>& judged) {
  std::map<std::string, double> worst;
  for (const auto& v : judged) worst[v.run_id] = std::max(worst[v.run_id], v.z());
  WindCoverage c;
  for (const auto& [run, z] : worst) {
    ++c.runs;
    c.within_1u += z <= 1;
    c.within_2u += z <= 2;
    c.beyond_3u += z > 3;
  }
  return c;
}

// What an honest u promises for a handful of runs: about 95 % within U = 2u,
// so with five or six runs at most one outside it (a u that always covers the
// truth is too wide), and none beyond 3u (0.3 %).
inline bool honest_coverage(const WindCoverage& c) {
  return c.beyond_3u == 0 && c.within_2u >= c.runs - 1;
}

}  // namespace windbob::testing
