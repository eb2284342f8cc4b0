#pragma once
/// The reference of every configuration field as Markdown, generated from the field table:
/// `seaforce config-doc > docs/configuration.md`.

#include <string>

namespace seaforce {

[[nodiscard]] std::string configuration_markdown();

}  // namespace seaforce
