#include "seaforce/model/sea_parameters.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce {

// Ranges cover bench-top to large actuators with margin; they reject zero or negative values
// where Eq. (8) would divide by zero or create energy.
std::optional<std::string> SeaParameters::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.positive("spring_stiffness", spring_stiffness, 1.0e6, "Nm/rad")
      .in_range("spring_damping", spring_damping, 0.0, 1.0e3, "Nm s/rad")
      .positive("torque_constant", torque_constant, 100.0, "Nm/A")
      .positive("motor_inertia", motor_inertia, 10.0, "kg m^2")
      .positive("link_inertia", link_inertia, 10.0, "kg m^2")
      .in_range("motor_friction", motor_friction, 0.0, 100.0, "Nm")
      .in_range("motor_viscous_friction", motor_viscous_friction, 0.0, 100.0, "Nm s/rad")
      .in_range("link_viscous_friction", link_viscous_friction, 0.0, 100.0, "Nm s/rad")
      .positive("motor_torque_limit", motor_torque_limit, 1.0e4, "Nm");
  return v.error();
}

}  // namespace seaforce
