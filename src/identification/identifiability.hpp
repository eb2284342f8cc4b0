#pragma once
// What a converged fit can tell of each parameter: its effect (Jacobian column, encoder counts),
// the null directions of the Jacobian, and the covariance of the rest (Ceres' Covariance): the
// rules of identification.hpp. Internal to identification.cpp.

#include <ceres/ceres.h>

#include <vector>

#include "output_error.hpp"
#include "seaforce/identification/identification.hpp"

namespace seaforce::identification_detail {

/// The parameter blocks hold the optimum as u = value / scale. Fills each estimate's
/// relative_sensitivity, effect_counts, identifiability, reason, standard error and interval,
/// and report.jacobian_condition; holds the blocks of unidentified parameters constant.
void assess_estimates(ceres::Problem& problem, const std::vector<double*>& blocks,
                      const std::vector<double>& scales, const OutputError& model,
                      double final_cost, const IdentificationOptions& options,
                      std::vector<ParameterEstimate>& estimates, SolverReport& report);

}  // namespace seaforce::identification_detail
