#pragma once
/// Collects the first violated constraint of a parameter struct as a readable message:
///   "controller.switching_gain = -1 is out of range: allowed [0, 100] Nm"
/// Used by every validate() so that messages have one shape across the library, the CLI and Python.

#include <optional>
#include <string>
#include <string_view>

namespace seaforce {

class Validator {
 public:
  /// prefix is prepended to field names with a dot ("controller" + "switching_gain").
  explicit Validator(std::string_view prefix = {}) : prefix_(prefix) {}

  /// lo <= value <= hi, finite.
  Validator& in_range(std::string_view field, double value, double lo, double hi,
                      std::string_view unit = {});
  /// value > 0 and finite (hi bounds it above, inclusive).
  Validator& positive(std::string_view field, double value, double hi, std::string_view unit = {});
  /// Integer range, inclusive.
  Validator& in_range_int(std::string_view field, long long value, long long lo, long long hi);
  /// A free-form condition; message is used verbatim after the field name.
  Validator& require(bool condition, std::string_view field, std::string_view message);

  [[nodiscard]] bool ok() const noexcept { return !error_.has_value(); }
  [[nodiscard]] const std::optional<std::string>& error() const noexcept { return error_; }
  /// Throws ConfigError with the first message, if any.
  void throw_if_invalid() const;

  /// The full dotted name of a field under this validator's prefix.
  [[nodiscard]] std::string name(std::string_view field) const;

 private:
  std::string prefix_;
  std::optional<std::string> error_;
};

/// Formats a double the way messages print it (shortest round-trip form, "nan", "inf").
std::string format_number(double value);

}  // namespace seaforce
