#pragma once
/// The equivalent control (19) of the integral sliding surface, shared by ISM/ILA/ILAR and STW:
///
///   tau_eq = -k_p e - k_d e' + (Jm/k) tau_d'' + tau_d + Jm theta_h''-hat
///
/// with e = tau_s - tau_d. The + Jm theta_h''-hat sign is the derived one (ERRATA 1): it cancels
/// the - Jm theta_h'' of the plant (Jm/k) tau_s'' + tau_s = tau_m - Jm theta_h''.

#include "seaforce/control/controller.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

[[nodiscard]] constexpr double integral_equivalent_control(const EquivalentControlGains& pd,
                                                           const NominalModel& nominal,
                                                           const ControllerInput& in, double e,
                                                           double e_dot,
                                                           bool acceleration_feedforward) noexcept {
  double tau_eq =
      -pd.k_p * e - pd.k_d * e_dot + nominal.motor_time_constant_sq() * in.tau_d_ddot + in.tau_d;
  if (acceleration_feedforward) tau_eq += nominal.motor_inertia * in.alpha_h;
  return tau_eq;
}

}  // namespace seaforce
