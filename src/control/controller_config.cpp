#include "seaforce/control/controller_config.hpp"

#include <array>
#include <utility>

#include "parameter_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {
struct KindEntry {
  ControllerKind kind;
  std::string_view name;
  std::string_view description;
};

constexpr std::array<KindEntry, 8> kKinds{{
    {ControllerKind::kSm, "sm",
     "first-order sliding mode: surface (12), equivalent control (14), g sign(w)"},
    {ControllerKind::kIsm, "ism",
     "integral sliding mode: surface (18), equivalent control (19), g sign(w), reset (20)"},
    {ControllerKind::kIla, "ila",
     "integral sliding mode with the linear boundary layer Phi of Eq. (7)"},
    {ControllerKind::kIlar, "ilar",
     "ILA plus the resonator k_r R(s) of Eqs. (21)-(22) at the task frequency"},
    {ControllerKind::kStw, "stw",
     "super-twisting on the integral surface (18) with equivalent control (19)"},
    {ControllerKind::kPid, "pid",
     "passive PID: feed-forward + P + D + integral rolled off at f_ro (ERRATA 7)"},
    {ControllerKind::kPd, "pd",
     "passive PD placed on the wood load, feed-forward 1 + Jm/J_W (ERRATA 8)"},
    {ControllerKind::kAdaptive, "adaptive",
     "adaptive control of Appendix B: reference model (26), law (27), adaptation (28)"},
}};
}  // namespace

std::string_view to_string(ControllerKind kind) noexcept {
  for (const KindEntry& entry : kKinds) {
    if (entry.kind == kind) return entry.name;
  }
  return "unknown";
}

std::optional<ControllerKind> parse_controller_kind(std::string_view name) noexcept {
  for (const KindEntry& entry : kKinds) {
    if (entry.name == name) return entry.kind;
  }
  return std::nullopt;
}

std::string_view describe(ControllerKind kind) noexcept {
  for (const KindEntry& entry : kKinds) {
    if (entry.kind == kind) return entry.description;
  }
  return "unknown controller kind";
}

std::optional<std::string> ControllerConfig::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.require(to_string(kind) != "unknown", "kind", "unknown controller kind");
  if (!v.ok()) return v.error();
  if (auto error = nominal.validate(control_checks::nominal_prefix(prefix))) return error;

  control_checks::surface_gains(v, "lambda1", lambda1, "lambda2", lambda2);
  v.in_range("switching_gain", switching_gain, 0.0, control_checks::kMaxSwitchingGain, "Nm");
  v.positive("boundary_layer", boundary_layer, control_checks::kMaxSurfaceRate, "Nm/s");
  v.positive("reset_threshold", reset_threshold, control_checks::kMaxSurfaceRate, "Nm/s");
  control_checks::torque_limit(v, torque_limit);
  control_checks::resonator(v, "resonator.", resonator.frequency, resonator.damping,
                            resonator.gain);
  control_checks::super_twisting(v, "stw.", stw.proportional_gain, stw.integral_gain,
                                 stw.integral_limit);
  for (const auto& [section, gains] :
       {std::pair<const char*, const PassivePidConfig*>{"pid.", &pid}, {"pd.", &pd}}) {
    control_checks::passive_pid(v, section, gains->p_gain, gains->i_gain, gains->d_gain,
                                gains->integral_rolloff, gains->derivative_cutoff,
                                gains->feedforward_gain);
  }
  control_checks::adaptive(
      v, "adaptive.",
      {adaptive.reference_bandwidth, adaptive.tracking_bandwidth, adaptive.adaptation_rate_b,
       adaptive.adaptation_rate_c, adaptive.forgetting, adaptive.robust_gain, adaptive.initial_b,
       adaptive.initial_c, adaptive.estimate_limit});
  return v.error();
}

}  // namespace seaforce
