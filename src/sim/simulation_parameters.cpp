#include "seaforce/sim/simulation_parameters.hpp"

#include <string>
#include <type_traits>

#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/field_choices.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<ValidationError> SimulationParameters::check(std::string_view prefix) const {
  if (auto error = check_fields(*this, prefix)) return error;
  if (duration * control_rate < 1.0) {
    return ValidationError{
        std::string(prefix) + ".duration", format_number(duration), "", "s",
        "is shorter than one control period (" + format_number(1.0 / control_rate) + " s)"};
  }
  // A setting the chosen engine never reads is refused rather than ignored.
  const std::string at(prefix);
  if (engine == PlantEngineKind::kMujoco && integrator != PlantIntegrator::kRk4) {
    return ValidationError{at + ".integrator", std::string(*choice_name(integrator)), "", "",
                           "is the builtin engine's integrator: MuJoCo integrates with the "
                           "model's own <option integrator>; leave sim.integrator at rk4"};
  }
  if (engine == PlantEngineKind::kBuiltin) {
    // The mujoco_* fields, found by their declared names: the first one changed from its
    // default is the error.
    SimulationParameters defaults;
    std::optional<ValidationError> unused;
    walk_fields(*this, [&](const std::string& name, const auto& member, const FieldSpec&) {
      using Member = std::remove_cvref_t<decltype(member)>;
      if (unused || !name.starts_with("mujoco_")) return;
      const Member* original = find_member<Member>(defaults, name);
      if (original == nullptr || member == *original) return;
      std::string value;
      if constexpr (std::is_same_v<Member, std::string>) {
        value = "\"" + member + "\"";
      } else if constexpr (std::is_same_v<Member, bool>) {
        value = member ? "true" : "false";
      }
      unused = ValidationError{at + "." + name, value, "", "",
                               "is read only by sim.engine = mujoco, and sim.engine is builtin"};
    });
    if (unused) return unused;
  }
  return std::nullopt;
}

std::optional<std::string> SimulationParameters::validate(const std::string& prefix) const {
  return message_of(check(prefix));
}

}  // namespace seaforce
