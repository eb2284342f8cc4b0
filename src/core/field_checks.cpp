#include "seaforce/core/field_checks.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce {

std::string to_string(const Range& range) {
  std::string text = (range.lo_open ? "(" : "[") + format_number(range.lo) + ", " +
                     format_number(range.hi) + (range.hi_open ? ")" : "]");
  return range.automatic ? text + " or auto" : text;
}

std::string ValidationError::message() const {
  return path + " = " + value + " is out of range: allowed " + allowed +
         (unit.empty() ? std::string() : " " + unit);
}

std::string RangeChecker::path(std::string_view name) const {
  return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
}

void RangeChecker::field(std::string_view name, double& value, const FieldSpec& spec) {
  if (error_ || spec.range.contains(value)) return;
  Range shown = spec.range;
  shown.automatic = false;  // messages state the numeric range; `auto` is in the docs
  error_ =
      ValidationError{path(name), format_number(value), to_string(shown), std::string(spec.unit)};
}

}  // namespace seaforce
