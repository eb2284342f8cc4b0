#pragma once
/// The true physical parameters of the series elastic actuator (Eq. (8), Table 1).
///
///   Jm theta_m'' = tau_motor - tau_s - friction(theta_m')
///   Jl theta_h'' = tau_s - tau_human - tau_contact - b_l theta_h'
///   tau_s        = k (theta_m - theta_h) + d_s (theta_m' - theta_h')
///
/// The plant is simulated from Eq. (8), never from Eq. (10)/(11) (ERRATA 1). These are the
/// *true* values used by the simulator; the controller's belief lives in NominalModel, so that a
/// few percent of model mismatch can be simulated.

#include <optional>
#include <string>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/validation_error.hpp"

namespace seaforce {

/// Table 1 load inertias [kg m^2]. The paper's unit "kg/m^2" is a typo for kg m^2.
inline constexpr double kWoodLoadInertia = 0.00025;
inline constexpr double kMetalLoadInertia = 0.00390;

/// The declarations of the plant quantities the controller's NominalModel believes in too, so
/// that their unit and range are written once.
namespace plant_fields {
inline constexpr FieldSpec kSpringStiffness{"Nm/rad", positive(1.0e6),
                                            "spring stiffness k (Table 1)"};
inline constexpr FieldSpec kTorqueConstant{"Nm/A", positive(100.0),
                                           "motor torque constant k_t (Table 1)"};
inline constexpr FieldSpec kMotorInertia{"kg m^2", positive(10.0), "motor inertia J_m (Table 1)"};
inline constexpr FieldSpec kLinkInertia{
    "kg m^2", positive(10.0),
    "link inertia J_l: 0.00025 wood frame, 0.0039 metal support (Table 1)"};
}  // namespace plant_fields

struct SeaParameters {
  double spring_stiffness = 1.040;         ///< k [Nm/rad], Table 1
  double spring_damping = 0.0;             ///< d_s, internal spring damping [Nm s/rad]
  double torque_constant = 0.42;           ///< kt [Nm/A], Table 1
  double motor_inertia = 0.00041;          ///< Jm [kg m^2], Table 1
  double link_inertia = kWoodLoadInertia;  ///< Jl [kg m^2]: wood frame by default
  /// Motor Coulomb friction [Nm]. Not in Table 1: a few tenths of a Nm explain the prototype's
  /// SM reaching times (ERRATA 12); see docs/model.md for the calibration.
  double motor_friction = 0.1;
  double motor_viscous_friction = 2.0e-4;  ///< [Nm s/rad]
  double link_viscous_friction = 1.0e-3;   ///< bearing friction of the arm support [Nm s/rad]
  double motor_torque_limit = 2.5;         ///< drive saturation of the delivered torque [Nm]

  // Ranges cover bench-top to large actuators with margin; they reject zero or negative values
  // where Eq. (8) would divide by zero or create energy.
  template <class V>
  void visit(V& v) {
    v.field("spring_stiffness", spring_stiffness, plant_fields::kSpringStiffness);
    v.field("spring_damping", spring_damping,
            {"Nm s/rad", closed(0.0, 1.0e3), "internal damping d_s of the spring"});
    v.field("torque_constant", torque_constant, plant_fields::kTorqueConstant);
    v.field("motor_inertia", motor_inertia, plant_fields::kMotorInertia);
    v.field("link_inertia", link_inertia, plant_fields::kLinkInertia);
    v.field("motor_friction", motor_friction,
            {"Nm", closed(0.0, 100.0), "motor Coulomb friction (not in Table 1; ERRATA 12)"});
    v.field("motor_viscous_friction", motor_viscous_friction,
            {"Nm s/rad", closed(0.0, 100.0), "motor viscous friction"});
    v.field("link_viscous_friction", link_viscous_friction,
            {"Nm s/rad", closed(0.0, 100.0), "viscous friction of the link bearing"});
    v.field("motor_torque_limit", motor_torque_limit,
            {"Nm", positive(1.0e4), "saturation of the torque the drive delivers"});
  }

  /// The first field outside its declared range, named "<prefix>.<field>", or nullopt.
  [[nodiscard]] std::optional<ValidationError> check(std::string_view prefix = "plant") const;
  /// check()'s message.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "plant") const;
};

}  // namespace seaforce
