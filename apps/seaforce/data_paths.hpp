#pragma once
/// Where the verbs find the shipped files (configs/, python/, models/). In a build tree that is
/// the source tree (SEAFORCE_SOURCE_DIR, set by CMake); once installed, the data directory
/// (${CMAKE_INSTALL_DATADIR}/seaforce). The environment variable SEAFORCE_DATA_DIR overrides both.

#include <filesystem>

namespace seaforce::cli {

/// The first of: $SEAFORCE_DATA_DIR; the source tree, if it still has configs/; the install
/// data directory; <executable>/../share/seaforce (a relocated install).
[[nodiscard]] std::filesystem::path data_dir();
/// data_dir() / "configs": the shipped scenarios.
[[nodiscard]] std::filesystem::path configs_dir();
/// data_dir() / "python": the pure-Python plotting package.
[[nodiscard]] std::filesystem::path python_dir();

}  // namespace seaforce::cli
