#pragma once
/// The measurement chain between the plant and the controller (ERRATA 11): quantised encoders,
/// velocity estimation, a filtered finite-difference link acceleration, optional noise, and the
/// actuation delay. Seeded: a run is reproducible from its config and seed.

#include <cstdint>
#include <optional>
#include <string>

namespace seaforce {

enum class VelocityEstimatorKind : std::uint8_t {
  kPulseTiming,       ///< encoder pulse inter-periods, averaged over a period (the prototype)
  kFiniteDifference,  ///< backward difference of the quantised angle, first-order low-pass
};

struct SensorParameters {
  double encoder_resolution_deg = 0.018;  ///< both encoders [deg]; 0 disables quantisation
  VelocityEstimatorKind velocity_estimator = VelocityEstimatorKind::kPulseTiming;
  double pulse_timer_resolution = 1.0e-7;  ///< edge time-stamp tick [s]
  double pulse_timeout = 0.02;             ///< no edge for this long: velocity is zero [s]
  double velocity_cutoff = 500.0;          ///< low-pass of the finite-difference velocity [Hz]
  double acceleration_cutoff = 60.0;       ///< 2nd-order low-pass of the link acceleration [Hz]
  double angle_noise = 0.0;                ///< white noise on both angles, std [rad]
  int actuation_delay_samples = 1;         ///< command applied this many periods later [-]

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "sensors") const;
};

}  // namespace seaforce
