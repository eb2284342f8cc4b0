#include "seaforce/sim/finite_difference_velocity_estimator.hpp"

#include <cmath>

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

FiniteDifferenceVelocityEstimator::FiniteDifferenceVelocityEstimator(double cutoff, double period)
    : inverse_period_(0.0), pole_(0.0) {
  Validator("sensors")
      .positive("velocity_cutoff", cutoff, 1.0e5, "Hz")
      .positive("control_period", period, 0.01, "s")
      .throw_if_invalid();
  inverse_period_ = 1.0 / period;
  pole_ = std::exp(-hz_to_rad_per_s(cutoff) * period);
}

}  // namespace seaforce
