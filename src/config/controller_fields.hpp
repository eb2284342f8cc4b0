#pragma once
/// The rows of the field table under `controller.`, derived from the controller registry and
/// each law's Parameters::visit(): controller.kind, then the union of the fields the kinds
/// declare, each row naming the kinds that accept it. Internal to src/config.

#include <string>
#include <string_view>
#include <vector>

#include "seaforce/config/field_table.hpp"

namespace seaforce::config_detail {

[[nodiscard]] std::vector<FieldInfo> controller_fields();

/// "controller.switching_gain is not a field of controller kind 'pid' (...)": names the key,
/// the kind, the kinds that use the key and what the kind accepts.
[[nodiscard]] std::string not_a_field_of_kind(std::string_view path, ControllerKind kind);

}  // namespace seaforce::config_detail
