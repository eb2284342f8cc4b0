#pragma once
/// The skeleton every force-control law shares, so that a law writes its law and nothing else.
///
/// LawController<Law> owns
///   - the constructors: default (the law's default parameters at 3 kHz) and (parameters, dt);
///   - configure(): validates the parameters and the period (ConfigError naming the field), lets
///     the law set itself up on a copy, and changes *this only when that succeeded;
///   - update(): the input guard (a NaN/Inf input gives zero torque and kStatusInvalidInput, and
///     leaves the state untouched), the spring-torque measurement, the commit of the law's next
///     state only when the command (and the state, if it says how) is finite, and the last step
///     finalize_torque(): NaN/Inf become zero torque, the rest is clamped to the torque limit;
///   - reset(), state(), parameters(), dt().
///
/// A law is a small type that the controller holds by value:
///
// clang-format off
///   struct MyLaw {
///     static constexpr bool kOutputsSlidingVariable = false;       // fills ControllerOutput::w
///     static constexpr bool kOutputsReferenceModelTorque = false;  // fills ControllerOutput::tau_r
///     static constexpr const char* kClassName = "MyController";    // Python's class name
///     static constexpr const char* kSummary = "one line";
///     struct Parameters {                    // with `nominal` and `torque_limit`
///       NominalModel nominal;
///       double torque_limit = 2.0;           ///< [Nm]
///       double gain = 1.0;
///       template <class V> void visit(V& v); // every field once: name, unit, range, doc
///       std::optional<std::string> validate(const std::string& prefix = "controller") const;
///     };
///     struct State {
///       double memory = 0.0;
///       template <class V> void visit(V& v); // every field once, for Python and the tests
///       bool finite() const noexcept;        // optional: part of the commit test
///     };
///     // Not real-time, host only: sets up the law's building blocks for validated parameters
///     // and returns them with every automatic value resolved (what parameters() reports).
///     // May throw ConfigError.
///     Parameters configure(const Parameters& validated, double dt);
///     // Every number configure() computed, for law_image.hpp: the target restores them.
///     template <class V> void visit_configuration(V& v);
///     State initial_state(const Parameters& p) const noexcept;  // optional: State{} otherwise
///     // Real-time: the raw motor torque (LawStep below: the parameters, the input, the
///     // measured spring torque, the next state to write, the output's other fields).
///     double command(const LawStep<Parameters, State>& step) const noexcept;
///     // Optional: the PD of Eq. (17) (equivalent_pd_gains.hpp), for `seaforce analyze`.
///     EquivalentPdGains equivalent_pd_gains(const Parameters& p) const noexcept;
///   };
///   class MyController final : public LawController<MyLaw> {
///    public:
///     using LawController::LawController;
///   };
// clang-format on
///
/// On a target without the configuration code (docs/embedded.md) the controller is built
/// with `MyController c{kUnconfigured};` and filled by restore_image() (law_image.hpp) from
/// the image the host saved after configure(): configure() and validate() are then never
/// instantiated, and nothing of them is linked.
///
/// update() is then noexcept, allocation-free and returns a finite |tau_m| <= torque_limit for
/// any input, whatever command() computes.

#include <optional>
#include <string>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/controller.hpp"
#include "seaforce/control/equivalent_pd_gains.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

/// The control period used by a default-constructed controller [s].
inline constexpr double kDefaultControlPeriod = 1.0 / 3000.0;
/// The longest control period a law accepts [s].
inline constexpr double kMaxControlPeriod = 0.1;

/// The tag of the constructor that leaves a controller to be filled by restore_image().
struct Unconfigured {
  explicit constexpr Unconfigured() = default;
};
inline constexpr Unconfigured kUnconfigured{};

/// What a law's command() reads and writes in one update().
template <class Parameters, class State>
struct LawStep {
  const Parameters& p;            ///< as configured
  const ControllerInput& in;      ///< every field finite
  MeasuredSpringTorque measured;  ///< tau_s and tau_s' through the nominal stiffness
  State& next;                    ///< starts as the current state; the law writes the new one
  ControllerOutput& out;          ///< the law may set w, tau_r and status flags
};

template <class Law>
class LawController {
 public:
  using LawType = Law;
  using Parameters = typename Law::Parameters;
  using State = typename Law::State;
  /// Which ControllerOutput fields the law fills (controller_registry.hpp reads them).
  static constexpr bool kOutputsSlidingVariable = Law::kOutputsSlidingVariable;
  static constexpr bool kOutputsReferenceModelTorque = Law::kOutputsReferenceModelTorque;

  LawController() { configure(Parameters{}, kDefaultControlPeriod); }
  LawController(const Parameters& parameters, double dt) { configure(parameters, dt); }
  /// The law's default members, to be restored from an image (law_image.hpp) before use.
  explicit LawController(Unconfigured) noexcept { reset(); }

  /// Not real-time: validates (ConfigError naming the field, the value and the range), then
  /// configures. On an error nothing of *this has changed.
  void configure(const Parameters& parameters, double dt) {
    if (auto error = parameters.validate()) throw ConfigError(*error);
    Validator("controller").positive("dt", dt, kMaxControlPeriod, "s").throw_if_invalid();
    Law law = law_;
    const Parameters resolved = law.configure(parameters, dt);
    law_ = law;
    parameters_ = resolved;
    dt_ = dt;
    reset();
  }

  void reset() noexcept {
    if constexpr (requires(const Law& l) { l.initial_state(parameters_); }) {
      state_ = law_.initial_state(parameters_);
    } else {
      state_ = State{};
    }
  }

  /// Real-time safe: no allocation, no exception; finite |tau_m| <= torque_limit.
  [[nodiscard]] ControllerOutput update(const ControllerInput& in) noexcept {
    if (!input_is_finite(in)) return invalid_input_output();
    const MeasuredSpringTorque measured =
        measure_spring_torque(in, parameters_.nominal.spring_stiffness);
    ControllerOutput out;
    State next = state_;
    const double raw =
        law_.command(LawStep<Parameters, State>{parameters_, in, measured, next, out});
    const bool commit = is_finite(raw) && state_is_finite(next);
    if (commit) state_ = next;
    // The result is assembled from scalars rather than returned as `out`: command() wrote out
    // field by field in memory, and copying it out as a block reads 16 bytes across two 8-byte
    // stores still in flight, which cannot be forwarded (a stall per update in the closed loop).
    ControllerStatus status = out.status;
    const double tau_m = finalize_torque(commit ? raw : kNaN, parameters_.torque_limit, status);
    return ControllerOutput{tau_m, out.w, out.tau_r, status};
  }

  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] const Parameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] double dt() const noexcept { return dt_; }

  /// Every number configure() left: the resolved parameters (the kind's preset first), the
  /// period and the law's building blocks. For law_image.hpp, which saves and restores it.
  template <class V>
  void visit_configuration(V& v) {
    v.section("parameters", parameters_);
    v.field("dt", dt_, FieldSpec{"s", {}, "control period"});
    v.section("law", law_);
  }
  /// The PD of Eq. (17) the configured law closes the loop with, when the law says.
  [[nodiscard]] EquivalentPdGains equivalent_pd_gains() const noexcept requires
      requires(const Law& l, const Parameters& p) {
    l.equivalent_pd_gains(p);
  }
  { return law_.equivalent_pd_gains(parameters_); }

 protected:
  /// The configured law, for the accessors a controller adds (its gains, its filters).
  [[nodiscard]] const Law& law() const noexcept { return law_; }

 private:
  static bool state_is_finite(const State& s) noexcept {
    if constexpr (requires { s.finite(); }) {
      return s.finite();
    } else {
      return true;
    }
  }

  Law law_;
  Parameters parameters_{};
  double dt_ = kDefaultControlPeriod;
  State state_{};
};

}  // namespace seaforce
