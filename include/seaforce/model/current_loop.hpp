#pragma once
/// The motor drive: an ideal current loop (Section 3, "negligible dynamics") with saturation.
///
///   i = tau_cmd / kt_nominal,   tau_delivered = sat(kt_true i, motor_torque_limit)
///
/// The command is converted to current with the controller's NOMINAL torque constant and turned
/// back into torque by the TRUE one, so a torque-constant mismatch is a loop-gain error
/// kt_true / kt_nominal (ERRATA 12). A non-finite command delivers zero torque.

#include "seaforce/core/numeric.hpp"
#include "seaforce/model/sea_parameters.hpp"

namespace seaforce {

class CurrentLoop {
 public:
  /// Validates both (ConfigError naming plant.torque_constant, plant.motor_torque_limit or
  /// controller.nominal.torque_constant).
  CurrentLoop(const SeaParameters& plant, double nominal_torque_constant);

  /// Motor current for a torque command [A] (before the drive limit).
  [[nodiscard]] double current(double tau_command) const noexcept {
    return tau_command / nominal_torque_constant_;
  }
  /// The torque the motor delivers for a command [Nm]: finite, |.| <= motor_torque_limit.
  [[nodiscard]] double deliver(double tau_command) const noexcept {
    return clamp_symmetric(gain_ * tau_command, limit_);
  }
  /// kt_true / kt_nominal [-]: 1 for a perfect model.
  [[nodiscard]] double gain() const noexcept { return gain_; }

 private:
  double nominal_torque_constant_;
  double gain_;
  double limit_;
};

}  // namespace seaforce
