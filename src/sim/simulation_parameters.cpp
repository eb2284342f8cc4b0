#include "seaforce/sim/simulation_parameters.hpp"

#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<ValidationError> SimulationParameters::check(std::string_view prefix) const {
  if (auto error = check_fields(*this, prefix)) return error;
  if (duration * control_rate < 1.0) {
    return ValidationError{
        std::string(prefix) + ".duration", format_number(duration), "", "s",
        "is shorter than one control period (" + format_number(1.0 / control_rate) + " s)"};
  }
  return std::nullopt;
}

std::optional<std::string> SimulationParameters::validate(const std::string& prefix) const {
  return message_of(check(prefix));
}

}  // namespace seaforce
