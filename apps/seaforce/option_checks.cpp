#include "option_checks.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

namespace seaforce::cli {
namespace {

// The option's value type as CLI11 names it (UINT, INT, FLOAT, TEXT, ...), without the
// descriptions its validators append after a ':'.
std::string value_type(const CLI::Option& option) {
  const std::string full = option.get_type_name();
  return full.substr(0, full.find(':'));
}

std::string quoted(const std::string& value) { return "'" + value + "'"; }

// An empty result accepts the value; otherwise the message CLI11 prints after "--option: ".
std::string check_value(const std::string& type, const std::string& value) {
  if (value.empty()) return "the empty value '' is not allowed: give a value";
  // CLI11 gives an option that needs a value the next word even when that is an option:
  // `--set --out DIR` would set '--out' and then report --out as missing.
  if (value.starts_with("--")) {
    return quoted(value) + " is an option, not a value: this option needs its value first";
  }
  if (type == "UINT" || type == "INT") {
    const bool negative = value.front() == '-';
    if (type == "UINT" && negative) {
      return quoted(value) + " is negative: this option takes a whole number of 0 or more";
    }
    const std::string digits = negative ? value.substr(1) : value;
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
      return quoted(value) + " is not a whole number (decimal digits only)";
    }
    // CLI11 reads integers in the base their prefix says: 010 would be 8.
    if (digits.size() > 1 && digits.front() == '0') {
      return quoted(value) + " has a leading zero: write the number without it";
    }
    return {};
  }
  if (type == "FLOAT") {
    char* end = nullptr;
    errno = 0;
    const double number = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0') return {};  // not a number: CLI11 says so
    if (!std::isfinite(number) && errno != ERANGE) {
      return quoted(value) + " is not a finite number";
    }
    if (errno == ERANGE && std::isinf(number)) {
      return quoted(value) + " is too large for a double (at most about 1.8e308)";
    }
  }
  return {};
}

}  // namespace

void check_every_option(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_items_expected_max() == 0) continue;  // a flag
    const std::string type = value_type(*option);
    option->check(CLI::Validator([type](std::string& value) { return check_value(type, value); },
                                 std::string()));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    check_every_option(*sub);
  }
}

}  // namespace seaforce::cli
