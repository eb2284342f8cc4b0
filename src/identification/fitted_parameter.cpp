#include "seaforce/identification/fitted_parameter.hpp"

#include <charconv>
#include <cmath>
#include <optional>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

std::optional<double> number(std::string_view text) {
  text = trimmed(text);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// Rejects a bound the scenario would reject, with validate()'s message (field, value, range).
void check_in_allowed_range(const Scenario& scenario, const std::string& path, double value,
                            std::string_view spec) {
  Scenario probe = scenario;
  set_field(probe, path, format_number(value));
  if (const auto error = probe.validate_fields()) {
    throw ConfigError("--param " + std::string(spec) + ": " + *error);
  }
}

}  // namespace

FittedParameter fitted_parameter(const Scenario& scenario, std::string_view spec) {
  const std::size_t equals = spec.find('=');
  const std::string path(trimmed(spec.substr(0, equals)));
  const FieldInfo* field = find_field(path);
  if (field == nullptr)
    throw ConfigError("--param " + std::string(spec) + ": " + unknown_key_message(path));
  if (field->type != FieldType::kNumber) {
    throw ConfigError("--param " + path + ": a " + std::string(to_string(field->type)) +
                      " field cannot be fitted: expected a number field");
  }
  if (path.rfind("plant.", 0) != 0 && path.rfind("human.", 0) != 0) {
    throw ConfigError("--param " + path +
                      ": only plant.* and human.* fields can be identified from a log (the "
                      "controller's model is what the user chose, not what the log measured)");
  }
  FittedParameter p;
  p.path = path;
  p.unit = field->unit;
  p.initial = *number(get_field(scenario, path));

  if (equals == std::string_view::npos) {
    // The field's declared range (FieldInfo::range), not its text.
    const Range& range = field->range;
    if (!std::isfinite(range.lo) || !std::isfinite(range.hi)) {
      throw ConfigError("--param " + path + ": the field's allowed values '" + field->allowed +
                        "' are not a bounded interval: give the bounds as " + path + "=LO:HI");
    }
    p.lower = range.lo_open ? range.lo + kOpenBoundFraction * std::fabs(p.initial) : range.lo;
    p.upper = range.hi;
    // A cross-field rule may narrow the field's own range (a release time within the run).
    check_in_allowed_range(scenario, path, p.lower, spec);
    check_in_allowed_range(scenario, path, p.upper, spec);
  } else {
    const std::string_view bounds = spec.substr(equals + 1);
    const std::size_t colon = bounds.find(':');
    const auto lower =
        colon == std::string_view::npos ? std::nullopt : number(bounds.substr(0, colon));
    const auto upper =
        colon == std::string_view::npos ? std::nullopt : number(bounds.substr(colon + 1));
    if (!lower || !upper) {
      throw ConfigError("--param " + std::string(spec) + ": expected " + path +
                        "=LO:HI with two finite numbers [" + p.unit + "]");
    }
    if (!(*lower < *upper)) {
      throw ConfigError("--param " + std::string(spec) + ": LO = " + format_number(*lower) +
                        " must be below HI = " + format_number(*upper));
    }
    check_in_allowed_range(scenario, path, *lower, spec);
    check_in_allowed_range(scenario, path, *upper, spec);
    p.lower = *lower;
    p.upper = *upper;
  }
  if (!(p.initial >= p.lower && p.initial <= p.upper)) {
    throw ConfigError("--param " + std::string(spec) + ": the start " + path + " = " +
                      format_number(p.initial) + " is outside [" + format_number(p.lower) + ", " +
                      format_number(p.upper) + "] " + p.unit + " (set it with --set " + path +
                      "=VALUE)");
  }
  return p;
}

}  // namespace seaforce
