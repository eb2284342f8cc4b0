#include "seaforce/model/current_loop.hpp"

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

CurrentLoop::CurrentLoop(const SeaParameters& plant, double nominal_torque_constant)
    : nominal_torque_constant_(nominal_torque_constant), gain_(0.0), limit_(0.0) {
  if (const auto error = plant.validate()) throw ConfigError(*error);
  Validator("controller.nominal")
      .positive("torque_constant", nominal_torque_constant, 100.0, "Nm/A")
      .throw_if_invalid();
  gain_ = plant.torque_constant / nominal_torque_constant;
  limit_ = plant.motor_torque_limit;
}

}  // namespace seaforce
