#pragma once
/// The one list of the control laws and of the controller kinds a scenario can choose.
///
/// ControllerLaws is the type list of the law classes: AnyController's variant, the variant of
/// their Parameters that ControllerConfig holds, and the Python classes come from it. The
/// registry table has one row per `controller.kind`: its name, a one-line description, and its
/// preset, the law's Parameters the kind starts from. A kind is a law with a preset: ILA and
/// ILAR are ISM with another boundary, PD is the PID with Section 5's PD gains.
///
/// Adding a controller: its header and source, one ControllerKind enumerator and one row here
/// (and the law in ControllerLaws when it is a new class), its tests and its doc section.
/// Everything that lists kinds (name parsing, `seaforce controllers`, the field table, the
/// docs, Python's ControllerKind, the benchmarks, the tests) iterates this table.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>

#include "seaforce/control/adaptive_controller.hpp"
#include "seaforce/control/disturbance_observer_controller.hpp"
#include "seaforce/control/integral_sliding_mode_controller.hpp"
#include "seaforce/control/passive_pid_controller.hpp"
#include "seaforce/control/sliding_mode_controller.hpp"
#include "seaforce/control/super_twisting_controller.hpp"

namespace seaforce {

/// A list of law classes, and the variants derived from it.
template <class... Laws>
struct LawList {
  using Variant = std::variant<Laws...>;
  using Parameters = std::variant<typename Laws::Parameters...>;
  using States = std::variant<typename Laws::State...>;
  static constexpr std::size_t size = sizeof...(Laws);
};

using ControllerLaws =
    LawList<SlidingModeController, IntegralSlidingModeController, SuperTwistingController,
            PassivePidController, AdaptiveController, DisturbanceObserverController>;

/// The Parameters of any law of ControllerLaws, alternatives in the same order.
using LawParameters = ControllerLaws::Parameters;

/// Dense from 0 in the order of the registry rows.
enum class ControllerKind : std::uint8_t {
  kSm,
  kIsm,
  kIla,
  kIlar,
  kStw,
  kPid,
  kPd,
  kAdaptive,
  kDob,
};

struct ControllerRow {
  ControllerKind kind;
  std::string_view name;         ///< the value of `controller.kind`
  std::string_view description;  ///< one line, for `seaforce controllers` and the docs
  std::size_t law;               ///< index of the law class in ControllerLaws
  LawParameters (*preset)();     ///< the parameters the kind starts from
};

namespace registry_detail {
template <class T, class... Ts>
constexpr std::size_t index_of(LawList<Ts...>) noexcept {
  constexpr bool matches[] = {std::is_same_v<T, Ts>...};
  for (std::size_t i = 0; i < sizeof...(Ts); ++i) {
    if (matches[i]) return i;
  }
  return sizeof...(Ts);
}
}  // namespace registry_detail

/// The position of a law class in ControllerLaws.
template <class Law>
inline constexpr std::size_t kLawIndex = registry_detail::index_of<Law>(ControllerLaws{});

/// A row for the law class Law whose preset is what Preset{}() returns.
template <class Law, class Preset>
constexpr ControllerRow law_row(ControllerKind kind, std::string_view name,
                                std::string_view description, Preset) {
  static_assert(kLawIndex<Law> < ControllerLaws::size, "the law is not in ControllerLaws");
  static_assert(std::is_same_v<std::invoke_result_t<Preset>, typename Law::Parameters>);
  return {kind, name, description, kLawIndex<Law>, []() -> LawParameters {
            return LawParameters(std::in_place_index<kLawIndex<Law>>, Preset{}());
          }};
}

inline constexpr std::array kControllerRegistry{
    law_row<SlidingModeController>(
        ControllerKind::kSm, "sm",
        "first-order sliding mode: surface (12), equivalent control (14), g sign(w)",
        [] { return SlidingModeController::Parameters{}; }),
    law_row<IntegralSlidingModeController>(
        ControllerKind::kIsm, "ism",
        "integral sliding mode: surface (18), equivalent control (19), g sign(w), reset (20)",
        [] { return IntegralSlidingModeController::Parameters{}; }),
    law_row<IntegralSlidingModeController>(
        ControllerKind::kIla, "ila",
        "integral sliding mode with the linear boundary layer Phi of Eq. (7)",
        [] {
          IntegralSlidingModeController::Parameters p;
          p.boundary = BoundaryKind::kLinear;
          return p;
        }),
    law_row<IntegralSlidingModeController>(
        ControllerKind::kIlar, "ilar",
        "ILA plus the resonator k_r R(s) of Eqs. (21)-(22) at the task frequency",
        [] {
          IntegralSlidingModeController::Parameters p;
          p.boundary = BoundaryKind::kLinearResonator;
          return p;
        }),
    law_row<SuperTwistingController>(
        ControllerKind::kStw, "stw",
        "super-twisting on the integral surface (18) with equivalent control (19)",
        [] { return SuperTwistingController::Parameters{}; }),
    law_row<PassivePidController>(
        ControllerKind::kPid, "pid",
        "passive PID: feed-forward + P + D + integral rolled off at f_ro (ERRATA 7)",
        [] { return PassivePidController::Parameters{}; }),
    // Section 5's gains; the feed-forward is the static inverse of the wood-load plant,
    // 1 + Jm/J_W = 2.64 (ERRATA 8).
    law_row<PassivePidController>(
        ControllerKind::kPd, "pd",
        "passive PD placed on the wood load, feed-forward 1 + Jm/J_W (ERRATA 8)",
        [] {
          PassivePidController::Parameters p;
          p.p_gain = 1.3;
          p.i_gain = 0.0;
          p.d_gain = 0.078;
          p.feedforward_gain = 2.64;
          return p;
        }),
    law_row<AdaptiveController>(
        ControllerKind::kAdaptive, "adaptive",
        "adaptive control of Appendix B: reference model (26), law (27), adaptation (28)",
        [] { return AdaptiveController::Parameters{}; }),
    law_row<DisturbanceObserverController>(
        ControllerKind::kDob, "dob",
        "disturbance observer: plant-inverse feed-forward + PD, first-order Q-filter estimate",
        [] { return DisturbanceObserverController::Parameters{}; }),
};

static_assert(
    [] {
      for (std::size_t i = 0; i < kControllerRegistry.size(); ++i) {
        if (static_cast<std::size_t>(kControllerRegistry[i].kind) != i) return false;
      }
      return true;
    }(),
    "ControllerKind enumerators are the registry's row positions");

/// The row of a kind (kinds are dense, so this is an index).
[[nodiscard]] const ControllerRow& controller_row(ControllerKind kind) noexcept;
/// "sm", "ism", ...; "unknown" for a value outside the enum.
[[nodiscard]] std::string_view to_string(ControllerKind kind) noexcept;
/// nullopt for an unknown name.
[[nodiscard]] std::optional<ControllerKind> parse_controller_kind(std::string_view name) noexcept;
/// One line describing the law, for `seaforce controllers`.
[[nodiscard]] std::string_view describe(ControllerKind kind) noexcept;

/// Whether a kind's law outputs a sliding variable (ControllerOutput::w) or a reference-model
/// torque (ControllerOutput::tau_r): each law class states it (kOutputsSlidingVariable, ...).
[[nodiscard]] bool outputs_sliding_variable(ControllerKind kind) noexcept;
[[nodiscard]] bool outputs_reference_model_torque(ControllerKind kind) noexcept;

}  // namespace seaforce
