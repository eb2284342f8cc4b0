#include "seaforce/rt/supervisor_fields.hpp"

#include <charconv>
#include <cstdlib>
#include <functional>
#include <string>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::rt {

namespace {

struct Field {
  const char* name;
  std::function<void(SupervisorConfig&, const std::string&)> set;
  std::function<std::string(const SupervisorConfig&)> get;
};

[[noreturn]] void bad_value(const std::string& key, const std::string& value, const char* what) {
  throw ConfigError("supervisor." + key + " = '" + value + "' is not " + what);
}

double to_double(const std::string& key, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') bad_value(key, value, "a number");
  return v;
}

long long to_integer(const std::string& key, const std::string& value) {
  long long v = 0;
  const auto* last = value.data() + value.size();
  const auto r = std::from_chars(value.data(), last, v);
  if (value.empty() || r.ec != std::errc() || r.ptr != last) bad_value(key, value, "an integer");
  return v;
}

template <class T>
Field number(const char* name, T SupervisorConfig::*member) {
  return {name,
          [member, name](SupervisorConfig& c, const std::string& v) {
            c.*member = static_cast<T>(to_double(name, v));
          },
          [member](const SupervisorConfig& c) { return format_number(c.*member); }};
}

template <class T>
Field integer(const char* name, T SupervisorConfig::*member) {
  return {name,
          [member, name](SupervisorConfig& c, const std::string& v) {
            const long long i = to_integer(name, v);
            if (i < -2147483648LL || i > 2147483647LL) bad_value(name, v, "a 32-bit integer");
            c.*member = static_cast<T>(i);
          },
          [member](const SupervisorConfig& c) { return std::to_string(c.*member); }};
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      {"encoders.counts_per_revolution",
       [](SupervisorConfig& c, const std::string& v) {
         c.encoders.counts_per_revolution = to_double("encoders.counts_per_revolution", v);
       },
       [](const SupervisorConfig& c) { return format_number(c.encoders.counts_per_revolution); }},
      {"encoders.counter_bits",
       [](SupervisorConfig& c, const std::string& v) {
         c.encoders.counter_bits = static_cast<int>(to_integer("encoders.counter_bits", v));
       },
       [](const SupervisorConfig& c) { return std::to_string(c.encoders.counter_bits); }},
      integer("sequence_bits", &SupervisorConfig::sequence_bits),
      number("torque_limit", &SupervisorConfig::torque_limit),
      number("slew_limit", &SupervisorConfig::slew_limit),
      number("saturation_level", &SupervisorConfig::saturation_level),
      integer("saturation_limit", &SupervisorConfig::saturation_limit),
      integer("slew_saturation_limit", &SupervisorConfig::slew_saturation_limit),
      integer("oscillation_window", &SupervisorConfig::oscillation_window),
      number("oscillation_duty", &SupervisorConfig::oscillation_duty),
      integer("oscillation_reversals", &SupervisorConfig::oscillation_reversals),
      integer("growth_half_cycles", &SupervisorConfig::growth_half_cycles),
      number("growth_floor", &SupervisorConfig::growth_floor),
      integer("missing_limit", &SupervisorConfig::missing_limit),
      integer("repeat_limit", &SupervisorConfig::repeat_limit),
      integer("stale_limit", &SupervisorConfig::stale_limit),
      integer("max_sequence_gap", &SupervisorConfig::max_sequence_gap),
      integer("spike_limit", &SupervisorConfig::spike_limit),
      number("spike_margin", &SupervisorConfig::spike_margin),
      number("max_motor_velocity", &SupervisorConfig::max_motor_velocity),
      number("max_link_velocity", &SupervisorConfig::max_link_velocity),
      number("max_deflection", &SupervisorConfig::max_deflection),
      number("watchdog_timeout", &SupervisorConfig::watchdog_timeout),
      integer("overrun_limit", &SupervisorConfig::overrun_limit),
      number("max_sliding_variable", &SupervisorConfig::max_sliding_variable),
      integer("anomaly_limit", &SupervisorConfig::anomaly_limit),
      integer("anomaly_flags", &SupervisorConfig::anomaly_flags),
      integer("drive_enable_timeout", &SupervisorConfig::drive_enable_timeout),
      {"reaction",
       [](SupervisorConfig& c, const std::string& v) {
         const auto r = parse_safe_reaction(v);
         if (!r) bad_value("reaction", v, "a reaction (allowed: zero_torque, damping)");
         c.reaction = *r;
       },
       [](const SupervisorConfig& c) { return std::string(to_string(c.reaction)); }},
      number("reaction_damping", &SupervisorConfig::reaction_damping),
      number("reaction_torque_cap", &SupervisorConfig::reaction_torque_cap),
      number("reaction_damping_time", &SupervisorConfig::reaction_damping_time),
      integer("clean_samples", &SupervisorConfig::clean_samples),
  };
  return table;
}

}  // namespace

void set_supervisor_field(SupervisorConfig& config, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    throw ConfigError("supervisor override '" + std::string(assignment) +
                      "' is not of the form key=value");
  }
  std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  if (key.rfind("supervisor.", 0) == 0) key = key.substr(11);
  for (const Field& f : fields()) {
    if (key == f.name) {
      f.set(config, value);
      return;
    }
  }
  std::string known;
  for (const Field& f : fields()) known += (known.empty() ? "" : ", ") + std::string(f.name);
  throw ConfigError("unknown key 'supervisor." + key + "' (known: " + known + ")");
}

std::vector<std::string> supervisor_field_names() {
  std::vector<std::string> names;
  for (const Field& f : fields()) names.emplace_back(f.name);
  return names;
}

std::vector<std::pair<std::string, std::string>> supervisor_fields(const SupervisorConfig& config) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Field& f : fields()) out.emplace_back(f.name, f.get(config));
  return out;
}

}  // namespace seaforce::rt
