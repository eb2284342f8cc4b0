#pragma once
/// What a controller believes about the actuator. Kept apart from SeaParameters (the truth) so
/// that model mismatch is explicit; by default both hold the Table 1 values.

#include <optional>
#include <string>

#include "seaforce/core/field_spec.hpp"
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
  /// The fields, with the same ranges as the true plant (SeaParameters::validate): the belief
  /// must be physical too.
  template <class V>
  void visit(V& v) {
    v.field("spring_stiffness", spring_stiffness,
            {"Nm/rad", positive(1.0e6),
             "the controller's belief of k; defaults to plant.spring_stiffness"});
    v.field("motor_inertia", motor_inertia,
            {"kg m^2", positive(10.0),
             "the controller's belief of J_m; defaults to plant.motor_inertia"});
    v.field("link_inertia", link_inertia,
            {"kg m^2", positive(10.0),
             "the controller's belief of J_l; defaults to plant.link_inertia"});
    v.field("torque_constant", torque_constant,
            {"Nm/A", positive(100.0),
             "the controller's belief of k_t; defaults to plant.torque_constant"});
  }
  [[nodiscard]] std::optional<std::string> validate(
      const std::string& prefix = "controller.nominal") const;
};

}  // namespace seaforce
