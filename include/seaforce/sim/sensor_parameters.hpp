#pragma once
/// The measurement chain between the plant and the controller (ERRATA 11): quantised encoders,
/// velocity estimation, a filtered finite-difference link acceleration, optional noise, and the
/// actuation delay. Seeded: a run is reproducible from its config and seed.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/validation_error.hpp"
#include "seaforce/sim/actuation_delay.hpp"
#include "seaforce/sim/encoder_quantizer.hpp"

namespace seaforce {

enum class VelocityEstimatorKind : std::uint8_t {
  kPulseTiming,       ///< encoder pulse inter-periods, averaged over a period (the prototype)
  kFiniteDifference,  ///< backward difference of the quantised angle, first-order low-pass
};
inline constexpr std::array<std::string_view, 2> kVelocityEstimatorNames = {"pulse_timing",
                                                                            "finite_difference"};
[[nodiscard]] constexpr std::span<const std::string_view> field_choices(
    VelocityEstimatorKind) noexcept {
  return kVelocityEstimatorNames;
}

struct SensorParameters {
  double encoder_resolution_deg = 0.018;  ///< both encoders [deg]; 0 disables quantisation
  EncoderReading encoder_reading = EncoderReading::kFloor;  ///< how both read a count
  VelocityEstimatorKind velocity_estimator = VelocityEstimatorKind::kPulseTiming;
  double pulse_timer_resolution = 1.0e-7;  ///< edge time-stamp tick [s]
  double pulse_timeout = 0.02;             ///< no edge for this long: velocity is zero [s]
  double velocity_cutoff = 500.0;          ///< low-pass of the finite-difference velocity [Hz]
  double acceleration_cutoff = 60.0;       ///< 2nd-order low-pass of the link acceleration [Hz]
  double angle_noise = 0.0;                ///< white noise on both angles, std [rad]
  int actuation_delay_samples = 1;         ///< command applied this many periods later [-]

  // Ranges that depend on the control rate (Nyquist, timer tick against the period) are checked
  // by Scenario::field_error().
  template <class V>
  void visit(V& v) {
    v.field("encoder_resolution_deg", encoder_resolution_deg,
            {"deg", closed(0.0, 10.0),
             "resolution of both encoders (0.018 on the prototype); 0 = no quantisation"});
    v.field("encoder_reading", encoder_reading,
            {.doc = "how both encoders read a count: floor ([n r, (n + 1) r) reads n r, a "
                    "quadrature counter zeroed on an edge) or nearest ([(n - 1/2) r, "
                    "(n + 1/2) r) reads n r; needs encoder_resolution_deg > 0)"});
    v.field("velocity_estimator", velocity_estimator,
            {.doc = "pulse_timing: encoder pulse inter-periods (the prototype); "
                    "finite_difference: low-passed backward difference"});
    v.field("pulse_timer_resolution", pulse_timer_resolution,
            {"s", positive(1.0e-3), "tick of the edge time stamps; at most one plant sub-step"});
    v.field("pulse_timeout", pulse_timeout,
            {"s", positive(10.0),
             "no encoder edge for this long: the velocity reads zero; at least one control "
             "period"});
    v.field("velocity_cutoff", velocity_cutoff,
            {"Hz", positive(5.0e4),
             "low-pass of the finite-difference velocity; at most half sim.control_rate"});
    v.field("acceleration_cutoff", acceleration_cutoff,
            {"Hz", positive(5.0e4),
             "second-order low-pass of the link acceleration estimate; at most half "
             "sim.control_rate"});
    v.field("angle_noise", angle_noise,
            {"rad", closed(0.0, 0.1), "standard deviation of white noise on both angles"});
    v.field("actuation_delay_samples", actuation_delay_samples,
            {"", closed(0, ActuationDelay::kCapacity),
             "the command is applied this many control periods later"});
  }

  /// The first field outside its declared range, named "<prefix>.<field>", or nullopt.
  [[nodiscard]] std::optional<ValidationError> check(std::string_view prefix = "sensors") const;
  /// check()'s message.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "sensors") const;
};

}  // namespace seaforce
