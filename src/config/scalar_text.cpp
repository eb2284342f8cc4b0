#include "scalar_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "edit_distance.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::config_detail {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

[[noreturn]] void reject(std::string_view path, std::string_view text, std::string_view why) {
  throw ConfigError(std::string(path) + " = " + quoted(text) + " " + std::string(why));
}

std::string expected_number(std::string_view unit) {
  return unit.empty() ? "expected a finite number"
                      : "expected a finite number [" + std::string(unit) + "]";
}

// The spellings of NaN and infinity that YAML (.nan, .inf) and C (nan, inf) use: recognised so
// that the message says "not finite" rather than "not a number".
bool spells_non_finite(std::string_view text) {
  std::string t = lowercase(text);
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  if (!t.empty() && t[0] == '.') t.erase(0, 1);
  return t == "nan" || t == "inf" || t == "infinity";
}

// True when a number that std::from_chars found out of range is so because it is too close to
// zero: strtod() then returns a magnitude below 1 (0 or a subnormal) instead of HUGE_VAL.
bool underflows(std::string_view number) {
  const std::string text(number);
  return std::fabs(std::strtod(text.c_str(), nullptr)) < 1.0;
}

}  // namespace

std::string quoted(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += '?';
    } else {
      out += c;
    }
  }
  return out + "'";
}

double parse_number(std::string_view path, std::string_view text, std::string_view unit) {
  if (text.empty()) reject(path, text, "is empty: " + expected_number(unit));
  if (spells_non_finite(text)) reject(path, text, "is not finite: " + expected_number(unit));
  // from_chars takes a leading '-' but not '+': accept exactly one sign of either kind.
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  if (digits.empty() || (digits.size() < text.size() && digits.front() == '-')) {
    reject(path, text, "is not a number: " + expected_number(unit));
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value,
                                            std::chars_format::general);
  if (error == std::errc::result_out_of_range) {
    // from_chars says the same for a magnitude too small (1e-400) as for one too large (1e400).
    reject(path, text,
           underflows(digits) ? "is too small to represent as a double: write 0 if you mean 0, "
                                "else " +
                                    expected_number(unit)
                              : "is too large to represent: " + expected_number(unit));
  }
  if (error != std::errc{} || end != digits.data() + digits.size()) {
    reject(path, text, "is not a number: " + expected_number(unit));
  }
  if (!is_finite(value)) reject(path, text, "is not finite: " + expected_number(unit));
  return value;
}

double parse_number_or_auto(std::string_view path, std::string_view text, std::string_view unit) {
  if (text == "auto") return kNaN;
  if (spells_non_finite(text)) {
    reject(path, text, "is not finite: " + expected_number(unit) + " or auto");
  }
  try {
    return parse_number(path, text, unit);
  } catch (const ConfigError&) {
    reject(path, text, "is not a number: " + expected_number(unit) + " or auto");
  }
}

long long parse_integer(std::string_view path, std::string_view text) {
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  if (digits.size() < text.size() && !digits.empty() && digits.front() == '-') {
    reject(path, text, "is not an integer: expected an integer");
  }
  long long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    reject(path, text, "is too large: expected an integer");
  }
  if (text.empty() || error != std::errc{} || end != digits.data() + digits.size()) {
    reject(path, text, "is not an integer: expected an integer");
  }
  return value;
}

std::uint64_t parse_unsigned(std::string_view path, std::string_view text) {
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    reject(path, text, "is too large: expected an integer in [0, 18446744073709551615]");
  }
  if (text.empty() || error != std::errc{} || end != digits.data() + digits.size()) {
    reject(path, text,
           "is not a non-negative integer: expected an integer in [0, 18446744073709551615]");
  }
  return value;
}

bool parse_boolean(std::string_view path, std::string_view text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  reject(path, text, "is not a boolean: expected true or false");
}

std::size_t parse_choice(std::string_view path, std::string_view text,
                         const std::vector<std::string>& choices) {
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i] == text) return i;
  }
  std::string allowed;
  for (const std::string& c : choices) allowed += (allowed.empty() ? "" : ", ") + c;
  std::string why = "is not allowed: expected one of " + allowed;
  if (const auto near = closest_name(lowercase(text), choices)) {
    why += " (did you mean '" + *near + "'?)";
  }
  reject(path, text, why);
}

std::string format_double(double value) {
  // "1e-04" is a float in YAML 1.2 but a string to YAML 1.1 readers (PyYAML), which want a
  // mantissa with a dot: write "1.0e-04", which reads back to the same double everywhere.
  std::string text = format_number(value);
  const auto e = text.find('e');
  if (is_finite(value) && e != std::string::npos && text.find('.') == std::string::npos) {
    text.insert(e, ".0");
  }
  return text;
}

std::string format_number_or_auto(double value) {
  return std::isnan(value) ? std::string("auto") : format_number(value);
}

}  // namespace seaforce::config_detail
