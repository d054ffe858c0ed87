#include "pipeline/fit/jackknife.h"

#include <cmath>

namespace windbob::fit {

GlobalCovariance jackknife_globals(const std::vector<RunSamples>& runs, const FitOptions& options,
                                   const std::vector<std::size_t>& leave_out) {
  GlobalCovariance out;
  for (GlobalParam p : options.free_global) out.names.emplace_back(name(p));
  std::vector<std::vector<double>> values;  // per converged fit, per free global
  for (std::size_t j : leave_out) {
    if (j >= runs.size()) continue;
    std::vector<RunSamples> subset;
    FitOptions o = options;
    o.initial_runs.clear();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      if (k == j) continue;
      subset.push_back(runs[k]);
      if (!options.initial_runs.empty()) o.initial_runs.push_back(options.initial_runs.at(k));
    }
    const FitResult f = fit_trajectories(subset, o);
    if (!f.converged) continue;
    std::vector<double> v;
    for (const std::string& n : out.names) {
      const Estimate* e = f.find(n);
      v.push_back(e ? e->value : std::nan(""));
    }
    values.push_back(std::move(v));
  }
  out.n_fits = static_cast<int>(values.size());
  if (values.size() < 2) return out;
  const std::size_t m = out.names.size();
  const double n = static_cast<double>(values.size());
  std::vector<double> mean(m, 0.0);
  for (const auto& v : values)
    for (std::size_t a = 0; a < m; ++a) mean[a] += v[a] / n;
  out.matrix.assign(m, std::vector<double>(m, 0.0));
  for (const auto& v : values)
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b)
        out.matrix[a][b] += (n - 1) / n * (v[a] - mean[a]) * (v[b] - mean[b]);
  return out;
}

}  // namespace windbob::fit
