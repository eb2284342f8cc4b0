#pragma once
/// A reference sampled once on the control grid t_i = i T and then looked up: the runs of a
/// sweep share one reference, so they pay for its sines once instead of once per run. sample(t)
/// returns exactly ReferenceGenerator::sample(t): the stored sample when t is a grid time, the
/// generator's value otherwise.
///
///   TabulatedReference table;                                   // one per thread
///   table.tabulate(scenario.reference, duration, period, steps); // allocates on a change only
///   run_closed_loop(sea, controller, table, sink);

#include <cstddef>
#include <optional>
#include <vector>

#include "seaforce/sim/reference.hpp"
#include "seaforce/sim/reference_parameters.hpp"

namespace seaforce {

class TabulatedReference {
 public:
  /// Samples the reference at t_i = i period, i < samples, unless the table already holds these
  /// (the same parameters, duration, period and count). Throws ConfigError as the generator.
  void tabulate(const ReferenceParameters& parameters, double duration, double period,
                std::size_t samples);

  /// sample(t) for the t of control period `step`, which the closed loop knows: when t is that
  /// step's grid time the table's entry is found without sample()'s division, else sample(t).
  [[nodiscard]] ReferenceSample sample_at(std::size_t step, double t) const noexcept {
    if (step < samples_.size() && static_cast<double>(step) * period_ == t) return samples_[step];
    return sample(t);
  }

  /// Real-time safe.
  [[nodiscard]] ReferenceSample sample(double t) const noexcept {
    const double position = t / period_ + 0.5;
    if (position >= 0.0 && position < static_cast<double>(samples_.size())) {
      const auto i = static_cast<std::size_t>(position);
      if (static_cast<double>(i) * period_ == t) return samples_[i];
    }
    return generator_->sample(t);
  }

 private:
  std::optional<ReferenceGenerator> generator_;
  double duration_ = 0.0;
  double period_ = 1.0;
  std::vector<ReferenceSample> samples_;
};

}  // namespace seaforce
