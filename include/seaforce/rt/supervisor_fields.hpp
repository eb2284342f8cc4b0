#pragma once
/// Text access to SupervisorConfig's fields, for `seaforce run --supervisor key=value` and for
/// the report: the same dotted names as the validation messages ("missing_limit",
/// "encoders.counter_bits", "reaction").

#include <string>
#include <string_view>
#include <vector>

#include "seaforce/rt/safety_supervisor.hpp"

namespace seaforce::rt {

/// Sets one field from "key=value" (key without the "supervisor." prefix, which is accepted
/// too). Throws ConfigError for an unknown key (listing the known ones) or a malformed value;
/// ranges are checked by SupervisorConfig::validate().
void set_supervisor_field(SupervisorConfig& config, std::string_view assignment);

/// Every settable key, in declaration order.
[[nodiscard]] std::vector<std::string> supervisor_field_names();

/// "key = value" lines for every field, for reports.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> supervisor_fields(
    const SupervisorConfig& config);

}  // namespace seaforce::rt
