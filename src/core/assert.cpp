#include "seaforce/core/assert.hpp"

#include <cstdio>
#include <cstdlib>

namespace seaforce::detail {

void demand_failed(const char* condition, std::string_view message, const char* file, int line) {
  std::string what = std::string(file) + ":" + std::to_string(line) + ": " + condition + " failed";
  if (!message.empty()) what += ": " + std::string(message);
  throw InvariantError(what);
}

void assert_failed(const char* condition, const char* file, int line) noexcept {
  std::fprintf(stderr, "%s:%d: %s failed\n", file, line, condition);
  std::abort();
}

}  // namespace seaforce::detail
