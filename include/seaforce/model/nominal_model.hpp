#pragma once
/// What a controller believes about the actuator. Kept apart from SeaParameters (the truth) so
/// that model mismatch is explicit; by default both hold the Table 1 values.

#include <optional>
#include <string>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/model/sea_parameters.hpp"

namespace seaforce {

/// A belief about a plant quantity: the plant's unit and range (plant_fields) with its own
/// description.
[[nodiscard]] constexpr FieldSpec belief_of(const FieldSpec& plant, std::string_view doc) noexcept {
  return {plant.unit, plant.range, doc};
}

struct NominalModel {
  // The defaults are the plant's (Table 1): with no mismatch configured, the belief is the truth.
  double spring_stiffness = SeaParameters{}.spring_stiffness;  ///< k [Nm/rad]
  double motor_inertia = SeaParameters{}.motor_inertia;        ///< Jm [kg m^2]
  double link_inertia = SeaParameters{}.link_inertia;          ///< Jl [kg m^2]
  /// kt [Nm/A]: converts torque commands to current
  double torque_constant = SeaParameters{}.torque_constant;

  /// Jm / k [s^2]: the leading coefficient of Eq. (10).
  [[nodiscard]] constexpr double motor_time_constant_sq() const noexcept {
    return motor_inertia / spring_stiffness;
  }
  /// The nominal model that matches a plant exactly.
  [[nodiscard]] static NominalModel from(const SeaParameters& plant) noexcept {
    return {plant.spring_stiffness, plant.motor_inertia, plant.link_inertia, plant.torque_constant};
  }
  /// The fields, with the ranges of the true plant's (SeaParameters::visit): the belief must be
  /// physical too.
  template <class V>
  void visit(V& v) {
    v.field("spring_stiffness", spring_stiffness,
            belief_of(plant_fields::kSpringStiffness,
                      "the controller's belief of k; defaults to plant.spring_stiffness"));
    v.field("motor_inertia", motor_inertia,
            belief_of(plant_fields::kMotorInertia,
                      "the controller's belief of J_m; defaults to plant.motor_inertia"));
    v.field("link_inertia", link_inertia,
            belief_of(plant_fields::kLinkInertia,
                      "the controller's belief of J_l; defaults to plant.link_inertia"));
    v.field("torque_constant", torque_constant,
            belief_of(plant_fields::kTorqueConstant,
                      "the controller's belief of k_t; defaults to plant.torque_constant"));
  }
  [[nodiscard]] std::optional<std::string> validate(
      const std::string& prefix = "controller.nominal") const;
};

}  // namespace seaforce
