#pragma once
/// What a real-time settings struct declares about each of its fields, once, in its `visit()`:
/// unit, allowed range, one-line description and, where the field has one, its command-line
/// flag. Text parsing, range validation, the scenario file's `realtime:` section, the CLI flags
/// and the docs table are derived from these declarations (rt/settings.hpp).
///
///   template <class V> void visit(V& v) {
///     v.field("missing_limit", missing_limit,
///             {.unit = "samples", .range = closed(0, 1e8), .doc = "periods without a sample"});
///     v.section("encoders", encoders);  // a nested struct with its own visit()
///   }
///
/// The same shape as the controller laws' FieldSpec (core/field_spec.hpp on the `core` branch),
/// with the flag added; kept in rt/ until the two are merged.

#include <limits>
#include <string>
#include <string_view>

namespace seaforce::rt {

/// The values a number may take: [lo, hi], or (lo, hi] when lo_open.
struct SettingRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;

  [[nodiscard]] constexpr bool contains(double x) const noexcept {
    if (x != x || x == std::numeric_limits<double>::infinity() ||
        x == -std::numeric_limits<double>::infinity()) {
      return false;
    }
    return (lo_open ? x > lo : x >= lo) && x <= hi;
  }
};

/// [lo, hi]
[[nodiscard]] constexpr SettingRange closed(double lo, double hi) noexcept {
  return {lo, hi, false};
}
/// (0, hi]
[[nodiscard]] constexpr SettingRange positive(double hi) noexcept { return {0.0, hi, true}; }

/// "[0, 100]", "(0, 1e+06]"; integral ends of an integer field in full ("[0, 100000000]").
[[nodiscard]] std::string to_string(const SettingRange& range, bool integer);

struct SettingSpec {
  std::string_view unit = {};  ///< e.g. "Nm/s"; empty when the value has no unit
  SettingRange range = {};     ///< checked for numbers only
  std::string_view doc = {};   ///< one line, for docs and `--help`
  /// The command-line flag that overrides this field ("priority" for --priority); empty: none
  /// of its own. A boolean's flag sets it to the opposite of its default ("no-mlock").
  std::string_view flag = {};
};

/// A rejected setting, structured until it reaches a user.
struct SettingError {
  std::string path;     ///< "supervisor.missing_limit"
  std::string value;    ///< the rejected value as text
  std::string allowed;  ///< "[0, 100000000]"
  std::string unit;     ///< may be empty

  /// "supervisor.missing_limit = -1 is out of range: allowed [0, 100000000] samples"
  [[nodiscard]] std::string message() const;
};

}  // namespace seaforce::rt
