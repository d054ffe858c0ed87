#pragma once
// The kinematics fits are small (a few parameters, up to a few thousand
// residuals) and their answers feed every angle: solve them densely and to
// tight tolerances rather than Ceres' defaults.

#include <ceres/ceres.h>

namespace windbob::kinematics {

inline ceres::Solver::Summary solve_dense(ceres::Problem& problem, int max_iterations = 100) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary;
}

}  // namespace windbob::kinematics
