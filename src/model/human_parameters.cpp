#include "seaforce/model/human_parameters.hpp"

#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<ValidationError> HumanParameters::check(std::string_view prefix) const {
  return check_fields(*this, prefix);
}

std::optional<std::string> HumanParameters::validate(const std::string& prefix) const {
  return message_of(check(prefix));
}

std::optional<ValidationError> ContactParameters::check(std::string_view prefix) const {
  if (auto error = check_fields(*this, prefix)) return error;
  if (side != 1.0 && side != -1.0) {
    return ValidationError{std::string(prefix) + ".side", format_number(side), "-1, 1", "",
                           "is not allowed: +1 (theta_h > position) or -1"};
  }
  return std::nullopt;
}

std::optional<std::string> ContactParameters::validate(const std::string& prefix) const {
  return message_of(check(prefix));
}

}  // namespace seaforce
