#include "data_paths.hpp"

#include <cstdlib>
#include <system_error>

#ifndef SEAFORCE_SOURCE_DIR
#error "SEAFORCE_SOURCE_DIR must be defined by the build (apps/seaforce/CMakeLists.txt)"
#endif
#ifndef SEAFORCE_INSTALL_DATA_DIR
#error "SEAFORCE_INSTALL_DATA_DIR must be defined by the build (apps/seaforce/CMakeLists.txt)"
#endif

namespace seaforce::cli {

std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  std::error_code error;
  if (const char* env = std::getenv("SEAFORCE_DATA_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  const fs::path source(SEAFORCE_SOURCE_DIR);
  if (fs::is_directory(source / "configs", error)) return source;
  const fs::path installed(SEAFORCE_INSTALL_DATA_DIR);
  if (fs::is_directory(installed, error)) return installed;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path relocated = executable.parent_path().parent_path() / "share" / "seaforce";
    if (fs::is_directory(relocated, error)) return relocated;
  }
  return installed;
}

std::filesystem::path configs_dir() { return data_dir() / "configs"; }

std::filesystem::path python_dir() { return data_dir() / "python"; }

}  // namespace seaforce::cli
