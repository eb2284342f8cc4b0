#include "seaforce/sim/tabulated_reference.hpp"

namespace seaforce {

void TabulatedReference::tabulate(const ReferenceParameters& parameters, double duration,
                                  double period, std::size_t samples) {
  if (generator_ && generator_->parameters() == parameters && duration_ == duration &&
      period_ == period && samples_.size() == samples) {
    return;
  }
  generator_.reset();
  generator_.emplace(parameters, duration);
  duration_ = duration;
  period_ = period;
  samples_.resize(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    samples_[i] = generator_->sample(static_cast<double>(i) * period);
  }
}

}  // namespace seaforce
