#include "seaforce/sweep/parameter_grid.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

constexpr std::size_t kMaxPoints = 100000;       // per range
constexpr std::size_t kMaxGridPoints = 1000000;  // whole grid

[[noreturn]] void fail(std::string_view spec, const std::string& message) {
  throw ConfigError("--param '" + std::string(spec) + "': " + message);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (;;) {
    const std::size_t at = text.find(separator);
    parts.push_back(trim(text.substr(0, at)));
    if (at == std::string_view::npos) return parts;
    text.remove_prefix(at + 1);
  }
}

// The whole token must be a finite number.
bool parse_number(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size() && std::isfinite(value);
}

bool parse_count(std::string_view token, std::size_t& value) {
  if (token.empty()) return false;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

constexpr const char* kSyntax = "expected dotted.key=START:STOP:N or dotted.key=START:STOP:N:log";

}  // namespace

ParameterRange parse_parameter_range(std::string_view spec) {
  ParameterRange r;
  r.spec = std::string(spec);
  const std::size_t equals = spec.find('=');
  if (equals == std::string_view::npos) fail(spec, kSyntax);
  r.key = std::string(trim(spec.substr(0, equals)));
  if (r.key.empty()) fail(spec, std::string("the key before '=' is empty: ") + kSyntax);

  const FieldInfo* field = find_field(r.key);
  if (field == nullptr) fail(spec, unknown_key_message(r.key));
  switch (field->type) {
    case FieldType::kNumber:
    case FieldType::kNumberOrAuto:
      break;
    case FieldType::kInteger:
    case FieldType::kUnsigned:
      r.integral = true;
      break;
    default:
      fail(spec, r.key + " is not a number (it is " + std::string(to_string(field->type)) +
                     "): only numeric fields can be swept (use --set for the others)");
  }

  const std::vector<std::string_view> parts = split(spec.substr(equals + 1), ':');
  if (parts.size() < 3 || parts.size() > 4) fail(spec, kSyntax);
  if (!parse_number(parts[0], r.start)) {
    fail(spec, "START '" + std::string(parts[0]) + "' is not a finite number (" + kSyntax + ")");
  }
  if (!parse_number(parts[1], r.stop)) {
    fail(spec, "STOP '" + std::string(parts[1]) + "' is not a finite number (" + kSyntax + ")");
  }
  if (!parse_count(parts[2], r.points)) {
    fail(spec,
         "N '" + std::string(parts[2]) + "' is not a whole number of points (" + kSyntax + ")");
  }
  if (parts.size() == 4) {
    if (parts[3] != "log") {
      fail(spec, "the fourth part '" + std::string(parts[3]) + "' must be 'log' (" + kSyntax + ")");
    }
    r.logarithmic = true;
  }
  if (r.points == 0) fail(spec, "N = 0: a range needs at least one point");
  if (r.points > kMaxPoints) {
    fail(spec, "N = " + std::to_string(r.points) + " is too many: allowed 1 to " +
                   std::to_string(kMaxPoints));
  }
  if (r.points == 1 && r.start != r.stop) {
    fail(spec, "N = 1 with START != STOP: give START = STOP for a single value, or N >= 2");
  }
  if (r.logarithmic && !(r.start > 0.0 && r.stop > 0.0)) {
    fail(spec, "a log range needs START > 0 and STOP > 0");
  }

  r.values.resize(r.points);
  for (std::size_t i = 0; i < r.points; ++i) {
    const double f =
        r.points == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(r.points - 1);
    r.values[i] = r.logarithmic
                      ? std::exp(std::log(r.start) + f * (std::log(r.stop) - std::log(r.start)))
                      : r.start + f * (r.stop - r.start);
  }
  // 15 significant digits: the inner values as one would write them (10, not 10.000000000000002
  // from exp(log(1) + log(100) / 2)), and the ends exactly as written.
  for (double& v : r.values) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.15g", v);
    v = std::strtod(text, nullptr);
  }
  r.values.front() = r.start;
  r.values.back() = r.stop;

  for (const double v : r.values) {
    if (r.integral) {
      const double rounded = std::round(v);
      if (std::abs(v - rounded) > 1e-9 * std::max(1.0, std::abs(v))) {
        fail(spec, r.key + " holds a whole number but the range gives " + format_number(v) +
                       ": choose START, STOP and N so that every value is whole");
      }
      if (field->type == FieldType::kUnsigned && rounded < 0) {
        fail(spec, r.key + " holds a non-negative whole number but the range gives " +
                       format_number(rounded));
      }
      r.text.push_back(format_number(rounded));
    } else {
      r.text.push_back(format_number(v));
    }
  }
  if (r.integral) {
    for (double& v : r.values) v = std::round(v);
  }
  return r;
}

SweepGrid::SweepGrid(std::vector<ParameterRange> ranges) : ranges_(std::move(ranges)) {
  std::set<std::string> keys;
  for (const ParameterRange& r : ranges_) {
    if (!keys.insert(r.key).second) {
      throw ConfigError("--param '" + r.spec + "': " + r.key +
                        " is swept twice: give one --param per key");
    }
    if (size_ > kMaxGridPoints / r.points) {
      throw ConfigError("--param: the grid has more than " + std::to_string(kMaxGridPoints) +
                        " points: use fewer values");
    }
    size_ *= r.points;
  }
}

std::vector<std::size_t> SweepGrid::indices(std::size_t i) const {
  std::vector<std::size_t> index(ranges_.size(), 0);
  for (std::size_t k = ranges_.size(); k-- > 0;) {
    index[k] = i % ranges_[k].points;
    i /= ranges_[k].points;
  }
  return index;
}

std::vector<double> SweepGrid::point(std::size_t i) const {
  const std::vector<std::size_t> index = indices(i);
  std::vector<double> values(ranges_.size());
  for (std::size_t k = 0; k < ranges_.size(); ++k) values[k] = ranges_[k].values[index[k]];
  return values;
}

}  // namespace seaforce
