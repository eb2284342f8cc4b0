#include "c_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "seaforce/core/assert.hpp"
#include "seaforce/embedded/firmware_export.hpp"

namespace seaforce {

std::string hex_float_literal(double value) {
  SEAFORCE_DEMAND(std::isfinite(value), "a hex-float literal needs a finite value");
  char buffer[64];
  const double magnitude = std::fabs(value);
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof buffer, magnitude, std::chars_format::hex);
  SEAFORCE_DEMAND(error == std::errc(), "to_chars failed on a finite double");
  // to_chars writes neither the 0x nor the sign; -0.0 keeps its sign bit as "-0x0p+0".
  return (std::signbit(value) ? "-0x" : "0x") + std::string(buffer, end);
}

namespace embedded_detail {

std::string shortest_decimal(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  SEAFORCE_DEMAND(error == std::errc(), "to_chars failed on a double");
  return std::string(buffer, end);
}

std::string c_string_literal(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      // Octal, three digits: a hex escape would swallow the hex digits that follow it.
      out += '\\';
      out += static_cast<char>('0' + ((u >> 6) & 7));
      out += static_cast<char>('0' + ((u >> 3) & 7));
      out += static_cast<char>('0' + (u & 7));
    } else if (c == '?') {
      out += "\\?";  // no trigraphs ("??=") in a C99 compiler that reads them
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string comment_text(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += ' ';
    } else if ((c == '/' && !out.empty() && out.back() == '*') ||
               (c == '*' && !out.empty() && out.back() == '/')) {
      out += ' ';  // neither "*/" (ends the comment) nor "/*" (-Wcomment)
      out += c;
    } else {
      out += c;
    }
  }
  return out;
}

std::string define_value(double value) {
  const std::string literal = hex_float_literal(value);
  return literal.front() == '-' ? "(" + literal + ")" : literal;
}

}  // namespace embedded_detail
}  // namespace seaforce
