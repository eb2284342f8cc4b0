#include "seaforce/control/any_controller.hpp"

#include "seaforce/core/config_error.hpp"

namespace seaforce {

SlidingModeController::Parameters sliding_mode_parameters(const ControllerConfig& config) noexcept {
  SlidingModeController::Parameters p;
  p.nominal = config.nominal;
  p.lambda = resolve_surface_gains(config).lambda1;
  p.switching_gain = config.switching_gain;
  p.acceleration_feedforward = config.acceleration_feedforward;
  p.torque_limit = config.torque_limit;
  return p;
}

IntegralSlidingModeController::Parameters integral_sliding_mode_parameters(
    const ControllerConfig& config) noexcept {
  IntegralSlidingModeController::Parameters p;
  p.nominal = config.nominal;
  switch (config.kind) {
    case ControllerKind::kIla:
      p.boundary = BoundaryKind::kLinear;
      break;
    case ControllerKind::kIlar:
      p.boundary = BoundaryKind::kLinearResonator;
      break;
    default:
      p.boundary = BoundaryKind::kSign;
      break;
  }
  const SurfaceGains gains = resolve_surface_gains(config);
  p.lambda1 = gains.lambda1;
  p.lambda2 = gains.lambda2;
  p.switching_gain = config.switching_gain;
  p.boundary_layer = config.boundary_layer;
  p.reset_threshold = config.reset_threshold;
  p.reinitialize = config.reinitialize;
  p.acceleration_feedforward = config.acceleration_feedforward;
  p.torque_limit = config.torque_limit;
  p.resonator = config.resonator;
  return p;
}

SuperTwistingController::Parameters super_twisting_parameters(
    const ControllerConfig& config) noexcept {
  SuperTwistingController::Parameters p;
  p.nominal = config.nominal;
  const SurfaceGains gains = resolve_surface_gains(config);
  p.lambda1 = gains.lambda1;
  p.lambda2 = gains.lambda2;
  p.proportional_gain = config.stw.proportional_gain;
  p.integral_gain = config.stw.integral_gain;
  p.integral_limit = config.stw.integral_limit;
  p.reset_threshold = config.reset_threshold;
  p.reinitialize = config.reinitialize;
  p.acceleration_feedforward = config.acceleration_feedforward;
  p.torque_limit = config.torque_limit;
  return p;
}

PassivePidController::Parameters passive_pid_parameters(const ControllerConfig& config) noexcept {
  const PassivePidConfig& gains = config.kind == ControllerKind::kPd ? config.pd : config.pid;
  PassivePidController::Parameters p;
  p.nominal = config.nominal;
  p.p_gain = gains.p_gain;
  p.i_gain = gains.i_gain;
  p.d_gain = gains.d_gain;
  p.integral_rolloff = gains.integral_rolloff;
  p.derivative_cutoff = gains.derivative_cutoff;
  p.feedforward_gain = gains.feedforward_gain;
  p.torque_limit = config.torque_limit;
  return p;
}

AdaptiveController::Parameters adaptive_parameters(const ControllerConfig& config) noexcept {
  const AdaptiveConfig& a = config.adaptive;
  AdaptiveController::Parameters p;
  p.nominal = config.nominal;
  p.reference_bandwidth = a.reference_bandwidth;
  p.tracking_bandwidth = a.tracking_bandwidth;
  p.adaptation_rate_b = a.adaptation_rate_b;
  p.adaptation_rate_c = a.adaptation_rate_c;
  p.forgetting = a.forgetting;
  p.robust_gain = a.robust_gain;
  p.initial_b = a.initial_b;
  p.initial_c = a.initial_c;
  p.estimate_limit = a.estimate_limit;
  p.torque_limit = config.torque_limit;
  return p;
}

namespace {
AnyController::Law build_law(const ControllerConfig& config, double dt) {
  switch (config.kind) {
    case ControllerKind::kSm:
      return SlidingModeController(sliding_mode_parameters(config), dt);
    case ControllerKind::kIsm:
    case ControllerKind::kIla:
    case ControllerKind::kIlar:
      return IntegralSlidingModeController(integral_sliding_mode_parameters(config), dt);
    case ControllerKind::kStw:
      return SuperTwistingController(super_twisting_parameters(config), dt);
    case ControllerKind::kPid:
    case ControllerKind::kPd:
      return PassivePidController(passive_pid_parameters(config), dt);
    case ControllerKind::kAdaptive:
      return AdaptiveController(adaptive_parameters(config), dt);
  }
  throw ConfigError("controller.kind: unknown controller kind");
}

/// The config itself once it has passed validate(), so that errors name the YAML fields.
const ControllerConfig& validated(const ControllerConfig& config) {
  if (auto error = config.validate()) throw ConfigError(*error);
  return config;
}
}  // namespace

AnyController::AnyController() : AnyController(ControllerConfig{}, 1.0 / 3000.0) {}

AnyController::AnyController(const ControllerConfig& config, double dt)
    : config_(validated(config)), dt_(dt), law_(build_law(config, dt)) {}

void AnyController::configure(const ControllerConfig& config, double dt) {
  Law law = build_law(validated(config), dt);
  law_ = std::move(law);
  config_ = config;
  dt_ = dt;
}

void AnyController::reset() noexcept {
  std::visit([](auto& law) noexcept { law.reset(); }, law_);
}

AnyController::State AnyController::state() const noexcept {
  return std::visit([](const auto& law) noexcept -> State { return law.state(); }, law_);
}

AnyController make_controller(const ControllerConfig& config, double dt) {
  return AnyController(config, dt);
}

}  // namespace seaforce
