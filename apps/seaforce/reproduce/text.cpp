#include "reproduce/text.hpp"

#include <fmt/core.h>

#include <cmath>

namespace seaforce::reproduce {

std::string milli(double nm, int digits) {
  return std::isfinite(nm) ? fmt::format("{:.{}f}", 1e3 * nm, digits) : "n/a";
}

std::string plain(double value) { return fmt::format("{:g}", value); }

std::string joined(const std::vector<std::string>& overrides) {
  std::string text;
  for (const std::string& o : overrides) text += (text.empty() ? "" : " ") + o;
  return text;
}

}  // namespace seaforce::reproduce
