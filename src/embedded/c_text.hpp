#pragma once
// How export-firmware writes values into C and C++ source: literals that read back exactly,
// and text that cannot end a comment or a string early. Internal to src/embedded.

#include <string>
#include <string_view>

namespace seaforce::embedded_detail {

/// A double in shortest round-trip decimal form, for comments ("0.00033333333333333332").
[[nodiscard]] std::string shortest_decimal(double value);
/// A C string literal with quotes, backslashes and control characters escaped.
[[nodiscard]] std::string c_string_literal(std::string_view text);
/// Text safe inside a C comment: "*/" and "/*" get a space, control characters become spaces.
[[nodiscard]] std::string comment_text(std::string_view text);
/// A hex-float literal in parentheses when negative, for a #define used in any expression.
[[nodiscard]] std::string define_value(double value);

}  // namespace seaforce::embedded_detail
