#pragma once
/// Which seaforce a program is: the version (CMake's project VERSION), the git revision it was
/// built from (`git describe --always --dirty` when it was built; "unknown" outside a git
/// checkout), the compiler and the C++ standard library. Every output's metadata carries it.
///
/// It lives in one generated translation unit (library seaforce::build_info,
/// cmake/build_info.cmake) that is rewritten only when the revision changes, so a commit recompiles
/// that file alone and relinks only the programs that report it.
///
///   std::cout << seaforce::build_info_line() << '\n';   // seaforce 0.1.0 (78ef403, GNU 12.2.0,
///   libstdc++)

#include <string>
#include <string_view>

namespace seaforce {

struct BuildInfo {
  std::string_view version;           ///< "0.1.0"
  std::string_view revision;          ///< e.g. "78ef403", "78ef403-dirty", or "unknown"
  std::string_view compiler;          ///< CMake's compiler id and version, e.g. "GNU 12.2.0"
  std::string_view standard_library;  ///< "libstdc++", "libc++" or "unknown"
};

[[nodiscard]] BuildInfo build_info() noexcept;

/// "seaforce VERSION (REVISION, COMPILER, STANDARD_LIBRARY)", one line.
[[nodiscard]] std::string build_info_line();

}  // namespace seaforce
