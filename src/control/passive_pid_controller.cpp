#include "seaforce/control/passive_pid_controller.hpp"

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {
/// The derivative state is bounded to this many times the rate at which D e_p' alone reaches the
/// torque limit: beyond it the command saturates anyway, and a glitch decays in a few samples.
constexpr double kDerivativeMargin = 10.0;
/// Bound of the (unused, logged) derivative state when D = 0 [Nm/s].
constexpr double kUnusedDerivativeLimit = 1.0e9;
}  // namespace

std::optional<std::string> PassivePidLaw::Parameters::validate(const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

PassivePidLaw::Parameters PassivePidLaw::configure(const Parameters& parameters, double dt) {
  integrator = FirstOrderFilter::leaky_integrator(parameters.integral_rolloff, dt);
  derivative_filter = FirstOrderFilter::low_pass(parameters.derivative_cutoff, dt);
  integral_limit = parameters.i_gain > 0.0 ? parameters.torque_limit / parameters.i_gain : 0.0;
  derivative_limit = parameters.d_gain > 0.0
                         ? kDerivativeMargin * parameters.torque_limit / parameters.d_gain
                         : kUnusedDerivativeLimit;
  return parameters;
}

EquivalentPdGains PassivePidLaw::equivalent_pd_gains(const Parameters& p) const noexcept {
  return fixed_pd(p.p_gain, p.d_gain,
                  p.i_gain == 0.0 ? "passive PD: P and D"
                                  : "passive PID: P and D only (the rolled-off integral and the "
                                    "derivative filter are left out)");
}

}  // namespace seaforce
