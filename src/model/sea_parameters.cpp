#include "seaforce/model/sea_parameters.hpp"

#include "seaforce/core/field_checks.hpp"

namespace seaforce {

std::optional<ValidationError> SeaParameters::check(std::string_view prefix) const {
  return check_fields(*this, prefix);
}

std::optional<std::string> SeaParameters::validate(const std::string& prefix) const {
  return message_of(check(prefix));
}

}  // namespace seaforce
