#pragma once
/// What a parameter or settings struct declares about each of its fields, once, in its
/// `visit()`: the unit, the allowed range, a one-line description and, for a real-time setting,
/// its command-line flag. Validation (core/field_checks.hpp), the scenario file's field table,
/// the generated docs/configuration.md and docs/realtime_settings.md, the CLI flags and the
/// Python attributes all read these declarations.
///
///   template <class V> void visit(V& v) {
///     v.field("switching_gain", switching_gain,
///             {.unit = "Nm", .range = closed(0.0, 100.0), .doc = "switching gain g"});
///     v.section("resonator", resonator);   // a nested struct with its own visit()
///   }
///
/// A field's member is a double, a bool, an integer, a std::string or an enum. An enum member
/// names its values through `field_choices(E)`, found by argument-dependent lookup: the names in
/// the order of the enumerators, which are dense from 0 (core/field_choices.hpp).

#include <limits>
#include <string>
#include <string_view>

namespace seaforce {

/// The values a number may take: an interval whose ends are each closed or open, and, for a
/// gain derived at configure time, NaN (written `auto`).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool automatic = false;  ///< NaN is allowed: the value is derived (`auto`)

  [[nodiscard]] constexpr bool contains(double x) const noexcept {
    if (x != x) return automatic;
    if (x == std::numeric_limits<double>::infinity() ||
        x == -std::numeric_limits<double>::infinity()) {
      return false;
    }
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  /// The same interval, with NaN (`auto`) allowed too.
  [[nodiscard]] constexpr Range or_auto() const noexcept {
    Range r = *this;
    r.automatic = true;
    return r;
  }
};

/// [lo, hi]
[[nodiscard]] constexpr Range closed(double lo, double hi) noexcept {
  return {lo, hi, false, false, false};
}
/// (0, hi]
[[nodiscard]] constexpr Range positive(double hi) noexcept { return {0.0, hi, true, false, false}; }

/// "[0, 100]", "(0, 1e+06]", "(0, 100000] or auto": the form messages and docs print. The ends
/// of an integer field's range are written in full ("[0, 100000000]").
[[nodiscard]] std::string to_string(const Range& range, bool integer = false);

/// The declaration of one field. The range is checked for numbers and integers only.
struct FieldSpec {
  std::string_view unit = {};  ///< e.g. "Nm/s"; empty when the value has no unit
  Range range = {};
  std::string_view doc = {};  ///< one line, for docs, `--help` and Python
  /// The command-line flag that overrides this field ("priority" for --priority); empty: none of
  /// its own. A boolean's flag sets it to the opposite of its default ("no-mlock").
  std::string_view flag = {};
};

}  // namespace seaforce
