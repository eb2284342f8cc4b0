#pragma once
/// Strict text <-> value conversions for configuration scalars. Every parse either returns the
/// value or throws ConfigError "<path> = <text> ...: expected ...": no partial parses ("1.5x"),
/// no silent defaults, no NaN or Inf.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace seaforce::config_detail {

/// A finite double: "1", "-2.5", "1e-3", "+4", ".5". Rejects "nan", ".inf", "1,5", "".
[[nodiscard]] double parse_number(std::string_view path, std::string_view text,
                                  std::string_view unit);
/// A finite double or "auto" (returned as NaN).
[[nodiscard]] double parse_number_or_auto(std::string_view path, std::string_view text,
                                          std::string_view unit);
[[nodiscard]] long long parse_integer(std::string_view path, std::string_view text);
[[nodiscard]] std::uint64_t parse_unsigned(std::string_view path, std::string_view text);
/// true/false (also True/TRUE/False/FALSE, as YAML 1.2 writes them).
[[nodiscard]] bool parse_boolean(std::string_view path, std::string_view text);
/// The index of text in choices; the error lists them and suggests the closest.
[[nodiscard]] std::size_t parse_choice(std::string_view path, std::string_view text,
                                       const std::vector<std::string>& choices);

/// Shortest round-trip decimal form, with a dot in the mantissa ("1.0e-04") so that YAML 1.1
/// readers see a float too; "nan"/"inf"/"-inf" for non-finite values.
[[nodiscard]] std::string format_double(double value);
/// As format_double, but NaN is "auto".
[[nodiscard]] std::string format_number_or_auto(double value);

/// Text quoted for a message: 'abc' (control characters escaped).
[[nodiscard]] std::string quoted(std::string_view text);

}  // namespace seaforce::config_detail
