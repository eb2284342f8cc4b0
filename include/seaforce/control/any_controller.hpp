#pragma once
/// Any of the registered controllers behind one value type, chosen at run time from a
/// ControllerConfig (the CLI, Python, scenario files), without virtual calls:
///
///   AnyController c = make_controller(config, 1.0 / 3000.0);   // throws ConfigError
///   c.reset();
///   ControllerOutput out = c.update(input);                     // real-time safe
///
/// It satisfies the Controller concept with Parameters = ControllerConfig. update() and reset()
/// dispatch through std::visit over the std::variant of the law classes of ControllerLaws
/// (controller_registry.hpp); the config's law Parameters configure the law as they are.

#include <variant>

#include "seaforce/control/controller.hpp"
#include "seaforce/control/controller_config.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/control/law_image.hpp"

namespace seaforce {

class AnyController {
 public:
  using Parameters = ControllerConfig;
  using Law = ControllerLaws::Variant;
  using State = ControllerLaws::States;

  /// The default ControllerConfig (ILA) at 3 kHz.
  AnyController();
  /// Same as configure(config, dt).
  AnyController(const ControllerConfig& config, double dt);

  /// Validates the whole config (ConfigError naming `controller.<field>`), then builds and
  /// configures the chosen law. On error the controller is left as it was.
  void configure(const ControllerConfig& config, double dt);
  void reset() noexcept;
  [[nodiscard]] ControllerOutput update(const ControllerInput& in) noexcept {
    return std::visit([&in](auto& law) noexcept { return law.update(in); }, law_);
  }

  /// A copy of the active law's state.
  [[nodiscard]] State state() const noexcept;
  [[nodiscard]] const ControllerConfig& parameters() const noexcept { return config_; }
  [[nodiscard]] ControllerKind kind() const noexcept { return config_.kind(); }
  [[nodiscard]] double dt() const noexcept { return dt_; }

  /// The active law's image (law_image.hpp): every number its configure() left, which
  /// restore_image() on a controller of the same law class, or sf_controller_init() with
  /// kind(), turns back into this controller (reset).
  [[nodiscard]] LawImage image() const noexcept;

  /// The active law, for typed access: std::get_if<IntegralSlidingModeController>(&c.law()).
  [[nodiscard]] const Law& law() const noexcept { return law_; }

 private:
  ControllerConfig config_;
  double dt_ = 1.0 / 3000.0;
  Law law_;
};

/// Validates config and returns the configured controller. Throws ConfigError.
[[nodiscard]] AnyController make_controller(const ControllerConfig& config, double dt);

}  // namespace seaforce
