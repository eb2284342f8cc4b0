#include "seaforce/core/validation.hpp"

#include <charconv>
#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string Validator::name(std::string_view field) const {
  if (prefix_.empty()) return std::string(field);
  return prefix_ + "." + std::string(field);
}

namespace {
std::string with_unit(std::string_view unit) {
  return unit.empty() ? std::string() : " " + std::string(unit);
}
}  // namespace

Validator& Validator::in_range(std::string_view field, double value, double lo, double hi,
                               std::string_view unit) {
  if (error_ || (is_finite(value) && value >= lo && value <= hi)) return *this;
  error_ = name(field) + " = " + format_number(value) + " is out of range: allowed [" +
           format_number(lo) + ", " + format_number(hi) + "]" + with_unit(unit);
  return *this;
}

Validator& Validator::positive(std::string_view field, double value, double hi,
                               std::string_view unit) {
  if (error_ || (is_finite(value) && value > 0.0 && value <= hi)) return *this;
  error_ = name(field) + " = " + format_number(value) + " is out of range: allowed (0, " +
           format_number(hi) + "]" + with_unit(unit);
  return *this;
}

Validator& Validator::in_range_int(std::string_view field, long long value, long long lo,
                                   long long hi) {
  if (error_ || (value >= lo && value <= hi)) return *this;
  error_ = name(field) + " = " + std::to_string(value) + " is out of range: allowed [" +
           std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return *this;
}

Validator& Validator::require(bool condition, std::string_view field, std::string_view message) {
  if (error_ || condition) return *this;
  error_ = name(field) + ": " + std::string(message);
  return *this;
}

void Validator::throw_if_invalid() const {
  if (error_) throw ConfigError(*error_);
}

}  // namespace seaforce
