#include "build_info_json.hpp"

#include <string>

#include "seaforce/core/build_info.hpp"

namespace seaforce::cli {

nlohmann::json build_info_json() {
  const BuildInfo b = build_info();
  return {{"version", std::string(b.version)},
          {"revision", std::string(b.revision)},
          {"compiler", std::string(b.compiler)},
          {"standard_library", std::string(b.standard_library)}};
}

}  // namespace seaforce::cli
