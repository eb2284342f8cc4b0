#include "seaforce/rt/settings.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::rt {

namespace {

[[noreturn]] void bad_value(std::string_view path, std::string_view text, std::string_view what) {
  throw ConfigError(std::string(path) + " = '" + std::string(text) + "' is not " +
                    std::string(what));
}

}  // namespace

namespace settings_detail {

std::string format(double value) { return format_number(value); }
std::string format(long long value) { return std::to_string(value); }

double parse_number(std::string_view path, std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) bad_value(path, text, "a finite number");
  return v;
}

long long parse_integer(std::string_view path, std::string_view text, long long lo, long long hi) {
  long long v = 0;
  const char* last = text.data() + text.size();
  const auto r = std::from_chars(text.data(), last, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != last) bad_value(path, text, "an integer");
  if (v < lo || v > hi) {
    bad_value(path, text,
              "an integer of this type (allowed [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "])");
  }
  return v;
}

bool parse_boolean(std::string_view path, std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  bad_value(path, text, "a boolean (allowed: true, false)");
}

void bad_choice(std::string_view path, std::string_view text, std::string_view choices) {
  bad_value(path, text, "one of " + std::string(choices));
}

void unknown_key(std::string_view path, const std::vector<std::string>& known) {
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  throw ConfigError("unknown key '" + std::string(path) + "' (known: " + list + ")");
}

}  // namespace settings_detail

}  // namespace seaforce::rt
