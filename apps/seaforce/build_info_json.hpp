#pragma once
/// The build that wrote an output, as the "build" member of every JSON file the commands write:
///   "build": {"version": "0.1.0", "revision": "78ef403", "compiler": "GNU 12.2.0",
///             "standard_library": "libstdc++"}
/// (seaforce/core/build_info.hpp).

#include <nlohmann/json.hpp>

namespace seaforce::cli {

[[nodiscard]] nlohmann::json build_info_json();

}  // namespace seaforce::cli
