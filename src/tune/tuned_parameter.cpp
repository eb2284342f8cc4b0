#include "seaforce/tune/tuned_parameter.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

[[noreturn]] void fail(std::string_view spec, const std::string& message) {
  throw ConfigError("--param '" + std::string(spec) + "': " + message);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

double parse_bound(std::string_view spec, std::string_view text, const char* which) {
  text = trim(text);
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(v)) {
    fail(spec, std::string(which) + " '" + std::string(text) + "' is not a finite number");
  }
  return v;
}

}  // namespace

double TunedParameter::from_unit(double u) const noexcept {
  const double t = std::clamp(u, 0.0, 1.0);
  const double v = log ? lower * std::pow(upper / lower, t) : lower + t * (upper - lower);
  return std::clamp(v, lower, upper);
}

double TunedParameter::to_unit(double value) const noexcept {
  const double v = std::clamp(value, lower, upper);
  const double t =
      log ? std::log(v / lower) / std::log(upper / lower) : (v - lower) / (upper - lower);
  return std::clamp(t, 0.0, 1.0);
}

TunedParameter parse_tuned_parameter(std::string_view spec) {
  TunedParameter p;
  p.spec = std::string(spec);
  const std::size_t equals = spec.find('=');
  if (equals == std::string_view::npos) {
    fail(spec, "expected dotted.key=LO:HI[:log], e.g. controller.boundary_layer=5:40");
  }
  p.key = std::string(trim(spec.substr(0, equals)));
  if (p.key.empty()) fail(spec, "the key before '=' is empty: expected dotted.key=LO:HI[:log]");
  const FieldInfo* field = find_field(p.key);
  if (field == nullptr) fail(spec, unknown_key_message(p.key));
  if (field->type != FieldType::kNumber && field->type != FieldType::kNumberOrAuto) {
    fail(spec, p.key + " is not a real number (it is " + std::string(to_string(field->type)) +
                   "): only real-valued fields can be tuned");
  }
  std::string_view range = spec.substr(equals + 1);
  const std::size_t colon = range.find(':');
  if (colon == std::string_view::npos) fail(spec, "expected LO:HI[:log] after '='");
  std::string_view rest = range.substr(colon + 1);
  const std::size_t second = rest.find(':');
  if (second != std::string_view::npos) {
    if (trim(rest.substr(second + 1)) != "log") {
      fail(spec,
           "'" + std::string(rest.substr(second + 1)) + "' after HI: expected :log or nothing");
    }
    p.log = true;
    rest = rest.substr(0, second);
  }
  p.lower = parse_bound(spec, range.substr(0, colon), "LO");
  p.upper = parse_bound(spec, rest, "HI");
  if (!(p.lower < p.upper)) {
    fail(spec, "LO = " + format_number(p.lower) + " must be below HI = " + format_number(p.upper));
  }
  if (p.log && !(p.lower > 0.0)) fail(spec, ":log needs LO > 0");
  return p;
}

}  // namespace seaforce
