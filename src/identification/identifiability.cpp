#include "identifiability.hpp"

#include <ceres/covariance.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::identification_detail {

namespace {

constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % quantile of the normal

// The Jacobian at the blocks' values, dense.
Eigen::MatrixXd dense_jacobian(ceres::Problem& problem, const std::vector<double*>& blocks) {
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks = blocks;
  ceres::CRSMatrix crs;
  problem.Evaluate(evaluate, nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) j(r, crs.cols[k]) = crs.values[k];
  }
  return j;
}

}  // namespace

void assess_estimates(ceres::Problem& problem, const std::vector<double*>& blocks,
                      const std::vector<double>& scales, const OutputError& model,
                      double final_cost, const IdentificationOptions& options,
                      std::vector<ParameterEstimate>& estimates, SolverReport& report) {
  const std::size_t n = estimates.size();
  const std::size_t m = model.residual_count();
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = estimates[i].estimate;
  // Sensitivities per unit of relative change of each estimate (per its scale at zero).
  const Eigen::MatrixXd j = dense_jacobian(problem, blocks);
  std::vector<double> column(n);
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double relative = values[i] != 0.0 ? std::fabs(values[i]) / scales[i] : 1.0;
    column[i] = j.col(static_cast<Eigen::Index>(i)).norm() * relative;
    largest = std::max(largest, column[i]);
  }
  std::vector<std::size_t> free;
  report.jacobian_condition = kNaN;
  for (std::size_t i = 0; i < n; ++i) {
    estimates[i].relative_sensitivity = largest > 0.0 ? column[i] / largest : 0.0;
    if (!(column[i] > options.null_column_tolerance * largest)) {
      estimates[i].identifiability = Identifiability::kNoEffect;
      estimates[i].reason = "the log does not depend on it: its Jacobian column is " +
                            format_number(estimates[i].relative_sensitivity) + " of the largest";
    } else {
      free.push_back(i);
    }
  }

  // The largest change of a reading, in counts, for a change of max_relative_half_width.
  const std::size_t rows = model.rows();
  for (std::size_t i = 0; i < n; ++i) {
    ParameterEstimate& e = estimates[i];
    e.effect_counts = kNaN;
    const double step = options.max_relative_half_width *
                        (values[i] != 0.0 ? std::fabs(values[i]) : scales[i]) / scales[i];
    for (std::size_t s = 0; s < model.signal_count(); ++s) {
      if (!(model.resolution(s) > 0.0)) continue;
      const auto block = j.block(static_cast<Eigen::Index>(s * rows), static_cast<Eigen::Index>(i),
                                 static_cast<Eigen::Index>(rows), 1);
      const double counts =
          block.cwiseAbs().maxCoeff() * step / model.weights()[s] / model.resolution(s);
      e.effect_counts = std::isnan(e.effect_counts) ? counts : std::max(e.effect_counts, counts);
    }
    if (e.identifiability == Identifiability::kIdentified && e.effect_counts < 1.0) {
      e.identifiability = Identifiability::kBelowResolution;
      e.reason = "a " + format_number(options.max_relative_half_width * 100.0) +
                 " % change moves no reading by more than " +
                 format_number(std::round(e.effect_counts * 1000.0) / 1000.0) +
                 " encoder counts: only the quantisation error depends on it";
    }
  }
  free.erase(std::remove_if(free.begin(), free.end(),
                            [&](std::size_t i) {
                              return estimates[i].identifiability != Identifiability::kIdentified;
                            }),
             free.end());

  // Null directions among the others: singular vectors of the column-normalised Jacobian.
  if (free.size() > 1) {
    Eigen::MatrixXd normalised(j.rows(), static_cast<Eigen::Index>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k) {
      const auto c = j.col(static_cast<Eigen::Index>(free[k]));
      normalised.col(static_cast<Eigen::Index>(k)) = c / c.norm();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(normalised, Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    report.jacobian_condition = sigma(0) / sigma(sigma.size() - 1);
    std::vector<std::size_t> kept;
    std::vector<bool> deficient(free.size(), false);
    for (Eigen::Index d = 0; d < sigma.size(); ++d) {
      if (sigma(d) >= options.rank_tolerance * sigma(0)) continue;
      for (std::size_t k = 0; k < free.size(); ++k) {
        if (std::fabs(svd.matrixV()(static_cast<Eigen::Index>(k), d)) > 0.1) deficient[k] = true;
      }
    }
    std::string group;
    for (std::size_t k = 0; k < free.size(); ++k) {
      if (deficient[k]) group += (group.empty() ? "" : ", ") + estimates[free[k]].parameter.path;
    }
    for (std::size_t k = 0; k < free.size(); ++k) {
      if (!deficient[k]) {
        kept.push_back(free[k]);
        continue;
      }
      estimates[free[k]].identifiability = Identifiability::kRankDeficient;
      estimates[free[k]].reason = "only a combination of {" + group +
                                  "} changes the outputs (a null direction of "
                                  "the Jacobian)";
    }
    free = kept;
  }

  // Covariance of the rest, the others held at their estimates.
  for (std::size_t i = 0; i < n; ++i) {
    if (std::find(free.begin(), free.end(), i) == free.end()) {
      problem.SetParameterBlockConstant(blocks[i]);
    }
  }
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (const std::size_t i : free) pairs.emplace_back(blocks[i], blocks[i]);
  const bool computed = !free.empty() && covariance.Compute(pairs, &problem);
  const double dof = static_cast<double>(m) - static_cast<double>(free.size());
  const double variance = dof > 0.0 ? 2.0 * final_cost / dof : kNaN;
  for (const std::size_t i : free) {
    ParameterEstimate& e = estimates[i];
    double c = kNaN;
    if (computed) covariance.GetCovarianceBlock(blocks[i], blocks[i], &c);
    e.standard_error = std::sqrt(c * variance) * scales[i];
    if (!std::isfinite(e.standard_error)) {
      e.identifiability = Identifiability::kUncertain;
      e.reason = "no covariance: the Jacobian is rank-deficient at the optimum";
      e.standard_error = kNaN;
      continue;
    }
    e.interval_lower = e.estimate - kZ95 * e.standard_error;
    e.interval_upper = e.estimate + kZ95 * e.standard_error;
    const double reference = e.estimate != 0.0 ? std::fabs(e.estimate) : scales[i];
    const double relative = kZ95 * e.standard_error / reference;
    if (relative > options.max_relative_half_width) {
      e.identifiability = Identifiability::kUncertain;
      e.reason = "the 95 % interval is +-" + format_number(std::round(relative * 1000.0) / 10.0) +
                 " % of the estimate (more than +-" +
                 format_number(options.max_relative_half_width * 100.0) + " %)";
    }
  }
}

}  // namespace seaforce::identification_detail
