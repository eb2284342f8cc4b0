#include "seaforce/control/surface_gains.hpp"

#include <cmath>
#include <limits>

namespace seaforce {

double SurfaceGains::natural_frequency() const noexcept { return std::sqrt(lambda2); }

double SurfaceGains::damping_ratio() const noexcept { return lambda1 / (2.0 * std::sqrt(lambda2)); }

SurfaceGains surface_gains_from_bandwidth(double bandwidth, double damping_ratio) noexcept {
  const double omega = hz_to_rad_per_s(bandwidth);
  return {2.0 * damping_ratio * omega, omega * omega};
}

SurfaceGains surface_gains_without_proportional_action(const NominalModel& nominal) noexcept {
  const double lambda2 = nominal.spring_stiffness / nominal.motor_inertia;
  return {2.0 * std::sqrt(lambda2), lambda2};
}

EquivalentControlGains equivalent_control_gains(const SurfaceGains& gains,
                                                const NominalModel& nominal) noexcept {
  const double jm_over_k = nominal.motor_time_constant_sq();
  double k_p = jm_over_k * gains.lambda2 - 1.0;
  // lambda2 = k/Jm computed in floating point leaves k_p at a few ulps from zero.
  if (std::abs(k_p) <= 8.0 * std::numeric_limits<double>::epsilon()) k_p = 0.0;
  return {k_p, jm_over_k * gains.lambda1};
}

SurfaceGains resolve_surface_gains(double lambda1, double lambda2,
                                   const NominalModel& nominal) noexcept {
  SurfaceGains gains{lambda1, lambda2};
  if (std::isnan(gains.lambda2)) {
    gains.lambda2 = surface_gains_without_proportional_action(nominal).lambda2;
  }
  if (std::isnan(gains.lambda1)) gains.lambda1 = 2.0 * std::sqrt(gains.lambda2);
  return gains;
}

}  // namespace seaforce
