#include "seaforce/calibration/calibration_spec.hpp"

#include <algorithm>
#include <cmath>

namespace seaforce {

double CalibrationParameter::from_unit(double u) const noexcept {
  u = std::clamp(u, 0.0, 1.0);
  if (log) return std::clamp(lower * std::pow(upper / lower, u), lower, upper);
  return std::clamp(lower + u * (upper - lower), lower, upper);
}

double CalibrationParameter::to_unit(double value) const noexcept {
  value = std::clamp(value, lower, upper);
  if (log) return std::clamp(std::log(value / lower) / std::log(upper / lower), 0.0, 1.0);
  return std::clamp((value - lower) / (upper - lower), 0.0, 1.0);
}

std::string_view to_string(TargetRole role) noexcept {
  return role == TargetRole::kFit ? "fit" : "predict";
}

double CalibrationTarget::effective_scale() const noexcept {
  return std::isnan(scale) ? std::fabs(paper) : scale;
}

std::string_view to_string(CalibrationOptimizer optimizer) noexcept {
  return optimizer == CalibrationOptimizer::kBobyqa ? "bobyqa" : "sbplx";
}

std::size_t minimum_budget_per_start(CalibrationOptimizer optimizer,
                                     std::size_t parameters) noexcept {
  return optimizer == CalibrationOptimizer::kBobyqa ? 2 * parameters + 2 : parameters + 2;
}

}  // namespace seaforce
