#include "pipeline/fit/trajectory_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "pipeline/fit/trajectory_cost.h"

namespace windbob::fit {

namespace {

constexpr int kStride = kNumGlobalParams + kNumRunParams;  // every derivative in one pass
using RunCostFunction = ceres::DynamicAutoDiffCostFunction<RunTrajectoryCost, kStride>;

void check_runs(const std::vector<RunSamples>& runs) {
  if (runs.empty()) throw std::invalid_argument("trajectory fit: no runs given");
  for (const RunSamples& r : runs) {
    if (r.t_s.size() != r.theta_rad.size())
      throw std::invalid_argument("run " + r.run_id + ": t_s and theta_rad differ in length");
    if (r.t_s.size() < 3)
      throw std::invalid_argument("run " + r.run_id + ": fewer than 3 samples to fit");
    for (size_t i = 1; i < r.t_s.size(); ++i)
      if (!(r.t_s[i] > r.t_s[i - 1]))
        throw std::invalid_argument("run " + r.run_id + ": sample times do not increase at " +
                                    std::to_string(i));
    for (double th : r.theta_rad)
      if (!std::isfinite(th)) throw std::invalid_argument("run " + r.run_id + ": non-finite θ");
  }
}

// A free effect must not start at exactly zero: some effects skip themselves
// there, and with them their derivative. Each effect says where to start.
double nonzero_start(GlobalParam p, double v) {
  if (v != 0.0) return v;
  const std::optional<int> e = p.effect_index();
  return e ? model::effect_infos()[*e].fit.start : v;
}

struct Problem {
  ceres::Problem problem;
  std::vector<int> free_global_idx;
  std::vector<std::vector<int>> free_run_idx;
};

std::vector<int> run_free_indices(const RunSamples& run, const FitOptions& o) {
  std::vector<int> idx;
  for (int i = 0; i < kNumRunParams; ++i) {
    const auto p = static_cast<RunParam>(i);
    if (p == RunParam::wind) {
      if (run.wind_run && o.free_wind) idx.push_back(i);
    } else if (o.free_run.count(p)) {
      idx.push_back(i);
    }
  }
  return idx;
}

void set_free(ceres::Problem& problem, double* block, int size, const std::vector<int>& free) {
  if (free.empty()) {
    problem.SetParameterBlockConstant(block);
    return;
  }
  if (static_cast<int>(free.size()) == size) return;
  std::vector<int> fixed;
  for (int i = 0; i < size; ++i)
    if (std::find(free.begin(), free.end(), i) == free.end()) fixed.push_back(i);
  problem.SetManifold(block, new ceres::SubsetManifold(size, fixed));
}

// Builds the problem over the first `horizon_s` of every run.
std::unique_ptr<Problem> build(const std::vector<RunSamples>& runs, const FitOptions& o,
                               double horizon_s, GlobalVector& g,
                               std::vector<std::array<double, kNumRunParams>>& r) {
  auto P = std::make_unique<Problem>();
  for (int i = 0; i < kNumGlobalParams; ++i)
    if (o.free_global.count(GlobalParam{i})) P->free_global_idx.push_back(i);
  P->problem.AddParameterBlock(g.data(), kNumGlobalParams);
  for (size_t k = 0; k < runs.size(); ++k) {
    const RunSamples& run = runs[k];
    int n = 0;
    while (n < static_cast<int>(run.t_s.size()) && run.t_s[n] - run.t_s[0] <= horizon_s) ++n;
    auto* functor = new RunTrajectoryCost{o.base, &run.t_s, &run.theta_rad, n, o.max_step_s};
    auto* cost = new RunCostFunction(functor);
    cost->AddParameterBlock(kNumGlobalParams);
    cost->AddParameterBlock(kNumRunParams);
    cost->SetNumResiduals(n);
    P->problem.AddResidualBlock(cost, nullptr, g.data(), r[k].data());
    P->free_run_idx.push_back(run_free_indices(run, o));
    set_free(P->problem, r[k].data(), kNumRunParams, P->free_run_idx.back());
    const int off = static_cast<int>(RunParam::time_offset);
    if (std::count(P->free_run_idx.back().begin(), P->free_run_idx.back().end(), off)) {
      P->problem.SetParameterUpperBound(r[k].data(), off, 0.0);
      P->problem.SetParameterLowerBound(r[k].data(), off, -5.0);
    }
  }
  set_free(P->problem, g.data(), kNumGlobalParams, P->free_global_idx);
  auto bound = [&](GlobalParam p, double lo, double hi) {
    if (!o.free_global.count(p)) return;
    P->problem.SetParameterLowerBound(g.data(), p.index, lo);
    P->problem.SetParameterUpperBound(g.data(), p.index, hi);
  };
  bound(GlobalParam::cd, 0.01, 5.0);
  bound(GlobalParam::length, 0.05, 10.0);
  bound(GlobalParam::time_scale, 0.5, 2.0);
  for (int e = 0; e < model::kNumEffects; ++e) {
    const model::EffectInfo& info = model::effect_infos()[e];
    if (std::isfinite(info.fit.min) || std::isfinite(info.fit.max))
      bound(GlobalParam::effect(e), info.fit.min, info.fit.max);
  }
  for (const auto& [p, b] : o.bounds) {
    if (!o.free_global.count(p)) continue;
    const int i = p.index;
    if (std::isfinite(b.first))
      P->problem.SetParameterLowerBound(g.data(), i, b.first);
    else
      P->problem.SetParameterLowerBound(g.data(), i, -std::numeric_limits<double>::max());
    if (std::isfinite(b.second))
      P->problem.SetParameterUpperBound(g.data(), i, b.second);
    else
      P->problem.SetParameterUpperBound(g.data(), i, std::numeric_limits<double>::max());
  }
  return P;
}

}  // namespace

const Estimate* FitResult::find(std::string_view name, std::string_view run_id) const {
  for (const Estimate& e : estimates)
    if (e.name == name && e.run_id == run_id) return &e;
  return nullptr;
}

std::array<double, kNumRunParams> initial_run_values(const RunSamples& run) {
  std::array<double, kNumRunParams> v{};
  // Quadratic through the first samples (at most 0.1 s or 5 samples).
  const size_t m = std::min<size_t>(run.t_s.size(), 5);
  Eigen::MatrixXd A(m, 3);
  Eigen::VectorXd b(m);
  for (size_t i = 0; i < m; ++i) {
    const double dt = run.t_s[i] - run.t_s[0];
    A(i, 0) = 1;
    A(i, 1) = dt;
    A(i, 2) = dt * dt;
    b(i) = run.theta_rad[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  v[static_cast<int>(RunParam::theta0)] = c(0);
  v[static_cast<int>(RunParam::theta_dot0)] = m >= 3 ? c(1) : 0.0;
  v[static_cast<int>(RunParam::wind)] = run.wind_run ? run.wind_guess_m_s : 0.0;
  return v;
}

std::vector<double> simulate_run(const model::ParamsD& params, double time_scale,
                                 const std::array<double, kNumRunParams>& run_values,
                                 const std::vector<double>& t_s, double max_step_s) {
  std::vector<double> out(t_s.size());
  if (t_s.empty()) return out;
  const GlobalVector g = global_vector(params, time_scale);
  RunTrajectoryCost f{params, &t_s, nullptr, static_cast<int>(t_s.size()), max_step_s};
  const double* blocks[2] = {g.data(), run_values.data()};
  if (!f(blocks, out.data()))
    std::fill(out.begin(), out.end(), std::numeric_limits<double>::quiet_NaN());
  return out;
}

FitResult fit_trajectories(const std::vector<RunSamples>& runs, const FitOptions& o) {
  check_runs(runs);
  GlobalVector g = global_vector(o.base, o.time_scale);
  for (GlobalParam p : o.free_global) g[p.index] = nonzero_start(p, g[p.index]);
  for (const auto& [p, b] : o.bounds)
    if (o.free_global.count(p)) g[p.index] = std::clamp(g[p.index], b.first, b.second);
  std::vector<std::array<double, kNumRunParams>> r;
  double longest_s = 0;
  if (!o.initial_runs.empty() && o.initial_runs.size() != runs.size())
    throw std::invalid_argument("trajectory fit: initial_runs does not match the runs");
  for (size_t k = 0; k < runs.size(); ++k) {
    const RunSamples& run = runs[k];
    r.push_back(o.initial_runs.empty() ? initial_run_values(run) : o.initial_runs[k]);
    longest_s = std::max(longest_s, run.t_s.back() - run.t_s.front());
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations_per_horizon;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  so.num_threads = o.num_threads;

  FitResult res;
  ceres::Solver::Summary summary;
  std::unique_ptr<Problem> P;
  for (double h = o.first_horizon_s;; h *= 2) {
    const bool last = h >= longest_s;
    P = build(runs, o, last ? std::numeric_limits<double>::infinity() : h, g, r);
    ceres::Solve(so, &P->problem, &summary);
    if (last) break;
  }
  res.brief_report = summary.BriefReport();
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  res.cost = summary.final_cost;

  // Residuals at the solution.
  res.params = params_from_global<double>(o.base, g.data());
  res.time_scale = g[GlobalParam::time_scale.index];
  double sum_sq = 0;
  for (size_t k = 0; k < runs.size(); ++k) {
    RunFitResult rr;
    rr.run_id = runs[k].run_id;
    rr.values = r[k];
    rr.t_s = runs[k].t_s;
    const std::vector<double> sim =
        simulate_run(res.params, res.time_scale, r[k], runs[k].t_s, o.max_step_s);
    rr.residual_rad.resize(sim.size());
    double s = 0;
    for (size_t i = 0; i < sim.size(); ++i) {
      rr.residual_rad[i] = runs[k].theta_rad[i] - sim[i];
      s += rr.residual_rad[i] * rr.residual_rad[i];
    }
    rr.rms_rad = std::sqrt(s / static_cast<double>(sim.size()));
    sum_sq += s;
    res.n_samples += static_cast<long>(sim.size());
    res.runs.push_back(std::move(rr));
  }
  res.residual_rms_rad = std::sqrt(sum_sq / static_cast<double>(res.n_samples));

  // Estimates and their covariance (Ceres), scaled by the residual variance.
  for (int i : P->free_global_idx) {
    res.estimates.push_back({std::string(name(GlobalParam{i})), "", g[i], NAN});
  }
  for (size_t k = 0; k < runs.size(); ++k)
    for (int i : P->free_run_idx[k]) {
      res.estimates.push_back(
          {std::string(name(static_cast<RunParam>(i))), runs[k].run_id, r[k][i], NAN});
    }
  const int np = static_cast<int>(res.estimates.size());
  res.covariance = Eigen::MatrixXd::Constant(np, np, NAN);
  if (np > 0 && res.n_samples > np) {
    std::vector<const double*> blocks;
    std::vector<std::vector<int>> block_free;
    if (!P->free_global_idx.empty()) {
      blocks.push_back(g.data());
      block_free.push_back(P->free_global_idx);
    }
    for (size_t k = 0; k < runs.size(); ++k)
      if (!P->free_run_idx[k].empty()) {
        blocks.push_back(r[k].data());
        block_free.push_back(P->free_run_idx[k]);
      }
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> pairs;
    for (size_t a = 0; a < blocks.size(); ++a)
      for (size_t b = a; b < blocks.size(); ++b) pairs.push_back({blocks[a], blocks[b]});
    if (cov.Compute(pairs, &P->problem)) {
      Eigen::MatrixXd C(np, np);
      int ra = 0;
      for (size_t a = 0; a < blocks.size(); ++a) {
        const int na = static_cast<int>(block_free[a].size());
        int rb = 0;
        for (size_t b = 0; b < blocks.size(); ++b) {
          const int nb = static_cast<int>(block_free[b].size());
          Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> blk(na, nb);
          cov.GetCovarianceBlockInTangentSpace(blocks[a], blocks[b], blk.data());
          C.block(ra, rb, na, nb) = blk;
          rb += nb;
        }
        ra += na;
      }
      const double s2 = 2.0 * res.cost / static_cast<double>(res.n_samples - np);
      res.covariance = C * s2;
      res.covariance_ok = true;
      for (int i = 0; i < np; ++i) res.estimates[i].sigma = std::sqrt(res.covariance(i, i));
    }
  }
  return res;
}

}  // namespace windbob::fit
