#pragma once
// The output error of a parameter vector: the scenario with the fitted fields set through the
// field table, the log's command replayed into it, and the weighted difference between the
// predicted and the measured signals. Internal to identification.cpp.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "seaforce/identification/identification.hpp"

namespace seaforce::identification_detail {

class OutputError {
 public:
  /// Builds the measured signals of `output` from the log.
  OutputError(const Scenario& scenario, const LoggedRun& log,
              std::span<const FittedParameter> parameters, IdentificationOutput output);

  [[nodiscard]] std::size_t signal_count() const noexcept { return measured_.size(); }
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  [[nodiscard]] std::size_t residual_count() const noexcept { return rows_ * signal_count(); }
  [[nodiscard]] const std::vector<double>& measured(std::size_t signal) const {
    return measured_[signal];
  }
  [[nodiscard]] const std::string& name(std::size_t signal) const { return names_[signal]; }
  [[nodiscard]] const std::string& unit(std::size_t signal) const { return units_[signal]; }
  /// One encoder count in the signal's unit; 0 without quantisation.
  [[nodiscard]] double resolution(std::size_t signal) const { return resolutions_[signal]; }

  void set_weights(std::vector<double> weights) { weights_ = std::move(weights); }
  /// Leaves a row of a signal out of the fit: its residual is 0 whatever the values.
  void exclude(std::size_t signal, std::size_t row) { excluded_[signal][row] = true; }
  [[nodiscard]] const std::vector<double>& weights() const noexcept { return weights_; }

  /// The scenario with these values of the parameters (in their units).
  [[nodiscard]] Scenario with_values(std::span<const double> values) const;

  /// The model's signals for these values; false when the model cannot run them (a value the
  /// scenario rejects) or predicts a non-finite value.
  bool predict(std::span<const double> values, std::vector<std::vector<double>>& signals) const;

  /// Weighted residuals, signal after signal; false as for predict().
  bool residuals(std::span<const double> values, double* out) const;

  [[nodiscard]] std::size_t simulations() const noexcept { return simulations_; }

 private:
  Scenario scenario_;
  const LoggedRun& log_;
  std::vector<std::string> paths_;
  IdentificationOutput output_;
  double nominal_stiffness_;
  std::size_t rows_;
  std::vector<std::vector<double>> measured_;
  std::vector<std::string> names_;
  std::vector<std::string> units_;
  std::vector<double> resolutions_;
  std::vector<double> weights_;
  std::vector<std::vector<bool>> excluded_;  // per signal, per row
  mutable std::size_t simulations_ = 0;
};

}  // namespace seaforce::identification_detail
