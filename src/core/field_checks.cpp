#include "seaforce/core/field_checks.hpp"

#include <cmath>

#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {
std::string end_text(double x, bool integer) {
  if (integer && std::isfinite(x) && std::abs(x) < 9e15) {
    return std::to_string(static_cast<long long>(x));
  }
  return format_number(x);
}
}  // namespace

std::string to_string(const Range& range, bool integer) {
  std::string text = (range.lo_open ? "(" : "[") + end_text(range.lo, integer) + ", " +
                     end_text(range.hi, integer) + (range.hi_open ? ")" : "]");
  return range.automatic ? text + " or auto" : text;
}

std::string joined_choices(std::span<const std::string_view> names) {
  std::string text;
  for (const std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

std::string ValidationError::message() const {
  const std::string with_unit = unit.empty() ? std::string() : " " + unit;
  if (!rule.empty()) return path + " = " + value + with_unit + " " + rule;
  return path + " = " + value + " is out of range: allowed " + allowed + with_unit;
}

std::optional<std::string> message_of(const std::optional<ValidationError>& error) {
  if (!error) return std::nullopt;
  return error->message();
}

std::string RangeChecker::path(std::string_view name) const {
  return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
}

void RangeChecker::check_number(std::string_view name, double value, const FieldSpec& spec) {
  if (spec.range.contains(value)) return;
  Range shown = spec.range;
  shown.automatic = false;  // messages state the numeric range; `auto` is in the docs
  error_ =
      ValidationError{path(name), format_number(value), to_string(shown), std::string(spec.unit)};
}

void RangeChecker::check_integer(std::string_view name, long double value, const FieldSpec& spec) {
  if (spec.range.contains(static_cast<double>(value))) return;
  const std::string text = value < 0 ? std::to_string(static_cast<long long>(value))
                                     : std::to_string(static_cast<unsigned long long>(value));
  error_ = ValidationError{path(name), text, to_string(spec.range, true), std::string(spec.unit)};
}

}  // namespace seaforce
