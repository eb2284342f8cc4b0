#include "json_number.hpp"

#include <cmath>

namespace seaforce::cli {

nlohmann::json json_number(double value, NanMeaning nan) {
  if (std::isfinite(value)) return value;
  if (std::isnan(value)) return nan == NanMeaning::kFailed ? nlohmann::json("nan") : nullptr;
  return value > 0.0 ? "inf" : "-inf";
}

}  // namespace seaforce::cli
