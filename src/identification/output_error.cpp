#include "output_error.hpp"

#include <cmath>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/identification/command_replay.hpp"
#include "seaforce/sim/encoder_quantizer.hpp"

namespace seaforce::identification_detail {

OutputError::OutputError(const Scenario& scenario, const LoggedRun& log,
                         std::span<const FittedParameter> parameters, IdentificationOutput output)
    : scenario_(scenario),
      log_(log),
      output_(output),
      nominal_stiffness_(scenario.controller.nominal().spring_stiffness),
      rows_(log.size()) {
  for (const FittedParameter& p : parameters) paths_.push_back(p.path);
  const double count = EncoderQuantizer(scenario.sensors.encoder_resolution_deg).resolution();
  if (output == IdentificationOutput::kAngles) {
    measured_ = {log.theta_m, log.theta_h};
    names_ = {"theta_m", "theta_h"};
    units_ = {"rad", "rad"};
    resolutions_ = {count, count};
  } else {
    std::vector<double> tau_s(rows_);
    for (std::size_t i = 0; i < rows_; ++i) {
      tau_s[i] = nominal_stiffness_ * (log.theta_m[i] - log.theta_h[i]);
    }
    measured_ = {std::move(tau_s)};
    names_ = {"spring_torque"};
    units_ = {"Nm"};
    resolutions_ = {nominal_stiffness_ * count};
  }
  weights_.assign(measured_.size(), 1.0);
  excluded_.assign(measured_.size(), std::vector<bool>(rows_, false));
}

Scenario OutputError::with_values(std::span<const double> values) const {
  Scenario s = scenario_;
  for (std::size_t i = 0; i < paths_.size(); ++i) set_field(s, paths_[i], format_number(values[i]));
  return s;
}

bool OutputError::predict(std::span<const double> values,
                          std::vector<std::vector<double>>& signals) const {
  ++simulations_;
  std::vector<double> theta_m(rows_);
  std::vector<double> theta_h(rows_);
  try {
    CommandReplay replay(with_values(values));
    replay.run(log_.tau_m, theta_m, theta_h);
  } catch (const ConfigError&) {
    return false;  // a trial value the model rejects (e.g. an unstable integrator): a failed step
  }
  if (output_ == IdentificationOutput::kAngles) {
    signals = {std::move(theta_m), std::move(theta_h)};
  } else {
    std::vector<double> tau_s(rows_);
    for (std::size_t i = 0; i < rows_; ++i)
      tau_s[i] = nominal_stiffness_ * (theta_m[i] - theta_h[i]);
    signals = {std::move(tau_s)};
  }
  for (const std::vector<double>& signal : signals) {
    for (const double v : signal) {
      if (!std::isfinite(v)) return false;
    }
  }
  return true;
}

bool OutputError::residuals(std::span<const double> values, double* out) const {
  std::vector<std::vector<double>> signals;
  if (!predict(values, signals)) return false;
  for (std::size_t s = 0; s < signals.size(); ++s) {
    for (std::size_t i = 0; i < rows_; ++i) {
      *out++ = excluded_[s][i] ? 0.0 : weights_[s] * (signals[s][i] - measured_[s][i]);
    }
  }
  return true;
}

}  // namespace seaforce::identification_detail
