#include "seaforce/sim/link_acceleration_estimator.hpp"

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {
double validated_cutoff(double cutoff, double period) {
  Validator("sensors")
      .positive("acceleration_cutoff", cutoff, 1.0e5, "Hz")
      .positive("control_period", period, 0.01, "s")
      .throw_if_invalid();
  return cutoff;
}
}  // namespace

LinkAccelerationEstimator::LinkAccelerationEstimator(double cutoff, double period)
    : inverse_period_(1.0 / period),
      filter_(hz_to_rad_per_s(validated_cutoff(cutoff, period)), 1.0, period,
              "sensors.acceleration_filter") {}

}  // namespace seaforce
