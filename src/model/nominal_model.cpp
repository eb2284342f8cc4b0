#include "seaforce/model/nominal_model.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce {

// The same ranges as the true plant (SeaParameters::validate): the belief must be physical too.
std::optional<std::string> NominalModel::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.positive("spring_stiffness", spring_stiffness, 1.0e6, "Nm/rad")
      .positive("motor_inertia", motor_inertia, 10.0, "kg m^2")
      .positive("link_inertia", link_inertia, 10.0, "kg m^2")
      .positive("torque_constant", torque_constant, 100.0, "Nm/A");
  return v.error();
}

}  // namespace seaforce
