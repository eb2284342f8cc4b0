#pragma once
/// What a controller believes about the actuator. Kept apart from SeaParameters (the truth) so
/// that model mismatch is explicit; by default both hold the Table 1 values.

#include <optional>
#include <string>

#include "seaforce/model/sea_parameters.hpp"

namespace seaforce {

struct NominalModel {
  double spring_stiffness = 1.040;         ///< k [Nm/rad]
  double motor_inertia = 0.00041;          ///< Jm [kg m^2]
  double link_inertia = kWoodLoadInertia;  ///< Jl [kg m^2]
  double torque_constant = 0.42;           ///< kt [Nm/A]: converts torque commands to current

  /// Jm / k [s^2]: the leading coefficient of Eq. (10).
  [[nodiscard]] constexpr double motor_time_constant_sq() const noexcept {
    return motor_inertia / spring_stiffness;
  }
  /// The nominal model that matches a plant exactly.
  [[nodiscard]] static NominalModel from(const SeaParameters& plant) noexcept {
    return {plant.spring_stiffness, plant.motor_inertia, plant.link_inertia, plant.torque_constant};
  }
  [[nodiscard]] std::optional<std::string> validate(
      const std::string& prefix = "controller.nominal") const;
};

}  // namespace seaforce
