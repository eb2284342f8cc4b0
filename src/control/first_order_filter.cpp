#include "seaforce/control/first_order_filter.hpp"

#include <cmath>

#include "seaforce/core/numeric.hpp"

namespace seaforce {

FirstOrderFilter FirstOrderFilter::low_pass(double cutoff, double dt) noexcept {
  if (!(cutoff > 0.0)) return FirstOrderFilter();
  const double pole = std::exp(-hz_to_rad_per_s(cutoff) * dt);
  return FirstOrderFilter(pole, 1.0 - pole);
}

FirstOrderFilter FirstOrderFilter::leaky_integrator(double rolloff, double dt) noexcept {
  if (!(rolloff > 0.0)) return FirstOrderFilter(1.0, dt);
  const double omega = hz_to_rad_per_s(rolloff);
  const double pole = std::exp(-omega * dt);
  // (1 - p) / omega, written with expm1 so that it stays accurate for omega dt << 1.
  return FirstOrderFilter(pole, -std::expm1(-omega * dt) / omega);
}

}  // namespace seaforce
