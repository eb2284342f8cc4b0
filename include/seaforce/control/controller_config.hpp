#pragma once
/// The configuration of any controller, as a scenario file's `controller:` section holds it:
/// the kind (a row of the registry, controller_registry.hpp) and the Parameters of that kind's
/// law, nothing else. The fields every law declares (the nominal model and the torque limit)
/// are reached through nominal() and torque_limit(); the others through the law's Parameters:
///
///   ControllerConfig c(ControllerKind::kIlar);               // ILAR's preset
///   c.parameters<IntegralSlidingModeController::Parameters>().resonator.gain = 0.3;
///   c.nominal().spring_stiffness = 1.2;
///   c.set_kind(ControllerKind::kIla);                        // see set_kind()
///
/// A scenario file names the same fields flat under `controller:` (controller.switching_gain,
/// controller.resonator.gain): only the fields the kind's law declares in its visit() exist.

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "seaforce/control/controller_registry.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

/// f(the active alternative) without std::visit's bad_variant_access path (the alternatives are
/// plain structs, so the variant is never valueless): safe in the real-time loop.
template <std::size_t I = 0, class Variant, class F>
decltype(auto) visit_law(Variant& law, F&& f) noexcept {
  if constexpr (I + 1 == std::variant_size_v<std::remove_const_t<Variant>>) {
    return f(*std::get_if<I>(&law));
  } else {
    if (law.index() == I) return f(*std::get_if<I>(&law));
    return visit_law<I + 1>(law, std::forward<F>(f));
  }
}

class ControllerConfig {
 public:
  /// ILA, Section 5's values with the ERRATA corrections.
  ControllerConfig() : ControllerConfig(ControllerKind::kIla) {}
  /// The kind's preset.
  explicit ControllerConfig(ControllerKind kind);

  [[nodiscard]] ControllerKind kind() const noexcept { return kind_; }
  /// Changes the law. Every field the new kind declares keeps its value here when that value
  /// differs from the current kind's preset (it was set on purpose); every other field takes
  /// the new kind's preset. Setting the current kind changes nothing.
  void set_kind(ControllerKind kind);

  [[nodiscard]] const LawParameters& law() const noexcept { return law_; }
  /// The active law's Parameters; std::bad_variant_access when the kind's law is another.
  template <class P>
  [[nodiscard]] P& parameters() {
    return std::get<P>(law_);
  }
  template <class P>
  [[nodiscard]] const P& parameters() const {
    return std::get<P>(law_);
  }

  [[nodiscard]] NominalModel& nominal() noexcept {
    return visit_law(law_, [](auto& p) noexcept -> NominalModel& { return p.nominal; });
  }
  [[nodiscard]] const NominalModel& nominal() const noexcept {
    return visit_law(law_, [](const auto& p) noexcept -> const NominalModel& { return p.nominal; });
  }
  [[nodiscard]] double& torque_limit() noexcept {
    return visit_law(law_, [](auto& p) noexcept -> double& { return p.torque_limit; });
  }
  [[nodiscard]] double torque_limit() const noexcept {
    return visit_law(law_, [](const auto& p) noexcept { return p.torque_limit; });
  }

  /// The active law's fields (its Parameters::visit()).
  template <class V>
  void visit(V& v) {
    std::visit([&v](auto& p) { p.visit(v); }, law_);
  }

  /// The law's own validate(), after checking that its Parameters are the kind's law with the
  /// kind's fields (a boundary changed by hand is refused). Messages name `<prefix>.<field>`.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "controller") const;

 private:
  ControllerKind kind_;
  LawParameters law_;
};

/// The surface gains with NaN replaced (resolve_surface_gains(lambda1, lambda2, nominal)): a
/// law that declares no lambda2 (SM) or no surface at all uses k/Jm and 2 sqrt(k/Jm).
[[nodiscard]] SurfaceGains resolve_surface_gains(const ControllerConfig& config);

}  // namespace seaforce
